//! The linear flutter and divergence analysis against simulations of the nonlinear model, a
//! finite-difference linearisation of it, the closed-form divergence speed and the
//! Routh-Hurwitz condition for a pair of imaginary roots.

mod common;

use aeroelastic_wing::analysis::{self, Linearization};
use aeroelastic_wing::model::friction::Contact;
use aeroelastic_wing::model::{Model, State};
use aeroelastic_wing::{AeroModel, Inputs, Params, Wing};
use common::elastic_axis_at;
use std::f64::consts::PI;

fn linear_frictionless(aero_model: AeroModel) -> Params {
    Params {
        plunge_friction: 0.0,
        pitch_friction: 0.0,
        // Small amplitudes keep the kinematic terms linear.
        initial_plunge: 0.001,
        initial_pitch: 0.005,
        aero_model,
        ..Params::default()
    }
}

/// Ratio of the late to the early pitch-and-plunge envelope at a fraction of V_flutter.
fn envelope_growth(params: Params, speed: f64) -> f64 {
    let mut wing = Wing::new(params).unwrap();
    let samples = wing
        .record(60.0, 0.002, |_| Inputs::with_airspeed(speed))
        .unwrap();
    let envelope = |from: f64, to: f64| {
        samples
            .iter()
            .filter(|(t, _)| *t >= from && *t < to)
            .map(|(_, o)| (o.plunge * 100.0).abs().max(o.pitch.abs()))
            .fold(0.0, f64::max)
    };
    envelope(50.0, 60.0) / envelope(10.0, 20.0)
}

#[test]
fn below_flutter_decays_above_grows() {
    for aero in [AeroModel::QuasiSteady, AeroModel::Unsteady] {
        let params = linear_frictionless(aero);
        let flutter = analysis::flutter(&params).expect("the seed's wing flutters");
        let below = envelope_growth(params, 0.97 * flutter.speed);
        let above = envelope_growth(params, 1.03 * flutter.speed);
        println!(
            "{aero:?}: V_flutter = {:.4} m/s at {:.4} Hz; envelope ratio at 0.97 V_f = {below:.3}, at 1.03 V_f = {above:.3}",
            flutter.speed, flutter.frequency_hz
        );
        assert!(below < 0.9, "{aero:?}: {below}");
        assert!(above > 1.1, "{aero:?}: {above}");
    }
}

#[test]
fn flutter_speed_is_a_zero_crossing_of_the_growth_rate() {
    let params = Params::default();
    let flutter = analysis::flutter(&params).unwrap();
    let growth = |v: f64| analysis::Linearization::new(&params, v).max_growth_rate();
    assert!(growth(flutter.speed * (1.0 - 2e-6)) < 0.0);
    assert!(growth(flutter.speed * (1.0 + 2e-6)) > 0.0);
    for v in [1.0, 5.0, 10.0, 0.9 * flutter.speed] {
        assert!(growth(v) < 0.0, "unstable below flutter at {v}");
    }
}

#[test]
fn linearization_matches_finite_differences_of_the_nonlinear_model() {
    for aero_model in [AeroModel::QuasiSteady, AeroModel::Unsteady] {
        let params = Params {
            plunge_friction: 0.0,
            pitch_friction: 0.0,
            pitch_hardening: 50.0,
            aero_model,
            ..Params::default()
        };
        let v = 12.0;
        let model = Model::new(&params);
        let lin = analysis::Linearization::new(&params, v);
        let a = lin.state_matrix();
        let n = a.nrows();
        let inputs = Inputs::with_airspeed(v);
        let sliding = Contact::Slipping { direction: 1.0 };
        let rate = |x: &[f64]| {
            let mut s = State::new(x[0], x[1], x[2], x[3]);
            if n == 6 {
                s.aero_lag = nalgebra::Vector2::new(x[4], x[5]);
            }
            // Without friction the slip direction does nothing; a stuck mode would hold the DOF.
            let r = model.derivative(&s, &inputs, &[sliding, sliding]);
            let mut out = vec![
                r.velocity[0],
                r.velocity[1],
                r.acceleration[0],
                r.acceleration[1],
            ];
            if n == 6 {
                out.extend([r.aero_lag[0], r.aero_lag[1]]);
            }
            out
        };
        for j in 0..n {
            let delta = 1e-6;
            let mut plus = vec![0.0; n];
            let mut minus = vec![0.0; n];
            plus[j] = delta;
            minus[j] = -delta;
            let (fp, fm) = (rate(&plus), rate(&minus));
            for i in 0..n {
                let numeric = (fp[i] - fm[i]) / (2.0 * delta);
                let scale = a.column(j).amax().max(1.0);
                assert!(
                    (numeric - a[(i, j)]).abs() < 1e-6 * scale,
                    "{aero_model:?} A[{i},{j}] = {} but finite differences give {numeric}",
                    a[(i, j)]
                );
            }
        }
    }
}

#[test]
fn vg_diagram_follows_both_modes_from_rest_to_flutter() {
    let params = Params::default();
    let flutter = analysis::flutter(&params).unwrap();
    let speeds: Vec<f64> = (0..=60)
        .map(|i| flutter.speed * 1.2 * i as f64 / 60.0)
        .collect();
    let vg = analysis::vg_diagram(&params, &speeds);
    let f0 = analysis::natural_frequencies(&params);
    // At rest the modes are the (lightly damped) natural frequencies.
    assert!((vg[0].modes[0].frequency_hz - f0.pitch_hz).abs() < 0.01);
    assert!((vg[0].modes[1].frequency_hz - f0.plunge_hz).abs() < 0.01);
    // Exactly one mode loses its damping, where the flutter analysis says, at its frequency.
    let crossing = vg
        .windows(2)
        .find_map(|w| {
            (0..2)
                .find(|&m| w[0].modes[m].damping_ratio > 0.0 && w[1].modes[m].damping_ratio <= 0.0)
                .map(|m| (m, w[1].airspeed, w[1].modes[m].frequency_hz))
        })
        .expect("a mode crosses zero damping");
    println!(
        "V-g: mode {} crosses zero damping near {:.2} m/s at {:.3} Hz",
        crossing.0, crossing.1, crossing.2
    );
    assert!(
        crossing.1 >= flutter.speed
            && crossing.1 < flutter.speed + 1.2 * flutter.speed / 60.0 + 1e-9
    );
    assert!((crossing.2 - flutter.frequency_hz).abs() < 0.05);
}

/// Static divergence from SPEC section 2 by hand: at rest (q' = 0, theta = 0) only the
/// circulatory terms 2 pi rho V^2 b C (alpha + theta) remain, with C = 1 (for the unsteady
/// model, Wagner's function at infinite time), multiplied by the span s. The lift does not
/// depend on y, so the static stiffness is triangular and singular where the pitch spring
/// equals the aerodynamic moment per radian about the EA, b (1/2 + a) times the lift:
/// K_alpha = s 2 pi rho V^2 b^2 (1/2 + a).
fn closed_form_divergence(p: &Params) -> Option<f64> {
    let arm = 0.5 + p.elastic_axis;
    (arm > 0.0).then(|| {
        (p.pitch_stiffness / (p.span * 2.0 * PI * p.air_density * p.semichord.powi(2) * arm)).sqrt()
    })
}

#[test]
fn divergence_speed_is_the_closed_form_quasi_steady_value() {
    for aero_model in [AeroModel::QuasiSteady, AeroModel::Unsteady] {
        for x_ea in [0.26, 0.275, 0.30, 0.35, 0.45] {
            let params = Params {
                aero_model,
                ..elastic_axis_at(x_ea, Params::default())
            };
            let expected = closed_form_divergence(&params).unwrap();
            let found =
                analysis::divergence(&params).expect("aft of the quarter chord it diverges");
            println!("{aero_model:?}, EA at {x_ea}: V_divergence = {found:.12} m/s, closed form {expected:.12}");
            assert!(
                ((found - expected) / expected).abs() < 1e-9,
                "{aero_model:?} EA {x_ea}: {found} vs {expected}"
            );
        }
        // At or ahead of the quarter chord lift does not twist the wing nose-up.
        for x_ea in [0.20, 0.25] {
            let params = Params {
                aero_model,
                ..elastic_axis_at(x_ea, Params::default())
            };
            assert_eq!(analysis::divergence(&params), None, "EA at {x_ea}");
        }
    }
}

#[test]
fn divergence_is_a_real_eigenvalue_through_zero() {
    for aero_model in [AeroModel::QuasiSteady, AeroModel::Unsteady] {
        let params = Params {
            aero_model,
            ..elastic_axis_at(0.30, Params::default())
        };
        let v_d = analysis::divergence(&params).unwrap();
        let real_parts = |v: f64| -> Vec<f64> {
            Linearization::new(&params, v)
                .eigenvalues()
                .into_iter()
                .filter(|l| l.im == 0.0)
                .map(|l| l.re)
                .collect()
        };
        let below = real_parts(v_d * (1.0 - 1e-6));
        let above = real_parts(v_d * (1.0 + 1e-6));
        let at = real_parts(v_d);
        assert!(
            below.iter().all(|&re| re < 0.0),
            "{aero_model:?}: {below:?}"
        );
        assert_eq!(
            above.iter().filter(|&&re| re > 0.0).count(),
            1,
            "{aero_model:?}: {above:?}"
        );
        let nearest_zero = at.iter().map(|re| re.abs()).fold(f64::INFINITY, f64::min);
        assert!(nearest_zero < 1e-6, "{aero_model:?}: {at:?}");
    }
}

/// Coefficients (lambda^4 .. lambda^0) of det(M lambda^2 + C lambda + K) of a 2-DOF system.
fn characteristic_polynomial(lin: &Linearization) -> [f64; 5] {
    let entry = |i: usize, j: usize| [lin.mass[(i, j)], lin.damping[(i, j)], lin.stiffness[(i, j)]];
    let product = |a: [f64; 3], b: [f64; 3]| {
        [
            a[0] * b[0],
            a[0] * b[1] + a[1] * b[0],
            a[0] * b[2] + a[1] * b[1] + a[2] * b[0],
            a[1] * b[2] + a[2] * b[1],
            a[2] * b[2],
        ]
    };
    let (diagonal, off) = (
        product(entry(0, 0), entry(1, 1)),
        product(entry(0, 1), entry(1, 0)),
    );
    std::array::from_fn(|k| diagonal[k] - off[k])
}

/// Where p(i w) = 0 for a quartic: the imaginary part gives w^2 = a1 / a3, the real part then
/// a4 a1^2 - a1 a2 a3 + a0 a3^2 = 0. Returns that residual (scaled) and w^2.
fn imaginary_pair_condition(params: &Params, v: f64) -> (f64, f64) {
    let [a4, a3, a2, a1, a0] = characteristic_polynomial(&Linearization::new(params, v));
    let residual = a4 * a1 * a1 - a1 * a2 * a3 + a0 * a3 * a3;
    (residual / (a1 * a2 * a3).abs(), a1 / a3)
}

/// The first airspeed where a pair of roots sits on the imaginary axis, by the Routh-Hurwitz
/// condition (quasi-steady model: a quartic), and its frequency (Hz).
fn routh_hurwitz_flutter(params: &Params) -> Option<(f64, f64)> {
    let condition = |v: f64| imaginary_pair_condition(params, v);
    let step = 0.01;
    let mut lo = step;
    while lo < analysis::FLUTTER_SEARCH_LIMIT {
        let hi = lo + step;
        let (r_lo, w2_lo) = condition(lo);
        let (r_hi, w2_hi) = condition(hi);
        if r_lo.signum() != r_hi.signum() && w2_lo > 0.0 && w2_hi > 0.0 {
            let (mut a, mut b) = (lo, hi);
            for _ in 0..100 {
                let mid = 0.5 * (a + b);
                if condition(mid).0.signum() == r_lo.signum() {
                    a = mid;
                } else {
                    b = mid;
                }
            }
            let v = 0.5 * (a + b);
            return Some((v, condition(v).1.sqrt() / (2.0 * PI)));
        }
        lo = hi;
    }
    None
}

#[test]
fn flutter_is_the_oscillatory_crossing_of_routh_hurwitz() {
    // Flutter before divergence, near the crossover, and past it (divergence first).
    for x_ea in [0.20, 0.275, 0.29, 0.2975, 0.298] {
        let params = elastic_axis_at(x_ea, Params::default());
        let flutter = analysis::flutter(&params).expect("these wings flutter");
        let (speed, frequency) = routh_hurwitz_flutter(&params).expect("a pair crosses");
        let divergence = analysis::divergence(&params);
        println!(
            "EA {x_ea}: V_flutter {:.6} m/s at {:.6} Hz (Routh-Hurwitz {speed:.6} m/s at {frequency:.6} Hz), V_divergence {divergence:?}",
            flutter.speed, flutter.frequency_hz
        );
        assert!((flutter.speed - speed).abs() < 1e-6 * speed, "EA {x_ea}");
        assert!(
            (flutter.frequency_hz - frequency).abs() < 1e-5 * frequency,
            "EA {x_ea}"
        );
    }
}

#[test]
fn no_flutter_when_no_oscillatory_mode_crosses() {
    // EA at 30 % chord: the pitch mode merges on the real axis and diverges at 22.17 m/s; the
    // plunge mode's damping comes close to zero near 29 m/s but stays positive.
    let params = elastic_axis_at(0.30, Params::default());
    let stability = analysis::stability(&params);
    assert_eq!(stability.flutter, None);
    assert!(stability.divergence.is_some());
    assert_eq!(routh_hurwitz_flutter(&params), None);
    for i in 1..=600 {
        let v = 0.5 * f64::from(i);
        let unstable_pair = Linearization::new(&params, v)
            .eigenvalues()
            .iter()
            .any(|l| l.im.abs() > 1e-6 && l.re >= 0.0);
        assert!(!unstable_pair, "an oscillatory mode is unstable at {v} m/s");
    }
}

/// The elastic-axis position where the flutter speed equals the divergence speed.
fn crossover(base: Params, mut flutter_first: f64, mut divergence_first: f64) -> f64 {
    let gap = |x: f64| {
        let s = analysis::stability(&elastic_axis_at(x, base));
        s.flutter.expect("flutter on the whole bracket").speed - s.divergence.unwrap()
    };
    assert!(gap(flutter_first) < 0.0 && gap(divergence_first) > 0.0);
    for _ in 0..60 {
        let mid = 0.5 * (flutter_first + divergence_first);
        if gap(mid) < 0.0 {
            flutter_first = mid;
        } else {
            divergence_first = mid;
        }
    }
    0.5 * (flutter_first + divergence_first)
}

#[test]
fn divergence_overtakes_flutter_and_both_curves_stay_continuous() {
    for (aero_model, past) in [
        (AeroModel::QuasiSteady, 0.298),
        (AeroModel::Unsteady, 0.295),
    ] {
        let base = Params {
            aero_model,
            ..Params::default()
        };
        let x_star = crossover(base, 0.28, past);
        let at = |x: f64| analysis::stability(&elastic_axis_at(x, base));
        let here = at(x_star);
        let (v_f, v_d) = (here.flutter.unwrap().speed, here.divergence.unwrap());
        println!(
            "{aero_model:?}: divergence overtakes flutter at x_ea/c = {x_star:.6}, V = {v_f:.4} m/s"
        );
        assert!((v_f - v_d).abs() < 1e-4 * v_d);
        // Both curves go through the crossover continuously: moving the EA by delta moves each
        // speed by O(delta), from either side.
        for delta in [1e-4, 1e-5, 1e-6] {
            for side in [-1.0, 1.0] {
                let s = at(x_star + side * delta);
                let flutter = s.flutter.expect("flutter on both sides of the crossover");
                assert!(flutter.frequency_hz > 0.0);
                let jump_f = (flutter.speed - v_f).abs();
                let jump_d = (s.divergence.unwrap() - v_d).abs();
                assert!(
                    jump_f < 5e3 * delta && jump_d < 5e3 * delta,
                    "{jump_f} {jump_d} at {delta}"
                );
                // The lower of the two is the stability boundary, and it changes hands here.
                let first_is_flutter = flutter.speed < s.divergence.unwrap();
                assert_eq!(first_is_flutter, side < 0.0);
            }
        }
        // Past the crossover the flutter point is still an oscillatory crossing, above a
        // diverged (real, positive) eigenvalue.
        let params = elastic_axis_at(past, base);
        let flutter = analysis::flutter(&params).unwrap();
        let lin = |v: f64| Linearization::new(&params, v);
        let below = lin(flutter.speed * (1.0 - 1e-5));
        let above = lin(flutter.speed * (1.0 + 1e-5));
        assert!(below.least_stable_oscillatory().unwrap().re < 0.0);
        let critical = above.least_stable_oscillatory().unwrap();
        assert!(critical.re > 0.0);
        assert!((critical.im / (2.0 * PI) - flutter.frequency_hz).abs() < 1e-3);
        assert!(below
            .eigenvalues()
            .iter()
            .any(|l| l.im == 0.0 && l.re > 0.0));
        assert!(flutter.speed > analysis::divergence(&params).unwrap());
    }
}
