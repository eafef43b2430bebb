//! A block's batch plan: the element loop's walk through the block's elements, found once from the connectivity.
//!
//! The element loop takes, from element e on (greedily, in element order):
//! - a **wide row** of [`WIDE_ROW`] consecutive box elements of one shape along x (a structured layer's row,
//!   [`super::box_batch::row_lines`]), if every one of them is left in the block;
//! - else a **batch** of [`BATCH_LANES`] box elements of one shape, moved line by line where they form a row, node by
//!   node otherwise;
//! - else, for a box, a **part batch** of the one to three elements of its shape left before the shape changes or
//!   the block ends, in a batch whose other lanes repeat its last element and are dropped (see below);
//! - else the **single** element e (an element of a general shape).
//!
//! None of this depends on the displacements, so each block's walk is a [`BatchPlan`] made when the solid is built: a
//! list of [`Run`]s, where a wide row is 24 bytes for eight elements instead of their 8 × (32 + 4) bytes of
//! connectivity and shape index, which the step no longer reads — nor does it test the 64 node pairs that make a row,
//! every step. The other elements' nodes (general batches, single elements) are copied into the plan in walk order,
//! so the step reads them as one stream as before; read from the connectivity at their scattered places, each would
//! be a cache miss that no prefetcher sees coming (the paper-class track has 20 300 of them beside 158 600 elements
//! in wide rows, and its element loop took 18% longer that way).
//!
//! A part batch gives each element bitwise what single elements give: the box kernel does the same operations in
//! every lane as on one element, the forces are added lane by lane in element order (as single elements add them
//! one after the other) and the energies lane by lane, not pairwise.
//!
//! A kernel without wide rows (no AVX-512) takes a wide row as its two halves, each a row batch whose lines start
//! four nodes apart: the same batches, in the same order, as that kernel's own greedy walk finds (a wide row's first
//! and last four elements are each a row of four).

use super::box_batch::{BATCH_LANES, row_lines};
use super::hex8::Hex8;

/// Elements of a wide row (the AVX-512 kernel's [`super::row_avx512::WIDE_LANES`]).
pub(crate) const WIDE_ROW: usize = 2 * BATCH_LANES;

/// One step of a block's element loop.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Run {
    /// [`WIDE_ROW`] consecutive box elements of shape `shape` along x: the first node of each of their four edge lines.
    Wide { shape: u32, lines: [u32; 4] },
    /// [`BATCH_LANES`] consecutive box elements of shape `shape` along x: their edge lines' first nodes.
    Row { shape: u32, lines: [u32; 4] },
    /// [`BATCH_LANES`] box elements of shape `shape`, not a row: their nodes the plan's next four [`BatchPlan::general`].
    Any { shape: u32 },
    /// `count` (1 to [`BATCH_LANES`] − 1) box elements of shape `shape`, the last of their shape's run in the block:
    /// their nodes the plan's next `count` [`BatchPlan::general`].
    Part { shape: u32, count: u32 },
    /// One element of shape `shape`: its nodes the plan's next [`BatchPlan::general`].
    Single { shape: u32 },
}

impl Run {
    /// Elements the run covers.
    pub(crate) fn elements(self) -> usize {
        match self {
            Self::Wide { .. } => WIDE_ROW,
            Self::Row { .. } | Self::Any { .. } => BATCH_LANES,
            Self::Part { count, .. } => count as usize,
            Self::Single { .. } => 1,
        }
    }

    /// Entries of [`BatchPlan::general`] the run takes.
    pub(crate) fn general(self) -> usize {
        match self {
            Self::Wide { .. } | Self::Row { .. } => 0,
            Self::Any { .. } => BATCH_LANES,
            Self::Part { count, .. } => count as usize,
            Self::Single { .. } => 1,
        }
    }
}

/// A block's walk.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub(crate) struct BatchPlan {
    /// The runs, in element order.
    pub(crate) runs: Vec<Run>,
    /// The nodes of the elements of the general batches and single elements, in walk order.
    pub(crate) general: Vec<[u32; 8]>,
}

impl BatchPlan {
    /// The plan of the elements `elements` (element e: nodes `connectivity[e]`, shape `shapes[shape_of[e]]`).
    pub(crate) fn new(
        connectivity: &[[u32; 8]],
        shape_of: &[u32],
        shapes: &[Hex8],
        elements: std::ops::Range<usize>,
    ) -> Self {
        let is_box = |e: usize| shapes[shape_of[e] as usize].box_scale.is_some();
        let fits = |e: usize, n: usize| {
            e + n <= elements.end && shape_of[e..e + n].iter().all(|&s| s == shape_of[e]) && is_box(e)
        };
        let line_nodes = |lines: [usize; 4]| lines.map(|n| n as u32);
        let mut plan = Self::default();
        let mut e = elements.start;
        while e < elements.end {
            let shape = shape_of[e];
            let run = if fits(e, WIDE_ROW)
                && let Some(lines) =
                    row_lines::<WIDE_ROW>(connectivity[e..e + WIDE_ROW].try_into().expect("a wide row"))
            {
                Run::Wide { shape, lines: line_nodes(lines) }
            } else if fits(e, BATCH_LANES) {
                match row_lines::<BATCH_LANES>(connectivity[e..e + BATCH_LANES].try_into().expect("a batch")) {
                    Some(lines) => Run::Row { shape, lines: line_nodes(lines) },
                    None => Run::Any { shape },
                }
            } else if is_box(e) {
                // Fewer than four of its shape are left here (else a batch would fit), and none of them can start a
                // batch: they are the run's last.
                let count = (e..elements.end.min(e + BATCH_LANES)).take_while(|&k| shape_of[k] == shape).count();
                Run::Part { shape, count: count as u32 }
            } else {
                Run::Single { shape }
            };
            plan.general.extend_from_slice(&connectivity[e..e + run.general()]);
            e += run.elements();
            plan.runs.push(run);
        }
        plan
    }

    /// The bytes one pass over the plan reads.
    pub(crate) fn bytes(&self) -> usize {
        self.runs.len() * size_of::<Run>() + self.general.len() * size_of::<[u32; 8]>()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::element::hex8::Stabilisation;
    use crate::material::Elastic;
    use crate::mesh::Mesh;
    use crate::solid::Solid;

    /// A block of `divisions` elements of 0.3 m, its element data.
    fn solid(divisions: [usize; 3]) -> Solid {
        let size = divisions.map(|n| 0.3 * n as f64);
        let mesh = Mesh::block([0.0; 3], size, divisions).unwrap();
        Solid::new(&mesh, &Elastic::new(3.65e10, 0.2, 2500.0).unwrap(), Stabilisation::AssumedStrain).unwrap()
    }

    fn plan_of(s: &Solid) -> BatchPlan {
        BatchPlan::new(s.connectivity(), s.shape_of(), s.shapes(), 0..s.elements())
    }

    fn lines_of(s: &Solid, e: usize) -> [u32; 4] {
        let n = s.connectivity()[e];
        [n[0], n[3], n[4], n[7]]
    }

    #[test]
    fn a_row_of_21_boxes_is_two_wide_rows_a_row_batch_and_a_part_batch() {
        let s = solid([21, 1, 1]);
        let plan = plan_of(&s);
        let row = |e| lines_of(&s, e);
        assert_eq!(
            plan.runs,
            [
                Run::Wide { shape: 0, lines: row(0) },
                Run::Wide { shape: 0, lines: row(8) },
                Run::Row { shape: 0, lines: row(16) },
                Run::Part { shape: 0, count: 1 },
            ]
        );
        assert_eq!(plan.general, [s.connectivity()[20]], "the part batch's nodes");
        assert_eq!(row(8), row(0).map(|n| n + 8), "a wide row's lines are its nodes' lines");
        // A kernel without wide rows takes each half as the row batch its own walk would find there.
        for e in [0, 4, 8, 12] {
            let batch = s.connectivity()[e..e + BATCH_LANES].try_into().unwrap();
            assert_eq!(row_lines::<BATCH_LANES>(batch), Some(row(e).map(|n| n as usize)));
        }
    }

    #[test]
    fn an_element_of_another_shape_splits_the_rows_around_it() {
        let mut s = solid([21, 1, 1]);
        // Two copies of the same box under different indices: element 10 of shape 1.
        let mut shapes = s.shapes().to_vec();
        shapes.push(shapes[0].clone());
        let mut shape_of = s.shape_of().to_vec();
        shape_of[10] = 1;
        let plan = BatchPlan::new(s.connectivity(), &shape_of, &shapes, 0..21);
        let row = |e| lines_of(&s, e);
        let part = |shape, count| Run::Part { shape, count };
        assert_eq!(
            plan.runs,
            [
                Run::Wide { shape: 0, lines: row(0) },
                part(0, 2),
                part(1, 1),
                Run::Wide { shape: 0, lines: row(11) },
                part(0, 2),
            ]
        );
        let c = s.connectivity();
        assert_eq!(plan.general, [c[8], c[9], c[10], c[19], c[20]], "the part batches' nodes in walk order");
        // A range that ends inside a row takes what fits.
        s = solid([6, 1, 1]);
        let plan = BatchPlan::new(s.connectivity(), s.shape_of(), s.shapes(), 1..6);
        assert_eq!(plan.runs, [Run::Row { shape: 0, lines: lines_of(&s, 1) }, part(0, 1)]);
        assert_eq!(plan.general, [s.connectivity()[5]]);
    }

    #[test]
    fn boxes_along_y_are_general_batches_and_sheared_elements_single() {
        let s = solid([1, 5, 1]);
        let plan = plan_of(&s);
        assert_eq!(plan.runs, [Run::Any { shape: 0 }, Run::Part { shape: 0, count: 1 }]);
        assert_eq!(plan.general, s.connectivity(), "the general batch's and the part batch's nodes");
        assert_eq!(plan.bytes(), 2 * size_of::<Run>() + 5 * 32);
        // Eight elements of one sheared shape: a row, but no boxes.
        let mut mesh = Mesh::block([0.0; 3], [2.4, 0.3, 0.3], [8, 1, 1]).unwrap();
        mesh.nodes.iter_mut().filter(|p| p[2] > 0.29).for_each(|p| p[0] += 0.05);
        let bent =
            Solid::new(&mesh, &Elastic::new(3.65e10, 0.2, 2500.0).unwrap(), Stabilisation::AssumedStrain).unwrap();
        assert_eq!(bent.shapes().len(), 1);
        assert_eq!(plan_of(&bent).runs, [Run::Single { shape: 0 }; 8]);
    }
}
