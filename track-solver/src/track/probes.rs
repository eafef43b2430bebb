//! The coupling interface and the paper's probes.
//!
//! - Wheel loads on a rail at any x (forces and torque to the rail nodes by the element shape functions) and the
//!   rail's displacement, velocity, roll and slopes at any x ([`crate::rail::Rail`]).
//! - Position A (paper Figure 7): the slab end above the foundation-plate end nearest to the heave crest, on the
//!   slab's top surface at the track centre line — where the lever upturns. Its vertical displacement and
//!   acceleration are the paper's Figures 12 and 14.
//! - Position B: the plate–subgrade interface in the contact-loss zone, on the centre line where the preload's gap
//!   is largest; contact pressure p = k_s·⟨−g⟩ (Figure 13).
//! - Along x: the plate's longitudinal top-surface stress and the gap profile ([`SlabTrack::profiles`]).

use super::model::{Component, SlabTrack};
use crate::error::TrackError;
use crate::rail::{RAIL_DOFS, RailLoad, RailPoint};

impl SlabTrack {
    fn rail_index(&self, rail: usize) -> Result<usize, TrackError> {
        if rail < 2 {
            Ok(rail)
        } else {
            Err(TrackError::InvalidParameter {
                name: "rail index",
                value: rail as f64,
                range: "0 (y = +b) or 1 (y = −b)",
            })
        }
    }

    /// Add a wheel load on `rail` at `x` to the global load vector `f`.
    pub fn add_rail_load(&self, rail: usize, x: f64, load: &RailLoad, f: &mut [f64]) -> Result<(), TrackError> {
        let r = self.rail_index(rail)?;
        let (off, len) = (self.rail_offset(r), RAIL_DOFS * self.rails[r].nodes());
        self.rails[r].add_load(x, load, &mut f[off..off + len])
    }

    /// The state of `rail` at `x` from global displacements `u` and velocities `v`.
    pub fn rail_point(&self, rail: usize, x: f64, u: &[f64], v: &[f64]) -> Result<RailPoint, TrackError> {
        let r = self.rail_index(rail)?;
        let (off, len) = (self.rail_offset(r), RAIL_DOFS * self.rails[r].nodes());
        self.rails[r].point(&u[off..off + len], &v[off..off + len], x)
    }

    /// The slab-top node nearest to (x, y).
    pub fn slab_top_node(&self, x: f64, y: f64) -> usize {
        let top = self.layout.slab_top();
        (0..self.solid.nodes())
            .filter(|&n| {
                matches!(self.component[n], Component::Slab(_)) && (self.solid.coordinates[n][2] - top).abs() < 1e-9
            })
            .min_by(|&a, &b| {
                let d =
                    |n: usize| (self.solid.coordinates[n][0] - x).powi(2) + (self.solid.coordinates[n][1] - y).powi(2);
                d(a).total_cmp(&d(b))
            })
            .unwrap_or(0)
    }

    /// Position A for a heave crest at `crest`: the slab-top node at the slab end over the plate end nearest to the
    /// crest, on the centre line.
    pub fn position_a(&self, crest: f64) -> usize {
        let end = self
            .layout
            .plates
            .iter()
            .flat_map(|p| [p.0, p.1])
            .min_by(|a, b| (a - crest).abs().total_cmp(&(b - crest).abs()))
            .unwrap_or(0.0);
        self.slab_top_node(end, 0.0)
    }

    /// Position B of preloaded displacements `u`: the support node on the centre line with the largest gap (index
    /// into [`SlabTrack::support`]); `None` when nothing lifts off.
    pub fn position_b(&self, u: &[f64]) -> Option<usize> {
        (0..self.support.len())
            .filter(|&i| self.solid.coordinates[self.support[i].node][1].abs() < 1e-9)
            .map(|i| (i, self.support_gap_of(u, i)))
            .filter(|(_, g)| *g > 0.0)
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(i, _)| i)
    }

    /// Plate–subgrade contact pressure at support node `i` [Pa].
    pub fn contact_pressure(&self, u: &[f64], i: usize) -> f64 {
        (-self.parameters.subgrade.stiffness * self.support_gap_of(u, i)).max(0.0)
    }
}
