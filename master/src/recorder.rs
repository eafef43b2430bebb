//! CSV results: one row per recorded communication point, the unit of every column in its header
//! (`time [s]`, `wheelset1.z [m]`). Values are written as people read them and as they parse back to the same bits:
//! the shortest decimal that round-trips (`25`, `83.33`, `0.000123`), with an exponent only outside
//! 1e-4 ≤ |x| < 1e16 (`1.5e-7`), the rule of Python's `repr`.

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

    /// Append one row and hand it to the operating system: an FMU that crashes the process in its next step (a
    /// segmentation fault in foreign code cannot be caught) leaves every row before it in the file.
    pub fn record(&mut self, time: f64, values: &[f64]) -> Result<(), MasterError> {
        let fields: Vec<String> = values.iter().copied().map(number).collect();
        self.record_fields(time, &fields)
    }

    /// [`Self::record`] with the values already written as text (String variables among them).
    pub fn record_fields(&mut self, time: f64, fields: &[String]) -> Result<(), MasterError> {
        let fail = |e: &dyn std::fmt::Display| MasterError::Output { path: self.path.clone(), why: e.to_string() };
        self.writer.write_field(number(time)).map_err(|e| fail(&e))?;
        self.writer.write_record(fields).map_err(|e| fail(&e))?;
        self.writer.flush().map_err(|e| fail(&e))?;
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

/// `x` as the shortest round-trip decimal, in exponent form only below 1e-4 or from 1e16 in magnitude (module doc).
pub fn number(x: f64) -> String {
    let magnitude = x.abs();
    if x == 0.0 || !x.is_finite() || (1e-4..1e16).contains(&magnitude) { format!("{x}") } else { format!("{x:e}") }
}

#[cfg(test)]
mod tests {
    use super::number;

    #[test]
    fn numbers_read_as_people_write_them_and_round_trip() {
        for (x, text) in [
            (25.0, "25"),
            (83.33, "83.33"),
            (0.000123, "0.000123"),
            (-156960.0, "-156960"),
            (1.5e-7, "1.5e-7"),
            (2.5e16, "2.5e16"),
            (0.0, "0"),
            (0.1 + 0.2, "0.30000000000000004"),
        ] {
            assert_eq!(number(x), text);
            assert_eq!(number(x).parse::<f64>().unwrap().to_bits(), x.to_bits(), "{text}");
        }
        assert_eq!(number(f64::NAN), "NaN");
    }
}
