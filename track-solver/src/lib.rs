#![doc = include_str!("../README.md")]
#![deny(missing_docs)]

pub mod element;
pub mod error;
pub mod material;

pub use error::TrackError;
