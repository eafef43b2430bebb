//! A single-FMU run case: the JSON a user writes ([`SingleCaseConfig`]) and its validated form ([`SingleCase`]).

use crate::error::MasterError;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The default case compiled into the binary: the CRH3 vehicle FMU alone under its static wheel loads for 2 s.
pub const DEFAULT_CASE: &str = include_str!("../cases/vehicle_static.json");

/// A case as written in JSON.
#[derive(Debug, Clone, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SingleCaseConfig {
    /// The .fmu file (relative paths from the working directory).
    pub fmu: PathBuf,
    /// Start time [s].
    pub start_time: f64,
    /// Stop time [s].
    pub stop_time: f64,
    /// Communication step [s].
    pub step_size: f64,
    /// Time between recorded rows [s]; a whole number of steps.
    pub record_interval: f64,
    /// Parameters (set before initialisation) and inputs (held constant), by name.
    #[serde(default)]
    pub set: BTreeMap<String, f64>,
    /// Outputs to record; empty means every Real output.
    #[serde(default)]
    pub outputs: Vec<String>,
    /// CSV file to write.
    pub output: PathBuf,
}

/// A validated case.
#[derive(Debug, Clone)]
pub struct SingleCase {
    /// The .fmu file.
    pub fmu: PathBuf,
    /// Start time [s].
    pub start_time: f64,
    /// Number of communication steps.
    pub steps: u64,
    /// Communication step [s].
    pub step_size: f64,
    /// Record every this many steps.
    pub record_every: u64,
    /// Values to set by name.
    pub set: BTreeMap<String, f64>,
    /// Outputs to record (empty: all).
    pub outputs: Vec<String>,
    /// CSV file.
    pub output: PathBuf,
}

impl SingleCaseConfig {
    /// Parse JSON text; `origin` names it in errors.
    pub fn parse(text: &str, origin: &Path) -> Result<Self, MasterError> {
        serde_json::from_str(text).map_err(|e| MasterError::Case { path: origin.to_path_buf(), why: e.to_string() })
    }

    /// Check every value and derive step counts.
    pub fn validate(self) -> Result<SingleCase, MasterError> {
        let bad = |name, value, range| Err(MasterError::InvalidValue { name, value, range });
        if !self.start_time.is_finite() {
            return bad("start_time", self.start_time, "finite");
        }
        if !(self.step_size.is_finite() && self.step_size > 0.0) {
            return bad("step_size", self.step_size, "finite and > 0 s");
        }
        let span = self.stop_time - self.start_time;
        if !(span.is_finite() && span > 0.0) {
            return bad("stop_time", self.stop_time, "finite and > start_time");
        }
        let steps = (span / self.step_size).round();
        if (steps * self.step_size - span).abs() > 1e-9 * span {
            return bad("stop_time", self.stop_time, "start_time plus a whole number of step_size");
        }
        let every = (self.record_interval / self.step_size).round();
        if !(every >= 1.0 && (every * self.step_size - self.record_interval).abs() <= 1e-9 * self.record_interval) {
            return bad("record_interval", self.record_interval, "a whole number (≥ 1) of step_size");
        }
        for (name, value) in &self.set {
            if !value.is_finite() {
                return Err(MasterError::Case {
                    path: self.output.clone(),
                    why: format!("set.{name} = {value} is not finite"),
                });
            }
        }
        Ok(SingleCase {
            fmu: self.fmu,
            start_time: self.start_time,
            steps: steps as u64,
            step_size: self.step_size,
            record_every: every as u64,
            set: self.set,
            outputs: self.outputs,
            output: self.output,
        })
    }
}
