//! The one error type of the export layer: what a model or the layer reports to the master, mapped to `fmi2Status` in
//! exactly one place ([`CallError::status`]).

use crate::types::{FMI2_DISCARD, FMI2_ERROR, FMI2_FATAL, fmi2Status};

/// A failed FMI call, with the reason that is passed to the master's logger.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CallError {
    /// The call could not be carried out, but the instance may go on (e.g. a step that should be retried smaller).
    #[error("{0}")]
    Discard(String),
    /// The call failed; the instance is unusable until `fmi2Reset` or `fmi2SetFMUstate`.
    #[error("{0}")]
    Error(String),
    /// Unrecoverable: every instance of this FMU must be considered corrupted.
    #[error("{0}")]
    Fatal(String),
}

impl CallError {
    /// Shorthand for [`CallError::Error`].
    pub fn error(message: impl Into<String>) -> Self {
        Self::Error(message.into())
    }

    /// The `fmi2Status` this error is reported as.
    pub fn status(&self) -> fmi2Status {
        match self {
            Self::Discard(_) => FMI2_DISCARD,
            Self::Error(_) => FMI2_ERROR,
            Self::Fatal(_) => FMI2_FATAL,
        }
    }
}
