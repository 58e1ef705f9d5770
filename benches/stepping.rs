//! Speed of the integrators: one RK4 step, one Houbolt step, and a 30 s simulation.
//!
//! Run with `cargo bench --bench stepping`; the target is one RK4 step in under 150 ns.

use aeroelastic_wing::model::friction::contacts_from_velocity;
use aeroelastic_wing::model::Model;
use aeroelastic_wing::solver::Integrator;
use aeroelastic_wing::{Inputs, Params, Solver, Wing};
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

fn lco_params(solver: Solver) -> Params {
    Params {
        plunge_hardening: 0.09,
        pitch_hardening: 50.0,
        solver,
        ..Params::default()
    }
}

fn one_step(c: &mut Criterion, name: &str, solver: Solver) {
    let params = lco_params(solver);
    let wing = Wing::new(params).expect("valid parameters");
    let model = Model::new(&params);
    let h = wing.internal_step();
    let inputs = Inputs::with_airspeed(15.0);
    // Warm the integrator up past its starting procedure, onto the limit cycle.
    let mut integrator = Integrator::new(solver);
    let mut state = *wing.state();
    let mut contacts = contacts_from_velocity(&state.velocity);
    for _ in 0..2000 {
        integrator.step(&model, &mut state, &mut contacts, &inputs, h);
    }
    c.bench_function(name, |b| {
        b.iter(|| {
            integrator.step(
                &model,
                &mut state,
                &mut contacts,
                black_box(&inputs),
                black_box(h),
            );
        })
    });
}

fn benches(c: &mut Criterion) {
    one_step(c, "rk4_step", Solver::Rk4);
    one_step(c, "houbolt_step", Solver::Houbolt);
    let mut group = c.benchmark_group("simulation");
    group.sample_size(10);
    group.bench_function("rk4_30s_lco", |b| {
        b.iter(|| {
            let mut wing = Wing::new(lco_params(Solver::Rk4)).expect("valid parameters");
            for _ in 0..3000 {
                wing.advance(0.01, Inputs::with_airspeed(15.0))
                    .expect("finite");
            }
            black_box(wing.state().pitch())
        })
    });
    group.finish();
}

criterion_group!(stepping, benches);
criterion_main!(stepping);
