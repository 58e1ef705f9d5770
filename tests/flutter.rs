//! The linear flutter analysis against simulations of the nonlinear model and against a
//! finite-difference linearisation of it.

use aeroelastic_wing::model::friction::Contact;
use aeroelastic_wing::model::{Model, State};
use aeroelastic_wing::{analysis, AeroModel, Inputs, Params, Wing};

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
