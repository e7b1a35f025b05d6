//! Calibration from a measured push: the model's quasi-static push effort, and the fit of
//! detent_k, detent_x0, mu and detent_offset back from an effort curve made by the model.

use shift_robot::model::calibration::{fit_detent, push_effort, EffortPoint};
use shift_robot::model::scenario::{self, Push};
use shift_robot::model::{Config, Outputs};
use shift_robot::physics::{
    default_resources_dir, Detent, DetentParams, Profile, RobotParams, DEG,
};
use shift_robot::random::Random;
use std::sync::Arc;

fn plate() -> Profile {
    Profile::load(&default_resources_dir().join("detent_profile.csv")).unwrap()
}

/// The shifter the "measurement" is made on: the shipped plate with other detent parameters.
fn true_params() -> DetentParams {
    DetentParams {
        k: 11_000.0,
        x0: 0.0046,
        mu: 0.12,
        offset: 23.5 * DEG,
        ..Default::default()
    }
}

/// A rig's slow push over the whole plate and back: lever angles every 0.05 deg from 68 to 93
/// deg, toward S and toward P, with Gaussian noise of `noise` N m on the effort.
fn measured_push(p: DetentParams, noise: f64, seed: u64) -> Vec<EffortPoint> {
    let det = Detent::new(&plate(), p).unwrap();
    let robot = RobotParams::default();
    let mut rng = Random::new(seed);
    let mut out = Vec::new();
    for direction in [-1.0, 1.0] {
        for i in 0..=500 {
            let q = (68.0 + 0.05 * i as f64) * DEG;
            let e = push_effort(&robot, &det, q, direction).unwrap();
            out.push(EffortPoint {
                lever_angle: q,
                effort: e + noise * rng.normal(),
                direction,
            });
        }
    }
    out
}

/// Starting values 20 % off the truth, in the directions that make it hardest (all at once).
fn start_20_percent_off() -> DetentParams {
    let t = true_params();
    DetentParams {
        k: t.k * 1.2,
        x0: t.x0 * 0.8,
        mu: t.mu * 1.2,
        offset: t.offset * 0.8,
        ..t
    }
}

fn nominal_table() -> Detent {
    Detent::new(&plate(), DetentParams::default()).unwrap()
}

#[test]
fn push_effort_is_the_models_robot_torque_during_an_active_push() {
    let det = Arc::new(nominal_table());
    let robot = RobotParams::default();
    let mut samples: Vec<Outputs> = Vec::new();
    let push = Push {
        from: 88.0 * DEG,
        lock: 71.0 * DEG,
        speed: 10.0 * DEG,
    };
    scenario::run_push(&Config::default(), det.clone(), push, 3.0, 1e-3, |o| {
        samples.push(*o)
    })
    .unwrap();
    let pushing: Vec<&Outputs> = samples
        .iter()
        .filter(|o| o.robot_torque != 0.0 && o.phi1 > 71.5 * DEG)
        .collect();
    assert!(pushing.len() > 1000, "{} pushing samples", pushing.len());
    for o in pushing {
        let e = push_effort(&robot, &det, o.phi1, -1.0).unwrap();
        assert!(
            (o.robot_torque - e).abs() < 1e-9,
            "at {}: {} against {e}",
            o.phi1 / DEG,
            o.robot_torque
        );
    }
}

#[test]
fn fit_recovers_the_parameters_of_a_noiseless_push_to_1e_6_from_20_percent_off() {
    let data = measured_push(true_params(), 0.0, 1);
    let fit = fit_detent(
        &RobotParams::default(),
        &nominal_table(),
        start_20_percent_off(),
        &data,
    )
    .unwrap();
    assert!(fit.held.is_empty(), "held {:?}", fit.held);
    let t = true_params();
    for (got, want) in [
        (fit.params.k, t.k),
        (fit.params.x0, t.x0),
        (fit.params.mu, t.mu),
        (fit.params.offset, t.offset),
    ] {
        assert!(((got - want) / want).abs() < 1e-6, "{got} against {want}");
    }
    assert!(fit.rms_residual < 1e-9, "residual {}", fit.rms_residual);
}

#[test]
fn fit_recovers_the_parameters_of_a_noisy_push_to_1_percent_with_honest_standard_errors() {
    let t = true_params();
    for seed in 1..=3 {
        let data = measured_push(t, 0.05, seed);
        let fit = fit_detent(
            &RobotParams::default(),
            &nominal_table(),
            start_20_percent_off(),
            &data,
        )
        .unwrap();
        let truth = [t.k, t.x0, t.mu, t.offset];
        for (est, want) in fit.estimates.iter().zip(truth) {
            let err = (est.value - want).abs();
            assert!(
                err / want < 0.01,
                "seed {seed}: {} = {} against {want}",
                est.name,
                est.value
            );
            // the truth lies within five standard errors
            assert!(
                err < 5.0 * est.std_error.unwrap(),
                "seed {seed}: {} off by {err}, se {:?}",
                est.name,
                est.std_error
            );
        }
        // the residual is the noise
        assert!(
            (fit.rms_residual / 0.05 - 1.0).abs() < 0.1,
            "rms {}",
            fit.rms_residual
        );
    }
}

#[test]
fn a_push_that_covers_no_notch_holds_the_offset_and_says_so() {
    // a short stretch of one flank: the offset trades against the spring and is not fixed
    let data: Vec<EffortPoint> = measured_push(true_params(), 0.05, 4)
        .into_iter()
        .filter(|p| p.lever_angle > 80.0 * DEG && p.lever_angle < 80.6 * DEG)
        .collect();
    let start = DetentParams {
        offset: true_params().offset,
        ..start_20_percent_off()
    };
    let fit = fit_detent(&RobotParams::default(), &nominal_table(), start, &data).unwrap();
    assert_eq!(fit.held, ["detent_offset"]);
    assert_eq!(fit.params.offset, true_params().offset);
}

#[test]
fn a_push_at_one_lever_angle_is_refused_not_given_standard_errors_of_zero() {
    // both directions measured again and again at 80 deg only: two efforts cannot fix three
    // parameters, and the normal matrix's inverse would be rounding noise (it printed +- 0)
    let at_80: Vec<EffortPoint> = measured_push(true_params(), 0.0, 1)
        .into_iter()
        .filter(|p| (p.lever_angle / DEG - 80.0).abs() < 1e-9)
        .collect();
    assert_eq!(at_80.len(), 2);
    let mut rng = Random::new(7);
    let data: Vec<EffortPoint> = (0..50)
        .flat_map(|_| at_80.iter())
        .map(|p| EffortPoint {
            effort: p.effort + 0.05 * rng.normal(),
            ..*p
        })
        .collect();
    let e = fit_detent(
        &RobotParams::default(),
        &nominal_table(),
        DetentParams::default(),
        &data,
    )
    .unwrap_err();
    assert!(
        e.starts_with("the data do not fix detent_k, detent_x0 and mu together"),
        "{e}"
    );
}

#[test]
fn a_push_too_short_to_tell_which_notch_the_ball_is_in_is_refused_naming_both_offsets() {
    // 79 to 80 deg of the push: the flank there fits the truth and an offset a notch away
    // (6.3 deg more) to within 20 residual variances, and the answer would be a coin toss (on
    // the shipped sample push cut to 78 to 80 deg the fit picked the wrong one, with a standard
    // error of 0.002 deg); from 77 deg the push tells them apart
    let push = measured_push(true_params(), 0.05, 4);
    let from = |deg: f64| -> Vec<EffortPoint> {
        push.iter()
            .copied()
            .filter(|p| p.lever_angle >= deg * DEG && p.lever_angle <= 80.0 * DEG)
            .collect()
    };
    let fit = |data: &[EffortPoint]| {
        fit_detent(
            &RobotParams::default(),
            &nominal_table(),
            DetentParams::default(),
            data,
        )
    };
    let e = fit(&from(79.0)).unwrap_err();
    assert!(
        e.starts_with("the push fits detent_offset = 23.50 deg and 29.78 deg about equally well"),
        "{e}"
    );
    let longer = fit(&from(77.0)).unwrap();
    assert!(longer.held.is_empty());
    assert!((longer.params.offset - true_params().offset).abs() < 0.01 * DEG);
}
