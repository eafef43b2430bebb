//! CSV results: one row per recorded communication point, the unit of every column in its header
//! (`time [s]`, `wheelset1.z [m]`).

use crate::error::MasterError;
use std::path::{Path, PathBuf};

/// Writes rows to a CSV file as they come, so a failed run keeps what it recorded.
pub struct Recorder {
    writer: csv::Writer<std::fs::File>,
    path: PathBuf,
    rows: usize,
}

impl Recorder {
    /// Create `path` (and its directory) and write the header from (name, unit) pairs after `time [s]`.
    pub fn create(path: &Path, columns: &[(String, String)]) -> Result<Self, MasterError> {
        let fail = |e: &dyn std::fmt::Display| MasterError::Output { path: path.to_path_buf(), why: e.to_string() };
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(|e| fail(&e))?;
        }
        let mut writer = csv::Writer::from_path(path).map_err(|e| fail(&e))?;
        let header: Vec<String> =
            std::iter::once("time [s]".to_string()).chain(columns.iter().map(|(n, u)| format!("{n} [{u}]"))).collect();
        writer.write_record(&header).map_err(|e| fail(&e))?;
        Ok(Self { writer, path: path.to_path_buf(), rows: 0 })
    }

    /// Append one row.
    pub fn record(&mut self, time: f64, values: &[f64]) -> Result<(), MasterError> {
        let row: Vec<String> = std::iter::once(time).chain(values.iter().copied()).map(|x| format!("{x:e}")).collect();
        self.writer
            .write_record(&row)
            .map_err(|e| MasterError::Output { path: self.path.clone(), why: e.to_string() })?;
        self.rows += 1;
        Ok(())
    }

    /// Flush and describe what was written.
    pub fn finish(&mut self) -> String {
        match self.writer.flush() {
            Ok(()) => format!("wrote {} rows to {}", self.rows, self.path.display()),
            Err(e) => format!("wrote {} rows to {} but flushing failed: {e}", self.rows, self.path.display()),
        }
    }

    /// Rows written so far.
    pub fn rows(&self) -> usize {
        self.rows
    }
}
