//! The FMI 3.0 co-simulation C API for any [`TandemModel`](crate::TandemModel): its C types, and
//! every function of `fmi3Functions.h` as a generic function in [`api`], each a thin
//! translation into [`Instance`](crate::Instance) (through [`adapter`](crate::adapter) where
//! FMI 2.0 does the same); the [`export_fmi3!`](crate::export_fmi3) macro turns them into the
//! exported C symbols of one model.
//!
//! Every function that takes an instance first checks that the standard allows it in the
//! instance's state ([`state_machine`](crate::state_machine)), then checks its pointers,
//! catches panics (a panic must not unwind into the importer, nor print to its stderr) and
//! returns `fmi3Error` with a logged message when something is wrong. What this
//! FMU does not offer (model exchange, scheduled execution, Event Mode, clocks, Configuration
//! Mode, directional and adjoint derivatives, intermediate update) is exported too, because
//! importers refuse a binary with missing symbols, and returns `fmi3Error` with a logged reason
//! (or NULL, for the instantiate functions of the other interfaces).

pub mod api;
mod export;
mod types;

pub use types::*;
