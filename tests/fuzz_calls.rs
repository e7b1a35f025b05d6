//! A seeded, bounded fuzz of the FMI 2.0 C ABI: random sequences of every function, with valid
//! and invalid arguments (NaN, infinities, huge values, unknown value references, freed and
//! made-up state handles, NULL arrays), over several instances of both interfaces. It asserts
//! that nothing crashes, that every status is an fmi2Status and none fmi2Fatal, that no call returns fmi2OK with a
//! non-finite value, and the documented status of the illegal calls it can tell apart.

mod common;
use common::*;
use std::ffi::{c_char, c_int, c_void, CString};

/// The fuzz's values: special and ordinary reals.
trait Reals {
    fn real(&mut self) -> f64;
}

impl Reals for Rng {
    fn real(&mut self) -> f64 {
        match self.below(10) {
            0 => f64::NAN,
            1 => f64::INFINITY,
            2 => -f64::INFINITY,
            3 => 1e300,
            4 => -1e-300,
            5 => 0.0,
            _ => (self.next() as f64 / u64::MAX as f64) * 4.0 - 2.0,
        }
    }
}

#[derive(Clone, Copy, PartialEq, Debug)]
enum Phase {
    Instantiated,
    Init,
    Running,
    Terminated,
    /// After a failed call we no longer know the state exactly.
    Unknown,
}

struct Slot<'a> {
    fmu: Fmu<'a>,
    me: bool,
    phase: Phase,
    time: f64,
}

impl Slot<'_> {
    /// A call returned OK: if the phase is known, it must be `want`.
    fn expect(&self, want: Phase, function: &str) {
        if self.phase != Phase::Unknown {
            assert_eq!(
                self.phase, want,
                "{function} returned OK in {:?}",
                self.phase
            );
        }
    }
}

/// No call returns fmi2Fatal: nothing an importer does is fatal for the instance.
const STATUSES: std::ops::RangeInclusive<c_int> = 0..=3;

#[test]
fn random_call_sequences_never_crash_never_return_ok_with_non_finite_values() {
    let lib = Lib::load();
    let uri = resources_uri();
    let mut rng = Rng(0x5eed_1234_abcd_0001);
    let reals: Vec<u32> = [
        "phi0",
        "x",
        "y",
        "rel_tol",
        "l1",
        "detent_k",
        "restitution",
        "phi1",
        "phi1_dot",
        "energy",
        "settle_time",
        "friction_power",
    ]
    .iter()
    .map(|n| vr(n))
    .chain([9999])
    .collect();
    let bools: Vec<u32> = ["locked", "robot_attached", "settled", "gear_skip"]
        .iter()
        .map(|n| vr(n))
        .chain([9998])
        .collect();
    let ints: Vec<u32> = ["gear", "limit_hits"]
        .iter()
        .map(|n| vr(n))
        .chain([9997])
        .collect();
    let mut slots: Vec<Slot> = Vec::new();
    let mut handles: Vec<*mut c_void> = vec![
        std::ptr::dangling_mut::<c_void>(),
        0xdead_beef_usize as *mut c_void,
    ];
    let mut calls = 0;
    let mut ok_by_op = [0usize; 23];
    while calls < 100_000 {
        calls += 1;
        if slots.is_empty() || (slots.len() < 3 && rng.below(200) == 0) {
            let me = rng.below(2) == 0;
            let good = rng.below(10) > 0;
            let g = if good {
                guid()
            } else {
                "{not-the-guid}".to_string()
            };
            let (f, _) =
                lib.instantiate_with("fuzz", if me { 0 } else { 1 }, &g, Some(&uri), false);
            assert_eq!(
                f.is_some(),
                good,
                "instantiate with a wrong GUID returns NULL"
            );
            if let Some(fmu) = f {
                slots.push(Slot {
                    fmu,
                    me,
                    phase: Phase::Instantiated,
                    time: 0.0,
                });
            }
            continue;
        }
        let i = rng.below(slots.len());
        let s = &mut slots[i];
        let c = s.fmu.c;
        // four calls in ten follow the legal sequence for the phase, with valid arguments, so
        // that the instances get far into their runs; the rest are anything
        let guided = rng.below(10) < 4;
        let op = match (guided, s.phase, s.me) {
            (true, Phase::Instantiated, _) => 1,
            (true, Phase::Init, _) => 2,
            (true, Phase::Running, false) => 5,
            (true, Phase::Running, true) => 20 + rng.below(2),
            (true, Phase::Terminated | Phase::Unknown, _) => 4,
            _ => rng.below(23),
        };
        let status: c_int = match op {
            0 => {
                if rng.below(50) == 0 {
                    slots.swap_remove(i); // fmi2FreeInstance, with whatever states it holds
                    continue;
                }
                let f: unsafe extern "C" fn(*mut c_void, c_int, f64, f64, c_int, f64) -> c_int =
                    lib.sym("fmi2SetupExperiment");
                let (tol, start, stop) = (
                    rng.real(),
                    if rng.below(2) == 0 { 0.0 } else { rng.real() },
                    rng.real(),
                );
                // SAFETY: a live component; scalar arguments.
                let st = unsafe {
                    f(
                        c,
                        rng.below(2) as c_int,
                        tol,
                        start,
                        rng.below(2) as c_int,
                        stop,
                    )
                };
                if st == OK {
                    s.expect(Phase::Instantiated, "fmi2SetupExperiment");
                    s.time = start;
                }
                st
            }
            1 => {
                let st = s.fmu.enter_init();
                if st == OK {
                    s.expect(Phase::Instantiated, "fmi2EnterInitializationMode");
                    s.phase = Phase::Init;
                }
                st
            }
            2 => {
                let st = s.fmu.exit_init();
                if st == OK {
                    s.expect(Phase::Init, "fmi2ExitInitializationMode");
                    s.phase = Phase::Running;
                }
                st
            }
            3 => {
                let st = s.fmu.terminate();
                if st == OK {
                    s.phase = Phase::Terminated;
                }
                st
            }
            4 => {
                let st = s.fmu.reset();
                if st == OK {
                    s.phase = Phase::Instantiated;
                    s.time = 0.0;
                }
                st
            }
            5..=7 => {
                let t = if guided || rng.below(4) > 0 {
                    s.time
                } else {
                    rng.real()
                };
                let h = if guided || rng.below(4) > 0 {
                    1e-3 * (1 + rng.below(20)) as f64
                } else {
                    rng.real()
                };
                let st = s.fmu.do_step(t, h);
                if st == OK {
                    assert!(!s.me, "fmi2DoStep OK on a Model Exchange instance");
                    s.expect(Phase::Running, "fmi2DoStep");
                    s.phase = Phase::Running;
                    s.time = t + h;
                }
                st
            }
            8 | 9 => {
                let n = 1 + rng.below(4);
                let vrs: Vec<u32> = (0..n).map(|_| reals[rng.below(reals.len())]).collect();
                let vals: Vec<f64> = (0..n).map(|_| rng.real()).collect();
                let st = s.fmu.set_reals(&vrs, &vals);
                if st == OK {
                    assert!(
                        vals.iter().all(|v| v.is_finite()),
                        "a non-finite value was accepted"
                    );
                }
                st
            }
            10 | 11 => {
                let n = 1 + rng.below(4);
                let vrs: Vec<u32> = (0..n).map(|_| reals[rng.below(reals.len())]).collect();
                let (st, vals) = s.fmu.get_reals(&vrs);
                if st == OK {
                    assert!(
                        vals.iter().all(|v| v.is_finite()),
                        "fmi2GetReal OK with {vals:?}"
                    );
                    assert_ne!(
                        s.phase,
                        Phase::Instantiated,
                        "fmi2GetReal before initialization"
                    );
                }
                st
            }
            12 => {
                let f: unsafe extern "C" fn(*mut c_void, *const u32, usize, *mut c_int) -> c_int =
                    lib.sym(if rng.below(2) == 0 {
                        "fmi2GetBoolean"
                    } else {
                        "fmi2GetInteger"
                    });
                let table = if rng.below(2) == 0 { &bools } else { &ints };
                let v = [table[rng.below(table.len())]];
                let mut out = [0 as c_int];
                // SAFETY: arrays of one element.
                unsafe { f(c, v.as_ptr(), 1, out.as_mut_ptr()) }
            }
            13 => {
                let f: unsafe extern "C" fn(*mut c_void, *const u32, usize, *const c_int) -> c_int =
                    lib.sym("fmi2SetBoolean");
                let v = [bools[rng.below(bools.len())]];
                let b = [rng.below(3) as c_int];
                // SAFETY: arrays of one element.
                unsafe { f(c, v.as_ptr(), 1, b.as_ptr()) }
            }
            14 => {
                let f: unsafe extern "C" fn(
                    *mut c_void,
                    *const u32,
                    usize,
                    *const *const c_char,
                ) -> c_int = lib.sym("fmi2SetString");
                let names = [
                    "detent_profile.csv",
                    "",
                    "/dev/zero",
                    "no_such_file.csv",
                    "/",
                ];
                let text = CString::new(names[rng.below(names.len())]).unwrap();
                let v = [vr("detent_profile")];
                let p = [text.as_ptr()];
                // SAFETY: arrays of one element, a NUL-terminated string.
                unsafe { f(c, v.as_ptr(), 1, p.as_ptr()) }
            }
            15 => {
                // NULL arrays with a length: refused, never read
                let f: unsafe extern "C" fn(*mut c_void, *const u32, usize, *mut f64) -> c_int =
                    lib.sym("fmi2GetReal");
                // SAFETY: NULL pointers with a length are what the FMU must refuse.
                let st = unsafe { f(c, std::ptr::null(), 3, std::ptr::null_mut()) };
                assert_ne!(st, OK);
                st
            }
            16 => {
                let f: unsafe extern "C" fn(*mut c_void, *mut *mut c_void) -> c_int =
                    lib.sym("fmi2GetFMUstate");
                let mut h = std::ptr::null_mut();
                // SAFETY: a valid out slot.
                let st = unsafe { f(c, &mut h) };
                if st == OK {
                    handles.push(h);
                }
                st
            }
            17 => {
                let h = handles[rng.below(handles.len())];
                let st = s.fmu.set_state(h);
                if st == OK {
                    s.phase = Phase::Unknown;
                }
                st
            }
            18 => {
                let k = rng.below(handles.len());
                let (st, after) = s.fmu.free_state_raw(handles[k]);
                if st == OK {
                    assert!(after.is_null());
                }
                st
            }
            19 => {
                let f: unsafe extern "C" fn(*mut c_void, *mut c_void, *mut usize) -> c_int =
                    lib.sym("fmi2SerializedFMUstateSize");
                let mut n = 0usize;
                // SAFETY: a valid out pointer; the handle is only compared.
                unsafe { f(c, handles[rng.below(handles.len())], &mut n) }
            }
            22 => {
                // the rest of the ABI: logging, Integer set, String get, status queries, the
                // functions this FMU does not provide
                match rng.below(8) {
                    0 => {
                        let f: unsafe extern "C" fn(
                            *mut c_void,
                            c_int,
                            usize,
                            *const *const c_char,
                        ) -> c_int = lib.sym("fmi2SetDebugLogging");
                        let cats = [c"logEvents".as_ptr(), c"noSuchCategory".as_ptr()];
                        let n = rng.below(3);
                        // SAFETY: an array of n <= 2 NUL-terminated strings.
                        unsafe { f(c, rng.below(2) as c_int, n, cats.as_ptr()) }
                    }
                    1 => {
                        let f: unsafe extern "C" fn(
                            *mut c_void,
                            *const u32,
                            usize,
                            *const c_int,
                        ) -> c_int = lib.sym("fmi2SetInteger");
                        let v = [ints[rng.below(ints.len())]];
                        let x = [rng.next() as c_int];
                        // SAFETY: arrays of one element.
                        let st = unsafe { f(c, v.as_ptr(), 1, x.as_ptr()) };
                        assert_ne!(st, OK, "Integer variables are outputs");
                        st
                    }
                    2 => {
                        let f: unsafe extern "C" fn(
                            *mut c_void,
                            *const u32,
                            usize,
                            *mut *const c_char,
                        ) -> c_int = lib.sym("fmi2GetString");
                        let v = [if rng.below(2) == 0 {
                            vr("detent_profile")
                        } else {
                            9996
                        }];
                        let mut p = [std::ptr::null()];
                        // SAFETY: arrays of one element.
                        let st = unsafe { f(c, v.as_ptr(), 1, p.as_mut_ptr()) };
                        if st == OK {
                            assert!(!p[0].is_null());
                        }
                        st
                    }
                    3 => {
                        let f: unsafe extern "C" fn(*mut c_void, c_int, *mut c_int) -> c_int = lib
                            .sym(
                                [
                                    "fmi2GetStatus",
                                    "fmi2GetIntegerStatus",
                                    "fmi2GetBooleanStatus",
                                ][rng.below(3)],
                            );
                        let mut out = 0;
                        // SAFETY: a valid out pointer; any status kind.
                        unsafe { f(c, rng.below(5) as c_int, &mut out) }
                    }
                    4 => {
                        let f: unsafe extern "C" fn(*mut c_void, c_int, *mut f64) -> c_int =
                            lib.sym("fmi2GetRealStatus");
                        let mut out = 0.0;
                        // SAFETY: a valid out pointer.
                        let st = unsafe { f(c, rng.below(5) as c_int, &mut out) };
                        if st == OK {
                            assert!(out.is_finite());
                        }
                        st
                    }
                    5 => {
                        let f: unsafe extern "C" fn(*mut c_void) -> c_int =
                            lib.sym("fmi2CancelStep");
                        // SAFETY: a live component.
                        let st = unsafe { f(c) };
                        assert_ne!(st, OK, "no step is ever pending");
                        st
                    }
                    6 => {
                        let f: unsafe extern "C" fn(
                            *mut c_void,
                            *const u32,
                            usize,
                            *const u32,
                            usize,
                            *const f64,
                            *mut f64,
                        ) -> c_int = lib.sym("fmi2GetDirectionalDerivative");
                        let (u, k, dk, mut du) = ([vr("phi1")], [vr("x")], [1.0], [0.0]);
                        // SAFETY: arrays of one element.
                        let st = unsafe {
                            f(
                                c,
                                u.as_ptr(),
                                1,
                                k.as_ptr(),
                                1,
                                dk.as_ptr(),
                                du.as_mut_ptr(),
                            )
                        };
                        assert_ne!(st, OK, "directional derivatives are not provided");
                        st
                    }
                    _ => {
                        let f: unsafe extern "C" fn(
                            *mut c_void,
                            *const u32,
                            usize,
                            *const c_int,
                            *const f64,
                        ) -> c_int = lib.sym("fmi2SetRealInputDerivatives");
                        let g: unsafe extern "C" fn(
                            *mut c_void,
                            *const u32,
                            usize,
                            *const c_int,
                            *mut f64,
                        ) -> c_int = lib.sym("fmi2GetRealOutputDerivatives");
                        let (v, order, mut x) = ([vr("x")], [1 as c_int], [0.5]);
                        // SAFETY: arrays of one element.
                        let st = unsafe {
                            if rng.below(2) == 0 {
                                f(c, v.as_ptr(), 1, order.as_ptr(), x.as_ptr())
                            } else {
                                g(c, v.as_ptr(), 1, order.as_ptr(), x.as_mut_ptr())
                            }
                        };
                        assert_ne!(st, OK, "input and output derivatives are not provided");
                        st
                    }
                }
            }
            _ => {
                // Model Exchange functions, on both kinds of instance
                let st = match rng.below(8) {
                    7 => {
                        let (st, n) = s.fmu.nominals(3);
                        if st == OK {
                            assert!(n.iter().all(|v| v.is_finite() && *v > 0.0));
                        }
                        st
                    }
                    0 => s.fmu.set_time(rng.real()),
                    1 => s.fmu.set_states(&[
                        1.2 + 0.2 * rng.real().clamp(-2.0, 2.0),
                        rng.real(),
                        rng.real(),
                    ]),
                    2 => {
                        let (st, d) = s.fmu.derivatives(3);
                        if st == OK {
                            assert!(d.iter().all(|v| v.is_finite()), "derivatives {d:?}");
                        }
                        st
                    }
                    3 => {
                        let (st, z) = s.fmu.indicators(6);
                        if st == OK {
                            assert!(z.iter().all(|v| v.is_finite()), "indicators {z:?}");
                        }
                        st
                    }
                    4 => {
                        let (st, info) = s.fmu.new_discrete_states();
                        if st >= ERROR {
                            assert_eq!(info.terminate, 1, "terminateSimulation after an error");
                        }
                        st
                    }
                    5 => s.fmu.enter_event_mode(),
                    _ => s.fmu.enter_continuous_time_mode(),
                };
                if !s.me {
                    assert_ne!(
                        st, OK,
                        "a Model Exchange function on a Co-Simulation instance"
                    );
                } else if st == OK {
                    s.phase = Phase::Unknown;
                }
                st
            }
        };
        assert!(STATUSES.contains(&status), "status {status} from op {op}");
        if status == OK {
            ok_by_op[op] += 1;
        }
        if status >= ERROR && s_phase_matters(op) {
            if let Some(s) = slots.get_mut(i) {
                s.phase = Phase::Unknown;
            }
        }
    }
    // the sequences reached the interesting paths, not only refusals
    let steps: usize = ok_by_op[5..=7].iter().sum();
    let gets: usize = ok_by_op[10..=11].iter().sum();
    assert!(
        steps > 1000 && gets > 1000,
        "OK steps {steps}, OK reads {gets}"
    );
    assert!(
        ok_by_op[16] > 100 && ok_by_op[17] > 10,
        "states saved {} restored {}",
        ok_by_op[16],
        ok_by_op[17]
    );
    assert!(
        ok_by_op[20..].iter().sum::<usize>() > 100,
        "Model Exchange calls {:?}",
        &ok_by_op[20..]
    );
}

/// Calls whose failure may leave the instance in its error state.
fn s_phase_matters(op: usize) -> bool {
    matches!(op, 5..=7 | 17 | 20 | 21)
}
