//! A first guess of the contact status for the implicit preload of a fine mesh: the same preload on a coarse mesh
//! of the same track.
//!
//! The static solver's outer iteration (primal–dual active set, [`super::statics`]) starts each load step from the
//! contact status of the previous equilibrium. Under a heave the contact-loss front then moves by a few hundred
//! contacts per status pass, and every pass refactorises the plate units the front crosses. The same load path on a
//! coarse mesh (≈ 0.3 m, a tenth of the contacts) costs a few seconds. Each fine contact is mapped to the nearest
//! coarse contact of its kind (isolation pair, located by its upper node; support node); where the heave has changed
//! that coarse contact's status (from its status under gravity, at this increment or an earlier one), the fine
//! contact starts the increment with the coarse status at its end, elsewhere with its own status at the previous
//! equilibrium (which keeps what only the fine mesh resolves, such as the few isolation
//! contacts that gravity opens by nanometres at the slab edges, and the factors of the plate units the heave does not
//! reach). The fine iteration still judges every later pass from its own displacements, so the
//! prediction changes how many passes a step takes, not the equilibrium it converges to.
//!
//! Measured on the paper-class 124.7 m track, 10 m / 10 mm heave in two increments (`RUST_LOG=track_solver=debug cargo run
//! --release -p track-solver --example preload_study -- paper 10 0.01`): 6 + 4 status passes instead of 22 + 15, 61
//! equilibrium iterations instead of 160, 9 factorisations instead of 33; the implicit profiles moved by at most
//! 3.4e-11 m (rail), 0.19 Pa (plate stress) and 6.4e-11 m (gap). The prediction took 3.9 s, run beside the fine
//! solver's symbolic analysis ([`super::preload::implicit_with`]).
//!
//! This module forms the coarse track and maps its status to the fine contacts; the preload's load path itself is
//! the caller's (it is [`super::preload`]'s own), handed in as a function.

use super::model::SlabTrack;
use super::params::MeshDensity;
use crate::error::TrackError;

/// Where the implicit preload's load steps take their first contact status from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StatusPredictor {
    /// The status of the previous equilibrium.
    Previous,
    /// The same preload on the track meshed with this density, mapped to the nearest contacts.
    Coarse(MeshDensity),
}

impl StatusPredictor {
    /// [`StatusPredictor::Coarse`] with [`MeshDensity::coarse`] for a track meshed finer than it in some direction
    /// (more concrete elements per fastener bay, a smaller lateral size or more layers) and no coarser in any,
    /// else [`StatusPredictor::Previous`].
    pub fn for_track(track: &SlabTrack) -> Self {
        let (fine, coarse) = (&track.parameters.mesh, MeshDensity::coarse());
        let no_coarser = fine.elements_per_bay >= coarse.elements_per_bay
            && fine.lateral_size <= coarse.lateral_size
            && fine.layers.iter().zip(&coarse.layers).all(|(f, c)| f >= c);
        let finer = fine.elements_per_bay > coarse.elements_per_bay
            || fine.lateral_size < coarse.lateral_size
            || fine.layers.iter().zip(&coarse.layers).any(|(f, c)| f > c);
        if no_coarser && finer { Self::Coarse(coarse) } else { Self::Previous }
    }
}

/// The track remeshed for the prediction, with the heave's elevations at its support nodes.
pub(super) struct CoarseTrack {
    track: SlabTrack,
    target: Vec<f64>,
}

impl CoarseTrack {
    /// `track`'s parameters meshed with `mesh`; `target_of` gives the heave's elevations at a track's support nodes.
    pub(super) fn new(
        track: &SlabTrack,
        mesh: &MeshDensity,
        target_of: impl FnOnce(&SlabTrack) -> Vec<f64>,
    ) -> Result<Self, TrackError> {
        let mut parameters = track.parameters.clone();
        parameters.mesh = *mesh;
        let coarse = SlabTrack::new(&parameters).map_err(why)?;
        let target = target_of(&coarse);
        Ok(Self { track: coarse, target })
    }

    /// The contact status of this track at the end of each load step of `load_path` (the implicit preload's path
    /// run on it to the heave's elevations: gravity, then the heave increments, as [`super::preload::implicit_with`] loads), each mapped to
    /// the contacts of `fine` (nearest of the same kind).
    pub(super) fn predicted_status(
        mut self,
        fine: &SlabTrack,
        load_path: impl FnOnce(&mut SlabTrack, &[f64]) -> Result<Vec<Vec<bool>>, TrackError>,
    ) -> Result<Vec<Vec<bool>>, TrackError> {
        let started = std::time::Instant::now();
        let status = load_path(&mut self.track, &self.target).map_err(why)?;
        let nearest = nearest_contacts(&self.track, fine);
        if log::log_enabled!(log::Level::Debug) {
            let contacts = self.track.isolation.len() + self.track.support.len();
            log::debug!("contact status predicted on the coarse mesh ({contacts} contacts) in {:?}", started.elapsed());
        }
        Ok(status.iter().map(|s| nearest.iter().map(|&c| s[c]).collect()).collect())
    }
}

/// A failure of the prediction, said as such.
fn why(e: TrackError) -> TrackError {
    TrackError::Solver {
        what: "contact-status prediction on a coarser mesh (StatusPredictor::Previous runs without it)",
        why: e.to_string(),
    }
}

/// The nearer of two (squared distance, contact) candidates; the lower contact index on a tie.
fn closer(a: (f64, usize), b: (f64, usize)) -> (f64, usize) {
    if b.0 < a.0 || (b.0 == a.0 && b.1 < a.1) { b } else { a }
}

/// Where each contact sits: the upper node of an isolation pair, a support node; isolation pairs first.
fn contact_positions(track: &SlabTrack) -> Vec<[f64; 3]> {
    let at = |n: usize| track.solid.coordinates[n];
    track.isolation.iter().map(|q| at(q.upper)).chain(track.support.iter().map(|s| at(s.node))).collect()
}

/// For each contact of `fine`, the nearest contact of `coarse` of the same kind (isolation pair or support node).
fn nearest_contacts(coarse: &SlabTrack, fine: &SlabTrack) -> Vec<usize> {
    let (from, to) = (contact_positions(coarse), contact_positions(fine));
    let kinds = |t: &SlabTrack| [0..t.isolation.len(), t.isolation.len()..t.isolation.len() + t.support.len()];
    let mut nearest = vec![0; to.len()];
    for (candidates, targets) in kinds(coarse).into_iter().zip(kinds(fine)) {
        // Candidates sorted by x; from the first at or after a target's x, search outwards while the x distance
        // alone is below the best distance found.
        let mut sorted: Vec<usize> = candidates.collect();
        sorted.sort_by(|&a, &b| from[a][0].total_cmp(&from[b][0]));
        for t in targets {
            let p = to[t];
            let distance = |c: usize| (0..3).map(|k| (from[c][k] - p[k]).powi(2)).sum::<f64>();
            let start = sorted.partition_point(|&c| from[c][0] < p[0]);
            let mut best = (f64::INFINITY, usize::MAX);
            for &c in &sorted[start..] {
                if (from[c][0] - p[0]).powi(2) > best.0 {
                    break;
                }
                best = closer(best, (distance(c), c));
            }
            for &c in sorted[..start].iter().rev() {
                if (from[c][0] - p[0]).powi(2) > best.0 {
                    break;
                }
                best = closer(best, (distance(c), c));
            }
            nearest[t] = best.1;
        }
    }
    nearest
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::track::TrackParameters;

    fn short(mesh: MeshDensity) -> SlabTrack {
        let mut p = TrackParameters { mesh, ..TrackParameters::default() };
        p.length = 2.0 * p.slab_period() * p.slabs_per_plate as f64;
        SlabTrack::new(&p).unwrap()
    }

    /// Every contact of a track maps to itself; a finer track's contacts map to coarse contacts of their own kind
    /// within 0.3 m (half the diagonal of the coarse contact grid's largest cell, 0.315 × 0.42 m, is 0.26 m).
    #[test]
    fn contacts_map_to_the_nearest_of_their_kind() {
        let coarse = short(MeshDensity::coarse());
        let same = nearest_contacts(&coarse, &coarse);
        assert!(same.iter().enumerate().all(|(i, &j)| i == j));
        let fine =
            short(MeshDensity { elements_per_bay: 4, lateral_size: 0.2, layers: [1, 1, 1], rail_elements_per_bay: 4 });
        let map = nearest_contacts(&coarse, &fine);
        let (cp, fp) = (contact_positions(&coarse), contact_positions(&fine));
        let (ci, fi) = (coarse.isolation.len(), fine.isolation.len());
        for (t, &c) in map.iter().enumerate() {
            assert_eq!(t < fi, c < ci, "contact {t} mapped to the other kind");
            let d: f64 = (0..3).map(|k| (cp[c][k] - fp[t][k]).powi(2)).sum::<f64>().sqrt();
            assert!(d <= 0.3, "contact {t}: nearest at {d} m");
        }
    }

    /// The coarse mesh predicts nothing for itself or a coarser one; a finer mesh gets the coarse prediction.
    #[test]
    fn only_a_finer_mesh_is_predicted() {
        assert_eq!(StatusPredictor::for_track(&short(MeshDensity::coarse())), StatusPredictor::Previous);
        let fine = short(MeshDensity { elements_per_bay: 3, ..MeshDensity::coarse() });
        assert_eq!(StatusPredictor::for_track(&fine), StatusPredictor::Coarse(MeshDensity::coarse()));
        let mixed = short(MeshDensity { elements_per_bay: 3, lateral_size: 0.5, ..MeshDensity::coarse() });
        assert_eq!(StatusPredictor::for_track(&mixed), StatusPredictor::Previous);
    }
}
