//! The small trait through which the FMI layer knows the model, and its implementation for
//! [`ShiftRobot`].

use crate::model::snapshot::{read_state, write_state, RecordWriter, Records};
use crate::model::variables::Settings;
use crate::model::{Inputs, ModelError, Outputs, ShiftRobot};
use crate::ode::Dopri5;
use crate::physics::{load_detent, Detent, DetentParams};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Why a communication step failed.
#[derive(Clone, Debug, PartialEq)]
pub enum StepError {
    /// The model cannot go on (fmi2Error).
    Error(String),
    /// A numerical failure the importer may retry with a smaller step (fmi2Discard).
    Discard(String),
}

/// What the FMI layer needs from a model.
pub trait CoSimModel: Clone + Sized {
    /// Expensive data kept between builds (the shifter's tables).
    type Cache: Default;
    /// Build the model in its starting state from the settings; errors name the cause.
    fn build(
        settings: &Settings,
        resources: &Path,
        cache: &mut Self::Cache,
    ) -> Result<Self, String>;
    fn set_start_time(&mut self, t0: f64);
    /// Inputs held over the next communication step; edges act now.
    fn apply_inputs(&mut self, inputs: Inputs) -> Result<(), StepError>;
    fn advance(&mut self, t_end: f64) -> Result<(), StepError>;
    fn outputs(&self) -> Outputs;
    fn time(&self) -> f64;
    /// A warning for the log, if the last call produced one.
    fn take_message(&mut self) -> Option<String>;
    fn save(&self, w: &mut RecordWriter);
    fn load(&mut self, r: &Records) -> Result<(), String>;

    // Model Exchange: the importer integrates the continuous states.
    const STATES: usize;
    const EVENT_INDICATORS: usize;
    fn set_time(&mut self, t: f64);
    fn get_states(&self, out: &mut [f64]);
    fn set_states(&mut self, x: &[f64]);
    fn derivatives(&self, out: &mut [f64]) -> Result<(), String>;
    fn event_indicators(&self, out: &mut [f64]);
    /// Apply the events at the current time and states; true if the states changed.
    fn update_discrete(&mut self, inputs: Inputs) -> Result<bool, StepError>;
    /// Do these inputs need an event to take effect?
    fn input_event_pending(&self, inputs: Inputs) -> bool;
}

/// The last detent built, by profile path and parameters.
#[derive(Default)]
pub struct DetentCache {
    key: Option<(PathBuf, DetentParams)>,
    detent: Option<Arc<Detent>>,
}

fn step_error(e: ModelError) -> StepError {
    match e {
        ModelError::OutOfProfile { .. } => StepError::Error(e.to_string()),
        ModelError::Solver(_) => StepError::Discard(e.to_string()),
    }
}

impl CoSimModel for ShiftRobot {
    type Cache = DetentCache;

    fn build(
        settings: &Settings,
        resources: &Path,
        cache: &mut DetentCache,
    ) -> Result<Self, String> {
        settings.validate().map_err(|e| e.to_string())?;
        let path = settings.profile_path(resources);
        let key = (path.clone(), settings.detent);
        let detent = match (&cache.key, &cache.detent) {
            (Some(k), Some(d)) if *k == key => d.clone(),
            _ => {
                let d = Arc::new(load_detent(&path, settings.detent)?);
                cache.key = Some(key);
                cache.detent = Some(d.clone());
                d
            }
        };
        ShiftRobot::new(settings.config.clone(), detent, settings.inputs).map_err(|e| e.to_string())
    }

    fn set_start_time(&mut self, t0: f64) {
        ShiftRobot::set_start_time(self, t0)
    }

    fn apply_inputs(&mut self, inputs: Inputs) -> Result<(), StepError> {
        self.set_inputs(inputs).map_err(step_error)
    }

    fn advance(&mut self, t_end: f64) -> Result<(), StepError> {
        ShiftRobot::advance(self, t_end).map_err(step_error)
    }

    fn outputs(&self) -> Outputs {
        ShiftRobot::outputs(self)
    }

    fn time(&self) -> f64 {
        ShiftRobot::time(self)
    }

    fn take_message(&mut self) -> Option<String> {
        self.take_warning()
    }

    fn save(&self, w: &mut RecordWriter) {
        write_state(w, self.state());
        w.f64s("solver", &self.solver().export());
    }

    const STATES: usize = 3;
    const EVENT_INDICATORS: usize = crate::model::EVENT_INDICATORS;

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

    fn update_discrete(&mut self, inputs: Inputs) -> Result<bool, StepError> {
        ShiftRobot::update_discrete(self, inputs).map_err(step_error)
    }

    fn input_event_pending(&self, inputs: Inputs) -> bool {
        let applied = self.state().applied;
        inputs.locked != applied.locked
            || (matches!(self.state().phase, crate::model::Phase::Active { .. })
                && inputs.x != applied.x)
            || inputs.y != applied.y
    }

    fn load(&mut self, r: &Records) -> Result<(), String> {
        let state = read_state(r)?;
        let solver = Dopri5::import(self.config().tol, r.f64s("solver")?)
            .ok_or("state field `solver` has the wrong length")?;
        self.restore(state, solver);
        Ok(())
    }
}
