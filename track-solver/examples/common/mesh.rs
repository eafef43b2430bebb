//! The track meshes the study examples take by name.

use track_solver::track::TrackParameters;

/// The parameters of the mesh named `mesh`: `coarse` (the defaults) or `paper` (the paper-class mesh).
pub fn parameters(mesh: &str) -> Result<TrackParameters, String> {
    match mesh {
        "coarse" => Ok(TrackParameters::default()),
        "paper" => Ok(TrackParameters::paper_class()),
        other => Err(format!("mesh must be coarse or paper, not {other}")),
    }
}
