//! The paper's probes as it reads them (§3.2–3.3, Figure 7), sampled at every substep of a run rather than at a
//! record interval:
//!
//! - Position A ([`SlabTrack::position_a`]): the slab end above the foundation-plate end nearest the heave crest. Its
//!   vertical displacement both total (from the undeformed mesh) and relative to the start of running, its
//!   acceleration of the last substep, and the mean acceleration over an interval from its velocity,
//!   (u̇_end − u̇_start)/(t_end − t_start) — what a box-filtered accelerometer reads over that window.
//! - Position B, "the contact loss area": every support node that the start state leaves with a gap (the zone). The
//!   largest plate–subgrade pressure over the zone and over the substeps, p = k_s·⟨−g⟩ (elastic) and with the
//!   subgrade's dashpot p = k_s·⟨−g⟩ + c_s·⟨−ġ⟩ while in contact, with where (x) and when it occurs. The node with
//!   the deepest start gap is kept as a second probe (its pressure at the end of an interval).
//! - The foundation plate at the crest: the longitudinal stress σ_xx on the plate's top surface at the track's centre
//!   line, in the top-layer plate element over the crest (the face stress with its bending part,
//!   [`crate::solid::Solid::stress_at`] at ζ = 1, as [`SlabTrack::profiles`] reads the paper's Figure 8).

use super::model::{Component, SlabTrack};
use crate::integrator::Moment;

/// The probes' places, fixed for a run.
#[derive(Debug, Clone, PartialEq)]
pub struct PaperProbes {
    /// Position A's node.
    pub a_node: usize,
    /// Support nodes (indices into [`SlabTrack::support`]) with a gap in the start state.
    pub zone: Vec<usize>,
    /// The zone's node with the deepest start gap.
    pub deepest: Option<usize>,
    /// The top-layer, centre-line plate element over the crest (or the nearest one).
    pub plate_element: Option<usize>,
}

/// The largest Position B pressures over a set of substeps.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct PressurePeak {
    /// Largest elastic pressure k_s·⟨−g⟩ [Pa] (0 when the zone stays open).
    pub elastic: f64,
    /// Where along the track [m] and when [s] it occurred.
    pub x: f64,
    /// Time [s].
    pub time: f64,
    /// Largest pressure with the dashpot term [Pa].
    pub damped: f64,
}

impl PaperProbes {
    /// The probes of `track` for a heave crest at `crest` and the start state's displacements `u0`.
    pub fn new(track: &SlabTrack, crest: f64, u0: &[f64]) -> Self {
        let zone: Vec<usize> = (0..track.support.len()).filter(|&i| track.support_gap_of(u0, i) > 0.0).collect();
        let deepest =
            zone.iter().copied().max_by(|&a, &b| track.support_gap_of(u0, a).total_cmp(&track.support_gap_of(u0, b)));
        Self { a_node: track.position_a(crest), zone, deepest, plate_element: plate_element_at(track, crest) }
    }

    /// The plate's longitudinal top-surface stress σ_xx at the crest [Pa] in `u` (+ tension).
    pub fn plate_stress(&self, track: &SlabTrack, u: &[f64]) -> f64 {
        let Some(e) = self.plate_element else { return 0.0 };
        let (u3, _) = u[..3 * track.solid.nodes()].as_chunks::<3>();
        track.solid.stress_at(e, [0.0, 0.0, 1.0], u3)[0]
    }

    /// Position A's vertical displacement [m] in `u`.
    pub fn a_displacement(&self, u: &[f64]) -> f64 {
        u[3 * self.a_node + 2]
    }

    /// Position A's vertical velocity [m/s] in `v`.
    pub fn a_velocity(&self, v: &[f64]) -> f64 {
        v[3 * self.a_node + 2]
    }

    /// Fold substep `m` into `peak`.
    pub fn sample(&self, track: &SlabTrack, m: &Moment<'_>, peak: &mut PressurePeak) {
        let (k, c) = (track.parameters.subgrade.stiffness, track.parameters.subgrade.damping);
        for &i in &self.zone {
            let gap = track.support_gap_of(m.displacement, i);
            if gap >= 0.0 {
                continue;
            }
            let node = track.support[i].node;
            let elastic = -k * gap;
            let damped = elastic + (-c * m.velocity[3 * node + 2]).max(0.0);
            if elastic > peak.elastic {
                *peak =
                    PressurePeak { elastic, x: track.solid.coordinates[node][0], time: m.time, damped: peak.damped };
            }
            peak.damped = peak.damped.max(damped);
        }
    }

    /// The deepest-gap node's elastic pressure [Pa] in `u` (0 without a zone).
    pub fn deepest_pressure(&self, track: &SlabTrack, u: &[f64]) -> f64 {
        self.deepest.map_or(0.0, |i| track.contact_pressure(u, i))
    }
}

/// The top-layer plate element on the centre line (its lower side, as [`SlabTrack::profiles`] takes) whose centre is
/// nearest to `x`.
fn plate_element_at(track: &SlabTrack, x: f64) -> Option<usize> {
    let top = track.parameters.plate.depth;
    let solid = &track.solid;
    (0..solid.connectivity().len())
        .filter(|&e| {
            let nodes = solid.connectivity()[e];
            let c6 = solid.coordinates[nodes[6] as usize];
            matches!(track.component[nodes[0] as usize], Component::Plate(_))
                && c6[1].abs() < 1e-9
                && (c6[2] - top).abs() < 1e-9
        })
        .min_by(|&a, &b| {
            let centre = |e: usize| {
                let n = solid.connectivity()[e];
                0.5 * (solid.coordinates[n[0] as usize][0] + solid.coordinates[n[6] as usize][0])
            };
            (centre(a) - x).abs().total_cmp(&(centre(b) - x).abs())
        })
}
