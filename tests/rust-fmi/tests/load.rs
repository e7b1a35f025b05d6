//! ShiftRobot.fmu loaded and run by the third-party Rust importer `fmi` (rust-fmi), in both
//! interfaces. Value references come from the importer's own parse of modelDescription.xml.

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, ModelExchange};
use fmi::traits::FmiImport;
use fmi::EventFlags;
use std::collections::HashMap;
use std::path::PathBuf;

const DEG: f64 = std::f64::consts::PI / 180.0;

fn fmu_path() -> PathBuf {
    let p = PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../target/fmu/ShiftRobot.fmu"
    ));
    assert!(
        p.exists(),
        "{} is missing: run `cargo run --release -p fmu-build` first",
        p.display()
    );
    p
}

fn import() -> (Fmi2Import, HashMap<String, u32>) {
    let imp: Fmi2Import = fmi::import::from_path(fmu_path()).expect("rust-fmi imports the FMU");
    let vrs = imp
        .model_description()
        .model_variables
        .variables
        .iter()
        .map(|v| (v.name.clone(), v.value_reference))
        .collect();
    (imp, vrs)
}

#[test]
fn rust_fmi_co_simulation_reproduces_the_paper_outcomes_with_the_robot() {
    let (imp, vr) = import();
    assert_eq!(imp.model_description().model_name, "ShiftRobot");
    for (phi0, gear, skip) in [
        (90.0, 1, false),
        (82.0, 2, false),
        (76.3, 4, true),
        (70.4, 4, false),
    ] {
        let mut cs = imp
            .instantiate_cs("rust-fmi", false, false)
            .expect("instantiate");
        cs.setup_experiment(None, 0.0, None).unwrap();
        cs.set_real(&[vr["phi0"]], &[phi0 * DEG]).unwrap();
        cs.enter_initialization_mode().unwrap();
        cs.exit_initialization_mode().unwrap();
        for k in 0..1500 {
            cs.do_step(k as f64 * 1e-3, 1e-3, true).unwrap();
        }
        let mut g = [0];
        cs.get_integer(&[vr["gear"]], &mut g).unwrap();
        let mut b = [0, 0];
        cs.get_boolean(&[vr["settled"], vr["gear_skip"]], &mut b)
            .unwrap();
        assert_eq!(g[0], gear, "phi0 {phi0}");
        assert_eq!((b[0] != 0, b[1] != 0), (true, skip), "phi0 {phi0}");
        cs.terminate().unwrap();
    }
}

#[test]
fn rust_fmi_model_exchange_with_euler_steps_finds_the_nd_gear_skip() {
    let (imp, vr) = import();
    let mut me = imp
        .instantiate_me("rust-fmi-me", false, false)
        .expect("instantiate ME");
    me.setup_experiment(None, 0.0, None).unwrap();
    me.set_real(&[vr["phi0"]], &[76.3 * DEG]).unwrap();
    me.enter_initialization_mode().unwrap();
    me.exit_initialization_mode().unwrap();
    let mut flags = EventFlags::default();
    me.new_discrete_states(&mut flags).unwrap();
    me.enter_continuous_time_mode().unwrap();
    let (mut x, mut dx) = ([0.0; 3], [0.0; 3]);
    let (mut z0, mut z1) = ([0.0; 6], [0.0; 6]);
    me.get_continuous_states(&mut x).unwrap();
    me.get_event_indicators(&mut z0).unwrap();
    let h = 2e-6;
    let mut events = 0;
    for k in 0..400_000 {
        me.get_derivatives(&mut dx).unwrap();
        for i in 0..3 {
            x[i] += h * dx[i];
        }
        me.set_time((k + 1) as f64 * h).unwrap();
        me.set_continuous_states(&x).unwrap();
        me.get_event_indicators(&mut z1).unwrap();
        if z0.iter().zip(&z1).any(|(a, b)| *a > 0.0 && *b <= 0.0) {
            me.enter_event_mode().unwrap();
            me.new_discrete_states(&mut flags).unwrap();
            me.enter_continuous_time_mode().unwrap();
            me.get_continuous_states(&mut x).unwrap();
            me.get_event_indicators(&mut z1).unwrap();
            events += 1;
        }
        z0 = z1;
    }
    let mut g = [0];
    me.get_integer(&[vr["gear"]], &mut g).unwrap();
    let mut b = [0, 0];
    me.get_boolean(&[vr["settled"], vr["gear_skip"]], &mut b)
        .unwrap();
    assert!(events >= 3, "{events} events");
    assert_eq!(g[0], 4, "slides over D into S");
    assert_eq!((b[0] != 0, b[1] != 0), (true, true));
}
