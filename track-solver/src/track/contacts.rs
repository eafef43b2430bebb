//! The interface passes — isolation layer and subgrade: normal penalty forces, Coulomb friction, contact and
//! subgrade dashpots — run plate by plate, in parallel when the solid runs in parallel (the explicit step runs all
//! three in one pass, `contact_step`).
//!
//! The force laws are those of [`super::forces`]. A plate's group holds the isolation pairs between it and the slab
//! units on it and its own subgrade nodes: the pairs' upper nodes lie in those slab units, their lower nodes and the
//! support nodes in the plate, and no two groups share a node. So each group gets its own slices of the force
//! vector (no atomics, no locks), and the energy sums are added group by group in order: the result does not depend
//! on the number of threads.

use super::contact_law::{ContactMode, HISTORY, penalty};
use super::model::SlabTrack;
use super::relaxation::Relaxation;
use super::step_plan::ContactGroup;
use crate::integrator::HistoryEnergy;

/// A group with its slices of the concrete forces (upper and lower node ranges).
pub(super) struct GroupForces<'a> {
    pub(super) group: &'a ContactGroup,
    upper: &'a mut [[f64; 3]],
    lower: &'a mut [[f64; 3]],
}

impl GroupForces<'_> {
    /// Add `v` to component `c` of upper node `node`.
    #[inline]
    pub(super) fn add_upper(&mut self, node: usize, c: usize, v: f64) {
        self.upper[node - self.group.upper.start][c] += v;
    }
    /// Add `v` to component `c` of lower node `node`.
    #[inline]
    pub(super) fn add_lower(&mut self, node: usize, c: usize, v: f64) {
        self.lower[node - self.group.lower.start][c] += v;
    }
}

/// A group's force slices with its isolation pairs' and support nodes' friction histories.
pub(super) type GroupWithHistory<'a> = (GroupForces<'a>, &'a mut [f64], &'a mut [f64]);

/// Each group's force slices and friction histories (`history`: the `isolation` pairs' [`HISTORY`] values each,
/// then the support nodes').
pub(super) fn group_views<'a>(
    groups: &'a [ContactGroup],
    isolation: usize,
    history: &'a mut [f64],
    f: &'a mut [[f64; 3]],
) -> Vec<GroupWithHistory<'a>> {
    split(groups, f)
        .into_iter()
        .zip(history_views(groups, isolation, history))
        .map(|(view, (a, b))| (view, a, b))
        .collect()
}

/// Each group's friction histories: its isolation pairs' and its support nodes' (`history` as in [`group_views`]).
pub(super) fn history_views<'a>(
    groups: &[ContactGroup],
    isolation: usize,
    history: &'a mut [f64],
) -> Vec<(&'a mut [f64], &'a mut [f64])> {
    let (mut iso_history, mut sub_history) = history.split_at_mut(HISTORY * isolation);
    let mut items = Vec::with_capacity(groups.len());
    for g in groups {
        let (a, rest) = iso_history.split_at_mut(HISTORY * g.isolation.len());
        let (b, tail) = sub_history.split_at_mut(HISTORY * g.support.len());
        iso_history = rest;
        sub_history = tail;
        items.push((a, b));
    }
    items
}

/// Run `pass` on every group (in parallel if `parallel`) and add the results in group order.
pub(super) fn each_group_of<T: Send, R: Send + Copy + Default + std::ops::Add<Output = R>>(
    parallel: bool,
    items: Vec<T>,
    pass: impl Fn(T) -> R + Sync,
) -> R {
    use rayon::prelude::*;
    let parts: Vec<R> =
        if parallel { items.into_par_iter().map(&pass).collect() } else { items.into_iter().map(&pass).collect() };
    parts.into_iter().fold(R::default(), |a, b| a + b)
}

/// Split the concrete forces `f` into the groups' slices.
fn split<'a>(groups: &'a [ContactGroup], f: &'a mut [[f64; 3]]) -> Vec<GroupForces<'a>> {
    let mut uppers = Vec::with_capacity(groups.len());
    let mut rest = f;
    let mut at = 0;
    for g in groups {
        let (_, tail) = rest.split_at_mut(g.upper.start - at);
        let (mine, tail) = tail.split_at_mut(g.upper.len());
        uppers.push(mine);
        rest = tail;
        at = g.upper.end;
    }
    let mut views = Vec::with_capacity(groups.len());
    for (g, upper) in groups.iter().zip(uppers) {
        let (_, tail) = rest.split_at_mut(g.lower.start - at);
        let (lower, tail) = tail.split_at_mut(g.lower.len());
        views.push(GroupForces { group: g, upper, lower });
        rest = tail;
        at = g.lower.end;
    }
    views
}

impl SlabTrack {
    /// Run `pass` on every group (in parallel if the solid is) and add the results in group order.
    fn each_group<T: Send, R: Send + Copy + Default + std::ops::Add<Output = R>>(
        &self,
        items: Vec<T>,
        pass: impl Fn(T) -> R + Sync,
    ) -> R {
        each_group_of(self.solid.parallel, items, pass)
    }

    /// Normal penalty forces of the closed contacts into the concrete forces `f`; returns their stored energy [J].
    pub(crate) fn normal_pass(&self, u: &[f64], f: &mut [[f64; 3]], mode: ContactMode) -> f64 {
        let ni = self.isolation.len();
        self.each_group(split(&self.plan.contact_groups, f), |mut view| {
            let mut energy = 0.0;
            for i in view.group.isolation.clone() {
                let g = self.isolation_gap_of(u, i);
                if mode.acts(i, g) {
                    let q = &self.isolation[i];
                    let p = penalty(self.isolation_stiffness(i), g);
                    view.add_upper(q.upper, 2, p.force);
                    view.add_lower(q.lower, 2, -p.force);
                    energy += p.energy;
                }
            }
            for i in view.group.support.clone() {
                let g = self.support_gap_of(u, i);
                if mode.acts(ni + i, g) {
                    let p = penalty(self.support_stiffness(i), g);
                    view.add_lower(self.support[i].node, 2, p.force);
                    energy += p.energy;
                }
            }
            energy
        })
    }

    /// Coulomb friction of both interfaces (return mapping, updating `history`) into the concrete forces `f`.
    pub(crate) fn friction_pass(
        &self,
        u: &[f64],
        history: &mut [f64],
        f: &mut [[f64; 3]],
        mode: ContactMode,
    ) -> HistoryEnergy {
        let ni = self.isolation.len();
        let items = group_views(&self.plan.contact_groups, ni, history, f);
        let energy = self.each_group(items, |(mut view, iso_h, sub_h)| {
            let (mut stored, mut dissipated) = (0.0, 0.0);
            for (i, h) in view.group.isolation.clone().zip(iso_h.chunks_exact_mut(HISTORY)) {
                let q = &self.isolation[i];
                let g = self.isolation_gap_of(u, i);
                let normal = if mode.acts(i, g) { penalty(self.isolation_stiffness(i), g).normal } else { 0.0 };
                let s = [u[3 * q.upper] - u[3 * q.lower], u[3 * q.upper + 1] - u[3 * q.lower + 1]];
                let (t, e, d) = self.isolation_friction(i, h, normal, s);
                for c in 0..2 {
                    view.add_upper(q.upper, c, t[c]);
                    view.add_lower(q.lower, c, -t[c]);
                }
                stored += e;
                dissipated += d;
            }
            for (i, h) in view.group.support.clone().zip(sub_h.chunks_exact_mut(HISTORY)) {
                let node = self.support[i].node;
                let g = self.support_gap_of(u, i);
                let normal = if mode.acts(ni + i, g) { penalty(self.support_stiffness(i), g).normal } else { 0.0 };
                let (t, e, lost) = self.support_friction(i, h, normal, [u[3 * node], u[3 * node + 1]]);
                view.add_lower(node, 0, t[0]);
                view.add_lower(node, 1, t[1]);
                stored += e;
                dissipated += lost;
            }
            Energy(stored, dissipated)
        });
        HistoryEnergy { stored: energy.0, dissipated: energy.1 }
    }

    /// Subgrade dashpots (relative to the ground's rate) and, with relaxation damping `r`, the closed contacts'
    /// dashpots, of velocities `v`, into the concrete forces `f`; returns their power [W].
    pub(crate) fn contact_damping_pass(&self, r: &Relaxation, u: &[f64], v: &[f64], f: &mut [[f64; 3]]) -> f64 {
        self.each_group(split(&self.plan.contact_groups, f), |mut view| {
            let mut power = 0.0;
            for i in view.group.support.clone() {
                if self.support_gap_of(u, i) < 0.0 {
                    let node = self.support[i].node;
                    let (force, p) = self.support_dashpot(r, i, v[3 * node + 2]);
                    view.add_lower(node, 2, force);
                    power += p;
                }
            }
            if r.contact_damping > 0.0 {
                for i in view.group.isolation.clone() {
                    if self.isolation_gap_of(u, i) < 0.0 {
                        let q = &self.isolation[i];
                        let c = self.isolation_dashpot(r, i);
                        let rate = v[3 * q.upper + 2] - v[3 * q.lower + 2];
                        view.add_upper(q.upper, 2, c * rate);
                        view.add_lower(q.lower, 2, -c * rate);
                        power += c * rate * rate;
                    }
                }
            }
            power
        })
    }
}

/// Stored and dissipated energy, added group by group.
#[derive(Debug, Clone, Copy, Default)]
struct Energy(f64, f64);

impl std::ops::Add for Energy {
    type Output = Energy;
    fn add(self, o: Energy) -> Energy {
        Energy(self.0 + o.0, self.1 + o.1)
    }
}
