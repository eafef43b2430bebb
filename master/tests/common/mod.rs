//! Helpers shared by the master's tests.

use master::ssp::SystemStructure;

/// The system `ssd` (the text of a `SystemStructure.ssd`), written into a temporary directory of its own (removed
/// once read) and read back; `name` prefixes the directory.
pub fn system(name: &str, ssd: &str) -> SystemStructure {
    let dir = tempfile::Builder::new().prefix(&format!("master-test-{name}-")).tempdir().unwrap();
    std::fs::write(dir.path().join("SystemStructure.ssd"), ssd).unwrap();
    SystemStructure::read(dir.path()).unwrap()
}
