//! Behaviour of the native model (issue: physics, solver, CLI): energy, events, the paper's
//! results, the active phase and convergence.

use shift_robot::model::scenario::{self, run_passive, Process};
use shift_robot::model::{Config, Inputs, Motion, Phase, ShiftRobot, Stop};
use shift_robot::ode::Tolerances;
use shift_robot::physics::detent::R_TABLE_STEP;
use shift_robot::physics::kinematics::{self, x_for_lever_angle, BaseAccel, Mechanism};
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
            ..Inputs::default()
        },
    )
    .unwrap();
    m.set_inputs(Inputs {
        x: x(q_push),
        y: 0.0,
        locked: false,
        ..Inputs::default()
    })
    .unwrap();
    m.advance(0.01).unwrap();
    m.set_inputs(Inputs {
        x: x(q_rod),
        y: 0.0,
        locked: false,
        ..Inputs::default()
    })
    .unwrap();
    m.advance(0.02).unwrap();
    m.set_inputs(Inputs {
        x: x(q_rod),
        y: 0.0,
        locked: true,
        ..Inputs::default()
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
    let phi = |q: f64| {
        kinematics::inertia(&cfg.robot, mech, q, Default::default()).v + det.at(q).unwrap().energy
    };
    let e0 = phi(q0);
    let integrand = |s: f64| {
        let q = q0 - s * s;
        let m = kinematics::inertia(&cfg.robot, mech, q, Default::default()).m;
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
fn resting_on_the_limit_block_ends_the_zeno_bounces_whatever_the_rest_speed() {
    // at the default rest_speed (1e-4) the bounces end there; far below it they end where a
    // rebound can no longer lift the lever off the block in floating point (with 1e-8 the lever
    // used to pass through the block after 16 bounces)
    let phi0 = Process::ND.phi0();
    for rest_speed in [1e-4, 1e-8, 1e-12, 1e-300] {
        let cfg = Config {
            phi0,
            limit_block_enabled: true,
            limit_block_joint_angle: scenario::joint_angle_for_lever(
                &Config::default(),
                phi0,
                70.5 * DEG,
            ),
            rest_speed,
            ..Default::default()
        };
        let out = run_passive(&cfg, default_shifter(), 5.0, f64::INFINITY, |_| {}).unwrap();
        let case = format!("rest_speed {rest_speed:e}: {out:?}");
        assert!(out.settled, "terminates: {case}");
        assert_eq!(out.rest, "held by limit block", "{case}");
        assert!(out.limit_hits > 3, "bounces accumulate: {case}");
        assert!((out.final_angle_deg - 70.5).abs() < 1e-9, "{case}");
        assert!(out.settle_time < 1.0, "{case}");
    }
}

#[test]
fn no_stop_is_passed_through_however_small_the_rest_speed() {
    let det = default_shifter();
    let (lo, hi) = det.end_stops();
    for rest_speed in [1e-4, 1e-8, 1e-300] {
        for p in Process::ALL {
            let phi0 = p.phi0();
            // the robot with no block, with a block 2 and 5.5 deg below phi0, and the lever alone
            for (robot, block) in [
                (true, None),
                (true, Some(2.0)),
                (true, Some(5.5)),
                (false, None),
            ] {
                // at rest, and on a base thrown either way onto the end stops
                for ax in [0.0, -200.0, 200.0] {
                    let cfg = Config {
                        phi0,
                        rest_speed,
                        robot_attached: robot,
                        limit_block_enabled: block.is_some(),
                        limit_block_joint_angle: block.map_or(
                            Config::default().limit_block_joint_angle,
                            |b| {
                                scenario::joint_angle_for_lever(
                                    &Config::default(),
                                    phi0,
                                    phi0 - b * DEG,
                                )
                            },
                        ),
                        ..Default::default()
                    };
                    let case = format!(
                        "rest_speed {rest_speed:e} {p:?} robot {robot} block {block:?} ax {ax}"
                    );
                    let mut worst = f64::NEG_INFINITY;
                    let base = BaseAccel { ax, ay: 0.0 };
                    let out = scenario::run_passive_on(&cfg, det.clone(), base, 3.0, 1e-4, |o| {
                        let mut beyond = (o.phi1 - hi).max(lo - o.phi1);
                        if robot {
                            beyond = beyond.max(o.phi1 - phi0);
                        }
                        if cfg.limit_block_enabled {
                            beyond = beyond.max(o.joint_angle - cfg.limit_block_joint_angle);
                        }
                        worst = worst.max(beyond);
                    })
                    .unwrap_or_else(|e| panic!("{case}: {e}"));
                    assert!(
                        worst <= 1e-9,
                        "{case}: {worst:e} rad beyond a stop ({out:?})"
                    );
                    assert!(out.settled, "{case}: {out:?}");
                }
            }
        }
    }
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
            ..Inputs::default()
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
            ..Inputs::default()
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
        ..Inputs::default()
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

/// Every process, with the robot and without it, at the tolerances `tol`.
fn every_process(tol: Tolerances) -> Vec<(String, scenario::Outcome)> {
    let det = default_shifter();
    let cfg = Config {
        tol,
        ..Default::default()
    };
    let mut runs = Vec::new();
    for p in Process::ALL {
        for robot in [true, false] {
            let case = format!("{p:?} robot {robot} {tol:?}");
            let out = scenario::run_process(&cfg, det.clone(), p, robot)
                .unwrap_or_else(|e| panic!("{case}: {e}"));
            runs.push((case, out));
        }
    }
    runs
}

/// Each run of `a` ends as the same run of `b`: the same gear, the final angle and the settle
/// time within 1e-4.
fn assert_every_run_ends_alike(
    a: &[(String, scenario::Outcome)],
    b: &[(String, scenario::Outcome)],
) {
    for ((case, x), (_, y)) in a.iter().zip(b) {
        assert_eq!(x.final_gear, y.final_gear, "{case}");
        assert!(
            (x.final_angle_deg - y.final_angle_deg).abs() < 1e-4
                && (x.settle_time - y.settle_time).abs() < 1e-4,
            "{case}: {x:?} {y:?}"
        );
    }
}

#[test]
fn final_angle_and_settle_time_converge_between_rel_tol_1e_8_and_1e_10() {
    let tol = |rel: f64| Tolerances {
        rel,
        abs: rel * 1e-2,
    };
    assert_every_run_ends_alike(&every_process(tol(1e-8)), &every_process(tol(1e-10)));
}

#[test]
fn an_absolute_tolerance_down_to_the_smallest_double_gives_every_process_of_the_default_one() {
    // a state at zero with a nonzero rate once made the first step underflow at t = 0
    let nominal = every_process(Tolerances::default());
    for abs in [1e-21, 1e-100, 1e-300, 5e-324] {
        let tiny = every_process(Tolerances {
            abs,
            ..Tolerances::default()
        });
        assert_every_run_ends_alike(&tiny, &nominal);
    }
}

#[test]
fn a_lever_thrown_past_s_bounces_on_the_end_stop_and_rests_against_it() {
    // a frictionless lever alone under strong gravity from DS runs past S into the housing's
    // stop: it rebounds with the stop's restitution, comes to rest on it, and energy balances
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
    let (stop_s, _) = det.end_stops();
    let mut m = ShiftRobot::new(cfg, det.clone(), Inputs::default()).unwrap();
    let e0 = m.outputs().energy;
    let mut speeds = Vec::new();
    let mut hits = 0;
    while m.time() < 5.0 && !m.state().settled {
        m.advance_to_event(5.0).unwrap();
        let o = m.outputs();
        if o.end_stop_hits > hits {
            hits = o.end_stop_hits;
            speeds.push(o.phi1_dot);
        }
        let balance = o.energy + o.dissipated_energy - e0;
        assert!(balance.abs() < 1e-7 * e0.abs(), "energy off by {balance} J");
    }
    let s = m.state();
    assert!(s.settled && s.end_hits >= 2, "{s:?}");
    assert_eq!(s.motion, Motion::Resting(Stop::EndS));
    assert_eq!(s.q, stop_s);
    // each rebound leaves at the stop's restitution times the speed it came in with
    let e = det.params.end_stop_restitution;
    // (frictionless flight between the hits returns at the speed it left with, to the dense
    // output's accuracy)
    for w in speeds.windows(2).filter(|w| w[1] > 0.0) {
        assert!((w[1] / w[0] - e).abs() < 1e-5, "{speeds:?}");
    }
    assert_eq!(
        m.outputs().gear,
        4,
        "past S's crest side it is still gear S"
    );
}

#[test]
fn a_base_acceleration_along_minus_x_runs_nd_past_s_onto_the_end_stop() {
    // issue 16: 1 m/s2 along -X turns ND's skip into S into a run past S
    let det = shifter(DetentParams::default());
    let cfg = Config {
        phi0: Process::ND.phi0(),
        ..Default::default()
    };
    let at_rest = scenario::run_passive(&cfg, det.clone(), 3.0, f64::INFINITY, |_| {}).unwrap();
    assert_eq!(
        (at_rest.final_gear.as_str(), at_rest.end_stop_hits),
        ("S", 0)
    );
    let inputs = Inputs {
        base: BaseAccel { ax: -1.0, ay: 0.0 },
        ..Inputs::default()
    };
    let mut m = ShiftRobot::new(cfg, det.clone(), inputs).unwrap();
    m.advance(3.0).unwrap();
    let s = m.state();
    assert!(s.end_hits >= 1, "{s:?}");
    assert!(s.settled, "friction holds it near the stop");
    let s_notch = det.gears[4].notch;
    assert!(
        s.q < s_notch - 3.0 * DEG && s.q >= det.end_stops().0,
        "{s:?}"
    );
}

#[test]
fn a_ramped_base_acceleration_unsticks_a_held_lever_when_its_static_torque_passes_friction() {
    // the lever alone held by friction in D; a base acceleration ramped up along +Y adds to
    // its weight until |tau_e - V'| passes the friction limit. Independent path: V' is linear in
    // a_y, so the break is at a_y = (ts0 + tau_f_max) / (m1 rho1 cos q) on the ramp a_y = 200 t
    let det = shifter(DetentParams::default());
    let robot = shift_robot::physics::RobotParams::default();
    let weight =
        |q: f64, ay: f64| kinematics::lever_inertia(&robot, q, BaseAccel { ax: 0.0, ay }).dv;
    let notch = det.gears[3].notch;
    let q0 = (-200..=200)
        .map(|i| notch + i as f64 * 0.01 * DEG)
        .min_by(|a, b| {
            let r = |q: f64| (det.at(q).unwrap().tau_e - weight(q, 0.0)).abs();
            r(*a).total_cmp(&r(*b))
        })
        .unwrap();
    let d = det.at(q0).unwrap();
    let ts0 = d.tau_e - weight(q0, 0.0);
    assert!(ts0.abs() < 0.2 * d.tau_f_max);
    let slope = robot.m1 * robot.rho1 * q0.cos();
    let t_break = (ts0 + d.tau_f_max) / slope / 200.0;
    assert!(t_break > 0.01 && t_break < 1.0, "t_break {t_break}");
    let cfg = Config {
        phi0: q0,
        robot_attached: false,
        ..Default::default()
    };
    for (t_end, held) in [(t_break - 1e-9, true), (t_break + 1e-9, false)] {
        let mut m = ShiftRobot::new(cfg.clone(), det.clone(), Inputs::default()).unwrap();
        assert_eq!(m.state().motion, Motion::Stuck, "starts held");
        let to = BaseAccel {
            ax: 0.0,
            ay: 200.0 * t_end,
        };
        m.advance_ramped(t_end, to, f64::INFINITY, |_| {}).unwrap();
        assert_eq!(m.state().motion == Motion::Stuck, held, "at {t_end} s");
    }
    // and ramped on, it slips from the break: toward S (the added weight pulls it down)
    let mut m = ShiftRobot::new(cfg, det, Inputs::default()).unwrap();
    let to = BaseAccel {
        ax: 0.0,
        ay: 200.0 * (t_break + 0.05),
    };
    m.advance_ramped(t_break + 0.05, to, f64::INFINITY, |_| {})
        .unwrap();
    assert!(m.state().q < q0);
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
        ..Inputs::default()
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

#[test]
fn a_limit_block_behind_the_end_stop_is_refused_because_the_lever_never_meets_it() {
    // between the plate's end and the end stop the lever never travels: a block there would
    // silently do nothing; just inside the stop it is a block the lever can meet
    let det = default_shifter();
    let (plate_end, _) = det.lever_range();
    let (stop, _) = det.end_stops();
    assert!(plate_end < stop);
    let phi0 = Process::ND.phi0();
    let base = Config {
        phi0,
        limit_block_enabled: true,
        ..Config::default()
    };
    let at = |q: f64| Config {
        limit_block_joint_angle: scenario::joint_angle_for_lever(&base, phi0, q),
        ..base.clone()
    };
    let behind = 0.5 * (plate_end + stop);
    let Err(e) = ShiftRobot::new(at(behind), det.clone(), Inputs::default()) else {
        panic!("a block behind the end stop must be refused");
    };
    let e = e.to_string();
    assert!(
        e.starts_with("limit_block_joint_angle = ") && e.contains("to the end stop at"),
        "{e}"
    );
    assert!(ShiftRobot::new(at(stop + 0.01 * DEG), det.clone(), Inputs::default()).is_ok());
    // placed by its lever angle, the same rule, in the lever's words
    for q in [behind, phi0, phi0 + DEG] {
        let e = scenario::limit_block_for_lever(&base, &det, phi0, q)
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("a limit block at lever angle"), "{e}");
    }
    assert_eq!(
        scenario::limit_block_for_lever(&base, &det, phi0, stop + 0.01 * DEG).unwrap(),
        at(stop + 0.01 * DEG).limit_block_joint_angle
    );
}
