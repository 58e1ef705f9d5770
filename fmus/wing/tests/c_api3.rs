//! The FMI 3.0 C API called directly from Rust (the FMU crate's rlib exports the same functions
//! as the packaged binary): the co-simulation state machine, fmi3DoStep's out-arguments,
//! nValues, the typed accessors, and misuse refused with a logged reason, never a crash.

mod master3;

use aeroelastic_wing_fmu::fmi3_exports::*;
use aeroelastic_wing_fmu::WingFmu;
use fmi_tandem::fmi3::*;
use fmi_tandem::variables;
use master3::{log_message, vr, Importer, Instance, Options, Step};
use std::ffi::{CStr, CString};
use std::ptr::{null, null_mut};

const ERROR: fmi3Status = fmi3Status::fmi3Error;
const OK: fmi3Status = fmi3Status::fmi3OK;

fn step_result(status: fmi3Status, last_successful_time: f64) -> Step {
    Step {
        status,
        event_handling_needed: false,
        terminate_simulation: false,
        early_return: false,
        last_successful_time,
    }
}

#[test]
fn version_is_that_of_the_headers() {
    assert_eq!(unsafe { CStr::from_ptr(fmi3GetVersion()) }, c"3.0");
}

#[test]
fn instantiation_checks_the_token_the_name_and_what_is_asked_for() {
    let importer = Importer::new();
    let token = variables::token::<WingFmu>();
    let wrong = "{00000000-0000-0000-0000-000000000000}";
    assert!(importer
        .instantiate_with(wrong, Options::default())
        .is_null());
    importer.assert_logged(&format!("wrong instantiationToken {wrong}"));
    let refusals = [
        (
            Options {
                event_mode_used: true,
                ..Options::default()
            },
            "hasEventMode = false",
        ),
        (
            Options {
                early_return_allowed: true,
                ..Options::default()
            },
            "canReturnEarlyAfterIntermediateUpdate = false",
        ),
        (
            Options {
                intermediate_variables: 2,
                ..Options::default()
            },
            "providesIntermediateUpdate = false",
        ),
    ];
    for (options, reason) in refusals {
        assert!(
            importer.instantiate_with(&token, options).is_null(),
            "{reason}"
        );
        importer.assert_logged(reason);
    }
    let token = CString::new(token).unwrap();
    let env = importer.env();
    let log = Some(log_message as unsafe extern "C" fn(_, _, _, _));
    // The CString lives on, shadowed, to the end of the test.
    let token = token.as_ptr();
    unsafe {
        let blank = master3::instantiate_plain(c" ".as_ptr(), token, false, env, log);
        assert!(blank.is_null());
        importer.assert_logged("fmi3InstantiateCoSimulation: missing instance name");
        let me =
            fmi3InstantiateModelExchange(c"me".as_ptr(), token, null(), false, false, env, log);
        // Model Exchange is offered (tests/model_exchange.rs runs it).
        assert!(!me.is_null());
        fmi3FreeInstance(me);
        let se = fmi3InstantiateScheduledExecution(
            c"se".as_ptr(),
            token,
            null(),
            false,
            false,
            env,
            log,
            None,
            None,
            None,
        );
        assert!(se.is_null());
        importer.assert_logged("fmi3InstantiateScheduledExecution: not supported");
    }
}

#[test]
fn exit_initialization_leads_straight_to_step_mode() {
    let importer = Importer::new();
    let c = importer.instantiate();
    assert_eq!(c.step(0.0, 1e-3), step_result(ERROR, 0.0));
    importer.assert_logged("fmi3DoStep: Illegal call sequence");
    assert_eq!(c.set("alpha0", 0.01), OK, "too small to stall (a warning)");
    assert_eq!(c.initialize(), OK);
    // No Event Mode, so fmi3EnterStepMode (which leaves it) is never legal ...
    assert_eq!(unsafe { fmi3EnterStepMode(c.0) }, ERROR);
    importer.assert_logged("fmi3EnterStepMode: not supported: hasEventMode = false");
    // ... and the instance steps right away.
    assert_eq!(c.step(0.0, 0.25), step_result(OK, 0.25));
    assert_eq!(c.step(0.25, 0.5), step_result(OK, 0.75));
    // A refused step reports the time the FMU is still at.
    assert_eq!(c.step(0.5, 0.25), step_result(ERROR, 0.75));
    importer.assert_logged("Expected currentCommunicationPoint = 0.75 but was 0.5");
    assert_eq!(unsafe { fmi3Terminate(c.0) }, OK);
    assert_eq!(c.step(0.75, 0.25), step_result(ERROR, 0.75));
    assert_eq!(c.get("alpha").0, OK, "terminated instances are readable");
    assert_eq!(unsafe { fmi3Reset(c.0) }, OK);
    assert_eq!(c.get("alpha").0, ERROR, "a reset instance is Instantiated");
    assert_eq!(c.set("alpha0", 0.01), OK);
    assert_eq!(c.initialize(), OK);
    assert_eq!(c.step(0.0, 0.25), step_result(OK, 0.25));
}

#[test]
fn enter_initialization_mode_takes_the_experiment() {
    let importer = Importer::new();
    let c = importer.instantiate();
    assert_eq!(c.set("alpha0", 0.01), OK);
    let refused = unsafe { fmi3EnterInitializationMode(c.0, true, 1e-6, 1.0, true, 0.5) };
    assert_eq!(refused, ERROR);
    importer.assert_logged("stopTime = 0.5 must be finite and >= startTime = 1");
    assert_eq!(
        unsafe { fmi3EnterInitializationMode(c.0, true, 1e-6, 1.0, true, 1.5) },
        OK
    );
    assert_eq!(unsafe { fmi3ExitInitializationMode(c.0) }, OK);
    assert_eq!(c.step(1.0, 0.5), step_result(OK, 1.5));
    assert_eq!(c.step(1.5, 0.5), step_result(ERROR, 1.5));
    importer.assert_logged("would pass stopTime = 1.5");
}

#[test]
fn values_are_arrays_with_one_value_per_scalar_variable() {
    let importer = Importer::new();
    let c = importer.instantiate();
    assert_eq!(c.set("y0", 0.01), OK);
    assert_eq!(c.initialize(), OK);
    let vrs = [vr("y"), vr("m_T")];
    let mut values = [f64::NAN; 3];
    let status = unsafe { fmi3GetFloat64(c.0, vrs.as_ptr(), 2, values.as_mut_ptr(), 3) };
    assert_eq!(status, ERROR);
    importer.assert_logged("fmi3GetFloat64: nValues = 3, but the 2 variables are scalars");
    let status = unsafe { fmi3GetFloat64(c.0, vrs.as_ptr(), 2, values.as_mut_ptr(), 2) };
    assert_eq!((status, values[..2].to_vec()), (OK, vec![0.01, 10.3]));
    let inputs = [vr("F_ext"), vr("M_ext")];
    let status = unsafe { fmi3SetFloat64(c.0, inputs.as_ptr(), 2, [1.0; 2].as_ptr(), 1) };
    assert_eq!(status, ERROR);
    importer.assert_logged("fmi3SetFloat64: nValues = 1");
    assert_eq!(c.get("F_ext"), (OK, 0.0), "nothing set by a refused call");
}

#[test]
fn time_is_the_independent_variable() {
    let importer = Importer::new();
    let c = importer.instantiate();
    assert_eq!(c.initialize(), OK);
    assert_eq!(c.step(0.0, 0.125).status, OK);
    let time = variables::TIME_VALUE_REFERENCE;
    let vrs = [time, vr("m_T"), time];
    let mut values = [f64::NAN; 3];
    let status = unsafe { fmi3GetFloat64(c.0, vrs.as_ptr(), 3, values.as_mut_ptr(), 3) };
    assert_eq!((status, values), (OK, [0.125, 10.3, 0.125]));
    let inputs = [vr("F_ext"), time];
    let status = unsafe { fmi3SetFloat64(c.0, inputs.as_ptr(), 2, [2.0, 1.0].as_ptr(), 2) };
    assert_eq!(status, ERROR);
    importer.assert_logged(&format!(
        "time (value reference {time}) is the independent variable and cannot be set"
    ));
    assert_eq!(
        c.get("F_ext"),
        (OK, 2.0),
        "the values before the refused one are set"
    );
    let mut integer = 0;
    assert_eq!(
        unsafe { fmi3GetInt64(c.0, &time, 1, &mut integer, 1) },
        ERROR
    );
    importer.assert_logged("is a Float64 variable");
}

#[test]
fn enumerations_are_int64_and_booleans_c_bool() {
    let importer = Importer::new();
    let c = importer.instantiate();
    let enumerations = [vr("solver"), vr("aero_model")];
    let choice: [i64; 2] = [2, 2];
    let status = unsafe { fmi3SetInt64(c.0, enumerations.as_ptr(), 2, choice.as_ptr(), 2) };
    assert_eq!(status, OK);
    for bad in [3, i64::MAX, i64::MIN] {
        assert_eq!(
            unsafe { fmi3SetInt64(c.0, &vr("solver"), 1, &bad, 1) },
            ERROR
        );
        importer.assert_logged("is not an item of the enumeration Solver");
    }
    let off = false;
    let flag = vr("kinematic_nonlinearity");
    assert_eq!(unsafe { fmi3SetBoolean(c.0, &flag, 1, &off, 1) }, OK);
    assert_eq!(c.initialize(), OK);
    let (mut read, mut on) = ([0i64; 2], true);
    let status = unsafe { fmi3GetInt64(c.0, enumerations.as_ptr(), 2, read.as_mut_ptr(), 2) };
    assert_eq!((status, read), (OK, [2, 2]));
    assert_eq!(unsafe { fmi3GetBoolean(c.0, &flag, 1, &mut on, 1) }, OK);
    assert!(!on);
    // A Real through the Int64 accessor, an enumeration through Float64's.
    let mut x = 0.0;
    assert_eq!(
        unsafe { fmi3GetInt64(c.0, &vr("m_T"), 1, read.as_mut_ptr(), 1) },
        ERROR
    );
    assert_eq!(
        unsafe { fmi3GetFloat64(c.0, &vr("solver"), 1, &mut x, 1) },
        ERROR
    );
    // In FMI 3.0's type names (the accessors'), not FMI 2.0's Real and Integer.
    importer.assert_logged("variable m_T (value reference 15) is of type Float64, not Int64");
    importer.assert_logged("variable solver (value reference 40) is of type Int64 (Enumeration)");
}

#[test]
fn types_without_variables_name_the_value_reference() {
    type Accessor = unsafe fn(fmi3Instance, *const u32, usize) -> fmi3Status;
    // Each exported accessor, with value arrays long enough for one value.
    let accessors: [(&str, Accessor); 22] = [
        ("Float32", |c, v, n| unsafe {
            fmi3GetFloat32(c, v, n, [0.0; 1].as_mut_ptr(), n)
        }),
        ("Float32", |c, v, n| unsafe {
            fmi3SetFloat32(c, v, n, [0.0; 1].as_ptr(), n)
        }),
        ("Int8", |c, v, n| unsafe {
            fmi3GetInt8(c, v, n, [0; 1].as_mut_ptr(), n)
        }),
        ("Int8", |c, v, n| unsafe {
            fmi3SetInt8(c, v, n, [0; 1].as_ptr(), n)
        }),
        ("UInt8", |c, v, n| unsafe {
            fmi3GetUInt8(c, v, n, [0; 1].as_mut_ptr(), n)
        }),
        ("UInt8", |c, v, n| unsafe {
            fmi3SetUInt8(c, v, n, [0; 1].as_ptr(), n)
        }),
        ("Int16", |c, v, n| unsafe {
            fmi3GetInt16(c, v, n, [0; 1].as_mut_ptr(), n)
        }),
        ("Int16", |c, v, n| unsafe {
            fmi3SetInt16(c, v, n, [0; 1].as_ptr(), n)
        }),
        ("UInt16", |c, v, n| unsafe {
            fmi3GetUInt16(c, v, n, [0; 1].as_mut_ptr(), n)
        }),
        ("UInt16", |c, v, n| unsafe {
            fmi3SetUInt16(c, v, n, [0; 1].as_ptr(), n)
        }),
        ("Int32", |c, v, n| unsafe {
            fmi3GetInt32(c, v, n, [0; 1].as_mut_ptr(), n)
        }),
        ("Int32", |c, v, n| unsafe {
            fmi3SetInt32(c, v, n, [0; 1].as_ptr(), n)
        }),
        ("UInt32", |c, v, n| unsafe {
            fmi3GetUInt32(c, v, n, [0; 1].as_mut_ptr(), n)
        }),
        ("UInt32", |c, v, n| unsafe {
            fmi3SetUInt32(c, v, n, [0; 1].as_ptr(), n)
        }),
        ("UInt64", |c, v, n| unsafe {
            fmi3GetUInt64(c, v, n, [0; 1].as_mut_ptr(), n)
        }),
        ("UInt64", |c, v, n| unsafe {
            fmi3SetUInt64(c, v, n, [0; 1].as_ptr(), n)
        }),
        ("String", |c, v, n| unsafe {
            fmi3GetString(c, v, n, [null(); 1].as_mut_ptr(), n)
        }),
        ("String", |c, v, n| unsafe {
            fmi3SetString(c, v, n, [c"".as_ptr()].as_ptr(), n)
        }),
        ("Binary", |c, v, n| unsafe {
            fmi3GetBinary(c, v, n, [0; 1].as_mut_ptr(), [null(); 1].as_mut_ptr(), n)
        }),
        ("Binary", |c, v, n| unsafe {
            fmi3SetBinary(c, v, n, [0; 1].as_ptr(), [null(); 1].as_ptr(), n)
        }),
        ("Clock", |c, v, n| unsafe {
            fmi3GetClock(c, v, n, [false; 1].as_mut_ptr())
        }),
        ("Clock", |c, v, n| unsafe {
            fmi3SetClock(c, v, n, [false; 1].as_ptr())
        }),
    ];
    let importer = Importer::new();
    let c = importer.instantiate();
    assert_eq!(c.enter_initialization(None), OK);
    for (type_name, accessor) in accessors {
        assert_eq!(unsafe { accessor(c.0, &3, 1) }, ERROR, "{type_name}");
        // The wing has String variables (polar_file): for them the message names the type.
        let expected = if type_name == "String" {
            "variable y (value reference 3) is of type Float64, not String".to_owned()
        } else {
            format!("value reference 3 is not a {type_name} variable")
        };
        importer.assert_logged(&expected);
        assert_eq!(unsafe { accessor(c.0, null(), 0) }, OK, "{type_name}, none");
    }
}

#[test]
fn unknown_value_reference_is_an_error_naming_it() {
    let importer = Importer::new();
    let c = importer.instantiate();
    assert_eq!(unsafe { fmi3SetFloat64(c.0, &999, 1, &1.0, 1) }, ERROR);
    importer.assert_logged("fmi3SetFloat64: unknown value reference 999");
}

#[test]
fn what_this_fmu_does_not_offer_is_refused_with_a_reason() {
    let importer = Importer::new();
    let c = importer.instantiate();
    assert_eq!(c.initialize(), OK);
    let (mut flag, mut x, seed, mut n) = (false, 0.0, 1.0, 0usize);
    let flag: *mut bool = &mut flag;
    let refused: [(&str, fmi3Status); 10] = unsafe {
        [
            ("fmi3EnterEventMode", fmi3EnterEventMode(c.0)),
            (
                "fmi3UpdateDiscreteStates",
                fmi3UpdateDiscreteStates(c.0, flag, flag, flag, flag, flag, &mut x),
            ),
            (
                "fmi3EnterConfigurationMode",
                fmi3EnterConfigurationMode(c.0),
            ),
            (
                "fmi3GetIntervalDecimal",
                fmi3GetIntervalDecimal(c.0, &3, 1, &mut x, null_mut()),
            ),
            (
                "fmi3SetShiftDecimal",
                fmi3SetShiftDecimal(c.0, &3, 1, &seed),
            ),
            ("fmi3SetTime", fmi3SetTime(c.0, 1.0)),
            (
                "fmi3GetNumberOfContinuousStates",
                fmi3GetNumberOfContinuousStates(c.0, &mut n),
            ),
            (
                "fmi3GetOutputDerivatives",
                fmi3GetOutputDerivatives(c.0, &3, 1, &1, &mut x, 1),
            ),
            (
                "fmi3GetNumberOfVariableDependencies",
                fmi3GetNumberOfVariableDependencies(c.0, 3, &mut n),
            ),
            (
                "fmi3ActivateModelPartition",
                fmi3ActivateModelPartition(c.0, 0, 0.0),
            ),
        ]
    };
    for (function, status) in refused {
        assert_eq!(status, ERROR, "{function}");
        importer.assert_logged(&format!("{function}: not supported: "));
    }
    // Offered since Model Exchange (tests/model_exchange.rs): y, integrated, does not depend on
    // V_inf at a communication point.
    let mut dy = f64::NAN;
    let status = unsafe { fmi3GetDirectionalDerivative(c.0, &3, 1, &0, 1, &seed, 1, &mut dy, 1) };
    assert_eq!((status, dy), (OK, 0.0));
    assert_steps_from_zero(&c, "refusals leave the instance usable");
}

#[test]
fn null_pointers_do_not_crash() {
    let importer = Importer::new();
    let token = CString::new(variables::token::<WingFmu>()).unwrap();
    let (mut flag, mut x) = (false, 0.0);
    let (b, x): (*mut bool, *mut f64) = (&mut flag, &mut x);
    unsafe {
        assert_eq!(fmi3DoStep(null_mut(), 0.0, 1e-3, true, b, b, b, x), ERROR);
        assert_eq!(fmi3GetFloat64(null_mut(), null(), 0, null_mut(), 0), ERROR);
        assert_eq!(fmi3SetDebugLogging(null_mut(), true, 0, null()), ERROR);
        assert_eq!(fmi3EnterEventMode(null_mut()), ERROR);
        fmi3FreeInstance(null_mut());
        assert!(
            master3::instantiate_plain(c"x".as_ptr(), null(), true, null_mut(), None).is_null()
        );
        // No logMessage callback: silent, but working.
        let quiet = Instance(master3::instantiate_plain(
            c"quiet".as_ptr(),
            token.as_ptr(),
            true,
            null_mut(),
            None,
        ));
        assert!(!quiet.0.is_null());
        assert_eq!(quiet.step(0.0, 1e-3).status, ERROR);
    }
    let c = importer.instantiate();
    assert_eq!(c.initialize(), OK);
    let mut value = 0.0;
    unsafe {
        assert_eq!(fmi3GetFloat64(c.0, null(), 1, &mut value, 1), ERROR);
        assert_eq!(fmi3GetFloat64(c.0, &vr("y"), 1, null_mut(), 1), ERROR);
        assert_eq!(fmi3SetFloat64(c.0, &vr("V_inf"), 1, null(), 1), ERROR);
        assert_eq!(fmi3GetFloat64(c.0, null(), 0, null_mut(), 0), OK);
        assert_eq!(fmi3SetDebugLogging(c.0, true, 2, null()), ERROR);
        let with_null = [c"logEvents".as_ptr(), null()];
        assert_eq!(fmi3SetDebugLogging(c.0, true, 2, with_null.as_ptr()), ERROR);
        let steps = [
            fmi3DoStep(c.0, 0.0, 1e-3, true, null_mut(), b, b, x),
            fmi3DoStep(c.0, 0.0, 1e-3, true, b, b, null_mut(), x),
            fmi3DoStep(c.0, 0.0, 1e-3, true, b, b, b, null_mut()),
        ];
        assert_eq!(steps, [ERROR; 3]);
    }
    importer.assert_logged("fmi3GetFloat64: argument valueReferences is NULL");
    importer.assert_logged("fmi3GetFloat64: argument values is NULL");
    importer.assert_logged("fmi3SetDebugLogging: argument categories is NULL");
    importer.assert_logged("fmi3DoStep: argument eventHandlingNeeded is NULL");
    importer.assert_logged("fmi3DoStep: argument earlyReturn is NULL");
    importer.assert_logged("fmi3DoStep: argument lastSuccessfulTime is NULL");
    assert_steps_from_zero(&c, "the refused steps did not step");
}

#[test]
fn debug_logging_switches_categories() {
    let importer = Importer::new();
    let c = importer.instantiate();
    let count = || importer.log.lock().unwrap().len();
    assert_eq!(unsafe { fmi3SetDebugLogging(c.0, false, 0, null()) }, OK);
    assert_eq!(c.step(0.0, 1e-3).status, ERROR);
    assert_eq!(count(), 0, "everything off silences even errors");
    assert_eq!(c.set_debug_logging(true, &[c"logStatusError"]), OK);
    assert_eq!(c.step(0.0, 1e-3).status, ERROR);
    assert_eq!(c.initialize(), OK);
    assert_eq!(count(), 1, "only the error: {:?}", importer.messages());
    assert_eq!(c.set_debug_logging(true, &[c"logAll"]), OK);
    assert_eq!(unsafe { fmi3Terminate(c.0) }, OK);
    importer.assert_logged("Terminated");
    let log = importer.log.lock().unwrap();
    let (status, category, _) = log.last().unwrap();
    assert_eq!((*status, category.as_str()), (OK, "logEvents"));
    drop(log);
    assert_unknown_category(&importer, &c, c"logNothing");
}

#[test]
fn a_percent_sign_in_a_message_reaches_the_importer_as_it_is() {
    let importer = Importer::new();
    let c = importer.instantiate();
    assert_unknown_category(&importer, &c, c"%s%n");
}

#[test]
fn a_discarded_step_leaves_the_instance_in_step_mode_at_the_last_successful_time() {
    let importer = Importer::new();
    let c = importer.instantiate();
    assert_eq!(c.set("h_internal", 1e-6), OK);
    assert_eq!(c.set("alpha0", 0.01), OK);
    assert_eq!(c.initialize(), OK);
    assert_eq!(c.step(0.0, 0.5), step_result(OK, 0.5));
    // Too many substeps: Discard, the model asks for nothing, shorter steps help.
    let discarded = c.step(0.5, 10.0);
    assert_eq!(discarded, step_result(fmi3Status::fmi3Discard, 0.5));
    importer.assert_logged("more than the 1000000 allowed per step");
    assert_eq!(
        c.step(0.5, 0.25),
        step_result(OK, 0.75),
        "still in Step Mode"
    );
}

#[test]
fn a_diverging_wing_discards_the_step_and_asks_to_terminate() {
    let importer = Importer::new();
    let c = importer.instantiate();
    for (name, value) in [("mu_y", 0.0), ("mu_alpha", 0.0)] {
        assert_eq!(c.set(name, value), OK);
    }
    assert_eq!(c.initialize(), OK);
    let (_, flutter) = c.get("V_flutter");
    assert_eq!(c.set("V_inf", 3.0 * flutter), OK);
    let h = 0.01;
    let (k, last) = (0..100_000)
        .map(|k| (k, c.step(f64::from(k) * h, h)))
        .find(|(_, step)| step.status != OK)
        .expect("linear springs past flutter diverge");
    let reached = f64::from(k) * h;
    assert_eq!(last.status, fmi3Status::fmi3Discard);
    assert!(last.terminate_simulation, "retrying cannot help");
    assert!(!last.event_handling_needed && !last.early_return);
    assert!((last.last_successful_time - reached).abs() < 1e-9);
    importer.assert_logged("discarded");
    for name in ["y", "alpha", "lift", "moment"] {
        let (status, value) = c.get(name);
        assert_eq!(status, OK);
        assert!(value.is_finite(), "{name} = {value}");
    }
    assert_eq!(unsafe { fmi3Terminate(c.0) }, OK);
}

/// One step from t = 0 is accepted: `why` what came before left the instance as it was.
#[track_caller]
fn assert_steps_from_zero(c: &Instance, why: &str) {
    assert_eq!(c.step(0.0, 1e-3).status, OK, "{why}");
}

/// fmi3SetDebugLogging with `category`, none of the FMU's, is refused, and the message names
/// it as it was given.
#[track_caller]
fn assert_unknown_category(importer: &Importer, c: &Instance, category: &CStr) {
    assert_eq!(c.set_debug_logging(true, &[category]), ERROR);
    let name = category.to_str().unwrap();
    importer.assert_logged(&format!("unknown log category {name:?}"));
}
