#![doc = include_str!("../README.md")]
#![deny(missing_docs)]

pub mod api;
pub mod error;
pub mod export;
pub mod fmu_state;
pub mod instance;
mod log_bridge;
pub mod model;
pub mod model_description;
pub mod parameter;
pub mod state;
pub mod testing;
pub mod types;
pub mod unit;
pub mod variable;

pub use error::CallError;
pub use model::{CoSimulation, Experiment, InstanceContext, ModelInfo};
pub use parameter::{IntegerParameter, ParameterError, RealParameter};
pub use variable::{Causality, Dependency, DependencyKind, Initial, Kind, Variability, Variable};
