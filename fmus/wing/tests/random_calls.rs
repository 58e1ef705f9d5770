//! Randomised call sequences over the FMI 2.0 C API (issue 8): thousands of calls of random
//! functions with random, nonsense and hostile arguments on a few instances, checked after
//! each call as `call_sequence` describes (no crash, no panic, only the statuses FMI allows,
//! every refusal logged, finite values after every accepted step).
//!
//! The generator is seeded, so a failure names its seed and replays: `ROBUST_SEEDS=first..last`
//! (or one seed) chooses the runs, `ROBUST_CALLS` the calls per run.

mod call_sequence;
mod call_sequence3;
mod master2;
mod master3;

use call_sequence::{count_panics, Calls, Report, Source};
use call_sequence3::Calls3;

fn seeds() -> std::ops::RangeInclusive<u64> {
    match std::env::var("ROBUST_SEEDS") {
        Ok(text) => {
            let (a, b) = text.split_once("..").unwrap_or((&text, &text));
            a.parse().unwrap()..=b.parse().unwrap()
        }
        Err(_) => 1..=40,
    }
}

fn calls_per_run() -> usize {
    std::env::var("ROBUST_CALLS").map_or(1_500, |n| n.parse().unwrap())
}

/// Runs every seed through `run`, naming the seed of a failure, and returns the sum.
fn over_seeds(version: &str, run: impl Fn(&mut Source) -> Report) -> Report {
    count_panics();
    let mut total = Report::default();
    let started = std::time::Instant::now();
    for seed in seeds() {
        let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            run(&mut Source::seeded(seed))
        }));
        match result {
            Ok(report) => total += report,
            Err(e) => {
                eprintln!("{version}: seed {seed} failed (replay: ROBUST_SEEDS={seed})");
                std::panic::resume_unwind(e);
            }
        }
    }
    eprintln!(
        "{version}: {total:?} in {:.1} s",
        started.elapsed().as_secs_f64()
    );
    total
}

#[test]
fn random_fmi2_call_sequences_are_answered_as_fmi_allows() {
    let total = over_seeds("FMI 2.0", |source| {
        let mut calls = Calls::new();
        calls.run(source, calls_per_run());
        calls.report
    });
    assert_coverage(total);
}

#[test]
fn random_fmi3_call_sequences_are_answered_as_fmi_allows() {
    let total = over_seeds("FMI 3.0", |source| {
        let mut calls = Calls3::new();
        calls.run(source, calls_per_run());
        calls.report
    });
    assert_coverage(total);
}

fn assert_coverage(total: Report) {
    // The run must have reached what it is meant to exercise, or it checks little.
    if seeds().count() >= 40 && calls_per_run() >= 1_500 {
        assert!(total.calls >= 50_000, "{total:?}");
        assert!(total.steps >= 1_000, "{total:?}");
        assert!(
            total.discard >= 10 && total.resealed_accepted >= 10,
            "{total:?}"
        );
        assert!(total.error >= 1_000, "{total:?}");
        assert!(total.replays >= 50, "{total:?}");
    }
}
