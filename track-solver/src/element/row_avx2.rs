//! The row batch's gather and scatter ([`super::box_batch::gather_row`], [`super::box_batch::scatter_row`]) with
//! AVX2 shuffles, for the element loop compiled for AVX2.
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
    __m256d, _mm256_add_pd, _mm256_blend_pd, _mm256_loadu_pd, _mm256_permute_pd, _mm256_permute4x64_pd, _mm256_storeu_pd,
};

use super::box_batch::{BATCH_LANES, Lines};
use super::box_kernel::BoxValues;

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
        let (a, b, c) = (_mm256_loadu_pd(p.as_ptr()), _mm256_loadu_pd(p.as_ptr().add(4)), _mm256_loadu_pd(p.as_ptr().add(8)));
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
        let (x, y, z) = (_mm256_permute4x64_pd::<SWAP_13>(x), _mm256_permute_pd::<0b0101>(y), _mm256_permute4x64_pd::<SWAP_02>(z));
        let a = _mm256_blend_pd::<0b0100>(_mm256_blend_pd::<0b0010>(x, y), z);
        let b = _mm256_blend_pd::<0b0010>(_mm256_blend_pd::<0b1001>(x, y), z);
        let c = _mm256_blend_pd::<0b1001>(_mm256_blend_pd::<0b0100>(x, y), z);
        _mm256_storeu_pd(q, _mm256_add_pd(_mm256_loadu_pd(q), a));
        _mm256_storeu_pd(q.add(4), _mm256_add_pd(_mm256_loadu_pd(q.add(4)), b));
        _mm256_storeu_pd(q.add(8), _mm256_add_pd(_mm256_loadu_pd(q.add(8)), c));
    }
}

/// [`super::box_batch::gather_row`] with AVX2 shuffles.
///
/// # Safety
/// The CPU must have AVX2.
#[inline(always)]
pub(crate) unsafe fn gather_row(u: &[[f64; 3]], base: usize, lines: Lines) -> BoxValues<BATCH_LANES> {
    let mut w = [[[0.0; BATCH_LANES]; 8]; 3];
    for m in 0..4 {
        let line = u[lines[m] - base..lines[m] - base + BATCH_LANES + 1].as_flattened();
        // SAFETY: the caller guarantees AVX2.
        let (low, high) = unsafe { (transpose_in(line), transpose_in(&line[3..])) };
        for i in 0..3 {
            // SAFETY: as above.
            unsafe {
                w[i][2 * m] = to_array(low[i]);
                w[i][2 * m + 1] = to_array(high[i]);
            }
        }
    }
    w
}

/// [`super::box_batch::scatter_row`] with AVX2 shuffles.
///
/// # Safety
/// The CPU must have AVX2.
#[inline(always)]
pub(crate) unsafe fn scatter_row(f: &mut [[f64; 3]], base: usize, lines: Lines, r: &BoxValues<BATCH_LANES>) {
    for m in 0..4 {
        let line = f[lines[m] - base..lines[m] - base + BATCH_LANES + 1].as_flattened_mut();
        // SAFETY: the caller guarantees AVX2.
        unsafe {
            let sums: [__m256d; 3] = std::array::from_fn(|i| {
                let (low, high) = (from_array(&r[i][2 * m]), from_array(&r[i][2 * m + 1]));
                _mm256_blend_pd::<0b1110>(low, _mm256_add_pd(low, _mm256_permute4x64_pd::<SHIFT_UP>(high)))
            });
            transpose_out_add(line, sums);
        }
        for i in 0..3 {
            line[12 + i] += r[i][2 * m + 1][3];
        }
    }
}
