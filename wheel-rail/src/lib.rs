#![doc = include_str!("../README.md")]
#![deny(missing_docs)]
#![forbid(unsafe_code)]

pub mod conicity;
pub mod contact;
pub mod contact_table;
pub mod creepage;
pub mod error;
pub mod geometry;
pub mod heave;
pub mod hertz;
pub mod irregularity;
pub mod kalker;
pub mod profile;
pub mod saturation;
pub mod spectrum;

pub use error::WheelRailError;
