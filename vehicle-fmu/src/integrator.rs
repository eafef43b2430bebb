//! Time integration, apart from the physics.
//!
//! [`advance_verlet`] and its substep on four-lane registers [`verlet_substep_lanes`], which the FMU runs: velocity
//! Verlet with a predicted velocity for the velocity-dependent forces (the modified velocity Verlet of Groot & Warren, J. Chem. Phys. 107:4423, 1997, with λ = ½). The acceleration is
//! split into an internal part a_int(q, v) (suspension, gravity, gyroscopic terms) and an external part a_ext held
//! constant over the step (the wheel–rail inputs):
//!
//! v_{n+½} = v_n + ½Δt·a_n,  q_{n+1} = q_n + Δt·v_{n+½},  ṽ = v_{n+½} + ½Δt·a_n,
//! a_{n+1} = a_int(q_{n+1}, ṽ) + a_ext,  v_{n+1} = v_{n+½} + ½Δt·a_{n+1}.
//!
//! One evaluation of a_int per step (it is carried to the next step), second order also for damping: for v̇ = −c·v
//! the recurrence in (v, Δt·a) has the matrix [[1 − x/2, (1 − x)/2], [−x, −x]], x = cΔt, whose dominant eigenvalue
//! ((1 − 3x/2) + √((1 − 3x/2)² + 2x))/2 = 1 − x + O(x²) gives the decay; for the most heavily damped vehicle motion
//! (c ≈ 1.2e3 1/s, bogie pitch on its primary dampers) the decay rate is 0.63% low at Δt = 1e-4 s (the Euler method:
//! 6%). Undamped it is stable for ωΔt < 2.
//!
//! Time inside a step is t + k·Δt, counted in substeps, never accumulated.

use crate::lanes::{LaneOps, Lanes};

/// How many equal substeps a communication step `h` needs so that no substep exceeds `max_substep`.
pub fn substeps_for(h: f64, max_substep: f64) -> u64 {
    // ⌈x⌉ by truncation: `f64::ceil` is a library call on the x86-64 baseline, once per step.
    let x = (h / max_substep) * (1.0 - 1e-12);
    let n = x as u64;
    (n + u64::from((n as f64) < x)).max(1)
}

/// A state vector the integrator can update: fixed-size arrays of `f64`.
pub trait Vector: Copy {
    /// The zero vector.
    fn zero() -> Self;
    /// self += s·other.
    fn add_scaled(&mut self, s: f64, other: &Self);
    /// Whether every component is finite.
    fn is_finite(&self) -> bool;
    /// The components as one slice.
    fn components(&self) -> &[f64];
    /// The components as one mutable slice.
    fn components_mut(&mut self) -> &mut [f64];
    /// The first half of a Verlet step, per component: a = a_int + a_ext, v += ½Δt·a, q += Δt·v, ṽ = v + ½Δt·a.
    #[inline(always)]
    fn kick_drift_predict(q: &mut Self, v: &mut Self, predicted: &mut Self, a_int: &Self, a_ext: &Self, dt: f64) {
        let half = 0.5 * dt;
        for ((((qi, vi), pi), ai), ei) in q
            .components_mut()
            .iter_mut()
            .zip(v.components_mut().iter_mut())
            .zip(predicted.components_mut().iter_mut())
            .zip(a_int.components())
            .zip(a_ext.components())
        {
            let a = ai + ei;
            *vi += half * a;
            *qi += dt * *vi;
            *pi = *vi + half * a;
        }
    }
    /// The second half: v += ½Δt·(a_int + a_ext) with the new internal accelerations.
    #[inline(always)]
    fn kick(v: &mut Self, a_int: &Self, a_ext: &Self, dt: f64) {
        let half = 0.5 * dt;
        for ((vi, ai), ei) in v.components_mut().iter_mut().zip(a_int.components()).zip(a_ext.components()) {
            *vi += half * (ai + ei);
        }
    }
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
    fn components(&self) -> &[f64] {
        self
    }
    fn components_mut(&mut self) -> &mut [f64] {
        self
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
    #[inline(always)]
    fn is_finite(&self) -> bool {
        // Every component tested (no early exit), so the test compiles to vector compares.
        let mut finite = true;
        for row in self {
            for x in row {
                finite &= x.abs() < f64::INFINITY;
            }
        }
        finite
    }
    fn components(&self) -> &[f64] {
        self.as_flattened()
    }
    fn components_mut(&mut self) -> &mut [f64] {
        self.as_flattened_mut()
    }
    // Loops over the fixed sizes, which the compiler unrolls and vectorises (the slice zip of the default it did not).
    #[inline(always)]
    fn kick_drift_predict(q: &mut Self, v: &mut Self, predicted: &mut Self, a_int: &Self, a_ext: &Self, dt: f64) {
        let half = 0.5 * dt;
        for i in 0..N {
            for j in 0..M {
                let a = a_int[i][j] + a_ext[i][j];
                v[i][j] += half * a;
                q[i][j] += dt * v[i][j];
                predicted[i][j] = v[i][j] + half * a;
            }
        }
    }
    #[inline(always)]
    fn kick(v: &mut Self, a_int: &Self, a_ext: &Self, dt: f64) {
        let half = 0.5 * dt;
        for i in 0..N {
            for j in 0..M {
                v[i][j] += half * (a_int[i][j] + a_ext[i][j]);
            }
        }
    }
}

/// Advance with the modified velocity Verlet method (see the module documentation). `a_int` holds a_int(q_n, ṽ_n)
/// on entry and is updated; `a_ext` is constant over the `n` substeps of `dt`.
#[inline(always)]
pub fn advance_verlet<V: Vector>(
    q: &mut V,
    v: &mut V,
    a_int: &mut V,
    a_ext: &V,
    dt: f64,
    n: u64,
    mut internal: impl FnMut(&V, &V, &mut V),
) {
    let mut predicted = V::zero();
    for _ in 0..n {
        V::kick_drift_predict(q, v, &mut predicted, a_int, a_ext, dt);
        internal(q, &predicted, a_int);
        V::kick(v, a_int, a_ext, dt);
    }
}

/// One substep of [`advance_verlet`] on states of four-lane registers, written with the lane operations `o`
/// ([`crate::lanes`]) so that every update is one whole-register operation: the same scheme, each product and its
/// sum rounded once (fused multiply–add), so equal to it to rounding.
#[inline(always)]
pub fn verlet_substep_lanes<O: LaneOps, const R: usize>(
    o: O,
    q: &mut [Lanes; R],
    v: &mut [Lanes; R],
    a_int: &mut [Lanes; R],
    a_ext: &[Lanes; R],
    dt: f64,
    internal: impl FnOnce(&[Lanes; R], &[Lanes; R], &mut [Lanes; R]),
) {
    let (half, step) = (o.splat(0.5 * dt), o.splat(dt));
    let mut predicted = [[0.0; 4]; R];
    for r in 0..R {
        let a = o.add(o.load(&a_int[r]), o.load(&a_ext[r]));
        let vr = o.mul_add(half, a, o.load(&v[r]));
        v[r] = o.store(vr);
        q[r] = o.store(o.mul_add(step, vr, o.load(&q[r])));
        predicted[r] = o.store(o.mul_add(half, a, vr));
    }
    internal(q, &predicted, a_int);
    for r in 0..R {
        let a = o.add(o.load(&a_int[r]), o.load(&a_ext[r]));
        v[r] = o.store(o.mul_add(half, a, o.load(&v[r])));
    }
}

/// Whether every lane of every register of `a` and `b` is finite: x·0 + s is s for finite x and NaN for an
/// infinite or NaN one, summed in four chains and tested once.
#[inline(always)]
pub fn all_finite<O: LaneOps, const R: usize>(o: O, a: &[Lanes; R], b: &[Lanes; R]) -> bool {
    let zero = o.splat(0.0);
    let (mut a0, mut a1, mut b0, mut b1) = (zero, zero, zero, zero);
    for r in 0..R {
        if r % 2 == 0 {
            a0 = o.mul_add(o.load(&a[r]), zero, a0);
            b0 = o.mul_add(o.load(&b[r]), zero, b0);
        } else {
            a1 = o.mul_add(o.load(&a[r]), zero, a1);
            b1 = o.mul_add(o.load(&b[r]), zero, b1);
        }
    }
    o.sum(o.add(o.add(a0, a1), o.add(b0, b1))).is_finite()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A damped oscillator against its exact solution: second order (halving Δt quarters the error).
    #[test]
    fn verlet_is_second_order_for_a_damped_oscillator() {
        let (w, z) = (10.0_f64, 0.1_f64);
        let wd = w * (1.0 - z * z).sqrt();
        let exact_at = |t: f64| (-z * w * t).exp() * (wd * t).cos();
        let err = |dt: f64| {
            let (mut q, mut v) = ([1.0], [-z * w]);
            let f = |q: &[f64; 1], v: &[f64; 1], a: &mut [f64; 1]| a[0] = -w * w * q[0] - 2.0 * z * w * v[0];
            let mut a = [0.0];
            f(&q, &v, &mut a);
            let n = (2.0 / dt).round() as u64;
            advance_verlet(&mut q, &mut v, &mut a, &[0.0], dt, n, f);
            (q[0] - exact_at(2.0)).abs()
        };
        let (e1, e2) = (err(1e-3), err(5e-4));
        assert!(e1 < 2e-5, "error {e1}");
        assert!((e1 / e2 - 4.0).abs() < 0.3, "order: ratio {}", e1 / e2);
    }

    /// Pure damping at the bogie-pitch rate: the decay rate matches the recurrence's dominant eigenvalue (0.63% low at
    /// Δt = 1e-4 s).
    #[test]
    fn verlet_decay_rate_of_heavy_damping() {
        let c = 1.2e3;
        let (mut q, mut v, mut a) = ([0.0], [1.0], [-c]);
        let f = |_: &[f64; 1], v: &[f64; 1], a: &mut [f64; 1]| a[0] = -c * v[0];
        // After 50 steps the parasitic root (≈ −0.07 per step) has died out; measure one more step.
        advance_verlet(&mut q, &mut v, &mut a, &[0.0], 1e-4, 50, f);
        let before = v[0];
        advance_verlet(&mut q, &mut v, &mut a, &[0.0], 1e-4, 1, f);
        let rate = -(v[0] / before).ln() / 1e-4;
        let x = c * 1e-4;
        let t = 1.0 - 1.5 * x;
        let predicted = -(0.5 * (t + (t * t + 2.0 * x).sqrt())).ln() / 1e-4;
        assert!((rate - predicted).abs() / c < 1e-4, "rate {rate} vs {predicted}");
        assert!((rate - c).abs() / c < 7e-3, "rate {rate}");
    }

    #[test]
    fn substeps_cover_the_step_without_exceeding_the_limit() {
        assert_eq!(substeps_for(1e-4, 1e-4), 1);
        assert_eq!(substeps_for(1e-3, 1e-4), 10);
        assert_eq!(substeps_for(1.5e-4, 1e-4), 2);
        assert_eq!(substeps_for(1e-6, 1e-4), 1);
        assert_eq!(substeps_for(2.0000001e-4, 1e-4), 3);
        assert_eq!(substeps_for(0.1, 1e-4), 1000);
    }
}
