//! The fuzzer's bytes decoded into a sequence of FMI 3.0 co-simulation calls on the wing FMU, by the
//! same interpreter as the randomised tests of `fmus/wing/tests/harness` (see `calls.rs`).
//!
//! `cargo +nightly fuzz run fmi3_calls` (from `fuzz/`).

#![no_main]

include!("calls.rs");

libfuzzer_sys::fuzz_target!(|data: &[u8]| run::<harness::fmi3::Fmi3Cs>(data));
