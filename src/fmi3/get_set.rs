//! The FMI 3.0 getters and setters: the engine's Float64, Int32, Boolean and String variables
//! through the shared scaffold (`crate::fmu::cabi::get`, `crate::fmu::cabi::set`), `time` and Model
//! Exchange's event indicators as the Float64 variables FMI 3.0 makes of them, and the types this
//! FMU has no variables of.
#![allow(unsafe_code)]
#![allow(non_snake_case)]
#![deny(unsafe_op_in_unsafe_fn, clippy::undocumented_unsafe_blocks)]

use super::abi::*;
use super::ffi::{call, Fmi3};
use super::xml::{EVENT_INDICATOR_VR, TIME_VR};
use crate::fmu::cabi::{self, err, ok, slice_in};
use crate::fmu::instance::{Api, CallError, Instance};
use crate::fmu::FmuModel;

/// Float64 values: the table's Real variables, `time`, and the event indicators.
fn get_float64<M: FmuModel>(
    inst: &mut Instance<M>,
    vrs: &[u32],
    out: &mut [f64],
) -> Result<(), CallError> {
    let indicator = |vr: u32| {
        (M::MODEL_EXCHANGE && vr >= EVENT_INDICATOR_VR)
            .then(|| (vr - EVENT_INDICATOR_VR) as usize)
            .filter(|k| *k < M::EVENT_INDICATORS)
    };
    if !vrs
        .iter()
        .any(|&vr| vr == TIME_VR || indicator(vr).is_some())
    {
        return inst.get_real(vrs, out);
    }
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
    Ok(())
}

/// The getters and setters of the types the engine has.
macro_rules! get_set {
    ($($get:ident $set:ident $ty:ty, $read:expr, $write:ident;)*) => {$(
        /// # Safety
        /// `valueReferences` and `values` must point to their counts of elements (or be NULL
        /// when 0).
        pub unsafe fn $get<M: FmuModel>(
            c: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: *mut $ty,
            nValues: usize,
        ) -> fmi3Status {
            let (f, vr, nvr) = (stringify!($get), valueReferences, nValueReferences);
            // SAFETY: the caller's contract.
            (unsafe { cabi::get::<M, Fmi3, _>(c, f, vr, nvr, values, nValues, $read) }) as fmi3Status
        }

        /// # Safety
        /// `valueReferences` and `values` must point to their counts of elements (or be NULL
        /// when 0).
        pub unsafe fn $set<M: FmuModel>(
            c: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: *const $ty,
            nValues: usize,
        ) -> fmi3Status {
            let (f, vr, nvr) = (stringify!($set), valueReferences, nValueReferences);
            // SAFETY: the caller's contract.
            (unsafe { cabi::set::<M, Fmi3, _>(c, f, vr, nvr, values, nValues, |i, v, x| i.$write(v, x)) }) as fmi3Status
        }
    )*};
}

get_set! {
    fmi3GetFloat64 fmi3SetFloat64 fmi3Float64, get_float64::<M>, set_real;
    fmi3GetInt32 fmi3SetInt32 fmi3Int32, |i: &mut Instance<M>, v: &[u32], o: &mut [i32]| i.get_integer(v, o), set_integer;
    fmi3GetBoolean fmi3SetBoolean fmi3Boolean, |i: &mut Instance<M>, v: &[u32], o: &mut [u8]| i.get_boolean(v, o), set_boolean;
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
    let (f, vr, nvr) = ("fmi3GetString", valueReferences, nValueReferences);
    // SAFETY: the caller's contract.
    unsafe { cabi::get_strings::<M, Fmi3>(c, f, vr, nvr, values, nValues) as fmi3Status }
}

/// # Safety
/// `valueReferences` and `values` must point to their counts of elements (or be NULL when 0),
/// each string NUL-terminated.
pub unsafe fn fmi3SetString<M: FmuModel>(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3String,
    nValues: usize,
) -> fmi3Status {
    let (f, vr, nvr) = ("fmi3SetString", valueReferences, nValueReferences);
    // SAFETY: the caller's contract.
    unsafe { cabi::set_strings::<M, Fmi3>(c, f, vr, nvr, values, nValues) as fmi3Status }
}

/// A getter or setter of a type this FMU has no variables of: zero variables is a successful
/// call, any value reference an error that names the type.
///
/// # Safety
/// `vrs` must point to `n` elements (or be NULL when 0).
unsafe fn absent<M: FmuModel>(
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
                "value reference {vr} is not a variable of this type ({} has Float64, Int32, Boolean and String variables only)",
                M::MODEL_IDENTIFIER
            ))),
        }
    })
}

macro_rules! absent_types {
    ($($get:ident $set:ident ($($extra:ty),*) $ty:ty;)*) => {$(
        /// # Safety
        /// `valueReferences` must point to `nValueReferences` elements (or be NULL when 0).
        pub unsafe fn $get<M: FmuModel>(
            c: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            $(_: *mut $extra,)*
            _values: *mut $ty,
            _nValues: usize,
        ) -> fmi3Status {
            // SAFETY: the caller's contract.
            unsafe { absent::<M>(c, stringify!($get), valueReferences, nValueReferences, Api::Get) }
        }

        /// # Safety
        /// `valueReferences` must point to `nValueReferences` elements (or be NULL when 0).
        pub unsafe fn $set<M: FmuModel>(
            c: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            $(_: *const $extra,)*
            _values: *const $ty,
            _nValues: usize,
        ) -> fmi3Status {
            // SAFETY: the caller's contract.
            unsafe { absent::<M>(c, stringify!($set), valueReferences, nValueReferences, Api::Set) }
        }
    )*};
}

absent_types! {
    fmi3GetFloat32 fmi3SetFloat32 () fmi3Float32;
    fmi3GetInt8 fmi3SetInt8 () fmi3Int8;
    fmi3GetUInt8 fmi3SetUInt8 () fmi3UInt8;
    fmi3GetInt16 fmi3SetInt16 () fmi3Int16;
    fmi3GetUInt16 fmi3SetUInt16 () fmi3UInt16;
    fmi3GetUInt32 fmi3SetUInt32 () fmi3UInt32;
    fmi3GetInt64 fmi3SetInt64 () fmi3Int64;
    fmi3GetUInt64 fmi3SetUInt64 () fmi3UInt64;
    fmi3GetBinary fmi3SetBinary (usize) fmi3Binary;
}

/// # Safety
/// `valueReferences` must point to `nValueReferences` elements (or be NULL when 0).
pub unsafe fn fmi3GetClock<M: FmuModel>(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _values: *mut fmi3Clock,
) -> fmi3Status {
    let (f, vr, n) = ("fmi3GetClock", valueReferences, nValueReferences);
    // SAFETY: the caller's contract.
    unsafe { absent::<M>(c, f, vr, n, Api::Get) }
}

/// # Safety
/// `valueReferences` must point to `nValueReferences` elements (or be NULL when 0).
pub unsafe fn fmi3SetClock<M: FmuModel>(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _values: *const fmi3Clock,
) -> fmi3Status {
    let (f, vr, n) = ("fmi3SetClock", valueReferences, nValueReferences);
    // SAFETY: the caller's contract.
    unsafe { absent::<M>(c, f, vr, n, Api::Set) }
}
