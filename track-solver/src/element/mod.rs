//! Finite elements of the track model.

pub mod hex8;
pub mod reference;
