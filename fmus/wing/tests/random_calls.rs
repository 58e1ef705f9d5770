//! Randomised call sequences over the C APIs (issue 8), one test per FMI version and interface:
//! thousands of calls of random functions with random, nonsense and hostile arguments on a few
//! instances, checked after each call as `harness::calls` describes (no crash, no panic, only
//! the statuses FMI allows, every refusal logged, finite values after every accepted step).
//!
//! The generator is seeded, so a failure names its seed and replays: `ROBUST_SEEDS=first..last`
//! (or one seed) chooses the runs, `ROBUST_CALLS` the calls per run.

mod harness;
mod master2;
mod master3;

use harness::calls::count_panics;
use harness::fmi2::{Fmi2Cs, Fmi2Me};
use harness::fmi3::{Fmi3Cs, Fmi3Me};
use harness::{Calls, Interface, Report, Source};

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

/// Runs every seed through interface `I`, naming the seed of a failure, and returns the sum.
fn over_seeds<I: Interface>() -> Report {
    count_panics();
    let mut total = Report::default();
    let started = std::time::Instant::now();
    for seed in seeds() {
        let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            let mut calls = Calls::<I>::new();
            calls.run(&mut Source::seeded(seed), calls_per_run());
            calls.report
        }));
        match result {
            Ok(report) => total += report,
            Err(e) => {
                eprintln!(
                    "{}: seed {seed} failed (replay: ROBUST_SEEDS={seed})",
                    I::NAME
                );
                std::panic::resume_unwind(e);
            }
        }
    }
    eprintln!(
        "{}: {total:?} in {:.1} s",
        I::NAME,
        started.elapsed().as_secs_f64()
    );
    total
}

#[test]
fn random_fmi2_call_sequences_are_answered_as_fmi_allows() {
    assert_coverage(over_seeds::<Fmi2Cs>());
}

#[test]
fn random_fmi3_call_sequences_are_answered_as_fmi_allows() {
    assert_coverage(over_seeds::<Fmi3Cs>());
}

#[test]
fn random_fmi2_model_exchange_call_sequences_are_answered_as_fmi_allows() {
    assert_exchange_coverage(over_seeds::<Fmi2Me>());
}

#[test]
fn random_fmi3_model_exchange_call_sequences_are_answered_as_fmi_allows() {
    assert_exchange_coverage(over_seeds::<Fmi3Me>());
}

/// Model Exchange has no steps (DoStep is refused): the run must have made calls, accepted
/// and refused, and replayed states.
fn assert_exchange_coverage(total: Report) {
    if seeds().count() >= 40 && calls_per_run() >= 1_500 {
        assert!(total.calls >= 50_000, "{total:?}");
        assert!(total.ok >= 10_000 && total.error >= 1_000, "{total:?}");
        assert!(total.steps == 0, "{total:?}");
        assert!(
            total.replays >= 50 && total.resealed_accepted >= 10,
            "{total:?}"
        );
    }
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
