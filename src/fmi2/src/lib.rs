//! The project's own FMI 2.0 Co-Simulation layer.
//!
//! Layers, from the C boundary inwards:
//! - [`abi`]: the raw types of the FMI 2.0 headers;
//! - [`export_fmi2!`]: emits every exported function with its standard name;
//! - [`entry`]: pointer checks, state-machine checks and `catch_unwind`
//!   around every call (no panic ever crosses the boundary);
//! - [`instance`]: each FMI operation as a safe method;
//! - [`model`]: the trait a model implements, seeing only a value [`Store`];
//! - [`number`]: how every message prints a floating-point number;
//! - [`host`]: an in-process host for a model's own tests.
//!
//! Variables come from the modelDescription.xml through `sft-fmi2-codegen`,
//! so the XML is the one source of truth for names and value references.

pub mod abi;
pub mod entry;
mod export;
pub mod fmu_state;
pub mod host;
pub mod instance;
pub mod logger;
pub mod model;
pub mod range;
pub mod number;
pub mod shape;
pub mod state;
pub mod variables;

pub use libc;

pub use abi::Status;
pub use model::{Context, Model, ModelError};
pub use number::Num;
pub use variables::{BoolVar, IntVar, ModelTable, RealVar, Store, StrVar};
