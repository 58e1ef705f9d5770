//! Instances share nothing (issue 8): 64 instances with different parameters stepped
//! concurrently in 8 threads give results bit for bit identical to the same 64 runs one after
//! another in one thread.

mod master2;

use aeroelastic_wing_fmu::fmi2_exports::*;
use fmi_export::fmi2::*;
use master2::{vr, Instance, Master};

const RUNS: usize = 64;
const THREADS: usize = 8;
const STEPS: usize = 400;
const H: f64 = 2e-3;

const OUTPUTS: [&str; 8] = [
    "y",
    "alpha",
    "y_dot",
    "alpha_dot",
    "y_ddot",
    "alpha_ddot",
    "lift",
    "moment",
];

/// Run `k`'s parameters: every run different (airspeed, springs, solver, aerodynamics,
/// friction), some near the Fig. 8 limit cycle, some sticking, some decaying.
fn start(master: &Master, k: usize) -> Instance {
    let c = master.instantiate();
    let reals = [
        ("xi", 0.09 * (k % 3) as f64),
        ("zeta", 50.0 + k as f64),
        ("mu_alpha", 0.02 * (k % 4) as f64),
        ("alpha0", 0.05 + 0.002 * k as f64),
    ];
    for (name, value) in reals {
        assert_eq!(c.set_real(name, value), fmi2Status::fmi2OK, "{name}");
    }
    let enums = [vr("solver"), vr("aero_model")];
    let values = [1 + (k % 2) as i32, 1 + (k / 2 % 2) as i32];
    assert_eq!(
        unsafe { fmi2SetInteger(c.0, enums.as_ptr(), 2, values.as_ptr()) },
        fmi2Status::fmi2OK
    );
    assert_ne!(c.initialize(), fmi2Status::fmi2Error);
    assert_eq!(
        c.set_real("V_inf", 4.0 + 0.25 * k as f64),
        fmi2Status::fmi2OK
    );
    c
}

/// One step of a run and its outputs' bits.
fn step(c: &Instance, n: usize) -> [u64; 8] {
    assert_ne!(c.step(n as f64 * H, H), fmi2Status::fmi2Error);
    let vrs = OUTPUTS.map(vr);
    let mut values = [f64::NAN; 8];
    assert_eq!(
        unsafe { fmi2GetReal(c.0, vrs.as_ptr(), 8, values.as_mut_ptr()) },
        fmi2Status::fmi2OK
    );
    values.map(f64::to_bits)
}

fn one_after_another() -> Vec<Vec<[u64; 8]>> {
    (0..RUNS)
        .map(|k| {
            let master = Master::new();
            let c = start(&master, k);
            (0..STEPS).map(|n| step(&c, n)).collect()
        })
        .collect()
}

/// Each thread steps its runs in turn, one step each, so that every instance of the process
/// is live and stepping at once.
fn concurrently() -> Vec<Vec<[u64; 8]>> {
    let per_thread = RUNS / THREADS;
    let barrier = std::sync::Barrier::new(THREADS);
    let mut results = vec![Vec::new(); RUNS];
    std::thread::scope(|scope| {
        let handles: Vec<_> = (0..THREADS)
            .map(|t| {
                let barrier = &barrier;
                scope.spawn(move || {
                    let runs: Vec<usize> = (t * per_thread..(t + 1) * per_thread).collect();
                    let masters: Vec<Master> = runs.iter().map(|_| Master::new()).collect();
                    let instances: Vec<Instance> = runs
                        .iter()
                        .zip(&masters)
                        .map(|(&k, m)| start(m, k))
                        .collect();
                    barrier.wait();
                    let mut out = vec![Vec::with_capacity(STEPS); runs.len()];
                    for n in 0..STEPS {
                        for (i, c) in instances.iter().enumerate() {
                            out[i].push(step(c, n));
                        }
                    }
                    drop(instances);
                    runs.into_iter().zip(out).collect::<Vec<_>>()
                })
            })
            .collect();
        for h in handles {
            for (k, run) in h.join().unwrap() {
                results[k] = run;
            }
        }
    });
    results
}

#[test]
fn sixty_four_instances_in_eight_threads_match_the_same_runs_one_after_another() {
    let sequential = one_after_another();
    // The runs differ from each other, or the comparison would prove little.
    let finals: std::collections::HashSet<[u64; 8]> =
        sequential.iter().map(|r| r[STEPS - 1]).collect();
    assert_eq!(finals.len(), RUNS, "every run ends somewhere else");
    let parallel = concurrently();
    for k in 0..RUNS {
        if let Some(n) = (0..STEPS).find(|&n| parallel[k][n] != sequential[k][n]) {
            panic!("run {k} differs at step {n}");
        }
    }
}
