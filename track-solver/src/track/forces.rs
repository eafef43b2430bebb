//! The slab track as a [`Structure`]: internal, damping and friction forces.
//!
//! - Concrete: hex8 with assumed-strain stabilisation ([`crate::solid::Solid`]); rails: [`crate::rail::Rail`].
//! - Fastener: f = K·(u_rail − u_slab) per direction (K_x, K_y, K_z), roll moment k_v·b²/12·θ_x on the rail (the
//!   slab's own rotation is neglected), dampers C on the relative velocities; linear in tension and compression.
//! - Groove cushion: linear springs in x and y between the SCC-bottom and plate-top nodes.
//! - Isolation layer: gap g = u_z,upper − u_z,lower + g₀; normal force k_n·A·⟨−g⟩ (compression only), energy
//!   ½k_n·A·g² while closed.
//! - Subgrade: gap g = u_z − z_s(x) with the surface elevation z_s (the heave); force k_s·A·⟨−g⟩, damping
//!   c_s·A·(u̇_z − ż_s) while in contact (ż_s the ground's rate while a heave is ramped).
//! - Coulomb friction on both interfaces by an elastic predictor and return mapping (Wriggers 2006, §5.2):
//!   trial f_t = f_t,old + k_t·A·Δs with Δs the tangential relative displacement since the last step; if
//!   |f_t| > μ·f_n it is scaled back to the cone. The dissipation of a step is the work of the mean force over it
//!   less the change of the stored energy |f_t|²/(2k_t A) — slip work, and the energy released when a falling normal
//!   force shrinks the cone. An open contact carries no tangential force. History per contact: (f_t,x, f_t,y, s_x, s_y).
//! - Rail ends: dashpots on all six motions of each rail's end nodes (axial, lateral, vertical, torsion and both
//!   bending rotations; [`crate::rail::Rail::end_dashpots`]), so rail waves leave the model; time-centred by the
//!   integrator ([`crate::integrator::Structure::grounded_dashpots`]), as the rotational ones exceed the explicit
//!   damping limit.
//! - Optional relaxation damping: mass-proportional α·m·u̇ and, on closed interface springs, dashpots 2ζ·√(k·m_r)
//!   (m_r the pair's reduced mass; on the subgrade relative to the ground's rate): [`super::relaxation`], run as
//!   [`Relaxed`].

use super::contact_law::{ContactMode, HISTORY};
use super::model::SlabTrack;
use super::relaxation::{self, Relaxation};
use crate::integrator::{HistoryEnergy, NodeUpdate, StepForces, StoredEnergy, Structure, UpdateSlices};
use crate::rail::RAIL_DOFS;

impl SlabTrack {
    fn fastener_stiffness(&self) -> [f64; 4] {
        let f = &self.parameters.fastener;
        [
            f.longitudinal_stiffness,
            f.lateral_stiffness,
            f.vertical_stiffness,
            f.vertical_stiffness * f.foot_width * f.foot_width / 12.0,
        ]
    }

    fn fastener_damping(&self) -> [f64; 4] {
        let f = &self.parameters.fastener;
        [
            f.longitudinal_damping,
            f.lateral_damping,
            f.vertical_damping,
            f.vertical_damping * f.foot_width * f.foot_width / 12.0,
        ]
    }

    /// Gap of isolation pair `i` [m].
    #[inline]
    pub fn isolation_gap_of(&self, u: &[f64], i: usize) -> f64 {
        let q = &self.isolation[i];
        u[3 * q.upper + 2] - u[3 * q.lower + 2] + self.isolation_gap[i]
    }

    /// Gap of support node `i` above the subgrade surface [m].
    #[inline]
    pub fn support_gap_of(&self, u: &[f64], i: usize) -> f64 {
        u[3 * self.support[i].node + 2] - self.surface[i]
    }

    /// Which contacts are closed (gap ≤ 0) at displacements `u`: isolation pairs, then support nodes — the order of
    /// the static solver's contact status ([`super::statics`]).
    pub fn contact_status(&self, u: &[f64]) -> Vec<bool> {
        (0..self.isolation.len())
            .map(|i| self.isolation_gap_of(u, i) <= 0.0)
            .chain((0..self.support.len()).map(|i| self.support_gap_of(u, i) <= 0.0))
            .collect()
    }

    /// Forces of everything but friction, with the contacts acting as `mode` says.
    pub(crate) fn elastic_forces(&self, u: &[f64], f: &mut [f64], mode: ContactMode) -> StoredEnergy {
        self.elastic_forces_with(u, f, mode, true)
    }

    /// [`Self::elastic_forces`], with the concrete's energy split computed only if `account`.
    fn elastic_forces_with(&self, u: &[f64], f: &mut [f64], mode: ContactMode, account: bool) -> StoredEnergy {
        let ns = 3 * self.solid.nodes();
        f[ns..].iter_mut().for_each(|x| *x = 0.0);
        let (u3, _) = u[..ns].as_chunks::<3>();
        let (f3, _) = f[..ns].as_chunks_mut::<3>();
        let concrete = if account {
            self.solid.internal_forces(u3, f3)
        } else {
            self.solid.forces(u3, f3);
            Default::default()
        };
        let rest = self.add_links_and_contacts(u, f, mode);
        StoredEnergy { strain: concrete.strain + rest.strain, hourglass: concrete.hourglass, contact: rest.contact }
    }

    /// Add the forces of the rails, fasteners, cushions and the contacts' normal springs to `f`, and return their
    /// stored energies.
    fn add_links_and_contacts(&self, u: &[f64], f: &mut [f64], mode: ContactMode) -> StoredEnergy {
        let mut energy = self.add_links(u, f);
        let (f3, _) = f[..3 * self.solid.nodes()].as_chunks_mut::<3>();
        energy.contact += self.normal_pass(u, f3, mode);
        energy
    }

    /// The rails' internal forces and the fasteners' and cushions' spring forces; returns their strain energy.
    fn add_links(&self, u: &[f64], f: &mut [f64]) -> StoredEnergy {
        let mut energy = StoredEnergy::default();
        for r in 0..2 {
            let (off, len) = (self.rail_offset(r), RAIL_DOFS * self.rails[r].nodes());
            energy.strain += self.rails[r].add_internal_forces(&u[off..off + len], &mut f[off..off + len]);
        }
        let k = self.fastener_stiffness();
        for link in &self.fasteners {
            let (rn, sn) = (self.rail_offset(link.rail) + RAIL_DOFS * link.rail_node, 3 * link.slab_node);
            for c in 0..3 {
                let d = u[rn + c] - u[sn + c];
                f[rn + c] += k[c] * d;
                f[sn + c] -= k[c] * d;
                energy.strain += 0.5 * k[c] * d * d;
            }
            f[rn + 3] += k[3] * u[rn + 3];
            energy.strain += 0.5 * k[3] * u[rn + 3] * u[rn + 3];
        }
        for link in &self.cushions {
            for c in 0..2 {
                let d = u[3 * link.upper + c] - u[3 * link.lower + c];
                f[3 * link.upper + c] += link.stiffness * d;
                f[3 * link.lower + c] -= link.stiffness * d;
                energy.strain += 0.5 * link.stiffness * d * d;
            }
        }
        energy
    }

    /// Coulomb friction of both interfaces (return mapping, updating `history`) with the normal forces of `mode`.
    pub(crate) fn friction_forces(
        &self,
        u: &[f64],
        history: &mut [f64],
        f: &mut [f64],
        mode: ContactMode,
    ) -> HistoryEnergy {
        let (f3, _) = f[..3 * self.solid.nodes()].as_chunks_mut::<3>();
        self.friction_pass(u, history, f3, mode)
    }

    pub(crate) fn reduced_mass(&self, a: usize, b: Option<usize>) -> f64 {
        let ma = self.solid.mass[a];
        match b {
            Some(b) => ma * self.solid.mass[b] / (ma + self.solid.mass[b]),
            None => ma,
        }
    }
}

impl Structure for SlabTrack {
    fn dofs(&self) -> usize {
        self.masses.len()
    }

    fn masses(&self) -> Vec<f64> {
        self.masses.clone()
    }

    /// In parallel on the current pool where the track steps in parallel (the divisions would otherwise be a serial
    /// stretch of ≈ 1 ms per call on the paper-class track).
    fn inverse_masses(&self, out: &mut Vec<f64>) {
        use rayon::prelude::*;
        out.clear();
        if self.solid.parallel {
            out.par_extend(self.masses.par_iter().map(|m| 1.0 / m));
        } else {
            out.extend(self.masses.iter().map(|m| 1.0 / m));
        }
    }

    fn fixed_dofs(&self) -> Vec<usize> {
        Vec::new()
    }

    fn internal_forces(&self, u: &[f64], f: &mut [f64]) -> StoredEnergy {
        self.elastic_forces(u, f, ContactMode::Actual)
    }

    fn forces(&self, u: &[f64], f: &mut [f64]) {
        self.elastic_forces_with(u, f, ContactMode::Actual, false);
    }

    fn parallel(&self) -> bool {
        self.solid.parallel
    }

    /// [`SlabTrack::step_with`] without relaxation.
    fn forces_and_update(
        &self,
        s: UpdateSlices<'_>,
        history: &mut [f64],
        update: &NodeUpdate,
        account: bool,
    ) -> StepForces {
        self.step_with(&relaxation::NONE, s, history, update, account)
    }

    fn linearised_forces(&self, u: &[f64], f: &mut [f64]) {
        self.elastic_forces(u, f, ContactMode::AllClosed);
        let (kt, ks) = (self.parameters.isolation.tangential_stiffness, self.parameters.subgrade.tangential_stiffness);
        for q in &self.isolation {
            for c in 0..2 {
                let d = kt * q.area * (u[3 * q.upper + c] - u[3 * q.lower + c]);
                f[3 * q.upper + c] += d;
                f[3 * q.lower + c] -= d;
            }
        }
        for s in &self.support {
            for c in 0..2 {
                f[3 * s.node + c] += ks * s.area * u[3 * s.node + c];
            }
        }
    }

    fn grounded_dashpots(&self) -> Vec<(usize, f64)> {
        let mut out = Vec::new();
        if let Some(frequency) = self.parameters.rail_end_dashpots {
            for (r, rail) in self.rails.iter().enumerate() {
                let c = rail.end_dashpots(frequency);
                for node in [0, rail.nodes() - 1] {
                    let d = self.rail_offset(r) + RAIL_DOFS * node;
                    out.extend(c.iter().enumerate().map(|(k, &c)| (d + k, c)));
                }
            }
        }
        out
    }

    fn add_damping_forces(&self, u: &[f64], v: &[f64], f: &mut [f64]) -> f64 {
        self.damping_with(&relaxation::NONE, u, v, f)
    }

    fn history_len(&self) -> usize {
        HISTORY * (self.isolation.len() + self.support.len())
    }

    fn add_history_forces(&self, u: &[f64], history: &mut [f64], f: &mut [f64]) -> HistoryEnergy {
        self.friction_forces(u, history, f, ContactMode::Actual)
    }
}

impl SlabTrack {
    /// The links' forces and the fasteners' dampers first (they touch few concrete nodes), then the concrete plate
    /// unit by plate unit (`track::unit_step`): each unit's contacts' normal,
    /// friction and dashpot forces in one pass (`track::contact_step`), then its blocks' element loops with each
    /// concrete node updated as soon as its element forces are in ([`crate::solid::Solid::add_block_forces_and_update`]),
    /// then the rails' degrees of freedom; with relaxation `r`.
    fn step_with(
        &self,
        r: &Relaxation,
        mut s: UpdateSlices<'_>,
        history: &mut [f64],
        update: &NodeUpdate,
        account: bool,
    ) -> StepForces {
        let (u, v, f) = s.state_and_forces();
        let mut links = self.add_links(u, f);
        let dampers = self.add_fastener_damping(v, f);
        let (solid, rails) = s.split_at(3 * self.solid.nodes());
        let (concrete, sums, contacts) = if account {
            self.concrete_step::<true>(r, solid, history, update)
        } else {
            self.concrete_step::<false>(r, solid, history, update)
        };
        links.contact = contacts.normal;
        let sums = sums.then(update.apply(rails));
        let elastic = account.then_some(StoredEnergy {
            strain: concrete.strain + links.strain,
            hourglass: concrete.hourglass,
            contact: links.contact,
        });
        StepForces { elastic, friction: contacts.friction, damping_power: contacts.power + dampers, sums }
    }

    /// The fasteners' dashpots, the subgrade's and, with relaxation `r`, the closed contacts' of velocities `v` at
    /// displacements `u` into `f`; returns their power [W].
    fn damping_with(&self, r: &Relaxation, u: &[f64], v: &[f64], f: &mut [f64]) -> f64 {
        let power = self.add_fastener_damping(v, f);
        let (f3, _) = f[..3 * self.solid.nodes()].as_chunks_mut::<3>();
        power + self.contact_damping_pass(r, u, v, f3)
    }
}

/// A track with relaxation damping ([`super::relaxation`]), run as one structure by the quasi-static runs: the
/// track's forces with the relaxation's dashpots and mass-proportional damping added.
#[derive(Debug, Clone, Copy)]
pub struct Relaxed<'a> {
    /// The track.
    pub track: &'a SlabTrack,
    /// Its relaxation damping.
    pub relaxation: &'a Relaxation,
}

impl Structure for Relaxed<'_> {
    fn dofs(&self) -> usize {
        self.track.dofs()
    }
    fn masses(&self) -> Vec<f64> {
        self.track.masses()
    }
    fn inverse_masses(&self, out: &mut Vec<f64>) {
        self.track.inverse_masses(out)
    }
    fn fixed_dofs(&self) -> Vec<usize> {
        self.track.fixed_dofs()
    }
    fn internal_forces(&self, u: &[f64], f: &mut [f64]) -> StoredEnergy {
        self.track.internal_forces(u, f)
    }
    fn forces(&self, u: &[f64], f: &mut [f64]) {
        self.track.forces(u, f)
    }
    fn parallel(&self) -> bool {
        self.track.parallel()
    }
    fn forces_and_update(
        &self,
        s: UpdateSlices<'_>,
        history: &mut [f64],
        update: &NodeUpdate,
        account: bool,
    ) -> StepForces {
        self.track.step_with(self.relaxation, s, history, update, account)
    }
    fn linearised_forces(&self, u: &[f64], f: &mut [f64]) {
        self.track.linearised_forces(u, f)
    }
    fn grounded_dashpots(&self) -> Vec<(usize, f64)> {
        self.track.grounded_dashpots()
    }
    fn add_damping_forces(&self, u: &[f64], v: &[f64], f: &mut [f64]) -> f64 {
        self.track.damping_with(self.relaxation, u, v, f)
    }
    /// The relaxation's mass-proportional damping, which the integrator applies in its node update.
    fn mass_damping(&self) -> f64 {
        self.relaxation.mass_damping
    }
    fn history_len(&self) -> usize {
        self.track.history_len()
    }
    fn add_history_forces(&self, u: &[f64], history: &mut [f64], f: &mut [f64]) -> HistoryEnergy {
        self.track.add_history_forces(u, history, f)
    }
}

impl SlabTrack {
    /// The fasteners' dashpots of velocities `v` into `f`; returns their power [W].
    fn add_fastener_damping(&self, v: &[f64], f: &mut [f64]) -> f64 {
        let mut power = 0.0;
        let c = self.fastener_damping();
        for link in &self.fasteners {
            let (rn, sn) = (self.rail_offset(link.rail) + RAIL_DOFS * link.rail_node, 3 * link.slab_node);
            for d in 0..3 {
                let rate = v[rn + d] - v[sn + d];
                let force = c[d] * rate;
                f[rn + d] += force;
                f[sn + d] -= force;
                power += force * rate;
            }
            let roll = c[3] * v[rn + 3];
            f[rn + 3] += roll;
            power += roll * v[rn + 3];
        }
        power
    }
}
