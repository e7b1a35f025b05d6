//! The exported FMI 3.0 symbols: the list of every function of `fmi3Functions.h`, once, and
//! the [`export_fmi3!`](crate::export_fmi3) macro that turns it into the `#[no_mangle]` shims of
//! one model.

/// Export the FMI 3.0 functions of `$model` from this cdylib.
#[macro_export]
macro_rules! export_fmi3 {
    ($model:path) => {
        $crate::__fmi3_functions!(__fmi3_shims($model));
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_shims {
    (($model:path) $(fn $name:ident($($arg:ident: $ty:ty),*) $(-> $ret:ty)?;)*) => {
        #[doc(hidden)]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        mod __fmi3_exports {
            use $crate::fmi3::exported::*;
            #[allow(unused_imports)]
            use std::ffi::c_char;
            $(
                /// # Safety
                /// The FMI 3.0 contract of this function.
                #[no_mangle]
                pub unsafe extern "C" fn $name($($arg: $ty),*) $(-> $ret)? {
                    // SAFETY: the importer's arguments are passed on unchanged, under the same
                    // FMI 3.0 contract that the generic shim documents and checks.
                    unsafe { $crate::fmi3::exported::$name::<$model>($($arg),*) }
                }
            )*
        }
    };
}

/// Every FMI 3.0 function, once: the exported symbols come from this list.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_functions {
    ($then:ident $args:tt) => {
        $crate::$then! { $args
            fn fmi3GetVersion() -> *const c_char;
            fn fmi3SetDebugLogging(c: fmi3Instance, loggingOn: fmi3Boolean, nCategories: usize, categories: *const fmi3String) -> fmi3Status;
            fn fmi3InstantiateModelExchange(instanceName: fmi3String, instantiationToken: fmi3String, resourcePath: fmi3String, visible: fmi3Boolean, loggingOn: fmi3Boolean, instanceEnvironment: fmi3InstanceEnvironment, logMessage: fmi3LogMessageCallback) -> fmi3Instance;
            fn fmi3InstantiateCoSimulation(instanceName: fmi3String, instantiationToken: fmi3String, resourcePath: fmi3String, visible: fmi3Boolean, loggingOn: fmi3Boolean, eventModeUsed: fmi3Boolean, earlyReturnAllowed: fmi3Boolean, requiredIntermediateVariables: *const fmi3ValueReference, nRequiredIntermediateVariables: usize, instanceEnvironment: fmi3InstanceEnvironment, logMessage: fmi3LogMessageCallback, intermediateUpdate: fmi3IntermediateUpdateCallback) -> fmi3Instance;
            fn fmi3InstantiateScheduledExecution(instanceName: fmi3String, instantiationToken: fmi3String, resourcePath: fmi3String, visible: fmi3Boolean, loggingOn: fmi3Boolean, instanceEnvironment: fmi3InstanceEnvironment, logMessage: fmi3LogMessageCallback, clockUpdate: fmi3ClockUpdateCallback, lockPreemption: fmi3LockPreemptionCallback, unlockPreemption: fmi3UnlockPreemptionCallback) -> fmi3Instance;
            fn fmi3FreeInstance(c: fmi3Instance);
            fn fmi3EnterInitializationMode(c: fmi3Instance, toleranceDefined: fmi3Boolean, tolerance: fmi3Float64, startTime: fmi3Float64, stopTimeDefined: fmi3Boolean, stopTime: fmi3Float64) -> fmi3Status;
            fn fmi3ExitInitializationMode(c: fmi3Instance) -> fmi3Status;
            fn fmi3EnterEventMode(c: fmi3Instance) -> fmi3Status;
            fn fmi3Terminate(c: fmi3Instance) -> fmi3Status;
            fn fmi3Reset(c: fmi3Instance) -> fmi3Status;
            fn fmi3GetFloat32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Float32, n: usize) -> fmi3Status;
            fn fmi3GetFloat64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Float64, n: usize) -> fmi3Status;
            fn fmi3GetInt8(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Int8, n: usize) -> fmi3Status;
            fn fmi3GetUInt8(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3UInt8, n: usize) -> fmi3Status;
            fn fmi3GetInt16(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Int16, n: usize) -> fmi3Status;
            fn fmi3GetUInt16(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3UInt16, n: usize) -> fmi3Status;
            fn fmi3GetInt32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Int32, n: usize) -> fmi3Status;
            fn fmi3GetUInt32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3UInt32, n: usize) -> fmi3Status;
            fn fmi3GetInt64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Int64, n: usize) -> fmi3Status;
            fn fmi3GetUInt64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3UInt64, n: usize) -> fmi3Status;
            fn fmi3GetBoolean(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Boolean, n: usize) -> fmi3Status;
            fn fmi3GetString(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3String, n: usize) -> fmi3Status;
            fn fmi3GetBinary(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, sizes: *mut usize, values: *mut fmi3Binary, n: usize) -> fmi3Status;
            fn fmi3GetClock(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Clock) -> fmi3Status;
            fn fmi3SetFloat32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Float32, n: usize) -> fmi3Status;
            fn fmi3SetFloat64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Float64, n: usize) -> fmi3Status;
            fn fmi3SetInt8(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Int8, n: usize) -> fmi3Status;
            fn fmi3SetUInt8(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3UInt8, n: usize) -> fmi3Status;
            fn fmi3SetInt16(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Int16, n: usize) -> fmi3Status;
            fn fmi3SetUInt16(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3UInt16, n: usize) -> fmi3Status;
            fn fmi3SetInt32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Int32, n: usize) -> fmi3Status;
            fn fmi3SetUInt32(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3UInt32, n: usize) -> fmi3Status;
            fn fmi3SetInt64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Int64, n: usize) -> fmi3Status;
            fn fmi3SetUInt64(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3UInt64, n: usize) -> fmi3Status;
            fn fmi3SetBoolean(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Boolean, n: usize) -> fmi3Status;
            fn fmi3SetString(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3String, n: usize) -> fmi3Status;
            fn fmi3SetBinary(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, sizes: *const usize, values: *const fmi3Binary, n: usize) -> fmi3Status;
            fn fmi3SetClock(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Clock) -> fmi3Status;
            fn fmi3GetNumberOfVariableDependencies(c: fmi3Instance, vr: fmi3ValueReference, n: *mut usize) -> fmi3Status;
            fn fmi3GetVariableDependencies(c: fmi3Instance, dependent: fmi3ValueReference, a: *mut usize, b: *mut fmi3ValueReference, e: *mut usize, k: *mut fmi3DependencyKind, n: usize) -> fmi3Status;
            fn fmi3GetFMUState(c: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status;
            fn fmi3SetFMUState(c: fmi3Instance, FMUState: fmi3FMUState) -> fmi3Status;
            fn fmi3FreeFMUState(c: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status;
            fn fmi3SerializedFMUStateSize(c: fmi3Instance, FMUState: fmi3FMUState, size: *mut usize) -> fmi3Status;
            fn fmi3SerializeFMUState(c: fmi3Instance, FMUState: fmi3FMUState, serializedState: *mut fmi3Byte, size: usize) -> fmi3Status;
            fn fmi3DeserializeFMUState(c: fmi3Instance, serializedState: *const fmi3Byte, size: usize, FMUState: *mut fmi3FMUState) -> fmi3Status;
            fn fmi3GetDirectionalDerivative(c: fmi3Instance, u: *const fmi3ValueReference, nu: usize, k: *const fmi3ValueReference, nk: usize, s: *const fmi3Float64, ns: usize, o: *mut fmi3Float64, no: usize) -> fmi3Status;
            fn fmi3GetAdjointDerivative(c: fmi3Instance, u: *const fmi3ValueReference, nu: usize, k: *const fmi3ValueReference, nk: usize, s: *const fmi3Float64, ns: usize, o: *mut fmi3Float64, no: usize) -> fmi3Status;
            fn fmi3EnterConfigurationMode(c: fmi3Instance) -> fmi3Status;
            fn fmi3ExitConfigurationMode(c: fmi3Instance) -> fmi3Status;
            fn fmi3GetIntervalDecimal(c: fmi3Instance, v: *const fmi3ValueReference, n: usize, i: *mut fmi3Float64, q: *mut fmi3IntervalQualifier) -> fmi3Status;
            fn fmi3GetIntervalFraction(c: fmi3Instance, v: *const fmi3ValueReference, n: usize, cs: *mut fmi3UInt64, r: *mut fmi3UInt64, q: *mut fmi3IntervalQualifier) -> fmi3Status;
            fn fmi3GetShiftDecimal(c: fmi3Instance, v: *const fmi3ValueReference, n: usize, s: *mut fmi3Float64) -> fmi3Status;
            fn fmi3GetShiftFraction(c: fmi3Instance, v: *const fmi3ValueReference, n: usize, cs: *mut fmi3UInt64, r: *mut fmi3UInt64) -> fmi3Status;
            fn fmi3SetIntervalDecimal(c: fmi3Instance, v: *const fmi3ValueReference, n: usize, i: *const fmi3Float64) -> fmi3Status;
            fn fmi3SetIntervalFraction(c: fmi3Instance, v: *const fmi3ValueReference, n: usize, cs: *const fmi3UInt64, r: *const fmi3UInt64) -> fmi3Status;
            fn fmi3SetShiftDecimal(c: fmi3Instance, v: *const fmi3ValueReference, n: usize, s: *const fmi3Float64) -> fmi3Status;
            fn fmi3SetShiftFraction(c: fmi3Instance, v: *const fmi3ValueReference, n: usize, cs: *const fmi3UInt64, r: *const fmi3UInt64) -> fmi3Status;
            fn fmi3EvaluateDiscreteStates(c: fmi3Instance) -> fmi3Status;
            fn fmi3UpdateDiscreteStates(c: fmi3Instance, discreteStatesNeedUpdate: *mut fmi3Boolean, terminateSimulation: *mut fmi3Boolean, nominalsOfContinuousStatesChanged: *mut fmi3Boolean, valuesOfContinuousStatesChanged: *mut fmi3Boolean, nextEventTimeDefined: *mut fmi3Boolean, nextEventTime: *mut fmi3Float64) -> fmi3Status;
            fn fmi3EnterContinuousTimeMode(c: fmi3Instance) -> fmi3Status;
            fn fmi3CompletedIntegratorStep(c: fmi3Instance, noSetFMUStatePriorToCurrentPoint: fmi3Boolean, enterEventMode: *mut fmi3Boolean, terminateSimulation: *mut fmi3Boolean) -> fmi3Status;
            fn fmi3SetTime(c: fmi3Instance, time: fmi3Float64) -> fmi3Status;
            fn fmi3SetContinuousStates(c: fmi3Instance, x: *const fmi3Float64, n: usize) -> fmi3Status;
            fn fmi3GetContinuousStateDerivatives(c: fmi3Instance, dx: *mut fmi3Float64, n: usize) -> fmi3Status;
            fn fmi3GetEventIndicators(c: fmi3Instance, z: *mut fmi3Float64, n: usize) -> fmi3Status;
            fn fmi3GetContinuousStates(c: fmi3Instance, x: *mut fmi3Float64, n: usize) -> fmi3Status;
            fn fmi3GetNominalsOfContinuousStates(c: fmi3Instance, x: *mut fmi3Float64, n: usize) -> fmi3Status;
            fn fmi3GetNumberOfEventIndicators(c: fmi3Instance, n: *mut usize) -> fmi3Status;
            fn fmi3GetNumberOfContinuousStates(c: fmi3Instance, n: *mut usize) -> fmi3Status;
            fn fmi3EnterStepMode(c: fmi3Instance) -> fmi3Status;
            fn fmi3GetOutputDerivatives(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, orders: *const fmi3Int32, values: *mut fmi3Float64, n: usize) -> fmi3Status;
            fn fmi3DoStep(c: fmi3Instance, currentCommunicationPoint: fmi3Float64, communicationStepSize: fmi3Float64, noSetFMUStatePriorToCurrentPoint: fmi3Boolean, eventHandlingNeeded: *mut fmi3Boolean, terminateSimulation: *mut fmi3Boolean, earlyReturn: *mut fmi3Boolean, lastSuccessfulTime: *mut fmi3Float64) -> fmi3Status;
            fn fmi3ActivateModelPartition(c: fmi3Instance, clockReference: fmi3ValueReference, activationTime: fmi3Float64) -> fmi3Status;
        }
    };
}
