//! The version-neutral FMU instance in safe Rust, generic over the model: life cycle, settings,
//! the lazily built model, logging, Co-Simulation stepping and Co-Simulation Event Mode.
//! Getters and setters are in [`super::get_set`], Model Exchange in [`super::me`], FMU states
//! in [`super::fmu_state`]. The call-sequence rules are those of the version the instance was
//! created through ([`super::machine::Rules`]). The C shells (`crate::fmi2`, `crate::fmi3`) only
//! convert arguments, add their function's name to the messages queued here and forward them.

pub use super::machine::{
    error, Api, CallError, EventInfo, FmuKind, LogMessage, MachineState, Rules, Status, Version,
};
use super::xml;
use crate::fmu::schema::by_name;
use crate::fmu::{FmuModel, StepError};
use std::path::PathBuf;

/// What a Co-Simulation importer chose at instantiation (FMI 3.0; FMI 2.0 has neither).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct CoSimulationOptions {
    /// The importer handles events in Event Mode between steps.
    pub event_mode_used: bool,
    /// A step may end early, at the model's first event.
    pub early_return_allowed: bool,
}

/// One FMU instance of model `M`.
pub struct Instance<M: FmuModel> {
    pub name: String,
    /// The GUID or instantiation token checked at instantiation (rendering the model description to hash it again
    /// would cost more than a whole communication step).
    pub(super) guid: String,
    pub kind: FmuKind,
    pub state: MachineState,
    /// The call-sequence rules of the version the instance was created through.
    pub rules: &'static Rules,
    /// The importer's Co-Simulation options.
    pub cs: CoSimulationOptions,
    /// The status of the last communication step (FMI 2.0's status query for the step).
    pub last_step: Status,
    pub(super) settings: M::Settings,
    /// Scratch copy of the settings that a set call changes first (equal to `settings` between
    /// calls), so that a rejected call changes nothing and an accepted one allocates nothing.
    pub(super) trial: M::Settings,
    pub(super) resources: PathBuf,
    pub(super) model: Option<M>,
    pub(super) cache: M::Cache,
    pub(super) dirty: bool,
    pub(super) outputs: M::Outputs,
    pub(super) time: f64,
    pub(super) start_time: f64,
    pub(super) stop_time: Option<f64>,
    pub(super) last_successful_time: f64,
    /// The tolerance variable was set by the user: it wins over the experiment's tolerance.
    pub(super) tolerance_explicit: bool,
    /// Co-Simulation: an input changed since the last step, so outputs with direct
    /// feedthrough are recomputed on the next get (otherwise the step's outputs stand).
    pub(super) inputs_since_step: bool,
    /// Model Exchange: the time of the last event (time may not be set before it).
    pub(super) event_time: f64,
    /// The FMU states handed out to the importer.
    pub(super) states: super::fmu_state::StateStore<M>,
    logging_on: bool,
    categories: Vec<&'static str>,
    pub log: Vec<LogMessage>,
    /// Storage behind the pointers the String getters return (valid until the next call).
    pub strings: Vec<std::ffi::CString>,
}

impl<M: FmuModel> Instance<M> {
    /// The instance once the interface (`identity`: the GUID or instantiation token it was
    /// checked against, kept in saved states) and the resource directory are known: every FMI
    /// version's instantiation ends here.
    pub fn create(
        name: &str,
        kind: FmuKind,
        rules: &'static Rules,
        cs: CoSimulationOptions,
        identity: String,
        resources: PathBuf,
        logging_on: bool,
    ) -> Result<Instance<M>, String> {
        if kind == FmuKind::ModelExchange && !M::MODEL_EXCHANGE {
            return Err(format!(
                "{} offers Co-Simulation only, not Model Exchange",
                M::MODEL_IDENTIFIER
            ));
        }
        // a model that reads no resources does not look at the directory
        if !M::RESOURCE_FILES.is_empty() && !resources.is_dir() {
            return Err(format!(
                "resource directory `{}` does not exist",
                resources.display()
            ));
        }
        let mut inst = Instance {
            name: name.to_string(),
            guid: identity,
            kind,
            state: MachineState::Instantiated,
            rules,
            cs,
            last_step: Status::Ok,
            settings: M::Settings::default(),
            trial: M::Settings::default(),
            resources,
            model: None,
            cache: M::Cache::default(),
            dirty: true,
            outputs: M::Outputs::default(),
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            last_successful_time: 0.0,
            tolerance_explicit: false,
            inputs_since_step: false,
            event_time: 0.0,
            states: Default::default(),
            logging_on,
            categories: xml::log_categories::<M>().map(|c| c.0).collect(),
            log: Vec::new(),
            strings: Vec::new(),
        };
        let mut m = M::build(&inst.settings, &inst.resources, &mut inst.cache)?;
        inst.finite_outputs(&m.outputs())?;
        if let Some(w) = m.take_message() {
            inst.push_warning(w);
        }
        inst.outputs = m.outputs();
        inst.model = Some(m);
        inst.dirty = false;
        Ok(inst)
    }

    /// Every Real output of `o` is finite, or the first that is not, named.
    pub(super) fn finite_outputs(&self, o: &M::Outputs) -> Result<(), String> {
        for v in M::VARIABLES {
            if let crate::fmu::schema::Kind::RealOutput(get) = v.kind {
                let x = get(o);
                if !x.is_finite() {
                    return Err(format!("`{}` = {x} is not finite", v.name));
                }
            }
        }
        Ok(())
    }

    fn events_logged(&self) -> bool {
        self.logging_on
            && self
                .categories
                .iter()
                .any(|c| *c == "logEvents" || *c == "logAll")
    }

    /// Log (category logEvents) what the model reports between `before` and the current
    /// outputs; messages are formatted only when that category is on.
    pub(super) fn log_transitions(&mut self, before: &M::Outputs) {
        if !self.events_logged() {
            return;
        }
        let log = &mut self.log;
        M::event_messages(before, &self.outputs, &mut |text| {
            log.push(LogMessage {
                status: Status::Ok,
                category: "logEvents",
                text,
            })
        });
    }

    pub(super) fn push_warning(&mut self, w: String) {
        self.log.push(LogMessage {
            status: Status::Warning,
            category: "logStatusWarning",
            text: w,
        });
    }

    /// Record a failed call (always forwarded: the importer filters).
    pub fn log_error(&mut self, e: &CallError) {
        let category = match e.status {
            Status::Warning => "logStatusWarning",
            Status::Fatal => "logStatusFatal",
            _ => "logStatusError",
        };
        self.log.push(LogMessage {
            status: e.status,
            category,
            text: e.text.clone(),
        });
    }

    /// The call-sequence check at the top of every function.
    pub fn check(&self, api: Api) -> Result<(), CallError> {
        self.rules.check(self.kind, self.state, api)
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), CallError> {
        let mut cats = Vec::new();
        for c in categories {
            match xml::log_categories::<M>().find(|k| k.0 == *c) {
                Some(k) => cats.push(k.0),
                None => return Err(error(format!("unknown log category `{c}`"))),
            }
        }
        self.logging_on = on;
        self.categories = if cats.is_empty() {
            xml::log_categories::<M>().map(|c| c.0).collect()
        } else {
            cats
        };
        Ok(())
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<(), CallError> {
        if !start.is_finite() {
            return Err(error(format!("startTime = {start} is not finite")));
        }
        if let Some(t) = stop {
            if !(t.is_finite() && t >= start) {
                return Err(error(format!(
                    "stopTime = {t} is not a finite time at or after startTime = {start}"
                )));
            }
        }
        let tol_var = M::TOLERANCE_VARIABLE.and_then(|n| by_name(M::VARIABLES, n));
        if let (Some(tol), Some(var)) = (tolerance, tol_var) {
            if !(tol.is_finite() && tol > 0.0) {
                return Err(error(format!("tolerance = {tol} must be finite and > 0")));
            }
            // an explicitly set tolerance parameter is the more specific setting and wins
            if !self.tolerance_explicit {
                if let crate::fmu::schema::Kind::RealSetting { set, .. } = var.kind {
                    let mut trial = self.settings.clone();
                    set(&mut trial, tol);
                    M::validate(&trial, &self.settings, &self.resources)
                        .map_err(|e| error(format!("tolerance: {e}")))?;
                    self.replace_settings(trial);
                    self.dirty = true;
                }
            }
        }
        self.start_time = start;
        self.stop_time = stop;
        self.time = start;
        Ok(())
    }

    /// Rebuild the model from the settings if they changed.
    pub(super) fn ensure_model(&mut self) -> Result<&mut M, CallError> {
        if self.dirty || self.model.is_none() {
            // the values were each checked when set; here they are first used together
            M::validate_relations(&self.settings).map_err(error)?;
            let mut m =
                M::build(&self.settings, &self.resources, &mut self.cache).map_err(error)?;
            m.set_start_time(self.start_time);
            // parameters that make the model non-finite are refused here, never stepped
            self.finite_outputs(&m.outputs())
                .map_err(|e| error(format!("the parameters give a non-finite model: {e}")))?;
            if let Some(w) = m.take_message() {
                self.push_warning(w);
            }
            self.outputs = m.outputs();
            self.model = Some(m);
            self.dirty = false;
        }
        Ok(self.model.as_mut().expect("model built above"))
    }

    pub fn enter_initialization_mode(&mut self) -> Result<(), CallError> {
        self.dirty = true; // start time may have changed
        self.ensure_model()?;
        self.state = MachineState::InitializationMode;
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> Result<(), CallError> {
        self.ensure_model()?;
        self.time = self.start_time;
        self.last_successful_time = self.start_time;
        self.event_time = self.start_time;
        self.state = match self.kind {
            // a Co-Simulation importer that uses event mode starts in it
            FmuKind::CoSimulation if self.cs.event_mode_used => MachineState::EventMode,
            FmuKind::CoSimulation => MachineState::StepMode,
            FmuKind::ModelExchange => MachineState::EventMode,
        };
        Ok(())
    }

    /// Co-Simulation: leave Event Mode for Step Mode (FMI 3.0).
    pub fn enter_step_mode(&mut self) -> Result<(), CallError> {
        self.state = MachineState::StepMode;
        Ok(())
    }

    pub fn terminate(&mut self) -> Result<(), CallError> {
        self.state = MachineState::Terminated;
        Ok(())
    }

    pub fn reset(&mut self) -> Result<(), CallError> {
        self.replace_settings(M::Settings::default());
        self.tolerance_explicit = false;
        self.start_time = 0.0;
        self.stop_time = None;
        self.time = 0.0;
        self.last_successful_time = 0.0;
        self.dirty = true;
        self.ensure_model()?;
        self.state = MachineState::Instantiated;
        Ok(())
    }

    /// [`Instance::step`] without the early-return time.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), CallError> {
        self.step(t, h).map(|_| ())
    }

    /// A communication step from `t` to `t + h` with the inputs held. When the importer allowed
    /// early return, it ends at the first event on the way (the model's
    /// [`FmuModel::advance_to_event`]) and returns that event's time.
    pub fn step(&mut self, t: f64, h: f64) -> Result<Option<f64>, CallError> {
        let early = self.cs.early_return_allowed;
        if !(t.is_finite() && h.is_finite()) {
            return Err(error(format!(
                "currentCommunicationPoint = {t} and communicationStepSize = {h} must be finite"
            )));
        }
        if h <= 0.0 {
            return Err(error(format!("communicationStepSize = {h} must be > 0")));
        }
        if (t - self.time).abs() > 1e-9 * (1.0 + self.time.abs()) {
            return Err(error(format!(
                "currentCommunicationPoint = {t} does not match the FMU's time {}",
                self.time
            )));
        }
        let t_end = t + h;
        if let Some(stop) = self.stop_time {
            if t_end > stop + 1e-9 * (1.0 + stop.abs()) {
                return Err(error(format!(
                    "the step to {t_end} passes stopTime = {stop}"
                )));
            }
        }
        let before = self.outputs;
        self.inputs_since_step = false;
        let model = self
            .model
            .as_mut()
            .expect("model exists after initialization");
        let result = model.apply_inputs(&self.settings).and_then(|_| {
            if early {
                model.advance_to_event(t_end)
            } else {
                model.advance(t_end).map(|_| None)
            }
        });
        let warning = model.take_message();
        let reached = model.time();
        self.outputs = model.outputs();
        // a step that produced a non-finite value fails; it never returns OK with it
        let result = result.and_then(|stopped| {
            self.finite_outputs(&self.outputs)
                .map_err(|e| StepError::Error(format!("the step produced a non-finite value: {e}")))
                .map(|_| stopped)
        });
        if let Some(w) = warning {
            self.push_warning(w);
        }
        self.log_transitions(&before);
        match result {
            Ok(Some(te)) if te < t_end => {
                self.time = te;
                self.last_successful_time = te;
                Ok(Some(te))
            }
            Ok(_) => {
                self.time = t_end;
                self.last_successful_time = t_end;
                Ok(None)
            }
            Err(StepError::Discard(m)) => {
                self.last_successful_time = reached;
                self.state = MachineState::StepFailed;
                Err(CallError {
                    status: Status::Discard,
                    text: m,
                })
            }
            Err(StepError::Error(m)) => {
                self.last_successful_time = reached;
                self.state = MachineState::Error;
                Err(error(m))
            }
        }
    }

    pub fn last_successful_time(&self) -> f64 {
        self.last_successful_time
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    /// Mark the instance failed for good (after a panic).
    pub fn set_fatal(&mut self) {
        self.state = MachineState::Fatal;
    }

    /// The outputs as of the last call.
    pub fn outputs(&self) -> &M::Outputs {
        &self.outputs
    }

    /// Replace the settings outside a set call (the scratch copy follows).
    pub(super) fn replace_settings(&mut self, s: M::Settings) {
        self.trial.clone_from(&s);
        self.settings = s;
    }
}
