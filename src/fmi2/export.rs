//! The exported FMI 2.0 symbols: the list of every function of the ABI, once, and the
//! [`export_fmi2!`](crate::export_fmi2) macro that turns it into the `#[no_mangle]` shims of one
//! model; the same list, as source text, gives cbindgen the C header's prototypes.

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

/// Export model `$model` (a full path to a type implementing [`crate::fmu::FmuModel`]) as an FMI 2.0 FMU:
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_header_source_lists_every_exported_function() {
        let n = EXPORTED_FUNCTIONS_SOURCE
            .matches("extern \"C\" fn fmi2")
            .count();
        assert_eq!(n, 44);
        assert!(EXPORTED_FUNCTIONS_SOURCE.contains("fn fmi2FreeInstance(c: fmi2Component, ) {}"));
    }
}
