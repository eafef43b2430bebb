//! Finite elements of the track model.

pub mod hex8;
