//! The C-ABI scaffold that both FMI shells ([`crate::fmi2`], [`crate::fmi3`]) stand on: what an
//! instance pointer points to ([`Component`]), the call frame every exported function runs in
//! ([`call`]: null and magic checks, `catch_unwind`, the call-sequence check, the function's name
//! added to every message, the status), instantiation and freeing, the slice helpers, and the
//! shims whose C shapes the two versions share (logging categories, getters and setters, FMU
//! states, Model Exchange arrays). A shell adds only its C types, its exported functions and its
//! model-description writer. Every block of `unsafe` says why it is sound.
#![allow(unsafe_code)]
#![deny(unsafe_op_in_unsafe_fn, clippy::undocumented_unsafe_blocks)]

use crate::fmu::instance::{Api, CallError, Instance, Status};
use crate::fmu::FmuModel;
use std::ffi::{c_char, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// Largest array length accepted from an importer (guards against garbage lengths).
pub const MAX_LEN: usize = 1 << 24;

/// What one FMI version's shell gives the scaffold.
pub trait Shell: 'static {
    /// Marks a live instance of this shell (a pointer of another kind, or a freed one, fails).
    const MAGIC: u64;
    /// The importer's logger and its environment, as given at instantiation.
    type Logger: Copy;
    /// Pass one message to the importer's logger.
    fn log(logger: &Self::Logger, instance: &str, status: Status, category: &str, text: &str);
}

/// What an instance pointer of a shell points to. `repr(C)` puts the magic number first, so
/// that it can be read alone before the rest is trusted.
#[repr(C)]
pub struct Component<M: FmuModel, S: Shell> {
    magic: u64,
    pub inst: Instance<M>,
    logger: S::Logger,
}

/// A C string of `s` (a NUL inside becomes a space).
pub fn c_text(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).unwrap_or_default()
}

impl<M: FmuModel, S: Shell> Component<M, S> {
    /// Forward the messages the call queued, each prefixed with the function's name.
    fn flush_log(&mut self, function: &str) {
        for m in std::mem::take(&mut self.inst.log) {
            let text = format!("{function}: {}", m.text);
            S::log(&self.logger, &self.inst.name, m.status, m.category, &text);
        }
    }
}

thread_local! {
    /// How many calls into this library the thread is inside (a call may run inside another's
    /// logger callback); while above zero, a panic is the library's own and is reported through
    /// the importer's logger only.
    static IN_CALL: std::cell::Cell<u32> = const { std::cell::Cell::new(0) };
}

/// Install, once per process, a panic hook that prints nothing for a panic inside a call into
/// this library (the call frame catches it and logs it as Fatal) and hands every other panic to
/// the hook that was there before. The hook belongs to this library's own copy of the Rust
/// runtime (a Rust host has its own), so it neither changes the host's panics nor outlives the
/// library.
pub fn quiet_panics() {
    static INSTALL: std::sync::Once = std::sync::Once::new();
    INSTALL.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if IN_CALL.with(|n| n.get()) == 0 {
                previous(info)
            }
        }));
    });
}

/// Run `f` marked as inside a call into this library, with panics caught.
fn guarded<R>(f: impl FnOnce() -> R) -> std::thread::Result<R> {
    IN_CALL.with(|n| n.set(n.get() + 1));
    let r = catch_unwind(AssertUnwindSafe(f));
    IN_CALL.with(|n| n.set(n.get() - 1));
    r
}

/// The text of a caught panic.
pub fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// The live component behind an importer's instance pointer, if it is one.
///
/// # Safety
/// A non-null `c` must be a pointer this library returned from instantiation (FMI contract);
/// the magic number catches the common misuse of a freed or foreign pointer.
unsafe fn component<'a, M: FmuModel, S: Shell>(c: *mut c_void) -> Option<&'a mut Component<M, S>> {
    if c.is_null() {
        return None;
    }
    // SAFETY: by the caller's contract the pointer is readable; only the first word (the magic
    // number, first in the `repr(C)` layout) is read before the rest is trusted.
    let magic = unsafe { (c as *const u64).read() };
    if magic != S::MAGIC {
        return None;
    }
    // SAFETY: the magic number marks a live Component<M, S> allocated by `instantiate` (it is
    // cleared when the component is freed).
    Some(unsafe { &mut *(c as *mut Component<M, S>) })
}

/// The frame of every exported function with an instance: validate the pointer, check the call
/// sequence (unless `api` is None: calls allowed in every state), run `body` with panics
/// caught, log failures with the function's name and return the status. A panic leaves the
/// instance in the fatal state.
pub fn call<M: FmuModel, S: Shell>(
    c: *mut c_void,
    function: &'static str,
    api: Option<Api>,
    body: impl FnOnce(&mut Instance<M>) -> Result<Status, CallError>,
) -> Status {
    // SAFETY: `c` is the importer's instance pointer, under the FMI contract.
    let Some(comp) = (unsafe { component::<M, S>(c) }) else {
        return Status::Error;
    };
    let result = guarded(|| {
        if let Some(api) = api {
            comp.inst.check(api)?;
        }
        body(&mut comp.inst)
    });
    let status = match result {
        // the worst status wins: a call that logged a warning returns Warning
        Ok(Ok(Status::Ok)) if comp.inst.log.iter().any(|m| m.status == Status::Warning) => {
            Status::Warning
        }
        Ok(Ok(s)) => s,
        Ok(Err(e)) => {
            comp.inst.log_error(&e);
            e.status
        }
        Err(p) => {
            comp.inst.set_fatal();
            let e = CallError {
                status: Status::Fatal,
                text: format!("internal error: {}", panic_text(&*p)),
            };
            comp.inst.log_error(&e);
            Status::Fatal
        }
    };
    if api == Some(Api::DoStep) {
        comp.inst.last_step = status;
    }
    comp.flush_log(function);
    status
}

/// A refusal of a function this FMU does not offer, in every state.
pub fn refuse<M: FmuModel, S: Shell>(c: *mut c_void, function: &'static str, why: &str) -> Status {
    call::<M, S>(c, function, None, |_| Err(err(why)))
}

/// An instantiation: run `make` with panics caught; on success the new instance pointer (its
/// queued messages forwarded), on failure NULL with the message logged. `make` fails with the
/// instance name (as far as known) and the reason.
pub fn instantiate<M: FmuModel, S: Shell>(
    function: &str,
    logger: S::Logger,
    make: impl FnOnce() -> Result<Instance<M>, (String, String)>,
) -> *mut c_void {
    quiet_panics();
    match guarded(make) {
        Ok(Ok(inst)) => {
            let mut comp = Box::new(Component::<M, S> {
                magic: S::MAGIC,
                inst,
                logger,
            });
            comp.flush_log(function);
            Box::into_raw(comp) as *mut c_void
        }
        Ok(Err((name, msg))) => {
            let text = format!("{function}: {msg}");
            S::log(&logger, &name, Status::Error, "logStatusError", &text);
            std::ptr::null_mut()
        }
        Err(p) => {
            let text = format!("{function}: internal error: {}", panic_text(&*p));
            S::log(&logger, "?", Status::Fatal, "logStatusFatal", &text);
            std::ptr::null_mut()
        }
    }
}

/// Free an instance (NULL, a foreign pointer or a second free: nothing happens).
///
/// # Safety
/// `c` must be NULL or a pointer from [`instantiate`] of this shell.
pub unsafe fn free<M: FmuModel, S: Shell>(c: *mut c_void) {
    // SAFETY: the caller's contract; the magic is checked before ownership is taken.
    let Some(comp) = (unsafe { component::<M, S>(c) }) else {
        return;
    };
    comp.magic = 0;
    // SAFETY: the pointer came from Box::into_raw in `instantiate` and is freed once (the
    // magic is cleared above, so a second free finds none).
    let boxed = unsafe { Box::from_raw(c as *mut Component<M, S>) };
    let _ = guarded(move || drop(boxed));
}

/// An error of a call with status Error.
pub fn err(text: impl Into<String>) -> CallError {
    CallError {
        status: Status::Error,
        text: text.into(),
    }
}

pub fn ok() -> Result<Status, CallError> {
    Ok(Status::Ok)
}

/// Borrow an importer array: NULL is allowed only for length 0.
///
/// # Safety
/// A non-null `ptr` must point to `n` valid elements.
pub unsafe fn slice_in<'a, T>(ptr: *const T, n: usize, what: &str) -> Result<&'a [T], CallError> {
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
pub unsafe fn slice_out<'a, T>(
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
pub unsafe fn str_in<'a>(s: *const c_char, what: &str) -> Result<&'a str, String> {
    if s.is_null() {
        return Err(format!("{what} is NULL"));
    }
    // SAFETY: non-null and NUL-terminated by the caller's contract.
    unsafe { CStr::from_ptr(s) }
        .to_str()
        .map_err(|_| format!("{what} is not UTF-8"))
}

// ---------------------------------------------------------------- shims of the same C shape

/// Logging on or off, for the named categories (none: all of them).
///
/// # Safety
/// `categories` must point to `n` NUL-terminated strings (or be NULL when 0).
pub unsafe fn set_debug_logging<M: FmuModel, S: Shell>(
    c: *mut c_void,
    function: &'static str,
    on: bool,
    n: usize,
    categories: *const *const c_char,
) -> Status {
    call::<M, S>(c, function, Some(Api::SetDebugLogging), |inst| {
        // SAFETY: an array of n strings by the FMI contract.
        let cats = unsafe { slice_in(categories, n, "categories") }?;
        let mut names = Vec::with_capacity(cats.len());
        for &s in cats {
            // SAFETY: each entry is a NUL-terminated string by the FMI contract.
            names.push(unsafe { str_in(s, "category") }.map_err(err)?);
        }
        inst.set_debug_logging(on, &names)?;
        ok()
    })
}

/// The value references and values of a getter or setter: as many values as references
/// (`n_values` is FMI 3.0's separate count; FMI 2.0 passes `nvr`).
///
/// # Safety
/// Non-null pointers must point to their counts of elements.
unsafe fn scalars<'a, T>(
    vr: *const u32,
    nvr: usize,
    values: *const T,
    n_values: usize,
) -> Result<(&'a [u32], &'a [T]), CallError> {
    if n_values != nvr {
        return Err(err(format!(
            "nValues = {n_values} must equal nValueReferences = {nvr} (every variable is a scalar)"
        )));
    }
    // SAFETY: the caller's contract.
    unsafe {
        Ok((
            slice_in(vr, nvr, "valueReferences")?,
            slice_in(values, nvr, "values")?,
        ))
    }
}

/// # Safety
/// As [`scalars`], `values` writable.
unsafe fn scalars_out<'a, T>(
    vr: *const u32,
    nvr: usize,
    values: *mut T,
    n_values: usize,
) -> Result<(&'a [u32], &'a mut [T]), CallError> {
    // SAFETY: the caller's contract.
    let (vrs, _) = unsafe { scalars(vr, nvr, values as *const T, n_values) }?;
    // SAFETY: the caller's contract: writable for nvr elements.
    Ok((vrs, unsafe { slice_out(values, nvr, "values") }?))
}

/// A getter: the values of the references, read by `read` into the importer's array.
///
/// # Safety
/// `vr` and `values` must point to their counts of elements (or be NULL when 0).
pub unsafe fn get<M: FmuModel, S: Shell, T>(
    c: *mut c_void,
    function: &'static str,
    vr: *const u32,
    nvr: usize,
    values: *mut T,
    n_values: usize,
    read: impl FnOnce(&mut Instance<M>, &[u32], &mut [T]) -> Result<(), CallError>,
) -> Status {
    call::<M, S>(c, function, Some(Api::Get), |inst| {
        // SAFETY: arrays of their counts by the FMI contract.
        let (vrs, out) = unsafe { scalars_out(vr, nvr, values, n_values) }?;
        read(inst, vrs, out)?;
        ok()
    })
}

/// A setter: the importer's values, applied by `write` (all or nothing).
///
/// # Safety
/// `vr` and `values` must point to their counts of elements (or be NULL when 0).
pub unsafe fn set<M: FmuModel, S: Shell, T>(
    c: *mut c_void,
    function: &'static str,
    vr: *const u32,
    nvr: usize,
    values: *const T,
    n_values: usize,
    write: impl FnOnce(&mut Instance<M>, &[u32], &[T]) -> Result<(), CallError>,
) -> Status {
    call::<M, S>(c, function, Some(Api::Set), |inst| {
        // SAFETY: arrays of their counts by the FMI contract.
        let (vrs, vals) = unsafe { scalars(vr, nvr, values, n_values) }?;
        write(inst, vrs, vals)?;
        ok()
    })
}

/// The String getter: pointers into the instance's storage, valid until the next call.
///
/// # Safety
/// `vr` and `values` must point to their counts of elements (or be NULL when 0).
pub unsafe fn get_strings<M: FmuModel, S: Shell>(
    c: *mut c_void,
    function: &'static str,
    vr: *const u32,
    nvr: usize,
    values: *mut *const c_char,
    n_values: usize,
) -> Status {
    // SAFETY: the importer's arrays, under the FMI contract.
    unsafe {
        get::<M, S, _>(c, function, vr, nvr, values, n_values, |inst, vrs, out| {
            inst.get_string(vrs)?;
            for (o, s) in out.iter_mut().zip(inst.strings.iter()) {
                *o = s.as_ptr();
            }
            Ok(())
        })
    }
}

/// The String setter.
///
/// # Safety
/// `vr` and `values` must point to their counts of elements (or be NULL when 0), each string
/// NUL-terminated.
pub unsafe fn set_strings<M: FmuModel, S: Shell>(
    c: *mut c_void,
    function: &'static str,
    vr: *const u32,
    nvr: usize,
    values: *const *const c_char,
    n_values: usize,
) -> Status {
    // SAFETY: the importer's arrays, under the FMI contract.
    unsafe {
        set::<M, S, _>(c, function, vr, nvr, values, n_values, |inst, vrs, vals| {
            let mut strs = Vec::with_capacity(vals.len());
            for &s in vals {
                // NUL-terminated strings by the FMI contract, or NULL (checked).
                strs.push(str_in(s, "value").map_err(err)?);
            }
            inst.set_string(vrs, &strs)
        })
    }
}

/// The handle an FMU-state pointer carries (the instance keeps the state itself; the pointer
/// is never dereferenced).
fn handle(s: *mut c_void) -> u64 {
    s as usize as u64
}

fn state_of(h: u64) -> *mut c_void {
    h as usize as *mut c_void
}

/// Save the state into `*state` (NULL: a new one; a live one: overwritten).
///
/// # Safety
/// `state` must point to a writable FMU-state pointer.
pub unsafe fn get_fmu_state<M: FmuModel, S: Shell>(
    c: *mut c_void,
    function: &'static str,
    state: *mut *mut c_void,
) -> Status {
    call::<M, S>(c, function, Some(Api::FmuState), |inst| {
        // SAFETY: a writable FMU-state pointer by the FMI contract (checked for NULL).
        let slot = unsafe { slice_out(state, 1, "FMU state") }?;
        slot[0] = state_of(inst.get_fmu_state(handle(slot[0]))?);
        ok()
    })
}

/// Restore a live state.
pub fn set_fmu_state<M: FmuModel, S: Shell>(
    c: *mut c_void,
    function: &'static str,
    state: *mut c_void,
) -> Status {
    call::<M, S>(c, function, Some(Api::FmuState), |inst| {
        inst.set_fmu_state(handle(state))?;
        ok()
    })
}

/// Free `*state` and set it to NULL (NULL: nothing to free).
///
/// # Safety
/// `state` must be NULL or point to a writable FMU-state pointer.
pub unsafe fn free_fmu_state<M: FmuModel, S: Shell>(
    c: *mut c_void,
    function: &'static str,
    state: *mut *mut c_void,
) -> Status {
    call::<M, S>(c, function, Some(Api::FmuState), |inst| {
        if state.is_null() {
            return ok();
        }
        // SAFETY: a writable FMU-state pointer by the FMI contract (checked for NULL).
        let slot = unsafe { slice_out(state, 1, "FMU state") }?;
        inst.free_fmu_state(handle(slot[0]))?;
        slot[0] = std::ptr::null_mut();
        ok()
    })
}

/// The serialized size of a live state.
///
/// # Safety
/// `size` must be writable.
pub unsafe fn serialized_fmu_state_size<M: FmuModel, S: Shell>(
    c: *mut c_void,
    function: &'static str,
    state: *mut c_void,
    size: *mut usize,
) -> Status {
    call::<M, S>(c, function, Some(Api::FmuState), |inst| {
        // SAFETY: a writable size_t by the FMI contract (length 1).
        let out = unsafe { slice_out(size, 1, "size") }?;
        out[0] = inst.serialize_state(handle(state))?.len();
        ok()
    })
}

/// Serialize a live state into the importer's buffer of `size` bytes (`B`: the version's byte
/// type, one byte wide).
///
/// # Safety
/// `buffer` must hold `size` writable bytes.
pub unsafe fn serialize_fmu_state<M: FmuModel, S: Shell, B>(
    c: *mut c_void,
    function: &'static str,
    state: *mut c_void,
    buffer: *mut B,
    size: usize,
) -> Status {
    const { assert!(std::mem::size_of::<B>() == 1) };
    call::<M, S>(c, function, Some(Api::FmuState), |inst| {
        let bytes = inst.serialize_state(handle(state))?;
        if size < bytes.len() {
            return Err(err(format!(
                "buffer of {size} bytes is smaller than the {} bytes needed",
                bytes.len()
            )));
        }
        // SAFETY: a writable buffer of `size` >= bytes.len() one-byte elements by the FMI
        // contract; B is one byte wide (asserted above).
        let out = unsafe { slice_out(buffer as *mut u8, bytes.len(), "serializedState") }?;
        out.copy_from_slice(&bytes);
        ok()
    })
}

/// Deserialize the importer's `size` bytes into `*state` (NULL: a new state; a live one:
/// overwritten).
///
/// # Safety
/// `buffer` must hold `size` bytes; `state` must be writable.
pub unsafe fn deserialize_fmu_state<M: FmuModel, S: Shell, B>(
    c: *mut c_void,
    function: &'static str,
    buffer: *const B,
    size: usize,
    state: *mut *mut c_void,
) -> Status {
    const { assert!(std::mem::size_of::<B>() == 1) };
    call::<M, S>(c, function, Some(Api::FmuState), |inst| {
        // SAFETY: a buffer of `size` one-byte elements by the FMI contract (B is one byte).
        let bytes = unsafe { slice_in(buffer as *const u8, size, "serializedState") }?;
        // SAFETY: a writable FMU-state pointer by the FMI contract (checked for NULL).
        let slot = unsafe { slice_out(state, 1, "FMU state") }?;
        slot[0] = state_of(inst.deserialize_state(bytes, handle(slot[0]))?);
        ok()
    })
}

/// A Model Exchange array the engine fills (states, derivatives, event indicators, nominals).
///
/// # Safety
/// `values` must point to `n` writable elements (or be NULL when 0).
pub unsafe fn fill<M: FmuModel, S: Shell>(
    c: *mut c_void,
    function: &'static str,
    api: Api,
    values: *mut f64,
    n: usize,
    what: &str,
    engine: fn(&mut Instance<M>, &mut [f64]) -> Result<(), CallError>,
) -> Status {
    call::<M, S>(c, function, Some(api), |inst| {
        // SAFETY: an array of n writable elements by the FMI contract.
        let out = unsafe { slice_out(values, n, what) }?;
        engine(inst, out)?;
        ok()
    })
}

/// Writable single results of a call (FMI out-parameters), or the error naming the NULL one.
///
/// # Safety
/// Each non-null pointer must be writable.
pub unsafe fn out_param<'a, T>(p: *mut T, what: &str) -> Result<&'a mut T, CallError> {
    // SAFETY: the caller's contract.
    Ok(&mut unsafe { slice_out(p, 1, what) }?[0])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmu::instance::{CoSimulationOptions, FmuKind};
    use crate::fmu::machine::FMI2;
    use crate::fmus::bouncing_ball::BouncingBall;
    use std::sync::Mutex;

    /// A shell whose logger collects (status, text) in the Mutex it points to.
    struct Test;

    impl Shell for Test {
        const MAGIC: u64 = 0x7465_7374;
        type Logger = *const Mutex<Vec<(Status, String)>>;
        fn log(l: &Self::Logger, _: &str, status: Status, _: &str, text: &str) {
            // SAFETY: the tests pass a pointer to a Mutex that outlives the instance.
            unsafe { &**l }
                .lock()
                .unwrap()
                .push((status, text.to_string()));
        }
    }

    fn instance(log: &Mutex<Vec<(Status, String)>>) -> *mut c_void {
        instantiate::<BouncingBall, Test>("testInstantiate", log as *const _, || {
            Instance::create(
                "ball",
                FmuKind::CoSimulation,
                &FMI2,
                CoSimulationOptions::default(),
                "token".into(),
                Default::default(),
                false,
            )
            .map_err(|e| ("ball".into(), e))
        })
    }

    #[test]
    fn a_panic_inside_a_call_becomes_fatal_and_does_not_cross_the_boundary() {
        let log = Mutex::new(Vec::new());
        let c = instance(&log);
        assert!(!c.is_null());
        let status = call::<BouncingBall, Test>(c, "testCall", None, |_| panic!("boom"));
        assert_eq!(status, Status::Fatal);
        // every later call but freeing is refused with Fatal
        let status = call::<BouncingBall, Test>(c, "testNext", Some(Api::Reset), |_| ok());
        assert_eq!(status, Status::Fatal);
        let texts = log.lock().unwrap().clone();
        assert_eq!(
            texts[0],
            (Status::Fatal, "testCall: internal error: boom".into())
        );
        assert!(texts[1]
            .1
            .starts_with("testNext: the instance is in the fatal state"));
        // SAFETY: c came from `instantiate` and is freed once.
        unsafe { free::<BouncingBall, Test>(c) };
    }

    #[test]
    #[ignore = "the child process of a_panic_inside_a_call_prints_nothing_even_with_rust_backtrace"]
    fn child_panics_inside_calls() {
        let log = Mutex::new(Vec::new());
        let c = instance(&log);
        for _ in 0..3 {
            let s = call::<BouncingBall, Test>(c, "testCall", None, |_| panic!("boom"));
            assert_eq!(s, Status::Fatal);
        }
        // SAFETY: c came from `instantiate` and is freed once.
        unsafe { free::<BouncingBall, Test>(c) };
        println!("child: {} messages", log.lock().unwrap().len());
    }

    #[test]
    fn a_panic_inside_a_call_prints_nothing_even_with_rust_backtrace() {
        // the test's name as libtest knows it: the module path without the crate's name
        let module = module_path!().split_once("::").map_or("", |m| m.1);
        let child = format!("{module}::child_panics_inside_calls");
        let out = std::process::Command::new(std::env::current_exe().unwrap())
            .args(["--ignored", "--exact", &child])
            .args(["--nocapture", "--test-threads=1"])
            .env("RUST_BACKTRACE", "full")
            .output()
            .unwrap();
        let (stdout, stderr) = (
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr),
        );
        assert!(out.status.success(), "{stdout}\n{stderr}");
        assert!(stdout.contains("child: 3 messages"), "{stdout}");
        assert!(
            !stderr.contains("panicked") && !stderr.contains("boom"),
            "{stderr}"
        );
        assert!(
            !stdout.contains("panicked") && !stdout.contains("backtrace"),
            "{stdout}"
        );
    }

    #[test]
    fn every_message_of_a_call_carries_the_calling_function_s_name() {
        let log = Mutex::new(Vec::new());
        let c = instance(&log);
        let status = call::<BouncingBall, Test>(c, "testStep", Some(Api::DoStep), |i| {
            i.step(0.0, 0.1).map(|_| Status::Ok)
        });
        assert_eq!(status, Status::Error);
        let (s, text) = log.lock().unwrap()[0].clone();
        assert_eq!(s, Status::Error);
        assert_eq!(
            text,
            "testStep: illegal call sequence: not allowed in state `instantiated`"
        );
        // SAFETY: c came from `instantiate` and is freed once.
        unsafe { free::<BouncingBall, Test>(c) };
    }

    #[test]
    fn a_call_that_logs_a_warning_returns_warning() {
        let log = Mutex::new(Vec::new());
        let c = instance(&log);
        let s = call::<BouncingBall, Test>(c, "testWarn", None, |i| {
            i.log.push(crate::fmu::instance::LogMessage {
                status: Status::Warning,
                category: "logStatusWarning",
                text: "careful".into(),
            });
            ok()
        });
        assert_eq!(s, Status::Warning);
        assert_eq!(
            call::<BouncingBall, Test>(c, "testQuiet", None, |_| ok()),
            Status::Ok
        );
        assert_eq!(
            log.lock().unwrap()[0],
            (Status::Warning, "testWarn: careful".into())
        );
        // SAFETY: c came from `instantiate` and is freed once.
        unsafe { free::<BouncingBall, Test>(c) };
    }

    #[test]
    fn null_foreign_and_freed_pointers_are_refused_without_crashing() {
        let log = Mutex::new(Vec::new());
        assert_eq!(
            call::<BouncingBall, Test>(std::ptr::null_mut(), "f", None, |_| ok()),
            Status::Error
        );
        let mut not_ours = [0u64; 64];
        let p = not_ours.as_mut_ptr() as *mut c_void;
        assert_eq!(
            call::<BouncingBall, Test>(p, "f", None, |_| ok()),
            Status::Error
        );
        let c = instance(&log);
        // SAFETY: c came from `instantiate`; a second free finds no magic and does nothing.
        unsafe {
            free::<BouncingBall, Test>(c);
            free::<BouncingBall, Test>(std::ptr::null_mut());
        }
        // a failed instantiation logs its reason with the function's name and returns NULL
        let failed = instantiate::<BouncingBall, Test>("testInstantiate", &log as *const _, || {
            Err(("x".into(), "no".into()))
        });
        assert!(failed.is_null());
        assert!(log
            .lock()
            .unwrap()
            .iter()
            .any(|m| m.1 == "testInstantiate: no"));
    }

    #[test]
    fn importer_arrays_are_checked_for_null_and_implausible_lengths() {
        // SAFETY: NULL with length 0 is allowed and never read; the others are refused unread.
        unsafe {
            assert!(slice_in::<f64>(std::ptr::null(), 0, "x")
                .unwrap()
                .is_empty());
            assert!(slice_in::<f64>(std::ptr::null(), 2, "x")
                .unwrap_err()
                .text
                .contains("NULL"));
            let v = [0.0f64];
            assert!(slice_in(v.as_ptr(), MAX_LEN + 1, "x")
                .unwrap_err()
                .text
                .contains("implausible"));
        }
    }
}
