//! The integrators against each other and against a much finer reference: convergence order
//! and agreement on the seed's Fig. 8 limit cycle.

mod common;

use aeroelastic_wing::{Inputs, Params, Solver, Wing};

/// The Fig. 8 case with friction off (friction events would mask the smooth-error order).
fn smooth_fig8(solver: Solver, internal_step: f64) -> Params {
    Params {
        plunge_friction: 0.0,
        pitch_friction: 0.0,
        solver,
        internal_step,
        ..common::fig8()
    }
}

/// State after `duration` at V = 15 m/s with an internal step of exactly duration / steps.
fn end_state(solver: Solver, duration: f64, steps: usize) -> nalgebra::Vector2<f64> {
    let h = duration / steps as f64;
    let mut wing = Wing::new(smooth_fig8(solver, h)).unwrap();
    wing.advance(duration, Inputs::with_airspeed(15.0)).unwrap();
    let s = wing.state();
    // Scale so plunge (m) and pitch (rad) weigh alike: 1 mm against 1 mrad.
    nalgebra::Vector2::new(s.plunge() * 1e3, s.pitch() * 1e3)
}

/// Least-squares slope of log(error) against log(h).
fn observed_order(solver: Solver) -> f64 {
    let duration = 1.0;
    let reference = end_state(Solver::Rk4, duration, 65_536);
    let steps = [800usize, 1600, 3200, 6400];
    let points: Vec<(f64, f64)> = steps
        .iter()
        .map(|&n| {
            let error = (end_state(solver, duration, n) - reference).norm();
            println!(
                "{solver:?}: h = {:.2e} s, error = {error:.3e}",
                duration / n as f64
            );
            ((duration / n as f64).ln(), error.ln())
        })
        .collect();
    let k = points.len() as f64;
    let (sx, sy) = points
        .iter()
        .fold((0.0, 0.0), |(a, b), (x, y)| (a + x, b + y));
    let (sxx, sxy) = points
        .iter()
        .fold((0.0, 0.0), |(a, b), (x, y)| (a + x * x, b + x * y));
    (k * sxy - sx * sy) / (k * sxx - sx * sx)
}

#[test]
fn rk4_converges_with_fourth_order() {
    let order = observed_order(Solver::Rk4);
    println!("RK4 observed order {order:.3}");
    assert!((order - 4.0).abs() < 0.3, "order {order}");
}

/// Houbolt's acceleration formula has an O(h^2) truncation error, so it is second order.
#[test]
fn houbolt_converges_with_second_order() {
    let order = observed_order(Solver::Houbolt);
    println!("Houbolt observed order {order:.3}");
    assert!((order - 2.0).abs() < 0.3, "order {order}");
}

/// Stick-slip events (a pitch bearing with heavy friction that sticks and breaks loose while the
/// plunge mode swings) are located exactly, so RK4 keeps its order through them.
#[test]
fn rk4_keeps_fourth_order_through_stick_slip_events() {
    let end = |steps: usize| {
        let duration = 2.0;
        let mut wing = Wing::new(Params {
            pitch_friction: 0.5,
            internal_step: duration / steps as f64,
            ..Params::default()
        })
        .unwrap();
        wing.advance(duration, Inputs::default()).unwrap();
        let s = wing.state();
        nalgebra::Vector2::new(s.plunge() * 1e3, s.pitch() * 1e3)
    };
    let reference = end(204_800);
    let errors: Vec<f64> = [3200, 6400, 12_800]
        .iter()
        .map(|&n| (end(n) - reference).norm())
        .collect();
    let orders: Vec<f64> = errors.windows(2).map(|e| (e[0] / e[1]).log2()).collect();
    println!("RK4 with stick-slip: errors {errors:?}, orders {orders:?}");
    assert!(orders.iter().all(|o| (o - 4.0).abs() < 0.3), "{orders:?}");
}

#[test]
fn rk4_and_houbolt_agree_on_the_fig8_limit_cycle() {
    let cycle = |solver| {
        let mut wing = Wing::new(Params {
            solver,
            ..common::fig8()
        })
        .unwrap();
        let samples = wing
            .record(40.0, 0.001, |_| Inputs::with_airspeed(15.0))
            .unwrap();
        common::pitch_cycle(&samples, 30.0)
    };
    let (rk4_amplitude, rk4_frequency) = cycle(Solver::Rk4);
    let (houbolt_amplitude, houbolt_frequency) = cycle(Solver::Houbolt);
    println!(
        "LCO: RK4 {:.4} deg at {rk4_frequency:.4} Hz, Houbolt {:.4} deg at {houbolt_frequency:.4} Hz",
        rk4_amplitude.to_degrees(),
        houbolt_amplitude.to_degrees()
    );
    assert!((rk4_amplitude - houbolt_amplitude).abs() < 0.01 * rk4_amplitude);
    assert!((rk4_frequency - houbolt_frequency).abs() < 0.01 * rk4_frequency);
}

#[test]
fn any_communication_step_is_cut_into_equal_substeps() {
    // 10 s in steps of 7 ms against 1 ms: different substeps, same physics to RK4's accuracy.
    let run = |interval: f64| {
        let mut wing = Wing::new(common::fig8()).unwrap();
        let steps = (10.0_f64 / interval).round() as usize;
        for _ in 0..steps {
            wing.advance(interval, Inputs::with_airspeed(15.0)).unwrap();
        }
        (wing.time(), *wing.state())
    };
    let (t1, fine) = run(0.001);
    let (t7, coarse) = run(0.01 / 1.5);
    assert!((t1 - 10.0).abs() < 1e-9 && (t7 - 10.0).abs() < 1e-9);
    let difference = (fine.displacement - coarse.displacement).abs();
    println!(
        "1 ms vs 6.67 ms steps after 10 s: |dy| = {:.2e} m, |dalpha| = {:.2e} rad",
        difference[0], difference[1]
    );
    assert!(difference[0] < 1e-6 && difference[1] < 1e-5, "{difference}");
}
