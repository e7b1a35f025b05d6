//! The rig's test sequence run natively: the rig controller coupled in-process to the robot.
//! Checked against the physics: the gear-skip of the paper's section 8 without the limit block,
//! every shift in its target with the block at the best position of the limit-block sweep, and
//! each shift against the model's own passive process from the measured release angle.

use shift_robot::model::scenario::{best_position, run_passive, sweep_limit};
use shift_robot::model::{Config, ShiftRobot};
use shift_robot::physics::{default_resources_dir, load_detent, Detent, DetentParams, DEG};
use shift_robot::rig::system::{robot_at_start, run};
use shift_robot::rig::{RigController, RigParams, ShiftRecord, Stage};
use std::sync::Arc;

fn detent() -> Arc<Detent> {
    Arc::new(
        load_detent(
            &default_resources_dir().join("detent_profile.csv"),
            DetentParams::default(),
        )
        .unwrap(),
    )
}

/// The limit block at the position sweep-limit recommends (71° to 72.5° by 0.25°), as a joint
/// angle.
fn best_block(det: &Arc<Detent>) -> f64 {
    let angles: Vec<f64> = (0..7).map(|k| (71.0 + 0.25 * k as f64) * DEG).collect();
    let rows = sweep_limit(&Config::default(), det.clone(), &angles, || {}).unwrap();
    best_position(&rows).unwrap().joint_angle_deg * DEG
}

fn rig(det: &Arc<Detent>, limit: Option<f64>, h: f64) -> (RigController, ShiftRobot) {
    rig_with(&Config::default(), det, limit, h)
}

fn rig_with(
    cfg: &Config,
    det: &Arc<Detent>,
    limit: Option<f64>,
    h: f64,
) -> (RigController, ShiftRobot) {
    let params = RigParams {
        crests: det.crests.clone().try_into().unwrap(),
        ..RigParams::default()
    };
    let mut robot = robot_at_start(cfg, det.clone(), 0, limit).unwrap();
    let mut ctrl = RigController::new(params, 0.0, robot.outputs().phi1).unwrap();
    run(&mut robot, &mut ctrl, h, 30.0, |_| {}).unwrap();
    (ctrl, robot)
}

fn gears(r: &[ShiftRecord]) -> Vec<(usize, usize, usize, bool)> {
    r.iter()
        .map(|s| (s.from, s.to, s.gear_reached, s.gear_skip))
        .collect()
}

#[test]
fn rig_without_limit_block_finds_the_nd_gear_skip_and_ends_the_sequence_there() {
    let det = detent();
    for h in [1e-3, 5e-3] {
        let (ctrl, _) = rig(&det, None, h);
        assert_eq!(ctrl.stage, Stage::Done, "h = {h}");
        assert_eq!(
            gears(&ctrl.records),
            vec![(0, 1, 1, false), (1, 2, 2, false), (2, 3, 4, true)],
            "h = {h}"
        );
    }
}

#[test]
fn rig_with_the_block_at_the_best_sweep_position_lands_every_shift_in_its_target() {
    let det = detent();
    let block = best_block(&det);
    for h in [1e-3, 5e-3] {
        let (ctrl, _) = rig(&det, Some(block), h);
        assert_eq!(ctrl.stage, Stage::Done);
        assert_eq!(
            gears(&ctrl.records),
            vec![
                (0, 1, 1, false),
                (1, 2, 2, false),
                (2, 3, 3, false),
                (3, 4, 4, false)
            ],
            "h = {h}"
        );
    }
}

#[test]
fn each_rig_shift_matches_the_models_passive_process_from_its_release_angle() {
    // the rig measures the release, the rest angle and the settle time; the model run alone
    // from rest at the release angle must give the same rest angle and a settle time the rig's
    // sampled rest detection reaches within two communication steps (both paths at
    // rel_tol = 1e-11, so that their agreement is not limited by the default tolerance)
    let det = detent();
    let h = 1e-3;
    let mut tight = Config::default();
    tight.tol.rel = 1e-11;
    for limit in [None, Some(best_block(&det))] {
        let (ctrl, _) = rig_with(&tight, &det, limit, h);
        for r in &ctrl.records {
            let cfg = Config {
                phi0: r.released_at,
                limit_block_enabled: limit.is_some(),
                limit_block_joint_angle: limit.unwrap_or(tight.limit_block_joint_angle),
                ..tight.clone()
            };
            let mut trace = Vec::new();
            let alone = run_passive(&cfg, det.clone(), 3.0, 1e-4, |o| {
                trace.push((o.time, o.phi1))
            })
            .unwrap();
            assert!(
                (alone.final_angle_deg - r.rest_angle / DEG).abs() < 1e-6,
                "{limit:?} shift {}->{}: rest {} deg, model {} deg",
                r.from,
                r.to,
                r.rest_angle / DEG,
                alone.final_angle_deg
            );
            // never more than two steps late; when early, the model's lever moves slower than
            // rest_speed from the rig's rest instant to its own
            let early = alone.settle_time - r.settle_time;
            assert!(
                early >= -2.0 * h - 1e-9,
                "{limit:?} shift {}->{}: rig settle {} s, model {} s",
                r.from,
                r.to,
                r.settle_time,
                alone.settle_time
            );
            if early > 0.0 {
                let at = trace
                    .iter()
                    .min_by(|a, b| {
                        (a.0 - r.settle_time)
                            .abs()
                            .total_cmp(&(b.0 - r.settle_time).abs())
                    })
                    .unwrap();
                let moved = (alone.final_angle_deg * DEG - at.1).abs();
                assert!(
                    moved <= RigParams::default().rest_speed * (early + 1e-4),
                    "{limit:?} shift {}->{}: the lever still moved {moved} rad after the rig's rest",
                    r.from,
                    r.to
                );
            }
            assert!(r.peak_effort > 1.0, "the rod met the detent's resistance");
        }
    }
}

#[test]
fn communication_steps_of_1_ms_and_5_ms_agree_on_the_gears_and_the_displacements() {
    let det = detent();
    for limit in [None, Some(best_block(&det))] {
        let (a, _) = rig(&det, limit, 1e-3);
        let (b, _) = rig(&det, limit, 5e-3);
        assert_eq!(gears(&a.records), gears(&b.records));
        for (x, y) in a.records.iter().zip(&b.records) {
            // the release is sampled: 5 ms of push at 40 mm/s moves the lever by about 0.01 deg
            assert!((x.released_at - y.released_at).abs() < 0.03 * DEG);
            assert!((x.displacement - y.displacement).abs() < 0.1 * DEG);
        }
    }
}

#[test]
fn the_controllers_characteristic_sweep_reproduces_the_quasi_static_characteristic() {
    use shift_robot::model::quality::{characteristic, Characteristic};
    let det = detent();
    let cfg = Config::default();
    let params = RigParams {
        crests: det.crests.clone().try_into().unwrap(),
        characteristic: true,
        characteristic_end: det.gears[4].notch,
        ..RigParams::default()
    };
    let mut robot = robot_at_start(&cfg, det.clone(), 0, None).unwrap();
    let mut ctrl = RigController::new(params, 0.0, robot.outputs().phi1).unwrap();
    let mut points = Vec::new();
    run(&mut robot, &mut ctrl, 1e-3, 30.0, |s| {
        if s.stage == Stage::Sweep {
            points.push((s.robot.phi1, -s.robot.robot_torque));
        }
    })
    .unwrap();
    assert_eq!(ctrl.stage, Stage::Done, "{:?}", ctrl.message);
    assert!(ctrl.records.is_empty(), "a sweep never releases");
    let end = points.last().unwrap().0;
    assert!(
        (end - det.gears[4].notch).abs() < 0.01 * DEG,
        "ends in S's notch"
    );
    let swept = Characteristic::from_points(points, &det.gears).unwrap();
    let want = characteristic(&cfg.robot, &det).unwrap();
    assert_eq!(swept.transitions.len(), 4);
    for (got, want) in swept.transitions.iter().zip(&want.transitions) {
        for (name, g, w) in [
            ("peak", got.peak_effort_nm, want.peak_effort_nm),
            ("min", got.min_effort_nm, want.min_effort_nm),
            ("snap", got.snap_ratio, want.snap_ratio),
            ("climb", got.climb_work_j, want.climb_work_j),
        ] {
            assert!(
                (g - w).abs() <= 0.01 * w.abs() + 0.02,
                "{}->{} {name}: sweep {g}, quasi-static {w}",
                want.from,
                want.to
            );
        }
    }
}

#[test]
fn a_characteristic_sweep_that_would_not_go_toward_s_is_a_fault_with_a_message() {
    let det = detent();
    let params = RigParams {
        crests: det.crests.clone().try_into().unwrap(),
        characteristic: true,
        characteristic_end: 100.0 * DEG,
        ..RigParams::default()
    };
    let mut robot = robot_at_start(&Config::default(), det.clone(), 0, None).unwrap();
    let mut ctrl = RigController::new(params, 0.0, robot.outputs().phi1).unwrap();
    run(&mut robot, &mut ctrl, 1e-3, 5.0, |_| {}).unwrap();
    assert_eq!(ctrl.stage, Stage::Fault);
    assert!(ctrl.command().locked);
    let m = ctrl.take_message().unwrap();
    assert!(m.contains("characteristic_end = 100.000 deg"), "{m}");
}
