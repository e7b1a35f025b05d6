//! `cargo run --release -p fmu-build`: builds the cdylib and writes `ShiftRobot.fmu` with the
//! generated `modelDescription.xml`, `binaries/<platform>/`, `resources/` and a generated
//! `documentation/index.html`; `--win64` adds a Windows binary.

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
