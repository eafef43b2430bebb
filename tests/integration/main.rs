//! Integration tests on the packaged FMUs (build them first with `cargo xtask dist`).

mod fmi_import;
mod modal;
