//! The FMI 2.0 co-simulation C API for any [`TandemModel`](crate::TandemModel): its C types, and
//! every function of `fmi2Functions.h` as a generic function in [`api`], each a thin
//! translation into [`Instance`](crate::Instance); the
//! [`export_fmi2!`](crate::export_fmi2) macro turns them into the exported C symbols of one
//! model.
//!
//! Every function that takes an instance first checks that the standard allows it in the
//! instance's state ([`state_machine`](crate::state_machine)), then checks its pointers,
//! catches panics (a panic must not unwind into the master, nor print to its stderr) and
//! returns `fmi2Error` with a logged message when something is wrong. Functions
//! that do not apply to co-simulation are exported too, because masters refuse an FMU with
//! missing symbols; they return `fmi2Error` with a logged reason.

pub mod api;
mod export;
mod types;

pub use types::*;
