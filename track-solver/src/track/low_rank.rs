//! Solving with a factorised stiffness after a few contacts changed status, without refactorising it.
//!
//! A status change replaces a contact's springs (normal penalty and two stick springs, [`super::statics`]): with the
//! changes as springs δk_j on difference vectors e_j (e_a − e_b between the two nodes of an isolation pair, e_a for a
//! subgrade node), K = K₀ + U·C·Uᵀ with U = [e_1 … e_m] and C = diag(δk_j). The Woodbury identity
//!
//! K⁻¹ = K₀⁻¹ − Z·S⁻¹·Zᵀ,  Z = K₀⁻¹U,  S = C⁻¹ + UᵀZ (m × m, symmetric; δk_j < 0 where a contact opens)
//!
//! turns every further solve into one solve with the old factor, m gathers and an n × m product. Building it costs a
//! solve with m right-hand sides at once (blocked; with the substructured factor each column is solved only in the
//! plate unit it loads) — against refactorising every unit the changed contacts touch. S is factorised by LU
//! (it is indefinite when contacts open); a singular S (a change that leaves part of the track unheld) is refused
//! and the caller refactorises.

use faer::{Mat, MatRef};

use crate::cholesky::Factor;
use crate::substructure::SubstructuredFactor;

/// A factorised K₀ to solve with.
pub(super) trait Solver {
    /// K₀⁻¹·B.
    fn solve_matrix(&self, b: MatRef<'_, f64>) -> Mat<f64>;
    /// K₀⁻¹·b, where the solver may take loads ≤ `negligible` as zero ([`SubstructuredFactor::solve_skipping`]).
    fn solve_vector(&self, b: &[f64], negligible: f64) -> Vec<f64>;
}

impl Solver for Factor {
    fn solve_matrix(&self, b: MatRef<'_, f64>) -> Mat<f64> {
        self.solve(b)
    }
    fn solve_vector(&self, b: &[f64], _negligible: f64) -> Vec<f64> {
        Factor::solve_vector(self, b)
    }
}

impl Solver for SubstructuredFactor {
    fn solve_matrix(&self, b: MatRef<'_, f64>) -> Mat<f64> {
        self.solve_skipping(b, 0.0)
    }
    fn solve_vector(&self, b: &[f64], negligible: f64) -> Vec<f64> {
        self.solve_vector_skipping(b, negligible)
    }
}

/// A spring change: stiffness change δk [N/m] between degree of freedom `a` and `b` (None: to ground).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct SpringChange {
    pub a: usize,
    pub b: Option<usize>,
    pub change: f64,
}

/// K₀⁻¹ updated by spring changes.
pub(super) struct LowRankUpdate {
    springs: Vec<SpringChange>,
    z: Mat<f64>,
    capacitance: nalgebra::LU<f64, nalgebra::Dyn, nalgebra::Dyn>,
}

impl LowRankUpdate {
    /// The update of `llt` (K₀, n degrees of freedom) by `springs` (zero changes ignored); `None` if S is singular.
    pub fn new(llt: &impl Solver, n: usize, springs: &[SpringChange]) -> Option<Self> {
        let springs: Vec<SpringChange> = springs.iter().copied().filter(|s| s.change != 0.0).collect();
        let m = springs.len();
        let mut u = Mat::<f64>::zeros(n, m);
        for (j, s) in springs.iter().enumerate() {
            u[(s.a, j)] += 1.0;
            if let Some(b) = s.b {
                u[(b, j)] -= 1.0;
            }
        }
        let z = llt.solve_matrix(u.as_ref());
        let project = |z: &Mat<f64>, s: &SpringChange, j: usize| z[(s.a, j)] - s.b.map_or(0.0, |b| z[(b, j)]);
        let capacitance = nalgebra::DMatrix::<f64>::from_fn(m, m, |i, j| {
            project(&z, &springs[i], j) + if i == j { 1.0 / springs[i].change } else { 0.0 }
        });
        // Symmetrise: UᵀK₀⁻¹U is symmetric up to the solve's rounding.
        let capacitance = (&capacitance + capacitance.transpose()) * 0.5;
        let scale = capacitance.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        let lu = capacitance.lu();
        let smallest = (0..m).map(|i| lu.u()[(i, i)].abs()).fold(f64::INFINITY, f64::min);
        if m > 0 && (smallest.is_nan() || smallest <= 1e-12 * scale) {
            return None;
        }
        Some(Self { springs, z, capacitance: lu })
    }

    /// Number of spring changes.
    pub fn rank(&self) -> usize {
        self.springs.len()
    }

    /// K⁻¹·r (`negligible` as [`Solver::solve_vector`] takes it).
    pub fn solve(&self, llt: &impl Solver, r: &[f64], negligible: f64) -> Vec<f64> {
        let mut out = llt.solve_vector(r, negligible);
        let m = self.springs.len();
        if m == 0 {
            return out;
        }
        let projected = nalgebra::DVector::<f64>::from_fn(m, |j, _| {
            let s = &self.springs[j];
            out[s.a] - s.b.map_or(0.0, |b| out[b])
        });
        // S was checked non-singular when built; should its LU still fail, K₀⁻¹r is returned: the caller's
        // fixed-point iteration then runs on the old factor alone, slower but still converging where K₀ is stiffer.
        let Some(w) = self.capacitance.solve(&projected) else { return out };
        for j in 0..m {
            let column = self.z.col(j);
            let wj = w[j];
            for (o, zij) in out.iter_mut().zip(column.iter()) {
                *o -= zij * wj;
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cholesky::{Ordering, SymbolicFactor};
    use faer::sparse::{SparseColMat, Triplet};

    /// A chain of n degrees of freedom: springs k_i between i and i + 1 and to ground at each end, plus `extra`.
    fn chain(n: usize, extra: &[SpringChange]) -> Factor {
        let mut t = Vec::new();
        let mut spring = |a: usize, b: Option<usize>, k: f64| {
            t.push(Triplet::new(a, a, k));
            if let Some(b) = b {
                t.push(Triplet::new(b, b, k));
                t.push(Triplet::new(a.max(b), a.min(b), -k));
            }
        };
        spring(0, None, 5.0);
        spring(n - 1, None, 3.0);
        for i in 0..n - 1 {
            spring(i, Some(i + 1), 10.0 + i as f64);
        }
        for s in extra {
            spring(s.a, s.b, s.change);
        }
        let k = SparseColMat::try_new_from_triplets(n, n, &t).unwrap();
        SymbolicFactor::new(k.symbolic(), &Ordering::MinimumDegree).unwrap().factorise(k.as_ref()).unwrap()
    }

    /// Stiffening and softening springs, to ground and between degrees of freedom: the updated solve equals a solve
    /// with the refactorised matrix to 1e-10 relative; removing the only supports is refused.
    #[test]
    fn woodbury_solve_equals_a_fresh_factorisation() {
        let n = 40;
        let base = chain(n, &[]);
        let changes = [
            SpringChange { a: 7, b: None, change: 1e4 },
            SpringChange { a: 12, b: Some(30), change: 250.0 },
            SpringChange { a: 20, b: Some(21), change: -25.0 }, // softens the 30 N/m link to 5 N/m
            SpringChange { a: 3, b: None, change: 0.0 },        // ignored
        ];
        let update = LowRankUpdate::new(&base, n, &changes).unwrap();
        assert_eq!(update.rank(), 3);
        let fresh = chain(n, &changes);
        let r: Vec<f64> = (0..n).map(|i| ((i * 37 % 11) as f64 - 5.0) * 100.0).collect();
        let a = update.solve(&base, &r, 0.0);
        let b = fresh.solve_vector(&r);
        let scale = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for i in 0..n {
            assert!((a[i] - b[i]).abs() <= 1e-10 * scale, "dof {i}: {} vs {}", a[i], b[i]);
        }
        let unsupported =
            [SpringChange { a: 0, b: None, change: -5.0 }, SpringChange { a: n - 1, b: None, change: -3.0 }];
        assert!(LowRankUpdate::new(&base, n, &unsupported).is_none(), "a free chain is singular");
    }
}
