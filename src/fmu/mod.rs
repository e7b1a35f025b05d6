//! The model-independent, version-neutral export engine: what any exported model provides
//! ([`FmuModel`]), the generic variable schema ([`schema`]), the instance ([`instance`], with
//! [`get_set`], [`me`] and [`fmu_state`]), the call-sequence rules of FMI 2.0 and 3.0 as data
//! ([`machine`]), the record format of saved states ([`records`]), the parts of a model
//! description both versions write alike ([`xml`]) and the C-ABI scaffold both shells stand on
//! (`cabi`, the only module of the engine with `unsafe`). The C shells ([`crate::fmi2`],
//! [`crate::fmi3`]) know a model only through this trait and its table, and the engine knows
//! neither shell; the models know nothing of FMI.

pub(crate) mod cabi;
pub mod fmu_state;
pub mod get_set;
pub mod instance;
pub mod machine;
pub mod me;
pub mod records;
pub mod schema;
pub mod xml;

#[cfg(test)]
mod tests;

use records::{RecordWriter, Records};
use schema::Variable;
use std::path::Path;

/// Why a communication step or an event update failed.
#[derive(Clone, Debug, PartialEq)]
pub enum StepError {
    /// The model cannot go on (Error).
    Error(String),
    /// A numerical failure the importer may retry with a smaller step (Discard).
    Discard(String),
}

/// The default experiment of the model description.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Experiment {
    pub stop_time: f64,
    pub step: f64,
    pub tolerance: f64,
}

/// Everything the FMI layer needs from a model. Exporting a model means implementing this trait
/// (with its variable table in [`FmuModel::VARIABLES`]) and adding it to fmu-build's registry (docs/export-layer.md).
pub trait FmuModel: Clone + Sized + 'static {
    /// Parameters and inputs: everything a user sets. Start values are `Settings::default()`.
    type Settings: Clone + Default + PartialEq + 'static;
    /// What the model computes.
    type Outputs: Copy + Default + 'static;
    /// Expensive data kept between builds of the same instance.
    type Cache: Default;

    /// `modelIdentifier`: the binary's name and the FMU's file name.
    const MODEL_IDENTIFIER: &'static str;
    const MODEL_NAME: &'static str;
    /// One sentence for the model description.
    const DESCRIPTION: &'static str;
    /// HTML paragraphs describing the model for `documentation/index.html`.
    const DOCUMENTATION: &'static str;
    /// The variable table.
    const VARIABLES: &'static [Variable<Self::Settings, Self::Outputs>];
    /// The model's own log categories (name, description); the FMI layer adds the status ones.
    const LOG_CATEGORIES: &'static [(&'static str, &'static str)];
    const EXPERIMENT: Experiment;
    /// Files shipped under `resources/`, from the repository's `resources/` directory.
    const RESOURCE_FILES: &'static [&'static str];
    /// The Real parameter that the experiment's tolerance sets, if any (unless the user
    /// set it explicitly, which wins).
    const TOLERANCE_VARIABLE: Option<&'static str>;
    /// Does the model offer Model Exchange (continuous states and event indicators)?
    const MODEL_EXCHANGE: bool;
    /// Number of continuous states and event indicators (Model Exchange).
    const STATES: usize;
    const EVENT_INDICATORS: usize;

    /// Check settings about to replace `current` (a set call): each value on its own and the
    /// files it names; errors name the variable. An importer sets variables one at a time and
    /// in any order (fmpy in the model description's), so the rules between variables wait
    /// for [`FmuModel::validate_relations`].
    fn validate(
        trial: &Self::Settings,
        current: &Self::Settings,
        resources: &Path,
    ) -> Result<(), String>;
    /// Check the rules between parameters (a centroid on its link, the crests in order), on
    /// settings whose values each passed [`FmuModel::validate`]. The engine calls it where the
    /// values are first used together: before every build, at the entry to and the exit from
    /// Initialization Mode (parameters are fixed after it) and in a deserialized state.
    fn validate_relations(settings: &Self::Settings) -> Result<(), String>;
    /// Build the model in its starting state from the settings; errors name the cause.
    fn build(
        settings: &Self::Settings,
        resources: &Path,
        cache: &mut Self::Cache,
    ) -> Result<Self, String>;
    fn set_start_time(&mut self, t0: f64);
    /// The inputs in `settings` are held over the next communication step; edges act now.
    fn apply_inputs(&mut self, settings: &Self::Settings) -> Result<(), StepError>;
    fn advance(&mut self, t_end: f64) -> Result<(), StepError>;

    /// Does [`FmuModel::advance_to_event`] stop at events (FMI 3.0's `mightReturnEarlyFromDoStep`)?
    const EARLY_RETURN: bool = false;

    /// Advance to `t_end` or to the first event on the way, handled: the event's time if it
    /// stopped there before `t_end` (FMI 3.0 early return). By default it never stops early.
    fn advance_to_event(&mut self, t_end: f64) -> Result<Option<f64>, StepError> {
        self.advance(t_end).map(|_| None)
    }
    fn outputs(&self) -> Self::Outputs;
    /// The outputs with the inputs in `settings` as set last: outputs with direct feedthrough
    /// (declared in their rows' dependencies) take them at once, before the next step or event.
    fn outputs_with(&self, _settings: &Self::Settings) -> Self::Outputs {
        self.outputs()
    }
    fn time(&self) -> f64;
    /// A warning for the log, if the last call produced one.
    fn take_message(&mut self) -> Option<String>;
    /// Messages for the `logEvents` category about what happened between two outputs; called
    /// only when that category is on.
    fn event_messages(
        _before: &Self::Outputs,
        _after: &Self::Outputs,
        _push: &mut dyn FnMut(String),
    ) {
    }
    fn save(&self, w: &mut RecordWriter);
    fn load(&mut self, r: &Records) -> Result<(), String>;

    // Model Exchange: the importer integrates the continuous states. The defaults serve a
    // Co-Simulation-only model ([`FmuModel::MODEL_EXCHANGE`] false), which never reaches them.
    fn set_time(&mut self, _t: f64) {}
    fn get_states(&self, _out: &mut [f64]) {}
    fn set_states(&mut self, _x: &[f64]) {}
    fn derivatives(&self, _out: &mut [f64]) -> Result<(), String> {
        Ok(())
    }
    fn event_indicators(&self, _out: &mut [f64]) {}
    /// Apply the events at the current time and states; true if the states changed.
    fn update_discrete(&mut self, _settings: &Self::Settings) -> Result<bool, StepError> {
        Ok(false)
    }
    /// Do the inputs in `settings` need an event to take effect?
    fn input_event_pending(&self, _settings: &Self::Settings) -> bool {
        false
    }
    /// Continuous inputs set in Continuous-Time Mode: those that the derivatives and event
    /// indicators read take their new values at once (FMI: a continuous input changes
    /// continuously between events). Called after every such set call.
    fn set_continuous_inputs(&mut self, _settings: &Self::Settings) {}
}
