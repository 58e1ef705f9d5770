// Included by every fuzz target (`include!`): the harness of the wing FMU's tests
// (`fmus/wing/tests/harness`, with the master helpers it uses), and one run of its call
// interpreter over the fuzzer's bytes for the target's version and interface. Any panic (one
// the FMU catches at its C boundary included, since libfuzzer's panic hook aborts first),
// crash, sanitizer report or violated check is a finding.

#[path = "../../fmus/wing/tests/master2/mod.rs"]
mod master2;

#[path = "../../fmus/wing/tests/master3/mod.rs"]
mod master3;

#[path = "../../fmus/wing/tests/harness/mod.rs"]
mod harness;

/// At most this many operations per input: longer inputs add nothing a sequence of shorter
/// ones cannot reach, and keep the executions per second up.
const OPERATIONS: usize = 400;

/// The fuzzer's bytes as one sequence of calls through interface `I`.
fn run<I: harness::Interface>(data: &[u8]) {
    let mut calls = harness::Calls::<I>::new();
    calls.run(&mut harness::Source::bytes(data), OPERATIONS);
}
