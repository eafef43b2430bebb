//! Moving a batch of [`BATCH_LANES`] box elements' nodal values between the node arrays (x, y, z per node) and the
//! box kernel's lanes (`[direction][slot][lane]`, [`super::box_kernel`]).
//!
//! Two ways:
//! - any four elements: each lane vector built from four nodes' values, and the forces added back lane by lane, so
//!   every node receives its contributions in element order;
//! - four consecutive elements along x of a structured layer ([`row_lines`]): their 32 nodes are four lines of five
//!   consecutive nodes (one line per (y, z) edge), so each line's values are loaded as 12 consecutive numbers and
//!   transposed (x x x x, y y y y, z z z z), and on the way back the two elements meeting at a node are added first,
//!   then the node is updated with one contiguous read–modify–write per line. A node then receives (left + right)
//!   instead of left, then right: the sum differs from element order in its rounding only, and is the same for any
//!   number of threads and any instruction set.

// seq! writes index arithmetic such as 2 * 0 + 1 out literally.
#![allow(clippy::identity_op, clippy::erasing_op)]

/// Elements per batch: one 256-bit register of f64.
pub const BATCH_LANES: usize = 4;

use super::box_kernel::{BoxValues, LaneOps, LaneValues, Lanes, Portable, SLOT};
use seq_macro::seq;

/// Lane operations of [`BATCH_LANES`] elements with the row batch's gather and scatter in the same instruction set,
/// and the conversion to and from plain lanes for the general gather.
pub(crate) trait BatchOps: LaneOps {
    /// [`gather_row`]'s lanes.
    fn gather_row(self, u: &[[f64; 3]], base: usize, lines: Lines) -> LaneValues<Self>;
    /// [`scatter_row`] of `r`.
    fn scatter_row(self, f: &mut [[f64; 3]], base: usize, lines: Lines, r: &LaneValues<Self>);
    /// A lane vector of four values.
    fn load_lanes(self, a: Lanes<BATCH_LANES>) -> Self::V;
    /// The four values of a lane vector.
    fn store_lanes(self, v: Self::V) -> Lanes<BATCH_LANES>;
}

impl BatchOps for Portable<BATCH_LANES> {
    #[inline(always)]
    fn gather_row(self, u: &[[f64; 3]], base: usize, lines: Lines) -> LaneValues<Self> {
        gather_row(u, base, lines)
    }
    #[inline(always)]
    fn scatter_row(self, f: &mut [[f64; 3]], base: usize, lines: Lines, r: &LaneValues<Self>) {
        scatter_row(f, base, lines, r)
    }
    #[inline(always)]
    fn load_lanes(self, a: Lanes<BATCH_LANES>) -> Self::V {
        a
    }
    #[inline(always)]
    fn store_lanes(self, v: Self::V) -> Lanes<BATCH_LANES> {
        v
    }
}

/// [`gather_any`] as lane vectors of `o`.
#[inline(always)]
pub(crate) fn gather_any_in<O: BatchOps>(
    o: O,
    u: &[[f64; 3]],
    base: usize,
    nodes: &[[u32; 8]; BATCH_LANES],
) -> LaneValues<O> {
    // Constant-index loops rather than `map` closures: a closure is a function of its own, compiled without the
    // caller's target features, which kept the AVX2 loads and stores out of line (seen in a profile).
    let w = gather_any(u, base, nodes);
    let mut out = [[o.splat(0.0); 8]; 3];
    seq!(I in 0..3 {
        seq!(S in 0..8 {
            out[I][S] = o.load_lanes(w[I][S]);
        });
    });
    out
}

/// [`scatter_any`] of lane vectors of `o`: the lanes of the elements `nodes` (at most [`BATCH_LANES`]; a part
/// batch's other lanes are dropped).
#[inline(always)]
pub(crate) fn scatter_any_in<O: BatchOps>(
    o: O,
    f: &mut [[f64; 3]],
    base: usize,
    nodes: &[[u32; 8]],
    r: &LaneValues<O>,
) {
    scatter_any(f, base, nodes, &stored(o, r))
}

/// The lane vectors of `r` as arrays.
#[inline(always)]
fn stored<O: BatchOps>(o: O, r: &LaneValues<O>) -> BoxValues<BATCH_LANES> {
    let mut lanes = [[[0.0; BATCH_LANES]; 8]; 3];
    seq!(I in 0..3 {
        seq!(S in 0..8 {
            lanes[I][S] = o.store_lanes(r[I][S]);
        });
    });
    lanes
}

/// The four lines of a row batch: the first node of each (y, z) edge, in slot pairs (0, 1), (2, 3), (4, 5), (6, 7) —
/// slot 2m at the element's low-x end, 2m + 1 at its high-x end.
pub(crate) type Lines = [usize; 4];

/// The element nodes at slots 0, 2, 4, 6 (low-x end of each edge line).
const LOW_NODE: [usize; 4] = [0, 3, 4, 7];
/// The element nodes at slots 1, 3, 5, 7 (high-x end).
const HIGH_NODE: [usize; 4] = [1, 2, 5, 6];

/// If the `L` elements are consecutive along x of a structured layer (lane l's node N is lane 0's plus l, and each
/// edge's high-x node follows its low-x node), the first node of each of their four edge lines.
#[inline(always)]
pub(crate) fn row_lines<const L: usize>(nodes: &[[u32; 8]; L]) -> Option<Lines> {
    let first = &nodes[0];
    let along = (0..4).all(|m| first[HIGH_NODE[m]] == first[LOW_NODE[m]] + 1);
    let consecutive = (1..L).all(|l| (0..8).all(|n| nodes[l][n] == first[n] + l as u32));
    (along && consecutive).then(|| LOW_NODE.map(|n| first[n] as usize))
}

/// Four consecutive nodes' (x, y, z) as lanes: `[x; 4], [y; 4], [z; 4]`.
#[inline(always)]
fn transpose_in(p: &[[f64; 3]]) -> [Lanes<BATCH_LANES>; 3] {
    [[p[0][0], p[1][0], p[2][0], p[3][0]], [p[0][1], p[1][1], p[2][1], p[3][1]], [p[0][2], p[1][2], p[2][2], p[3][2]]]
}

/// The lanes of a row batch gathered line by line (see the module doc), node `n` at `u[n − base]`.
#[inline(always)]
pub(crate) fn gather_row(u: &[[f64; 3]], base: usize, lines: Lines) -> BoxValues<BATCH_LANES> {
    let mut w = [[[0.0; BATCH_LANES]; 8]; 3];
    seq!(M in 0..4 {
        let line = &u[lines[M] - base..lines[M] - base + BATCH_LANES + 1];
        let low = transpose_in(&line[..BATCH_LANES]);
        let high = transpose_in(&line[1..]);
        seq!(I in 0..3 {
            w[I][2 * M] = low[I];
            w[I][2 * M + 1] = high[I];
        });
    });
    w
}

/// The forces of a row batch added to `f` (node `n` at `f[n − base]`) line by line: at each inner node the two
/// elements meeting there are summed first (low-x element's share + high-x element's share), then added to the node.
#[inline(always)]
pub(crate) fn scatter_row(f: &mut [[f64; 3]], base: usize, lines: Lines, r: &BoxValues<BATCH_LANES>) {
    seq!(M in 0..4 {
        let line = &mut f[lines[M] - base..lines[M] - base + BATCH_LANES + 1];
        seq!(I in 0..3 {
            let (low, high) = (r[I][2 * M], r[I][2 * M + 1]);
            line[0][I] += low[0];
            line[1][I] += low[1] + high[0];
            line[2][I] += low[2] + high[1];
            line[3][I] += low[3] + high[2];
            line[4][I] += high[3];
        });
    });
}

/// The lanes of any four elements (`nodes[l]` the nodes of lane l), node `n` at `u[n − base]`.
#[inline(always)]
pub(crate) fn gather_any(u: &[[f64; 3]], base: usize, nodes: &[[u32; 8]; BATCH_LANES]) -> BoxValues<BATCH_LANES> {
    let mut w = [[[0.0; BATCH_LANES]; 8]; 3];
    seq!(N in 0..8 {
        let p: [[f64; 3]; BATCH_LANES] = std::array::from_fn(|l| u[nodes[l][N] as usize - base]);
        seq!(I in 0..3 {
            w[I][SLOT[N]] = std::array::from_fn(|l| p[l][I]);
        });
    });
    w
}

/// The forces of the elements `nodes` (lane l: element `nodes[l]`; at most [`BATCH_LANES`]) added to `f` lane by
/// lane (element order).
#[inline(always)]
pub(crate) fn scatter_any(f: &mut [[f64; 3]], base: usize, nodes: &[[u32; 8]], r: &BoxValues<BATCH_LANES>) {
    for (l, element) in nodes.iter().enumerate() {
        seq!(N in 0..8 {
            let t = &mut f[element[N] as usize - base];
            seq!(I in 0..3 {
                t[I] += r[I][SLOT[N]][l];
            });
        });
    }
}
