//! Substructured sparse Cholesky solve: a stiffness whose parts couple only through a small interface.
//!
//! With the degrees of freedom split into parts P₁ … P_m and an interface Γ, and no stiffness entry between two
//! different parts, K·u = f reads K_jj·u_j + K_jΓ·u_Γ = f_j (each j) and Σ_j K_Γj·u_j + K_ΓΓ·u_Γ = f_Γ. Eliminating
//! the parts leaves the interface's Schur complement (Saad, *Iterative Methods for Sparse Linear Systems*, 2nd ed.,
//! SIAM 2003, §14.2):
//!
//! S = K_ΓΓ − Σ_j K_Γj·Z_j,  Z_j = K_jj⁻¹·K_jΓ,   S·u_Γ = f_Γ − Σ_j K_Γj·K_jj⁻¹·f_j,   u_j = K_jj⁻¹·f_j − Z_j·u_Γ.
//!
//! Each K_jj has its own sparse Cholesky factor ([`crate::cholesky`], nested-dissection order of the part's node
//! graph); S is small and factorised dense. Two things make this worth its bookkeeping where one global factor
//! would do the same arithmetic:
//! - a refactorisation refactorises only the parts whose values changed (and their Z_j), the others keep theirs;
//! - parts alike — the same local pattern, node numbering and coupling structure, as the repeated plate units of a
//!   track — are ordered and analysed once, and where their values are also equal (to rounding, `ALIKE`) factorised
//!   once: on the paper-class track 3 analyses for 11 units, and 3 factorisations instead of 11 with every contact
//!   closed (`cargo run --release -p track-solver --example factorisation`);
//! - a solve skips the factor of every part whose load is negligible (there u_j = −Z_j·u_Γ, a dense product).
//!
//! On the slab track the parts are the plate units, which couple only through the rails ([`crate::track::statics`]);
//! a frost heave changes contacts in two or three of them.

use std::sync::Arc;

use faer::sparse::{Argsort, Pair, SparseColMat, SymbolicSparseColMat};
use faer::{Mat, MatRef, Par};
use rayon::prelude::*;

use crate::cholesky::{Factor, Ordering, SymbolicFactor};
use crate::error::TrackError;

/// The symbolic analysis of a partitioned pattern.
#[derive(Clone)]
pub struct SubstructuredPattern {
    inner: Arc<Pattern>,
}

struct Pattern {
    n: usize,
    parts: Vec<PartPattern>,
    /// Global degree of freedom of each interface unknown.
    interface: Vec<usize>,
    /// Interface–interface entries: (row, column) in interface numbering, input entry.
    interface_entries: Vec<(usize, usize, usize)>,
    /// Distinct analyses (orderings and symbolic factorisations) among the parts.
    analyses: usize,
}

/// A part's coupling: the interface unknowns it touches (sorted) and its entries (local row, index into them, input
/// entry).
type PartCoupling = (Vec<usize>, Vec<(usize, usize, usize)>);

struct PartPattern {
    /// Global degrees of freedom, increasing.
    dofs: Vec<usize>,
    symbolic: SymbolicSparseColMat<usize>,
    argsort: Argsort<usize>,
    llt: SymbolicFactor,
    /// Input entry of each of the part's entries, in the order the pattern was built from.
    entries: Vec<usize>,
    /// Interface unknowns coupled to the part.
    coupled: Vec<usize>,
    /// Coupling entries: (local row, index into `coupled`, input entry).
    coupling: Vec<(usize, usize, usize)>,
    /// The first part with this part's analysis and coupling structure (itself if none before it): parts of one
    /// class with equal values have equal factors, Z_j and contributions.
    class: usize,
}

/// A numeric factorisation of a [`SubstructuredPattern`].
#[derive(Clone)]
pub struct SubstructuredFactor {
    pattern: Arc<Pattern>,
    parts: Vec<PartFactor>,
    schur: nalgebra::Cholesky<f64, nalgebra::Dyn>,
    refactorised: usize,
    /// Of those, the parts factorised (the others copied an equal part's factor).
    factorised: usize,
    /// Part solves done with this factorisation (one per part and call that had a load on it).
    part_solves: Arc<std::sync::atomic::AtomicUsize>,
}

#[derive(Clone)]
struct PartFactor {
    /// The part's values and coupling values it was factorised with (to recognise an unchanged part).
    values: Vec<f64>,
    coupling_values: Vec<f64>,
    factor: Factor,
    /// Z_j = K_jj⁻¹·K_jΓ (part rows × coupled unknowns).
    z: Mat<f64>,
    /// K_Γj·Z_j (coupled × coupled).
    contribution: nalgebra::DMatrix<f64>,
}

/// A part's values, its coupling values and its factor from before (to refactorise in its storage).
type PartInput = (Vec<f64>, Vec<f64>, Option<PartFactor>);

/// Largest relative difference, entry by entry, between the values of two parts of the same pattern that share
/// one factorisation ([`SubstructuredPattern::factorise`]): rounding level, below the factorisation's own error.
const ALIKE: f64 = 1e-12;

impl SubstructuredPattern {
    /// Analyse the `n` × `n` symmetric pattern given by its lower-triangle `entries` (row ≥ column; repeats are
    /// summed), with `part_of[d]` the part of degree of freedom `d` (parts numbered from 0 up; `None`: interface)
    /// and `node_of(d)` its node (as [`crate::ordering::nested_dissection`] takes it). Each part is ordered by nested
    /// dissection (`nested_dissection`) or faer's minimum degree. An entry between two different parts is refused.
    pub fn new(
        n: usize,
        entries: &[Pair<usize, usize>],
        part_of: &[Option<usize>],
        node_of: impl Fn(usize) -> usize + Sync,
        nested_dissection: bool,
    ) -> Result<Self, TrackError> {
        if part_of.len() != n {
            return Err(TrackError::InvalidParameter {
                name: "partition length",
                value: part_of.len() as f64,
                range: "the matrix dimension",
            });
        }
        let parts = part_of.iter().flatten().max().map_or(0, |m| m + 1);
        let mut dofs: Vec<Vec<usize>> = vec![Vec::new(); parts];
        let mut interface = Vec::new();
        let mut local = vec![0usize; n];
        for (d, p) in part_of.iter().enumerate() {
            match p {
                Some(p) => {
                    local[d] = dofs[*p].len();
                    dofs[*p].push(d);
                }
                None => {
                    local[d] = interface.len();
                    interface.push(d);
                }
            }
        }
        if let Some(empty) = dofs.iter().position(|d| d.is_empty()) {
            return Err(TrackError::InvalidParameter {
                name: "empty part of the partition",
                value: empty as f64,
                range: "parts numbered 0.. without gaps",
            });
        }
        let mut part_entries: Vec<Vec<(usize, usize, usize)>> = vec![Vec::new(); parts];
        let mut coupling: Vec<Vec<(usize, usize, usize)>> = vec![Vec::new(); parts];
        let mut interface_entries = Vec::new();
        for (e, p) in entries.iter().enumerate() {
            let (r, c) = (p.row, p.col);
            if r >= n || c > r {
                return Err(TrackError::InvalidParameter {
                    name: "pattern entry row",
                    value: r as f64,
                    range: "below the dimension and not above its column (lower triangle)",
                });
            }
            match (part_of[r], part_of[c]) {
                (Some(a), Some(b)) if a == b => part_entries[a].push((local[r], local[c], e)),
                (Some(a), Some(b)) => {
                    return Err(TrackError::Solver {
                        what: "substructuring the stiffness",
                        why: format!(
                            "entry ({r}, {c}) couples part {a} with part {b}; parts may couple only through the interface"
                        ),
                    });
                }
                (Some(a), None) => coupling[a].push((local[r], local[c], e)),
                (None, Some(b)) => coupling[b].push((local[c], local[r], e)),
                (None, None) => interface_entries.push((local[r], local[c], e)),
            }
        }
        // Each part's local pattern and node numbering; parts with the same pattern and numbering (the repeated
        // plate units of a track) share one ordering and symbolic factorisation.
        struct Local {
            dofs: Vec<usize>,
            indices: Vec<Pair<usize, usize>>,
            symbolic: SymbolicSparseColMat<usize>,
            argsort: Argsort<usize>,
            nodes: Vec<usize>,
        }
        let locals: Vec<Local> = dofs
            .into_par_iter()
            .zip(&part_entries)
            .map(|(dofs, part_entries)| {
                let m = dofs.len();
                let indices: Vec<Pair<usize, usize>> =
                    part_entries.iter().map(|&(r, c, _)| Pair { row: r, col: c }).collect();
                let (symbolic, argsort) = SymbolicSparseColMat::try_new_from_indices(m, m, &indices)
                    .map_err(|e| TrackError::Solver { what: "assembling a part's pattern", why: format!("{e:?}") })?;
                // The part's nodes renumbered from 0 up in the order of its (increasing) degrees of freedom.
                let mut nodes: Vec<usize> = Vec::with_capacity(m);
                let mut last: Option<(usize, usize)> = None;
                for &d in &dofs {
                    let id = match last {
                        Some((global, local)) if global == node_of(d) => local,
                        Some((_, local)) => local + 1,
                        None => 0,
                    };
                    last = Some((node_of(d), id));
                    nodes.push(id);
                }
                Ok(Local { dofs, indices, symbolic, argsort, nodes })
            })
            .collect::<Result<_, TrackError>>()?;
        let same = |a: &Local, b: &Local| {
            a.dofs.len() == b.dofs.len()
                && a.symbolic.col_ptr() == b.symbolic.col_ptr()
                && a.symbolic.row_idx() == b.symbolic.row_idx()
                && a.nodes == b.nodes
        };
        // Each part's coupling: the interface unknowns it touches (sorted) and its entries as (local row, index
        // into them, input entry).
        let couplings: Vec<PartCoupling> = coupling
            .into_iter()
            .map(|coupling| {
                let mut coupled: Vec<usize> = coupling.iter().map(|&(_, i, _)| i).collect();
                coupled.sort_unstable();
                coupled.dedup();
                let coupling = coupling
                    .iter()
                    .map(|&(r, i, e)| (r, coupled.binary_search(&i).expect("collected above"), e))
                    .collect();
                (coupled, coupling)
            })
            .collect();
        // One pass classifies the parts: the analysis is shared by parts of the same pattern and numbering (its
        // first such part analyses it), the class also needs the same coupling structure.
        let structure = |(coupled, coupling): &PartCoupling| {
            (coupled.len(), coupling.iter().map(|&(r, i, _)| (r, i)).collect::<Vec<_>>())
        };
        let structures: Vec<_> = couplings.iter().map(structure).collect();
        let mut first_alike = Vec::with_capacity(locals.len());
        let mut class = Vec::with_capacity(locals.len());
        for j in 0..locals.len() {
            let analysis = (0..j).find(|&i| first_alike[i] == i && same(&locals[i], &locals[j])).unwrap_or(j);
            first_alike.push(analysis);
            class.push((0..j).find(|&i| first_alike[i] == analysis && structures[i] == structures[j]).unwrap_or(j));
        }
        let distinct: Vec<usize> = (0..locals.len()).filter(|&j| first_alike[j] == j).collect();
        let analysed: Vec<SymbolicFactor> = distinct
            .par_iter()
            .map(|&j| {
                let local = &locals[j];
                let ordering = if nested_dissection {
                    let m = local.dofs.len();
                    Ordering::Given(crate::ordering::nested_dissection(
                        m,
                        local.indices.iter().map(|p| (p.row, p.col)),
                        |k| local.nodes[k],
                    )?)
                } else {
                    Ordering::MinimumDegree
                };
                SymbolicFactor::new(local.symbolic.as_ref(), &ordering)
            })
            .collect::<Result<_, TrackError>>()?;
        let parts: Vec<PartPattern> = locals
            .into_iter()
            .zip(part_entries)
            .zip(couplings)
            .enumerate()
            .map(|(j, ((local, part_entries), (coupled, coupling)))| {
                let llt = analysed
                    [distinct.binary_search(&first_alike[j]).expect("every part's representative is analysed")]
                .clone();
                let Local { dofs, symbolic, argsort, .. } = local;
                PartPattern {
                    dofs,
                    symbolic,
                    argsort,
                    llt,
                    entries: part_entries.iter().map(|&(_, _, e)| e).collect(),
                    coupled,
                    coupling,
                    class: class[j],
                }
            })
            .collect();
        Ok(Self { inner: Arc::new(Pattern { n, parts, interface, interface_entries, analyses: distinct.len() }) })
    }

    /// Number of parts.
    pub fn parts(&self) -> usize {
        self.inner.parts.len()
    }

    /// Number of distinct part patterns, each ordered and factorised symbolically once (parts alike share them).
    pub fn distinct_parts(&self) -> usize {
        self.inner.analyses
    }

    /// Number of interface unknowns.
    pub fn interface_len(&self) -> usize {
        self.inner.interface.len()
    }

    /// Stored values of all factors: the parts' sparse ones and the interface's dense one.
    pub fn factor_len(&self) -> usize {
        self.inner.parts.iter().map(|p| p.llt.factor_len()).sum::<usize>() + self.inner.interface.len().pow(2)
    }

    /// Factorise the matrix with `values` (one per input entry), reusing `old` (a factorisation of this pattern,
    /// consumed): a part whose values and coupling are unchanged keeps its factor, a changed one is refactorised
    /// in its storage. `Err(why)` names the part or the interface that is not positive definite.
    pub fn factorise(&self, values: &[f64], old: Option<SubstructuredFactor>) -> Result<SubstructuredFactor, String> {
        let p = &self.inner;
        let mut old_parts: Vec<Option<PartFactor>> = match old {
            Some(o) if Arc::ptr_eq(&o.pattern, &self.inner) => o.parts.into_iter().map(Some).collect(),
            _ => vec![None; p.parts.len()],
        };
        // Each part's values; the changed parts are refactorised in parallel, each sequentially (faer's own
        // parallelism made one plate unit's factorisation slower: 2.10 s against 1.86 s, `factorisation` example).
        let inputs: Vec<PartInput> = p
            .parts
            .iter()
            .zip(old_parts.iter_mut())
            .map(|(part, old)| {
                (
                    part.entries.iter().map(|&e| values[e]).collect(),
                    part.coupling.iter().map(|&(_, _, e)| values[e]).collect(),
                    old.take(),
                )
            })
            .collect();
        let unchanged = |(own, coupling, old): &PartInput| {
            old.as_ref().is_some_and(|o| o.values == *own && o.coupling_values == *coupling)
        };
        let (kept, changed): (Vec<_>, Vec<_>) = inputs.into_iter().enumerate().partition(|(_, i)| unchanged(i));
        let refactorised = changed.len();
        // A changed part equal to an earlier changed one — the same class (analysis and coupling structure), and
        // values and coupling equal to
        // `ALIKE` relative, entry by entry, as the repeated plate units are under the same contact status (they differ
        // by the rounding of their translated coordinates: ≈ 3e-13 on the paper-class track) — copies its factor
        // instead of factorising again.
        let close = |a: &[f64], b: &[f64]| {
            a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= ALIKE * x.abs().max(y.abs()))
        };
        let alike = |a: &(usize, PartInput), b: &(usize, PartInput)| {
            p.parts[a.0].class == p.parts[b.0].class && close(&a.1.0, &b.1.0) && close(&a.1.1, &b.1.1)
        };
        // Each copy's source: the first alike changed part (by part index).
        let copy_of: Vec<Option<usize>> = (0..changed.len())
            .map(|k| (0..k).find(|&i| alike(&changed[i], &changed[k])).map(|i| changed[i].0))
            .collect();
        let (originals, copies): (Vec<_>, Vec<_>) = changed.into_iter().zip(copy_of).partition(|(_, of)| of.is_none());
        let factorised = originals.len();
        let fresh: Vec<(usize, PartFactor)> = originals
            .into_par_iter()
            .map(|((j, (own, coupling_values, old)), _)| {
                let part = &p.parts[j];
                let k = SparseColMat::new_from_argsort(part.symbolic.clone(), &part.argsort, &own)
                    .map_err(|e| format!("part {j}: {e:?}"))?;
                let factor = part
                    .llt
                    .refactorise_in(old.map(|o| o.factor), k.as_ref(), Par::Seq)
                    .map_err(|e| format!("part {j} of {}: {e}", p.parts.len()))?;
                let mut b = Mat::<f64>::zeros(part.dofs.len(), part.coupled.len());
                for (&(r, i, _), v) in part.coupling.iter().zip(&coupling_values) {
                    b[(r, i)] += v;
                }
                let z = factor.solve_in(b.as_ref(), Par::Seq);
                let c = part.coupled.len();
                let mut contribution = nalgebra::DMatrix::<f64>::zeros(c, c);
                for (&(r, i, _), v) in part.coupling.iter().zip(&coupling_values) {
                    for k in 0..c {
                        contribution[(i, k)] += v * z[(r, k)];
                    }
                }
                Ok((j, PartFactor { values: own, coupling_values, factor, z, contribution }))
            })
            .collect::<Result<_, String>>()?;
        // The copies, each into its own old storage where it has one (`fresh` is in increasing part order).
        let copied: Vec<(usize, PartFactor)> = copies
            .into_par_iter()
            .map(|((j, (own, coupling_values, old)), of)| {
                let source_part = of.expect("partitioned as a copy");
                let source = &fresh
                    [fresh.binary_search_by_key(&source_part, |(i, _)| *i).expect("a copy's original is factorised")]
                .1;
                let factor = source.factor.copy_into(old.map(|o| o.factor));
                (
                    j,
                    PartFactor {
                        values: own,
                        coupling_values,
                        factor,
                        z: source.z.clone(),
                        contribution: source.contribution.clone(),
                    },
                )
            })
            .collect();
        let fresh: Vec<(usize, PartFactor)> = fresh.into_iter().chain(copied).collect();
        let mut slots: Vec<Option<PartFactor>> = (0..p.parts.len()).map(|_| None).collect();
        for (j, (_, _, old)) in kept {
            slots[j] = old;
        }
        for (j, f) in fresh {
            slots[j] = Some(f);
        }
        let parts: Vec<PartFactor> = slots.into_iter().map(|f| f.expect("every part kept or refactorised")).collect();
        let m = p.interface.len();
        let mut s = nalgebra::DMatrix::<f64>::zeros(m, m);
        for &(r, c, e) in &p.interface_entries {
            s[(r, c)] += values[e];
            if r != c {
                s[(c, r)] += values[e];
            }
        }
        for (part, f) in p.parts.iter().zip(&parts) {
            for (a, &ia) in part.coupled.iter().enumerate() {
                for (b, &ib) in part.coupled.iter().enumerate() {
                    s[(ia, ib)] -= 0.5 * (f.contribution[(a, b)] + f.contribution[(b, a)]);
                }
            }
        }
        let schur = nalgebra::Cholesky::new(s)
            .ok_or_else(|| format!("the interface's Schur complement ({m} unknowns) is not positive definite"))?;
        Ok(SubstructuredFactor {
            pattern: self.inner.clone(),
            parts,
            schur,
            refactorised,
            factorised,
            part_solves: Default::default(),
        })
    }
}

impl SubstructuredFactor {
    /// Parts refactorised by the factorisation that made this one (the others kept their factors).
    pub fn refactorised(&self) -> usize {
        self.refactorised
    }

    /// Parts numerically factorised by the factorisation that made this one: the refactorised ones less those that
    /// copied the factor of an equal part.
    pub fn factorised(&self) -> usize {
        self.factorised
    }

    /// Part solves done with this factorisation so far (a diagnostic of the skipping).
    pub fn part_solves(&self) -> usize {
        self.part_solves.load(std::sync::atomic::Ordering::Relaxed)
    }

    /// Solve K·X = B for every column of `b`, taking a part's block of `b` as zero where its largest magnitude is
    /// ≤ `negligible` (0: exactly zero blocks only, which makes the skip exact).
    pub fn solve_skipping(&self, b: MatRef<'_, f64>, negligible: f64) -> Mat<f64> {
        let p = &*self.pattern;
        let k = b.ncols();
        // y_j = K_jj⁻¹·b_j on the parts with a load, in parallel (each solve sequential), for the columns loading
        // the part only (a low-rank update's columns load one part each).
        let y: Vec<Option<Mat<f64>>> = p
            .parts
            .par_iter()
            .zip(&self.parts)
            .map(|(part, f)| {
                let loaded: Vec<usize> =
                    (0..k).filter(|&c| part.dofs.iter().any(|&d| b[(d, c)].abs() > negligible)).collect();
                if loaded.is_empty() {
                    return None;
                }
                self.part_solves.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                let bj = Mat::<f64>::from_fn(part.dofs.len(), loaded.len(), |r, c| b[(part.dofs[r], loaded[c])]);
                let solved = f.factor.solve_in(bj.as_ref(), Par::Seq);
                if loaded.len() == k {
                    return Some(solved);
                }
                let mut yj = Mat::<f64>::zeros(part.dofs.len(), k);
                for (c, &col) in loaded.iter().enumerate() {
                    yj.col_mut(col).copy_from(solved.col(c));
                }
                Some(yj)
            })
            .collect();
        // Interface: S·u_Γ = b_Γ − Σ_j K_Γj·y_j.
        let m = p.interface.len();
        let mut g = nalgebra::DMatrix::<f64>::from_fn(m, k, |i, c| b[(p.interface[i], c)]);
        for ((part, f), y) in p.parts.iter().zip(&self.parts).zip(&y) {
            if let Some(y) = y {
                for (&(r, i, _), v) in part.coupling.iter().zip(&f.coupling_values) {
                    for c in 0..k {
                        g[(part.coupled[i], c)] -= v * y[(r, c)];
                    }
                }
            }
        }
        let ug = self.schur.solve(&g);
        let mut x = Mat::<f64>::zeros(p.n, k);
        for (i, &d) in p.interface.iter().enumerate() {
            for c in 0..k {
                x[(d, c)] = ug[(i, c)];
            }
        }
        // u_j = y_j − Z_j·u_Γ(coupled), in parallel.
        let blocks: Vec<Mat<f64>> = p
            .parts
            .par_iter()
            .zip(&self.parts)
            .zip(y)
            .map(|((part, f), y)| {
                let uc = Mat::<f64>::from_fn(part.coupled.len(), k, |i, c| ug[(part.coupled[i], c)]);
                let mut out = y.unwrap_or_else(|| Mat::zeros(part.dofs.len(), k));
                faer::linalg::matmul::matmul(out.as_mut(), faer::Accum::Add, f.z.as_ref(), uc.as_ref(), -1.0, Par::Seq);
                out
            })
            .collect();
        for (part, block) in p.parts.iter().zip(&blocks) {
            for (r, &d) in part.dofs.iter().enumerate() {
                for c in 0..k {
                    x[(d, c)] = block[(r, c)];
                }
            }
        }
        x
    }

    /// Solve K·x = b for one vector (exactly: only zero blocks are skipped).
    pub fn solve_vector(&self, b: &[f64]) -> Vec<f64> {
        self.solve_vector_skipping(b, 0.0)
    }

    /// Solve K·x = b for one vector, skipping parts as [`Self::solve_skipping`] does.
    pub fn solve_vector_skipping(&self, b: &[f64], negligible: f64) -> Vec<f64> {
        let x = self.solve_skipping(MatRef::from_column_major_slice(b, b.len(), 1), negligible);
        x.col(0).iter().copied().collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Dimension, lower-triangle entries, their values, and the partition.
    type Partitioned = (usize, Vec<Pair<usize, usize>>, Vec<f64>, Vec<Option<usize>>);

    /// Columns `cols` × `ny` of springs: to ground (`ground(i, j)` at node (i, j) = i·ny + j), along the track
    /// (3 + j mod 3 between columns i and i + 1) and across (`across(i)` between rows j and j + 1); column i's
    /// nodes belong to part `part_of_column(i)`.
    fn spring_columns(
        cols: usize,
        ny: usize,
        ground: impl Fn(usize, usize) -> f64,
        across: impl Fn(usize) -> f64,
        part_of_column: impl Fn(usize) -> Option<usize>,
    ) -> Partitioned {
        let n = cols * ny;
        let id = |i: usize, j: usize| i * ny + j;
        let (mut e, mut v) = (Vec::new(), Vec::new());
        let mut spring = |a: usize, b: Option<usize>, k: f64| {
            e.push(Pair { row: a, col: a });
            v.push(k);
            if let Some(b) = b {
                e.push(Pair { row: b, col: b });
                v.push(k);
                e.push(Pair { row: a.max(b), col: a.min(b) });
                v.push(-k);
            }
        };
        for i in 0..cols {
            for j in 0..ny {
                spring(id(i, j), None, ground(i, j));
                if i + 1 < cols {
                    spring(id(i, j), Some(id(i + 1, j)), 3.0 + (j % 3) as f64);
                }
                if j + 1 < ny {
                    spring(id(i, j), Some(id(i, j + 1)), across(i));
                }
            }
        }
        (n, e, v, (0..n).map(|d| part_of_column(d / ny)).collect())
    }

    /// Two 2-D grids of springs (parts) joined through a column of interface unknowns, plus springs to ground:
    /// columns 0..nx (part 0), column nx (interface), columns nx+1..=2nx (part 1).
    fn two_grids(nx: usize, ny: usize) -> Partitioned {
        let part = |i: usize| match i {
            i if i < nx => Some(0),
            i if i == nx => None,
            _ => Some(1),
        };
        spring_columns(2 * nx + 1, ny, |i, j| 0.1 + 0.01 * ((i * 7 + j) % 5) as f64, |i| 2.0 + (i % 4) as f64, part)
    }

    fn global_solve(n: usize, e: &[Pair<usize, usize>], v: &[f64], b: &[f64]) -> Vec<f64> {
        let (symbolic, argsort) = SymbolicSparseColMat::try_new_from_indices(n, n, e).unwrap();
        let k = SparseColMat::new_from_argsort(symbolic, &argsort, v).unwrap();
        SymbolicFactor::new(k.symbolic(), &Ordering::MinimumDegree)
            .unwrap()
            .factorise(k.as_ref())
            .unwrap()
            .solve_vector(b)
    }

    fn assert_close(a: &[f64], b: &[f64], tolerance: f64) {
        let scale = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for i in 0..b.len() {
            assert!((a[i] - b[i]).abs() <= tolerance * scale, "dof {i}: {} vs {}", a[i], b[i]);
        }
    }

    /// The substructured solve equals one global factorisation's to 1e-12 (both orders); after a change of values
    /// in part 1 only that part is refactorised and the solve still equals a fresh global one; a load on part 0 alone
    /// is solved exactly with part 1's factor skipped (its block is zero).
    #[test]
    fn substructured_solve_equals_the_global_one() {
        let (n, e, mut v, part) = two_grids(9, 7);
        let b: Vec<f64> = (0..n).map(|i| ((i * 31 % 17) as f64 - 8.0) * 0.5).collect();
        for nd in [true, false] {
            let pattern = SubstructuredPattern::new(n, &e, &part, |d| d, nd).unwrap();
            assert_eq!((pattern.parts(), pattern.interface_len()), (2, 7));
            let f = pattern.factorise(&v, None).unwrap();
            assert_eq!(f.refactorised(), 2);
            assert_close(&f.solve_vector_skipping(&b, 0.0), &global_solve(n, &e, &v, &b), 1e-12);
        }
        let pattern = SubstructuredPattern::new(n, &e, &part, |d| d, true).unwrap();
        let f = pattern.factorise(&v, None).unwrap();
        // Stiffen the ground springs of part 1 (entries of its diagonal).
        for (k, p) in e.iter().enumerate() {
            if p.row == p.col && part[p.row] == Some(1) {
                v[k] *= 3.0;
            }
        }
        let f = pattern.factorise(&v, Some(f)).unwrap();
        assert_eq!(f.refactorised(), 1);
        assert_close(&f.solve_vector_skipping(&b, 0.0), &global_solve(n, &e, &v, &b), 1e-12);
        let left: Vec<f64> = (0..n).map(|d| if part[d] == Some(0) { b[d] } else { 0.0 }).collect();
        assert_close(&f.solve_vector_skipping(&left, 0.0), &global_solve(n, &e, &v, &left), 1e-12);
        // Several columns at once, one loading part 0 only, one everything.
        let both = Mat::<f64>::from_fn(n, 2, |r, c| if c == 0 { left[r] } else { b[r] });
        let x = f.solve_skipping(both.as_ref(), 0.0);
        for (c, rhs) in [&left, &b].into_iter().enumerate() {
            let column: Vec<f64> = x.col(c).iter().copied().collect();
            assert_close(&column, &global_solve(n, &e, &v, rhs), 1e-12);
        }
    }

    /// Columns of springs, `ny` nodes each, all columns alike: interface columns at `interfaces` (column numbers),
    /// the columns between two of them (`nx` at least) form a part.
    fn alike_columns(nx: usize, ny: usize, interfaces: &[usize]) -> Partitioned {
        let cols = interfaces.iter().max().map_or(0, |m| m + 1).max(nx + 1);
        let part = |i: usize| {
            let before = interfaces.iter().filter(|&&c| c < i).count();
            (!interfaces.contains(&i)).then(|| before.saturating_sub(usize::from(interfaces[0] == 0)))
        };
        spring_columns(cols, ny, |_, j| 0.1 + 0.01 * j as f64, |_| 2.0, part)
    }

    /// Two parts alike (same pattern, coupling structure and values) are factorised once and share the factor; the
    /// solve equals a global factorisation's. Rounding-level differences (1e-14 relative) still share; a change in
    /// one part refactorises it alone; parts coupled differently (one at both sides, one at one side) are never
    /// shared.
    #[test]
    fn parts_alike_share_one_factorisation() {
        let (n, e, mut v, part) = alike_columns(4, 5, &[0, 5, 10]);
        let pattern = SubstructuredPattern::new(n, &e, &part, |d| d, true).unwrap();
        assert_eq!((pattern.parts(), pattern.distinct_parts(), pattern.interface_len()), (2, 1, 15));
        assert_eq!(pattern.inner.parts.iter().map(|q| q.class).collect::<Vec<_>>(), [0, 0]);
        let b: Vec<f64> = (0..n).map(|i| ((i * 31 % 17) as f64 - 8.0) * 0.5).collect();
        let f = pattern.factorise(&v, None).unwrap();
        assert_eq!((f.refactorised(), f.factorised()), (2, 1));
        assert_close(&f.solve_vector(&b), &global_solve(n, &e, &v, &b), 1e-12);
        for (k, p) in e.iter().enumerate() {
            if part[p.row] == Some(1) && part[p.col] == Some(1) {
                v[k] *= 1.0 + 1e-14;
            }
        }
        let f = pattern.factorise(&v, None).unwrap();
        assert_eq!(f.factorised(), 1, "rounding-level differences share");
        assert_close(&f.solve_vector(&b), &global_solve(n, &e, &v, &b), 1e-12);
        for (k, p) in e.iter().enumerate() {
            if p.row == p.col && part[p.row] == Some(1) {
                v[k] *= 1.5;
            }
        }
        let f = pattern.factorise(&v, Some(f)).unwrap();
        assert_eq!((f.refactorised(), f.factorised()), (1, 1));
        assert_close(&f.solve_vector(&b), &global_solve(n, &e, &v, &b), 1e-12);
        let (n, e, v, part) = alike_columns(4, 5, &[4, 9]);
        let pattern = SubstructuredPattern::new(n, &e, &part, |d| d, true).unwrap();
        assert_eq!((pattern.parts(), pattern.distinct_parts(), pattern.interface_len()), (2, 1, 10));
        assert_eq!(
            pattern.inner.parts.iter().map(|q| q.class).collect::<Vec<_>>(),
            [0, 1],
            "same analysis, other coupling"
        );
        let f = pattern.factorise(&v, None).unwrap();
        assert_eq!(f.factorised(), 2, "one part coupled at both sides, the other at one");
        let b: Vec<f64> = (0..n).map(|i| ((i * 31 % 17) as f64 - 8.0) * 0.5).collect();
        assert_close(&f.solve_vector(&b), &global_solve(n, &e, &v, &b), 1e-12);
    }

    /// An entry between two parts, and a partition of the wrong length, are refused with the reason.
    #[test]
    fn parts_coupled_directly_are_refused() {
        let (n, mut e, _, part) = two_grids(3, 2);
        e.push(Pair { row: n - 1, col: 0 });
        let err = SubstructuredPattern::new(n, &e, &part, |d| d, false).err().unwrap().to_string();
        assert!(err.contains(&format!("entry ({}, 0) couples part 1 with part 0", n - 1)), "{err}");
        let err = SubstructuredPattern::new(n, &e, &part[1..], |d| d, false).err().unwrap().to_string();
        assert!(err.contains("partition length"), "{err}");
    }
}
