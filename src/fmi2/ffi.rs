//! The exported FMI 2.0 functions, generic over the model: each converts its C arguments and
//! runs the engine ([`crate::fmu::instance`]) in the shared call frame (`crate::fmu::cabi::call`),
//! which adds the function's name to every message. The export macro is in [`super::export`].
#![allow(unsafe_code)]
#![allow(non_snake_case, non_camel_case_types, non_upper_case_globals)]
#![deny(unsafe_op_in_unsafe_fn, clippy::undocumented_unsafe_blocks)]

pub use super::abi::*;
use crate::fmu::cabi::{self, err, ok, out_param, slice_in, str_in};
use crate::fmu::instance::{
    Api, CallError, CoSimulationOptions, EventInfo, FmuKind, Instance, Status,
};
use crate::fmu::machine::FMI2;
use crate::fmu::FmuModel;
use std::ffi::{c_char, c_int};
use std::path::PathBuf;

/// The FMI 2.0 shell: its instance magic and its variadic logger.
pub struct Fmi2;

/// The importer's logger and its component environment.
#[derive(Clone, Copy)]
pub struct Logger {
    logger: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
}

impl cabi::Shell for Fmi2 {
    const MAGIC: u64 = 0x5352_464d_555f_4932; // "SRFMU_I2"
    type Logger = Logger;

    /// Calls the importer's logger with `"%s"`, so that a `%` in the text is harmless.
    fn log(l: &Logger, instance: &str, status: Status, category: &str, text: &str) {
        let Some(log) = l.logger else { return };
        let (name, category, text) = (
            cabi::c_text(instance),
            cabi::c_text(category),
            cabi::c_text(text),
        );
        // SAFETY: the logger is the importer's function with the FMI 2.0 logger signature; every
        // pointer passed is a valid NUL-terminated string that outlives the call.
        unsafe {
            log(
                l.env,
                name.as_ptr(),
                status as c_int,
                category.as_ptr(),
                c"%s".as_ptr(),
                text.as_ptr(),
            )
        };
    }
}

fn call<M: FmuModel>(
    c: fmi2Component,
    function: &'static str,
    api: Api,
    body: impl FnOnce(&mut Instance<M>) -> Result<Status, CallError>,
) -> fmi2Status {
    cabi::call::<M, Fmi2>(c, function, Some(api), body) as fmi2Status
}

/// Parse an FMI 2.0 resource location URI into a directory path.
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

/// The safe part of fmi2Instantiate: the GUID and the resource location checked, the instance
/// built from the model's defaults (so that a broken FMU fails here).
pub fn new_instance<M: FmuModel>(
    name: &str,
    kind: FmuKind,
    guid: &str,
    resource_uri: Option<&str>,
    logging_on: bool,
) -> Result<Instance<M>, String> {
    let want = super::xml::guid::<M>();
    if guid != want {
        return Err(format!("fmuGUID `{guid}` does not match this FMU's GUID `{want}`: the modelDescription.xml and the binary are from different builds"));
    }
    let resources = match resource_uri {
        Some(uri) => resource_dir(uri)?,
        // a model that reads no resources needs no location
        None if M::RESOURCE_FILES.is_empty() => PathBuf::new(),
        None => {
            return Err(format!(
                "fmuResourceLocation is NULL: {} needs its resources/ directory",
                M::MODEL_IDENTIFIER
            ))
        }
    };
    let cs = CoSimulationOptions::default();
    Instance::create(name, kind, &FMI2, cs, want, resources, logging_on)
}

// ---------------------------------------------------------------- inquiry and life cycle

/// # Safety
/// None: returns a static string.
pub unsafe fn fmi2GetTypesPlatform<M: FmuModel>() -> *const c_char {
    c"default".as_ptr()
}

/// # Safety
/// None: returns a static string.
pub unsafe fn fmi2GetVersion<M: FmuModel>() -> *const c_char {
    c"2.0".as_ptr()
}

/// # Safety
/// String arguments must be NULL or NUL-terminated; `functions` must be NULL or valid.
pub unsafe fn fmi2Instantiate<M: FmuModel>(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    // SAFETY: non-null, and by the FMI contract a valid fmi2CallbackFunctions for this call.
    let logger = unsafe {
        Logger {
            logger: (*functions).logger,
            env: (*functions).componentEnvironment,
        }
    };
    cabi::instantiate::<M, Fmi2>("fmi2Instantiate", logger, || {
        // SAFETY: NUL-terminated strings by the FMI contract, or NULL (checked).
        let name = unsafe { str_in(instanceName, "instanceName") }
            .map_err(|e| ("?".to_string(), e))?
            .to_string();
        let fail = |e: String| (name.clone(), e);
        let kind = match fmuType {
            fmi2CoSimulation => FmuKind::CoSimulation,
            fmi2ModelExchange => FmuKind::ModelExchange,
            other => {
                return Err(fail(format!(
                    "fmuType {other} is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)"
                )))
            }
        };
        // SAFETY: as above.
        let guid = unsafe { str_in(fmuGUID, "fmuGUID") }.map_err(fail)?;
        let uri = if fmuResourceLocation.is_null() {
            None
        } else {
            // SAFETY: as above.
            Some(unsafe { str_in(fmuResourceLocation, "fmuResourceLocation") }.map_err(fail)?)
        };
        new_instance(&name, kind, guid, uri, loggingOn != 0).map_err(fail)
    })
}

/// # Safety
/// `c` must be NULL or a component from fmi2Instantiate not yet freed.
pub unsafe fn fmi2FreeInstance<M: FmuModel>(c: fmi2Component) {
    // SAFETY: the caller's contract.
    unsafe { cabi::free::<M, Fmi2>(c) }
}

/// # Safety
/// `categories` must point to `nCategories` NUL-terminated strings (or be NULL when 0).
pub unsafe fn fmi2SetDebugLogging<M: FmuModel>(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    let f = "fmi2SetDebugLogging";
    // SAFETY: the caller's contract.
    (unsafe { cabi::set_debug_logging::<M, Fmi2>(c, f, loggingOn != 0, nCategories, categories) })
        as fmi2Status
}

/// # Safety
/// `c` must be NULL or a live component of this FMU (the FMI 2.0 contract).
pub unsafe fn fmi2SetupExperiment<M: FmuModel>(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    call::<M>(c, "fmi2SetupExperiment", Api::SetupExperiment, |inst| {
        inst.setup_experiment(
            (toleranceDefined != 0).then_some(tolerance),
            startTime,
            (stopTimeDefined != 0).then_some(stopTime),
        )?;
        ok()
    })
}

/// # Safety
/// `c` must be NULL or a live component of this FMU (the FMI 2.0 contract).
pub unsafe fn fmi2EnterInitializationMode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    let f = "fmi2EnterInitializationMode";
    call::<M>(c, f, Api::EnterInitializationMode, |inst| {
        inst.enter_initialization_mode().map(|_| Status::Ok)
    })
}

/// # Safety
/// `c` must be NULL or a live component of this FMU (the FMI 2.0 contract).
pub unsafe fn fmi2ExitInitializationMode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    let f = "fmi2ExitInitializationMode";
    call::<M>(c, f, Api::ExitInitializationMode, |inst| {
        inst.exit_initialization_mode().map(|_| Status::Ok)
    })
}

/// # Safety
/// `c` must be NULL or a live component of this FMU (the FMI 2.0 contract).
pub unsafe fn fmi2Terminate<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    call::<M>(c, "fmi2Terminate", Api::Terminate, |inst| {
        inst.terminate().map(|_| Status::Ok)
    })
}

/// # Safety
/// `c` must be NULL or a live component of this FMU (the FMI 2.0 contract).
pub unsafe fn fmi2Reset<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    call::<M>(c, "fmi2Reset", Api::Reset, |inst| {
        inst.reset().map(|_| Status::Ok)
    })
}

// ---------------------------------------------------------------- get and set

/// The FMI 2.0 getters and setters: one array length for references and values.
macro_rules! get_set {
    ($($get:ident $set:ident $ty:ty, $read:ident, $write:ident;)*) => {$(
        /// # Safety
        /// `vr` and `value` must point to `nvr` elements (or be NULL when 0).
        pub unsafe fn $get<M: FmuModel>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut $ty,
        ) -> fmi2Status {
            // SAFETY: the caller's contract.
            (unsafe {
                cabi::get::<M, Fmi2, _>(c, stringify!($get), vr, nvr, value, nvr, |i, v, o| i.$read(v, o))
            }) as fmi2Status
        }

        /// # Safety
        /// `vr` and `value` must point to `nvr` elements (or be NULL when 0).
        pub unsafe fn $set<M: FmuModel>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const $ty,
        ) -> fmi2Status {
            // SAFETY: the caller's contract.
            (unsafe {
                cabi::set::<M, Fmi2, _>(c, stringify!($set), vr, nvr, value, nvr, |i, v, x| i.$write(v, x))
            }) as fmi2Status
        }
    )*};
}

get_set! {
    fmi2GetReal fmi2SetReal fmi2Real, get_real, set_real;
    fmi2GetInteger fmi2SetInteger fmi2Integer, get_integer, set_integer;
    fmi2GetBoolean fmi2SetBoolean fmi2Boolean, get_boolean, set_boolean;
}

/// # Safety
/// `vr` and `value` must point to `nvr` elements (or be NULL when 0). The strings stay valid
/// until the next call on this instance.
pub unsafe fn fmi2GetString<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: the caller's contract.
    (unsafe { cabi::get_strings::<M, Fmi2>(c, "fmi2GetString", vr, nvr, value, nvr) }) as fmi2Status
}

/// # Safety
/// `vr` and `value` must point to `nvr` elements (or be NULL when 0), each string NUL-terminated.
pub unsafe fn fmi2SetString<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    // SAFETY: the caller's contract.
    (unsafe { cabi::set_strings::<M, Fmi2>(c, "fmi2SetString", vr, nvr, value, nvr) }) as fmi2Status
}

// ---------------------------------------------------------------- FMU state

/// # Safety
/// `FMUstate` must point to a writable fmi2FMUstate (NULL or a state of this instance).
pub unsafe fn fmi2GetFMUstate<M: FmuModel>(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: the caller's contract.
    unsafe { cabi::get_fmu_state::<M, Fmi2>(c, "fmi2GetFMUstate", FMUstate) as fmi2Status }
}

/// # Safety
/// `c` must be NULL or a live component of this FMU; `FMUstate` is only compared, never read.
pub unsafe fn fmi2SetFMUstate<M: FmuModel>(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    cabi::set_fmu_state::<M, Fmi2>(c, "fmi2SetFMUstate", FMUstate) as fmi2Status
}

/// # Safety
/// `FMUstate` must be NULL or point to an fmi2FMUstate.
pub unsafe fn fmi2FreeFMUstate<M: FmuModel>(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: the caller's contract.
    unsafe { cabi::free_fmu_state::<M, Fmi2>(c, "fmi2FreeFMUstate", FMUstate) as fmi2Status }
}

/// # Safety
/// `size` must be writable; `FMUstate` is only compared, never read.
pub unsafe fn fmi2SerializedFMUstateSize<M: FmuModel>(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    let f = "fmi2SerializedFMUstateSize";
    // SAFETY: the caller's contract.
    unsafe { cabi::serialized_fmu_state_size::<M, Fmi2>(c, f, FMUstate, size) as fmi2Status }
}

/// # Safety
/// `serializedState` must hold `size` writable bytes; `FMUstate` is only compared, never read.
pub unsafe fn fmi2SerializeFMUstate<M: FmuModel>(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    let f = "fmi2SerializeFMUstate";
    // SAFETY: the caller's contract.
    unsafe {
        cabi::serialize_fmu_state::<M, Fmi2, _>(c, f, FMUstate, serializedState, size) as fmi2Status
    }
}

/// # Safety
/// `serializedState` must hold `size` bytes; `FMUstate` must be writable.
pub unsafe fn fmi2DeSerializeFMUstate<M: FmuModel>(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    let f = "fmi2DeSerializeFMUstate";
    // SAFETY: the caller's contract.
    unsafe {
        cabi::deserialize_fmu_state::<M, Fmi2, _>(c, f, serializedState, size, FMUstate)
            as fmi2Status
    }
}

// ---------------------------------------------------------------- features not offered

/// Functions this FMU offers no implementation of: each refuses with its reason, in the states
/// the standard allows it.
macro_rules! not_offered {
    ($($name:ident($($arg:ident: $ty:ty),*) $api:ident $why:literal;)*) => {$(
        /// # Safety
        /// Any arguments: the feature is not offered and nothing is read.
        pub unsafe fn $name<M: FmuModel>(c: fmi2Component, $(_: $ty),*) -> fmi2Status {
            call::<M>(c, stringify!($name), Api::$api, |_| Err(err($why)))
        }
    )*};
}

not_offered! {
    fmi2GetDirectionalDerivative(u: *const fmi2ValueReference, nu: usize, k: *const fmi2ValueReference, nk: usize, dk: *const fmi2Real, du: *mut fmi2Real) DirectionalDerivative "not provided (providesDirectionalDerivative = false)";
    fmi2SetRealInputDerivatives(vr: *const fmi2ValueReference, nvr: usize, order: *const fmi2Integer, value: *const fmi2Real) InputDerivatives "inputs are held constant over a step (canInterpolateInputs = false)";
    fmi2GetRealOutputDerivatives(vr: *const fmi2ValueReference, nvr: usize, order: *const fmi2Integer, value: *mut fmi2Real) OutputDerivatives "not provided (maxOutputDerivativeOrder = 0)";
    fmi2CancelStep() CancelStep "no step is pending (fmi2DoStep is synchronous)";
}

// ---------------------------------------------------------------- Co-Simulation

/// # Safety
/// `c` must be NULL or a live component of this FMU (the FMI 2.0 contract).
pub unsafe fn fmi2DoStep<M: FmuModel>(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    call::<M>(c, "fmi2DoStep", Api::DoStep, |inst| {
        inst.step(currentCommunicationPoint, communicationStepSize)?;
        ok()
    })
}

/// # Safety
/// `value` must be writable.
pub unsafe fn fmi2GetStatus<M: FmuModel>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    call::<M>(c, "fmi2GetStatus", Api::GetStatus, |inst| {
        // SAFETY: a writable fmi2Status by the FMI contract (checked for NULL).
        let out = unsafe { out_param(value, "value") }?;
        match s {
            fmi2DoStepStatus => {
                *out = inst.last_step as fmi2Status;
                ok()
            }
            _ => Err(err(format!("status kind {s} has no fmi2Status value"))),
        }
    })
}

/// # Safety
/// `value` must be writable.
pub unsafe fn fmi2GetRealStatus<M: FmuModel>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    call::<M>(c, "fmi2GetRealStatus", Api::GetStatus, |inst| {
        // SAFETY: a writable fmi2Real by the FMI contract (checked for NULL).
        let out = unsafe { out_param(value, "value") }?;
        match s {
            fmi2LastSuccessfulTime => {
                *out = inst.last_successful_time();
                ok()
            }
            _ => Err(err(format!("status kind {s} has no Real value"))),
        }
    })
}

/// # Safety
/// `c` must be NULL or a live component of this FMU (the FMI 2.0 contract).
pub unsafe fn fmi2GetIntegerStatus<M: FmuModel>(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    call::<M>(c, "fmi2GetIntegerStatus", Api::GetStatus, |_| {
        Err(err(format!("status kind {s} has no Integer value")))
    })
}

/// # Safety
/// `value` must be writable.
pub unsafe fn fmi2GetBooleanStatus<M: FmuModel>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    call::<M>(c, "fmi2GetBooleanStatus", Api::GetStatus, |_| {
        // SAFETY: a writable fmi2Boolean by the FMI contract (checked for NULL).
        let out = unsafe { out_param(value, "value") }?;
        match s {
            fmi2Terminated => {
                *out = 0; // the slave never asks to end the simulation
                ok()
            }
            _ => Err(err(format!("status kind {s} has no Boolean value"))),
        }
    })
}

/// # Safety
/// `c` must be NULL or a live component of this FMU (the FMI 2.0 contract).
pub unsafe fn fmi2GetStringStatus<M: FmuModel>(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    call::<M>(c, "fmi2GetStringStatus", Api::GetStatus, |_| {
        Err(err(format!(
            "status kind {s}: no asynchronous step is pending"
        )))
    })
}

// ---------------------------------------------------------------- Model Exchange

/// # Safety
/// `c` must be NULL or a live component of this FMU (the FMI 2.0 contract).
pub unsafe fn fmi2EnterEventMode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    call::<M>(c, "fmi2EnterEventMode", Api::EnterEventMode, |inst| {
        inst.enter_event_mode().map(|_| Status::Ok)
    })
}

fn event_info(i: EventInfo) -> fmi2EventInfo {
    fmi2EventInfo {
        newDiscreteStatesNeeded: i.new_discrete_states_needed as fmi2Boolean,
        terminateSimulation: i.terminate_simulation as fmi2Boolean,
        nominalsOfContinuousStatesChanged: i.nominals_changed as fmi2Boolean,
        valuesOfContinuousStatesChanged: i.values_changed as fmi2Boolean,
        nextEventTimeDefined: i.next_event_time.is_some() as fmi2Boolean,
        nextEventTime: i.next_event_time.unwrap_or(0.0),
    }
}

/// # Safety
/// `fmi2eventInfo` must point to a writable fmi2EventInfo.
pub unsafe fn fmi2NewDiscreteStates<M: FmuModel>(
    c: fmi2Component,
    fmi2eventInfo: *mut fmi2EventInfo,
) -> fmi2Status {
    // whatever fails below, the importer reads that the simulation must end
    // SAFETY: a writable fmi2EventInfo by the FMI contract (checked for NULL).
    if let Ok(out) = unsafe { out_param(fmi2eventInfo, "fmi2eventInfo") } {
        *out = event_info(EventInfo {
            terminate_simulation: true,
            ..EventInfo::default()
        });
    }
    call::<M>(
        c,
        "fmi2NewDiscreteStates",
        Api::UpdateDiscreteStates,
        |inst| {
            // SAFETY: as above; the earlier reference is no longer used.
            let out = unsafe { out_param(fmi2eventInfo, "fmi2eventInfo") }?;
            *out = event_info(inst.update_discrete_states()?);
            ok()
        },
    )
}

/// # Safety
/// `c` must be NULL or a live component of this FMU (the FMI 2.0 contract).
pub unsafe fn fmi2EnterContinuousTimeMode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    let f = "fmi2EnterContinuousTimeMode";
    call::<M>(c, f, Api::EnterContinuousTimeMode, |inst| {
        inst.enter_continuous_time_mode().map(|_| Status::Ok)
    })
}

/// # Safety
/// `enterEventMode` and `terminateSimulation` must be writable.
pub unsafe fn fmi2CompletedIntegratorStep<M: FmuModel>(
    c: fmi2Component,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    enterEventMode: *mut fmi2Boolean,
    terminateSimulation: *mut fmi2Boolean,
) -> fmi2Status {
    let f = "fmi2CompletedIntegratorStep";
    // whatever fails below, the importer reads that the simulation must end
    // SAFETY: writable fmi2Booleans by the FMI contract (checked for NULL).
    let outs = unsafe {
        (
            out_param(enterEventMode, "enterEventMode"),
            out_param(terminateSimulation, "terminateSimulation"),
        )
    };
    if let (Ok(ev), Ok(term)) = outs {
        (*ev, *term) = (0, 1);
    }
    call::<M>(c, f, Api::CompletedIntegratorStep, |inst| {
        // SAFETY: as above; the earlier references are no longer used.
        let (ev, term) = unsafe {
            (
                out_param(enterEventMode, "enterEventMode")?,
                out_param(terminateSimulation, "terminateSimulation")?,
            )
        };
        let (e, t) = inst.completed_integrator_step()?;
        (*ev, *term) = (e as fmi2Boolean, t as fmi2Boolean);
        ok()
    })
}

/// # Safety
/// `c` must be NULL or a live component of this FMU (the FMI 2.0 contract).
pub unsafe fn fmi2SetTime<M: FmuModel>(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    call::<M>(c, "fmi2SetTime", Api::SetTime, |inst| {
        inst.set_time(time).map(|_| Status::Ok)
    })
}

/// # Safety
/// `x` must point to `nx` values.
pub unsafe fn fmi2SetContinuousStates<M: FmuModel>(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    call::<M>(
        c,
        "fmi2SetContinuousStates",
        Api::SetContinuousStates,
        |inst| {
            // SAFETY: an array of nx values by the FMI contract.
            let x = unsafe { slice_in(x, nx, "x") }?;
            inst.set_continuous_states(x).map(|_| Status::Ok)
        },
    )
}

/// The Model Exchange getters of one array, by the engine function that fills it.
macro_rules! me_arrays {
    ($($name:ident $arg:ident $n:ident $api:ident $method:ident;)*) => {$(
        /// # Safety
        /// The array must point to the given number of writable elements.
        pub unsafe fn $name<M: FmuModel>(c: fmi2Component, $arg: *mut fmi2Real, $n: usize) -> fmi2Status {
            let f = stringify!($name);
            // SAFETY: the caller's contract.
            (unsafe {
                cabi::fill::<M, Fmi2>(c, f, Api::$api, $arg, $n, stringify!($arg), Instance::$method)
            }) as fmi2Status
        }
    )*};
}

me_arrays! {
    fmi2GetDerivatives derivatives nx GetDerivatives get_derivatives;
    fmi2GetEventIndicators eventIndicators ni GetDerivatives get_event_indicators;
    fmi2GetContinuousStates x nx GetDerivatives get_continuous_states;
    fmi2GetNominalsOfContinuousStates x_nominal nx GetNominals get_nominals;
}

const _: () = {
    // the status enum and the C constants agree
    assert!(Status::Ok as i32 == fmi2OK);
    assert!(Status::Warning as i32 == fmi2Warning);
    assert!(Status::Discard as i32 == fmi2Discard);
    assert!(Status::Error as i32 == fmi2Error);
    assert!(Status::Fatal as i32 == fmi2Fatal);
    let _ = fmi2PendingStatus;
};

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
}
