//! `cargo run --release -p fmu-build`: builds every FMU of the registry (FMI 2.0 and 3.0) with
//! its generated `modelDescription.xml`, `binaries/<platform>/`, `resources/` and generated
//! `documentation/index.html`, the rig's SSP and the C header; `--win64` adds Windows binaries.

use clap::Parser;

fn main() -> std::process::ExitCode {
    match fmu_build::run(&fmu_build::Opts::parse()) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("fmu-build: error: {e}");
            std::process::ExitCode::FAILURE
        }
    }
}
