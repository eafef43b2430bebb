//! Sparse Cholesky factorisation K = P·L·Lᵀ·Pᵀ by faer, with a fill-reducing order of our choosing.
//!
//! faer's convenience types ([`faer::sparse::linalg::solvers::SymbolicLlt`]) always order by approximate minimum
//! degree; this wrapper takes the order (nested dissection, [`crate::ordering`]) and uses faer's symbolic and
//! numeric supernodal factorisation and its triangular solves unchanged. The symbolic factorisation is shared
//! (`Arc`) by every numeric one of the same pattern.

use std::sync::Arc;

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::perm::Perm;
use faer::sparse::linalg::cholesky::{self, LltRef, SymbolicCholesky, SymmetricOrdering};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{Conj, Mat, MatRef, Side};

use crate::error::TrackError;

/// Which fill-reducing order the symbolic factorisation uses.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Ordering {
    /// faer's approximate minimum degree.
    MinimumDegree,
    /// The given order: `order[k]` is the original index of the k-th pivot.
    Given(Vec<usize>),
}

/// The symbolic factorisation of a pattern (lower triangle).
#[derive(Debug, Clone)]
pub struct SymbolicFactor {
    inner: Arc<SymbolicCholesky<usize>>,
}

/// A numeric factorisation.
#[derive(Debug, Clone)]
pub struct Factor {
    symbolic: Arc<SymbolicCholesky<usize>>,
    values: Vec<f64>,
}

impl SymbolicFactor {
    /// Factorise the lower triangle `pattern` symbolically in `ordering`.
    pub fn new(pattern: SymbolicSparseColMatRef<'_, usize>, ordering: &Ordering) -> Result<Self, TrackError> {
        let n = pattern.nrows();
        let perm = match ordering {
            Ordering::MinimumDegree => None,
            Ordering::Given(order) => {
                if order.len() != n {
                    return Err(TrackError::InvalidParameter {
                        name: "ordering length",
                        value: order.len() as f64,
                        range: "the matrix dimension",
                    });
                }
                let mut inverse = vec![usize::MAX; n];
                for (k, &d) in order.iter().enumerate() {
                    if d >= n || inverse[d] != usize::MAX {
                        return Err(TrackError::InvalidParameter {
                            name: "ordering entry",
                            value: d as f64,
                            range: "each index below the dimension exactly once",
                        });
                    }
                    inverse[d] = k;
                }
                Some(Perm::new_checked(order.clone().into_boxed_slice(), inverse.into_boxed_slice(), n))
            }
        };
        let ord = match &perm {
            Some(p) => SymmetricOrdering::Custom(p.as_ref()),
            None => SymmetricOrdering::Amd,
        };
        let inner = cholesky::factorize_symbolic_cholesky(pattern, Side::Lower, ord, Default::default())
            .map_err(|e| TrackError::Solver { what: "symbolic Cholesky factorisation", why: format!("{e:?}") })?;
        Ok(Self { inner: Arc::new(inner) })
    }

    /// Number of stored values of the factor L.
    pub fn factor_len(&self) -> usize {
        self.inner.len_val()
    }

    /// Factorise `matrix` (the pattern's lower triangle with values) numerically; `Err(why)` if it is not positive
    /// definite.
    pub fn factorise(&self, matrix: SparseColMatRef<'_, usize, f64>) -> Result<Factor, String> {
        self.refactorise(None, matrix)
    }

    /// [`Self::factorise`] into the storage of `old` (a factor of this pattern, which is consumed): a factor of the
    /// paper-class track holds 2.7e8 values, and the first touch of fresh memory cost 16% of a factorisation's
    /// time (kernel page clearing; `perf record` of the `factorisation` example).
    pub fn refactorise(&self, old: Option<Factor>, matrix: SparseColMatRef<'_, usize, f64>) -> Result<Factor, String> {
        self.refactorise_in(old, matrix, faer::get_global_parallelism())
    }

    /// [`Self::refactorise`] with the parallelism `par` (sequential where the caller factorises several in parallel).
    pub fn refactorise_in(
        &self,
        old: Option<Factor>,
        matrix: SparseColMatRef<'_, usize, f64>,
        par: faer::Par,
    ) -> Result<Factor, String> {
        let len = self.inner.len_val();
        let mut values = match old {
            Some(f) if Arc::ptr_eq(&f.symbolic, &self.inner) => f.values,
            _ => {
                let mut v = Vec::new();
                v.try_reserve_exact(len).map_err(|_| format!("out of memory for {len} factor values"))?;
                v.resize(len, 0.0);
                v
            }
        };
        let mut buffer = MemBuffer::try_new(self.inner.factorize_numeric_llt_scratch::<f64>(par, Default::default()))
            .map_err(|_| "out of memory for the factorisation's workspace".to_string())?;
        self.inner
            .factorize_numeric_llt::<f64>(
                &mut values,
                matrix,
                Side::Lower,
                Default::default(),
                par,
                MemStack::new(&mut buffer),
                Default::default(),
            )
            .map_err(|e| format!("{e:?}"))?;
        Ok(Factor { symbolic: self.inner.clone(), values })
    }
}

impl Factor {
    /// A copy of this factor, in the storage of `old` where it is a factor of the same analysis.
    pub fn copy_into(&self, old: Option<Factor>) -> Factor {
        match old {
            Some(mut f) if Arc::ptr_eq(&f.symbolic, &self.symbolic) => {
                f.values.copy_from_slice(&self.values);
                f
            }
            _ => self.clone(),
        }
    }

    /// Solve K·X = B for every column of `b`.
    pub fn solve(&self, b: MatRef<'_, f64>) -> Mat<f64> {
        self.solve_in(b, faer::get_global_parallelism())
    }

    /// [`Self::solve`] with the parallelism `par` (sequential where the caller runs several solves in parallel).
    pub fn solve_in(&self, b: MatRef<'_, f64>, par: faer::Par) -> Mat<f64> {
        let mut x = b.to_owned();
        let mut buffer = MemBuffer::new(self.symbolic.solve_in_place_scratch::<f64>(x.ncols(), par));
        LltRef::new(&self.symbolic, &self.values).solve_in_place_with_conj(
            Conj::No,
            x.as_mut(),
            par,
            MemStack::new(&mut buffer),
        );
        x
    }

    /// Solve K·x = b for one vector.
    pub fn solve_vector(&self, b: &[f64]) -> Vec<f64> {
        let x = self.solve(MatRef::from_column_major_slice(b, b.len(), 1));
        x.col(0).iter().copied().collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use faer::sparse::{SparseColMat, Triplet};

    /// A 3-D grid Laplacian plus a diagonal shift (lower triangle), `nx × ny × nz` nodes.
    fn grid(nx: usize, ny: usize, nz: usize) -> SparseColMat<usize, f64> {
        let id = |i: usize, j: usize, k: usize| (i * ny + j) * nz + k;
        let mut t = Vec::new();
        for i in 0..nx {
            for j in 0..ny {
                for k in 0..nz {
                    let a = id(i, j, k);
                    t.push(Triplet::new(a, a, 6.0 + 0.01 * (a % 7) as f64));
                    for (b, ok) in [(i + 1, j, k), (i, j + 1, k), (i, j, k + 1)]
                        .map(|(p, q, r)| (id(p.min(nx - 1), q.min(ny - 1), r.min(nz - 1)), p < nx && q < ny && r < nz))
                    {
                        if ok && b != a {
                            t.push(Triplet::new(a.max(b), a.min(b), -1.0));
                        }
                    }
                }
            }
        }
        SparseColMat::try_new_from_triplets(nx * ny * nz, nx * ny * nz, &t).unwrap()
    }

    /// The same matrix factorised in faer's order and in nested dissection solves to the same vector (1e-12
    /// relative) and to a residual ≤ 1e-12 of the load.
    #[test]
    fn every_order_solves_the_same_system() {
        let k = grid(12, 9, 4);
        let n = k.nrows();
        let order =
            crate::ordering::nested_dissection(n, (0..n).flat_map(|c| k.row_idx_of_col(c).map(move |r| (r, c))), |d| d)
                .unwrap();
        let b: Vec<f64> = (0..n).map(|i| ((i * 31 % 17) as f64 - 8.0) * 0.5).collect();
        let amd = SymbolicFactor::new(k.symbolic(), &Ordering::MinimumDegree)
            .unwrap()
            .factorise(k.as_ref())
            .unwrap()
            .solve_vector(&b);
        let nd_symbolic = SymbolicFactor::new(k.symbolic(), &Ordering::Given(order)).unwrap();
        let nd = nd_symbolic.factorise(k.as_ref()).unwrap().solve_vector(&b);
        let scale = amd.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for i in 0..n {
            assert!((amd[i] - nd[i]).abs() <= 1e-12 * scale, "row {i}: {} vs {}", amd[i], nd[i]);
        }
        // Residual K·x − b with K symmetric from its lower triangle.
        let mut r: Vec<f64> = b.iter().map(|v| -v).collect();
        for c in 0..n {
            for (row, v) in k.row_idx_of_col(c).zip(k.val_of_col(c)) {
                r[row] += v * nd[c];
                if row != c {
                    r[c] += v * nd[row];
                }
            }
        }
        let worst = r.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(worst <= 1e-12 * 4.0, "residual {worst}");
    }

    /// An order that is not a permutation of the rows, or has the wrong length, is refused with its entry named.
    #[test]
    fn a_bad_order_is_refused() {
        let k = grid(3, 3, 2);
        let n = k.nrows();
        let mut order: Vec<usize> = (0..n).collect();
        order[5] = 4;
        let e = SymbolicFactor::new(k.symbolic(), &Ordering::Given(order)).unwrap_err();
        assert!(e.to_string().contains("ordering entry = 4"), "{e}");
        let e = SymbolicFactor::new(k.symbolic(), &Ordering::Given(vec![0, 1])).unwrap_err();
        assert!(e.to_string().contains("ordering length = 2"), "{e}");
    }
}
