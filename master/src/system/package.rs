//! The FMUs of an SSP package (a directory or a `.ssp` archive), their model descriptions, and `master check`.

use super::RunSettings;
use super::plan::Plan;
use crate::description::Description;
use crate::error::MasterError;
use crate::ssp::{Component, SystemStructure};
use std::io::Read;
use std::path::{Path, PathBuf};

pub(super) fn system_error(s: &SystemStructure, why: String) -> MasterError {
    MasterError::System { file: format!("{}!SystemStructure.ssd", s.package.display()), why }
}

/// The bytes of component `c`'s FMU from the package.
pub(super) fn fmu_bytes(s: &SystemStructure, c: &Component) -> Result<Vec<u8>, MasterError> {
    let fail = |why: String| MasterError::System { file: format!("{}!{}", s.package.display(), c.source), why };
    if s.package.is_dir() {
        return std::fs::read(s.package.join(&c.source)).map_err(|e| fail(format!("unreadable: {e}")));
    }
    let file = std::fs::File::open(&s.package).map_err(|e| fail(format!("cannot open the package: {e}")))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| fail(format!("not a zip archive: {e}")))?;
    let mut member = zip.by_name(&c.source).map_err(|e| fail(format!("not in the package: {e}")))?;
    let mut bytes = Vec::new();
    member.read_to_end(&mut bytes).map_err(|e| fail(format!("unreadable: {e}")))?;
    Ok(bytes)
}

/// Where component `c`'s FMU is on disk: in a directory package, the file itself; in an archive, extracted into
/// `scratch`.
pub(super) fn fmu_path(s: &SystemStructure, c: &Component, scratch: &Path) -> Result<PathBuf, MasterError> {
    if s.package.is_dir() {
        return Ok(s.package.join(&c.source));
    }
    let bytes = fmu_bytes(s, c)?;
    let fail = |why: String| MasterError::System { file: format!("{}!{}", s.package.display(), c.source), why };
    std::fs::create_dir_all(scratch).map_err(|e| fail(format!("cannot create {}: {e}", scratch.display())))?;
    let path = scratch.join(format!("{}.fmu", c.name));
    std::fs::write(&path, bytes).map_err(|e| fail(format!("cannot write {}: {e}", path.display())))?;
    Ok(path)
}

/// The model description of every component, read from the package without instantiating anything.
pub fn descriptions(s: &SystemStructure) -> Result<Vec<(String, Description)>, MasterError> {
    s.components
        .iter()
        .map(|c| {
            let origin = PathBuf::from(format!("{}!{}", s.package.display(), c.source));
            Ok((c.name.clone(), Description::from_fmu_bytes(&fmu_bytes(s, c)?, &origin)?))
        })
        .collect()
}

/// `master check`: the system resolved against its components' descriptions; the inputs that keep their start
/// values are listed (not an error: every FMI input has one).
pub fn check(s: &SystemStructure, settings: &RunSettings) -> Result<String, MasterError> {
    let d = descriptions(s)?;
    let plan = Plan::resolve(s, settings, &d)?;
    let mut out = format!(
        "{}: {} components, {} connections, {} parameter values: every name, direction, type and unit agrees\n",
        s.package.display(),
        d.len(),
        plan.links(),
        plan.assignments()
    );
    if !plan.unconnected.is_empty() {
        out += &format!(
            "{} inputs are neither connected nor given a value and keep their start values:\n",
            plan.unconnected.len()
        );
        for name in &plan.unconnected {
            out += &format!("  {name}\n");
        }
    }
    if plan.algebraic_loops.is_empty() {
        out += "no algebraic loop (from the declared output dependencies)\n";
    } else {
        out += &format!(
            "{} algebraic loops (each output depends directly on the input before it; broken by a one-step delay):\n",
            plan.algebraic_loops.len()
        );
        for chain in &plan.algebraic_loops {
            out += &format!("  {chain}\n");
        }
    }
    Ok(out)
}
