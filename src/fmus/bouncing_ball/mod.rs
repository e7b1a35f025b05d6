//! Reference-FMUs' BouncingBall, with the same interface: a ball dropped from `h = 1` m falls
//! under `g`, and each impact on the ground reverses its speed times the restitution `e`; when
//! the speed after an impact is below `v_min` the ball rests on the ground. It is the small
//! example of the export layer (docs/export-layer.md): this module and its table
//! ([`variables`]) are all it takes, besides one entry in fmu-build's registry.
//!
//! Co-Simulation integrates with the crate's Dormand–Prince stepper and locates each impact on
//! its dense output (the flight is a parabola, which the method and its interpolant reproduce to
//! rounding, so the impacts fall at their exact times to the root finder's tolerance). Model
//! Exchange gives the importer `h` and `v`, their derivatives, and the height as the event
//! indicator.

pub mod variables;

use crate::fmu::records::{RecordWriter, Records};
use crate::fmu::schema::Variable;
use crate::fmu::{Experiment, FmuModel, StepError};
use crate::ode::{brent_root, Dopri5, OdeSystem, Tolerances};
use std::path::Path;

/// Speed below which the ball stops bouncing (m/s): a constant of the model.
pub const V_MIN: f64 = 0.1;
/// Height of the ball at the start (m).
pub const H0: f64 = 1.0;
/// The impact time is located to this many seconds.
const EVENT_TOLERANCE: f64 = 1e-13;

/// The exact height at time `t` of the ball with the default parameters, dropped from `H0` at
/// rest at time 0: the parabolas between impacts, each impact reversing the speed times `e`,
/// and rest once the speed after an impact is below [`V_MIN`]. The analytic solution the
/// integrated model is checked against.
pub fn exact_height(t: f64) -> f64 {
    let d = BallSettings::default();
    let (g, e) = (-d.g, d.e);
    let (mut t0, mut h0, mut v0): (f64, f64, f64) = (0.0, H0, 0.0);
    loop {
        // time to the ground from (h0, v0 upward)
        let flight = (v0 + (v0 * v0 + 2.0 * g * h0).sqrt()) / g;
        if t < t0 + flight {
            let s = t - t0;
            return h0 + v0 * s - 0.5 * g * s * s;
        }
        t0 += flight;
        v0 = -e * (v0 - g * flight);
        h0 = 0.0;
        if v0 < V_MIN {
            return 0.0;
        }
    }
}

/// The parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct BallSettings {
    /// Acceleration of gravity (m/s², negative: downward).
    pub g: f64,
    /// Coefficient of restitution.
    pub e: f64,
}

impl Default for BallSettings {
    fn default() -> Self {
        BallSettings { g: -9.81, e: 0.7 }
    }
}

/// What the model computes.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BallOutputs {
    pub h: f64,
    pub v: f64,
    pub der_h: f64,
    pub der_v: f64,
}

/// The flight between impacts: `h' = v`, `v' = g`.
struct Flight {
    g: f64,
}

impl OdeSystem<2> for Flight {
    type Error = std::convert::Infallible;
    fn rhs(&self, _t: f64, y: &[f64; 2], dy: &mut [f64; 2]) -> Result<(), Self::Error> {
        *dy = [y[1], self.g];
        Ok(())
    }
}

/// The ball: its parameters, time, state and whether it rests.
#[derive(Clone, Debug)]
pub struct BouncingBall {
    settings: BallSettings,
    t: f64,
    h: f64,
    v: f64,
    resting: bool,
    solver: Dopri5<2>,
}

impl BouncingBall {
    pub fn new(settings: &BallSettings) -> BouncingBall {
        let mut solver = Dopri5::new(Tolerances::default());
        solver.reset(0.0, [H0, 0.0]);
        BouncingBall {
            settings: settings.clone(),
            t: 0.0,
            h: H0,
            v: 0.0,
            resting: false,
            solver,
        }
    }

    /// The impact law at the ground: `v := -e v`, and rest below [`V_MIN`]. The height is set
    /// just above the ground (the smallest positive number), as Reference-FMUs do, so that the
    /// event indicator leaves zero at once.
    fn bounce(&mut self) {
        self.v *= -self.settings.e;
        self.h = f64::MIN_POSITIVE;
        if self.v < V_MIN {
            self.resting = true;
            self.h = 0.0;
            self.v = 0.0;
        }
        self.solver.reset(self.t, [self.h, self.v]);
    }

    /// Integrate to `t_end`, or to the first impact on the way (its time, handled).
    fn integrate(&mut self, t_end: f64, stop_at_impact: bool) -> Result<Option<f64>, StepError> {
        let flight = Flight { g: self.settings.g };
        while self.t < t_end {
            if self.resting {
                self.t = t_end;
                break;
            }
            let h_before = self.h;
            let t = self.solver.step(&flight, t_end).map_err(|e| {
                StepError::Discard(format!("the flight's integration failed: {e:?}"))
            })?;
            let y = *self.solver.y();
            if y[0] <= 0.0 && y[1] < 0.0 && h_before > 0.0 {
                let s = &self.solver;
                let te = brent_root(
                    |t| s.interpolate(t)[0],
                    s.t_prev(),
                    t,
                    h_before,
                    y[0],
                    EVENT_TOLERANCE,
                );
                let ye = self.solver.interpolate(te);
                (self.t, self.h, self.v) = (te, ye[0], ye[1]);
                self.bounce();
                if stop_at_impact && te < t_end {
                    return Ok(Some(te));
                }
            } else {
                (self.t, self.h, self.v) = (t, y[0], y[1]);
            }
        }
        Ok(None)
    }
}

impl FmuModel for BouncingBall {
    type Settings = BallSettings;
    type Outputs = BallOutputs;
    type Cache = ();

    const MODEL_IDENTIFIER: &'static str = "BouncingBall";
    const MODEL_NAME: &'static str = "BouncingBall";
    const DESCRIPTION: &'static str =
        "This model calculates the trajectory, over time, of a ball dropped from a height of 1 m";
    const DOCUMENTATION: &'static str = "<p>Reference-FMUs' BouncingBall, exported by this project's FMU layer as its smallest example. The ball falls from <code>h</code> = 1 m under <code>g</code>; at the ground its speed reverses times the restitution <code>e</code>, and when that speed is below <code>v_min</code> it rests.</p>";
    const VARIABLES: &'static [Variable<BallSettings, BallOutputs>] = variables::VARIABLES;
    const LOG_CATEGORIES: &'static [(&'static str, &'static str)] =
        &[("logEvents", "Impacts and the ball coming to rest")];
    const EXPERIMENT: Experiment = Experiment {
        stop_time: 3.0,
        step: 1e-2,
        tolerance: 1e-8,
    };
    const RESOURCE_FILES: &'static [&'static str] = &[];
    const TOLERANCE_VARIABLE: Option<&'static str> = None;
    const MODEL_EXCHANGE: bool = true;
    const STATES: usize = 2;
    const EVENT_INDICATORS: usize = 1;

    fn validate(trial: &BallSettings, _: &BallSettings, _: &Path) -> Result<(), String> {
        if trial.g.is_nan() || trial.g >= 0.0 {
            return Err(format!("g = {} must be negative (downward)", trial.g));
        }
        if !(0.0..=1.0).contains(&trial.e) {
            return Err(format!("e = {} must lie in [0, 1]", trial.e));
        }
        Ok(())
    }

    /// `h`, `v`, `g` and `e` each stand on their own.
    fn validate_relations(_: &BallSettings) -> Result<(), String> {
        Ok(())
    }

    fn build(settings: &BallSettings, resources: &Path, _: &mut ()) -> Result<Self, String> {
        Self::validate(settings, settings, resources)?;
        Ok(BouncingBall::new(settings))
    }

    fn set_start_time(&mut self, t0: f64) {
        self.t = t0;
        self.solver.reset(t0, [self.h, self.v]);
    }

    fn apply_inputs(&mut self, _: &BallSettings) -> Result<(), StepError> {
        Ok(())
    }

    fn advance(&mut self, t_end: f64) -> Result<(), StepError> {
        self.integrate(t_end, false).map(|_| ())
    }

    const EARLY_RETURN: bool = true;

    fn advance_to_event(&mut self, t_end: f64) -> Result<Option<f64>, StepError> {
        self.integrate(t_end, true)
    }

    fn outputs(&self) -> BallOutputs {
        let mut d = [0.0; 2];
        self.derivatives(&mut d)
            .expect("the flight has derivatives everywhere");
        BallOutputs {
            h: self.h,
            v: self.v,
            der_h: d[0],
            der_v: d[1],
        }
    }

    fn time(&self) -> f64 {
        self.t
    }

    fn take_message(&mut self) -> Option<String> {
        None
    }

    fn event_messages(before: &BallOutputs, o: &BallOutputs, push: &mut dyn FnMut(String)) {
        if before.v < 0.0 && o.v > 0.0 {
            push(format!("impact: the ball rebounds at {:.6} m/s", o.v));
        }
        if before.der_v != 0.0 && o.der_v == 0.0 {
            push("the ball rests on the ground".into());
        }
    }

    fn save(&self, w: &mut RecordWriter) {
        w.f64("t", self.t);
        w.f64("h", self.h);
        w.f64("v", self.v);
        w.bool("resting", self.resting);
        w.f64s("solver", &self.solver.export());
    }

    fn load(&mut self, r: &Records) -> Result<(), String> {
        self.t = r.finite("t")?;
        self.h = r.finite("h")?;
        self.v = r.finite("v")?;
        self.resting = r.bool("resting")?;
        self.solver = Dopri5::import(self.solver.tol, r.f64s("solver")?)
            .ok_or("state field `solver` has the wrong length or a non-finite value")?;
        Ok(())
    }

    fn set_time(&mut self, t: f64) {
        self.t = t;
    }

    fn get_states(&self, out: &mut [f64]) {
        out.copy_from_slice(&[self.h, self.v]);
    }

    fn set_states(&mut self, x: &[f64]) {
        (self.h, self.v) = (x[0], x[1]);
        self.solver.reset(self.t, [self.h, self.v]);
    }

    fn derivatives(&self, out: &mut [f64]) -> Result<(), String> {
        let d = if self.resting {
            [0.0, 0.0]
        } else {
            [self.v, self.settings.g]
        };
        out.copy_from_slice(&d);
        Ok(())
    }

    fn event_indicators(&self, out: &mut [f64]) {
        out[0] = if self.resting { 1.0 } else { self.h };
    }

    fn update_discrete(&mut self, _: &BallSettings) -> Result<bool, StepError> {
        if !self.resting && self.h <= 0.0 && self.v < 0.0 {
            self.bounce();
            return Ok(true);
        }
        Ok(false)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_height_follows_the_exact_parabolas_bounces_and_rest() {
        let mut b = BouncingBall::new(&BallSettings::default());
        for k in 1..=300 {
            let t = k as f64 * 0.01;
            b.advance(t).unwrap();
            let h = b.outputs().h;
            assert!(
                (h - exact_height(t)).abs() < 1e-9,
                "t = {t}: h = {h}, exact {}",
                exact_height(t)
            );
        }
        assert!(b.resting, "the ball rests within 3 s");
    }

    #[test]
    fn early_return_stops_at_each_impact_time() {
        let mut b = BouncingBall::new(&BallSettings::default());
        let t1 = (2.0 * H0 / 9.81f64).sqrt();
        let te = b.advance_to_event(1.0).unwrap().expect("the first impact");
        assert!((te - t1).abs() < 1e-12, "{te} vs {t1}");
        assert!((b.outputs().v - 0.7 * 9.81 * t1).abs() < 1e-9);
    }

    #[test]
    fn parameters_outside_the_physics_are_refused() {
        let p = Path::new("");
        let bad_g = BallSettings { g: 1.0, e: 0.7 };
        assert!(BouncingBall::validate(&bad_g, &bad_g, p)
            .unwrap_err()
            .contains("g = 1"));
        let bad_e = BallSettings { g: -9.81, e: 1.5 };
        assert!(BouncingBall::validate(&bad_e, &bad_e, p)
            .unwrap_err()
            .contains("e = 1.5"));
    }
}
