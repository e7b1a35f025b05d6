//! The FMI 3.0 ShiftRobot.fmu loaded and run by the third-party Rust importer `fmi` (rust-fmi,
//! feature `fmi3`): Co-Simulation gives the paper's outcomes, and with early return the steps
//! stop inside the communication interval. Value references come from the importer's parse.

use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::{CoSimulation, Common, Fmi3Model, GetSet};
use fmi::traits::FmiImport;
use std::collections::HashMap;
use std::path::PathBuf;

const DEG: f64 = std::f64::consts::PI / 180.0;

fn import() -> (Fmi3Import, HashMap<String, u32>) {
    let p = PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../target/fmu/3.0/ShiftRobot.fmu"
    ));
    assert!(
        p.exists(),
        "{} is missing: run `cargo run --release -p fmu-build` first",
        p.display()
    );
    let imp: Fmi3Import = fmi::import::from_path(p).expect("rust-fmi imports the FMI 3.0 FMU");
    let vrs = imp
        .model_description()
        .model_variables
        .iter_abstract()
        .map(|v| (v.name().to_string(), v.value_reference()))
        .collect();
    (imp, vrs)
}

#[test]
fn rust_fmi_runs_the_fmi3_co_simulation_to_the_paper_outcomes() {
    let (imp, vr) = import();
    for (phi0, gear, skip) in [
        (90.0, 1, false),
        (82.0, 2, false),
        (76.3, 4, true),
        (70.4, 4, false),
    ] {
        let mut cs = imp
            .instantiate_cs("rust-fmi", false, false, false, false, &[])
            .expect("instantiate");
        cs.set_float64(&[vr["phi0"]], &[phi0 * DEG]).unwrap();
        cs.enter_initialization_mode(None, 0.0, None).unwrap();
        cs.exit_initialization_mode().unwrap();
        let (mut ev, mut term, mut early, mut last) = (false, false, false, 0.0);
        for k in 0..150 {
            cs.do_step(
                k as f64 * 0.01,
                0.01,
                true,
                &mut ev,
                &mut term,
                &mut early,
                &mut last,
            )
            .unwrap();
            assert!(!term && !early);
        }
        let mut g = [0];
        cs.get_int32(&[vr["gear"]], &mut g).unwrap();
        let mut b = [false];
        cs.get_boolean(&[vr["gear_skip"]], &mut b).unwrap();
        assert_eq!((g[0], b[0]), (gear, skip), "phi0 = {phi0}");
    }
}

#[test]
fn rust_fmi_sees_early_returns_at_the_events_inside_the_steps() {
    let (imp, vr) = import();
    let mut cs = imp
        .instantiate_cs("rust-fmi-early", false, false, false, true, &[])
        .expect("instantiate");
    cs.set_float64(&[vr["phi0"]], &[76.3 * DEG]).unwrap();
    cs.enter_initialization_mode(None, 0.0, None).unwrap();
    cs.exit_initialization_mode().unwrap();
    let (mut ev, mut term, mut early, mut last) = (false, false, false, 0.0);
    let (mut t, mut returns) = (0.0, 0);
    while t < 1.0 - 1e-12 {
        cs.do_step(t, 0.1, true, &mut ev, &mut term, &mut early, &mut last)
            .unwrap();
        if early {
            assert!(last > t && last < t + 0.1);
            returns += 1;
        }
        t = last;
    }
    assert!(returns >= 4, "{returns} early returns");
    let mut settled = [false];
    cs.get_boolean(&[vr["settled"]], &mut settled).unwrap();
    assert!(settled[0]);
}
