//! One wing instance through either C API, FMI 2.0 or FMI 3.0, behind one trait ([`Fmu`]), for
//! the tests that drive both versions alike (through the FMU crate's rlib): the harness's
//! fixture of each version's co-simulation ([`crate::harness`]), statuses reduced to the
//! layer's three; and the runs those tests start and compare ([`start`], [`output_bits`]). A
//! test binary using it declares `harness`, `master2`, `master3` and `packaged` beside it.

#![allow(dead_code)]

use crate::harness::fmi2::{Fmi2, Fmi2Cs};
use crate::harness::fmi3::{Fmi3, Fmi3Cs};
use crate::harness::{self, Api, Fixture, Importer, Path, Step, Values};
use crate::master2::vr;
use crate::packaged::STATE_AND_LOAD_OUTPUTS;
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

fn layer(status: harness::Status) -> Status {
    match status {
        harness::Status::Ok => Status::Ok,
        harness::Status::Warning => Status::Warning,
        _ => Status::Error,
    }
}

// SAFETY (every call): the fixture's live instance, arrays valid for their counts.
impl<A: Api<Integer: From<i32>>> Fmu for Fixture<A> {
    fn set_real(&self, name: &str, value: f64) -> Status {
        layer(Fixture::set_real(self, name, value))
    }
    fn set_enumerations(&self, solver: i32, aero_model: i32) -> Status {
        let vrs = [vr("solver"), vr("aero_model")];
        let values = Values::Integer(vec![solver.into(), aero_model.into()]);
        layer(A::status(unsafe {
            A::set(self.c, (vrs.as_ptr(), 2), &values, false)
        }))
    }
    fn get_reals(&self, vrs: &[u32], values: &mut [f64]) -> Status {
        let mut read = Values::Real(vec![f64::NAN; vrs.len()]);
        let status = unsafe { A::get(self.c, (vrs.as_ptr(), vrs.len()), &mut read, false) };
        values.copy_from_slice(&read.read());
        layer(A::status(status))
    }
    fn enter_initialization(&self) -> Status {
        layer(Fixture::enter_initialization(self))
    }
    fn exit_initialization(&self) -> Status {
        layer(A::status(unsafe { A::exit_initialization(self.c) }))
    }
    fn step(&self, t: f64, h: f64) -> Status {
        let mut step = A::Step::default();
        let status = A::status(unsafe { A::do_step(self.c, t, h, &mut step) });
        if let Some(last) = step.last_successful_time() {
            let expected = if status == harness::Status::Error {
                t
            } else {
                t + h
            };
            assert_eq!(last, expected);
        }
        layer(status)
    }
    fn get_state(&self, state: &mut State) -> Status {
        layer(A::status(unsafe { A::get_fmu_state(self.c, state) }))
    }
    fn set_state(&self, state: State) -> Status {
        layer(A::status(unsafe { A::set_fmu_state(self.c, state) }))
    }
    fn free_state(&self, state: &mut State) -> Status {
        layer(A::status(unsafe { A::free_fmu_state(self.c, state) }))
    }
    fn serialized_size(&self, state: State, size: &mut usize) -> Status {
        layer(A::status(unsafe { A::state_size(self.c, state, size) }))
    }
    fn serialize_into(&self, state: State, bytes: &mut [u8]) -> Status {
        let (at, n) = (bytes.as_mut_ptr(), bytes.len());
        layer(A::status(unsafe { A::serialize(self.c, state, at, n) }))
    }
    fn deserialize(&self, bytes: &[u8], state: &mut State) -> Status {
        let (at, n) = (bytes.as_ptr(), bytes.len());
        layer(A::status(unsafe { A::deserialize(self.c, at, n, state) }))
    }
    fn deserialize_function(&self) -> &'static str {
        A::NAMES.fmu_state[5]
    }
    fn messages(&self) -> Vec<String> {
        self.importer.messages()
    }
}

/// A fresh instance through `version`'s API, in the Instantiated state.
pub fn instantiate(version: Version) -> Box<dyn Fmu> {
    match version {
        Version::Fmi2 => Box::new(Fixture::<Fmi2>::new::<Fmi2Cs>(Path::Instantiated)),
        Version::Fmi3 => Box::new(Fixture::<Fmi3>::new::<Fmi3Cs>(Path::Instantiated)),
    }
}

/// A run's setup: solver and aerodynamic model (enumeration values), Real parameters, and the
/// airspeed V_inf, an input, set once initialized.
#[derive(Debug, Clone, Copy)]
pub struct Case<'a> {
    pub solver: i32,
    pub aero_model: i32,
    pub reals: &'a [(&'a str, f64)],
    pub airspeed: f64,
}

/// An instance of `case` through `version`, initialized at t = 0.
pub fn start(version: Version, case: Case) -> Box<dyn Fmu> {
    let c = instantiate(version);
    for &(name, value) in case.reals {
        assert_eq!(c.set_real(name, value), Status::Ok, "{name}");
    }
    assert_eq!(c.set_enumerations(case.solver, case.aero_model), Status::Ok);
    assert_ne!(c.initialize(), Status::Error);
    assert_eq!(c.set_real("V_inf", case.airspeed), Status::Ok);
    c
}

/// The wing's state and load outputs ([`STATE_AND_LOAD_OUTPUTS`]) as bits, for comparisons of
/// runs bit for bit.
pub fn output_bits(c: &dyn Fmu) -> [u64; 8] {
    let vrs = STATE_AND_LOAD_OUTPUTS.map(vr);
    let mut values = [f64::NAN; 8];
    assert_eq!(c.get_reals(&vrs, &mut values), Status::Ok);
    values.map(f64::to_bits)
}
