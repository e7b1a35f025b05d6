//! The Model Exchange interface through the C ABI, integrated by a driver written here:
//! classical fixed-step RK4 with event location by bisection on the FMU's event indicators. It
//! shares no code with the crate's solver, so agreement with Co-Simulation is evidence that the
//! derivatives, indicators and event updates are right.

mod common;

use common::*;
use shift_robot::model::scenario::{self, Process};
use shift_robot::model::Config;
use shift_robot::physics::{default_resources_dir, load_detent, DetentParams, DEG};
use std::sync::Arc;

const NX: usize = 3;
const NZ: usize = 6;

struct Me<'a> {
    fmu: Fmu<'a>,
    t: f64,
    x: Vec<f64>,
    events: usize,
    /// See a crossing only where an indicator changes sign strictly (from > 0 to < 0 or from
    /// < 0 to > 0), and check that no indicator is exactly zero at the start or after an event.
    strict: bool,
}

impl<'a> Me<'a> {
    fn start(fmu: Fmu<'a>) -> Me<'a> {
        assert_eq!(fmu.enter_init(), OK);
        assert_eq!(fmu.exit_init(), OK);
        let (s, info) = fmu.new_discrete_states();
        assert_eq!(s, OK);
        assert_eq!(info.new_discrete_states_needed, 0);
        assert_eq!(fmu.enter_continuous_time_mode(), OK);
        let (s, x) = fmu.states(NX);
        assert_eq!(s, OK);
        Me {
            fmu,
            t: 0.0,
            x,
            events: 0,
            strict: false,
        }
    }

    fn crossed(&self, z0: &[f64], z1: &[f64]) -> bool {
        (0..NZ).any(|i| {
            if self.strict {
                (z0[i] > 0.0 && z1[i] < 0.0) || (z0[i] < 0.0 && z1[i] > 0.0)
            } else {
                z0[i] > 0.0 && z1[i] <= 0.0
            }
        })
    }

    /// In strict mode: at a consistent state no indicator is exactly zero.
    fn check_indicators(&self) {
        if self.strict {
            let z = self.z(self.t, &self.x);
            assert!(
                z.iter().all(|v| *v != 0.0),
                "t = {}: an indicator is zero: {z:?}",
                self.t
            );
        }
    }

    fn f(&self, t: f64, x: &[f64]) -> Vec<f64> {
        assert_eq!(self.fmu.set_time(t), OK);
        assert_eq!(self.fmu.set_states(x), OK);
        let (s, dx) = self.fmu.derivatives(NX);
        assert_eq!(s, OK);
        dx
    }

    fn rk4(&self, x: &[f64], h: f64) -> Vec<f64> {
        let add = |a: &[f64], b: &[f64], k: f64| {
            a.iter().zip(b).map(|(p, q)| p + k * q).collect::<Vec<_>>()
        };
        let k1 = self.f(self.t, x);
        let k2 = self.f(self.t + h / 2.0, &add(x, &k1, h / 2.0));
        let k3 = self.f(self.t + h / 2.0, &add(x, &k2, h / 2.0));
        let k4 = self.f(self.t + h, &add(x, &k3, h));
        (0..NX)
            .map(|i| x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
            .collect()
    }

    fn z(&self, t: f64, x: &[f64]) -> Vec<f64> {
        assert_eq!(self.fmu.set_time(t), OK);
        assert_eq!(self.fmu.set_states(x), OK);
        self.fmu.indicators(NZ).1
    }

    /// Integrate to `t_end` in steps of `h`, handling every state event.
    fn run_to(&mut self, t_end: f64, h: f64) {
        while self.t < t_end - 1e-12 {
            let h = h.min(t_end - self.t);
            let z0 = self.z(self.t, &self.x);
            let x1 = self.rk4(&self.x, h);
            let z1 = self.z(self.t + h, &x1);
            if !self.crossed(&z0, &z1) {
                self.t += h;
                self.x = x1;
                continue;
            }
            // bisection on the step length for the first indicator crossing
            let (mut lo, mut hi) = (0.0, h);
            let mut x_hi = x1;
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                let xm = self.rk4(&self.x, mid);
                let zm = self.z(self.t + mid, &xm);
                if self.crossed(&z0, &zm) {
                    hi = mid;
                    x_hi = xm;
                } else {
                    lo = mid;
                }
            }
            self.t += hi;
            self.x = x_hi;
            assert_eq!(self.fmu.set_time(self.t), OK);
            assert_eq!(self.fmu.set_states(&self.x), OK);
            assert_eq!(self.fmu.enter_event_mode(), OK);
            let (s, info) = self.fmu.new_discrete_states();
            assert_eq!(s, OK);
            assert_eq!(self.fmu.enter_continuous_time_mode(), OK);
            if info.values_changed != 0 {
                self.x = self.fmu.states(NX).1;
            }
            self.events += 1;
            self.check_indicators();
        }
        assert_eq!(self.fmu.set_time(self.t), OK);
        assert_eq!(self.fmu.set_states(&self.x), OK);
        let (s, enter_event_mode) = self.fmu.completed_integrator_step();
        assert_eq!(s, OK);
        if enter_event_mode {
            self.event(|_| {});
        }
    }

    /// An event iteration at the current time, with `set` changing inputs in event mode.
    fn event(&mut self, set: impl FnOnce(&Fmu)) {
        assert_eq!(self.fmu.enter_event_mode(), OK);
        set(&self.fmu);
        let (s, info) = self.fmu.new_discrete_states();
        assert_eq!(s, OK);
        assert_eq!(self.fmu.enter_continuous_time_mode(), OK);
        if info.values_changed != 0 {
            self.x = self.fmu.states(NX).1;
        }
        self.events += 1;
    }
}

#[test]
fn model_exchange_with_an_independent_rk4_driver_reproduces_the_paper_table() {
    let lib = Lib::load();
    let det = Arc::new(
        load_detent(
            &default_resources_dir().join("detent_profile.csv"),
            DetentParams::default(),
        )
        .unwrap(),
    );
    for p in Process::ALL {
        for robot in [true, false] {
            let (fmu, _) = lib.instantiate_me();
            assert_eq!(fmu.setup(0.0), OK);
            assert_eq!(fmu.set_real("phi0", p.phi0()), OK);
            assert_eq!(fmu.set_bool("robot_attached", robot), OK);
            let mut me = Me::start(fmu);
            let cfg = Config {
                phi0: p.phi0(),
                robot_attached: robot,
                ..Default::default()
            };
            let mut native =
                shift_robot::model::ShiftRobot::new(cfg.clone(), det.clone(), Default::default())
                    .unwrap();
            let mut worst: f64 = 0.0;
            for k in 1..=1000 {
                let t = k as f64 * 1e-3;
                me.run_to(t, 1e-4);
                native.advance(t).unwrap();
                worst = worst.max((me.x[0] - native.outputs().phi1).abs());
            }
            let out = scenario::run_process(&cfg, det.clone(), p, robot).unwrap();
            assert!(me.fmu.boolean("settled"), "{p:?} {robot}");
            assert_eq!(
                det.gears[me.fmu.integer("gear") as usize].name,
                out.final_gear,
                "{p:?} {robot}"
            );
            assert_eq!(me.fmu.boolean("gear_skip"), out.gear_skip);
            assert!(me.events >= 2, "reversals and the stick are events");
            // RK4 at 0.1 ms with events located by bisection: accurate to about 1e-6 rad
            assert!(
                worst < 1e-5,
                "{p:?} {robot}: lever angle differs by up to {worst} rad"
            );
            assert!((me.fmu.real("settle_time") - out.settle_time).abs() < 1e-5);
        }
    }
}

#[test]
fn model_exchange_limit_block_impact_reverses_velocity_with_restitution() {
    let lib = Lib::load();
    let (fmu, _) = lib.instantiate_me();
    assert_eq!(fmu.setup(0.0), OK);
    assert_eq!(fmu.set_real("phi0", Process::ND.phi0()), OK);
    assert_eq!(fmu.set_bool("limit_block_enabled", true), OK);
    let theta = scenario::joint_angle_for_lever(&Config::default(), Process::ND.phi0(), 71.5 * DEG);
    assert_eq!(fmu.set_real("limit_block_joint_angle", theta), OK);
    let mut me = Me::start(fmu);
    me.run_to(1.0, 1e-4);
    assert_eq!(me.fmu.integer("limit_hits"), 1);
    assert_eq!(me.fmu.integer("gear"), 3);
    assert!(me.fmu.boolean("settled") && !me.fmu.boolean("gear_skip"));
    // energy balance holds through the impact and the stick-slip events
    let e = me.fmu.real("energy") + me.fmu.real("dissipated_energy");
    let (fmu0, _) = lib.instantiate_me();
    assert_eq!(fmu0.set_real("phi0", Process::ND.phi0()), OK);
    let me0 = Me::start(fmu0);
    let e0 = me0.fmu.real("energy");
    assert!((e - e0).abs() < 1e-6 * e0.abs(), "{e} vs {e0}");
}

#[test]
fn model_exchange_call_sequence_and_sizes_are_checked() {
    let lib = Lib::load();
    let (fmu, log) = lib.instantiate_me();
    assert_eq!(
        fmu.do_step(0.0, 1e-3),
        ERROR,
        "fmi2DoStep on a Model Exchange instance"
    );
    assert!(log
        .messages
        .lock()
        .unwrap()
        .last()
        .unwrap()
        .2
        .contains("instantiated for ModelExchange"));
    assert_eq!(fmu.set_time(0.0), ERROR, "not before initialization");
    assert_eq!(fmu.nominals(NX), (OK, vec![1.0; NX]));
    assert_eq!(fmu.enter_init(), OK);
    assert_eq!(fmu.exit_init(), OK);
    assert_eq!(fmu.enter_continuous_time_mode(), OK);
    assert_eq!(fmu.new_discrete_states().0, ERROR, "only in event mode");
    assert_eq!(fmu.states(2).0, ERROR, "wrong nx");
    assert_eq!(fmu.indicators(5).0, ERROR, "wrong ni");
    assert_eq!(fmu.set_states(&[1.0, f64::NAN, 0.0]), ERROR);
    assert_eq!(
        fmu.set_bool("locked", false),
        ERROR,
        "discrete input outside event mode"
    );
    assert!(log
        .messages
        .lock()
        .unwrap()
        .last()
        .unwrap()
        .2
        .contains("event mode"));
    assert_eq!(
        fmu.set_real("x", 0.1),
        OK,
        "continuous input in continuous-time mode"
    );
    let (s, x) = fmu.states(NX);
    assert_eq!(s, OK);
    assert_eq!(x, vec![90.0 * DEG, 0.0, 0.0]);
    assert_eq!(fmu.derivatives(NX).0, OK);
}

#[test]
fn model_exchange_active_push_then_lock_matches_co_simulation_after_the_lock() {
    // the rod pushes the lever from N (79.2 deg) at 10 deg/s and locks at 0.3 s past the N-D
    // crest: the ND process with the robot, which skips into S
    let h_rod = 0.6779;
    let x_at = |t: f64| h_rod / ((79.2 - 10.0 * t.min(0.3)) * DEG).tan();
    let lib = Lib::load();
    let (me, _) = lib.instantiate_me();
    assert_eq!(me.set_bool("locked", false), OK);
    assert_eq!(me.set_real("x", x_at(0.0)), OK);
    assert_eq!(me.setup(0.0), OK);
    let mut me = Me::start(me);
    let (cs, _) = lib.instantiate();
    assert_eq!(cs.set_bool("locked", false), OK);
    assert_eq!(cs.set_real("x", x_at(0.0)), OK);
    cs.init();
    let mut worst: f64 = 0.0;
    for k in 0..1200 {
        let t = k as f64 * 1e-3;
        // the rod position is a continuous input: set in continuous-time mode
        assert_eq!(me.fmu.set_real("x", x_at(t)), OK);
        assert_eq!(cs.set_real("x", x_at(t)), OK);
        if (t - 0.3).abs() < 1e-9 {
            // the discrete input changes in event mode, where the rod is now
            me.event(|f| assert_eq!(f.set_bool("locked", true), OK));
            assert_eq!(cs.set_bool("locked", true), OK);
        }
        me.run_to(t + 1e-3, 1e-4);
        assert_eq!(cs.do_step(t, 1e-3), OK);
        let (a, b) = (me.fmu.real("phi1"), cs.real("phi1"));
        if t < 0.29 {
            // the lever follows the rod in both interfaces
            assert!((a - b).abs() < 1e-9, "t = {t}: ME {a} CS {b}");
        } else {
            worst = worst.max((a - b).abs());
        }
    }
    assert!(
        worst < 1e-4,
        "after the lock ME and CS differ by {worst} rad"
    );
    assert!(me.fmu.boolean("gear_skip") && me.fmu.integer("gear") == 4);
}

#[test]
fn a_driver_that_sees_only_strict_sign_changes_finds_every_event_of_the_section_8_runs() {
    // the eight runs of the paper's table and ND against the limit block (impacts, rebounds,
    // resting contact): indicators are never zero at a consistent state, so a strict sign
    // change marks every event and the outcomes are the native solver's
    let lib = Lib::load();
    let det = Arc::new(
        load_detent(
            &default_resources_dir().join("detent_profile.csv"),
            DetentParams::default(),
        )
        .unwrap(),
    );
    let mut cases: Vec<(Process, bool, Option<f64>)> = Process::ALL
        .iter()
        .flat_map(|p| [(*p, true, None), (*p, false, None)])
        .collect();
    cases.push((Process::ND, true, Some(71.5)));
    cases.push((Process::ND, true, Some(72.5)));
    for (p, robot, limit) in cases {
        let (fmu, _) = lib.instantiate_me();
        assert_eq!(fmu.setup(0.0), OK);
        assert_eq!(fmu.set_real("phi0", p.phi0()), OK);
        assert_eq!(fmu.set_bool("robot_attached", robot), OK);
        let mut cfg = Config {
            phi0: p.phi0(),
            robot_attached: robot,
            ..Default::default()
        };
        if let Some(q) = limit {
            let j = scenario::joint_angle_for_lever(&cfg, p.phi0(), q * DEG);
            assert_eq!(fmu.set_bool("limit_block_enabled", true), OK);
            assert_eq!(fmu.set_real("limit_block_joint_angle", j), OK);
            cfg.limit_block_enabled = true;
            cfg.limit_block_joint_angle = j;
        }
        let mut me = Me::start(fmu);
        me.strict = true;
        me.check_indicators();
        me.run_to(1.2, 1e-4);
        let mut native =
            shift_robot::model::ShiftRobot::new(cfg, det.clone(), Default::default()).unwrap();
        native.advance(1.2).unwrap();
        let want = native.outputs();
        let case = format!("{p:?} robot {robot} limit {limit:?}");
        assert!(me.fmu.boolean("settled"), "{case}");
        assert_eq!(me.fmu.integer("gear"), want.gear, "{case}");
        assert_eq!(me.fmu.boolean("gear_skip"), want.gear_skip, "{case}");
        assert_eq!(me.fmu.integer("limit_hits"), want.limit_hits, "{case}");
        assert!((me.fmu.real("phi1") - want.phi1).abs() < 1e-5, "{case}");
        assert!(
            (me.fmu.real("settle_time") - want.settle_time).abs() < 1e-5,
            "{case}"
        );
    }
}

#[test]
fn a_base_acceleration_set_in_continuous_time_mode_acts_at_once_and_its_break_of_the_hold_is_an_event(
) {
    let lib = Lib::load();
    let (fmu, _log) = lib.instantiate_me();
    // the lever alone, held by friction near D's notch
    assert_eq!(fmu.set_bool("robot_attached", false), OK);
    assert_eq!(fmu.set_real("phi0", 72.8 * DEG), OK);
    let me = Me::start(fmu);
    let (_, d0) = me.fmu.derivatives(NX);
    assert_eq!(d0, vec![0.0; NX], "held: nothing moves");
    let (_, z0) = me.fmu.indicators(NZ);
    assert!(z0[1] > 0.0, "the stick margin holds it: {z0:?}");
    // 3 g more along -Y: the margin turns negative at once, in Continuous-Time Mode
    assert_eq!(me.fmu.set_real("base_ay", 30.0), OK);
    let (_, z1) = me.fmu.indicators(NZ);
    assert!(z1[1] < 0.0, "{z1:?}");
    assert_eq!(me.fmu.enter_event_mode(), OK);
    let (s, info) = me.fmu.new_discrete_states();
    assert_eq!((s, info.new_discrete_states_needed), (OK, 0));
    assert_eq!(me.fmu.enter_continuous_time_mode(), OK);
    let (_, d1) = me.fmu.derivatives(NX);
    assert!(
        d1[1] < 0.0,
        "it slips toward S under the added weight: {d1:?}"
    );
    // and the derivative follows a new value without an event
    assert_eq!(me.fmu.set_real("base_ay", 60.0), OK);
    let (_, d2) = me.fmu.derivatives(NX);
    assert!(d2[1] < d1[1], "{d1:?} then {d2:?}");
}
