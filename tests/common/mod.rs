//! Loads the built binary of a model (ShiftRobot unless a test names another) with libloading
//! and drives it through the FMI 2.0 C ABI, as an importer would. All of the tests' `unsafe` is here, one block per call into the library.
#![allow(dead_code, non_snake_case, unsafe_code)]

use shift_robot::fmu::FmuModel;
use shift_robot::model::ShiftRobot;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::path::PathBuf;
use std::sync::{Arc, Mutex};

pub type Status = c_int;
pub const OK: Status = 0;
pub const WARNING: Status = 1;
pub const DISCARD: Status = 2;
pub const ERROR: Status = 3;

type Logger = unsafe extern "C" fn(
    *mut c_void,
    *const c_char,
    c_int,
    *const c_char,
    *const c_char,
    *const c_char,
);

#[repr(C)]
struct Callbacks {
    logger: Option<Logger>,
    allocate: *const c_void,
    free: *const c_void,
    step_finished: *const c_void,
    env: *mut c_void,
}

/// The messages one instance logged.
#[derive(Default)]
pub struct Log {
    pub messages: Mutex<Vec<(c_int, String, String)>>,
}

/// Receives the FMU's `logger(env, name, status, category, "%s", text)` calls. The FMU always
/// passes exactly one vararg, a string, after a "%s" format; on x86-64 System V a variadic call
/// passes these arguments in the same registers as this six-argument function receives them.
unsafe extern "C" fn logger(
    env: *mut c_void,
    _name: *const c_char,
    status: c_int,
    cat: *const c_char,
    fmt: *const c_char,
    text: *const c_char,
) {
    // SAFETY: env is the Arc<Log> pointer the test passed to fmi2Instantiate; the strings are
    // valid for the duration of the call (FMI contract), fmt is always "%s".
    unsafe {
        let log = &*(env as *const Log);
        assert_eq!(CStr::from_ptr(fmt).to_str().unwrap(), "%s");
        let cat = CStr::from_ptr(cat).to_string_lossy().into_owned();
        let text = CStr::from_ptr(text).to_string_lossy().into_owned();
        log.messages.lock().unwrap().push((status, cat, text));
    }
}

/// The model a harness drives: its identifier (the binary's name), GUID, resource location
/// and table.
#[derive(Clone)]
pub struct Model {
    pub identifier: &'static str,
    pub guid: String,
    pub resources: String,
    vr: fn(&str) -> Option<u32>,
}

/// The harness's description of model `M`.
pub fn model<M: FmuModel>() -> Model {
    Model {
        identifier: M::MODEL_IDENTIFIER,
        guid: shift_robot::fmi2::xml::guid::<M>(),
        resources: resources_uri(),
        vr: |name| M::VARIABLES.iter().find(|v| v.name == name).map(|v| v.vr),
    }
}

/// The library and its FMI functions.
pub struct Lib {
    lib: libloading::Library,
    pub model: Model,
}

/// The built binary of model `identifier`, where fmu-build keeps it.
pub fn library_path(identifier: &str) -> PathBuf {
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target"));
    let p = target.join(format!("fmu-binaries/x86_64-linux/{identifier}.so"));
    assert!(
        p.exists(),
        "{} is missing: build the FMUs first (cargo run --release -p fmu-build)",
        p.display()
    );
    p
}

pub fn resources_uri() -> String {
    format!("file://{}/resources", env!("CARGO_MANIFEST_DIR"))
}

pub fn guid() -> String {
    shift_robot::fmi2::xml::guid::<ShiftRobot>()
}

impl Lib {
    /// The ShiftRobot binary.
    pub fn load() -> Lib {
        Lib::of(model::<ShiftRobot>())
    }

    /// The binary of `model`.
    pub fn of(model: Model) -> Lib {
        // SAFETY: the library is one of this project's FMU binaries; loading runs no
        // initializers of concern.
        let lib = unsafe { libloading::Library::new(library_path(model.identifier)) }
            .expect("load the FMU binary");
        Lib { lib, model }
    }

    /// The value reference of the variable `name` of the harness's model.
    pub fn vr(&self, name: &str) -> u32 {
        (self.model.vr)(name)
            .unwrap_or_else(|| panic!("{} has no variable {name}", self.model.identifier))
    }

    pub fn sym<T: Copy>(&self, name: &str) -> T {
        // SAFETY: the caller names an exported FMI function and gives its FMI 2.0 signature.
        unsafe {
            *self
                .lib
                .get::<T>(name.as_bytes())
                .unwrap_or_else(|e| panic!("{name}: {e}"))
        }
    }

    /// fmi2Instantiate with the test logger (or none); `None` if the FMU returned NULL.
    pub fn instantiate_with(
        &self,
        name: &str,
        kind: c_int,
        guid: &str,
        uri: Option<&str>,
        with_logger: bool,
    ) -> (Option<Fmu<'_>>, Arc<Log>) {
        let log = Arc::new(Log::default());
        let cb = Box::new(Callbacks {
            logger: if with_logger { Some(logger) } else { None },
            allocate: std::ptr::null(),
            free: std::ptr::null(),
            step_finished: std::ptr::null(),
            env: Arc::as_ptr(&log) as *mut c_void,
        });
        let f: unsafe extern "C" fn(
            *const c_char,
            c_int,
            *const c_char,
            *const c_char,
            *const Callbacks,
            c_int,
            c_int,
        ) -> *mut c_void = self.sym("fmi2Instantiate");
        let name_c = CString::new(name).unwrap();
        let guid_c = CString::new(guid).unwrap();
        let uri_c = uri.map(|u| CString::new(u).unwrap());
        // SAFETY: all strings are valid NUL-terminated strings; the callbacks struct outlives
        // the instance (kept in Fmu).
        let c = unsafe {
            f(
                name_c.as_ptr(),
                kind,
                guid_c.as_ptr(),
                uri_c.as_ref().map_or(std::ptr::null(), |u| u.as_ptr()),
                &*cb,
                0,
                1,
            )
        };
        let fmu = (!c.is_null()).then(|| Fmu {
            lib: self,
            c,
            _cb: cb,
            _log: log.clone(),
        });
        (fmu, log)
    }

    pub fn instantiate_me(&self) -> (Fmu<'_>, Arc<Log>) {
        let (guid, uri) = (self.model.guid.clone(), self.model.resources.clone());
        let (f, log) = self.instantiate_with("me", 0, &guid, Some(&uri), true);
        (f.expect("instantiate ME"), log)
    }

    pub fn instantiate(&self) -> (Fmu<'_>, Arc<Log>) {
        let (guid, uri) = (self.model.guid.clone(), self.model.resources.clone());
        let (f, log) = self.instantiate_with("test", 1, &guid, Some(&uri), true);
        (f.expect("instantiate"), log)
    }
}

/// One FMU instance.
pub struct Fmu<'a> {
    lib: &'a Lib,
    pub c: *mut c_void,
    _cb: Box<Callbacks>,
    _log: Arc<Log>,
}

// SAFETY: the FMU has no global state; one instance is used by one thread at a time.
unsafe impl Send for Fmu<'_> {}

/// The value reference of ShiftRobot's variable `name`.
pub fn vr(name: &str) -> u32 {
    (model::<ShiftRobot>().vr)(name).unwrap_or_else(|| panic!("no variable {name}"))
}

impl Fmu<'_> {
    pub fn setup(&self, start: f64) -> Status {
        let f: unsafe extern "C" fn(*mut c_void, c_int, f64, f64, c_int, f64) -> Status =
            self.lib.sym("fmi2SetupExperiment");
        // SAFETY: valid component.
        unsafe { f(self.c, 0, 0.0, start, 0, 0.0) }
    }
    pub fn setup_with_tolerance(&self, tol: f64) -> Status {
        let f: unsafe extern "C" fn(*mut c_void, c_int, f64, f64, c_int, f64) -> Status =
            self.lib.sym("fmi2SetupExperiment");
        // SAFETY: valid component.
        unsafe { f(self.c, 1, tol, 0.0, 0, 0.0) }
    }
    pub fn setup_stop(&self, start: f64, stop: f64) -> Status {
        let f: unsafe extern "C" fn(*mut c_void, c_int, f64, f64, c_int, f64) -> Status =
            self.lib.sym("fmi2SetupExperiment");
        // SAFETY: valid component.
        unsafe { f(self.c, 0, 0.0, start, 1, stop) }
    }
    fn simple(&self, name: &str) -> Status {
        let f: unsafe extern "C" fn(*mut c_void) -> Status = self.lib.sym(name);
        // SAFETY: valid component.
        unsafe { f(self.c) }
    }
    pub fn enter_init(&self) -> Status {
        self.simple("fmi2EnterInitializationMode")
    }
    pub fn exit_init(&self) -> Status {
        self.simple("fmi2ExitInitializationMode")
    }
    pub fn terminate(&self) -> Status {
        self.simple("fmi2Terminate")
    }
    pub fn reset(&self) -> Status {
        self.simple("fmi2Reset")
    }
    /// Setup, enter and exit initialization.
    pub fn init(&self) {
        assert_eq!(self.setup(0.0), OK);
        assert_eq!(self.enter_init(), OK);
        assert_eq!(self.exit_init(), OK);
    }
    pub fn do_step(&self, t: f64, h: f64) -> Status {
        let f: unsafe extern "C" fn(*mut c_void, f64, f64, c_int) -> Status =
            self.lib.sym("fmi2DoStep");
        // SAFETY: valid component.
        unsafe { f(self.c, t, h, 1) }
    }
    pub fn get_reals(&self, vrs: &[u32]) -> (Status, Vec<f64>) {
        let f: unsafe extern "C" fn(*mut c_void, *const u32, usize, *mut f64) -> Status =
            self.lib.sym("fmi2GetReal");
        let mut out = vec![f64::NAN; vrs.len()];
        // SAFETY: arrays of vrs.len() elements.
        let s = unsafe { f(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (s, out)
    }
    pub fn real(&self, name: &str) -> f64 {
        let (s, v) = self.get_reals(&[self.lib.vr(name)]);
        assert_eq!(s, OK, "get {name}");
        v[0]
    }
    pub fn set_reals(&self, vrs: &[u32], vals: &[f64]) -> Status {
        let f: unsafe extern "C" fn(*mut c_void, *const u32, usize, *const f64) -> Status =
            self.lib.sym("fmi2SetReal");
        // SAFETY: arrays of vrs.len() elements.
        unsafe { f(self.c, vrs.as_ptr(), vrs.len(), vals.as_ptr()) }
    }
    pub fn set_real(&self, name: &str, v: f64) -> Status {
        self.set_reals(&[self.lib.vr(name)], &[v])
    }
    /// fmi2SetReal with raw pointers (for null-pointer tests).
    pub fn set_real_raw(&self, vrs: *const u32, n: usize, vals: *const f64) -> Status {
        let f: unsafe extern "C" fn(*mut c_void, *const u32, usize, *const f64) -> Status =
            self.lib.sym("fmi2SetReal");
        // SAFETY: the FMU checks the pointers; the test passes NULL with n > 0 on purpose.
        unsafe { f(self.c, vrs, n, vals) }
    }
    pub fn integer(&self, name: &str) -> i32 {
        let f: unsafe extern "C" fn(*mut c_void, *const u32, usize, *mut c_int) -> Status =
            self.lib.sym("fmi2GetInteger");
        let mut out = 0;
        let r = self.lib.vr(name);
        // SAFETY: arrays of one element.
        assert_eq!(unsafe { f(self.c, &r, 1, &mut out) }, OK);
        out
    }
    pub fn boolean(&self, name: &str) -> bool {
        let f: unsafe extern "C" fn(*mut c_void, *const u32, usize, *mut c_int) -> Status =
            self.lib.sym("fmi2GetBoolean");
        let mut out = 0;
        let r = self.lib.vr(name);
        // SAFETY: arrays of one element.
        assert_eq!(unsafe { f(self.c, &r, 1, &mut out) }, OK);
        out != 0
    }
    pub fn set_bool(&self, name: &str, v: bool) -> Status {
        let f: unsafe extern "C" fn(*mut c_void, *const u32, usize, *const c_int) -> Status =
            self.lib.sym("fmi2SetBoolean");
        let r = self.lib.vr(name);
        let b = v as c_int;
        // SAFETY: arrays of one element.
        unsafe { f(self.c, &r, 1, &b) }
    }
    pub fn set_string(&self, name: &str, v: &str) -> Status {
        let f: unsafe extern "C" fn(
            *mut c_void,
            *const u32,
            usize,
            *const *const c_char,
        ) -> Status = self.lib.sym("fmi2SetString");
        let r = self.lib.vr(name);
        let s = CString::new(v).unwrap();
        let p = s.as_ptr();
        // SAFETY: arrays of one element; the string outlives the call.
        unsafe { f(self.c, &r, 1, &p) }
    }
    pub fn string(&self, name: &str) -> String {
        let f: unsafe extern "C" fn(*mut c_void, *const u32, usize, *mut *const c_char) -> Status =
            self.lib.sym("fmi2GetString");
        let r = self.lib.vr(name);
        let mut p: *const c_char = std::ptr::null();
        // SAFETY: arrays of one element; the returned pointer is valid until the next call.
        unsafe {
            assert_eq!(f(self.c, &r, 1, &mut p), OK);
            CStr::from_ptr(p).to_string_lossy().into_owned()
        }
    }
    pub fn get_state(&self) -> *mut c_void {
        let f: unsafe extern "C" fn(*mut c_void, *mut *mut c_void) -> Status =
            self.lib.sym("fmi2GetFMUstate");
        let mut s = std::ptr::null_mut();
        // SAFETY: valid component and out pointer.
        assert_eq!(unsafe { f(self.c, &mut s) }, OK);
        s
    }
    pub fn set_state(&self, s: *mut c_void) -> Status {
        let f: unsafe extern "C" fn(*mut c_void, *mut c_void) -> Status =
            self.lib.sym("fmi2SetFMUstate");
        // SAFETY: s is a state from this library (or deliberately bad, which the FMU checks).
        unsafe { f(self.c, s) }
    }
    pub fn free_state(&self, mut s: *mut c_void) -> Status {
        let f: unsafe extern "C" fn(*mut c_void, *mut *mut c_void) -> Status =
            self.lib.sym("fmi2FreeFMUstate");
        // SAFETY: s is a state from this library.
        let r = unsafe { f(self.c, &mut s) };
        assert!(s.is_null());
        r
    }
    /// fmi2FreeFMUstate with whatever handle, returning the status and the slot afterwards.
    pub fn free_state_raw(&self, mut s: *mut c_void) -> (Status, *mut c_void) {
        let f: unsafe extern "C" fn(*mut c_void, *mut *mut c_void) -> Status =
            self.lib.sym("fmi2FreeFMUstate");
        // SAFETY: a valid slot; the handle in it is only compared by the FMU, never read.
        let r = unsafe { f(self.c, &mut s) };
        (r, s)
    }
    pub fn serialize(&self, s: *mut c_void) -> Vec<u8> {
        let fs: unsafe extern "C" fn(*mut c_void, *mut c_void, *mut usize) -> Status =
            self.lib.sym("fmi2SerializedFMUstateSize");
        let f: unsafe extern "C" fn(*mut c_void, *mut c_void, *mut c_char, usize) -> Status =
            self.lib.sym("fmi2SerializeFMUstate");
        let mut n = 0usize;
        // SAFETY: valid component, state and buffers of the stated sizes.
        unsafe {
            assert_eq!(fs(self.c, s, &mut n), OK);
            let mut buf = vec![0u8; n];
            assert_eq!(f(self.c, s, buf.as_mut_ptr() as *mut c_char, n), OK);
            buf
        }
    }
    pub fn deserialize(&self, bytes: &[u8]) -> (Status, *mut c_void) {
        let f: unsafe extern "C" fn(*mut c_void, *const c_char, usize, *mut *mut c_void) -> Status =
            self.lib.sym("fmi2DeSerializeFMUstate");
        let mut s = std::ptr::null_mut();
        // SAFETY: valid component; buffer of bytes.len() bytes.
        let r = unsafe { f(self.c, bytes.as_ptr() as *const c_char, bytes.len(), &mut s) };
        (r, s)
    }
    pub fn last_successful_time(&self) -> (Status, f64) {
        let f: unsafe extern "C" fn(*mut c_void, c_int, *mut f64) -> Status =
            self.lib.sym("fmi2GetRealStatus");
        let mut t = f64::NAN;
        // SAFETY: valid component and out pointer.
        let s = unsafe { f(self.c, 2, &mut t) };
        (s, t)
    }
    pub fn call_me_function(&self) -> Status {
        let f: unsafe extern "C" fn(*mut c_void, f64) -> Status = self.lib.sym("fmi2SetTime");
        // SAFETY: valid component.
        unsafe { f(self.c, 0.0) }
    }
}

/// fmi2EventInfo.
#[repr(C)]
#[derive(Default, Debug)]
pub struct EventInfo {
    pub new_discrete_states_needed: c_int,
    pub terminate: c_int,
    pub nominals_changed: c_int,
    pub values_changed: c_int,
    pub next_event_time_defined: c_int,
    pub next_event_time: f64,
}

/// Model Exchange calls.
impl Fmu<'_> {
    pub fn enter_event_mode(&self) -> Status {
        self.simple("fmi2EnterEventMode")
    }
    pub fn enter_continuous_time_mode(&self) -> Status {
        self.simple("fmi2EnterContinuousTimeMode")
    }
    pub fn new_discrete_states(&self) -> (Status, EventInfo) {
        let f: unsafe extern "C" fn(*mut c_void, *mut EventInfo) -> Status =
            self.lib.sym("fmi2NewDiscreteStates");
        let mut info = EventInfo::default();
        // SAFETY: valid component and out struct.
        let s = unsafe { f(self.c, &mut info) };
        (s, info)
    }
    pub fn completed_integrator_step(&self) -> (Status, bool) {
        let f: unsafe extern "C" fn(*mut c_void, c_int, *mut c_int, *mut c_int) -> Status =
            self.lib.sym("fmi2CompletedIntegratorStep");
        let (mut ev, mut term) = (0, 0);
        // SAFETY: valid component and out pointers.
        let s = unsafe { f(self.c, 1, &mut ev, &mut term) };
        (s, ev != 0)
    }
    pub fn set_time(&self, t: f64) -> Status {
        let f: unsafe extern "C" fn(*mut c_void, f64) -> Status = self.lib.sym("fmi2SetTime");
        // SAFETY: valid component.
        unsafe { f(self.c, t) }
    }
    fn vec_call(&self, name: &str, x: &mut [f64]) -> Status {
        let f: unsafe extern "C" fn(*mut c_void, *mut f64, usize) -> Status = self.lib.sym(name);
        // SAFETY: valid component; an array of x.len() values.
        unsafe { f(self.c, x.as_mut_ptr(), x.len()) }
    }
    pub fn set_states(&self, x: &[f64]) -> Status {
        let f: unsafe extern "C" fn(*mut c_void, *const f64, usize) -> Status =
            self.lib.sym("fmi2SetContinuousStates");
        // SAFETY: valid component; an array of x.len() values.
        unsafe { f(self.c, x.as_ptr(), x.len()) }
    }
    pub fn states(&self, n: usize) -> (Status, Vec<f64>) {
        let mut x = vec![f64::NAN; n];
        (self.vec_call("fmi2GetContinuousStates", &mut x), x)
    }
    pub fn derivatives(&self, n: usize) -> (Status, Vec<f64>) {
        let mut x = vec![f64::NAN; n];
        (self.vec_call("fmi2GetDerivatives", &mut x), x)
    }
    pub fn indicators(&self, n: usize) -> (Status, Vec<f64>) {
        let mut x = vec![f64::NAN; n];
        (self.vec_call("fmi2GetEventIndicators", &mut x), x)
    }
    pub fn nominals(&self, n: usize) -> (Status, Vec<f64>) {
        let mut x = vec![f64::NAN; n];
        (
            self.vec_call("fmi2GetNominalsOfContinuousStates", &mut x),
            x,
        )
    }
}

impl Drop for Fmu<'_> {
    fn drop(&mut self) {
        let f: unsafe extern "C" fn(*mut c_void) = self.lib.sym("fmi2FreeInstance");
        // SAFETY: the component is live and freed once.
        unsafe { f(self.c) }
    }
}

/// A seeded xorshift64* generator for the bounded fuzz and mutation tests.
pub struct Rng(pub u64);

impl Rng {
    pub fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    pub fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}
