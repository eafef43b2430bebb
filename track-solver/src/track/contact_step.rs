//! One explicit step's interface forces in one pass over the contacts, plate by plate in parallel (as
//! [`super::contacts`]): for each isolation pair and subgrade node the gap is read once, then its normal penalty
//! force, its Coulomb friction (return mapping, updating the history) and its dashpots are added — the forces of
//! the three separate passes [`SlabTrack::normal_pass`], [`SlabTrack::friction_pass`] and
//! [`SlabTrack::contact_damping_pass`] with the actual contact status (closed where the gap g < 0), which read each
//! contact's displacements three times. Each contact node belongs to one contact, so every node receives its
//! contact forces in the same order as from the three passes (normal, then dashpot; friction); only the energy sums
//! are grouped differently (compared in `tests/fused_update.rs`).

use super::contacts::{each_group_of, group_views};
use super::forces::{HISTORY, friction};
use super::model::SlabTrack;
use crate::integrator::HistoryEnergy;

/// What the pass returns: the stored energy of the normal penalty springs [J], the friction springs' stored and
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
            friction: HistoryEnergy { stored: self.friction.stored + o.friction.stored, dissipated: self.friction.dissipated + o.friction.dissipated },
            power: self.power + o.power,
        }
    }
}

impl SlabTrack {
    /// The interface forces of one explicit step (normal, friction updating `history`, dashpots of velocities `v`)
    /// at displacements `u`, into the concrete forces `f`.
    pub(crate) fn contact_step_pass(&self, u: &[f64], v: &[f64], history: &mut [f64], f: &mut [[f64; 3]]) -> ContactStep {
        let (iso, sub) = (&self.parameters.isolation, &self.parameters.subgrade);
        let damping = self.contact_damping;
        let items = group_views(&self.contact_groups, self.isolation.len(), history, f);
        each_group_of(self.solid.parallel, items, |(mut view, iso_h, sub_h)| {
            let mut out = ContactStep::default();
            for (i, h) in view.group.isolation.clone().zip(iso_h.chunks_exact_mut(HISTORY)) {
                let q = &self.isolation[i];
                let g = self.isolation_gap_of(u, i);
                let closed = g < 0.0;
                let k = iso.normal_stiffness * q.area;
                if closed {
                    view.add_upper(q.upper, 2, k * g);
                    view.add_lower(q.lower, 2, -k * g);
                    out.normal += 0.5 * k * g * g;
                }
                let normal = if closed { -iso.normal_stiffness * q.area * g } else { 0.0 };
                let s = [u[3 * q.upper] - u[3 * q.lower], u[3 * q.upper + 1] - u[3 * q.lower + 1]];
                let (t, e, d) = friction(h, normal, s, iso.tangential_stiffness * q.area, iso.friction);
                for c in 0..2 {
                    view.add_upper(q.upper, c, t[c]);
                    view.add_lower(q.lower, c, -t[c]);
                }
                out.friction.stored += e;
                out.friction.dissipated += d;
                if damping > 0.0 && closed {
                    let c = 2.0 * damping * (k * self.reduced_mass(q.upper, Some(q.lower))).sqrt();
                    let rate = v[3 * q.upper + 2] - v[3 * q.lower + 2];
                    view.add_upper(q.upper, 2, c * rate);
                    view.add_lower(q.lower, 2, -c * rate);
                    out.power += c * rate * rate;
                }
            }
            for (i, h) in view.group.support.clone().zip(sub_h.chunks_exact_mut(HISTORY)) {
                let s = &self.support[i];
                let g = self.support_gap_of(u, i);
                let closed = g < 0.0;
                let k = sub.stiffness * s.area;
                if closed {
                    view.add_lower(s.node, 2, k * g);
                    out.normal += 0.5 * k * g * g;
                }
                let normal = if closed { -sub.stiffness * s.area * g } else { 0.0 };
                let (t, e, lost) = friction(h, normal, [u[3 * s.node], u[3 * s.node + 1]], sub.tangential_stiffness * s.area, sub.friction);
                view.add_lower(s.node, 0, t[0]);
                view.add_lower(s.node, 1, t[1]);
                out.friction.stored += e;
                out.friction.dissipated += lost;
                if closed {
                    let mut c = sub.damping * s.area;
                    if damping > 0.0 {
                        c += 2.0 * damping * (k * self.reduced_mass(s.node, None)).sqrt();
                    }
                    // relative to the ground, which moves while a heave is ramped ([`SlabTrack::contact_damping_pass`])
                    let ground = self.surface_rate.get(i).copied().unwrap_or(0.0);
                    let force = c * (v[3 * s.node + 2] - ground);
                    view.add_lower(s.node, 2, force);
                    out.power += force * v[3 * s.node + 2];
                }
            }
            out
        })
    }
}
