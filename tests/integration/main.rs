//! Integration tests on the packaged FMUs (build them first with `cargo xtask dist`).

#![forbid(unsafe_code)]

mod fmi_import;
mod integrator_ring;
mod modal;
mod simd_inlined;
mod system_run;
