//! Behaviour of the native model (issue: physics, solver, CLI): energy, events, the paper's
//! results, the active phase and convergence.

use shift_robot::model::scenario::{self, run_passive, Process};
use shift_robot::model::{Config, Inputs, Motion, Phase, ShiftRobot};
use shift_robot::ode::Tolerances;
use shift_robot::physics::detent::R_TABLE_STEP;
use shift_robot::physics::kinematics::{self, x_for_lever_angle, Mechanism};
use shift_robot::physics::{default_resources_dir, load_detent, Detent, DetentParams, DEG};
use std::sync::Arc;

fn shifter(params: DetentParams) -> Arc<Detent> {
    Arc::new(load_detent(&default_resources_dir().join("detent_profile.csv"), params).unwrap())
}

fn default_shifter() -> Arc<Detent> {
    shifter(DetentParams::default())
}

/// Push the lever with the rod to `q_push`, pull the rod back to `q_rod`, and lock: the lever is
/// left at rest at `q_push`, free of the self-lock block at `q_rod`.
fn free_lever(cfg: Config, det: Arc<Detent>, q_start: f64, q_push: f64, q_rod: f64) -> ShiftRobot {
    let p = cfg.robot;
    let x = |q: f64| x_for_lever_angle(&p, q);
    let mut m = ShiftRobot::new(
        cfg,
        det,
        Inputs {
            x: x(q_start),
            y: 0.0,
            locked: false,
        },
    )
    .unwrap();
    m.set_inputs(Inputs {
        x: x(q_push),
        y: 0.0,
        locked: false,
    })
    .unwrap();
    m.advance(0.01).unwrap();
    m.set_inputs(Inputs {
        x: x(q_rod),
        y: 0.0,
        locked: false,
    })
    .unwrap();
    m.advance(0.02).unwrap();
    m.set_inputs(Inputs {
        x: x(q_rod),
        y: 0.0,
        locked: true,
    })
    .unwrap();
    m
}

#[test]
fn frictionless_oscillation_in_d_basin_conserves_energy_to_1e_8() {
    let det = shifter(DetentParams {
        mu: 0.0,
        ..Default::default()
    });
    let tol = Tolerances {
        rel: 1e-10,
        abs: 1e-12,
    };
    for robot in [true, false] {
        let cfg = Config {
            robot_attached: robot,
            tol,
            ..Default::default()
        };
        let mut m = free_lever(cfg, det.clone(), 79.2 * DEG, 74.0 * DEG, 76.3 * DEG);
        assert!(matches!(m.state().motion, Motion::Slip(_)));
        let e0 = m.outputs().energy;
        let t0 = m.time();
        let mut worst: f64 = 0.0;
        let mut reversals = 0;
        let mut last_dir = 0.0;
        for k in 1..=1000 {
            m.advance(t0 + k as f64 * 1e-3).unwrap();
            let o = m.outputs();
            worst = worst.max(((o.energy - e0) / e0).abs());
            assert!(
                o.phi1 < 76.3 * DEG && o.phi1 > 70.8 * DEG,
                "stays in the D basin"
            );
            if o.phi1_dot.signum() != last_dir {
                reversals += 1;
                last_dir = o.phi1_dot.signum();
            }
            assert_eq!(o.dissipated_energy, 0.0);
        }
        assert!(reversals >= 6, "oscillates ({reversals} reversals)");
        assert!(worst < 1e-8, "robot {robot}: relative energy drift {worst}");
    }
}

#[test]
fn energy_plus_dissipated_is_constant_with_friction_and_impacts() {
    let cfg = Config {
        phi0: Process::ND.phi0(),
        limit_block_enabled: true,
        limit_block_joint_angle: scenario::joint_angle_for_lever(
            &Config::default(),
            Process::ND.phi0(),
            71.5 * DEG,
        ),
        tol: Tolerances {
            rel: 1e-10,
            abs: 1e-12,
        },
        ..Default::default()
    };
    let mut first = None;
    let mut worst: f64 = 0.0;
    let mut max_dissipated: f64 = 0.0;
    let out = run_passive(&cfg, default_shifter(), 2.0, 1e-3, |o| {
        let total = o.energy + o.dissipated_energy;
        let e0 = *first.get_or_insert(total);
        worst = worst.max((total - e0).abs() / e0.abs());
        max_dissipated = max_dissipated.max(o.dissipated_energy);
    })
    .unwrap();
    assert!(out.limit_hits >= 1 && out.settled);
    assert!(
        max_dissipated > 1e-3,
        "friction and the impact dissipate energy: {max_dissipated} J"
    );
    assert!(
        worst < 1e-8,
        "relative drift of energy + dissipated: {worst}"
    );
}

/// Time for the frictionless lever released at rest at q0 to reach q1 < q0, by quadrature of
/// energy conservation: t = ∫ sqrt(M / 2(E0 - Φ)) dq, Φ = V + U, with q = q0 - s² to remove the
/// endpoint singularity, Gauss–Legendre on each R-table cell.
fn fall_time(cfg: &Config, det: &Detent, x_lock: f64, q0: f64, q1: f64) -> f64 {
    let mech = Mechanism::Robot { x_lock };
    let phi = |q: f64| kinematics::inertia(&cfg.robot, mech, q).v + det.at(q).unwrap().energy;
    let e0 = phi(q0);
    let integrand = |s: f64| {
        let q = q0 - s * s;
        let m = kinematics::inertia(&cfg.robot, mech, q).m;
        if s == 0.0 {
            let h = 1e-7;
            let dphi = (phi(q0) - phi(q0 - h)) / h;
            return 2.0 * (m / (2.0 * dphi)).sqrt();
        }
        2.0 * s * (m / (2.0 * (e0 - phi(q)))).sqrt()
    };
    let (xg, wg) = gauss8();
    let (a0, _) = det.table.alpha_range();
    let node = |i: f64| a0 + det.params.offset + i * R_TABLE_STEP;
    // breakpoints in q: q0, every table node between, q1
    let mut qs = vec![q0];
    let mut i = ((q0 - node(0.0)) / R_TABLE_STEP).floor();
    while node(i) > q1 {
        if node(i) < q0 {
            qs.push(node(i));
        }
        i -= 1.0;
    }
    qs.push(q1);
    let mut t = 0.0;
    for w in qs.windows(2) {
        let (sa, sb) = ((q0 - w[0]).sqrt(), (q0 - w[1]).sqrt());
        let (c, h) = (0.5 * (sa + sb), 0.5 * (sb - sa));
        for k in 0..8 {
            t += h * wg[k] * integrand(c + h * xg[k]);
        }
    }
    t
}

fn gauss8() -> ([f64; 8], [f64; 8]) {
    let x = [
        -0.960_289_856_497_536_3,
        -0.796_666_477_413_626_7,
        -0.525_532_409_916_329,
        -0.183_434_642_495_649_8,
        0.183_434_642_495_649_8,
        0.525_532_409_916_329,
        0.796_666_477_413_626_7,
        0.960_289_856_497_536_3,
    ];
    let w = [
        0.101_228_536_290_376_26,
        0.222_381_034_453_374_47,
        0.313_706_645_877_887_3,
        0.362_683_783_378_362,
        0.362_683_783_378_362,
        0.313_706_645_877_887_3,
        0.222_381_034_453_374_47,
        0.101_228_536_290_376_26,
    ];
    (x, w)
}

#[test]
fn impact_on_limit_block_is_located_to_1e_10_s_of_the_energy_quadrature_time() {
    let det = shifter(DetentParams {
        mu: 0.0,
        ..Default::default()
    });
    let phi0 = Process::ND.phi0();
    let q_lim = 71.5 * DEG;
    let cfg = Config {
        phi0,
        limit_block_enabled: true,
        limit_block_joint_angle: scenario::joint_angle_for_lever(&Config::default(), phi0, q_lim),
        tol: Tolerances {
            rel: 1e-13,
            abs: 1e-15,
        },
        ..Default::default()
    };
    let expected = fall_time(&cfg, &det, x_for_lever_angle(&cfg.robot, phi0), phi0, q_lim);
    let mut m = ShiftRobot::new(cfg, det, Inputs::default()).unwrap();
    let mut t = 0.0;
    while m.state().limit_hits == 0 {
        t += 1e-3;
        m.advance(t).unwrap();
    }
    // the impact reversed the velocity at the block: find its time from the state
    let mut lo = t - 1e-3;
    let mut hi = t;
    // re-run with bisection on the end time to read the impact instant from the hit counter
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        let mut probe = ShiftRobot::new(
            m.config().clone(),
            Arc::new(m.detent().clone()),
            Inputs::default(),
        )
        .unwrap();
        probe.advance(mid).unwrap();
        if probe.state().limit_hits > 0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    assert!(
        (hi - expected).abs() < 1e-10,
        "impact at {hi}, quadrature {expected}, diff {}",
        hi - expected
    );
}

#[test]
fn resting_on_the_limit_block_ends_the_zeno_bounces() {
    let phi0 = Process::ND.phi0();
    let cfg = Config {
        phi0,
        limit_block_enabled: true,
        limit_block_joint_angle: scenario::joint_angle_for_lever(
            &Config::default(),
            phi0,
            70.5 * DEG,
        ),
        ..Default::default()
    };
    let out = run_passive(&cfg, default_shifter(), 5.0, f64::INFINITY, |_| {}).unwrap();
    assert!(out.settled, "terminates");
    assert_eq!(out.rest, "held by limit block");
    assert!(out.limit_hits > 3, "bounces accumulate: {}", out.limit_hits);
    assert!((out.final_angle_deg - 70.5).abs() < 1e-9);
    assert!(out.settle_time < 1.0);
}

#[test]
fn paper_table_with_robot_skips_d_in_nd_and_settles_in_target_otherwise() {
    let rows = scenario::paper_table(&Config::default(), default_shifter()).unwrap();
    let want = [("PR", "R"), ("RN", "N"), ("ND", "D"), ("DS", "S")];
    for ((p, with, without), (name, target)) in rows.iter().zip(want) {
        assert_eq!(p.name(), name);
        for o in [with, without] {
            assert!(
                o.settled && o.settle_time > 0.0 && o.settle_time < 2.0,
                "{name}: {o:?}"
            );
            assert_eq!(o.target_gear, target);
            assert_eq!(
                o.lock_hits + o.limit_hits,
                if o.robot_attached { o.lock_hits } else { 0 }
            );
        }
        assert_eq!(without.final_gear, target, "{name} without robot");
        assert!(!without.gear_skip);
        if name == "ND" {
            assert_eq!(with.final_gear, "S", "gear-skip over D into S");
            assert!(with.gear_skip);
        } else {
            assert_eq!(with.final_gear, target, "{name} with robot");
            assert!(!with.gear_skip);
        }
    }
}

#[test]
fn limit_block_sweep_in_nd_matches_fig_11() {
    let qs: Vec<f64> = [71.0, 71.5, 72.0, 72.5].iter().map(|d| d * DEG).collect();
    let rows = scenario::sweep_limit(&Config::default(), default_shifter(), &qs, || {}).unwrap();
    for r in &rows[..3] {
        assert_eq!(
            r.outcome.limit_hits, 1,
            "one impact at {}",
            r.lever_angle_deg
        );
        assert_eq!(r.outcome.final_gear, "D");
        assert!(!r.outcome.gear_skip && r.outcome.settled);
    }
    assert!(rows[0].outcome.settle_time > rows[1].outcome.settle_time);
    assert!(rows[1].outcome.settle_time > rows[2].outcome.settle_time);
    assert!(
        rows[3].secondary_collision,
        "secondary collision at 72.5 deg"
    );
    let best = scenario::best_position(&rows).unwrap();
    assert_eq!(best.lever_angle_deg, 72.0);
}

#[test]
fn pushing_from_n_across_the_crest_turns_resistance_into_driving_torque_and_locking_starts_nd() {
    let det = default_shifter();
    // tight tolerance: the locked run and the direct run take different steps
    let cfg = Config {
        tol: Tolerances {
            rel: 1e-11,
            abs: 1e-13,
        },
        ..Default::default()
    };
    let p = cfg.robot;
    let n_notch = det.gears[2].notch;
    let crest = det.crests[2];
    let x = |q: f64| x_for_lever_angle(&p, q);
    let mut m = ShiftRobot::new(
        cfg.clone(),
        det.clone(),
        Inputs {
            x: x(n_notch),
            y: 0.0,
            locked: false,
        },
    )
    .unwrap();
    let mut torques = Vec::new();
    let steps = 400;
    for k in 1..=steps {
        let q = n_notch + (76.3 * DEG - n_notch) * k as f64 / steps as f64;
        m.set_inputs(Inputs {
            x: x(q),
            y: 0.0,
            locked: false,
        })
        .unwrap();
        m.advance(k as f64 * 1e-3).unwrap();
        let o = m.outputs();
        assert!((o.phi1 - q).abs() < 1e-12, "lever follows the rod");
        torques.push((q, o.robot_torque));
    }
    // resistance: the robot must push toward smaller angles (negative torque) leaving N
    assert!(torques[0].1 < 0.0);
    let changes: Vec<f64> = torques
        .windows(2)
        .filter(|w| w[0].1.signum() != w[1].1.signum())
        .map(|w| w[1].0)
        .collect();
    assert_eq!(changes.len(), 1, "one sign change: {changes:?}");
    assert!(
        (changes[0] - crest).abs() < 1.5 * DEG,
        "sign change at {} deg, crest {} deg",
        changes[0] / DEG,
        crest / DEG
    );
    assert!(
        torques.last().unwrap().1 > 0.0,
        "past the crest the robot holds the lever back"
    );
    // locking at 76.3 deg starts the ND passive process: the same outcome as starting there
    m.set_inputs(Inputs {
        x: x(76.3 * DEG),
        y: 0.0,
        locked: true,
    })
    .unwrap();
    let t_lock = m.time();
    assert!((m.state().phi0 - 76.3 * DEG).abs() < 1e-12);
    while !m.state().settled {
        let t = m.time() + 0.05;
        m.advance(t).unwrap();
    }
    let direct = scenario::run_process(&cfg, det, Process::ND, true).unwrap();
    let o = m.outputs();
    assert!(o.gear_skip && o.gear == 4);
    assert!(
        (o.phi1 / DEG - direct.final_angle_deg).abs() < 1e-6,
        "{} vs {:?} state {:?}",
        o.phi1 / DEG,
        direct,
        m.state()
    );
    assert!(
        (m.state().settle_time - direct.settle_time).abs() < 1e-6,
        "{} vs {}",
        m.state().settle_time,
        direct.settle_time
    );
    assert!(m.time() > t_lock);
}

#[test]
fn final_angle_and_settle_time_converge_between_rel_tol_1e_8_and_1e_10() {
    let det = default_shifter();
    for p in Process::ALL {
        for robot in [true, false] {
            let run = |rel: f64| {
                let cfg = Config {
                    tol: Tolerances {
                        rel,
                        abs: rel * 1e-2,
                    },
                    ..Default::default()
                };
                scenario::run_process(&cfg, det.clone(), p, robot).unwrap()
            };
            let (a, b) = (run(1e-8), run(1e-10));
            assert!(
                (a.final_angle_deg - b.final_angle_deg).abs() < 1e-4,
                "{p:?} {robot}: {a:?} {b:?}"
            );
            assert!(
                (a.settle_time - b.settle_time).abs() < 1e-4,
                "{p:?} {robot}"
            );
            assert_eq!(a.final_gear, b.final_gear);
        }
    }
}

#[test]
fn leaving_the_profile_is_an_error_with_time_and_angle() {
    // a very stiff, frictionless spring throws the lever out of the plate's range
    let det = shifter(DetentParams {
        mu: 0.0,
        ..Default::default()
    });
    let cfg = Config {
        phi0: 70.4 * DEG,
        robot_attached: false,
        robot: shift_robot::physics::RobotParams {
            g: 60.0,
            ..Default::default()
        },
        ..Default::default()
    };
    let err = run_passive(&cfg, det, 5.0, f64::INFINITY, |_| {}).unwrap_err();
    let msg = err.to_string();
    assert!(
        msg.contains("leaves the plate profile's range") && msg.contains("t = "),
        "{msg}"
    );
}

#[test]
fn unlocking_while_moving_catches_the_lever_and_warns() {
    let mut m = ShiftRobot::new(
        Config {
            phi0: Process::ND.phi0(),
            ..Default::default()
        },
        default_shifter(),
        Inputs::default(),
    )
    .unwrap();
    m.advance(0.05).unwrap();
    assert!(m.outputs().phi1_dot.abs() > 0.1);
    let x = x_for_lever_angle(&m.config().robot, 80.0 * DEG);
    m.set_inputs(Inputs {
        x,
        y: 0.0,
        locked: false,
    })
    .unwrap();
    assert_eq!(m.outputs().phi1_dot, 0.0);
    assert!(m.take_warning().unwrap().contains("catches"));
    // the lever is held where it was caught: the active phase starts there, and the rod (at
    // 80 deg, behind the lever) does not move it
    let q = m.state().q;
    assert_eq!(m.state().phase, Phase::Active { q_hold: q });
    assert!(q < 76.3 * DEG);
    m.advance(0.1).unwrap();
    assert_eq!(m.state().q, q);
    assert_eq!(
        m.outputs().robot_torque,
        0.0,
        "the rod does not touch the lever"
    );
}

#[test]
fn sampled_outputs_fall_exactly_on_the_grid_across_chunks_and_events() {
    let cfg = Config {
        phi0: Process::ND.phi0(),
        ..Default::default()
    };
    let mut times = Vec::new();
    run_passive(&cfg, default_shifter(), 1.0, 1e-3, |o| times.push(o.time)).unwrap();
    assert!(times.len() > 500);
    for (k, t) in times.iter().enumerate() {
        assert!((t - k as f64 * 1e-3).abs() < 1e-12, "sample {k} at {t}");
    }
}
