#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

mod ffi;
pub mod instance;
pub mod io;
pub mod models;
pub mod variables;

pub use models::{AnyModel, FmuModel, ModelKind};
pub use variables::{ModelInfo, Variable};
