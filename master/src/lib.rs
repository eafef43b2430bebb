#![doc = include_str!("../README.md")]
#![deny(missing_docs)]
#![forbid(unsafe_code)]

pub mod case;
pub mod description;
pub mod error;
pub mod recorder;
pub mod single;
pub mod slave;

pub use error::MasterError;
