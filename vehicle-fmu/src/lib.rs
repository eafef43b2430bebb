#![doc = include_str!("../README.md")]
#![deny(missing_docs)]
#![deny(unsafe_code)] // the only unsafe code is the export layer's generated C symbols, which allow it
#![allow(clippy::needless_range_loop)] // index loops mirror the index notation of the equations of motion

pub mod characteristic;
pub mod dof;
pub mod equilibrium;
pub mod error;
pub mod fmu;
pub mod integrator;
pub mod lane_state;
pub mod lanes;
pub mod linear_part;
pub mod linearise;
pub mod modal;
pub mod nonlinear_part;
pub mod pair_lanes;
pub mod params;
pub mod suspension;
pub mod vehicle;

pub use dof::{Axis, Body, Dof};
pub use error::VehicleError;
pub use params::VehicleParams;
pub use vehicle::Vehicle;

fmi2_export::export_fmi2!(crate::fmu::VehicleFmu);
