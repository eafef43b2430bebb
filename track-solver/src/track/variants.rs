//! The paper's four model variants on one mesh (§2.2, Figure 5), all derived from one preload so that they differ
//! only where the paper says they do.
//!
//! With G the gravity equilibrium on the flat subgrade and P the preloaded (Model-C) equilibrium under the heave h(x):
//! - **No frost**: state G, flat subgrade, no rail irregularity.
//! - **Model-A** (rail irregularity only): state G on the flat subgrade — structure unbent and fully supported — and
//!   the rail irregularity r_A(x) = w_P(x) − w_G(x), the vertical rail deformation the heave caused, per rail node.
//! - **Model-B** (irregularity and contact loss): state G — the structure unstressed by the heave — with P's
//!   plate–subgrade gaps g_P = max(0, u_z,P − h) imported as voids: the subgrade surface under every node where
//!   g_P > 0 is set to u_z,G − g_P (elsewhere it stays flat, where G is in equilibrium); rail irregularity r_A.
//!   Over the voids B is not in equilibrium: gravity settles the unsupported plate into them
//!   ([`super::preload::settle`] before a run; on the coarse mesh's 0.10 m plate over a 5 m / 10 mm heave by up
//!   to 4.6 mm into voids up to 5.7 mm deep, `tests/slab_track.rs`), as in the literature's Model-B, where the
//!   contact loss is an initial gap under an otherwise unchanged track.
//! - **Model-C**: state P (displacements, friction history) on the heave surface, no imported irregularity.
//!
//! The rail geometry the wheels see — the rail's displacement plus the imported irregularity — is therefore the same
//! in A, B and C at the start of running.

use wheel_rail::heave::HeaveShape;

use super::model::SlabTrack;
use super::preload;
use super::statics::Equilibrium;
use crate::error::TrackError;
use crate::rail::RAIL_DOFS;

/// One of the paper's model variants.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum Variant {
    /// No frost heave.
    NoFrost,
    /// Rail irregularity only.
    ModelA,
    /// Rail irregularity and contact-loss gaps.
    ModelB,
    /// The preloaded track.
    ModelC,
}

/// The initial state of a variant: what a dynamic run starts from.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct InitialState {
    /// Which variant.
    pub variant: Variant,
    /// Displacements [m, rad].
    pub displacement: Vec<f64>,
    /// Friction history.
    pub history: Vec<f64>,
    /// Subgrade surface elevation per support node [m].
    pub surface: Vec<f64>,
    /// Vertical rail irregularity per rail node, for rails 0 and 1 [m] (added to the rail's position where the wheels
    /// meet it).
    pub rail_irregularity: [Vec<f64>; 2],
}

impl InitialState {
    /// The no-frost state: `gravity`, the track's equilibrium under its own weight on the flat subgrade (from
    /// [`super::statics::StaticSolver`] or [`super::preload`]), with no rail irregularity.
    pub fn no_frost(track: &SlabTrack, gravity: &Equilibrium) -> Self {
        Self {
            variant: Variant::NoFrost,
            displacement: gravity.displacement.clone(),
            history: gravity.history.clone(),
            surface: vec![0.0; track.support.len()],
            rail_irregularity: std::array::from_fn(|r| vec![0.0; track.rails[r].nodes()]),
        }
    }

    /// Put this state's subgrade surface on `track` (the state's displacements go into the explicit state).
    pub fn apply_surface(&self, track: &mut SlabTrack) {
        track.surface.clone_from(&self.surface);
    }

    /// Vertical rail geometry the wheels see on rail `r`: displacement plus irregularity, per rail node [m].
    pub fn rail_geometry(&self, track: &SlabTrack, r: usize) -> Vec<f64> {
        let off = track.rail_offset(r);
        (0..track.rails[r].nodes())
            .map(|i| self.displacement[off + RAIL_DOFS * i + 2] + self.rail_irregularity[r][i])
            .collect()
    }
}

fn rail_vertical(track: &SlabTrack, u: &[f64], r: usize) -> Vec<f64> {
    let off = track.rail_offset(r);
    (0..track.rails[r].nodes()).map(|i| u[off + RAIL_DOFS * i + 2]).collect()
}

/// The four variants from the implicit preload of `heave` (`increments` heave steps, equilibrium `tolerance`), in the
/// order no frost, A, B, C. Leaves the track's surface flat.
pub fn variants(
    track: &mut SlabTrack,
    heave: &dyn HeaveShape,
    increments: usize,
    tolerance: f64,
) -> Result<[InitialState; 4], TrackError> {
    let (gravity, preloaded) = preload::implicit(track, heave, increments, tolerance)?;
    let heave_surface = track.surface.clone();
    let flat = vec![0.0; track.support.len()];
    let gaps: Vec<f64> =
        (0..track.support.len()).map(|i| track.support_gap_of(&preloaded.displacement, i).max(0.0)).collect();
    let surface_b: Vec<f64> = track
        .support
        .iter()
        .zip(&gaps)
        .map(|(s, &g)| if g > 0.0 { gravity.displacement[3 * s.node + 2] - g } else { 0.0 })
        .collect();
    track.surface.clone_from(&flat);
    let irregularity: [Vec<f64>; 2] = std::array::from_fn(|r| {
        rail_vertical(track, &preloaded.displacement, r)
            .iter()
            .zip(rail_vertical(track, &gravity.displacement, r))
            .map(|(p, q)| p - q)
            .collect()
    });
    let none: [Vec<f64>; 2] = std::array::from_fn(|r| vec![0.0; track.rails[r].nodes()]);
    Ok([
        InitialState::no_frost(track, &gravity),
        InitialState {
            variant: Variant::ModelA,
            displacement: gravity.displacement.clone(),
            history: gravity.history.clone(),
            surface: flat,
            rail_irregularity: irregularity.clone(),
        },
        InitialState {
            variant: Variant::ModelB,
            rail_irregularity: irregularity,
            displacement: gravity.displacement.clone(),
            history: gravity.history.clone(),
            surface: surface_b,
        },
        InitialState {
            variant: Variant::ModelC,
            displacement: preloaded.displacement,
            history: preloaded.history,
            surface: heave_surface,
            rail_irregularity: none,
        },
    ])
}
