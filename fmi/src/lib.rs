//! The generic FMI layers: a version-neutral model interface ([`Model`], with its variable
//! table of [`Variable`] rows), the instance and its state machine, logging through the
//! importer's logger, FMU states by value with a registry and a checked serialized form, the
//! GUID / instantiation token and the packaging of an FMU; and one thin shim per FMI version
//! ([`fmi2`], [`fmi3`]) that adapts them to its C API and writes its model description. None
//! of it knows the model behind [`Model`].
//!
//! Unsafe code is confined to the FFI modules: `cabi` (the pointer casts and the guard of
//! every entry point), `entry` and the versions' `ffi`, `exchange`, `states`, `steps`,
//! `values` and `export` modules (the entry points and the importer's callbacks), and the
//! importers `dl`, `fmi2::import` (with the C logger shim of csrc/) and `fmi3::import`.
//! Every other module forbids it.
#![deny(unsafe_op_in_unsafe_fn)]
#![deny(clippy::undocumented_unsafe_blocks)]

pub mod cabi;
mod dl;
pub mod entry;
#[forbid(unsafe_code)]
mod exchange;
pub mod fmi2;
pub mod fmi3;
#[forbid(unsafe_code)]
mod fmu_states;
#[forbid(unsafe_code)]
mod instance;
#[forbid(unsafe_code)]
mod logging;
#[forbid(unsafe_code)]
mod model;
#[forbid(unsafe_code)]
pub mod package;
#[forbid(unsafe_code)]
mod registry;
#[forbid(unsafe_code)]
mod snapshot;
#[forbid(unsafe_code)]
pub mod state;
#[forbid(unsafe_code)]
pub mod token;
#[forbid(unsafe_code)]
mod values;
#[forbid(unsafe_code)]
pub mod variable;

pub use instance::{all_finite, CoSimOptions, Instance, Rules};
pub use logging::{Logger, LOG_CATEGORIES};
pub use model::{
    from_bytes, to_bytes, AtEvents, EventLog, EventUpdate, Experiment, FmiError, FmiResult,
    IntermediateUpdate, Model, ModelInfo, NoUpdates, StepEnd, StepError,
};
pub use registry::{Handle, StateRegistry};
pub use snapshot::{decode, encode, Snapshot};
pub use state::{Call, Interface, State, StateSet, Status, Version};
pub use token::{token_bytes, token_of, token_str};
pub use variable::{VarInfo, VarKind, Variable};

pub use model_description::{Causality, Initial, Variability};
