//! The FMI 2.0 co-simulation C API: every function of `fmi2Functions.h`, each a thin
//! translation into [`Instance`]. All of the crate's `unsafe` lives here.
//!
//! Every function checks its pointers, catches panics (a panic must not unwind into the
//! master) and returns `fmi2Error` with a logged message when something is wrong. Functions
//! that do not apply to co-simulation, and the FMU-state functions (not provided yet), are
//! exported too, because masters refuse an FMU with missing symbols; they return `fmi2Error`.

#![allow(non_snake_case, non_camel_case_types)]

use super::instance::{CallResult, Instance, Status};
use crate::description::MODEL_IDENTIFIER;
use crate::variables::{self, Kind, SOLVER_TYPE};
use std::ffi::{c_char, c_int, c_uint, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

// ---- the C types, as in fmi2TypesPlatform.h and fmi2FunctionTypes.h -----------------------

/// `fmi2Component`: the instance handle.
pub type fmi2Component = *mut c_void;
/// `fmi2ComponentEnvironment`: the master's pointer passed back to its callbacks.
pub type fmi2ComponentEnvironment = *mut c_void;
/// `fmi2FMUstate`: a saved FMU state (not provided by this FMU).
pub type fmi2FMUstate = *mut c_void;
/// `fmi2ValueReference`.
pub type fmi2ValueReference = c_uint;
/// `fmi2Real`.
pub type fmi2Real = f64;
/// `fmi2Integer`.
pub type fmi2Integer = c_int;
/// `fmi2Boolean` (`fmi2True` = 1, `fmi2False` = 0).
pub type fmi2Boolean = c_int;
/// `fmi2String`.
pub type fmi2String = *const c_char;
/// `fmi2Byte`.
pub type fmi2Byte = c_char;
/// `fmi2Type` (`fmi2ModelExchange` = 0, `fmi2CoSimulation` = 1), taken as an int because a C
/// caller may pass any value.
pub type fmi2Type = c_int;
/// `fmi2StatusKind` (`fmi2DoStepStatus` = 0, `fmi2PendingStatus` = 1,
/// `fmi2LastSuccessfulTime` = 2, `fmi2Terminated` = 3), taken as an int for the same reason.
pub type fmi2StatusKind = c_int;

/// `fmi2CoSimulation`.
pub const FMI2_CO_SIMULATION: fmi2Type = 1;
/// `fmi2LastSuccessfulTime`.
pub const FMI2_LAST_SUCCESSFUL_TIME: fmi2StatusKind = 2;
/// `fmi2Terminated`.
pub const FMI2_TERMINATED: fmi2StatusKind = 3;

/// `fmi2Status`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum fmi2Status {
    /// `fmi2OK`.
    fmi2OK = 0,
    /// `fmi2Warning`.
    fmi2Warning = 1,
    /// `fmi2Discard`.
    fmi2Discard = 2,
    /// `fmi2Error`.
    fmi2Error = 3,
    /// `fmi2Fatal`.
    fmi2Fatal = 4,
    /// `fmi2Pending`.
    fmi2Pending = 5,
}

impl From<Status> for fmi2Status {
    fn from(s: Status) -> Self {
        match s {
            Status::Ok => fmi2Status::fmi2OK,
            Status::Warning => fmi2Status::fmi2Warning,
            Status::Error => fmi2Status::fmi2Error,
        }
    }
}

/// The logger function: variadic, a printf format followed by its arguments.
pub type fmi2LoggerFunction = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    ...
);
/// `fmi2CallbackLogger`: a logger or NULL.
pub type fmi2CallbackLogger = Option<fmi2LoggerFunction>;
/// `fmi2CallbackAllocateMemory`.
pub type fmi2CallbackAllocateMemory = Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>;
/// `fmi2CallbackFreeMemory`.
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(*mut c_void)>;
/// `fmi2StepFinished`.
pub type fmi2StepFinished = Option<unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status)>;

/// `fmi2CallbackFunctions`.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct fmi2CallbackFunctions {
    /// Where the FMU logs.
    pub logger: fmi2CallbackLogger,
    /// The master's calloc (unused: the instance lives on Rust's heap).
    pub allocateMemory: fmi2CallbackAllocateMemory,
    /// The master's free (unused).
    pub freeMemory: fmi2CallbackFreeMemory,
    /// Completion callback of asynchronous steps (unused: steps are synchronous).
    pub stepFinished: fmi2StepFinished,
    /// Passed back to `logger`.
    pub componentEnvironment: fmi2ComponentEnvironment,
}

/// `fmi2EventInfo` (model exchange only).
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct fmi2EventInfo {
    /// `newDiscreteStatesNeeded`.
    pub newDiscreteStatesNeeded: fmi2Boolean,
    /// `terminateSimulation`.
    pub terminateSimulation: fmi2Boolean,
    /// `nominalsOfContinuousStatesChanged`.
    pub nominalsOfContinuousStatesChanged: fmi2Boolean,
    /// `valuesOfContinuousStatesChanged`.
    pub valuesOfContinuousStatesChanged: fmi2Boolean,
    /// `nextEventTimeDefined`.
    pub nextEventTimeDefined: fmi2Boolean,
    /// `nextEventTime`.
    pub nextEventTime: fmi2Real,
}

// ---- plumbing ----------------------------------------------------------------------------

/// A sink that forwards to the master's logger with a "%s" format, so that a '%' in a message
/// is never read as a conversion.
fn master_sink(functions: Option<fmi2CallbackFunctions>, name: &str) -> super::instance::LogSink {
    let logger = functions.and_then(|f| f.logger);
    let env = functions.map_or(std::ptr::null_mut(), |f| f.componentEnvironment);
    let name = c_string(name);
    Box::new(move |status, category, message| {
        let Some(logger) = logger else { return };
        let category = c_string(category.name());
        let message = c_string(message);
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

fn c_string(text: &str) -> CString {
    CString::new(text.replace('\0', " ")).unwrap_or_default()
}

/// The text of a C string, `None` for NULL.
///
/// # Safety
/// `s` is NULL or a NUL-terminated string.
unsafe fn text<'a>(s: fmi2String) -> Option<std::borrow::Cow<'a, str>> {
    (!s.is_null()).then(|| CStr::from_ptr(s).to_string_lossy())
}

/// `n` elements at `ptr`: empty for n = 0 (any pointer), `None` for NULL otherwise.
///
/// # Safety
/// A non-NULL `ptr` points to `n` valid elements.
unsafe fn slice<'a, T>(ptr: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if ptr.is_null() {
        None
    } else {
        Some(std::slice::from_raw_parts(ptr, n))
    }
}

/// As [`slice`], writable.
///
/// # Safety
/// A non-NULL `ptr` points to `n` valid, writable elements not aliased elsewhere.
unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if ptr.is_null() {
        None
    } else {
        Some(std::slice::from_raw_parts_mut(ptr, n))
    }
}

fn panic_text(payload: &(dyn std::any::Any + Send)) -> &str {
    payload
        .downcast_ref::<&str>()
        .copied()
        .or_else(|| payload.downcast_ref::<String>().map(String::as_str))
        .unwrap_or("unknown panic")
}

/// Runs `call` on the instance behind `c`, turning a NULL component into fmi2Error and a panic
/// into fmi2Error with a logged message (the instance is then in the Error state).
///
/// # Safety
/// `c` is NULL or a component returned by [`fmi2Instantiate`] and not yet freed.
unsafe fn with_instance(
    c: fmi2Component,
    function: &str,
    call: impl FnOnce(&mut Instance) -> CallResult,
) -> fmi2Status {
    if c.is_null() {
        return fmi2Status::fmi2Error;
    }
    let instance = &mut *c.cast::<Instance>();
    match catch_unwind(AssertUnwindSafe(|| call(&mut *instance))) {
        Ok(Ok(status) | Err(status)) => status.into(),
        Err(payload) => {
            instance.poison();
            instance.fail(&format!(
                "{function}: internal error: {}",
                panic_text(&*payload)
            ));
            fmi2Status::fmi2Error
        }
    }
}

fn null_argument(instance: &Instance, function: &str, argument: &str) -> Status {
    instance.fail(&format!("{function}: argument {argument} is NULL"))
}

fn unsupported(function: &str, why: &str) -> impl FnOnce(&mut Instance) -> CallResult {
    let message = format!("{function}: not supported: {why}");
    move |instance| Err(instance.fail(&message))
}

const MODEL_EXCHANGE: &str = "this FMU implements co-simulation only";
const NO_FMU_STATE: &str = "canGetAndSetFMUstate = false and canSerializeFMUstate = false";

// ---- common functions --------------------------------------------------------------------

/// `fmi2GetTypesPlatform`: "default".
#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`: "2.0".
#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2SetDebugLogging`.
///
/// # Safety
/// `c` as for every function; `categories` is NULL or points to `nCategories` C strings.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2SetDebugLogging";
    with_instance(c, F, |instance| {
        let Some(pointers) = slice(categories, nCategories) else {
            return Err(null_argument(instance, F, "categories"));
        };
        let mut names = Vec::with_capacity(pointers.len());
        for &p in pointers {
            match text(p) {
                Some(name) => names.push(name.into_owned()),
                None => return Err(null_argument(instance, F, "categories[i]")),
            }
        }
        let names: Vec<&str> = names.iter().map(String::as_str).collect();
        instance.set_debug_logging(loggingOn != 0, &names)
    })
}

/// `fmi2Instantiate`: a new instance, or NULL (with a logged reason) for a wrong GUID, a
/// missing instance name or a request for model exchange.
///
/// # Safety
/// Every pointer is NULL or valid as the standard describes.
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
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
    catch_unwind(|| instantiate(name, fmuType, guid, callbacks, loggingOn != 0))
        .unwrap_or(std::ptr::null_mut())
}

fn instantiate(
    name: Option<String>,
    fmu_type: fmi2Type,
    guid: Option<String>,
    callbacks: Option<fmi2CallbackFunctions>,
    logging_on: bool,
) -> fmi2Component {
    let shown = name.clone().filter(|n| !n.is_empty());
    let instance = Instance::new(
        shown.as_deref().unwrap_or(MODEL_IDENTIFIER),
        logging_on,
        master_sink(callbacks, shown.as_deref().unwrap_or(MODEL_IDENTIFIER)),
    );
    let expected = variables::guid();
    let refusal = if shown.is_none() {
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
    Box::into_raw(Box::new(instance)).cast()
}

/// `fmi2FreeInstance`.
///
/// # Safety
/// `c` is NULL or a live component; it is invalid afterwards.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    if !c.is_null() {
        let instance = Box::from_raw(c.cast::<Instance>());
        let _ = catch_unwind(AssertUnwindSafe(|| drop(instance)));
    }
}

/// `fmi2SetupExperiment`: the start time is taken; tolerance and stop time do not matter to a
/// fixed-step model.
///
/// # Safety
/// `c` is NULL or a live component.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    _toleranceDefined: fmi2Boolean,
    _tolerance: fmi2Real,
    startTime: fmi2Real,
    _stopTimeDefined: fmi2Boolean,
    _stopTime: fmi2Real,
) -> fmi2Status {
    with_instance(c, "fmi2SetupExperiment", |i| i.setup_experiment(startTime))
}

/// `fmi2EnterInitializationMode`.
///
/// # Safety
/// `c` is NULL or a live component.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    with_instance(c, "fmi2EnterInitializationMode", |i| {
        i.enter_initialization_mode()
    })
}

/// `fmi2ExitInitializationMode`: validates the parameters and computes the calculated ones.
///
/// # Safety
/// `c` is NULL or a live component.
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    with_instance(c, "fmi2ExitInitializationMode", |i| {
        i.exit_initialization_mode()
    })
}

/// `fmi2Terminate`.
///
/// # Safety
/// `c` is NULL or a live component.
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    with_instance(c, "fmi2Terminate", Instance::terminate)
}

/// `fmi2Reset`.
///
/// # Safety
/// `c` is NULL or a live component.
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    with_instance(c, "fmi2Reset", Instance::reset)
}

// ---- getting and setting values ----------------------------------------------------------

/// Reads values of `kind` through `convert` into `value`.
///
/// # Safety
/// As the fmi2GetXXX functions.
unsafe fn get_values<T>(
    c: fmi2Component,
    function: &str,
    kind: Kind,
    (vr, nvr, value): (*const fmi2ValueReference, usize, *mut T),
    convert: impl Fn(f64) -> T,
) -> fmi2Status {
    with_instance(c, function, |instance| {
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
///
/// # Safety
/// As the fmi2SetXXX functions.
unsafe fn set_values<T: Copy>(
    c: fmi2Component,
    function: &str,
    kind: Kind,
    (vr, nvr, value): (*const fmi2ValueReference, usize, *const T),
    convert: impl Fn(T) -> f64,
) -> fmi2Status {
    with_instance(c, function, |instance| {
        let Some(vrs) = slice(vr, nvr) else {
            return Err(null_argument(instance, function, "vr"));
        };
        let Some(values) = slice(value, nvr) else {
            return Err(null_argument(instance, function, "value"));
        };
        instance.set(function, kind, vrs, |i| convert(values[i]))
    })
}

/// Any enumeration: the marker for fmi2Get/SetInteger.
const INTEGER: Kind = Kind::Enumeration(&SOLVER_TYPE);

/// `fmi2GetReal`.
///
/// # Safety
/// `c` is NULL or live; `vr` and `value` are NULL or hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    get_values(c, "fmi2GetReal", Kind::Real, (vr, nvr, value), |x| x)
}

/// `fmi2GetInteger`: the enumerations.
///
/// # Safety
/// `c` is NULL or live; `vr` and `value` are NULL or hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    get_values(c, "fmi2GetInteger", INTEGER, (vr, nvr, value), |x| x as i32)
}

/// `fmi2GetBoolean`.
///
/// # Safety
/// `c` is NULL or live; `vr` and `value` are NULL or hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    get_values(c, "fmi2GetBoolean", Kind::Boolean, (vr, nvr, value), |x| {
        fmi2Boolean::from(x != 0.0)
    })
}

/// `fmi2GetString`: the FMU has no String variables, so any value reference is an error.
///
/// # Safety
/// `c` is NULL or live; `vr` is NULL or holds `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    _value: *mut fmi2String,
) -> fmi2Status {
    no_strings(c, "fmi2GetString", vr, nvr)
}

/// `fmi2SetReal`.
///
/// # Safety
/// `c` is NULL or live; `vr` and `value` are NULL or hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    set_values(c, "fmi2SetReal", Kind::Real, (vr, nvr, value), |x| x)
}

/// `fmi2SetInteger`: the enumerations.
///
/// # Safety
/// `c` is NULL or live; `vr` and `value` are NULL or hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    set_values(c, "fmi2SetInteger", INTEGER, (vr, nvr, value), f64::from)
}

/// `fmi2SetBoolean`.
///
/// # Safety
/// `c` is NULL or live; `vr` and `value` are NULL or hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    set_values(c, "fmi2SetBoolean", Kind::Boolean, (vr, nvr, value), |b| {
        f64::from(u8::from(b != 0))
    })
}

/// `fmi2SetString`: the FMU has no String variables, so any value reference is an error.
///
/// # Safety
/// `c` is NULL or live; `vr` is NULL or holds `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    _value: *const fmi2String,
) -> fmi2Status {
    no_strings(c, "fmi2SetString", vr, nvr)
}

unsafe fn no_strings(
    c: fmi2Component,
    function: &str,
    vr: *const fmi2ValueReference,
    nvr: usize,
) -> fmi2Status {
    with_instance(c, function, |instance| {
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

// ---- FMU state and directional derivatives: not provided (a later issue) ------------------

/// `fmi2GetFMUstate`: not supported.
///
/// # Safety
/// `c` is NULL or a live component.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, _s: *mut fmi2FMUstate) -> fmi2Status {
    with_instance(
        c,
        "fmi2GetFMUstate",
        unsupported("fmi2GetFMUstate", NO_FMU_STATE),
    )
}

/// `fmi2SetFMUstate`: not supported.
///
/// # Safety
/// `c` is NULL or a live component.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, _s: fmi2FMUstate) -> fmi2Status {
    with_instance(
        c,
        "fmi2SetFMUstate",
        unsupported("fmi2SetFMUstate", NO_FMU_STATE),
    )
}

/// `fmi2FreeFMUstate`: not supported (no state is ever handed out).
///
/// # Safety
/// `c` is NULL or a live component.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, _s: *mut fmi2FMUstate) -> fmi2Status {
    with_instance(
        c,
        "fmi2FreeFMUstate",
        unsupported("fmi2FreeFMUstate", NO_FMU_STATE),
    )
}

/// `fmi2SerializedFMUstateSize`: not supported.
///
/// # Safety
/// `c` is NULL or a live component.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    _s: fmi2FMUstate,
    _size: *mut usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializedFMUstateSize";
    with_instance(c, F, unsupported(F, NO_FMU_STATE))
}

/// `fmi2SerializeFMUstate`: not supported.
///
/// # Safety
/// `c` is NULL or a live component.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    _s: fmi2FMUstate,
    _bytes: *mut fmi2Byte,
    _size: usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializeFMUstate";
    with_instance(c, F, unsupported(F, NO_FMU_STATE))
}

/// `fmi2DeSerializeFMUstate`: not supported.
///
/// # Safety
/// `c` is NULL or a live component.
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    _bytes: *const fmi2Byte,
    _size: usize,
    _s: *mut fmi2FMUstate,
) -> fmi2Status {
    const F: &str = "fmi2DeSerializeFMUstate";
    with_instance(c, F, unsupported(F, NO_FMU_STATE))
}

/// `fmi2GetDirectionalDerivative`: not supported (providesDirectionalDerivative = false).
///
/// # Safety
/// `c` is NULL or a live component.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _unknowns: *const fmi2ValueReference,
    _n_unknowns: usize,
    _knowns: *const fmi2ValueReference,
    _n_knowns: usize,
    _dv_known: *const fmi2Real,
    _dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetDirectionalDerivative";
    with_instance(
        c,
        F,
        unsupported(F, "providesDirectionalDerivative = false"),
    )
}

// ---- model exchange: not provided --------------------------------------------------------

macro_rules! model_exchange_only {
    ($( $name:ident ( $( $arg:ident : $ty:ty ),* ); )*) => {$(
        #[doc = concat!("`", stringify!($name), "`: model exchange only, so fmi2Error.")]
        ///
        /// # Safety
        /// `c` is NULL or a live component.
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: fmi2Component, $( $arg: $ty ),*) -> fmi2Status {
            $( let _ = $arg; )*
            with_instance(c, stringify!($name), unsupported(stringify!($name), MODEL_EXCHANGE))
        }
    )*};
}

model_exchange_only! {
    fmi2EnterEventMode();
    fmi2NewDiscreteStates(_event_info: *mut fmi2EventInfo);
    fmi2EnterContinuousTimeMode();
    fmi2CompletedIntegratorStep(
        _no_set_prior: fmi2Boolean,
        _enter_event_mode: *mut fmi2Boolean,
        _terminate: *mut fmi2Boolean
    );
    fmi2SetTime(_time: fmi2Real);
    fmi2SetContinuousStates(_x: *const fmi2Real, _nx: usize);
    fmi2GetDerivatives(_derivatives: *mut fmi2Real, _nx: usize);
    fmi2GetEventIndicators(_indicators: *mut fmi2Real, _ni: usize);
    fmi2GetContinuousStates(_x: *mut fmi2Real, _nx: usize);
    fmi2GetNominalsOfContinuousStates(_x_nominal: *mut fmi2Real, _nx: usize);
}

// ---- co-simulation -----------------------------------------------------------------------

/// `fmi2SetRealInputDerivatives`: not supported (canInterpolateInputs = false).
///
/// # Safety
/// `c` is NULL or a live component.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2SetRealInputDerivatives";
    with_instance(c, F, unsupported(F, "canInterpolateInputs = false"))
}

/// `fmi2GetRealOutputDerivatives`: not supported (maxOutputDerivativeOrder = 0).
///
/// # Safety
/// `c` is NULL or a live component.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetRealOutputDerivatives";
    with_instance(c, F, unsupported(F, "maxOutputDerivativeOrder = 0"))
}

/// `fmi2DoStep`: integrates exactly the step the master gives.
///
/// # Safety
/// `c` is NULL or a live component.
#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    with_instance(c, "fmi2DoStep", |i| {
        i.do_step(currentCommunicationPoint, communicationStepSize)
    })
}

/// `fmi2CancelStep`: steps are synchronous, so there is nothing to cancel.
///
/// # Safety
/// `c` is NULL or a live component.
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    const F: &str = "fmi2CancelStep";
    with_instance(c, F, unsupported(F, "fmi2DoStep never returns fmi2Pending"))
}

/// Writes a status value after checking the call and the pointer.
///
/// # Safety
/// `c` is NULL or live; `value` is NULL or writable.
unsafe fn status_value<T>(
    c: fmi2Component,
    function: &str,
    value: *mut T,
    read: impl FnOnce(&Instance) -> Result<T, String>,
) -> fmi2Status {
    with_instance(c, function, |instance| {
        instance.allow(function, super::instance::Allowed::AFTER_STEP)?;
        if value.is_null() {
            return Err(null_argument(instance, function, "value"));
        }
        match read(instance) {
            Ok(v) => {
                *value = v;
                Ok(Status::Ok)
            }
            Err(message) => Err(instance.fail(&format!("{function}: {message}"))),
        }
    })
}

fn no_such_status(kind: fmi2StatusKind) -> String {
    format!("status kind {kind} is not provided (steps are synchronous)")
}

/// `fmi2GetStatus`: not provided (steps never pend).
///
/// # Safety
/// `c` is NULL or live; `value` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    status_value(c, "fmi2GetStatus", value, |_| Err(no_such_status(s)))
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime` is the current communication point.
///
/// # Safety
/// `c` is NULL or live; `value` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    status_value(c, "fmi2GetRealStatus", value, |i| {
        if s == FMI2_LAST_SUCCESSFUL_TIME {
            Ok(i.last_successful_time())
        } else {
            Err(no_such_status(s))
        }
    })
}

/// `fmi2GetIntegerStatus`: no integer status is defined.
///
/// # Safety
/// `c` is NULL or live; `value` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    status_value(c, "fmi2GetIntegerStatus", value, |_| Err(no_such_status(s)))
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated` is always false (the wing never asks to stop).
///
/// # Safety
/// `c` is NULL or live; `value` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    status_value(c, "fmi2GetBooleanStatus", value, |_| {
        if s == FMI2_TERMINATED {
            Ok(0)
        } else {
            Err(no_such_status(s))
        }
    })
}

/// `fmi2GetStringStatus`: not provided.
///
/// # Safety
/// `c` is NULL or live; `value` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    status_value(c, "fmi2GetStringStatus", value, |_| Err(no_such_status(s)))
}
