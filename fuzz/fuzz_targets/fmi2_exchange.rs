//! The fuzzer's bytes decoded into a sequence of FMI 2.0 Model Exchange calls on the wing FMU, by the
//! same interpreter as the randomised tests of `fmus/wing/tests/harness` (see `calls.rs`).
//!
//! `cargo +nightly fuzz run fmi2_exchange` (from `fuzz/`).

#![no_main]

include!("calls.rs");

libfuzzer_sys::fuzz_target!(|data: &[u8]| run::<harness::fmi2::Fmi2Me>(data));
