//! [`export_fmi2_cs!`](crate::export_fmi2_cs): the 34 `#[no_mangle]` FMI 2.0 Co-Simulation entry
//! points of a cdylib, each a one-line call to the generic function of [`crate::ffi`].

/// Export the 34 FMI 2.0 Co-Simulation entry points for `$model` from the invoking cdylib.
#[macro_export]
macro_rules! export_fmi2_cs {
    // Internal: the families of entry points sharing one signature, as (C name => function of
    // crate::ffi); expanded inside `fmi2_entry_points` below, where `f` and `M` are in scope.
    (@component_only $($c_name:ident => $function:ident,)*) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $c_name(c: fmi2Component) -> fmi2Status {
                f::$function::<M>(c)
            }
        )*
    };
    (@values $($c_name:ident => $function:ident($value:ty),)*) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $c_name(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: $value,
            ) -> fmi2Status {
                f::$function::<M>(c, vr, nvr, value)
            }
        )*
    };
    (@statuses $($c_name:ident => $function:ident($value:ty),)*) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $c_name(
                c: fmi2Component,
                s: fmi2StatusKind,
                value: $value,
            ) -> fmi2Status {
                f::$function::<M>(c, s, value)
            }
        )*
    };
    ($model:ty) => {
        mod fmi2_entry_points {
            #![allow(non_snake_case, clippy::missing_safety_doc)]
            use super::*;
            use $crate::ffi as f;
            use $crate::types::*;
            type M = $model;

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const fmi2Char {
                f::get_types_platform()
            }
            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const fmi2Char {
                f::get_version()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                loggingOn: fmi2Boolean,
                nCategories: usize,
                categories: *const fmi2String,
            ) -> fmi2Status {
                f::set_debug_logging::<M>(c, loggingOn, nCategories, categories)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                instanceName: fmi2String,
                fmuType: fmi2Type,
                fmuGUID: fmi2String,
                fmuResourceLocation: fmi2String,
                functions: *const fmi2CallbackFunctions,
                visible: fmi2Boolean,
                loggingOn: fmi2Boolean,
            ) -> fmi2Component {
                f::instantiate::<M>(
                    instanceName,
                    fmuType,
                    fmuGUID,
                    fmuResourceLocation,
                    functions,
                    visible,
                    loggingOn,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                f::free_instance::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                toleranceDefined: fmi2Boolean,
                tolerance: fmi2Real,
                startTime: fmi2Real,
                stopTimeDefined: fmi2Boolean,
                stopTime: fmi2Real,
            ) -> fmi2Status {
                f::setup_experiment::<M>(
                    c,
                    toleranceDefined,
                    tolerance,
                    startTime,
                    stopTimeDefined,
                    stopTime,
                )
            }
            $crate::export_fmi2_cs!(@component_only
                fmi2EnterInitializationMode => enter_initialization_mode,
                fmi2ExitInitializationMode => exit_initialization_mode,
                fmi2Terminate => terminate,
                fmi2Reset => reset,
                fmi2CancelStep => cancel_step,
            );
            $crate::export_fmi2_cs!(@values
                fmi2GetReal => get_real(*mut fmi2Real),
                fmi2GetInteger => get_integer(*mut fmi2Integer),
                fmi2GetBoolean => get_boolean(*mut fmi2Boolean),
                fmi2GetString => get_string(*mut fmi2String),
                fmi2SetReal => set_real(*const fmi2Real),
                fmi2SetInteger => set_integer(*const fmi2Integer),
                fmi2SetBoolean => set_boolean(*const fmi2Boolean),
                fmi2SetString => set_string(*const fmi2String),
            );
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: fmi2Component,
                FMUstate: *mut fmi2FMUstate,
            ) -> fmi2Status {
                f::get_fmu_state::<M>(c, FMUstate)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: fmi2Component,
                FMUstate: fmi2FMUstate,
            ) -> fmi2Status {
                f::set_fmu_state::<M>(c, FMUstate)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: fmi2Component,
                FMUstate: *mut fmi2FMUstate,
            ) -> fmi2Status {
                f::free_fmu_state::<M>(c, FMUstate)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                FMUstate: fmi2FMUstate,
                size: *mut usize,
            ) -> fmi2Status {
                f::serialized_fmu_state_size::<M>(c, FMUstate, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                FMUstate: fmi2FMUstate,
                serializedState: *mut fmi2Byte,
                size: usize,
            ) -> fmi2Status {
                f::serialize_fmu_state::<M>(c, FMUstate, serializedState, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                serializedState: *const fmi2Byte,
                size: usize,
                FMUstate: *mut fmi2FMUstate,
            ) -> fmi2Status {
                f::deserialize_fmu_state::<M>(c, serializedState, size, FMUstate)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                _vUnknown_ref: *const fmi2ValueReference,
                _nUnknown: usize,
                _vKnown_ref: *const fmi2ValueReference,
                _nKnown: usize,
                _dvKnown: *const fmi2Real,
                _dvUnknown: *mut fmi2Real,
            ) -> fmi2Status {
                f::get_directional_derivative::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _nvr: usize,
                _order: *const fmi2Integer,
                _value: *const fmi2Real,
            ) -> fmi2Status {
                f::set_real_input_derivatives::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _nvr: usize,
                _order: *const fmi2Integer,
                _value: *mut fmi2Real,
            ) -> fmi2Status {
                f::get_real_output_derivatives::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                currentCommunicationPoint: fmi2Real,
                communicationStepSize: fmi2Real,
                noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
            ) -> fmi2Status {
                f::do_step::<M>(
                    c,
                    currentCommunicationPoint,
                    communicationStepSize,
                    noSetFMUStatePriorToCurrentPoint,
                )
            }
            $crate::export_fmi2_cs!(@statuses
                fmi2GetStatus => get_status(*mut fmi2Status),
                fmi2GetRealStatus => get_real_status(*mut fmi2Real),
                fmi2GetIntegerStatus => get_integer_status(*mut fmi2Integer),
                fmi2GetBooleanStatus => get_boolean_status(*mut fmi2Boolean),
                fmi2GetStringStatus => get_string_status(*mut fmi2String),
            );
        }
        pub use fmi2_entry_points::*;
    };
}
