//! The error type of the vehicle crate.

/// What can go wrong in building or running the vehicle model.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum VehicleError {
    /// A parameter is outside its accepted range.
    #[error("parameter {name} = {value} [{unit}] is invalid: it must be {range}")]
    InvalidParameter {
        /// Parameter name as in the FMI variable table.
        name: String,
        /// The rejected value.
        value: f64,
        /// Unit of the value.
        unit: &'static str,
        /// The accepted range, in words.
        range: String,
    },
    /// A parameter of the table outside its range.
    #[error(transparent)]
    Parameter(#[from] fmi2_export::ParameterError),
    /// The parameters are individually valid but inconsistent.
    #[error("inconsistent parameters: {0}")]
    Inconsistent(String),
    /// The static-equilibrium iteration did not converge.
    #[error("static equilibrium not found: {0}")]
    Equilibrium(String),
    /// The state became non-finite.
    #[error("non-finite state at t = {time} s: {what}")]
    NonFinite {
        /// Simulation time [s].
        time: f64,
        /// Which quantity.
        what: String,
    },
}
