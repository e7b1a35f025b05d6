//! The exported FMI 2.0 C ABI: one generic shim per function over [`Instance`], and the
//! [`export_fmi2!`](crate::export_fmi2) macro that exports them for one model from one list of
//! signatures. This is the only module with `unsafe`. Every shim runs in the same order: null checks, length checks, slice
//! conversion, `catch_unwind`, the call-sequence check, the safe call, the status; log messages
//! are passed to the importer's variadic logger through a `"%s"` format.
#![allow(unsafe_code)]
#![allow(non_snake_case, non_camel_case_types, non_upper_case_globals)]
#![deny(unsafe_op_in_unsafe_fn, clippy::undocumented_unsafe_blocks)]

pub use super::abi::*;
use super::instance::{Api, CallError, EventInfo, FmuKind, Instance, Status};
use crate::fmu::FmuModel;
use std::ffi::{c_char, c_int, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

const COMPONENT_MAGIC: u64 = 0x5352_464d_555f_4932; // "SRFMU_I2"
/// Largest array length accepted from an importer (guards against garbage lengths).
pub(crate) const MAX_LEN: usize = 1 << 24;

/// What `fmi2Component` points to.
struct Component<M: FmuModel> {
    magic: u64,
    inst: Instance<M>,
    logger: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    last_step: Status,
}

pub(crate) fn c_text(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).unwrap_or_default()
}

/// Call the importer's logger with `"%s"` so a `%` in the text is harmless.
fn send_log(
    logger: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    name: &str,
    status: Status,
    category: &str,
    text: &str,
) {
    let Some(log) = logger else { return };
    let (name, category, text) = (c_text(name), c_text(category), c_text(text));
    // SAFETY: the logger is the importer's function with the FMI 2.0 logger signature; every
    // pointer passed is a valid NUL-terminated string that outlives the call.
    unsafe {
        log(
            env,
            name.as_ptr(),
            status as c_int,
            category.as_ptr(),
            c"%s".as_ptr(),
            text.as_ptr(),
        )
    };
}

impl<M: FmuModel> Component<M> {
    fn flush_log(&mut self) {
        for m in std::mem::take(&mut self.inst.log) {
            send_log(
                self.logger,
                self.env,
                &self.inst.name,
                m.status,
                m.category,
                &m.text,
            );
        }
    }
}

pub(crate) fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// The common shim: validate the component, check the call sequence, run `body` with panics
/// caught, log failures and return the status.
fn call<M: FmuModel>(
    c: fmi2Component,
    function: &'static str,
    api: Api,
    body: impl FnOnce(&mut Instance<M>) -> Result<Status, CallError>,
) -> fmi2Status {
    if c.is_null() {
        return fmi2Error;
    }
    // SAFETY: a non-null fmi2Component is, by the FMI contract, a pointer this library returned
    // from fmi2Instantiate and has not freed; the magic number catches the common misuse.
    let comp = unsafe { &mut *(c as *mut Component<M>) };
    if comp.magic != COMPONENT_MAGIC {
        return fmi2Error;
    }
    let result = catch_unwind(AssertUnwindSafe(|| {
        comp.inst.check(api, function)?;
        body(&mut comp.inst)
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
    if api == Api::DoStep {
        comp.last_step = status;
    }
    comp.flush_log();
    status as fmi2Status
}

pub(crate) fn err(text: impl Into<String>) -> CallError {
    CallError {
        status: Status::Error,
        text: text.into(),
    }
}

/// Borrow an importer array: NULL is allowed only for length 0.
///
/// # Safety
/// A non-null `ptr` must point to `n` valid elements.
pub(crate) unsafe fn slice_in<'a, T>(
    ptr: *const T,
    n: usize,
    what: &str,
) -> Result<&'a [T], CallError> {
    if n == 0 {
        return Ok(&[]);
    }
    if ptr.is_null() {
        return Err(err(format!("{what} is NULL but its length is {n}")));
    }
    if n > MAX_LEN {
        return Err(err(format!("{what}: length {n} is implausible")));
    }
    // SAFETY: non-null and, by the caller's contract, valid for n elements.
    Ok(unsafe { std::slice::from_raw_parts(ptr, n) })
}

/// # Safety
/// A non-null `ptr` must point to `n` writable elements.
pub(crate) unsafe fn slice_out<'a, T>(
    ptr: *mut T,
    n: usize,
    what: &str,
) -> Result<&'a mut [T], CallError> {
    if n == 0 {
        return Ok(&mut []);
    }
    if ptr.is_null() {
        return Err(err(format!("{what} is NULL but its length is {n}")));
    }
    if n > MAX_LEN {
        return Err(err(format!("{what}: length {n} is implausible")));
    }
    // SAFETY: non-null and, by the caller's contract, valid and writable for n elements.
    Ok(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
}

/// # Safety
/// A non-null `s` must be a NUL-terminated string.
pub(crate) unsafe fn str_in<'a>(s: fmi2String, what: &str) -> Result<&'a str, String> {
    if s.is_null() {
        return Err(format!("{what} is NULL"));
    }
    // SAFETY: non-null and NUL-terminated by the caller's contract.
    unsafe { CStr::from_ptr(s) }
        .to_str()
        .map_err(|_| format!("{what} is not UTF-8"))
}

pub(crate) fn ok() -> Result<Status, CallError> {
    Ok(Status::Ok)
}

// ---------------------------------------------------------------- inquiry

/// # Safety
/// `c` must be NULL or a live component of this FMU (the FMI 2.0 contract).
pub unsafe fn fmi2GetTypesPlatform<M: FmuModel>() -> *const c_char {
    c"default".as_ptr()
}

/// # Safety
/// `c` must be NULL or a live component of this FMU (the FMI 2.0 contract).
pub unsafe fn fmi2GetVersion<M: FmuModel>() -> *const c_char {
    c"2.0".as_ptr()
}

// ---------------------------------------------------------------- life cycle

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
    let (logger, env) = unsafe { ((*functions).logger, (*functions).componentEnvironment) };
    let result = catch_unwind(AssertUnwindSafe(
        || -> Result<Instance<M>, (String, String)> {
            // SAFETY: NUL-terminated strings by the FMI contract, or NULL (checked).
            let name = unsafe { str_in(instanceName, "instanceName") }
                .map_err(|e| ("?".to_string(), e))?
                .to_string();
            let fail = |e: String| (name.clone(), format!("fmi2Instantiate: {e}"));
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
            Instance::new(&name, kind, guid, uri, loggingOn != 0).map_err(fail)
        },
    ));
    match result {
        Ok(Ok(inst)) => {
            let mut comp = Box::new(Component {
                magic: COMPONENT_MAGIC,
                inst,
                logger,
                env,
                last_step: Status::Ok,
            });
            comp.flush_log(); // a warning about the plate, if it has one
            Box::into_raw(comp) as fmi2Component
        }
        Ok(Err((name, msg))) => {
            send_log(logger, env, &name, Status::Error, "logStatusError", &msg);
            std::ptr::null_mut()
        }
        Err(p) => {
            send_log(
                logger,
                env,
                "?",
                Status::Fatal,
                "logStatusFatal",
                &format!("fmi2Instantiate: internal error: {}", panic_text(&*p)),
            );
            std::ptr::null_mut()
        }
    }
}

/// # Safety
/// `c` must be NULL or a component from fmi2Instantiate not yet freed.
pub unsafe fn fmi2FreeInstance<M: FmuModel>(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    // SAFETY: a live component from fmi2Instantiate (magic checked before taking ownership).
    let comp = unsafe { &mut *(c as *mut Component<M>) };
    if comp.magic != COMPONENT_MAGIC {
        return;
    }
    comp.magic = 0;
    // SAFETY: the pointer came from Box::into_raw in fmi2Instantiate and is freed once.
    let boxed = unsafe { Box::from_raw(c as *mut Component<M>) };
    let _ = catch_unwind(AssertUnwindSafe(move || drop(boxed)));
}

/// # Safety
/// `categories` must point to `nCategories` NUL-terminated strings (or be NULL when 0).
pub unsafe fn fmi2SetDebugLogging<M: FmuModel>(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    call::<M>(c, "fmi2SetDebugLogging", Api::SetDebugLogging, |inst| {
        // SAFETY: array of nCategories strings by the FMI contract.
        let cats = unsafe { slice_in(categories, nCategories, "categories") }?;
        let mut names = Vec::with_capacity(cats.len());
        for &s in cats {
            // SAFETY: each entry is a NUL-terminated string by the FMI contract.
            names.push(unsafe { str_in(s, "category") }.map_err(err)?);
        }
        inst.set_debug_logging(loggingOn != 0, &names)?;
        ok()
    })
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
    call::<M>(
        c,
        "fmi2EnterInitializationMode",
        Api::EnterInitializationMode,
        |inst| inst.enter_initialization_mode().map(|_| Status::Ok),
    )
}

/// # Safety
/// `c` must be NULL or a live component of this FMU (the FMI 2.0 contract).
pub unsafe fn fmi2ExitInitializationMode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    call::<M>(
        c,
        "fmi2ExitInitializationMode",
        Api::ExitInitializationMode,
        |inst| inst.exit_initialization_mode().map(|_| Status::Ok),
    )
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

/// # Safety
/// `vr` and `value` must point to `nvr` elements (or be NULL when 0).
pub unsafe fn fmi2GetReal<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    call::<M>(c, "fmi2GetReal", Api::Get, |inst| {
        // SAFETY: arrays of nvr elements by the FMI contract.
        let (vrs, out) = unsafe { (slice_in(vr, nvr, "vr")?, slice_out(value, nvr, "value")?) };
        inst.get_real(vrs, out)?;
        ok()
    })
}

/// # Safety
/// `vr` and `value` must point to `nvr` elements (or be NULL when 0).
pub unsafe fn fmi2GetInteger<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    call::<M>(c, "fmi2GetInteger", Api::Get, |inst| {
        // SAFETY: arrays of nvr elements by the FMI contract.
        let (vrs, out) = unsafe { (slice_in(vr, nvr, "vr")?, slice_out(value, nvr, "value")?) };
        inst.get_integer(vrs, out)?;
        ok()
    })
}

/// # Safety
/// `vr` and `value` must point to `nvr` elements (or be NULL when 0).
pub unsafe fn fmi2GetBoolean<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    call::<M>(c, "fmi2GetBoolean", Api::Get, |inst| {
        // SAFETY: arrays of nvr elements by the FMI contract.
        let (vrs, out) = unsafe { (slice_in(vr, nvr, "vr")?, slice_out(value, nvr, "value")?) };
        let mut tmp = vec![false; vrs.len()];
        inst.get_boolean(vrs, &mut tmp)?;
        for (o, b) in out.iter_mut().zip(tmp) {
            *o = b as fmi2Boolean;
        }
        ok()
    })
}

/// # Safety
/// `vr` and `value` must point to `nvr` elements (or be NULL when 0).
pub unsafe fn fmi2GetString<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    call::<M>(c, "fmi2GetString", Api::Get, |inst| {
        // SAFETY: arrays of nvr elements by the FMI contract.
        let (vrs, out) = unsafe { (slice_in(vr, nvr, "vr")?, slice_out(value, nvr, "value")?) };
        inst.get_string(vrs)?;
        for (o, s) in out.iter_mut().zip(inst.strings.iter()) {
            *o = s.as_ptr();
        }
        ok()
    })
}

/// # Safety
/// `vr` and `value` must point to `nvr` elements (or be NULL when 0).
pub unsafe fn fmi2SetReal<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    call::<M>(c, "fmi2SetReal", Api::Set, |inst| {
        // SAFETY: arrays of nvr elements by the FMI contract.
        let (vrs, vals) = unsafe { (slice_in(vr, nvr, "vr")?, slice_in(value, nvr, "value")?) };
        inst.set_real(vrs, vals)?;
        ok()
    })
}

/// # Safety
/// `vr` and `value` must point to `nvr` elements (or be NULL when 0).
pub unsafe fn fmi2SetInteger<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    call::<M>(c, "fmi2SetInteger", Api::Set, |inst| {
        // SAFETY: arrays of nvr elements by the FMI contract.
        let (vrs, vals) = unsafe { (slice_in(vr, nvr, "vr")?, slice_in(value, nvr, "value")?) };
        inst.set_integer(vrs, vals)?;
        ok()
    })
}

/// # Safety
/// `vr` and `value` must point to `nvr` elements (or be NULL when 0).
pub unsafe fn fmi2SetBoolean<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    call::<M>(c, "fmi2SetBoolean", Api::Set, |inst| {
        // SAFETY: arrays of nvr elements by the FMI contract.
        let (vrs, vals) = unsafe { (slice_in(vr, nvr, "vr")?, slice_in(value, nvr, "value")?) };
        let bools: Vec<bool> = vals.iter().map(|v| *v != 0).collect();
        inst.set_boolean(vrs, &bools)?;
        ok()
    })
}

/// # Safety
/// `vr` and `value` must point to `nvr` elements (or be NULL when 0), each string NUL-terminated.
pub unsafe fn fmi2SetString<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    call::<M>(c, "fmi2SetString", Api::Set, |inst| {
        // SAFETY: arrays of nvr elements by the FMI contract.
        let (vrs, vals) = unsafe { (slice_in(vr, nvr, "vr")?, slice_in(value, nvr, "value")?) };
        let mut strs = Vec::with_capacity(vals.len());
        for &s in vals {
            // SAFETY: NUL-terminated strings by the FMI contract, or NULL (checked).
            strs.push(unsafe { str_in(s, "fmi2SetString value") }.map_err(err)?);
        }
        inst.set_string(vrs, &strs)?;
        ok()
    })
}

// ---------------------------------------------------------------- FMU state

/// The handle an `fmi2FMUstate` carries (the instance keeps the state itself).
pub(crate) fn handle(s: fmi2FMUstate) -> u64 {
    s as usize as u64
}

pub(crate) fn state_of(h: u64) -> fmi2FMUstate {
    h as usize as fmi2FMUstate
}

/// # Safety
/// `FMUstate` must point to a writable fmi2FMUstate (NULL or a state of this instance).
pub unsafe fn fmi2GetFMUstate<M: FmuModel>(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    call::<M>(c, "fmi2GetFMUstate", Api::FmuState, |inst| {
        // SAFETY: a writable fmi2FMUstate by the FMI contract (checked for NULL).
        let slot = unsafe { slice_out(FMUstate, 1, "FMUstate") }?;
        slot[0] = state_of(inst.get_fmu_state(handle(slot[0]))?);
        ok()
    })
}

/// # Safety
/// `c` must be NULL or a live component of this FMU; `FMUstate` is only compared, never read.
pub unsafe fn fmi2SetFMUstate<M: FmuModel>(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    call::<M>(c, "fmi2SetFMUstate", Api::FmuState, |inst| {
        inst.set_fmu_state(handle(FMUstate))?;
        ok()
    })
}

/// # Safety
/// `FMUstate` must be NULL or point to an fmi2FMUstate.
pub unsafe fn fmi2FreeFMUstate<M: FmuModel>(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    call::<M>(c, "fmi2FreeFMUstate", Api::FmuState, |inst| {
        if FMUstate.is_null() {
            return ok();
        }
        // SAFETY: a writable fmi2FMUstate by the FMI contract (checked for NULL).
        let slot = unsafe { slice_out(FMUstate, 1, "FMUstate") }?;
        inst.free_fmu_state(handle(slot[0]))?;
        slot[0] = std::ptr::null_mut();
        ok()
    })
}

/// # Safety
/// `size` must be writable; `FMUstate` is only compared, never read.
pub unsafe fn fmi2SerializedFMUstateSize<M: FmuModel>(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    call::<M>(c, "fmi2SerializedFMUstateSize", Api::FmuState, |inst| {
        // SAFETY: a writable size_t by the FMI contract (length 1).
        let out = unsafe { slice_out(size, 1, "size") }?;
        out[0] = inst
            .serialize_state(handle(FMUstate), "fmi2SerializedFMUstateSize")?
            .len();
        ok()
    })
}

/// # Safety
/// `serializedState` must hold `size` writable bytes; `FMUstate` is only compared, never read.
pub unsafe fn fmi2SerializeFMUstate<M: FmuModel>(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    call::<M>(c, "fmi2SerializeFMUstate", Api::FmuState, |inst| {
        let bytes = inst.serialize_state(handle(FMUstate), "fmi2SerializeFMUstate")?;
        if size < bytes.len() {
            return Err(err(format!(
                "fmi2SerializeFMUstate: buffer of {size} bytes is smaller than the {} bytes needed",
                bytes.len()
            )));
        }
        // SAFETY: a writable buffer of `size` bytes by the FMI contract.
        let out = unsafe { slice_out(serializedState as *mut u8, bytes.len(), "serializedState") }?;
        out.copy_from_slice(&bytes);
        ok()
    })
}

/// # Safety
/// `serializedState` must hold `size` bytes; `FMUstate` must be writable.
pub unsafe fn fmi2DeSerializeFMUstate<M: FmuModel>(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    call::<M>(c, "fmi2DeSerializeFMUstate", Api::FmuState, |inst| {
        // SAFETY: a buffer of `size` bytes by the FMI contract.
        let bytes = unsafe { slice_in(serializedState as *const u8, size, "serializedState") }?;
        // SAFETY: a writable fmi2FMUstate by the FMI contract (checked for NULL).
        let slot = unsafe { slice_out(FMUstate, 1, "FMUstate") }?;
        slot[0] = state_of(inst.deserialize_state(bytes, handle(slot[0]))?);
        ok()
    })
}

/// # Safety
/// `c` must be NULL or a live component of this FMU (the FMI 2.0 contract).
pub unsafe fn fmi2GetDirectionalDerivative<M: FmuModel>(
    c: fmi2Component,
    _vUnknown_ref: *const fmi2ValueReference,
    _nUnknown: usize,
    _vKnown_ref: *const fmi2ValueReference,
    _nKnown: usize,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    call::<M>(
        c,
        "fmi2GetDirectionalDerivative",
        Api::DirectionalDerivative,
        |_| {
            Err(err("fmi2GetDirectionalDerivative: not provided (providesDirectionalDerivative = false)"))
        },
    )
}

// ---------------------------------------------------------------- Co-Simulation

/// # Safety
/// `c` must be NULL or a live component of this FMU (the FMI 2.0 contract).
pub unsafe fn fmi2SetRealInputDerivatives<M: FmuModel>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    call::<M>(
        c,
        "fmi2SetRealInputDerivatives",
        Api::InputDerivatives,
        |_| {
            Err(err("fmi2SetRealInputDerivatives: inputs are held constant over a step (canInterpolateInputs = false)"))
        },
    )
}

/// # Safety
/// `c` must be NULL or a live component of this FMU (the FMI 2.0 contract).
pub unsafe fn fmi2GetRealOutputDerivatives<M: FmuModel>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    call::<M>(
        c,
        "fmi2GetRealOutputDerivatives",
        Api::OutputDerivatives,
        |_| {
            Err(err(
                "fmi2GetRealOutputDerivatives: not provided (maxOutputDerivativeOrder = 0)",
            ))
        },
    )
}

/// # Safety
/// `c` must be NULL or a live component of this FMU (the FMI 2.0 contract).
pub unsafe fn fmi2DoStep<M: FmuModel>(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    call::<M>(c, "fmi2DoStep", Api::DoStep, |inst| {
        inst.do_step(currentCommunicationPoint, communicationStepSize)?;
        ok()
    })
}

/// # Safety
/// `c` must be NULL or a live component of this FMU (the FMI 2.0 contract).
pub unsafe fn fmi2CancelStep<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    call::<M>(c, "fmi2CancelStep", Api::CancelStep, |_| {
        Err(err(
            "fmi2CancelStep: no step is pending (fmi2DoStep is synchronous)",
        ))
    })
}

/// # Safety
/// `value` must be writable.
pub unsafe fn fmi2GetStatus<M: FmuModel>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    let last = if c.is_null() {
        Status::Ok
    } else {
        // SAFETY: a live component (validated again inside `call`).
        let comp = unsafe { &*(c as *const Component<M>) };
        if comp.magic == COMPONENT_MAGIC {
            comp.last_step
        } else {
            Status::Ok
        }
    };
    call::<M>(c, "fmi2GetStatus", Api::GetStatus, |_| {
        // SAFETY: a writable fmi2Status by the FMI contract.
        let out = unsafe { slice_out(value, 1, "value") }?;
        match s {
            fmi2DoStepStatus => {
                out[0] = last as fmi2Status;
                ok()
            }
            _ => Err(err(format!(
                "fmi2GetStatus: status kind {s} has no fmi2Status value"
            ))),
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
        // SAFETY: a writable fmi2Real by the FMI contract.
        let out = unsafe { slice_out(value, 1, "value") }?;
        match s {
            fmi2LastSuccessfulTime => {
                out[0] = inst.last_successful_time();
                ok()
            }
            _ => Err(err(format!(
                "fmi2GetRealStatus: status kind {s} has no Real value"
            ))),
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
        Err(err(format!(
            "fmi2GetIntegerStatus: status kind {s} has no Integer value"
        )))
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
        // SAFETY: a writable fmi2Boolean by the FMI contract.
        let out = unsafe { slice_out(value, 1, "value") }?;
        match s {
            fmi2Terminated => {
                out[0] = 0; // the slave never asks to end the simulation
                ok()
            }
            _ => Err(err(format!(
                "fmi2GetBooleanStatus: status kind {s} has no Boolean value"
            ))),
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
            "fmi2GetStringStatus: status kind {s}: no asynchronous step is pending"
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

/// # Safety
/// `fmi2eventInfo` must point to a writable fmi2EventInfo.
pub unsafe fn fmi2NewDiscreteStates<M: FmuModel>(
    c: fmi2Component,
    fmi2eventInfo: *mut fmi2EventInfo,
) -> fmi2Status {
    let info = |i: EventInfo| fmi2EventInfo {
        newDiscreteStatesNeeded: i.new_discrete_states_needed as fmi2Boolean,
        terminateSimulation: i.terminate_simulation as fmi2Boolean,
        nominalsOfContinuousStatesChanged: i.nominals_changed as fmi2Boolean,
        valuesOfContinuousStatesChanged: i.values_changed as fmi2Boolean,
        nextEventTimeDefined: i.next_event_time.is_some() as fmi2Boolean,
        nextEventTime: i.next_event_time.unwrap_or(0.0),
    };
    // SAFETY: a writable fmi2EventInfo by the FMI contract (checked for NULL).
    let out = match unsafe { slice_out(fmi2eventInfo, 1, "fmi2eventInfo") } {
        Ok(o) => o,
        Err(_) => {
            return call::<M>(c, "fmi2NewDiscreteStates", Api::NewDiscreteStates, |_| {
                Err(err("fmi2NewDiscreteStates: fmi2eventInfo is NULL"))
            })
        }
    };
    // whatever fails below, the importer reads that the simulation must end
    out[0] = info(EventInfo {
        terminate_simulation: true,
        ..EventInfo::default()
    });
    call::<M>(c, "fmi2NewDiscreteStates", Api::NewDiscreteStates, |inst| {
        out[0] = info(inst.new_discrete_states()?);
        ok()
    })
}

/// # Safety
/// `c` must be NULL or a live component of this FMU (the FMI 2.0 contract).
pub unsafe fn fmi2EnterContinuousTimeMode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    call::<M>(
        c,
        "fmi2EnterContinuousTimeMode",
        Api::EnterContinuousTimeMode,
        |inst| inst.enter_continuous_time_mode().map(|_| Status::Ok),
    )
}

/// # Safety
/// `enterEventMode` and `terminateSimulation` must be writable.
pub unsafe fn fmi2CompletedIntegratorStep<M: FmuModel>(
    c: fmi2Component,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    enterEventMode: *mut fmi2Boolean,
    terminateSimulation: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: writable fmi2Booleans by the FMI contract (checked for NULL).
    let outs = unsafe {
        (
            slice_out(enterEventMode, 1, "enterEventMode"),
            slice_out(terminateSimulation, 1, "terminateSimulation"),
        )
    };
    let (ev, term) = match outs {
        (Ok(e), Ok(t)) => (e, t),
        _ => {
            return call::<M>(
                c,
                "fmi2CompletedIntegratorStep",
                Api::CompletedIntegratorStep,
                |_| {
                    Err(err("fmi2CompletedIntegratorStep: enterEventMode or terminateSimulation is NULL"))
                },
            )
        }
    };
    // whatever fails below, the importer reads that the simulation must end
    ev[0] = 0;
    term[0] = 1;
    call::<M>(
        c,
        "fmi2CompletedIntegratorStep",
        Api::CompletedIntegratorStep,
        |inst| {
            let (e, t) = inst.completed_integrator_step()?;
            ev[0] = e as fmi2Boolean;
            term[0] = t as fmi2Boolean;
            ok()
        },
    )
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

/// # Safety
/// `derivatives` must point to `nx` writable values.
pub unsafe fn fmi2GetDerivatives<M: FmuModel>(
    c: fmi2Component,
    derivatives: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    call::<M>(c, "fmi2GetDerivatives", Api::GetDerivatives, |inst| {
        // SAFETY: an array of nx writable values by the FMI contract.
        let out = unsafe { slice_out(derivatives, nx, "derivatives") }?;
        inst.get_derivatives(out).map(|_| Status::Ok)
    })
}

/// # Safety
/// `eventIndicators` must point to `ni` writable values.
pub unsafe fn fmi2GetEventIndicators<M: FmuModel>(
    c: fmi2Component,
    eventIndicators: *mut fmi2Real,
    ni: usize,
) -> fmi2Status {
    call::<M>(c, "fmi2GetEventIndicators", Api::GetDerivatives, |inst| {
        // SAFETY: an array of ni writable values by the FMI contract.
        let out = unsafe { slice_out(eventIndicators, ni, "eventIndicators") }?;
        inst.get_event_indicators(out).map(|_| Status::Ok)
    })
}

/// # Safety
/// `x` must point to `nx` writable values.
pub unsafe fn fmi2GetContinuousStates<M: FmuModel>(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    call::<M>(c, "fmi2GetContinuousStates", Api::GetDerivatives, |inst| {
        // SAFETY: an array of nx writable values by the FMI contract.
        let out = unsafe { slice_out(x, nx, "x") }?;
        inst.get_continuous_states(out).map(|_| Status::Ok)
    })
}

/// # Safety
/// `x_nominal` must point to `nx` writable values.
pub unsafe fn fmi2GetNominalsOfContinuousStates<M: FmuModel>(
    c: fmi2Component,
    x_nominal: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    call::<M>(
        c,
        "fmi2GetNominalsOfContinuousStates",
        Api::GetNominals,
        |inst| {
            // SAFETY: an array of nx writable values by the FMI contract.
            let out = unsafe { slice_out(x_nominal, nx, "x_nominal") }?;
            inst.get_nominals(out).map(|_| Status::Ok)
        },
    )
}

// ---------------------------------------------------------------- export

/// Every function of the FMI 2.0 ABI, once: name, parameters and return type. The export macro
/// turns the list into the `#[no_mangle]` shims; the same list, as source text, gives cbindgen
/// the prototypes of the C header ([`EXPORTED_FUNCTIONS_SOURCE`]).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_functions {
    ($then:ident ($($pre:tt)*)) => {
        $crate::$then! { ($($pre)*)
            fn fmi2GetTypesPlatform() -> *const c_char;
            fn fmi2GetVersion() -> *const c_char;
            fn fmi2Instantiate(instanceName: fmi2String, fmuType: fmi2Type, fmuGUID: fmi2String, fmuResourceLocation: fmi2String, functions: *const fmi2CallbackFunctions, visible: fmi2Boolean, loggingOn: fmi2Boolean) -> fmi2Component;
            fn fmi2FreeInstance(c: fmi2Component);
            fn fmi2SetDebugLogging(c: fmi2Component, loggingOn: fmi2Boolean, nCategories: usize, categories: *const fmi2String) -> fmi2Status;
            fn fmi2SetupExperiment(c: fmi2Component, toleranceDefined: fmi2Boolean, tolerance: fmi2Real, startTime: fmi2Real, stopTimeDefined: fmi2Boolean, stopTime: fmi2Real) -> fmi2Status;
            fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status;
            fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status;
            fn fmi2Terminate(c: fmi2Component) -> fmi2Status;
            fn fmi2Reset(c: fmi2Component) -> fmi2Status;
            fn fmi2GetReal(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Real) -> fmi2Status;
            fn fmi2GetInteger(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Integer) -> fmi2Status;
            fn fmi2GetBoolean(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Boolean) -> fmi2Status;
            fn fmi2GetString(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2String) -> fmi2Status;
            fn fmi2SetReal(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Real) -> fmi2Status;
            fn fmi2SetInteger(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Integer) -> fmi2Status;
            fn fmi2SetBoolean(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Boolean) -> fmi2Status;
            fn fmi2SetString(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2String) -> fmi2Status;
            fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status;
            fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status;
            fn fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status;
            fn fmi2SerializedFMUstateSize(c: fmi2Component, FMUstate: fmi2FMUstate, size: *mut usize) -> fmi2Status;
            fn fmi2SerializeFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate, serializedState: *mut fmi2Byte, size: usize) -> fmi2Status;
            fn fmi2DeSerializeFMUstate(c: fmi2Component, serializedState: *const fmi2Byte, size: usize, FMUstate: *mut fmi2FMUstate) -> fmi2Status;
            fn fmi2GetDirectionalDerivative(c: fmi2Component, vUnknown_ref: *const fmi2ValueReference, nUnknown: usize, vKnown_ref: *const fmi2ValueReference, nKnown: usize, dvKnown: *const fmi2Real, dvUnknown: *mut fmi2Real) -> fmi2Status;
            fn fmi2SetRealInputDerivatives(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, order: *const fmi2Integer, value: *const fmi2Real) -> fmi2Status;
            fn fmi2GetRealOutputDerivatives(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, order: *const fmi2Integer, value: *mut fmi2Real) -> fmi2Status;
            fn fmi2DoStep(c: fmi2Component, currentCommunicationPoint: fmi2Real, communicationStepSize: fmi2Real, noSetFMUStatePriorToCurrentPoint: fmi2Boolean) -> fmi2Status;
            fn fmi2CancelStep(c: fmi2Component) -> fmi2Status;
            fn fmi2GetStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Status) -> fmi2Status;
            fn fmi2GetRealStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status;
            fn fmi2GetIntegerStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Integer) -> fmi2Status;
            fn fmi2GetBooleanStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Boolean) -> fmi2Status;
            fn fmi2GetStringStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2String) -> fmi2Status;
            fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status;
            fn fmi2NewDiscreteStates(c: fmi2Component, fmi2eventInfo: *mut fmi2EventInfo) -> fmi2Status;
            fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status;
            fn fmi2CompletedIntegratorStep(c: fmi2Component, noSetFMUStatePriorToCurrentPoint: fmi2Boolean, enterEventMode: *mut fmi2Boolean, terminateSimulation: *mut fmi2Boolean) -> fmi2Status;
            fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status;
            fn fmi2SetContinuousStates(c: fmi2Component, x: *const fmi2Real, nx: usize) -> fmi2Status;
            fn fmi2GetDerivatives(c: fmi2Component, derivatives: *mut fmi2Real, nx: usize) -> fmi2Status;
            fn fmi2GetEventIndicators(c: fmi2Component, eventIndicators: *mut fmi2Real, ni: usize) -> fmi2Status;
            fn fmi2GetContinuousStates(c: fmi2Component, x: *mut fmi2Real, nx: usize) -> fmi2Status;
            fn fmi2GetNominalsOfContinuousStates(c: fmi2Component, x_nominal: *mut fmi2Real, nx: usize) -> fmi2Status;
        }
    };
}

/// Export model `$model` (a full path to a type implementing [`FmuModel`]) as an FMI 2.0 FMU:
/// invoke once, in the crate root of a cdylib whose library file is the FMU's binary.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:path) => {
        $crate::__fmi2_functions!(__fmi2_shims($model));
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_shims {
    (($model:path) $(fn $name:ident($($arg:ident: $ty:ty),*) $(-> $ret:ty)?;)*) => {
        #[doc(hidden)]
        #[allow(non_snake_case)]
        mod __fmi2_exports {
            use $crate::fmi2::abi::*;
            #[allow(unused_imports)]
            use std::ffi::c_char;
            $(
                /// # Safety
                /// The FMI 2.0 contract of this function.
                #[no_mangle]
                pub unsafe extern "C" fn $name($($arg: $ty),*) $(-> $ret)? {
                    // SAFETY: the importer's arguments are passed on unchanged, under the same
                    // FMI 2.0 contract that the generic shim documents and checks.
                    unsafe { $crate::fmi2::ffi::$name::<$model>($($arg),*) }
                }
            )*
        }
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_c_source {
    (() $(fn $name:ident($($arg:ident: $ty:ty),*) $(-> $ret:ty)?;)*) => {
        concat!($(
            "#[no_mangle]\npub unsafe extern \"C\" fn ", stringify!($name), "(",
            $(stringify!($arg), ": ", stringify!($ty), ", ",)*
            ")", $(" -> ", stringify!($ret),)? " {}\n",
        )*)
    };
}

/// The exported functions as Rust source (empty bodies), for cbindgen to write the header's
/// prototypes from; `src/fmi2/abi.rs` gives it the types.
pub const EXPORTED_FUNCTIONS_SOURCE: &str = __fmi2_functions!(__fmi2_c_source());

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
    use crate::fmi2::xml;
    use crate::model::ShiftRobot;

    fn component() -> *mut Component<ShiftRobot> {
        let uri = format!(
            "file://{}",
            crate::physics::default_resources_dir().display()
        );
        let inst = Instance::new(
            "panic-test",
            FmuKind::CoSimulation,
            &xml::guid::<ShiftRobot>(),
            Some(&uri),
            false,
        )
        .unwrap();
        Box::into_raw(Box::new(Component {
            magic: COMPONENT_MAGIC,
            inst,
            logger: None,
            env: std::ptr::null_mut(),
            last_step: Status::Ok,
        }))
    }

    #[test]
    fn a_panic_inside_a_call_becomes_fatal_and_does_not_cross_the_boundary() {
        let c = component();
        let status =
            call::<ShiftRobot>(c as fmi2Component, "fmi2Test", Api::SetDebugLogging, |_| {
                panic!("boom")
            });
        assert_eq!(status, fmi2Fatal);
        // SAFETY: c is the live component made above.
        let comp = unsafe { &mut *c };
        assert_eq!(comp.inst.state, super::super::instance::MachineState::Fatal);
        // every later call but fmi2FreeInstance is refused with fmi2Fatal
        // SAFETY: c is the live component made above.
        let status = unsafe { fmi2EnterInitializationMode::<ShiftRobot>(c as fmi2Component) };
        assert_eq!(status, fmi2Fatal);
        // SAFETY: c came from fmi2Instantiate's allocation path and is freed once.
        unsafe { fmi2FreeInstance::<ShiftRobot>(c as fmi2Component) };
    }

    #[test]
    fn null_component_and_null_callbacks_are_refused_without_crashing() {
        // SAFETY: NULL arguments are what is being tested; the FMU must check them.
        unsafe {
            assert_eq!(
                fmi2DoStep::<ShiftRobot>(std::ptr::null_mut(), 0.0, 1e-3, 1),
                fmi2Error
            );
            let c = fmi2Instantiate::<ShiftRobot>(
                c"x".as_ptr(),
                fmi2CoSimulation,
                c"g".as_ptr(),
                std::ptr::null(),
                std::ptr::null(),
                0,
                0,
            );
            assert!(c.is_null());
            fmi2FreeInstance::<ShiftRobot>(std::ptr::null_mut());
        }
    }

    #[test]
    fn the_header_source_lists_every_exported_function() {
        let n = EXPORTED_FUNCTIONS_SOURCE
            .matches("extern \"C\" fn fmi2")
            .count();
        assert_eq!(n, 44);
        assert!(EXPORTED_FUNCTIONS_SOURCE.contains("fn fmi2FreeInstance(c: fmi2Component, ) {}"));
    }
}
