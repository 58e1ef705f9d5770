//! [`export_fmi2!`](crate::export_fmi2): the exported C symbols of FMI 2.0 for one model.

/// Exports every function of `fmi2Functions.h` for the model type `$model`, each delegating to
/// the generic function of the same name in [`fmi2::api`](crate::fmi2::api).
///
/// Use it once per cdylib: `fmi_tandem::export_fmi2!(MyModel);`, or
/// `fmi_tandem::export_fmi2!(MyModel, model_exchange);` for a model that implements
/// [`ModelExchange`](crate::model::ModelExchange) and offers both interfaces.
#[macro_export]
macro_rules! export_fmi2 {
    // The Model Exchange functions of a co-simulation-only model: refusals.
    (@exchange co_simulation) => {
        #[no_mangle]
        pub unsafe extern "C" fn fmi2EnterEventMode(c: C) -> St {
            f::model_exchange_only::<M>(c, $crate::state_machine::Function::fmi2EnterEventMode)
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi2NewDiscreteStates(c: C, _info: *mut fmi2EventInfo) -> St {
            f::model_exchange_only::<M>(
                c,
                $crate::state_machine::Function::fmi2NewDiscreteStates,
            )
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: C) -> St {
            f::model_exchange_only::<M>(
                c,
                $crate::state_machine::Function::fmi2EnterContinuousTimeMode,
            )
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
            c: C,
            _no_set_prior: B,
            _enter_event_mode: *mut B,
            _terminate: *mut B,
        ) -> St {
            f::model_exchange_only::<M>(
                c,
                $crate::state_machine::Function::fmi2CompletedIntegratorStep,
            )
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetTime(c: C, _time: R) -> St {
            f::model_exchange_only::<M>(c, $crate::state_machine::Function::fmi2SetTime)
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetContinuousStates(c: C, _x: *const R, _nx: usize) -> St {
            f::model_exchange_only::<M>(
                c,
                $crate::state_machine::Function::fmi2SetContinuousStates,
            )
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetDerivatives(c: C, _dx: *mut R, _nx: usize) -> St {
            f::model_exchange_only::<M>(c, $crate::state_machine::Function::fmi2GetDerivatives)
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetEventIndicators(c: C, _z: *mut R, _nz: usize) -> St {
            f::model_exchange_only::<M>(
                c,
                $crate::state_machine::Function::fmi2GetEventIndicators,
            )
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetContinuousStates(c: C, _x: *mut R, _nx: usize) -> St {
            f::model_exchange_only::<M>(
                c,
                $crate::state_machine::Function::fmi2GetContinuousStates,
            )
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
            c: C,
            _x: *mut R,
            _nx: usize,
        ) -> St {
            f::model_exchange_only::<M>(
                c,
                $crate::state_machine::Function::fmi2GetNominalsOfContinuousStates,
            )
        }
    };
    // The Model Exchange functions of a model that implements `ModelExchange`.
    (@exchange model_exchange) => {
        #[no_mangle]
        pub unsafe extern "C" fn fmi2EnterEventMode(c: C) -> St {
            f::fmi2EnterEventMode::<M>(c)
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi2NewDiscreteStates(c: C, info: *mut fmi2EventInfo) -> St {
            f::fmi2NewDiscreteStates::<M>(c, info)
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: C) -> St {
            f::fmi2EnterContinuousTimeMode::<M>(c)
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
            c: C,
            no_set_prior: B,
            enter_event_mode: *mut B,
            terminate: *mut B,
        ) -> St {
            f::fmi2CompletedIntegratorStep::<M>(c, no_set_prior, enter_event_mode, terminate)
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetTime(c: C, time: R) -> St {
            f::fmi2SetTime::<M>(c, time)
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetContinuousStates(c: C, x: *const R, nx: usize) -> St {
            f::fmi2SetContinuousStates::<M>(c, x, nx)
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetDerivatives(c: C, dx: *mut R, nx: usize) -> St {
            f::fmi2GetDerivatives::<M>(c, dx, nx)
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetEventIndicators(c: C, z: *mut R, nz: usize) -> St {
            f::fmi2GetEventIndicators::<M>(c, z, nz)
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetContinuousStates(c: C, x: *mut R, nx: usize) -> St {
            f::fmi2GetContinuousStates::<M>(c, x, nx)
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
            c: C,
            x: *mut R,
            nx: usize,
        ) -> St {
            f::fmi2GetNominalsOfContinuousStates::<M>(c, x, nx)
        }
        // The table must say so too, or the modelDescription would not offer what is exported.
        const _: () = assert!(
            <M as $crate::TandemModel>::MODEL_EXCHANGE,
            "a model exported with model_exchange must set TandemModel::MODEL_EXCHANGE"
        );
    };
    ($model:ty) => {
        $crate::export_fmi2!($model, co_simulation);
    };
    ($model:ty, $interfaces:ident) => {
        /// FMI 2.0 C API of this FMU (generated by `fmi_tandem::export_fmi2!`).
        #[allow(non_snake_case, clippy::missing_safety_doc, missing_docs)]
        pub mod fmi2_exports {
            use super::*;
            use $crate::fmi2::api as f;
            use $crate::fmi2::{
                fmi2Boolean as B, fmi2Byte, fmi2CallbackFunctions, fmi2Component as C,
                fmi2EventInfo, fmi2FMUstate as S, fmi2Integer, fmi2Real as R, fmi2Status as St,
                fmi2StatusKind as K, fmi2String, fmi2Type, fmi2ValueReference as Vr,
            };
            type M = $model;

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const ::std::ffi::c_char {
                f::fmi2GetTypesPlatform()
            }
            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const ::std::ffi::c_char {
                f::fmi2GetVersion()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: C,
                on: B,
                n: usize,
                cats: *const fmi2String,
            ) -> St {
                f::fmi2SetDebugLogging::<M>(c, on, n, cats)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: fmi2String,
                kind: fmi2Type,
                guid: fmi2String,
                resources: fmi2String,
                functions: *const fmi2CallbackFunctions,
                visible: B,
                logging: B,
            ) -> C {
                f::fmi2Instantiate::<M>(name, kind, guid, resources, functions, visible, logging)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: C) {
                f::fmi2FreeInstance::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: C,
                tol_defined: B,
                tol: R,
                start: R,
                stop_defined: B,
                stop: R,
            ) -> St {
                f::fmi2SetupExperiment::<M>(c, tol_defined, tol, start, stop_defined, stop)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: C) -> St {
                f::fmi2EnterInitializationMode::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: C) -> St {
                f::fmi2ExitInitializationMode::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: C) -> St {
                f::fmi2Terminate::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: C) -> St {
                f::fmi2Reset::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(c: C, vr: *const Vr, n: usize, v: *mut R) -> St {
                f::fmi2GetReal::<M>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: C,
                vr: *const Vr,
                n: usize,
                v: *mut fmi2Integer,
            ) -> St {
                f::fmi2GetInteger::<M>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: C,
                vr: *const Vr,
                n: usize,
                v: *mut B,
            ) -> St {
                f::fmi2GetBoolean::<M>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: C,
                vr: *const Vr,
                n: usize,
                v: *mut fmi2String,
            ) -> St {
                f::fmi2GetString::<M>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(c: C, vr: *const Vr, n: usize, v: *const R) -> St {
                f::fmi2SetReal::<M>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: C,
                vr: *const Vr,
                n: usize,
                v: *const fmi2Integer,
            ) -> St {
                f::fmi2SetInteger::<M>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: C,
                vr: *const Vr,
                n: usize,
                v: *const B,
            ) -> St {
                f::fmi2SetBoolean::<M>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: C,
                vr: *const Vr,
                n: usize,
                v: *const fmi2String,
            ) -> St {
                f::fmi2SetString::<M>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(c: C, s: *mut S) -> St {
                f::fmi2GetFMUstate::<M>(c, s)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(c: C, s: S) -> St {
                f::fmi2SetFMUstate::<M>(c, s)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(c: C, s: *mut S) -> St {
                f::fmi2FreeFMUstate::<M>(c, s)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: C,
                s: S,
                size: *mut usize,
            ) -> St {
                f::fmi2SerializedFMUstateSize::<M>(c, s, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: C,
                s: S,
                bytes: *mut fmi2Byte,
                size: usize,
            ) -> St {
                f::fmi2SerializeFMUstate::<M>(c, s, bytes, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: C,
                bytes: *const fmi2Byte,
                size: usize,
                s: *mut S,
            ) -> St {
                f::fmi2DeSerializeFMUstate::<M>(c, bytes, size, s)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: C,
                unknowns: *const Vr,
                n_unknowns: usize,
                knowns: *const Vr,
                n_knowns: usize,
                dv_known: *const R,
                dv_unknown: *mut R,
            ) -> St {
                f::fmi2GetDirectionalDerivative::<M>(
                    c, unknowns, n_unknowns, knowns, n_knowns, dv_known, dv_unknown,
                )
            }
            // Model Exchange: real with `model_exchange`, refusals without.
            $crate::export_fmi2!(@exchange $interfaces);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: C,
                _vr: *const Vr,
                _n: usize,
                _order: *const fmi2Integer,
                _v: *const R,
            ) -> St {
                f::fmi2SetRealInputDerivatives::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: C,
                _vr: *const Vr,
                _n: usize,
                _order: *const fmi2Integer,
                _v: *mut R,
            ) -> St {
                f::fmi2GetRealOutputDerivatives::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(c: C, t: R, h: R, no_set_prior: B) -> St {
                f::fmi2DoStep::<M>(c, t, h, no_set_prior)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: C) -> St {
                f::fmi2CancelStep::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(c: C, s: K, v: *mut St) -> St {
                f::fmi2GetStatus::<M>(c, s, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(c: C, s: K, v: *mut R) -> St {
                f::fmi2GetRealStatus::<M>(c, s, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(c: C, s: K, v: *mut fmi2Integer) -> St {
                f::fmi2GetIntegerStatus::<M>(c, s, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(c: C, s: K, v: *mut B) -> St {
                f::fmi2GetBooleanStatus::<M>(c, s, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(c: C, s: K, v: *mut fmi2String) -> St {
                f::fmi2GetStringStatus::<M>(c, s, v)
            }
        }
    };
}
