//! The exported C ABI from C: the cbindgen header compiles, links against a model's binary (the
//! model is the harness's parameter) and runs.

#[path = "../../tests/scratch/mod.rs"]
mod scratch;
use scratch::scratch;
use std::path::PathBuf;
use std::process::Command;

/// Compile `fmu-build/tests/c/<name>.c` and the `extra` sources of that folder against the
/// generated header, with the compiler's `args` (a library to link, flags); the program's path.
fn build(name: &str, extra: &[&str], args: &[std::ffi::OsString]) -> PathBuf {
    let root = fmu_build::workspace_root();
    let dir = scratch(name);
    fmu_build::generate_header(&root, &dir.join("fmi2_exports.h")).unwrap();
    let bin = dir.join(name);
    let c = |f: &str| root.join(format!("fmu-build/tests/c/{f}.c"));
    let cc = Command::new("cc")
        .args([
            "-std=gnu99",
            "-g",
            "-O1",
            "-Wall",
            "-Wextra",
            "-Werror",
            "-o",
        ])
        .arg(&bin)
        .arg(c(name))
        .args(extra.iter().map(|f| c(f)))
        .arg(format!("-I{}", dir.display()))
        .args(args)
        .output()
        .expect("cc");
    assert!(
        cc.status.success(),
        "{}",
        String::from_utf8_lossy(&cc.stderr)
    );
    bin
}

/// The built binary of model `identifier` (fmu-build keeps it).
fn binary(identifier: &str) -> PathBuf {
    let lib = fmu_build::binary_path(
        &fmu_build::workspace_root(),
        identifier,
        fmu_build::Platform::Linux64,
    );
    assert!(
        lib.exists(),
        "{} is missing: cargo run --release -p fmu-build",
        lib.display()
    );
    lib
}

/// A program linked to the binary of model `identifier`.
fn compile(name: &str, identifier: &str) -> PathBuf {
    build(name, &[], &[binary(identifier).into()])
}

fn args() -> (String, String) {
    (
        shift_robot::fmi2::xml::guid::<shift_robot::model::ShiftRobot>(),
        format!("file://{}/resources", fmu_build::workspace_root().display()),
    )
}

#[test]
fn c_program_compiled_against_the_generated_header_runs_the_nd_gear_skip() {
    let bin = compile("smoke", "ShiftRobot");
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
    let bin = compile("states", "ShiftRobot");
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
    let html = fmu_build::documentation::<shift_robot::model::ShiftRobot>(fmu_build::Fmi::V2);
    for v in shift_robot::fmus::shift_robot::variables::VARIABLES {
        assert!(
            html.contains(&format!("<code>{}</code>", v.name)),
            "{}",
            v.name
        );
    }
}

#[test]
fn each_version_s_documentation_page_is_in_its_own_words() {
    use shift_robot::fmus::bouncing_ball::BouncingBall;
    let v2 = fmu_build::documentation::<BouncingBall>(fmu_build::Fmi::V2);
    let v3 = fmu_build::documentation::<BouncingBall>(fmu_build::Fmi::V3);
    assert!(v2.contains("FMI 2.0") && v2.contains(&shift_robot::fmi2::xml::guid::<BouncingBall>()));
    let token = shift_robot::fmi3::xml::instantiation_token::<BouncingBall>();
    assert!(v3.contains("FMI 3.0") && v3.contains("instantiation token") && v3.contains(&token));
    assert!(!v3.contains("FMI 2.0") && !v3.contains("GUID"), "{v3}");
}

#[test]
fn a_c_program_runs_bouncing_ball_without_resources_on_the_exact_bounces_and_replays_a_state() {
    use shift_robot::fmus::bouncing_ball::{exact_height, BouncingBall};
    let bin = compile("bouncing_ball", "BouncingBall");
    let guid = shift_robot::fmi2::xml::guid::<BouncingBall>();
    let run = Command::new(&bin).arg(&guid).arg("-").output().unwrap();
    let out = String::from_utf8_lossy(&run.stdout);
    assert!(run.status.success(), "exit {:?}: {out}", run.status.code());
    let rows: Vec<(u32, f64, f64)> = out
        .lines()
        .map(|l| {
            let w: Vec<&str> = l.split_whitespace().collect();
            (
                w[0].parse().unwrap(),
                w[1].parse().unwrap(),
                w[2].parse().unwrap(),
            )
        })
        .collect();
    assert_eq!(rows.len(), 600, "{out}");
    for (pass, t, h) in &rows {
        assert!(
            (h - exact_height(*t)).abs() < 1e-6,
            "pass {pass}, t = {t}: h = {h}, exact {}",
            exact_height(*t)
        );
    }
    // the run from the restored start state repeats the first bit for bit
    for (a, b) in rows[..300].iter().zip(&rows[300..]) {
        assert_eq!(a.2.to_bits(), b.2.to_bits(), "t = {}", a.1);
    }
}

#[test]
fn checked_in_generated_files_are_current() {
    let root = fmu_build::workspace_root();
    let read = |rel: &str| std::fs::read_to_string(root.join(rel)).unwrap_or_default();
    let stale = "is stale: run `cargo run --release -p fmu-build -- --update-model-description`";
    for m in fmu_build::registry::models() {
        for (fmi, rel) in [(fmu_build::Fmi::V2, ""), (fmu_build::Fmi::V3, "3.0/")] {
            let path = format!(
                "modelDescription/{}/{rel}modelDescription.xml",
                m.identifier()
            );
            assert!(read(&path) == m.model_description(fmi), "{path} {stale}");
        }
    }
    assert!(
        read("docs/variables.md") == fmu_build::variables_markdown(),
        "docs/variables.md {stale}"
    );
}

/// The step cycle of an importer (set inputs, step, get outputs) through model `M`'s
/// binary, loaded with dlopen by a C program with a malloc counter: the output line.
fn cycle<M: shift_robot::fmu::FmuModel>(uri: &str, mode: &str, vrs: &[u32]) -> String {
    // -rdynamic: the binary's calls to malloc resolve to the program's counter
    let flags: Vec<std::ffi::OsString> = ["-rdynamic", "-ldl", "-lm"].map(Into::into).to_vec();
    let bin = build("cycle", &["alloc_counter"], &flags);
    let lib = binary(M::MODEL_IDENTIFIER);
    let guid = shift_robot::fmi2::xml::guid::<M>();
    let run = Command::new(&bin)
        .arg(&lib)
        .arg(&guid)
        .arg(uri)
        .arg(mode)
        .args(vrs.iter().map(|v| v.to_string()))
        .output()
        .unwrap();
    let out = String::from_utf8_lossy(&run.stdout).into_owned();
    assert!(run.status.success(), "exit {:?}: {out}", run.status.code());
    assert!(
        !out.contains("instantiation: 0 allocations"),
        "the counter counts the library's allocations: {out}"
    );
    out
}

#[test]
fn the_step_cycle_through_the_c_abi_calls_malloc_not_once_for_either_fmu() {
    use shift_robot::fmu::schema::by_name;
    use shift_robot::fmu::FmuModel;
    use shift_robot::fmus::rig_controller::RigControllerFmu;
    use shift_robot::model::ShiftRobot;
    let robot = |n: &str| by_name(ShiftRobot::VARIABLES, n).unwrap().vr;
    let ctrl = |n: &str| by_name(RigControllerFmu::VARIABLES, n).unwrap().vr;
    let uri = format!("file://{}/resources", fmu_build::workspace_root().display());
    let names = [
        "phi0",
        "x",
        "y",
        "locked",
        "phi1",
        "joint_angle",
        "robot_torque",
        "gear",
        "settled",
    ];
    let vrs: Vec<u32> = names.iter().map(|n| robot(n)).collect();
    let out = cycle::<ShiftRobot>(&uri, "robot", &vrs);
    assert!(out.contains("robot: 0 allocations in 1500 cycles"), "{out}");
    let names = [
        "robot_torque",
        "phi1",
        "joint_angle",
        "x",
        "y",
        "stage",
        "locked",
    ];
    let vrs: Vec<u32> = names.iter().map(|n| ctrl(n)).collect();
    let out = cycle::<RigControllerFmu>("-", "controller", &vrs);
    assert!(
        out.contains("controller: 0 allocations in 600 cycles"),
        "{out}"
    );
    // the controller released the lever: the cycles went through the push and the passive run
    assert!(out.contains("final integer output 2"), "{out}");
}
