//! RigController through the generic FMI 2.0 instance (the layer the exported C functions call):
//! parameters refused at set time, the sequence driven by hand-made sensor values, and FMU
//! states that restore a bit-identical continuation in another instance.

use shift_robot::fmi2::xml::guid;
use shift_robot::fmu::instance::{FmuKind, Instance, Status};
use shift_robot::fmu::schema::{by_name, VarType};
use shift_robot::fmu::FmuModel;
use shift_robot::fmus::rig_controller::RigControllerFmu;
use shift_robot::physics::DEG;

type Ctrl = Instance<RigControllerFmu>;

fn vr(name: &str) -> u32 {
    by_name(<RigControllerFmu as FmuModel>::VARIABLES, name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

fn controller() -> Ctrl {
    // the controller reads no resources: any directory is its resource location
    shift_robot::fmi2::new_instance(
        "ctrl",
        FmuKind::CoSimulation,
        &guid::<RigControllerFmu>(),
        Some(&format!("file://{}", env!("CARGO_TARGET_TMPDIR"))),
        false,
    )
    .unwrap()
}

fn initialized() -> Ctrl {
    let mut c = controller();
    c.setup_experiment(None, 0.0, None).unwrap();
    c.set_real(&[vr("phi1")], &[94.0 * DEG]).unwrap();
    c.enter_initialization_mode().unwrap();
    c.exit_initialization_mode().unwrap();
    c
}

/// Step with sensor values: a lever that the rod pushes toward the crest and then assists.
fn drive(c: &mut Ctrl, steps: usize, t0: f64) -> Vec<(f64, bool, i32)> {
    let h = 1e-3;
    let mut out = Vec::new();
    for k in 0..steps {
        let t = t0 + k as f64 * h;
        let torque = if t < 0.3 { -3.0 } else { 0.5 };
        c.set_real(
            &[vr("robot_torque"), vr("phi1")],
            &[torque, (94.0 - 10.0 * t) * DEG],
        )
        .unwrap();
        c.do_step(t, h).unwrap();
        let mut x = [0.0];
        let mut locked = [false];
        let mut stage = [0];
        c.get_real(&[vr("x")], &mut x).unwrap();
        c.get_boolean(&[vr("locked")], &mut locked).unwrap();
        c.get_integer(&[vr("stage")], &mut stage).unwrap();
        out.push((x[0], locked[0], stage[0]));
    }
    out
}

#[test]
fn bad_controller_parameters_are_refused_at_set_time_with_their_name_and_change_nothing() {
    let mut c = controller();
    for (name, bad) in [
        ("slider_speed", 0.0),
        ("hold_time", -1.0),
        ("release_torque", -0.5),
    ] {
        let e = c.set_real(&[vr(name)], &[bad]).unwrap_err();
        assert_eq!(e.status, Status::Error);
        assert!(e.text.contains(name), "{}", e.text);
    }
    let e = c.set_string(&[vr("shift_order")], &["PNS"]).unwrap_err();
    assert!(e.text.contains("P to N"), "{}", e.text);
    let mut v = [0.0];
    c.get_real(&[vr("slider_speed")], &mut v).unwrap();
    assert_eq!(v[0], 0.04, "the refused values left the default in force");
}

#[test]
fn the_controller_unlocks_pushes_and_locks_when_the_effort_turns_to_assist() {
    let mut c = initialized();
    let trace = drive(&mut c, 400, 0.0);
    // dwell (locked), then the push (unlocked, x growing), then the release (locked, x held)
    assert!(trace[..99].iter().all(|s| s.1 && s.2 == 0));
    let push: Vec<_> = trace.iter().filter(|s| s.2 == 1).collect();
    assert!(!push.is_empty() && push.iter().all(|s| !s.1));
    assert!(
        push.windows(2).all(|w| w[1].0 >= w[0].0),
        "the slider moves toward S"
    );
    let last = trace.last().unwrap();
    assert!(last.1 && last.2 == 2, "released and locked: {last:?}");
}

#[test]
fn controller_state_serialized_mid_push_restores_a_bit_identical_continuation() {
    let mut a = initialized();
    drive(&mut a, 200, 0.0);
    let bytes = a.serialize(&a.snapshot());
    let mut b = controller();
    let snap = b.deserialize(&bytes).unwrap();
    b.restore(&snap).unwrap();
    let ta = drive(&mut a, 200, 0.2);
    let tb = drive(&mut b, 200, 0.2);
    assert_eq!(ta, tb);
    assert!(
        ta.iter().any(|s| s.2 == 2),
        "the continuation reaches the release"
    );
}

#[test]
fn the_controller_declares_no_model_exchange_and_refuses_it() {
    let dir = env!("CARGO_TARGET_TMPDIR");
    let e = shift_robot::fmi2::new_instance::<RigControllerFmu>(
        "ctrl",
        FmuKind::ModelExchange,
        &guid::<RigControllerFmu>(),
        Some(&format!("file://{dir}")),
        false,
    )
    .err()
    .unwrap();
    assert!(e.contains("Co-Simulation only"), "{e}");
    let xml = shift_robot::fmi2::xml::model_description::<RigControllerFmu>();
    assert!(!xml.contains("<ModelExchange") && xml.contains("modelIdentifier=\"RigController\""));
    assert!(
        by_name(<RigControllerFmu as FmuModel>::VARIABLES, "x")
            .unwrap()
            .var_type()
            == VarType::Real
    );
}
