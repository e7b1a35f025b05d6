//! Writes the export of the model fmu-build asks for: `FMU_MODEL` holds the Rust path of a type
//! implementing `shift_robot::fmu::FmuModel` (from fmu-build's registry). Without it (a plain
//! workspace build) the library exports nothing.

use std::path::PathBuf;

fn main() {
    println!("cargo:rerun-if-env-changed=FMU_MODEL");
    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));
    let code = match std::env::var("FMU_MODEL") {
        Ok(path) if !path.is_empty() => {
            let is_path = path.split("::").all(|seg| {
                !seg.is_empty() && seg.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
            });
            if !is_path {
                panic!("FMU_MODEL = `{path}` is not a Rust type path");
            }
            format!("shift_robot::export_fmi2!({path});\nshift_robot::export_fmi3!({path});\n")
        }
        _ => String::new(),
    };
    std::fs::write(out.join("export.rs"), code).expect("write export.rs");
}
