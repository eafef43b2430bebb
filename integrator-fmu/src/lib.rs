#![doc = include_str!("../README.md")]
#![deny(missing_docs)]
#![deny(unsafe_code)] // the only unsafe code is the export layer's generated C symbols, which allow it

pub mod fmu;

fmi2_export::export_fmi2!(crate::fmu::IntegratorFmu);
