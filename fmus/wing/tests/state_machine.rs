//! Every exported function in every life-cycle state an instance can reach, through both C
//! APIs of the rlib (as the packaged binary), checked against the standards' tables written
//! out here from the standards themselves, independently of the layer's table
//! (`fmi-tandem/src/state_machine.rs`):
//!
//! - a call the table allows is not refused as an illegal call sequence (it may still fail for
//!   a reason of its own, such as a function this FMU does not offer);
//! - a call it does not allow returns Error, logs "`f`: Illegal call sequence (`f` is not
//!   allowed in state `S`)", and leaves the instance as it was: its serialized FMU state is
//!   the same byte for byte, and it still does what its state allows (steps, initializes,
//!   reports the last successful time, resets).
//!
//! Each function is called on a fresh instance brought into the state, with valid arguments
//! (no NULL pointers, counts of 0 where that is simplest).

mod master2;
mod master3;

use aeroelastic_wing_fmu::{fmi2_exports as f2, fmi3_exports as f3};
use fmi_tandem::fmi2::{self, fmi2Status};
use fmi_tandem::fmi3::{self, fmi3Status};
use std::ffi::c_char;
use std::ptr::{null, null_mut};

/// The life-cycle states an instance of this FMU can be in, named as the layer's messages name
/// them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum State {
    Instantiated,
    InitializationMode,
    StepMode,
    StepFailed,
    Terminated,
    Error,
}

use State::*;

/// Whether a message of the layer says `function` was refused in `state`.
fn refusal(function: &str, state: State) -> String {
    format!("{function}: Illegal call sequence ({function} is not allowed in state {state:?})")
}

/// The outcome of one call: whether the table allows it, what it returned, what it logged.
struct Outcome {
    function: &'static str,
    state: State,
    allowed: bool,
    error: bool,
    logged: Vec<String>,
    unchanged: bool,
}

impl Outcome {
    fn check(&self) -> Result<(), String> {
        let Outcome {
            function, state, ..
        } = *self;
        let illegal = self
            .logged
            .iter()
            .any(|m| m.contains("Illegal call sequence"));
        if self.allowed && illegal {
            return Err(format!(
                "{function} in {state:?}: allowed, but refused: {:?}",
                self.logged
            ));
        }
        if !self.allowed {
            if !self.error {
                return Err(format!(
                    "{function} in {state:?}: not allowed, but not Error"
                ));
            }
            if !self.logged.contains(&refusal(function, state)) {
                return Err(format!(
                    "{function} in {state:?}: no illegal call sequence logged: {:?}",
                    self.logged
                ));
            }
            if !self.unchanged {
                return Err(format!(
                    "{function} in {state:?}: the refused call changed the instance"
                ));
            }
        }
        Ok(())
    }
}

fn report(outcomes: &[Outcome]) {
    let failures: Vec<String> = outcomes.iter().filter_map(|o| o.check().err()).collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

// ---- FMI 2.0 -------------------------------------------------------------------------------

mod fmi2_table {
    //! FMI 2.0 section 4.2.4, "State Machine of Calling Sequence from Master to Slave": the
    //! table of functions against the states (only those this FMU can be in; a numbered cell,
    //! a condition on the variable, is an allowed call; start/end, stepInProgress,
    //! stepCanceled and fatal are never reached).
    use super::State::{self, *};

    const ALL: &[State] = &[
        Instantiated,
        InitializationMode,
        StepMode,
        StepFailed,
        Terminated,
        Error,
    ];

    /// The states (instantiated, Initialization Mode, stepComplete, stepFailed, terminated,
    /// error) in which the standard allows `function`.
    pub fn allowed(function: &str) -> &'static [State] {
        match function {
            "fmi2SetDebugLogging" | "fmi2FreeInstance" | "fmi2Reset" => ALL,
            "fmi2SetupExperiment" | "fmi2EnterInitializationMode" => &[Instantiated],
            "fmi2ExitInitializationMode" => &[InitializationMode],
            "fmi2Terminate" => &[StepMode, StepFailed],
            "fmi2GetReal"
            | "fmi2GetInteger"
            | "fmi2GetBoolean"
            | "fmi2GetString"
            | "fmi2GetDirectionalDerivative" => {
                &[InitializationMode, StepMode, StepFailed, Terminated, Error]
            }
            "fmi2SetReal"
            | "fmi2SetInteger"
            | "fmi2SetBoolean"
            | "fmi2SetString"
            | "fmi2SetRealInputDerivatives" => &[Instantiated, InitializationMode, StepMode],
            "fmi2GetFMUstate"
            | "fmi2SetFMUstate"
            | "fmi2FreeFMUstate"
            | "fmi2SerializedFMUstateSize"
            | "fmi2SerializeFMUstate"
            | "fmi2DeSerializeFMUstate" => ALL,
            "fmi2GetRealOutputDerivatives" => &[StepMode, StepFailed, Terminated, Error],
            "fmi2DoStep" => &[StepMode],
            "fmi2CancelStep" => &[],
            "fmi2GetStatus"
            | "fmi2GetRealStatus"
            | "fmi2GetIntegerStatus"
            | "fmi2GetBooleanStatus"
            | "fmi2GetStringStatus" => &[StepMode, StepFailed, Terminated],
            // Model exchange: not in the co-simulation table. The layer answers them in every
            // state with "not supported" rather than with an illegal call sequence.
            _ if MODEL_EXCHANGE.contains(&function) => ALL,
            _ => panic!("{function} is not an FMI 2.0 function with an instance"),
        }
    }

    pub const MODEL_EXCHANGE: &[&str] = &[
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
}

/// One FMI 2.0 instance in a known state, with the communication point it is at.
struct Fixture2 {
    // Dropped before the master, whose log the instance writes to.
    c: master2::Instance,
    master: master2::Master,
    time: f64,
}

impl Fixture2 {
    fn new(state: State) -> Self {
        use fmi2Status::*;
        let master = master2::Master::new();
        let c = master.instantiate();
        let mut time = 0.0;
        unsafe {
            match state {
                Instantiated => {}
                InitializationMode => {
                    assert_eq!(f2::fmi2SetupExperiment(c.0, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
                    assert_eq!(f2::fmi2EnterInitializationMode(c.0), fmi2OK);
                }
                StepMode => assert_eq!(c.initialize(), fmi2OK),
                StepFailed => {
                    // More than the 10^6 substeps a step may take: discarded.
                    assert_eq!(c.set_real("h_internal", 1e-6), fmi2OK);
                    assert_eq!(c.initialize(), fmi2OK);
                    assert_eq!(c.step(0.0, 10.0), fmi2Discard);
                }
                Terminated => {
                    assert_eq!(c.initialize(), fmi2OK);
                    assert_eq!(c.step(0.0, 0.01), fmi2OK);
                    assert_eq!(f2::fmi2Terminate(c.0), fmi2OK);
                    time = 0.01;
                }
                Error => {
                    // The c.g. so far aft that the mass matrix is indefinite.
                    assert_eq!(c.set_real("r", 0.5), fmi2OK);
                    assert_eq!(c.initialize(), fmi2Error);
                }
            }
        }
        Fixture2 { c, master, time }
    }

    /// The serialized FMU state: the whole instance, byte for byte.
    fn fingerprint(&self) -> Vec<u8> {
        use fmi2Status::fmi2OK;
        unsafe {
            let mut s: fmi2::fmi2FMUstate = null_mut();
            assert_eq!(f2::fmi2GetFMUstate(self.c.0, &mut s), fmi2OK);
            let mut size = 0;
            assert_eq!(
                f2::fmi2SerializedFMUstateSize(self.c.0, s, &mut size),
                fmi2OK
            );
            let mut bytes = vec![0u8; size];
            let at = bytes.as_mut_ptr().cast::<fmi2::fmi2Byte>();
            assert_eq!(f2::fmi2SerializeFMUstate(self.c.0, s, at, size), fmi2OK);
            assert_eq!(f2::fmi2FreeFMUstate(self.c.0, &mut s), fmi2OK);
            bytes
        }
    }

    /// Whether the instance still does what its state allows.
    fn still_works(&self, state: State) -> bool {
        use fmi2Status::*;
        let c = self.c.0;
        unsafe {
            match state {
                Instantiated => f2::fmi2EnterInitializationMode(c) == fmi2OK,
                InitializationMode => f2::fmi2ExitInitializationMode(c) == fmi2OK,
                StepMode => f2::fmi2DoStep(c, self.time, 0.01, 1) == fmi2OK,
                StepFailed => {
                    let mut t = f64::NAN;
                    let status = f2::fmi2GetRealStatus(c, fmi2::FMI2_LAST_SUCCESSFUL_TIME, &mut t);
                    status == fmi2OK && t == self.time && f2::fmi2Terminate(c) == fmi2OK
                }
                Terminated | Error => f2::fmi2Reset(c) == fmi2OK,
            }
        }
    }
}

type Call2 = fn(&mut Fixture2) -> fmi2Status;

/// Every FMI 2.0 function that takes an instance, with valid arguments.
fn calls2() -> Vec<(&'static str, Call2)> {
    use fmi2Status::fmi2OK;
    let calls: Vec<(&'static str, Call2)> = vec![
        ("fmi2SetDebugLogging", |f| unsafe {
            let categories: [fmi2::fmi2String; 0] = [];
            f2::fmi2SetDebugLogging(f.c.0, 1, 0, categories.as_ptr())
        }),
        ("fmi2FreeInstance", |f| unsafe {
            f2::fmi2FreeInstance(f.c.0);
            f.c.0 = null_mut();
            fmi2OK
        }),
        ("fmi2SetupExperiment", |f| unsafe {
            f2::fmi2SetupExperiment(f.c.0, 0, 0.0, 0.0, 0, 0.0)
        }),
        ("fmi2EnterInitializationMode", |f| unsafe {
            f2::fmi2EnterInitializationMode(f.c.0)
        }),
        ("fmi2ExitInitializationMode", |f| unsafe {
            f2::fmi2ExitInitializationMode(f.c.0)
        }),
        ("fmi2Terminate", |f| unsafe { f2::fmi2Terminate(f.c.0) }),
        ("fmi2Reset", |f| unsafe { f2::fmi2Reset(f.c.0) }),
        ("fmi2GetReal", |f| unsafe {
            let mut v = 0.0;
            f2::fmi2GetReal(f.c.0, &master2::vr("m_T"), 1, &mut v)
        }),
        ("fmi2GetInteger", |f| unsafe {
            let mut v = 0;
            f2::fmi2GetInteger(f.c.0, &master2::vr("solver"), 1, &mut v)
        }),
        ("fmi2GetBoolean", |f| unsafe {
            let mut v = 0;
            let vr = master2::vr("kinematic_nonlinearity");
            f2::fmi2GetBoolean(f.c.0, &vr, 1, &mut v)
        }),
        ("fmi2GetString", |f| unsafe {
            let mut v: [fmi2::fmi2String; 1] = [null()];
            f2::fmi2GetString(f.c.0, [0].as_ptr(), 0, v.as_mut_ptr())
        }),
        ("fmi2SetReal", |f| unsafe {
            f2::fmi2SetReal(f.c.0, &master2::vr("F_ext"), 1, &0.0)
        }),
        ("fmi2SetInteger", |f| unsafe {
            f2::fmi2SetInteger(f.c.0, [0].as_ptr(), 0, [0].as_ptr())
        }),
        ("fmi2SetBoolean", |f| unsafe {
            f2::fmi2SetBoolean(f.c.0, [0].as_ptr(), 0, [0].as_ptr())
        }),
        ("fmi2SetString", |f| unsafe {
            f2::fmi2SetString(f.c.0, [0].as_ptr(), 0, [c"".as_ptr()].as_ptr())
        }),
        ("fmi2GetFMUstate", |f| unsafe {
            let mut s: fmi2::fmi2FMUstate = null_mut();
            let status = f2::fmi2GetFMUstate(f.c.0, &mut s);
            f2::fmi2FreeFMUstate(f.c.0, &mut s);
            status
        }),
        ("fmi2SetFMUstate", |f| unsafe {
            let mut s = saved_state2(f);
            let status = f2::fmi2SetFMUstate(f.c.0, s);
            f2::fmi2FreeFMUstate(f.c.0, &mut s);
            status
        }),
        ("fmi2FreeFMUstate", |f| unsafe {
            let mut s = saved_state2(f);
            f2::fmi2FreeFMUstate(f.c.0, &mut s)
        }),
        ("fmi2SerializedFMUstateSize", |f| unsafe {
            let mut s = saved_state2(f);
            let mut size = 0;
            let status = f2::fmi2SerializedFMUstateSize(f.c.0, s, &mut size);
            f2::fmi2FreeFMUstate(f.c.0, &mut s);
            status
        }),
        ("fmi2SerializeFMUstate", |f| unsafe {
            let mut s = saved_state2(f);
            let mut size = 0;
            f2::fmi2SerializedFMUstateSize(f.c.0, s, &mut size);
            let mut bytes = vec![0 as fmi2::fmi2Byte; size];
            let status = f2::fmi2SerializeFMUstate(f.c.0, s, bytes.as_mut_ptr(), size);
            f2::fmi2FreeFMUstate(f.c.0, &mut s);
            status
        }),
        ("fmi2DeSerializeFMUstate", |f| unsafe {
            let bytes = f.fingerprint();
            let mut s: fmi2::fmi2FMUstate = null_mut();
            let at = bytes.as_ptr().cast::<fmi2::fmi2Byte>();
            let status = f2::fmi2DeSerializeFMUstate(f.c.0, at, bytes.len(), &mut s);
            f2::fmi2FreeFMUstate(f.c.0, &mut s);
            status
        }),
        ("fmi2GetDirectionalDerivative", |f| unsafe {
            let (vr, mut dv) = ([0], [0.0]);
            let c = f.c.0;
            f2::fmi2GetDirectionalDerivative(
                c,
                vr.as_ptr(),
                0,
                vr.as_ptr(),
                0,
                &0.0,
                dv.as_mut_ptr(),
            )
        }),
        ("fmi2EnterEventMode", |f| unsafe {
            f2::fmi2EnterEventMode(f.c.0)
        }),
        ("fmi2NewDiscreteStates", |f| unsafe {
            let mut info = fmi2::fmi2EventInfo {
                newDiscreteStatesNeeded: 0,
                terminateSimulation: 0,
                nominalsOfContinuousStatesChanged: 0,
                valuesOfContinuousStatesChanged: 0,
                nextEventTimeDefined: 0,
                nextEventTime: 0.0,
            };
            f2::fmi2NewDiscreteStates(f.c.0, &mut info)
        }),
        ("fmi2EnterContinuousTimeMode", |f| unsafe {
            f2::fmi2EnterContinuousTimeMode(f.c.0)
        }),
        ("fmi2CompletedIntegratorStep", |f| unsafe {
            let (mut event, mut terminate) = (0, 0);
            f2::fmi2CompletedIntegratorStep(f.c.0, 1, &mut event, &mut terminate)
        }),
        ("fmi2SetTime", |f| unsafe { f2::fmi2SetTime(f.c.0, f.time) }),
        ("fmi2SetContinuousStates", |f| unsafe {
            f2::fmi2SetContinuousStates(f.c.0, [0.0].as_ptr(), 0)
        }),
        ("fmi2GetDerivatives", |f| unsafe {
            f2::fmi2GetDerivatives(f.c.0, [0.0].as_mut_ptr(), 0)
        }),
        ("fmi2GetEventIndicators", |f| unsafe {
            f2::fmi2GetEventIndicators(f.c.0, [0.0].as_mut_ptr(), 0)
        }),
        ("fmi2GetContinuousStates", |f| unsafe {
            f2::fmi2GetContinuousStates(f.c.0, [0.0].as_mut_ptr(), 0)
        }),
        ("fmi2GetNominalsOfContinuousStates", |f| unsafe {
            f2::fmi2GetNominalsOfContinuousStates(f.c.0, [0.0].as_mut_ptr(), 0)
        }),
        ("fmi2SetRealInputDerivatives", |f| unsafe {
            f2::fmi2SetRealInputDerivatives(f.c.0, [0].as_ptr(), 0, [1].as_ptr(), [0.0].as_ptr())
        }),
        ("fmi2GetRealOutputDerivatives", |f| unsafe {
            let c = f.c.0;
            f2::fmi2GetRealOutputDerivatives(c, [0].as_ptr(), 0, [1].as_ptr(), [0.0].as_mut_ptr())
        }),
        ("fmi2DoStep", |f| unsafe {
            f2::fmi2DoStep(f.c.0, f.time, 0.01, 1)
        }),
        ("fmi2CancelStep", |f| unsafe { f2::fmi2CancelStep(f.c.0) }),
        ("fmi2GetStatus", |f| unsafe {
            let mut v = fmi2OK;
            f2::fmi2GetStatus(f.c.0, 0, &mut v)
        }),
        ("fmi2GetRealStatus", |f| unsafe {
            let mut v = 0.0;
            f2::fmi2GetRealStatus(f.c.0, fmi2::FMI2_LAST_SUCCESSFUL_TIME, &mut v)
        }),
        ("fmi2GetIntegerStatus", |f| unsafe {
            let mut v = 0;
            f2::fmi2GetIntegerStatus(f.c.0, 0, &mut v)
        }),
        ("fmi2GetBooleanStatus", |f| unsafe {
            let mut v = 0;
            f2::fmi2GetBooleanStatus(f.c.0, fmi2::FMI2_TERMINATED, &mut v)
        }),
        ("fmi2GetStringStatus", |f| unsafe {
            let mut v: fmi2::fmi2String = null();
            f2::fmi2GetStringStatus(f.c.0, 1, &mut v)
        }),
    ];
    calls
}

/// A state saved from the instance as it is.
fn saved_state2(f: &Fixture2) -> fmi2::fmi2FMUstate {
    let mut s: fmi2::fmi2FMUstate = null_mut();
    assert_eq!(
        unsafe { f2::fmi2GetFMUstate(f.c.0, &mut s) },
        fmi2Status::fmi2OK
    );
    s
}

const STATES2: [State; 6] = [
    Instantiated,
    InitializationMode,
    StepMode,
    StepFailed,
    Terminated,
    Error,
];

#[test]
fn every_fmi2_function_in_every_state_is_answered_as_the_standard_says() {
    let calls = calls2();
    // Every function of fmi2Functions.h but the three without an instance.
    assert_eq!(calls.len(), 44 - 3);
    let mut outcomes = Vec::new();
    for state in STATES2 {
        for &(function, call) in &calls {
            let mut f = Fixture2::new(state);
            let before = f.fingerprint();
            let logged_before = f.master.messages().len();
            let status = call(&mut f);
            let logged = f.master.messages()[logged_before..].to_vec();
            let allowed = fmi2_table::allowed(function).contains(&state);
            let unchanged =
                f.c.0.is_null() || allowed || (f.fingerprint() == before && f.still_works(state));
            outcomes.push(Outcome {
                function,
                state,
                allowed,
                error: status == fmi2Status::fmi2Error,
                logged,
                unchanged,
            });
        }
    }
    // The cells the table marks as not allowed, of the 41 x 6 calls.
    assert_eq!(outcomes.iter().filter(|o| !o.allowed).count(), 67);
    report(&outcomes);
}

#[test]
fn the_functions_without_an_instance_answer_in_any_state() {
    let f = Fixture2::new(StepMode);
    let text = |p: *const c_char| unsafe { std::ffi::CStr::from_ptr(p) }.to_str().unwrap();
    assert_eq!(text(f2::fmi2GetTypesPlatform()), "default");
    assert_eq!(text(f2::fmi2GetVersion()), "2.0");
    assert_eq!(text(f3::fmi3GetVersion()), "3.0");
    assert!(f.still_works(StepMode));
}

// ---- FMI 3.0 -------------------------------------------------------------------------------

mod fmi3_table {
    //! FMI 3.0 (v3.0.2) has no single table: each state lists its "Allowed Function Calls",
    //! section 2.3 for the common states and 4.2 for co-simulation. Super state FMU State
    //! Settable (2.3.1, every state here): fmi3SetDebugLogging, fmi3Reset, fmi3FreeInstance,
    //! the FMU-state functions. Instantiated (2.3.2): fmi3Set{VariableType},
    //! fmi3Get{VariableType} (start values), fmi3EnterInitializationMode. Initialization Mode
    //! (2.3.3): Set, Get, fmi3GetDirectionalDerivative, fmi3GetAdjointDerivative,
    //! fmi3ExitInitializationMode. Initialized (2.3.4): fmi3Terminate. Step Mode (4.2.1): Set
    //! (inputs, tunable parameters), Get, fmi3GetOutputDerivatives, the directional and adjoint
    //! derivatives, fmi3DoStep. Terminated (2.3.8): Get, the derivatives, output derivatives.
    //! "If any function called in super state FMU State Settable returns fmi3Error, the FMU
    //! enters state Terminated" (2.3.1): the layer's Error state answers as Terminated.
    //! A discarded fmi3DoStep leaves the FMU in Step Mode (2.2.3, fmi3Discard: "the FMU is in
    //! the same state as before the call").
    use super::State::{self, *};

    /// The standard's states.
    #[derive(Clone, Copy, PartialEq)]
    enum Standard {
        Instantiated,
        InitializationMode,
        StepMode,
        Terminated,
    }

    const ANY: &[Standard] = &[
        Standard::Instantiated,
        Standard::InitializationMode,
        Standard::StepMode,
        Standard::Terminated,
    ];

    /// Whether the standard allows `function` in the layer's `state`.
    pub fn allows(function: &str, state: State) -> bool {
        let standard = match state {
            Instantiated => Standard::Instantiated,
            InitializationMode => Standard::InitializationMode,
            StepMode => Standard::StepMode,
            Terminated | Error => Standard::Terminated,
            StepFailed => panic!("FMI 3.0 has no stepFailed"),
        };
        allowed(function).contains(&standard)
    }

    fn allowed(function: &str) -> &'static [Standard] {
        use Standard as S;
        let getter = function.starts_with("fmi3Get")
            && VARIABLE_TYPES.contains(&&function["fmi3Get".len()..]);
        let setter = function.starts_with("fmi3Set")
            && VARIABLE_TYPES.contains(&&function["fmi3Set".len()..]);
        match function {
            _ if getter => ANY,
            _ if setter => &[S::Instantiated, S::InitializationMode, S::StepMode],
            "fmi3SetDebugLogging" | "fmi3Reset" | "fmi3FreeInstance" => ANY,
            "fmi3GetFMUState"
            | "fmi3SetFMUState"
            | "fmi3FreeFMUState"
            | "fmi3SerializedFMUStateSize"
            | "fmi3SerializeFMUState"
            | "fmi3DeserializeFMUState" => ANY,
            "fmi3EnterInitializationMode" => &[S::Instantiated],
            "fmi3ExitInitializationMode" => &[S::InitializationMode],
            "fmi3Terminate" | "fmi3DoStep" => &[S::StepMode],
            "fmi3GetDirectionalDerivative" | "fmi3GetAdjointDerivative" => {
                &[S::InitializationMode, S::StepMode, S::Terminated]
            }
            "fmi3GetOutputDerivatives" => &[S::StepMode, S::Terminated],
            // Section 2.2.10: before fmi3ExitInitializationMode the initial dependencies,
            // after it the others.
            "fmi3GetNumberOfVariableDependencies" | "fmi3GetVariableDependencies" => ANY,
            // What this FMU does not offer (model exchange, scheduled execution, clocks,
            // Event Mode, Configuration Mode): the layer answers them in every state with
            // "not supported" rather than with an illegal call sequence.
            _ if NOT_OFFERED.contains(&function) => ANY,
            _ => panic!("{function} is not an FMI 3.0 function with an instance"),
        }
    }

    /// The {VariableType} of fmi3Get/Set{VariableType}, Clock excluded.
    const VARIABLE_TYPES: &[&str] = &[
        "Float32", "Float64", "Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32", "Int64",
        "UInt64", "Boolean", "String", "Binary",
    ];

    const NOT_OFFERED: &[&str] = &[
        "fmi3EnterEventMode",
        "fmi3EnterStepMode",
        "fmi3EvaluateDiscreteStates",
        "fmi3UpdateDiscreteStates",
        "fmi3GetClock",
        "fmi3SetClock",
        "fmi3GetIntervalDecimal",
        "fmi3GetIntervalFraction",
        "fmi3GetShiftDecimal",
        "fmi3GetShiftFraction",
        "fmi3SetIntervalDecimal",
        "fmi3SetIntervalFraction",
        "fmi3SetShiftDecimal",
        "fmi3SetShiftFraction",
        "fmi3EnterConfigurationMode",
        "fmi3ExitConfigurationMode",
        "fmi3EnterContinuousTimeMode",
        "fmi3CompletedIntegratorStep",
        "fmi3SetTime",
        "fmi3SetContinuousStates",
        "fmi3GetContinuousStateDerivatives",
        "fmi3GetEventIndicators",
        "fmi3GetContinuousStates",
        "fmi3GetNominalsOfContinuousStates",
        "fmi3GetNumberOfEventIndicators",
        "fmi3GetNumberOfContinuousStates",
        "fmi3ActivateModelPartition",
    ];
}

/// How an FMI 3.0 instance is brought into its state: the standard's states, and Step Mode
/// after a discarded step.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Reach3 {
    Plain(State),
    StepModeAfterDiscard,
}

impl Reach3 {
    fn state(self) -> State {
        match self {
            Reach3::Plain(state) => state,
            Reach3::StepModeAfterDiscard => StepMode,
        }
    }
}

const REACH3: [Reach3; 6] = [
    Reach3::Plain(Instantiated),
    Reach3::Plain(InitializationMode),
    Reach3::Plain(StepMode),
    Reach3::StepModeAfterDiscard,
    Reach3::Plain(Terminated),
    Reach3::Plain(Error),
];

/// One FMI 3.0 instance in a known state, with the communication point it is at.
struct Fixture3 {
    // Dropped before the importer, whose log the instance writes to.
    c: master3::Instance,
    importer: master3::Importer,
    time: f64,
}

impl Fixture3 {
    fn new(reach: Reach3) -> Self {
        use fmi3Status::*;
        let importer = master3::Importer::new();
        let c = importer.instantiate();
        let mut time = 0.0;
        match reach {
            Reach3::Plain(Instantiated) => {}
            Reach3::Plain(InitializationMode) => {
                assert_eq!(c.enter_initialization(None), fmi3OK);
            }
            Reach3::Plain(StepMode) => assert_eq!(c.initialize(), fmi3OK),
            Reach3::StepModeAfterDiscard => {
                assert_eq!(c.set("h_internal", 1e-6), fmi3OK);
                assert_eq!(c.initialize(), fmi3OK);
                assert_eq!(c.step(0.0, 10.0).status, fmi3Discard);
            }
            Reach3::Plain(Terminated) => {
                assert_eq!(c.initialize(), fmi3OK);
                assert_eq!(c.step(0.0, 0.01).status, fmi3OK);
                assert_eq!(unsafe { f3::fmi3Terminate(c.0) }, fmi3OK);
                time = 0.01;
            }
            Reach3::Plain(Error) => {
                assert_eq!(c.set("r", 0.5), fmi3OK);
                assert_eq!(c.initialize(), fmi3Error);
            }
            Reach3::Plain(StepFailed) => unreachable!("FMI 3.0 has no stepFailed"),
        }
        Fixture3 { c, importer, time }
    }

    fn fingerprint(&self) -> Vec<u8> {
        use fmi3Status::fmi3OK;
        unsafe {
            let mut s: fmi3::fmi3FMUState = null_mut();
            assert_eq!(f3::fmi3GetFMUState(self.c.0, &mut s), fmi3OK);
            let mut size = 0;
            assert_eq!(
                f3::fmi3SerializedFMUStateSize(self.c.0, s, &mut size),
                fmi3OK
            );
            let mut bytes = vec![0u8; size];
            let at = bytes.as_mut_ptr();
            assert_eq!(f3::fmi3SerializeFMUState(self.c.0, s, at, size), fmi3OK);
            assert_eq!(f3::fmi3FreeFMUState(self.c.0, &mut s), fmi3OK);
            bytes
        }
    }

    fn still_works(&self, state: State) -> bool {
        use fmi3Status::*;
        let c = self.c.0;
        unsafe {
            match state {
                Instantiated => {
                    f3::fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0) == fmi3OK
                }
                InitializationMode => f3::fmi3ExitInitializationMode(c) == fmi3OK,
                StepMode => self.c.step(self.time, 0.01).status == fmi3OK,
                Terminated | Error => f3::fmi3Reset(c) == fmi3OK,
                StepFailed => unreachable!("FMI 3.0 has no stepFailed"),
            }
        }
    }
}

type Call3 = fn(&mut Fixture3) -> fmi3Status;

/// A state saved from the instance as it is.
fn saved_state3(f: &Fixture3) -> fmi3::fmi3FMUState {
    let mut s: fmi3::fmi3FMUState = null_mut();
    assert_eq!(
        unsafe { f3::fmi3GetFMUState(f.c.0, &mut s) },
        fmi3Status::fmi3OK
    );
    s
}

/// The getters and setters of the types this FMU has no variables of, with no value
/// references.
macro_rules! empty_accessors {
    ($($function:ident($value:expr)),* $(,)?) => {
        vec![$(
            (stringify!($function), (|f: &mut Fixture3| unsafe {
                let mut values = [$value];
                f3::$function(f.c.0, [0].as_ptr(), 0, values.as_mut_ptr() as _, 0)
            }) as Call3),
        )*]
    };
}

/// Every FMI 3.0 function that takes an instance, with valid arguments.
#[allow(clippy::too_many_lines)]
fn calls3() -> Vec<(&'static str, Call3)> {
    use fmi3Status::fmi3OK;
    let mut calls: Vec<(&'static str, Call3)> = vec![
        ("fmi3SetDebugLogging", |f| unsafe {
            let categories: [fmi3::fmi3String; 0] = [];
            f3::fmi3SetDebugLogging(f.c.0, true, 0, categories.as_ptr())
        }),
        ("fmi3FreeInstance", |f| unsafe {
            f3::fmi3FreeInstance(f.c.0);
            f.c.0 = null_mut();
            fmi3OK
        }),
        ("fmi3EnterInitializationMode", |f| unsafe {
            f3::fmi3EnterInitializationMode(f.c.0, false, 0.0, 0.0, false, 0.0)
        }),
        ("fmi3ExitInitializationMode", |f| unsafe {
            f3::fmi3ExitInitializationMode(f.c.0)
        }),
        ("fmi3EnterEventMode", |f| unsafe {
            f3::fmi3EnterEventMode(f.c.0)
        }),
        ("fmi3Terminate", |f| unsafe { f3::fmi3Terminate(f.c.0) }),
        ("fmi3Reset", |f| unsafe { f3::fmi3Reset(f.c.0) }),
        ("fmi3GetFloat64", |f| unsafe {
            let mut v = 0.0;
            f3::fmi3GetFloat64(f.c.0, &master3::vr("m_T"), 1, &mut v, 1)
        }),
        ("fmi3GetInt64", |f| unsafe {
            let mut v = 0;
            f3::fmi3GetInt64(f.c.0, &master3::vr("solver"), 1, &mut v, 1)
        }),
        ("fmi3GetBoolean", |f| unsafe {
            let mut v = false;
            let vr = master3::vr("kinematic_nonlinearity");
            f3::fmi3GetBoolean(f.c.0, &vr, 1, &mut v, 1)
        }),
        ("fmi3SetFloat64", |f| unsafe {
            f3::fmi3SetFloat64(f.c.0, &master3::vr("F_ext"), 1, &0.0, 1)
        }),
        ("fmi3SetInt64", |f| unsafe {
            f3::fmi3SetInt64(f.c.0, [0].as_ptr(), 0, [0].as_ptr(), 0)
        }),
        ("fmi3SetBoolean", |f| unsafe {
            f3::fmi3SetBoolean(f.c.0, [0].as_ptr(), 0, [false].as_ptr(), 0)
        }),
        ("fmi3GetBinary", |f| unsafe {
            let (mut sizes, mut values) = ([0usize], [null::<u8>()]);
            let c = f.c.0;
            f3::fmi3GetBinary(
                c,
                [0].as_ptr(),
                0,
                sizes.as_mut_ptr(),
                values.as_mut_ptr(),
                0,
            )
        }),
        ("fmi3SetBinary", |f| unsafe {
            let (sizes, values) = ([0usize], [null::<u8>()]);
            f3::fmi3SetBinary(f.c.0, [0].as_ptr(), 0, sizes.as_ptr(), values.as_ptr(), 0)
        }),
        ("fmi3GetClock", |f| unsafe {
            f3::fmi3GetClock(f.c.0, [0].as_ptr(), 0, [false].as_mut_ptr())
        }),
        ("fmi3SetClock", |f| unsafe {
            f3::fmi3SetClock(f.c.0, [0].as_ptr(), 0, [false].as_ptr())
        }),
        ("fmi3GetNumberOfVariableDependencies", |f| unsafe {
            let mut n = 0;
            f3::fmi3GetNumberOfVariableDependencies(f.c.0, master3::vr("y"), &mut n)
        }),
        ("fmi3GetVariableDependencies", |f| unsafe {
            let (mut element, mut independent, mut independent_element) = ([0], [0], [0]);
            let mut kind = [fmi3::fmi3DependencyKind::fmi3Dependent];
            f3::fmi3GetVariableDependencies(
                f.c.0,
                master3::vr("y"),
                element.as_mut_ptr(),
                independent.as_mut_ptr(),
                independent_element.as_mut_ptr(),
                kind.as_mut_ptr(),
                0,
            )
        }),
        ("fmi3GetFMUState", |f| unsafe {
            let mut s: fmi3::fmi3FMUState = null_mut();
            let status = f3::fmi3GetFMUState(f.c.0, &mut s);
            f3::fmi3FreeFMUState(f.c.0, &mut s);
            status
        }),
        ("fmi3SetFMUState", |f| unsafe {
            let mut s = saved_state3(f);
            let status = f3::fmi3SetFMUState(f.c.0, s);
            f3::fmi3FreeFMUState(f.c.0, &mut s);
            status
        }),
        ("fmi3FreeFMUState", |f| unsafe {
            let mut s = saved_state3(f);
            f3::fmi3FreeFMUState(f.c.0, &mut s)
        }),
        ("fmi3SerializedFMUStateSize", |f| unsafe {
            let mut s = saved_state3(f);
            let mut size = 0;
            let status = f3::fmi3SerializedFMUStateSize(f.c.0, s, &mut size);
            f3::fmi3FreeFMUState(f.c.0, &mut s);
            status
        }),
        ("fmi3SerializeFMUState", |f| unsafe {
            let mut s = saved_state3(f);
            let mut size = 0;
            f3::fmi3SerializedFMUStateSize(f.c.0, s, &mut size);
            let mut bytes = vec![0u8; size];
            let status = f3::fmi3SerializeFMUState(f.c.0, s, bytes.as_mut_ptr(), size);
            f3::fmi3FreeFMUState(f.c.0, &mut s);
            status
        }),
        ("fmi3DeserializeFMUState", |f| unsafe {
            let bytes = f.fingerprint();
            let mut s: fmi3::fmi3FMUState = null_mut();
            let status = f3::fmi3DeserializeFMUState(f.c.0, bytes.as_ptr(), bytes.len(), &mut s);
            f3::fmi3FreeFMUState(f.c.0, &mut s);
            status
        }),
        ("fmi3GetDirectionalDerivative", |f| unsafe {
            let (vr, seed, mut sensitivity) = ([0], [0.0], [0.0]);
            f3::fmi3GetDirectionalDerivative(
                f.c.0,
                vr.as_ptr(),
                0,
                vr.as_ptr(),
                0,
                seed.as_ptr(),
                0,
                sensitivity.as_mut_ptr(),
                0,
            )
        }),
        ("fmi3GetAdjointDerivative", |f| unsafe {
            let (vr, seed, mut sensitivity) = ([0], [0.0], [0.0]);
            f3::fmi3GetAdjointDerivative(
                f.c.0,
                vr.as_ptr(),
                0,
                vr.as_ptr(),
                0,
                seed.as_ptr(),
                0,
                sensitivity.as_mut_ptr(),
                0,
            )
        }),
        ("fmi3EnterConfigurationMode", |f| unsafe {
            f3::fmi3EnterConfigurationMode(f.c.0)
        }),
        ("fmi3ExitConfigurationMode", |f| unsafe {
            f3::fmi3ExitConfigurationMode(f.c.0)
        }),
        ("fmi3GetIntervalDecimal", |f| unsafe {
            let mut qualifiers = [fmi3::fmi3IntervalQualifier::fmi3IntervalNotYetKnown];
            let c = f.c.0;
            f3::fmi3GetIntervalDecimal(
                c,
                [0].as_ptr(),
                0,
                [0.0].as_mut_ptr(),
                qualifiers.as_mut_ptr(),
            )
        }),
        ("fmi3GetIntervalFraction", |f| unsafe {
            let mut qualifiers = [fmi3::fmi3IntervalQualifier::fmi3IntervalNotYetKnown];
            let (mut counters, mut resolutions) = ([0u64], [0u64]);
            f3::fmi3GetIntervalFraction(
                f.c.0,
                [0].as_ptr(),
                0,
                counters.as_mut_ptr(),
                resolutions.as_mut_ptr(),
                qualifiers.as_mut_ptr(),
            )
        }),
        ("fmi3GetShiftDecimal", |f| unsafe {
            f3::fmi3GetShiftDecimal(f.c.0, [0].as_ptr(), 0, [0.0].as_mut_ptr())
        }),
        ("fmi3GetShiftFraction", |f| unsafe {
            let (mut counters, mut resolutions) = ([0u64], [0u64]);
            let c = f.c.0;
            f3::fmi3GetShiftFraction(
                c,
                [0].as_ptr(),
                0,
                counters.as_mut_ptr(),
                resolutions.as_mut_ptr(),
            )
        }),
        ("fmi3SetIntervalDecimal", |f| unsafe {
            f3::fmi3SetIntervalDecimal(f.c.0, [0].as_ptr(), 0, [0.0].as_ptr())
        }),
        ("fmi3SetIntervalFraction", |f| unsafe {
            f3::fmi3SetIntervalFraction(f.c.0, [0].as_ptr(), 0, [0].as_ptr(), [1].as_ptr())
        }),
        ("fmi3SetShiftDecimal", |f| unsafe {
            f3::fmi3SetShiftDecimal(f.c.0, [0].as_ptr(), 0, [0.0].as_ptr())
        }),
        ("fmi3SetShiftFraction", |f| unsafe {
            f3::fmi3SetShiftFraction(f.c.0, [0].as_ptr(), 0, [0].as_ptr(), [1].as_ptr())
        }),
        ("fmi3EvaluateDiscreteStates", |f| unsafe {
            f3::fmi3EvaluateDiscreteStates(f.c.0)
        }),
        ("fmi3UpdateDiscreteStates", |f| unsafe {
            let [mut a, mut b, mut c, mut d, mut e] = [false; 5];
            let mut next = 0.0;
            let i = f.c.0;
            f3::fmi3UpdateDiscreteStates(i, &mut a, &mut b, &mut c, &mut d, &mut e, &mut next)
        }),
        ("fmi3EnterContinuousTimeMode", |f| unsafe {
            f3::fmi3EnterContinuousTimeMode(f.c.0)
        }),
        ("fmi3CompletedIntegratorStep", |f| unsafe {
            let (mut event, mut terminate) = (false, false);
            f3::fmi3CompletedIntegratorStep(f.c.0, true, &mut event, &mut terminate)
        }),
        ("fmi3SetTime", |f| unsafe { f3::fmi3SetTime(f.c.0, f.time) }),
        ("fmi3SetContinuousStates", |f| unsafe {
            f3::fmi3SetContinuousStates(f.c.0, [0.0].as_ptr(), 0)
        }),
        ("fmi3GetContinuousStateDerivatives", |f| unsafe {
            f3::fmi3GetContinuousStateDerivatives(f.c.0, [0.0].as_mut_ptr(), 0)
        }),
        ("fmi3GetEventIndicators", |f| unsafe {
            f3::fmi3GetEventIndicators(f.c.0, [0.0].as_mut_ptr(), 0)
        }),
        ("fmi3GetContinuousStates", |f| unsafe {
            f3::fmi3GetContinuousStates(f.c.0, [0.0].as_mut_ptr(), 0)
        }),
        ("fmi3GetNominalsOfContinuousStates", |f| unsafe {
            f3::fmi3GetNominalsOfContinuousStates(f.c.0, [0.0].as_mut_ptr(), 0)
        }),
        ("fmi3GetNumberOfEventIndicators", |f| unsafe {
            let mut n = 0;
            f3::fmi3GetNumberOfEventIndicators(f.c.0, &mut n)
        }),
        ("fmi3GetNumberOfContinuousStates", |f| unsafe {
            let mut n = 0;
            f3::fmi3GetNumberOfContinuousStates(f.c.0, &mut n)
        }),
        ("fmi3EnterStepMode", |f| unsafe {
            f3::fmi3EnterStepMode(f.c.0)
        }),
        ("fmi3GetOutputDerivatives", |f| unsafe {
            let (orders, mut values) = ([1], [0.0]);
            let c = f.c.0;
            f3::fmi3GetOutputDerivatives(
                c,
                [0].as_ptr(),
                0,
                orders.as_ptr(),
                values.as_mut_ptr(),
                0,
            )
        }),
        ("fmi3DoStep", |f| f.c.step(f.time, 0.01).status),
        ("fmi3ActivateModelPartition", |f| unsafe {
            f3::fmi3ActivateModelPartition(f.c.0, 0, f.time)
        }),
    ];
    calls.extend(empty_accessors![
        fmi3GetFloat32(0f32),
        fmi3GetInt8(0i8),
        fmi3GetUInt8(0u8),
        fmi3GetInt16(0i16),
        fmi3GetUInt16(0u16),
        fmi3GetInt32(0i32),
        fmi3GetUInt32(0u32),
        fmi3GetUInt64(0u64),
        fmi3GetString(null::<c_char>()),
        fmi3SetFloat32(0f32),
        fmi3SetInt8(0i8),
        fmi3SetUInt8(0u8),
        fmi3SetInt16(0i16),
        fmi3SetUInt16(0u16),
        fmi3SetInt32(0i32),
        fmi3SetUInt32(0u32),
        fmi3SetUInt64(0u64),
        fmi3SetString(null::<c_char>()),
    ]);
    calls
}

#[test]
fn every_fmi3_function_in_every_state_is_answered_as_the_standard_says() {
    let calls = calls3();
    // Every function of fmi3Functions.h but the four without an instance.
    assert_eq!(calls.len(), 75 - 4);
    let mut names: Vec<_> = calls.iter().map(|(name, _)| *name).collect();
    names.sort_unstable();
    names.dedup();
    assert_eq!(names.len(), calls.len(), "each function once");
    let mut outcomes = Vec::new();
    for reach in REACH3 {
        let state = reach.state();
        for &(function, call) in &calls {
            let mut f = Fixture3::new(reach);
            let before = f.fingerprint();
            let logged_before = f.importer.messages().len();
            let status = call(&mut f);
            let logged = f.importer.messages()[logged_before..].to_vec();
            let allowed = fmi3_table::allows(function, state);
            let unchanged =
                f.c.0.is_null() || allowed || (f.fingerprint() == before && f.still_works(state));
            outcomes.push(Outcome {
                function,
                state,
                allowed,
                error: status == fmi3Status::fmi3Error,
                logged,
                unchanged,
            });
        }
    }
    report(&outcomes);
}
