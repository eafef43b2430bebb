//! The box kernel's lane operations on AVX2 registers ([`Avx2`]: one 256-bit register holds one value of the four
//! elements of a batch) and the row batch's gather and scatter ([`super::box_batch::gather_row`],
//! [`super::box_batch::scatter_row`]) with AVX2 shuffles straight into and out of those registers, for the element
//! loop compiled for AVX2.
//!
//! A line of a row batch is five consecutive nodes, 15 consecutive numbers x₀ y₀ z₀ … x₄ y₄ z₄. Its four low-x
//! nodes are three 256-bit loads a = (x₀ y₀ z₀ x₁), b = (y₁ z₁ x₂ y₂), c = (z₂ x₃ y₃ z₃), and the lanes are
//! - X = (a₀ a₃ b₂ c₁): blend (a₀ c₁ b₂ a₃), then swap lanes 1 and 3;
//! - Y = (a₁ b₀ b₃ c₂): blend (b₀ a₁ c₂ b₃), then swap within each half;
//! - Z = (a₂ b₁ c₀ c₃): blend (c₀ b₁ a₂ c₃), then swap lanes 0 and 2;
//!
//! the high-x nodes the same from three loads one node on. Each permutation is its own inverse, so the scatter runs
//! the same steps backwards. Only numbers move: the values, and the sums the scatter forms — low₀, low₁ + high₀,
//! low₂ + high₁, low₃ + high₂, high₃, each then added to its node once — are bitwise those of the portable code
//! (compared in `tests/kernels.rs`), which the compiler had turned into scalar inserts, extracts and additions
//! (measured: the scatter's stores were the loop's hottest instructions).

#![cfg(target_arch = "x86_64")]

use std::arch::x86_64::{
    __m256d, _mm256_add_pd, _mm256_blend_pd, _mm256_loadu_pd, _mm256_mul_pd, _mm256_permute_pd, _mm256_permute4x64_pd,
    _mm256_set1_pd, _mm256_storeu_pd, _mm256_sub_pd,
};

use super::box_batch::{BATCH_LANES, BatchOps, Lines};
use super::box_kernel::{LaneOps, LaneValues, Lanes};

/// The licence to run the box kernel and the row batch's moves in AVX2: a value exists only where the CPU has AVX2
/// ([`Avx2::new_unchecked`]), so its lane operations ([`LaneOps`] on `__m256d`, one batch of four elements per
/// register) are safe to call.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Avx2 {
    _proof: (),
}

impl Avx2 {
    /// # Safety
    /// The CPU must have AVX2 (`is_x86_feature_detected!("avx2")`).
    #[inline(always)]
    pub(crate) unsafe fn new_unchecked() -> Self {
        Self { _proof: () }
    }
}

impl LaneOps for Avx2 {
    type V = __m256d;
    #[inline(always)]
    fn add(self, a: __m256d, b: __m256d) -> __m256d {
        // SAFETY: an `Avx2` exists only where the CPU has AVX2.
        unsafe { _mm256_add_pd(a, b) }
    }
    #[inline(always)]
    fn sub(self, a: __m256d, b: __m256d) -> __m256d {
        // SAFETY: as for `add`.
        unsafe { _mm256_sub_pd(a, b) }
    }
    #[inline(always)]
    fn mul(self, a: __m256d, b: __m256d) -> __m256d {
        // SAFETY: as for `add`.
        unsafe { _mm256_mul_pd(a, b) }
    }
    #[inline(always)]
    fn splat(self, s: f64) -> __m256d {
        // SAFETY: as for `add`.
        unsafe { _mm256_set1_pd(s) }
    }
}

impl BatchOps for Avx2 {
    #[inline(always)]
    fn gather_row(self, u: &[[f64; 3]], base: usize, lines: Lines) -> LaneValues<Self> {
        // SAFETY: an `Avx2` exists only where the CPU has AVX2.
        unsafe { gather_row(u, base, lines) }
    }
    #[inline(always)]
    fn scatter_row(self, f: &mut [[f64; 3]], base: usize, lines: Lines, r: &LaneValues<Self>) {
        // SAFETY: as for `gather_row`.
        unsafe { scatter_row(f, base, lines, r) }
    }
    #[inline(always)]
    fn load_lanes(self, a: Lanes<BATCH_LANES>) -> __m256d {
        // SAFETY: as for `gather_row`.
        unsafe { from_array(&a) }
    }
    #[inline(always)]
    fn store_lanes(self, v: __m256d) -> Lanes<BATCH_LANES> {
        // SAFETY: as for `gather_row`.
        unsafe { to_array(v) }
    }
}

/// Swap lanes 1 and 3 (X's order).
const SWAP_13: i32 = 0b01_10_11_00;
/// Swap lanes 0 and 2 (Z's order).
const SWAP_02: i32 = 0b11_00_01_10;
/// Lane k takes lane k − 1 (lane 0 keeps lane 0): the high-x share moved onto the next node.
const SHIFT_UP: i32 = 0b10_01_00_00;

// Every function here is `unsafe`: it may be called only where the CPU has AVX2 (the element loop compiled for AVX2
// calls them; the shuffles are then inlined into it).

/// # Safety
/// The CPU must have AVX2.
#[inline(always)]
unsafe fn to_array(v: __m256d) -> [f64; 4] {
    let mut out = [0.0; 4];
    // SAFETY: the caller guarantees AVX2; `out` holds four f64, what an unaligned 256-bit store writes.
    unsafe { _mm256_storeu_pd(out.as_mut_ptr(), v) };
    out
}

/// # Safety
/// The CPU must have AVX2.
#[inline(always)]
unsafe fn from_array(a: &[f64; 4]) -> __m256d {
    // SAFETY: the caller guarantees AVX2; `a` holds four f64, what an unaligned 256-bit load reads.
    unsafe { _mm256_loadu_pd(a.as_ptr()) }
}

/// Four consecutive nodes (12 numbers from `p[0]`) as lanes X, Y, Z.
///
/// # Safety
/// The CPU must have AVX2.
#[inline(always)]
unsafe fn transpose_in(p: &[f64]) -> [__m256d; 3] {
    let p = &p[..12];
    // SAFETY: the caller guarantees AVX2; `p` holds 12 f64, the loads read p[0..4], p[4..8], p[8..12].
    unsafe {
        let (a, b, c) =
            (_mm256_loadu_pd(p.as_ptr()), _mm256_loadu_pd(p.as_ptr().add(4)), _mm256_loadu_pd(p.as_ptr().add(8)));
        let x = _mm256_blend_pd::<0b0010>(_mm256_blend_pd::<0b0100>(a, b), c);
        let y = _mm256_blend_pd::<0b0100>(_mm256_blend_pd::<0b1001>(a, b), c);
        let z = _mm256_blend_pd::<0b1001>(_mm256_blend_pd::<0b0010>(a, b), c);
        [_mm256_permute4x64_pd::<SWAP_13>(x), _mm256_permute_pd::<0b0101>(y), _mm256_permute4x64_pd::<SWAP_02>(z)]
    }
}

/// Lanes X, Y, Z of four consecutive nodes added to `p[0..12]`.
///
/// # Safety
/// The CPU must have AVX2.
#[inline(always)]
unsafe fn transpose_out_add(p: &mut [f64], [x, y, z]: [__m256d; 3]) {
    let p = &mut p[..12];
    let q = p.as_mut_ptr();
    // SAFETY: the caller guarantees AVX2; `p` holds 12 f64, each load–add–store reads and writes one of p[0..4],
    // p[4..8], p[8..12].
    unsafe {
        let (x, y, z) =
            (_mm256_permute4x64_pd::<SWAP_13>(x), _mm256_permute_pd::<0b0101>(y), _mm256_permute4x64_pd::<SWAP_02>(z));
        let a = _mm256_blend_pd::<0b0100>(_mm256_blend_pd::<0b0010>(x, y), z);
        let b = _mm256_blend_pd::<0b0010>(_mm256_blend_pd::<0b1001>(x, y), z);
        let c = _mm256_blend_pd::<0b1001>(_mm256_blend_pd::<0b0100>(x, y), z);
        _mm256_storeu_pd(q, _mm256_add_pd(_mm256_loadu_pd(q), a));
        _mm256_storeu_pd(q.add(4), _mm256_add_pd(_mm256_loadu_pd(q.add(4)), b));
        _mm256_storeu_pd(q.add(8), _mm256_add_pd(_mm256_loadu_pd(q.add(8)), c));
    }
}

/// [`super::box_batch::gather_row`] with AVX2 shuffles, into registers.
///
/// # Safety
/// The CPU must have AVX2.
#[inline(always)]
unsafe fn gather_row(u: &[[f64; 3]], base: usize, lines: Lines) -> LaneValues<Avx2> {
    // SAFETY: the caller guarantees AVX2.
    let mut w = [[unsafe { _mm256_set1_pd(0.0) }; 8]; 3];
    for m in 0..4 {
        let line = u[lines[m] - base..lines[m] - base + BATCH_LANES + 1].as_flattened();
        // SAFETY: the caller guarantees AVX2.
        let (low, high) = unsafe { (transpose_in(line), transpose_in(&line[3..])) };
        for i in 0..3 {
            w[i][2 * m] = low[i];
            w[i][2 * m + 1] = high[i];
        }
    }
    w
}

/// [`super::box_batch::scatter_row`] with AVX2 shuffles, from registers.
///
/// # Safety
/// The CPU must have AVX2.
#[inline(always)]
unsafe fn scatter_row(f: &mut [[f64; 3]], base: usize, lines: Lines, r: &LaneValues<Avx2>) {
    for m in 0..4 {
        let line = f[lines[m] - base..lines[m] - base + BATCH_LANES + 1].as_flattened_mut();
        // SAFETY: the caller guarantees AVX2.
        unsafe {
            // A loop, not `array::from_fn`: a closure would be compiled without AVX2 and keep the shuffles out of line.
            let mut sums = [_mm256_set1_pd(0.0); 3];
            for i in 0..3 {
                let (low, high) = (r[i][2 * m], r[i][2 * m + 1]);
                sums[i] = _mm256_blend_pd::<0b1110>(low, _mm256_add_pd(low, _mm256_permute4x64_pd::<SHIFT_UP>(high)));
            }
            transpose_out_add(line, sums);
        }
        for i in 0..3 {
            // SAFETY: the caller guarantees AVX2.
            line[12 + i] += unsafe { to_array(r[i][2 * m + 1]) }[3];
        }
    }
}
