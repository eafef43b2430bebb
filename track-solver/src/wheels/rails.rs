//! What the contact needs of a track: the rail's state under a wheel and a place to put the wheel's load. The FE slab
//! track ([`SlabTrack`]: Hermite beam rails on the slab) and the light tracks ([`crate::light`]: rigid rails, or a
//! Winkler beam under each wheel) implement it, so one contact code ([`super::coupling`]) serves both.
//!
//! The state is the integrator's [`Moment`] (u_n, u̇_{n−½}); a rail point's velocity is the rate the contact's
//! compression sees at the wheel, i.e. (∂/∂t + V·∂/∂x) of the rail minus V times the reported slope, so a track whose
//! unknowns move with the wheels reports the full rate along the wheel and a zero slope.

use crate::error::TrackError;
use crate::integrator::Moment;
use crate::rail::{RailLoad, RailPoint};
use crate::track::SlabTrack;

/// One wheel: its wheelset (from 0, front first) and its rail (0 left, 1 right).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct WheelId {
    /// Wheelset index from 0.
    pub wheelset: usize,
    /// Rail, 0 left (y = +b), 1 right.
    pub rail: usize,
}

/// A pair of rails the wheels run on.
pub trait Rails {
    /// The stretch [first, last] [m] every contact point must stay on.
    fn span(&self) -> (f64, f64);

    /// The state of the rail under `wheel` at `x` [m] at moment `m`.
    fn point(&self, wheel: WheelId, x: f64, m: &Moment<'_>) -> Result<RailPoint, TrackError>;

    /// Add `load` on the rail of `wheel` at `x` [m] to the load vector `f`.
    fn add_load(&self, wheel: WheelId, x: f64, load: &RailLoad, f: &mut [f64]) -> Result<(), TrackError>;
}

impl Rails for SlabTrack {
    fn span(&self) -> (f64, f64) {
        let x = &self.rails[0].x;
        (x[0], *x.last().unwrap_or(&0.0))
    }

    #[inline]
    fn point(&self, wheel: WheelId, x: f64, m: &Moment<'_>) -> Result<RailPoint, TrackError> {
        self.rail_point(wheel.rail, x, m.displacement, m.velocity)
    }

    #[inline]
    fn add_load(&self, wheel: WheelId, x: f64, load: &RailLoad, f: &mut [f64]) -> Result<(), TrackError> {
        self.add_rail_load(wheel.rail, x, load, f)
    }
}
