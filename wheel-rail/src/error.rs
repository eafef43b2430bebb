//! The error type of the wheel–rail crate.

/// A rejected input, naming the value.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum WheelRailError {
    /// A parameter outside its accepted range.
    #[error("{name} = {value} is invalid: it must be {range}")]
    InvalidParameter {
        /// What the value is.
        name: &'static str,
        /// The value.
        value: f64,
        /// Accepted range.
        range: &'static str,
    },
    /// A file that cannot be used.
    #[error("{path}: {why}")]
    File {
        /// The file.
        path: String,
        /// Why.
        why: String,
    },
}

/// Check that `value` is finite and > 0.
pub fn positive(name: &'static str, value: f64) -> Result<f64, WheelRailError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(WheelRailError::InvalidParameter { name, value, range: "finite and > 0" })
    }
}

/// Check that `value` is finite and ≥ 0.
pub fn non_negative(name: &'static str, value: f64) -> Result<f64, WheelRailError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(WheelRailError::InvalidParameter { name, value, range: "finite and ≥ 0" })
    }
}
