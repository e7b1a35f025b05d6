//! The exported C ABI from C: the cbindgen header compiles, links against the cdylib and runs.

use std::path::PathBuf;
use std::process::Command;

/// Compile `fmu-build/tests/c/<name>.c` against the generated header, linked to the robot's
/// cdylib the workspace's tests were built with; the binary's path.
fn compile(name: &str) -> PathBuf {
    let root = fmu_build::workspace_root();
    let dir = std::env::temp_dir().join(format!("shift_robot_c_{name}_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let header = dir.join("fmi2_exports.h");
    fmu_build::generate_header(&root, &header).unwrap();
    let exe = std::env::current_exe().unwrap();
    let deps: PathBuf = exe.parent().unwrap().to_path_buf();
    let lib_dir = [deps.clone(), deps.parent().unwrap().to_path_buf()]
        .into_iter()
        .find(|d| d.join("libshift_robot_fmu.so").exists())
        .expect("libshift_robot_fmu.so next to the test binary (built with the workspace)");
    let bin = dir.join(name);
    let cc = Command::new("cc")
        .args(["-std=c99", "-g", "-Wall", "-Wextra", "-Werror", "-o"])
        .arg(&bin)
        .arg(root.join(format!("fmu-build/tests/c/{name}.c")))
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
    bin
}

fn args() -> (String, String) {
    (
        shift_robot::fmi2::xml::guid::<shift_robot::model::ShiftRobot>(),
        format!("file://{}/resources", fmu_build::workspace_root().display()),
    )
}

#[test]
fn c_program_compiled_against_the_generated_header_runs_the_nd_gear_skip() {
    let bin = compile("smoke");
    let (guid, uri) = args();
    let run = Command::new(&bin).arg(&guid).arg(&uri).output().unwrap();
    let out = String::from_utf8_lossy(&run.stdout);
    assert!(run.status.success(), "exit {:?}: {out}", run.status.code());
    assert!(out.contains("gear = 4, gear_skip = 1"), "{out}");
    assert!(
        out.contains("does not match the FMU's time"),
        "the error reached the C logger: {out}"
    );
}

/// valgrind memcheck over 50 rounds of instantiate, run, FMU states (saved, serialized,
/// restored, one left to fmi2FreeInstance), free: no error and no byte lost. `scripts/test.sh`
/// installs valgrind.
#[test]
fn fifty_rounds_with_fmu_states_under_valgrind_have_no_error_and_lose_no_byte() {
    let bin = compile("states");
    let (guid, uri) = args();
    let run = Command::new("valgrind")
        .args([
            "--error-exitcode=99",
            "--leak-check=full",
            "--show-leak-kinds=definite,indirect,possible",
            "--errors-for-leak-kinds=definite,indirect,possible",
        ])
        .arg(&bin)
        .arg(&guid)
        .arg(&uri)
        .output()
        .expect("valgrind is installed (scripts/test.sh installs it: apt-get install valgrind)");
    let out = String::from_utf8_lossy(&run.stdout);
    let err = String::from_utf8_lossy(&run.stderr);
    assert!(
        run.status.success(),
        "exit {:?}: {out}\n{err}",
        run.status.code()
    );
    assert!(out.contains("50 rounds done"), "{out}");
    assert!(err.contains("ERROR SUMMARY: 0 errors"), "{err}");
    for lost in ["definitely lost", "indirectly lost", "possibly lost"] {
        assert!(
            !err.contains(lost) || err.contains(&format!("{lost}: 0 bytes")),
            "{lost}: {err}"
        );
    }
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
