//! The per-contact force laws of the two interfaces ([`super::forces`] states them), shared by the separate passes of
//! [`super::contacts`] and by the explicit step's single pass over a plate's contacts ([`SlabTrack::group_step`]):
//!
//! - normal penalty of a closed contact (gap g < 0) of stiffness k = k_n·A: force k·g on the upper side's z (−k·g
//!   on the lower side), normal force −k·g, stored energy ½k·g² ([`super::contact_law::penalty`]);
//! - Coulomb friction by return mapping with the interface's k_t·A and μ ([`SlabTrack::isolation_friction`],
//!   [`SlabTrack::support_friction`]);
//! - dashpots of a closed contact: on the isolation layer the relaxation dashpot 2ζ·√(k·m_r); on the subgrade
//!   c_s·A (+ 2ζ·√(k·m) with relaxation damping) on the velocity relative to the ground's rate
//!   ([`SlabTrack::isolation_dashpot`], [`SlabTrack::support_dashpot`]).
//!
//! In the single pass the gap of each isolation pair and subgrade node is read once, then its normal, friction and
//! dashpot forces are added — with the actual contact status, the forces of the three separate passes
//! [`SlabTrack::normal_pass`], [`SlabTrack::friction_pass`] and [`SlabTrack::contact_damping_pass`], which read each
//! contact's displacements three times. Each contact node belongs to one contact, so every node receives its contact
//! forces in the same order as from the three passes (normal, then dashpot; friction); only the energy sums are
//! grouped differently (compared in `tests/fused_update.rs`).

use super::contact_law::{HISTORY, friction, penalty};
use super::model::SlabTrack;
use super::relaxation::Relaxation;
use super::step_plan::ContactGroup;
use crate::integrator::HistoryEnergy;

/// What a pass returns: the stored energy of the normal penalty springs [J], the friction springs' stored and
/// dissipated energy [J], and the dashpots' power [W].
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct ContactStep {
    pub(crate) normal: f64,
    pub(crate) friction: HistoryEnergy,
    pub(crate) power: f64,
}

impl std::ops::Add for ContactStep {
    type Output = ContactStep;
    fn add(self, o: ContactStep) -> ContactStep {
        ContactStep {
            normal: self.normal + o.normal,
            friction: HistoryEnergy {
                stored: self.friction.stored + o.friction.stored,
                dissipated: self.friction.dissipated + o.friction.dissipated,
            },
            power: self.power + o.power,
        }
    }
}

impl SlabTrack {
    /// Isolation pair `i`'s normal stiffness k_n·A [N/m].
    #[inline]
    pub(super) fn isolation_stiffness(&self, i: usize) -> f64 {
        self.parameters.isolation.normal_stiffness * self.isolation[i].area
    }

    /// Support node `i`'s normal stiffness k_s·A [N/m].
    #[inline]
    pub(super) fn support_stiffness(&self, i: usize) -> f64 {
        self.parameters.subgrade.stiffness * self.support[i].area
    }

    /// Isolation pair `i`'s friction at normal force `normal` and tangential slip `s` (upper minus lower, x and y)
    /// [m], updating its history `h`: (force on the upper side [N], stored [J], dissipated [J]).
    #[inline]
    pub(super) fn isolation_friction(&self, i: usize, h: &mut [f64], normal: f64, s: [f64; 2]) -> ([f64; 2], f64, f64) {
        let iso = &self.parameters.isolation;
        friction(h, normal, s, iso.tangential_stiffness * self.isolation[i].area, iso.friction)
    }

    /// Support node `i`'s friction at normal force `normal` and tangential displacement `s` [m] (the ground does
    /// not move sideways), updating its history `h`: (force on the node [N], stored [J], dissipated [J]).
    #[inline]
    pub(super) fn support_friction(&self, i: usize, h: &mut [f64], normal: f64, s: [f64; 2]) -> ([f64; 2], f64, f64) {
        let sub = &self.parameters.subgrade;
        friction(h, normal, s, sub.tangential_stiffness * self.support[i].area, sub.friction)
    }

    /// The relaxation dashpot 2ζ·√(k·m_r) of closed isolation pair `i` [N·s/m] (zero without relaxation damping).
    #[inline]
    pub(super) fn isolation_dashpot(&self, r: &Relaxation, i: usize) -> f64 {
        let q = &self.isolation[i];
        2.0 * r.contact_damping * (self.isolation_stiffness(i) * self.reduced_mass(q.upper, Some(q.lower))).sqrt()
    }

    /// The dashpot of closed support node `i` at vertical velocity `rate` [m/s]: c·(u̇_z − ż_s) with c = c_s·A
    /// (+ 2ζ·√(k·m) with relaxation damping), relative to the ground, which moves while a heave is ramped. Returns
    /// (force [N], power [W]): the power is that of the force on the track's node (the ground's side is prescribed
    /// motion).
    #[inline]
    pub(super) fn support_dashpot(&self, r: &Relaxation, i: usize, rate: f64) -> (f64, f64) {
        let s = &self.support[i];
        let mut c = self.parameters.subgrade.damping * s.area;
        if r.contact_damping > 0.0 {
            c += 2.0 * r.contact_damping * (self.support_stiffness(i) * self.reduced_mass(s.node, None)).sqrt();
        }
        let ground = r.surface_rate.get(i).copied().unwrap_or(0.0);
        let force = c * (rate - ground);
        (force, force * rate)
    }

    /// One explicit step's interface forces of plate group `group` in one pass: its upper nodes' state and forces in
    /// `upper`, its lower nodes' in `lower`, its isolation pairs' and support nodes' friction histories in `iso_h`
    /// and `sub_h`, with relaxation `r`.
    pub(crate) fn group_step(
        &self,
        r: &Relaxation,
        group: &ContactGroup,
        mut upper: Side<'_>,
        mut lower: Side<'_>,
        iso_h: &mut [f64],
        sub_h: &mut [f64],
    ) -> ContactStep {
        let mut out = ContactStep::default();
        for (i, h) in group.isolation.clone().zip(iso_h.chunks_exact_mut(HISTORY)) {
            let q = &self.isolation[i];
            let (up, low) = (upper.node(q.upper), lower.node(q.lower));
            let g = up.u[2] - low.u[2] + self.isolation_gap[i];
            let closed = g < 0.0;
            let mut normal = 0.0;
            if closed {
                let p = penalty(self.isolation_stiffness(i), g);
                up.f[2] += p.force;
                low.f[2] += -p.force;
                out.normal += p.energy;
                normal = p.normal;
            }
            let s = [up.u[0] - low.u[0], up.u[1] - low.u[1]];
            let (t, e, d) = self.isolation_friction(i, h, normal, s);
            for c in 0..2 {
                up.f[c] += t[c];
                low.f[c] += -t[c];
            }
            out.friction.stored += e;
            out.friction.dissipated += d;
            if r.contact_damping > 0.0 && closed {
                let c = self.isolation_dashpot(r, i);
                let rate = up.v[2] - low.v[2];
                up.f[2] += c * rate;
                low.f[2] += -(c * rate);
                out.power += c * rate * rate;
            }
        }
        for (i, h) in group.support.clone().zip(sub_h.chunks_exact_mut(HISTORY)) {
            let node = lower.node(self.support[i].node);
            let g = node.u[2] - self.surface[i];
            let closed = g < 0.0;
            let mut normal = 0.0;
            if closed {
                let p = penalty(self.support_stiffness(i), g);
                node.f[2] += p.force;
                out.normal += p.energy;
                normal = p.normal;
            }
            let (t, e, lost) = self.support_friction(i, h, normal, [node.u[0], node.u[1]]);
            node.f[0] += t[0];
            node.f[1] += t[1];
            out.friction.stored += e;
            out.friction.dissipated += lost;
            if closed {
                let (force, power) = self.support_dashpot(r, i, node.v[2]);
                node.f[2] += force;
                out.power += power;
            }
        }
        out
    }
}

/// A run of consecutive concrete nodes from node `first`: their displacements and velocities (read) and internal
/// forces (added to), 3 per node.
pub(crate) struct Side<'a> {
    pub(crate) first: usize,
    pub(crate) u: &'a [f64],
    pub(crate) v: &'a [f64],
    pub(crate) f: &'a mut [f64],
}

impl Side<'_> {
    /// Node `node`'s displacement [m], velocity [m/s] and internal forces [N] (three components each; one bounds
    /// check for the three).
    #[inline]
    fn node(&mut self, node: usize) -> NodeValues<'_> {
        let k = 3 * (node - self.first);
        NodeValues {
            u: self.u[k..k + 3].try_into().expect("three components"),
            v: self.v[k..k + 3].try_into().expect("three components"),
            f: (&mut self.f[k..k + 3]).try_into().expect("three components"),
        }
    }
}

/// One node of a [`Side`]: what a contact reads and adds to.
struct NodeValues<'a> {
    u: &'a [f64; 3],
    v: &'a [f64; 3],
    f: &'a mut [f64; 3],
}
