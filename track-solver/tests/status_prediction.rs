//! The implicit preload with the contact status predicted on a coarser mesh ([`track_solver::track::predictor`])
//! converges to the same equilibrium as without the prediction, in fewer status passes.

use track_solver::track::params::MeshDensity;
use track_solver::track::predictor::StatusPredictor;
use track_solver::track::preload;
use track_solver::track::{SlabTrack, TrackParameters};

/// Three plates (34 m) meshed at 0.21 m along and 0.2 m across the track: finer than the coarse mesh, so the
/// automatic choice predicts from it.
fn finer_track() -> SlabTrack {
    let mesh = MeshDensity { elements_per_bay: 3, lateral_size: 0.2, ..MeshDensity::coarse() };
    SlabTrack::new(&TrackParameters { length: 3.0 * 11.34, mesh, ..Default::default() }).unwrap()
}

/// The 10 m / 10 mm heave at mid-slab in two increments, with and without the prediction: the displacements agree
/// to 1e-6 of the largest (both are converged to an out-of-balance force of 1e-6 of the load), every contact ends in
/// the same status, and the prediction saves status passes (factorisations).
#[test]
fn predicted_status_changes_the_path_not_the_equilibrium() {
    let mut track = finer_track();
    assert_eq!(StatusPredictor::for_track(&track), StatusPredictor::Coarse(MeshDensity::coarse()));
    let crest = track.layout.slabs[2].0 + 0.5 * track.parameters.slab.length;
    let heave = wheel_rail::heave::CosineHeave::new(0.010, 10.0, crest).unwrap();
    let start = std::time::Instant::now();
    let (_, previous) = preload::implicit_with(&mut track, &heave, 2, 1e-6, StatusPredictor::Previous).unwrap();
    let t_previous = start.elapsed();
    let start = std::time::Instant::now();
    let (_, predicted) = preload::implicit(&mut track, &heave, 2, 1e-6).unwrap();
    println!(
        "previous status: {} iterations, {} factorisations, {t_previous:?}; predicted: {} iterations, {} factorisations, {:?}",
        previous.iterations,
        previous.factorisations,
        predicted.iterations,
        predicted.factorisations,
        start.elapsed()
    );
    let largest = previous.displacement.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let worst =
        previous.displacement.iter().zip(&predicted.displacement).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    assert!(worst <= 1e-6 * largest, "largest difference {worst:e} m of {largest:e} m");
    let (a, b) = (track.contact_status(&previous.displacement), track.contact_status(&predicted.displacement));
    let differ = a.iter().zip(&b).filter(|(x, y)| x != y).count();
    assert_eq!(differ, 0, "{differ} contacts end in another status");
    assert!(a.iter().filter(|c| !**c).count() > 100, "the heave opens contacts");
    assert!(
        predicted.factorisations < previous.factorisations,
        "{} factorisations predicted, {} without",
        predicted.factorisations,
        previous.factorisations
    );
}

/// A predicted status of the wrong length is refused with its name.
#[test]
fn a_predicted_status_of_the_wrong_length_is_refused() {
    let track = SlabTrack::new(&TrackParameters { length: 11.34, ..Default::default() }).unwrap();
    let solver = track_solver::track::statics::StaticSolver::new(&track).unwrap();
    let from = track_solver::track::statics::Equilibrium::at_rest(&track);
    let e = solver
        .solve_predicted(&track, &track.gravity_loads(), &from, 1e-6, Some(&[true, false]))
        .unwrap_err()
        .to_string();
    assert!(e.contains("predicted contact status length = 2"), "{e}");
}
