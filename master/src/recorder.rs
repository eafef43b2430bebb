//! CSV results: one row per recorded communication point, the unit of every column in its header
//! (`time [s]`, `wheelset1.z [m]`). Values are written as people read them and as they parse back to the same bits:
//! the shortest decimal that round-trips (`25`, `83.33`, `0.000123`), with an exponent only outside
//! 1e-4 ≤ |x| < 1e16 (`1.5e-7`), the rule of Python's `repr`.

use crate::crash_flush::RowBuffer;
use crate::error::MasterError;
use std::path::{Path, PathBuf};

/// Writes rows to a CSV file as they come, so a failed run keeps what it recorded, a crashed one included
/// ([`crate::crash_flush`]).
pub struct Recorder {
    /// The rows' writer; taken when the recorder finishes.
    writer: Option<csv::Writer<RowBuffer>>,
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
        let file = std::fs::File::create(path).map_err(|e| fail(&e))?;
        let mut writer = csv::Writer::from_writer(RowBuffer::new(file));
        let header: Vec<String> =
            std::iter::once("time [s]".to_string()).chain(columns.iter().map(|(n, u)| format!("{n} [{u}]"))).collect();
        writer.write_record(&header).map_err(|e| fail(&e))?;
        Ok(Self { writer: Some(writer), path: path.to_path_buf(), rows: 0 })
    }

    /// Append one row. It reaches the file when the row buffer fills, when the run ends, or when an FMU crashes the
    /// process in a later step (a segmentation fault in foreign code cannot be caught, but its signal can:
    /// [`crate::crash_flush`]), so every row before a failure is kept, without a system call per row.
    pub fn record(&mut self, time: f64, values: &[f64]) -> Result<(), MasterError> {
        let fields: Vec<String> = values.iter().copied().map(number).collect();
        self.record_fields(time, &fields)
    }

    /// [`Self::record`] with the values already written as text (String variables among them).
    pub fn record_fields(&mut self, time: f64, fields: &[String]) -> Result<(), MasterError> {
        let fail = |e: &dyn std::fmt::Display| MasterError::Output { path: self.path.clone(), why: e.to_string() };
        let writer = self.writer.as_mut().ok_or_else(|| fail(&"the recorder has finished"))?;
        writer.write_field(number(time)).map_err(|e| fail(&e))?;
        writer.write_record(fields).map_err(|e| fail(&e))?;
        // Into the row buffer (no system call): csv's own buffer holds nothing a crash could lose.
        writer.flush().map_err(|e| fail(&e))?;
        self.rows += 1;
        Ok(())
    }

    /// Flush and describe what was written.
    pub fn finish(&mut self) -> String {
        let written = match self.writer.take() {
            Some(writer) => writer.into_inner().map_err(|e| e.into_error()).and_then(|mut rows| rows.drain()),
            None => Ok(()),
        };
        match written {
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
