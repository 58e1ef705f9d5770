//! FMI 3.0: the C API ([`Fmi3`]), its state table ([`TABLE`]), and the co-simulation
//! interface ([`Fmi3Cs`]) with the operations only FMI 3.0 has (fmi3EnterStepMode, the Binary
//! and Clock accessors).

use super::calls::{self, draw_reals, Calls, Op, Type, Values};
use super::source::{instance_name, maybe_null, token_argument, Source, KNOWN_BUGS};
use super::state_machine::{Path, State, Table};
use super::{ins, out, Api, Call, Experiment, Fixture, FmuState, Importer, Instance};
use super::{Exchanged, Instantiation, Interface, Names, References, Status, Step};
use crate::master3::{self, log_message, vr};
use aeroelastic_wing_fmu::fmi3_exports::*;
use fmi_tandem::fmi3::*;
use fmi_tandem::variables;
use std::ffi::{c_char, CStr};
use std::ptr::{null, null_mut};

/// The FMI 3.0 C API.
pub struct Fmi3;

/// FMI 3.0 co-simulation.
pub struct Fmi3Cs;

/// FMI 3.0 Model Exchange.
pub struct Fmi3Me;

fn status(s: fmi3Status) -> Status {
    match s {
        fmi3Status::fmi3OK => Status::Ok,
        fmi3Status::fmi3Warning => Status::Warning,
        fmi3Status::fmi3Discard => Status::Discard,
        fmi3Status::fmi3Error => Status::Error,
        fmi3Status::fmi3Fatal => Status::Fatal,
    }
}

impl Importer for master3::Importer {
    fn new() -> Self {
        master3::Importer::new()
    }
    fn lines(&self) -> usize {
        self.log.lock().unwrap().len()
    }
    fn since(&self, n: usize) -> Vec<(Status, String, String)> {
        let log = self.log.lock().unwrap();
        let lines = log[n..].iter();
        lines
            .map(|(s, c, m)| (status(*s), c.clone(), m.clone()))
            .collect()
    }
    fn clear(&self) {
        self.log.lock().unwrap().clear();
    }
}

/// fmi3DoStep's arguments besides the communication point and step size, and after the call
/// what it wrote into the out-arguments (which start as the opposite of what an accepted step
/// must write).
#[derive(Debug)]
pub struct Step3 {
    /// The out-argument passed as NULL, if one is (0 eventHandlingNeeded, 1
    /// terminateSimulation, 2 earlyReturn, 3 lastSuccessfulTime).
    pub null: Option<usize>,
    pub no_set_prior: bool,
    pub event_handling_needed: bool,
    pub terminate_simulation: bool,
    pub early_return: bool,
    pub last_successful_time: f64,
}

impl Default for Step3 {
    fn default() -> Self {
        Step3 {
            null: None,
            no_set_prior: true,
            event_handling_needed: true,
            terminate_simulation: true,
            early_return: true,
            last_successful_time: f64::NAN,
        }
    }
}

impl Step for Step3 {
    fn refused(&self) -> bool {
        self.null.is_some()
    }
    fn last_successful_time(&self) -> Option<f64> {
        Some(self.last_successful_time)
    }
    fn raised(&self) -> Option<String> {
        let terminate = self.terminate_simulation && !KNOWN_BUGS.stale_terminate_simulation;
        let (event, early) = (self.event_handling_needed, self.early_return);
        (event || early || terminate).then(|| {
            format!(
                "eventHandlingNeeded {event}, earlyReturn {early}, terminateSimulation {terminate}"
            )
        })
    }
}

impl Api for Fmi3 {
    const NAME: &'static str = "FMI 3.0";
    const NAMES: Names = Names {
        free_instance: "fmi3FreeInstance",
        setup_experiment: "(none)",
        enter_initialization: "fmi3EnterInitializationMode",
        exit_initialization: "fmi3ExitInitializationMode",
        terminate: "fmi3Terminate",
        reset: "fmi3Reset",
        debug_logging: "fmi3SetDebugLogging",
        get: ["fmi3GetFloat64", "fmi3GetInt64", "fmi3GetBoolean"],
        set: ["fmi3SetFloat64", "fmi3SetInt64", "fmi3SetBoolean"],
        fmu_state: [
            "fmi3GetFMUState",
            "fmi3SetFMUState",
            "fmi3FreeFMUState",
            "fmi3SerializedFMUStateSize",
            "fmi3SerializeFMUState",
            "fmi3DeserializeFMUState",
        ],
        do_step: "fmi3DoStep",
        current_time: "fmi3GetFloat64(time)",
    };
    const SETUP_EXPERIMENT: bool = false;

    type Status = fmi3Status;
    type Boolean = fmi3Boolean;
    type Integer = fmi3Int64;
    type Importer = master3::Importer;
    type Step = Step3;

    fn status(s: fmi3Status) -> Status {
        status(s)
    }
    fn time() -> Option<u32> {
        Some(variables::TIME_VALUE_REFERENCE)
    }

    fn boolean(source: &mut Source, _: &[i32]) -> bool {
        source.one_in(2)
    }
    fn from_bool(b: bool) -> bool {
        b
    }
    fn boolean_value(source: &mut Source) -> bool {
        source.one_in(2)
    }
    fn integer_value(source: &mut Source) -> i64 {
        if source.one_in(3) {
            source.word() as i64
        } else {
            source.pick(&[0, 1, 1, 2, 2, 3, -1, i64::MIN, i64::MAX, 1 << 40])
        }
    }
    /// Mostly right, sometimes not.
    fn n_values(source: &mut Source, n: usize) -> usize {
        match source.below(16) {
            0 => n + 1,
            1 => n.saturating_sub(1),
            _ => n,
        }
    }
    fn draw_step(source: &mut Source) -> Step3 {
        let choice = source.below(24);
        Step3 {
            null: (choice < 4).then_some(choice),
            no_set_prior: choice.is_multiple_of(2),
            ..Step3::default()
        }
    }

    unsafe fn free_instance(c: Instance) {
        fmi3FreeInstance(c);
    }
    unsafe fn setup_experiment(_: Instance, _: &Experiment<bool>) -> fmi3Status {
        unreachable!("FMI 3.0 has no fmi3SetupExperiment")
    }
    unsafe fn enter_initialization(c: Instance, e: &Experiment<bool>) -> fmi3Status {
        let (tolerance, stop) = (e.tolerance_defined, e.stop_defined);
        fmi3EnterInitializationMode(c, tolerance, e.tolerance, e.start, stop, e.stop)
    }
    unsafe fn exit_initialization(c: Instance) -> fmi3Status {
        fmi3ExitInitializationMode(c)
    }
    unsafe fn terminate(c: Instance) -> fmi3Status {
        fmi3Terminate(c)
    }
    unsafe fn reset(c: Instance) -> fmi3Status {
        fmi3Reset(c)
    }
    unsafe fn debug_logging(
        c: Instance,
        on: bool,
        n: usize,
        names: *const *const c_char,
    ) -> fmi3Status {
        fmi3SetDebugLogging(c, on, n, names)
    }
    unsafe fn get(
        c: Instance,
        (vr, n): References,
        v: &mut Values<Self>,
        null: bool,
    ) -> fmi3Status {
        match v {
            Values::Real(v) => fmi3GetFloat64(c, vr, n, out(v, null), v.len()),
            Values::Integer(v) => fmi3GetInt64(c, vr, n, out(v, null), v.len()),
            Values::Boolean(v) => fmi3GetBoolean(c, vr, n, out(v, null), v.len()),
        }
    }
    unsafe fn set(c: Instance, (vr, n): References, v: &Values<Self>, null: bool) -> fmi3Status {
        match v {
            Values::Real(v) => fmi3SetFloat64(c, vr, n, ins(v, null), v.len()),
            Values::Integer(v) => fmi3SetInt64(c, vr, n, ins(v, null), v.len()),
            Values::Boolean(v) => fmi3SetBoolean(c, vr, n, ins(v, null), v.len()),
        }
    }
    unsafe fn get_fmu_state(c: Instance, s: *mut FmuState) -> fmi3Status {
        fmi3GetFMUState(c, s)
    }
    unsafe fn set_fmu_state(c: Instance, s: FmuState) -> fmi3Status {
        fmi3SetFMUState(c, s)
    }
    unsafe fn free_fmu_state(c: Instance, s: *mut FmuState) -> fmi3Status {
        fmi3FreeFMUState(c, s)
    }
    unsafe fn state_size(c: Instance, s: FmuState, size: *mut usize) -> fmi3Status {
        fmi3SerializedFMUStateSize(c, s, size)
    }
    unsafe fn serialize(c: Instance, s: FmuState, bytes: *mut u8, size: usize) -> fmi3Status {
        fmi3SerializeFMUState(c, s, bytes, size)
    }
    unsafe fn deserialize(c: Instance, b: *const u8, size: usize, s: *mut FmuState) -> fmi3Status {
        fmi3DeserializeFMUState(c, b, size, s)
    }
    unsafe fn do_step(c: Instance, t: f64, h: f64, s: &mut Step3) -> fmi3Status {
        let out = |k: usize, p: *mut bool| if s.null == Some(k) { null_mut() } else { p };
        let event = out(0, &raw mut s.event_handling_needed);
        let terminate = out(1, &raw mut s.terminate_simulation);
        let early = out(2, &raw mut s.early_return);
        let last = match s.null {
            Some(3) => null_mut(),
            _ => &raw mut s.last_successful_time,
        };
        fmi3DoStep(c, t, h, s.no_set_prior, event, terminate, early, last)
    }
    unsafe fn current_time(c: Instance, t: *mut f64) -> fmi3Status {
        let time = variables::TIME_VALUE_REFERENCE;
        fmi3GetFloat64(c, &time, 1, t, 1)
    }
    unsafe fn enter_event_mode(c: Instance) -> fmi3Status {
        fmi3EnterEventMode(c)
    }
    unsafe fn event_iteration(c: Instance, null: bool) -> fmi3Status {
        let (mut a, mut b, mut d, mut e, mut f) = (false, false, false, false, false);
        let first: *mut bool = if null { null_mut() } else { &mut a };
        fmi3UpdateDiscreteStates(c, first, &mut b, &mut d, &mut e, &mut f, &mut 0.0)
    }
    unsafe fn enter_continuous_time_mode(c: Instance) -> fmi3Status {
        fmi3EnterContinuousTimeMode(c)
    }
    unsafe fn completed_integrator_step(c: Instance, asked: &mut bool) -> fmi3Status {
        let (mut enter, mut terminate) = (false, false);
        let status = fmi3CompletedIntegratorStep(c, true, &mut enter, &mut terminate);
        *asked = enter || terminate;
        status
    }
    unsafe fn set_time(c: Instance, t: f64) -> fmi3Status {
        fmi3SetTime(c, t)
    }
    unsafe fn set_continuous_states(c: Instance, x: *const f64, n: usize) -> fmi3Status {
        fmi3SetContinuousStates(c, x, n)
    }
    unsafe fn get_exchanged(c: Instance, what: Exchanged, x: *mut f64, n: usize) -> fmi3Status {
        match what {
            Exchanged::Derivatives => fmi3GetContinuousStateDerivatives(c, x, n),
            Exchanged::EventIndicators => fmi3GetEventIndicators(c, x, n),
            Exchanged::States => fmi3GetContinuousStates(c, x, n),
            Exchanged::Nominals => fmi3GetNominalsOfContinuousStates(c, x, n),
        }
    }
    const EXCHANGE_NAMES: [&'static str; 10] = [
        "fmi3EnterEventMode",
        "fmi3UpdateDiscreteStates",
        "fmi3EnterContinuousTimeMode",
        "fmi3CompletedIntegratorStep",
        "fmi3SetTime",
        "fmi3SetContinuousStates",
        "fmi3GetContinuousStateDerivatives",
        "fmi3GetEventIndicators",
        "fmi3GetContinuousStates",
        "fmi3GetNominalsOfContinuousStates",
    ];

    fn every_function() -> Vec<(&'static str, Call<Self>)> {
        plain_calls![Fmi3, f:
            fmi3EnterEventMode(),
            fmi3GetBinary([0].as_ptr(), 0, [0].as_mut_ptr(), [null()].as_mut_ptr(), 0),
            fmi3SetBinary([0].as_ptr(), 0, [0].as_ptr(), [null()].as_ptr(), 0),
            fmi3GetClock([0].as_ptr(), 0, [false].as_mut_ptr()),
            fmi3SetClock([0].as_ptr(), 0, [false].as_ptr()),
            fmi3GetNumberOfVariableDependencies(vr("y"), &mut 0),
            fmi3GetVariableDependencies(vr("y"), [0].as_mut_ptr(), [0].as_mut_ptr(),
                [0].as_mut_ptr(), [fmi3DependencyKind::fmi3Dependent].as_mut_ptr(), 0),
            fmi3GetDirectionalDerivative([0].as_ptr(), 0, [0].as_ptr(), 0, [0.0].as_ptr(), 0,
                [0.0].as_mut_ptr(), 0),
            fmi3GetAdjointDerivative([0].as_ptr(), 0, [0].as_ptr(), 0, [0.0].as_ptr(), 0,
                [0.0].as_mut_ptr(), 0),
            fmi3EnterConfigurationMode(),
            fmi3ExitConfigurationMode(),
            fmi3GetIntervalDecimal([0].as_ptr(), 0, [0.0].as_mut_ptr(),
                [fmi3IntervalQualifier::fmi3IntervalNotYetKnown].as_mut_ptr()),
            fmi3GetIntervalFraction([0].as_ptr(), 0, [0].as_mut_ptr(), [0].as_mut_ptr(),
                [fmi3IntervalQualifier::fmi3IntervalNotYetKnown].as_mut_ptr()),
            fmi3GetShiftDecimal([0].as_ptr(), 0, [0.0].as_mut_ptr()),
            fmi3GetShiftFraction([0].as_ptr(), 0, [0].as_mut_ptr(), [0].as_mut_ptr()),
            fmi3SetIntervalDecimal([0].as_ptr(), 0, [0.0].as_ptr()),
            fmi3SetIntervalFraction([0].as_ptr(), 0, [0].as_ptr(), [1].as_ptr()),
            fmi3SetShiftDecimal([0].as_ptr(), 0, [0.0].as_ptr()),
            fmi3SetShiftFraction([0].as_ptr(), 0, [0].as_ptr(), [1].as_ptr()),
            fmi3EvaluateDiscreteStates(),
            fmi3UpdateDiscreteStates(&mut false, &mut false, &mut false, &mut false, &mut false,
                &mut 0.0),
            fmi3EnterContinuousTimeMode(),
            fmi3CompletedIntegratorStep(true, &mut false, &mut false),
            fmi3SetTime(f.time),
            fmi3SetContinuousStates([0.0].as_ptr(), 0),
            fmi3GetContinuousStateDerivatives([0.0].as_mut_ptr(), 0),
            fmi3GetEventIndicators([0.0].as_mut_ptr(), 0),
            fmi3GetContinuousStates([0.0].as_mut_ptr(), 0),
            fmi3GetNominalsOfContinuousStates([0.0].as_mut_ptr(), 0),
            fmi3GetNumberOfEventIndicators(&mut 0),
            fmi3GetNumberOfContinuousStates(&mut 0),
            fmi3EnterStepMode(),
            fmi3GetOutputDerivatives([0].as_ptr(), 0, [1].as_ptr(), [0.0].as_mut_ptr(), 0),
            fmi3ActivateModelPartition(0, f.time),
            // The accessors of the types this FMU has no variables of, with no value references.
            fmi3GetFloat32([0].as_ptr(), 0, [0.0].as_mut_ptr(), 0),
            fmi3GetInt8([0].as_ptr(), 0, [0].as_mut_ptr(), 0),
            fmi3GetUInt8([0].as_ptr(), 0, [0].as_mut_ptr(), 0),
            fmi3GetInt16([0].as_ptr(), 0, [0].as_mut_ptr(), 0),
            fmi3GetUInt16([0].as_ptr(), 0, [0].as_mut_ptr(), 0),
            fmi3GetInt32([0].as_ptr(), 0, [0].as_mut_ptr(), 0),
            fmi3GetUInt32([0].as_ptr(), 0, [0].as_mut_ptr(), 0),
            fmi3GetUInt64([0].as_ptr(), 0, [0].as_mut_ptr(), 0),
            fmi3GetString([0].as_ptr(), 0, [null()].as_mut_ptr(), 0),
            fmi3SetFloat32([0].as_ptr(), 0, [0.0].as_ptr(), 0),
            fmi3SetInt8([0].as_ptr(), 0, [0].as_ptr(), 0),
            fmi3SetUInt8([0].as_ptr(), 0, [0].as_ptr(), 0),
            fmi3SetInt16([0].as_ptr(), 0, [0].as_ptr(), 0),
            fmi3SetUInt16([0].as_ptr(), 0, [0].as_ptr(), 0),
            fmi3SetInt32([0].as_ptr(), 0, [0].as_ptr(), 0),
            fmi3SetUInt32([0].as_ptr(), 0, [0].as_ptr(), 0),
            fmi3SetUInt64([0].as_ptr(), 0, [0].as_ptr(), 0),
            fmi3SetString([0].as_ptr(), 0, [null()].as_ptr(), 0),
        ]
    }
}

/// An instantiation drawn from `source` (interface 0 co-simulation, 1 Model Exchange, 2
/// scheduled execution; arguments sometimes invalid); an instance of interface `kept` is kept,
/// another freed at once.
fn instantiation<'a>(
    source: &mut Source,
    token: &'a CStr,
    importer: &master3::Importer,
    kept: i32,
) -> Instantiation<'a> {
    let name = instance_name(source);
    let given = token_argument(source, token);
    let interface = source.pick(&[0, 0, 0, 0, 0, 1, 2]);
    let event_mode_used = source.one_in(8);
    let early_return = source.one_in(8);
    let required = [0u32, 3];
    let n_required = source.pick(&[0, 0, 0, 0, 0, 0, 1, 2]);
    let logger = !source.one_in(10);
    let logging_on = source.one_in(2);
    let env = importer.env();
    let log = if logger { Some(log_message as _) } else { None };
    Instantiation {
        what: format!(
            "fmi3Instantiate*(interface {interface}, {name:?}, {given:?}, event mode \
             {event_mode_used}, early return {early_return}, required {n_required}, \
             logger {logger}, loggingOn {logging_on})"
        ),
        // Model Exchange (interface 1) is offered too: valid, and freed at once.
        valid: name.is_some_and(|n| !n.is_empty())
            && given == Some(token)
            && (interface == 1
                || interface == 0 && !event_mode_used && !early_return && n_required == 0),
        logger,
        logging_on,
        keep: interface == kept,
        // SAFETY: NULL or NUL-terminated strings, a valid array, a callback and an
        // environment (the importer's log) that outlive the instance.
        call: Box::new(move || unsafe {
            let name = name.map_or(null(), CStr::as_ptr);
            let token = given.map_or(null(), CStr::as_ptr);
            match interface {
                0 => fmi3InstantiateCoSimulation(
                    name,
                    token,
                    null(),
                    false,
                    logging_on,
                    event_mode_used,
                    early_return,
                    required.as_ptr(),
                    n_required,
                    env,
                    log,
                    None,
                ),
                1 => fmi3InstantiateModelExchange(name, token, null(), false, logging_on, env, log),
                _ => fmi3InstantiateScheduledExecution(
                    name,
                    token,
                    null(),
                    false,
                    logging_on,
                    env,
                    log,
                    None,
                    None,
                    None,
                ),
            }
        }),
    }
}

use State::{ContinuousTimeMode, EventMode};
use State::{Error, InitializationMode, Instantiated, StepMode, Terminated};

/// FMI 3.0 (v3.0.2) has no single table: each state lists its "Allowed Function Calls",
/// section 2.3 for the common states and 4.2 for co-simulation. Super state FMU State Settable
/// (2.3.1, every state here): fmi3SetDebugLogging, fmi3Reset, fmi3FreeInstance, the FMU-state
/// functions. Instantiated (2.3.2): fmi3Set{VariableType}, fmi3Get{VariableType} (start
/// values), fmi3EnterInitializationMode. Initialization Mode (2.3.3): Set, Get,
/// fmi3GetDirectionalDerivative, fmi3GetAdjointDerivative, fmi3ExitInitializationMode.
/// Initialized (2.3.4): fmi3Terminate. Step Mode (4.2.1): Set (inputs, tunable parameters),
/// Get, fmi3GetOutputDerivatives, the directional and adjoint derivatives, fmi3DoStep.
/// Terminated (2.3.8): Get, the derivatives, output derivatives. "If any function called in
/// super state FMU State Settable returns fmi3Error, the FMU enters state Terminated" (2.3.1):
/// the layer's Error state answers as Terminated. A discarded fmi3DoStep leaves the FMU in
/// Step Mode (2.2.3, fmi3Discard: "the FMU is in the same state as before the call"): there is
/// no stepFailed.
pub const TABLE: Table = Table {
    columns: &[
        ("Instantiated", &[Instantiated]),
        ("Initialization Mode", &[InitializationMode]),
        ("Step Mode", &[StepMode]),
        ("Terminated", &[Terminated, Error]),
    ],
    rows: "
        #                                                                inst init step term
        # fmi3Get{VariableType} and fmi3Set{VariableType}, Clock excluded.
        fmi3GetFloat32 fmi3GetFloat64 fmi3GetInt8 fmi3GetUInt8             x    x    x    x
        fmi3GetInt16 fmi3GetUInt16 fmi3GetInt32 fmi3GetUInt32              x    x    x    x
        fmi3GetInt64 fmi3GetUInt64 fmi3GetBoolean fmi3GetString            x    x    x    x
        fmi3GetBinary                                                      x    x    x    x
        fmi3SetFloat32 fmi3SetFloat64 fmi3SetInt8 fmi3SetUInt8             x    x    x    .
        fmi3SetInt16 fmi3SetUInt16 fmi3SetInt32 fmi3SetUInt32              x    x    x    .
        fmi3SetInt64 fmi3SetUInt64 fmi3SetBoolean fmi3SetString            x    x    x    .
        fmi3SetBinary                                                      x    x    x    .
        fmi3SetDebugLogging fmi3Reset fmi3FreeInstance                     x    x    x    x
        fmi3GetFMUState fmi3SetFMUState fmi3FreeFMUState                   x    x    x    x
        fmi3SerializedFMUStateSize fmi3SerializeFMUState                   x    x    x    x
        fmi3DeserializeFMUState                                            x    x    x    x
        fmi3EnterInitializationMode                                        x    .    .    .
        fmi3ExitInitializationMode                                         .    x    .    .
        fmi3Terminate fmi3DoStep                                           .    .    x    .
        fmi3GetDirectionalDerivative fmi3GetAdjointDerivative              .    x    x    x
        fmi3GetOutputDerivatives                                           .    .    x    x
        # Section 2.2.10: before fmi3ExitInitializationMode the initial dependencies, after
        # it the others.
        fmi3GetNumberOfVariableDependencies fmi3GetVariableDependencies    x    x    x    x
        # What this FMU does not offer (model exchange, scheduled execution, clocks, Event
        # Mode, Configuration Mode): the layer answers them in every state that it does not
        # support them, rather than with an illegal call sequence.
        fmi3EnterEventMode fmi3EnterStepMode fmi3EvaluateDiscreteStates    x    x    x    x
        fmi3UpdateDiscreteStates fmi3GetClock fmi3SetClock                 x    x    x    x
        fmi3GetIntervalDecimal fmi3GetIntervalFraction                     x    x    x    x
        fmi3GetShiftDecimal fmi3GetShiftFraction                           x    x    x    x
        fmi3SetIntervalDecimal fmi3SetIntervalFraction                     x    x    x    x
        fmi3SetShiftDecimal fmi3SetShiftFraction                           x    x    x    x
        fmi3EnterConfigurationMode fmi3ExitConfigurationMode               x    x    x    x
        fmi3EnterContinuousTimeMode fmi3CompletedIntegratorStep            x    x    x    x
        fmi3SetTime fmi3SetContinuousStates                                x    x    x    x
        fmi3GetContinuousStateDerivatives fmi3GetEventIndicators           x    x    x    x
        fmi3GetContinuousStates fmi3GetNominalsOfContinuousStates          x    x    x    x
        fmi3GetNumberOfEventIndicators fmi3GetNumberOfContinuousStates     x    x    x    x
        fmi3ActivateModelPartition                                         x    x    x    x
    ",
};

// ---- co-simulation -----------------------------------------------------------------------------

impl Interface for Fmi3Cs {
    type Api = Fmi3;
    const NAME: &'static str = "FMI 3.0 co-simulation";
    #[rustfmt::skip]
    const OPS: &'static [(Op, usize)] = &[
        (Op::Instantiate, 2), (Op::Free, 1), (Op::Enter, 4), (Op::Exit, 3),
        (Op::EnterStepMode, 1), (Op::Terminate, 1), (Op::Reset, 1), (Op::Logging, 2),
        (Op::Get(Type::Real), 4), (Op::Get(Type::Integer), 2), (Op::Get(Type::Boolean), 2),
        (Op::Set(Type::Real), 10), (Op::Set(Type::Integer), 2), (Op::Set(Type::Boolean), 2),
        (Op::BinaryOrClock, 1),
        (Op::GetState, 3), (Op::SetState, 3), (Op::FreeState, 2), (Op::Serialize, 3),
        (Op::Deserialize, 4),
        (Op::DoStep, 14), (Op::Unsupported, 1), (Op::Start, 3),
    ];
    const UNSUPPORTED: usize = 12;
    const DERIVATIVES: usize = 2;
    const TABLE: Table = TABLE;
    const PATHS: &'static [(Path, State)] = &[
        (Path::Instantiated, Instantiated),
        (Path::InitializationMode, InitializationMode),
        (Path::Initialized, StepMode),
        // A discarded step leaves Step Mode as it was.
        (Path::AfterDiscard, StepMode),
        (Path::Terminated, Terminated),
        (Path::InitializationFailed, Error),
    ];

    /// Also the requests this FMU declares it does not serve: Event Mode, early return,
    /// required intermediate variables, Scheduled Execution; a Model Exchange instance is
    /// valid and freed at once.
    fn instantiation<'a>(
        source: &mut Source,
        token: &'a CStr,
        importer: &master3::Importer,
    ) -> Instantiation<'a> {
        instantiation(source, token, importer, 0)
    }

    unsafe fn instantiate(importer: &master3::Importer, token: &CStr) -> Instance {
        importer.instantiate_with(token.to_str().unwrap(), master3::Options::default())
    }

    unsafe fn unsupported(c: Instance, which: usize, n: usize) -> fmi3Status {
        let vr = [0u32, 3];
        let mut x = [0.0f64; 4];
        let px = x.as_mut_ptr();
        let (mut a, mut b, mut d, mut e, mut f) = (false, false, false, false, false);
        let mut count = 0usize;
        let v = vr.as_ptr();
        match which {
            0 => fmi3GetDirectionalDerivative(c, v, n, v, n, px, n, px, n),
            1 => fmi3GetAdjointDerivative(c, v, n, v, n, px, n, px, n),
            2 => fmi3EnterConfigurationMode(c),
            3 => fmi3EnterEventMode(c),
            4 => fmi3UpdateDiscreteStates(c, &mut a, &mut b, &mut d, &mut e, &mut f, px),
            5 => fmi3EnterContinuousTimeMode(c),
            6 => fmi3SetTime(c, 1.0),
            7 => fmi3GetContinuousStates(c, px, n),
            8 => fmi3GetNumberOfContinuousStates(c, &mut count),
            9 => fmi3GetNumberOfVariableDependencies(c, 0, &mut count),
            10 => fmi3EvaluateDiscreteStates(c),
            _ => fmi3ActivateModelPartition(c, 0, 0.0),
        }
    }

    fn operate(calls: &mut Calls<Self>, op: Op, slot: Option<usize>, source: &mut Source) {
        let c = calls.component(slot);
        match op {
            Op::EnterStepMode => {
                // SAFETY: c is NULL or live.
                calls.call(slot, "fmi3EnterStepMode".into(), || unsafe {
                    fmi3EnterStepMode(c)
                });
            }
            Op::BinaryOrClock => binary_or_clock(calls, slot, source),
            _ => panic!("{op:?} is no operation of {}", Self::NAME),
        }
    }

    /// Draws the values of every type and passes those of `ty`, as the FMI 3.0 harness has
    /// always done: the seeds replay the calls they replayed before the harness was shared.
    fn set_values(source: &mut Source, ty: Type, vrs: &[u32], nv: usize) -> Values<Fmi3> {
        let reals = draw_reals(source, vrs, nv);
        let integers = (0..nv).map(|_| Fmi3::integer_value(source)).collect();
        let booleans = (0..nv).map(|_| Fmi3::boolean_value(source)).collect();
        match ty {
            Type::Real => Values::Real(reals),
            Type::Integer => Values::Integer(integers),
            Type::Boolean => Values::Boolean(booleans),
        }
    }
}

/// The Binary and Clock accessors, on an FMU without such variables.
fn binary_or_clock(calls: &mut Calls<Fmi3Cs>, slot: Option<usize>, source: &mut Source) {
    let c = calls.component(slot);
    let vrs = calls.value_references(source, Type::Real);
    let n = vrs.len();
    let which = source.below(4);
    let mut sizes = vec![0usize; n];
    let mut binaries: Vec<fmi3Binary> = vec![null(); n];
    let mut clocks = vec![false; n];
    let vr_ptr = maybe_null(source, vrs.as_ptr(), n);
    // SAFETY: every array holds n elements.
    let status = calls.call(slot, format!("Binary/Clock {which} ({vrs:?})"), || unsafe {
        match which {
            0 => fmi3GetBinary(c, vr_ptr, n, sizes.as_mut_ptr(), binaries.as_mut_ptr(), n),
            1 => fmi3SetBinary(c, vr_ptr, n, sizes.as_ptr(), binaries.as_ptr(), n),
            2 => fmi3GetClock(c, vr_ptr, n, clocks.as_mut_ptr()),
            _ => fmi3SetClock(c, vr_ptr, n, clocks.as_ptr()),
        }
    });
    if n > 0 && status != Status::Error {
        calls.fail(format!(
            "Binary/Clock {which} on an FMU without them returned {status:?}"
        ));
    }
}

/// FMI 3.0 sections 2.3 and 3.2 for Model Exchange: Instantiated, Initialization Mode, *Event
/// Mode* (3.2.2), *Continuous-Time Mode* (3.2.3), Terminated (which the layer's Error state
/// answers as). fmi3Set of the non-Float types is not allowed in Continuous-Time Mode (only
/// continuous inputs change there).
pub const ME_TABLE: Table = Table {
    columns: &[
        ("Instantiated", &[Instantiated]),
        ("Initialization Mode", &[InitializationMode]),
        ("Event Mode", &[EventMode]),
        ("Continuous-Time Mode", &[ContinuousTimeMode]),
        ("Terminated", &[Terminated, Error]),
    ],
    rows: "
        #                                                                inst init evnt cont term
        fmi3GetFloat32 fmi3GetFloat64 fmi3GetInt8 fmi3GetUInt8             x    x    x    x    x
        fmi3GetInt16 fmi3GetUInt16 fmi3GetInt32 fmi3GetUInt32              x    x    x    x    x
        fmi3GetInt64 fmi3GetUInt64 fmi3GetBoolean fmi3GetString            x    x    x    x    x
        fmi3GetBinary                                                      x    x    x    x    x
        fmi3SetFloat32 fmi3SetFloat64                                      x    x    x    x    .
        fmi3SetInt8 fmi3SetUInt8 fmi3SetInt16 fmi3SetUInt16                x    x    x    .    .
        fmi3SetInt32 fmi3SetUInt32 fmi3SetInt64 fmi3SetUInt64              x    x    x    .    .
        fmi3SetBoolean fmi3SetString fmi3SetBinary                         x    x    x    .    .
        fmi3SetDebugLogging fmi3Reset fmi3FreeInstance                     x    x    x    x    x
        fmi3GetFMUState fmi3SetFMUState fmi3FreeFMUState                   x    x    x    x    x
        fmi3SerializedFMUStateSize fmi3SerializeFMUState                   x    x    x    x    x
        fmi3DeserializeFMUState                                            x    x    x    x    x
        fmi3EnterInitializationMode                                        x    .    .    .    .
        fmi3ExitInitializationMode                                         .    x    .    .    .
        fmi3Terminate                                                      .    .    x    x    .
        fmi3GetDirectionalDerivative fmi3GetAdjointDerivative              .    x    x    x    x
        fmi3GetNumberOfVariableDependencies fmi3GetVariableDependencies    x    x    x    x    x
        fmi3EnterEventMode                                                 .    .    .    x    .
        fmi3UpdateDiscreteStates fmi3EnterContinuousTimeMode               .    .    x    .    .
        fmi3CompletedIntegratorStep fmi3SetContinuousStates                .    .    .    x    .
        fmi3SetTime                                                        .    .    x    x    .
        fmi3GetContinuousStateDerivatives fmi3GetEventIndicators           .    x    x    x    x
        fmi3GetContinuousStates fmi3GetNominalsOfContinuousStates          .    x    x    x    x
        fmi3GetNumberOfEventIndicators fmi3GetNumberOfContinuousStates     x    x    x    x    x
        # What Model Exchange does not offer (co-simulation, scheduled execution, clocks,
        # Configuration Mode, fmi3EvaluateDiscreteStates): answered in every state as not
        # supported, rather than with an illegal call sequence.
        fmi3DoStep fmi3EnterStepMode fmi3GetOutputDerivatives              x    x    x    x    x
        fmi3EvaluateDiscreteStates fmi3GetClock fmi3SetClock               x    x    x    x    x
        fmi3GetIntervalDecimal fmi3GetIntervalFraction                     x    x    x    x    x
        fmi3GetShiftDecimal fmi3GetShiftFraction                           x    x    x    x    x
        fmi3SetIntervalDecimal fmi3SetIntervalFraction                     x    x    x    x    x
        fmi3SetShiftDecimal fmi3SetShiftFraction                           x    x    x    x    x
        fmi3EnterConfigurationMode fmi3ExitConfigurationMode               x    x    x    x    x
        fmi3ActivateModelPartition                                         x    x    x    x    x
    ",
};

// ---- Model Exchange ----------------------------------------------------------------------------

impl Interface for Fmi3Me {
    type Api = Fmi3;
    const NAME: &'static str = "FMI 3.0 Model Exchange";
    #[rustfmt::skip]
    const OPS: &'static [(Op, usize)] = &[
        (Op::Instantiate, 2), (Op::Free, 1), (Op::Enter, 4), (Op::Exit, 3),
        (Op::Terminate, 1), (Op::Reset, 1), (Op::Logging, 2),
        (Op::Get(Type::Real), 4), (Op::Get(Type::Integer), 2), (Op::Get(Type::Boolean), 2),
        (Op::Set(Type::Real), 8), (Op::Set(Type::Integer), 2), (Op::Set(Type::Boolean), 2),
        (Op::GetState, 3), (Op::SetState, 3), (Op::FreeState, 2), (Op::Serialize, 3),
        (Op::Deserialize, 4),
        // Refused: Model Exchange has no DoStep.
        (Op::DoStep, 1), (Op::Exchange, 24), (Op::Unsupported, 1), (Op::Start, 3),
    ];
    const UNSUPPORTED: usize = 6;
    const DERIVATIVES: usize = 2;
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
        importer: &master3::Importer,
    ) -> Instantiation<'a> {
        instantiation(source, token, importer, 1)
    }

    unsafe fn instantiate(importer: &master3::Importer, token: &CStr) -> Instance {
        let env = importer.env();
        fmi3InstantiateModelExchange(
            c"wing".as_ptr(),
            token.as_ptr(),
            null(),
            false,
            false,
            env,
            Some(log_message),
        )
    }

    /// The derivatives, then what Model Exchange does not offer.
    unsafe fn unsupported(c: Instance, which: usize, n: usize) -> fmi3Status {
        let vr = [0u32, 3];
        let mut x = [0.0f64; 4];
        let px = x.as_mut_ptr();
        let v = vr.as_ptr();
        let mut count = 0usize;
        match which {
            0 => fmi3GetDirectionalDerivative(c, v, n, v, n, px, n, px, n),
            1 => fmi3GetAdjointDerivative(c, v, n, v, n, px, n, px, n),
            2 => fmi3EnterStepMode(c),
            3 => fmi3EnterConfigurationMode(c),
            4 => fmi3GetNumberOfVariableDependencies(c, 0, &mut count),
            _ => fmi3DoStep(
                c, 0.0, 0.01, true, &mut false, &mut false, &mut false, &mut 0.0,
            ),
        }
    }

    fn operate(calls: &mut Calls<Self>, op: Op, slot: Option<usize>, source: &mut Source) {
        match op {
            Op::Exchange => calls::exchange(calls, slot, source),
            _ => panic!("{op:?} is no operation of {}", Self::NAME),
        }
    }
}
