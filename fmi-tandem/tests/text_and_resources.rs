//! String parameters and the resources folder, on a model of their own: `Reader` reads a number
//! from a file named by its String parameter `file` (relative names in the FMU's resources
//! folder) at initialization and outputs it. Through the generic C API of both versions, as an
//! importer calls it.

use fmi_tandem::fmi2::{self, fmi2CallbackFunctions, fmi2Status, FMI2_CO_SIMULATION};
use fmi_tandem::fmi3::{self, fmi3Status};
use fmi_tandem::variables::{self, Kind};
use fmi_tandem::{
    Binding, Dependencies, ModelInfo, Notice, Resources, StepReport, StepResult, TandemModel,
    Variable,
};
use serde::{Deserialize, Serialize};
use std::ffi::{c_char, c_void, CStr, CString};
use std::path::{Path, PathBuf};
use std::ptr::{null, null_mut};
use std::sync::Mutex;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct ReaderParams {
    file: String,
    /// Not read by the model: a text whose start needs escaping in the XML.
    label: String,
    scale: f64,
}

impl Default for ReaderParams {
    fn default() -> Self {
        ReaderParams {
            file: "value.txt".to_owned(),
            label: "a<b & \"c\"".to_owned(),
            scale: 1.0,
        }
    }
}

#[derive(Debug, Clone, Copy, Default, Serialize, Deserialize)]
struct NoInputs;

#[derive(Debug, Clone, Copy, Default)]
struct ReaderOutputs {
    value: f64,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
struct Reader {
    value: f64,
}

static VARIABLES: [Variable<Reader>; 4] = [
    Variable::new(
        "value",
        None,
        "the number in the file, times scale",
        Binding::Output(|o: &ReaderOutputs| o.value),
    )
    .depends_on(Dependencies::Nothing),
    Variable::new(
        "file",
        None,
        "the file to read: relative names in the resources folder",
        Binding::Text {
            get: |p: &ReaderParams| &p.file,
            set: |p: &mut ReaderParams, v| v.clone_into(&mut p.file),
        },
    ),
    Variable::new(
        "scale",
        None,
        "a factor",
        Binding::Parameter {
            get: |p: &ReaderParams| p.scale,
            set: |p: &mut ReaderParams, v| p.scale = v,
        },
    ),
    Variable::new(
        "label",
        None,
        "a text with XML's special characters",
        Binding::Text {
            get: |p: &ReaderParams| &p.label,
            set: |p: &mut ReaderParams, v| v.clone_into(&mut p.label),
        },
    ),
];

impl TandemModel for Reader {
    type Parameters = ReaderParams;
    type Inputs = NoInputs;
    type Outputs = ReaderOutputs;

    const INFO: ModelInfo = ModelInfo {
        model_identifier: "Reader",
        description: "Reads a number",
        version: "1",
        warnings: "none",
        documentation: "<p>A reader.</p>",
        default_experiment: (0.0, 1.0, 0.1),
    };

    fn variables() -> &'static [Variable<Self>] {
        &VARIABLES
    }

    fn initialize(params: &ReaderParams) -> Result<(Self, Option<Notice>), String> {
        Self::initialize_with(params, &Resources::NotGiven)
    }

    fn initialize_with(
        params: &ReaderParams,
        resources: &Resources,
    ) -> Result<(Self, Option<Notice>), String> {
        let path = if Path::new(&params.file).is_absolute() {
            PathBuf::from(&params.file)
        } else {
            resources.file(&params.file)?
        };
        let text = std::fs::read_to_string(&path)
            .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        let number: f64 = text
            .trim()
            .parse()
            .map_err(|e| format!("{}: {e}", path.display()))?;
        Ok((
            Reader {
                value: number * params.scale,
            },
            None,
        ))
    }

    fn step(&mut self, _: f64, _: &NoInputs) -> StepResult {
        Ok(StepReport::default())
    }

    fn outputs(&self, _: &NoInputs) -> ReaderOutputs {
        ReaderOutputs { value: self.value }
    }
}

const VALUE: u32 = 0;
const FILE: u32 = 1;
const SCALE: u32 = 2;
const LABEL: u32 = 3;

/// A folder of its own under the system's temporary folder, removed when dropped; its name
/// has a space and a non-ASCII letter, which a file URI escapes.
struct Folder(PathBuf);

impl Folder {
    fn new(test: &str) -> Self {
        let path = std::env::temp_dir().join(format!("fmi-tandem {test} é {}", std::process::id()));
        std::fs::create_dir_all(path.join("resources")).unwrap();
        Folder(path)
    }

    fn resources(&self) -> PathBuf {
        self.0.join("resources")
    }

    /// The resources folder as FMI 2.0 importers name it: a file URI, escaped.
    fn uri(&self) -> CString {
        let mut uri = String::from("file://");
        for b in self.resources().to_str().unwrap().bytes() {
            if b.is_ascii_alphanumeric() || b"/-_.".contains(&b) {
                uri.push(b as char);
            } else {
                uri += &format!("%{b:02X}");
            }
        }
        CString::new(uri).unwrap()
    }

    /// The resources folder as FMI 3.0 importers name it: the native path, with a trailing
    /// separator.
    fn native(&self) -> CString {
        let mut path = self.resources().into_os_string();
        path.push(std::path::MAIN_SEPARATOR_STR);
        CString::new(path.into_string().unwrap()).unwrap()
    }
}

impl Drop for Folder {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn token() -> CString {
    CString::new(variables::token::<Reader>()).unwrap()
}

fn fmi2_instance(location: &CStr) -> *mut c_void {
    let functions = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    };
    let c = unsafe {
        fmi2::api::fmi2Instantiate::<Reader>(
            c"reader".as_ptr(),
            FMI2_CO_SIMULATION,
            token().as_ptr(),
            location.as_ptr(),
            &functions,
            0,
            1,
        )
    };
    assert!(!c.is_null());
    c
}

/// The messages of every FMI 3.0 instance of the tests, which run in parallel: each
/// instance's environment is its own list.
type Messages = Mutex<Vec<String>>;

unsafe extern "C" fn log3(
    environment: *mut c_void,
    _status: fmi3Status,
    _category: *const c_char,
    message: *const c_char,
) {
    let messages = &*environment.cast::<Messages>();
    let text = CStr::from_ptr(message).to_string_lossy().into_owned();
    messages.lock().unwrap().push(text);
}

fn fmi3_instance(path: Option<&CStr>, messages: &Messages) -> *mut c_void {
    let c = unsafe {
        fmi3::api::fmi3InstantiateCoSimulation::<Reader>(
            c"reader".as_ptr(),
            token().as_ptr(),
            path.map_or(null(), CStr::as_ptr),
            false,
            true,
            false,
            false,
            null(),
            0,
            std::ptr::from_ref(messages).cast_mut().cast(),
            Some(log3),
            None,
        )
    };
    assert!(!c.is_null());
    c
}

fn fmi2_start(c: *mut c_void) -> fmi2Status {
    unsafe {
        use fmi2::api::*;
        assert_eq!(
            fmi2SetupExperiment::<Reader>(c, 0, 0.0, 0.0, 0, 0.0),
            fmi2Status::fmi2OK
        );
        assert_eq!(fmi2EnterInitializationMode::<Reader>(c), fmi2Status::fmi2OK);
        fmi2ExitInitializationMode::<Reader>(c)
    }
}

fn fmi3_start(c: *mut c_void) -> fmi3Status {
    unsafe {
        use fmi3::api::*;
        assert_eq!(
            fmi3EnterInitializationMode::<Reader>(c, false, 0.0, 0.0, false, 0.0),
            fmi3Status::fmi3OK
        );
        fmi3ExitInitializationMode::<Reader>(c)
    }
}

fn fmi2_value(c: *mut c_void) -> f64 {
    let mut value = f64::NAN;
    let status = unsafe { fmi2::api::fmi2GetReal::<Reader>(c, &VALUE, 1, &mut value) };
    assert_eq!(status, fmi2Status::fmi2OK);
    value
}

fn fmi3_value(c: *mut c_void) -> f64 {
    let mut value = f64::NAN;
    let status = unsafe { fmi3::api::fmi3GetFloat64::<Reader>(c, &VALUE, 1, &mut value, 1) };
    assert_eq!(status, fmi3Status::fmi3OK);
    value
}

fn fmi2_texts(c: *mut c_void, vrs: &[u32]) -> Vec<String> {
    let mut values = vec![null(); vrs.len()];
    let status = unsafe {
        fmi2::api::fmi2GetString::<Reader>(c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr())
    };
    assert_eq!(status, fmi2Status::fmi2OK);
    values
        .iter()
        .map(|&p| unsafe { CStr::from_ptr(p) }.to_str().unwrap().to_owned())
        .collect()
}

fn fmi3_texts(c: *mut c_void, vrs: &[u32]) -> Vec<String> {
    let mut values = vec![null(); vrs.len()];
    let status = unsafe {
        fmi3::api::fmi3GetString::<Reader>(
            c,
            vrs.as_ptr(),
            vrs.len(),
            values.as_mut_ptr(),
            vrs.len(),
        )
    };
    assert_eq!(status, fmi3Status::fmi3OK);
    values
        .iter()
        .map(|&p| unsafe { CStr::from_ptr(p) }.to_str().unwrap().to_owned())
        .collect()
}

fn fmi2_set_text(c: *mut c_void, vr: u32, text: &CStr) -> fmi2Status {
    unsafe { fmi2::api::fmi2SetString::<Reader>(c, &vr, 1, &text.as_ptr()) }
}

fn fmi3_set_text(c: *mut c_void, vr: u32, text: &CStr) -> fmi3Status {
    unsafe { fmi3::api::fmi3SetString::<Reader>(c, &vr, 1, &text.as_ptr(), 1) }
}

#[test]
fn the_table_keeps_the_layers_rules() {
    assert_eq!(variables::table_problems(&VARIABLES), Vec::<String>::new());
    assert_eq!(VARIABLES[usize::try_from(FILE).unwrap()].kind, Kind::String);
}

#[test]
fn fmi2_finds_the_resources_folder_through_its_file_uri() {
    let folder = Folder::new("fmi2 uri");
    std::fs::write(folder.resources().join("value.txt"), "2.5\n").unwrap();
    let uri = folder.uri();
    assert!(uri.to_str().unwrap().contains("%20"), "{uri:?}");
    let c = fmi2_instance(&uri);
    unsafe { fmi2::api::fmi2SetReal::<Reader>(c, &SCALE, 1, &4.0) };
    assert_eq!(fmi2_start(c), fmi2Status::fmi2OK);
    assert_eq!(fmi2_value(c), 10.0);
    unsafe { fmi2::api::fmi2FreeInstance::<Reader>(c) };
    // The short form file:/path names the same folder.
    let short = CString::new(uri.to_str().unwrap().replacen("file://", "file:", 1)).unwrap();
    let c = fmi2_instance(&short);
    assert_eq!(fmi2_start(c), fmi2Status::fmi2OK);
    assert_eq!(fmi2_value(c), 2.5);
    unsafe { fmi2::api::fmi2FreeInstance::<Reader>(c) };
}

#[test]
fn fmi3_finds_the_resources_folder_through_its_path() {
    let folder = Folder::new("fmi3 path");
    std::fs::write(folder.resources().join("other.txt"), "-7").unwrap();
    let messages = Messages::default();
    let c = fmi3_instance(Some(&folder.native()), &messages);
    assert_eq!(fmi3_set_text(c, FILE, c"other.txt"), fmi3Status::fmi3OK);
    assert_eq!(fmi3_start(c), fmi3Status::fmi3OK);
    assert_eq!(fmi3_value(c), -7.0);
    unsafe { fmi3::api::fmi3FreeInstance::<Reader>(c) };
    // The instance told where it looks.
    let log = messages.lock().unwrap();
    assert!(
        log.iter().any(
            |m| m.starts_with("fmi3InstantiateCoSimulation: resources folder")
                && m.contains("fmi3 path")
        ),
        "{log:?}"
    );
}

#[test]
fn a_missing_file_or_folder_refuses_the_initialization_with_the_reason() {
    let folder = Folder::new("missing");
    let c = fmi2_instance(&folder.uri());
    assert_eq!(fmi2_start(c), fmi2Status::fmi2Error);
    unsafe { fmi2::api::fmi2FreeInstance::<Reader>(c) };
    let messages = Messages::default();
    let c = fmi3_instance(Some(&folder.native()), &messages);
    assert_eq!(fmi3_start(c), fmi3Status::fmi3Error);
    unsafe { fmi3::api::fmi3FreeInstance::<Reader>(c) };
    // No resources folder at all: the reason is the importer's.
    let none = Messages::default();
    let c = fmi3_instance(None, &none);
    assert_eq!(fmi3_start(c), fmi3Status::fmi3Error);
    unsafe { fmi3::api::fmi3FreeInstance::<Reader>(c) };
    let log = messages.lock().unwrap();
    assert!(
        log.iter()
            .any(|m| m.starts_with("fmi3ExitInitializationMode: cannot read")
                && m.contains("value.txt")),
        "{log:?}"
    );
    let log = none.lock().unwrap();
    assert!(
        log.iter().any(|m| m.contains("gave no resources folder")),
        "{log:?}"
    );
}

#[test]
fn string_parameters_are_read_and_set_in_both_versions() {
    let folder = Folder::new("strings");
    std::fs::write(folder.resources().join("value.txt"), "1").unwrap();
    std::fs::write(folder.resources().join("ünï cødé.txt"), "3").unwrap();
    // FMI 2.0: a new name before initialization, read back in initialization mode (FMI 2.0
    // reads nothing before it).
    let c = fmi2_instance(&folder.uri());
    let name = CString::new("ünï cødé.txt").unwrap();
    assert_eq!(fmi2_set_text(c, FILE, &name), fmi2Status::fmi2OK);
    unsafe { fmi2::api::fmi2EnterInitializationMode::<Reader>(c) };
    assert_eq!(
        fmi2_texts(c, &[LABEL, FILE]),
        ["a<b & \"c\"", "ünï cødé.txt"]
    );
    let exit = unsafe { fmi2::api::fmi2ExitInitializationMode::<Reader>(c) };
    assert_eq!(exit, fmi2Status::fmi2OK);
    assert_eq!(fmi2_value(c), 3.0);
    // Fixed: refused after initialization, and the value stays.
    assert_eq!(fmi2_set_text(c, FILE, c"value.txt"), fmi2Status::fmi2Error);
    assert_eq!(fmi2_texts(c, &[FILE]), ["ünï cødé.txt"]);
    unsafe { fmi2::api::fmi2FreeInstance::<Reader>(c) };
    // FMI 3.0 likewise, from the start values on, and in initialization mode too.
    let messages = Messages::default();
    let c = fmi3_instance(Some(&folder.native()), &messages);
    assert_eq!(fmi3_texts(c, &[FILE, LABEL]), ["value.txt", "a<b & \"c\""]);
    unsafe {
        fmi3::api::fmi3EnterInitializationMode::<Reader>(c, false, 0.0, 0.0, false, 0.0);
    }
    assert_eq!(fmi3_set_text(c, FILE, &name), fmi3Status::fmi3OK);
    assert_eq!(fmi3_value(c), 3.0);
    assert_eq!(
        unsafe { fmi3::api::fmi3ExitInitializationMode::<Reader>(c) },
        fmi3Status::fmi3OK
    );
    assert_eq!(fmi3_set_text(c, FILE, c"value.txt"), fmi3Status::fmi3Error);
    assert_eq!(fmi3_texts(c, &[FILE]), ["ünï cødé.txt"]);
    unsafe { fmi3::api::fmi3FreeInstance::<Reader>(c) };
    let log = messages.lock().unwrap();
    assert!(
        log.iter()
            .any(|m| m.contains("parameter file has variability fixed")),
        "{log:?}"
    );
}

#[test]
fn bad_string_calls_are_refused_by_name() {
    let folder = Folder::new("bad strings");
    let messages = Messages::default();
    let c = fmi3_instance(Some(&folder.native()), &messages);
    let time = variables::TIME_VALUE_REFERENCE;
    let invalid = [0x66u8, 0xff, 0x00];
    let invalid = CStr::from_bytes_with_nul(&invalid).unwrap();
    unsafe {
        use fmi3::api::*;
        let mut out = [null(); 2];
        // A Real through the String accessor, and the String through the Float64 one.
        assert_eq!(
            fmi3GetString::<Reader>(c, &SCALE, 1, out.as_mut_ptr(), 1),
            fmi3Status::fmi3Error
        );
        let mut x = 0.0;
        assert_eq!(
            fmi3GetFloat64::<Reader>(c, &FILE, 1, &mut x, 1),
            fmi3Status::fmi3Error
        );
        assert_eq!(
            fmi3GetString::<Reader>(c, &time, 1, out.as_mut_ptr(), 1),
            fmi3Status::fmi3Error
        );
        assert_eq!(
            fmi3GetString::<Reader>(c, &99, 1, out.as_mut_ptr(), 1),
            fmi3Status::fmi3Error
        );
        // Counts, NULL arrays and NULL or invalid texts.
        assert_eq!(
            fmi3GetString::<Reader>(c, &FILE, 1, out.as_mut_ptr(), 2),
            fmi3Status::fmi3Error
        );
        assert_eq!(
            fmi3GetString::<Reader>(c, &FILE, 1, null_mut(), 1),
            fmi3Status::fmi3Error
        );
        assert_eq!(
            fmi3SetString::<Reader>(c, &FILE, 1, &null(), 1),
            fmi3Status::fmi3Error
        );
        assert_eq!(
            fmi3SetString::<Reader>(c, &FILE, 1, null(), 1),
            fmi3Status::fmi3Error
        );
        assert_eq!(
            fmi3SetString::<Reader>(c, &FILE, 1, &invalid.as_ptr(), 1),
            fmi3Status::fmi3Error
        );
        // None is fine.
        assert_eq!(
            fmi3GetString::<Reader>(c, null(), 0, null_mut(), 0),
            fmi3Status::fmi3OK
        );
        fmi3FreeInstance::<Reader>(c);
    }
    let log = messages.lock().unwrap();
    for expected in [
        "fmi3GetString: variable scale (value reference 2) is of type Float64, not String",
        "fmi3GetFloat64: variable file (value reference 1) is of type String, not Float64",
        "fmi3GetString: time (value reference 65535) is a Float64 variable, not a String",
        "fmi3GetString: unknown value reference 99",
        "fmi3GetString: nValues = 2",
        "fmi3GetString: argument values is NULL",
        "fmi3SetString: argument values[0] is NULL",
        "fmi3SetString: argument values is NULL",
        "fmi3SetString: values[0] is not UTF-8 text",
    ] {
        assert!(
            log.iter().any(|m| m.starts_with(expected)),
            "{expected}: {log:?}"
        );
    }
    // Nothing was set by the refused calls.
    let c = fmi2_instance(&folder.uri());
    assert_eq!(fmi2_set_text(c, FILE, invalid), fmi2Status::fmi2Error);
    unsafe { fmi2::api::fmi2EnterInitializationMode::<Reader>(c) };
    assert_eq!(fmi2_texts(c, &[FILE]), ["value.txt"]);
    unsafe { fmi2::api::fmi2FreeInstance::<Reader>(c) };
}

#[test]
fn fmu_states_save_and_restore_the_strings() {
    let folder = Folder::new("states");
    let c = fmi2_instance(&folder.uri());
    unsafe {
        use fmi2::api::*;
        assert_eq!(fmi2_set_text(c, FILE, c"first.txt"), fmi2Status::fmi2OK);
        let mut saved = null_mut();
        assert_eq!(fmi2GetFMUstate::<Reader>(c, &mut saved), fmi2Status::fmi2OK);
        assert_eq!(fmi2_set_text(c, FILE, c"second.txt"), fmi2Status::fmi2OK);
        assert_eq!(fmi2SetFMUstate::<Reader>(c, saved), fmi2Status::fmi2OK);
        fmi2EnterInitializationMode::<Reader>(c);
        assert_eq!(fmi2_texts(c, &[FILE]), ["first.txt"]);
        // As bytes, into an instance of the other version.
        let mut size = 0;
        assert_eq!(
            fmi2SerializedFMUstateSize::<Reader>(c, saved, &mut size),
            fmi2Status::fmi2OK
        );
        let mut bytes = vec![0 as c_char; size];
        assert_eq!(
            fmi2SerializeFMUstate::<Reader>(c, saved, bytes.as_mut_ptr(), size),
            fmi2Status::fmi2OK
        );
        let messages = Messages::default();
        let other = fmi3_instance(Some(&folder.native()), &messages);
        let mut restored = null_mut();
        assert_eq!(
            fmi3::api::fmi3DeserializeFMUState::<Reader>(
                other,
                bytes.as_ptr().cast(),
                size,
                &mut restored
            ),
            fmi3Status::fmi3OK
        );
        assert_eq!(
            fmi3::api::fmi3SetFMUState::<Reader>(other, restored),
            fmi3Status::fmi3OK
        );
        assert_eq!(fmi3_texts(other, &[FILE]), ["first.txt"]);
        // Reset: back to the start value.
        assert_eq!(fmi3::api::fmi3Reset::<Reader>(other), fmi3Status::fmi3OK);
        assert_eq!(fmi3_texts(other, &[FILE]), ["value.txt"]);
        fmi3::api::fmi3FreeInstance::<Reader>(other);
        fmi2FreeInstance::<Reader>(c);
    }
}

#[test]
fn both_model_descriptions_declare_the_strings_with_their_escaped_starts() {
    let fmi2 = fmi_tandem::description::fmi2::model_description::<Reader>();
    assert!(
        fmi2.contains(
            "<ScalarVariable name=\"file\" valueReference=\"1\" description=\"the file to read: \
             relative names in the resources folder\" causality=\"parameter\" \
             variability=\"fixed\" initial=\"exact\">\n      <String start=\"value.txt\"/>\n"
        ),
        "{fmi2}"
    );
    assert!(
        fmi2.contains("<String start=\"a&lt;b &amp; &quot;c&quot;\"/>"),
        "{fmi2}"
    );
    let fmi3 = fmi_tandem::description::fmi3::model_description::<Reader>();
    assert!(
        fmi3.contains(
            "    <String name=\"label\" valueReference=\"3\" description=\"a text with XML's \
             special characters\" causality=\"parameter\" variability=\"fixed\" \
             initial=\"exact\">\n      <Start value=\"a&lt;b &amp; &quot;c&quot;\"/>\n    \
             </String>\n"
        ),
        "{fmi3}"
    );
    // A String is no initial unknown and no output.
    assert!(!fmi2.contains("<Unknown index=\"2\""), "{fmi2}");
    assert!(
        !fmi3.contains("valueReference=\"1\" dependencies"),
        "{fmi3}"
    );
    // The start is part of the instantiation token.
    assert!(variables::canonical_text::<Reader>().contains("text \"value.txt\""));
}
