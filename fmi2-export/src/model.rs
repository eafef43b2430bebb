//! What a model implements to become an FMI 2.0 co-simulation FMU: [`CoSimulation`]. The trait speaks Rust only —
//! value references, `f64`, `Result` — and the layer does every C conversion, state check and log call around it.

use crate::{error::CallError, variable::Variable};
use serde::{Serialize, de::DeserializeOwned};
use std::path::PathBuf;

/// Static facts about a model that go into modelDescription.xml.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelInfo {
    /// `modelName`.
    pub model_name: &'static str,
    /// `modelIdentifier`: the shared library's file name without extension.
    pub model_identifier: &'static str,
    /// `description`.
    pub description: &'static str,
    /// `author`.
    pub author: &'static str,
    /// `version`.
    pub version: &'static str,
    /// `<DefaultExperiment startTime>` [s].
    pub default_start_time: f64,
    /// `<DefaultExperiment stopTime>` [s].
    pub default_stop_time: f64,
    /// `<DefaultExperiment stepSize>` [s].
    pub default_step_size: f64,
}

/// Set by `fmi2SetupExperiment`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Experiment {
    /// Start time [s].
    pub start_time: f64,
    /// Stop time [s], if the master defined one.
    pub stop_time: Option<f64>,
    /// Relative tolerance, if the master defined one.
    pub tolerance: Option<f64>,
}

impl Default for Experiment {
    fn default() -> Self {
        Self { start_time: 0.0, stop_time: None, tolerance: None }
    }
}

/// What `fmi2Instantiate` knows about the new instance.
#[derive(Debug, Clone, PartialEq)]
pub struct InstanceContext {
    /// The master's instance name.
    pub instance_name: String,
    /// The FMU's `resources/` directory, decoded from the resource URI, if the master gave one.
    pub resource_dir: Option<PathBuf>,
}

/// A co-simulation model. Value references passed to the getters and setters have already been checked against
/// [`CoSimulation::variables`] (they exist, have the right type and may be set in the current state), and real values
/// against the table's range; a setter only has to apply the value and may reject it with a reason.
///
/// `Clone` gives `fmi2GetFMUstate`; `Serialize`/`Deserialize` give the serialized state, so a model must keep every bit
/// of its state in its fields for the round trip to be exact.
pub trait CoSimulation: Clone + Serialize + DeserializeOwned + 'static {
    /// Static model facts.
    fn info() -> &'static ModelInfo;
    /// The variable table (value reference = index).
    fn variables() -> &'static [Variable];
    /// A new instance with every variable at its start value.
    fn instantiate(context: &InstanceContext) -> Result<Self, CallError>;
    /// Value of a real variable.
    fn get_real(&mut self, vr: u32) -> Result<f64, CallError>;
    /// Set a real variable.
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), CallError>;
    /// Value of an integer variable.
    fn get_integer(&mut self, vr: u32) -> Result<i32, CallError> {
        Err(CallError::error(format!("the model has no integer variable {vr}")))
    }
    /// Set an integer variable.
    fn set_integer(&mut self, vr: u32, _value: i32) -> Result<(), CallError> {
        Err(CallError::error(format!("the model has no integer variable {vr}")))
    }
    /// Value of a boolean variable.
    fn get_boolean(&mut self, vr: u32) -> Result<bool, CallError> {
        Err(CallError::error(format!("the model has no boolean variable {vr}")))
    }
    /// Set a boolean variable.
    fn set_boolean(&mut self, vr: u32, _value: bool) -> Result<(), CallError> {
        Err(CallError::error(format!("the model has no boolean variable {vr}")))
    }
    /// Value of a string variable.
    fn get_string(&mut self, vr: u32) -> Result<String, CallError> {
        Err(CallError::error(format!("the model has no string variable {vr}")))
    }
    /// Set a string variable.
    fn set_string(&mut self, vr: u32, _value: &str) -> Result<(), CallError> {
        Err(CallError::error(format!("the model has no string variable {vr}")))
    }
    /// Called by `fmi2EnterInitializationMode`.
    fn enter_initialization(&mut self, _experiment: &Experiment) -> Result<(), CallError> {
        Ok(())
    }
    /// Called by `fmi2ExitInitializationMode`: validate parameters and compute the initial state.
    fn exit_initialization(&mut self, experiment: &Experiment) -> Result<(), CallError>;
    /// Advance from `t` to exactly `t + h` with the inputs set since the last step.
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), CallError>;
    /// Called by `fmi2SetFMUstate` on the state about to be restored, with the instance's current model: a model whose
    /// saved state leaves out data it shares and can rebuild (a finite-element mesh, say, marked `#[serde(skip)]`)
    /// takes it over from `current` here when it still fits (default: nothing to do).
    fn restore(&mut self, _current: &Self) {}
}
