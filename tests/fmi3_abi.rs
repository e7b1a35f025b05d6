//! The FMI 3.0 C ABI of ShiftRobot's binary, driven as an importer would (libloading, the
//! shared harness in `common3`): early return and event mode stop at the impacts the native
//! solver finds, a state taken in Co-Simulation Event Mode restores into a fresh instance, time
//! and the event indicators are variables, and bad calls are refused with FMI 3.0 messages.
#![allow(non_snake_case, unsafe_code)]

mod common;
mod common3;

use common3::*;
use shift_robot::model::scenario::Process;
use shift_robot::model::{Settings, ShiftRobot};
use shift_robot::physics::default_resources_dir;
use std::ffi::CString;
use std::sync::Mutex;

/// The limit block at 72.5 deg lever angle in ND: the lever hits it twice (a secondary collision).
fn block_joint_angle() -> f64 {
    let cfg = shift_robot::model::Config::default();
    let phi0 = Process::ND.phi0();
    shift_robot::model::scenario::joint_angle_for_lever(&cfg, phi0, 72.5f64.to_radians())
}

/// The native solver's impact times in ND: the events after which an impact count rose.
fn native_impacts(t_end: f64) -> Vec<f64> {
    let mut s = Settings::default();
    s.config.phi0 = Process::ND.phi0();
    s.config.limit_block_enabled = true;
    s.config.limit_block_joint_angle = block_joint_angle();
    let mut m = s.build(&default_resources_dir()).unwrap();
    let mut out = Vec::new();
    let hits = |m: &ShiftRobot| m.state().lock_hits + m.state().limit_hits;
    loop {
        let before = hits(&m);
        match m.advance_to_event(t_end).unwrap() {
            Some(t) if hits(&m) > before => out.push(t),
            Some(_) => {}
            None => break,
        }
    }
    out
}

#[test]
fn early_return_and_event_mode_stop_the_steps_at_the_impacts_the_native_solver_finds() {
    let want = native_impacts(1.0);
    assert!(
        want.len() >= 2,
        "the lever hits the block more than once: {want:?}"
    );
    let fmi = Fmi3::new();
    let log = Mutex::new(Vec::new());
    let i = fmi.cs(&log, true, true);
    assert_eq!(fmi.set_bool(i, "limit_block_enabled", true), OK);
    assert_eq!(
        fmi.set_f64(i, "limit_block_joint_angle", block_joint_angle()),
        OK
    );
    init(&fmi, i, Process::ND.phi0());
    fmi.serve_event(i); // with event mode used, initialization ends in event mode
    let (mut t, mut got, mut hits) = (0.0, Vec::new(), 0);
    while t < 1.0 - 1e-12 {
        let (s, ev, early, last) = fmi.step(i, t, 0.1f64.min(1.0 - t));
        assert_eq!(s, OK);
        if early {
            assert!(last < t + 0.1 && last > t, "early return inside the step");
            assert!(ev, "with event mode used, the FMU asks for it at the event");
            let now = fmi.i32(i, fmi.vr("lock_hits")) + fmi.i32(i, fmi.vr("limit_hits"));
            if now > hits {
                got.push(last);
                hits = now;
            }
            assert_eq!(fmi.call("fmi3EnterEventMode", i), OK);
            // at the event, time is the event's
            assert_eq!(fmi.f64(i, 0), last);
            fmi.serve_event(i);
        }
        t = last;
    }
    assert_eq!(got.len(), want.len(), "{got:?} against {want:?}");
    for (g, w) in got.iter().zip(&want) {
        assert!((g - w).abs() < 1e-9, "impact at {g} against the native {w}");
    }
    fmi.free(i);
}

#[test]
fn without_early_return_the_steps_end_on_the_grid_as_in_fmi2() {
    let fmi = Fmi3::new();
    let log = Mutex::new(Vec::new());
    let i = fmi.cs(&log, false, false);
    init(&fmi, i, Process::ND.phi0());
    let mut t = 0.0;
    for _ in 0..10 {
        let (s, ev, early, last) = fmi.step(i, t, 0.1);
        assert_eq!((s, ev, early), (OK, false, false));
        assert_eq!(last, t + 0.1);
        t = last;
    }
    // event mode was not chosen: it is refused
    assert_eq!(fmi.call("fmi3EnterEventMode", i), ERROR);
    assert!(log
        .lock()
        .unwrap()
        .last()
        .unwrap()
        .1
        .contains("eventModeUsed = false"));
    fmi.free(i);
}

#[test]
fn bad_calls_are_refused_in_fmi3_words_and_the_instance_stays_usable() {
    let fmi = Fmi3::new();
    let log = Mutex::new(Vec::new());
    let bad = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    assert!(fmi.cs_with(&log, &bad, false, false).is_null());
    assert!(
        log.lock().unwrap()[0].1.contains("instantiationToken"),
        "{:?}",
        log.lock().unwrap()
    );
    let i = fmi.cs(&log, false, false);
    assert_eq!(fmi.step(i, 0.0, 0.1).0, ERROR);
    init(&fmi, i, Process::RN.phi0());
    let get: GetF64 = fmi.lib.sym("fmi3GetFloat64");
    let vrs = [fmi.vr("phi1"), fmi.vr("phi1_dot")];
    let mut out = [0.0; 2];
    // SAFETY: a live instance; the value array holds 2 elements, 1 is declared
    assert_eq!(
        unsafe { get(i, vrs.as_ptr(), 2, out.as_mut_ptr(), 1) },
        ERROR
    );
    let get8: GetI8 = fmi.lib.sym("fmi3GetInt8");
    let mut b = 0i8;
    // SAFETY: a live instance and arrays of one element.
    assert_eq!(unsafe { get8(i, &vrs[0], 1, &mut b, 1) }, ERROR);
    // SAFETY: no value references: nothing to refuse.
    assert_eq!(
        unsafe { get8(i, std::ptr::null(), 0, std::ptr::null_mut(), 0) },
        OK
    );
    let texts: Vec<String> = log.lock().unwrap().iter().map(|m| m.1.clone()).collect();
    assert!(
        texts.iter().any(|t| t
            .contains("fmi3DoStep: illegal call sequence: not allowed in state `instantiated`")),
        "{texts:?}"
    );
    assert!(texts.iter().any(|t| t.contains("nValues = 1")), "{texts:?}");
    assert!(texts.iter().any(|t| t.contains("fmi3GetInt8")), "{texts:?}");
    assert!(
        texts.iter().all(|t| !t.contains("fmi2")),
        "FMI 2.0 names leaked: {texts:?}"
    );
    // still usable
    for k in 0..10 {
        assert_eq!(fmi.step(i, k as f64 * 0.1, 0.1).0, OK);
    }
    assert_eq!(fmi.i32(i, fmi.vr("gear")), 2);
    fmi.free(i);
}

#[test]
fn model_exchange_event_indicators_are_float64_variables_too() {
    let fmi = Fmi3::new();
    let log = Mutex::new(Vec::new());
    let i = fmi.me(&log);
    init(&fmi, i, Process::ND.phi0());
    let ind: Array = fmi.lib.sym("fmi3GetEventIndicators");
    let mut z = [0.0; shift_robot::model::EVENT_INDICATORS];
    // SAFETY: a live instance and a writable array of the declared length.
    assert_eq!(unsafe { ind(i, z.as_mut_ptr(), z.len()) }, OK);
    for (k, zk) in z.iter().enumerate() {
        let v = fmi.f64(i, shift_robot::fmi3::xml::EVENT_INDICATOR_VR + k as u32);
        assert_eq!(v, *zk, "event_indicator_{}", k + 1);
    }
    assert_eq!(fmi.f64(i, 0), 0.0, "time");
    fmi.free(i);
}

/// Set the start angle and initialize.
fn init(fmi: &Fmi3, i: Inst, phi0: f64) {
    assert_eq!(fmi.set_f64(i, "phi0", phi0), OK);
    fmi.init(i);
}

/// Step at 1 ms (serving every event) from `t` to `t_end`.
fn run_to(fmi: &Fmi3, i: Inst, mut t: f64, t_end: f64) {
    while t < t_end - 1e-12 {
        let (s, ev, early, last) = fmi.step(i, t, 1e-3f64.min(t_end - t));
        assert_eq!(s, OK);
        if early && ev {
            assert_eq!(fmi.call("fmi3EnterEventMode", i), OK);
            fmi.serve_event(i);
        }
        t = last;
    }
}

#[test]
fn a_state_taken_in_co_simulation_event_mode_restores_into_a_fresh_instance_and_both_end_alike() {
    let fmi = Fmi3::new();
    let log = Mutex::new(Vec::new());
    let a = fmi.cs(&log, true, true);
    init(&fmi, a, Process::ND.phi0());
    fmi.serve_event(a);
    // step to the first early return of ND, and enter Event Mode there
    let mut t = 0.0;
    loop {
        let (s, ev, early, last) = fmi.step(a, t, 1e-3);
        assert_eq!(s, OK);
        t = last;
        if early {
            assert!(ev);
            break;
        }
        assert!(t < 2.0, "ND has an event");
    }
    assert_eq!(fmi.call("fmi3EnterEventMode", a), OK);
    let bytes = fmi.serialize(a);
    let log_b = Mutex::new(Vec::new());
    let b = fmi.cs(&log_b, true, true);
    assert_eq!(
        fmi.restore(b, &bytes),
        (OK, OK),
        "{:?}",
        log_b.lock().unwrap()
    );
    // the restored instance is in Event Mode at the event's time, as the original
    assert_eq!(fmi.f64(b, 0), t);
    for i in [a, b] {
        fmi.serve_event(i);
        run_to(&fmi, i, t, 2.0);
    }
    let (gear, phi1) = (fmi.vr("gear"), fmi.vr("phi1"));
    assert_eq!(fmi.i32(a, gear), 4, "ND skips into S without the block");
    assert_eq!(fmi.i32(b, gear), 4);
    assert_eq!(fmi.f64(a, phi1).to_bits(), fmi.f64(b, phi1).to_bits());
    fmi.free(a);
    fmi.free(b);
}

/// A process through a fresh FMI 3.0 Co-Simulation instance, at 1 ms to 0.8 s: its lever angle
/// at the end.
fn phi1_after(fmi: &Fmi3, phi0: f64, robot_attached: bool) -> f64 {
    let log = Mutex::new(Vec::new());
    let i = fmi.cs(&log, false, false);
    assert_eq!(fmi.set_bool(i, "robot_attached", robot_attached), OK);
    init(fmi, i, phi0);
    run_to(fmi, i, 0.0, 0.8);
    let phi1 = fmi.f64(i, fmi.vr("phi1"));
    fmi.free(i);
    phi1
}

#[test]
fn two_fmi3_instances_in_two_threads_are_independent() {
    let fmi = &Fmi3::new();
    let runs = [(Process::ND.phi0(), true), (Process::PR.phi0(), false)];
    let alone = runs.map(|(phi0, robot)| phi1_after(fmi, phi0, robot));
    let together = std::thread::scope(|s| {
        let threads = runs.map(|(phi0, robot)| s.spawn(move || phi1_after(fmi, phi0, robot)));
        threads.map(|t| t.join().unwrap())
    });
    assert_eq!(together.map(f64::to_bits), alone.map(f64::to_bits));
    assert_ne!(alone[0], alone[1], "two different processes");
}
