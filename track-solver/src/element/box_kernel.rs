//! The internal-force kernel of axis-parallel box elements, written once for `L` elements of one shape at a time
//! (lanes), so the same arithmetic serves one element (`L = 1`) and a SIMD batch (`L = 4`, one 256-bit register per
//! quantity).
//!
//! For a box with edges L_j the uniform-strain gradient is b̄_Ij = ξ_Ij·c_j with c_j = 1/(4L_j) and the hourglass
//! vectors are γ_α = Γ_α/8 ([`super::hex8::Hex8::box_scale`]). In the Walsh basis {1, ξ, η, ξη, ζ, ξζ, ηζ, ξηζ} of the
//! eight nodal values (coefficient a_m = Σ_n W_m(n)·u_n, W_m the product of the natural coordinates in the bit mask m:
//! bit 0 ξ, bit 1 η, bit 2 ζ) the element's operator is diagonal in the directions:
//! - ∂u_i/∂x_j = c_j·a_i[2^j] (the coefficients of ξ, η, ζ);
//! - the hourglass coordinates q_iα = a_i[MODE_α]/8 (the coefficients of ηζ, ζξ, ξη, ξηζ);
//! - the forces are the transpose: f_iI = Σ_m W_m(I)·g_i[m] with g_i[2^j] = V·σ_ij·c_j and g_i[MODE_α] = (K_q·q)_iα/8.
//!
//! Each transform is three butterflies of eight values (Walsh–Hadamard), 12 additions per direction instead of 24
//! multiply–adds per dense product. K_q fills the constant [`BOX_PATTERN`] (24 of 144 entries), unrolled; its entries
//! are stored divided by 64 ([`super::hex8::Hex8::box_hourglass`]), which folds both eighths in exactly.
//!
//! Every lane goes through the same operations in the same order, and Rust never fuses a multiply and an add on its
//! own, so the batched kernel, compiled for AVX2 or for baseline x86-64, gives each element bitwise the result of the
//! one-element kernel (tested in `solid`).

// seq! writes index arithmetic such as 2 * 0 + 1 out literally.
#![allow(clippy::identity_op, clippy::erasing_op)]

use super::hex8::BOX_PATTERN;
use seq_macro::seq;

/// Node n's slot in the Walsh ordering (bit 0 ξ > 0, bit 1 η > 0, bit 2 ζ > 0).
pub(crate) const SLOT: [usize; 8] = [0, 1, 3, 2, 4, 5, 7, 6];
/// The Walsh coefficients of the hourglass base vectors ηζ, ζξ, ξη, ξηζ.
const MODE: [usize; 4] = [6, 5, 3, 7];

/// `L` values, one per element of a batch.
pub(crate) type Lanes<const L: usize> = [f64; L];

/// The nodal values of a batch per direction, in Walsh slot order: `[direction][slot][lane]`.
pub(crate) type BoxValues<const L: usize> = [[Lanes<L>; 8]; 3];

/// The nodal values of a batch per direction and Walsh slot, each a lane vector of `O`.
pub(crate) type LaneValues<O> = [[<O as LaneOps>::V; 8]; 3];

/// The arithmetic the kernel is written in: lane vectors `V` of one value per element and their element-wise
/// operations. A value of the implementing type is the licence to use them ([`Portable`] always; the AVX2 one only
/// where the CPU has AVX2, [`crate::element::row_avx2::Avx2`]), so the kernel is generic over the instruction set
/// without any `unsafe` of its own. Every implementation rounds each operation as one IEEE-754 double operation,
/// never fused, so all give the same bits.
pub(crate) trait LaneOps: Copy {
    /// One value per element of the batch.
    type V: Copy;
    /// a + b.
    fn add(self, a: Self::V, b: Self::V) -> Self::V;
    /// a − b.
    fn sub(self, a: Self::V, b: Self::V) -> Self::V;
    /// a·b.
    fn mul(self, a: Self::V, b: Self::V) -> Self::V;
    /// s in every lane.
    fn splat(self, s: f64) -> Self::V;
}

/// Lanes as plain arrays, for any instruction set (the compiler vectorises what it can).
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Portable<const L: usize>;

impl<const L: usize> LaneOps for Portable<L> {
    type V = Lanes<L>;
    #[inline(always)]
    fn add(self, a: Self::V, b: Self::V) -> Self::V {
        std::array::from_fn(|l| a[l] + b[l])
    }
    #[inline(always)]
    fn sub(self, a: Self::V, b: Self::V) -> Self::V {
        std::array::from_fn(|l| a[l] - b[l])
    }
    #[inline(always)]
    fn mul(self, a: Self::V, b: Self::V) -> Self::V {
        std::array::from_fn(|l| a[l] * b[l])
    }
    #[inline(always)]
    fn splat(self, s: f64) -> Self::V {
        [s; L]
    }
}

/// The shape data a box's kernel reads: c_j [1/m], λV and μV [N·m], K_q/64 at [`BOX_PATTERN`] [N/m].
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct BoxShape<'a> {
    pub scale: [f64; 3],
    pub lambda_volume: f64,
    pub mu_volume: f64,
    pub hourglass: &'a [f64; 24],
}

/// Whether entry P of [`BOX_PATTERN`] is the first of its row: that product starts the row's sum instead of being
/// added to zero (12 additions per batch fewer; the same bits, but for the sign of a zero).
const FIRST_IN_ROW: [bool; 24] = {
    let mut first = [false; 24];
    let mut p = 0;
    while p < 24 {
        let mut q = 0;
        let mut seen = false;
        while q < p {
            if BOX_PATTERN[q].0 == BOX_PATTERN[p].0 {
                seen = true;
            }
            q += 1;
        }
        first[p] = !seen;
        p += 1;
    }
    first
};

/// The butterfly pairs of the three stages (bit 1, 2, 4 of the slot).
const PAIRS: [(usize, usize); 12] =
    [(0, 1), (2, 3), (4, 5), (6, 7), (0, 2), (1, 3), (4, 6), (5, 7), (0, 4), (1, 5), (2, 6), (3, 7)];

/// The Walsh–Hadamard transform in place, unrolled by `seq!` so that every index is a constant and the values stay in
/// registers (a loop over the stages kept them on the stack, with store-forwarding stalls).
/// - analysis (`SYNTHESIS = false`): a[m] = Σ_n Π_{b∈m} s_b(n)·u_n with s_b = +1 where bit b of the slot is set, −1
///   where not — each pair (x, y) becomes (x + y, y − x);
/// - synthesis: f_n = Σ_m Π_{b∈m} s_b(n)·a[m], its transpose — each pair becomes (x − y, x + y).
#[inline(always)]
fn walsh<O: LaneOps, const SYNTHESIS: bool>(o: O, a: &mut [O::V; 8]) {
    seq!(P in 0..12 {
        let (j, k) = PAIRS[P];
        let (x, y) = (a[j], a[k]);
        if SYNTHESIS {
            a[j] = o.sub(x, y);
            a[k] = o.add(x, y);
        } else {
            a[j] = o.add(x, y);
            a[k] = o.sub(y, x);
        }
    });
}

/// Nodal forces of `L` boxes of one shape from their nodal displacements (both `[direction][slot][lane]`), and with
/// `ENERGY` each lane's (strain ½Σ V·σ_ij·∂u_i/∂x_j, hourglass ½q·K_q·q) [J].
///
/// Every loop is unrolled by `seq!`, so each index is a constant and the arrays stay in registers (LLVM would keep
/// the 24-entry K_q loop and the stage loops rolled at four lanes, with the values on the stack).
#[inline(always)]
pub(crate) fn box_forces<O: LaneOps, const ENERGY: bool>(
    o: O,
    shape: &BoxShape<'_>,
    mut w: LaneValues<O>,
) -> (LaneValues<O>, [O::V; 2]) {
    let add = |a, b| o.add(a, b);
    let scale = |s: f64, a| o.mul(o.splat(s), a);
    let c = shape.scale;
    seq!(I in 0..3 {
        walsh::<O, false>(o, &mut w[I]);
    });
    let grad: [[O::V; 3]; 3] = [
        [scale(c[0], w[0][1]), scale(c[1], w[0][2]), scale(c[2], w[0][4])],
        [scale(c[0], w[1][1]), scale(c[1], w[1][2]), scale(c[2], w[1][4])],
        [scale(c[0], w[2][1]), scale(c[1], w[2][2]), scale(c[2], w[2][4])],
    ];
    let trace = add(add(grad[0][0], grad[1][1]), grad[2][2]);
    let (l, m) = (shape.lambda_volume, shape.mu_volume);
    let two_m = 2.0 * m;
    let (sxy, syz, szx) = (
        scale(m, add(grad[0][1], grad[1][0])),
        scale(m, add(grad[1][2], grad[2][1])),
        scale(m, add(grad[0][2], grad[2][0])),
    );
    let normal = |g| add(scale(l, trace), scale(two_m, g));
    let s = [[normal(grad[0][0]), sxy, szx], [sxy, normal(grad[1][1]), syz], [szx, syz, normal(grad[2][2])]];
    let zero = o.splat(0.0);
    // The hourglass coordinates times 8 (a_i[MODE_α]); the entries are K_q/64, so k below is (K_q·q)/8, the
    // coefficient g_i[MODE_α] itself, and q·k is the true q·K_q·q — each bitwise what the eighths applied
    // separately give, 8 being a power of two.
    let mut q = [zero; 12];
    seq!(I in 0..3 {
        seq!(A in 0..4 {
            q[4 * I + A] = w[I][MODE[A]];
        });
    });
    let mut k = [zero; 12];
    let v = shape.hourglass;
    seq!(P in 0..24 {
        let (r, col) = (BOX_PATTERN[P].0 as usize, BOX_PATTERN[P].1 as usize);
        k[r] = if FIRST_IN_ROW[P] { scale(v[P], q[col]) } else { add(k[r], scale(v[P], q[col])) };
    });
    let energy = if ENERGY {
        let mut strain = zero;
        seq!(I in 0..3 {
            seq!(J in 0..3 {
                strain = add(strain, o.mul(s[I][J], grad[I][J]));
            });
        });
        let mut hourglass = zero;
        seq!(R in 0..12 {
            hourglass = add(hourglass, o.mul(q[R], k[R]));
        });
        [scale(0.5, strain), scale(0.5, hourglass)]
    } else {
        [zero; 2]
    };
    let mut force = [[zero; 8]; 3];
    seq!(I in 0..3 {
        force[I][1] = scale(c[0], s[I][0]);
        force[I][2] = scale(c[1], s[I][1]);
        force[I][4] = scale(c[2], s[I][2]);
        seq!(A in 0..4 {
            force[I][MODE[A]] = k[4 * I + A];
        });
        walsh::<O, true>(o, &mut force[I]);
    });
    (force, energy)
}
