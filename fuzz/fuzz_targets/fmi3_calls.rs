//! The fuzzer's bytes decoded into a sequence of FMI 3.0 co-simulation calls on the wing FMU,
//! by the same interpreter as `fmus/wing/tests/random_calls.rs` (`fmus/wing/tests/harness`).
//! As `fmi2_calls`.
//!
//! `cargo +nightly fuzz run fmi3_calls` (from `fuzz/`).

#![no_main]

#[path = "../../fmus/wing/tests/master2/mod.rs"]
mod master2;

#[path = "../../fmus/wing/tests/master3/mod.rs"]
mod master3;

#[path = "../../fmus/wing/tests/harness/mod.rs"]
mod harness;

use harness::{fmi3::Fmi3Cs, Calls, Source};
use libfuzzer_sys::fuzz_target;

/// At most this many operations per input (see `fmi2_calls`).
const OPERATIONS: usize = 400;

fuzz_target!(|data: &[u8]| {
    let mut calls = Calls::<Fmi3Cs>::new();
    calls.run(&mut Source::bytes(data), OPERATIONS);
});
