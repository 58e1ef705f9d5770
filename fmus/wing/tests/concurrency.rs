//! Instances share nothing (issue 8): 64 instances with different parameters stepped
//! concurrently in 8 threads give results bit for bit identical to the same 64 runs one after
//! another in one thread, through FMI 2.0 and through FMI 3.0.

mod both_versions;
mod harness;
mod master2;
mod master3;
mod packaged;

use both_versions::{output_bits, Case, Fmu, Version};
use fmi_tandem::Status;

const RUNS: usize = 64;
const THREADS: usize = 8;
const STEPS: usize = 400;
const H: f64 = 2e-3;

/// Run `k`'s parameters: every run different (springs, friction, initial pitch; below, the
/// solver, the aerodynamics and the airspeed), some near the Fig. 8 limit cycle, some
/// sticking, some decaying.
fn parameters(k: usize) -> [(&'static str, f64); 4] {
    [
        ("xi", 0.09 * (k % 3) as f64),
        ("zeta", 50.0 + k as f64),
        ("mu_alpha", 0.02 * (k % 4) as f64),
        ("alpha0", 0.05 + 0.002 * k as f64),
    ]
}

/// Run `k`'s `solver` and `aero_model` (enumeration values).
fn choices(k: usize) -> [u8; 2] {
    [1 + (k % 2) as u8, 1 + (k / 2 % 2) as u8]
}

/// Run `k` through FMI `version`, initialized with [`parameters`] and [`choices`].
fn start(version: Version, k: usize) -> Box<dyn Fmu> {
    let [solver, aero_model] = choices(k).map(i32::from);
    let reals = parameters(k);
    let case = Case {
        solver,
        aero_model,
        reals: &reals,
        airspeed: 4.0 + 0.25 * k as f64,
    };
    both_versions::start(version, case)
}

/// One step of a run and its outputs' bits.
fn step(c: &dyn Fmu, n: usize) -> [u64; 8] {
    assert_ne!(c.step(n as f64 * H, H), Status::Error);
    output_bits(c)
}

/// Run `k` from start to end through FMI `version`, in this thread.
fn whole_run(version: Version, k: usize) -> Vec<[u64; 8]> {
    let c = start(version, k);
    (0..STEPS).map(|n| step(&*c, n)).collect()
}

fn one_after_another(version: Version) -> Vec<Vec<[u64; 8]>> {
    (0..RUNS).map(|k| whole_run(version, k)).collect()
}

/// Each thread steps its runs in turn, one step each, so that every instance of the process
/// is live and stepping at once (each made in its thread, through FMI `version`).
fn concurrently(version: Version) -> Vec<Vec<[u64; 8]>> {
    let per_thread = RUNS / THREADS;
    let barrier = std::sync::Barrier::new(THREADS);
    let mut results = vec![Vec::new(); RUNS];
    std::thread::scope(|scope| {
        let handles: Vec<_> = (0..THREADS)
            .map(|t| {
                let barrier = &barrier;
                scope.spawn(move || {
                    let runs: Vec<usize> = (t * per_thread..(t + 1) * per_thread).collect();
                    let instances: Vec<Box<dyn Fmu>> =
                        runs.iter().map(|&k| start(version, k)).collect();
                    barrier.wait();
                    let mut out = vec![Vec::with_capacity(STEPS); runs.len()];
                    for n in 0..STEPS {
                        for (i, c) in instances.iter().enumerate() {
                            out[i].push(step(&**c, n));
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

fn assert_same(parallel: &[Vec<[u64; 8]>], sequential: &[Vec<[u64; 8]>]) {
    for k in 0..RUNS {
        if let Some(n) = (0..STEPS).find(|&n| parallel[k][n] != sequential[k][n]) {
            panic!("run {k} differs at step {n}");
        }
    }
}

#[test]
fn sixty_four_fmi3_instances_in_eight_threads_match_the_same_runs_one_after_another() {
    let sequential = one_after_another(Version::Fmi3);
    // FMI 3.0 and FMI 2.0 step the same wing: the same runs, bit for bit.
    assert_eq!(sequential[RUNS - 1], whole_run(Version::Fmi2, RUNS - 1));
    assert_same(&concurrently(Version::Fmi3), &sequential);
}

#[test]
fn sixty_four_instances_in_eight_threads_match_the_same_runs_one_after_another() {
    let sequential = one_after_another(Version::Fmi2);
    // The runs differ from each other, or the comparison would prove little.
    let finals: std::collections::HashSet<[u64; 8]> =
        sequential.iter().map(|r| r[STEPS - 1]).collect();
    assert_eq!(finals.len(), RUNS, "every run ends somewhere else");
    assert_same(&concurrently(Version::Fmi2), &sequential);
}
