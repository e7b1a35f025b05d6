//! The FMU packager (library part): builds the cdylib and writes `ShiftRobot.fmu` with the
//! generated `modelDescription.xml`, `binaries/<platform>/`, `resources/` and a generated
//! `documentation/index.html`. The interface is taken from the crate as a library (the variable
//! table), never from the built binary.

use clap::Parser;
use shift_robot::fmi2::xml;
use shift_robot::model::variables::{Causality, Settings, VARIABLES};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

#[derive(Parser)]
#[command(about = "Build ShiftRobot.fmu (FMI 2.0 Co-Simulation)")]
pub struct Opts {
    /// Output file.
    #[arg(long, default_value = "target/fmu/ShiftRobot.fmu")]
    pub out: PathBuf,
    /// Also build and add a win64 binary (needs `rustup target add x86_64-pc-windows-gnu` and
    /// gcc-mingw-w64-x86-64).
    #[arg(long)]
    pub win64: bool,
    /// Use the already built library instead of running cargo build.
    #[arg(long)]
    pub no_build: bool,
    /// Rewrite the checked-in modelDescription/modelDescription.xml when the interface changed
    /// (without it a stale copy is only reported; a test fails on it).
    #[arg(long)]
    pub update_model_description: bool,
}

pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("fmu-build lives in the workspace")
        .to_path_buf()
}

fn target_dir(root: &Path) -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"))
}

fn cargo_build(root: &Path, target: Option<&str>) -> Result<(), String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut cmd = Command::new(cargo);
    cmd.current_dir(root)
        .args(["build", "--release", "--lib", "-p", "shift_robot"]);
    if let Some(t) = target {
        cmd.args(["--target", t]);
        if t == "x86_64-pc-windows-gnu" {
            cmd.env(
                "CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER",
                "x86_64-w64-mingw32-gcc",
            );
        }
    }
    let status = cmd.status().map_err(|e| format!("cannot run cargo: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!(
            "cargo build failed for {}",
            target.unwrap_or("the host")
        ))
    }
}

fn win64_available() -> Result<(), String> {
    let out = Command::new("rustup")
        .args(["target", "list", "--installed"])
        .output()
        .map_err(|e| format!("rustup: {e}"))?;
    if !String::from_utf8_lossy(&out.stdout)
        .lines()
        .any(|l| l.trim() == "x86_64-pc-windows-gnu")
    {
        return Err("--win64: the x86_64-pc-windows-gnu target is not installed (rustup target add x86_64-pc-windows-gnu)".into());
    }
    if Command::new("x86_64-w64-mingw32-gcc")
        .arg("--version")
        .output()
        .is_err()
    {
        return Err(
            "--win64: x86_64-w64-mingw32-gcc is missing (apt-get install gcc-mingw-w64-x86-64)"
                .into(),
        );
    }
    Ok(())
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The generated documentation page: model summary and the variable table.
pub fn documentation() -> String {
    let mut h = String::new();
    h.push_str("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>ShiftRobot FMU</title>\n");
    h.push_str("<style>body{font-family:sans-serif;max-width:70em;margin:2em auto}table{border-collapse:collapse}td,th{border:1px solid #bbb;padding:.2em .5em;text-align:left}th{background:#eee}</style></head><body>\n");
    h.push_str("<h1>ShiftRobot &mdash; FMI 2.0 Co-Simulation and Model Exchange</h1>\n");
    h.push_str(&format!(
        "<p>GUID <code>{}</code>, version {}.</p>\n",
        xml::guid(),
        env!("CARGO_PKG_VERSION")
    ));
    h.push_str(
        "<p>A gear-shifter test robot with a passive joint and the gear shifter it tests. The shift lever \
(angle <code>phi1</code>) carries a spring-loaded ball that rolls on a tooth-shaped plate; the plate's notches are the \
gears P, R, N, D, S. In the <b>active</b> phase (<code>locked = false</code>) the robot's X actuator pushes the lever \
toward smaller angles and <code>robot_torque</code> is the shift effort. On locking (<code>locked = true</code>) the \
actuators hold still and the lever moves <b>passively</b> under the shift torque, carrying the robot's links as a \
four-bar mechanism; the passive joint has a self-lock block (joint angle 180&deg;) and an optional limit block. \
Friction is Coulomb stick&ndash;slip; impacts on the blocks follow Newton's restitution law; every event is located \
inside the communication step by the built-in Dormand&ndash;Prince 5(4) integrator (tolerances <code>rel_tol</code>, \
<code>abs_tol</code>).</p>\n<p>In Model Exchange the importer integrates the states <code>phi1</code>, <code>phi1_dot</code> and \
<code>friction_work</code>; six event indicators mark reversals, stick&ndash;slip, block contacts and the plate's ends, \
and <code>fmi2NewDiscreteStates</code> applies them.</p>\n<p>Inputs are held over a communication step and act from the next <code>fmi2DoStep</code>. \
The plate profile is read from <code>resources/detent_profile.csv</code> (millimetres, lever-pivot frame) or the file \
named by <code>detent_profile</code>. Units are SI; angles display in degrees, lengths in millimetres.</p>\n",
    );
    h.push_str("<h2>Variables</h2>\n<table><tr><th>name</th><th>value reference</th><th>causality</th><th>variability</th><th>type</th><th>start</th><th>unit</th><th>description</th></tr>\n");
    for v in VARIABLES {
        h.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{:?}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            escape(v.name),
            v.vr,
            v.causality.as_str(),
            v.variability.as_str(),
            v.var_type(),
            escape(&v.start_text().unwrap_or_default()),
            escape(v.unit.unwrap_or("")),
            escape(v.description)
        ));
    }
    h.push_str("</table>\n");
    let outputs = VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .count();
    h.push_str(&format!(
        "<p>{} variables, {outputs} outputs.</p>\n</body></html>\n",
        VARIABLES.len()
    ));
    h
}

fn add_file(
    zip: &mut zip::ZipWriter<std::fs::File>,
    name: &str,
    bytes: &[u8],
) -> Result<(), String> {
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    zip.start_file(name, opts)
        .map_err(|e| format!("zip {name}: {e}"))?;
    zip.write_all(bytes).map_err(|e| format!("zip {name}: {e}"))
}

fn read(path: &Path) -> Result<Vec<u8>, String> {
    std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))
}

/// The C header of the exported FMI 2.0 ABI, generated by cbindgen from `src/fmi2/ffi.rs`.
pub fn generate_header(crate_dir: &Path, out: &Path) -> Result<(), String> {
    let config = cbindgen::Config {
        usize_is_size_t: true,
        ..Default::default()
    };
    let bindings = cbindgen::Builder::new()
        .with_config(config)
        .with_crate(crate_dir)
        .with_language(cbindgen::Language::C)
        .with_include_guard("SHIFT_ROBOT_FMI2_H")
        .with_header("/* FMI 2.0 C ABI exported by ShiftRobot, generated by cbindgen from src/fmi2/ffi.rs */")
        .with_sys_include("stddef.h")
        .with_sys_include("stdint.h")
        .with_parse_deps(false)
        .generate()
        .map_err(|e| format!("cbindgen: {e}"))?;
    bindings.write_to_file(out);
    Ok(())
}

/// Build the FMU as `opts` says.
pub fn run(opts: &Opts) -> Result<(), String> {
    let root = workspace_root();
    let target = target_dir(&root);
    if opts.win64 {
        win64_available()?;
    }
    if !opts.no_build {
        cargo_build(&root, None)?;
        if opts.win64 {
            cargo_build(&root, Some("x86_64-pc-windows-gnu"))?;
        }
    }
    let model_description = xml::model_description();
    // the checked-in copy: rewritten only on request, so a stale one is caught by the tests
    let kept = root.join("modelDescription/modelDescription.xml");
    if std::fs::read_to_string(&kept).ok().as_deref() != Some(model_description.as_str()) {
        if opts.update_model_description {
            std::fs::create_dir_all(kept.parent().expect("has parent"))
                .map_err(|e| e.to_string())?;
            std::fs::write(&kept, &model_description)
                .map_err(|e| format!("{}: {e}", kept.display()))?;
            eprintln!("updated {}", kept.display());
        } else {
            eprintln!(
                "warning: {} is stale; rerun with --update-model-description",
                kept.display()
            );
        }
    }
    let out = if opts.out.is_absolute() {
        opts.out.clone()
    } else {
        root.join(&opts.out)
    };
    std::fs::create_dir_all(out.parent().expect("output has a parent"))
        .map_err(|e| e.to_string())?;
    let file = std::fs::File::create(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    add_file(
        &mut zip,
        "modelDescription.xml",
        model_description.as_bytes(),
    )?;
    add_file(
        &mut zip,
        "binaries/linux64/ShiftRobot.so",
        &read(&target.join("release/libshift_robot.so"))?,
    )?;
    if opts.win64 {
        add_file(
            &mut zip,
            "binaries/win64/ShiftRobot.dll",
            &read(&target.join("x86_64-pc-windows-gnu/release/shift_robot.dll"))?,
        )?;
    }
    let resources = root.join("resources");
    let defaults = Settings::default();
    for name in [defaults.detent_profile.as_str(), "detent_params.toml"] {
        add_file(
            &mut zip,
            &format!("resources/{name}"),
            &read(&resources.join(name))?,
        )?;
    }
    add_file(
        &mut zip,
        "documentation/index.html",
        documentation().as_bytes(),
    )?;
    zip.finish().map_err(|e| format!("zip: {e}"))?;
    // the C header of the exported ABI, next to the FMU
    let header = out.with_file_name("ShiftRobot_fmi2.h");
    generate_header(&root, &header)?;
    eprintln!(
        "wrote {} ({} binaries) and {}",
        out.display(),
        if opts.win64 {
            "linux64, win64"
        } else {
            "linux64"
        },
        header.display()
    );
    Ok(())
}
