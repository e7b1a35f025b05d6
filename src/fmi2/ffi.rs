//! The exported FMI 2.0 C ABI: thin `extern "C"` shims over [`Instance`]. This is the only
//! module with `unsafe`. Every shim runs in the same order: null checks, length checks, slice
//! conversion, `catch_unwind`, the call-sequence check, the safe call, the status; log messages
//! are passed to the importer's variadic logger through a `"%s"` format.
#![allow(unsafe_code)]
#![allow(non_snake_case, non_camel_case_types, non_upper_case_globals)]
#![deny(unsafe_op_in_unsafe_fn, clippy::undocumented_unsafe_blocks)]

use super::instance::{Api, CallError, FmuKind, Instance, Snapshot, Status, SNAPSHOT_TAG};
use crate::model::ShiftRobot;
use std::ffi::{c_char, c_int, c_uint, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

pub type fmi2Component = *mut c_void;
pub type fmi2ComponentEnvironment = *mut c_void;
pub type fmi2FMUstate = *mut c_void;
pub type fmi2ValueReference = c_uint;
pub type fmi2Real = f64;
pub type fmi2Integer = c_int;
pub type fmi2Boolean = c_int;
pub type fmi2Char = c_char;
pub type fmi2String = *const fmi2Char;
pub type fmi2Byte = c_char;
pub type fmi2Status = c_int;
pub type fmi2Type = c_int;
pub type fmi2StatusKind = c_int;

pub const fmi2OK: fmi2Status = 0;
pub const fmi2Warning: fmi2Status = 1;
pub const fmi2Discard: fmi2Status = 2;
pub const fmi2Error: fmi2Status = 3;
pub const fmi2Fatal: fmi2Status = 4;
pub const fmi2ModelExchange: fmi2Type = 0;
pub const fmi2CoSimulation: fmi2Type = 1;
pub const fmi2DoStepStatus: fmi2StatusKind = 0;
pub const fmi2PendingStatus: fmi2StatusKind = 1;
pub const fmi2LastSuccessfulTime: fmi2StatusKind = 2;
pub const fmi2Terminated: fmi2StatusKind = 3;

/// `void logger(env, instanceName, status, category, message, ...)`.
pub type fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        ...
    ),
>;
pub type fmi2CallbackAllocateMemory = Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>;
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(*mut c_void)>;
pub type fmi2StepFinished = Option<unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status)>;

/// The importer's callbacks (FMI 2.0 `fmi2CallbackFunctions`).
#[repr(C)]
pub struct fmi2CallbackFunctions {
    pub logger: fmi2CallbackLogger,
    pub allocateMemory: fmi2CallbackAllocateMemory,
    pub freeMemory: fmi2CallbackFreeMemory,
    pub stepFinished: fmi2StepFinished,
    pub componentEnvironment: fmi2ComponentEnvironment,
}

const COMPONENT_MAGIC: u64 = 0x5352_464d_555f_4932; // "SRFMU_I2"
/// Largest array length accepted from an importer (guards against garbage lengths).
const MAX_LEN: usize = 1 << 24;

type Inst = Instance<ShiftRobot>;
type Snap = Snapshot<ShiftRobot>;

/// What `fmi2Component` points to.
struct Component {
    magic: u64,
    inst: Inst,
    logger: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    last_step: Status,
}

fn c_text(s: &str) -> CString {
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

impl Component {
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

fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// The common shim: validate the component, check the call sequence, run `body` with panics
/// caught, log failures and return the status.
fn call(
    c: fmi2Component,
    function: &'static str,
    api: Api,
    body: impl FnOnce(&mut Inst) -> Result<Status, CallError>,
) -> fmi2Status {
    if c.is_null() {
        return fmi2Error;
    }
    // SAFETY: a non-null fmi2Component is, by the FMI contract, a pointer this library returned
    // from fmi2Instantiate and has not freed; the magic number catches the common misuse.
    let comp = unsafe { &mut *(c as *mut Component) };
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

fn err(text: impl Into<String>) -> CallError {
    CallError {
        status: Status::Error,
        text: text.into(),
    }
}

/// Borrow an importer array: NULL is allowed only for length 0.
///
/// # Safety
/// A non-null `ptr` must point to `n` valid elements.
unsafe fn slice_in<'a, T>(ptr: *const T, n: usize, what: &str) -> Result<&'a [T], CallError> {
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
unsafe fn slice_out<'a, T>(ptr: *mut T, n: usize, what: &str) -> Result<&'a mut [T], CallError> {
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
unsafe fn str_in<'a>(s: fmi2String, what: &str) -> Result<&'a str, String> {
    if s.is_null() {
        return Err(format!("{what} is NULL"));
    }
    // SAFETY: non-null and NUL-terminated by the caller's contract.
    unsafe { CStr::from_ptr(s) }
        .to_str()
        .map_err(|_| format!("{what} is not UTF-8"))
}

fn ok() -> Result<Status, CallError> {
    Ok(Status::Ok)
}

// ---------------------------------------------------------------- inquiry

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

// ---------------------------------------------------------------- life cycle

/// # Safety
/// String arguments must be NULL or NUL-terminated; `functions` must be NULL or valid.
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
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
    let result = catch_unwind(AssertUnwindSafe(|| -> Result<Inst, (String, String)> {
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
    }));
    match result {
        Ok(Ok(inst)) => {
            let comp = Box::new(Component {
                magic: COMPONENT_MAGIC,
                inst,
                logger,
                env,
                last_step: Status::Ok,
            });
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
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    // SAFETY: a live component from fmi2Instantiate (magic checked before taking ownership).
    let comp = unsafe { &mut *(c as *mut Component) };
    if comp.magic != COMPONENT_MAGIC {
        return;
    }
    comp.magic = 0;
    // SAFETY: the pointer came from Box::into_raw in fmi2Instantiate and is freed once.
    let boxed = unsafe { Box::from_raw(c as *mut Component) };
    let _ = catch_unwind(AssertUnwindSafe(move || drop(boxed)));
}

/// # Safety
/// `categories` must point to `nCategories` NUL-terminated strings (or be NULL when 0).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    call(c, "fmi2SetDebugLogging", Api::SetDebugLogging, |inst| {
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

#[no_mangle]
pub extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    call(c, "fmi2SetupExperiment", Api::SetupExperiment, |inst| {
        inst.setup_experiment(
            (toleranceDefined != 0).then_some(tolerance),
            startTime,
            (stopTimeDefined != 0).then_some(stopTime),
        )?;
        ok()
    })
}

#[no_mangle]
pub extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    call(
        c,
        "fmi2EnterInitializationMode",
        Api::EnterInitializationMode,
        |inst| inst.enter_initialization_mode().map(|_| Status::Ok),
    )
}

#[no_mangle]
pub extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    call(
        c,
        "fmi2ExitInitializationMode",
        Api::ExitInitializationMode,
        |inst| inst.exit_initialization_mode().map(|_| Status::Ok),
    )
}

#[no_mangle]
pub extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    call(c, "fmi2Terminate", Api::Terminate, |inst| {
        inst.terminate().map(|_| Status::Ok)
    })
}

#[no_mangle]
pub extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    call(c, "fmi2Reset", Api::Reset, |inst| {
        inst.reset().map(|_| Status::Ok)
    })
}

// ---------------------------------------------------------------- get and set

/// # Safety
/// `vr` and `value` must point to `nvr` elements (or be NULL when 0).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    call(c, "fmi2GetReal", Api::Get, |inst| {
        // SAFETY: arrays of nvr elements by the FMI contract.
        let (vrs, out) = unsafe { (slice_in(vr, nvr, "vr")?, slice_out(value, nvr, "value")?) };
        inst.get_real(vrs, out)?;
        ok()
    })
}

/// # Safety
/// `vr` and `value` must point to `nvr` elements (or be NULL when 0).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    call(c, "fmi2GetInteger", Api::Get, |inst| {
        // SAFETY: arrays of nvr elements by the FMI contract.
        let (vrs, out) = unsafe { (slice_in(vr, nvr, "vr")?, slice_out(value, nvr, "value")?) };
        inst.get_integer(vrs, out)?;
        ok()
    })
}

/// # Safety
/// `vr` and `value` must point to `nvr` elements (or be NULL when 0).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    call(c, "fmi2GetBoolean", Api::Get, |inst| {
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
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    call(c, "fmi2GetString", Api::Get, |inst| {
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
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    call(c, "fmi2SetReal", Api::Set, |inst| {
        // SAFETY: arrays of nvr elements by the FMI contract.
        let (vrs, vals) = unsafe { (slice_in(vr, nvr, "vr")?, slice_in(value, nvr, "value")?) };
        inst.set_real(vrs, vals)?;
        ok()
    })
}

/// # Safety
/// `vr` and `value` must point to `nvr` elements (or be NULL when 0).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    call(c, "fmi2SetInteger", Api::Set, |inst| {
        // SAFETY: arrays of nvr elements by the FMI contract.
        let (vrs, vals) = unsafe { (slice_in(vr, nvr, "vr")?, slice_in(value, nvr, "value")?) };
        inst.set_integer(vrs, vals)?;
        ok()
    })
}

/// # Safety
/// `vr` and `value` must point to `nvr` elements (or be NULL when 0).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    call(c, "fmi2SetBoolean", Api::Set, |inst| {
        // SAFETY: arrays of nvr elements by the FMI contract.
        let (vrs, vals) = unsafe { (slice_in(vr, nvr, "vr")?, slice_in(value, nvr, "value")?) };
        let bools: Vec<bool> = vals.iter().map(|v| *v != 0).collect();
        inst.set_boolean(vrs, &bools)?;
        ok()
    })
}

/// # Safety
/// `vr` and `value` must point to `nvr` elements (or be NULL when 0), each string NUL-terminated.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    call(c, "fmi2SetString", Api::Set, |inst| {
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

/// Borrow a snapshot handed back by the importer.
///
/// # Safety
/// A non-null `s` must be a state from fmi2GetFMUstate/fmi2DeSerializeFMUstate not yet freed.
unsafe fn snapshot_ref<'a>(s: fmi2FMUstate) -> Result<&'a mut Snap, CallError> {
    if s.is_null() {
        return Err(err("FMUstate is NULL"));
    }
    // SAFETY: by the caller's contract a live Box<Snap>; the tag catches common misuse.
    let snap = unsafe { &mut *(s as *mut Snap) };
    if snap.tag != SNAPSHOT_TAG {
        return Err(err(
            "FMUstate was not created by this FMU or was already freed",
        ));
    }
    Ok(snap)
}

/// # Safety
/// `FMUstate` must point to a writable fmi2FMUstate (NULL or a live state of this FMU).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    call(c, "fmi2GetFMUstate", Api::FmuState, |inst| {
        if FMUstate.is_null() {
            return Err(err("fmi2GetFMUstate: FMUstate is NULL"));
        }
        let snap = inst.snapshot();
        // SAFETY: FMUstate is a valid, writable pointer by the FMI contract.
        let slot = unsafe { &mut *FMUstate };
        if slot.is_null() {
            *slot = Box::into_raw(Box::new(snap)) as fmi2FMUstate;
        } else {
            // SAFETY: a non-null *FMUstate is a live state of this FMU to be overwritten.
            *unsafe { snapshot_ref(*slot) }? = snap;
        }
        ok()
    })
}

/// # Safety
/// `FMUstate` must be a live state of this FMU.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    call(c, "fmi2SetFMUstate", Api::FmuState, |inst| {
        // SAFETY: a live state of this FMU by the FMI contract (checked for NULL and tag).
        let snap = unsafe { snapshot_ref(FMUstate) }
            .map_err(|e| err(format!("fmi2SetFMUstate: {}", e.text)))?;
        inst.restore(snap)?;
        ok()
    })
}

/// # Safety
/// `FMUstate` must be NULL or point to NULL or to a live state of this FMU.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    call(c, "fmi2FreeFMUstate", Api::FmuState, |_| {
        if FMUstate.is_null() {
            return ok();
        }
        // SAFETY: FMUstate is a valid pointer to an fmi2FMUstate by the FMI contract.
        let slot = unsafe { &mut *FMUstate };
        if slot.is_null() {
            return ok();
        }
        // SAFETY: a live state of this FMU (checked by tag) ...
        let snap = unsafe { snapshot_ref(*slot) }
            .map_err(|e| err(format!("fmi2FreeFMUstate: {}", e.text)))?;
        snap.tag = 0;
        // SAFETY: ... that came from Box::into_raw and is freed once.
        drop(unsafe { Box::from_raw(*slot as *mut Snap) });
        *slot = std::ptr::null_mut();
        ok()
    })
}

/// # Safety
/// `FMUstate` must be a live state of this FMU; `size` must be writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    call(c, "fmi2SerializedFMUstateSize", Api::FmuState, |inst| {
        // SAFETY: a live state of this FMU by the FMI contract (checked).
        let snap = unsafe { snapshot_ref(FMUstate) }
            .map_err(|e| err(format!("fmi2SerializedFMUstateSize: {}", e.text)))?;
        // SAFETY: a writable size_t by the FMI contract (length 1).
        let out = unsafe { slice_out(size, 1, "size") }?;
        out[0] = inst.serialize(snap).len();
        ok()
    })
}

/// # Safety
/// `FMUstate` must be a live state of this FMU; `serializedState` must hold `size` bytes.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    call(c, "fmi2SerializeFMUstate", Api::FmuState, |inst| {
        // SAFETY: a live state of this FMU by the FMI contract (checked).
        let snap = unsafe { snapshot_ref(FMUstate) }
            .map_err(|e| err(format!("fmi2SerializeFMUstate: {}", e.text)))?;
        let bytes = inst.serialize(snap);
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
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    call(c, "fmi2DeSerializeFMUstate", Api::FmuState, |inst| {
        // SAFETY: a buffer of `size` bytes by the FMI contract.
        let bytes = unsafe { slice_in(serializedState as *const u8, size, "serializedState") }?;
        if FMUstate.is_null() {
            return Err(err("fmi2DeSerializeFMUstate: FMUstate is NULL"));
        }
        let snap = inst.deserialize(bytes)?;
        // SAFETY: a writable fmi2FMUstate by the FMI contract.
        let slot = unsafe { &mut *FMUstate };
        if slot.is_null() {
            *slot = Box::into_raw(Box::new(snap)) as fmi2FMUstate;
        } else {
            // SAFETY: a non-null *FMUstate is a live state of this FMU to be overwritten.
            *unsafe { snapshot_ref(*slot) }? = snap;
        }
        ok()
    })
}

#[no_mangle]
pub extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _vUnknown_ref: *const fmi2ValueReference,
    _nUnknown: usize,
    _vKnown_ref: *const fmi2ValueReference,
    _nKnown: usize,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    call(
        c,
        "fmi2GetDirectionalDerivative",
        Api::DirectionalDerivative,
        |_| {
            Err(err("fmi2GetDirectionalDerivative: not provided (providesDirectionalDerivative = false)"))
        },
    )
}

// ---------------------------------------------------------------- Co-Simulation

#[no_mangle]
pub extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    call(
        c,
        "fmi2SetRealInputDerivatives",
        Api::InputDerivatives,
        |_| {
            Err(err("fmi2SetRealInputDerivatives: inputs are held constant over a step (canInterpolateInputs = false)"))
        },
    )
}

#[no_mangle]
pub extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    call(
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

#[no_mangle]
pub extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    call(c, "fmi2DoStep", Api::DoStep, |inst| {
        inst.do_step(currentCommunicationPoint, communicationStepSize)?;
        ok()
    })
}

#[no_mangle]
pub extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    call(c, "fmi2CancelStep", Api::CancelStep, |_| {
        Err(err(
            "fmi2CancelStep: no step is pending (fmi2DoStep is synchronous)",
        ))
    })
}

/// # Safety
/// `value` must be writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    let last = if c.is_null() {
        Status::Ok
    } else {
        // SAFETY: a live component (validated again inside `call`).
        let comp = unsafe { &*(c as *const Component) };
        if comp.magic == COMPONENT_MAGIC {
            comp.last_step
        } else {
            Status::Ok
        }
    };
    call(c, "fmi2GetStatus", Api::GetStatus, |_| {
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
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    call(c, "fmi2GetRealStatus", Api::GetStatus, |inst| {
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

#[no_mangle]
pub extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    call(c, "fmi2GetIntegerStatus", Api::GetStatus, |_| {
        Err(err(format!(
            "fmi2GetIntegerStatus: status kind {s} has no Integer value"
        )))
    })
}

/// # Safety
/// `value` must be writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    call(c, "fmi2GetBooleanStatus", Api::GetStatus, |_| {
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

#[no_mangle]
pub extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    call(c, "fmi2GetStringStatus", Api::GetStatus, |_| {
        Err(err(format!(
            "fmi2GetStringStatus: status kind {s}: no asynchronous step is pending"
        )))
    })
}

// ---------------------------------------------------------------- Model Exchange

/// `fmi2EventInfo`.
#[repr(C)]
pub struct fmi2EventInfo {
    pub newDiscreteStatesNeeded: fmi2Boolean,
    pub terminateSimulation: fmi2Boolean,
    pub nominalsOfContinuousStatesChanged: fmi2Boolean,
    pub valuesOfContinuousStatesChanged: fmi2Boolean,
    pub nextEventTimeDefined: fmi2Boolean,
    pub nextEventTime: fmi2Real,
}

#[no_mangle]
pub extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
    call(c, "fmi2EnterEventMode", Api::EnterEventMode, |inst| {
        inst.enter_event_mode().map(|_| Status::Ok)
    })
}

/// # Safety
/// `fmi2eventInfo` must point to a writable fmi2EventInfo.
#[no_mangle]
pub unsafe extern "C" fn fmi2NewDiscreteStates(
    c: fmi2Component,
    fmi2eventInfo: *mut fmi2EventInfo,
) -> fmi2Status {
    call(c, "fmi2NewDiscreteStates", Api::NewDiscreteStates, |inst| {
        // SAFETY: a writable fmi2EventInfo by the FMI contract (checked for NULL).
        let out = unsafe { slice_out(fmi2eventInfo, 1, "fmi2eventInfo") }?;
        let info = inst.new_discrete_states()?;
        out[0] = fmi2EventInfo {
            newDiscreteStatesNeeded: info.new_discrete_states_needed as fmi2Boolean,
            terminateSimulation: info.terminate_simulation as fmi2Boolean,
            nominalsOfContinuousStatesChanged: info.nominals_changed as fmi2Boolean,
            valuesOfContinuousStatesChanged: info.values_changed as fmi2Boolean,
            nextEventTimeDefined: info.next_event_time.is_some() as fmi2Boolean,
            nextEventTime: info.next_event_time.unwrap_or(0.0),
        };
        ok()
    })
}

#[no_mangle]
pub extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
    call(
        c,
        "fmi2EnterContinuousTimeMode",
        Api::EnterContinuousTimeMode,
        |inst| inst.enter_continuous_time_mode().map(|_| Status::Ok),
    )
}

/// # Safety
/// `enterEventMode` and `terminateSimulation` must be writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: fmi2Component,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    enterEventMode: *mut fmi2Boolean,
    terminateSimulation: *mut fmi2Boolean,
) -> fmi2Status {
    call(
        c,
        "fmi2CompletedIntegratorStep",
        Api::CompletedIntegratorStep,
        |inst| {
            // SAFETY: writable fmi2Booleans by the FMI contract (checked for NULL).
            let (ev, term) = unsafe {
                (
                    slice_out(enterEventMode, 1, "enterEventMode")?,
                    slice_out(terminateSimulation, 1, "terminateSimulation")?,
                )
            };
            let (e, t) = inst.completed_integrator_step()?;
            ev[0] = e as fmi2Boolean;
            term[0] = t as fmi2Boolean;
            ok()
        },
    )
}

#[no_mangle]
pub extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    call(c, "fmi2SetTime", Api::SetTime, |inst| {
        inst.set_time(time).map(|_| Status::Ok)
    })
}

/// # Safety
/// `x` must point to `nx` values.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetContinuousStates(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    call(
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
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDerivatives(
    c: fmi2Component,
    derivatives: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    call(c, "fmi2GetDerivatives", Api::GetDerivatives, |inst| {
        // SAFETY: an array of nx writable values by the FMI contract.
        let out = unsafe { slice_out(derivatives, nx, "derivatives") }?;
        inst.get_derivatives(out).map(|_| Status::Ok)
    })
}

/// # Safety
/// `eventIndicators` must point to `ni` writable values.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetEventIndicators(
    c: fmi2Component,
    eventIndicators: *mut fmi2Real,
    ni: usize,
) -> fmi2Status {
    call(c, "fmi2GetEventIndicators", Api::GetDerivatives, |inst| {
        // SAFETY: an array of ni writable values by the FMI contract.
        let out = unsafe { slice_out(eventIndicators, ni, "eventIndicators") }?;
        inst.get_event_indicators(out).map(|_| Status::Ok)
    })
}

/// # Safety
/// `x` must point to `nx` writable values.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetContinuousStates(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    call(c, "fmi2GetContinuousStates", Api::GetDerivatives, |inst| {
        // SAFETY: an array of nx writable values by the FMI contract.
        let out = unsafe { slice_out(x, nx, "x") }?;
        inst.get_continuous_states(out).map(|_| Status::Ok)
    })
}

/// # Safety
/// `x_nominal` must point to `nx` writable values.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: fmi2Component,
    x_nominal: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    call(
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

    fn component() -> *mut Component {
        let uri = format!(
            "file://{}",
            crate::physics::default_resources_dir().display()
        );
        let inst = Instance::new(
            "panic-test",
            FmuKind::CoSimulation,
            &xml::guid(),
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
        let status = call(c as fmi2Component, "fmi2Test", Api::SetDebugLogging, |_| {
            panic!("boom")
        });
        assert_eq!(status, fmi2Fatal);
        // SAFETY: c is the live component made above.
        let comp = unsafe { &mut *c };
        assert_eq!(comp.inst.state, super::super::instance::MachineState::Fatal);
        // every later call but fmi2FreeInstance is refused with fmi2Fatal
        assert_eq!(fmi2EnterInitializationMode(c as fmi2Component), fmi2Fatal);
        // SAFETY: c came from fmi2Instantiate's allocation path and is freed once.
        unsafe { fmi2FreeInstance(c as fmi2Component) };
    }

    #[test]
    fn null_component_and_null_callbacks_are_refused_without_crashing() {
        assert_eq!(fmi2DoStep(std::ptr::null_mut(), 0.0, 1e-3, 1), fmi2Error);
        // SAFETY: NULL arguments are what is being tested; the FMU must check them.
        let c = unsafe {
            fmi2Instantiate(
                c"x".as_ptr(),
                fmi2CoSimulation,
                c"g".as_ptr(),
                std::ptr::null(),
                std::ptr::null(),
                0,
                0,
            )
        };
        assert!(c.is_null());
        // SAFETY: freeing NULL is a no-op.
        unsafe { fmi2FreeInstance(std::ptr::null_mut()) };
    }
}
