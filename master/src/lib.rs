#![doc = include_str!("../README.md")]
#![deny(missing_docs)]
#![deny(unsafe_code)] // allowed in one place: the fatal-signal handler of `crash_flush`

pub mod algorithm;
pub mod case;
pub mod crash_flush;
pub mod description;
pub mod error;
pub mod import;
pub mod inspect;
pub mod paper;
pub mod plot;
pub mod recorder;
pub mod single;
pub mod slave;
pub mod ssp;
pub mod system;

pub use error::MasterError;
