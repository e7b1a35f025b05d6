//! The FMU against importers that misuse it, through the C ABI: FMU-state handles that were
//! freed or belong to another instance, states of the other interface type, every machine state
//! serializable, event info after an error, fmi2SetTime's rules, inputs set in event mode,
//! absurd parameters, resources that are not regular files, and non-finite state fields.

mod common;
mod scratch;
use common::*;
use scratch::scratch;
use std::ffi::c_void;

fn cs_initialized(lib: &Lib) -> (Fmu<'_>, std::sync::Arc<Log>) {
    let (f, log) = lib.instantiate();
    assert_eq!(f.set_real("phi0", 76.3f64.to_radians()), OK);
    f.init();
    (f, log)
}

fn me_initialized(lib: &Lib) -> (Fmu<'_>, std::sync::Arc<Log>) {
    let (f, log) = lib.instantiate_me();
    assert_eq!(f.set_real("phi0", 76.3f64.to_radians()), OK);
    f.init();
    (f, log)
}

fn last_message(log: &Log) -> String {
    log.messages
        .lock()
        .unwrap()
        .last()
        .map(|m| m.2.clone())
        .unwrap_or_default()
}

#[test]
fn freed_stale_and_foreign_state_handles_are_refused_with_a_message() {
    let lib = Lib::load();
    let (a, log) = cs_initialized(&lib);
    let (b, _) = cs_initialized(&lib);
    let s = a.get_state();
    assert_eq!(a.free_state(s), OK);
    // the freed handle: refused by every state function, nothing is read
    assert_eq!(a.set_state(s), ERROR);
    assert!(
        last_message(&log).contains("not a live state"),
        "{}",
        last_message(&log)
    );
    assert_eq!(a.free_state_raw(s).0, ERROR);
    // new states never reuse the handle of a freed one
    let later: Vec<*mut c_void> = (0..100).map(|_| a.get_state()).collect();
    assert!(!later.contains(&s));
    assert_eq!(a.set_state(s), ERROR);
    // a state of another instance
    let t = b.get_state();
    assert_eq!(a.set_state(t), ERROR);
    assert_eq!(b.set_state(t), OK);
    // garbage handles
    for bad in [1usize, 0xdead_beef, usize::MAX] {
        assert_eq!(a.set_state(bad as *mut c_void), ERROR);
    }
    for s in later {
        assert_eq!(a.free_state(s), OK);
    }
}

#[test]
fn a_state_of_the_other_interface_type_is_refused() {
    let lib = Lib::load();
    let (cs, _) = cs_initialized(&lib);
    let (me, log) = me_initialized(&lib);
    let bytes = cs.serialize(cs.get_state());
    let (status, _) = me.deserialize(&bytes);
    assert_eq!(status, ERROR);
    assert!(
        last_message(&log).contains("CoSimulation instance"),
        "{}",
        last_message(&log)
    );
}

#[test]
fn model_exchange_states_serialize_and_restore_in_event_and_continuous_time_mode() {
    let lib = Lib::load();
    let (me, _) = me_initialized(&lib);
    let (other, _) = lib.instantiate_me();
    for mode in ["event", "continuous-time"] {
        if mode == "continuous-time" {
            assert_eq!(me.new_discrete_states().0, OK);
            assert_eq!(me.enter_continuous_time_mode(), OK);
        }
        let (_, x) = me.states(3);
        let bytes = me.serialize(me.get_state());
        let (status, s) = other.deserialize(&bytes);
        assert_eq!(status, OK, "{mode}");
        assert_eq!(other.set_state(s), OK, "{mode}");
        assert_eq!(other.states(3).1, x, "{mode}");
    }
}

#[test]
fn after_an_error_the_event_info_says_terminate_simulation() {
    let lib = Lib::load();
    let (me, _) = me_initialized(&lib);
    assert_eq!(me.new_discrete_states().0, OK);
    assert_eq!(me.enter_continuous_time_mode(), OK);
    // move the lever off the plate: the event update cannot go on
    assert_eq!(me.set_time(0.01), OK);
    assert_eq!(me.set_states(&[0.3, 0.0, 0.0]), OK);
    assert_eq!(me.enter_event_mode(), OK);
    let (status, info) = me.new_discrete_states();
    assert_eq!(status, ERROR);
    assert_eq!(info.terminate, 1);
    // an illegal call: the integrator step in the error state
    let (status, _) = me.completed_integrator_step();
    assert_eq!(status, ERROR);
}

#[test]
fn set_time_refuses_non_finite_times_and_times_before_the_last_event() {
    let lib = Lib::load();
    let (me, log) = me_initialized(&lib);
    assert_eq!(me.new_discrete_states().0, OK);
    assert_eq!(me.enter_continuous_time_mode(), OK);
    assert_eq!(me.set_time(f64::NAN), ERROR);
    assert_eq!(me.set_time(f64::INFINITY), ERROR);
    assert_eq!(me.set_time(0.02), OK);
    assert_eq!(
        me.set_time(0.01),
        OK,
        "back within the interval since the last event"
    );
    assert_eq!(me.enter_event_mode(), OK);
    assert_eq!(me.new_discrete_states().0, OK);
    assert_eq!(me.enter_continuous_time_mode(), OK);
    assert_eq!(me.set_time(0.005), ERROR);
    assert!(
        last_message(&log).contains("before the last event"),
        "{}",
        last_message(&log)
    );
}

#[test]
fn an_input_set_in_event_mode_keeps_the_continuous_states() {
    let lib = Lib::load();
    let (me, _) = me_initialized(&lib);
    assert_eq!(me.new_discrete_states().0, OK);
    assert_eq!(me.enter_continuous_time_mode(), OK);
    let (_, mut x) = me.states(3);
    x[0] -= 0.01;
    x[1] = -0.2;
    assert_eq!(me.set_time(0.05), OK);
    assert_eq!(me.set_states(&x), OK);
    assert_eq!(me.enter_event_mode(), OK);
    assert_eq!(me.set_real("y", 0.001), OK);
    assert_eq!(me.states(3).1, x);
}

#[test]
fn absurd_parameters_are_refused_with_their_name() {
    let lib = Lib::load();
    let (f, log) = lib.instantiate();
    for (name, v) in [
        ("l1", 1e221),
        ("detent_k", 3e195),
        ("detent_R0", 11.0),
        ("m2", 1e9),
    ] {
        assert_eq!(f.set_real(name, v), ERROR, "{name} = {v}");
        assert!(last_message(&log).contains(name), "{}", last_message(&log));
    }
    // nothing was taken: the instance initializes and steps with its defaults
    f.init();
    assert_eq!(f.do_step(0.0, 1e-3), OK);
    assert!(f.real("phi1").is_finite());
}

/// The lever angle after `steps` steps of 1 ms of ND, with `values` set one call each, in
/// this order, before initialization, and what entering initialization returned and logged
/// (fmi2OK, or fmi2Warning where the shifter warrants one: an odd one).
fn nd_with(lib: &Lib, values: &[(&str, f64)], steps: usize) -> (f64, Status, Vec<String>) {
    let (f, log) = lib.instantiate();
    assert_eq!(f.set_real("phi0", 76.3f64.to_radians()), OK);
    for (name, v) in values {
        assert_eq!(
            f.set_real(name, *v),
            OK,
            "{name} = {v}: {}",
            last_message(&log)
        );
    }
    assert_eq!(f.setup(0.0), OK);
    let entered = f.enter_init();
    assert!(
        entered == OK || entered == WARNING,
        "{}",
        last_message(&log)
    );
    assert_eq!(f.exit_init(), OK);
    let said = log
        .messages
        .lock()
        .unwrap()
        .iter()
        .map(|m| m.2.clone())
        .collect();
    steps_ok(&f, steps);
    (f.real("phi1"), entered, said)
}

#[test]
fn parameters_bound_to_each_other_are_taken_in_any_order_of_set_calls() {
    // a shorter lever: l1 below the default rho1 (0.278 m), so l1 first leaves rho1 > l1 for
    // a moment; a taller one: l1 above the default H (0.678 m) until H is set (fmpy sets in
    // the model description's order, the first of these pairs); a measurement noise above
    // the default ball (1.5 mm) set before the larger ball it is measured with
    for pair in [
        [("l1", 0.25), ("rho1", 0.19)],
        [("l1", 0.7), ("H", 0.9)],
        [("profile_noise", 2e-3), ("detent_ball_radius", 3e-3)],
    ] {
        let lib = Lib::load();
        let forward = nd_with(&lib, &pair, 200);
        let backward = nd_with(&lib, &[pair[1], pair[0]], 200);
        assert!(forward.0.is_finite());
        assert_eq!(forward.0.to_bits(), backward.0.to_bits(), "{pair:?}");
        // the same status and the same words either way (the 3 mm ball on the plate smoothed
        // to 2 mm warns: the ball centre in its first gear lies 2.5 mm off detent_R0)
        assert_eq!(
            (forward.1, &forward.2),
            (backward.1, &backward.2),
            "{pair:?}"
        );
    }
}

#[test]
fn parameters_out_of_relation_are_refused_at_initialization_naming_both_and_can_be_mended() {
    let lib = Lib::load();
    for (name, bad, good, other) in [
        ("rho1", 0.5, 0.2, "l1 = 0.367"),
        ("detent_ball_radius", 0.5, 0.0018, "detent_R0 = 0.11911"),
        ("H", 0.3, 0.7, "l1 = 0.367"),
    ] {
        // set before initialization: refused on entering it, the instance still instantiated
        let (f, log) = lib.instantiate();
        assert_eq!(f.set_real(name, bad), OK, "{name} = {bad}");
        assert_eq!(f.setup(0.0), OK);
        assert_eq!(f.enter_init(), ERROR, "{name} = {bad}");
        let m = last_message(&log);
        assert!(
            m.starts_with("fmi2EnterInitializationMode: ")
                && m.contains(&format!("{name} = {bad}"))
                && m.contains(other),
            "{m}"
        );
        assert_eq!(f.set_real(name, good), OK);
        assert_eq!(f.enter_init(), OK, "{}", last_message(&log));
        // set in Initialization Mode: refused on leaving it, and mended there
        assert_eq!(f.set_real(name, bad), OK);
        assert_eq!(f.exit_init(), ERROR);
        let m = last_message(&log);
        assert!(
            m.starts_with("fmi2ExitInitializationMode: ") && m.contains(other),
            "{m}"
        );
        assert_eq!(f.set_real(name, good), OK);
        assert_eq!(f.exit_init(), OK, "{}", last_message(&log));
        steps_ok(&f, 10);
    }
}

#[test]
fn a_limit_block_on_the_lever_alone_is_refused_at_initialization_in_either_order_and_can_be_mended()
{
    // the block stops the robot's passive joint, so without the robot it cannot apply: refused
    // where the two are used together, not at the set (either may come first), naming both
    let lib = Lib::load();
    for order in [
        [("robot_attached", false), ("limit_block_enabled", true)],
        [("limit_block_enabled", true), ("robot_attached", false)],
    ] {
        let (f, log) = lib.instantiate();
        for (name, v) in order {
            assert_eq!(f.set_bool(name, v), OK, "{name} = {v}");
        }
        assert_eq!(f.setup(0.0), OK);
        assert_eq!(f.enter_init(), ERROR, "{order:?}");
        let m = last_message(&log);
        assert!(
            m.starts_with("fmi2EnterInitializationMode: ")
                && m.contains("limit_block_enabled = true")
                && m.contains("robot_attached = false"),
            "{m}"
        );
        assert_eq!(f.set_bool("limit_block_enabled", false), OK);
        assert_eq!(f.enter_init(), OK, "{}", last_message(&log));
        assert_eq!(f.exit_init(), OK, "{}", last_message(&log));
        steps_ok(&f, 10);
    }
}

#[test]
fn a_profile_that_is_not_a_regular_file_is_refused_at_once() {
    let lib = Lib::load();
    let (f, log) = lib.instantiate();
    let dir = scratch("fifo");
    let fifo = dir.join("plate.csv");
    let made = std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .unwrap();
    assert!(made.success());
    for path in ["/dev/zero", fifo.to_str().unwrap(), dir.to_str().unwrap()] {
        assert_eq!(f.set_string("detent_profile", path), ERROR, "{path}");
        assert!(
            last_message(&log).contains("not a regular file"),
            "{path}: {}",
            last_message(&log)
        );
    }
    // the shipped profile stays in force
    assert_eq!(f.enter_init(), OK);
    assert_eq!(f.string("detent_profile"), "detent_profile.csv");
}

#[test]
fn a_deserialized_state_with_a_non_finite_field_is_refused() {
    let lib = Lib::load();
    let (f, log) = cs_initialized(&lib);
    assert_eq!(f.do_step(0.0, 0.01), OK);
    let bytes = f.serialize(f.get_state());
    for field in [&b"\x01t\x01"[..], b"\x02qd\x01", b"\x04time\x01"] {
        let at = bytes
            .windows(field.len())
            .position(|w| w == field)
            .unwrap_or_else(|| panic!("field {field:?}"))
            + field.len();
        for bad in [f64::NAN, f64::INFINITY] {
            let mut b = bytes.clone();
            b[at..at + 8].copy_from_slice(&bad.to_le_bytes());
            let (status, _) = f.deserialize(&b);
            assert_eq!(status, ERROR, "{field:?} = {bad}");
            assert!(
                last_message(&log).contains("not finite"),
                "{}",
                last_message(&log)
            );
        }
    }
}

#[test]
fn in_the_active_phase_a_new_rod_position_moves_the_lever_output_before_the_next_step() {
    let lib = Lib::load();
    let (f, _) = lib.instantiate();
    let h = 0.6779;
    assert_eq!(f.set_bool("locked", false), OK);
    assert_eq!(f.set_real("x", h / 79.2f64.to_radians().tan()), OK);
    f.init();
    assert_eq!(f.do_step(0.0, 1e-3), OK);
    let before = f.real("phi1");
    assert!((before - 79.2f64.to_radians()).abs() < 1e-9);
    // the rod moves on: the lever follows at once (direct feedthrough of x)
    assert_eq!(f.set_real("x", h / 78.0f64.to_radians().tan()), OK);
    assert!((f.real("phi1") - 78.0f64.to_radians()).abs() < 1e-9);
    // and the step continues from there
    assert_eq!(f.do_step(1e-3, 1e-3), OK);
    assert!((f.real("phi1") - 78.0f64.to_radians()).abs() < 1e-9);
}

// ---------------------------------------------------------------- values a model cannot run

/// Run `steps` steps of 1 ms from the start: every one OK.
fn steps_ok(f: &Fmu<'_>, steps: usize) {
    for k in 0..steps {
        assert_eq!(f.do_step(k as f64 * 1e-3, 1e-3), OK, "step {k}");
    }
}

#[test]
fn rig_controller_values_it_cannot_run_are_refused_at_the_set_and_the_instance_runs_on() {
    use shift_robot::fmus::rig_controller::RigControllerFmu;
    let lib = Lib::of(model::<RigControllerFmu>());
    for (name, v) in [
        ("overtravel", 3.5),
        ("overtravel", 1e300),
        ("overtravel", std::f64::consts::PI),
        ("crest_DS", 0.0),
        ("crest_DS", -5e-324),
    ] {
        let (f, log) = lib.instantiate();
        assert_eq!(f.set_real(name, v), ERROR, "{name} = {v}");
        let m = last_message(&log);
        assert!(m.starts_with("fmi2SetReal: ") && m.contains(name), "{m}");
        assert!(
            m.contains("allowed") || m.contains("must") || m.contains("outside its range"),
            "the range is stated: {m}"
        );
        // the lever in P, where the sequence starts
        assert_eq!(f.set_real("phi1", 94f64.to_radians()), OK);
        f.init();
        steps_ok(&f, 300);
    }
}

#[test]
fn rig_controller_crests_are_taken_in_any_order_and_checked_together_at_initialization() {
    use shift_robot::fmus::rig_controller::RigControllerFmu;
    let lib = Lib::of(model::<RigControllerFmu>());
    let names = ["crest_PR", "crest_RN", "crest_ND", "crest_DS"];
    let defaults = shift_robot::rig::RigParams::default().crests;
    // a plate whose crests all lie 10 deg lower: crest_PR set first is below the default
    // crest_RN for a moment
    let lower: Vec<f64> = defaults.iter().map(|c| c - 10f64.to_radians()).collect();
    for order in [[0, 1, 2, 3], [3, 2, 1, 0]] {
        let (f, log) = lib.instantiate();
        for k in order {
            assert_eq!(f.set_real(names[k], lower[k]), OK, "{}", last_message(&log));
        }
        assert_eq!(f.set_real("phi1", 84f64.to_radians()), OK);
        f.init();
        steps_ok(&f, 100);
        assert_eq!(f.integer("gear"), 0, "P's basin of the lower crests");
    }
    // crests out of order, or an overtravel wider than a gap between them, are refused on
    // entering initialization, with the values; the instance takes mended ones
    for (name, bad) in [("crest_RN", defaults[0] + 0.01), ("crest_DS", 1e-300)] {
        let (f, log) = lib.instantiate();
        assert_eq!(f.set_real(name, bad), OK);
        assert_eq!(f.setup(0.0), OK);
        assert_eq!(f.enter_init(), ERROR, "{name} = {bad}");
        let m = last_message(&log);
        assert!(
            m.starts_with("fmi2EnterInitializationMode: ")
                && (m.contains("crest_PR = ") || m.contains("overtravel = ")),
            "{m}"
        );
        // the values in the fewest digits that read back: 1e-300, not three hundred zeros
        assert!(m.contains(&format!("{bad:?}")) && m.len() < 300, "{m}");
        let k = names.iter().position(|n| *n == name).unwrap();
        assert_eq!(f.set_real(name, defaults[k]), OK);
        assert_eq!(f.enter_init(), OK, "{}", last_message(&log));
        assert_eq!(f.exit_init(), OK);
    }
}

#[test]
fn rig_controller_instantiates_without_a_resource_location() {
    use shift_robot::fmus::rig_controller::RigControllerFmu;
    let lib = Lib::of(model::<RigControllerFmu>());
    let (f, log) = lib.instantiate_with("no-resources", 1, &lib.model.guid.clone(), None, true);
    let f = f.unwrap_or_else(|| panic!("{:?}", log.messages.lock().unwrap()));
    f.init();
    steps_ok(&f, 10);
    // the robot reads its plate from resources/: it still needs the location
    let robot = Lib::load();
    let (r, log) = robot.instantiate_with("no-resources", 1, &guid(), None, true);
    assert!(r.is_none());
    assert!(last_message(&log).contains("fmuResourceLocation is NULL"));
}

#[test]
fn a_limit_block_outside_the_lever_s_travel_is_refused_at_initialization_not_silently_dropped() {
    let lib = Lib::load();
    // beyond any joint angle: refused at the set, by the variable's range
    for j in [100.0, 1e6, 3.29 + 2.0 * std::f64::consts::PI] {
        let (f, log) = lib.instantiate();
        assert_eq!(
            f.set_real("limit_block_joint_angle", j),
            ERROR,
            "joint angle {j}"
        );
        let m = last_message(&log);
        assert!(
            m.contains("limit_block_joint_angle") && m.contains("outside its range"),
            "{m}"
        );
    }
    // a joint angle the lever does not reach in this process (before phi0, or past the
    // plate's end): refused when the process is known, at initialization
    for j in [2.0, 6.0] {
        let (f, log) = lib.instantiate();
        assert_eq!(f.set_real("phi0", 76.3f64.to_radians()), OK);
        assert_eq!(f.set_bool("limit_block_enabled", true), OK);
        assert_eq!(f.set_real("limit_block_joint_angle", j), OK);
        assert_eq!(f.setup(0.0), OK);
        assert_eq!(f.enter_init(), ERROR, "joint angle {j}");
        let m = last_message(&log);
        assert!(
            m.starts_with("fmi2EnterInitializationMode: limit_block_joint_angle = ")
                && m.contains("must lie in"),
            "{m}"
        );
        // a position in the travel, and the instance runs
        assert_eq!(
            f.set_real("limit_block_joint_angle", 190.08f64.to_radians()),
            OK
        );
        assert_eq!(f.enter_init(), OK);
        assert_eq!(f.exit_init(), OK);
        steps_ok(&f, 500);
        assert!(f.integer("limit_hits") > 0, "the block is there");
    }
}

#[test]
fn an_absurd_rod_position_is_refused_at_the_set() {
    let lib = Lib::load();
    let (f, log) = cs_initialized(&lib);
    assert_eq!(f.set_real("x", 1e300), ERROR);
    assert!(
        last_message(&log).contains("`x`") || last_message(&log).contains("x = "),
        "{}",
        last_message(&log)
    );
    steps_ok(&f, 10);
}

#[test]
fn a_file_that_is_not_a_plate_is_refused_without_quoting_any_of_its_lines() {
    let dir = scratch("not_a_plate");
    let path = dir.join("passwd");
    let lines = [
        "root:x:0:0:root:/root:/bin/bash",
        "daemon:x:1:1:daemon:/usr/sbin:/usr/sbin/nologin",
        "alice:x:1000:1000:Alice Secret:/home/alice:/bin/zsh",
    ];
    std::fs::write(&path, lines.join("\n")).unwrap();
    let lib = Lib::load();
    let (f, log) = lib.instantiate();
    assert_eq!(
        f.set_string("detent_profile", path.to_str().unwrap()),
        ERROR
    );
    let m = last_message(&log);
    assert!(
        m.contains("the first line has 7 fields separated by ':', expected the header `x_mm,y_mm`"),
        "{m}"
    );
    for l in lines {
        for field in l.split(':').filter(|f| f.len() > 1) {
            assert!(!m.contains(field), "`{field}` leaked: {m}");
        }
    }
    // the plate in force is unchanged, and the instance runs on it
    f.init();
    assert_eq!(f.string("detent_profile"), "detent_profile.csv");
    steps_ok(&f, 10);
}

#[test]
fn rig_controller_statuses_agree_with_its_messages_which_carry_the_time_of_their_event() {
    use shift_robot::fmus::rig_controller::RigControllerFmu;
    let lib = Lib::of(model::<RigControllerFmu>());
    let (f, log) = lib.instantiate();
    f.init();
    // a push that only ever meets resistance reaches the end of its travel: a fault
    let mut warned = None;
    for k in 0..20_000 {
        let t = k as f64 * 1e-3;
        assert_eq!(f.set_real("robot_torque", -2.0), OK);
        assert_eq!(f.set_real("phi1", (94.0f64 - 2.0 * t).to_radians()), OK);
        let s = f.do_step(t, 1e-3);
        assert!(s == OK || s == WARNING, "status {s}");
        if s == WARNING {
            warned = Some(t);
            break;
        }
    }
    let t = warned.expect("the end of the push is a warning, returned as fmi2Warning");
    let messages = log.messages.lock().unwrap().clone();
    let warning = messages.iter().find(|m| m.0 == WARNING).unwrap();
    let stage = messages
        .iter()
        .rev()
        .find(|m| m.2.contains("push -> fault"))
        .unwrap();
    let stamp = |m: &str| {
        m.split("t = ")
            .nth(1)
            .unwrap()
            .split(' ')
            .next()
            .unwrap()
            .to_string()
    };
    assert_eq!(stamp(&warning.2), stamp(&stage.2), "{warning:?} {stage:?}");
    assert_eq!(stamp(&warning.2), format!("{t:.4}"));
    // an effort of zero reads 0, not -0
    assert_eq!(f.set_real("robot_torque", 0.0), OK);
    assert_eq!(f.do_step(t + 1e-3, 1e-3), OK);
    assert_eq!(f.real("effort").to_bits(), 0.0f64.to_bits());
}

#[test]
fn rig_controller_faults_when_the_lever_is_not_in_the_gear_a_shift_starts_from() {
    use shift_robot::fmus::rig_controller::RigControllerFmu;
    let lib = Lib::of(model::<RigControllerFmu>());
    let (f, log) = lib.instantiate();
    assert_eq!(f.set_string("shift_order", "NDS"), OK);
    // the lever rests in P, the sequence starts from N
    assert_eq!(f.set_real("phi1", 94f64.to_radians()), OK);
    f.init();
    let mut last = OK;
    for k in 0..300 {
        last = f.do_step(k as f64 * 1e-3, 1e-3);
        if last != OK {
            break;
        }
    }
    assert_eq!(last, WARNING, "the fault is said with a warning");
    let messages = log.messages.lock().unwrap().clone();
    let warning = messages.iter().find(|m| m.0 == WARNING).unwrap();
    assert!(
        warning.2.contains("planned from N, but the lever is in P"),
        "{warning:?}"
    );
    assert_eq!(f.integer("stage"), 4, "fault");
    assert_eq!(
        f.integer("shifts_done"),
        0,
        "no shift is recorded from the wrong gear"
    );
}
