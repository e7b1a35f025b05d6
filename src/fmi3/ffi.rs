//! The exported FMI 3.0 functions, generic over the model (the getters and setters are in
//! [`super::get_set`]): each converts its C arguments and runs the engine
//! ([`crate::fmu::instance`]) in the shared call frame (`crate::fmu::cabi::call`), which adds the
//! function's name to every message and logs through FMI 3.0's logger.
//!
//! Supported: Co-Simulation with early return at the model's events (`earlyReturnAllowed`) and
//! Event Mode there (`eventModeUsed`; without either it steps as the FMI 2.0 FMU does), Model
//! Exchange, `Float64`/`Int32`/`Boolean`/`String` variables, FMU states in every state. The other
//! functions exist, as the standard requires, and refuse with a message.
#![allow(unsafe_code)]
#![allow(non_snake_case, non_camel_case_types, non_upper_case_globals)]
// the FMI 3.0 signatures fix the number of arguments
#![allow(clippy::too_many_arguments)]
#![deny(unsafe_op_in_unsafe_fn, clippy::undocumented_unsafe_blocks)]

pub use super::abi::*;
use super::xml::instantiation_token;
use crate::fmu::cabi::{self, ok, out_param, slice_in, str_in};
use crate::fmu::instance::{Api, CallError, CoSimulationOptions, FmuKind, Instance, Status};
use crate::fmu::machine::FMI3;
use crate::fmu::FmuModel;
use std::ffi::c_char;

/// The FMI 3.0 shell: its instance magic and its logger.
pub struct Fmi3;

/// The importer's log-message callback and its instance environment.
#[derive(Clone, Copy)]
pub struct Logger {
    logger: fmi3LogMessageCallback,
    env: fmi3InstanceEnvironment,
}

impl cabi::Shell for Fmi3 {
    const MAGIC: u64 = 0x5352_464d_555f_4933; // "SRFMU_I3"
    type Logger = Logger;

    fn log(l: &Logger, _instance: &str, status: Status, category: &str, text: &str) {
        let Some(log) = l.logger else { return };
        let (category, text) = (cabi::c_text(category), cabi::c_text(text));
        // SAFETY: the logger is the importer's function with the FMI 3.0 signature; both strings
        // are valid and NUL-terminated for the duration of the call.
        unsafe {
            log(
                l.env,
                status as fmi3Status,
                category.as_ptr(),
                text.as_ptr(),
            )
        };
    }
}

/// The shared call frame, with the FMI 3.0 status type.
pub(super) fn call<M: FmuModel>(
    c: fmi3Instance,
    function: &'static str,
    api: Option<Api>,
    body: impl FnOnce(&mut Instance<M>) -> Result<Status, CallError>,
) -> fmi3Status {
    cabi::call::<M, Fmi3>(c, function, api, body) as fmi3Status
}

/// A refusal of a function this FMU does not offer, in every state.
pub(super) fn unsupported<M: FmuModel>(
    c: fmi3Instance,
    function: &'static str,
    why: &str,
) -> fmi3Status {
    cabi::refuse::<M, Fmi3>(c, function, why) as fmi3Status
}

/// The safe part of instantiation: the token and the resource path checked, the instance
/// built from the model's defaults (so that a broken FMU fails here).
pub fn new_instance<M: FmuModel>(
    name: &str,
    kind: FmuKind,
    token: &str,
    resource_path: Option<&str>,
    cs: CoSimulationOptions,
    logging_on: bool,
) -> Result<Instance<M>, String> {
    let want = instantiation_token::<M>();
    if token != want {
        return Err(format!("instantiationToken `{token}` does not match this FMU's `{want}`: the modelDescription.xml and the binary are from different builds"));
    }
    let Some(path) = resource_path.or(M::RESOURCE_FILES.is_empty().then_some("")) else {
        return Err(format!(
            "resourcePath is NULL: {} needs its resources/ directory",
            M::MODEL_IDENTIFIER
        ));
    };
    let trimmed = path.trim_end_matches(['/', '\\']);
    let dir = std::path::PathBuf::from(if trimmed.is_empty() { path } else { trimmed });
    Instance::create(name, kind, &FMI3, cs, want, dir, logging_on)
}

// ---------------------------------------------------------------- inquiry and life cycle

/// # Safety
/// None: returns a static string.
pub unsafe fn fmi3GetVersion<M: FmuModel>() -> *const c_char {
    c"3.0".as_ptr()
}

/// # Safety
/// `categories` must point to `nCategories` NUL-terminated strings (or be NULL when 0).
pub unsafe fn fmi3SetDebugLogging<M: FmuModel>(
    c: fmi3Instance,
    loggingOn: fmi3Boolean,
    nCategories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    let f = "fmi3SetDebugLogging";
    // SAFETY: the caller's contract.
    (unsafe { cabi::set_debug_logging::<M, Fmi3>(c, f, loggingOn != 0, nCategories, categories) })
        as fmi3Status
}

/// Instantiate either interface.
///
/// # Safety
/// String arguments must be NULL or NUL-terminated.
unsafe fn instantiate<M: FmuModel>(
    function: &str,
    kind: FmuKind,
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    loggingOn: fmi3Boolean,
    env: fmi3InstanceEnvironment,
    logger: fmi3LogMessageCallback,
    cs: CoSimulationOptions,
) -> fmi3Instance {
    cabi::instantiate::<M, Fmi3>(function, Logger { logger, env }, || {
        // SAFETY: NUL-terminated strings by the FMI contract, or NULL (checked).
        let name = unsafe { str_in(instanceName, "instanceName") }
            .map_err(|e| ("?".to_string(), e))?
            .to_string();
        let fail = |e: String| (name.clone(), e);
        // SAFETY: as above.
        let token = unsafe { str_in(instantiationToken, "instantiationToken") }.map_err(fail)?;
        let path = if resourcePath.is_null() {
            None
        } else {
            // SAFETY: as above.
            Some(unsafe { str_in(resourcePath, "resourcePath") }.map_err(fail)?)
        };
        new_instance(&name, kind, token, path, cs, loggingOn != 0).map_err(fail)
    })
}

/// # Safety
/// String arguments must be NULL or NUL-terminated.
pub unsafe fn fmi3InstantiateModelExchange<M: FmuModel>(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    // SAFETY: the importer's arguments, under the contract documented above.
    unsafe {
        instantiate::<M>(
            "fmi3InstantiateModelExchange",
            FmuKind::ModelExchange,
            instanceName,
            instantiationToken,
            resourcePath,
            loggingOn,
            instanceEnvironment,
            logMessage,
            CoSimulationOptions::default(),
        )
    }
}

/// # Safety
/// String arguments must be NULL or NUL-terminated.
pub unsafe fn fmi3InstantiateCoSimulation<M: FmuModel>(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    earlyReturnAllowed: fmi3Boolean,
    _requiredIntermediateVariables: *const fmi3ValueReference,
    _nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _intermediateUpdate: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    let cs = CoSimulationOptions {
        event_mode_used: eventModeUsed != 0,
        early_return_allowed: earlyReturnAllowed != 0,
    };
    // SAFETY: the importer's arguments, under the contract documented above.
    unsafe {
        instantiate::<M>(
            "fmi3InstantiateCoSimulation",
            FmuKind::CoSimulation,
            instanceName,
            instantiationToken,
            resourcePath,
            loggingOn,
            instanceEnvironment,
            logMessage,
            cs,
        )
    }
}

/// # Safety
/// Any arguments: the interface is not offered.
pub unsafe fn fmi3InstantiateScheduledExecution<M: FmuModel>(
    _instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    _loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _clockUpdate: fmi3ClockUpdateCallback,
    _lockPreemption: fmi3LockPreemptionCallback,
    _unlockPreemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    let logger = Logger {
        logger: logMessage,
        env: instanceEnvironment,
    };
    cabi::instantiate::<M, Fmi3>("fmi3InstantiateScheduledExecution", logger, || {
        Err((
            "?".to_string(),
            "this FMU offers Co-Simulation and Model Exchange, not Scheduled Execution".into(),
        ))
    })
}

/// # Safety
/// `c` must be NULL or an instance of this FMU not yet freed.
pub unsafe fn fmi3FreeInstance<M: FmuModel>(c: fmi3Instance) {
    // SAFETY: the caller's contract.
    unsafe { cabi::free::<M, Fmi3>(c) }
}

/// # Safety
/// `c` must be NULL or a live instance of this FMU.
pub unsafe fn fmi3EnterInitializationMode<M: FmuModel>(
    c: fmi3Instance,
    toleranceDefined: fmi3Boolean,
    tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64,
) -> fmi3Status {
    let f = "fmi3EnterInitializationMode";
    call::<M>(c, f, Some(Api::SetupExperiment), |inst| {
        inst.setup_experiment(
            (toleranceDefined != 0).then_some(tolerance),
            startTime,
            (stopTimeDefined != 0).then_some(stopTime),
        )?;
        inst.enter_initialization_mode()?;
        ok()
    })
}

/// The functions without arguments besides the instance, by the engine operation they run.
macro_rules! plain {
    ($($name:ident $api:ident $method:ident;)*) => {$(
        /// # Safety
        /// `c` must be NULL or a live instance of this FMU.
        pub unsafe fn $name<M: FmuModel>(c: fmi3Instance) -> fmi3Status {
            call::<M>(c, stringify!($name), Some(Api::$api), |inst| inst.$method().map(|_| Status::Ok))
        }
    )*};
}

plain! {
    fmi3ExitInitializationMode ExitInitializationMode exit_initialization_mode;
    fmi3Terminate Terminate terminate;
    fmi3Reset Reset reset;
    fmi3EnterStepMode EnterStepMode enter_step_mode;
    fmi3EnterEventMode EnterEventMode enter_event_mode;
    fmi3EnterContinuousTimeMode EnterContinuousTimeMode enter_continuous_time_mode;
}

// ---------------------------------------------------------------- FMU states

/// # Safety
/// `FMUState` must point to a writable fmi3FMUState (NULL or a state of this instance).
pub unsafe fn fmi3GetFMUState<M: FmuModel>(
    c: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: the caller's contract.
    unsafe { cabi::get_fmu_state::<M, Fmi3>(c, "fmi3GetFMUState", FMUState) as fmi3Status }
}

/// # Safety
/// `c` must be NULL or a live instance; `FMUState` is only compared, never read.
pub unsafe fn fmi3SetFMUState<M: FmuModel>(c: fmi3Instance, FMUState: fmi3FMUState) -> fmi3Status {
    cabi::set_fmu_state::<M, Fmi3>(c, "fmi3SetFMUState", FMUState) as fmi3Status
}

/// # Safety
/// `FMUState` must be NULL or point to an fmi3FMUState.
pub unsafe fn fmi3FreeFMUState<M: FmuModel>(
    c: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: the caller's contract.
    unsafe { cabi::free_fmu_state::<M, Fmi3>(c, "fmi3FreeFMUState", FMUState) as fmi3Status }
}

/// # Safety
/// `size` must be writable; `FMUState` is only compared, never read.
pub unsafe fn fmi3SerializedFMUStateSize<M: FmuModel>(
    c: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    let f = "fmi3SerializedFMUStateSize";
    // SAFETY: the caller's contract.
    unsafe { cabi::serialized_fmu_state_size::<M, Fmi3>(c, f, FMUState, size) as fmi3Status }
}

/// # Safety
/// `serializedState` must hold `size` writable bytes.
pub unsafe fn fmi3SerializeFMUState<M: FmuModel>(
    c: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    let f = "fmi3SerializeFMUState";
    // SAFETY: the caller's contract.
    unsafe {
        cabi::serialize_fmu_state::<M, Fmi3, _>(c, f, FMUState, serializedState, size) as fmi3Status
    }
}

/// # Safety
/// `serializedState` must hold `size` bytes; `FMUState` must be writable.
pub unsafe fn fmi3DeserializeFMUState<M: FmuModel>(
    c: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: usize,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    let f = "fmi3DeserializeFMUState";
    // SAFETY: the caller's contract.
    unsafe {
        cabi::deserialize_fmu_state::<M, Fmi3, _>(c, f, serializedState, size, FMUState)
            as fmi3Status
    }
}

// ---------------------------------------------------------------- Co-Simulation

/// # Safety
/// The four result pointers must be writable.
pub unsafe fn fmi3DoStep<M: FmuModel>(
    c: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    call::<M>(c, "fmi3DoStep", Some(Api::DoStep), |inst| {
        // SAFETY: writable results by the FMI contract (checked for NULL).
        let (ev, term, early, last) = unsafe {
            (
                out_param(eventHandlingNeeded, "eventHandlingNeeded")?,
                out_param(terminateSimulation, "terminateSimulation")?,
                out_param(earlyReturn, "earlyReturn")?,
                out_param(lastSuccessfulTime, "lastSuccessfulTime")?,
            )
        };
        (*ev, *early) = (0, 0);
        // with early return allowed the step ends at the first event, which the model has
        // handled; with event mode used it asks the importer to enter Event Mode there
        let result = inst.step(currentCommunicationPoint, communicationStepSize);
        *last = inst.last_successful_time();
        *term = matches!(&result, Err(e) if e.status >= Status::Error) as u8;
        let stopped = result?.is_some();
        *early = stopped as u8;
        *ev = (stopped && inst.cs.event_mode_used) as u8;
        ok()
    })
}

// ---------------------------------------------------------------- Model Exchange and events

/// # Safety
/// The six result pointers must be writable.
pub unsafe fn fmi3UpdateDiscreteStates<M: FmuModel>(
    c: fmi3Instance,
    discreteStatesNeedUpdate: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
    valuesOfContinuousStatesChanged: *mut fmi3Boolean,
    nextEventTimeDefined: *mut fmi3Boolean,
    nextEventTime: *mut fmi3Float64,
) -> fmi3Status {
    let f = "fmi3UpdateDiscreteStates";
    call::<M>(c, f, Some(Api::UpdateDiscreteStates), |inst| {
        // SAFETY: writable results by the FMI contract (checked for NULL).
        let (need, term, nominals, values, defined, next) = unsafe {
            (
                out_param(discreteStatesNeedUpdate, "discreteStatesNeedUpdate")?,
                out_param(terminateSimulation, "terminateSimulation")?,
                out_param(
                    nominalsOfContinuousStatesChanged,
                    "nominalsOfContinuousStatesChanged",
                )?,
                out_param(
                    valuesOfContinuousStatesChanged,
                    "valuesOfContinuousStatesChanged",
                )?,
                out_param(nextEventTimeDefined, "nextEventTimeDefined")?,
                out_param(nextEventTime, "nextEventTime")?,
            )
        };
        // whatever fails below, the importer reads that the simulation must end
        (*need, *term, *nominals, *values, *defined, *next) = (0, 1, 0, 0, 0, 0.0);
        let info = inst.update_discrete_states()?;
        *need = info.new_discrete_states_needed as u8;
        *term = info.terminate_simulation as u8;
        *nominals = info.nominals_changed as u8;
        *values = info.values_changed as u8;
        *defined = info.next_event_time.is_some() as u8;
        *next = info.next_event_time.unwrap_or(0.0);
        ok()
    })
}

/// # Safety
/// `enterEventMode` and `terminateSimulation` must be writable.
pub unsafe fn fmi3CompletedIntegratorStep<M: FmuModel>(
    c: fmi3Instance,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    enterEventMode: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
) -> fmi3Status {
    let f = "fmi3CompletedIntegratorStep";
    call::<M>(c, f, Some(Api::CompletedIntegratorStep), |inst| {
        // SAFETY: writable results by the FMI contract (checked for NULL).
        let (ev, term) = unsafe {
            (
                out_param(enterEventMode, "enterEventMode")?,
                out_param(terminateSimulation, "terminateSimulation")?,
            )
        };
        (*ev, *term) = (0, 1);
        let (e, t) = inst.completed_integrator_step()?;
        (*ev, *term) = (e as u8, t as u8);
        ok()
    })
}

/// # Safety
/// `c` must be NULL or a live instance of this FMU.
pub unsafe fn fmi3SetTime<M: FmuModel>(c: fmi3Instance, time: fmi3Float64) -> fmi3Status {
    call::<M>(c, "fmi3SetTime", Some(Api::SetTime), |inst| {
        inst.set_time(time).map(|_| Status::Ok)
    })
}

/// # Safety
/// `continuousStates` must point to `nContinuousStates` elements.
pub unsafe fn fmi3SetContinuousStates<M: FmuModel>(
    c: fmi3Instance,
    continuousStates: *const fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    let f = "fmi3SetContinuousStates";
    call::<M>(c, f, Some(Api::SetContinuousStates), |inst| {
        // SAFETY: an array of nContinuousStates elements by the FMI contract.
        let x = unsafe { slice_in(continuousStates, nContinuousStates, "continuousStates") }?;
        inst.set_continuous_states(x).map(|_| Status::Ok)
    })
}

/// The Model Exchange getters of one array, by the engine function that fills it.
macro_rules! me_arrays {
    ($($name:ident $what:literal $api:ident $method:ident;)*) => {$(
        /// # Safety
        /// The array must point to the given number of writable elements.
        pub unsafe fn $name<M: FmuModel>(c: fmi3Instance, values: *mut fmi3Float64, n: usize) -> fmi3Status {
            let f = stringify!($name);
            // SAFETY: the caller's contract.
            (unsafe { cabi::fill::<M, Fmi3>(c, f, Api::$api, values, n, $what, Instance::$method) }) as fmi3Status
        }
    )*};
}

me_arrays! {
    fmi3GetContinuousStateDerivatives "derivatives" GetDerivatives get_derivatives;
    fmi3GetEventIndicators "eventIndicators" GetDerivatives get_event_indicators;
    fmi3GetContinuousStates "continuousStates" GetDerivatives get_continuous_states;
    fmi3GetNominalsOfContinuousStates "nominals" GetNominals get_nominals;
}

/// The sizes of Model Exchange's arrays (0 for a Co-Simulation-only model).
macro_rules! counts {
    ($($name:ident $what:literal $n:expr;)*) => {$(
        /// # Safety
        /// The count must be writable.
        pub unsafe fn $name<M: FmuModel>(c: fmi3Instance, count: *mut usize) -> fmi3Status {
            call::<M>(c, stringify!($name), None, |_| {
                // SAFETY: a writable size_t by the FMI contract (checked for NULL).
                *unsafe { out_param(count, $what) }? = if M::MODEL_EXCHANGE { $n } else { 0 };
                ok()
            })
        }
    )*};
}

counts! {
    fmi3GetNumberOfEventIndicators "nEventIndicators" M::EVENT_INDICATORS;
    fmi3GetNumberOfContinuousStates "nContinuousStates" M::STATES;
}

// ---------------------------------------------------------------- not offered

/// Functions of features this FMU does not have: each refuses with its reason.
macro_rules! not_offered {
    ($($name:ident($($arg:ident: $ty:ty),*) $why:literal;)*) => {$(
        /// # Safety
        /// Any arguments: the feature is not offered and nothing is read.
        pub unsafe fn $name<M: FmuModel>(c: fmi3Instance, $(_: $ty),*) -> fmi3Status {
            unsupported::<M>(c, stringify!($name), $why)
        }
    )*};
}

not_offered! {
    fmi3GetOutputDerivatives(vr: *const fmi3ValueReference, nvr: usize, o: *const fmi3Int32, v: *mut fmi3Float64, n: usize) "output derivatives are not offered (maxOutputDerivativeOrder = 0)";
    fmi3GetNumberOfVariableDependencies(vr: fmi3ValueReference, n: *mut usize) "variable dependencies are in the model description's ModelStructure";
    fmi3GetVariableDependencies(d: fmi3ValueReference, a: *mut usize, b: *mut fmi3ValueReference, e: *mut usize, k: *mut fmi3DependencyKind, n: usize) "variable dependencies are in the model description's ModelStructure";
    fmi3GetDirectionalDerivative(u: *const fmi3ValueReference, nu: usize, k: *const fmi3ValueReference, nk: usize, s: *const fmi3Float64, ns: usize, o: *mut fmi3Float64, no: usize) "directional derivatives are not offered (providesDirectionalDerivatives = false)";
    fmi3GetAdjointDerivative(u: *const fmi3ValueReference, nu: usize, k: *const fmi3ValueReference, nk: usize, s: *const fmi3Float64, ns: usize, o: *mut fmi3Float64, no: usize) "adjoint derivatives are not offered (providesAdjointDerivatives = false)";
    fmi3EnterConfigurationMode() "this FMU has no structural parameters";
    fmi3ExitConfigurationMode() "this FMU has no structural parameters";
    fmi3GetIntervalDecimal(v: *const fmi3ValueReference, n: usize, i: *mut fmi3Float64, q: *mut fmi3IntervalQualifier) "this FMU has no clocks";
    fmi3GetIntervalFraction(v: *const fmi3ValueReference, n: usize, c: *mut fmi3UInt64, r: *mut fmi3UInt64, q: *mut fmi3IntervalQualifier) "this FMU has no clocks";
    fmi3GetShiftDecimal(v: *const fmi3ValueReference, n: usize, s: *mut fmi3Float64) "this FMU has no clocks";
    fmi3GetShiftFraction(v: *const fmi3ValueReference, n: usize, c: *mut fmi3UInt64, r: *mut fmi3UInt64) "this FMU has no clocks";
    fmi3SetIntervalDecimal(v: *const fmi3ValueReference, n: usize, i: *const fmi3Float64) "this FMU has no clocks";
    fmi3SetIntervalFraction(v: *const fmi3ValueReference, n: usize, c: *const fmi3UInt64, r: *const fmi3UInt64) "this FMU has no clocks";
    fmi3SetShiftDecimal(v: *const fmi3ValueReference, n: usize, s: *const fmi3Float64) "this FMU has no clocks";
    fmi3SetShiftFraction(v: *const fmi3ValueReference, n: usize, c: *const fmi3UInt64, r: *const fmi3UInt64) "this FMU has no clocks";
    fmi3EvaluateDiscreteStates() "this FMU has no clocks";
    fmi3ActivateModelPartition(clock: fmi3ValueReference, t: fmi3Float64) "this FMU offers no Scheduled Execution";
}

const _: () = {
    // the status enum and the C numbers agree
    assert!(Status::Error as i32 == 3 && Status::Fatal as i32 == 4 && Status::Ok as i32 == 0);
};
