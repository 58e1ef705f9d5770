//! The cost of one controller step, for each flap law: `Controller::advance` over one
//! communication step of 2^-10 s (one internal step of h_controller = 1 ms), with measurements
//! that move from step to step as the Fig. 8 limit cycle's do, so no branch is always taken.
//!
//! `cargo bench -p pitch-controller-fmu --bench controller_step`.

use criterion::{criterion_group, criterion_main, Criterion};
use pitch_controller_fmu::control::{Controller, ControllerParams, FlapLaw, Law, Measurements};
use pitch_controller_fmu::schedule::{FlapSchedule, DEFAULT_FILE};
use pitch_controller_fmu::sensors::Sensors;
use std::hint::black_box;

const STEP: f64 = 1.0 / 1024.0;

/// The measurements of sample `k`: a 3 Hz pitch of 8 deg with its plunge and flap.
fn measured(k: u32) -> Measurements {
    let phase = std::f64::consts::TAU * 3.0 * f64::from(k) * STEP;
    let (sin, cos) = phase.sin_cos();
    Measurements {
        pitch: 0.14 * sin,
        pitch_rate: 2.6 * cos,
        plunge: 0.005 * cos,
        plunge_rate: -0.09 * sin,
        flap: 0.02 * cos,
        flap_rate: -0.4 * sin,
        airspeed: 15.0,
    }
}

fn controller(law: Law, flap_law: FlapLaw, sensors: Sensors) -> Controller {
    let params = ControllerParams {
        law,
        flap_law,
        sensors,
        ..ControllerParams::default()
    };
    if flap_law == FlapLaw::Scheduled {
        let file = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("resources")
            .join(DEFAULT_FILE);
        Controller::with_schedule(
            params,
            FlapSchedule::load(&file).expect("the default table"),
        )
        .expect("valid controller")
    } else {
        Controller::new(params).expect("valid controller")
    }
}

fn benches(c: &mut Criterion) {
    let inputs: Vec<Measurements> = (0..1024).map(measured).collect();
    let noisy = Sensors {
        encoder_resolution: 0.05f64.to_radians(),
        angular_rate_noise: 0.05,
        plunge_rate_noise: 0.005,
        seed: 1.0,
    };
    let mut group = c.benchmark_group("controller_step");
    for (name, law, flap_law, sensors) in [
        (
            "moment_linear",
            Law::LinearStateFeedback,
            FlapLaw::Off,
            Sensors::default(),
        ),
        (
            "flap_state_feedback",
            Law::Off,
            FlapLaw::StateFeedback,
            Sensors::default(),
        ),
        (
            "flap_feedback_linearisation",
            Law::Off,
            FlapLaw::FeedbackLinearisation,
            Sensors::default(),
        ),
        (
            "flap_scheduled",
            Law::Off,
            FlapLaw::Scheduled,
            Sensors::default(),
        ),
        (
            "flap_adaptive",
            Law::Off,
            FlapLaw::Adaptive,
            Sensors::default(),
        ),
        (
            "flap_scheduled_noisy_sensors",
            Law::Off,
            FlapLaw::Scheduled,
            noisy,
        ),
    ] {
        let mut c = controller(law, flap_law, sensors);
        let mut k = 0usize;
        group.bench_function(name, |b| {
            b.iter(|| {
                k = (k + 1) & 1023;
                c.advance(black_box(STEP), black_box(&inputs[k]))
                    .expect("steps");
                black_box(c.flap_command())
            });
        });
    }
    group.finish();
}

criterion_group!(controller_step, benches);
criterion_main!(controller_step);
