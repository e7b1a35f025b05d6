//! The engine's own tests, on the small BouncingBall model: Co-Simulation at the exact bounce
//! times, early return, Co-Simulation Event Mode and its saved states, every machine state
//! restorable, Model Exchange, and messages that name no FMI function.

use super::instance::{CoSimulationOptions, FmuKind, Instance, MachineState, Status};
use super::machine::{Rules, FMI2, FMI3};
use crate::fmus::bouncing_ball::{exact_height, BouncingBall, H0};
use std::path::PathBuf;

type Ball = Instance<BouncingBall>;

fn ball(kind: FmuKind, rules: &'static Rules, cs: CoSimulationOptions) -> Ball {
    Instance::create(
        "ball",
        kind,
        rules,
        cs,
        "token".into(),
        PathBuf::new(),
        false,
    )
    .unwrap()
}

fn initialized(kind: FmuKind, rules: &'static Rules, cs: CoSimulationOptions) -> Ball {
    let mut b = ball(kind, rules, cs);
    b.setup_experiment(None, 0.0, None).unwrap();
    b.enter_initialization_mode().unwrap();
    b.exit_initialization_mode().unwrap();
    b
}

fn height(b: &mut Ball) -> f64 {
    let mut h = [0.0];
    b.get_real(&[1], &mut h).unwrap();
    h[0]
}

const EARLY_EVENTS: CoSimulationOptions = CoSimulationOptions {
    event_mode_used: true,
    early_return_allowed: true,
};

#[test]
fn co_simulation_follows_the_exact_bounces_in_both_versions() {
    for rules in [&FMI2, &FMI3] {
        let mut b = initialized(FmuKind::CoSimulation, rules, CoSimulationOptions::default());
        for k in 0..300 {
            b.do_step(k as f64 * 0.01, 0.01).unwrap();
            let t = (k + 1) as f64 * 0.01;
            let h = height(&mut b);
            assert!(
                (h - exact_height(t)).abs() < 1e-9,
                "t = {t}: {h} vs {}",
                exact_height(t)
            );
        }
    }
}

#[test]
fn with_early_return_a_step_ends_at_the_first_bounce() {
    let cs = CoSimulationOptions {
        event_mode_used: false,
        early_return_allowed: true,
    };
    let mut b = initialized(FmuKind::CoSimulation, &FMI3, cs);
    let t1 = (2.0 * H0 / 9.81f64).sqrt();
    let te = b.step(0.0, 1.0).unwrap().expect("an early return");
    assert!((te - t1).abs() < 1e-12);
    assert_eq!(b.time(), te);
    assert_eq!(
        b.state,
        MachineState::StepMode,
        "without event mode it stays in step mode"
    );
}

#[test]
fn co_simulation_event_mode_is_entered_and_left_by_its_own_rules() {
    let mut b = initialized(FmuKind::CoSimulation, &FMI3, EARLY_EVENTS);
    assert_eq!(
        b.state,
        MachineState::EventMode,
        "with event mode used it starts there"
    );
    b.check(super::machine::Api::DoStep).unwrap_err();
    b.update_discrete_states().unwrap();
    b.enter_step_mode().unwrap();
    assert_eq!(b.state, MachineState::StepMode);
    let te = b.step(0.0, 1.0).unwrap().unwrap();
    b.check(super::machine::Api::EnterEventMode).unwrap();
    b.enter_event_mode().unwrap();
    assert_eq!((b.state, b.time()), (MachineState::EventMode, te));
    // an FMI 2.0 Co-Simulation instance has no event mode
    let b2 = initialized(FmuKind::CoSimulation, &FMI2, CoSimulationOptions::default());
    let e = b2.check(super::machine::Api::EnterEventMode).unwrap_err();
    assert!(e.text.contains("not available"), "{}", e.text);
}

#[test]
fn a_state_saved_in_co_simulation_event_mode_restores_into_a_fresh_instance() {
    let mut a = initialized(FmuKind::CoSimulation, &FMI3, EARLY_EVENTS);
    a.update_discrete_states().unwrap();
    a.enter_step_mode().unwrap();
    let te = a.step(0.0, 1.0).unwrap().unwrap();
    a.enter_event_mode().unwrap();
    let bytes = a.serialize(&a.snapshot());
    let mut b = ball(FmuKind::CoSimulation, &FMI3, EARLY_EVENTS);
    let h = b.deserialize_state(&bytes, 0).unwrap();
    b.set_fmu_state(h).unwrap();
    assert_eq!((b.state, b.time()), (MachineState::EventMode, te));
    for i in [&mut a, &mut b] {
        i.update_discrete_states().unwrap();
        i.enter_step_mode().unwrap();
        let mut t = te;
        while t < 3.0 {
            t = i
                .step(t, (3.0 - t).min(0.01))
                .unwrap()
                .unwrap_or(t + (3.0 - t).min(0.01));
        }
    }
    assert_eq!(height(&mut a).to_bits(), height(&mut b).to_bits());
    assert_eq!(height(&mut b), 0.0, "the ball rests by 3 s");
}

#[test]
fn every_machine_state_of_each_version_survives_serialization() {
    use MachineState::*;
    for rules in [&FMI2, &FMI3] {
        for kind in [FmuKind::CoSimulation, FmuKind::ModelExchange] {
            for state in MachineState::ALL {
                if !rules.has_state(kind, state) {
                    continue;
                }
                let mut a = initialized(kind, rules, EARLY_EVENTS);
                a.state = state;
                let bytes = a.serialize(&a.snapshot());
                let mut b = ball(kind, rules, EARLY_EVENTS);
                let h = b.deserialize_state(&bytes, 0).unwrap_or_else(|e| {
                    panic!("{:?} {kind:?} {state:?}: {}", rules.version, e.text)
                });
                b.set_fmu_state(h).unwrap();
                assert_eq!(b.state, state);
            }
            // and a state the interface does not have is refused with its name
            let mut a = initialized(kind, rules, EARLY_EVENTS);
            a.state = match kind {
                FmuKind::CoSimulation => ContinuousTimeMode,
                FmuKind::ModelExchange => StepMode,
            };
            let bytes = a.serialize(&a.snapshot());
            let e = ball(kind, rules, EARLY_EVENTS)
                .deserialize_state(&bytes, 0)
                .unwrap_err();
            assert!(
                e.text.contains("cannot") || e.text.contains("not one"),
                "{}",
                e.text
            );
        }
    }
}

#[test]
fn model_exchange_gives_the_derivatives_indicator_and_the_bounce() {
    let mut b = initialized(
        FmuKind::ModelExchange,
        &FMI2,
        CoSimulationOptions::default(),
    );
    b.update_discrete_states().unwrap();
    b.enter_continuous_time_mode().unwrap();
    let (mut x, mut dx, mut z) = ([0.0; 2], [0.0; 2], [0.0]);
    b.get_continuous_states(&mut x).unwrap();
    b.get_derivatives(&mut dx).unwrap();
    assert_eq!((x, dx), ([1.0, 0.0], [0.0, -9.81]));
    // the importer's integrator reaches the ground
    b.set_time(0.5).unwrap();
    b.set_continuous_states(&[-1e-9, -4.4]).unwrap();
    b.get_event_indicators(&mut z).unwrap();
    assert!(z[0] < 0.0);
    b.enter_event_mode().unwrap();
    let info = b.update_discrete_states().unwrap();
    assert!(info.values_changed);
    b.get_continuous_states(&mut x).unwrap();
    assert!((x[1] - 0.7 * 4.4).abs() < 1e-12 && x[0] > 0.0, "{x:?}");
}

#[test]
fn engine_messages_name_no_fmi_function() {
    let mut b = initialized(FmuKind::CoSimulation, &FMI2, CoSimulationOptions::default());
    let errors = [
        b.step(0.5, 0.01).unwrap_err(),
        b.set_real(&[5], &[1.0]).unwrap_err(),
        b.get_real(&[99], &mut [0.0]).unwrap_err(),
        b.check(super::machine::Api::SetupExperiment).unwrap_err(),
        b.set_fmu_state(12345).unwrap_err(),
        b.deserialize_state(b"garbage", 0).unwrap_err(),
    ];
    for e in errors {
        assert_eq!(e.status, Status::Error);
        assert!(
            !e.text.contains("fmi2") && !e.text.contains("fmi3"),
            "{}",
            e.text
        );
    }
}

#[test]
fn a_value_outside_a_row_s_range_is_refused_at_the_set_and_in_a_saved_state() {
    let mut b = ball(FmuKind::CoSimulation, &FMI2, CoSimulationOptions::default());
    // e (value reference 6) lies in [0, 1]
    let e = b.set_real(&[6], &[1.5]).unwrap_err();
    assert!(
        e.text.contains("`e`") && e.text.contains("outside its range [0, 1]"),
        "{}",
        e.text
    );
    b.set_real(&[6], &[0.5]).unwrap();
    // a saved state that holds an out-of-range value is refused on deserialization
    let mut bytes = b.serialize(&b.snapshot());
    let half = 0.5f64.to_le_bytes();
    let at = bytes
        .windows(8)
        .position(|w| w == half)
        .expect("e in the state");
    bytes[at..at + 8].copy_from_slice(&2.5f64.to_le_bytes());
    let e = b.deserialize_state(&bytes, 0).unwrap_err();
    assert!(
        e.text.contains("setting.e") && e.text.contains("outside its range"),
        "{}",
        e.text
    );
}
