//! The FMU: a version-agnostic [`instance::Instance`] and the FMI 2.0 C API in [`fmi2`].

pub mod fmi2;
pub mod instance;
