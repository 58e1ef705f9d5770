//! The C types of FMI 2.0, as in `fmi2TypesPlatform.h` and `fmi2FunctionTypes.h`.

#![allow(non_camel_case_types, non_snake_case)]

use crate::logging::Status;
use std::ffi::{c_char, c_int, c_uint, c_void};

/// `fmi2Component`: the instance handle.
pub type fmi2Component = *mut c_void;
/// `fmi2ComponentEnvironment`: the master's pointer passed back to its callbacks.
pub type fmi2ComponentEnvironment = *mut c_void;
/// `fmi2FMUstate`: a saved FMU state.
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
/// `fmi2ModelExchange`.
pub const FMI2_MODEL_EXCHANGE: fmi2Type = 0;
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
            Status::Discard => fmi2Status::fmi2Discard,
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
