//! The interface passes — isolation layer and subgrade: normal penalty forces, Coulomb friction, contact and
//! subgrade dashpots — run plate by plate, in parallel when the solid runs in parallel (the explicit step runs all
//! three in one pass, `contact_step`).
//!
//! The force laws are those of [`super::forces`]. A plate's group holds the isolation pairs between it and the slab
//! units on it and its own subgrade nodes: the pairs' upper nodes lie in those slab units, their lower nodes and the
//! support nodes in the plate, and no two groups share a node. So each group gets its own slices of the force
//! vector (no atomics, no locks), and the energy sums are added group by group in order: the result does not depend
//! on the number of threads.

use std::ops::Range;

use super::contact_step::penalty;
use super::forces::{ContactMode, HISTORY};
use super::model::{Component, NodePair, SlabTrack, SupportNode};
use crate::error::TrackError;
use crate::integrator::HistoryEnergy;

/// The contacts of one foundation plate.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ContactGroup {
    /// Its isolation pairs (indices).
    pub isolation: Range<usize>,
    /// Its support nodes (indices).
    pub support: Range<usize>,
    /// Concrete nodes the pairs' upper sides lie in.
    pub upper: Range<usize>,
    /// Concrete nodes the pairs' lower sides and the support nodes lie in.
    pub lower: Range<usize>,
}

/// Group the contacts by plate; fails if the mesh order does not give each plate contiguous, disjoint contact and
/// node ranges with every upper range below every lower range (the mesh builder's order always does).
pub(crate) fn groups_of(
    isolation: &[NodePair],
    support: &[SupportNode],
    component: &[Component],
) -> Result<Vec<ContactGroup>, TrackError> {
    let plate_of = |node: usize| match component.get(node) {
        Some(Component::Plate(p)) => Some(*p),
        _ => None,
    };
    let bad = |why: String| TrackError::Solver { what: "grouping the interface contacts by plate", why };
    let mut groups: Vec<ContactGroup> = Vec::new();
    let span = |r: &mut Option<Range<usize>>, n: usize| {
        *r = Some(match r.take() {
            Some(r) => r.start.min(n)..r.end.max(n + 1),
            None => n..n + 1,
        })
    };
    let mut i = 0;
    let mut s = 0;
    while i < isolation.len() || s < support.len() {
        let plate = isolation
            .get(i)
            .map(|q| q.lower)
            .or(support.get(s).map(|n| n.node))
            .and_then(plate_of)
            .ok_or_else(|| bad("a contact whose lower node is not in a plate".into()))?;
        let (mut upper, mut lower) = (None, None);
        let (i0, s0) = (i, s);
        while i < isolation.len() && plate_of(isolation[i].lower) == Some(plate) {
            span(&mut upper, isolation[i].upper);
            span(&mut lower, isolation[i].lower);
            i += 1;
        }
        while s < support.len() && plate_of(support[s].node) == Some(plate) {
            span(&mut lower, support[s].node);
            s += 1;
        }
        let lower = lower.ok_or_else(|| bad(format!("plate {plate} has no contacts")))?;
        let upper = upper.unwrap_or(lower.start..lower.start);
        if i == i0 && s == s0 {
            return Err(bad(format!("plate {plate}'s contacts are not contiguous")));
        }
        groups.push(ContactGroup { isolation: i0..i, support: s0..s, upper, lower });
    }
    let upper_end = groups.iter().map(|g| g.upper.end).max().unwrap_or(0);
    for (k, g) in groups.iter().enumerate() {
        let ordered = |a: &Range<usize>, b: &Range<usize>| a.end <= b.start;
        if k > 0 && (!ordered(&groups[k - 1].upper, &g.upper) || !ordered(&groups[k - 1].lower, &g.lower)) {
            return Err(bad(format!("plate group {k}'s nodes overlap or precede the previous group's")));
        }
        if g.lower.start < upper_end {
            return Err(bad(format!("plate group {k}'s lower nodes lie among the slab units' nodes")));
        }
    }
    Ok(groups)
}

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
        self.each_group(split(&self.contact_groups, f), |mut view| {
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
        let items = group_views(&self.contact_groups, ni, history, f);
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

    /// Subgrade dashpots (relative to the ground's rate) and, with relaxation damping, the closed contacts'
    /// dashpots, of velocities `v`, into the concrete forces `f`; returns their power [W].
    pub(crate) fn contact_damping_pass(&self, u: &[f64], v: &[f64], f: &mut [[f64; 3]]) -> f64 {
        self.each_group(split(&self.contact_groups, f), |mut view| {
            let mut power = 0.0;
            for i in view.group.support.clone() {
                if self.support_gap_of(u, i) < 0.0 {
                    let node = self.support[i].node;
                    let (force, p) = self.support_dashpot(i, v[3 * node + 2]);
                    view.add_lower(node, 2, force);
                    power += p;
                }
            }
            if self.contact_damping > 0.0 {
                for i in view.group.isolation.clone() {
                    if self.isolation_gap_of(u, i) < 0.0 {
                        let q = &self.isolation[i];
                        let c = self.isolation_dashpot(i);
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::track::TrackParameters;

    /// The coarse track's groups cover every contact once, in order, with disjoint node ranges that hold their
    /// contacts' nodes; a contact list out of plate order is refused.
    #[test]
    fn groups_cover_every_contact_with_disjoint_nodes() {
        let track = SlabTrack::new(&TrackParameters::default()).unwrap();
        let groups = &track.contact_groups;
        assert_eq!(groups.len(), track.layout.plates.len(), "one group per plate");
        assert_eq!(groups.first().unwrap().isolation.start, 0);
        assert_eq!(groups.last().unwrap().isolation.end, track.isolation.len());
        assert_eq!(groups.last().unwrap().support.end, track.support.len());
        for w in groups.windows(2) {
            assert_eq!(w[0].isolation.end, w[1].isolation.start);
            assert_eq!(w[0].support.end, w[1].support.start);
            assert!(w[0].upper.end <= w[1].upper.start && w[0].lower.end <= w[1].lower.start);
        }
        for g in groups {
            assert!(g.isolation.clone().all(|i| g.upper.contains(&track.isolation[i].upper) && g.lower.contains(&track.isolation[i].lower)));
            assert!(g.support.clone().all(|i| g.lower.contains(&track.support[i].node)));
        }
        let mut shuffled = track.support.clone();
        shuffled.swap(0, track.support.len() - 1);
        let refused = groups_of(&track.isolation, &shuffled, &track.component);
        assert!(matches!(refused, Err(TrackError::Solver { .. })), "{refused:?}");
    }
}
