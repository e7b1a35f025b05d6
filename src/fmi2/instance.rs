//! The FMI 2.0 Co-Simulation instance in safe Rust: call-sequence state machine, settings,
//! lazily built model, stepping, FMU state. The C shims in [`super::ffi`] only convert arguments
//! and forward log messages queued here.

use super::model_api::{CoSimModel, StepError};
use super::xml;
use crate::model::snapshot::{read_settings, write_settings, RecordWriter, Records};
use crate::model::variables::{lookup, Causality, Kind, Settings, VarType, Variability, Variable};
use crate::model::Outputs;
use std::path::PathBuf;

/// FMI status codes (fmi2Status).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
#[repr(i32)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}

/// States of the FMI 2.0 Co-Simulation state machine, one bit each.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u32)]
pub enum MachineState {
    Instantiated = 1,
    InitializationMode = 2,
    StepComplete = 4,
    StepFailed = 8,
    Terminated = 16,
    Error = 32,
    Fatal = 64,
    EventMode = 128,
    ContinuousTimeMode = 256,
}

impl MachineState {
    pub fn name(self) -> &'static str {
        match self {
            MachineState::Instantiated => "instantiated",
            MachineState::InitializationMode => "initialization mode",
            MachineState::StepComplete => "step complete",
            MachineState::StepFailed => "step failed",
            MachineState::Terminated => "terminated",
            MachineState::Error => "error",
            MachineState::Fatal => "fatal",
            MachineState::EventMode => "event mode",
            MachineState::ContinuousTimeMode => "continuous-time mode",
        }
    }

    fn from_bits(b: u64) -> Option<MachineState> {
        use MachineState::*;
        [
            Instantiated,
            InitializationMode,
            StepComplete,
            StepFailed,
            Terminated,
            Error,
            Fatal,
        ]
        .into_iter()
        .find(|s| *s as u64 == b)
    }
}

const INST: u32 = MachineState::Instantiated as u32;
const INIT: u32 = MachineState::InitializationMode as u32;
const DONE: u32 = MachineState::StepComplete as u32;
const FAIL: u32 = MachineState::StepFailed as u32;
const TERM: u32 = MachineState::Terminated as u32;
const ERR: u32 = MachineState::Error as u32;
const EVT: u32 = MachineState::EventMode as u32;
const CT: u32 = MachineState::ContinuousTimeMode as u32;

/// The states in which each API function may be called (Co-Simulation and Model Exchange
/// states together; an instance only ever enters the states of its own kind).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Api {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    Get,
    Set,
    FmuState,
    DoStep,
    CancelStep,
    GetStatus,
    InputDerivatives,
    OutputDerivatives,
    DirectionalDerivative,
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetDerivatives,
    GetNominals,
}

impl Api {
    fn mask(self) -> u32 {
        const ANY: u32 = INST | INIT | DONE | FAIL | TERM | ERR | EVT | CT;
        match self {
            Api::SetDebugLogging | Api::Reset => ANY,
            Api::SetupExperiment | Api::EnterInitializationMode => INST,
            Api::ExitInitializationMode => INIT,
            Api::Terminate => DONE | FAIL | EVT | CT,
            Api::Get | Api::GetDerivatives => INIT | DONE | FAIL | TERM | ERR | EVT | CT,
            Api::FmuState => ANY,
            Api::Set => INST | INIT | DONE | EVT | CT,
            Api::DoStep => DONE,
            Api::GetStatus => DONE | FAIL | TERM | ERR,
            Api::CancelStep | Api::InputDerivatives | Api::OutputDerivatives => {
                INST | INIT | DONE | FAIL
            }
            Api::DirectionalDerivative => INIT | DONE | FAIL | TERM | ERR | EVT | CT,
            Api::EnterEventMode => EVT | CT,
            Api::NewDiscreteStates | Api::EnterContinuousTimeMode => EVT,
            Api::CompletedIntegratorStep | Api::SetContinuousStates => CT,
            Api::SetTime => EVT | CT,
            Api::GetNominals => INST | INIT | EVT | CT | TERM | ERR,
        }
    }

    /// Functions that belong to one interface only.
    fn kind(self) -> Option<FmuKind> {
        match self {
            Api::DoStep
            | Api::CancelStep
            | Api::GetStatus
            | Api::InputDerivatives
            | Api::OutputDerivatives => Some(FmuKind::CoSimulation),
            Api::EnterEventMode
            | Api::NewDiscreteStates
            | Api::EnterContinuousTimeMode
            | Api::CompletedIntegratorStep
            | Api::SetTime
            | Api::SetContinuousStates
            | Api::GetDerivatives
            | Api::GetNominals => Some(FmuKind::ModelExchange),
            _ => None,
        }
    }
}

/// The interface an instance was created for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FmuKind {
    ModelExchange,
    CoSimulation,
}

/// What fmi2NewDiscreteStates reports (fmi2EventInfo).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EventInfo {
    pub new_discrete_states_needed: bool,
    pub terminate_simulation: bool,
    pub nominals_changed: bool,
    pub values_changed: bool,
    pub next_event_time: Option<f64>,
}

/// A message for the importer's logger.
#[derive(Clone, Debug, PartialEq)]
pub struct LogMessage {
    pub status: Status,
    pub category: &'static str,
    pub text: String,
}

/// An error of a call: status (Error, Discard or Fatal) and the message.
#[derive(Clone, Debug, PartialEq)]
pub struct CallError {
    pub status: Status,
    pub text: String,
}

fn error(text: impl Into<String>) -> CallError {
    CallError {
        status: Status::Error,
        text: text.into(),
    }
}

/// Parse an FMI resource location URI into a directory path.
pub fn resource_dir(uri: &str) -> Result<PathBuf, String> {
    let rest = uri
        .strip_prefix("file://localhost/")
        .map(|r| format!("/{r}"))
        .or_else(|| uri.strip_prefix("file:///").map(|r| format!("/{r}")))
        .or_else(|| uri.strip_prefix("file:/").map(|r| format!("/{r}")))
        .ok_or_else(|| format!("fmuResourceLocation `{uri}` is not a file URI (file:///...)"))?;
    let bytes = rest.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = rest
                .get(i + 1..i + 3)
                .and_then(|h| u8::from_str_radix(h, 16).ok());
            match hex {
                Some(b) => {
                    out.push(b);
                    i += 3;
                    continue;
                }
                None => {
                    return Err(format!(
                        "fmuResourceLocation `{uri}` has a bad percent escape at byte {i}"
                    ))
                }
            }
        }
        out.push(bytes[i]);
        i += 1;
    }
    let mut path =
        String::from_utf8(out).map_err(|_| format!("fmuResourceLocation `{uri}` is not UTF-8"))?;
    // A Windows drive path: file:///C:/dir -> C:/dir
    if path.len() > 2 && path.as_bytes()[2] == b':' {
        path.remove(0);
    }
    while path.len() > 1 && path.ends_with('/') {
        path.pop();
    }
    Ok(PathBuf::from(path))
}

/// A saved FMU state (`fmi2FMUstate`).
#[derive(Clone)]
pub struct Snapshot<M: CoSimModel> {
    /// Marks a live snapshot of this FMU, to reject foreign pointers.
    pub tag: u64,
    machine: MachineState,
    settings: Settings,
    model: Option<M>,
    time: f64,
    last_successful_time: f64,
    start_time: f64,
    stop_time: Option<f64>,
}

/// Tag of a live [`Snapshot`].
pub const SNAPSHOT_TAG: u64 = 0x5348_4946_5452_4f42; // "SHIFTROB"
/// Magic and version of the serialized FMU state.
pub const STATE_MAGIC: &[u8; 8] = b"SRFMUST\0";
pub const STATE_VERSION: u32 = 1;

/// One FMU instance.
pub struct Instance<M: CoSimModel> {
    pub name: String,
    pub kind: FmuKind,
    pub state: MachineState,
    settings: Settings,
    resources: PathBuf,
    model: Option<M>,
    cache: M::Cache,
    dirty: bool,
    outputs: Outputs,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    last_successful_time: f64,
    /// rel_tol was set by fmi2SetReal: it wins over fmi2SetupExperiment's tolerance.
    rel_tol_explicit: bool,
    logging_on: bool,
    categories: Vec<&'static str>,
    pub log: Vec<LogMessage>,
    /// Storage behind the pointers returned by fmi2GetString (valid until the next call).
    pub strings: Vec<std::ffi::CString>,
}

impl<M: CoSimModel> Instance<M> {
    /// fmi2Instantiate: checks GUID and resources and loads the profile.
    pub fn new(
        name: &str,
        kind: FmuKind,
        guid: &str,
        resource_uri: Option<&str>,
        logging_on: bool,
    ) -> Result<Instance<M>, String> {
        let want = xml::guid();
        if guid != want {
            return Err(format!("fmuGUID `{guid}` does not match this FMU's GUID `{want}`: the modelDescription.xml and the binary are from different builds"));
        }
        let resources = match resource_uri {
            Some(uri) => resource_dir(uri)?,
            None => return Err("fmuResourceLocation is NULL: the FMU needs its resources/ directory for the plate profile".into()),
        };
        if !resources.is_dir() {
            return Err(format!(
                "resource directory `{}` does not exist",
                resources.display()
            ));
        }
        let mut inst = Instance {
            name: name.to_string(),
            kind,
            state: MachineState::Instantiated,
            settings: Settings::default(),
            resources,
            model: None,
            cache: M::Cache::default(),
            dirty: true,
            outputs: Outputs::default(),
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            last_successful_time: 0.0,
            rel_tol_explicit: false,
            logging_on,
            categories: xml::LOG_CATEGORIES.iter().map(|c| c.0).collect(),
            log: Vec::new(),
            strings: Vec::new(),
        };
        // load the default profile now, so a broken FMU fails at instantiation
        let m = M::build(&inst.settings, &inst.resources, &mut inst.cache)?;
        inst.outputs = m.outputs();
        inst.model = Some(m);
        inst.dirty = false;
        Ok(inst)
    }

    fn events_logged(&self) -> bool {
        self.logging_on
            && self
                .categories
                .iter()
                .any(|c| *c == "logEvents" || *c == "logAll")
    }

    /// Log (category logEvents) the impacts and the settling that happened since `before`;
    /// messages are formatted only when that category is on.
    fn log_transitions(&mut self, function: &str, before: &Outputs) {
        if !self.events_logged() {
            return;
        }
        let o = self.outputs;
        let mut push = |text: String| {
            self.log.push(LogMessage {
                status: Status::Ok,
                category: "logEvents",
                text,
            })
        };
        for (name, was, now) in [
            ("self-lock", before.lock_hits, o.lock_hits),
            ("limit", before.limit_hits, o.limit_hits),
        ] {
            if now > was {
                push(format!("{function}: t = {:.6} s: {} impact(s) on the {name} block ({now} in this process)", o.time, now - was));
            }
        }
        if o.settled && !before.settled {
            push(format!(
                "{function}: the lever settled {:.6} s into the passive process at {:.4} deg in gear {}{}",
                o.settle_time,
                o.phi1.to_degrees(),
                o.gear,
                if o.gear_skip { " (gear-skip)" } else { "" }
            ));
        }
    }

    fn push_warning(&mut self, function: &str, w: String) {
        self.log.push(LogMessage {
            status: Status::Warning,
            category: "logStatusWarning",
            text: format!("{function}: {w}"),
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
    pub fn check(&self, api: Api, function: &str) -> Result<(), CallError> {
        if self.state == MachineState::Fatal {
            return Err(CallError { status: Status::Fatal, text: format!("{function}: the instance is in the fatal state; only fmi2FreeInstance is allowed") });
        }
        if let Some(kind) = api.kind() {
            if kind != self.kind {
                return Err(error(format!(
                    "{function}: not available: this instance was instantiated for {:?}",
                    self.kind
                )));
            }
        }
        if api.mask() & self.state as u32 == 0 {
            return Err(error(format!(
                "{function}: illegal call sequence: not allowed in state `{}`",
                self.state.name()
            )));
        }
        Ok(())
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), CallError> {
        let mut cats = Vec::new();
        for c in categories {
            match xml::LOG_CATEGORIES.iter().find(|k| k.0 == *c) {
                Some(k) => cats.push(k.0),
                None => {
                    return Err(error(format!(
                        "fmi2SetDebugLogging: unknown log category `{c}`"
                    )))
                }
            }
        }
        self.logging_on = on;
        self.categories = if cats.is_empty() {
            xml::LOG_CATEGORIES.iter().map(|c| c.0).collect()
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
            return Err(error(format!(
                "fmi2SetupExperiment: startTime = {start} is not finite"
            )));
        }
        if let Some(t) = stop {
            if !(t.is_finite() && t >= start) {
                return Err(error(format!("fmi2SetupExperiment: stopTime = {t} is not a finite time at or after startTime = {start}")));
            }
        }
        if let Some(tol) = tolerance {
            if !(tol.is_finite() && tol > 0.0) {
                return Err(error(format!(
                    "fmi2SetupExperiment: tolerance = {tol} must be finite and > 0"
                )));
            }
            // an explicitly set rel_tol parameter is the more specific setting and wins
            if !self.rel_tol_explicit {
                let mut trial = self.settings.clone();
                trial.config.tol.rel = tol;
                trial
                    .validate()
                    .map_err(|e| error(format!("fmi2SetupExperiment: tolerance: {e}")))?;
                self.settings = trial;
                self.dirty = true;
            }
        }
        self.start_time = start;
        self.stop_time = stop;
        self.time = start;
        Ok(())
    }

    /// Rebuild the model from the settings if they changed.
    fn ensure_model(&mut self, function: &str) -> Result<&mut M, CallError> {
        if self.dirty || self.model.is_none() {
            let mut m = M::build(&self.settings, &self.resources, &mut self.cache)
                .map_err(|e| error(format!("{function}: {e}")))?;
            m.set_start_time(self.start_time);
            self.outputs = m.outputs();
            self.model = Some(m);
            self.dirty = false;
        }
        Ok(self.model.as_mut().expect("model built above"))
    }

    pub fn enter_initialization_mode(&mut self) -> Result<(), CallError> {
        self.dirty = true; // start time may have changed
        self.ensure_model("fmi2EnterInitializationMode")?;
        self.state = MachineState::InitializationMode;
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> Result<(), CallError> {
        self.ensure_model("fmi2ExitInitializationMode")?;
        self.time = self.start_time;
        self.last_successful_time = self.start_time;
        self.state = match self.kind {
            FmuKind::CoSimulation => MachineState::StepComplete,
            FmuKind::ModelExchange => MachineState::EventMode,
        };
        Ok(())
    }

    pub fn terminate(&mut self) -> Result<(), CallError> {
        self.state = MachineState::Terminated;
        Ok(())
    }

    pub fn reset(&mut self) -> Result<(), CallError> {
        self.settings = Settings::default();
        self.rel_tol_explicit = false;
        self.start_time = 0.0;
        self.stop_time = None;
        self.time = 0.0;
        self.last_successful_time = 0.0;
        self.dirty = true;
        self.ensure_model("fmi2Reset")?;
        self.state = MachineState::Instantiated;
        Ok(())
    }

    fn variable(ty: VarType, vr: u32, function: &str) -> Result<&'static Variable, CallError> {
        lookup(ty, vr).ok_or_else(|| {
            error(format!(
                "{function}: unknown value reference {vr} for type {ty:?}"
            ))
        })
    }

    fn refresh_for_get(&mut self, function: &str) -> Result<(), CallError> {
        if matches!(self.state, MachineState::InitializationMode) && self.dirty {
            self.ensure_model(function)?;
        }
        if self.kind == FmuKind::ModelExchange {
            // the importer moves time and states: outputs follow them
            if let Some(m) = &self.model {
                self.outputs = m.outputs();
            }
        }
        Ok(())
    }

    // ------------------------------------------------------------------ Model Exchange

    fn me_model(&mut self) -> &mut M {
        self.model
            .as_mut()
            .expect("model exists after initialization")
    }

    fn model_error(&mut self, function: &str, e: StepError) -> CallError {
        match e {
            StepError::Error(m) => {
                self.state = MachineState::Error;
                error(format!("{function}: {m}"))
            }
            StepError::Discard(m) => CallError {
                status: Status::Discard,
                text: format!("{function}: {m}"),
            },
        }
    }

    pub fn enter_event_mode(&mut self) -> Result<(), CallError> {
        self.state = MachineState::EventMode;
        Ok(())
    }

    pub fn enter_continuous_time_mode(&mut self) -> Result<(), CallError> {
        self.state = MachineState::ContinuousTimeMode;
        Ok(())
    }

    /// fmi2NewDiscreteStates: apply the event at the current time and states.
    pub fn new_discrete_states(&mut self) -> Result<EventInfo, CallError> {
        let inputs = self.settings.inputs;
        let before = self.outputs;
        let m = self.me_model();
        let result = m.update_discrete(inputs);
        if let Some(w) = m.take_message() {
            self.push_warning("fmi2NewDiscreteStates", w);
        }
        let changed = result.map_err(|e| self.model_error("fmi2NewDiscreteStates", e))?;
        self.outputs = self.me_model().outputs();
        self.log_transitions("fmi2NewDiscreteStates", &before);
        Ok(EventInfo {
            values_changed: changed,
            ..EventInfo::default()
        })
    }

    /// fmi2CompletedIntegratorStep: `(enter event mode, terminate)`. An event is needed when a
    /// continuous input changed that the model samples at events (the rod position in the active
    /// phase).
    pub fn completed_integrator_step(&mut self) -> Result<(bool, bool), CallError> {
        let inputs = self.settings.inputs;
        let m = self.me_model();
        Ok((m.input_event_pending(inputs), false))
    }

    pub fn set_time(&mut self, t: f64) -> Result<(), CallError> {
        if !t.is_finite() {
            return Err(error(format!("fmi2SetTime: time = {t} is not finite")));
        }
        self.time = t;
        self.me_model().set_time(t);
        Ok(())
    }

    fn check_nx(function: &str, n: usize, want: usize, what: &str) -> Result<(), CallError> {
        if n != want {
            return Err(error(format!(
                "{function}: {what} has {n} elements, this FMU has {want}"
            )));
        }
        Ok(())
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), CallError> {
        Self::check_nx("fmi2SetContinuousStates", x.len(), M::STATES, "nx")?;
        if let Some(v) = x.iter().find(|v| !v.is_finite()) {
            return Err(error(format!(
                "fmi2SetContinuousStates: state value {v} is not finite"
            )));
        }
        self.me_model().set_states(x);
        Ok(())
    }

    pub fn get_continuous_states(&mut self, out: &mut [f64]) -> Result<(), CallError> {
        Self::check_nx("fmi2GetContinuousStates", out.len(), M::STATES, "nx")?;
        self.ensure_model("fmi2GetContinuousStates")?
            .get_states(out);
        Ok(())
    }

    pub fn get_nominals(&mut self, out: &mut [f64]) -> Result<(), CallError> {
        Self::check_nx(
            "fmi2GetNominalsOfContinuousStates",
            out.len(),
            M::STATES,
            "nx",
        )?;
        out.fill(1.0);
        Ok(())
    }

    pub fn get_derivatives(&mut self, out: &mut [f64]) -> Result<(), CallError> {
        Self::check_nx("fmi2GetDerivatives", out.len(), M::STATES, "nx")?;
        let r = self.ensure_model("fmi2GetDerivatives")?.derivatives(out);
        // outside the plate the derivatives do not exist: ask for a smaller step (fmi2Discard)
        r.map_err(|m| CallError {
            status: Status::Discard,
            text: format!("fmi2GetDerivatives: {m}"),
        })
    }

    pub fn get_event_indicators(&mut self, out: &mut [f64]) -> Result<(), CallError> {
        Self::check_nx(
            "fmi2GetEventIndicators",
            out.len(),
            M::EVENT_INDICATORS,
            "ni",
        )?;
        self.ensure_model("fmi2GetEventIndicators")?
            .event_indicators(out);
        Ok(())
    }

    /// The shared loop of the typed getters: look each value reference up in the table and
    /// read it from the settings (parameters, inputs) or the outputs.
    fn get_values<T>(
        &mut self,
        ty: VarType,
        function: &str,
        vrs: &[u32],
        out: &mut [T],
        read: impl Fn(&Kind, &Settings, &Outputs) -> T,
    ) -> Result<(), CallError> {
        self.refresh_for_get(function)?;
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            let v = Self::variable(ty, *vr, function)?;
            *o = read(&v.kind, &self.settings, &self.outputs);
        }
        Ok(())
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), CallError> {
        self.get_values(VarType::Real, "fmi2GetReal", vrs, out, |k, s, o| match k {
            Kind::RealSetting { get, .. } => get(s),
            Kind::RealOutput(get) => get(o),
            _ => unreachable!("Real variables are Real settings or outputs"),
        })
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<(), CallError> {
        self.get_values(
            VarType::Integer,
            "fmi2GetInteger",
            vrs,
            out,
            |k, _, o| match k {
                Kind::IntegerOutput(get) => get(o),
                _ => unreachable!("Integer variables are outputs"),
            },
        )
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Result<(), CallError> {
        self.get_values(
            VarType::Boolean,
            "fmi2GetBoolean",
            vrs,
            out,
            |k, s, o| match k {
                Kind::BoolSetting { get, .. } => get(s),
                Kind::BoolOutput(get) => get(o),
                _ => unreachable!("Boolean variables are Boolean settings or outputs"),
            },
        )
    }

    pub fn get_string(&mut self, vrs: &[u32]) -> Result<(), CallError> {
        self.strings.clear();
        for vr in vrs {
            let v = Self::variable(VarType::String, *vr, "fmi2GetString")?;
            if let Kind::StringSetting { get, .. } = v.kind {
                let s = std::ffi::CString::new(get(&self.settings))
                    .map_err(|_| error("fmi2GetString: value contains a NUL byte"))?;
                self.strings.push(s);
            }
        }
        Ok(())
    }

    /// Legality of setting `v` now.
    fn check_settable(&self, v: &Variable, function: &str) -> Result<(), CallError> {
        match (self.state, v.causality) {
            (_, Causality::Output | Causality::Local) => {
                Err(error(format!("{function}: `{}` is computed by the model and cannot be set", v.name)))
            }
            (MachineState::Instantiated | MachineState::InitializationMode, _) => Ok(()),
            (MachineState::StepComplete | MachineState::EventMode, Causality::Input) => Ok(()),
            (MachineState::ContinuousTimeMode, Causality::Input) if v.variability == Variability::Continuous => Ok(()),
            (MachineState::ContinuousTimeMode, Causality::Input) => Err(error(format!(
                "{function}: the discrete input `{}` can be set only in event mode (state `{}`)",
                v.name,
                self.state.name()
            ))),
            _ => Err(error(format!(
                "{function}: `{}` is a fixed {} and can be set only before fmi2ExitInitializationMode (state `{}`)",
                v.name,
                v.causality.as_str(),
                self.state.name()
            ))),
        }
    }

    /// Apply a batch of settings to a trial copy; commit only if every value is valid, so a
    /// rejected call changes nothing.
    fn set_values<T: Copy>(
        &mut self,
        ty: VarType,
        function: &str,
        vrs: &[u32],
        values: &[T],
        apply: impl Fn(&Variable, &mut Settings, T) -> Result<(), String>,
    ) -> Result<(), CallError> {
        let mut trial = self.settings.clone();
        let mut profile_changed = false;
        for (vr, val) in vrs.iter().zip(values.iter()) {
            let v = Self::variable(ty, *vr, function)?;
            self.check_settable(v, function)?;
            apply(v, &mut trial, *val)
                .map_err(|e| error(format!("{function}: `{}`: {e}", v.name)))?;
            profile_changed |= v.name == "detent_profile";
        }
        trial
            .validate()
            .map_err(|e| error(format!("{function}: {e}")))?;
        if profile_changed {
            // a missing or malformed profile is rejected here, while the old one stays in force
            let path = trial.profile_path(&self.resources);
            crate::physics::Profile::load(&path)
                .map_err(|e| error(format!("{function}: detent_profile: {e}")))?;
        }
        let params_changed = trial.config != self.settings.config
            || trial.detent != self.settings.detent
            || trial.detent_profile != self.settings.detent_profile;
        let init_inputs_changed =
            trial.inputs != self.settings.inputs && self.state != MachineState::StepComplete;
        self.settings = trial;
        if params_changed || init_inputs_changed {
            self.dirty = true;
        }
        Ok(())
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), CallError> {
        let sets_rel_tol = vrs
            .iter()
            .any(|vr| lookup(VarType::Real, *vr).is_some_and(|v| v.name == "rel_tol"));
        self.set_values(VarType::Real, "fmi2SetReal", vrs, values, |v, s, x| {
            if !x.is_finite() {
                return Err(format!("value {x} is not finite"));
            }
            match v.kind {
                Kind::RealSetting { set, .. } => {
                    set(s, x);
                    Ok(())
                }
                _ => Err("not a Real parameter or input".into()),
            }
        })?;
        self.rel_tol_explicit |= sets_rel_tol;
        Ok(())
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), CallError> {
        self.set_values(
            VarType::Integer,
            "fmi2SetInteger",
            vrs,
            values,
            |_, _, _| Err("not settable".into()),
        )
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), CallError> {
        self.set_values(
            VarType::Boolean,
            "fmi2SetBoolean",
            vrs,
            values,
            |v, s, b| match v.kind {
                Kind::BoolSetting { set, .. } => {
                    set(s, b);
                    Ok(())
                }
                _ => Err("not a Boolean parameter or input".into()),
            },
        )
    }

    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<(), CallError> {
        self.set_values(
            VarType::String,
            "fmi2SetString",
            vrs,
            values,
            |v, s, t| match v.kind {
                Kind::StringSetting { set, .. } => {
                    if t.is_empty() {
                        return Err("empty file name".into());
                    }
                    set(s, t);
                    Ok(())
                }
                _ => Err("not a String parameter".into()),
            },
        )
    }

    /// fmi2DoStep: integrate from `t` to `t + h` with the inputs held.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), CallError> {
        if !(t.is_finite() && h.is_finite()) {
            return Err(error(format!("fmi2DoStep: currentCommunicationPoint = {t} and communicationStepSize = {h} must be finite")));
        }
        if h <= 0.0 {
            return Err(error(format!(
                "fmi2DoStep: communicationStepSize = {h} must be > 0"
            )));
        }
        if (t - self.time).abs() > 1e-9 * (1.0 + self.time.abs()) {
            return Err(error(format!(
                "fmi2DoStep: currentCommunicationPoint = {t} does not match the FMU's time {}",
                self.time
            )));
        }
        let t_end = t + h;
        if let Some(stop) = self.stop_time {
            if t_end > stop + 1e-9 * (1.0 + stop.abs()) {
                return Err(error(format!(
                    "fmi2DoStep: the step to {t_end} passes stopTime = {stop}"
                )));
            }
        }
        let inputs = self.settings.inputs;
        let before = self.outputs;
        let model = self
            .model
            .as_mut()
            .expect("model exists after initialization");
        let result = model
            .apply_inputs(inputs)
            .and_then(|_| model.advance(t_end));
        let warning = model.take_message();
        self.outputs = model.outputs();
        if let Some(w) = warning {
            self.push_warning("fmi2DoStep", w);
        }
        self.log_transitions("fmi2DoStep", &before);
        match result {
            Ok(()) => {
                self.time = t_end;
                self.last_successful_time = t_end;
                Ok(())
            }
            Err(StepError::Discard(m)) => {
                self.last_successful_time = model_time(&self.model, t);
                self.state = MachineState::StepFailed;
                Err(CallError {
                    status: Status::Discard,
                    text: format!("fmi2DoStep: {m}"),
                })
            }
            Err(StepError::Error(m)) => {
                self.last_successful_time = model_time(&self.model, t);
                self.state = MachineState::Error;
                Err(error(format!("fmi2DoStep: {m}")))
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

    pub fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            tag: SNAPSHOT_TAG,
            machine: self.state,
            settings: self.settings.clone(),
            model: if self.dirty { None } else { self.model.clone() },
            time: self.time,
            last_successful_time: self.last_successful_time,
            start_time: self.start_time,
            stop_time: self.stop_time,
        }
    }

    pub fn restore(&mut self, s: &Snapshot<M>) -> Result<(), CallError> {
        self.settings = s.settings.clone();
        self.time = s.time;
        self.last_successful_time = s.last_successful_time;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        match &s.model {
            Some(m) => {
                self.model = Some(m.clone());
                self.outputs = m.outputs();
                self.dirty = false;
            }
            None => {
                self.dirty = true;
                self.ensure_model("fmi2SetFMUstate")?;
            }
        }
        self.state = s.machine;
        Ok(())
    }

    /// Serialize a snapshot: magic, version, GUID, then named records, little-endian.
    pub fn serialize(&self, s: &Snapshot<M>) -> Vec<u8> {
        let mut w = RecordWriter::default();
        w.u64("machine", s.machine as u64);
        w.f64("time", s.time);
        w.f64("last_successful_time", s.last_successful_time);
        w.f64("start_time", s.start_time);
        w.bool("stop_time_defined", s.stop_time.is_some());
        w.f64("stop_time", s.stop_time.unwrap_or(0.0));
        write_settings(&mut w, &s.settings);
        w.bool("has_model", s.model.is_some());
        if let Some(m) = &s.model {
            m.save(&mut w);
        }
        let guid = xml::guid();
        let mut out = Vec::with_capacity(w.buf.len() + 64);
        out.extend_from_slice(STATE_MAGIC);
        out.extend_from_slice(&STATE_VERSION.to_le_bytes());
        out.extend_from_slice(&(guid.len() as u32).to_le_bytes());
        out.extend_from_slice(guid.as_bytes());
        out.extend_from_slice(&(w.buf.len() as u64).to_le_bytes());
        out.extend_from_slice(&w.buf);
        out
    }

    pub fn deserialize(&mut self, bytes: &[u8]) -> Result<Snapshot<M>, CallError> {
        let e = |m: String| error(format!("fmi2DeSerializeFMUstate: {m}"));
        if bytes.len() < 16 || &bytes[..8] != STATE_MAGIC {
            return Err(e(
                "the buffer is not a ShiftRobot FMU state (bad magic)".into()
            ));
        }
        let version = u32::from_le_bytes(bytes[8..12].try_into().expect("4 bytes"));
        if version != STATE_VERSION {
            return Err(e(format!("state format version {version} is not supported (this FMU reads version {STATE_VERSION})")));
        }
        let glen = u32::from_le_bytes(bytes[12..16].try_into().expect("4 bytes")) as usize;
        let rest = &bytes[16..];
        if rest.len() < glen + 8 {
            return Err(e("the buffer is truncated".into()));
        }
        let guid = std::str::from_utf8(&rest[..glen]).map_err(|_| e("GUID is not UTF-8".into()))?;
        if guid != xml::guid() {
            return Err(e(format!(
                "the state was saved by a different FMU (GUID {guid})"
            )));
        }
        let plen = u64::from_le_bytes(rest[glen..glen + 8].try_into().expect("8 bytes")) as usize;
        let payload = &rest[glen + 8..];
        if payload.len() != plen {
            return Err(e(format!(
                "the buffer is truncated or has trailing bytes: payload {} of {plen} bytes",
                payload.len()
            )));
        }
        let r = Records::parse(payload).map_err(e)?;
        let machine = MachineState::from_bits(r.u64("machine").map_err(e)?)
            .ok_or_else(|| e("unknown machine state".into()))?;
        let settings = read_settings(&r).map_err(e)?;
        settings.validate().map_err(|x| e(x.to_string()))?;
        let model = if r.bool("has_model").map_err(e)? {
            let mut m = M::build(&settings, &self.resources, &mut self.cache).map_err(e)?;
            m.load(&r).map_err(e)?;
            Some(m)
        } else {
            None
        };
        Ok(Snapshot {
            tag: SNAPSHOT_TAG,
            machine,
            settings,
            model,
            time: r.f64("time").map_err(e)?,
            last_successful_time: r.f64("last_successful_time").map_err(e)?,
            start_time: r.f64("start_time").map_err(e)?,
            stop_time: if r.bool("stop_time_defined").map_err(e)? {
                Some(r.f64("stop_time").map_err(e)?)
            } else {
                None
            },
        })
    }
}

fn model_time<M: CoSimModel>(m: &Option<M>, fallback: f64) -> f64 {
    m.as_ref().map(|m| m.time()).unwrap_or(fallback)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resource_uri_forms_and_percent_encoding_are_decoded() {
        assert_eq!(
            resource_dir("file:///tmp/a%20b/resources/").unwrap(),
            PathBuf::from("/tmp/a b/resources")
        );
        assert_eq!(
            resource_dir("file:/tmp/x").unwrap(),
            PathBuf::from("/tmp/x")
        );
        assert_eq!(
            resource_dir("file://localhost/tmp/x").unwrap(),
            PathBuf::from("/tmp/x")
        );
        assert!(resource_dir("http://example/x").is_err());
        assert!(resource_dir("file:///tmp/%zz")
            .unwrap_err()
            .contains("percent"));
    }

    #[test]
    fn call_masks_follow_the_co_simulation_state_machine() {
        assert_ne!(Api::DoStep.mask() & DONE, 0);
        assert_eq!(Api::DoStep.mask() & (INST | INIT | TERM | ERR), 0);
        assert_eq!(Api::SetupExperiment.mask(), INST);
        assert_ne!(
            Api::FmuState.mask() & ERR,
            0,
            "rollback is possible from the error state"
        );
        assert_eq!(Api::Get.mask() & INST, 0);
    }
}
