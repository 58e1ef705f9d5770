//! What the user reads when the gain schedule cannot be used: the controller's instance
//! (fmi-tandem's, as both C APIs drive it) with a resources folder of the test's own, its log
//! collected. Each refusal at initialization names the file and, for a bad row, the line, and
//! the call returns Error.

use fmi_tandem::instance::Version;
use fmi_tandem::{Instance, Interface, LifeState, Resources, Status};
use pitch_controller_fmu::PitchControllerFmu;
use std::cell::RefCell;
use std::path::PathBuf;
use std::rc::Rc;

type Log = Rc<RefCell<Vec<String>>>;

/// A resources folder of its own, removed when dropped.
struct Folder(PathBuf);

impl Folder {
    fn new(name: &str) -> Self {
        let path =
            std::env::temp_dir().join(format!("schedule-messages-{name}-{}", std::process::id()));
        std::fs::create_dir_all(&path).unwrap();
        Folder(path)
    }

    fn write(&self, name: &str, text: &str) -> PathBuf {
        let path = self.0.join(name);
        std::fs::write(&path, text).unwrap();
        path
    }
}

impl Drop for Folder {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn vr(name: &str) -> u32 {
    fmi_tandem::variables::value_reference::<PitchControllerFmu>(name).unwrap()
}

/// An instance of FMI `version` with `resources`, `flap_law` and `flap_schedule` set, taken
/// through initialization: the result of ExitInitializationMode, the log and the instance.
fn initialize(
    version: Version,
    resources: Resources,
    flap_law: f64,
    flap_schedule: &str,
) -> (Result<Status, Status>, Log, Instance<PitchControllerFmu>) {
    let log = Log::default();
    let sink = Rc::clone(&log);
    let mut i = Instance::<PitchControllerFmu>::new(
        "controller",
        version,
        Interface::CoSimulation,
        false,
        Box::new(move |_, _, m: &str| sink.borrow_mut().push(m.to_owned())),
    )
    .with_resources(resources);
    i.set("set", fmi_tandem::INTEGER, &[vr("flap_law")], |_| flap_law)
        .unwrap();
    i.set_texts("set", &[vr("flap_schedule")], &[flap_schedule])
        .unwrap();
    i.setup_experiment("setup", 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    let function = match version {
        Version::Fmi2 => "fmi2ExitInitializationMode",
        Version::Fmi3 => "fmi3ExitInitializationMode",
    };
    let result = i.exit_initialization_mode(function);
    (result, log, i)
}

fn assert_logged(log: &Log, expected: &str) {
    assert!(
        log.borrow().iter().any(|m| m.contains(expected)),
        "{expected:?} not in {:?}",
        log.borrow()
    );
}

#[test]
fn a_bad_row_is_refused_naming_the_file_and_the_line() {
    let folder = Folder::new("bad-row");
    let file = folder.write(
        "flap_schedule.csv",
        "# V_inf and six gains\n10, 0, 0, 0, 0, 0, 0\n\n20, 0, 1, 0, 0, 0\n",
    );
    for version in [Version::Fmi2, Version::Fmi3] {
        let resources = Resources::Folder(folder.0.clone());
        let (result, log, instance) = initialize(version, resources, 4.0, "");
        assert_eq!(result, Err(Status::Error), "{version:?}");
        assert_eq!(instance.life_state(), LifeState::Error);
        assert_logged(
            &log,
            &format!(
                "ExitInitializationMode: flap schedule {}, line 4: 6 comma-separated fields, \
                 expected 7 (V_inf, Kb_y, Kb_alpha, Kb_ydot, Kb_alphadot, Kb_beta, Kb_betadot)",
                file.display()
            ),
        );
    }
}

#[test]
fn a_missing_file_or_folder_is_refused_naming_it() {
    let folder = Folder::new("missing");
    let resources = Resources::Folder(folder.0.clone());
    let (result, log, _) = initialize(Version::Fmi2, resources.clone(), 4.0, "");
    assert_eq!(result, Err(Status::Error));
    let default = folder.0.join("flap_schedule.csv");
    assert_logged(
        &log,
        &format!("flap schedule {}: cannot be read:", default.display()),
    );
    let (result, log, _) = initialize(Version::Fmi3, resources, 4.0, "tables/gust.csv");
    assert_eq!(result, Err(Status::Error));
    let named = folder.0.join("tables/gust.csv");
    assert_logged(
        &log,
        &format!("flap schedule {}: cannot be read:", named.display()),
    );
    // An importer that gave no usable folder: the default table cannot be found, and why.
    let given = Resources::from_fmi2_location(Some(b"http://example.com/fmu/resources"));
    let (result, log, _) = initialize(Version::Fmi2, given, 4.0, "");
    assert_eq!(result, Err(Status::Error));
    assert_logged(
        &log,
        "the default flap schedule flap_schedule.csv is read from the FMU's resources folder, \
         but the importer's resources location \"http://example.com/fmu/resources\" is not a \
         usable folder: not a file URI",
    );
}

#[test]
fn other_flap_laws_never_read_the_table() {
    let folder = Folder::new("not-read");
    folder.write("flap_schedule.csv", "not a table\n");
    for flap_law in [1.0, 2.0, 3.0] {
        for resources in [Resources::Folder(folder.0.clone()), Resources::NotGiven] {
            let (result, log, _) = initialize(Version::Fmi2, resources, flap_law, "");
            assert_eq!(
                result,
                Ok(Status::Ok),
                "flap_law {flap_law}: {:?}",
                log.borrow()
            );
        }
    }
    // And the same bad file is refused by the scheduled law.
    let (result, log, _) = initialize(Version::Fmi2, Resources::Folder(folder.0.clone()), 4.0, "");
    assert_eq!(result, Err(Status::Error));
    assert_logged(&log, "line 1: 1 comma-separated fields");
}

#[test]
fn a_restored_state_carries_its_schedule_without_the_file() {
    let folder = Folder::new("restored");
    folder.write(
        "flap_schedule.csv",
        "10, 0, 0, 0, 0, 0, 0\n20, 0, 1, 0, 0, 0, 0\n",
    );
    let (result, _, mut first) =
        initialize(Version::Fmi2, Resources::Folder(folder.0.clone()), 4.0, "");
    assert_eq!(result, Ok(Status::Ok));
    let bytes = first.serialize(&first.snapshot());
    // Another instance, whose importer gave no resources folder, takes the state as bytes.
    let (_, _, mut other) = initialize(Version::Fmi3, Resources::NotGiven, 1.0, "");
    let state = other.deserialize("deserialize", &bytes).unwrap();
    assert_eq!(other.restore(&state), Ok(Status::Ok));
    for i in [&mut first, &mut other] {
        i.set(
            "set",
            fmi_tandem::Kind::Real,
            &[vr("alpha"), vr("V_inf")],
            |k| [0.1, 15.0][k],
        )
        .unwrap();
        i.do_step("step", 0.0, 0.001).unwrap();
        let mut beta = f64::NAN;
        i.get("get", fmi_tandem::Kind::Real, &[vr("beta_cmd")], |_, v| {
            beta = v
        })
        .unwrap();
        // K_alpha(15) = 0.5 by hand.
        assert!((beta - -0.05).abs() < 1e-15, "{beta}");
    }
}
