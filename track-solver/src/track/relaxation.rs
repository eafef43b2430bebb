//! Relaxation damping: what the quasi-static runs (the explicit preload and the settling before a run,
//! [`super::preload`]) add to the track's own damping to reach a static state, kept apart from the model.
//!
//! - mass-proportional damping α·m·u̇ on every degree of freedom (applied by the integrator in its node update,
//!   [`crate::integrator::Structure::mass_damping`]);
//! - on closed interface springs, dashpots 2ζ·√(k·m_r) (m_r the pair's reduced mass; a support node's own mass);
//! - the rate ż_s of the subgrade surface while a heave is ramped, against which the subgrade dashpots act.
//!
//! A run sees it through [`super::forces::Relaxed`], the track and its relaxation as one
//! [`crate::integrator::Structure`]; the track alone runs with none.

/// Relaxation damping (module documentation); the default is none.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Relaxation {
    /// Mass-proportional damping rate α [1/s].
    pub mass_damping: f64,
    /// Damping ratio ζ of the closed interface springs.
    pub contact_damping: f64,
    /// Rate of the subgrade surface per support node [m/s] (empty: at rest).
    pub surface_rate: Vec<f64>,
}

/// No relaxation: the track's own damping only.
pub(crate) static NONE: Relaxation = Relaxation { mass_damping: 0.0, contact_damping: 0.0, surface_rate: Vec::new() };
