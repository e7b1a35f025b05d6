//! The FMU's C ABI driven as an importer would (libloading): the paper's table through
//! fmi2DoStep, agreement with the native solver, FMU state, threads, and every error path.

mod common;
mod plates;
mod scratch;
use scratch::scratch;

use common::*;
use shift_robot::model::scenario::{self, Process};
use shift_robot::model::Config;
use shift_robot::physics::kinematics::x_for_lever_angle;
use shift_robot::physics::{default_resources_dir, load_detent, DetentParams, RobotParams, DEG};
use std::sync::Arc;

struct Run {
    phi1: Vec<f64>,
    gear: i32,
    target: i32,
    skip: bool,
    settled: bool,
    settle_time: f64,
    final_angle: f64,
    lock_hits: i32,
    limit_hits: i32,
}

/// Start locked at phi0 and step with `h` until `t_end` (default tolerances).
fn run_fmu(lib: &Lib, phi0: f64, robot: bool, limit_lever: Option<f64>, h: f64, t_end: f64) -> Run {
    run_fmu_tol(lib, phi0, robot, limit_lever, h, t_end, None)
}

/// As [`run_fmu`], with `(rel_tol, abs_tol)` set as parameters when given.
fn run_fmu_tol(
    lib: &Lib,
    phi0: f64,
    robot: bool,
    limit_lever: Option<f64>,
    h: f64,
    t_end: f64,
    tol: Option<(f64, f64)>,
) -> Run {
    let (fmu, _log) = lib.instantiate();
    assert_eq!(fmu.setup(0.0), OK);
    if let Some((rel, abs)) = tol {
        assert_eq!(fmu.set_real("rel_tol", rel), OK);
        assert_eq!(fmu.set_real("abs_tol", abs), OK);
    }
    assert_eq!(fmu.set_real("phi0", phi0), OK);
    assert_eq!(fmu.set_bool("robot_attached", robot), OK);
    if let Some(q) = limit_lever {
        assert_eq!(fmu.set_bool("limit_block_enabled", true), OK);
        let theta = scenario::joint_angle_for_lever(&Config::default(), phi0, q);
        assert_eq!(fmu.set_real("limit_block_joint_angle", theta), OK);
    }
    assert_eq!(fmu.enter_init(), OK);
    assert_eq!(fmu.exit_init(), OK);
    let n = (t_end / h).round() as usize;
    let mut phi1 = vec![fmu.real("phi1")];
    for k in 0..n {
        assert_eq!(fmu.do_step(k as f64 * h, h), OK, "step {k}");
        phi1.push(fmu.real("phi1"));
    }
    Run {
        phi1,
        gear: fmu.integer("gear"),
        target: fmu.integer("target_gear"),
        skip: fmu.boolean("gear_skip"),
        settled: fmu.boolean("settled"),
        settle_time: fmu.real("settle_time"),
        final_angle: fmu.real("phi1"),
        lock_hits: fmu.integer("lock_hits"),
        limit_hits: fmu.integer("limit_hits"),
    }
}

fn shifter() -> Arc<shift_robot::physics::Detent> {
    Arc::new(
        load_detent(
            &default_resources_dir().join("detent_profile.csv"),
            DetentParams::default(),
        )
        .unwrap(),
    )
}

/// Cross-path comparisons of settle time and final angle run at this tolerance, where both
/// paths are accurate to ~1e-8 s; at the default rel_tol = 1e-8 each is accurate to ~7e-7 s.
const TIGHT: (f64, f64) = (1e-11, 1e-13);

#[test]
fn paper_table_through_do_step_at_1_ms_matches_the_native_solver_at_every_point() {
    let lib = Lib::load();
    let det = shifter();
    for p in Process::ALL {
        for robot in [true, false] {
            // default tolerance: the lever angle agrees to 1e-6 rad at every communication point
            let fmu = run_fmu(&lib, p.phi0(), robot, None, 1e-3, 1.5);
            // the native path: one integration, sampled from the dense output every 1 ms
            let cfg = Config {
                phi0: p.phi0(),
                robot_attached: robot,
                ..Default::default()
            };
            let mut native = Vec::new();
            let out = scenario::run_passive(&cfg, det.clone(), 1.5, 1e-3, |o| native.push(o.phi1))
                .unwrap();
            let worst = fmu
                .phi1
                .iter()
                .zip(&native)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            assert!(
                worst < 1e-6,
                "{p:?} robot {robot}: max |phi1 difference| {worst} rad"
            );
            assert!(fmu.settled && out.settled);
            assert_eq!(
                det.gears[fmu.gear as usize].name, out.final_gear,
                "{p:?} {robot}"
            );
            let skip_expected = robot && p == Process::ND;
            assert_eq!(fmu.skip, skip_expected, "{p:?} robot {robot}");
            assert_eq!(
                fmu.gear,
                if skip_expected {
                    fmu.target + 1
                } else {
                    fmu.target
                }
            );
            // tight tolerance: settle time and final angle are the same to 1e-7 s and 1e-6 deg
            let fmu = run_fmu_tol(&lib, p.phi0(), robot, None, 1e-3, 1.5, Some(TIGHT));
            let cfg = Config {
                tol: shift_robot::ode::Tolerances {
                    rel: TIGHT.0,
                    abs: TIGHT.1,
                },
                ..cfg
            };
            let out = scenario::run_passive(&cfg, det.clone(), 1.5, f64::INFINITY, |_| {}).unwrap();
            assert!(
                (fmu.settle_time - out.settle_time).abs() < 1e-7,
                "{p:?} {robot}: {} vs {}",
                fmu.settle_time,
                out.settle_time
            );
            assert!((fmu.final_angle / DEG - out.final_angle_deg).abs() < 1e-6);
        }
    }
}

#[test]
fn explicit_rel_tol_parameter_wins_over_the_experiment_tolerance() {
    let lib = Lib::load();
    for order_param_first in [true, false] {
        let (fmu, _) = lib.instantiate();
        if order_param_first {
            assert_eq!(fmu.set_real("rel_tol", 1e-11), OK);
        }
        // tolerance 1e-4 from the experiment must not replace the explicit 1e-11
        assert_eq!(fmu.setup_with_tolerance(1e-4), OK);
        if !order_param_first {
            assert_eq!(fmu.set_real("rel_tol", 1e-11), OK);
        }
        assert_eq!(fmu.enter_init(), OK);
        assert_eq!(fmu.real("rel_tol"), 1e-11);
    }
    let (fmu, _) = lib.instantiate();
    assert_eq!(fmu.setup_with_tolerance(1e-6), OK);
    assert_eq!(fmu.enter_init(), OK);
    assert_eq!(
        fmu.real("rel_tol"),
        1e-6,
        "without an explicit rel_tol the experiment tolerance applies"
    );
}

#[test]
fn limit_block_in_nd_through_the_fmu_is_hit_once_and_settles_in_d() {
    let lib = Lib::load();
    let r = run_fmu(&lib, Process::ND.phi0(), true, Some(71.5 * DEG), 1e-3, 1.0);
    assert_eq!(r.limit_hits, 1);
    assert_eq!(r.lock_hits, 0);
    assert!(r.settled && !r.skip);
    assert_eq!(r.gear, 3);
}

#[test]
fn variable_communication_steps_give_the_same_trajectory() {
    let lib = Lib::load();
    let (fmu, _) = lib.instantiate();
    assert_eq!(fmu.set_real("phi0", Process::ND.phi0()), OK);
    fmu.init();
    let steps = [1e-3, 3e-3, 0.5e-3, 7e-3, 2e-3, 1e-2, 0.25e-3];
    let mut t = 0.0;
    let det = shifter();
    let cfg = Config {
        phi0: Process::ND.phi0(),
        ..Default::default()
    };
    let mut m = shift_robot::model::ShiftRobot::new(cfg, det, Default::default()).unwrap();
    for k in 0..300 {
        let h = steps[k % steps.len()];
        assert_eq!(fmu.do_step(t, h), OK);
        t += h;
        m.advance(t).unwrap();
        assert!(
            (fmu.real("phi1") - m.outputs().phi1).abs() < 1e-6,
            "at t = {t}"
        );
    }
}

/// A communication step shorter than the integrator's step floor (1e-15 s at t = 0.1 s, while
/// the lever moves) is a step like any other: OK, the next step starts where it ended, and the
/// run goes on with the native solver's trajectory. It had failed with "step size underflow" (Discard),
/// leaving the instance unable to step again.
#[test]
fn a_communication_step_shorter_than_the_integrators_floor_is_taken() {
    let lib = Lib::load();
    let (fmu, _) = lib.instantiate();
    assert_eq!(fmu.set_real("phi0", Process::ND.phi0()), OK);
    fmu.init();
    assert_eq!(fmu.do_step(0.0, 0.1), OK);
    assert!(fmu.real("phi1_dot").abs() > 0.1, "the lever moves");
    let mut t = 0.1;
    for h in [1e-15, 1e-17, 5e-324] {
        assert_eq!(fmu.do_step(t, h), OK, "a step of {h:e} s at {t} s");
        t += h;
    }
    let mut m = shift_robot::model::ShiftRobot::new(
        Config {
            phi0: Process::ND.phi0(),
            ..Default::default()
        },
        shifter(),
        Default::default(),
    )
    .unwrap();
    for k in 1..=5 {
        let t_k = t + 0.1 * k as f64;
        assert_eq!(fmu.do_step(t_k - 0.1, 0.1), OK);
        m.advance(t_k).unwrap();
        assert!(
            (fmu.real("phi1") - m.outputs().phi1).abs() < 1e-6,
            "at {t_k} s"
        );
    }
}

#[test]
fn get_set_state_rollback_reproduces_identical_bits() {
    let lib = Lib::load();
    let (fmu, _) = lib.instantiate();
    assert_eq!(fmu.set_real("phi0", Process::ND.phi0()), OK);
    fmu.init();
    let outs: Vec<u32> = shift_robot::fmus::shift_robot::variables::VARIABLES
        .iter()
        .filter(|v| {
            v.causality == shift_robot::fmu::schema::Causality::Output
                && v.var_type() == shift_robot::fmu::schema::VarType::Real
        })
        .map(|v| v.vr)
        .collect();
    for k in 0..50 {
        assert_eq!(fmu.do_step(k as f64 * 1e-3, 1e-3), OK);
    }
    let s = fmu.get_state();
    let run = |fmu: &Fmu| {
        let mut trace = Vec::new();
        for k in 50..150 {
            assert_eq!(fmu.do_step(k as f64 * 1e-3, 1e-3), OK);
            trace.push(
                fmu.get_reals(&outs)
                    .1
                    .iter()
                    .map(|v| v.to_bits())
                    .collect::<Vec<_>>(),
            );
        }
        trace
    };
    let first = run(&fmu);
    assert_eq!(fmu.set_state(s), OK);
    let second = run(&fmu);
    assert_eq!(first, second, "identical bits after rollback");
    assert_eq!(fmu.free_state(s), OK);
}

#[test]
fn state_serialized_in_one_instance_restores_in_another() {
    let lib = Lib::load();
    let (a, _) = lib.instantiate();
    let (b, _) = lib.instantiate();
    assert_eq!(a.set_real("phi0", Process::ND.phi0()), OK);
    assert_eq!(a.set_bool("limit_block_enabled", true), OK);
    assert_eq!(a.set_real("limit_block_joint_angle", 190.08 * DEG), OK);
    a.init();
    b.init(); // b runs the default PR process until it takes a's state
    for k in 0..80 {
        assert_eq!(a.do_step(k as f64 * 1e-3, 1e-3), OK);
    }
    let s = a.get_state();
    let bytes = a.serialize(s);
    assert_eq!(&bytes[..8], b"SRFMUST\0");
    let (r, sb) = b.deserialize(&bytes);
    assert_eq!(r, OK);
    assert_eq!(b.set_state(sb), OK);
    assert_eq!(b.real("phi0").to_bits(), Process::ND.phi0().to_bits());
    for k in 80..400 {
        assert_eq!(a.do_step(k as f64 * 1e-3, 1e-3), OK);
        assert_eq!(b.do_step(k as f64 * 1e-3, 1e-3), OK);
        assert_eq!(
            a.real("phi1").to_bits(),
            b.real("phi1").to_bits(),
            "step {k}"
        );
    }
    assert_eq!(a.integer("limit_hits"), b.integer("limit_hits"));
    assert_eq!(a.free_state(s), OK);
    assert_eq!(b.free_state(sb), OK);
}

#[test]
fn foreign_or_truncated_state_buffers_are_rejected_with_a_message() {
    let lib = Lib::load();
    let (fmu, log) = lib.instantiate();
    fmu.init();
    let s = fmu.get_state();
    let bytes = fmu.serialize(s);
    for bad in [
        &bytes[..bytes.len() - 3],
        &bytes[..20],
        b"not a state at all".as_slice(),
    ] {
        let (r, p) = fmu.deserialize(bad);
        assert_eq!(r, ERROR);
        assert!(p.is_null());
    }
    let mut other_guid = bytes.clone();
    other_guid[17] ^= 0x01; // a byte of the GUID text
    assert_eq!(fmu.deserialize(&other_guid).0, ERROR);
    let msgs = log.messages.lock().unwrap();
    assert!(msgs.iter().any(|m| m.2.contains("truncated")), "{msgs:?}");
    assert!(msgs.iter().any(|m| m.2.contains("different FMU")));
    drop(msgs);
    // the instance is still usable
    assert_eq!(fmu.do_step(0.0, 1e-3), OK);
    assert_eq!(fmu.free_state(s), OK);
}

#[test]
fn two_instances_in_two_threads_are_independent() {
    let lib = Lib::load();
    let seq_nd = run_fmu(&lib, Process::ND.phi0(), true, None, 1e-3, 0.8).phi1;
    let seq_pr = run_fmu(&lib, Process::PR.phi0(), false, None, 1e-3, 0.8).phi1;
    let (nd, pr) = std::thread::scope(|s| {
        let a = s.spawn(|| run_fmu(&lib, Process::ND.phi0(), true, None, 1e-3, 0.8).phi1);
        let b = s.spawn(|| run_fmu(&lib, Process::PR.phi0(), false, None, 1e-3, 0.8).phi1);
        (a.join().unwrap(), b.join().unwrap())
    });
    assert_eq!(nd, seq_nd);
    assert_eq!(pr, seq_pr);
}

#[test]
fn controller_pushes_from_n_past_the_crest_and_locks_into_the_nd_process() {
    let lib = Lib::load();
    let (fmu, _) = lib.instantiate();
    let p = shift_robot::physics::RobotParams::default();
    let x = |q: f64| shift_robot::physics::kinematics::x_for_lever_angle(&p, q);
    assert_eq!(fmu.set_bool("locked", false), OK);
    assert_eq!(fmu.set_real("x", x(79.2 * DEG)), OK);
    fmu.init();
    assert!((fmu.real("phi1") - 79.2 * DEG).abs() < 1e-12);
    let mut t = 0.0;
    let h = 1e-3;
    let mut q = 79.2 * DEG;
    let mut torque_signs = Vec::new();
    while q > 76.3 * DEG {
        q = (q - 10.0 * DEG * h).max(76.3 * DEG);
        assert_eq!(fmu.set_real("x", x(q)), OK);
        assert_eq!(fmu.do_step(t, h), OK);
        t += h;
        torque_signs.push(fmu.real("robot_torque").signum());
    }
    assert_eq!(torque_signs.first(), Some(&-1.0));
    assert_eq!(torque_signs.last(), Some(&1.0));
    assert_eq!(fmu.set_bool("locked", true), OK);
    for _ in 0..1500 {
        assert_eq!(fmu.do_step(t, h), OK);
        t += h;
    }
    assert!(fmu.boolean("settled"));
    assert_eq!(fmu.integer("target_gear"), 3);
    assert_eq!(fmu.integer("gear"), 4, "the robot's ND gear-skip into S");
    assert!(fmu.boolean("gear_skip"));
}

/// The last message of status Discard or worse.
fn last_error(log: &Log) -> String {
    log.messages
        .lock()
        .unwrap()
        .iter()
        .rev()
        .find(|m| m.0 >= 2)
        .map(|m| m.2.clone())
        .unwrap_or_default()
}

#[test]
fn impacts_and_settling_are_logged_in_the_log_events_category() {
    let lib = Lib::load();
    let (fmu, log) = lib.instantiate(); // loggingOn = true, all categories
    assert_eq!(fmu.set_real("phi0", Process::ND.phi0()), OK);
    assert_eq!(fmu.set_bool("limit_block_enabled", true), OK);
    let theta = scenario::joint_angle_for_lever(&Config::default(), Process::ND.phi0(), 71.5 * DEG);
    assert_eq!(fmu.set_real("limit_block_joint_angle", theta), OK);
    fmu.init();
    for k in 0..600 {
        assert_eq!(fmu.do_step(k as f64 * 1e-3, 1e-3), OK);
    }
    let msgs = log.messages.lock().unwrap();
    let events: Vec<&str> = msgs
        .iter()
        .filter(|m| m.1 == "logEvents" && m.0 == OK)
        .map(|m| m.2.as_str())
        .collect();
    assert_eq!(events.len(), 2, "{events:?}");
    assert!(
        events[0].contains("1 impact(s) on the limit block"),
        "{}",
        events[0]
    );
    assert!(
        events[1].contains("settled")
            && events[1].contains("gear 3")
            && !events[1].contains("gear-skip"),
        "{}",
        events[1]
    );
}

#[test]
fn calls_out_of_sequence_fail_with_a_message_naming_function_and_state() {
    let lib = Lib::load();
    let (fmu, log) = lib.instantiate();
    assert_eq!(fmu.do_step(0.0, 1e-3), ERROR);
    let m = last_error(&log);
    assert!(
        m.contains("fmi2DoStep") && m.contains("instantiated"),
        "{m}"
    );
    assert_eq!(fmu.exit_init(), ERROR);
    assert!(last_error(&log).contains("fmi2ExitInitializationMode"));
    fmu.init();
    assert_eq!(fmu.setup(0.0), ERROR, "setup after initialization");
    assert!(last_error(&log).contains("step complete"));
    assert_eq!(fmu.do_step(0.0, 1e-3), OK, "still usable");
    assert_eq!(fmu.terminate(), OK);
    assert_eq!(fmu.do_step(1e-3, 1e-3), ERROR);
    assert!(last_error(&log).contains("terminated"));
    assert_eq!(fmu.reset(), OK);
    fmu.init();
    assert_eq!(fmu.do_step(0.0, 1e-3), OK, "usable after reset");
}

#[test]
fn bad_values_are_rejected_and_leave_the_instance_unchanged_and_usable() {
    let lib = Lib::load();
    let (fmu, log) = lib.instantiate();
    assert_eq!(fmu.setup(0.0), OK);
    assert_eq!(fmu.enter_init(), OK); // parameters can be set and read back here
    for (name, bad) in [
        ("m1", -1.0),
        ("restitution", 1.5),
        ("mu", -0.1),
        ("detent_k", f64::NAN),
        ("rel_tol", f64::INFINITY),
    ] {
        let before = fmu.real(name);
        assert_eq!(fmu.set_real(name, bad), ERROR, "{name} = {bad}");
        assert!(last_error(&log).contains(name), "{}", last_error(&log));
        assert_eq!(
            fmu.real(name).to_bits(),
            before.to_bits(),
            "{name} unchanged"
        );
    }
    // a batch with one bad value changes nothing
    assert_eq!(fmu.set_reals(&[vr("m2"), vr("m3")], &[0.7, -2.0]), ERROR);
    assert_eq!(fmu.real("m2"), 0.63);
    assert_eq!(fmu.real("m3"), 0.252);
    assert_eq!(fmu.set_reals(&[9999], &[1.0]), ERROR);
    assert!(last_error(&log).contains("unknown value reference 9999"));
    assert_eq!(
        fmu.set_real_raw(std::ptr::null(), 2, std::ptr::null()),
        ERROR
    );
    assert!(last_error(&log).contains("NULL"));
    assert_eq!(fmu.set_string("detent_profile", "no_such_plate.csv"), ERROR);
    assert!(last_error(&log).contains("no_such_plate.csv"));
    assert_eq!(fmu.string("detent_profile"), "detent_profile.csv");
    assert_eq!(fmu.set_real("phi1", 1.0), ERROR, "outputs cannot be set");
    assert_eq!(fmu.set_real("m1", 1.5), OK, "valid values still accepted");
    assert_eq!(fmu.real("m1"), 1.5);
    assert_eq!(fmu.exit_init(), OK);
    assert_eq!(
        fmu.set_real("m1", 2.0),
        ERROR,
        "fixed parameter after initialization"
    );
    assert!(last_error(&log).contains("fixed"));
    assert_eq!(fmu.set_real("x", f64::NAN), ERROR);
    assert_eq!(fmu.do_step(0.5, 1e-3), ERROR, "wrong communication point");
    assert!(last_error(&log).contains("does not match"));
    assert_eq!(fmu.do_step(0.0, 0.0), ERROR);
    assert_eq!(fmu.do_step(0.0, -1e-3), ERROR);
    assert_eq!(fmu.do_step(0.0, 1e-3), OK);
    assert_eq!(
        fmu.call_me_function(),
        ERROR,
        "fmi2SetTime on a Co-Simulation instance"
    );
    assert!(
        last_error(&log).contains("instantiated for CoSimulation"),
        "{}",
        last_error(&log)
    );
}

#[test]
fn a_profile_file_chosen_by_string_parameter_is_loaded() {
    let lib = Lib::load();
    let (fmu, _) = lib.instantiate();
    let dir = scratch("profile");
    let path = dir.join("plate copy.csv");
    std::fs::copy(default_resources_dir().join("detent_profile.csv"), &path).unwrap();
    assert_eq!(fmu.set_string("detent_profile", path.to_str().unwrap()), OK);
    assert_eq!(fmu.set_real("phi0", Process::RN.phi0()), OK);
    fmu.init();
    for k in 0..800 {
        assert_eq!(fmu.do_step(k as f64 * 1e-3, 1e-3), OK);
    }
    assert_eq!(fmu.integer("gear"), 2);
    let bad = dir.join("bad.csv");
    std::fs::write(&bad, "x_mm,y_mm\n1,2\nfoo,3\n").unwrap();
    let (fmu2, log2) = lib.instantiate();
    assert_eq!(
        fmu2.set_string("detent_profile", bad.to_str().unwrap()),
        ERROR
    );
    assert!(
        last_error(&log2).contains("bad.csv:3"),
        "{}",
        last_error(&log2)
    );
}

#[test]
fn instantiate_rejects_wrong_guid_bad_resources_and_unknown_fmu_type_with_a_log_message() {
    let lib = Lib::load();
    let (f, log) = lib.instantiate_with(
        "a",
        1,
        "{00000000-0000-0000-0000-000000000000}",
        Some(&resources_uri()),
        true,
    );
    assert!(f.is_none());
    assert!(last_error(&log).contains("GUID"));
    let (f, log) = lib.instantiate_with("b", 1, &guid(), Some("file:///no/such/dir"), true);
    assert!(f.is_none());
    assert!(last_error(&log).contains("/no/such/dir"));
    let (f, log) = lib.instantiate_with("c", 1, &guid(), Some("ftp://host/x"), true);
    assert!(f.is_none());
    assert!(last_error(&log).contains("file URI"));
    let (f, log) = lib.instantiate_with("d", 7, &guid(), Some(&resources_uri()), true);
    assert!(f.is_none());
    assert!(last_error(&log).contains("fmuType 7"));
    let (f, _) = lib.instantiate_with("e", 1, &guid(), None, true);
    assert!(f.is_none());
    // a NULL logger must not crash, neither on success nor on failure
    let (f, _) = lib.instantiate_with("f", 1, "wrong", Some(&resources_uri()), false);
    assert!(f.is_none());
    let (f, _) = lib.instantiate_with("g", 1, &guid(), Some(&resources_uri()), false);
    let f = f.unwrap();
    assert_eq!(f.do_step(0.0, 1e-3), ERROR);
    f.init();
    assert_eq!(f.do_step(0.0, 1e-3), OK);
}

#[test]
fn resource_location_with_percent_encoded_path_is_accepted() {
    let lib = Lib::load();
    let dir = scratch("shift robot res");
    std::fs::copy(
        default_resources_dir().join("detent_profile.csv"),
        dir.join("detent_profile.csv"),
    )
    .unwrap();
    let uri = format!("file://{}/", dir.display()).replace(' ', "%20");
    let (f, log) = lib.instantiate_with("p", 1, &guid(), Some(&uri), true);
    assert!(f.is_some(), "{:?}", log.messages.lock().unwrap());
}

#[test]
fn a_lever_thrown_past_s_rests_against_the_end_stop_instead_of_failing() {
    let lib = Lib::load();
    let (fmu, _log) = lib.instantiate();
    // frictionless lever alone under strong gravity from DS: thrown past S into the housing
    assert_eq!(fmu.set_real("mu", 0.0), OK);
    assert_eq!(fmu.set_bool("robot_attached", false), OK);
    assert_eq!(fmu.set_real("g", 60.0), OK);
    assert_eq!(fmu.set_real("phi0", Process::DS.phi0()), OK);
    fmu.init();
    let mut t = 0.0;
    while !fmu.boolean("settled") {
        assert_eq!(fmu.do_step(t, 1e-2), OK, "at {t}");
        t += 1e-2;
        assert!(t < 5.0, "should come to rest on the stop");
    }
    assert!(fmu.integer("end_stop_hits") >= 2);
    assert_eq!(fmu.real("phi1_dot"), 0.0);
    let q = fmu.real("phi1");
    for _ in 0..10 {
        assert_eq!(fmu.do_step(t, 1e-2), OK);
        t += 1e-2;
        assert_eq!(fmu.real("phi1"), q, "it stays against the stop");
    }
}

#[test]
fn a_step_whose_rod_pushes_the_lever_past_the_end_stop_fails_and_rollback_recovers() {
    let lib = Lib::load();
    let (fmu, log) = lib.instantiate();
    let x = |deg: f64| x_for_lever_angle(&RobotParams::default(), deg * DEG);
    assert_eq!(fmu.set_bool("locked", false), OK);
    assert_eq!(fmu.set_real("x", x(80.0)), OK);
    fmu.init();
    assert_eq!(fmu.do_step(0.0, 1e-2), OK);
    let s = fmu.get_state();
    // the rod commanded to a lever angle of 60 deg: past the stop beyond S (63.6 deg)
    assert_eq!(fmu.set_real("x", x(60.0)), OK);
    assert_eq!(fmu.do_step(1e-2, 1e-2), ERROR);
    assert!(
        last_error(&log).contains("outside the lever's travel between the end stops"),
        "{}",
        last_error(&log)
    );
    let (r, t_ok) = fmu.last_successful_time();
    assert_eq!((r, t_ok), (OK, 1e-2));
    assert_eq!(
        fmu.do_step(1e-2, 1e-2),
        ERROR,
        "no stepping in the error state"
    );
    assert_eq!(fmu.set_state(s), OK, "rollback from the error state");
    assert_eq!(fmu.set_real("x", x(79.0)), OK);
    assert_eq!(fmu.do_step(1e-2, 1e-2), OK);
    assert!((fmu.real("phi1") - 79.0 * DEG).abs() < 1e-12);
    assert_eq!(fmu.free_state(s), OK);
}

#[test]
fn stop_time_is_enforced() {
    let lib = Lib::load();
    let (fmu, log) = lib.instantiate();
    assert_eq!(fmu.setup_stop(0.0, 0.01), OK);
    assert_eq!(fmu.enter_init(), OK);
    assert_eq!(fmu.exit_init(), OK);
    assert_eq!(fmu.do_step(0.0, 0.01), OK);
    assert_eq!(fmu.do_step(0.01, 0.01), ERROR);
    assert!(last_error(&log).contains("stopTime"));
}

#[test]
fn library_exports_the_44_fmi2_and_75_fmi3_functions_and_nothing_else() {
    let out = std::process::Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(library_path("ShiftRobot"))
        .output()
        .expect("nm");
    let text = String::from_utf8_lossy(&out.stdout);
    let names: Vec<&str> = text
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2))
        .collect();
    let count = |p: &str| names.iter().filter(|n| n.starts_with(p)).count();
    // every function of the FMI 2.0 and the FMI 3.0 headers (the 3.0 list is fmi3Functions.h's)
    assert_eq!((count("fmi2"), count("fmi3")), (44, 75), "{names:?}");
    assert_eq!(names.len(), 44 + 75, "{names:?}");
}

#[test]
fn checked_in_model_description_is_current() {
    let kept = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/modelDescription/ShiftRobot/modelDescription.xml"
    ))
    .unwrap();
    assert!(
        kept == shift_robot::fmi2::xml::model_description::<shift_robot::model::ShiftRobot>(),
        "modelDescription/ShiftRobot/modelDescription.xml is stale: run `cargo run --release -p fmu-build -- --update-model-description`"
    );
    let kept3 = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/modelDescription/ShiftRobot/3.0/modelDescription.xml"
    ))
    .unwrap();
    assert!(
        kept3 == shift_robot::fmi3::xml::model_description::<shift_robot::model::ShiftRobot>(),
        "modelDescription/ShiftRobot/3.0/modelDescription.xml is stale: run `cargo run --release -p fmu-build -- --update-model-description`"
    );
}

#[test]
fn a_measured_plate_warns_once_in_the_log_and_profile_noise_smooths_it() {
    let dir = scratch("noisy");
    let text = plates::noisy_profile_text(5e-6, 3);
    let path = dir.join("measured.csv");
    std::fs::write(&path, text).unwrap();
    let warnings = |log: &Log| {
        log.messages
            .lock()
            .unwrap()
            .iter()
            .filter(|m| m.0 == 1 && m.2.contains("not gears")) // fmi2Warning
            .count()
    };
    let lib = Lib::load();
    let (fmu, log) = lib.instantiate();
    // the call that builds the plate's table says so, and returns fmi2Warning with it
    assert_eq!(fmu.set_string("detent_profile", path.to_str().unwrap()), OK);
    assert_eq!(fmu.set_real("phi0", Process::RN.phi0()), OK);
    assert_eq!(fmu.setup(0.0), OK);
    assert_eq!(fmu.enter_init(), WARNING);
    assert_eq!(fmu.exit_init(), OK);
    assert_eq!(warnings(&log), 1);
    // a reset and a second run rebuild from the same plate: said once
    assert_eq!(fmu.reset(), OK);
    fmu.init();
    assert_eq!(warnings(&log), 1);
    // smoothed, the plate has no notch that is not a gear, and RN lands in N as on the clean one
    let (fmu, log) = lib.instantiate();
    assert_eq!(fmu.set_string("detent_profile", path.to_str().unwrap()), OK);
    assert_eq!(fmu.set_real("profile_noise", 5e-6), OK);
    assert_eq!(fmu.set_real("phi0", Process::RN.phi0()), OK);
    fmu.init();
    assert_eq!(warnings(&log), 0);
    for k in 0..800 {
        assert_eq!(fmu.do_step(k as f64 * 1e-3, 1e-3), OK);
    }
    assert_eq!(fmu.integer("gear"), 2);
    // and a noise beyond the ball's size is refused by name
    assert_eq!(fmu.set_real("profile_noise", 0.01), ERROR);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_plate_of_ones_own_with_the_shipped_r0_left_warns_once_and_its_own_r0_runs_clean() {
    let dir = scratch("own-plate");
    let path = dir.join("plate.csv");
    std::fs::write(&path, plates::scaled_profile_text(0.9)).unwrap();
    let preload = |log: &Log| -> Vec<String> {
        log.messages
            .lock()
            .unwrap()
            .iter()
            .filter(|m| m.0 == 1 && m.2.contains("the spring's deformation in P")) // fmi2Warning
            .map(|m| m.2.clone())
            .collect()
    };
    let lib = Lib::load();
    let (fmu, log) = lib.instantiate();
    assert_eq!(fmu.set_string("detent_profile", path.to_str().unwrap()), OK);
    assert_eq!(fmu.setup(0.0), OK);
    assert_eq!(fmu.enter_init(), WARNING);
    assert_eq!(fmu.exit_init(), OK);
    let said = preload(&log);
    assert_eq!(said.len(), 1, "{said:?}");
    assert!(
        said[0].contains("detent_R0 = 119.1100 mm, but the ball centre in P is at R = "),
        "{said:?}"
    );
    // a reset and a second run of the same shifter: said once
    assert_eq!(fmu.reset(), OK);
    fmu.init();
    assert_eq!(preload(&log).len(), 1);
    // with the R0 it gives, the same plate initializes with no warning
    let r0: f64 = said[0]
        .split("Set detent_R0 = ")
        .nth(1)
        .and_then(|r| r.split(' ').next())
        .and_then(|r| r.parse().ok())
        .unwrap();
    let (fmu, log) = lib.instantiate();
    assert_eq!(fmu.set_string("detent_profile", path.to_str().unwrap()), OK);
    assert_eq!(fmu.set_real("detent_R0", r0), OK);
    assert_eq!(fmu.setup(0.0), OK);
    assert_eq!(fmu.enter_init(), OK);
    assert_eq!(fmu.exit_init(), OK);
    assert!(preload(&log).is_empty());
    std::fs::remove_dir_all(&dir).ok();
}
