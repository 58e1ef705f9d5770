//! # fmi-tandem
//!
//! Exports a Rust model as FMI 2.0 and FMI 3.0 co-simulation FMUs, in tandem: one variable table
//! serves both standards from one binary. A model implements [`TandemModel`] (its variable table,
//! initialization, one communication step, its outputs; its state through serde); the layer
//! does the rest.
//!
//! Not to be confused with rust-fmi's published `fmi-export` crate (an FMI 3.0 exporter with
//! a derive macro), whose trait and macro this crate's once shared names with. This one differs:
//!
//! - **both versions from one table**: the same [`Variable`] table gives the FMI 2.0 and 3.0
//!   C APIs, both modelDescription files and the instantiation token, so neither can drift;
//! - **the standards' state machines** ([`state_machine`]) as tables, checked first by every
//!   exported function, so a call in the wrong state is refused with a logged message;
//! - **a versioned, checksummed, serialisable FMU state** ([`fmu_state`]), owned by its
//!   instance ([`saved_states`]);
//! - every exported function catches panics and turns them into an error status.
//!
//! The modules:
//!
//! - [`variables`]: the table types, from which getters, setters, min/max and type checks, the
//!   modelDescription files and the instantiation token all come;
//! - [`instance`]: one FMU instance, version-agnostic: the life cycle, the communication-point
//!   checks, logging, FMU state;
//! - [`state_machine`]: the standards' tables of which function is allowed in which state,
//!   checked first by every exported function;
//! - [`fmu_state`]: the versioned, checksummed byte format of a serialized FMU state;
//! - [`fmi2`], [`fmi3`]: the C APIs, generic over the model, exported for one model by
//!   [`export_fmi2!`] and [`export_fmi3!`] (or both at once by [`export_tandem_fmu!`]); what they
//!   share beyond their signatures is in [`adapter`];
//! - [`resources`]: the FMU's `resources/` folder as the importer names it at instantiation,
//!   handed to the model at initialization;
//! - [`description`]: modelDescription.xml and documentation/index.html;
//! - [`released`]: the check that no released value reference moves.
//!
//! The FMU crate of a model is then a table (rows made by [`Variable::input`],
//! [`Variable::output`], [`Variable::parameter`] and [`Variable::calculated`], an enumeration
//! parameter's values by a [`Choices`] of its Rust enumeration), a trait impl and one line:
//! `fmi_tandem::export_tandem_fmu!(MyModel);`. All `unsafe` code lives in this crate's adapters.

#![warn(missing_docs)]

pub mod adapter;
pub mod description;
mod export;
pub mod ffi;
pub mod fmi2;
pub mod fmi3;
pub mod fmu_state;
pub mod instance;
pub mod logging;
pub mod model;
pub mod released;
pub mod resources;
pub mod saved_states;
pub mod state_machine;
pub mod variables;

pub use instance::Interface;
pub use instance::{Instance, LifeState, Snapshot};
pub use logging::{CallResult, Category, Status};
pub use model::{
    EventUpdate, ModelExchange, ModelInfo, Notice, StepFailure, StepReport, StepResult, TandemModel,
};
pub use resources::Resources;
pub use state_machine::Function;
pub use variables::{Binding, Choices, Dependencies, Enumeration, Kind, Variable};

/// Any enumeration: the kind the integer accessors (fmi2Get/SetInteger, fmi3Get/SetInt64) ask
/// for; [`Kind::same_accessor`] matches it with every enumeration.
pub const INTEGER: Kind = Kind::Enumeration(&ANY_ENUMERATION);

static ANY_ENUMERATION: Enumeration = Enumeration {
    name: "(any enumeration)",
    description: "",
    items: &[],
};
