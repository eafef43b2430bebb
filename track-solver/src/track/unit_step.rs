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

use super::contact_step::{ContactStep, Side};
use super::contacts::history_views;
use super::model::SlabTrack;
use super::relaxation::Relaxation;
use super::unit_team::{BlockResult, BlockWork, UnitTeam, UnitWork};
use crate::element::hex8::InternalEnergy;
use crate::integrator::{NodeUpdate, UpdateSlices, UpdateSums};

impl SlabTrack {
    /// The contact forces and the concrete's element forces added to the internal forces of `s` (the concrete's
    /// degrees of freedom, 3 per node, which already hold the links' forces), every concrete node updated by
    /// `update` once its forces are complete; `history` the contacts' friction histories. Returns the concrete's
    /// stored energies (with `ENERGY`; zero otherwise), the update's sums and the contacts' energies and power.
    /// In parallel (`solid.parallel`) the units' contacts and then their blocks are shared out by
    /// [`super::unit_team::UnitTeam`]; the results are added in the same orders either way.
    pub(crate) fn concrete_step<const ENERGY: bool>(
        &self,
        r: &Relaxation,
        s: UpdateSlices<'_>,
        history: &mut [f64],
        update: &NodeUpdate,
    ) -> (InternalEnergy, UpdateSums, ContactStep) {
        let units = &self.plan.plate_units;
        let (gaps, mut uppers) =
            s.cut_at_nodes(units.iter().map(|u| &u.upper_nodes).chain(units.iter().map(|u| &u.lower_nodes)));
        let lowers = uppers.split_off(units.len());
        let gap_sums = UpdateSums::total(gaps.into_iter().map(|g| update.apply(g)));
        let histories = history_views(&self.plan.contact_groups, self.isolation.len(), history);
        let work: Vec<UnitWork<'_, '_>> = units
            .iter()
            .zip(uppers)
            .zip(lowers)
            .zip(histories)
            .map(|(((unit, up), low), h)| (unit, up, low, h))
            .collect();
        let (per_unit, by_block) = if self.solid.parallel {
            UnitTeam::new(self, r, work).run::<ENERGY>(update)
        } else {
            let mut by_block = vec![BlockResult::default(); self.solid.blocks().len()];
            let mut per_unit = Vec::with_capacity(work.len());
            for w in work {
                let (contacts, blocks) = self.unit_contacts(r, w);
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
        r: &Relaxation,
        (unit, mut upper, mut lower, (iso_h, sub_h)): UnitWork<'_, 'a>,
    ) -> (ContactStep, Vec<BlockWork<'a>>) {
        let contacts = {
            let (u, v, f) = upper.state_and_forces();
            let up = Side { first: unit.upper_nodes.start, u, v, f };
            let (u, v, f) = lower.state_and_forces();
            let low = Side { first: unit.lower_nodes.start, u, v, f };
            self.group_step(r, &self.plan.contact_groups[unit.group], up, low, iso_h, sub_h)
        };
        let mut blocks = Vec::with_capacity(unit.upper_blocks.len() + 1);
        let mut rest = upper;
        for b in unit.upper_blocks.clone() {
            let (mine, tail) = rest.split_at(3 * self.solid.blocks()[b].nodes.len());
            blocks.push((b, mine));
            rest = tail;
        }
        blocks.push((unit.lower_block, lower));
        (contacts, blocks)
    }
}
