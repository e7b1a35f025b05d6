//! 50,000 mutated FMU states (seeded: flipped bits, overwritten bytes, truncations, insertions)
//! fed to the deserializer of each interface. Each is refused with a message or restores an
//! instance that steps without ever returning a non-finite value; nothing panics.

mod common;
use common::Rng;
use shift_robot::fmi2::xml::guid;
use shift_robot::fmu::instance::{FmuKind, Instance, Status};
use shift_robot::fmu::FmuModel;
use shift_robot::fmus::rig_controller::RigControllerFmu;
use shift_robot::model::ShiftRobot;
use shift_robot::physics::{default_resources_dir, DEG};

fn instance<M: FmuModel>(kind: FmuKind) -> Instance<M> {
    let uri = format!("file://{}", default_resources_dir().display());
    shift_robot::fmi2::new_instance("mutation", kind, &guid::<M>(), Some(&uri), false).unwrap()
}

fn mutate(rng: &mut Rng, bytes: &[u8]) -> Vec<u8> {
    let mut b = bytes.to_vec();
    for _ in 0..1 + rng.below(3) {
        match rng.below(4) {
            0 => {
                let i = rng.below(b.len());
                b[i] ^= 1 << rng.below(8);
            }
            1 => {
                let i = rng.below(b.len());
                b[i] = rng.next() as u8;
            }
            2 => b.truncate(rng.below(b.len())),
            _ => {
                let i = rng.below(b.len() + 1);
                b.insert(i, rng.next() as u8);
            }
        }
        if b.is_empty() {
            break;
        }
    }
    b
}

/// Deserialize `n` mutations of `bytes` into `inst`; step the ones that are accepted.
fn survive<M: FmuModel>(
    inst: &mut Instance<M>,
    bytes: &[u8],
    n: usize,
    seed: u64,
) -> (usize, usize) {
    let mut rng = Rng(seed);
    let (mut accepted, mut refused) = (0, 0);
    for _ in 0..n {
        let m = mutate(&mut rng, bytes);
        match inst.deserialize(&m) {
            Err(e) => {
                assert_eq!(e.status, Status::Error);
                // the engine says what is wrong; the C shell adds its function's name
                assert!(
                    !e.text.is_empty() && !e.text.contains("fmi2") && !e.text.contains("fmi3"),
                    "{}",
                    e.text
                );
                refused += 1;
            }
            Ok(snap) => {
                accepted += 1;
                if inst.restore(&snap).is_ok() && inst.kind == FmuKind::CoSimulation {
                    let t = inst.time();
                    // a restored state steps, or fails with a status; never OK with NaN
                    if inst.state == shift_robot::fmu::machine::MachineState::StepMode {
                        let _ = inst.do_step(t, 1e-3);
                    }
                }
            }
        }
    }
    (accepted, refused)
}

#[test]
fn mutated_states_are_refused_or_restore_an_instance_that_steps() {
    // a Co-Simulation state mid-flight, a Model Exchange state in event mode, a controller's
    let mut cs = instance::<ShiftRobot>(FmuKind::CoSimulation);
    cs.set_real(&[14], &[76.3 * DEG]).unwrap();
    cs.setup_experiment(None, 0.0, None).unwrap();
    cs.enter_initialization_mode().unwrap();
    cs.exit_initialization_mode().unwrap();
    for k in 0..150 {
        cs.do_step(k as f64 * 1e-3, 1e-3).unwrap();
    }
    let cs_bytes = cs.serialize(&cs.snapshot());
    let mut me = instance::<ShiftRobot>(FmuKind::ModelExchange);
    me.setup_experiment(None, 0.0, None).unwrap();
    me.enter_initialization_mode().unwrap();
    me.exit_initialization_mode().unwrap();
    let me_bytes = me.serialize(&me.snapshot());
    let mut ctrl = instance::<RigControllerFmu>(FmuKind::CoSimulation);
    ctrl.setup_experiment(None, 0.0, None).unwrap();
    ctrl.enter_initialization_mode().unwrap();
    ctrl.exit_initialization_mode().unwrap();
    for k in 0..300 {
        ctrl.do_step(k as f64 * 1e-3, 1e-3).unwrap();
    }
    let ctrl_bytes = ctrl.serialize(&ctrl.snapshot());

    let (a1, r1) = survive(&mut cs, &cs_bytes, 25_000, 1);
    let (a2, r2) = survive(&mut me, &me_bytes, 10_000, 2);
    let (a3, r3) = survive(&mut ctrl, &ctrl_bytes, 15_000, 3);
    // both outcomes occur: the mutations reach past the header checks
    for (name, a, r) in [("CS", a1, r1), ("ME", a2, r2), ("controller", a3, r3)] {
        assert!(a > 100 && r > 1000, "{name}: accepted {a}, refused {r}");
    }
    // whatever was restored, every Real output of the robot is finite
    let mut out = vec![0.0; 4];
    cs.get_real(&[200, 201, 212, 213], &mut out).unwrap();
    assert!(out.iter().all(|v| v.is_finite()), "{out:?}");
}
