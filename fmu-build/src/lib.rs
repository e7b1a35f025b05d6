//! The FMU packager (library part), model-independent: builds the cdylibs and writes, for each
//! exported model, `<modelIdentifier>.fmu` with the generated `modelDescription.xml`,
//! `binaries/<platform>/`, `resources/` and a generated `documentation/index.html`; then the
//! rig's SSP ([`ssp`]). The interface is taken from the crate as a library (the model's
//! table), never from the built binary.

pub mod ssp;

use clap::Parser;
use shift_robot::fmi2::xml;
use shift_robot::fmu::schema::Causality;
use shift_robot::fmu::FmuModel;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

#[derive(Parser)]
#[command(about = "Build ShiftRobot.fmu, RigController.fmu (FMI 2.0) and the rig's ShiftRig.ssp")]
pub struct Opts {
    /// Output directory.
    #[arg(long, default_value = "target/fmu")]
    pub out_dir: PathBuf,
    /// Also build and add a win64 binary (needs `rustup target add x86_64-pc-windows-gnu` and
    /// gcc-mingw-w64-x86-64).
    #[arg(long)]
    pub win64: bool,
    /// Use the already built libraries instead of running cargo build.
    #[arg(long)]
    pub no_build: bool,
    /// Rewrite the checked-in `modelDescription/<model>/modelDescription.xml` and
    /// docs/variables.md when the interface changed (without it a stale copy is only reported;
    /// a test fails on it).
    #[arg(long)]
    pub update_model_description: bool,
}

/// One FMU to build: the cargo package of its cdylib and the library's file stem.
#[derive(Clone, Copy, Debug)]
pub struct Binary {
    pub package: &'static str,
    pub lib: &'static str,
}

pub const SHIFT_ROBOT: Binary = Binary {
    package: "shift-robot-fmu",
    lib: "shift_robot_fmu",
};
pub const RIG_CONTROLLER: Binary = Binary {
    package: "rig-controller-fmu",
    lib: "rig_controller_fmu",
};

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

fn cargo_build(root: &Path, binaries: &[Binary], target: Option<&str>) -> Result<(), String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut cmd = Command::new(cargo);
    cmd.current_dir(root).args(["build", "--release"]);
    for b in binaries {
        cmd.args(["-p", b.package]);
    }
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

pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The HTML table of a model's variables (the FMU's documentation page and docs/).
pub fn variable_table<M: FmuModel>() -> String {
    let mut h = String::from("<table><tr><th>name</th><th>value reference</th><th>causality</th><th>variability</th><th>type</th><th>start</th><th>unit</th><th>description</th></tr>\n");
    for v in M::VARIABLES {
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
    h
}

/// A model's variable table in Markdown (for docs/variables.md).
pub fn variable_table_markdown<M: FmuModel>() -> String {
    let mut m = format!(
        "## {}\n\n{}.\n\n| name | value reference | causality | variability | type | start | unit | description |\n|---|---|---|---|---|---|---|---|\n",
        M::MODEL_IDENTIFIER,
        M::DESCRIPTION
    );
    for v in M::VARIABLES {
        m.push_str(&format!(
            "| `{}` | {} | {} | {} | {:?} | {} | {} | {} |\n",
            v.name,
            v.vr,
            v.causality.as_str(),
            v.variability.as_str(),
            v.var_type(),
            v.start_text().map(|s| format!("`{s}`")).unwrap_or_default(),
            v.unit.unwrap_or(""),
            v.description.replace('|', "\\|")
        ));
    }
    m
}

/// docs/variables.md: the variable tables of every FMU, generated from the code's tables.
pub fn variables_markdown() -> String {
    use shift_robot::fmus::rig_controller::RigControllerFmu;
    use shift_robot::model::ShiftRobot;
    format!(
        "# Variables of the FMUs\n\nGenerated by `cargo run --release -p fmu-build -- --update-model-description` from the \
variable tables in `src/fmus/*/variables.rs`; a test fails when this file is stale. SI units; angles \
display in degrees, lengths in millimetres. The model is described in [model.md](model.md).\n\n{}\n{}",
        variable_table_markdown::<ShiftRobot>(),
        variable_table_markdown::<RigControllerFmu>()
    )
}

/// The generated documentation page: the model's prose and its variable table.
pub fn documentation<M: FmuModel>() -> String {
    let mut h = String::new();
    h.push_str(&format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{} FMU</title>\n",
        M::MODEL_NAME
    ));
    h.push_str("<style>body{font-family:sans-serif;max-width:70em;margin:2em auto}table{border-collapse:collapse}td,th{border:1px solid #bbb;padding:.2em .5em;text-align:left}th{background:#eee}</style></head><body>\n");
    h.push_str(&format!(
        "<h1>{} &mdash; FMI 2.0 {}</h1>\n",
        M::MODEL_NAME,
        if M::MODEL_EXCHANGE {
            "Co-Simulation and Model Exchange"
        } else {
            "Co-Simulation"
        }
    ));
    h.push_str(&format!(
        "<p>GUID <code>{}</code>, version {}.</p>\n",
        xml::guid::<M>(),
        env!("CARGO_PKG_VERSION")
    ));
    h.push_str(M::DOCUMENTATION);
    h.push_str("\n<h2>Variables</h2>\n");
    h.push_str(&variable_table::<M>());
    let outputs = M::VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .count();
    h.push_str(&format!(
        "<p>{} variables, {outputs} outputs.</p>\n</body></html>\n",
        M::VARIABLES.len()
    ));
    h
}

pub fn add_file(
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

pub fn read(path: &Path) -> Result<Vec<u8>, String> {
    std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))
}

/// The C header of the exported FMI 2.0 ABI, generated by cbindgen: the types of
/// `src/fmi2/abi.rs` and the prototypes of every exported function (the export macro's list).
/// The ABI is the same for every model.
pub fn generate_header(crate_dir: &Path, out: &Path) -> Result<(), String> {
    let abi = std::fs::read_to_string(crate_dir.join("src/fmi2/abi.rs"))
        .map_err(|e| format!("src/fmi2/abi.rs: {e}"))?;
    let src = out.with_extension("rs");
    std::fs::write(
        &src,
        format!(
            "{abi}\n{}",
            shift_robot::fmi2::ffi::EXPORTED_FUNCTIONS_SOURCE
        ),
    )
    .map_err(|e| format!("{}: {e}", src.display()))?;
    let config = cbindgen::Config {
        usize_is_size_t: true,
        ..Default::default()
    };
    let bindings = cbindgen::Builder::new()
        .with_config(config)
        .with_src(&src)
        .with_language(cbindgen::Language::C)
        .with_include_guard("SHIFT_ROBOT_FMI2_H")
        .with_header("/* The FMI 2.0 C ABI exported by every FMU of this project, generated by cbindgen from\n   src/fmi2/abi.rs and the export macro's list of functions in src/fmi2/ffi.rs */")
        .with_sys_include("stddef.h")
        .with_sys_include("stdint.h")
        .generate()
        .map_err(|e| format!("cbindgen: {e}"));
    let _ = std::fs::remove_file(&src);
    bindings?.write_to_file(out);
    Ok(())
}

/// A checked-in generated file (model descriptions, docs/variables.md): rewritten only on
/// request, so a stale one is caught by the tests.
fn keep_generated(root: &Path, rel: &str, text: &str, update: bool) -> Result<(), String> {
    let kept = root.join(rel);
    if std::fs::read_to_string(&kept).ok().as_deref() != Some(text) {
        if update {
            std::fs::create_dir_all(kept.parent().expect("has parent"))
                .map_err(|e| e.to_string())?;
            std::fs::write(&kept, text).map_err(|e| format!("{}: {e}", kept.display()))?;
            eprintln!("updated {}", kept.display());
        } else {
            eprintln!(
                "warning: {} is stale; rerun with --update-model-description",
                kept.display()
            );
        }
    }
    Ok(())
}

/// The FMI version of a package: the model description and the binaries' platform names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fmi {
    V2,
    V3,
}

impl Fmi {
    fn model_description<M: FmuModel>(self) -> String {
        match self {
            Fmi::V2 => xml::model_description::<M>(),
            Fmi::V3 => shift_robot::fmi3::xml::model_description::<M>(),
        }
    }

    /// The binaries' directories: linux, windows.
    fn platforms(self) -> (&'static str, &'static str) {
        match self {
            Fmi::V2 => ("linux64", "win64"),
            Fmi::V3 => ("x86_64-linux", "x86_64-windows"),
        }
    }
}

/// Write `<out_dir>/<modelIdentifier>.fmu` for model `M` from the built library `bin`, as an
/// FMU of FMI version `fmi` (the library exports both versions' functions).
pub fn package<M: FmuModel>(
    root: &Path,
    bin: Binary,
    out_dir: &Path,
    win64: bool,
    fmi: Fmi,
) -> Result<PathBuf, String> {
    let target = target_dir(root);
    let id = M::MODEL_IDENTIFIER;
    let out = out_dir.join(format!("{id}.fmu"));
    let file = std::fs::File::create(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    add_file(
        &mut zip,
        "modelDescription.xml",
        fmi.model_description::<M>().as_bytes(),
    )?;
    let (linux, windows) = fmi.platforms();
    add_file(
        &mut zip,
        &format!("binaries/{linux}/{id}.so"),
        &read(&target.join(format!("release/lib{}.so", bin.lib)))?,
    )?;
    if win64 {
        add_file(
            &mut zip,
            &format!("binaries/{windows}/{id}.dll"),
            &read(&target.join(format!("x86_64-pc-windows-gnu/release/{}.dll", bin.lib)))?,
        )?;
    }
    // resources/ always exists: fmuResourceLocation points there
    let resources = root.join("resources");
    if M::RESOURCE_FILES.is_empty() {
        zip.add_directory("resources/", zip::write::SimpleFileOptions::default())
            .map_err(|e| format!("zip resources/: {e}"))?;
    }
    for name in M::RESOURCE_FILES {
        add_file(
            &mut zip,
            &format!("resources/{name}"),
            &read(&resources.join(name))?,
        )?;
    }
    add_file(
        &mut zip,
        "documentation/index.html",
        documentation::<M>().as_bytes(),
    )?;
    zip.finish().map_err(|e| format!("zip: {e}"))?;
    Ok(out)
}

/// Build everything as `opts` says: both FMUs, the C header and the SSP.
pub fn run(opts: &Opts) -> Result<(), String> {
    use shift_robot::model::ShiftRobot;
    let root = workspace_root();
    if opts.win64 {
        win64_available()?;
    }
    use shift_robot::fmus::rig_controller::RigControllerFmu;
    let binaries = [SHIFT_ROBOT, RIG_CONTROLLER];
    if !opts.no_build {
        cargo_build(&root, &binaries, None)?;
        if opts.win64 {
            cargo_build(&root, &binaries, Some("x86_64-pc-windows-gnu"))?;
        }
    }
    let update = opts.update_model_description;
    for (rel, text) in [
        (
            "modelDescription/ShiftRobot/modelDescription.xml",
            xml::model_description::<ShiftRobot>(),
        ),
        (
            "modelDescription/RigController/modelDescription.xml",
            xml::model_description::<RigControllerFmu>(),
        ),
        (
            "modelDescription/ShiftRobot/3.0/modelDescription.xml",
            shift_robot::fmi3::xml::model_description::<ShiftRobot>(),
        ),
        (
            "modelDescription/RigController/3.0/modelDescription.xml",
            shift_robot::fmi3::xml::model_description::<RigControllerFmu>(),
        ),
        ("docs/variables.md", variables_markdown()),
    ] {
        keep_generated(&root, rel, &text, update)?;
    }
    let out_dir = if opts.out_dir.is_absolute() {
        opts.out_dir.clone()
    } else {
        root.join(&opts.out_dir)
    };
    std::fs::create_dir_all(&out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    let robot = package::<ShiftRobot>(&root, SHIFT_ROBOT, &out_dir, opts.win64, Fmi::V2)?;
    let controller =
        package::<RigControllerFmu>(&root, RIG_CONTROLLER, &out_dir, opts.win64, Fmi::V2)?;
    let v3 = out_dir.join("3.0");
    std::fs::create_dir_all(&v3).map_err(|e| format!("{}: {e}", v3.display()))?;
    package::<ShiftRobot>(&root, SHIFT_ROBOT, &v3, opts.win64, Fmi::V3)?;
    package::<RigControllerFmu>(&root, RIG_CONTROLLER, &v3, opts.win64, Fmi::V3)?;
    let ssp = ssp::write_rig(&out_dir)?;
    let header = out_dir.join("fmi2_exports.h");
    generate_header(&root, &header)?;
    eprintln!(
        "wrote {}, {} and their FMI 3.0 versions in {} ({} binaries), {} and {}",
        robot.display(),
        controller.display(),
        v3.display(),
        if opts.win64 {
            "linux64, win64"
        } else {
            "linux64"
        },
        ssp.display(),
        header.display()
    );
    Ok(())
}
