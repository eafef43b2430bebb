//! The error type of the track solver.

/// What can go wrong in building or running the track model.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TrackError {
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
    /// The explicit run diverged.
    #[error("diverged at t = {time} s (step {step}) at degree of freedom {dof} (node {}): {why}", dof / 3)]
    Diverged {
        /// Time [s].
        time: f64,
        /// Step.
        step: u64,
        /// Worst degree of freedom (node × 3 + direction for solids).
        dof: usize,
        /// Cause.
        why: String,
    },
    /// A linear-algebra step failed.
    #[error("{what}: {why}")]
    Solver {
        /// Which step.
        what: &'static str,
        /// Why.
        why: String,
    },
    /// A wheelset's input or contact that cannot be evaluated (outside the track, not finite).
    #[error("wheelset {wheelset} at t = {time} s: {why}")]
    Wheel {
        /// Wheelset, numbered from 1 at the front.
        wheelset: usize,
        /// Time [s].
        time: f64,
        /// Why.
        why: String,
    },
    /// An external load on a degree of freedom the run declared unloaded
    /// ([`crate::integrator::Setup::with_loaded_dofs`]), found at a check step: the load was applied at `time` or
    /// at most a check interval before.
    #[error(
        "external load {value} on degree of freedom {dof} by t = {time} s (step {step}), outside the degrees of \
freedom {loaded:?} the run loads"
    )]
    UnloadedDof {
        /// Degree of freedom.
        dof: usize,
        /// The load [N or N·m].
        value: f64,
        /// Time of the step that found it [s].
        time: f64,
        /// That step.
        step: u64,
        /// The loaded degrees of freedom.
        loaded: std::ops::Range<usize>,
    },
    /// An element whose geometry is unusable.
    #[error("element {element}: {why}")]
    BadElement {
        /// Element index.
        element: usize,
        /// Why.
        why: String,
    },
}
