//! A seeded, bounded fuzz of the FMI 3.0 C ABI, as tests/fuzz_calls.rs is of the FMI 2.0 one:
//! random sequences of the life cycle, stepping (with and without early return and event mode),
//! Model Exchange, getters and setters of every type, and FMU states, with valid and invalid
//! arguments (NaN, infinities, unknown value references, wrong counts, NULL arrays, made-up state
//! handles), over instances of both interfaces. Nothing may crash, every status is an
//! fmi3Status but fmi3Fatal, and no call returns fmi3OK with a non-finite Float64.
#![allow(non_snake_case, unsafe_code)]

mod common;
mod common3;

use common::Rng;
use common3::*;
use std::ffi::{c_void, CString};

const VRS: [u32; 12] = [0, 1, 14, 19, 21, 100, 102, 200, 214, 220, 999, 1_000_002];

#[test]
fn twenty_thousand_random_fmi3_calls_never_crash_and_never_return_ok_with_a_non_finite_value() {
    let fmi = Fmi3::new();
    let lib = &fmi.lib;
    let (token, res) = (fmi.token.clone(), fmi.resources.clone());
    let name = CString::new("fuzz").unwrap();
    let cs: InstantiateCs = lib.sym("fmi3InstantiateCoSimulation");
    let me: InstantiateMe = lib.sym("fmi3InstantiateModelExchange");
    let free: Free = lib.sym("fmi3FreeInstance");
    let simple = |n: &str| -> Simple { lib.sym(n) };
    let names = [
        "fmi3ExitInitializationMode",
        "fmi3EnterEventMode",
        "fmi3EnterStepMode",
        "fmi3EnterContinuousTimeMode",
        "fmi3Terminate",
        "fmi3Reset",
        "fmi3EnterConfigurationMode",
        "fmi3EvaluateDiscreteStates",
    ];
    let (enter, get, set, get_i, set_b, get_u64): (
        EnterInit,
        GetF64,
        SetF64,
        GetI32,
        SetBool,
        GetU64,
    ) = (
        lib.sym("fmi3EnterInitializationMode"),
        lib.sym("fmi3GetFloat64"),
        lib.sym("fmi3SetFloat64"),
        lib.sym("fmi3GetInt32"),
        lib.sym("fmi3SetBoolean"),
        lib.sym("fmi3GetUInt64"),
    );
    let step: DoStep = lib.sym("fmi3DoStep");
    let update: Update = lib.sym("fmi3UpdateDiscreteStates");
    let completed: Completed = lib.sym("fmi3CompletedIntegratorStep");
    let set_time: SetTime = lib.sym("fmi3SetTime");
    let arrays: [Array; 4] = [
        lib.sym("fmi3GetContinuousStates"),
        lib.sym("fmi3GetContinuousStateDerivatives"),
        lib.sym("fmi3GetEventIndicators"),
        lib.sym("fmi3GetNominalsOfContinuousStates"),
    ];
    let set_states: SetArray = lib.sym("fmi3SetContinuousStates");
    let (get_state, set_state, free_state): (GetState, SetState, GetState) = (
        lib.sym("fmi3GetFMUState"),
        lib.sym("fmi3SetFMUState"),
        lib.sym("fmi3FreeFMUState"),
    );
    let mut rng = Rng(0x5eed_f3f3);
    let real = |rng: &mut Rng| match rng.below(8) {
        0 => f64::NAN,
        1 => f64::INFINITY,
        2 => -1e300,
        3 => 0.0,
        _ => (rng.next() as f64 / u64::MAX as f64) * 3.0 - 1.0,
    };
    let mut calls = 0;
    let mut ok_steps = 0;
    let mut ok_arrays = 0;
    while calls < 20_000 {
        let i = if rng.below(3) == 0 {
            // SAFETY: valid strings; no logger.
            unsafe {
                me(
                    name.as_ptr(),
                    token.as_ptr(),
                    res.as_ptr(),
                    0,
                    0,
                    std::ptr::null_mut(),
                    None,
                )
            }
        } else {
            let (ev, early) = (rng.below(2) as u8, rng.below(2) as u8);
            // SAFETY: valid strings; no logger.
            unsafe {
                cs(
                    name.as_ptr(),
                    token.as_ptr(),
                    res.as_ptr(),
                    0,
                    0,
                    ev,
                    early,
                    std::ptr::null(),
                    0,
                    std::ptr::null_mut(),
                    None,
                    None,
                )
            }
        };
        assert!(!i.is_null());
        // half the instances start initialized, so that the fuzz reaches the stepping states
        if rng.below(2) == 0 {
            // SAFETY: a live instance.
            unsafe {
                assert_eq!(enter(i, 0, 0.0, 0.0, 0, 0.0), 0);
                assert_eq!(simple("fmi3ExitInitializationMode")(i), 0);
            }
        }
        let mut states: Vec<*mut c_void> = Vec::new();
        let mut t = 0.0;
        for _ in 0..200 {
            calls += 1;
            let vr = VRS[rng.below(VRS.len())];
            let n = rng.below(3);
            let mut out = [0.0f64; 8];
            // SAFETY: a live instance; every pointer is valid for the counts passed, or NULL with
            // a count the FMU must refuse; state handles are the FMU's own or made up (never
            // dereferenced by the FMU).
            let status = unsafe {
                match rng.below(16) {
                    0 => enter(
                        i,
                        rng.below(2) as u8,
                        real(&mut rng),
                        0.0,
                        rng.below(2) as u8,
                        real(&mut rng),
                    ),
                    1 => simple(names[rng.below(names.len())])(i),
                    2 => {
                        let v = [vr; 4];
                        let s = get(i, v.as_ptr(), n, out.as_mut_ptr(), n);
                        if s == 0 {
                            assert!(
                                out[..n].iter().all(|x| x.is_finite()),
                                "fmi3OK with {out:?} for {vr}"
                            );
                        }
                        s
                    }
                    3 => {
                        let x = real(&mut rng);
                        set(i, &vr, 1, &x, 1)
                    }
                    4 => {
                        let mut k = [0i32; 2];
                        get_i(i, &vr, 1, k.as_mut_ptr(), rng.below(3))
                    }
                    5 => set_b(i, &vr, 1, &(rng.below(3) as u8), 1),
                    6 => {
                        let mut u = 0u64;
                        get_u64(i, &vr, 1, &mut u, 1)
                    }
                    7 | 8 => {
                        let (mut ev, mut term, mut early, mut last) = (0u8, 0u8, 0u8, 0.0);
                        let h = if rng.below(5) == 0 {
                            real(&mut rng)
                        } else {
                            0.01
                        };
                        let s = step(i, t, h, 0, &mut ev, &mut term, &mut early, &mut last);
                        if s == 0 {
                            assert!(last.is_finite() && last > t);
                            t = last;
                            ok_steps += 1;
                        }
                        s
                    }
                    9 => {
                        let (mut a, mut b, mut c, mut d, mut e, mut f) = (0, 0, 0, 0, 0, 0.0);
                        update(i, &mut a, &mut b, &mut c, &mut d, &mut e, &mut f)
                    }
                    10 => {
                        let (mut ev, mut term) = (0u8, 0u8);
                        completed(i, 0, &mut ev, &mut term)
                    }
                    11 => set_time(
                        i,
                        if rng.below(3) == 0 {
                            real(&mut rng)
                        } else {
                            t + 1e-3
                        },
                    ),
                    12 => {
                        let k = rng.below(4);
                        let s = arrays[k](
                            i,
                            out.as_mut_ptr(),
                            if k == 2 { 6 } else { 3 } + rng.below(2),
                        );
                        if s == 0 {
                            assert!(out[..3].iter().all(|x| x.is_finite()));
                            ok_arrays += 1;
                        }
                        s
                    }
                    13 => {
                        let x = [real(&mut rng), real(&mut rng), 0.0];
                        set_states(i, x.as_ptr(), 3)
                    }
                    14 => {
                        let mut s = std::ptr::null_mut();
                        let st = get_state(i, &mut s);
                        if st == 0 {
                            states.push(s);
                        }
                        st
                    }
                    _ => {
                        let h = match states.get(rng.below(states.len() + 1)) {
                            Some(&s) if rng.below(4) != 0 => s,
                            _ => (rng.next() | 1) as usize as *mut c_void,
                        };
                        if rng.below(2) == 0 {
                            set_state(i, h)
                        } else {
                            let mut s = h;
                            let st = free_state(i, &mut s);
                            if st == 0 {
                                states.retain(|x| *x != h);
                            }
                            st
                        }
                    }
                }
            };
            // an fmi3Status, and never fmi3Fatal
            assert!((0..=3).contains(&status), "status {status}");
        }
        // SAFETY: a live instance, freed once.
        unsafe { free(i) };
    }
    assert!(
        ok_steps > 100,
        "the fuzz must also step: {ok_steps} successful steps"
    );
    assert!(
        ok_arrays > 20,
        "and read Model Exchange arrays: {ok_arrays}"
    );
}
