//! The fuzzer's bytes decoded into a sequence of FMI 3.0 calls on the wing FMU, by the same
//! interpreter as `fmus/wing/tests/random_calls.rs` (`call_sequence3`). As `fmi2_calls`.
//!
//! `cargo +nightly fuzz run fmi3_calls` (from `fuzz/`).

#![no_main]

#[path = "../../fmus/wing/tests/master2/mod.rs"]
mod master2;

#[path = "../../fmus/wing/tests/master3/mod.rs"]
mod master3;

#[path = "../../fmus/wing/tests/call_sequence/mod.rs"]
mod call_sequence;

#[path = "../../fmus/wing/tests/call_sequence3/mod.rs"]
mod call_sequence3;

use libfuzzer_sys::fuzz_target;

/// At most this many operations per input (see `fmi2_calls`).
const OPERATIONS: usize = 400;

fuzz_target!(|data: &[u8]| {
    let mut calls = call_sequence3::Calls3::new();
    calls.run(&mut call_sequence::Source::bytes(data), OPERATIONS);
});
