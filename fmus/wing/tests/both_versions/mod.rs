//! One wing instance through either C API, FMI 2.0 or FMI 3.0, behind one trait ([`Fmu`]), for
//! the tests that drive both versions alike (through the FMU crate's rlib).

#![allow(dead_code)]

use crate::master2::{self, vr};
use crate::master3;
use aeroelastic_wing_fmu::fmi2_exports::*;
use aeroelastic_wing_fmu::fmi3_exports::*;
use fmi_tandem::fmi2::*;
use fmi_tandem::fmi3::*;
use fmi_tandem::Status;
use std::ffi::c_void;

/// A saved FMU state (`fmi2FMUstate`, `fmi3FMUState`).
pub type State = *mut c_void;

/// The FMI versions whose C APIs the tests drive alike.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Version {
    Fmi2,
    Fmi3,
}

pub const VERSIONS: [Version; 2] = [Version::Fmi2, Version::Fmi3];

/// One wing instance through one version's C API, with its importer. Statuses are reduced to
/// the layer's three (Discard, Fatal and Pending are never returned).
pub trait Fmu {
    fn set_real(&self, name: &str, value: f64) -> Status;
    fn set_enumerations(&self, solver: i32, aero_model: i32) -> Status;
    fn get_reals(&self, vrs: &[u32], values: &mut [f64]) -> Status;
    /// The experiment from t = 0 without a stop time, and initialization mode.
    fn enter_initialization(&self) -> Status;
    fn exit_initialization(&self) -> Status;
    fn step(&self, t: f64, h: f64) -> Status;
    fn get_state(&self, state: &mut State) -> Status;
    fn set_state(&self, state: State) -> Status;
    fn free_state(&self, state: &mut State) -> Status;
    fn serialized_size(&self, state: State, size: &mut usize) -> Status;
    fn serialize_into(&self, state: State, bytes: &mut [u8]) -> Status;
    fn deserialize(&self, bytes: &[u8], state: &mut State) -> Status;
    /// The name of the deserialize function, which its messages start with.
    fn deserialize_function(&self) -> &'static str;
    fn messages(&self) -> Vec<String>;

    fn get_real(&self, name: &str) -> (Status, f64) {
        let mut value = [f64::NAN];
        (self.get_reals(&[vr(name)], &mut value), value[0])
    }

    fn initialize(&self) -> Status {
        assert_eq!(self.enter_initialization(), Status::Ok);
        self.exit_initialization()
    }

    fn logged(&self, text: &str) -> bool {
        self.messages().iter().any(|m| m.contains(text))
    }
}

fn status2(s: fmi2Status) -> Status {
    match s {
        fmi2Status::fmi2OK => Status::Ok,
        fmi2Status::fmi2Warning => Status::Warning,
        _ => Status::Error,
    }
}

fn status3(s: fmi3Status) -> Status {
    match s {
        fmi3Status::fmi3OK => Status::Ok,
        fmi3Status::fmi3Warning => Status::Warning,
        _ => Status::Error,
    }
}

/// The FMI 2.0 side (fields drop in order: the instance before its master's log).
struct Wing2 {
    c: master2::Instance,
    master: master2::Master,
}

impl Fmu for Wing2 {
    fn set_real(&self, name: &str, value: f64) -> Status {
        status2(self.c.set_real(name, value))
    }
    fn set_enumerations(&self, solver: i32, aero_model: i32) -> Status {
        let (vrs, values) = ([vr("solver"), vr("aero_model")], [solver, aero_model]);
        status2(unsafe { fmi2SetInteger(self.c.0, vrs.as_ptr(), 2, values.as_ptr()) })
    }
    fn get_reals(&self, vrs: &[u32], values: &mut [f64]) -> Status {
        let n = vrs.len();
        status2(unsafe { fmi2GetReal(self.c.0, vrs.as_ptr(), n, values.as_mut_ptr()) })
    }
    fn enter_initialization(&self) -> Status {
        let status = unsafe { fmi2SetupExperiment(self.c.0, 0, 0.0, 0.0, 0, 0.0) };
        assert_eq!(status, fmi2Status::fmi2OK);
        status2(unsafe { fmi2EnterInitializationMode(self.c.0) })
    }
    fn exit_initialization(&self) -> Status {
        status2(unsafe { fmi2ExitInitializationMode(self.c.0) })
    }
    fn step(&self, t: f64, h: f64) -> Status {
        status2(self.c.step(t, h))
    }
    fn get_state(&self, state: &mut State) -> Status {
        status2(unsafe { fmi2GetFMUstate(self.c.0, state) })
    }
    fn set_state(&self, state: State) -> Status {
        status2(unsafe { fmi2SetFMUstate(self.c.0, state) })
    }
    fn free_state(&self, state: &mut State) -> Status {
        status2(unsafe { fmi2FreeFMUstate(self.c.0, state) })
    }
    fn serialized_size(&self, state: State, size: &mut usize) -> Status {
        status2(unsafe { fmi2SerializedFMUstateSize(self.c.0, state, size) })
    }
    fn serialize_into(&self, state: State, bytes: &mut [u8]) -> Status {
        let (at, n) = (bytes.as_mut_ptr().cast(), bytes.len());
        status2(unsafe { fmi2SerializeFMUstate(self.c.0, state, at, n) })
    }
    fn deserialize(&self, bytes: &[u8], state: &mut State) -> Status {
        let (at, n) = (bytes.as_ptr().cast(), bytes.len());
        status2(unsafe { fmi2DeSerializeFMUstate(self.c.0, at, n, state) })
    }
    fn deserialize_function(&self) -> &'static str {
        "fmi2DeSerializeFMUstate"
    }
    fn messages(&self) -> Vec<String> {
        self.master.messages()
    }
}

/// The FMI 3.0 side.
struct Wing3 {
    c: master3::Instance,
    importer: master3::Importer,
}

impl Fmu for Wing3 {
    fn set_real(&self, name: &str, value: f64) -> Status {
        status3(self.c.set(name, value))
    }
    fn set_enumerations(&self, solver: i32, aero_model: i32) -> Status {
        let vrs = [vr("solver"), vr("aero_model")];
        let values = [i64::from(solver), i64::from(aero_model)];
        status3(unsafe { fmi3SetInt64(self.c.0, vrs.as_ptr(), 2, values.as_ptr(), 2) })
    }
    fn get_reals(&self, vrs: &[u32], values: &mut [f64]) -> Status {
        let n = vrs.len();
        status3(unsafe { fmi3GetFloat64(self.c.0, vrs.as_ptr(), n, values.as_mut_ptr(), n) })
    }
    fn enter_initialization(&self) -> Status {
        status3(self.c.enter_initialization(None))
    }
    fn exit_initialization(&self) -> Status {
        status3(unsafe { fmi3ExitInitializationMode(self.c.0) })
    }
    fn step(&self, t: f64, h: f64) -> Status {
        let step = self.c.step(t, h);
        assert_eq!(
            step.last_successful_time,
            if step.status == fmi3Status::fmi3Error {
                t
            } else {
                t + h
            }
        );
        status3(step.status)
    }
    fn get_state(&self, state: &mut State) -> Status {
        status3(unsafe { fmi3GetFMUState(self.c.0, state) })
    }
    fn set_state(&self, state: State) -> Status {
        status3(unsafe { fmi3SetFMUState(self.c.0, state) })
    }
    fn free_state(&self, state: &mut State) -> Status {
        status3(unsafe { fmi3FreeFMUState(self.c.0, state) })
    }
    fn serialized_size(&self, state: State, size: &mut usize) -> Status {
        status3(unsafe { fmi3SerializedFMUStateSize(self.c.0, state, size) })
    }
    fn serialize_into(&self, state: State, bytes: &mut [u8]) -> Status {
        let (at, n) = (bytes.as_mut_ptr(), bytes.len());
        status3(unsafe { fmi3SerializeFMUState(self.c.0, state, at, n) })
    }
    fn deserialize(&self, bytes: &[u8], state: &mut State) -> Status {
        let (at, n) = (bytes.as_ptr(), bytes.len());
        status3(unsafe { fmi3DeserializeFMUState(self.c.0, at, n, state) })
    }
    fn deserialize_function(&self) -> &'static str {
        "fmi3DeserializeFMUState"
    }
    fn messages(&self) -> Vec<String> {
        self.importer.messages()
    }
}

/// A fresh instance through `version`'s API, in the Instantiated state.
pub fn instantiate(version: Version) -> Box<dyn Fmu> {
    match version {
        Version::Fmi2 => {
            let master = master2::Master::new();
            Box::new(Wing2 {
                c: master.instantiate(),
                master,
            })
        }
        Version::Fmi3 => {
            let importer = master3::Importer::new();
            Box::new(Wing3 {
                c: importer.instantiate(),
                importer,
            })
        }
    }
}
