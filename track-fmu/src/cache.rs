//! The preload cache: the start state of a variant (the frost-heave preload's result — displacements, friction
//! history, subgrade surface, rail irregularity) kept in a directory, so that the next run with the same track skips
//! the preload. A file is keyed by the SHA-256 of everything the start state depends on — the solver's track
//! parameters, the variant, the heave and this crate's version — and holds that input itself, which is compared on
//! every load: a file of another parameter set (renamed, or a hash collision) is never used, nor is a truncated or
//! corrupt one (each is logged and the preload runs instead). Threads and contact parameters do not enter the key: the
//! start state does not depend on them. Files are written to a temporary name and renamed, so a reader never sees half
//! a file.

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use std::path::{Path, PathBuf};
use track_solver::track::TrackParameters;
use track_solver::track::variants::{InitialState, Variant};
use wheel_rail::heave::MeasuredHeave;

/// Everything the start state depends on.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PreloadInput {
    /// Crate version (a new version may change the preload).
    pub version: String,
    /// The solver's parameters.
    pub track: TrackParameters,
    /// The variant.
    pub variant: Variant,
    /// Heave (amplitude, wavelength, crest) [m]; zeros for no frost, which does not use it, and for a measured heave.
    pub heave: [f64; 3],
    /// A measured heave profile (`heave.file`), in place of the cosine.
    pub measured: Option<MeasuredHeave>,
}

#[derive(Serialize, Deserialize)]
struct Entry {
    input: PreloadInput,
    start: InitialState,
}

impl PreloadInput {
    /// The key: SHA-256 of the input's encoding, as hex.
    pub fn key(&self) -> String {
        let bytes = bincode::serialize(self).unwrap_or_default();
        Sha256::digest(&bytes).iter().map(|b| format!("{b:02x}")).collect()
    }

    /// The cache file for this input in `dir`.
    pub fn path_in(&self, dir: &Path) -> PathBuf {
        dir.join(format!("slabtrack-preload-{}.bin", self.key()))
    }
}

/// The cached start state for `input` in `dir`, if a valid file for exactly this input is there.
pub fn load(dir: &Path, input: &PreloadInput) -> Option<InitialState> {
    let path = input.path_in(dir);
    let bytes = std::fs::read(&path).ok()?;
    match bincode::deserialize::<Entry>(&bytes) {
        Ok(e) if e.input == *input => {
            log::info!("preload cache hit: {}", path.display());
            Some(e.start)
        }
        Ok(_) => {
            log::warn!("preload cache file {} holds another parameter set; not used", path.display());
            None
        }
        Err(e) => {
            log::warn!("preload cache file {} is unreadable ({e}); not used", path.display());
            None
        }
    }
}

/// Keep `start` for `input` in `dir` (created if missing). A failure is logged, not fatal: the run goes on.
pub fn store(dir: &Path, input: &PreloadInput, start: &InitialState) {
    let result = (|| -> Result<PathBuf, String> {
        std::fs::create_dir_all(dir).map_err(|e| e.to_string())?;
        let entry = Entry { input: input.clone(), start: start.clone() };
        let bytes = bincode::serialize(&entry).map_err(|e| e.to_string())?;
        let path = input.path_in(dir);
        let temporary = path.with_extension(format!("tmp{}", std::process::id()));
        std::fs::write(&temporary, bytes).map_err(|e| e.to_string())?;
        std::fs::rename(&temporary, &path).map_err(|e| e.to_string())?;
        Ok(path)
    })();
    match result {
        Ok(path) => log::info!("preload cached in {}", path.display()),
        Err(why) => log::warn!("could not write the preload cache in {}: {why}", dir.display()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn input(amplitude: f64) -> PreloadInput {
        PreloadInput {
            version: "test".into(),
            track: TrackParameters::default(),
            variant: Variant::ModelC,
            heave: [amplitude, 5.0, 59.535],
            measured: None,
        }
    }

    #[test]
    fn keys_differ_with_any_input_and_files_of_another_input_are_not_used() {
        assert_eq!(input(0.01).key(), input(0.01).key());
        assert_ne!(input(0.01).key(), input(0.011).key());
        let measured = MeasuredHeave::new(vec![0.0, 1.0], vec![0.0, 0.01]).unwrap();
        let other = PreloadInput { heave: [0.0; 3], measured: Some(measured), ..input(0.01) };
        assert_ne!(other.key(), input(0.0).key(), "a measured heave is part of the key");
        let dir = std::env::temp_dir().join(format!("slabtrack-cache-test-{}", std::process::id()));
        let start = InitialState {
            variant: Variant::ModelC,
            displacement: vec![1.0, 2.0],
            history: vec![],
            surface: vec![0.5],
            rail_irregularity: [vec![], vec![]],
        };
        store(&dir, &input(0.01), &start);
        assert_eq!(load(&dir, &input(0.01)), Some(start.clone()));
        assert_eq!(load(&dir, &input(0.011)), None, "another key");
        // A file of one input renamed to another's key is refused by the comparison of the inputs.
        std::fs::rename(input(0.01).path_in(&dir), input(0.011).path_in(&dir)).unwrap();
        assert_eq!(load(&dir, &input(0.011)), None, "a foreign file under the right name");
        std::fs::write(input(0.01).path_in(&dir), b"garbage").unwrap();
        assert_eq!(load(&dir, &input(0.01)), None, "a corrupt file");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
