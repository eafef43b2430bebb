//! The wheel–rail contact inside the track (`../shared/reference/coupling-study.md`): the vehicle gives each
//! wheelset's kinematics at a communication point (the vehicle slot of `modelDescription/README.md`), the track
//! extrapolates them linearly across the interval, evaluates both wheels' contacts at every fine explicit step
//! against the deformed rails, applies the contact forces to the rails as consistent nodal loads and returns the
//! step-averaged wrench (impulse over the interval ÷ h) on each wheelset — the form that conserves momentum across
//! the interface and is within 2% at a 1e-4 s macro step under plain Jacobi.
//!
//! - [`kinematics`]: the slot's wheelset state and its extrapolation;
//! - [`geometry`]: what the wheels see of the rails besides their displacement (the variant's Model-A irregularity,
//!   a spectrum's samples or a measured CSV);
//! - [`coupling`]: one wheel's contact on its deformed rail and the interval's accumulation;
//! - [`rails`]: what the contact needs of a track, so the FE slab track and the light tracks share it;
//! - [`rail_state`]: the other coupling, for a vehicle with its own contact law: wheel forces in, rail surface out.

pub mod coupling;
pub mod geometry;
pub mod kinematics;
pub mod rail_state;
pub mod rails;

pub use coupling::{IntervalContact, WheelRail, WheelReport, WheelsetReport};
pub use geometry::RailSurface;
pub use kinematics::WheelsetKinematics;
pub use rail_state::{SurfaceState, WheelLoad};
pub use rails::{Rails, WheelId};
