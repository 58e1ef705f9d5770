//! One internal RK4 substep four ways, on the seed's Fig. 8 case (xi = 0.09, zeta = 50,
//! V = 15 m/s): the integrator alone, `Wing::advance` (which also computes the outputs) and
//! `Wing::integrate` (which does not) over one internal step, and the packaged FMU's
//! `fmi2DoStep` over its C ABI with the communication step equal to the internal step.
//!
//! And one Model Exchange evaluation two ways: the library's `Wing::rate_in_modes` against the
//! FMU's `fmi2SetContinuousStates` + `fmi2GetDerivatives`, what an outside integrator calls per
//! stage (the same derivative to the bit, asserted).
//!
//! `cargo build-fmu && cargo bench --bench fmu_step` (the FMU from `AEROELASTIC_FMU` or
//! `target/fmu/2.0/`). The target is one `fmi2DoStep` substep within 1.3x of the native step.

#[path = "support/fmu_ffi.rs"]
mod fmu_ffi;
#[path = "support/native.rs"]
mod native;
#[path = "support/paired.rs"]
mod paired;

use aeroelastic_wing::model::{State, STATE_COUNT};
use aeroelastic_wing::{Inputs, Params, Wing};
use criterion::{criterion_group, criterion_main, Criterion};
use fmi_tandem::fmi2::fmi2Status;
use native::{NativeStep, WARM_UP_STEPS};
use std::hint::black_box;
use std::path::PathBuf;

const AIRSPEED: f64 = 15.0;

fn fig8() -> Params {
    Params {
        plunge_hardening: 0.09,
        pitch_hardening: 50.0,
        ..Params::default()
    }
}

/// Sets the parameters of [`fig8`] and the airspeed on `instance` and initializes it.
fn initialize_fig8(instance: &mut fmu_ffi::Instance<'_>) {
    let params = fig8();
    instance
        .initialize(&[
            ("xi", params.plunge_hardening),
            ("zeta", params.pitch_hardening),
            ("V_inf", AIRSPEED),
        ])
        .expect("the FMU initializes");
}

fn benches(c: &mut Criterion) {
    let params = fig8();
    let inputs = Inputs::with_airspeed(AIRSPEED);
    let mut group = c.benchmark_group("substep");

    let mut wing = Wing::new(params).expect("valid parameters");
    let h = wing.internal_step();
    // One native RK4 step, the unit every ratio below is measured in.
    let mut stepper = NativeStep::new(params, inputs);
    let mut rk4_step = || stepper.step();
    group.bench_function("rk4_step_native", |b| b.iter(&mut rk4_step));

    for _ in 0..WARM_UP_STEPS {
        wing.advance(h, inputs).expect("finite");
    }
    group.bench_function("wing_advance_one_substep", |b| {
        b.iter(|| wing.advance(black_box(h), black_box(inputs)))
    });
    // What fmi2DoStep needs: it answers fmi2GetReal later, from the state.
    group.bench_function("wing_integrate_one_substep", |b| {
        b.iter(|| wing.integrate(black_box(h), black_box(&inputs)))
    });

    let path = fmu_ffi::default_fmu();
    if path.is_file() {
        let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/bench-fmu");
        let fmu = fmu_ffi::LoadedFmu::load(&path, &dir).expect("the FMU loads");
        let mut instance = fmu.instantiate().expect("the FMU instantiates");
        initialize_fig8(&mut instance);
        let mut time = 0.0;
        for _ in 0..WARM_UP_STEPS {
            // fmi2Warning: the once-only stall warning of the transient.
            let status = instance.do_step(time, h);
            assert!(matches!(
                status,
                fmi2Status::fmi2OK | fmi2Status::fmi2Warning
            ));
            time += h;
        }
        group.bench_function("fmi2DoStep_one_substep", |b| {
            b.iter(|| {
                let status = instance.do_step(black_box(time), black_box(h));
                time += h;
                status
            })
        });
        let mut failed = 0_usize;
        let (ratio, native, do_step) = paired::paired_ratio(
            &mut rk4_step,
            || {
                if instance.do_step(black_box(time), black_box(h)) != fmi2Status::fmi2OK {
                    failed += 1;
                }
                time += h;
            },
            201,
            20_000,
        );
        assert_eq!(failed, 0, "fmi2DoStep failed while timed");
        println!(
            "paired blocks: fmi2DoStep / rk4 step = {ratio:.3} (fastest blocks {do_step:.1} ns / {native:.1} ns)"
        );
        let (ratio, native, integrate) = paired::paired_ratio(
            &mut rk4_step,
            || {
                black_box(wing.integrate(black_box(h), black_box(&inputs))).ok();
            },
            201,
            20_000,
        );
        println!(
            "paired blocks: Wing::integrate / rk4 step = {ratio:.3} (fastest blocks {integrate:.1} ns / {native:.1} ns)"
        );
        drop(instance);
        group.finish();
        model_exchange(c, &fmu, params, &stepper.state, &inputs);
    } else {
        eprintln!(
            "fmu_step: no FMU at {} (run `cargo build-fmu`); fmi2DoStep not measured",
            path.display()
        );
        group.finish();
    }
}

/// One derivative evaluation of the library against one through the FMU's Model Exchange C API,
/// at the state the co-simulation warm-up reached, in the friction modes both took from the
/// event iteration at the start (set_continuous_states keeps the modes, as between events).
fn model_exchange(
    c: &mut Criterion,
    fmu: &fmu_ffi::LoadedFmu,
    params: Params,
    state: &State,
    inputs: &Inputs,
) {
    let mut instance = fmu
        .instantiate_model_exchange()
        .expect("the FMU instantiates for Model Exchange");
    initialize_fig8(&mut instance);
    instance
        .enter_continuous_time_mode()
        .expect("the event iteration ends");
    assert_eq!(instance.set_time(1.0), fmi2Status::fmi2OK);
    // The library's wing through the same event iteration: the same modes.
    let mut mirror = Wing::new(params).expect("valid parameters");
    while mirror.handle_events(inputs) {}
    mirror.set_continuous_state(*state);
    let x = state.to_array();
    let mut dx = [0.0; STATE_COUNT];
    assert_eq!(instance.set_continuous_states(&x), fmi2Status::fmi2OK);
    assert_eq!(instance.get_derivatives(&mut dx), fmi2Status::fmi2OK);
    let native = mirror.rate_in_modes(inputs).to_array();
    assert_eq!(
        dx.map(f64::to_bits),
        native.map(f64::to_bits),
        "the FMU's derivatives {dx:?} are not the library's {native:?}"
    );

    let mut group = c.benchmark_group("model_exchange");
    let mut library = || {
        black_box(black_box(&mirror).rate_in_modes(black_box(inputs)));
    };
    group.bench_function("rate_in_modes_native", |b| b.iter(&mut library));
    let mut failed = 0_usize;
    let mut through_fmu = || {
        if instance.set_continuous_states(black_box(&x)) != fmi2Status::fmi2OK
            || instance.get_derivatives(black_box(&mut dx)) != fmi2Status::fmi2OK
        {
            failed += 1;
        }
    };
    group.bench_function("fmi2SetContinuousStates_fmi2GetDerivatives", |b| {
        b.iter(&mut through_fmu)
    });
    let (ratio, native, exchange) =
        paired::paired_ratio(&mut library, &mut through_fmu, 201, 20_000);
    assert_eq!(failed, 0, "a Model Exchange call failed while timed");
    println!(
        "paired blocks: fmi2SetContinuousStates + fmi2GetDerivatives / Wing::rate_in_modes = {ratio:.3} (fastest blocks {exchange:.1} ns / {native:.1} ns)"
    );
    group.finish();
}

criterion_group!(substeps, benches);
criterion_main!(substeps);
