//! The explicit step's concrete work in one parallel region, plate unit by plate unit.
//!
//! A plate unit is a foundation plate's block, the blocks of the slab units on it (slab and bonded SCC) and the
//! plate's contact group ([`super::contacts::ContactGroup`]): its isolation pairs join its slab units to its plate,
//! its support nodes lie in its plate, and nothing else the region does touches two units (the rails, fasteners,
//! grooves and dampers are added before it). So a unit's contacts' forces ([`SlabTrack::group_step`]), which read the
//! displacements and velocities before this step's update, are added first, and then its blocks' element loops run
//! with their fused node updates ([`crate::solid::Solid::add_block_forces_and_update`]). In parallel the units'
//! contacts and then all blocks are shared out by the pool's threads, which spin instead of sleeping while they wait
//! ([`super::unit_team`]).
//!
//! Why one region: a parallel region costs a wake-up of the idle worker each time (≈ 0.1–0.3 ms on the benchmark
//! machine, `machine/join_after_idle` in `docs/benchmarks.md`), as much as the whole contact pass; with the contacts
//! in a region of their own and the concrete in another the step paid it twice, and the contact pass did not scale.
//!
//! The sums are added in fixed orders — the contacts' group by group, the blocks' in block order after the update of
//! the nodes outside every block — so the result does not depend on the number of threads; each node receives its
//! contact forces before its element forces, as in the separate passes.

use std::ops::Range;

use super::contact_step::{ContactStep, Side};
use super::contacts::{ContactGroup, history_views};
use super::model::SlabTrack;
use crate::element::hex8::InternalEnergy;
use crate::error::TrackError;
use crate::integrator::{NodeUpdate, UpdateSlices, UpdateSums};
use crate::solid::Block;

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
pub(crate) fn units_of(blocks: &[Block], groups: &[ContactGroup]) -> Result<Vec<PlateUnit>, TrackError> {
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

/// A unit's work: the unit, its slab nodes' and plate nodes' update slices, its contacts' friction histories.
pub(super) type UnitWork<'s, 'a> = (&'s PlateUnit, UpdateSlices<'a>, UpdateSlices<'a>, (&'a mut [f64], &'a mut [f64]));

/// A block's result: its stored energies and its update's sums.
pub(super) type BlockResult = (InternalEnergy, UpdateSums);

/// A block's update slices, with its index.
pub(super) type BlockWork<'a> = (usize, UpdateSlices<'a>);

impl SlabTrack {
    /// The contact forces and the concrete's element forces added to the internal forces of `s` (the concrete's
    /// degrees of freedom, 3 per node, which already hold the links' forces), every concrete node updated by
    /// `update` once its forces are complete; `history` the contacts' friction histories. Returns the concrete's
    /// stored energies (with `ENERGY`; zero otherwise), the update's sums and the contacts' energies and power.
    /// In parallel (`solid.parallel`) the units' contacts and then their blocks are shared out by
    /// [`super::unit_team::UnitTeam`]; the results are added in the same orders either way.
    pub(crate) fn concrete_step<const ENERGY: bool>(
        &self,
        s: UpdateSlices<'_>,
        history: &mut [f64],
        update: &NodeUpdate,
    ) -> (InternalEnergy, UpdateSums, ContactStep) {
        let units = &self.plate_units;
        let (gaps, mut uppers) =
            s.cut_at_nodes(units.iter().map(|u| &u.upper_nodes).chain(units.iter().map(|u| &u.lower_nodes)));
        let lowers = uppers.split_off(units.len());
        let gap_sums = UpdateSums::total(gaps.into_iter().map(|g| update.apply(g)));
        let histories = history_views(&self.contact_groups, self.isolation.len(), history);
        let work: Vec<UnitWork<'_, '_>> = units
            .iter()
            .zip(uppers)
            .zip(lowers)
            .zip(histories)
            .map(|(((unit, up), low), h)| (unit, up, low, h))
            .collect();
        let (per_unit, by_block) = if self.solid.parallel {
            super::unit_team::UnitTeam::new(self, work).run::<ENERGY>(update)
        } else {
            let mut by_block = vec![BlockResult::default(); self.solid.blocks.len()];
            let mut per_unit = Vec::with_capacity(work.len());
            for w in work {
                let (contacts, blocks) = self.unit_contacts(w);
                per_unit.push(contacts);
                for (b, s) in blocks {
                    by_block[b] = self.solid.add_block_forces_and_update::<ENERGY>(b, s, update);
                }
            }
            (per_unit, by_block)
        };
        let contacts = per_unit.iter().fold(ContactStep::default(), |a, &c| a + c);
        let (energy, sums) =
            by_block.iter().fold((InternalEnergy::default(), gap_sums), |(e, s), (be, bs)| (e.then(*be), s.then(*bs)));
        (energy, sums, contacts)
    }

    /// A unit's contact forces ([`SlabTrack::group_step`], which read the displacements and velocities before this
    /// step's update), and its blocks' update slices: its slab units' blocks, then its plate's.
    pub(super) fn unit_contacts<'a>(
        &self,
        (unit, mut upper, mut lower, (iso_h, sub_h)): UnitWork<'_, 'a>,
    ) -> (ContactStep, Vec<BlockWork<'a>>) {
        let contacts = {
            let (u, v, f) = upper.state_and_forces();
            let up = Side { first: unit.upper_nodes.start, u, v, f };
            let (u, v, f) = lower.state_and_forces();
            let low = Side { first: unit.lower_nodes.start, u, v, f };
            self.group_step(&self.contact_groups[unit.group], up, low, iso_h, sub_h)
        };
        let mut blocks = Vec::with_capacity(unit.upper_blocks.len() + 1);
        let mut rest = upper;
        for b in unit.upper_blocks.clone() {
            let (mine, tail) = rest.split_at(3 * self.solid.blocks[b].nodes.len());
            blocks.push((b, mine));
            rest = tail;
        }
        blocks.push((unit.lower_block, lower));
        (contacts, blocks)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::track::TrackParameters;

    /// The coarse track's units: one per plate, two slab blocks each, every block in one unit; groups whose
    /// contacts would join two units' blocks are refused.
    #[test]
    fn plate_units_cover_every_block_once() {
        let track = SlabTrack::new(&TrackParameters::default()).unwrap();
        let (blocks, groups) = (&track.solid.blocks, &track.contact_groups);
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
