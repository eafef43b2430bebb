#![doc = include_str!("../README.md")]
#![deny(missing_docs)]
#![allow(clippy::needless_range_loop)] // index loops mirror the index notation of the element formulas

pub mod beam;
pub mod cholesky;
pub mod clock;
pub mod element;
pub mod error;
pub mod integrator;
pub mod light;
pub mod material;
pub mod mesh;
pub mod ordering;
pub mod rail;
pub mod solid;
pub mod statics;
pub mod substructure;
pub mod track;
pub mod wheels;

pub use error::TrackError;
