//! Eight-lane arithmetic for the linear part's products ([`crate::linear_part`]), with a pose column and a rate
//! column side by side: either on plain arrays ([`Portable`]) or on one AVX-512 register ([`Avx512`]).
//!
//! The linear part sums, for each row of a group, the pose columns times the poses and the rate columns times the
//! rates in two partial sums. Here both sums of the four rows share one register of eight lanes,
//! (row 0 pose sum, row 0 rate sum, row 1 pose sum, …), fed by the column pairs (pose coefficient, rate coefficient)
//! of each row and by one source pair (pose, rate) repeated four times. The products, their order and their
//! rounding (one fused multiply–add each) are those of the four-lane form ([`crate::lanes`]), and the two sums of a
//! row are added at the end as there, so both forms give the same bits; this one loads each source pair and each
//! column pair once, half the loads of the four-lane form, whose step is bound by the loads on cores that take two
//! per cycle (`docs/vehicle-step.md`).
//!
//! The sources are laid out as pairs, four per register of the step's layout ([`crate::lane_state`]), in the order
//! lanes 0, 2, 1, 3 ([`pair_index`]), the order in which the AVX unpack instructions interleave two registers.

use crate::lane_state::REGISTERS;
use crate::lanes::Lanes;

/// Eight `f64` lanes: four rows, each (pose part, rate part).
pub type Pairs = [f64; 8];

/// The (pose, rate) pairs of the four lanes of a register, in the order of [`pair_index`].
pub type RegisterPairs = [[f64; 2]; 4];

/// The (pose, rate) pairs of every lane of the step's layout, register by register.
pub type PairSources = [RegisterPairs; REGISTERS];

/// Where the pair of lane `lane` of a register lives in its [`RegisterPairs`]: lanes 0, 2, 1, 3 in that order.
pub const fn pair_index(lane: usize) -> usize {
    [0, 2, 1, 3][lane]
}

/// The pair operations the linear part needs.
pub trait PairOps: Copy {
    /// A value of eight lanes.
    type V: Copy;
    /// The eight lanes of `x`.
    fn load(self, x: &Pairs) -> Self::V;
    /// The pair `p` in lanes (0, 1), (2, 3), (4, 5) and (6, 7).
    fn repeat(self, p: &[f64; 2]) -> Self::V;
    /// a · b + c, lane by lane, rounded once (fused multiply–add).
    fn mul_add(self, a: Self::V, b: Self::V, c: Self::V) -> Self::V;
    /// The sums of the lane pairs of `a`: a₀ + a₁, a₂ + a₃, a₄ + a₅, a₆ + a₇.
    fn pair_sums(self, a: Self::V) -> Lanes;
    /// The pairs (q₀, p₀), (q₂, p₂), (q₁, p₁), (q₃, p₃) of two registers, in that order ([`pair_index`]).
    fn interleave(self, q: &Lanes, p: &Lanes) -> RegisterPairs;
}

/// The pair operations on plain arrays.
#[derive(Debug, Clone, Copy, Default)]
pub struct Portable;

impl PairOps for Portable {
    type V = Pairs;
    #[inline(always)]
    fn load(self, x: &Pairs) -> Pairs {
        *x
    }
    #[inline(always)]
    fn repeat(self, p: &[f64; 2]) -> Pairs {
        [p[0], p[1], p[0], p[1], p[0], p[1], p[0], p[1]]
    }
    #[inline(always)]
    fn mul_add(self, a: Pairs, b: Pairs, c: Pairs) -> Pairs {
        // `f64::mul_add` rounds once, as the FMA instruction does.
        std::array::from_fn(|i| a[i].mul_add(b[i], c[i]))
    }
    #[inline(always)]
    fn pair_sums(self, a: Pairs) -> Lanes {
        [a[0] + a[1], a[2] + a[3], a[4] + a[5], a[6] + a[7]]
    }
    #[inline(always)]
    fn interleave(self, q: &Lanes, p: &Lanes) -> RegisterPairs {
        [[q[0], p[0]], [q[2], p[2]], [q[1], p[1]], [q[3], p[3]]]
    }
}

#[cfg(target_arch = "x86_64")]
pub use avx512::Avx512;

#[cfg(target_arch = "x86_64")]
#[allow(unsafe_code)]
mod avx512 {
    use super::{Lanes, PairOps, Pairs, RegisterPairs};
    use crate::lanes::Avx2;
    use std::arch::x86_64::{
        __m512d, _mm_castpd_ps, _mm_loadu_pd, _mm256_storeu_pd, _mm256_unpackhi_pd, _mm256_unpacklo_pd, _mm512_add_pd,
        _mm512_broadcast_f32x4, _mm512_castpd512_pd256, _mm512_castps_pd, _mm512_fmadd_pd, _mm512_loadu_pd,
        _mm512_permute_pd, _mm512_permutexvar_pd, _mm512_setr_epi64,
    };

    /// The licence to run the pair operations on AVX-512 registers: a value exists only where the CPU has AVX-512F
    /// besides AVX2 and FMA ([`Avx512::detect`]), so its operations are safe to call.
    #[derive(Debug, Clone, Copy)]
    pub struct Avx512 {
        avx2: Avx2,
    }

    impl Avx512 {
        /// The licence, if the CPU has AVX2, FMA and AVX-512F.
        pub fn detect() -> Option<Self> {
            let avx2 = Avx2::detect()?;
            std::is_x86_feature_detected!("avx512f").then_some(Self { avx2 })
        }

        /// The four-lane licence this CPU also holds.
        pub fn avx2(self) -> Avx2 {
            self.avx2
        }
    }

    impl PairOps for Avx512 {
        type V = __m512d;
        #[inline(always)]
        fn load(self, x: &Pairs) -> __m512d {
            // SAFETY: an `Avx512` exists only where the CPU has AVX-512F; `x` is eight readable `f64`s.
            unsafe { _mm512_loadu_pd(x.as_ptr()) }
        }
        #[inline(always)]
        fn repeat(self, p: &[f64; 2]) -> __m512d {
            // SAFETY: as for `load`; `p` is two readable `f64`s. The 128 bits are moved as they are (the single-
            // precision broadcast is AVX-512F's; it does no arithmetic on them).
            unsafe { _mm512_castps_pd(_mm512_broadcast_f32x4(_mm_castpd_ps(_mm_loadu_pd(p.as_ptr())))) }
        }
        #[inline(always)]
        fn mul_add(self, a: __m512d, b: __m512d, c: __m512d) -> __m512d {
            // SAFETY: an `Avx512` exists only where the CPU has AVX-512F (which has the fused multiply–add).
            unsafe { _mm512_fmadd_pd(a, b, c) }
        }
        #[inline(always)]
        fn pair_sums(self, a: __m512d) -> Lanes {
            let mut out = [0.0; 4];
            // SAFETY: as for `load`; `out` is four writable `f64`s. Swapping each pair and adding gives aᵢ + aⱼ in
            // both lanes of a pair (addition is commutative, bit for bit); the even lanes are then gathered.
            unsafe {
                let sums = _mm512_add_pd(a, _mm512_permute_pd::<0b0101_0101>(a));
                let even = _mm512_permutexvar_pd(_mm512_setr_epi64(0, 2, 4, 6, 0, 2, 4, 6), sums);
                _mm256_storeu_pd(out.as_mut_ptr(), _mm512_castpd512_pd256(even));
            }
            out
        }
        #[inline(always)]
        fn interleave(self, q: &Lanes, p: &Lanes) -> RegisterPairs {
            use crate::lanes::LaneOps;
            let (q, p) = (self.avx2.load(q), self.avx2.load(p));
            let mut out = [[0.0; 2]; 4];
            // SAFETY: as for `load` (AVX-512F implies AVX); `out` is four pairs, eight writable `f64`s.
            unsafe {
                _mm256_storeu_pd(out.as_mut_ptr().cast(), _mm256_unpacklo_pd(q, p));
                _mm256_storeu_pd(out.as_mut_ptr().add(2).cast(), _mm256_unpackhi_pd(q, p));
            }
            out
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interleaving_puts_every_lane_at_its_pair_index() {
        let q = [1.0, 2.0, 3.0, 4.0];
        let p = [-1.0, -2.0, -3.0, -4.0];
        let out = Portable.interleave(&q, &p);
        for l in 0..4 {
            assert_eq!(out[pair_index(l)], [q[l], p[l]]);
        }
    }

    #[cfg(target_arch = "x86_64")]
    #[test]
    fn the_avx512_operations_give_the_portable_bits() {
        let Some(w) = Avx512::detect() else {
            eprintln!("this CPU has no AVX-512F: nothing to compare");
            return;
        };
        let a: Pairs = std::array::from_fn(|i| 0.1 + i as f64 / 3.0);
        let b: Pairs = std::array::from_fn(|i| 1e3 - 7.7 * i as f64);
        let c: Pairs = std::array::from_fn(|i| (i as f64).sin() * 1e-3);
        let pair = [0.3, -1.0 / 7.0];
        let wide = |w: Avx512| {
            let v = w.mul_add(w.load(&a), w.repeat(&pair), w.load(&c));
            w.pair_sums(w.mul_add(w.load(&b), v, v))
        };
        let v = Portable.mul_add(a, Portable.repeat(&pair), c);
        let narrow = Portable.pair_sums(Portable.mul_add(b, v, v));
        assert_eq!(wide(w).map(f64::to_bits), narrow.map(f64::to_bits));
        let (q, p) = ([1.0, 2.0, 3.0, 4.0], [5.0, 6.0, 7.0, 8.0]);
        assert_eq!(w.interleave(&q, &p), Portable.interleave(&q, &p));
    }
}
