//! # fmi-export
//!
//! Exports a Rust model as FMI 2.0 and FMI 3.0 co-simulation FMUs. A model implements
//! [`FmuModel`] (its variable table, initialization, one communication step, its outputs; its
//! state through serde); the layer does the rest:
//!
//! - [`variables`]: the table types, from which getters, setters, min/max and type checks, the
//!   modelDescription files and the instantiation token all come;
//! - [`instance`]: one FMU instance, version-agnostic: the life cycle, the communication-point
//!   checks, logging, FMU state;
//! - [`state_machine`]: the standards' tables of which function is allowed in which state,
//!   checked first by every exported function;
//! - [`fmu_state`]: the versioned, checksummed byte format of a serialized FMU state;
//! - [`fmi2`], [`fmi3`]: the C APIs, generic over the model, exported for one model by
//!   [`export_fmi2!`] and [`export_fmi3!`] (or both at once by [`export_fmu!`]); what they
//!   share beyond their signatures is in [`adapter`];
//! - [`description`]: modelDescription.xml and documentation/index.html.
//!
//! The FMU crate of a model is then a table, a trait impl and one line:
//! `fmi_export::export_fmu!(MyModel);`. All `unsafe` code lives in this crate's adapters.

#![warn(missing_docs)]

pub mod adapter;
pub mod description;
pub mod ffi;
pub mod fmi2;
pub mod fmi3;
pub mod fmu_state;
pub mod instance;
pub mod logging;
pub mod model;
pub mod saved_states;
pub mod state_machine;
pub mod variables;

pub use instance::{Instance, LifeState, Snapshot};
pub use logging::{CallResult, Category, Status};
pub use model::{FmuModel, ModelInfo, Notice, StepFailure, StepReport};
pub use state_machine::Function;
pub use variables::{Binding, Dependencies, Enumeration, Kind, Variable};

/// Any enumeration: the kind the integer accessors (fmi2Get/SetInteger, fmi3Get/SetInt64) ask
/// for; [`Kind::same_accessor`] matches it with every enumeration.
pub const INTEGER: Kind = Kind::Enumeration(&ANY_ENUMERATION);

static ANY_ENUMERATION: Enumeration = Enumeration {
    name: "(any enumeration)",
    description: "",
    items: &[],
};
