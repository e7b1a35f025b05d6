//! The exported C ABI from C: the cbindgen header compiles, links against the cdylib and runs.

use std::path::PathBuf;
use std::process::Command;

#[test]
fn c_program_compiled_against_the_generated_header_runs_the_nd_gear_skip() {
    let root = fmu_build::workspace_root();
    let dir = std::env::temp_dir().join(format!("shift_robot_c_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let header = dir.join("fmi2_exports.h");
    fmu_build::generate_header(&root, &header).unwrap();
    // the library the workspace's tests were built with
    let exe = std::env::current_exe().unwrap();
    let deps: PathBuf = exe.parent().unwrap().to_path_buf();
    let lib_dir = [deps.clone(), deps.parent().unwrap().to_path_buf()]
        .into_iter()
        .find(|d| d.join("libshift_robot_fmu.so").exists())
        .expect("libshift_robot_fmu.so next to the test binary (built with the workspace)");
    let bin = dir.join("smoke");
    let cc = Command::new("cc")
        .args(["-std=c99", "-Wall", "-Wextra", "-Werror", "-o"])
        .arg(&bin)
        .arg(root.join("fmu-build/tests/c/smoke.c"))
        .arg(format!("-I{}", dir.display()))
        .arg(format!("-L{}", lib_dir.display()))
        .arg("-lshift_robot_fmu")
        .arg(format!("-Wl,-rpath,{}", lib_dir.display()))
        .output()
        .expect("cc");
    assert!(
        cc.status.success(),
        "{}",
        String::from_utf8_lossy(&cc.stderr)
    );
    let guid = shift_robot::fmi2::xml::guid::<shift_robot::model::ShiftRobot>();
    let uri = format!("file://{}/resources", root.display());
    let run = Command::new(&bin).arg(&guid).arg(&uri).output().unwrap();
    let out = String::from_utf8_lossy(&run.stdout);
    assert!(run.status.success(), "exit {:?}: {out}", run.status.code());
    assert!(out.contains("gear = 4, gear_skip = 1"), "{out}");
    assert!(
        out.contains("does not match the FMU's time"),
        "the error reached the C logger: {out}"
    );
}

#[test]
fn generated_documentation_lists_every_variable() {
    let html = fmu_build::documentation::<shift_robot::model::ShiftRobot>();
    for v in shift_robot::fmus::shift_robot::variables::VARIABLES {
        assert!(
            html.contains(&format!("<code>{}</code>", v.name)),
            "{}",
            v.name
        );
    }
}

#[test]
fn checked_in_generated_files_are_current() {
    use shift_robot::fmi2::xml::model_description;
    let root = fmu_build::workspace_root();
    let read = |rel: &str| std::fs::read_to_string(root.join(rel)).unwrap();
    let stale = "is stale: run `cargo run --release -p fmu-build -- --update-model-description`";
    assert!(
        read("modelDescription/RigController/modelDescription.xml")
            == model_description::<shift_robot::fmus::rig_controller::RigControllerFmu>(),
        "modelDescription/RigController/modelDescription.xml {stale}"
    );
    assert!(
        read("docs/variables.md") == fmu_build::variables_markdown(),
        "docs/variables.md {stale}"
    );
}
