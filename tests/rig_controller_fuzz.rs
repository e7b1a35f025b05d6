//! A seeded, bounded fuzz of RigController through both C shells: random parameter values from
//! inside and far outside their ranges (zero, negative, NaN, infinities, 1e300, the smallest
//! subnormal, pi, 3.5 rad), random shift orders, then initialization and a run against random
//! sensor readings. No call may return Fatal; a value the controller cannot run on its own is
//! refused with an Error at the call that set it, and values out of their relation (the crests
//! out of order, an overtravel wider than a gap between them) on entering initialization, where
//! they are first used together; either leaves the instance usable, and every value it accepts
//! on its own initializes, with the relations mended, and runs with finite outputs.

mod common;
mod common3;

use common::{model, Lib, Rng, ERROR, OK, WARNING};
use shift_robot::fmus::rig_controller::RigControllerFmu;
use std::sync::Mutex;

const PARAMS: [&str; 13] = [
    "H",
    "crest_PR",
    "crest_RN",
    "crest_ND",
    "crest_DS",
    "slider_speed",
    "slider_accel",
    "overtravel",
    "release_torque",
    "rest_speed",
    "hold_time",
    "dwell",
    "timeout",
];
const ORDERS: [&str; 8] = ["PRNDS", "NDS", "", "PX", "SD", "P", "R,N", "DS"];
const FATAL: i32 = 4;

/// A value for parameter `name` whose default is `d`: near it, scaled, or a special value.
fn value(rng: &mut Rng, d: f64) -> f64 {
    match rng.below(14) {
        0 => f64::NAN,
        1 => f64::INFINITY,
        2 => -1.0,
        3 => 0.0,
        4 => 1e300,
        5 => 5e-324,
        6 => 1e-300,
        7 => std::f64::consts::PI,
        8 => 3.5,
        9 => 100.0,
        _ => d * (0.5 + rng.below(1000) as f64 / 1000.0),
    }
}

/// The sensors: a lever falling from P, a torque that resists and then assists, now and then
/// a value no sensor gives.
fn sensors(rng: &mut Rng, t: f64) -> [f64; 3] {
    let mut s = [
        (94.0 - 8.0 * t).to_radians(),
        std::f64::consts::PI,
        if t % 1.0 < 0.4 { -2.0 } else { 0.5 },
    ];
    if rng.below(200) == 0 {
        s[rng.below(3)] = [f64::NAN, 1e300, -f64::INFINITY][rng.below(3)];
    }
    s
}

/// The parameters bound to each other: the crests and `overtravel`.
fn related(name: &str) -> bool {
    name.starts_with("crest_") || name == "overtravel"
}

/// The parameters' start values, from the table.
fn defaults() -> Vec<f64> {
    use shift_robot::fmu::schema::{by_name, Kind};
    use shift_robot::fmu::FmuModel;
    PARAMS
        .iter()
        .map(
            |p| match by_name(RigControllerFmu::VARIABLES, p).unwrap().kind {
                Kind::RealSetting { get, .. } => get(&Default::default()),
                _ => unreachable!("{p} is a Real parameter"),
            },
        )
        .collect()
}

#[test]
fn fmi2_rig_controller_never_returns_fatal_and_refuses_what_it_cannot_run_where_first_known() {
    let lib = Lib::of(model::<RigControllerFmu>());
    let d = defaults();
    let mut rng = Rng(0x71c0_2000_0000_0001);
    let (mut refused, mut out_of_relation, mut ran) = (0, 0, 0);
    for round in 0..300 {
        // a NULL resource location: the controller reads no resources
        let (fmu, log) = lib.instantiate_with("fuzz", 1, &lib.model.guid.clone(), None, true);
        let fmu = fmu.expect("RigController instantiates without a resource location");
        for _ in 0..rng.below(4) {
            let k = rng.below(PARAMS.len());
            let v = value(&mut rng, d[k]);
            let s = fmu.set_real(PARAMS[k], v);
            assert!(
                s == OK || s == ERROR,
                "round {round}: {} = {v}: status {s}",
                PARAMS[k]
            );
            if s == ERROR {
                refused += 1;
                let last = log.messages.lock().unwrap().last().cloned().unwrap();
                assert!(last.2.starts_with("fmi2SetReal: "), "{last:?}");
            }
        }
        if rng.below(4) == 0 {
            let o = ORDERS[rng.below(ORDERS.len())];
            let s = fmu.set_string("shift_order", o);
            assert!(s == OK || s == ERROR, "shift_order = {o:?}: status {s}");
        }
        // whatever was accepted initializes, or is refused for a relation on entering
        // initialization and then initializes with the related parameters at their defaults
        assert_eq!(fmu.setup(0.0), OK);
        let s = fmu.enter_init();
        assert!(s == OK || s == ERROR, "round {round}: status {s}");
        if s == ERROR {
            out_of_relation += 1;
            let last = log.messages.lock().unwrap().last().cloned().unwrap();
            assert!(
                last.2.starts_with("fmi2EnterInitializationMode: ")
                    && (last.2.contains("crest") || last.2.contains("overtravel")),
                "round {round}: {last:?}"
            );
            for (k, name) in PARAMS.iter().enumerate().filter(|(_, n)| related(n)) {
                assert_eq!(fmu.set_real(name, d[k]), OK, "{name}");
            }
            assert_eq!(
                fmu.enter_init(),
                OK,
                "round {round}: {:?}",
                log.messages.lock().unwrap()
            );
        }
        assert_eq!(
            fmu.exit_init(),
            OK,
            "round {round}: {:?}",
            log.messages.lock().unwrap()
        );
        let inputs = ["phi1", "joint_angle", "robot_torque"];
        for k in 0..1500 {
            let t = k as f64 * 2e-3;
            for (name, v) in inputs.iter().zip(sensors(&mut rng, t)) {
                let s = fmu.set_real(name, v);
                assert!(
                    s == OK || (s == ERROR && !v.is_finite()) || (s == ERROR && v.abs() > 1e10),
                    "{name} = {v}: {s}"
                );
            }
            let s = fmu.do_step(t, 2e-3);
            assert_ne!(
                s,
                FATAL,
                "round {round}, t = {t}: {:?}",
                log.messages.lock().unwrap()
            );
            // a fault of the sequence (a timeout, a push that never turns) is a warning
            assert!(
                s == OK || s == WARNING,
                "round {round}, t = {t}: {:?}",
                log.messages.lock().unwrap()
            );
        }
        for name in ["x", "y", "effort"] {
            assert!(fmu.real(name).is_finite(), "{name}");
        }
        ran += 1;
    }
    assert!(
        refused > 50 && out_of_relation > 20 && ran == 300,
        "{refused} refusals at the set and {out_of_relation} at initialization in {ran} runs"
    );
}

#[test]
fn fmi3_rig_controller_never_returns_fatal_and_refuses_what_it_cannot_run_where_first_known() {
    let fmi = common3::Fmi3::of::<RigControllerFmu>();
    let d = defaults();
    let mut rng = Rng(0x71c0_3000_0000_0001);
    let (mut refused, mut out_of_relation) = (0, 0);
    for round in 0..300 {
        let log = Mutex::new(Vec::new());
        let i = fmi.cs(&log, false, false);
        for _ in 0..rng.below(4) {
            let k = rng.below(PARAMS.len());
            let v = value(&mut rng, d[k]);
            let s = fmi.set_f64(i, PARAMS[k], v);
            assert!(
                s == OK || s == ERROR,
                "round {round}: {} = {v}: status {s}",
                PARAMS[k]
            );
            if s == ERROR {
                refused += 1;
                let last = log.lock().unwrap().last().cloned().unwrap();
                assert!(last.1.starts_with("fmi3SetFloat64: "), "{last:?}");
            }
        }
        let s = fmi.enter_init(i);
        assert!(s == OK || s == ERROR, "round {round}: status {s}");
        if s == ERROR {
            out_of_relation += 1;
            let last = log.lock().unwrap().last().cloned().unwrap();
            assert!(
                last.1.starts_with("fmi3EnterInitializationMode: ")
                    && (last.1.contains("crest") || last.1.contains("overtravel")),
                "round {round}: {last:?}"
            );
            for (k, name) in PARAMS.iter().enumerate().filter(|(_, n)| related(n)) {
                assert_eq!(fmi.set_f64(i, name, d[k]), OK, "{name}");
            }
            assert_eq!(
                fmi.enter_init(i),
                OK,
                "round {round}: {:?}",
                log.lock().unwrap()
            );
        }
        assert_eq!(fmi.call("fmi3ExitInitializationMode", i), OK);
        for k in 0..1500 {
            let t = k as f64 * 2e-3;
            for (name, v) in ["phi1", "joint_angle", "robot_torque"]
                .iter()
                .zip(sensors(&mut rng, t))
            {
                let s = fmi.set_f64(i, name, v);
                assert!(s == OK || s == ERROR, "{name} = {v}: {s}");
            }
            let (s, ..) = fmi.step(i, t, 2e-3);
            assert!(
                s == OK || s == 1,
                "round {round}, t = {t}: {:?}",
                log.lock().unwrap()
            );
        }
        for name in ["x", "y", "effort"] {
            assert!(fmi.f64(i, fmi.vr(name)).is_finite(), "{name}");
        }
        fmi.free(i);
    }
    assert!(
        refused > 50 && out_of_relation > 20,
        "{refused} refusals at the set and {out_of_relation} at initialization"
    );
}
