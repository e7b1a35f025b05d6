//! The FMI 2.0 call-sequence state machine as data: each state is a bit, each API function has
//! the mask of the states in which it may be called, and [`check`] at the top of every function
//! refuses a call out of sequence with a message. Also the status codes and the call errors.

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

    /// Every state of both interfaces.
    pub const ALL: [MachineState; 9] = [
        MachineState::Instantiated,
        MachineState::InitializationMode,
        MachineState::StepComplete,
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
    pub fn mask(self) -> u32 {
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
    pub fn kind(self) -> Option<FmuKind> {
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

pub fn error(text: impl Into<String>) -> CallError {
    CallError {
        status: Status::Error,
        text: text.into(),
    }
}

/// The call-sequence check at the top of every function: the instance's kind and state allow
/// `api`.
pub fn check(
    kind: FmuKind,
    state: MachineState,
    api: Api,
    function: &str,
) -> Result<(), CallError> {
    if state == MachineState::Fatal {
        return Err(CallError {
            status: Status::Fatal,
            text: format!(
                "{function}: the instance is in the fatal state; only fmi2FreeInstance is allowed"
            ),
        });
    }
    if let Some(k) = api.kind() {
        if k != kind {
            return Err(error(format!(
                "{function}: not available: this instance was instantiated for {kind:?}"
            )));
        }
    }
    if api.mask() & state as u32 == 0 {
        return Err(error(format!(
            "{function}: illegal call sequence: not allowed in state `{}`",
            state.name()
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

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

    #[test]
    fn every_machine_state_survives_a_round_trip_through_its_bits() {
        for s in MachineState::ALL {
            assert_eq!(MachineState::from_bits(s as u64), Some(s));
        }
    }
}
