//! Four-lane arithmetic for the vehicle's step ([`crate::lane_state`]): the same operations, lane by lane, either on
//! plain arrays ([`Portable`], what the x86-64 baseline and every other target compile) or on one AVX2 register
//! ([`Avx2`]). Both fuse a multiplication with an addition in `mul_add` and round once (IEEE 754 fusedMultiplyAdd:
//! the FMA instruction, or `f64::mul_add`, which is exact also where it runs in software), so both give the same
//! bits.
//!
//! Written out with intrinsics because the compiler, left to vectorise the array form on its own, packs the products
//! across columns instead of across lanes and moves the numbers between them with shuffles and scalar inserts.

/// Four `f64` lanes.
pub type Lanes = [f64; 4];

/// The lane operations the linear part needs.
pub trait LaneOps: Copy {
    /// A value of four lanes.
    type V: Copy;
    /// The four lanes of `x`.
    fn load(self, x: &Lanes) -> Self::V;
    /// `s` in every lane.
    fn splat(self, s: f64) -> Self::V;
    /// a + b, lane by lane.
    fn add(self, a: Self::V, b: Self::V) -> Self::V;
    /// a · b + c, lane by lane, rounded once (fused multiply–add).
    fn mul_add(self, a: Self::V, b: Self::V, c: Self::V) -> Self::V;
    /// The lanes of `a` as an array.
    fn store(self, a: Self::V) -> Lanes;
    /// The sum of the lanes of `a`, (a₀ + a₁) + (a₂ + a₃) in every build.
    #[inline(always)]
    fn sum(self, a: Self::V) -> f64 {
        let l = self.store(a);
        (l[0] + l[1]) + (l[2] + l[3])
    }
}

/// The lane operations on plain arrays.
#[derive(Debug, Clone, Copy, Default)]
pub struct Portable;

impl LaneOps for Portable {
    type V = Lanes;
    #[inline(always)]
    fn load(self, x: &Lanes) -> Lanes {
        *x
    }
    #[inline(always)]
    fn splat(self, s: f64) -> Lanes {
        [s; 4]
    }
    #[inline(always)]
    fn add(self, a: Lanes, b: Lanes) -> Lanes {
        [a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]]
    }
    #[inline(always)]
    fn mul_add(self, a: Lanes, b: Lanes, c: Lanes) -> Lanes {
        // `f64::mul_add` rounds once, as the FMA instruction does (in software where the CPU has none).
        [a[0].mul_add(b[0], c[0]), a[1].mul_add(b[1], c[1]), a[2].mul_add(b[2], c[2]), a[3].mul_add(b[3], c[3])]
    }
    #[inline(always)]
    fn store(self, a: Lanes) -> Lanes {
        a
    }
}

#[cfg(target_arch = "x86_64")]
pub use avx2::Avx2;

#[cfg(target_arch = "x86_64")]
#[allow(unsafe_code)]
mod avx2 {
    use super::{LaneOps, Lanes};
    use std::arch::x86_64::{
        __m256d, _mm256_add_pd, _mm256_fmadd_pd, _mm256_loadu_pd, _mm256_set1_pd, _mm256_storeu_pd,
    };

    /// The licence to run the lane operations on AVX2 registers with fused multiply–adds: a value exists only where
    /// the CPU has AVX2 and FMA ([`Avx2::detect`]), so its operations are safe to call.
    #[derive(Debug, Clone, Copy)]
    pub struct Avx2 {
        _proof: (),
    }

    impl Avx2 {
        /// The licence, if the CPU has AVX2 and FMA.
        pub fn detect() -> Option<Self> {
            (std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma"))
                .then_some(Self { _proof: () })
        }
    }

    impl LaneOps for Avx2 {
        type V = __m256d;
        #[inline(always)]
        fn load(self, x: &Lanes) -> __m256d {
            // SAFETY: an `Avx2` exists only where the CPU has AVX2; `x` is four readable `f64`s (unaligned load).
            unsafe { _mm256_loadu_pd(x.as_ptr()) }
        }
        #[inline(always)]
        fn splat(self, s: f64) -> __m256d {
            // SAFETY: an `Avx2` exists only where the CPU has AVX2.
            unsafe { _mm256_set1_pd(s) }
        }
        #[inline(always)]
        fn add(self, a: __m256d, b: __m256d) -> __m256d {
            // SAFETY: as for `splat`.
            unsafe { _mm256_add_pd(a, b) }
        }
        #[inline(always)]
        fn mul_add(self, a: __m256d, b: __m256d, c: __m256d) -> __m256d {
            // SAFETY: an `Avx2` exists only where the CPU has AVX2 and FMA.
            unsafe { _mm256_fmadd_pd(a, b, c) }
        }
        #[inline(always)]
        fn store(self, a: __m256d) -> Lanes {
            let mut out = [0.0; 4];
            // SAFETY: as for `splat`; `out` is four writable `f64`s (unaligned store).
            unsafe { _mm256_storeu_pd(out.as_mut_ptr(), a) };
            out
        }
    }
}
