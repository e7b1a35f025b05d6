//! The call-sequence state machines of FMI 2.0 and 3.0 as data: each state is a bit, and each
//! version's [`Rules`] give, for every engine operation ([`Api`]) and interface, the mask of the
//! states in which it may be called. [`Rules::check`] at the top of every call refuses one out of
//! sequence with a message. Also the status codes and the call errors. Nothing here names an FMI
//! function: the C shells add their own names to the messages.

/// FMI status codes (the same numbers in both versions).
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

/// The FMI version an instance was created through.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Version {
    Fmi2,
    Fmi3,
}

/// The states of both versions' machines, one bit each. FMI 2.0's Co-Simulation "step
/// complete" is FMI 3.0's Step Mode; Event Mode is Model Exchange's in both versions and FMI
/// 3.0 Co-Simulation's (with `eventModeUsed`). Configuration Mode is never entered: an FMU of
/// this layer has no structural parameters, and its shell refuses the functions.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u32)]
pub enum MachineState {
    Instantiated = 1,
    InitializationMode = 2,
    StepMode = 4,
    StepFailed = 8,
    Terminated = 16,
    Error = 32,
    Fatal = 64,
    EventMode = 128,
    ContinuousTimeMode = 256,
}

impl MachineState {
    /// The state's name in the words of `version`'s standard.
    pub fn name(self, version: Version) -> &'static str {
        match self {
            MachineState::Instantiated => "instantiated",
            MachineState::InitializationMode => "initialization mode",
            MachineState::StepMode => match version {
                Version::Fmi2 => "step complete",
                Version::Fmi3 => "step mode",
            },
            MachineState::StepFailed => "step failed",
            MachineState::Terminated => "terminated",
            MachineState::Error => "error",
            MachineState::Fatal => "fatal",
            MachineState::EventMode => "event mode",
            MachineState::ContinuousTimeMode => "continuous-time mode",
        }
    }

    /// Every state of both versions.
    pub const ALL: [MachineState; 9] = [
        MachineState::Instantiated,
        MachineState::InitializationMode,
        MachineState::StepMode,
        MachineState::StepFailed,
        MachineState::Terminated,
        MachineState::Error,
        MachineState::Fatal,
        MachineState::EventMode,
        MachineState::ContinuousTimeMode,
    ];

    pub fn from_bits(b: u64) -> Option<MachineState> {
        MachineState::ALL.into_iter().find(|s| *s as u64 == b)
    }
}

const INST: u32 = MachineState::Instantiated as u32;
const INIT: u32 = MachineState::InitializationMode as u32;
const STEP: u32 = MachineState::StepMode as u32;
const FAIL: u32 = MachineState::StepFailed as u32;
const TERM: u32 = MachineState::Terminated as u32;
const ERR: u32 = MachineState::Error as u32;
const EVT: u32 = MachineState::EventMode as u32;
const CT: u32 = MachineState::ContinuousTimeMode as u32;

/// The engine's operations, each called by one or more C functions of each version.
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
    UpdateDiscreteStates,
    EnterStepMode,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetDerivatives,
    GetNominals,
}

/// The interface an instance was created for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FmuKind {
    ModelExchange,
    CoSimulation,
}

/// Which interfaces a rule is for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum For {
    Both,
    Only(FmuKind),
}

/// One row of a version's rules: an operation, the interface it is for, and the states it may
/// be called in.
#[derive(Clone, Copy, Debug)]
struct Rule {
    api: Api,
    of: For,
    states: u32,
}

const fn both(api: Api, states: u32) -> Rule {
    Rule {
        api,
        of: For::Both,
        states,
    }
}

const fn cs(api: Api, states: u32) -> Rule {
    Rule {
        api,
        of: For::Only(FmuKind::CoSimulation),
        states,
    }
}

const fn me(api: Api, states: u32) -> Rule {
    Rule {
        api,
        of: For::Only(FmuKind::ModelExchange),
        states,
    }
}

const ANY: u32 = INST | INIT | STEP | FAIL | TERM | ERR | EVT | CT;
const READABLE: u32 = INIT | STEP | FAIL | TERM | ERR | EVT | CT;

/// The rules both versions share.
const COMMON: [Rule; 16] = [
    both(Api::SetDebugLogging, ANY),
    both(Api::Reset, ANY),
    both(Api::FmuState, ANY),
    both(Api::SetupExperiment, INST),
    both(Api::EnterInitializationMode, INST),
    both(Api::ExitInitializationMode, INIT),
    both(Api::Terminate, STEP | FAIL | EVT | CT),
    both(Api::Get, READABLE),
    both(Api::Set, INST | INIT | STEP | EVT | CT),
    both(Api::DirectionalDerivative, READABLE),
    cs(Api::DoStep, STEP),
    me(Api::EnterContinuousTimeMode, EVT),
    me(Api::CompletedIntegratorStep, CT),
    me(Api::SetContinuousStates, CT),
    me(Api::SetTime, EVT | CT),
    me(Api::GetDerivatives, READABLE),
];

/// The call-sequence rules of one FMI version, and the states each interface has in it.
#[derive(Debug)]
pub struct Rules {
    pub version: Version,
    common: &'static [Rule],
    own: &'static [Rule],
    co_simulation_states: u32,
    model_exchange_states: u32,
}

/// FMI 2.0: Co-Simulation steps from "step complete", and "step failed" follows a discarded
/// step; Model Exchange moves between Event Mode and Continuous-Time Mode.
pub const FMI2: Rules = Rules {
    version: Version::Fmi2,
    common: &COMMON,
    own: &[
        cs(Api::GetStatus, STEP | FAIL | TERM | ERR),
        cs(Api::CancelStep, INST | INIT | STEP | FAIL),
        cs(Api::InputDerivatives, INST | INIT | STEP | FAIL),
        cs(Api::OutputDerivatives, INST | INIT | STEP | FAIL),
        me(Api::EnterEventMode, EVT | CT),
        me(Api::UpdateDiscreteStates, EVT),
        me(Api::GetNominals, INST | INIT | EVT | CT | TERM | ERR),
    ],
    co_simulation_states: INST | INIT | STEP | FAIL | TERM | ERR,
    model_exchange_states: INST | INIT | EVT | CT | TERM | ERR,
};

/// FMI 3.0: Co-Simulation has Step Mode and, when the importer instantiated it with
/// `eventModeUsed`, Event Mode between steps; Model Exchange is as in FMI 2.0.
pub const FMI3: Rules = Rules {
    version: Version::Fmi3,
    common: &COMMON,
    own: &[
        me(Api::EnterEventMode, EVT | CT),
        cs(Api::EnterEventMode, STEP),
        both(Api::UpdateDiscreteStates, EVT),
        cs(Api::EnterStepMode, EVT),
        me(Api::GetNominals, INST | INIT | EVT | CT | TERM | ERR),
    ],
    co_simulation_states: INST | INIT | STEP | FAIL | EVT | TERM | ERR,
    model_exchange_states: INST | INIT | EVT | CT | TERM | ERR,
};

impl Rules {
    /// The states in which `api` may be called on an instance of `kind`; None if this version
    /// has no such call for that interface.
    pub fn mask(&self, kind: FmuKind, api: Api) -> Option<u32> {
        self.own
            .iter()
            .chain(self.common)
            .find(|r| r.api == api && (r.of == For::Both || r.of == For::Only(kind)))
            .map(|r| r.states)
    }

    /// Is `state` one that an instance of `kind` can be in under this version (and so one a
    /// saved state may restore)? The fatal state never is restorable.
    pub fn has_state(&self, kind: FmuKind, state: MachineState) -> bool {
        let states = match kind {
            FmuKind::CoSimulation => self.co_simulation_states,
            FmuKind::ModelExchange => self.model_exchange_states,
        };
        states & state as u32 != 0
    }

    /// The call-sequence check at the top of every call: the instance's kind and state allow
    /// `api`.
    pub fn check(&self, kind: FmuKind, state: MachineState, api: Api) -> Result<(), CallError> {
        if state == MachineState::Fatal {
            return Err(CallError {
                status: Status::Fatal,
                text: "the instance is in the fatal state; it can only be freed".into(),
            });
        }
        let Some(mask) = self.mask(kind, api) else {
            return Err(error(format!(
                "not available: this instance was instantiated for {kind:?}"
            )));
        };
        if mask & state as u32 == 0 {
            return Err(error(format!(
                "illegal call sequence: not allowed in state `{}`",
                state.name(self.version)
            )));
        }
        Ok(())
    }
}

/// What an event update reports to the importer.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EventInfo {
    pub new_discrete_states_needed: bool,
    pub terminate_simulation: bool,
    pub nominals_changed: bool,
    pub values_changed: bool,
    pub next_event_time: Option<f64>,
}

/// A message for the importer's logger; the shell that forwards it prefixes the name of the
/// function that produced it.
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

pub fn error(text: impl Into<String>) -> CallError {
    CallError {
        status: Status::Error,
        text: text.into(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn co_simulation_steps_only_in_step_mode_in_both_versions() {
        for rules in [&FMI2, &FMI3] {
            let m = rules.mask(FmuKind::CoSimulation, Api::DoStep).unwrap();
            assert_ne!(m & STEP, 0);
            assert_eq!(m & (INST | INIT | TERM | ERR | EVT), 0);
            assert_eq!(rules.mask(FmuKind::ModelExchange, Api::DoStep), None);
            assert_eq!(
                rules.mask(FmuKind::CoSimulation, Api::SetupExperiment),
                Some(INST)
            );
            assert_ne!(
                rules.mask(FmuKind::CoSimulation, Api::FmuState).unwrap() & ERR,
                0,
                "rollback is possible from the error state"
            );
            assert_eq!(
                rules.mask(FmuKind::CoSimulation, Api::Get).unwrap() & INST,
                0
            );
        }
    }

    #[test]
    fn only_fmi3_co_simulation_has_event_mode_and_step_mode_entry() {
        assert_eq!(FMI2.mask(FmuKind::CoSimulation, Api::EnterEventMode), None);
        assert_eq!(FMI2.mask(FmuKind::CoSimulation, Api::EnterStepMode), None);
        assert_eq!(
            FMI3.mask(FmuKind::CoSimulation, Api::EnterEventMode),
            Some(STEP)
        );
        assert_eq!(
            FMI3.mask(FmuKind::CoSimulation, Api::EnterStepMode),
            Some(EVT)
        );
        assert_eq!(FMI3.mask(FmuKind::ModelExchange, Api::EnterStepMode), None);
        assert!(FMI3.has_state(FmuKind::CoSimulation, MachineState::EventMode));
        assert!(!FMI2.has_state(FmuKind::CoSimulation, MachineState::EventMode));
        assert!(!FMI3.has_state(FmuKind::CoSimulation, MachineState::ContinuousTimeMode));
    }

    #[test]
    fn fmi2_status_queries_have_no_fmi3_counterpart() {
        assert!(FMI2.mask(FmuKind::CoSimulation, Api::GetStatus).is_some());
        assert_eq!(FMI3.mask(FmuKind::CoSimulation, Api::GetStatus), None);
    }

    #[test]
    fn the_fatal_state_refuses_everything_with_fatal_and_is_never_restorable() {
        for rules in [&FMI2, &FMI3] {
            for kind in [FmuKind::CoSimulation, FmuKind::ModelExchange] {
                let e = rules
                    .check(kind, MachineState::Fatal, Api::SetDebugLogging)
                    .unwrap_err();
                assert_eq!(e.status, Status::Fatal);
                assert!(!rules.has_state(kind, MachineState::Fatal));
            }
        }
    }

    #[test]
    fn state_names_follow_each_standard() {
        assert_eq!(MachineState::StepMode.name(Version::Fmi2), "step complete");
        assert_eq!(MachineState::StepMode.name(Version::Fmi3), "step mode");
        let e = FMI3
            .check(
                FmuKind::CoSimulation,
                MachineState::StepMode,
                Api::EnterStepMode,
            )
            .unwrap_err();
        assert!(e.text.contains("`step mode`"), "{}", e.text);
    }

    #[test]
    fn every_machine_state_survives_a_round_trip_through_its_bits() {
        for s in MachineState::ALL {
            assert_eq!(MachineState::from_bits(s as u64), Some(s));
        }
    }
}
