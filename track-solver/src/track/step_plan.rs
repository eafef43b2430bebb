//! How the explicit step shares out its work, formed once from the model's links and blocks and kept apart from
//! the force laws and the model: the contacts grouped by foundation plate ([`ContactGroup`]: no two groups share a
//! node, so each group gets its own slices of the force vector), the plate units of the step's parallel region
//! ([`PlateUnit`]: a plate's contact group with the concrete blocks its contacts join, [`super::unit_step`]) and the
//! order in which the region's threads claim the blocks ([`block_order`], [`super::unit_team`]). Each part is
//! checked as it is formed: a mesh order that would let two threads write one node is refused.

use std::ops::Range;

use super::links::{Component, NodePair, SupportNode};
use crate::error::TrackError;
use crate::solid::Block;

/// The work plan of the explicit step and the interface passes (module documentation).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct StepPlan {
    /// The contacts grouped by plate, in plate order.
    pub contact_groups: Vec<ContactGroup>,
    /// One plate unit per group.
    pub plate_units: Vec<PlateUnit>,
    /// The block tasks of the parallel region in claiming order: (unit, position among its blocks).
    pub block_order: Vec<(usize, usize)>,
}

impl StepPlan {
    /// The plan of a model with these interface links, node components and solid blocks; fails (naming the
    /// offending group, unit or block) if the mesh order does not give disjoint, ordered node ranges.
    pub fn new(
        isolation: &[NodePair],
        support: &[SupportNode],
        component: &[Component],
        blocks: &[Block],
    ) -> Result<Self, TrackError> {
        let contact_groups = groups_of(isolation, support, component)?;
        let plate_units = units_of(blocks, &contact_groups)?;
        let block_order = block_order(&plate_units, blocks);
        Ok(Self { contact_groups, plate_units, block_order })
    }
}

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
pub fn groups_of(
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

/// A plate unit: a contact group with the concrete blocks its contacts join.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PlateUnit {
    /// Its contact group (index into the groups).
    pub group: usize,
    /// The blocks of its slab units (consecutive, their nodes contiguous).
    pub upper_blocks: Range<usize>,
    /// Its plate's block.
    pub lower_block: usize,
    /// The nodes of its slab units' blocks.
    pub upper_nodes: Range<usize>,
    /// The nodes of its plate's block.
    pub lower_nodes: Range<usize>,
}

/// The plate units of `groups` over the solid's `blocks`: every block in exactly one unit, each group's upper nodes
/// within its slab blocks and its lower nodes within its plate block, the units' slab nodes below all plate nodes
/// and both in unit order (the mesh builder's order always gives this).
pub fn units_of(blocks: &[Block], groups: &[ContactGroup]) -> Result<Vec<PlateUnit>, TrackError> {
    let bad = |why: String| TrackError::Solver { what: "forming the plate units of the explicit step", why };
    let block_of = |node: usize| blocks.iter().position(|b| b.nodes.contains(&node));
    let mut owner: Vec<Option<usize>> = vec![None; blocks.len()];
    let mut units = Vec::with_capacity(groups.len());
    for (k, g) in groups.iter().enumerate() {
        let lower_block =
            block_of(g.lower.start).ok_or_else(|| bad(format!("group {k}'s lower nodes lie in no block")))?;
        let lower_nodes = blocks[lower_block].nodes.clone();
        if g.lower.end > lower_nodes.end {
            return Err(bad(format!(
                "group {k}'s lower nodes {:?} leave its plate block {lower_block} ({lower_nodes:?})",
                g.lower
            )));
        }
        let upper_blocks = if g.upper.is_empty() {
            lower_block..lower_block
        } else {
            let first =
                block_of(g.upper.start).ok_or_else(|| bad(format!("group {k}'s upper nodes lie in no block")))?;
            let last =
                block_of(g.upper.end - 1).ok_or_else(|| bad(format!("group {k}'s upper nodes lie in no block")))?;
            if last < first || (first..last).any(|b| blocks[b].nodes.end != blocks[b + 1].nodes.start) {
                return Err(bad(format!("group {k}'s slab blocks {first}..={last} are not contiguous")));
            }
            first..last + 1
        };
        let upper_nodes = match (upper_blocks.start, upper_blocks.end) {
            (a, b) if a < b => blocks[a].nodes.start..blocks[b - 1].nodes.end,
            _ => lower_nodes.start..lower_nodes.start,
        };
        for b in upper_blocks.clone().chain([lower_block]) {
            if let Some(other) = owner[b].replace(k) {
                return Err(bad(format!("block {b} belongs to groups {other} and {k}")));
            }
        }
        units.push(PlateUnit { group: k, upper_blocks, lower_block, upper_nodes, lower_nodes });
    }
    if let Some(b) = owner.iter().position(Option::is_none) {
        return Err(bad(format!("block {b} ({:?}) belongs to no plate unit", blocks[b].nodes)));
    }
    let slab_end = units.iter().map(|u| u.upper_nodes.end).max().unwrap_or(0);
    for (k, w) in units.windows(2).enumerate() {
        if w[0].upper_nodes.end > w[1].upper_nodes.start || w[0].lower_nodes.end > w[1].lower_nodes.start {
            return Err(bad(format!("plate unit {}'s nodes precede unit {k}'s", k + 1)));
        }
    }
    if units.first().is_some_and(|u| u.lower_nodes.start < slab_end) {
        return Err(bad("a plate's nodes lie among the slab units' nodes".into()));
    }
    Ok(units)
}

/// The block tasks of the region in the order they are claimed: (unit, position among the unit's blocks — its slab
/// units' blocks, then its plate's), largest block first, ties in unit and block order so the order is fixed.
/// Formed once with the plan.
pub fn block_order(units: &[PlateUnit], blocks: &[Block]) -> Vec<(usize, usize)> {
    let mut order: Vec<(usize, usize, usize)> = Vec::new();
    for (k, unit) in units.iter().enumerate() {
        for (j, b) in unit.upper_blocks.clone().chain([unit.lower_block]).enumerate() {
            order.push((k, j, blocks[b].elements.len()));
        }
    }
    order.sort_by_key(|&(k, j, elements)| (std::cmp::Reverse(elements), k, j));
    order.into_iter().map(|(k, j, _)| (k, j)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::track::{SlabTrack, TrackParameters};

    /// The coarse track's groups cover every contact once, in order, with disjoint node ranges that hold their
    /// contacts' nodes; a contact list out of plate order is refused.
    #[test]
    fn groups_cover_every_contact_with_disjoint_nodes() {
        let track = SlabTrack::new(&TrackParameters::default()).unwrap();
        let groups = &track.plan.contact_groups;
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

    /// The coarse track's units: one per plate, two slab blocks each, every block in one unit; groups whose
    /// contacts would join two units' blocks are refused.
    #[test]
    fn plate_units_cover_every_block_once() {
        let track = SlabTrack::new(&TrackParameters::default()).unwrap();
        let (blocks, groups) = (track.solid.blocks(), &track.plan.contact_groups);
        let units = units_of(blocks, groups).unwrap();
        assert_eq!(units.len(), track.layout.plates.len());
        let mut seen = vec![0; blocks.len()];
        for (k, u) in units.iter().enumerate() {
            assert_eq!(u.upper_blocks.len(), 2, "unit {k}: two slab units per plate");
            assert!(u.upper_nodes.start <= groups[k].upper.start && groups[k].upper.end <= u.upper_nodes.end);
            assert!(u.lower_nodes.start <= groups[k].lower.start && groups[k].lower.end <= u.lower_nodes.end);
            u.upper_blocks.clone().chain([u.lower_block]).for_each(|b| seen[b] += 1);
        }
        assert!(seen.iter().all(|&n| n == 1), "{seen:?}");
        let mut joined = groups.clone();
        joined[0].upper.end = joined[1].upper.start + 1;
        let refused = units_of(blocks, &joined);
        assert!(
            matches!(&refused, Err(TrackError::Solver { why, .. }) if why.contains("belongs to groups")),
            "{refused:?}"
        );
    }
}
