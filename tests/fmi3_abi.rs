//! The FMI 3.0 C ABI of the cdylib, driven as an importer would (libloading): early return and
//! event mode stop at the impacts the native solver finds, time and the event indicators are
//! variables, and bad calls are refused with FMI 3.0 messages.
#![allow(non_snake_case, unsafe_code)]

mod common;

use common::{library_path, Lib};
use shift_robot::fmu::schema::by_name;
use shift_robot::fmus::shift_robot::variables::VARIABLES;
use shift_robot::model::scenario::Process;
use shift_robot::model::{Settings, ShiftRobot};
use shift_robot::physics::default_resources_dir;
use std::ffi::{c_char, c_void, CStr, CString};
use std::sync::Mutex;

type Inst = *mut c_void;
type Logger = unsafe extern "C" fn(*mut c_void, i32, *const c_char, *const c_char);
type InstantiateCs = unsafe extern "C" fn(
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
type InstantiateMe = unsafe extern "C" fn(
    *const c_char,
    *const c_char,
    *const c_char,
    u8,
    u8,
    *mut c_void,
    Option<Logger>,
) -> Inst;
type EnterInit = unsafe extern "C" fn(Inst, u8, f64, f64, u8, f64) -> i32;
type Simple = unsafe extern "C" fn(Inst) -> i32;
type GetF64 = unsafe extern "C" fn(Inst, *const u32, usize, *mut f64, usize) -> i32;
type SetF64 = unsafe extern "C" fn(Inst, *const u32, usize, *const f64, usize) -> i32;
type SetBool = unsafe extern "C" fn(Inst, *const u32, usize, *const u8, usize) -> i32;
type GetI32 = unsafe extern "C" fn(Inst, *const u32, usize, *mut i32, usize) -> i32;
type GetI8 = unsafe extern "C" fn(Inst, *const u32, usize, *mut i8, usize) -> i32;
type DoStep = unsafe extern "C" fn(Inst, f64, f64, u8, *mut u8, *mut u8, *mut u8, *mut f64) -> i32;
type Update =
    unsafe extern "C" fn(Inst, *mut u8, *mut u8, *mut u8, *mut u8, *mut u8, *mut f64) -> i32;
type Indicators = unsafe extern "C" fn(Inst, *mut f64, usize) -> i32;
type Free = unsafe extern "C" fn(Inst);

const OK: i32 = 0;
const ERROR: i32 = 3;

/// The messages an instance logged (the environment pointer is a `&Mutex<Vec<String>>`).
unsafe extern "C" fn logger(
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

struct Fmi3 {
    lib: Lib,
}

fn token() -> CString {
    CString::new(shift_robot::fmi3::xml::instantiation_token::<ShiftRobot>()).unwrap()
}

fn resources() -> CString {
    CString::new(format!("{}/", default_resources_dir().display())).unwrap()
}

fn vr(name: &str) -> u32 {
    by_name(VARIABLES, name).unwrap().vr
}

impl Fmi3 {
    fn new() -> Fmi3 {
        assert!(library_path().exists());
        Fmi3 { lib: Lib::load() }
    }

    fn cs(
        &self,
        log: &Mutex<Vec<(i32, String)>>,
        token: &CStr,
        event_mode: bool,
        early: bool,
    ) -> Inst {
        let f: InstantiateCs = self.lib.sym("fmi3InstantiateCoSimulation");
        let name = CString::new("cs").unwrap();
        // SAFETY: valid strings and the test's logger and environment, which outlive the instance.
        unsafe {
            f(
                name.as_ptr(),
                token.as_ptr(),
                resources().as_ptr(),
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

    fn call(&self, name: &str, i: Inst) -> i32 {
        let f: Simple = self.lib.sym(name);
        // SAFETY: a live instance.
        unsafe { f(i) }
    }

    fn init(&self, i: Inst, phi0: f64) {
        let set: SetF64 = self.lib.sym("fmi3SetFloat64");
        let enter: EnterInit = self.lib.sym("fmi3EnterInitializationMode");
        // SAFETY: a live instance and arrays of one element.
        unsafe {
            assert_eq!(set(i, &vr("phi0"), 1, &phi0, 1), OK);
            assert_eq!(enter(i, 0, 0.0, 0.0, 0, 0.0), OK);
        }
        assert_eq!(self.call("fmi3ExitInitializationMode", i), OK);
    }

    fn f64(&self, i: Inst, vr: u32) -> f64 {
        let get: GetF64 = self.lib.sym("fmi3GetFloat64");
        let mut v = f64::NAN;
        // SAFETY: a live instance and arrays of one element.
        assert_eq!(unsafe { get(i, &vr, 1, &mut v, 1) }, OK);
        v
    }

    fn i32(&self, i: Inst, vr: u32) -> i32 {
        let get: GetI32 = self.lib.sym("fmi3GetInt32");
        let mut v = 0;
        // SAFETY: a live instance and arrays of one element.
        assert_eq!(unsafe { get(i, &vr, 1, &mut v, 1) }, OK);
        v
    }

    /// Event mode's service: update until no more is needed, then back to step mode.
    fn serve_event(&self, i: Inst) {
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

    fn free(&self, i: Inst) {
        let f: Free = self.lib.sym("fmi3FreeInstance");
        // SAFETY: a live instance, freed once.
        unsafe { f(i) }
    }
}

/// The limit block at 72.5 deg lever angle in ND: the lever hits it twice (a secondary collision).
fn block_joint_angle() -> f64 {
    let cfg = shift_robot::model::Config::default();
    let phi0 = Process::ND.phi0();
    shift_robot::model::scenario::joint_angle_for_lever(&cfg, phi0, 72.5f64.to_radians())
}

/// The native solver's impact times in ND: the events after which an impact count rose.
fn native_impacts(t_end: f64) -> Vec<f64> {
    let mut s = Settings::default();
    s.config.phi0 = Process::ND.phi0();
    s.config.limit_block_enabled = true;
    s.config.limit_block_joint_angle = block_joint_angle();
    let mut m = s.build(&default_resources_dir()).unwrap();
    let mut out = Vec::new();
    let hits = |m: &ShiftRobot| m.state().lock_hits + m.state().limit_hits;
    loop {
        let before = hits(&m);
        match m.advance_to_event(t_end).unwrap() {
            Some(t) if hits(&m) > before => out.push(t),
            Some(_) => {}
            None => break,
        }
    }
    out
}

#[test]
fn early_return_and_event_mode_stop_the_steps_at_the_impacts_the_native_solver_finds() {
    let want = native_impacts(1.0);
    assert!(
        want.len() >= 2,
        "the lever hits the block more than once: {want:?}"
    );
    let fmi = Fmi3::new();
    let log = Mutex::new(Vec::new());
    let i = fmi.cs(&log, &token(), true, true);
    assert!(!i.is_null(), "{:?}", log.lock().unwrap());
    let set: SetF64 = fmi.lib.sym("fmi3SetFloat64");
    let set_b: SetBool = fmi.lib.sym("fmi3SetBoolean");
    // SAFETY: a live instance and arrays of one element.
    unsafe {
        assert_eq!(set_b(i, &vr("limit_block_enabled"), 1, &1u8, 1), OK);
        assert_eq!(
            set(
                i,
                &vr("limit_block_joint_angle"),
                1,
                &block_joint_angle(),
                1
            ),
            OK
        );
    }
    fmi.init(i, Process::ND.phi0());
    fmi.serve_event(i); // with event mode used, initialization ends in event mode
    let step: DoStep = fmi.lib.sym("fmi3DoStep");
    let (mut t, mut got, mut hits) = (0.0, Vec::new(), 0);
    while t < 1.0 - 1e-12 {
        let (mut ev, mut term, mut early, mut last) = (0u8, 0u8, 0u8, 0.0);
        // SAFETY: a live instance and writable results.
        let s = unsafe {
            step(
                i,
                t,
                0.1f64.min(1.0 - t),
                0,
                &mut ev,
                &mut term,
                &mut early,
                &mut last,
            )
        };
        assert_eq!((s, term), (OK, 0));
        if early != 0 {
            assert!(last < t + 0.1 && last > t, "early return inside the step");
            assert_eq!(
                ev, 1,
                "with event mode used, the FMU asks for it at the event"
            );
            let now = fmi.i32(i, vr("lock_hits")) + fmi.i32(i, vr("limit_hits"));
            if now > hits {
                got.push(last);
                hits = now;
            }
            assert_eq!(fmi.call("fmi3EnterEventMode", i), OK);
            // at the event, time is the event's
            assert_eq!(fmi.f64(i, 0), last);
            fmi.serve_event(i);
        }
        t = last;
    }
    assert_eq!(got.len(), want.len(), "{got:?} against {want:?}");
    for (g, w) in got.iter().zip(&want) {
        assert!((g - w).abs() < 1e-9, "impact at {g} against the native {w}");
    }
    fmi.free(i);
}

#[test]
fn without_early_return_the_steps_end_on_the_grid_as_in_fmi2() {
    let fmi = Fmi3::new();
    let log = Mutex::new(Vec::new());
    let i = fmi.cs(&log, &token(), false, false);
    fmi.init(i, Process::ND.phi0());
    let step: DoStep = fmi.lib.sym("fmi3DoStep");
    let mut t = 0.0;
    for _ in 0..10 {
        let (mut ev, mut term, mut early, mut last) = (0u8, 0u8, 0u8, 0.0);
        // SAFETY: a live instance and writable results.
        assert_eq!(
            unsafe { step(i, t, 0.1, 0, &mut ev, &mut term, &mut early, &mut last) },
            OK
        );
        assert_eq!((ev, term, early), (0, 0, 0));
        assert_eq!(last, t + 0.1);
        t = last;
    }
    // event mode was not chosen: it is refused
    assert_eq!(fmi.call("fmi3EnterEventMode", i), ERROR);
    assert!(log
        .lock()
        .unwrap()
        .last()
        .unwrap()
        .1
        .contains("eventModeUsed = false"));
    fmi.free(i);
}

#[test]
fn bad_calls_are_refused_in_fmi3_words_and_the_instance_stays_usable() {
    let fmi = Fmi3::new();
    let log = Mutex::new(Vec::new());
    let bad = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    assert!(fmi.cs(&log, &bad, false, false).is_null());
    assert!(
        log.lock().unwrap()[0].1.contains("instantiationToken"),
        "{:?}",
        log.lock().unwrap()
    );
    let i = fmi.cs(&log, &token(), false, false);
    let step: DoStep = fmi.lib.sym("fmi3DoStep");
    let (mut ev, mut term, mut early, mut last) = (0u8, 0u8, 0u8, 0.0);
    // SAFETY: a live instance and writable results.
    assert_eq!(
        unsafe { step(i, 0.0, 0.1, 0, &mut ev, &mut term, &mut early, &mut last) },
        ERROR
    );
    fmi.init(i, Process::RN.phi0());
    let get: GetF64 = fmi.lib.sym("fmi3GetFloat64");
    let vrs = [vr("phi1"), vr("phi1_dot")];
    let mut out = [0.0; 2];
    // SAFETY: a live instance; the value array holds 2 elements, 1 is declared
    assert_eq!(
        unsafe { get(i, vrs.as_ptr(), 2, out.as_mut_ptr(), 1) },
        ERROR
    );
    let get8: GetI8 = fmi.lib.sym("fmi3GetInt8");
    let mut b = 0i8;
    // SAFETY: a live instance and arrays of one element.
    assert_eq!(unsafe { get8(i, &vrs[0], 1, &mut b, 1) }, ERROR);
    // SAFETY: no value references: nothing to refuse.
    assert_eq!(
        unsafe { get8(i, std::ptr::null(), 0, std::ptr::null_mut(), 0) },
        OK
    );
    let texts: Vec<String> = log.lock().unwrap().iter().map(|m| m.1.clone()).collect();
    assert!(
        texts.iter().any(|t| t
            .contains("fmi3DoStep: illegal call sequence: not allowed in state `instantiated`")),
        "{texts:?}"
    );
    assert!(texts.iter().any(|t| t.contains("nValues = 1")), "{texts:?}");
    assert!(texts.iter().any(|t| t.contains("fmi3GetInt8")), "{texts:?}");
    assert!(
        texts.iter().all(|t| !t.contains("fmi2")),
        "FMI 2.0 names leaked: {texts:?}"
    );
    // still usable
    for k in 0..10 {
        // SAFETY: a live instance and writable results.
        let s = unsafe {
            step(
                i,
                k as f64 * 0.1,
                0.1,
                0,
                &mut ev,
                &mut term,
                &mut early,
                &mut last,
            )
        };
        assert_eq!(s, OK);
    }
    assert_eq!(fmi.i32(i, vr("gear")), 2);
    fmi.free(i);
}

#[test]
fn model_exchange_event_indicators_are_float64_variables_too() {
    let fmi = Fmi3::new();
    let log: Mutex<Vec<(i32, String)>> = Mutex::new(Vec::new());
    let f: InstantiateMe = fmi.lib.sym("fmi3InstantiateModelExchange");
    let name = CString::new("me").unwrap();
    // SAFETY: valid strings and the test's logger and environment.
    let i = unsafe {
        f(
            name.as_ptr(),
            token().as_ptr(),
            resources().as_ptr(),
            0,
            0,
            &log as *const _ as *mut c_void,
            Some(logger),
        )
    };
    assert!(!i.is_null(), "{:?}", log.lock().unwrap());
    fmi.init(i, Process::ND.phi0());
    let ind: Indicators = fmi.lib.sym("fmi3GetEventIndicators");
    let mut z = [0.0; shift_robot::model::EVENT_INDICATORS];
    // SAFETY: a live instance and a writable array of the declared length.
    assert_eq!(unsafe { ind(i, z.as_mut_ptr(), z.len()) }, OK);
    for (k, zk) in z.iter().enumerate() {
        let v = fmi.f64(i, shift_robot::fmi3::xml::EVENT_INDICATOR_VR + k as u32);
        assert_eq!(v, *zk, "event_indicator_{}", k + 1);
    }
    assert_eq!(fmi.f64(i, 0), 0.0, "time");
    fmi.free(i);
}
