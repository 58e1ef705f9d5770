//! The generic functions behind the FMI 2.0 C API, one per function of `fmi2Functions.h`,
//! named as in the standard; [`export_fmi2!`](crate::export_fmi2) exports them for one model.

#![allow(non_snake_case, clippy::missing_safety_doc)]

use super::types::*;
use crate::ffi::{self, null_argument, slice, slice_mut, text, unsupported};
use crate::instance::{Allowed, Instance, Version};
use crate::logging::{CallResult, LogSink, Status};
use crate::model::FmuModel;
use crate::variables::{self, Kind};
use std::ffi::c_char;
use std::panic::catch_unwind;

const MODEL_EXCHANGE: &str = "this FMU implements co-simulation only";

/// The generic functions' safety contract, shared by all: `c` is NULL or a component returned
/// by [`fmi2Instantiate`] for the same model and not yet freed; array pointers are NULL or hold
/// the stated number of elements; string pointers are NULL or NUL-terminated.
unsafe fn call<M: FmuModel>(
    c: fmi2Component,
    function: &str,
    call: impl FnOnce(&mut Instance<M>) -> CallResult,
) -> fmi2Status {
    ffi::with_instance(c, function, call).into()
}

/// A sink that forwards to the master's logger with a "%s" format, so that a '%' in a message
/// is never read as a conversion.
fn master_sink(functions: Option<fmi2CallbackFunctions>, name: &str) -> LogSink {
    let logger = functions.and_then(|f| f.logger);
    let env = functions.map_or(std::ptr::null_mut(), |f| f.componentEnvironment);
    let name = ffi::c_string(name);
    Box::new(move |status, category, message| {
        let Some(logger) = logger else { return };
        let category = ffi::c_string(category.name());
        let message = ffi::c_string(message);
        // SAFETY: the master promised a valid logger; every pointer is a live C string.
        unsafe {
            logger(
                env,
                name.as_ptr(),
                status.into(),
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            );
        }
    })
}

// ---- common functions --------------------------------------------------------------------

/// `fmi2GetTypesPlatform`: "default".
#[must_use]
pub fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`: "2.0".
#[must_use]
pub fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2SetDebugLogging`.
pub unsafe fn fmi2SetDebugLogging<M: FmuModel>(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2SetDebugLogging";
    call::<M>(c, F, |instance| {
        let Some(pointers) = slice(categories, nCategories) else {
            return Err(null_argument(instance, F, "categories"));
        };
        let mut names = Vec::with_capacity(pointers.len());
        for &p in pointers {
            match text(p) {
                Some(name) => names.push(name),
                None => return Err(null_argument(instance, F, "categories[i]")),
            }
        }
        instance.set_debug_logging(F, loggingOn != 0, names.iter().map(|n| n.as_ref()))
    })
}

/// `fmi2Instantiate`: a new instance, or NULL (with a logged reason) for a wrong GUID, a
/// missing instance name or a request for model exchange.
pub unsafe fn fmi2Instantiate<M: FmuModel>(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    _fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let callbacks = (!functions.is_null()).then(|| *functions);
    let name = text(instanceName).map(|n| n.into_owned());
    let guid = text(fmuGUID).map(|g| g.into_owned());
    catch_unwind(|| instantiate::<M>(name, fmuType, guid, callbacks, loggingOn != 0))
        .unwrap_or(std::ptr::null_mut())
}

fn instantiate<M: FmuModel>(
    name: Option<String>,
    fmu_type: fmi2Type,
    guid: Option<String>,
    callbacks: Option<fmi2CallbackFunctions>,
    logging_on: bool,
) -> fmi2Component {
    let id = M::INFO.model_identifier;
    let shown = name.clone().filter(|n| !n.is_empty());
    let shown = shown.as_deref().unwrap_or(id);
    let instance = Instance::<M>::new(
        shown,
        Version::Fmi2,
        logging_on,
        master_sink(callbacks, shown),
    );
    let expected = variables::token::<M>();
    let refusal = if name.as_deref().is_none_or(str::is_empty) {
        Some("fmi2Instantiate: missing instance name".to_owned())
    } else if fmu_type != FMI2_CO_SIMULATION {
        Some(format!(
            "fmi2Instantiate: fmuType = {fmu_type} requested, but {MODEL_EXCHANGE} (fmi2CoSimulation = 1)"
        ))
    } else if guid.as_deref() != Some(expected.as_str()) {
        Some(format!(
            "fmi2Instantiate: wrong GUID {} (this binary is {expected}): the modelDescription \
             does not belong to this binary",
            guid.as_deref().unwrap_or("NULL")
        ))
    } else {
        None
    };
    if let Some(message) = refusal {
        instance.fail(&message);
        return std::ptr::null_mut();
    }
    ffi::into_handle(instance)
}

/// `fmi2FreeInstance`.
pub unsafe fn fmi2FreeInstance<M: FmuModel>(c: fmi2Component) {
    ffi::free_handle::<M>(c);
}

/// `fmi2SetupExperiment`: the start time is taken, and the stop time when it is defined; the
/// tolerance does not matter to a fixed-step model.
pub unsafe fn fmi2SetupExperiment<M: FmuModel>(
    c: fmi2Component,
    _toleranceDefined: fmi2Boolean,
    _tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2SetupExperiment";
    let stop = (stopTimeDefined != 0).then_some(stopTime);
    call::<M>(c, F, |i| i.setup_experiment(F, startTime, stop))
}

/// `fmi2EnterInitializationMode`.
pub unsafe fn fmi2EnterInitializationMode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    const F: &str = "fmi2EnterInitializationMode";
    call::<M>(c, F, |i| i.enter_initialization_mode(F))
}

/// `fmi2ExitInitializationMode`: validates the parameters and computes the calculated ones.
pub unsafe fn fmi2ExitInitializationMode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    const F: &str = "fmi2ExitInitializationMode";
    call::<M>(c, F, |i| i.exit_initialization_mode(F))
}

/// `fmi2Terminate`.
pub unsafe fn fmi2Terminate<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    const F: &str = "fmi2Terminate";
    call::<M>(c, F, |i| i.terminate(F))
}

/// `fmi2Reset`.
pub unsafe fn fmi2Reset<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    call::<M>(c, "fmi2Reset", Instance::reset)
}

// ---- getting and setting values ----------------------------------------------------------

/// Reads values of `kind` through `convert` into `value`.
unsafe fn get_values<M: FmuModel, T>(
    c: fmi2Component,
    function: &str,
    kind: Kind,
    (vr, nvr, value): (*const fmi2ValueReference, usize, *mut T),
    convert: impl Fn(f64) -> T,
) -> fmi2Status {
    call::<M>(c, function, |instance| {
        let Some(vrs) = slice(vr, nvr) else {
            return Err(null_argument(instance, function, "vr"));
        };
        let Some(values) = slice_mut(value, nvr) else {
            return Err(null_argument(instance, function, "value"));
        };
        instance.get(function, kind, vrs, |i, x| values[i] = convert(x))
    })
}

/// Sets values of `kind`, each converted by `convert`.
unsafe fn set_values<M: FmuModel, T: Copy>(
    c: fmi2Component,
    function: &str,
    kind: Kind,
    (vr, nvr, value): (*const fmi2ValueReference, usize, *const T),
    convert: impl Fn(T) -> f64,
) -> fmi2Status {
    call::<M>(c, function, |instance| {
        let Some(vrs) = slice(vr, nvr) else {
            return Err(null_argument(instance, function, "vr"));
        };
        let Some(values) = slice(value, nvr) else {
            return Err(null_argument(instance, function, "value"));
        };
        instance.set(function, kind, vrs, |i| convert(values[i]))
    })
}

/// `fmi2GetReal`.
pub unsafe fn fmi2GetReal<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    get_values::<M, _>(c, "fmi2GetReal", Kind::Real, (vr, nvr, value), |x| x)
}

/// `fmi2GetInteger`: the enumerations.
pub unsafe fn fmi2GetInteger<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    get_values::<M, _>(c, "fmi2GetInteger", crate::INTEGER, (vr, nvr, value), |x| {
        x as fmi2Integer
    })
}

/// `fmi2GetBoolean`.
pub unsafe fn fmi2GetBoolean<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    get_values::<M, _>(c, "fmi2GetBoolean", Kind::Boolean, (vr, nvr, value), |x| {
        fmi2Boolean::from(x != 0.0)
    })
}

/// `fmi2GetString`: the layer has no String variables, so any value reference is an error.
pub unsafe fn fmi2GetString<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    _value: *mut fmi2String,
) -> fmi2Status {
    no_strings::<M>(c, "fmi2GetString", Allowed::READABLE, vr, nvr)
}

/// `fmi2SetReal`.
pub unsafe fn fmi2SetReal<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    set_values::<M, _>(c, "fmi2SetReal", Kind::Real, (vr, nvr, value), |x| x)
}

/// `fmi2SetInteger`: the enumerations.
pub unsafe fn fmi2SetInteger<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    set_values::<M, _>(
        c,
        "fmi2SetInteger",
        crate::INTEGER,
        (vr, nvr, value),
        f64::from,
    )
}

/// `fmi2SetBoolean`.
pub unsafe fn fmi2SetBoolean<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    set_values::<M, _>(c, "fmi2SetBoolean", Kind::Boolean, (vr, nvr, value), |b| {
        f64::from(u8::from(b != 0))
    })
}

/// `fmi2SetString`: the layer has no String variables, so any value reference is an error.
pub unsafe fn fmi2SetString<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    _value: *const fmi2String,
) -> fmi2Status {
    no_strings::<M>(c, "fmi2SetString", Allowed::SETTABLE, vr, nvr)
}

unsafe fn no_strings<M: FmuModel>(
    c: fmi2Component,
    function: &str,
    allowed: Allowed,
    vr: *const fmi2ValueReference,
    nvr: usize,
) -> fmi2Status {
    call::<M>(c, function, |instance| {
        instance.allow(function, allowed)?;
        let Some(vrs) = slice(vr, nvr) else {
            return Err(null_argument(instance, function, "vr"));
        };
        match vrs.first() {
            None => Ok(Status::Ok),
            Some(vr) => Err(instance.fail(&format!(
                "{function}: value reference {vr} is not a String variable (this FMU has none)"
            ))),
        }
    })
}

// ---- FMU state ---------------------------------------------------------------------------

/// `fmi2GetFMUstate`: a new saved state in `*s`, or, when `*s` already holds one of this
/// FMU's states, that state overwritten.
pub unsafe fn fmi2GetFMUstate<M: FmuModel>(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2GetFMUstate";
    call::<M>(c, F, |instance| {
        if s.is_null() {
            return Err(null_argument(instance, F, "FMUstate"));
        }
        match ffi::state_of::<M>(*s) {
            Some(existing) => instance.snapshot_into(&mut existing.snapshot),
            None => *s = ffi::state_handle(instance.snapshot()),
        }
        Ok(Status::Ok)
    })
}

/// `fmi2SetFMUstate`.
pub unsafe fn fmi2SetFMUstate<M: FmuModel>(c: fmi2Component, s: fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2SetFMUstate";
    call::<M>(c, F, |instance| match ffi::state_of::<M>(s) {
        Some(saved) => instance.restore(&saved.snapshot),
        None => Err(instance.fail(&format!(
            "{F}: FMUstate {s:?} is not a state of this FMU (NULL, freed or foreign)"
        ))),
    })
}

/// `fmi2FreeFMUstate`: frees `*s` and sets it to NULL (a NULL `*s` is ignored).
pub unsafe fn fmi2FreeFMUstate<M: FmuModel>(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2FreeFMUstate";
    call::<M>(c, F, |instance| {
        if s.is_null() {
            return Err(null_argument(instance, F, "FMUstate"));
        }
        if (*s).is_null() {
            return Ok(Status::Ok);
        }
        if !ffi::free_state::<M>(*s) {
            return Err(instance.fail(&format!(
                "{F}: FMUstate {:?} is not a state of this FMU (freed or foreign)",
                *s
            )));
        }
        *s = std::ptr::null_mut();
        Ok(Status::Ok)
    })
}

/// `fmi2SerializedFMUstateSize`.
pub unsafe fn fmi2SerializedFMUstateSize<M: FmuModel>(
    c: fmi2Component,
    s: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializedFMUstateSize";
    call::<M>(c, F, |instance| {
        if size.is_null() {
            return Err(null_argument(instance, F, "size"));
        }
        let Some(saved) = ffi::state_of::<M>(s) else {
            return Err(instance.fail(&format!("{F}: FMUstate {s:?} is not a state of this FMU")));
        };
        *size = instance.serialize(&saved.snapshot).len();
        Ok(Status::Ok)
    })
}

/// `fmi2SerializeFMUstate`: writes the state's bytes into `serializedState` of `size` bytes.
pub unsafe fn fmi2SerializeFMUstate<M: FmuModel>(
    c: fmi2Component,
    s: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializeFMUstate";
    call::<M>(c, F, |instance| {
        let Some(saved) = ffi::state_of::<M>(s) else {
            return Err(instance.fail(&format!("{F}: FMUstate {s:?} is not a state of this FMU")));
        };
        let bytes = instance.serialize(&saved.snapshot);
        let Some(out) = slice_mut(serializedState.cast::<u8>(), size) else {
            return Err(null_argument(instance, F, "serializedState"));
        };
        if out.len() != bytes.len() {
            return Err(instance.fail(&format!(
                "{F}: size = {size}, but the state takes {} bytes (fmi2SerializedFMUstateSize)",
                bytes.len()
            )));
        }
        out.copy_from_slice(&bytes);
        Ok(Status::Ok)
    })
}

/// `fmi2DeSerializeFMUstate`: a new saved state in `*s` from `size` bytes.
pub unsafe fn fmi2DeSerializeFMUstate<M: FmuModel>(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    s: *mut fmi2FMUstate,
) -> fmi2Status {
    const F: &str = "fmi2DeSerializeFMUstate";
    call::<M>(c, F, |instance| {
        if s.is_null() {
            return Err(null_argument(instance, F, "FMUstate"));
        }
        let Some(bytes) = slice(serializedState.cast::<u8>(), size) else {
            return Err(null_argument(instance, F, "serializedState"));
        };
        let snapshot = instance.deserialize(F, bytes)?;
        match ffi::state_of::<M>(*s) {
            Some(existing) => existing.snapshot = snapshot,
            None => *s = ffi::state_handle(snapshot),
        }
        Ok(Status::Ok)
    })
}

// ---- what this layer does not provide ----------------------------------------------------

/// `fmi2GetDirectionalDerivative`: not supported (providesDirectionalDerivative = false).
pub unsafe fn fmi2GetDirectionalDerivative<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    const F: &str = "fmi2GetDirectionalDerivative";
    call::<M>(
        c,
        F,
        unsupported(F, "providesDirectionalDerivative = false"),
    )
}

/// A model-exchange function: not supported.
pub unsafe fn model_exchange_only<M: FmuModel>(
    c: fmi2Component,
    function: &'static str,
) -> fmi2Status {
    call::<M>(c, function, unsupported(function, MODEL_EXCHANGE))
}

/// `fmi2SetRealInputDerivatives`: not supported (canInterpolateInputs = false).
pub unsafe fn fmi2SetRealInputDerivatives<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    const F: &str = "fmi2SetRealInputDerivatives";
    call::<M>(c, F, unsupported(F, "canInterpolateInputs = false"))
}

/// `fmi2GetRealOutputDerivatives`: not supported (maxOutputDerivativeOrder = 0).
pub unsafe fn fmi2GetRealOutputDerivatives<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    const F: &str = "fmi2GetRealOutputDerivatives";
    call::<M>(c, F, unsupported(F, "maxOutputDerivativeOrder = 0"))
}

// ---- co-simulation -----------------------------------------------------------------------

/// `fmi2DoStep`: integrates exactly the step the master gives.
pub unsafe fn fmi2DoStep<M: FmuModel>(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    const F: &str = "fmi2DoStep";
    call::<M>(c, F, |i| {
        i.do_step(F, currentCommunicationPoint, communicationStepSize)
    })
}

/// `fmi2CancelStep`: steps are synchronous, so there is nothing to cancel.
pub unsafe fn fmi2CancelStep<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    const F: &str = "fmi2CancelStep";
    call::<M>(c, F, unsupported(F, "fmi2DoStep never returns fmi2Pending"))
}

/// Writes a status value after checking the call and the pointer. A status kind the FMU does
/// not provide is answered with fmi2Discard, as FMI 2.0 section 4.2.3 says ("the slave is not
/// able to return the required status information").
unsafe fn status_value<M: FmuModel, T>(
    c: fmi2Component,
    function: &str,
    value: *mut T,
    read: impl FnOnce(&Instance<M>) -> Result<T, String>,
) -> fmi2Status {
    call::<M>(c, function, |instance| {
        instance.allow(function, Allowed::AFTER_STEP)?;
        if value.is_null() {
            return Err(null_argument(instance, function, "value"));
        }
        match read(instance) {
            Ok(v) => {
                *value = v;
                Ok(Status::Ok)
            }
            Err(message) => {
                instance.log(
                    Status::Discard,
                    crate::logging::Category::Discard,
                    &format!("{function}: {message}"),
                );
                Err(Status::Discard)
            }
        }
    })
}

fn no_such_status(kind: fmi2StatusKind) -> String {
    format!("status kind {kind} is not provided (steps are synchronous, never pending)")
}

/// `fmi2GetStatus`: not provided (steps never pend).
pub unsafe fn fmi2GetStatus<M: FmuModel>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    status_value::<M, _>(c, "fmi2GetStatus", value, |_| Err(no_such_status(s)))
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime` is the current communication point.
pub unsafe fn fmi2GetRealStatus<M: FmuModel>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    status_value::<M, _>(c, "fmi2GetRealStatus", value, |i| {
        if s == FMI2_LAST_SUCCESSFUL_TIME {
            Ok(i.last_successful_time())
        } else {
            Err(no_such_status(s))
        }
    })
}

/// `fmi2GetIntegerStatus`: no integer status is defined.
pub unsafe fn fmi2GetIntegerStatus<M: FmuModel>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    status_value::<M, _>(c, "fmi2GetIntegerStatus", value, |_| Err(no_such_status(s)))
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated` says whether the model asked to end the simulation
/// when it discarded a step.
pub unsafe fn fmi2GetBooleanStatus<M: FmuModel>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    status_value::<M, _>(c, "fmi2GetBooleanStatus", value, |i| {
        if s == FMI2_TERMINATED {
            Ok(fmi2Boolean::from(i.terminate_requested()))
        } else {
            Err(no_such_status(s))
        }
    })
}

/// `fmi2GetStringStatus`: not provided.
pub unsafe fn fmi2GetStringStatus<M: FmuModel>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    status_value::<M, _>(c, "fmi2GetStringStatus", value, |_| Err(no_such_status(s)))
}
