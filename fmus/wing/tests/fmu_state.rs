//! FMU state through the FMI 2.0 C API: save, roll back and replay bit for bit; serialize into
//! bytes that a fresh instance in another process continues from; refuse bytes that are not a
//! state of this FMU, whatever was done to them.

mod master2;

use aeroelastic_wing_fmu::fmi2_exports::*;
use aeroelastic_wing_fmu::WingFmu;
use fmi_export::fmi2::*;
use fmi_export::fmu_state::{fnv1a_64, FORMAT_VERSION};
use master2::{vr, Instance, Master};
use std::ptr::null_mut;

/// The outputs compared bit for bit.
const OUTPUTS: [&str; 8] = [
    "y",
    "alpha",
    "y_dot",
    "alpha_dot",
    "y_ddot",
    "alpha_ddot",
    "lift",
    "moment",
];

/// Communication step (s).
const H: f64 = 1e-3;

/// A case: solver and aerodynamic model (enumeration values), and extra Real parameters.
#[derive(Debug, Clone, Copy)]
struct Case {
    solver: i32,
    aero_model: i32,
    reals: &'static [(&'static str, f64)],
    airspeed: f64,
}

/// The Fig. 8 limit cycle, with the given solver and aerodynamics.
fn fig8(solver: i32, aero_model: i32) -> Case {
    Case {
        solver,
        aero_model,
        reals: &[("xi", 0.09), ("zeta", 50.0)],
        airspeed: 15.0,
    }
}

/// No wind, a sticky pitch bearing: the pitch sticks early while the plunge still moves.
fn sticking(solver: i32) -> Case {
    Case {
        solver,
        aero_model: 1,
        reals: &[("mu_alpha", 0.6)],
        airspeed: 0.0,
    }
}

fn start(master: &Master, case: Case) -> Instance {
    let c = master.instantiate();
    unsafe {
        for &(name, value) in case.reals {
            assert_eq!(c.set_real(name, value), fmi2Status::fmi2OK, "{name}");
        }
        let enums = [vr("solver"), vr("aero_model")];
        let values = [case.solver, case.aero_model];
        assert_eq!(
            fmi2SetInteger(c.0, enums.as_ptr(), 2, values.as_ptr()),
            fmi2Status::fmi2OK
        );
    }
    assert_ne!(c.initialize(), fmi2Status::fmi2Error);
    assert_eq!(c.set_real("V_inf", case.airspeed), fmi2Status::fmi2OK);
    c
}

fn outputs(c: &Instance) -> [u64; 8] {
    let vrs = OUTPUTS.map(vr);
    let mut values = [f64::NAN; 8];
    let status = unsafe { fmi2GetReal(c.0, vrs.as_ptr(), 8, values.as_mut_ptr()) };
    assert_eq!(status, fmi2Status::fmi2OK);
    values.map(f64::to_bits)
}

/// Steps `n` times from step index `k0` and returns the outputs after each step, as bits.
fn run(c: &Instance, k0: usize, n: usize) -> Vec<[u64; 8]> {
    (k0..k0 + n)
        .map(|k| {
            assert_ne!(c.step(k as f64 * H, H), fmi2Status::fmi2Error, "step {k}");
            outputs(c)
        })
        .collect()
}

fn get_state(c: &Instance, state: &mut fmi2FMUstate) {
    assert_eq!(unsafe { fmi2GetFMUstate(c.0, state) }, fmi2Status::fmi2OK);
}

fn serialize(c: &Instance, state: fmi2FMUstate) -> Vec<u8> {
    let mut size = 0;
    unsafe {
        assert_eq!(
            fmi2SerializedFMUstateSize(c.0, state, &mut size),
            fmi2Status::fmi2OK
        );
        let mut bytes = vec![0u8; size];
        assert_eq!(
            fmi2SerializeFMUstate(c.0, state, bytes.as_mut_ptr().cast(), size),
            fmi2Status::fmi2OK
        );
        bytes
    }
}

/// Saves at step `k1`, runs `n` steps, restores, runs them again: the same bits.
fn assert_replays(case: Case, k1: usize, n: usize) {
    let master = Master::new();
    let c = start(&master, case);
    run(&c, 0, k1);
    let mut state: fmi2FMUstate = null_mut();
    get_state(&c, &mut state);
    let first = run(&c, k1, n);
    assert_eq!(unsafe { fmi2SetFMUstate(c.0, state) }, fmi2Status::fmi2OK);
    let (_, time) = c.get_real("y"); // reading is allowed after a restore
    assert!(time.is_finite());
    let second = run(&c, k1, n);
    assert_eq!(first, second, "{case:?}");
    assert_eq!(
        unsafe { fmi2FreeFMUstate(c.0, &mut state) },
        fmi2Status::fmi2OK
    );
    assert!(state.is_null(), "fmi2FreeFMUstate sets the state to NULL");
}

#[test]
fn a_restored_state_replays_bit_for_bit_with_every_solver_and_aerodynamic_model() {
    for solver in [1, 2] {
        for aero_model in [1, 2] {
            // 1003 steps: Houbolt saved in the middle of its history, not at a restart.
            assert_replays(fig8(solver, aero_model), 1003, 700);
        }
    }
}

#[test]
fn a_state_saved_while_the_pitch_is_stuck_replays_bit_for_bit() {
    for solver in [1, 2] {
        let master = Master::new();
        let c = start(&master, sticking(solver));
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
        assert_replays(sticking(solver), stuck_at + 1, 1500);
    }
}

#[test]
fn get_fmu_state_on_an_existing_state_overwrites_it() {
    let master = Master::new();
    let c = start(&master, fig8(2, 1));
    run(&c, 0, 100);
    let mut state: fmi2FMUstate = null_mut();
    get_state(&c, &mut state);
    let early = serialize(&c, state);
    run(&c, 100, 100);
    let pointer = state;
    get_state(&c, &mut state);
    assert_eq!(state, pointer, "the same state object is reused");
    let late = serialize(&c, state);
    assert_ne!(early, late);
    let expected = run(&c, 200, 50);
    unsafe { fmi2SetFMUstate(c.0, state) };
    assert_eq!(run(&c, 200, 50), expected);
    unsafe { fmi2FreeFMUstate(c.0, &mut state) };
}

/// The environment variable that turns [`continue_from_serialized_state`] into the child of
/// [`a_serialized_state_continues_bit_for_bit_in_another_process`]: the directory it works in.
const CHILD_DIR: &str = "AEROELASTIC_STATE_CHILD_DIR";

#[test]
fn a_serialized_state_continues_bit_for_bit_in_another_process() {
    for (solver, aero_model) in [(1, 1), (2, 2)] {
        let master = Master::new();
        let c = start(&master, fig8(solver, aero_model));
        run(&c, 0, 1003);
        let mut state: fmi2FMUstate = null_mut();
        get_state(&c, &mut state);
        let bytes = serialize(&c, state);
        let expected = run(&c, 1003, 500);
        unsafe { fmi2FreeFMUstate(c.0, &mut state) };

        let dir = std::env::temp_dir().join(format!(
            "aeroelastic-state-{}-{solver}{aero_model}",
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
            "solver {solver}, aero_model {aero_model}"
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
    let bytes = std::fs::read(dir.join("state.bin")).unwrap();
    let master = Master::new();
    let c = master.instantiate();
    let mut state: fmi2FMUstate = null_mut();
    unsafe {
        assert_eq!(
            fmi2DeSerializeFMUstate(c.0, bytes.as_ptr().cast(), bytes.len(), &mut state),
            fmi2Status::fmi2OK,
            "{:?}",
            master.messages()
        );
        assert_eq!(fmi2SetFMUstate(c.0, state), fmi2Status::fmi2OK);
        fmi2FreeFMUstate(c.0, &mut state);
    }
    let rows = run(&c, 1003, 500);
    let flat: Vec<u8> = rows
        .iter()
        .flatten()
        .flat_map(|x| x.to_le_bytes())
        .collect();
    std::fs::write(dir.join("outputs.bin"), flat).unwrap();
}

/// Tries to deserialize `bytes`: the status and the messages logged.
fn deserialize(bytes: &[u8]) -> (fmi2Status, Vec<String>) {
    let master = Master::new();
    let c = master.instantiate();
    let mut state: fmi2FMUstate = null_mut();
    let status =
        unsafe { fmi2DeSerializeFMUstate(c.0, bytes.as_ptr().cast(), bytes.len(), &mut state) };
    if !state.is_null() {
        unsafe { fmi2FreeFMUstate(c.0, &mut state) };
    }
    (status, master.messages())
}

fn saved_bytes() -> Vec<u8> {
    let master = Master::new();
    let c = start(&master, fig8(2, 2));
    run(&c, 0, 123);
    let mut state: fmi2FMUstate = null_mut();
    get_state(&c, &mut state);
    let bytes = serialize(&c, state);
    unsafe { fmi2FreeFMUstate(c.0, &mut state) };
    bytes
}

fn assert_refused(bytes: &[u8], reason: &str, what: &str) {
    let (status, messages) = deserialize(bytes);
    assert_eq!(status, fmi2Status::fmi2Error, "{what} was accepted");
    assert!(
        messages
            .iter()
            .any(|m| m.contains("fmi2DeSerializeFMUstate") && m.contains(reason)),
        "{what}: {messages:?}"
    );
}

#[test]
fn the_saved_bytes_deserialize() {
    let (status, messages) = deserialize(&saved_bytes());
    assert_eq!(status, fmi2Status::fmi2OK, "{messages:?}");
}

#[test]
fn every_flipped_byte_is_refused_with_a_message() {
    let bytes = saved_bytes();
    for at in 0..bytes.len() {
        for flip in [0x01, 0x80, 0xff] {
            let mut corrupted = bytes.clone();
            corrupted[at] ^= flip;
            assert_refused(
                &corrupted,
                "not a state of this FMU",
                &format!("byte {at} ^ {flip:#x}"),
            );
        }
    }
}

#[test]
fn every_truncation_and_extension_is_refused_with_a_message() {
    let bytes = saved_bytes();
    for length in 0..bytes.len() {
        assert_refused(
            &bytes[..length],
            "not a state of this FMU",
            &format!("{length} bytes"),
        );
    }
    let mut longer = bytes.clone();
    longer.push(0);
    assert_refused(&longer, "truncated or extended", "one byte more");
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

#[test]
fn another_format_version_is_refused_with_a_message() {
    let mut other = body(&saved_bytes());
    other[8..12].copy_from_slice(&(FORMAT_VERSION + 1).to_le_bytes());
    assert_refused(&resealed(other), "format version 2", "version 2");
}

#[test]
fn another_models_state_is_refused_with_a_message() {
    let mut other = body(&saved_bytes());
    let name = b"AeroelasticWing";
    let at = other.windows(name.len()).position(|w| w == name).unwrap();
    other[at..at + name.len()].copy_from_slice(b"PitchController");
    assert_refused(
        &resealed(other),
        "model \"PitchController\"",
        "another model",
    );
}

#[test]
fn another_interfaces_state_is_refused_with_a_message() {
    let mut other = body(&saved_bytes());
    let token = fmi_export::variables::token::<WingFmu>();
    let at = other
        .windows(token.len())
        .position(|w| w == token.as_bytes())
        .unwrap();
    other[at + 1] = if other[at + 1] == b'0' { b'1' } else { b'0' };
    assert_refused(&resealed(other), "instantiation token", "another token");
}

#[test]
fn a_resealed_nonsense_payload_is_refused_with_a_message() {
    let bytes = saved_bytes();
    let mut other = body(&bytes);
    let payload_end = other.len();
    // Past the header and token: overwrite the payload's end with 0xff, reseal.
    for b in &mut other[payload_end - 40..payload_end] {
        *b = 0xff;
    }
    let (status, messages) = deserialize(&resealed(other));
    assert_eq!(status, fmi2Status::fmi2Error);
    assert!(
        messages
            .iter()
            .any(|m| m.contains("payload") || m.contains("inconsistent")),
        "{messages:?}"
    );
}

#[test]
fn a_pointer_that_is_not_a_state_is_refused() {
    let master = Master::new();
    let c = start(&master, fig8(1, 1));
    let mut bogus = [0u64; 8];
    let status = unsafe { fmi2SetFMUstate(c.0, bogus.as_mut_ptr().cast()) };
    assert_eq!(status, fmi2Status::fmi2Error);
    assert_eq!(
        unsafe { fmi2SetFMUstate(c.0, null_mut()) },
        fmi2Status::fmi2Error
    );
    assert!(master.logged("is not a state of this FMU"));
}

#[test]
fn a_state_restores_into_another_instance_and_back_to_initialization() {
    // Saved in initialization mode (after parameters were set), restored into an instance that
    // has stepped: it is back in initialization mode with those parameters.
    let master = Master::new();
    let a = master.instantiate();
    a.set_real("zeta", 50.0);
    unsafe {
        fmi2SetupExperiment(a.0, 0, 0.0, 0.0, 0, 0.0);
        fmi2EnterInitializationMode(a.0);
    }
    let mut state: fmi2FMUstate = null_mut();
    get_state(&a, &mut state);
    let b = start(&master, fig8(1, 1));
    run(&b, 0, 10);
    unsafe {
        assert_eq!(fmi2SetFMUstate(b.0, state), fmi2Status::fmi2OK);
        assert_eq!(c_do_step(&b), fmi2Status::fmi2Error, "not in step mode");
        assert_eq!(fmi2ExitInitializationMode(b.0), fmi2Status::fmi2OK);
        fmi2FreeFMUstate(a.0, &mut state);
    }
    assert_eq!(b.get_real("zeta"), (fmi2Status::fmi2OK, 50.0));
    assert_eq!(b.step(0.0, H), fmi2Status::fmi2OK);
}

fn c_do_step(c: &Instance) -> fmi2Status {
    c.step(0.0, H)
}

#[test]
fn serialized_state_size_and_timing() {
    // Printed for the record (cargo test -- --nocapture); the medians are in the closing note.
    let master = Master::new();
    let c = start(&master, fig8(2, 2));
    run(&c, 0, 1000);
    let mut state: fmi2FMUstate = null_mut();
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
    let save = median(&mut || get_state(&c, &mut state));
    let restore = median(&mut || unsafe {
        fmi2SetFMUstate(c.0, state);
    });
    let bytes = serialize(&c, state);
    let encode = median(&mut || {
        serialize(&c, state);
    });
    let decode = median(&mut || {
        deserialize_quiet(&c, &bytes);
    });
    println!(
        "FMI 2.0 state (Houbolt, unsteady): {} bytes serialized; median get {:.2} us, set {:.2} us, \
         serialize {:.2} us, deserialize {:.2} us",
        bytes.len(),
        save * 1e6,
        restore * 1e6,
        encode * 1e6,
        decode * 1e6
    );
    assert!(bytes.len() < 4096, "a state is a few hundred bytes");
    unsafe { fmi2FreeFMUstate(c.0, &mut state) };
}

fn deserialize_quiet(c: &Instance, bytes: &[u8]) {
    let mut state: fmi2FMUstate = null_mut();
    unsafe {
        assert_eq!(
            fmi2DeSerializeFMUstate(c.0, bytes.as_ptr().cast(), bytes.len(), &mut state),
            fmi2Status::fmi2OK
        );
        fmi2FreeFMUstate(c.0, &mut state);
    }
}
