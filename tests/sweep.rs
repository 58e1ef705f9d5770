//! Parallel sweeps: the same results as a serial sweep, and outcomes that agree with what the
//! linear analysis, the friction model and long integrations say about each case.

mod common;

use aeroelastic_wing::sweep::{self, Axis, Case, Grid, Outcome, RunConfig};
use aeroelastic_wing::{analysis, Inputs, Params, Wing};
use std::sync::atomic::{AtomicUsize, Ordering};

fn case(params: Params, airspeed: f64) -> Case {
    Case {
        params,
        inputs: Inputs::with_airspeed(airspeed),
    }
}

/// A small Fig. 11 grid (xi = 0.09, zeta = 500) with short runs.
fn small_map() -> (Grid, RunConfig) {
    let base = case(
        Params {
            plunge_hardening: 0.09,
            pitch_hardening: 500.0,
            ..Params::default()
        },
        0.0,
    );
    let grid = Grid::new(base)
        .axis(Axis::airspeed(sweep::linspace(10.0, 16.0, 6)))
        .axis(Axis::initial_pitch(
            sweep::linspace(2.0, 17.0, 4)
                .into_iter()
                .map(f64::to_radians)
                .collect(),
        ));
    let config = RunConfig {
        duration: 12.0,
        interval: 0.01,
        ..RunConfig::default()
    };
    (grid, config)
}

#[test]
fn parallel_sweep_equals_the_serial_one_bit_for_bit() {
    let (grid, config) = small_map();
    let cases = grid.cases();
    let calls = AtomicUsize::new(0);
    let largest = AtomicUsize::new(0);
    let parallel = sweep::sweep(&cases, &config, &|done| {
        calls.fetch_add(1, Ordering::Relaxed);
        largest.fetch_max(done, Ordering::Relaxed);
    })
    .unwrap();
    let serial = sweep::sweep_serial(&cases, &config, &|_| {}).unwrap();
    assert_eq!(calls.load(Ordering::Relaxed), cases.len());
    assert_eq!(largest.load(Ordering::Relaxed), cases.len());
    assert_eq!(parallel.len(), serial.len());
    for (i, (p, s)) in parallel.iter().zip(&serial).enumerate() {
        assert_eq!(p.outcome, s.outcome, "case {i}");
        for (a, b) in [
            (p.amplitude, s.amplitude),
            (p.previous_amplitude, s.previous_amplitude),
            (p.frequency_hz, s.frequency_hz),
            (p.center_pitch, s.center_pitch),
        ] {
            assert_eq!(a.to_bits(), b.to_bits(), "case {i}");
        }
    }
    // The map is not trivial: both LCOs and decaying runs.
    let outcomes: Vec<Outcome> = serial.iter().map(|r| r.outcome).collect();
    assert!(outcomes.contains(&Outcome::Lco), "{outcomes:?}");
    assert!(
        outcomes
            .iter()
            .any(|o| matches!(o, Outcome::Decay | Outcome::Stick)),
        "{outcomes:?}"
    );
}

#[test]
fn linear_wing_decays_below_flutter_and_grows_above_at_the_eigenvalue_rate() {
    // Linear in every respect: linear springs and kinematics, no Coulomb friction.
    let params = Params {
        plunge_friction: 0.0,
        pitch_friction: 0.0,
        kinematic_nonlinearity: false,
        initial_plunge: 0.001,
        initial_pitch: 0.02,
        ..Params::default()
    };
    let v_f = analysis::flutter(&params).unwrap().speed;
    let unstable = analysis::Linearization::new(&params, 1.2 * v_f)
        .least_stable_oscillatory()
        .unwrap();
    // Windows of five periods see the growing mode at the same phase.
    let config = RunConfig {
        window: 5.0 * 2.0 * std::f64::consts::PI / unstable.im,
        ..RunConfig::default()
    };
    let below = sweep::run(&case(params, 0.9 * v_f), &config).unwrap();
    let above = sweep::run(&case(params, 1.2 * v_f), &config).unwrap();
    let far_above = sweep::run(&case(params, 200.0), &config).unwrap();
    println!("0.9 V_f: {below:?}\n1.2 V_f: {above:?}\n200 m/s: {far_above:?}");
    assert_eq!(below.outcome, Outcome::Decay);
    assert_eq!(above.outcome, Outcome::Divergence);
    assert_eq!(far_above.outcome, Outcome::Divergence);
    assert!(far_above.amplitude.is_nan());
    // Window to window the envelope grows as exp(sigma T) of the least stable eigenvalue.
    let predicted = (unstable.re * config.window).exp();
    let measured = above.amplitude / above.previous_amplitude;
    println!("growth per window: measured {measured:.4}, eigenvalue {predicted:.4}");
    assert!((measured / predicted - 1.0).abs() < 5e-3);
}

/// With the paper's kinematics (cos, sin of alpha) the same wing is not linear: its growth
/// saturates in a large limit cycle, and the sweep says so.
#[test]
fn kinematic_nonlinearity_bounds_the_growth_in_a_limit_cycle() {
    let params = Params {
        plunge_friction: 0.0,
        pitch_friction: 0.0,
        initial_pitch: 0.02,
        ..Params::default()
    };
    let v = 1.3 * analysis::flutter(&params).unwrap().speed;
    let result = sweep::run(&case(params, v), &RunConfig::default()).unwrap();
    println!("{result:?}");
    assert_eq!(result.outcome, Outcome::Lco);
    assert!(result.amplitude > 0.5);
}

#[test]
fn friction_holds_the_wing_still_in_still_air() {
    // With no wind only the springs, dampers and Coulomb friction act: the energy can only fall
    // and the wing comes to rest inside the friction band.
    let result = sweep::run(&case(Params::default(), 0.0), &RunConfig::default()).unwrap();
    assert_eq!(result.outcome, Outcome::Stick, "{result:?}");
    assert_eq!(result.amplitude, 0.0);
    let band = Params::default().pitch_friction_moment() / Params::default().pitch_stiffness;
    assert!(
        result.center_pitch.abs() <= band * (1.0 + 1e-9),
        "{result:?}"
    );
}

#[test]
fn lco_amplitude_and_frequency_match_a_long_integration() {
    let params = common::fig8();
    let result = sweep::run(&case(params, 15.0), &RunConfig::default()).unwrap();
    // The same limit cycle measured independently: peak |alpha| and zero crossings after 40 s.
    let mut wing = Wing::new(params).unwrap();
    let samples = wing
        .record(60.0, 0.001, |_| Inputs::with_airspeed(15.0))
        .unwrap();
    let (peak, frequency) = common::pitch_cycle(&samples, 40.0);
    println!(
        "sweep: {:.4} deg at {:.4} Hz; long run: {:.4} deg at {:.4} Hz",
        result.amplitude.to_degrees(),
        result.frequency_hz,
        peak.to_degrees(),
        frequency
    );
    assert_eq!(result.outcome, Outcome::Lco);
    assert!((result.amplitude - peak).abs() < 0.01 * peak);
    assert!((result.frequency_hz - frequency).abs() < 0.01 * frequency);
    assert!(result.center_pitch.abs() < 0.01 * peak);
}
