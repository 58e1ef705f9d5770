//! The layer on a model of its own, a first-order lag x' = (u - x) / tau, so that the instance,
//! the FMU-state format and the modelDescription are tested without the wing.

use fmi_tandem::instance::Version;
use fmi_tandem::variables::{self, Kind};
use fmi_tandem::{
    Binding, Dependencies, Function, Instance, LifeState, ModelInfo, Notice, Status, StepFailure,
    StepReport, StepResult, TandemModel, Variable,
};
use serde::{Deserialize, Serialize};
use std::cell::RefCell;
use std::rc::Rc;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct LagParams {
    time_constant: f64,
    initial: f64,
    /// Not used by the lag: fields for the table-rule tests ([`CLAMPED`], [`BROKEN`]).
    share: f64,
    level: f64,
    offset: f64,
    floor: f64,
    ceiling: f64,
    /// Kept out of the serialized parameters, as a mistake the table rules catch.
    #[serde(skip)]
    unsaved: f64,
}

impl Default for LagParams {
    fn default() -> Self {
        LagParams {
            time_constant: 0.5,
            initial: 1.0,
            share: 0.37,
            level: 100.0,
            // Where the rules look first in [100, 100.5], computed as they compute it.
            offset: 100.0 + 0.37 * (100.5 - 100.0),
            floor: 0.0,
            ceiling: 0.0,
            unsaved: 0.0,
        }
    }
}

#[derive(Debug, Clone, Copy, Default, Serialize, Deserialize)]
struct LagInput {
    target: f64,
}

#[derive(Debug, Clone, Copy, Default)]
struct LagOutput {
    value: f64,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
struct Lag {
    time_constant: f64,
    value: f64,
}

static VARIABLES: [Variable<Lag>; 4] = [
    Variable::new(
        "u",
        Some("m"),
        "target",
        Binding::Input {
            get: |i: &LagInput| i.target,
            set: |i: &mut LagInput, v| i.target = v,
        },
    ),
    Variable::new(
        "x",
        Some("m"),
        "lagged value",
        Binding::Output(|o: &LagOutput| o.value),
    )
    .depends_on(Dependencies::Nothing)
    .initially_depends_on(Dependencies::Named(&["x0"])),
    Variable::new(
        "tau",
        Some("s"),
        "time constant",
        Binding::Parameter {
            get: |p: &LagParams| p.time_constant,
            set: |p: &mut LagParams, v| p.time_constant = v,
        },
    )
    .non_negative(),
    Variable::new(
        "x0",
        Some("m"),
        "initial value",
        Binding::Parameter {
            get: |p: &LagParams| p.initial,
            set: |p: &mut LagParams, v| p.initial = v,
        },
    ),
];

impl TandemModel for Lag {
    type Parameters = LagParams;
    type Inputs = LagInput;
    type Outputs = LagOutput;

    const INFO: ModelInfo = ModelInfo {
        model_identifier: "Lag",
        description: "A first-order lag",
        version: "1",
        warnings: "none",
        documentation: "<p>A lag.</p>",
        default_experiment: (0.0, 1.0, 0.01),
    };

    fn variables() -> &'static [Variable<Self>] {
        &VARIABLES
    }

    fn initialize(params: &LagParams) -> Result<(Self, Option<Notice>), String> {
        if params.time_constant <= 0.0 {
            return Err(format!("tau = {} must be > 0", params.time_constant));
        }
        let lag = Lag {
            time_constant: params.time_constant,
            value: params.initial,
        };
        let notice = (params.initial > 10.0).then(|| Notice::Log("starts high".to_owned()));
        Ok((lag, notice))
    }

    fn step(&mut self, interval: f64, inputs: &LagInput) -> StepResult {
        if interval > 100.0 * self.time_constant {
            return Err(StepFailure::Discard {
                message: "a step of more than 100 time constants".to_owned(),
                terminate: false,
            });
        }
        // Exact for a constant target.
        let decay = (-interval / self.time_constant).exp();
        self.value = inputs.target + (self.value - inputs.target) * decay;
        Ok(StepReport::default())
    }

    fn outputs(&self, _: &LagInput) -> LagOutput {
        LagOutput { value: self.value }
    }
}

type Log = Rc<RefCell<Vec<String>>>;

fn instance() -> (Instance<Lag>, Log) {
    instance_of(Version::Fmi2)
}

fn instance_of(version: Version) -> (Instance<Lag>, Log) {
    let log = Log::default();
    let sink = Rc::clone(&log);
    let instance = Instance::new(
        "unit",
        version,
        fmi_tandem::Interface::CoSimulation,
        true,
        Box::new(move |_, _, m: &str| sink.borrow_mut().push(m.to_owned())),
    );
    (instance, log)
}

fn started() -> Instance<Lag> {
    started_as(Version::Fmi2)
}

fn started_as(version: Version) -> Instance<Lag> {
    started_at(version, 0.0).0
}

/// An instance in step mode from `start`, and its log.
fn started_at(version: Version, start: f64) -> (Instance<Lag>, Log) {
    let (mut i, log) = instance_of(version);
    i.setup_experiment("setup", start, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode("exit").unwrap();
    (i, log)
}

fn value(i: &mut Instance<Lag>, name: &str) -> f64 {
    let vr = variables::value_reference::<Lag>(name).unwrap();
    let mut x = f64::NAN;
    i.get("get", Kind::Real, &[vr], |_, v| x = v).unwrap();
    x
}

/// An instance behind a C handle, for the calls through the generic C API functions (which
/// check the standard's state machine first).
fn handle(version: Version) -> (*mut std::ffi::c_void, Log) {
    let (i, log) = instance_of(version);
    (fmi_tandem::ffi::into_handle(i), log)
}

fn state_of(c: *mut std::ffi::c_void) -> LifeState {
    unsafe { fmi_tandem::ffi::instance_of::<Lag>(c) }
        .unwrap()
        .life_state()
}

#[test]
fn each_transition_is_allowed_only_in_its_state() {
    use fmi_tandem::fmi2::api::*;
    use fmi_tandem::fmi2::fmi2Status::{fmi2Error as ERROR, fmi2OK as OK};
    let (c, log) = handle(Version::Fmi2);
    unsafe {
        assert_eq!(fmi2ExitInitializationMode::<Lag>(c), ERROR);
        assert_eq!(fmi2Terminate::<Lag>(c), ERROR);
        assert_eq!(
            state_of(c),
            LifeState::Instantiated,
            "a refusal changes nothing"
        );
        assert_eq!(fmi2EnterInitializationMode::<Lag>(c), OK);
        assert_eq!(fmi2SetupExperiment::<Lag>(c, 0, 0.0, 0.0, 0, 0.0), ERROR);
        assert_eq!(fmi2EnterInitializationMode::<Lag>(c), ERROR);
        assert_eq!(fmi2ExitInitializationMode::<Lag>(c), OK);
        assert_eq!(fmi2DoStep::<Lag>(c, 0.0, 0.01, 1), OK);
        assert_eq!(fmi2Terminate::<Lag>(c), OK);
        assert_eq!(fmi2DoStep::<Lag>(c, 0.01, 0.01, 1), ERROR);
        assert_eq!(state_of(c), LifeState::Terminated);
        assert!(log.borrow().iter().any(|m| {
            m == "fmi2DoStep: Illegal call sequence (fmi2DoStep is not allowed in state \
                  Terminated)"
        }));
        assert_eq!(fmi2Reset::<Lag>(c), OK);
        assert_eq!(state_of(c), LifeState::Instantiated);
        fmi2FreeInstance::<Lag>(c);
    }
}

#[test]
fn the_start_time_is_the_first_communication_point() {
    let (mut i, log) = started_at(Version::Fmi2, 2.5);
    assert!(i.do_step("step", 0.0, 0.01).is_err());
    assert!(log
        .borrow()
        .iter()
        .any(|m| m == "step: Expected currentCommunicationPoint = 2.5 but was 0"));
    assert!(i.do_step("step", 2.5, 0.01).is_ok());
    assert_eq!(i.time(), 2.51);
}

#[test]
fn a_communication_point_off_by_round_off_is_taken_and_one_off_by_more_is_not() {
    let (mut i, _) = started_at(Version::Fmi2, 2.5);
    // A master that computes its time as start + k h instead of adding h up: ulps off.
    let beside = 2.5 * (1.0 + 4.0 * f64::EPSILON);
    assert!(i.do_step("step", beside, 0.01).is_ok());
    assert_eq!(i.time(), beside + 0.01);
    // At t = 0 the step gives the scale.
    let mut i = started();
    assert!(i.do_step("step", 1e-12, 0.01).is_ok());
    // Off by more than round-off, or not a number: refused, and the time stays.
    let mut i = started();
    for wrong in [1e-6, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert!(i.do_step("step", wrong, 0.01).is_err(), "{wrong}");
        assert_eq!(i.time(), 0.0);
    }
    assert!(i.do_step("step", 0.0, 0.01).is_ok());
}

#[test]
fn a_step_past_the_stop_time_is_an_error() {
    let (mut i, log) = instance();
    i.setup_experiment("setup", 0.0, Some(0.1)).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode("exit").unwrap();
    for k in 0..10 {
        // Time accumulated as t += h lands within the tolerance of the stop time.
        assert_eq!(
            i.do_step("step", i.time(), 0.01),
            Ok(Status::Ok),
            "step {k}"
        );
    }
    assert!(i.do_step("step", i.time(), 0.01).is_err());
    assert!(log
        .borrow()
        .iter()
        .any(|m| m.contains("would pass stopTime = 0.1")));
}

#[test]
fn before_initialization_mode_fmi2_reads_nothing_and_fmi3_reads_start_values() {
    let u = variables::value_reference::<Lag>("u").unwrap();
    let x = variables::value_reference::<Lag>("x").unwrap();
    let mut value = f64::NAN;
    // FMI 2.0 section 4.2.4: no fmi2GetReal in the instantiated state.
    let (c, log) = handle(Version::Fmi2);
    unsafe {
        let status = fmi_tandem::fmi2::api::fmi2GetReal::<Lag>(c, &u, 1, &mut value);
        assert_eq!(status, fmi_tandem::fmi2::fmi2Status::fmi2Error);
        fmi_tandem::fmi2::api::fmi2FreeInstance::<Lag>(c);
    }
    assert!(log
        .borrow()
        .iter()
        .any(|m| m.starts_with("fmi2GetReal: Illegal call sequence")));
    // FMI 3.0 section 2.3.2: start values, and nothing for what has none (initial = calculated).
    let (c, log) = handle(Version::Fmi3);
    unsafe {
        use fmi_tandem::fmi3::{api::*, fmi3Status};
        let status = fmi3GetFloat64::<Lag>(c, &u, 1, &mut value, 1);
        assert_eq!((status, value), (fmi3Status::fmi3OK, 0.0));
        let status = fmi3GetFloat64::<Lag>(c, &x, 1, &mut value, 1);
        assert_eq!(status, fmi3Status::fmi3Error);
        fmi3FreeInstance::<Lag>(c);
    }
    assert!(log
        .borrow()
        .iter()
        .any(|m| m.starts_with("fmi3GetFloat64: x has no value yet")));
}

#[test]
fn type_names_in_messages_are_each_versions() {
    let x = variables::value_reference::<Lag>("x").unwrap();
    for (version, expected) in [
        (
            Version::Fmi2,
            "x (value reference 1) is of type Real, not Boolean",
        ),
        (
            Version::Fmi3,
            "x (value reference 1) is of type Float64, not Boolean",
        ),
    ] {
        let (mut i, log) = instance_of(version);
        assert!(i.get("get", Kind::Boolean, &[x], |_, _| ()).is_err());
        assert!(
            log.borrow().iter().any(|m| m.contains(expected)),
            "{version:?}: {:?}",
            log.borrow()
        );
    }
    let (mut i, log) = instance_of(Version::Fmi3);
    assert!(i.set("set", fmi_tandem::INTEGER, &[x], |_| 1.0).is_err());
    assert!(log
        .borrow()
        .iter()
        .any(|m| m.contains("is of type Float64, not Int64 (Enumeration)")));
}

#[test]
fn the_model_follows_its_exact_solution() {
    let mut i = started();
    let vr = variables::value_reference::<Lag>("u").unwrap();
    i.set("set", Kind::Real, &[vr], |_| 3.0).unwrap();
    for k in 0..100 {
        i.do_step("step", f64::from(k) * 0.01, 0.01).unwrap();
    }
    // x(t) = u + (x0 - u) exp(-t / tau), at t = 1 (the steps compose exactly up to rounding).
    let expected = 3.0 + (1.0 - 3.0) * (-1.0f64 / 0.5).exp();
    assert!((value(&mut i, "x") - expected).abs() < 1e-14);
}

#[test]
fn parameters_are_fixed_after_initialization_and_checked_against_min() {
    let (mut i, log) = instance();
    let tau = variables::value_reference::<Lag>("tau").unwrap();
    assert!(i.set("set", Kind::Real, &[tau], |_| -1.0).is_err());
    assert!(log
        .borrow()
        .iter()
        .any(|m| m.contains("tau = -1 is below its min = 0")));
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode("exit").unwrap();
    assert!(i.set("set", Kind::Real, &[tau], |_| 1.0).is_err());
    assert!(log
        .borrow()
        .iter()
        .any(|m| m.contains("cannot be set after initialization")));
}

#[test]
fn invalid_parameters_fail_initialization_with_the_models_reason() {
    let (mut i, log) = instance();
    let tau = variables::value_reference::<Lag>("tau").unwrap();
    i.set("set", Kind::Real, &[tau], |_| 0.0).unwrap();
    i.enter_initialization_mode().unwrap();
    assert!(i.exit_initialization_mode("exit").is_err());
    assert_eq!(i.life_state(), LifeState::Error);
    assert!(log
        .borrow()
        .iter()
        .any(|m| m == "exit: tau = 0 must be > 0"));
}

#[test]
fn a_serialized_snapshot_restores_in_another_instance() {
    let mut a = started();
    a.do_step("step", 0.0, 0.3).unwrap();
    let bytes = a.serialize(&a.snapshot());
    let (mut b, _) = instance();
    let snapshot = b.deserialize("deserialize", &bytes).unwrap();
    b.restore(&snapshot).unwrap();
    assert_eq!(b.life_state(), LifeState::StepMode);
    assert_eq!(b.time(), 0.3);
    a.do_step("step", 0.3, 0.2).unwrap();
    b.do_step("step", 0.3, 0.2).unwrap();
    assert_eq!(value(&mut a, "x").to_bits(), value(&mut b, "x").to_bits());
}

#[test]
fn a_snapshot_with_values_outside_the_table_is_refused() {
    // tau = -1 cannot be set through the table; forged into a record, it is refused.
    let i = started();
    let mut bytes = i.serialize(&i.snapshot());
    let tau = 0.5f64.to_le_bytes();
    let at = bytes.windows(8).position(|w| w == tau).unwrap();
    bytes[at..at + 8].copy_from_slice(&(-1.0f64).to_le_bytes());
    let n = bytes.len();
    let checksum = fmi_tandem::fmu_state::fnv1a_64(&bytes[..n - 8]);
    bytes[n - 8..].copy_from_slice(&checksum.to_le_bytes());
    let (other, log) = instance();
    assert!(other.deserialize("deserialize", &bytes).is_err());
    assert!(
        log.borrow()
            .iter()
            .any(|m| m.contains("inconsistent") && m.contains("tau = -1")),
        "{:?}",
        log.borrow()
    );
}

/// `bytes` with the first occurrence of `from` in them replaced by `to`, the length and the
/// checksum made right again (a forged record that only the consistency checks can refuse).
fn forged(bytes: &[u8], from: &[u8], to: &[u8]) -> Vec<u8> {
    let at = bytes
        .windows(from.len())
        .position(|w| w == from)
        .expect("the pattern is in the record");
    let mut body = [&bytes[..at], to, &bytes[at + from.len()..bytes.len() - 8]].concat();
    let length = (body.len() + 8) as u32;
    body[12..16].copy_from_slice(&length.to_le_bytes());
    let checksum = fmi_tandem::fmu_state::fnv1a_64(&body);
    body.extend_from_slice(&checksum.to_le_bytes());
    body
}

#[test]
fn bad_step_sizes_are_refused_and_times_match_to_a_relative_tolerance() {
    let (mut i, log) = instance();
    assert_eq!(i.name(), "unit");
    i.setup_experiment("setup", 100.0, Some(101.0)).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode("exit").unwrap();
    for step in [0.0, -0.01, f64::INFINITY, f64::NAN] {
        assert!(i.do_step("step", 100.0, step).is_err(), "{step}");
        assert!(
            log.borrow().iter().any(|m| m
                == &format!("step: communicationStepSize = {step} must be a finite number > 0")),
            "{step}: {:?}",
            log.borrow()
        );
    }
    assert_eq!(i.time(), 100.0);
    // A master that accumulates t += h at t = 100 s is off by rounding: a communication point
    // and a stop time within 1e-9 relative are the FMU's, and only beyond that a mismatch.
    let rounding = 0.4e-9 * 100.0;
    assert_eq!(i.do_step("step", 100.0 + rounding, 0.5), Ok(Status::Ok));
    assert_eq!(i.time(), 100.5 + rounding);
    assert!(i.do_step("step", 100.5 + 4.0 * rounding, 0.5).is_err());
    // The last step may end past the stop time by as much.
    assert_eq!(i.do_step("step", i.time(), 0.5 + rounding), Ok(Status::Ok));
    assert!(i.time() > 101.0);
}

#[test]
fn a_snapshot_with_a_non_finite_time_or_no_model_in_step_mode_is_refused() {
    // Distinct values, to find each field in the record: start 0.125, stop 7.75, now 0.375.
    let (mut i, _) = instance();
    i.setup_experiment("setup", 0.125, Some(7.75)).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode("exit").unwrap();
    i.do_step("step", 0.125, 0.25).unwrap();
    let x = value(&mut i, "x");
    let bytes = i.serialize(&i.snapshot());
    let bits = |v: f64| v.to_le_bytes().to_vec();
    // The model, Some(Lag { time_constant: 0.5, value: x }), in postcard: 1, then the fields.
    let model = [vec![1], bits(0.5), bits(x)].concat();
    for (what, from, to, reason) in [
        (
            "start time NaN",
            bits(0.125),
            bits(f64::NAN),
            "the time is not finite",
        ),
        (
            "time inf",
            bits(0.375),
            bits(f64::INFINITY),
            "the time is not finite",
        ),
        (
            "stop time NaN",
            bits(7.75),
            bits(f64::NAN),
            "the stop time is not finite",
        ),
        ("no model", model, vec![0], "no model in state StepMode"),
    ] {
        let (other, log) = instance();
        assert!(
            other
                .deserialize("deserialize", &forged(&bytes, &from, &to))
                .is_err(),
            "{what}"
        );
        assert!(
            log.borrow().iter().any(|m| m.contains(reason)),
            "{what}: {:?}",
            log.borrow()
        );
    }
    // The forging itself leaves a record that restores.
    let (other, _) = instance();
    assert!(other
        .deserialize("deserialize", &forged(&bytes, &bits(7.75), &bits(7.75)))
        .is_ok());
}

#[test]
fn the_model_description_declares_what_the_table_says() {
    let xml = fmi_tandem::description::fmi2::model_description::<Lag>();
    assert!(xml.contains(&format!("guid=\"{}\"", variables::token::<Lag>())));
    assert!(xml.contains("<Unit name=\"m\">"));
    assert!(xml.contains("<Unit name=\"s\">"));
    assert!(
        !xml.contains("<Unit name=\"kg\">"),
        "only the units the table uses"
    );
    assert!(
        !xml.contains("<TypeDefinitions>"),
        "no enumerations, no type definitions"
    );
    assert!(xml.contains("<Unknown index=\"2\" dependencies=\"\"/>"));
    assert!(xml.contains("<Unknown index=\"2\" dependencies=\"4\"/>"));
    assert!(xml.contains("<Real unit=\"s\" start=\"0.5\" min=\"0\"/>"));
}

#[test]
fn the_token_is_the_hash_of_the_canonical_text_computed_once() {
    let token = variables::token_str::<Lag>();
    let hash = variables::fnv1a_128(variables::canonical_text::<Lag>().as_bytes());
    assert_eq!(token.replace(['{', '}', '-'], ""), format!("{hash:032x}"));
    assert_eq!(variables::token::<Lag>(), token);
    assert!(
        std::ptr::eq(token, variables::token_str::<Lag>()),
        "the same text, not a new one"
    );
}

#[test]
fn a_discarded_step_leaves_the_instance_at_the_last_successful_time() {
    for version in [Version::Fmi2, Version::Fmi3] {
        let mut i = started_as(version);
        i.do_step("step", 0.0, 0.1).unwrap();
        let before = value(&mut i, "x");
        assert_eq!(i.do_step("step", 0.1, 60.0), Err(Status::Discard));
        assert_eq!(i.time(), 0.1);
        assert_eq!(i.last_successful_time(), 0.1);
        assert!(!i.terminate_requested());
        assert_eq!(value(&mut i, "x").to_bits(), before.to_bits());
        match version {
            // FMI 2.0: stepFailed; only reading, status, restore, terminate and reset remain.
            Version::Fmi2 => {
                assert_eq!(i.life_state(), LifeState::StepFailed);
                assert!(i.check_call(Function::fmi2DoStep).is_err());
                assert!(i.check_call(Function::fmi2Terminate).is_ok());
                assert!(i.terminate().is_ok());
            }
            // FMI 3.0: the FMU is where it was, and a shorter step goes on.
            Version::Fmi3 => {
                assert_eq!(i.life_state(), LifeState::StepMode);
                assert_eq!(i.do_step("step", 0.1, 0.1), Ok(Status::Ok));
            }
        }
    }
}

#[test]
fn a_notice_to_log_reaches_the_log_and_leaves_the_status_ok() {
    let (mut i, log) = instance();
    let x0 = variables::value_reference::<Lag>("x0").unwrap();
    i.set("set", Kind::Real, &[x0], |_| 20.0).unwrap();
    i.enter_initialization_mode().unwrap();
    assert_eq!(i.exit_initialization_mode("exit"), Ok(Status::Ok));
    assert!(log.borrow().iter().any(|m| m == "starts high"));
}

/// A good table whose setters clamp into the declared bounds, as a setter may: the table rules
/// must try a value inside them, and another than the start value (0.37 is the first value
/// they try in [0, 1]). A narrow range far from zero, [100, 100.5], is one that only the
/// right formula stays inside.
static CLAMPED: [Variable<Lag>; 6] = [
    Variable::new(
        "share",
        None,
        "a fraction, its start value where the rules look first",
        Binding::Parameter {
            get: |p: &LagParams| p.share,
            set: |p: &mut LagParams, v| p.share = v.clamp(0.0, 1.0),
        },
    )
    .bounded(Some(0.0), Some(1.0)),
    Variable::new(
        "level",
        Some("m"),
        "a narrow range far from zero",
        Binding::Parameter {
            get: |p: &LagParams| p.level,
            set: |p: &mut LagParams, v| p.level = v.clamp(100.0, 100.5),
        },
    )
    .bounded(Some(100.0), Some(100.5)),
    Variable::new(
        "offset",
        Some("m"),
        "the same range, its start value where the rules look first",
        Binding::Parameter {
            get: |p: &LagParams| p.offset,
            set: |p: &mut LagParams, v| p.offset = v.clamp(100.0, 100.5),
        },
    )
    .bounded(Some(100.0), Some(100.5)),
    Variable::new(
        "floor",
        Some("m"),
        "bounded below only",
        Binding::Parameter {
            get: |p: &LagParams| p.floor,
            set: |p: &mut LagParams, v| p.floor = v.max(0.0),
        },
    )
    .bounded(Some(0.0), None),
    Variable::new(
        "ceiling",
        Some("m"),
        "bounded above only",
        Binding::Parameter {
            get: |p: &LagParams| p.ceiling,
            set: |p: &mut LagParams, v| p.ceiling = v.min(0.0),
        },
    )
    .bounded(None, Some(0.0)),
    Variable::new(
        "x_rad",
        Some("rad"),
        "a unit with a display unit, shown without one: allowed",
        Binding::Output(|o: &LagOutput| o.value),
    ),
];

/// A table with the mistakes [`variables::table_problems`] exists to catch.
static BROKEN: [Variable<Lag>; 5] = [
    Variable::new(
        "tau",
        Some("s"),
        "its setter writes the initial value",
        Binding::Parameter {
            get: |p: &LagParams| p.time_constant,
            set: |p: &mut LagParams, v| p.initial = v,
        },
    ),
    Variable::new(
        "x",
        Some("m"),
        "lagged value",
        Binding::Output(|o: &LagOutput| o.value),
    )
    .initially_depends_on(Dependencies::Named(&["x_start"])),
    Variable::new(
        "x",
        Some("furlong"),
        "declared twice, in a unit nobody knows",
        Binding::Output(|o: &LagOutput| o.value),
    ),
    Variable::new(
        "gain",
        None,
        "bound to a field the saved state leaves out",
        Binding::Parameter {
            get: |p: &LagParams| p.unsaved,
            set: |p: &mut LagParams, v| p.unsaved = v,
        },
    ),
    Variable::new(
        "y",
        Some("m"),
        "shown in a display unit of another unit",
        Binding::Output(|o: &LagOutput| o.value),
    )
    .displayed("deg"),
];

#[test]
fn the_table_rules_hold_for_a_good_table_and_name_each_mistake_of_a_bad_one() {
    assert_eq!(variables::table_problems(&VARIABLES), Vec::<String>::new());
    assert_eq!(variables::table_problems(&CLAMPED), Vec::<String>::new());
    let problems = variables::table_problems(&BROKEN);
    for expected in [
        "tau: its getter does not read what its setter wrote",
        "x depends on x_start, which is not a variable",
        "x is declared twice",
        "x: unit furlong is not in the catalogue",
        "gain: its setter changes nothing",
        "y: display unit Some(\"deg\") is not one of m",
    ] {
        assert!(
            problems.iter().any(|p| p == expected),
            "{expected}: {problems:?}"
        );
    }
}

#[test]
fn released_value_references_hold_and_every_move_gone_or_unlisted_variable_is_named() {
    let released = "# the lag's first release\n0 u\n1 x\n2 tau   # seconds\n\n3 x0\n65535 time\n";
    assert_eq!(fmi_tandem::released::check::<Lag>(released), Ok(()));

    let problems =
        fmi_tandem::released::check::<Lag>("1 u\n2 x\n0 tau\n3 gone\n3 x0\n45 time\nfour tau\n")
            .expect_err("a table that moved its value references");
    for expected in [
        "`u` was released with value reference 1 and now has 0",
        "`x` was released with value reference 2 and now has 1",
        "`tau` was released with value reference 0 and now has 2",
        "`gone` (value reference 3) was released and is gone from the table",
        "line 5: `3 x0` repeats the value reference or the name of line 4",
        "`time` was released with value reference 45 and now has 65535",
        "line 7: `four tau` is not `<value reference> <name>`",
    ] {
        assert!(problems.contains(expected), "{expected}:\n{problems}");
    }
    let unlisted = fmi_tandem::released::check::<Lag>("0 u\n1 x\n2 tau\n").unwrap_err();
    assert!(
        unlisted.contains(
            "`x0` (value reference 3) is not in the released list: append the line `3 x0`"
        ) && unlisted.contains("append the line `65535 time`"),
        "{unlisted}"
    );
}
