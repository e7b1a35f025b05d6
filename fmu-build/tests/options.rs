//! fmu-build's options as a user gives them: a bad option of the SSPs is refused with a message
//! before anything is built or written.

#[path = "../../tests/scratch/mod.rs"]
mod scratch;
use scratch::scratch;
use std::process::Command;

#[test]
fn a_bad_ssp_option_is_refused_before_anything_is_built_or_written() {
    let root = fmu_build::workspace_root();
    let plate = root.join("resources/detent_profile.csv");
    let plate = plate.to_str().unwrap();
    let dir = scratch("options");
    let bad_shifter = dir.join("bad_shifter.toml");
    std::fs::write(&bad_shifter, "detent_k = -5.0\n").unwrap();
    let out = dir.join("out");
    for (args, says) in [
        (vec!["--ssp-shift-order", "PX"], "`X` is not a gear"),
        (
            vec!["--ssp-profile", plate, "--ssp-profile-noise", "-1"],
            "profile_noise = -1 is invalid",
        ),
        (
            vec!["--ssp-shifter", bad_shifter.to_str().unwrap()],
            "detent_k",
        ),
        (
            vec!["--vehicle", "no_such_car.fmu", "--vehicle-stop-time", "-2"],
            "--vehicle-stop-time -2 must be a positive time",
        ),
        (vec!["--vehicle", "no_such_car.fmu"], "no_such_car.fmu"),
    ] {
        // --no-build: a refusal that came after the packaging would find the FMUs written
        let run = Command::new(env!("CARGO_BIN_EXE_fmu-build"))
            .arg("--no-build")
            .arg("--out-dir")
            .arg(&out)
            .args(&args)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&run.stderr);
        assert!(!run.status.success(), "{args:?} must fail");
        assert!(err.contains(says), "{args:?}: says {says:?}: {err}");
        assert!(
            !out.exists(),
            "{args:?}: nothing is written before the refusal"
        );
    }
}
