//! [`export_fmi3!`](crate::export_fmi3): the exported C symbols of FMI 3.0 for one model.

/// Exports every function of `fmi3Functions.h` for the model type `$model`, each delegating to
/// the generic function of the same name in [`fmi3::api`](crate::fmi3::api).
///
/// Use it once per cdylib: `fmi_tandem::export_fmi3!(MyModel);`, or
/// `fmi_tandem::export_fmi3!(MyModel, model_exchange);` for a model that implements
/// [`ModelExchange`](crate::model::ModelExchange) and offers both interfaces (or
/// [`export_tandem_fmu!`](crate::export_tandem_fmu) for both FMI versions: their symbols do not clash).
#[macro_export]
macro_rules! export_fmi3 {
    // The getters and setters, with nValues, of a type this FMU has no variables of.
    (@no_variables $($function:ident($values:ty)),* $(,)?) => {$(
        #[no_mangle]
        pub unsafe extern "C" fn $function(
            c: C,
            vr: *const Vr,
            n: usize,
            _v: $values,
            _nv: usize,
        ) -> St {
            f::$function::<M>(c, vr, n)
        }
    )*};
    // The Model Exchange functions of a co-simulation-only model: refusals.
    (@exchange co_simulation) => {
        #[no_mangle]
        pub unsafe extern "C" fn fmi3EnterEventMode(c: C) -> St {
            f::model_exchange_only::<M>(c, $crate::Function::fmi3EnterEventMode)
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
            c: C,
            _discrete_states_need_update: *mut B,
            _terminate_simulation: *mut B,
            _nominals_changed: *mut B,
            _values_changed: *mut B,
            _next_event_time_defined: *mut B,
            _next_event_time: *mut R,
        ) -> St {
            f::model_exchange_only::<M>(c, $crate::Function::fmi3UpdateDiscreteStates)
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(c: C) -> St {
            f::model_exchange_only::<M>(c, $crate::Function::fmi3EnterContinuousTimeMode)
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
            c: C,
            _no_set_prior: B,
            _enter_event_mode: *mut B,
            _terminate_simulation: *mut B,
        ) -> St {
            f::model_exchange_only::<M>(c, $crate::Function::fmi3CompletedIntegratorStep)
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetTime(c: C, _time: R) -> St {
            f::model_exchange_only::<M>(c, $crate::Function::fmi3SetTime)
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetContinuousStates(c: C, _x: *const R, _nx: usize) -> St {
            f::model_exchange_only::<M>(c, $crate::Function::fmi3SetContinuousStates)
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
            c: C,
            _dx: *mut R,
            _nx: usize,
        ) -> St {
            f::model_exchange_only::<M>(c, $crate::Function::fmi3GetContinuousStateDerivatives)
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetEventIndicators(c: C, _z: *mut R, _nz: usize) -> St {
            f::model_exchange_only::<M>(c, $crate::Function::fmi3GetEventIndicators)
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetContinuousStates(c: C, _x: *mut R, _nx: usize) -> St {
            f::model_exchange_only::<M>(c, $crate::Function::fmi3GetContinuousStates)
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
            c: C,
            _nominals: *mut R,
            _nx: usize,
        ) -> St {
            f::model_exchange_only::<M>(c, $crate::Function::fmi3GetNominalsOfContinuousStates)
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(c: C, _n: *mut usize) -> St {
            f::model_exchange_only::<M>(c, $crate::Function::fmi3GetNumberOfEventIndicators)
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(c: C, _n: *mut usize) -> St {
            f::model_exchange_only::<M>(c, $crate::Function::fmi3GetNumberOfContinuousStates)
        }

    };
    // The Model Exchange functions of a model that implements `ModelExchange`.
    (@exchange model_exchange) => {
        #[no_mangle]
        pub unsafe extern "C" fn fmi3EnterEventMode(c: C) -> St {
            f::fmi3EnterEventMode::<M>(c)
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
            c: C,
            discrete_states_need_update: *mut B,
            terminate_simulation: *mut B,
            nominals_changed: *mut B,
            values_changed: *mut B,
            next_event_time_defined: *mut B,
            next_event_time: *mut R,
        ) -> St {
            f::fmi3UpdateDiscreteStates::<M>(
                c,
                discrete_states_need_update,
                terminate_simulation,
                nominals_changed,
                values_changed,
                next_event_time_defined,
                next_event_time,
            )
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(c: C) -> St {
            f::fmi3EnterContinuousTimeMode::<M>(c)
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
            c: C,
            no_set_prior: B,
            enter_event_mode: *mut B,
            terminate_simulation: *mut B,
        ) -> St {
            f::fmi3CompletedIntegratorStep::<M>(c, no_set_prior, enter_event_mode, terminate_simulation)
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetTime(c: C, time: R) -> St {
            f::fmi3SetTime::<M>(c, time)
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetContinuousStates(c: C, x: *const R, nx: usize) -> St {
            f::fmi3SetContinuousStates::<M>(c, x, nx)
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
            c: C,
            dx: *mut R,
            nx: usize,
        ) -> St {
            f::fmi3GetContinuousStateDerivatives::<M>(c, dx, nx)
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetEventIndicators(c: C, z: *mut R, nz: usize) -> St {
            f::fmi3GetEventIndicators::<M>(c, z, nz)
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetContinuousStates(c: C, x: *mut R, nx: usize) -> St {
            f::fmi3GetContinuousStates::<M>(c, x, nx)
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
            c: C,
            nominals: *mut R,
            nx: usize,
        ) -> St {
            f::fmi3GetNominalsOfContinuousStates::<M>(c, nominals, nx)
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(c: C, n: *mut usize) -> St {
            f::fmi3GetNumberOfEventIndicators::<M>(c, n)
        }
        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(c: C, n: *mut usize) -> St {
            f::fmi3GetNumberOfContinuousStates::<M>(c, n)
        }
        // The table must say so too, or the modelDescription would not offer what is exported.
        const _: () = assert!(
            <M as $crate::TandemModel>::MODEL_EXCHANGE,
            "a model exported with model_exchange must set TandemModel::MODEL_EXCHANGE"
        );
    };
    ($model:ty) => {
        $crate::export_fmi3!($model, co_simulation);
    };
    ($model:ty, $interfaces:ident) => {
        /// FMI 3.0 C API of this FMU (generated by `fmi_tandem::export_fmi3!`).
        #[allow(non_snake_case, clippy::missing_safety_doc, missing_docs)]
        pub mod fmi3_exports {
            use super::*;
            use $crate::fmi3::api as f;
            use $crate::fmi3::{
                fmi3Binary, fmi3Boolean as B, fmi3Byte, fmi3Clock, fmi3ClockUpdateCallback,
                fmi3DependencyKind, fmi3FMUState as S, fmi3Float32, fmi3Float64 as R,
                fmi3Instance as C, fmi3InstanceEnvironment as Env, fmi3Int16, fmi3Int32,
                fmi3Int64, fmi3Int8, fmi3IntermediateUpdateCallback, fmi3IntervalQualifier,
                fmi3LockPreemptionCallback, fmi3LogMessageCallback as Log, fmi3Status as St,
                fmi3String as Str, fmi3UInt16, fmi3UInt32, fmi3UInt64, fmi3UInt8,
                fmi3UnlockPreemptionCallback, fmi3ValueReference as Vr,
            };
            type M = $model;

            // ---- common functions ----------------------------------------------------------

            #[no_mangle]
            pub extern "C" fn fmi3GetVersion() -> *const ::std::ffi::c_char {
                f::fmi3GetVersion()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                c: C,
                on: B,
                n: usize,
                categories: *const Str,
            ) -> St {
                f::fmi3SetDebugLogging::<M>(c, on, n, categories)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                name: Str,
                token: Str,
                resources: Str,
                _visible: B,
                logging: B,
                env: Env,
                log: Log,
            ) -> C {
                f::fmi3InstantiateModelExchange::<M>(name, token, resources, logging, env, log)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                name: Str,
                token: Str,
                resources: Str,
                visible: B,
                logging: B,
                event_mode_used: B,
                early_return_allowed: B,
                required: *const Vr,
                n_required: usize,
                env: Env,
                log: Log,
                intermediate_update: fmi3IntermediateUpdateCallback,
            ) -> C {
                f::fmi3InstantiateCoSimulation::<M>(
                    name,
                    token,
                    resources,
                    visible,
                    logging,
                    event_mode_used,
                    early_return_allowed,
                    required,
                    n_required,
                    env,
                    log,
                    intermediate_update,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                name: Str,
                token: Str,
                _resources: Str,
                _visible: B,
                logging: B,
                env: Env,
                log: Log,
                _clock_update: fmi3ClockUpdateCallback,
                _lock_preemption: fmi3LockPreemptionCallback,
                _unlock_preemption: fmi3UnlockPreemptionCallback,
            ) -> C {
                f::fmi3InstantiateScheduledExecution::<M>(name, token, logging, env, log)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeInstance(c: C) {
                f::fmi3FreeInstance::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(
                c: C,
                tol_defined: B,
                tol: R,
                start: R,
                stop_defined: B,
                stop: R,
            ) -> St {
                f::fmi3EnterInitializationMode::<M>(c, tol_defined, tol, start, stop_defined, stop)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitInitializationMode(c: C) -> St {
                f::fmi3ExitInitializationMode::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3Terminate(c: C) -> St {
                f::fmi3Terminate::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3Reset(c: C) -> St {
                f::fmi3Reset::<M>(c)
            }

            // ---- getting and setting values --------------------------------------------------

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFloat64(
                c: C,
                vr: *const Vr,
                n: usize,
                v: *mut R,
                nv: usize,
            ) -> St {
                f::fmi3GetFloat64::<M>(c, vr, n, v, nv)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFloat64(
                c: C,
                vr: *const Vr,
                n: usize,
                v: *const R,
                nv: usize,
            ) -> St {
                f::fmi3SetFloat64::<M>(c, vr, n, v, nv)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt64(
                c: C,
                vr: *const Vr,
                n: usize,
                v: *mut fmi3Int64,
                nv: usize,
            ) -> St {
                f::fmi3GetInt64::<M>(c, vr, n, v, nv)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt64(
                c: C,
                vr: *const Vr,
                n: usize,
                v: *const fmi3Int64,
                nv: usize,
            ) -> St {
                f::fmi3SetInt64::<M>(c, vr, n, v, nv)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBoolean(
                c: C,
                vr: *const Vr,
                n: usize,
                v: *mut B,
                nv: usize,
            ) -> St {
                f::fmi3GetBoolean::<M>(c, vr, n, v, nv)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBoolean(
                c: C,
                vr: *const Vr,
                n: usize,
                v: *const B,
                nv: usize,
            ) -> St {
                f::fmi3SetBoolean::<M>(c, vr, n, v, nv)
            }

            // The types this FMU has no variables of: getters and setters with nValues, ...
            $crate::export_fmi3!(@no_variables
                fmi3GetFloat32(*mut fmi3Float32), fmi3SetFloat32(*const fmi3Float32),
                fmi3GetInt8(*mut fmi3Int8), fmi3SetInt8(*const fmi3Int8),
                fmi3GetUInt8(*mut fmi3UInt8), fmi3SetUInt8(*const fmi3UInt8),
                fmi3GetInt16(*mut fmi3Int16), fmi3SetInt16(*const fmi3Int16),
                fmi3GetUInt16(*mut fmi3UInt16), fmi3SetUInt16(*const fmi3UInt16),
                fmi3GetInt32(*mut fmi3Int32), fmi3SetInt32(*const fmi3Int32),
                fmi3GetUInt32(*mut fmi3UInt32), fmi3SetUInt32(*const fmi3UInt32),
                fmi3GetUInt64(*mut fmi3UInt64), fmi3SetUInt64(*const fmi3UInt64),
            );
            // ... String, which a model may have (text parameters), ...
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetString(
                c: C,
                vr: *const Vr,
                n: usize,
                v: *mut Str,
                nv: usize,
            ) -> St {
                f::fmi3GetString::<M>(c, vr, n, v, nv)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetString(
                c: C,
                vr: *const Vr,
                n: usize,
                v: *const Str,
                nv: usize,
            ) -> St {
                f::fmi3SetString::<M>(c, vr, n, v, nv)
            }
            // ... Binary, with the sizes of its values, ...
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBinary(
                c: C,
                vr: *const Vr,
                n: usize,
                _sizes: *mut usize,
                _v: *mut fmi3Binary,
                _nv: usize,
            ) -> St {
                f::fmi3GetBinary::<M>(c, vr, n)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBinary(
                c: C,
                vr: *const Vr,
                n: usize,
                _sizes: *const usize,
                _v: *const fmi3Binary,
                _nv: usize,
            ) -> St {
                f::fmi3SetBinary::<M>(c, vr, n)
            }
            // ... and Clock, without nValues.
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetClock(
                c: C,
                vr: *const Vr,
                n: usize,
                _v: *mut fmi3Clock,
            ) -> St {
                f::fmi3GetClock::<M>(c, vr, n)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetClock(
                c: C,
                vr: *const Vr,
                n: usize,
                _v: *const fmi3Clock,
            ) -> St {
                f::fmi3SetClock::<M>(c, vr, n)
            }

            // ---- variable dependencies ---------------------------------------------------------

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
                c: C,
                _vr: Vr,
                _n: *mut usize,
            ) -> St {
                f::fmi3GetNumberOfVariableDependencies::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetVariableDependencies(
                c: C,
                _dependent: Vr,
                _element_indices_of_dependent: *mut usize,
                _independents: *mut Vr,
                _element_indices_of_independents: *mut usize,
                _kinds: *mut fmi3DependencyKind,
                _n: usize,
            ) -> St {
                f::fmi3GetVariableDependencies::<M>(c)
            }

            // ---- FMU state -----------------------------------------------------------------

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFMUState(c: C, s: *mut S) -> St {
                f::fmi3GetFMUState::<M>(c, s)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFMUState(c: C, s: S) -> St {
                f::fmi3SetFMUState::<M>(c, s)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeFMUState(c: C, s: *mut S) -> St {
                f::fmi3FreeFMUState::<M>(c, s)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
                c: C,
                s: S,
                size: *mut usize,
            ) -> St {
                f::fmi3SerializedFMUStateSize::<M>(c, s, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                c: C,
                s: S,
                bytes: *mut fmi3Byte,
                size: usize,
            ) -> St {
                f::fmi3SerializeFMUState::<M>(c, s, bytes, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                c: C,
                bytes: *const fmi3Byte,
                size: usize,
                s: *mut S,
            ) -> St {
                f::fmi3DeserializeFMUState::<M>(c, bytes, size, s)
            }

            // ---- derivatives -----------------------------------------------------------------

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
                c: C,
                unknowns: *const Vr,
                n_unknowns: usize,
                knowns: *const Vr,
                n_knowns: usize,
                seed: *const R,
                n_seed: usize,
                sensitivity: *mut R,
                n_sensitivity: usize,
            ) -> St {
                f::fmi3GetDirectionalDerivative::<M>(
                    c,
                    unknowns,
                    n_unknowns,
                    knowns,
                    n_knowns,
                    seed,
                    n_seed,
                    sensitivity,
                    n_sensitivity,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetAdjointDerivative(
                c: C,
                unknowns: *const Vr,
                n_unknowns: usize,
                knowns: *const Vr,
                n_knowns: usize,
                seed: *const R,
                n_seed: usize,
                sensitivity: *mut R,
                n_sensitivity: usize,
            ) -> St {
                f::fmi3GetAdjointDerivative::<M>(
                    c,
                    unknowns,
                    n_unknowns,
                    knowns,
                    n_knowns,
                    seed,
                    n_seed,
                    sensitivity,
                    n_sensitivity,
                )
            }

            // ---- configuration mode ------------------------------------------------------------

            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterConfigurationMode(c: C) -> St {
                f::fmi3EnterConfigurationMode::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitConfigurationMode(c: C) -> St {
                f::fmi3ExitConfigurationMode::<M>(c)
            }

            // ---- clocks ----------------------------------------------------------------------

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetIntervalDecimal(
                c: C,
                _vr: *const Vr,
                _n: usize,
                _intervals: *mut R,
                _qualifiers: *mut fmi3IntervalQualifier,
            ) -> St {
                f::fmi3GetIntervalDecimal::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetIntervalFraction(
                c: C,
                _vr: *const Vr,
                _n: usize,
                _counters: *mut fmi3UInt64,
                _resolutions: *mut fmi3UInt64,
                _qualifiers: *mut fmi3IntervalQualifier,
            ) -> St {
                f::fmi3GetIntervalFraction::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetShiftDecimal(
                c: C,
                _vr: *const Vr,
                _n: usize,
                _shifts: *mut R,
            ) -> St {
                f::fmi3GetShiftDecimal::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetShiftFraction(
                c: C,
                _vr: *const Vr,
                _n: usize,
                _counters: *mut fmi3UInt64,
                _resolutions: *mut fmi3UInt64,
            ) -> St {
                f::fmi3GetShiftFraction::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetIntervalDecimal(
                c: C,
                _vr: *const Vr,
                _n: usize,
                _intervals: *const R,
            ) -> St {
                f::fmi3SetIntervalDecimal::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetIntervalFraction(
                c: C,
                _vr: *const Vr,
                _n: usize,
                _counters: *const fmi3UInt64,
                _resolutions: *const fmi3UInt64,
            ) -> St {
                f::fmi3SetIntervalFraction::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetShiftDecimal(
                c: C,
                _vr: *const Vr,
                _n: usize,
                _shifts: *const R,
            ) -> St {
                f::fmi3SetShiftDecimal::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetShiftFraction(
                c: C,
                _vr: *const Vr,
                _n: usize,
                _counters: *const fmi3UInt64,
                _resolutions: *const fmi3UInt64,
            ) -> St {
                f::fmi3SetShiftFraction::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(c: C) -> St {
                f::fmi3EvaluateDiscreteStates::<M>(c)
            }
            // ---- Model Exchange: real with `model_exchange`, refusals without -------------

            $crate::export_fmi3!(@exchange $interfaces);

            // ---- co-simulation ---------------------------------------------------------------

            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterStepMode(c: C) -> St {
                f::fmi3EnterStepMode::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetOutputDerivatives(
                c: C,
                _vr: *const Vr,
                _n: usize,
                _orders: *const fmi3Int32,
                _v: *mut R,
                _nv: usize,
            ) -> St {
                f::fmi3GetOutputDerivatives::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DoStep(
                c: C,
                t: R,
                h: R,
                no_set_prior: B,
                event_handling_needed: *mut B,
                terminate_simulation: *mut B,
                early_return: *mut B,
                last_successful_time: *mut R,
            ) -> St {
                f::fmi3DoStep::<M>(
                    c,
                    t,
                    h,
                    no_set_prior,
                    event_handling_needed,
                    terminate_simulation,
                    early_return,
                    last_successful_time,
                )
            }

            // ---- scheduled execution -----------------------------------------------------------

            #[no_mangle]
            pub unsafe extern "C" fn fmi3ActivateModelPartition(
                c: C,
                _clock: Vr,
                _activation_time: R,
            ) -> St {
                f::fmi3ActivateModelPartition::<M>(c)
            }
        }
    };
}

/// Exports both C APIs, FMI 2.0 ([`export_fmi2!`](crate::export_fmi2)) and FMI 3.0
/// ([`export_fmi3!`](crate::export_fmi3)), for the model type `$model`: one binary serves the
/// archives of both versions, since the names of the two APIs do not clash.
#[macro_export]
macro_rules! export_tandem_fmu {
    ($model:ty) => {
        $crate::export_fmi2!($model);
        $crate::export_fmi3!($model);
    };
    ($model:ty, model_exchange) => {
        $crate::export_fmi2!($model, model_exchange);
        $crate::export_fmi3!($model, model_exchange);
    };
}
