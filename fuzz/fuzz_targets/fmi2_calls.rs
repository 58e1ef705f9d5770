//! The fuzzer's bytes decoded into a sequence of FMI 2.0 co-simulation calls on the wing FMU,
//! by the same interpreter as the randomised test `fmus/wing/tests/random_calls.rs`
//! (`fmus/wing/tests/harness`): any panic (one the FMU catches at its C boundary included,
//! since libfuzzer's panic hook aborts first), crash, sanitizer report or violated check is a
//! finding.
//!
//! `cargo +nightly fuzz run fmi2_calls` (from `fuzz/`).

#![no_main]

#[path = "../../fmus/wing/tests/master2/mod.rs"]
mod master2;

#[path = "../../fmus/wing/tests/master3/mod.rs"]
mod master3;

#[path = "../../fmus/wing/tests/harness/mod.rs"]
mod harness;

use harness::{fmi2::Fmi2Cs, Calls, Source};
use libfuzzer_sys::fuzz_target;

/// At most this many operations per input: longer inputs add nothing a sequence of shorter
/// ones cannot reach, and keep the executions per second up.
const OPERATIONS: usize = 400;

fuzz_target!(|data: &[u8]| {
    let mut calls = Calls::<Fmi2Cs>::new();
    calls.run(&mut Source::bytes(data), OPERATIONS);
});
