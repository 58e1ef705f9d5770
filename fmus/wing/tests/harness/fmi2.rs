//! FMI 2.0: the C API ([`Fmi2`]), its state table ([`TABLE`]), and the co-simulation
//! interface ([`Fmi2Cs`]) with the operations only FMI 2.0 has (fmi2CancelStep, the status
//! queries, the String accessors).

use super::calls::{self, Calls, Op, Type, Values};
use super::source::Source;
use super::source::{instance_name, maybe_null, maybe_null_mut, token_argument};
use super::state_machine::{Path, State, Table};
use super::{ins, out, Api, Call, Experiment, Fixture, FmuState, Importer, Instance};
use super::{Exchanged, Instantiation, Interface, Names, References, Status, Step};
use crate::master2::Master;
use aeroelastic_wing_fmu::fmi2_exports::*;
use fmi_tandem::fmi2::*;
use std::ffi::{c_char, CStr};
use std::ptr::{null, null_mut};

/// The FMI 2.0 C API.
pub struct Fmi2;

/// FMI 2.0 co-simulation.
pub struct Fmi2Cs;

/// FMI 2.0 Model Exchange.
pub struct Fmi2Me;

fn status(s: fmi2Status) -> Status {
    match s {
        fmi2Status::fmi2OK => Status::Ok,
        fmi2Status::fmi2Warning => Status::Warning,
        fmi2Status::fmi2Discard => Status::Discard,
        fmi2Status::fmi2Error => Status::Error,
        fmi2Status::fmi2Fatal => Status::Fatal,
        fmi2Status::fmi2Pending => Status::Pending,
    }
}

impl Importer for Master {
    fn new() -> Self {
        Master::new()
    }
    fn lines(&self) -> usize {
        Master::lines(self)
    }
    fn since(&self, n: usize) -> Vec<(Status, String, String)> {
        let lines = Master::since(self, n).into_iter();
        lines.map(|(s, c, m)| (status(s), c, m)).collect()
    }
    fn clear(&self) {
        Master::clear(self);
    }
}

/// fmi2DoStep's noSetFMUStatePriorToCurrentPoint.
#[derive(Debug)]
pub struct Step2(pub fmi2Boolean);

impl Default for Step2 {
    fn default() -> Self {
        Step2(1)
    }
}

impl Step for Step2 {}

impl Api for Fmi2 {
    const NAME: &'static str = "FMI 2.0";
    const NAMES: Names = Names {
        free_instance: "fmi2FreeInstance",
        setup_experiment: "fmi2SetupExperiment",
        enter_initialization: "fmi2EnterInitializationMode",
        exit_initialization: "fmi2ExitInitializationMode",
        terminate: "fmi2Terminate",
        reset: "fmi2Reset",
        debug_logging: "fmi2SetDebugLogging",
        get: ["fmi2GetReal", "fmi2GetInteger", "fmi2GetBoolean"],
        set: ["fmi2SetReal", "fmi2SetInteger", "fmi2SetBoolean"],
        fmu_state: [
            "fmi2GetFMUstate",
            "fmi2SetFMUstate",
            "fmi2FreeFMUstate",
            "fmi2SerializedFMUstateSize",
            "fmi2SerializeFMUstate",
            "fmi2DeSerializeFMUstate",
        ],
        do_step: "fmi2DoStep",
        current_time: "fmi2GetRealStatus(fmi2LastSuccessfulTime)",
    };
    const SETUP_EXPERIMENT: bool = true;

    type Status = fmi2Status;
    type Boolean = fmi2Boolean;
    type Integer = fmi2Integer;
    type Importer = Master;
    type Step = Step2;

    fn status(s: fmi2Status) -> Status {
        status(s)
    }
    fn time() -> Option<u32> {
        None
    }

    fn boolean(source: &mut Source, ints: &[i32]) -> fmi2Boolean {
        source.pick(ints)
    }
    fn from_bool(b: bool) -> fmi2Boolean {
        fmi2Boolean::from(b)
    }
    /// As an Integer: a C int, any value.
    fn boolean_value(source: &mut Source) -> fmi2Boolean {
        Self::integer_value(source)
    }
    fn integer_value(source: &mut Source) -> fmi2Integer {
        if source.one_in(3) {
            source.word() as i32
        } else {
            source.pick(&[0, 1, 1, 2, 2, 3, -1, i32::MIN, i32::MAX])
        }
    }
    fn n_values(_: &mut Source, n: usize) -> usize {
        n
    }
    fn draw_step(source: &mut Source) -> Step2 {
        Step2(source.pick(&[0, 1]))
    }

    unsafe fn free_instance(c: Instance) {
        fmi2FreeInstance(c);
    }
    unsafe fn setup_experiment(c: Instance, e: &Experiment<fmi2Boolean>) -> fmi2Status {
        let (tolerance, stop) = (e.tolerance_defined, e.stop_defined);
        fmi2SetupExperiment(c, tolerance, e.tolerance, e.start, stop, e.stop)
    }
    unsafe fn enter_initialization(c: Instance, _: &Experiment<fmi2Boolean>) -> fmi2Status {
        fmi2EnterInitializationMode(c)
    }
    unsafe fn exit_initialization(c: Instance) -> fmi2Status {
        fmi2ExitInitializationMode(c)
    }
    unsafe fn terminate(c: Instance) -> fmi2Status {
        fmi2Terminate(c)
    }
    unsafe fn reset(c: Instance) -> fmi2Status {
        fmi2Reset(c)
    }
    unsafe fn debug_logging(
        c: Instance,
        on: i32,
        n: usize,
        names: *const *const c_char,
    ) -> fmi2Status {
        fmi2SetDebugLogging(c, on, n, names)
    }
    unsafe fn get(
        c: Instance,
        (vr, n): References,
        v: &mut Values<Self>,
        null: bool,
    ) -> fmi2Status {
        match v {
            Values::Real(v) => fmi2GetReal(c, vr, n, out(v, null)),
            Values::Integer(v) => fmi2GetInteger(c, vr, n, out(v, null)),
            Values::Boolean(v) => fmi2GetBoolean(c, vr, n, out(v, null)),
        }
    }
    unsafe fn set(c: Instance, (vr, n): References, v: &Values<Self>, null: bool) -> fmi2Status {
        match v {
            Values::Real(v) => fmi2SetReal(c, vr, n, ins(v, null)),
            Values::Integer(v) => fmi2SetInteger(c, vr, n, ins(v, null)),
            Values::Boolean(v) => fmi2SetBoolean(c, vr, n, ins(v, null)),
        }
    }
    unsafe fn get_fmu_state(c: Instance, s: *mut FmuState) -> fmi2Status {
        fmi2GetFMUstate(c, s)
    }
    unsafe fn set_fmu_state(c: Instance, s: FmuState) -> fmi2Status {
        fmi2SetFMUstate(c, s)
    }
    unsafe fn free_fmu_state(c: Instance, s: *mut FmuState) -> fmi2Status {
        fmi2FreeFMUstate(c, s)
    }
    unsafe fn state_size(c: Instance, s: FmuState, size: *mut usize) -> fmi2Status {
        fmi2SerializedFMUstateSize(c, s, size)
    }
    unsafe fn serialize(c: Instance, s: FmuState, bytes: *mut u8, size: usize) -> fmi2Status {
        fmi2SerializeFMUstate(c, s, bytes.cast(), size)
    }
    unsafe fn deserialize(c: Instance, b: *const u8, size: usize, s: *mut FmuState) -> fmi2Status {
        fmi2DeSerializeFMUstate(c, b.cast(), size, s)
    }
    unsafe fn do_step(c: Instance, t: f64, h: f64, step: &mut Step2) -> fmi2Status {
        fmi2DoStep(c, t, h, step.0)
    }
    unsafe fn current_time(c: Instance, t: *mut f64) -> fmi2Status {
        fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, t)
    }
    unsafe fn enter_event_mode(c: Instance) -> fmi2Status {
        fmi2EnterEventMode(c)
    }
    unsafe fn event_iteration(c: Instance, null: bool) -> fmi2Status {
        let mut info = event_info();
        fmi2NewDiscreteStates(c, if null { null_mut() } else { &mut info })
    }
    unsafe fn enter_continuous_time_mode(c: Instance) -> fmi2Status {
        fmi2EnterContinuousTimeMode(c)
    }
    unsafe fn completed_integrator_step(c: Instance, asked: &mut bool) -> fmi2Status {
        let (mut enter, mut terminate) = (0, 0);
        let status = fmi2CompletedIntegratorStep(c, 1, &mut enter, &mut terminate);
        *asked = (enter, terminate) != (0, 0);
        status
    }
    unsafe fn set_time(c: Instance, t: f64) -> fmi2Status {
        fmi2SetTime(c, t)
    }
    unsafe fn set_continuous_states(c: Instance, x: *const f64, n: usize) -> fmi2Status {
        fmi2SetContinuousStates(c, x, n)
    }
    unsafe fn get_exchanged(c: Instance, what: Exchanged, x: *mut f64, n: usize) -> fmi2Status {
        match what {
            Exchanged::Derivatives => fmi2GetDerivatives(c, x, n),
            Exchanged::EventIndicators => fmi2GetEventIndicators(c, x, n),
            Exchanged::States => fmi2GetContinuousStates(c, x, n),
            Exchanged::Nominals => fmi2GetNominalsOfContinuousStates(c, x, n),
        }
    }
    const EXCHANGE_NAMES: [&'static str; 10] = [
        "fmi2EnterEventMode",
        "fmi2NewDiscreteStates",
        "fmi2EnterContinuousTimeMode",
        "fmi2CompletedIntegratorStep",
        "fmi2SetTime",
        "fmi2SetContinuousStates",
        "fmi2GetDerivatives",
        "fmi2GetEventIndicators",
        "fmi2GetContinuousStates",
        "fmi2GetNominalsOfContinuousStates",
    ];

    fn every_function() -> Vec<(&'static str, Call<Self>)> {
        plain_calls![Fmi2, f:
            fmi2GetString([0].as_ptr(), 0, [null()].as_mut_ptr()),
            fmi2SetString([0].as_ptr(), 0, [c"".as_ptr()].as_ptr()),
            fmi2GetDirectionalDerivative([0].as_ptr(), 0, [0].as_ptr(), 0, &0.0, &mut 0.0),
            fmi2EnterEventMode(),
            fmi2NewDiscreteStates(&mut event_info()),
            fmi2EnterContinuousTimeMode(),
            fmi2CompletedIntegratorStep(1, &mut 0, &mut 0),
            fmi2SetTime(f.time),
            fmi2SetContinuousStates([0.0].as_ptr(), 0),
            fmi2GetDerivatives([0.0].as_mut_ptr(), 0),
            fmi2GetEventIndicators([0.0].as_mut_ptr(), 0),
            fmi2GetContinuousStates([0.0].as_mut_ptr(), 0),
            fmi2GetNominalsOfContinuousStates([0.0].as_mut_ptr(), 0),
            fmi2SetRealInputDerivatives([0].as_ptr(), 0, [1].as_ptr(), [0.0].as_ptr()),
            fmi2GetRealOutputDerivatives([0].as_ptr(), 0, [1].as_ptr(), [0.0].as_mut_ptr()),
            fmi2CancelStep(),
            fmi2GetStatus(0, &mut fmi2Status::fmi2OK),
            fmi2GetRealStatus(FMI2_LAST_SUCCESSFUL_TIME, &mut 0.0),
            fmi2GetIntegerStatus(0, &mut 0),
            fmi2GetBooleanStatus(FMI2_TERMINATED, &mut 0),
            fmi2GetStringStatus(1, &mut null()),
        ]
    }
}

/// An fmi2Instantiate drawn from `source` (some arguments invalid, some asking for the other
/// interface); an instance of `interface` is kept, one of the other freed at once.
/// A valid `fmi2Instantiate` of the wing as `interface`: no resources, not visible, no logging.
unsafe fn instantiate_as(importer: &Master, token: &CStr, interface: fmi2Type) -> Instance {
    let name = c"wing".as_ptr();
    fmi2Instantiate(
        name,
        interface,
        token.as_ptr(),
        null(),
        &importer.functions,
        0,
        0,
    )
}

fn instantiation<'a>(
    source: &mut Source,
    token: &'a CStr,
    importer: &Master,
    interface: fmi2Type,
) -> Instantiation<'a> {
    let name = instance_name(source);
    let fmu_type = source.pick(&[1, 1, 1, 1, 0, 2, -1]);
    let guid = token_argument(source, token);
    let logger = !source.one_in(10);
    let mut functions = importer.functions;
    if !logger {
        functions.logger = None;
    }
    let null_functions = !logger && source.one_in(2);
    let logging_on = source.pick(&[0, 1, 2]);
    Instantiation {
        what: format!(
            "fmi2Instantiate({name:?}, {fmu_type}, {guid:?}, logger {logger}, \
             callbacks {}, loggingOn {logging_on})",
            if null_functions { "NULL" } else { "given" }
        ),
        // Model Exchange is offered too: such an instance is valid, and freed at once
        // (the Model Exchange interface has harnesses of its own).
        valid: name.is_some_and(|n| !n.is_empty())
            && (fmu_type == FMI2_CO_SIMULATION || fmu_type == FMI2_MODEL_EXCHANGE)
            && guid == Some(token),
        logger,
        logging_on: logging_on != 0,
        keep: fmu_type == interface,
        // SAFETY: NULL or NUL-terminated strings, NULL or valid callbacks whose environment
        // (the Master's log) outlives the instance; the FMU copies the callbacks.
        call: Box::new(move || unsafe {
            let functions: *const fmi2CallbackFunctions =
                if null_functions { null() } else { &functions };
            fmi2Instantiate(
                name.map_or(null(), CStr::as_ptr),
                fmu_type,
                guid.map_or(null(), CStr::as_ptr),
                null(),
                functions,
                0,
                logging_on,
            )
        }),
    }
}

fn event_info() -> fmi2EventInfo {
    fmi2EventInfo {
        newDiscreteStatesNeeded: 0,
        terminateSimulation: 0,
        nominalsOfContinuousStatesChanged: 0,
        valuesOfContinuousStatesChanged: 0,
        nextEventTimeDefined: 0,
        nextEventTime: 0.0,
    }
}

use State::{ContinuousTimeMode, EventMode};
use State::{Error, InitializationMode, Instantiated, StepFailed, StepMode, Terminated};

/// FMI 2.0 (fmi-standard v2.0.5) section 4.2.4, "State Machine of Calling Sequence from Master
/// to Slave": the table of functions against the states, the columns this FMU can be in (a
/// numbered cell, a condition on the variable, is an allowed call; start/end, stepInProgress,
/// stepCanceled and fatal are never reached).
pub const TABLE: Table = Table {
    columns: &[
        ("instantiated", &[Instantiated]),
        ("Initialization Mode", &[InitializationMode]),
        ("stepComplete", &[StepMode]),
        ("stepFailed", &[StepFailed]),
        ("terminated", &[Terminated]),
        ("error", &[Error]),
    ],
    rows: "
        #                                   inst init step fail term error
        fmi2SetDebugLogging                 x    x    x    x    x    x
        fmi2FreeInstance                    x    x    x    x    x    x
        fmi2SetupExperiment                 x    .    .    .    .    .
        fmi2EnterInitializationMode         x    .    .    .    .    .
        fmi2ExitInitializationMode          .    x    .    .    .    .
        fmi2Terminate                       .    .    x    x    .    .
        fmi2Reset                           x    x    x    x    x    x
        fmi2GetReal                         .    x    x    x    x    x
        fmi2GetInteger                      .    x    x    x    x    x
        fmi2GetBoolean                      .    x    x    x    x    x
        fmi2GetString                       .    x    x    x    x    x
        fmi2SetReal                         x    x    x    .    .    .
        fmi2SetInteger                      x    x    x    .    .    .
        fmi2SetBoolean                      x    x    x    .    .    .
        fmi2SetString                       x    x    x    .    .    .
        fmi2GetFMUstate                     x    x    x    x    x    x
        fmi2SetFMUstate                     x    x    x    x    x    x
        fmi2FreeFMUstate                    x    x    x    x    x    x
        fmi2SerializedFMUstateSize          x    x    x    x    x    x
        fmi2SerializeFMUstate               x    x    x    x    x    x
        fmi2DeSerializeFMUstate             x    x    x    x    x    x
        fmi2GetDirectionalDerivative        .    x    x    x    x    x
        fmi2SetRealInputDerivatives         x    x    x    .    .    .
        fmi2GetRealOutputDerivatives        .    .    x    x    x    x
        fmi2DoStep                          .    .    x    .    .    .
        fmi2CancelStep                      .    .    .    .    .    .
        fmi2GetStatus                       .    .    x    x    x    .
        fmi2GetRealStatus                   .    .    x    x    x    .
        fmi2GetIntegerStatus                .    .    x    x    x    .
        fmi2GetBooleanStatus                .    .    x    x    x    .
        fmi2GetStringStatus                 .    .    x    x    x    .
        # Model exchange: not in the co-simulation table. The layer answers them in every
        # state that it does not support them, rather than with an illegal call sequence.
        fmi2EnterEventMode                  x    x    x    x    x    x
        fmi2NewDiscreteStates               x    x    x    x    x    x
        fmi2EnterContinuousTimeMode         x    x    x    x    x    x
        fmi2CompletedIntegratorStep         x    x    x    x    x    x
        fmi2SetTime                         x    x    x    x    x    x
        fmi2SetContinuousStates             x    x    x    x    x    x
        fmi2GetDerivatives                  x    x    x    x    x    x
        fmi2GetEventIndicators              x    x    x    x    x    x
        fmi2GetContinuousStates             x    x    x    x    x    x
        fmi2GetNominalsOfContinuousStates   x    x    x    x    x    x
    ",
};

// ---- co-simulation -----------------------------------------------------------------------------

impl Interface for Fmi2Cs {
    type Api = Fmi2;
    const NAME: &'static str = "FMI 2.0 co-simulation";
    #[rustfmt::skip]
    const OPS: &'static [(Op, usize)] = &[
        (Op::Instantiate, 2), (Op::Free, 1), (Op::Setup, 3), (Op::Enter, 3), (Op::Exit, 3),
        (Op::Terminate, 1), (Op::Reset, 1), (Op::Logging, 2),
        (Op::Get(Type::Real), 4), (Op::Get(Type::Integer), 2), (Op::Get(Type::Boolean), 2),
        (Op::GetString, 1),
        (Op::Set(Type::Real), 10), (Op::Set(Type::Integer), 2), (Op::Set(Type::Boolean), 2),
        (Op::SetString, 1),
        (Op::GetState, 3), (Op::SetState, 3), (Op::FreeState, 2), (Op::StateSize, 1),
        (Op::Serialize, 2), (Op::Deserialize, 4),
        (Op::DoStep, 14), (Op::CancelStep, 1), (Op::StatusQuery, 2), (Op::Unsupported, 1),
        (Op::Start, 3),
    ];
    const UNSUPPORTED: usize = 13;
    const DERIVATIVES: usize = 1;
    const TABLE: Table = TABLE;
    const PATHS: &'static [(Path, State)] = &[
        (Path::Instantiated, Instantiated),
        (Path::InitializationMode, InitializationMode),
        (Path::Initialized, StepMode),
        (Path::AfterDiscard, StepFailed),
        (Path::Terminated, Terminated),
        (Path::InitializationFailed, Error),
    ];

    fn instantiation<'a>(
        source: &mut Source,
        token: &'a CStr,
        importer: &Master,
    ) -> Instantiation<'a> {
        instantiation(source, token, importer, FMI2_CO_SIMULATION)
    }

    unsafe fn instantiate(importer: &Master, token: &CStr) -> Instance {
        instantiate_as(importer, token, FMI2_CO_SIMULATION)
    }

    unsafe fn unsupported(c: Instance, which: usize, n: usize) -> fmi2Status {
        let vr = [0u32, 3];
        let order = [1, 1];
        let mut x = [0.0f64; 4];
        let mut info = event_info();
        let (mut a, mut b) = (0, 0);
        let px = x.as_mut_ptr();
        match which {
            0 => fmi2GetDirectionalDerivative(c, vr.as_ptr(), n, vr.as_ptr(), n, px, px),
            1 => fmi2EnterEventMode(c),
            2 => fmi2NewDiscreteStates(c, &mut info),
            3 => fmi2EnterContinuousTimeMode(c),
            4 => fmi2CompletedIntegratorStep(c, 1, &mut a, &mut b),
            5 => fmi2SetTime(c, 1.0),
            6 => fmi2SetContinuousStates(c, px, n),
            7 => fmi2GetDerivatives(c, px, n),
            8 => fmi2GetEventIndicators(c, px, n),
            9 => fmi2GetContinuousStates(c, px, n),
            10 => fmi2GetNominalsOfContinuousStates(c, px, n),
            11 => fmi2SetRealInputDerivatives(c, vr.as_ptr(), n, order.as_ptr(), px),
            _ => fmi2GetRealOutputDerivatives(c, vr.as_ptr(), n, order.as_ptr(), px),
        }
    }

    fn operate(calls: &mut Calls<Self>, op: Op, slot: Option<usize>, source: &mut Source) {
        let c = calls.component(slot);
        match op {
            Op::CancelStep => {
                // SAFETY: c is NULL or live.
                calls.call(slot, "fmi2CancelStep".into(), || unsafe {
                    fmi2CancelStep(c)
                });
            }
            Op::StatusQuery => status_query(calls, slot, source),
            Op::GetString | Op::SetString => strings(calls, op == Op::GetString, slot, source),
            _ => panic!("{op:?} is no operation of {}", Self::NAME),
        }
    }

    /// FMI 2.0 passes NULL sizes in its own operation ([`Op::StateSize`]).
    fn null_size(_: &mut Source) -> bool {
        false
    }
}

fn status_query(calls: &mut Calls<Fmi2Cs>, slot: Option<usize>, source: &mut Source) {
    let c = calls.component(slot);
    let kind = source.pick(&[0, 1, 2, 2, 3, 3, 4, -1, i32::MIN]);
    let null_value = source.one_in(8);
    let which = source.below(5);
    let (mut status_value, mut real, mut int, mut boolean) = (fmi2Status::fmi2OK, f64::NAN, 0, -7);
    let mut string: *const c_char = null();
    let names = [
        "fmi2GetStatus",
        "fmi2GetRealStatus",
        "fmi2GetIntegerStatus",
        "fmi2GetBooleanStatus",
        "fmi2GetStringStatus",
    ];
    let what = format!("{}({kind}, NULL value: {null_value})", names[which]);
    // SAFETY: every value pointer is NULL or valid.
    let status = calls.call(slot, what, || unsafe {
        match (which, null_value) {
            (0, false) => fmi2GetStatus(c, kind, &mut status_value),
            (0, true) => fmi2GetStatus(c, kind, null_mut()),
            (1, false) => fmi2GetRealStatus(c, kind, &mut real),
            (1, true) => fmi2GetRealStatus(c, kind, null_mut()),
            (2, false) => fmi2GetIntegerStatus(c, kind, &mut int),
            (2, true) => fmi2GetIntegerStatus(c, kind, null_mut()),
            (3, false) => fmi2GetBooleanStatus(c, kind, &mut boolean),
            (3, true) => fmi2GetBooleanStatus(c, kind, null_mut()),
            (_, false) => fmi2GetStringStatus(c, kind, &mut string),
            (_, true) => fmi2GetStringStatus(c, kind, null_mut()),
        }
    });
    if status == Status::Ok && null_value {
        calls.fail(format!(
            "{} with a NULL value returned fmi2OK",
            names[which]
        ));
    }
    if status == Status::Ok && which == 1 && !real.is_finite() {
        calls.fail(format!("fmi2GetRealStatus({kind}) gave {real}"));
    }
    if status == Status::Ok && which == 3 && boolean != 0 && boolean != 1 {
        calls.fail(format!("fmi2GetBooleanStatus({kind}) gave {boolean}"));
    }
}

/// fmi2GetString or fmi2SetString, on an FMU without String variables.
fn strings(calls: &mut Calls<Fmi2Cs>, get: bool, slot: Option<usize>, source: &mut Source) {
    let c = calls.component(slot);
    let vrs = calls.value_references(source, Type::Real);
    let text = c"text";
    let mut values: Vec<*const c_char> = (0..vrs.len())
        .map(|_| {
            if source.one_in(3) {
                null()
            } else {
                text.as_ptr()
            }
        })
        .collect();
    let vr_ptr = maybe_null(source, vrs.as_ptr(), vrs.len());
    let value_ptr = maybe_null_mut(source, values.as_mut_ptr(), vrs.len());
    let name = if get {
        "fmi2GetString"
    } else {
        "fmi2SetString"
    };
    // SAFETY: each pointer is NULL or holds vrs.len() elements, the strings NULL or valid.
    let status = calls.call(slot, format!("{name}({vrs:?})"), || unsafe {
        if get {
            fmi2GetString(c, vr_ptr, vrs.len(), value_ptr)
        } else {
            fmi2SetString(c, vr_ptr, vrs.len(), value_ptr.cast_const())
        }
    });
    if !vrs.is_empty() && status != Status::Error {
        calls.fail(format!(
            "{name}({vrs:?}) on an FMU without strings returned {status:?}"
        ));
    }
}

/// FMI 2.0 section 3.2.3, "State Machine of Calling Sequence" of Model Exchange: the table of
/// functions against instantiated, Initialization Mode, Event Mode, Continuous-Time Mode,
/// terminated and error (a numbered cell, a condition on the variable, is an allowed call:
/// fmi2SetReal in Continuous-Time Mode for continuous inputs, the other setters not there).
pub const ME_TABLE: Table = Table {
    columns: &[
        ("instantiated", &[Instantiated]),
        ("Initialization Mode", &[InitializationMode]),
        ("Event Mode", &[EventMode]),
        ("Continuous-Time Mode", &[ContinuousTimeMode]),
        ("terminated", &[Terminated]),
        ("error", &[Error]),
    ],
    rows: "
        #                                   inst init evnt cont term error
        fmi2SetDebugLogging                 x    x    x    x    x    x
        fmi2FreeInstance                    x    x    x    x    x    x
        fmi2SetupExperiment                 x    .    .    .    .    .
        fmi2EnterInitializationMode         x    .    .    .    .    .
        fmi2ExitInitializationMode          .    x    .    .    .    .
        fmi2Terminate                       .    .    x    x    .    .
        fmi2Reset                           x    x    x    x    x    x
        fmi2GetReal                         .    x    x    x    x    x
        fmi2GetInteger                      .    x    x    x    x    x
        fmi2GetBoolean                      .    x    x    x    x    x
        fmi2GetString                       .    x    x    x    x    x
        fmi2SetReal                         x    x    x    x    .    .
        fmi2SetInteger                      x    x    x    .    .    .
        fmi2SetBoolean                      x    x    x    .    .    .
        fmi2SetString                       x    x    x    .    .    .
        fmi2GetFMUstate                     x    x    x    x    x    x
        fmi2SetFMUstate                     x    x    x    x    x    x
        fmi2FreeFMUstate                    x    x    x    x    x    x
        fmi2SerializedFMUstateSize          x    x    x    x    x    x
        fmi2SerializeFMUstate               x    x    x    x    x    x
        fmi2DeSerializeFMUstate             x    x    x    x    x    x
        fmi2GetDirectionalDerivative        .    x    x    x    x    x
        fmi2EnterEventMode                  .    .    x    x    .    .
        fmi2NewDiscreteStates               .    .    x    .    .    .
        fmi2EnterContinuousTimeMode         .    .    x    .    .    .
        fmi2CompletedIntegratorStep         .    .    .    x    .    .
        fmi2SetTime                         .    .    x    x    .    .
        fmi2SetContinuousStates             .    .    .    x    .    .
        fmi2GetDerivatives                  .    .    x    x    x    x
        fmi2GetEventIndicators              .    x    x    x    x    x
        fmi2GetContinuousStates             .    x    x    x    x    x
        fmi2GetNominalsOfContinuousStates   x    .    x    x    x    x
        # Co-simulation: not in the Model Exchange table. A Model Exchange instance answers
        # them in every state as not supported, rather than with an illegal call sequence.
        fmi2SetRealInputDerivatives         x    x    x    x    x    x
        fmi2GetRealOutputDerivatives        x    x    x    x    x    x
        fmi2DoStep                          x    x    x    x    x    x
        fmi2CancelStep                      x    x    x    x    x    x
        fmi2GetStatus                       x    x    x    x    x    x
        fmi2GetRealStatus                   x    x    x    x    x    x
        fmi2GetIntegerStatus                x    x    x    x    x    x
        fmi2GetBooleanStatus                x    x    x    x    x    x
        fmi2GetStringStatus                 x    x    x    x    x    x
    ",
};

// ---- Model Exchange ----------------------------------------------------------------------------

impl Interface for Fmi2Me {
    type Api = Fmi2;
    const NAME: &'static str = "FMI 2.0 Model Exchange";
    #[rustfmt::skip]
    const OPS: &'static [(Op, usize)] = &[
        (Op::Instantiate, 2), (Op::Free, 1), (Op::Setup, 3), (Op::Enter, 3), (Op::Exit, 3),
        (Op::Terminate, 1), (Op::Reset, 1), (Op::Logging, 2),
        (Op::Get(Type::Real), 4), (Op::Get(Type::Integer), 2), (Op::Get(Type::Boolean), 2),
        (Op::Set(Type::Real), 8), (Op::Set(Type::Integer), 2), (Op::Set(Type::Boolean), 2),
        (Op::GetState, 3), (Op::SetState, 3), (Op::FreeState, 2), (Op::StateSize, 1),
        (Op::Serialize, 2), (Op::Deserialize, 4),
        // Refused: Model Exchange has no DoStep.
        (Op::DoStep, 1), (Op::Exchange, 24), (Op::Unsupported, 1), (Op::Start, 3),
    ];
    const UNSUPPORTED: usize = 5;
    const DERIVATIVES: usize = 1;
    const TABLE: Table = ME_TABLE;
    const PATHS: &'static [(Path, State)] = &[
        (Path::Instantiated, Instantiated),
        (Path::InitializationMode, InitializationMode),
        (Path::Initialized, EventMode),
        (Path::ContinuousTime, ContinuousTimeMode),
        (Path::TerminatedAtEvent, Terminated),
        (Path::InitializationFailed, Error),
    ];

    fn instantiation<'a>(
        source: &mut Source,
        token: &'a CStr,
        importer: &Master,
    ) -> Instantiation<'a> {
        instantiation(source, token, importer, FMI2_MODEL_EXCHANGE)
    }

    unsafe fn instantiate(importer: &Master, token: &CStr) -> Instance {
        instantiate_as(importer, token, FMI2_MODEL_EXCHANGE)
    }

    /// The directional derivative, then what Model Exchange does not offer: co-simulation.
    unsafe fn unsupported(c: Instance, which: usize, n: usize) -> fmi2Status {
        let vr = [0u32, 3];
        let order = [1, 1];
        let mut x = [0.0f64; 4];
        let px = x.as_mut_ptr();
        match which {
            0 => fmi2GetDirectionalDerivative(c, vr.as_ptr(), n, vr.as_ptr(), n, px, px),
            1 => fmi2SetRealInputDerivatives(c, vr.as_ptr(), n, order.as_ptr(), px),
            2 => fmi2GetRealOutputDerivatives(c, vr.as_ptr(), n, order.as_ptr(), px),
            3 => fmi2CancelStep(c),
            _ => fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, px),
        }
    }

    fn operate(calls: &mut Calls<Self>, op: Op, slot: Option<usize>, source: &mut Source) {
        match op {
            Op::Exchange => calls::exchange(calls, slot, source),
            _ => panic!("{op:?} is no operation of {}", Self::NAME),
        }
    }

    fn null_size(_: &mut Source) -> bool {
        false
    }
}
