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
use crate::physics::detent::RadiusTable;
use crate::physics::{Detent, DetentParams, Dimensions, Profile};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The last plate's profile, its radius table, by profile path, ball and measurement noise (the
/// only parameters that change it), and the last detent built on it, by its parameters. A new
/// ball on the same plate and noise takes its table from the last one by the offset rule.
#[derive(Default)]
pub struct DetentCache {
    profile: Option<(PathBuf, Profile, Dimensions)>,
    table_key: Option<(PathBuf, u64, u64)>,
    table: Option<Arc<RadiusTable>>,
    detent: Option<(DetentParams, Arc<Detent>)>,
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
        trial.validate().map_err(|e| e.to_string())?;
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
                cache.table = None;
            }
            let (_, profile, dims) = cache.profile.as_ref().expect("loaded above");
            let same_plate = cache
                .table_key
                .as_ref()
                .is_some_and(|k| k.0 == key.0 && k.2 == key.2);
            let table = match cache.table.as_ref().filter(|_| same_plate) {
                Some(near) => Detent::plate_table_from(near, profile, dims, &p, None)?,
                None => Arc::new(Detent::plate_table(profile, &p)?),
            };
            cache.table = Some(table);
            cache.table_key = Some(key);
            cache.detent = None;
        }
        let detent = match &cache.detent {
            Some((q, d)) if *q == p => d.clone(),
            _ => {
                let table = cache.table.clone().expect("built above");
                let d = Arc::new(Detent::from_table(table, p, &path.display().to_string())?);
                cache.detent = Some((p, d.clone()));
                d
            }
        };
        let mut model = ShiftRobot::new(settings.config.clone(), detent.clone(), settings.inputs)
            .map_err(|e| e.to_string())?;
        // said once per plate built, not on every rebuild from the cache
        if let Some(w) = detent.minor_notches_warning().filter(|_| fresh) {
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
