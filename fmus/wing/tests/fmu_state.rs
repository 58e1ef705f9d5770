//! FMU state through both C APIs, FMI 2.0 and FMI 3.0: save, roll back and replay bit for bit;
//! serialize into bytes that a fresh instance in another process continues from (through
//! either version); refuse bytes that are not a state of this FMU, whatever was done to them.
//!
//! Every test runs through each version's API ([`both_versions::Fmu`]).

mod both_versions;
mod harness;
mod master2;
mod master3;
mod packaged;

use aeroelastic_wing_fmu::WingFmu;
use both_versions::{instantiate, output_bits, start, Case, Fmu, State, Version, VERSIONS};
use fmi_tandem::fmu_state::{fnv1a_64, FORMAT_VERSION};
use fmi_tandem::Status;
use std::ptr::null_mut;

/// Communication step (s).
const H: f64 = 1e-3;

/// The Fig. 8 limit cycle, with the given solver and aerodynamics.
fn fig8(solver: i32, aero_model: i32) -> Case<'static> {
    Case {
        solver,
        aero_model,
        reals: &[("xi", 0.09), ("zeta", 50.0)],
        airspeed: 15.0,
    }
}

/// No wind, a sticky pitch bearing: the pitch sticks early while the plunge still moves.
fn sticking(solver: i32) -> Case<'static> {
    Case {
        solver,
        aero_model: 1,
        reals: &[("mu_alpha", 0.6)],
        airspeed: 0.0,
    }
}

/// An instance of `case` through `version` run `k` steps from t = 0, and its state saved there.
fn saved_after(version: Version, case: Case, k: usize) -> (Box<dyn Fmu>, State) {
    let c = start(version, case);
    run(&*c, 0, k);
    let mut state: State = null_mut();
    get_state(&*c, &mut state);
    (c, state)
}

/// Steps `n` times from step index `k0` and returns the outputs after each step, as bits.
fn run(c: &dyn Fmu, k0: usize, n: usize) -> Vec<[u64; 8]> {
    (k0..k0 + n)
        .map(|k| {
            assert_ne!(c.step(k as f64 * H, H), Status::Error, "step {k}");
            output_bits(c)
        })
        .collect()
}

fn get_state(c: &dyn Fmu, state: &mut State) {
    assert_eq!(c.get_state(state), Status::Ok);
}

fn serialize(c: &dyn Fmu, state: State) -> Vec<u8> {
    let mut size = 0;
    assert_eq!(c.serialized_size(state, &mut size), Status::Ok);
    let mut bytes = vec![0u8; size];
    assert_eq!(c.serialize_into(state, &mut bytes), Status::Ok);
    bytes
}

/// Saves at step `k1`, runs `n` steps, restores, runs them again: the same bits.
fn assert_replays(version: Version, case: Case, k1: usize, n: usize) {
    let (c, mut state) = saved_after(version, case, k1);
    let first = run(&*c, k1, n);
    assert_eq!(c.set_state(state), Status::Ok);
    let (_, y) = c.get_real("y"); // reading is allowed after a restore
    assert!(y.is_finite());
    let second = run(&*c, k1, n);
    assert_eq!(first, second, "{version:?}, {case:?}");
    assert_eq!(c.free_state(&mut state), Status::Ok);
    assert!(state.is_null(), "FreeFMUState sets the state to NULL");
}

#[test]
fn a_restored_state_replays_bit_for_bit_with_every_solver_and_aerodynamic_model() {
    for version in VERSIONS {
        for solver in [1, 2] {
            for aero_model in [1, 2] {
                // 1003 steps: Houbolt saved in the middle of its history, not at a restart.
                assert_replays(version, fig8(solver, aero_model), 1003, 700);
            }
        }
        // Dynamic stall (RK4 only): its two states and its polar are in the state too.
        assert_replays(version, fig8(1, 3), 1003, 700);
    }
}

#[test]
fn a_state_saved_while_the_pitch_is_stuck_replays_bit_for_bit() {
    for version in VERSIONS {
        for solver in [1, 2] {
            let c = start(version, sticking(solver));
            // Find a step at which the pitch is stuck (rate exactly 0) while the plunge moves.
            let stuck_at = (0..4000)
                .find(|&k| {
                    c.step(k as f64 * H, H);
                    let (_, pitch_rate) = c.get_real("alpha_dot");
                    let (_, plunge_rate) = c.get_real("y_dot");
                    pitch_rate == 0.0 && plunge_rate != 0.0
                })
                .expect("the sticky bearing holds the pitch while the carriage moves");
            drop(c);
            assert_replays(version, sticking(solver), stuck_at + 1, 1500);
        }
    }
}

#[test]
fn get_fmu_state_on_an_existing_state_overwrites_it() {
    for version in VERSIONS {
        let (c, mut state) = saved_after(version, fig8(2, 1), 100);
        let early = serialize(&*c, state);
        run(&*c, 100, 100);
        let pointer = state;
        get_state(&*c, &mut state);
        assert_eq!(
            state, pointer,
            "{version:?}: the same state object is reused"
        );
        let late = serialize(&*c, state);
        assert_ne!(early, late);
        let expected = run(&*c, 200, 50);
        assert_eq!(c.set_state(state), Status::Ok);
        assert_eq!(run(&*c, 200, 50), expected);
        c.free_state(&mut state);
    }
}

/// The environment variables that turn [`continue_from_serialized_state`] into the child of
/// [`a_serialized_state_continues_bit_for_bit_in_another_process`]: the directory it works in,
/// and the FMI version it continues through.
const CHILD_DIR: &str = "AEROELASTIC_STATE_CHILD_DIR";
const CHILD_VERSION: &str = "AEROELASTIC_STATE_CHILD_VERSION";

#[test]
fn a_serialized_state_continues_bit_for_bit_in_another_process() {
    // Saved and continued through the same version, and across versions: the bytes are the
    // layer's, the same for both APIs.
    let runs = [
        (Version::Fmi2, Version::Fmi2, (1, 1)),
        (Version::Fmi2, Version::Fmi2, (2, 2)),
        (Version::Fmi3, Version::Fmi3, (1, 1)),
        (Version::Fmi3, Version::Fmi3, (2, 2)),
        (Version::Fmi2, Version::Fmi3, (2, 2)),
        (Version::Fmi3, Version::Fmi2, (2, 1)),
        (Version::Fmi2, Version::Fmi3, (1, 3)),
    ];
    for (saved_by, continued_by, (solver, aero_model)) in runs {
        let (c, mut state) = saved_after(saved_by, fig8(solver, aero_model), 1003);
        let bytes = serialize(&*c, state);
        let expected = run(&*c, 1003, 500);
        c.free_state(&mut state);

        let dir = std::env::temp_dir().join(format!(
            "aeroelastic-state-{}-{saved_by:?}-{continued_by:?}-{solver}{aero_model}",
            std::process::id()
        ));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("state.bin"), &bytes).unwrap();
        let child = std::process::Command::new(std::env::current_exe().unwrap())
            .args([
                "--exact",
                "continue_from_serialized_state",
                "--ignored",
                "--nocapture",
            ])
            .env(CHILD_DIR, &dir)
            .env(CHILD_VERSION, format!("{continued_by:?}"))
            .output()
            .expect("the test binary runs again");
        assert!(
            child.status.success(),
            "child failed: {}",
            String::from_utf8_lossy(&child.stdout)
        );
        let continued = std::fs::read(dir.join("outputs.bin")).expect("the child wrote its run");
        let continued: Vec<[u64; 8]> = continued
            .chunks_exact(64)
            .map(|row| {
                std::array::from_fn(|i| {
                    u64::from_le_bytes(row[8 * i..8 * i + 8].try_into().unwrap())
                })
            })
            .collect();
        assert_eq!(
            continued, expected,
            "saved by {saved_by:?}, continued by {continued_by:?}, solver {solver}, \
             aero_model {aero_model}"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

/// The child process: a fresh instance that has never stepped deserializes the state, continues
/// 500 steps and writes its outputs. Run only by the test above.
#[test]
#[ignore = "the child process of a_serialized_state_continues_bit_for_bit_in_another_process"]
fn continue_from_serialized_state() {
    let dir = std::path::PathBuf::from(std::env::var_os(CHILD_DIR).expect("run by the parent"));
    let version = match std::env::var(CHILD_VERSION).as_deref() {
        Ok("Fmi3") => Version::Fmi3,
        _ => Version::Fmi2,
    };
    let bytes = std::fs::read(dir.join("state.bin")).unwrap();
    let c = instantiate(version);
    let mut state: State = null_mut();
    assert_eq!(
        c.deserialize(&bytes, &mut state),
        Status::Ok,
        "{:?}",
        c.messages()
    );
    assert_eq!(c.set_state(state), Status::Ok);
    c.free_state(&mut state);
    let rows = run(&*c, 1003, 500);
    let flat: Vec<u8> = rows
        .iter()
        .flatten()
        .flat_map(|x| x.to_le_bytes())
        .collect();
    std::fs::write(dir.join("outputs.bin"), flat).unwrap();
}

/// Tries to deserialize `bytes` in a fresh instance: the status and the messages logged.
fn deserialize(version: Version, bytes: &[u8]) -> (Status, Vec<String>) {
    let c = instantiate(version);
    let mut state: State = null_mut();
    let status = c.deserialize(bytes, &mut state);
    if !state.is_null() {
        c.free_state(&mut state);
    }
    (status, c.messages())
}

fn saved_bytes(version: Version) -> Vec<u8> {
    let (c, mut state) = saved_after(version, fig8(2, 2), 123);
    let bytes = serialize(&*c, state);
    c.free_state(&mut state);
    bytes
}

fn assert_refused(version: Version, bytes: &[u8], reason: &str, what: &str) {
    let (status, messages) = deserialize(version, bytes);
    assert_eq!(status, Status::Error, "{version:?}: {what} was accepted");
    let function = instantiate(version).deserialize_function();
    assert!(
        messages
            .iter()
            .any(|m| m.contains(function) && m.contains(reason)),
        "{version:?}, {what}: {messages:?}"
    );
}

#[test]
fn the_saved_bytes_deserialize() {
    for version in VERSIONS {
        let (status, messages) = deserialize(version, &saved_bytes(version));
        assert_eq!(status, Status::Ok, "{version:?}: {messages:?}");
    }
}

#[test]
fn every_flipped_byte_is_refused_with_a_message() {
    for version in VERSIONS {
        let bytes = saved_bytes(version);
        for at in 0..bytes.len() {
            for flip in [0x01, 0x80, 0xff] {
                let mut corrupted = bytes.clone();
                corrupted[at] ^= flip;
                assert_refused(
                    version,
                    &corrupted,
                    "not a state of this FMU",
                    &format!("byte {at} ^ {flip:#x}"),
                );
            }
        }
    }
}

#[test]
fn every_truncation_and_extension_is_refused_with_a_message() {
    for version in VERSIONS {
        let bytes = saved_bytes(version);
        for length in 0..bytes.len() {
            assert_refused(
                version,
                &bytes[..length],
                "not a state of this FMU",
                &format!("{length} bytes"),
            );
        }
        let mut longer = bytes.clone();
        longer.push(0);
        assert_refused(version, &longer, "truncated or extended", "one byte more");
    }
}

/// Rewrites the checksum, as a writer of another format or model would have.
fn resealed(mut body: Vec<u8>) -> Vec<u8> {
    let length = (body.len() + 8) as u32;
    body[12..16].copy_from_slice(&length.to_le_bytes());
    let checksum = fnv1a_64(&body);
    body.extend_from_slice(&checksum.to_le_bytes());
    body
}

fn body(bytes: &[u8]) -> Vec<u8> {
    bytes[..bytes.len() - 8].to_vec()
}

/// Each version's saved bytes with their body changed by `edit` and resealed: refused with
/// `reason` in the message.
fn assert_resealed_refused(edit: impl Fn(&mut [u8]), reason: &str, what: &str) {
    for version in VERSIONS {
        let mut other = body(&saved_bytes(version));
        edit(&mut other);
        assert_refused(version, &resealed(other), reason, what);
    }
}

#[test]
fn another_format_version_is_refused_with_a_message() {
    let edit = |other: &mut [u8]| {
        other[8..12].copy_from_slice(&(FORMAT_VERSION + 1).to_le_bytes());
    };
    assert_resealed_refused(edit, "format version 2", "version 2");
}

#[test]
fn another_models_state_is_refused_with_a_message() {
    let edit = |other: &mut [u8]| {
        let name = b"AeroelasticWing";
        let at = other.windows(name.len()).position(|w| w == name).unwrap();
        other[at..at + name.len()].copy_from_slice(b"PitchController");
    };
    assert_resealed_refused(edit, "model \"PitchController\"", "another model");
}

#[test]
fn another_interfaces_state_is_refused_with_a_message() {
    let edit = |other: &mut [u8]| {
        let token = fmi_tandem::variables::token::<WingFmu>();
        let at = other
            .windows(token.len())
            .position(|w| w == token.as_bytes())
            .unwrap();
        other[at + 1] = if other[at + 1] == b'0' { b'1' } else { b'0' };
    };
    assert_resealed_refused(edit, "instantiation token", "another token");
}

#[test]
fn a_resealed_nonsense_payload_is_refused_with_a_message() {
    for version in VERSIONS {
        let mut other = body(&saved_bytes(version));
        let payload_end = other.len();
        // Past the header and token: overwrite the payload's end with 0xff, reseal.
        for b in &mut other[payload_end - 40..payload_end] {
            *b = 0xff;
        }
        let (status, messages) = deserialize(version, &resealed(other));
        assert_eq!(status, Status::Error);
        assert!(
            messages
                .iter()
                .any(|m| m.contains("payload") || m.contains("inconsistent")),
            "{version:?}: {messages:?}"
        );
    }
}

#[test]
fn a_pointer_that_is_not_a_state_is_refused() {
    for version in VERSIONS {
        let c = start(version, fig8(1, 1));
        let mut bogus = [0u64; 8];
        assert_eq!(c.set_state(bogus.as_mut_ptr().cast()), Status::Error);
        assert_eq!(c.set_state(null_mut()), Status::Error);
        assert!(c.logged("is not a state of this instance"), "{version:?}");
    }
}

#[test]
fn a_state_moves_to_another_instance_serialized_and_back_to_initialization() {
    // Saved in initialization mode (after parameters were set), restored into an instance that
    // has stepped: it is back in initialization mode with those parameters. A state belongs to
    // the instance that made it (which frees it with itself), so the other instance refuses
    // the pointer and takes the serialized bytes.
    for version in VERSIONS {
        let a = instantiate(version);
        a.set_real("zeta", 50.0);
        assert_eq!(a.enter_initialization(), Status::Ok);
        let mut state: State = null_mut();
        get_state(&*a, &mut state);
        let b = start(version, fig8(1, 1));
        run(&*b, 0, 10);
        assert_eq!(b.set_state(state), Status::Error, "{version:?}");
        assert!(b.logged("made by another instance"), "{version:?}");
        let mut free_of_b = state;
        assert_eq!(b.free_state(&mut free_of_b), Status::Error, "{version:?}");
        let bytes = serialize(&*a, state);
        a.free_state(&mut state);
        assert_eq!(b.deserialize(&bytes, &mut state), Status::Ok);
        assert_eq!(b.set_state(state), Status::Ok);
        assert_eq!(
            b.step(0.0, H),
            Status::Error,
            "{version:?}: not in step mode"
        );
        assert_eq!(b.exit_initialization(), Status::Ok);
        b.free_state(&mut state);
        assert_eq!(b.get_real("zeta"), (Status::Ok, 50.0));
        assert_eq!(b.step(0.0, H), Status::Ok);
    }
}

#[test]
fn serialized_state_size_and_timing() {
    // Printed for the record (cargo test -- --nocapture); the medians are in the closing note.
    for version in VERSIONS {
        let c = start(version, fig8(2, 2));
        run(&*c, 0, 1000);
        let mut state: State = null_mut();
        let median = |f: &mut dyn FnMut()| {
            let mut times: Vec<f64> = (0..201)
                .map(|_| {
                    let t = std::time::Instant::now();
                    f();
                    t.elapsed().as_secs_f64()
                })
                .collect();
            times.sort_by(f64::total_cmp);
            times[100]
        };
        let save = median(&mut || get_state(&*c, &mut state));
        let restore = median(&mut || {
            c.set_state(state);
        });
        let bytes = serialize(&*c, state);
        let encode = median(&mut || {
            serialize(&*c, state);
        });
        let decode = median(&mut || {
            let mut decoded: State = null_mut();
            assert_eq!(c.deserialize(&bytes, &mut decoded), Status::Ok);
            c.free_state(&mut decoded);
        });
        println!(
            "{version:?} state (Houbolt, unsteady): {} bytes serialized; median get {:.2} us, \
             set {:.2} us, serialize {:.2} us, deserialize {:.2} us",
            bytes.len(),
            save * 1e6,
            restore * 1e6,
            encode * 1e6,
            decode * 1e6
        );
        assert!(bytes.len() < 4096, "a state is a few hundred bytes");
        c.free_state(&mut state);
    }
}
