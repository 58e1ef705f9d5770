//! Model Exchange through the C API of both versions (the rlib, as the packaged binary): the
//! life cycle (Initialization Mode, Event Mode, Continuous-Time Mode), the continuous states
//! and their derivatives against the library's equations, the event indicators and a
//! stick-slip event, the refusals, and FMU state. fmpy's CVODE runs against co-simulation are
//! in tests/python/test_model_exchange.py.

mod master2;
mod master3;

use aeroelastic_wing::model::friction::contacts_from_velocity;
use aeroelastic_wing::model::{Model, STATE_COUNT};
use aeroelastic_wing::{Inputs, Params, State, Wing};
use aeroelastic_wing_fmu::fmi2_exports::*;
use aeroelastic_wing_fmu::fmi3_exports::*;
use aeroelastic_wing_fmu::WingFmu;
use fmi_tandem::fmi2::{fmi2Component, fmi2EventInfo, fmi2Status};
use fmi_tandem::fmi3::fmi3Status;
use fmi_tandem::variables;
use master2::Master;
use master3::Importer;
use std::ffi::CString;
use std::ptr::{null, null_mut};

const OK: fmi2Status = fmi2Status::fmi2OK;
const ERROR: fmi2Status = fmi2Status::fmi2Error;

fn vr(name: &str) -> u32 {
    variables::value_reference::<WingFmu>(name).unwrap()
}

/// An FMI 2.0 Model Exchange instance of the Fig. 8 wing at 15 m/s, initialized and in
/// Continuous-Time Mode.
fn fmi2_instance(master: &Master) -> fmi2Component {
    let guid = CString::new(variables::token::<WingFmu>()).unwrap();
    unsafe {
        let c = fmi2Instantiate(
            c"me".as_ptr(),
            0,
            guid.as_ptr(),
            null(),
            &master.functions,
            0,
            1,
        );
        assert!(!c.is_null());
        for (name, value) in [
            ("xi", 0.09),
            ("zeta", 50.0),
            ("mu_alpha", 0.05),
            ("V_inf", 15.0),
        ] {
            assert_eq!(fmi2SetReal(c, &vr(name), 1, &value), OK);
        }
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        assert_eq!(fmi2ExitInitializationMode(c), OK);
        let mut info = event_info();
        assert_eq!(fmi2NewDiscreteStates(c, &mut info), OK);
        assert_eq!(info.newDiscreteStatesNeeded, 0);
        assert_eq!(fmi2EnterContinuousTimeMode(c), OK);
        c
    }
}

fn event_info() -> fmi2EventInfo {
    fmi2EventInfo {
        newDiscreteStatesNeeded: 1,
        terminateSimulation: 1,
        nominalsOfContinuousStatesChanged: 1,
        valuesOfContinuousStatesChanged: 1,
        nextEventTimeDefined: 1,
        nextEventTime: 1.0,
    }
}

fn fig8_params() -> Params {
    Params {
        plunge_hardening: 0.09,
        pitch_hardening: 50.0,
        pitch_friction: 0.05,
        ..Params::default()
    }
}

#[test]
fn the_derivatives_are_the_librarys_equations_at_any_state() {
    let master = Master::new();
    let c = fmi2_instance(&master);
    let model = Model::new(&fig8_params());
    let inputs = Inputs::with_airspeed(15.0);
    // Both degrees of freedom slide the way the released wing (y0 down, alpha0 nose-up) set
    // off, back towards the middle: the contact modes stay what initialization made them.
    let x = [0.004, -0.1, -0.05, -1.3, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    let mut dx = [0.0; STATE_COUNT];
    let mut back = [0.0; STATE_COUNT];
    unsafe {
        assert_eq!(fmi2SetTime(c, 0.25), OK);
        assert_eq!(fmi2SetContinuousStates(c, x.as_ptr(), STATE_COUNT), OK);
        assert_eq!(
            fmi2GetContinuousStates(c, back.as_mut_ptr(), STATE_COUNT),
            OK
        );
        assert_eq!(fmi2GetDerivatives(c, dx.as_mut_ptr(), STATE_COUNT), OK);
    }
    assert_eq!(back, x);
    let state = State::from_array(x);
    let expected = model
        .derivative(&state, &inputs, &contacts_from_velocity(&state.velocity))
        .to_array();
    assert_eq!(dx, expected);
    // The der() variables say the same.
    let names = [
        "der(y)",
        "der(alpha)",
        "der(y_dot)",
        "der(alpha_dot)",
        "der(beta_dot)",
    ];
    for (name, k) in names.iter().zip([0, 1, 2, 3, 7]) {
        let mut value = f64::NAN;
        assert_eq!(unsafe { fmi2GetReal(c, &vr(name), 1, &mut value) }, OK);
        assert_eq!(value, expected[k], "{name}");
    }
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn a_pitch_rate_through_zero_is_a_stop_and_the_wing_slips_back() {
    let master = Master::new();
    let c = fmi2_instance(&master);
    let mut z = [0.0; 6];
    let stops = |c| {
        let mut n = f64::NAN;
        assert_eq!(
            unsafe { fmi2GetReal(c, &vr("friction_stops"), 1, &mut n) },
            OK
        );
        n
    };
    unsafe {
        // Sliding nose-down (as the released wing set off), nose-down of the middle: the pitch
        // indicator is the pitch rate along the slide.
        let mut x = [0.0, -0.1, -0.05, -0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        assert_eq!(fmi2SetContinuousStates(c, x.as_ptr(), STATE_COUNT), OK);
        assert_eq!(fmi2GetEventIndicators(c, z.as_mut_ptr(), 6), OK);
        assert_eq!(z[1], 0.5);
        // The integrator finds the rate crossing zero: the indicator is negative.
        x[3] = 1e-13;
        assert_eq!(fmi2SetContinuousStates(c, x.as_ptr(), STATE_COUNT), OK);
        assert_eq!(fmi2GetEventIndicators(c, z.as_mut_ptr(), 6), OK);
        assert!(z[1] < 0.0);
        let before = stops(c);
        assert_eq!(fmi2EnterEventMode(c), OK);
        let mut info = event_info();
        assert_eq!(fmi2NewDiscreteStates(c, &mut info), OK);
        assert_eq!(info.valuesOfContinuousStatesChanged, 1);
        assert_eq!(
            (info.newDiscreteStatesNeeded, info.terminateSimulation),
            (0, 0)
        );
        assert_eq!(stops(c), before + 1.0);
        // The rate is exactly zero, and the spring pulls harder than friction holds at -0.1
        // rad: the wing slips back nose-up, its indicator starting from zero on the safe side.
        let mut after = [f64::NAN; STATE_COUNT];
        assert_eq!(
            fmi2GetContinuousStates(c, after.as_mut_ptr(), STATE_COUNT),
            OK
        );
        assert_eq!(after[3], 0.0);
        assert_eq!(fmi2EnterContinuousTimeMode(c), OK);
        assert_eq!(fmi2GetEventIndicators(c, z.as_mut_ptr(), 6), OK);
        assert_eq!(z[1], 0.0);
        let mut dx = [0.0; STATE_COUNT];
        assert_eq!(fmi2GetDerivatives(c, dx.as_mut_ptr(), STATE_COUNT), OK);
        assert!(dx[3] > 0.0, "slips back nose-up: {}", dx[3]);
        // A second event at the same point changes nothing: no crossing is handled twice.
        assert_eq!(fmi2EnterEventMode(c), OK);
        assert_eq!(fmi2NewDiscreteStates(c, &mut info), OK);
        assert_eq!(info.valuesOfContinuousStatesChanged, 0);
        assert_eq!(stops(c), before + 1.0);
        fmi2FreeInstance(c);
    }
}

#[test]
fn friction_holds_a_wing_whose_load_is_within_the_limit() {
    let master = Master::new();
    let c = fmi2_instance(&master);
    let mut z = [0.0; 6];
    unsafe {
        // No wind, nearly centred, at rest: stuck; the indicator is the unused holding margin.
        assert_eq!(fmi2EnterEventMode(c), OK);
        assert_eq!(fmi2SetReal(c, &vr("V_inf"), 1, &0.0), OK);
        assert_eq!(fmi2EnterContinuousTimeMode(c), OK);
        let x = [0.0, 1e-4, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        assert_eq!(fmi2SetContinuousStates(c, x.as_ptr(), STATE_COUNT), OK);
        assert_eq!(fmi2EnterEventMode(c), OK);
        let mut info = event_info();
        assert_eq!(fmi2NewDiscreteStates(c, &mut info), OK);
        assert_eq!(fmi2EnterContinuousTimeMode(c), OK);
        assert_eq!(fmi2GetEventIndicators(c, z.as_mut_ptr(), 6), OK);
        let params = fig8_params();
        let limit = params.pitch_friction_moment();
        let spring = params.pitch_stiffness * 1e-4 * (1.0 + 50.0 * 1e-8);
        assert!(z[1] > 0.0 && z[1] < limit);
        // Its holding moment is the spring's less the inertial coupling's share: within 2 %.
        assert!(
            ((limit - z[1]) / spring - 1.0).abs() < 0.02,
            "{} {}",
            limit - z[1],
            spring
        );
        let mut dx = [f64::NAN; STATE_COUNT];
        assert_eq!(fmi2GetDerivatives(c, dx.as_mut_ptr(), STATE_COUNT), OK);
        assert_eq!((dx[1], dx[3]), (0.0, 0.0));
        fmi2FreeInstance(c);
    }
}

#[test]
fn model_exchange_refuses_what_it_must() {
    let master = Master::new();
    let c = fmi2_instance(&master);
    let mut x = [0.0; STATE_COUNT];
    unsafe {
        assert_eq!(fmi2DoStep(c, 0.0, 0.01, 1), ERROR);
        assert!(master
            .logged("fmi2DoStep: not supported: the instance was instantiated for Model Exchange"));
        x[2] = f64::NAN;
        assert_eq!(fmi2SetContinuousStates(c, x.as_ptr(), STATE_COUNT), ERROR);
        assert!(master.logged("x[2] (y_dot) = NaN is not a finite number"));
        assert_eq!(fmi2GetContinuousStates(c, x.as_mut_ptr(), 3), ERROR);
        assert!(master.logged("nx = 3, but this FMU has 10"));
        assert_eq!(fmi2GetDerivatives(c, null_mut(), STATE_COUNT), ERROR);
        assert_eq!(fmi2SetTime(c, f64::INFINITY), ERROR);
        // NewDiscreteStates only in Event Mode.
        let mut info = event_info();
        assert_eq!(fmi2NewDiscreteStates(c, &mut info), ERROR);
        assert!(master.logged("Illegal call sequence (fmi2NewDiscreteStates is not allowed in state ContinuousTimeMode)"));
        assert_eq!(fmi2Terminate(c), OK);
        assert_eq!(fmi2SetContinuousStates(c, x.as_ptr(), STATE_COUNT), ERROR);
        fmi2FreeInstance(c);
    }
}

#[test]
fn an_fmu_state_saved_in_continuous_time_mode_restores_the_states_and_modes() {
    let master = Master::new();
    let c = fmi2_instance(&master);
    let x = [0.002, 0.1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    let mut s = null_mut();
    let mut back = [0.0; STATE_COUNT];
    let mut dx = [0.0; STATE_COUNT];
    let mut dx_back = [0.0; STATE_COUNT];
    unsafe {
        assert_eq!(fmi2SetContinuousStates(c, x.as_ptr(), STATE_COUNT), OK);
        assert_eq!(fmi2GetDerivatives(c, dx.as_mut_ptr(), STATE_COUNT), OK);
        assert_eq!(fmi2GetFMUstate(c, &mut s), OK);
        let other = [0.0, -0.2, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        assert_eq!(fmi2SetContinuousStates(c, other.as_ptr(), STATE_COUNT), OK);
        assert_eq!(fmi2SetFMUstate(c, s), OK);
        assert_eq!(
            fmi2GetContinuousStates(c, back.as_mut_ptr(), STATE_COUNT),
            OK
        );
        assert_eq!(fmi2GetDerivatives(c, dx_back.as_mut_ptr(), STATE_COUNT), OK);
        assert_eq!(back, x);
        assert_eq!(dx_back, dx);
        // Still in Continuous-Time Mode.
        assert_eq!(fmi2SetContinuousStates(c, x.as_ptr(), STATE_COUNT), OK);
        assert_eq!(fmi2FreeFMUstate(c, &mut s), OK);
        fmi2FreeInstance(c);
    }
}

#[test]
fn fmi3_model_exchange_runs_the_same_equations() {
    let importer = Importer::new();
    let token = CString::new(variables::token::<WingFmu>()).unwrap();
    unsafe {
        let c = fmi3InstantiateModelExchange(
            c"me".as_ptr(),
            token.as_ptr(),
            null(),
            false,
            true,
            importer.env(),
            Some(master3::log_message),
        );
        assert!(!c.is_null());
        let (mut nx, mut nz) = (0, 0);
        assert_eq!(
            fmi3GetNumberOfContinuousStates(c, &mut nx),
            fmi3Status::fmi3OK
        );
        assert_eq!(
            fmi3GetNumberOfEventIndicators(c, &mut nz),
            fmi3Status::fmi3OK
        );
        assert_eq!((nx, nz), (10, 6));
        assert_eq!(
            fmi3SetFloat64(c, &vr("V_inf"), 1, &12.0, 1),
            fmi3Status::fmi3OK
        );
        assert_eq!(
            fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
            fmi3Status::fmi3OK
        );
        assert_eq!(fmi3ExitInitializationMode(c), fmi3Status::fmi3OK);
        let mut flags = [true; 5];
        let mut next = 1.0;
        let [a, b, d, e, f] = &mut flags;
        assert_eq!(
            fmi3UpdateDiscreteStates(c, a, b, d, e, f, &mut next),
            fmi3Status::fmi3OK
        );
        // Released from rest, both degrees of freedom break loose: no state changes.
        assert_eq!(flags, [false; 5]);
        assert_eq!(fmi3EnterContinuousTimeMode(c), fmi3Status::fmi3OK);
        let x = [0.01, 0.05, -0.1, -0.3, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        assert_eq!(
            fmi3SetContinuousStates(c, x.as_ptr(), 10),
            fmi3Status::fmi3OK
        );
        let mut dx = [0.0; 10];
        assert_eq!(
            fmi3GetContinuousStateDerivatives(c, dx.as_mut_ptr(), 10),
            fmi3Status::fmi3OK
        );
        let state = State::from_array(x);
        // The modes the released wing set off in, as the library settles them.
        let inputs = Inputs::with_airspeed(12.0);
        let contacts = Wing::new(Params::default())
            .unwrap()
            .settled_contacts(&inputs);
        assert!(contacts.iter().all(|c| !c.is_stuck()), "{contacts:?}");
        let expected = Model::new(&Params::default())
            .derivative(&state, &inputs, &contacts)
            .to_array();
        assert_eq!(dx, expected);
        assert_eq!(
            fmi3DoStep(c, 0.0, 0.01, true, &mut false, &mut false, &mut false, &mut 0.0),
            fmi3Status::fmi3Error
        );
        fmi3FreeInstance(c);
    }
}
