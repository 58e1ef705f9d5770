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
use fmi_tandem::fmi2::{
    fmi2Component, fmi2EventInfo, fmi2Status, FMI2_CO_SIMULATION, FMI2_MODEL_EXCHANGE,
};
use fmi_tandem::fmi3::{fmi3Instance, fmi3Status};
use fmi_tandem::variables;
use master2::Master;

use master3::Importer;
use std::ffi::CStr;
use std::ptr::null_mut;

/// The event indicators: friction of plunge and pitch, the flap's two stops, the stall notice's
/// two, the two corners of each spring's freeplay, the preload corner of each and the two corners
/// of a free flap's hinge freeplay.
const INDICATORS: usize = 14;

const OK: fmi2Status = fmi2Status::fmi2OK;
const ERROR: fmi2Status = fmi2Status::fmi2Error;

fn vr(name: &str) -> u32 {
    variables::value_reference::<WingFmu>(name).unwrap()
}

/// An FMI 2.0 Model Exchange instance of the Fig. 8 wing at 15 m/s, initialized and in
/// Continuous-Time Mode.
fn fmi2_instance(master: &Master) -> fmi2Component {
    unsafe {
        let c = master.instantiate_as(c"me", FMI2_MODEL_EXCHANGE, true);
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

/// An FMI 3.0 Model Exchange instance `name` of the default wing at `airspeed`, initialized,
/// through its first event iteration (whose flags it returns, all set true before the call so
/// that each must have been written) and in Continuous-Time Mode.
unsafe fn fmi3_instance(
    importer: &Importer,
    name: &CStr,
    airspeed: f64,
) -> (fmi3Instance, [bool; 5]) {
    let c = importer.instantiate_model_exchange(name);
    assert!(!c.is_null());
    let ok = fmi3Status::fmi3OK;
    assert_eq!(fmi3SetFloat64(c, &vr("V_inf"), 1, &airspeed, 1), ok);
    assert_eq!(
        fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
        ok
    );
    assert_eq!(fmi3ExitInitializationMode(c), ok);
    let mut flags = [true; 5];
    let mut next = 1.0;
    let [a, b, d, e, f] = &mut flags;
    assert_eq!(fmi3UpdateDiscreteStates(c, a, b, d, e, f, &mut next), ok);
    assert_eq!(fmi3EnterContinuousTimeMode(c), ok);
    (c, flags)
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
    let x = [
        0.004, -0.1, -0.05, -1.3, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    ];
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
    let mut z = [0.0; INDICATORS];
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
        let mut x = [
            0.0, -0.1, -0.05, -0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        ];
        assert_eq!(fmi2SetContinuousStates(c, x.as_ptr(), STATE_COUNT), OK);
        assert_eq!(fmi2GetEventIndicators(c, z.as_mut_ptr(), INDICATORS), OK);
        assert_eq!(z[1], 0.5);
        // The integrator finds the rate crossing zero: the indicator is negative.
        x[3] = 1e-13;
        assert_eq!(fmi2SetContinuousStates(c, x.as_ptr(), STATE_COUNT), OK);
        assert_eq!(fmi2GetEventIndicators(c, z.as_mut_ptr(), INDICATORS), OK);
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
        assert_eq!(fmi2GetEventIndicators(c, z.as_mut_ptr(), INDICATORS), OK);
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
    let mut z = [0.0; INDICATORS];
    unsafe {
        // No wind, nearly centred, at rest: stuck; the indicator is the unused holding margin.
        assert_eq!(fmi2EnterEventMode(c), OK);
        assert_eq!(fmi2SetReal(c, &vr("V_inf"), 1, &0.0), OK);
        assert_eq!(fmi2EnterContinuousTimeMode(c), OK);
        let x = [0.0, 1e-4, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        assert_eq!(fmi2SetContinuousStates(c, x.as_ptr(), STATE_COUNT), OK);
        assert_eq!(fmi2EnterEventMode(c), OK);
        let mut info = event_info();
        assert_eq!(fmi2NewDiscreteStates(c, &mut info), OK);
        assert_eq!(fmi2EnterContinuousTimeMode(c), OK);
        assert_eq!(fmi2GetEventIndicators(c, z.as_mut_ptr(), INDICATORS), OK);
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
        // Finite but past the bound where co-simulation calls a motion diverged.
        x[2] = 0.0;
        x[1] = -2e30;
        assert_eq!(fmi2SetContinuousStates(c, x.as_ptr(), STATE_COUNT), ERROR);
        assert!(master.logged("x[1] = -2000000000000000000000000000000 is beyond 1e30"));
        x[1] = 0.0;
        assert_eq!(fmi2GetContinuousStates(c, x.as_mut_ptr(), 3), ERROR);
        assert!(master.logged("nx = 3, but this FMU has 12"));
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
    let x = [0.002, 0.1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    let mut s = null_mut();
    let mut back = [0.0; STATE_COUNT];
    let mut dx = [0.0; STATE_COUNT];
    let mut dx_back = [0.0; STATE_COUNT];
    unsafe {
        assert_eq!(fmi2SetContinuousStates(c, x.as_ptr(), STATE_COUNT), OK);
        assert_eq!(fmi2GetDerivatives(c, dx.as_mut_ptr(), STATE_COUNT), OK);
        assert_eq!(fmi2GetFMUstate(c, &mut s), OK);
        let other = [0.0, -0.2, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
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
    unsafe {
        let (c, flags) = fmi3_instance(&importer, c"me", 12.0);
        // Released from rest, both degrees of freedom break loose: no state changes.
        assert_eq!(flags, [false; 5]);
        let (mut nx, mut nz) = (0, 0);
        assert_eq!(
            fmi3GetNumberOfContinuousStates(c, &mut nx),
            fmi3Status::fmi3OK
        );
        assert_eq!(
            fmi3GetNumberOfEventIndicators(c, &mut nz),
            fmi3Status::fmi3OK
        );
        assert_eq!((nx, nz), (12, INDICATORS));
        let x = [
            0.01, 0.05, -0.1, -0.3, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        ];
        assert_eq!(
            fmi3SetContinuousStates(c, x.as_ptr(), 12),
            fmi3Status::fmi3OK
        );
        let mut dx = [0.0; 12];
        assert_eq!(
            fmi3GetContinuousStateDerivatives(c, dx.as_mut_ptr(), 12),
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

/// A strict Model Exchange master (it stops at the first status other than OK): classical RK4
/// on the derivatives with the step h, the event indicators checked after every step and an
/// event iteration where one changed sign (no root location: the event lands within h). It
/// returns the pitch amplitude of the last second, the friction events and the log.
fn strict_model_exchange_run(zeta: f64, h: f64, stop: f64) -> (f64, f64, Vec<String>) {
    let master = Master::new();
    let ok = |status: fmi2Status, what: &str| assert_eq!(status, OK, "{what}");
    let mut info = event_info();
    let (mut x, mut z, mut z_before) = ([0.0; STATE_COUNT], [0.0; INDICATORS], [0.0; INDICATORS]);
    let mut late = 0.0_f64;
    let mut events = 0.0;
    unsafe {
        let c = master.instantiate_as(c"strict", FMI2_MODEL_EXCHANGE, true);
        for (name, value) in [("xi", 0.09), ("zeta", zeta), ("V_inf", 15.0)] {
            ok(fmi2SetReal(c, &vr(name), 1, &value), name);
        }
        ok(fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, stop), "setup");
        ok(fmi2EnterInitializationMode(c), "enter initialization");
        ok(fmi2ExitInitializationMode(c), "exit initialization");
        ok(fmi2NewDiscreteStates(c, &mut info), "first event iteration");
        ok(fmi2EnterContinuousTimeMode(c), "continuous time");
        ok(
            fmi2GetContinuousStates(c, x.as_mut_ptr(), STATE_COUNT),
            "states",
        );
        ok(
            fmi2GetEventIndicators(c, z_before.as_mut_ptr(), INDICATORS),
            "indicators",
        );
        let steps = (stop / h).round() as usize;
        let derivative = |x: &[f64; STATE_COUNT], t: f64| {
            let mut dx = [0.0; STATE_COUNT];
            ok(fmi2SetTime(c, t), "time");
            ok(
                fmi2SetContinuousStates(c, x.as_ptr(), STATE_COUNT),
                "set states",
            );
            ok(
                fmi2GetDerivatives(c, dx.as_mut_ptr(), STATE_COUNT),
                "derivatives",
            );
            dx
        };
        for k in 0..steps {
            let t = k as f64 * h;
            let add = |a: &[f64; STATE_COUNT], d: &[f64; STATE_COUNT], f: f64| {
                std::array::from_fn(|i| a[i] + f * d[i])
            };
            let k1 = derivative(&x, t);
            let k2 = derivative(&add(&x, &k1, 0.5 * h), t + 0.5 * h);
            let k3 = derivative(&add(&x, &k2, 0.5 * h), t + 0.5 * h);
            let k4 = derivative(&add(&x, &k3, h), t + h);
            x = std::array::from_fn(|i| x[i] + h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]));
            ok(fmi2SetTime(c, t + h), "time");
            ok(
                fmi2SetContinuousStates(c, x.as_ptr(), STATE_COUNT),
                "set states",
            );
            let (mut enter, mut terminate) = (1, 1);
            ok(
                fmi2CompletedIntegratorStep(c, 1, &mut enter, &mut terminate),
                "completed step",
            );
            assert_eq!((enter, terminate), (0, 0));
            ok(
                fmi2GetEventIndicators(c, z.as_mut_ptr(), INDICATORS),
                "indicators",
            );
            if z.iter()
                .zip(&z_before)
                .any(|(a, b)| (*a > 0.0) != (*b > 0.0))
            {
                ok(fmi2EnterEventMode(c), "event mode");
                ok(fmi2NewDiscreteStates(c, &mut info), "event iteration");
                assert_eq!(info.terminateSimulation, 0);
                ok(fmi2EnterContinuousTimeMode(c), "continuous time");
                ok(
                    fmi2GetContinuousStates(c, x.as_mut_ptr(), STATE_COUNT),
                    "states",
                );
                ok(
                    fmi2GetEventIndicators(c, z.as_mut_ptr(), INDICATORS),
                    "indicators",
                );
            }
            z_before = z;
            if t + h > stop - 1.0 {
                late = late.max(x[1].abs());
            }
        }
        ok(
            fmi2GetReal(c, &vr("friction_stops"), 1, &mut events),
            "counts",
        );
        ok(fmi2Terminate(c), "terminate");
        fmi2FreeInstance(c);
    }
    (late, events, master.messages())
}

#[test]
fn a_strict_model_exchange_master_runs_figs_7_and_8_to_the_end() {
    for (zeta, label) in [(1.33, "Fig. 7"), (50.0, "Fig. 8")] {
        let (amplitude, stops, messages) = strict_model_exchange_run(zeta, 1e-4, 10.0);
        // The co-simulation of the same case, through the library.
        let params = Params {
            plunge_hardening: 0.09,
            pitch_hardening: zeta,
            ..Params::default()
        };
        let mut wing = Wing::new(params).unwrap();
        let mut reference = 0.0_f64;
        for k in 0..10_000 {
            wing.advance(1e-3, Inputs::with_airspeed(15.0)).unwrap();
            if k >= 9_000 {
                reference = reference.max(wing.state().pitch().abs());
            }
        }
        let cs_stops = wing.friction_events().stops as f64;
        let stall = messages
            .iter()
            .filter(|m| m.contains("exceeds alpha_stall"))
            .count();
        assert_eq!(
            stall, 1,
            "{label}: the stall notice is told once: {messages:?}"
        );
        assert!(
            (amplitude / reference - 1.0).abs() < 2e-3,
            "{label}: {amplitude} against {reference}"
        );
        // Events land within a step of 0.1 ms rather than at their root, so a count may
        // differ by the odd one.
        assert!(
            (stops - cs_stops).abs() <= 2.0,
            "{label}: {stops} against {cs_stops}"
        );
    }
}

/// The state derivatives and the computed outputs of a Model Exchange instance, read through
/// the C API.
fn evaluate(c: fmi2Component, unknown_outputs: &[u32]) -> Vec<f64> {
    let mut dx = [0.0; STATE_COUNT];
    let mut outputs = vec![0.0; unknown_outputs.len()];
    unsafe {
        assert_eq!(fmi2GetDerivatives(c, dx.as_mut_ptr(), STATE_COUNT), OK);
        let n = unknown_outputs.len();
        assert_eq!(
            fmi2GetReal(c, unknown_outputs.as_ptr(), n, outputs.as_mut_ptr()),
            OK
        );
    }
    dx.iter().copied().chain(outputs).collect()
}

#[test]
fn directional_derivatives_are_the_difference_quotients_limit() {
    let master = Master::new();
    let c = fmi2_instance(&master);
    // The continuous states in the order of the state vector, as the table declares them.
    let states: Vec<u32> = variables::continuous_states::<WingFmu>()
        .iter()
        .map(|&(x, _)| x as u32)
        .collect();
    assert_eq!(states.len(), STATE_COUNT);
    let inputs: Vec<u32> = ["V_inf", "F_ext", "M_ext", "beta_cmd", "w_gust"]
        .iter()
        .map(|n| vr(n))
        .collect();
    let derivatives: Vec<u32> = states
        .iter()
        .map(|&s| {
            let name = variables::variable::<WingFmu>(s).unwrap().name;
            vr(&format!("der({name})"))
        })
        .collect();
    let outputs: Vec<u32> = ["y_ddot", "alpha_ddot", "lift", "moment", "hinge_moment"]
        .iter()
        .map(|n| vr(n))
        .collect();
    let unknowns: Vec<u32> = derivatives.iter().chain(&outputs).copied().collect();
    // A moving state in the modes initialization left (both sliding back), the flap deflected
    // and moving inside its limits, a gust.
    let x = [
        0.004, -0.08, -0.05, -0.7, 0.0, 0.0, 0.05, 0.3, 0.0, 0.0, 0.0, 0.0,
    ];
    let mut worst = 0.0_f64;
    unsafe {
        assert_eq!(fmi2SetContinuousStates(c, x.as_ptr(), STATE_COUNT), OK);
        for (name, value) in [("beta_cmd", 0.06), ("w_gust", 0.2), ("M_ext", 0.01)] {
            assert_eq!(fmi2SetReal(c, &vr(name), 1, &value), OK);
        }
        for (k, &known) in states.iter().chain(&inputs).enumerate() {
            let mut exact = vec![0.0; unknowns.len()];
            let status = fmi2GetDirectionalDerivative(
                c,
                unknowns.as_ptr(),
                unknowns.len(),
                &known,
                1,
                &1.0,
                exact.as_mut_ptr(),
            );
            assert_eq!(status, OK);
            // Central differences through the same C API.
            let h = 1e-6;
            let shifted = |delta: f64| {
                if k < STATE_COUNT {
                    let mut moved = x;
                    moved[k] += delta;
                    assert_eq!(fmi2SetContinuousStates(c, moved.as_ptr(), STATE_COUNT), OK);
                } else {
                    let mut value = 0.0;
                    assert_eq!(fmi2GetReal(c, &known, 1, &mut value), OK);
                    assert_eq!(fmi2SetReal(c, &known, 1, &(value + delta)), OK);
                }
                let values = evaluate(c, &outputs);
                if k < STATE_COUNT {
                    assert_eq!(fmi2SetContinuousStates(c, x.as_ptr(), STATE_COUNT), OK);
                } else {
                    let mut value = 0.0;
                    assert_eq!(fmi2GetReal(c, &known, 1, &mut value), OK);
                    assert_eq!(fmi2SetReal(c, &known, 1, &(value - delta)), OK);
                }
                values
            };
            let (up, down) = (shifted(h), shifted(-h));
            let difference: Vec<f64> = up
                .iter()
                .zip(&down)
                .map(|(u, d)| (u - d) / (2.0 * h))
                .collect();
            let scale = difference
                .iter()
                .chain(&exact)
                .fold(1e-9_f64, |m, v| m.max(v.abs()));
            for (e, d) in exact.iter().zip(&difference) {
                worst = worst.max((e - d).abs() / scale);
            }
        }
        fmi2FreeInstance(c);
    }
    println!(
        "largest difference of a directional derivative from its difference quotient: {worst:.1e}"
    );
    assert!(worst < 1e-6, "{worst}");
}

#[test]
fn the_adjoint_is_the_transposed_directional_derivative_and_co_simulation_has_input_columns() {
    let importer = Importer::new();
    let (knowns, unknowns) = (
        [vr("V_inf"), vr("alpha"), vr("M_ext")],
        [vr("der(alpha_dot)"), vr("lift")],
    );
    unsafe {
        // Released from rest, the wing breaks loose at the first event iteration (before it
        // friction holds it, and its accelerations do not depend on anything).
        let (c, _) = fmi3_instance(&importer, c"adjoint", 11.0);
        // The full 2 x 3 Jacobian, a column at a time, then J^T w for a seed w.
        let mut jacobian = [[0.0; 3]; 2];
        for (k, known) in knowns.iter().enumerate() {
            let mut column = [0.0; 2];
            let status = fmi3GetDirectionalDerivative(
                c,
                unknowns.as_ptr(),
                2,
                known,
                1,
                &1.0,
                1,
                column.as_mut_ptr(),
                2,
            );
            assert_eq!(status, fmi3Status::fmi3OK);
            jacobian[0][k] = column[0];
            jacobian[1][k] = column[1];
        }
        let w = [0.7, -1.3];
        let mut adjoint = [0.0; 3];
        let status = fmi3GetAdjointDerivative(
            c,
            unknowns.as_ptr(),
            2,
            knowns.as_ptr(),
            3,
            w.as_ptr(),
            2,
            adjoint.as_mut_ptr(),
            3,
        );
        assert_eq!(status, fmi3Status::fmi3OK);
        for k in 0..3 {
            let expected = w[0] * jacobian[0][k] + w[1] * jacobian[1][k];
            assert!(
                (adjoint[k] - expected).abs() <= 1e-12 * expected.abs().max(1.0),
                "{k}"
            );
        }
        assert!(jacobian.iter().flatten().all(|j| *j != 0.0), "{jacobian:?}");
        fmi3FreeInstance(c);
    }
    // Co-simulation: the outputs with respect to the inputs, and a state is no known there.
    let master = Master::new();
    unsafe {
        let c = master.instantiate_as(c"cs", FMI2_CO_SIMULATION, true);
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        assert_eq!(fmi2ExitInitializationMode(c), OK);
        assert_eq!(fmi2DoStep(c, 0.0, 0.01, 1), OK);
        let mut d = 0.0;
        let status =
            fmi2GetDirectionalDerivative(c, &vr("alpha_ddot"), 1, &vr("M_ext"), 1, &1.0, &mut d);
        assert_eq!(status, OK);
        // A moment on the pitch alone accelerates it by the inverse mass matrix's entry: > 0.
        assert!(d > 0.0, "{d}");
        let status =
            fmi2GetDirectionalDerivative(c, &vr("alpha_ddot"), 1, &vr("alpha"), 1, &1.0, &mut d);
        assert_eq!(status, ERROR);
        assert!(master.logged("known alpha (value reference 4) is not an input (in co-simulation)"));
        fmi2FreeInstance(c);
    }
}
