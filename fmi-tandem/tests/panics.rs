//! A panic inside a call from the master, on a model of its own that panics when its input is
//! 13: the call returns Error, the log names the message and the location, the instance is in
//! the Error state, and nothing reaches the host's stderr. A panic outside a call still prints.

use fmi_tandem::fmi2::api::*;
use fmi_tandem::fmi2::fmi2Status::{fmi2Error as ERROR, fmi2OK as OK};
use fmi_tandem::instance::Version;
use fmi_tandem::{
    Binding, Instance, LifeState, ModelInfo, Notice, StepReport, StepResult, TandemModel, Variable,
};
use serde::{Deserialize, Serialize};
use std::ffi::c_void;
use std::sync::{Arc, Mutex};

#[derive(Debug, Clone, Copy, Default, Serialize, Deserialize)]
struct Input {
    u: f64,
}

#[derive(Debug, Clone, Copy, Default)]
struct Output {
    y: f64,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
struct Panicky {
    y: f64,
}

static VARIABLES: [Variable<Panicky>; 2] = [
    Variable::new(
        "u",
        None,
        "13 makes the step panic",
        Binding::Input {
            get: |i: &Input| i.u,
            set: |i: &mut Input, v| i.u = v,
        },
    ),
    Variable::new(
        "y",
        None,
        "the last input",
        Binding::Output(|o: &Output| o.y),
    ),
];

/// The line of the panic below, which the log must name.
const PANIC_LINE: u32 = line!() + 3;
fn unlucky(u: f64) -> ! {
    // The panic the tests provoke.
    panic!("the input is {u}")
}

impl TandemModel for Panicky {
    type Parameters = ();
    type Inputs = Input;
    type Outputs = Output;

    const INFO: ModelInfo = ModelInfo {
        model_identifier: "Panicky",
        description: "A model whose step panics when its input is 13",
        version: "1",
        warnings: "none",
        documentation: "<p>Panics.</p>",
        default_experiment: (0.0, 1.0, 0.1),
    };

    fn variables() -> &'static [Variable<Self>] {
        &VARIABLES
    }

    fn initialize((): &()) -> Result<(Self, Option<Notice>), String> {
        Ok((Panicky { y: 0.0 }, None))
    }

    fn step(&mut self, _: f64, inputs: &Input) -> StepResult {
        if inputs.u == 13.0 {
            unlucky(inputs.u);
        }
        self.y = inputs.u;
        Ok(StepReport::default())
    }

    fn outputs(&self, _: &Input) -> Output {
        Output { y: self.y }
    }
}

type Log = Arc<Mutex<Vec<String>>>;

/// An instance in step mode behind a C handle, logging into the returned log.
fn stepping() -> (*mut c_void, Log) {
    let log = Log::default();
    let sink = Arc::clone(&log);
    let instance = Instance::<Panicky>::new(
        "panicky",
        Version::Fmi2,
        fmi_tandem::Interface::CoSimulation,
        true,
        Box::new(move |_, _, m: &str| sink.lock().unwrap().push(m.to_owned())),
    );
    let c = fmi_tandem::ffi::into_handle(instance);
    unsafe {
        assert_eq!(fmi2SetupExperiment::<Panicky>(c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode::<Panicky>(c), OK);
        assert_eq!(fmi2ExitInitializationMode::<Panicky>(c), OK);
    }
    (c, log)
}

fn state_of(c: *mut c_void) -> LifeState {
    unsafe { fmi_tandem::ffi::instance_of::<Panicky>(c) }
        .unwrap()
        .life_state()
}

/// Sets u and steps from `t` by 0.1.
fn step_with(c: *mut c_void, u: f64, t: f64) -> fmi_tandem::fmi2::fmi2Status {
    unsafe {
        assert_eq!(fmi2SetReal::<Panicky>(c, &0, 1, &u), OK);
        fmi2DoStep::<Panicky>(c, t, 0.1, 1)
    }
}

#[test]
fn a_panic_in_a_step_is_an_error_logged_with_its_location() {
    let (c, log) = stepping();
    assert_eq!(step_with(c, 1.0, 0.0), OK);
    assert_eq!(step_with(c, 13.0, 0.1), ERROR);
    let expected = format!(
        "fmi2DoStep: internal error: the input is 13 at {}:{PANIC_LINE}",
        file!()
    );
    assert!(
        log.lock().unwrap().contains(&expected),
        "no {expected:?} in {:#?}",
        log.lock().unwrap()
    );
    // Only what the standard allows after an error remains: reading (the values before the
    // panicking step), reset.
    assert_eq!(state_of(c), LifeState::Error);
    unsafe {
        assert_eq!(fmi2DoStep::<Panicky>(c, 0.1, 0.1, 1), ERROR);
        let mut y = f64::NAN;
        assert_eq!(fmi2GetReal::<Panicky>(c, &1, 1, &mut y), OK);
        assert_eq!(y, 1.0);
        assert_eq!(fmi2Reset::<Panicky>(c), OK);
        fmi2FreeInstance::<Panicky>(c);
    }
    assert!(log
        .lock()
        .unwrap()
        .iter()
        .any(|m| m.starts_with("fmi2DoStep: Illegal call sequence")));
}

/// The environment variable that makes [`panicking_child`] run, and what it does: "inside"
/// panics inside a call, "outside" outside one.
const CHILD: &str = "FMI_EXPORT_PANIC_CHILD";

/// Runs [`panicking_child`] in a child process doing `what`; its stderr.
fn child_stderr(what: &str) -> String {
    let child = std::process::Command::new(std::env::current_exe().unwrap())
        .args(["--exact", "panicking_child", "--ignored", "--nocapture"])
        .env(CHILD, what)
        .env("RUST_BACKTRACE", "1")
        .output()
        .expect("the test binary runs again");
    let stderr = String::from_utf8_lossy(&child.stderr).into_owned();
    assert!(
        child.status.success(),
        "child ({what}) failed: {}\n{stderr}",
        String::from_utf8_lossy(&child.stdout)
    );
    stderr
}

#[test]
fn a_panic_inside_a_call_prints_nothing_and_one_outside_still_does() {
    let inside = child_stderr("inside");
    assert!(!inside.contains("panicked at"), "stderr: {inside}");
    assert!(!inside.contains("the input is 13"), "stderr: {inside}");
    // The hook hands panics outside a call to the one before it (here the default hook), so
    // that a host's or a test's own panics still print.
    let outside = child_stderr("outside");
    assert!(outside.contains("panicked at"), "stderr: {outside}");
    assert!(outside.contains("a panic of the host"), "stderr: {outside}");
}

/// The child process of the test above (does nothing unless [`CHILD`] is set).
#[test]
#[ignore = "the child process of a_panic_inside_a_call_prints_nothing_and_one_outside_still_does"]
fn panicking_child() {
    let Ok(what) = std::env::var(CHILD) else {
        return;
    };
    let (c, log) = stepping();
    match what.as_str() {
        "inside" => {
            assert_eq!(step_with(c, 13.0, 0.0), ERROR);
            assert!(log
                .lock()
                .unwrap()
                .iter()
                .any(|m| m.contains("internal error: the input is 13")));
        }
        _ => {
            // After calls into the layer (which installed its hook), a panic of the host's own.
            let caught = std::panic::catch_unwind(|| panic!("a panic of the host"));
            assert!(caught.is_err());
        }
    }
    unsafe { fmi2FreeInstance::<Panicky>(c) };
}
