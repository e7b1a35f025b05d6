//! The FMI 3.0 side of the test harness: the function-pointer types of `fmi3Functions.h` the
//! tests call, a logger that collects messages, and [`Fmi3`]: the binary of a model (its
//! instantiation token and resource path) with helpers to instantiate, initialize, read and
//! serve events, as an importer would. The library is loaded by `common`.
#![allow(dead_code, non_snake_case, unsafe_code)]

use crate::common::{self, Lib};
use shift_robot::fmu::FmuModel;
use std::ffi::{c_char, c_void, CStr, CString};
use std::sync::Mutex;

pub type Inst = *mut c_void;
pub type Logger = unsafe extern "C" fn(*mut c_void, i32, *const c_char, *const c_char);
pub type InstantiateCs = unsafe extern "C" fn(
    *const c_char,
    *const c_char,
    *const c_char,
    u8,
    u8,
    u8,
    u8,
    *const u32,
    usize,
    *mut c_void,
    Option<Logger>,
    Option<unsafe extern "C" fn()>,
) -> Inst;
pub type InstantiateMe = unsafe extern "C" fn(
    *const c_char,
    *const c_char,
    *const c_char,
    u8,
    u8,
    *mut c_void,
    Option<Logger>,
) -> Inst;
pub type EnterInit = unsafe extern "C" fn(Inst, u8, f64, f64, u8, f64) -> i32;
pub type Simple = unsafe extern "C" fn(Inst) -> i32;
pub type GetF64 = unsafe extern "C" fn(Inst, *const u32, usize, *mut f64, usize) -> i32;
pub type SetF64 = unsafe extern "C" fn(Inst, *const u32, usize, *const f64, usize) -> i32;
pub type SetBool = unsafe extern "C" fn(Inst, *const u32, usize, *const u8, usize) -> i32;
pub type GetI32 = unsafe extern "C" fn(Inst, *const u32, usize, *mut i32, usize) -> i32;
pub type GetI8 = unsafe extern "C" fn(Inst, *const u32, usize, *mut i8, usize) -> i32;
pub type GetU64 = unsafe extern "C" fn(Inst, *const u32, usize, *mut u64, usize) -> i32;
pub type DoStep =
    unsafe extern "C" fn(Inst, f64, f64, u8, *mut u8, *mut u8, *mut u8, *mut f64) -> i32;
pub type Update =
    unsafe extern "C" fn(Inst, *mut u8, *mut u8, *mut u8, *mut u8, *mut u8, *mut f64) -> i32;
pub type Completed = unsafe extern "C" fn(Inst, u8, *mut u8, *mut u8) -> i32;
pub type SetTime = unsafe extern "C" fn(Inst, f64) -> i32;
pub type Array = unsafe extern "C" fn(Inst, *mut f64, usize) -> i32;
pub type SetArray = unsafe extern "C" fn(Inst, *const f64, usize) -> i32;
pub type GetState = unsafe extern "C" fn(Inst, *mut *mut c_void) -> i32;
pub type SetState = unsafe extern "C" fn(Inst, *mut c_void) -> i32;
pub type StateSize = unsafe extern "C" fn(Inst, *mut c_void, *mut usize) -> i32;
pub type Serialize = unsafe extern "C" fn(Inst, *mut c_void, *mut u8, usize) -> i32;
pub type Deserialize = unsafe extern "C" fn(Inst, *const u8, usize, *mut *mut c_void) -> i32;
pub type Free = unsafe extern "C" fn(Inst);

pub const OK: i32 = 0;
pub const ERROR: i32 = 3;

/// The messages an instance logged (the environment pointer is a `&Mutex<Vec<(i32, String)>>`).
pub unsafe extern "C" fn logger(
    env: *mut c_void,
    status: i32,
    _cat: *const c_char,
    msg: *const c_char,
) {
    // SAFETY: env is the Mutex the test passed; msg is a NUL-terminated string for this call.
    unsafe {
        let log = &*(env as *const Mutex<Vec<(i32, String)>>);
        let text = CStr::from_ptr(msg).to_string_lossy().into_owned();
        log.lock().unwrap().push((status, text));
    }
}

/// The collected messages of one instance.
pub type Log = Mutex<Vec<(i32, String)>>;

/// The FMI 3.0 functions of one model's binary.
pub struct Fmi3 {
    pub lib: Lib,
    pub token: CString,
    pub resources: CString,
}

impl Fmi3 {
    /// The ShiftRobot binary, with the repository's resources.
    pub fn new() -> Fmi3 {
        Fmi3::of::<shift_robot::model::ShiftRobot>()
    }

    /// The binary of model `M`.
    pub fn of<M: FmuModel>() -> Fmi3 {
        Fmi3 {
            lib: Lib::of(common::model::<M>()),
            token: CString::new(shift_robot::fmi3::xml::instantiation_token::<M>()).unwrap(),
            resources: CString::new(format!("{}/resources/", env!("CARGO_MANIFEST_DIR"))).unwrap(),
        }
    }

    pub fn vr(&self, name: &str) -> u32 {
        self.lib.vr(name)
    }

    /// A Co-Simulation instance (NULL if refused) with the given token.
    pub fn cs_with(&self, log: &Log, token: &CStr, event_mode: bool, early: bool) -> Inst {
        let f: InstantiateCs = self.lib.sym("fmi3InstantiateCoSimulation");
        let name = CString::new("cs").unwrap();
        // SAFETY: valid strings and the test's logger and environment, which outlive the instance.
        unsafe {
            f(
                name.as_ptr(),
                token.as_ptr(),
                self.resources.as_ptr(),
                0,
                0,
                event_mode as u8,
                early as u8,
                std::ptr::null(),
                0,
                log as *const _ as *mut c_void,
                Some(logger),
                None,
            )
        }
    }

    /// A Co-Simulation instance of this model.
    pub fn cs(&self, log: &Log, event_mode: bool, early: bool) -> Inst {
        let i = self.cs_with(log, &self.token, event_mode, early);
        assert!(!i.is_null(), "{:?}", log.lock().unwrap());
        i
    }

    /// A Model Exchange instance of this model.
    pub fn me(&self, log: &Log) -> Inst {
        let f: InstantiateMe = self.lib.sym("fmi3InstantiateModelExchange");
        let name = CString::new("me").unwrap();
        // SAFETY: valid strings and the test's logger and environment, which outlive the instance.
        let i = unsafe {
            f(
                name.as_ptr(),
                self.token.as_ptr(),
                self.resources.as_ptr(),
                0,
                0,
                log as *const _ as *mut c_void,
                Some(logger),
            )
        };
        assert!(!i.is_null(), "{:?}", log.lock().unwrap());
        i
    }

    pub fn call(&self, name: &str, i: Inst) -> i32 {
        let f: Simple = self.lib.sym(name);
        // SAFETY: a live instance.
        unsafe { f(i) }
    }

    pub fn set_f64(&self, i: Inst, name: &str, v: f64) -> i32 {
        let set: SetF64 = self.lib.sym("fmi3SetFloat64");
        // SAFETY: a live instance and arrays of one element.
        unsafe { set(i, &self.vr(name), 1, &v, 1) }
    }

    pub fn set_bool(&self, i: Inst, name: &str, v: bool) -> i32 {
        let set: SetBool = self.lib.sym("fmi3SetBoolean");
        // SAFETY: a live instance and arrays of one element.
        unsafe { set(i, &self.vr(name), 1, &(v as u8), 1) }
    }

    /// Enter initialization at time 0: the status.
    pub fn enter_init(&self, i: Inst) -> i32 {
        let enter: EnterInit = self.lib.sym("fmi3EnterInitializationMode");
        // SAFETY: a live instance.
        unsafe { enter(i, 0, 0.0, 0.0, 0, 0.0) }
    }

    /// Enter and exit initialization at time 0.
    pub fn init(&self, i: Inst) {
        assert_eq!(self.enter_init(i), OK);
        assert_eq!(self.call("fmi3ExitInitializationMode", i), OK);
    }

    pub fn f64(&self, i: Inst, vr: u32) -> f64 {
        let get: GetF64 = self.lib.sym("fmi3GetFloat64");
        let mut v = f64::NAN;
        // SAFETY: a live instance and arrays of one element.
        assert_eq!(unsafe { get(i, &vr, 1, &mut v, 1) }, OK);
        v
    }

    pub fn i32(&self, i: Inst, vr: u32) -> i32 {
        let get: GetI32 = self.lib.sym("fmi3GetInt32");
        let mut v = 0;
        // SAFETY: a live instance and arrays of one element.
        assert_eq!(unsafe { get(i, &vr, 1, &mut v, 1) }, OK);
        v
    }

    /// One DoStep: (status, event handling needed, early return, last successful time).
    pub fn step(&self, i: Inst, t: f64, h: f64) -> (i32, bool, bool, f64) {
        let step: DoStep = self.lib.sym("fmi3DoStep");
        let (mut ev, mut term, mut early, mut last) = (0u8, 0u8, 0u8, 0.0);
        // SAFETY: a live instance and writable results.
        let s = unsafe { step(i, t, h, 0, &mut ev, &mut term, &mut early, &mut last) };
        (s, ev != 0, early != 0, last)
    }

    /// Event mode's service: update until no more is needed, then back to step mode.
    pub fn serve_event(&self, i: Inst) {
        let update: Update = self.lib.sym("fmi3UpdateDiscreteStates");
        let (mut need, mut term, mut nom, mut val, mut def, mut next) = (1, 0, 0, 0, 0, 0.0);
        while need != 0 {
            // SAFETY: a live instance and writable results.
            let s = unsafe {
                update(
                    i, &mut need, &mut term, &mut nom, &mut val, &mut def, &mut next,
                )
            };
            assert_eq!((s, term), (OK, 0));
        }
        assert_eq!(self.call("fmi3EnterStepMode", i), OK);
    }

    /// The serialized bytes of the instance's current state (the state freed again).
    pub fn serialize(&self, i: Inst) -> Vec<u8> {
        let (get, size, ser, free): (GetState, StateSize, Serialize, GetState) = (
            self.lib.sym("fmi3GetFMUState"),
            self.lib.sym("fmi3SerializedFMUStateSize"),
            self.lib.sym("fmi3SerializeFMUState"),
            self.lib.sym("fmi3FreeFMUState"),
        );
        let mut s: *mut c_void = std::ptr::null_mut();
        let mut n = 0usize;
        // SAFETY: a live instance, a state handle it handed out, a buffer of n bytes.
        unsafe {
            assert_eq!(get(i, &mut s), OK);
            assert_eq!(size(i, s, &mut n), OK);
            let mut buf = vec![0u8; n];
            assert_eq!(ser(i, s, buf.as_mut_ptr(), n), OK);
            assert_eq!(free(i, &mut s), OK);
            buf
        }
    }

    /// Deserialize `bytes` into instance `i` and restore it; the status of each call.
    pub fn restore(&self, i: Inst, bytes: &[u8]) -> (i32, i32) {
        let (de, set, free): (Deserialize, SetState, GetState) = (
            self.lib.sym("fmi3DeserializeFMUState"),
            self.lib.sym("fmi3SetFMUState"),
            self.lib.sym("fmi3FreeFMUState"),
        );
        let mut s: *mut c_void = std::ptr::null_mut();
        // SAFETY: a live instance, a buffer of its length, a handle the instance handed out.
        unsafe {
            let a = de(i, bytes.as_ptr(), bytes.len(), &mut s);
            if a != OK {
                return (a, ERROR);
            }
            let b = set(i, s);
            free(i, &mut s);
            (a, b)
        }
    }

    pub fn free(&self, i: Inst) {
        let f: Free = self.lib.sym("fmi3FreeInstance");
        // SAFETY: a live instance, freed once.
        unsafe { f(i) }
    }
}
