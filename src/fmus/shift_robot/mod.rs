//! The ShiftRobot FMU: the shift robot and gear shifter ([`crate::model`]) exported through the
//! model-independent layer. This module is all the export needs: the [`FmuModel`] impl, the
//! variable table ([`variables`]) and the state's record fields (`state.rs`).

pub mod shifter;
mod state;
pub mod variables;

use crate::fmu::records::{RecordWriter, Records};
use crate::fmu::schema::Variable;
use crate::fmu::{Experiment, FmuModel, StepError};
use crate::model::{ModelError, Outputs, Phase, Settings, ShiftRobot};
use crate::ode::Dopri5;
use crate::physics::detent::{GridTables, RadiusTable};
use crate::physics::{Detent, DetentParams, Dimensions, Profile};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The last plate's profile; the tables of the grid balls built on it (the last `BASES`, by
/// measurement noise), from which the table of every ball near one follows by the offset rule;
/// the last table, by profile path, ball and measurement noise (the only parameters that change
/// it); and the last detent built on it, by its parameters.
pub struct DetentCache {
    profile: Option<(PathBuf, Profile, Dimensions)>,
    bases: GridTables,
    table_key: Option<(PathBuf, u64, u64)>,
    table: Option<Arc<RadiusTable>>,
    detent: Option<(DetentParams, Arc<Detent>)>,
}

/// The grid balls' tables an instance keeps: an uncertain ball of a few microns, runs of which
/// reset the instance to the nominal ball between them, reads two or three.
const BASES: usize = 4;

impl Default for DetentCache {
    fn default() -> DetentCache {
        DetentCache {
            profile: None,
            bases: GridTables::new(BASES),
            table_key: None,
            table: None,
            detent: None,
        }
    }
}

fn step_error(e: ModelError) -> StepError {
    match e {
        ModelError::OutOfProfile { .. } | ModelError::Parameter(_) => {
            StepError::Error(e.to_string())
        }
        ModelError::Solver(_) => StepError::Discard(e.to_string()),
    }
}

impl FmuModel for ShiftRobot {
    type Settings = Settings;
    type Outputs = Outputs;
    type Cache = DetentCache;

    const MODEL_IDENTIFIER: &'static str = "ShiftRobot";
    const MODEL_NAME: &'static str = "ShiftRobot";
    const DESCRIPTION: &'static str = "Gear-shifter test robot with a passive joint and the gear shifter it tests (passive and active shifting, stick-slip friction, limit block)";
    const DOCUMENTATION: &'static str = include_str!("documentation.html");
    const VARIABLES: &'static [Variable<Settings, Outputs>] = variables::VARIABLES;
    const LOG_CATEGORIES: &'static [(&'static str, &'static str)] =
        &[("logEvents", "Phase changes, impacts, sticking and resting")];
    const EXPERIMENT: Experiment = Experiment {
        stop_time: 2.0,
        step: 1e-3,
        tolerance: 1e-8,
    };
    const RESOURCE_FILES: &'static [&'static str] = &[crate::model::DEFAULT_PROFILE];
    const TOLERANCE_VARIABLE: Option<&'static str> = Some("rel_tol");
    const MODEL_EXCHANGE: bool = true;
    const STATES: usize = 3;
    const EVENT_INDICATORS: usize = crate::model::EVENT_INDICATORS;

    fn validate(trial: &Settings, current: &Settings, resources: &Path) -> Result<(), String> {
        trial.validate_values().map_err(|e| e.to_string())?;
        if trial.detent_profile.trim().is_empty() {
            return Err("detent_profile is empty: it names the plate profile CSV".into());
        }
        if trial.detent_profile != current.detent_profile {
            // a missing or malformed profile is rejected here, while the old one stays in force
            crate::physics::Profile::load(&trial.profile_path(resources))
                .map_err(|e| format!("detent_profile: {e}"))?;
        }
        Ok(())
    }

    fn validate_relations(settings: &Settings) -> Result<(), String> {
        settings.validate_relations().map_err(|e| e.to_string())
    }

    fn build(
        settings: &Settings,
        resources: &Path,
        cache: &mut DetentCache,
    ) -> Result<Self, String> {
        settings.validate().map_err(|e| e.to_string())?;
        let path = settings.profile_path(resources);
        let p = settings.detent;
        let key = (
            path.clone(),
            p.ball_radius.to_bits(),
            p.profile_noise.to_bits(),
        );
        let fresh = cache.table_key.as_ref() != Some(&key) || cache.table.is_none();
        if fresh {
            if cache.profile.as_ref().is_none_or(|c| c.0 != path) {
                let profile = Profile::load(&path).map_err(|e| e.to_string())?;
                let dims = profile.dimensions();
                cache.profile = Some((path.clone(), profile, dims));
                cache.bases.clear();
            }
            let (_, profile, dims) = cache.profile.as_ref().expect("loaded above");
            let table = cache.bases.table_keeping(profile, dims, &p)?;
            cache.table = Some(table);
            cache.table_key = Some(key);
            cache.detent = None;
        }
        let (detent, new) = match &cache.detent {
            Some((q, d)) if *q == p => (d.clone(), false),
            _ => {
                let table = cache.table.clone().expect("built above");
                let d = Arc::new(Detent::from_table(table, p, &path.display().to_string())?);
                cache.detent = Some((p, d.clone()));
                (d, true)
            }
        };
        let mut model = ShiftRobot::new(settings.config.clone(), detent.clone(), settings.inputs)
            .map_err(|e| e.to_string())?;
        // said once per plate built, not on every rebuild from the cache
        if let Some(w) = detent.minor_notches_warning().filter(|_| fresh) {
            model.warn(format!("{}: {w}", path.display()));
        }
        // and once per shifter
        if let Some(w) = detent.preload_warning().filter(|_| new) {
            model.warn(format!("{}: {w}", path.display()));
        }
        Ok(model)
    }

    fn set_start_time(&mut self, t0: f64) {
        ShiftRobot::set_start_time(self, t0)
    }

    fn apply_inputs(&mut self, settings: &Settings) -> Result<(), StepError> {
        self.set_inputs(settings.inputs).map_err(step_error)
    }

    fn advance(&mut self, t_end: f64) -> Result<(), StepError> {
        ShiftRobot::advance(self, t_end).map_err(step_error)
    }

    const EARLY_RETURN: bool = true;

    fn advance_to_event(&mut self, t_end: f64) -> Result<Option<f64>, StepError> {
        ShiftRobot::advance_to_event(self, t_end).map_err(step_error)
    }

    fn outputs(&self) -> Outputs {
        ShiftRobot::outputs(self)
    }

    fn outputs_with(&self, settings: &Settings) -> Outputs {
        // in the active phase the lever follows the rod at once (quasi-static push): the rod
        // position set last moves it; the lock and the phase change wait for the step or event
        let applied = self.state().applied;
        let pending = crate::model::Inputs {
            locked: applied.locked,
            ..settings.inputs
        };
        if matches!(self.state().phase, Phase::Active { .. }) && pending != applied {
            let mut moved = self.clone();
            if moved.set_inputs(pending).is_ok() {
                return ShiftRobot::outputs(&moved);
            }
        }
        ShiftRobot::outputs(self)
    }

    fn time(&self) -> f64 {
        ShiftRobot::time(self)
    }

    fn take_message(&mut self) -> Option<String> {
        self.take_warning()
    }

    fn event_messages(before: &Outputs, o: &Outputs, push: &mut dyn FnMut(String)) {
        for (name, was, now) in [
            ("self-lock block", before.lock_hits, o.lock_hits),
            ("limit block", before.limit_hits, o.limit_hits),
            ("end stops", before.end_stop_hits, o.end_stop_hits),
        ] {
            if now > was {
                push(format!(
                    "t = {:.6} s: {} impact(s) on the {name} ({now} in this process)",
                    o.time,
                    now - was
                ));
            }
        }
        if o.settled && !before.settled {
            push(format!(
                "the lever settled {:.6} s into the passive process at {:.4} deg in gear {}{}",
                o.settle_time,
                o.phi1.to_degrees(),
                o.gear,
                if o.gear_skip { " (gear-skip)" } else { "" }
            ));
        }
    }

    fn save(&self, w: &mut RecordWriter) {
        state::write_state(w, self.state());
        w.f64s("solver", &self.solver().export());
    }

    fn load(&mut self, r: &Records) -> Result<(), String> {
        let state = state::read_state(r)?;
        let solver = Dopri5::import(self.config().tol, r.f64s("solver")?)
            .ok_or("state field `solver` has the wrong length or a non-finite value")?;
        self.restore(state, solver);
        Ok(())
    }

    fn set_time(&mut self, t: f64) {
        ShiftRobot::set_time(self, t)
    }

    fn get_states(&self, out: &mut [f64]) {
        out.copy_from_slice(&self.continuous_states());
    }

    fn set_states(&mut self, x: &[f64]) {
        self.set_continuous_states([x[0], x[1], x[2]]);
    }

    fn derivatives(&self, out: &mut [f64]) -> Result<(), String> {
        out.copy_from_slice(&ShiftRobot::derivatives(self).map_err(|e| e.to_string())?);
        Ok(())
    }

    fn event_indicators(&self, out: &mut [f64]) {
        out.copy_from_slice(&ShiftRobot::event_indicators(self));
    }

    fn update_discrete(&mut self, settings: &Settings) -> Result<bool, StepError> {
        ShiftRobot::update_discrete(self, settings.inputs).map_err(step_error)
    }

    fn set_continuous_inputs(&mut self, settings: &Settings) {
        ShiftRobot::set_continuous_inputs(self, settings.inputs)
    }

    fn input_event_pending(&self, settings: &Settings) -> bool {
        let (inputs, applied) = (settings.inputs, self.state().applied);
        inputs.locked != applied.locked
            || (matches!(self.state().phase, Phase::Active { .. }) && inputs.x != applied.x)
            || inputs.y != applied.y
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::default_resources_dir;

    fn with_ball(r: f64) -> Settings {
        let mut s = Settings::default();
        s.detent.ball_radius = r;
        s
    }

    #[test]
    fn runs_of_new_balls_reset_to_the_nominal_between_them_build_each_grid_table_once() {
        // the Dask path: reset (the nominal ball), set the run's ball, initialize; the balls
        // near 1.5 mm follow from its table, those past 1.51 mm from the 1.52 mm grid ball's
        let resources = default_resources_dir();
        let mut cache = DetentCache::default();
        ShiftRobot::build(&Settings::default(), &resources, &mut cache).unwrap();
        let nominal = cache.table.clone().unwrap();
        let profile = Profile::load(&Settings::default().profile_path(&resources)).unwrap();
        let mut far_base: Option<Arc<RadiusTable>> = None;
        for r in [1.503e-3, 1.512e-3, 1.497e-3, 1.518e-3, 1.5e-3, 1.511e-3] {
            for s in [with_ball(r), Settings::default()] {
                ShiftRobot::build(&s, &resources, &mut cache).unwrap();
                let table = cache.table.clone().unwrap();
                let r = s.detent.ball_radius;
                let base = table.base();
                if r == 1.5e-3 {
                    assert!(
                        Arc::ptr_eq(&table, &nominal),
                        "the nominal table, not a new one"
                    );
                } else if r < 1.51e-3 {
                    assert!(Arc::ptr_eq(&base, &nominal), "{r}: from the nominal table");
                } else {
                    let first = far_base.get_or_insert_with(|| base.clone());
                    assert!(Arc::ptr_eq(&base, first), "{r}: from the one 1.52 mm table");
                }
                // the table a direct build gives, bit for bit
                let direct = Detent::plate_table(&profile, &s.detent).unwrap();
                let (lo, hi) = direct.alpha_range();
                assert_eq!(table.alpha_range(), (lo, hi));
                for k in 0..=200 {
                    let a = lo + (hi - lo) * k as f64 / 200.0;
                    assert_eq!(table.eval(a), direct.eval(a), "{r} at alpha = {a}");
                }
            }
        }
        assert_eq!(far_base.unwrap().ball_radius(), 1.52e-3);
        assert_eq!(cache.bases.len(), 2, "the two grid balls' tables");
    }
}
