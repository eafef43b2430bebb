//! The groups of the vehicle's layout evaluated in pairs ([`crate::pair_lanes`]): each group's pose and rate
//! columns side by side, (row 0 pose, row 0 rate, row 1 pose, …), fed by the (pose, rate) pair of each source slot.
//!
//! Row i's two lanes run the four-lane form's two partial sums — the pose sum from the constant, the rate sum from
//! zero, column by column with one fused multiply–add each — and are added at the end, as
//! [`Group::write_to`](super::Group) does, so both give the same bits.

use super::{Evaluate, Group};
use crate::lane_state::LaneState;
use crate::lanes::Lanes;
use crate::pair_lanes::{self, PairOps, PairSources};

/// A group's constant and columns in pairs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct PairColumns<const N: usize> {
    constant: pair_lanes::Pairs,
    columns: [pair_lanes::Pairs; N],
}

impl<const N: usize> PairColumns<N> {
    /// The pairs of a group's constant and pose and rate columns.
    pub(super) fn new(constant: &Lanes, q: &[Lanes; N], v: &[Lanes; N]) -> Self {
        Self {
            constant: std::array::from_fn(|i| if i % 2 == 0 { constant[i / 2] } else { 0.0 }),
            columns: std::array::from_fn(|c| {
                std::array::from_fn(|i| if i % 2 == 0 { q[c][i / 2] } else { v[c][i / 2] })
            }),
        }
    }
}

/// The evaluation in pairs at given poses and rates, with the pair operations `w`.
pub(super) struct PairLanes<W> {
    w: W,
    sources: PairSources,
}

impl<W: PairOps> PairLanes<W> {
    /// The (pose, rate) pairs of every slot of poses `q` and rates `v`.
    #[inline(always)]
    pub(super) fn new(w: W, q: &LaneState, v: &LaneState) -> Self {
        let mut sources: PairSources = std::array::from_fn(|r| w.interleave(&q[r], &v[r]));
        // Left to itself the compiler sees through the pairs to the registers they came from and rebuilds each
        // repeated pair from two single broadcasts, the loads this form is there to save; through the barrier
        // each repeated pair is one load.
        std::hint::black_box(&mut sources);
        Self { w, sources }
    }
}

impl<W: PairOps> Evaluate for PairLanes<W> {
    #[inline(always)]
    fn group<const N: usize>(&self, g: &Group<N>, places: [(usize, usize); N], a: &mut LaneState, target: usize) {
        let (w, p) = (self.w, &g.pairs);
        let mut sums = w.load(&p.constant);
        for c in 0..N {
            let (r, l) = places[c];
            sums = w.mul_add(w.load(&p.columns[c]), w.repeat(&self.sources[r][pair_lanes::pair_index(l)]), sums);
        }
        a[target] = w.pair_sums(sums);
    }
}
