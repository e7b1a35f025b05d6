//! The exported FMI 3.0 C ABI: one generic shim per function over the version-neutral
//! [`Instance`], and the [`export_fmi3!`](crate::export_fmi3) macro that exports them for one
//! model. Each shim runs as the FMI 2.0 ones do (null and length checks, `catch_unwind`, the
//! call-sequence check, the safe call, the status) and logs through FMI 3.0's logger. The engine
//! words its messages with the FMI 2.0 function names; [`fmi3_text`] renames them.
//!
//! Supported: Co-Simulation with early return at the model's events (`earlyReturnAllowed`) and
//! Event Mode there (`eventModeUsed`; without either it steps as the FMI 2.0 FMU does), Model
//! Exchange, `Float64`/`Int32`/`Boolean`/`String` variables, FMU states. The other functions
//! exist, as the standard requires, and refuse with a message.
#![allow(unsafe_code)]
#![allow(non_snake_case, non_camel_case_types, non_upper_case_globals)]
// the FMI 3.0 signatures fix the number of arguments
#![allow(clippy::too_many_arguments)]
#![deny(unsafe_op_in_unsafe_fn, clippy::undocumented_unsafe_blocks)]

use super::xml::{instantiation_token, EVENT_INDICATOR_VR, TIME_VR};
use crate::fmi2::ffi::{err, handle, ok, panic_text, slice_in, slice_out, state_of, str_in};
use crate::fmi2::instance::{Api, CallError, FmuKind, Instance, MachineState, Status};
use crate::fmu::FmuModel;
use std::ffi::{c_char, c_void, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

pub type fmi3Instance = *mut c_void;
pub type fmi3InstanceEnvironment = *mut c_void;
pub type fmi3FMUState = *mut c_void;
pub type fmi3ValueReference = u32;
pub type fmi3Float64 = f64;
pub type fmi3Float32 = f32;
pub type fmi3Int8 = i8;
pub type fmi3UInt8 = u8;
pub type fmi3Int16 = i16;
pub type fmi3UInt16 = u16;
pub type fmi3Int32 = i32;
pub type fmi3UInt32 = u32;
pub type fmi3Int64 = i64;
pub type fmi3UInt64 = u64;
/// C99 `bool`, read as a byte (any non-zero is true) so that no bit pattern is undefined.
pub type fmi3Boolean = u8;
pub type fmi3Clock = u8;
pub type fmi3Char = c_char;
pub type fmi3String = *const c_char;
pub type fmi3Byte = u8;
pub type fmi3Binary = *const u8;
pub type fmi3Status = i32;
pub type fmi3DependencyKind = i32;
pub type fmi3IntervalQualifier = i32;
pub type fmi3LogMessageCallback =
    Option<unsafe extern "C" fn(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String)>;
pub type fmi3IntermediateUpdateCallback = Option<unsafe extern "C" fn()>;
pub type fmi3ClockUpdateCallback = Option<unsafe extern "C" fn()>;
pub type fmi3LockPreemptionCallback = Option<unsafe extern "C" fn()>;
pub type fmi3UnlockPreemptionCallback = Option<unsafe extern "C" fn()>;

const fmi3Error: fmi3Status = Status::Error as i32;
const INSTANCE_MAGIC: u64 = 0x5352_464d_555f_4933; // "SRFMU_I3"

/// What `fmi3Instance` points to.
struct Component<M: FmuModel> {
    magic: u64,
    inst: Instance<M>,
    logger: fmi3LogMessageCallback,
    env: fmi3InstanceEnvironment,
    cs: CoSimulationOptions,
}

/// What a Co-Simulation importer chose at instantiation.
#[derive(Clone, Copy, Debug, Default)]
struct CoSimulationOptions {
    event_mode_used: bool,
    early_return_allowed: bool,
}

/// The FMI 2.0 function names the engine's messages use, and their FMI 3.0 names.
const RENAMES: &[(&str, &str)] = &[
    ("fmi2SetupExperiment", "fmi3EnterInitializationMode"),
    ("fmi2GetReal", "fmi3GetFloat64"),
    ("fmi2SetReal", "fmi3SetFloat64"),
    ("fmi2GetInteger", "fmi3GetInt32"),
    ("fmi2SetInteger", "fmi3SetInt32"),
    ("fmi2GetFMUstate", "fmi3GetFMUState"),
    ("fmi2SetFMUstate", "fmi3SetFMUState"),
    ("fmi2FreeFMUstate", "fmi3FreeFMUState"),
    ("fmi2SerializedFMUstateSize", "fmi3SerializedFMUStateSize"),
    ("fmi2SerializeFMUstate", "fmi3SerializeFMUState"),
    ("fmi2DeSerializeFMUstate", "fmi3DeserializeFMUState"),
    ("fmi2NewDiscreteStates", "fmi3UpdateDiscreteStates"),
    ("fmi2GetDerivatives", "fmi3GetContinuousStateDerivatives"),
    ("fmi2Instantiate", "fmi3Instantiate"),
    ("fmuGUID", "instantiationToken"),
];

/// A message of the engine in FMI 3.0's words: the renamed functions, then every other FMI 2.0
/// name (`fmi2` and a capital: `fmi2DoStep`, `fmi2Error`) with its 3.0 prefix. The rest of the
/// text (a file name, a value) is kept as it is.
pub fn fmi3_text(text: &str) -> String {
    let mut t = text.to_string();
    for (from, to) in RENAMES {
        if t.contains(from) {
            t = t.replace(from, to);
        }
    }
    let mut out = String::with_capacity(t.len());
    let mut rest = t.as_str();
    while let Some(k) = rest.find("fmi2") {
        let before = rest[..k].chars().last().or_else(|| out.chars().last());
        let starts_word = !before.is_some_and(|c| c.is_ascii_alphanumeric());
        let names = rest[k + 4..].starts_with(|c: char| c.is_ascii_uppercase());
        out.push_str(&rest[..k]);
        out.push_str(if starts_word && names { "fmi3" } else { "fmi2" });
        rest = &rest[k + 4..];
    }
    out.push_str(rest);
    out
}

#[cfg(test)]
mod tests {
    use super::fmi3_text;

    #[test]
    fn engine_messages_take_fmi3_names_and_keep_the_rest_of_the_text() {
        assert_eq!(
            fmi3_text("fmi2GetReal: vr 7 refused; fmi2SetupExperiment returned fmi2Error"),
            "fmi3GetFloat64: vr 7 refused; fmi3EnterInitializationMode returned fmi3Error"
        );
        assert_eq!(
            fmi3_text("fmi2DoStep: /data/fmi2plates/p.csv: xfmi2Foo"),
            "fmi3DoStep: /data/fmi2plates/p.csv: xfmi2Foo"
        );
    }
}

fn send_log(
    logger: fmi3LogMessageCallback,
    env: fmi3InstanceEnvironment,
    status: Status,
    category: &str,
    text: &str,
) {
    let Some(log) = logger else { return };
    let c = |s: &str| CString::new(s.replace('\0', " ")).unwrap_or_default();
    let (category, text) = (c(category), c(&fmi3_text(text)));
    // SAFETY: the logger is the importer's function with the FMI 3.0 signature; both strings
    // are valid and NUL-terminated for the duration of the call.
    unsafe { log(env, status as fmi3Status, category.as_ptr(), text.as_ptr()) };
}

impl<M: FmuModel> Component<M> {
    fn flush_log(&mut self) {
        for m in std::mem::take(&mut self.inst.log) {
            send_log(self.logger, self.env, m.status, m.category, &m.text);
        }
    }
}

/// The common shim: validate the instance, check the call sequence (unless `api` is None: the
/// inquiries allowed in every state), run `body` with panics caught, log failures.
fn call<M: FmuModel>(
    c: fmi3Instance,
    function: &'static str,
    api: Option<Api>,
    body: impl FnOnce(&mut Instance<M>) -> Result<Status, CallError>,
) -> fmi3Status {
    call_cs::<M>(c, function, api, |inst, _| body(inst))
}

/// [`call`] with the importer's Co-Simulation options.
fn call_cs<M: FmuModel>(
    c: fmi3Instance,
    function: &'static str,
    api: Option<Api>,
    body: impl FnOnce(&mut Instance<M>, CoSimulationOptions) -> Result<Status, CallError>,
) -> fmi3Status {
    if c.is_null() {
        return fmi3Error;
    }
    // SAFETY: a non-null fmi3Instance is, by the FMI contract, a pointer this library returned
    // from an fmi3Instantiate function and has not freed; the magic number catches misuse.
    let comp = unsafe { &mut *(c as *mut Component<M>) };
    if comp.magic != INSTANCE_MAGIC {
        return fmi3Error;
    }
    let options = comp.cs;
    let result = catch_unwind(AssertUnwindSafe(|| {
        if let Some(api) = api {
            comp.inst.check(api, function)?;
        }
        body(&mut comp.inst, options)
    }));
    let status = match result {
        Ok(Ok(s)) => s,
        Ok(Err(e)) => {
            comp.inst.log_error(&e);
            e.status
        }
        Err(p) => {
            comp.inst.set_fatal();
            let e = CallError {
                status: Status::Fatal,
                text: format!("{function}: internal error: {}", panic_text(&*p)),
            };
            comp.inst.log_error(&e);
            Status::Fatal
        }
    };
    comp.flush_log();
    status as fmi3Status
}

/// A refusal of a function this FMU does not offer, in every state.
fn unsupported<M: FmuModel>(c: fmi3Instance, function: &'static str, why: &str) -> fmi3Status {
    call::<M>(c, function, None, |_| {
        Err(err(format!("{function}: {why}")))
    })
}

/// FMI 3.0 arrays of scalars: as many values as value references.
fn same_length(function: &str, nvr: usize, nvalues: usize) -> Result<(), CallError> {
    if nvr == nvalues {
        Ok(())
    } else {
        Err(err(format!(
            "{function}: nValues = {nvalues} must equal nValueReferences = {nvr} (every variable is a scalar)"
        )))
    }
}

/// A getter's value references and values, their counts checked.
///
/// # Safety
/// Non-null pointers must point to their counts of elements, `values` writable.
unsafe fn scalar_outputs<'a, T>(
    function: &str,
    vrs: *const fmi3ValueReference,
    nvr: usize,
    values: *mut T,
    nvalues: usize,
) -> Result<(&'a [fmi3ValueReference], &'a mut [T]), CallError> {
    same_length(function, nvr, nvalues)?;
    // SAFETY: the caller's contract.
    unsafe {
        Ok((
            slice_in(vrs, nvr, "valueReferences")?,
            slice_out(values, nvalues, "values")?,
        ))
    }
}

/// A setter's value references and values, their counts checked.
///
/// # Safety
/// Non-null pointers must point to their counts of elements.
unsafe fn scalar_inputs<'a, T>(
    function: &str,
    vrs: *const fmi3ValueReference,
    nvr: usize,
    values: *const T,
    nvalues: usize,
) -> Result<(&'a [fmi3ValueReference], &'a [T]), CallError> {
    same_length(function, nvr, nvalues)?;
    // SAFETY: the caller's contract.
    unsafe {
        Ok((
            slice_in(vrs, nvr, "valueReferences")?,
            slice_in(values, nvalues, "values")?,
        ))
    }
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
    call::<M>(
        c,
        "fmi3SetDebugLogging",
        Some(Api::SetDebugLogging),
        |inst| {
            // SAFETY: an array of nCategories strings by the FMI contract.
            let cats = unsafe { slice_in(categories, nCategories, "categories") }?;
            let mut names = Vec::with_capacity(cats.len());
            for &s in cats {
                // SAFETY: each entry is a NUL-terminated string by the FMI contract.
                names.push(unsafe { str_in(s, "category") }.map_err(err)?);
            }
            inst.set_debug_logging(loggingOn != 0, &names)?;
            ok()
        },
    )
}

/// Instantiate either interface: the token and resource path checked, the model built.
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
    let result = catch_unwind(AssertUnwindSafe(|| -> Result<Instance<M>, String> {
        // SAFETY: NUL-terminated strings by the FMI contract, or NULL (checked).
        let name = unsafe { str_in(instanceName, "instanceName") }?.to_string();
        // SAFETY: as above.
        let token = unsafe { str_in(instantiationToken, "instantiationToken") }?;
        let want = instantiation_token::<M>();
        if token != want {
            return Err(format!("instantiationToken `{token}` does not match this FMU's `{want}`: the modelDescription.xml and the binary are from different builds"));
        }
        if resourcePath.is_null() {
            return Err(format!(
                "resourcePath is NULL: {} needs its resources/ directory",
                M::MODEL_IDENTIFIER
            ));
        }
        // SAFETY: as above.
        let path = unsafe { str_in(resourcePath, "resourcePath") }?;
        let trimmed = path.trim_end_matches(['/', '\\']);
        let dir = std::path::PathBuf::from(if trimmed.is_empty() { path } else { trimmed });
        Instance::create(&name, kind, want, dir, loggingOn != 0)
    }));
    match result {
        Ok(Ok(inst)) => {
            let mut comp = Box::new(Component {
                magic: INSTANCE_MAGIC,
                inst,
                logger,
                env,
                cs,
            });
            comp.flush_log();
            Box::into_raw(comp) as fmi3Instance
        }
        Ok(Err(msg)) => {
            send_log(
                logger,
                env,
                Status::Error,
                "logStatusError",
                &format!("{function}: {msg}"),
            );
            std::ptr::null_mut()
        }
        Err(p) => {
            let msg = format!("{function}: internal error: {}", panic_text(&*p));
            send_log(logger, env, Status::Fatal, "logStatusFatal", &msg);
            std::ptr::null_mut()
        }
    }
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
    send_log(
        logMessage,
        instanceEnvironment,
        Status::Error,
        "logStatusError",
        "fmi3InstantiateScheduledExecution: this FMU offers Co-Simulation and Model Exchange, not Scheduled Execution",
    );
    std::ptr::null_mut()
}

/// # Safety
/// `c` must be NULL or an instance of this FMU not yet freed.
pub unsafe fn fmi3FreeInstance<M: FmuModel>(c: fmi3Instance) {
    if c.is_null() {
        return;
    }
    // SAFETY: a live instance from an fmi3Instantiate function (magic checked first).
    let comp = unsafe { &mut *(c as *mut Component<M>) };
    if comp.magic != INSTANCE_MAGIC {
        return;
    }
    comp.magic = 0;
    // SAFETY: the pointer came from Box::into_raw at instantiation and is freed once.
    let boxed = unsafe { Box::from_raw(c as *mut Component<M>) };
    let _ = catch_unwind(AssertUnwindSafe(move || drop(boxed)));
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
    call::<M>(
        c,
        "fmi3EnterInitializationMode",
        Some(Api::SetupExperiment),
        |inst| {
            inst.setup_experiment(
                (toleranceDefined != 0).then_some(tolerance),
                startTime,
                (stopTimeDefined != 0).then_some(stopTime),
            )?;
            inst.enter_initialization_mode()?;
            ok()
        },
    )
}

/// # Safety
/// `c` must be NULL or a live instance of this FMU.
pub unsafe fn fmi3ExitInitializationMode<M: FmuModel>(c: fmi3Instance) -> fmi3Status {
    call_cs::<M>(
        c,
        "fmi3ExitInitializationMode",
        Some(Api::ExitInitializationMode),
        |inst, cs| {
            inst.exit_initialization_mode()?;
            // a Co-Simulation importer that uses event mode starts in it
            if inst.kind == FmuKind::CoSimulation && cs.event_mode_used {
                inst.state = MachineState::EventMode;
            }
            ok()
        },
    )
}

/// # Safety
/// `c` must be NULL or a live instance of this FMU.
pub unsafe fn fmi3Terminate<M: FmuModel>(c: fmi3Instance) -> fmi3Status {
    call::<M>(c, "fmi3Terminate", Some(Api::Terminate), |inst| {
        inst.terminate().map(|_| Status::Ok)
    })
}

/// # Safety
/// `c` must be NULL or a live instance of this FMU.
pub unsafe fn fmi3Reset<M: FmuModel>(c: fmi3Instance) -> fmi3Status {
    call::<M>(c, "fmi3Reset", Some(Api::Reset), |inst| {
        inst.reset().map(|_| Status::Ok)
    })
}

// ---------------------------------------------------------------- getters and setters

/// # Safety
/// `valueReferences` and `values` must point to their counts of elements (or be NULL when 0).
pub unsafe fn fmi3GetFloat64<M: FmuModel>(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    call::<M>(c, "fmi3GetFloat64", Some(Api::Get), |inst| {
        // SAFETY: arrays of the given lengths by the FMI contract.
        let (vrs, out) = unsafe {
            scalar_outputs(
                "fmi3GetFloat64",
                valueReferences,
                nValueReferences,
                values,
                nValues,
            )
        }?;
        let indicator = |vr: u32| {
            (M::MODEL_EXCHANGE && vr >= EVENT_INDICATOR_VR)
                .then(|| (vr - EVENT_INDICATOR_VR) as usize)
                .filter(|k| *k < M::EVENT_INDICATORS)
        };
        if !vrs
            .iter()
            .any(|&vr| vr == TIME_VR || indicator(vr).is_some())
        {
            inst.get_real(vrs, out)?;
            return ok();
        }
        // time and the event indicators are variables in FMI 3.0
        let mut z = Vec::new();
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            match indicator(*vr) {
                _ if *vr == TIME_VR => *o = inst.time(),
                Some(k) => {
                    if z.is_empty() {
                        z = vec![0.0; M::EVENT_INDICATORS];
                        inst.get_event_indicators(&mut z)?;
                    }
                    *o = z[k];
                }
                None => inst.get_real(&[*vr], std::slice::from_mut(o))?,
            }
        }
        ok()
    })
}

/// # Safety
/// `valueReferences` and `values` must point to their counts of elements (or be NULL when 0).
pub unsafe fn fmi3GetInt32<M: FmuModel>(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    call::<M>(c, "fmi3GetInt32", Some(Api::Get), |inst| {
        // SAFETY: arrays of the given lengths by the FMI contract.
        let (vrs, out) = unsafe {
            scalar_outputs(
                "fmi3GetInt32",
                valueReferences,
                nValueReferences,
                values,
                nValues,
            )
        }?;
        inst.get_integer(vrs, out)?;
        ok()
    })
}

/// # Safety
/// `valueReferences` and `values` must point to their counts of elements (or be NULL when 0).
pub unsafe fn fmi3GetBoolean<M: FmuModel>(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    call::<M>(c, "fmi3GetBoolean", Some(Api::Get), |inst| {
        // SAFETY: arrays of the given lengths by the FMI contract.
        let (vrs, out) = unsafe {
            scalar_outputs(
                "fmi3GetBoolean",
                valueReferences,
                nValueReferences,
                values,
                nValues,
            )
        }?;
        let mut b = vec![false; vrs.len()];
        inst.get_boolean(vrs, &mut b)?;
        for (o, v) in out.iter_mut().zip(b) {
            *o = v as u8;
        }
        ok()
    })
}

/// # Safety
/// `valueReferences` and `values` must point to their counts of elements (or be NULL when 0).
/// The strings stay valid until the next call on this instance.
pub unsafe fn fmi3GetString<M: FmuModel>(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3String,
    nValues: usize,
) -> fmi3Status {
    call::<M>(c, "fmi3GetString", Some(Api::Get), |inst| {
        // SAFETY: arrays of the given lengths by the FMI contract.
        let (vrs, out) = unsafe {
            scalar_outputs(
                "fmi3GetString",
                valueReferences,
                nValueReferences,
                values,
                nValues,
            )
        }?;
        inst.get_string(vrs)?;
        for (o, s) in out.iter_mut().zip(inst.strings.iter()) {
            *o = s.as_ptr();
        }
        ok()
    })
}

/// # Safety
/// `valueReferences` and `values` must point to their counts of elements (or be NULL when 0).
pub unsafe fn fmi3SetFloat64<M: FmuModel>(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    call::<M>(c, "fmi3SetFloat64", Some(Api::Set), |inst| {
        // SAFETY: arrays of the given lengths by the FMI contract.
        let (vrs, vals) = unsafe {
            scalar_inputs(
                "fmi3SetFloat64",
                valueReferences,
                nValueReferences,
                values,
                nValues,
            )
        }?;
        inst.set_real(vrs, vals)?;
        ok()
    })
}

/// # Safety
/// `valueReferences` and `values` must point to their counts of elements (or be NULL when 0).
pub unsafe fn fmi3SetInt32<M: FmuModel>(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    call::<M>(c, "fmi3SetInt32", Some(Api::Set), |inst| {
        // SAFETY: arrays of the given lengths by the FMI contract.
        let (vrs, vals) = unsafe {
            scalar_inputs(
                "fmi3SetInt32",
                valueReferences,
                nValueReferences,
                values,
                nValues,
            )
        }?;
        inst.set_integer(vrs, vals)?;
        ok()
    })
}

/// # Safety
/// `valueReferences` and `values` must point to their counts of elements (or be NULL when 0).
pub unsafe fn fmi3SetBoolean<M: FmuModel>(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    call::<M>(c, "fmi3SetBoolean", Some(Api::Set), |inst| {
        // SAFETY: arrays of the given lengths by the FMI contract.
        let (vrs, vals) = unsafe {
            scalar_inputs(
                "fmi3SetBoolean",
                valueReferences,
                nValueReferences,
                values,
                nValues,
            )
        }?;
        let b: Vec<bool> = vals.iter().map(|v| *v != 0).collect();
        inst.set_boolean(vrs, &b)?;
        ok()
    })
}

/// # Safety
/// `valueReferences` and `values` must point to their counts of elements (or be NULL when 0),
/// each value a NUL-terminated string.
pub unsafe fn fmi3SetString<M: FmuModel>(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3String,
    nValues: usize,
) -> fmi3Status {
    call::<M>(c, "fmi3SetString", Some(Api::Set), |inst| {
        // SAFETY: arrays of the given lengths by the FMI contract.
        let (vrs, vals) = unsafe {
            scalar_inputs(
                "fmi3SetString",
                valueReferences,
                nValueReferences,
                values,
                nValues,
            )
        }?;
        let mut texts = Vec::with_capacity(vals.len());
        for &s in vals {
            // SAFETY: each value is a NUL-terminated string by the FMI contract.
            texts.push(unsafe { str_in(s, "value") }.map_err(err)?);
        }
        inst.set_string(vrs, &texts)?;
        ok()
    })
}

/// The getters and setters of types this FMU has no variables of: zero variables is a
/// successful call, any value reference an error that names the type.
macro_rules! absent_types {
    ($($get:ident $set:ident $ty:ident;)*) => {$(
        /// # Safety
        /// `valueReferences` must point to `nValueReferences` elements (or be NULL when 0).
        pub unsafe fn $get<M: FmuModel>(
            c: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            _values: *mut $ty,
            _nValues: usize,
        ) -> fmi3Status {
            absent::<M>(c, stringify!($get), valueReferences, nValueReferences, Api::Get)
        }

        /// # Safety
        /// `valueReferences` must point to `nValueReferences` elements (or be NULL when 0).
        pub unsafe fn $set<M: FmuModel>(
            c: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            _values: *const $ty,
            _nValues: usize,
        ) -> fmi3Status {
            absent::<M>(c, stringify!($set), valueReferences, nValueReferences, Api::Set)
        }
    )*};
}

absent_types! {
    fmi3GetFloat32 fmi3SetFloat32 fmi3Float32;
    fmi3GetInt8 fmi3SetInt8 fmi3Int8;
    fmi3GetUInt8 fmi3SetUInt8 fmi3UInt8;
    fmi3GetInt16 fmi3SetInt16 fmi3Int16;
    fmi3GetUInt16 fmi3SetUInt16 fmi3UInt16;
    fmi3GetUInt32 fmi3SetUInt32 fmi3UInt32;
    fmi3GetInt64 fmi3SetInt64 fmi3Int64;
    fmi3GetUInt64 fmi3SetUInt64 fmi3UInt64;
}

fn absent<M: FmuModel>(
    c: fmi3Instance,
    function: &'static str,
    vrs: *const fmi3ValueReference,
    n: usize,
    api: Api,
) -> fmi3Status {
    call::<M>(c, function, Some(api), |_| {
        // SAFETY: an array of n value references by the FMI contract.
        let vrs = unsafe { slice_in(vrs, n, "valueReferences") }?;
        match vrs.first() {
            None => ok(),
            Some(vr) => Err(err(format!(
                "{function}: value reference {vr} is not a variable of this type ({} has Float64, Int32, Boolean and String variables only)",
                M::MODEL_IDENTIFIER
            ))),
        }
    })
}

/// # Safety
/// `valueReferences` must point to `nValueReferences` elements (or be NULL when 0).
pub unsafe fn fmi3GetBinary<M: FmuModel>(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _valueSizes: *mut usize,
    _values: *mut fmi3Binary,
    _nValues: usize,
) -> fmi3Status {
    absent::<M>(
        c,
        "fmi3GetBinary",
        valueReferences,
        nValueReferences,
        Api::Get,
    )
}

/// # Safety
/// `valueReferences` must point to `nValueReferences` elements (or be NULL when 0).
pub unsafe fn fmi3SetBinary<M: FmuModel>(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _valueSizes: *const usize,
    _values: *const fmi3Binary,
    _nValues: usize,
) -> fmi3Status {
    absent::<M>(
        c,
        "fmi3SetBinary",
        valueReferences,
        nValueReferences,
        Api::Set,
    )
}

/// # Safety
/// `valueReferences` must point to `nValueReferences` elements (or be NULL when 0).
pub unsafe fn fmi3GetClock<M: FmuModel>(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _values: *mut fmi3Clock,
) -> fmi3Status {
    absent::<M>(
        c,
        "fmi3GetClock",
        valueReferences,
        nValueReferences,
        Api::Get,
    )
}

/// # Safety
/// `valueReferences` must point to `nValueReferences` elements (or be NULL when 0).
pub unsafe fn fmi3SetClock<M: FmuModel>(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _values: *const fmi3Clock,
) -> fmi3Status {
    absent::<M>(
        c,
        "fmi3SetClock",
        valueReferences,
        nValueReferences,
        Api::Set,
    )
}

// ---------------------------------------------------------------- FMU states

/// # Safety
/// `FMUState` must point to a writable fmi3FMUState (NULL or a state of this instance).
pub unsafe fn fmi3GetFMUState<M: FmuModel>(
    c: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    call::<M>(c, "fmi3GetFMUState", Some(Api::FmuState), |inst| {
        // SAFETY: a writable fmi3FMUState by the FMI contract (checked for NULL).
        let slot = unsafe { slice_out(FMUState, 1, "FMUState") }?;
        slot[0] = state_of(inst.get_fmu_state(handle(slot[0]))?);
        ok()
    })
}

/// # Safety
/// `c` must be NULL or a live instance of this FMU; `FMUState` is only compared, never read.
pub unsafe fn fmi3SetFMUState<M: FmuModel>(c: fmi3Instance, FMUState: fmi3FMUState) -> fmi3Status {
    call::<M>(c, "fmi3SetFMUState", Some(Api::FmuState), |inst| {
        inst.set_fmu_state(handle(FMUState))?;
        ok()
    })
}

/// # Safety
/// `FMUState` must be NULL or point to an fmi3FMUState.
pub unsafe fn fmi3FreeFMUState<M: FmuModel>(
    c: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    call::<M>(c, "fmi3FreeFMUState", Some(Api::FmuState), |inst| {
        if FMUState.is_null() {
            return ok();
        }
        // SAFETY: a writable fmi3FMUState by the FMI contract (checked for NULL).
        let slot = unsafe { slice_out(FMUState, 1, "FMUState") }?;
        inst.free_fmu_state(handle(slot[0]))?;
        slot[0] = std::ptr::null_mut();
        ok()
    })
}

/// # Safety
/// `size` must be writable; `FMUState` is only compared, never read.
pub unsafe fn fmi3SerializedFMUStateSize<M: FmuModel>(
    c: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    call::<M>(
        c,
        "fmi3SerializedFMUStateSize",
        Some(Api::FmuState),
        |inst| {
            // SAFETY: a writable size_t by the FMI contract (length 1).
            let out = unsafe { slice_out(size, 1, "size") }?;
            out[0] = inst
                .serialize_state(handle(FMUState), "fmi3SerializedFMUStateSize")?
                .len();
            ok()
        },
    )
}

/// # Safety
/// `serializedState` must hold `size` writable bytes; `FMUState` is only compared, never read.
pub unsafe fn fmi3SerializeFMUState<M: FmuModel>(
    c: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    call::<M>(c, "fmi3SerializeFMUState", Some(Api::FmuState), |inst| {
        let bytes = inst.serialize_state(handle(FMUState), "fmi3SerializeFMUState")?;
        if size < bytes.len() {
            return Err(err(format!(
                "fmi3SerializeFMUState: buffer of {size} bytes is smaller than the {} bytes needed",
                bytes.len()
            )));
        }
        // SAFETY: a writable buffer of `size` bytes by the FMI contract.
        let out = unsafe { slice_out(serializedState, bytes.len(), "serializedState") }?;
        out.copy_from_slice(&bytes);
        ok()
    })
}

/// # Safety
/// `serializedState` must hold `size` bytes; `FMUState` must be writable.
pub unsafe fn fmi3DeserializeFMUState<M: FmuModel>(
    c: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: usize,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    call::<M>(c, "fmi3DeserializeFMUState", Some(Api::FmuState), |inst| {
        // SAFETY: a buffer of `size` bytes by the FMI contract.
        let bytes = unsafe { slice_in(serializedState, size, "serializedState") }?;
        // SAFETY: a writable fmi3FMUState by the FMI contract (checked for NULL).
        let slot = unsafe { slice_out(FMUState, 1, "FMUState") }?;
        slot[0] = state_of(inst.deserialize_state(bytes, handle(slot[0]))?);
        ok()
    })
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
    call_cs::<M>(c, "fmi3DoStep", Some(Api::DoStep), |inst, cs| {
        // SAFETY: writable results by the FMI contract (checked for NULL).
        let (ev, term, early, last) = unsafe {
            (
                slice_out(eventHandlingNeeded, 1, "eventHandlingNeeded")?,
                slice_out(terminateSimulation, 1, "terminateSimulation")?,
                slice_out(earlyReturn, 1, "earlyReturn")?,
                slice_out(lastSuccessfulTime, 1, "lastSuccessfulTime")?,
            )
        };
        (ev[0], early[0]) = (0, 0);
        // with early return allowed the step ends at the first event, which the model has
        // handled; with event mode used it asks the importer to enter Event Mode there
        let result = inst.step(
            currentCommunicationPoint,
            communicationStepSize,
            cs.early_return_allowed,
        );
        last[0] = inst.last_successful_time();
        term[0] = matches!(&result, Err(e) if e.status >= Status::Error) as u8;
        let stopped = result?.is_some();
        early[0] = stopped as u8;
        ev[0] = (stopped && cs.event_mode_used) as u8;
        ok()
    })
}

/// # Safety
/// `c` must be NULL or a live instance of this FMU.
pub unsafe fn fmi3EnterStepMode<M: FmuModel>(c: fmi3Instance) -> fmi3Status {
    call::<M>(c, "fmi3EnterStepMode", None, |inst| {
        co_simulation_in(inst, "fmi3EnterStepMode", MachineState::EventMode)?;
        inst.state = MachineState::StepComplete;
        ok()
    })
}

/// Co-Simulation event mode's functions: a Co-Simulation instance in state `want`.
fn co_simulation_in<M: FmuModel>(
    inst: &Instance<M>,
    function: &str,
    want: MachineState,
) -> Result<(), CallError> {
    if inst.kind != FmuKind::CoSimulation {
        return Err(err(format!(
            "{function}: only a Co-Simulation instance has a step mode"
        )));
    }
    if inst.state != want {
        return Err(err(format!(
            "{function}: illegal call sequence: not allowed in state `{}` (only in `{}`)",
            inst.state.name(),
            want.name()
        )));
    }
    Ok(())
}

/// # Safety
/// Any arguments: output derivatives are not offered.
pub unsafe fn fmi3GetOutputDerivatives<M: FmuModel>(
    c: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _orders: *const fmi3Int32,
    _values: *mut fmi3Float64,
    _nValues: usize,
) -> fmi3Status {
    unsupported::<M>(
        c,
        "fmi3GetOutputDerivatives",
        "output derivatives are not offered (maxOutputDerivativeOrder = 0)",
    )
}

// ---------------------------------------------------------------- Model Exchange

/// # Safety
/// `c` must be NULL or a live instance of this FMU.
pub unsafe fn fmi3EnterEventMode<M: FmuModel>(c: fmi3Instance) -> fmi3Status {
    call_cs::<M>(c, "fmi3EnterEventMode", None, |inst, cs| {
        if inst.kind == FmuKind::CoSimulation {
            if !cs.event_mode_used {
                return Err(err(
                    "fmi3EnterEventMode: the importer instantiated this FMU with eventModeUsed = false",
                ));
            }
            co_simulation_in(inst, "fmi3EnterEventMode", MachineState::StepComplete)?;
            inst.state = MachineState::EventMode;
            return ok();
        }
        inst.check(Api::EnterEventMode, "fmi3EnterEventMode")?;
        inst.enter_event_mode().map(|_| Status::Ok)
    })
}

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
    call::<M>(c, "fmi3UpdateDiscreteStates", None, |inst| {
        // SAFETY: writable results by the FMI contract (checked for NULL).
        let (need, term, nominals, values, defined, next) = unsafe {
            (
                slice_out(discreteStatesNeedUpdate, 1, "discreteStatesNeedUpdate")?,
                slice_out(terminateSimulation, 1, "terminateSimulation")?,
                slice_out(
                    nominalsOfContinuousStatesChanged,
                    1,
                    "nominalsOfContinuousStatesChanged",
                )?,
                slice_out(
                    valuesOfContinuousStatesChanged,
                    1,
                    "valuesOfContinuousStatesChanged",
                )?,
                slice_out(nextEventTimeDefined, 1, "nextEventTimeDefined")?,
                slice_out(nextEventTime, 1, "nextEventTime")?,
            )
        };
        // whatever fails below, the importer reads that the simulation must end
        (
            need[0],
            term[0],
            nominals[0],
            values[0],
            defined[0],
            next[0],
        ) = (0, 1, 0, 0, 0, 0.0);
        if inst.kind == FmuKind::CoSimulation {
            co_simulation_in(inst, "fmi3UpdateDiscreteStates", MachineState::EventMode)?;
            inst.serve_step_event()?;
            term[0] = 0;
            return ok();
        }
        inst.check(Api::NewDiscreteStates, "fmi3UpdateDiscreteStates")?;
        let info = inst.new_discrete_states()?;
        need[0] = info.new_discrete_states_needed as u8;
        term[0] = info.terminate_simulation as u8;
        nominals[0] = info.nominals_changed as u8;
        values[0] = info.values_changed as u8;
        defined[0] = info.next_event_time.is_some() as u8;
        next[0] = info.next_event_time.unwrap_or(0.0);
        ok()
    })
}

/// # Safety
/// `c` must be NULL or a live instance of this FMU.
pub unsafe fn fmi3EnterContinuousTimeMode<M: FmuModel>(c: fmi3Instance) -> fmi3Status {
    call::<M>(
        c,
        "fmi3EnterContinuousTimeMode",
        Some(Api::EnterContinuousTimeMode),
        |inst| inst.enter_continuous_time_mode().map(|_| Status::Ok),
    )
}

/// # Safety
/// `enterEventMode` and `terminateSimulation` must be writable.
pub unsafe fn fmi3CompletedIntegratorStep<M: FmuModel>(
    c: fmi3Instance,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    enterEventMode: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
) -> fmi3Status {
    call::<M>(
        c,
        "fmi3CompletedIntegratorStep",
        Some(Api::CompletedIntegratorStep),
        |inst| {
            // SAFETY: writable results by the FMI contract (checked for NULL).
            let (ev, term) = unsafe {
                (
                    slice_out(enterEventMode, 1, "enterEventMode")?,
                    slice_out(terminateSimulation, 1, "terminateSimulation")?,
                )
            };
            (ev[0], term[0]) = (0, 1);
            let (e, t) = inst.completed_integrator_step()?;
            (ev[0], term[0]) = (e as u8, t as u8);
            ok()
        },
    )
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
    call::<M>(
        c,
        "fmi3SetContinuousStates",
        Some(Api::SetContinuousStates),
        |inst| {
            // SAFETY: an array of nContinuousStates elements by the FMI contract.
            let x = unsafe { slice_in(continuousStates, nContinuousStates, "continuousStates") }?;
            inst.set_continuous_states(x).map(|_| Status::Ok)
        },
    )
}

/// The Model Exchange getters of one array, by the engine function that fills it.
macro_rules! state_arrays {
    ($($name:ident $what:literal $api:ident $method:ident;)*) => {$(
        /// # Safety
        /// The array must point to the given number of writable elements.
        pub unsafe fn $name<M: FmuModel>(c: fmi3Instance, values: *mut fmi3Float64, n: usize) -> fmi3Status {
            call::<M>(c, stringify!($name), Some(Api::$api), |inst| {
                // SAFETY: an array of n writable elements by the FMI contract.
                let out = unsafe { slice_out(values, n, $what) }?;
                inst.$method(out).map(|_| Status::Ok)
            })
        }
    )*};
}

state_arrays! {
    fmi3GetContinuousStateDerivatives "derivatives" GetDerivatives get_derivatives;
    fmi3GetEventIndicators "eventIndicators" GetDerivatives get_event_indicators;
    fmi3GetContinuousStates "continuousStates" GetDerivatives get_continuous_states;
    fmi3GetNominalsOfContinuousStates "nominals" GetNominals get_nominals;
}

/// # Safety
/// `nEventIndicators` must be writable.
pub unsafe fn fmi3GetNumberOfEventIndicators<M: FmuModel>(
    c: fmi3Instance,
    nEventIndicators: *mut usize,
) -> fmi3Status {
    call::<M>(c, "fmi3GetNumberOfEventIndicators", None, |_| {
        // SAFETY: a writable size_t by the FMI contract (checked for NULL).
        let out = unsafe { slice_out(nEventIndicators, 1, "nEventIndicators") }?;
        out[0] = if M::MODEL_EXCHANGE {
            M::EVENT_INDICATORS
        } else {
            0
        };
        ok()
    })
}

/// # Safety
/// `nContinuousStates` must be writable.
pub unsafe fn fmi3GetNumberOfContinuousStates<M: FmuModel>(
    c: fmi3Instance,
    nContinuousStates: *mut usize,
) -> fmi3Status {
    call::<M>(c, "fmi3GetNumberOfContinuousStates", None, |_| {
        // SAFETY: a writable size_t by the FMI contract (checked for NULL).
        let out = unsafe { slice_out(nContinuousStates, 1, "nContinuousStates") }?;
        out[0] = if M::MODEL_EXCHANGE { M::STATES } else { 0 };
        ok()
    })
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

/// Export the FMI 3.0 functions of `$model` from this cdylib.
#[macro_export]
macro_rules! export_fmi3 {
    ($model:path) => {
        $crate::__fmi3_functions!(__fmi3_shims($model));
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_shims {
    (($model:path) $(fn $name:ident($($arg:ident: $ty:ty),*) $(-> $ret:ty)?;)*) => {
        #[doc(hidden)]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        mod __fmi3_exports {
            use $crate::fmi3::ffi::*;
            #[allow(unused_imports)]
            use std::ffi::c_char;
            $(
                /// # Safety
                /// The FMI 3.0 contract of this function.
                #[no_mangle]
                pub unsafe extern "C" fn $name($($arg: $ty),*) $(-> $ret)? {
                    // SAFETY: the importer's arguments are passed on unchanged, under the same
                    // FMI 3.0 contract that the generic shim documents and checks.
                    unsafe { $crate::fmi3::ffi::$name::<$model>($($arg),*) }
                }
            )*
        }
    };
}

/// Every FMI 3.0 function, once: the exported symbols come from this list.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_functions {
    ($then:ident $args:tt) => {
        $crate::$then! { $args
            fn fmi3GetVersion() -> *const c_char;
            fn fmi3SetDebugLogging(c: fmi3Instance, loggingOn: fmi3Boolean, nCategories: usize, categories: *const fmi3String) -> fmi3Status;
            fn fmi3InstantiateModelExchange(instanceName: fmi3String, instantiationToken: fmi3String, resourcePath: fmi3String, visible: fmi3Boolean, loggingOn: fmi3Boolean, instanceEnvironment: fmi3InstanceEnvironment, logMessage: fmi3LogMessageCallback) -> fmi3Instance;
            fn fmi3InstantiateCoSimulation(instanceName: fmi3String, instantiationToken: fmi3String, resourcePath: fmi3String, visible: fmi3Boolean, loggingOn: fmi3Boolean, eventModeUsed: fmi3Boolean, earlyReturnAllowed: fmi3Boolean, requiredIntermediateVariables: *const fmi3ValueReference, nRequiredIntermediateVariables: usize, instanceEnvironment: fmi3InstanceEnvironment, logMessage: fmi3LogMessageCallback, intermediateUpdate: fmi3IntermediateUpdateCallback) -> fmi3Instance;
            fn fmi3InstantiateScheduledExecution(instanceName: fmi3String, instantiationToken: fmi3String, resourcePath: fmi3String, visible: fmi3Boolean, loggingOn: fmi3Boolean, instanceEnvironment: fmi3InstanceEnvironment, logMessage: fmi3LogMessageCallback, clockUpdate: fmi3ClockUpdateCallback, lockPreemption: fmi3LockPreemptionCallback, unlockPreemption: fmi3UnlockPreemptionCallback) -> fmi3Instance;
            fn fmi3FreeInstance(c: fmi3Instance);
            fn fmi3EnterInitializationMode(c: fmi3Instance, toleranceDefined: fmi3Boolean, tolerance: fmi3Float64, startTime: fmi3Float64, stopTimeDefined: fmi3Boolean, stopTime: fmi3Float64) -> fmi3Status;
            fn fmi3ExitInitializationMode(c: fmi3Instance) -> fmi3Status;
            fn fmi3EnterEventMode(c: fmi3Instance) -> fmi3Status;
            fn fmi3Terminate(c: fmi3Instance) -> fmi3Status;
            fn fmi3Reset(c: fmi3Instance) -> fmi3Status;
            fn fmi3GetFloat32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Float32, n: usize) -> fmi3Status;
            fn fmi3GetFloat64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Float64, n: usize) -> fmi3Status;
            fn fmi3GetInt8(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Int8, n: usize) -> fmi3Status;
            fn fmi3GetUInt8(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3UInt8, n: usize) -> fmi3Status;
            fn fmi3GetInt16(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Int16, n: usize) -> fmi3Status;
            fn fmi3GetUInt16(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3UInt16, n: usize) -> fmi3Status;
            fn fmi3GetInt32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Int32, n: usize) -> fmi3Status;
            fn fmi3GetUInt32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3UInt32, n: usize) -> fmi3Status;
            fn fmi3GetInt64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Int64, n: usize) -> fmi3Status;
            fn fmi3GetUInt64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3UInt64, n: usize) -> fmi3Status;
            fn fmi3GetBoolean(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Boolean, n: usize) -> fmi3Status;
            fn fmi3GetString(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3String, n: usize) -> fmi3Status;
            fn fmi3GetBinary(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, sizes: *mut usize, values: *mut fmi3Binary, n: usize) -> fmi3Status;
            fn fmi3GetClock(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Clock) -> fmi3Status;
            fn fmi3SetFloat32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Float32, n: usize) -> fmi3Status;
            fn fmi3SetFloat64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Float64, n: usize) -> fmi3Status;
            fn fmi3SetInt8(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Int8, n: usize) -> fmi3Status;
            fn fmi3SetUInt8(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3UInt8, n: usize) -> fmi3Status;
            fn fmi3SetInt16(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Int16, n: usize) -> fmi3Status;
            fn fmi3SetUInt16(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3UInt16, n: usize) -> fmi3Status;
            fn fmi3SetInt32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Int32, n: usize) -> fmi3Status;
            fn fmi3SetUInt32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3UInt32, n: usize) -> fmi3Status;
            fn fmi3SetInt64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Int64, n: usize) -> fmi3Status;
            fn fmi3SetUInt64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3UInt64, n: usize) -> fmi3Status;
            fn fmi3SetBoolean(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Boolean, n: usize) -> fmi3Status;
            fn fmi3SetString(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3String, n: usize) -> fmi3Status;
            fn fmi3SetBinary(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, sizes: *const usize, values: *const fmi3Binary, n: usize) -> fmi3Status;
            fn fmi3SetClock(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Clock) -> fmi3Status;
            fn fmi3GetNumberOfVariableDependencies(c: fmi3Instance, vr: fmi3ValueReference, n: *mut usize) -> fmi3Status;
            fn fmi3GetVariableDependencies(c: fmi3Instance, dependent: fmi3ValueReference, a: *mut usize, b: *mut fmi3ValueReference, e: *mut usize, k: *mut fmi3DependencyKind, n: usize) -> fmi3Status;
            fn fmi3GetFMUState(c: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status;
            fn fmi3SetFMUState(c: fmi3Instance, FMUState: fmi3FMUState) -> fmi3Status;
            fn fmi3FreeFMUState(c: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status;
            fn fmi3SerializedFMUStateSize(c: fmi3Instance, FMUState: fmi3FMUState, size: *mut usize) -> fmi3Status;
            fn fmi3SerializeFMUState(c: fmi3Instance, FMUState: fmi3FMUState, serializedState: *mut fmi3Byte, size: usize) -> fmi3Status;
            fn fmi3DeserializeFMUState(c: fmi3Instance, serializedState: *const fmi3Byte, size: usize, FMUState: *mut fmi3FMUState) -> fmi3Status;
            fn fmi3GetDirectionalDerivative(c: fmi3Instance, u: *const fmi3ValueReference, nu: usize, k: *const fmi3ValueReference, nk: usize, s: *const fmi3Float64, ns: usize, o: *mut fmi3Float64, no: usize) -> fmi3Status;
            fn fmi3GetAdjointDerivative(c: fmi3Instance, u: *const fmi3ValueReference, nu: usize, k: *const fmi3ValueReference, nk: usize, s: *const fmi3Float64, ns: usize, o: *mut fmi3Float64, no: usize) -> fmi3Status;
            fn fmi3EnterConfigurationMode(c: fmi3Instance) -> fmi3Status;
            fn fmi3ExitConfigurationMode(c: fmi3Instance) -> fmi3Status;
            fn fmi3GetIntervalDecimal(c: fmi3Instance, v: *const fmi3ValueReference, n: usize, i: *mut fmi3Float64, q: *mut fmi3IntervalQualifier) -> fmi3Status;
            fn fmi3GetIntervalFraction(c: fmi3Instance, v: *const fmi3ValueReference, n: usize, cs: *mut fmi3UInt64, r: *mut fmi3UInt64, q: *mut fmi3IntervalQualifier) -> fmi3Status;
            fn fmi3GetShiftDecimal(c: fmi3Instance, v: *const fmi3ValueReference, n: usize, s: *mut fmi3Float64) -> fmi3Status;
            fn fmi3GetShiftFraction(c: fmi3Instance, v: *const fmi3ValueReference, n: usize, cs: *mut fmi3UInt64, r: *mut fmi3UInt64) -> fmi3Status;
            fn fmi3SetIntervalDecimal(c: fmi3Instance, v: *const fmi3ValueReference, n: usize, i: *const fmi3Float64) -> fmi3Status;
            fn fmi3SetIntervalFraction(c: fmi3Instance, v: *const fmi3ValueReference, n: usize, cs: *const fmi3UInt64, r: *const fmi3UInt64) -> fmi3Status;
            fn fmi3SetShiftDecimal(c: fmi3Instance, v: *const fmi3ValueReference, n: usize, s: *const fmi3Float64) -> fmi3Status;
            fn fmi3SetShiftFraction(c: fmi3Instance, v: *const fmi3ValueReference, n: usize, cs: *const fmi3UInt64, r: *const fmi3UInt64) -> fmi3Status;
            fn fmi3EvaluateDiscreteStates(c: fmi3Instance) -> fmi3Status;
            fn fmi3UpdateDiscreteStates(c: fmi3Instance, discreteStatesNeedUpdate: *mut fmi3Boolean, terminateSimulation: *mut fmi3Boolean, nominalsOfContinuousStatesChanged: *mut fmi3Boolean, valuesOfContinuousStatesChanged: *mut fmi3Boolean, nextEventTimeDefined: *mut fmi3Boolean, nextEventTime: *mut fmi3Float64) -> fmi3Status;
            fn fmi3EnterContinuousTimeMode(c: fmi3Instance) -> fmi3Status;
            fn fmi3CompletedIntegratorStep(c: fmi3Instance, noSetFMUStatePriorToCurrentPoint: fmi3Boolean, enterEventMode: *mut fmi3Boolean, terminateSimulation: *mut fmi3Boolean) -> fmi3Status;
            fn fmi3SetTime(c: fmi3Instance, time: fmi3Float64) -> fmi3Status;
            fn fmi3SetContinuousStates(c: fmi3Instance, x: *const fmi3Float64, n: usize) -> fmi3Status;
            fn fmi3GetContinuousStateDerivatives(c: fmi3Instance, dx: *mut fmi3Float64, n: usize) -> fmi3Status;
            fn fmi3GetEventIndicators(c: fmi3Instance, z: *mut fmi3Float64, n: usize) -> fmi3Status;
            fn fmi3GetContinuousStates(c: fmi3Instance, x: *mut fmi3Float64, n: usize) -> fmi3Status;
            fn fmi3GetNominalsOfContinuousStates(c: fmi3Instance, x: *mut fmi3Float64, n: usize) -> fmi3Status;
            fn fmi3GetNumberOfEventIndicators(c: fmi3Instance, n: *mut usize) -> fmi3Status;
            fn fmi3GetNumberOfContinuousStates(c: fmi3Instance, n: *mut usize) -> fmi3Status;
            fn fmi3EnterStepMode(c: fmi3Instance) -> fmi3Status;
            fn fmi3GetOutputDerivatives(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, orders: *const fmi3Int32, values: *mut fmi3Float64, n: usize) -> fmi3Status;
            fn fmi3DoStep(c: fmi3Instance, currentCommunicationPoint: fmi3Float64, communicationStepSize: fmi3Float64, noSetFMUStatePriorToCurrentPoint: fmi3Boolean, eventHandlingNeeded: *mut fmi3Boolean, terminateSimulation: *mut fmi3Boolean, earlyReturn: *mut fmi3Boolean, lastSuccessfulTime: *mut fmi3Float64) -> fmi3Status;
            fn fmi3ActivateModelPartition(c: fmi3Instance, clockReference: fmi3ValueReference, activationTime: fmi3Float64) -> fmi3Status;
        }
    };
}
