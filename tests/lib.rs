//! Shared helpers of the integration tests: where the packaged FMUs are.

#![forbid(unsafe_code)]

use std::path::PathBuf;

/// The workspace root.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).parent().map(|p| p.to_path_buf()).unwrap_or_default()
}

/// A packaged FMU under dist/, or a panic telling how to build it.
pub fn packaged_fmu(id: &str) -> PathBuf {
    let path = root().join("dist").join(format!("{id}.fmu"));
    assert!(path.exists(), "{} is missing: run `cargo xtask dist` before the integration tests", path.display());
    path
}
