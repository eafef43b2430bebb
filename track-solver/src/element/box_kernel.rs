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
//! multiply–adds per dense product. K_q fills the constant [`BOX_PATTERN`] (24 of 144 entries), unrolled.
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

/// The shape data a box's kernel reads: c_j [1/m], λV and μV [N·m], K_q at [`BOX_PATTERN`] [N/m].
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct BoxShape<'a> {
    pub scale: [f64; 3],
    pub lambda_volume: f64,
    pub mu_volume: f64,
    pub hourglass: &'a [f64; 24],
}

#[inline(always)]
fn add<const L: usize>(a: Lanes<L>, b: Lanes<L>) -> Lanes<L> {
    std::array::from_fn(|l| a[l] + b[l])
}

#[inline(always)]
fn sub<const L: usize>(a: Lanes<L>, b: Lanes<L>) -> Lanes<L> {
    std::array::from_fn(|l| a[l] - b[l])
}

#[inline(always)]
fn mul<const L: usize>(a: Lanes<L>, b: Lanes<L>) -> Lanes<L> {
    std::array::from_fn(|l| a[l] * b[l])
}

#[inline(always)]
fn scale<const L: usize>(s: f64, a: Lanes<L>) -> Lanes<L> {
    std::array::from_fn(|l| s * a[l])
}

/// The butterfly pairs of the three stages (bit 1, 2, 4 of the slot).
const PAIRS: [(usize, usize); 12] = [(0, 1), (2, 3), (4, 5), (6, 7), (0, 2), (1, 3), (4, 6), (5, 7), (0, 4), (1, 5), (2, 6), (3, 7)];

/// The Walsh–Hadamard transform in place, unrolled by `seq!` so that every index is a constant and the values stay in
/// registers (a loop over the stages kept them on the stack, with store-forwarding stalls).
/// - analysis (`SYNTHESIS = false`): a[m] = Σ_n Π_{b∈m} s_b(n)·u_n with s_b = +1 where bit b of the slot is set, −1
///   where not — each pair (x, y) becomes (x + y, y − x);
/// - synthesis: f_n = Σ_m Π_{b∈m} s_b(n)·a[m], its transpose — each pair becomes (x − y, x + y).
#[inline(always)]
fn walsh<const L: usize, const SYNTHESIS: bool>(a: &mut [Lanes<L>; 8]) {
    seq!(P in 0..12 {
        let (j, k) = PAIRS[P];
        let (x, y) = (a[j], a[k]);
        if SYNTHESIS {
            a[j] = sub(x, y);
            a[k] = add(x, y);
        } else {
            a[j] = add(x, y);
            a[k] = sub(y, x);
        }
    });
}

/// Nodal forces of `L` boxes of one shape from their nodal displacements (both `[direction][slot][lane]`), and with
/// `ENERGY` each lane's (strain ½Σ V·σ_ij·∂u_i/∂x_j, hourglass ½q·K_q·q) [J].
///
/// Every loop is unrolled by `seq!`, so each index is a constant and the arrays stay in registers (LLVM would keep
/// the 24-entry K_q loop and the stage loops rolled at four lanes, with the values on the stack).
#[inline(always)]
pub(crate) fn box_forces<const L: usize, const ENERGY: bool>(shape: &BoxShape<'_>, mut w: BoxValues<L>) -> (BoxValues<L>, [Lanes<L>; 2]) {
    let c = shape.scale;
    seq!(I in 0..3 {
        walsh::<L, false>(&mut w[I]);
    });
    let grad: [[Lanes<L>; 3]; 3] = [
        [scale(c[0], w[0][1]), scale(c[1], w[0][2]), scale(c[2], w[0][4])],
        [scale(c[0], w[1][1]), scale(c[1], w[1][2]), scale(c[2], w[1][4])],
        [scale(c[0], w[2][1]), scale(c[1], w[2][2]), scale(c[2], w[2][4])],
    ];
    let trace = add(add(grad[0][0], grad[1][1]), grad[2][2]);
    let (l, m) = (shape.lambda_volume, shape.mu_volume);
    let two_m = 2.0 * m;
    let (sxy, syz, szx) = (scale(m, add(grad[0][1], grad[1][0])), scale(m, add(grad[1][2], grad[2][1])), scale(m, add(grad[0][2], grad[2][0])));
    let normal = |g: Lanes<L>| add(scale(l, trace), scale(two_m, g));
    let s = [[normal(grad[0][0]), sxy, szx], [sxy, normal(grad[1][1]), syz], [szx, syz, normal(grad[2][2])]];
    let mut q = [[0.0; L]; 12];
    seq!(I in 0..3 {
        seq!(A in 0..4 {
            q[4 * I + A] = scale(0.125, w[I][MODE[A]]);
        });
    });
    let mut k = [[0.0; L]; 12];
    let v = shape.hourglass;
    seq!(P in 0..24 {
        let (r, col) = (BOX_PATTERN[P].0 as usize, BOX_PATTERN[P].1 as usize);
        k[r] = add(k[r], scale(v[P], q[col]));
    });
    let energy = if ENERGY {
        let mut strain = [0.0; L];
        seq!(I in 0..3 {
            seq!(J in 0..3 {
                strain = add(strain, mul(s[I][J], grad[I][J]));
            });
        });
        let mut hourglass = [0.0; L];
        seq!(R in 0..12 {
            hourglass = add(hourglass, mul(q[R], k[R]));
        });
        [scale(0.5, strain), scale(0.5, hourglass)]
    } else {
        [[0.0; L]; 2]
    };
    let mut force = [[[0.0; L]; 8]; 3];
    seq!(I in 0..3 {
        force[I][1] = scale(c[0], s[I][0]);
        force[I][2] = scale(c[1], s[I][1]);
        force[I][4] = scale(c[2], s[I][2]);
        seq!(A in 0..4 {
            force[I][MODE[A]] = scale(0.125, k[4 * I + A]);
        });
        walsh::<L, true>(&mut force[I]);
    });
    (force, energy)
}
