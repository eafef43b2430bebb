//! Time integration, apart from the physics: the semi-implicit (symplectic) Euler method advances (q, v) with any
//! acceleration operator a(q, v):
//!
//! v_{n+1} = v_n + Δt·a(q_n, v_n),  q_{n+1} = q_n + Δt·v_{n+1}.
//!
//! It needs one force evaluation per step and, for an undamped oscillator, is stable for ω·Δt < 2 with no amplitude
//! drift; the error of frequency and damping ratio is O(ω·Δt) (≤ 0.3% at the FMU's default Δt ≤ 1e-4 s for every mode
//! of the vehicle). Time inside a step is t + k·Δt, counted in substeps, never accumulated.

/// How many equal substeps a communication step `h` needs so that no substep exceeds `max_substep`.
pub fn substeps_for(h: f64, max_substep: f64) -> u64 {
    ((h / max_substep) * (1.0 - 1e-12)).ceil().max(1.0) as u64
}

/// A state vector the integrator can update: fixed-size arrays of `f64`.
pub trait Vector: Copy {
    /// The zero vector.
    fn zero() -> Self;
    /// self += s·other.
    fn add_scaled(&mut self, s: f64, other: &Self);
    /// Whether every component is finite.
    fn is_finite(&self) -> bool;
}

impl<const N: usize> Vector for [f64; N] {
    fn zero() -> Self {
        [0.0; N]
    }
    #[inline(always)]
    fn add_scaled(&mut self, s: f64, other: &Self) {
        for i in 0..N {
            self[i] += s * other[i];
        }
    }
    fn is_finite(&self) -> bool {
        self.iter().all(|x| x.is_finite())
    }
}

impl<const N: usize, const M: usize> Vector for [[f64; M]; N] {
    fn zero() -> Self {
        [[0.0; M]; N]
    }
    #[inline(always)]
    fn add_scaled(&mut self, s: f64, other: &Self) {
        for i in 0..N {
            self[i].add_scaled(s, &other[i]);
        }
    }
    fn is_finite(&self) -> bool {
        self.iter().all(|r| r.is_finite())
    }
}

/// Advance `q`, `v` over `n` substeps of `dt`, calling `accel(k, q, v, a)` for the acceleration at substep `k`
/// (time t + k·dt).
#[inline]
pub fn advance<V: Vector>(q: &mut V, v: &mut V, dt: f64, n: u64, mut accel: impl FnMut(u64, &V, &V, &mut V)) {
    let mut a = V::zero();
    for k in 0..n {
        accel(k, q, v, &mut a);
        v.add_scaled(dt, &a);
        q.add_scaled(dt, v);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A damped oscillator against its exact solution: the discrete decay rate and frequency differ by O(ωΔt).
    #[test]
    fn damped_oscillator_matches_the_exact_solution() {
        let (w, z) = (10.0_f64, 0.1_f64);
        let wd = w * (1.0 - z * z).sqrt();
        let (mut q, mut v) = ([1.0], [-z * w]);
        let dt = 1e-4;
        let n = 20_000;
        advance(&mut q, &mut v, dt, n, |_, q, v, a| a[0] = -w * w * q[0] - 2.0 * z * w * v[0]);
        let t = dt * n as f64;
        let exact = (-z * w * t).exp() * (wd * t).cos();
        assert!((q[0] - exact).abs() < 2e-3, "{} vs {exact}", q[0]);
    }

    #[test]
    fn substeps_cover_the_step_without_exceeding_the_limit() {
        assert_eq!(substeps_for(1e-4, 1e-4), 1);
        assert_eq!(substeps_for(1e-3, 1e-4), 10);
        assert_eq!(substeps_for(1.5e-4, 1e-4), 2);
    }
}
