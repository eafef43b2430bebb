//! The box kernel on AVX-512 registers ([`Avx512`]: one 512-bit register holds one value of eight elements) for the
//! wide row batch: eight consecutive box elements along x of a structured layer, whose 72 nodes are four lines of
//! nine consecutive nodes. Where the CPU has AVX-512F, the element loop takes such runs eight at a time and the rest
//! four at a time as before ([`super::row_avx2`]); the kernel's additions and multiplications then do twice the work
//! each, and a line's values need 9 shuffles instead of the four-element batches' 2 × 9 blends and permutations.
//!
//! A line is 27 consecutive numbers x₀ y₀ z₀ … x₈ y₈ z₈:
//! - gather: three loads A = p[0..8], B = p[8..16], C = p[16..24] and two two-source permutations per direction
//!   give the low-x nodes' lanes (x₀ … x₇); the high-x lanes (x₁ … x₈) are those shifted by one lane with the ninth
//!   node's value (a masked load of p[24..27]) moved in — one permutation each;
//! - scatter: the two elements meeting at a node are summed first (low + the high lanes shifted up), as the
//!   four-element batch does, except at the node between the two halves of the batch, where the four-element order
//!   is kept: the left half's share is added to the node first, then the right half's. Two permutations per
//!   24 numbers put the lanes back in memory order, then one read–modify–write per 8 numbers. Each node thus
//!   receives bitwise what two four-element batches give it (compared in `tests/kernels.rs`).

#![cfg(target_arch = "x86_64")]

use std::arch::x86_64::{
    __m512d, __m512i, _mm512_add_pd, _mm512_loadu_pd, _mm512_mask_add_pd, _mm512_mask_storeu_pd, _mm512_maskz_loadu_pd,
    _mm512_mul_pd, _mm512_permutex2var_pd, _mm512_permutexvar_pd, _mm512_set1_pd, _mm512_setr_epi64, _mm512_storeu_pd,
    _mm512_sub_pd,
};

use super::box_batch::Lines;
use super::box_kernel::{LaneOps, LaneValues};

/// Elements per wide row batch: one 512-bit register of f64.
pub const WIDE_LANES: usize = 8;

/// The licence to run the box kernel and the wide row batch's moves in AVX-512F: a value exists only where the CPU
/// has it ([`Avx512::new_unchecked`]), so its lane operations ([`LaneOps`] on `__m512d`) are safe to call.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Avx512 {
    _proof: (),
}

impl Avx512 {
    /// # Safety
    /// The CPU must have AVX-512F (`is_x86_feature_detected!("avx512f")`).
    #[inline(always)]
    pub(crate) unsafe fn new_unchecked() -> Self {
        Self { _proof: () }
    }

    /// The lanes of a wide row batch gathered line by line (see the module doc), node `n` at `u[n − base]`.
    #[inline(always)]
    pub(crate) fn gather_row(self, u: &[[f64; 3]], base: usize, lines: Lines) -> LaneValues<Self> {
        let mut w = [[self.splat(0.0); 8]; 3];
        for m in 0..4 {
            let line = u[lines[m] - base..lines[m] - base + WIDE_LANES + 1].as_flattened();
            // SAFETY: an `Avx512` exists only where the CPU has AVX-512F; `line` holds the 27 numbers it reads.
            let (low, high) = unsafe { gather_line(line) };
            for i in 0..3 {
                w[i][2 * m] = low[i];
                w[i][2 * m + 1] = high[i];
            }
        }
        w
    }

    /// The forces of a wide row batch added to `f` (node `n` at `f[n − base]`) line by line (see the module doc).
    #[inline(always)]
    pub(crate) fn scatter_row(self, f: &mut [[f64; 3]], base: usize, lines: Lines, r: &LaneValues<Self>) {
        for m in 0..4 {
            let line = f[lines[m] - base..lines[m] - base + WIDE_LANES + 1].as_flattened_mut();
            let low = [r[0][2 * m], r[1][2 * m], r[2][2 * m]];
            let high = [r[0][2 * m + 1], r[1][2 * m + 1], r[2][2 * m + 1]];
            // SAFETY: as for `gather_row`; `line` holds the 27 numbers it reads and writes.
            unsafe { scatter_line(line, low, high) };
        }
    }

    /// The eight values of a lane vector.
    #[inline(always)]
    pub(crate) fn store_lanes(self, v: __m512d) -> [f64; WIDE_LANES] {
        let mut out = [0.0; WIDE_LANES];
        // SAFETY: as for `gather_row`; `out` holds eight f64, what an unaligned 512-bit store writes.
        unsafe { _mm512_storeu_pd(out.as_mut_ptr(), v) };
        out
    }
}

impl LaneOps for Avx512 {
    type V = __m512d;
    #[inline(always)]
    fn add(self, a: __m512d, b: __m512d) -> __m512d {
        // SAFETY: an `Avx512` exists only where the CPU has AVX-512F.
        unsafe { _mm512_add_pd(a, b) }
    }
    #[inline(always)]
    fn sub(self, a: __m512d, b: __m512d) -> __m512d {
        // SAFETY: as for `add`.
        unsafe { _mm512_sub_pd(a, b) }
    }
    #[inline(always)]
    fn mul(self, a: __m512d, b: __m512d) -> __m512d {
        // SAFETY: as for `add`.
        unsafe { _mm512_mul_pd(a, b) }
    }
    #[inline(always)]
    fn splat(self, s: f64) -> __m512d {
        // SAFETY: as for `add`.
        unsafe { _mm512_set1_pd(s) }
    }
}

// Every function below is `unsafe`: it may be called only where the CPU has AVX-512F (the element loop compiled for
// it calls them, and the shuffles are inlined into it).

/// Lane indices of a two-source permutation (0–7 the first source, 8–15 the second).
///
/// # Safety
/// The CPU must have AVX-512F.
#[inline(always)]
unsafe fn index(i: [i64; 8]) -> __m512i {
    // SAFETY: the caller guarantees AVX-512F.
    unsafe { _mm512_setr_epi64(i[0], i[1], i[2], i[3], i[4], i[5], i[6], i[7]) }
}

/// A line's 27 numbers as the low-x lanes (nodes 0–7) and the high-x lanes (nodes 1–8), each X, Y, Z.
///
/// # Safety
/// The CPU must have AVX-512F; `p` must hold at least 27 numbers.
#[inline(always)]
unsafe fn gather_line(p: &[f64]) -> ([__m512d; 3], [__m512d; 3]) {
    let p = &p[..27];
    let q = p.as_ptr();
    // SAFETY: the caller guarantees AVX-512F; the loads read p[0..8], p[8..16], p[16..24] and (masked) p[24..27].
    unsafe {
        let (a, b, c) = (_mm512_loadu_pd(q), _mm512_loadu_pd(q.add(8)), _mm512_loadu_pd(q.add(16)));
        let ninth = _mm512_maskz_loadu_pd(0b111, q.add(24));
        // Direction d of node k is number 3k + d: nodes 0–5 (0–4 for y, z) lie in A and B, the rest in C.
        let x = _mm512_permutex2var_pd(
            _mm512_permutex2var_pd(a, index([0, 3, 6, 9, 12, 15, 0, 0]), b),
            index([0, 1, 2, 3, 4, 5, 10, 13]),
            c,
        );
        let y = _mm512_permutex2var_pd(
            _mm512_permutex2var_pd(a, index([1, 4, 7, 10, 13, 0, 0, 0]), b),
            index([0, 1, 2, 3, 4, 8, 11, 14]),
            c,
        );
        let z = _mm512_permutex2var_pd(
            _mm512_permutex2var_pd(a, index([2, 5, 8, 11, 14, 0, 0, 0]), b),
            index([0, 1, 2, 3, 4, 9, 12, 15]),
            c,
        );
        // Shifted down one lane, the ninth node's value (lane d of `ninth`) in lane 7. (No closures here or below: a
        // closure is compiled without the caller's target features, which would keep the shuffles out of line.)
        let hx = _mm512_permutex2var_pd(x, index([1, 2, 3, 4, 5, 6, 7, 8]), ninth);
        let hy = _mm512_permutex2var_pd(y, index([1, 2, 3, 4, 5, 6, 7, 9]), ninth);
        let hz = _mm512_permutex2var_pd(z, index([1, 2, 3, 4, 5, 6, 7, 10]), ninth);
        ([x, y, z], [hx, hy, hz])
    }
}

/// The low-x and high-x forces of a line's elements (X, Y, Z lanes) added to its 27 numbers `p`.
///
/// # Safety
/// The CPU must have AVX-512F; `p` must hold at least 27 numbers.
#[inline(always)]
unsafe fn scatter_line(p: &mut [f64], low: [__m512d; 3], high: [__m512d; 3]) {
    let p = &mut p[..27];
    let q = p.as_mut_ptr();
    // SAFETY: the caller guarantees AVX-512F; each load–add–store reads and writes one of p[0..8], p[8..16],
    // p[16..24] and (masked) p[24..27].
    unsafe {
        // Node k (1–7) gets low_k + high_{k−1}, except node 4, the first of the right half, which gets low_4 here and
        // high_3 separately, first.
        let shift = index([0, 0, 1, 2, 3, 4, 5, 6]);
        let [hx, hy, hz] = high;
        let sx = _mm512_mask_add_pd(low[0], 0b1110_1110, low[0], _mm512_permutexvar_pd(shift, hx));
        let sy = _mm512_mask_add_pd(low[1], 0b1110_1110, low[1], _mm512_permutexvar_pd(shift, hy));
        let sz = _mm512_mask_add_pd(low[2], 0b1110_1110, low[2], _mm512_permutexvar_pd(shift, hz));
        // Memory order: number 8j + i is direction (8j + i) mod 3 of node (8j + i) div 3.
        let m0 = _mm512_permutex2var_pd(
            _mm512_permutex2var_pd(sx, index([0, 8, 0, 1, 9, 0, 2, 10]), sy),
            index([0, 1, 8, 3, 4, 9, 6, 7]),
            sz,
        );
        let m1 = _mm512_permutex2var_pd(
            _mm512_permutex2var_pd(sx, index([0, 3, 11, 0, 4, 12, 0, 5]), sy),
            index([10, 1, 2, 11, 4, 5, 12, 7]),
            sz,
        );
        let m2 = _mm512_permutex2var_pd(
            _mm512_permutex2var_pd(sx, index([13, 0, 6, 14, 0, 7, 15, 0]), sy),
            index([0, 13, 2, 3, 14, 5, 6, 15]),
            sz,
        );
        // high_3 of X, Y, Z in lanes 4, 5, 6 (numbers 12–14, node 4), and high_7 in lanes 0–2 (node 8).
        let middle = _mm512_permutex2var_pd(
            _mm512_permutex2var_pd(hx, index([0, 0, 0, 0, 3, 11, 0, 0]), hy),
            index([0, 0, 0, 0, 4, 5, 11, 0]),
            hz,
        );
        let ninth = _mm512_permutex2var_pd(
            _mm512_permutex2var_pd(hx, index([7, 15, 0, 0, 0, 0, 0, 0]), hy),
            index([0, 1, 15, 0, 0, 0, 0, 0]),
            hz,
        );
        _mm512_storeu_pd(q, _mm512_add_pd(_mm512_loadu_pd(q), m0));
        let f1 = _mm512_loadu_pd(q.add(8));
        let f1 = _mm512_mask_add_pd(f1, 0b0111_0000, f1, middle);
        _mm512_storeu_pd(q.add(8), _mm512_add_pd(f1, m1));
        _mm512_storeu_pd(q.add(16), _mm512_add_pd(_mm512_loadu_pd(q.add(16)), m2));
        let f3 = _mm512_maskz_loadu_pd(0b111, q.add(24));
        _mm512_mask_storeu_pd(q.add(24), 0b111, _mm512_add_pd(f3, ninth));
    }
}
