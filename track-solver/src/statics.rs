//! Implicit static solution with an active set for compression-only supports (the preload's method (b), here for
//! the beam on a tensionless foundation).
//!
//! K·u = f with K the beam stiffness plus the foundation springs of the active (in-contact) nodes, whose surface
//! elevation enters the right-hand side; solved by faer's sparse Cholesky. The sparsity pattern holds every node's
//! foundation diagonal whether active or not, so the symbolic factorisation is computed once and only the numeric one
//! is redone when the active set changes. Active-set rule: a node whose spring would pull (gap w − z_s > 0) leaves, a
//! free node below its surface (gap < 0) enters; the iteration ends when no node changes.

use crate::beam::BeamOnFoundation;
use crate::error::TrackError;
use crate::integrator::Structure;
use faer::Side;
use faer::linalg::solvers::Solve;
use faer::sparse::linalg::solvers::{Llt, SymbolicLlt};
use faer::sparse::{SparseColMat, Triplet};

/// A converged static state.
#[derive(Debug, Clone)]
pub struct StaticSolution {
    /// Displacements (w, θ per node) [m, rad].
    pub displacement: Vec<f64>,
    /// Which nodes rest on the foundation.
    pub in_contact: Vec<bool>,
    /// Active-set iterations taken.
    pub iterations: usize,
}

/// Solve the beam under the nodal loads `loads` (length = the beam's DOFs) on its (tensionless) foundation.
pub fn solve(beam: &BeamOnFoundation, loads: &[f64]) -> Result<StaticSolution, TrackError> {
    let n = beam.dofs();
    if loads.len() != n {
        return Err(TrackError::InvalidParameter {
            name: "load vector length",
            value: loads.len() as f64,
            range: "the beam's DOFs",
        });
    }
    // Beam stiffness by columns of the internal-force operator on a flat, bonded copy (exact: it is linear).
    let mut probe = beam.clone();
    probe.foundation.stiffness = 0.0;
    probe.foundation.tensionless = false;
    probe.foundation.surface.iter_mut().for_each(|z| *z = 0.0);
    let mut beam_entries = std::collections::BTreeMap::new();
    let (mut e, mut f) = (vec![0.0; n], vec![0.0; n]);
    for j in 0..n {
        e[j] = 1.0;
        probe.internal_forces(&e, &mut f);
        e[j] = 0.0;
        for (i, v) in f.iter().enumerate() {
            if *v != 0.0 {
                beam_entries.insert((i, j), *v);
            }
        }
    }
    let spring: Vec<f64> = (0..beam.nodes)
        .map(|i| beam.foundation.stiffness * beam.spacing * if i == 0 || i + 1 == beam.nodes { 0.5 } else { 1.0 })
        .collect();
    let matrix = |active: &[bool]| -> Result<SparseColMat<usize, f64>, TrackError> {
        let mut entries = beam_entries.clone();
        for i in 0..beam.nodes {
            *entries.entry((2 * i, 2 * i)).or_insert(0.0) += if active[i] { spring[i] } else { 0.0 };
        }
        let triplets: Vec<Triplet<usize, usize, f64>> =
            entries.iter().map(|(&(r, c), &v)| Triplet::new(r, c, v)).collect();
        SparseColMat::try_new_from_triplets(n, n, &triplets)
            .map_err(|e| TrackError::Solver { what: "assembling the stiffness matrix", why: format!("{e:?}") })
    };
    let mut active = vec![true; beam.nodes];
    let first = matrix(&active)?;
    let symbolic = SymbolicLlt::try_new(first.symbolic(), Side::Lower)
        .map_err(|e| TrackError::Solver { what: "symbolic Cholesky factorisation", why: format!("{e:?}") })?;
    for iteration in 1..=200 {
        let k = matrix(&active)?;
        let llt = Llt::try_new_with_symbolic(symbolic.clone(), k.as_ref(), Side::Lower).map_err(|e| TrackError::Solver {
            what: "numeric Cholesky factorisation",
            why: format!(
                "{e:?} with {} of {} nodes in contact: the stiffness is not positive definite (part of the beam must rest on the foundation)",
                active.iter().filter(|a| **a).count(),
                beam.nodes
            ),
        })?;
        let rhs = faer::Mat::<f64>::from_fn(n, 1, |i, _| {
            let node = i / 2;
            loads[i] + if i % 2 == 0 && active[node] { spring[node] * beam.foundation.surface[node] } else { 0.0 }
        });
        let u = llt.solve(&rhs);
        let displacement: Vec<f64> = (0..n).map(|i| u[(i, 0)]).collect();
        if !beam.foundation.tensionless {
            return Ok(StaticSolution { displacement, in_contact: active, iterations: iteration });
        }
        let mut changed = false;
        for i in 0..beam.nodes {
            let gap = displacement[2 * i] - beam.foundation.surface[i];
            let should = gap <= 0.0;
            if should != active[i] {
                active[i] = should;
                changed = true;
            }
        }
        if !changed {
            return Ok(StaticSolution { displacement, in_contact: active, iterations: iteration });
        }
    }
    Err(TrackError::Solver {
        what: "active set",
        why: "no convergence in 200 iterations: the contact set keeps changing".into(),
    })
}

/// A sparse symmetric positive definite system K·u = f assembled from triplets, with prescribed-zero degrees of
/// freedom removed; factorised once by faer's sparse Cholesky and solvable for any number of right-hand sides.
pub struct LinearSystem {
    dofs: usize,
    free: Vec<Option<usize>>,
    llt: Llt<usize, f64>,
}

impl LinearSystem {
    /// Assemble `triplets` (row, column, value; duplicates add up) of an n × n stiffness, holding `fixed` at zero.
    pub fn new(dofs: usize, triplets: &[(usize, usize, f64)], fixed: &[usize]) -> Result<Self, TrackError> {
        let mut free = vec![Some(0); dofs];
        for &d in fixed {
            if d < dofs {
                free[d] = None;
            }
        }
        let mut count = 0;
        for slot in free.iter_mut() {
            if slot.is_some() {
                *slot = Some(count);
                count += 1;
            }
        }
        let entries: Vec<Triplet<usize, usize, f64>> = triplets
            .iter()
            .filter_map(|&(r, c, v)| match (free.get(r).copied().flatten(), free.get(c).copied().flatten()) {
                (Some(r), Some(c)) => Some(Triplet::new(r, c, v)),
                _ => None,
            })
            .collect();
        let k = SparseColMat::try_new_from_triplets(count, count, &entries)
            .map_err(|e| TrackError::Solver { what: "assembling the stiffness matrix", why: format!("{e:?}") })?;
        let llt = Llt::try_new_with_symbolic(
            SymbolicLlt::try_new(k.symbolic(), Side::Lower)
                .map_err(|e| TrackError::Solver { what: "symbolic Cholesky factorisation", why: format!("{e:?}") })?,
            k.as_ref(),
            Side::Lower,
        )
        .map_err(|e| TrackError::Solver {
            what: "numeric Cholesky factorisation",
            why: format!(
                "{e:?}: the stiffness is not positive definite (is the structure held against every rigid motion?)"
            ),
        })?;
        Ok(Self { dofs, free, llt })
    }

    /// Solve for the loads `f` (length n); fixed degrees of freedom come back as zero.
    pub fn solve(&self, f: &[f64]) -> Vec<f64> {
        let map: Vec<(usize, usize)> = self.free.iter().enumerate().filter_map(|(i, s)| s.map(|s| (i, s))).collect();
        let rhs = faer::Mat::<f64>::from_fn(map.len(), 1, |r, _| f[map[r].0]);
        let x = self.llt.solve(&rhs);
        let mut u = vec![0.0; self.dofs];
        for &(i, s) in &map {
            u[i] = x[(s, 0)];
        }
        u
    }
}
