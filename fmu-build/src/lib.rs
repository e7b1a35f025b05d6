//! The FMU packager (library part), model-independent: for each model of the [`registry`] it
//! builds the binary (the `fmu-binary` cdylib with `FMU_MODEL` naming the model) and writes
//! `<modelIdentifier>.fmu` for FMI 2.0 and 3.0, each with its generated `modelDescription.xml`,
//! `binaries/<platform>/`, `resources/` and a generated `documentation/index.html`; then the
//! rig's SSP ([`ssp`]). The interface is taken from the crate as a library (the model's
//! table), never from the built binary.

pub mod cross_check;
pub mod registry;
pub mod ssp;

use clap::Parser;
use shift_robot::fmi2::xml;
use shift_robot::fmu::schema::Causality;
use shift_robot::fmu::FmuModel;
use std::io::Write;
use std::marker::PhantomData;
use std::path::{Path, PathBuf};
use std::process::Command;

#[derive(Parser)]
#[command(
    about = "Build the FMUs of the registry (FMI 2.0 and 3.0): the rig's two FMUs with its SSP, and the examples"
)]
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
    /// The test sequence of the rig's SSP: the controller's `shift_order`, and the robot starts
    /// in the notch of its first gear.
    #[arg(long, default_value = "PRNDS")]
    pub ssp_shift_order: String,
    /// A plate profile for the rig's SSP instead of the shipped one: the robot reads it (the SSP
    /// carries it, in the robot's FMU), and the robot's start and the controller's crests come
    /// from it.
    #[arg(long, value_name = "FILE")]
    pub ssp_profile: Option<PathBuf>,
    /// The measurement noise (m) of `--ssp-profile`, as the CLI's `--profile-noise`.
    #[arg(
        long,
        default_value_t = 0.0,
        requires = "ssp_profile",
        allow_hyphen_values = true
    )]
    pub ssp_profile_noise: f64,
    /// A shifter file for the rig's SSP (as the CLI's `--shifter`): the robot gets its
    /// parameters and plate (the SSP carries it, in the robot's FMU), and the controller its
    /// crests.
    #[arg(long, value_name = "FILE", conflicts_with = "ssp_profile")]
    pub ssp_shifter: Option<PathBuf>,
    /// A vehicle FMU (FMI 2.0 Co-Simulation, any exporter): also write ShiftInVehicle.ssp, the
    /// shifter of the rig's SSP (lever alone, at rest in --vehicle-gear) on that vehicle, its
    /// outputs --vehicle-ax and --vehicle-ay feeding the robot's base_ax and base_ay.
    #[arg(long, value_name = "FMU")]
    pub vehicle: Option<PathBuf>,
    /// The vehicle's output of the acceleration along the lever plane's X (m/s²).
    #[arg(long, default_value = "ax", requires = "vehicle")]
    pub vehicle_ax: String,
    /// The vehicle's output of the acceleration along Y, up (m/s²).
    #[arg(long, default_value = "ay", requires = "vehicle")]
    pub vehicle_ay: String,
    /// The gear the lever rests in as the vehicle drives.
    #[arg(long, default_value = "D", requires = "vehicle")]
    pub vehicle_gear: String,
    /// The vehicle SSP's stop time (s).
    #[arg(
        long,
        default_value_t = 5.0,
        requires = "vehicle",
        allow_hyphen_values = true
    )]
    pub vehicle_stop_time: f64,
}

/// Where a model's FMUs go: the rig's next to its SSP, the examples apart.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Group {
    /// `<out>/<id>.fmu` and `<out>/3.0/<id>.fmu`.
    Rig,
    /// `<out>/examples/<id>.fmu` and `<out>/examples/3.0/<id>.fmu`.
    Example,
}

impl Group {
    /// The directory of the FMI 2.0 FMUs under the output directory.
    pub fn dir(self, out_dir: &Path) -> PathBuf {
        match self {
            Group::Rig => out_dir.to_path_buf(),
            Group::Example => out_dir.join("examples"),
        }
    }
}

/// What fmu-build needs of a registered model, as an object (the registry is a list of them).
pub trait Exported {
    fn identifier(&self) -> &'static str;
    /// The Rust path of the model's type (what `FMU_MODEL` names).
    fn rust_type(&self) -> &str;
    fn group(&self) -> Group;
    fn model_description(&self, fmi: Fmi) -> String;
    fn documentation(&self, fmi: Fmi) -> String;
    fn variables_markdown(&self) -> String;
    fn resource_files(&self) -> &'static [&'static str];
    fn model_exchange(&self) -> bool;
    /// The cross-check reference of a native run: `(_ref.csv, _in.csv, _ref.opt)`.
    fn cross_check_reference(
        &self,
        resources: &Path,
    ) -> Result<(String, Option<String>, String), String>;
}

/// A registry entry: model `M` and its group.
pub struct Model<M> {
    rust_type: String,
    group: Group,
    model: PhantomData<M>,
}

impl<M> Model<M> {
    /// `rust_type` as `stringify!` writes it (spaces around `::` are dropped).
    pub fn new(rust_type: &str, group: Group) -> Self {
        Model {
            rust_type: rust_type.split_whitespace().collect(),
            group,
            model: PhantomData,
        }
    }
}

impl<M: FmuModel> Exported for Model<M> {
    fn identifier(&self) -> &'static str {
        M::MODEL_IDENTIFIER
    }
    fn rust_type(&self) -> &str {
        &self.rust_type
    }
    fn group(&self) -> Group {
        self.group
    }
    fn model_description(&self, fmi: Fmi) -> String {
        fmi.model_description::<M>()
    }
    fn documentation(&self, fmi: Fmi) -> String {
        documentation::<M>(fmi)
    }
    fn variables_markdown(&self) -> String {
        variable_table_markdown::<M>()
    }
    fn resource_files(&self) -> &'static [&'static str] {
        M::RESOURCE_FILES
    }
    fn model_exchange(&self) -> bool {
        M::MODEL_EXCHANGE
    }
    fn cross_check_reference(
        &self,
        resources: &Path,
    ) -> Result<(String, Option<String>, String), String> {
        cross_check::reference::<M>(resources)
    }
}

/// The registered model with this identifier.
pub fn model(identifier: &str) -> Option<Box<dyn Exported>> {
    registry::models()
        .into_iter()
        .find(|m| m.identifier() == identifier)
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

/// The platforms a binary is built for: x86_64 Linux (the host), with `--win64` Windows, and
/// aarch64 Linux (FMI 3.0 only: FMI 2.0 names no such platform) where cargo-zigbuild can build
/// it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Platform {
    Linux64,
    Win64,
    Aarch64Linux,
}

/// The glibc the Linux binaries are linked against (cargo-zigbuild's target suffix): RHEL 8 and
/// Ubuntu 20.04 and later load them.
pub const GLIBC: &str = "2.28";

/// How a binary is built: plain cargo for the host's own C library, or cargo-zigbuild (zig as
/// the linker) against an older glibc or for another CPU.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Linker {
    Host,
    Zig,
}

impl Platform {
    /// The Rust target triple (None: the host's).
    fn triple(self) -> Option<&'static str> {
        match self {
            Platform::Linux64 => Some("x86_64-unknown-linux-gnu"),
            Platform::Win64 => Some("x86_64-pc-windows-gnu"),
            Platform::Aarch64Linux => Some("aarch64-unknown-linux-gnu"),
        }
    }

    /// Where cargo leaves the cdylib, under the target directory.
    fn built(self, linker: Linker) -> String {
        match (self, linker) {
            (Platform::Linux64, Linker::Host) => "release/libfmu_binary.so".into(),
            (Platform::Win64, Linker::Host) => {
                "x86_64-pc-windows-gnu/release/fmu_binary.dll".into()
            }
            (Platform::Win64, Linker::Zig) => unreachable!("win64 links with MinGW's gcc"),
            (p @ (Platform::Linux64 | Platform::Aarch64Linux), Linker::Zig) => format!(
                "{}/release/libfmu_binary.so",
                p.triple().expect("zig builds name a target")
            ),
            (Platform::Aarch64Linux, Linker::Host) => {
                unreachable!("aarch64 is built with cargo-zigbuild only")
            }
        }
    }

    /// The FMI 3.0 platform tuple, also the directory of the kept binaries.
    pub fn tuple(self) -> &'static str {
        match self {
            Platform::Linux64 => "x86_64-linux",
            Platform::Win64 => "x86_64-windows",
            Platform::Aarch64Linux => "aarch64-linux",
        }
    }

    fn extension(self) -> &'static str {
        match self {
            Platform::Linux64 | Platform::Aarch64Linux => "so",
            Platform::Win64 => "dll",
        }
    }
}

/// The built binary of model `identifier` for `platform`:
/// `<target>/fmu-binaries/<platform tuple>/<identifier>.<so|dll>` (the test harnesses load it
/// from there).
pub fn binary_path(root: &Path, identifier: &str, platform: Platform) -> PathBuf {
    target_dir(root)
        .join("fmu-binaries")
        .join(platform.tuple())
        .join(format!("{identifier}.{}", platform.extension()))
}

/// Build the binary of `model` for `platform` and keep it at [`binary_path`].
fn cargo_build(
    root: &Path,
    model: &dyn Exported,
    platform: Platform,
    linker: Linker,
) -> Result<(), String> {
    // Windows links with MinGW's gcc
    let linker = match platform {
        Platform::Win64 => Linker::Host,
        _ => linker,
    };
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut cmd = Command::new(cargo);
    cmd.current_dir(root)
        .arg(match linker {
            Linker::Host => "build",
            Linker::Zig => "zigbuild",
        })
        .args(["--release", "--quiet", "-p", "fmu-binary"])
        .env("FMU_MODEL", model.rust_type());
    match (platform, linker) {
        (Platform::Linux64, Linker::Host) => {}
        (Platform::Win64, Linker::Host) => {
            cmd.args(["--target", "x86_64-pc-windows-gnu"]);
            cmd.env(
                "CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER",
                "x86_64-w64-mingw32-gcc",
            );
        }
        (Platform::Win64, Linker::Zig) | (Platform::Aarch64Linux, Linker::Host) => {
            unreachable!("win64 links with MinGW, aarch64 with zig")
        }
        (p, Linker::Zig) => {
            let triple = p.triple().expect("a Linux target");
            cmd.args(["--target", &format!("{triple}.{GLIBC}")]);
        }
    }
    let status = cmd.status().map_err(|e| format!("cannot run cargo: {e}"))?;
    if !status.success() {
        return Err(format!(
            "cargo build failed for {} ({})",
            model.identifier(),
            platform.tuple()
        ));
    }
    let kept = binary_path(root, model.identifier(), platform);
    std::fs::create_dir_all(kept.parent().expect("has parent")).map_err(|e| e.to_string())?;
    let built = target_dir(root).join(platform.built(linker));
    std::fs::copy(&built, &kept)
        .map_err(|e| format!("{} -> {}: {e}", built.display(), kept.display()))?;
    Ok(())
}

fn installed_targets() -> Result<Vec<String>, String> {
    let out = Command::new("rustup")
        .args(["target", "list", "--installed"])
        .output()
        .map_err(|e| format!("rustup: {e}"))?;
    Ok(String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(|l| l.trim().to_string())
        .collect())
}

/// Can cargo-zigbuild build here? It needs its cargo subcommand and zig (on the PATH, or
/// PyPI's ziglang in the Python on the PATH). Err says what is missing.
fn zig_available() -> Result<(), String> {
    let zigbuild = Command::new("cargo-zigbuild")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !zigbuild {
        return Err("cargo-zigbuild is not installed (cargo install cargo-zigbuild)".into());
    }
    let zig = Command::new("zig")
        .arg("version")
        .output()
        .is_ok_and(|o| o.status.success())
        || Command::new("python3")
            .args(["-m", "ziglang", "version"])
            .output()
            .is_ok_and(|o| o.status.success());
    if !zig {
        return Err("zig is missing (pip install ziglang, or zig on the PATH)".into());
    }
    Ok(())
}

fn win64_available() -> Result<(), String> {
    if !installed_targets()?
        .iter()
        .any(|l| l == "x86_64-pc-windows-gnu")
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

/// A row's fixed range as text (empty if it has none).
fn range_text(min: Option<f64>, max: Option<f64>) -> String {
    use shift_robot::fmu::schema::format_real;
    match (min, max) {
        (None, None) => String::new(),
        (a, b) => format!(
            "[{}, {}]",
            a.map(format_real).unwrap_or_else(|| "..".into()),
            b.map(format_real).unwrap_or_else(|| "..".into())
        ),
    }
}

/// A model's variable table in Markdown (for docs/variables.md).
pub fn variable_table_markdown<M: FmuModel>() -> String {
    let mut m = format!(
        "## {}\n\n{}.\n\n| name | value reference | causality | variability | type | start | range | unit | description |\n|---|---|---|---|---|---|---|---|---|\n",
        M::MODEL_IDENTIFIER,
        M::DESCRIPTION
    );
    for v in M::VARIABLES {
        m.push_str(&format!(
            "| `{}` | {} | {} | {} | {:?} | {} | {} | {} | {} |\n",
            v.name,
            v.vr,
            v.causality.as_str(),
            v.variability.as_str(),
            v.var_type(),
            v.start_text().map(|s| format!("`{s}`")).unwrap_or_default(),
            range_text(v.min, v.max),
            v.unit.unwrap_or(""),
            v.description.replace('|', "\\|")
        ));
    }
    m
}

/// docs/variables.md: the variable tables of every FMU of the registry, generated from the
/// code's tables.
pub fn variables_markdown() -> String {
    let tables: Vec<String> = registry::models()
        .iter()
        .map(|m| m.variables_markdown())
        .collect();
    format!(
        "# Variables of the FMUs\n\nGenerated by `cargo run --release -p fmu-build -- --update-model-description` from the \
variable tables in `src/fmus/*/variables.rs`; a test fails when this file is stale. SI units; angles \
display in degrees, lengths in millimetres. The model is described in [model.md](model.md).\n\n{}",
        tables.join("\n")
    )
}

/// The generated documentation page of the FMU of version `fmi`: the model's prose and its
/// variable table, in that version's words (its GUID or instantiation token).
pub fn documentation<M: FmuModel>(fmi: Fmi) -> String {
    let (version, identity) = match fmi {
        Fmi::V2 => ("FMI 2.0", format!("GUID <code>{}</code>", xml::guid::<M>())),
        Fmi::V3 => (
            "FMI 3.0",
            format!(
                "instantiation token <code>{}</code>",
                shift_robot::fmi3::xml::instantiation_token::<M>()
            ),
        ),
    };
    let mut h = String::new();
    h.push_str(&format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{} FMU</title>\n",
        M::MODEL_NAME
    ));
    h.push_str("<style>body{font-family:sans-serif;max-width:70em;margin:2em auto}table{border-collapse:collapse}td,th{border:1px solid #bbb;padding:.2em .5em;text-align:left}th{background:#eee}</style></head><body>\n");
    h.push_str(&format!(
        "<h1>{} &mdash; {version} {}</h1>\n",
        M::MODEL_NAME,
        if M::MODEL_EXCHANGE {
            "Co-Simulation and Model Exchange"
        } else {
            "Co-Simulation"
        }
    ));
    h.push_str(&format!(
        "<p>{identity}, version {}.</p>\n",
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

pub fn add_file<W: std::io::Write + std::io::Seek>(
    zip: &mut zip::ZipWriter<W>,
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
            shift_robot::fmi2::export::EXPORTED_FUNCTIONS_SOURCE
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
        .with_header("/* The FMI 2.0 C ABI exported by every FMU of this project, generated by cbindgen from\n   src/fmi2/abi.rs and the export macro's list of functions in src/fmi2/export.rs */")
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

    /// The directory of a platform's binary under `binaries/` (None: the version names no
    /// such platform).
    fn platform(self, p: Platform) -> Option<&'static str> {
        match (self, p) {
            (Fmi::V2, Platform::Linux64) => Some("linux64"),
            (Fmi::V2, Platform::Win64) => Some("win64"),
            (Fmi::V2, Platform::Aarch64Linux) => None,
            (Fmi::V3, p) => Some(p.tuple()),
        }
    }
}

/// Write `<dir>/<modelIdentifier>.fmu` of `model` as an FMU of FMI version `fmi` from its built
/// binaries (the library exports both versions' functions).
pub fn package(
    root: &Path,
    model: &dyn Exported,
    dir: &Path,
    platforms: &[Platform],
    fmi: Fmi,
) -> Result<PathBuf, String> {
    let id = model.identifier();
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let out = dir.join(format!("{id}.fmu"));
    let file = std::fs::File::create(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    add_file(
        &mut zip,
        "modelDescription.xml",
        model.model_description(fmi).as_bytes(),
    )?;
    for &p in platforms {
        let Some(dir) = fmi.platform(p) else {
            continue;
        };
        let name = format!("binaries/{dir}/{id}.{}", p.extension());
        add_file(&mut zip, &name, &read(&binary_path(root, id, p))?)?;
    }
    // resources/ always exists: the resource location points there
    let resources = root.join("resources");
    if model.resource_files().is_empty() {
        zip.add_directory("resources/", zip::write::SimpleFileOptions::default())
            .map_err(|e| format!("zip resources/: {e}"))?;
    }
    for name in model.resource_files() {
        add_file(
            &mut zip,
            &format!("resources/{name}"),
            &read(&resources.join(name))?,
        )?;
    }
    add_file(
        &mut zip,
        "documentation/index.html",
        model.documentation(fmi).as_bytes(),
    )?;
    zip.finish().map_err(|e| format!("zip: {e}"))?;
    Ok(out)
}

/// The FMU of `model` for FMI version `fmi` under the output directory.
pub fn fmu_path(out_dir: &Path, model: &dyn Exported, fmi: Fmi) -> PathBuf {
    let dir = model.group().dir(out_dir);
    let dir = match fmi {
        Fmi::V2 => dir,
        Fmi::V3 => dir.join("3.0"),
    };
    dir.join(format!("{}.fmu", model.identifier()))
}

/// Build everything as `opts` says: every registered model's binaries and FMUs, the checked-in
/// generated files, the rig's SSP and the C header.
/// The SSPs the options ask for in `out_dir`, planned: the rig's sequence and characteristic
/// for the FMI 2.0 and the FMI 3.0 pair, and with `--vehicle` the shifter on that vehicle; the
/// robot's shifter a shifter file's, a plate's, or the default.
fn plan_ssps(opts: &Opts, out_dir: &Path) -> Result<Vec<ssp::Ssp>, String> {
    let mut shifter = shift_robot::model::Settings::default();
    if let Some(f) = &opts.ssp_shifter {
        shift_robot::fmus::shift_robot::shifter::Shifter::load(f)?.apply(&mut shifter)?;
    }
    if let Some(p) = &opts.ssp_profile {
        let abs = std::fs::canonicalize(p).map_err(|e| format!("{}: {e}", p.display()))?;
        shifter.detent_profile = abs.display().to_string();
        shifter.detent.profile_noise = opts.ssp_profile_noise;
    }
    // the shifter's detent, loaded once for every system; a user's shifter's warnings said at
    // the build, as the CLI says them (the FMU logs them again when the SSP runs)
    let profile = shifter.profile_path(&shift_robot::physics::default_resources_dir());
    let det = shift_robot::physics::load_detent(&profile, shifter.detent)?;
    if opts.ssp_shifter.is_some() || opts.ssp_profile.is_some() {
        for w in det.warnings() {
            eprintln!("fmu-build: warning: {}: {w}", profile.display());
        }
    }
    // each rig system planned once, for the FMI 2.0 pair, and placed beside the FMI 3.0 one
    let mut planned = [ssp::RigTest::Sequence, ssp::RigTest::Characteristic]
        .into_iter()
        .map(|test| ssp::rig(out_dir, &opts.ssp_shift_order, &shifter, &det, test))
        .collect::<Result<Vec<_>, _>>()?;
    let fmi3 = out_dir.join("3.0");
    let in_fmi3: Vec<ssp::Ssp> = planned.iter().map(|s| s.in_dir(&fmi3)).collect();
    planned.extend(in_fmi3);
    if let Some(v) = &opts.vehicle {
        planned.push(ssp::vehicle(
            out_dir,
            v,
            (&opts.vehicle_ax, &opts.vehicle_ay),
            &shifter,
            &det,
            &opts.vehicle_gear,
            opts.vehicle_stop_time,
        )?);
    }
    Ok(planned)
}

pub fn run(opts: &Opts) -> Result<(), String> {
    let root = workspace_root();
    let out_dir = if opts.out_dir.is_absolute() {
        opts.out_dir.clone()
    } else {
        root.join(&opts.out_dir)
    };
    // every SSP planned from the options before anything is built: a bad option is refused
    // with nothing built or written
    let planned = plan_ssps(opts, &out_dir)?;
    if opts.win64 {
        win64_available()?;
    }
    // the Linux binaries go through cargo-zigbuild where it can build (glibc 2.28, aarch64);
    // without it the host's binary is built and what was skipped is said
    let mut skipped = Vec::new();
    let linker = match zig_available() {
        Ok(()) => Linker::Zig,
        Err(why) => {
            skipped.push(format!(
                "the glibc {GLIBC} linux x86_64 binaries and the aarch64-linux ones: {why}"
            ));
            Linker::Host
        }
    };
    let mut platforms = vec![Platform::Linux64];
    if opts.win64 {
        platforms.push(Platform::Win64);
    }
    if linker == Linker::Zig {
        if installed_targets()?
            .iter()
            .any(|t| t == "aarch64-unknown-linux-gnu")
        {
            platforms.push(Platform::Aarch64Linux);
        } else {
            skipped.push("the aarch64-linux binaries: the aarch64-unknown-linux-gnu target is not installed (rustup target add aarch64-unknown-linux-gnu)".into());
        }
    }
    let platforms = &platforms[..];
    let models = registry::models();
    let update = opts.update_model_description;
    for m in &models {
        for (fmi, rel) in [(Fmi::V2, ""), (Fmi::V3, "3.0/")] {
            let path = format!(
                "modelDescription/{}/{rel}modelDescription.xml",
                m.identifier()
            );
            keep_generated(&root, &path, &m.model_description(fmi), update)?;
        }
    }
    keep_generated(&root, "docs/variables.md", &variables_markdown(), update)?;
    let mut written = Vec::new();
    for m in &models {
        if !opts.no_build {
            for &p in platforms {
                cargo_build(&root, m.as_ref(), p, linker)?;
            }
        }
        for fmi in [Fmi::V2, Fmi::V3] {
            let path = fmu_path(&out_dir, m.as_ref(), fmi);
            let dir = path.parent().expect("has parent");
            written.push(package(&root, m.as_ref(), dir, platforms, fmi)?);
        }
    }
    let mut ssps = Vec::new();
    for planned in &planned {
        let p = planned.write()?;
        ssps.push(p.strip_prefix(&out_dir).unwrap_or(p).display().to_string());
    }
    let cross = write_cross_check(&root, &out_dir, &models)?;
    let header = out_dir.join("fmi2_exports.h");
    generate_header(&root, &header)?;
    let names: Vec<String> = written
        .iter()
        .map(|p| p.strip_prefix(&out_dir).unwrap_or(p).display().to_string())
        .collect();
    let bins: Vec<&str> = platforms.iter().map(|p| p.tuple()).collect();
    eprintln!(
        "wrote in {}: {} ({} binaries), {} and {}",
        out_dir.display(),
        names.join(", "),
        bins.join(", "),
        ssps.join(", "),
        header.display()
    );
    eprintln!("wrote the cross-check files in {}", cross.display());
    for s in &skipped {
        eprintln!("skipped {s}");
    }
    Ok(())
}

/// The cross-check files of every model, version and interface under `<target>/cross-check`
/// (or `<out>/cross-check` for another output directory), each directory with its FMU.
fn write_cross_check(
    root: &Path,
    out_dir: &Path,
    models: &[Box<dyn Exported>],
) -> Result<PathBuf, String> {
    // next to target/fmu as target/cross-check; under any other output directory, inside it
    let dir = if out_dir == target_dir(root).join("fmu") {
        target_dir(root).join("cross-check")
    } else {
        out_dir.join("cross-check")
    };
    let write = |p: PathBuf, text: &str| {
        std::fs::write(&p, text).map_err(|e| format!("{}: {e}", p.display()))
    };
    for m in models {
        let (reference, inputs, opt) = m.cross_check_reference(&root.join("resources"))?;
        let id = m.identifier();
        for fmi in [Fmi::V2, Fmi::V3] {
            let interfaces: &[&str] = if m.model_exchange() {
                &["cs", "me"]
            } else {
                &["cs"]
            };
            for iface in interfaces {
                let d = cross_check::model_dir(&dir, m.as_ref(), fmi, iface);
                std::fs::create_dir_all(&d).map_err(|e| format!("{}: {e}", d.display()))?;
                let fmu = fmu_path(out_dir, m.as_ref(), fmi);
                std::fs::copy(&fmu, d.join(format!("{id}.fmu")))
                    .map_err(|e| format!("{}: {e}", fmu.display()))?;
                write(d.join(format!("{id}_ref.csv")), &reference)?;
                write(d.join(format!("{id}_ref.opt")), &opt)?;
                if let Some(i) = &inputs {
                    write(d.join(format!("{id}_in.csv")), i)?;
                }
                write(
                    d.join("ReadMe.md"),
                    &cross_check::readme(m.as_ref(), fmi, iface, inputs.is_some()),
                )?;
            }
        }
    }
    Ok(dir)
}
