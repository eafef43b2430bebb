//! The implicit static solution of the slab track: the preload's method (b).
//!
//! Equilibrium r(u) = f − F(u) = 0 with F the same force laws the explicit solver uses (concrete, rails, fasteners,
//! cushions, compression-only penalty contacts, Coulomb friction by return mapping from the previous equilibrium).
//! Solved by the initial-stiffness (modified Newton) method: u ← u + K⁻¹·r(u) with K the linear stiffness plus, for
//! every closed contact, its normal penalty spring and its stick spring (open contacts keep 1e-6 of both so K stays
//! definite). K is at least as stiff as the tangent wherever friction slips, so the iteration contracts; it is
//! refactored only when a contact opens or closes — checked after every solve from the second of a pass on, so
//! the friction is converged only under the final status (primal–dual active-set style). Converged when no
//! contact changed in the last iteration and the largest out-of-balance force is ≤ `tolerance` × the largest load. Because the residual uses the explicit solver's
//! own force laws, the two preload methods differ only by how far each is converged and by the load path (the
//! heave is applied in `increments` equal steps, each from the previous equilibrium, as the explicit ramp does).
//!
//! The fixed-point iteration converges linearly where friction slips (the stick springs are stiffer than the slipping
//! contact). Where a plate unit is refactorised anyway (its normal status changed), its slipping contacts get their
//! secant stick springs from the last pass (`StaticSolver::secant_springs`), which saves equilibrium iterations
//! without extra factorisations (the iteration counts are in `docs/preload/`). Anderson acceleration (Walker & Ni, SIAM J. Numer. Anal. 49:1715, 2011; depth 6, restarted when the
//! contact set changes) speeds it up without extra factorisations.
//!
//! At log level debug (the `log` crate; the examples print it with `RUST_LOG=track_solver=debug`), each status pass
//! logs one line (out-of-balance, solves so far, contacts changed by gap size, time).
//!
//! The sparsity pattern holds every contact's entries whether active or not, so the symbolic factorisation and the
//! order of the values are computed once. The stiffness is substructured by plate unit ([`crate::substructure`],
//! `track/units.rs`): each unit (plate, slabs, their contacts and the rail between two cuts) has its own sparse
//! Cholesky factor in the nested-dissection order of its node graph, and the units meet only at one rail node per rail
//! between them (120 interface unknowns on the 124.7 m track, a dense Schur complement). A status change refactorises
//! only the units whose contacts changed (several in parallel), the factorisation is kept from one load step to the
//! next, and a solve skips the units whose out-of-balance force is negligible. On the paper-class mesh (factors of
//! 2.64e8 values in all; the 11 units have 3 distinct patterns) one unit refactorises in 1.9 s and all eleven in
//! 5.7 s — 3.7 s with every contact closed, where the repeated units share their factorisations (3 factorised; the
//! global factor took 24–25 s) — a solve takes 0.25–0.35 s (1.2–1.4 s), and 0.06 s with one unit loaded (`cargo run
//! --release -p track-solver --example factorisation`, on days of different machine speed). The 10 m / 10 mm
//! implicit preload took 93.3 s with the secant springs below (109.5 s without; 1042 s with one global factor), most
//! of the 22 + 15 status passes of its two heave increments refactorising two units; with the contact status
//! predicted on the coarse mesh ([`super::predictor`]) it takes 6 + 4 passes and 46.9 s
//! (`docs/preload/paper-10m-10mm.md`). The skip seldom applies to the equilibrium
//! iterations — friction slips at the edges of every unit, so each carries an out-of-balance force above the
//! threshold (traced) — but it does to the low-rank updates' columns. When at most
//! `LOW_RANK_CONTACTS` contacts differ from the factorised status, the factor is kept and the solves go through a
//! Woodbury update of rank ≤ 3 per changed contact (`track/low_rank.rs`).

use faer::sparse::Pair;

use super::contact_law::{ContactMode, HISTORY};
use super::low_rank::{LowRankUpdate, SpringChange};
use super::model::SlabTrack;
use crate::error::TrackError;
use crate::integrator::Structure;
use crate::rail::RAIL_DOFS;
use crate::substructure::{SubstructuredFactor, SubstructuredPattern};

/// An equilibrium of the track.
#[derive(Debug, Clone)]
pub struct Equilibrium {
    /// Displacements [m, rad].
    pub displacement: Vec<f64>,
    /// Friction history (per contact: tangential force x, y [N]; tangential slide x, y [m]) as the explicit solver
    /// keeps it ([`crate::integrator::Structure::add_history_forces`]).
    pub history: Vec<f64>,
    /// Iterations taken by the last load step.
    pub iterations: usize,
    /// Factorisations done by the last load step.
    pub factorisations: usize,
}

impl Equilibrium {
    /// The unloaded state of `track`: zero displacements, no friction force.
    pub fn at_rest(track: &SlabTrack) -> Self {
        Self {
            displacement: vec![0.0; track.dofs()],
            history: vec![0.0; track.history_len()],
            iterations: 0,
            factorisations: 0,
        }
    }
}

/// The assembled pattern of the track's stiffness with the positions of the contact entries.
pub struct StaticSolver {
    dofs: usize,
    pattern: SubstructuredPattern,
    /// Values of the constant part; the contacts' entries follow in the pattern (normal, tangential x, y; three
    /// entries each for a pair, one for a support node).
    base: Vec<f64>,
    /// The last factorisation and the contact status it was made for, kept between load steps: the next step
    /// refactorises only the units whose contacts changed (or updates it by low rank).
    last: std::sync::Mutex<Option<Factored>>,
    /// The plate unit of each contact (isolation pairs, then support nodes).
    unit_of_contact: Vec<usize>,
    /// The factor's estimated memory [B], checked against the memory limit before any factorisation.
    factor_memory: f64,
}

/// A factorisation with the contact status and the stick-spring scales it was made for.
type Factored = (SubstructuredFactor, Vec<bool>, Vec<f64>);

/// Lower-triangle entries of a spring k between degrees of freedom a and b (b = None: to ground).
fn spring(indices: &mut Vec<Pair<usize, usize>>, values: &mut Vec<f64>, a: usize, b: Option<usize>, k: f64) {
    let mut push = |r: usize, c: usize, v: f64| {
        let (r, c) = if r >= c { (r, c) } else { (c, r) };
        indices.push(Pair { row: r, col: c });
        values.push(v);
    };
    push(a, a, k);
    if let Some(b) = b {
        push(b, b, k);
        push(a, b, -k);
    }
}

/// Refuse `needed` bytes above `limit`.
fn check_memory(name: &'static str, needed: f64, limit: f64) -> Result<(), TrackError> {
    if needed > limit {
        return Err(TrackError::InvalidParameter {
            name,
            value: needed,
            range: "≤ the memory limit (the available memory unless `memory_limit` is set); coarsen the mesh",
        });
    }
    Ok(())
}

impl StaticSolver {
    /// Assemble the pattern and the constant part of the stiffness, and factorise the pattern symbolically in the
    /// nested-dissection order of the track's node graph ([`crate::ordering`]).
    pub fn new(track: &SlabTrack) -> Result<Self, TrackError> {
        Self::with_ordering(track, true)
    }

    /// [`Self::new`] with the order chosen: nested dissection, or (`nested_dissection` false) faer's approximate
    /// minimum degree.
    pub fn with_ordering(track: &SlabTrack, nested_dissection: bool) -> Result<Self, TrackError> {
        let n = track.dofs();
        // The assembly holds the lower triangle of each element's 24×24 matrix (300 entries of 24 B); the factor
        // is checked once its pattern is known. A mesh the explicit model fits but this does not is refused here,
        // before the allocation.
        let limit = track.parameters.memory_limit.unwrap_or_else(super::model::available_memory);
        check_memory(
            "estimated static-solve assembly memory [B] (mesh too fine)",
            track.solid.connectivity().len() as f64 * 300.0 * 24.0,
            limit,
        )?;
        let mut indices = Vec::new();
        let mut values = Vec::new();
        // Concrete: each shape's 24×24 matrix from its linear force function, then every element of that shape.
        let shapes: Vec<[[f64; 24]; 24]> = track
            .solid
            .shapes()
            .iter()
            .map(|h| {
                let mut k = [[0.0; 24]; 24];
                for j in 0..24 {
                    let mut u = [[0.0; 3]; 8];
                    u[j / 3][j % 3] = 1.0;
                    let f = h.internal_forces(&u).force;
                    for i in 0..24 {
                        k[i][j] = f[i / 3][i % 3];
                    }
                }
                k
            })
            .collect();
        for (nodes, &shape) in track.solid.connectivity().iter().zip(track.solid.shape_of()) {
            let k = &shapes[shape as usize];
            for i in 0..24 {
                let r = 3 * nodes[i / 3] as usize + i % 3;
                for j in 0..24 {
                    let c = 3 * nodes[j / 3] as usize + j % 3;
                    if r >= c && k[i][j] != 0.0 {
                        indices.push(Pair { row: r, col: c });
                        values.push(k[i][j]);
                    }
                }
            }
        }
        for r in 0..2 {
            let mut t = Vec::new();
            track.rails[r].stiffness_triplets(track.rail_offset(r), &mut t);
            for (i, j, v) in t {
                if i >= j {
                    indices.push(Pair { row: i, col: j });
                    values.push(v);
                }
            }
        }
        let f = &track.parameters.fastener;
        let kf = [f.longitudinal_stiffness, f.lateral_stiffness, f.vertical_stiffness];
        for link in &track.fasteners {
            let (rn, sn) = (track.rail_offset(link.rail) + RAIL_DOFS * link.rail_node, 3 * link.slab_node);
            for c in 0..3 {
                spring(&mut indices, &mut values, rn + c, Some(sn + c), kf[c]);
            }
            spring(&mut indices, &mut values, rn + 3, None, f.vertical_stiffness * f.foot_width * f.foot_width / 12.0);
        }
        for link in &track.cushions {
            for c in 0..2 {
                spring(&mut indices, &mut values, 3 * link.upper + c, Some(3 * link.lower + c), link.stiffness);
            }
        }
        let base_len = values.len();
        for q in &track.isolation {
            for c in [2, 0, 1] {
                spring(&mut indices, &mut values, 3 * q.upper + c, Some(3 * q.lower + c), 0.0);
            }
        }
        for s in &track.support {
            for c in [2, 0, 1] {
                spring(&mut indices, &mut values, 3 * s.node + c, None, 0.0);
            }
        }
        // Concrete nodes first, then the rails' nodes in order (rail 1 follows rail 0).
        let ns = 3 * track.solid.nodes();
        let node_of = |d: usize| if d < ns { d / 3 } else { ns / 3 + (d - ns) / RAIL_DOFS };
        let units = super::units::plate_units(track)?;
        let pattern = SubstructuredPattern::new(n, &indices, &units, node_of, nested_dissection)?;
        let factor_memory = (pattern.factor_len() + values.len()) as f64 * 8.0;
        check_memory("static-solve factor memory [B] (mesh too fine)", factor_memory, limit)?;
        values.truncate(base_len);
        let unit_of = |node: usize| units[3 * node].unwrap_or(0);
        let unit_of_contact = track
            .isolation
            .iter()
            .map(|q| unit_of(q.upper))
            .chain(track.support.iter().map(|s| unit_of(s.node)))
            .collect();
        Ok(Self { dofs: n, pattern, base: values, last: Default::default(), unit_of_contact, factor_memory })
    }

    /// The factor's estimated memory [B] (its stored values and the assembled entries), the figure
    /// [`Self::new`] checks against the memory limit (`TrackParameters::memory_limit`, else the available memory).
    pub fn factor_memory(&self) -> f64 {
        self.factor_memory
    }

    fn check(&self, t: &SlabTrack, f: &[f64], from: &Equilibrium) -> Result<(), TrackError> {
        let n = self.dofs;
        if t.dofs() != n || from.displacement.len() != n || from.history.len() != t.history_len() {
            return Err(TrackError::InvalidParameter {
                name: "track degrees of freedom",
                value: t.dofs() as f64,
                range: "those of the track the solver (and the starting equilibrium) was built for",
            });
        }
        if f.len() != n {
            return Err(TrackError::InvalidParameter {
                name: "load vector length",
                value: f.len() as f64,
                range: "the track's degrees of freedom",
            });
        }
        Ok(())
    }

    /// Contact `c`'s springs (normal, tangential x, y) in status `closed`: (a, b, k) with b = None to ground.
    /// `tangential` scales a closed contact's stick springs (1: the stick stiffness; below 1: a slipping contact's
    /// secant).
    fn contact_springs(t: &SlabTrack, c: usize, closed: bool, tangential: f64) -> [(usize, Option<usize>, f64); 3] {
        let (iso, sub) = (&t.parameters.isolation, &t.parameters.subgrade);
        let ni = t.isolation.len();
        let (area, kn, kt, upper, lower) = if c < ni {
            let q = &t.isolation[c];
            (q.area, iso.normal_stiffness, iso.tangential_stiffness, q.upper, Some(q.lower))
        } else {
            let s = &t.support[c - ni];
            (s.area, sub.stiffness, sub.tangential_stiffness, s.node, None)
        };
        let scale = if closed { tangential } else { 1e-6 };
        let k = [if closed { kn * area } else { 0.0 }, kt * area * scale, kt * area * scale];
        std::array::from_fn(|j| {
            let component = [2, 0, 1][j];
            (3 * upper + component, lower.map(|l| 3 * l + component), k[j])
        })
    }

    /// The stiffness values with the contacts `closed` (isolation pairs, then support nodes): a closed contact adds
    /// its normal and stick springs, an open one 1e-6 of the stick spring only (so K stays definite).
    fn values(&self, t: &SlabTrack, closed: &[bool], tangential: &[f64]) -> Vec<f64> {
        // Sized at once (at most nine entries per contact): growing it would copy the 3e8-byte constant part again.
        let mut values = Vec::with_capacity(self.base.len() + 9 * closed.len());
        values.extend_from_slice(&self.base);
        for (c, &is_closed) in closed.iter().enumerate() {
            for (_, lower, k) in Self::contact_springs(t, c, is_closed, tangential[c]) {
                values.push(k);
                if lower.is_some() {
                    values.push(k);
                    values.push(-k);
                }
            }
        }
        values
    }

    /// The spring changes from status `from` to status `to`, if at most [`LOW_RANK_CONTACTS`] contacts differ.
    fn status_change(t: &SlabTrack, from: &[bool], to: &[bool], tangential: &[f64]) -> Option<Vec<SpringChange>> {
        let changed: Vec<usize> = (0..to.len()).filter(|&c| from[c] != to[c]).collect();
        if changed.len() > LOW_RANK_CONTACTS {
            return None;
        }
        Some(
            changed
                .iter()
                .flat_map(|&c| {
                    let (old, new) = (
                        Self::contact_springs(t, c, from[c], tangential[c]),
                        Self::contact_springs(t, c, to[c], tangential[c]),
                    );
                    (0..3).map(move |j| SpringChange { a: new[j].0, b: new[j].1, change: new[j].2 - old[j].2 })
                })
                .collect(),
        )
    }

    /// The stick-spring scales for a refactorisation to status `closed` from the factorised status `at` (None: no
    /// factor yet) with its scales `tangential`: in the plate units about to be refactorised anyway (those with a
    /// contact whose status differs from `at`), each closed contact gets its secant |t − t₀| / (k·|s − s₀|) from the
    /// friction state `history` of the last pass against the load step's start `start` (1 where it sticks, less where
    /// it slips; at least `SECANT_FLOOR`), so K follows the slipping contacts without refactorising more units.
    fn secant_springs(
        &self,
        t: &SlabTrack,
        closed: &[bool],
        at: Option<&[bool]>,
        mut tangential: Vec<f64>,
        history: Option<&[f64]>,
        start: &[f64],
    ) -> Vec<f64> {
        let Some(history) = history else { return tangential };
        let mut refactorised = vec![at.is_none(); self.pattern.parts()];
        if let Some(at) = at {
            for c in 0..closed.len() {
                if closed[c] != at[c] {
                    refactorised[self.unit_of_contact[c]] = true;
                }
            }
        }
        let ni = t.isolation.len();
        let (iso, sub) = (&t.parameters.isolation, &t.parameters.subgrade);
        for c in 0..closed.len() {
            if !refactorised[self.unit_of_contact[c]] {
                continue;
            }
            let k = if c < ni {
                iso.tangential_stiffness * t.isolation[c].area
            } else {
                sub.tangential_stiffness * t.support[c - ni].area
            };
            let (h, h0) = (&history[HISTORY * c..HISTORY * (c + 1)], &start[HISTORY * c..HISTORY * (c + 1)]);
            let force = ((h[0] - h0[0]).powi(2) + (h[1] - h0[1]).powi(2)).sqrt();
            let slide = ((h[2] - h0[2]).powi(2) + (h[3] - h0[3]).powi(2)).sqrt();
            tangential[c] = if closed[c] && slide > 0.0 { (force / (k * slide)).clamp(SECANT_FLOOR, 1.0) } else { 1.0 };
        }
        tangential
    }

    /// Stored values of the Cholesky factor (its fill).
    pub fn factor_len(&self) -> usize {
        self.pattern.factor_len()
    }

    /// The substructured pattern (plate units and rail interface, [`crate::substructure`]).
    pub fn pattern(&self) -> &SubstructuredPattern {
        &self.pattern
    }

    /// The stiffness of `t` with the contacts `closed` (isolation pairs, then support nodes), factorised — in the
    /// storage of `old` if given, refactorising only the plate units whose contacts differ from it.
    pub fn factorise_status(
        &self,
        t: &SlabTrack,
        closed: &[bool],
        old: Option<SubstructuredFactor>,
    ) -> Result<SubstructuredFactor, TrackError> {
        if closed.len() != t.isolation.len() + t.support.len() {
            return Err(TrackError::InvalidParameter {
                name: "contact status length",
                value: closed.len() as f64,
                range: "the track's isolation pairs plus support nodes",
            });
        }
        self.factorise(&self.values(t, closed, &vec![1.0; closed.len()]), closed, old)
    }

    /// Factorise the stiffness `values` (in the pattern's order), in the storage of `old` if given.
    fn factorise(
        &self,
        values: &[f64],
        closed: &[bool],
        old: Option<SubstructuredFactor>,
    ) -> Result<SubstructuredFactor, TrackError> {
        self.pattern.factorise(values, old).map_err(|e| TrackError::Solver {
            what: "numeric Cholesky factorisation",
            why: format!(
                "{e} with {} of {} contacts closed: the track is not held (does every foundation plate rest on the subgrade?)",
                closed.iter().filter(|c| **c).count(),
                closed.len()
            ),
        })
    }

    /// Solve one load step of `t` (the track the solver was built for): loads `f` on its current subgrade surface, from the equilibrium `from`; the
    /// largest out-of-balance force at the end is ≤ `tolerance` × the largest load.
    pub fn solve(
        &self,
        t: &SlabTrack,
        f: &[f64],
        from: &Equilibrium,
        tolerance: f64,
    ) -> Result<Equilibrium, TrackError> {
        self.solve_predicted(t, f, from, tolerance, None)
    }

    /// [`Self::solve`] with the first status pass taking the contact status `predicted` (isolation pairs, then support
    /// nodes; true: closed) instead of the status of `from` — a guess from a coarser mesh
    /// ([`super::predictor`]). The passes after it judge the status from the displacements as always, so a prediction
    /// changes how many passes the step takes, not the equilibrium it converges to.
    pub fn solve_predicted(
        &self,
        t: &SlabTrack,
        f: &[f64],
        from: &Equilibrium,
        tolerance: f64,
        predicted: Option<&[bool]>,
    ) -> Result<Equilibrium, TrackError> {
        self.check(t, f, from)?;
        if let Some(p) = predicted.filter(|p| p.len() != t.isolation.len() + t.support.len()) {
            return Err(TrackError::InvalidParameter {
                name: "predicted contact status length",
                value: p.len() as f64,
                range: "the track's isolation pairs plus support nodes",
            });
        }
        let n = self.dofs;
        let ni = t.isolation.len();
        // A closed contact that pulls opens; an open one that penetrates closes — by more than `tolerance` × the
        // largest displacement, so contacts at the edge of the contact zone do not chatter on nanometres (measured
        // on the paper-class mesh: passes flipping 2–3 contacts with |gap| < 1e-9 m, 15 s each). The status error
        // this leaves is a force of at most k·A·ε on such a contact.
        let status_of = |u: &[f64], closed: &[bool]| -> Vec<bool> {
            let eps = tolerance * u.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            (0..closed.len())
                .map(|c| {
                    let g = if c < ni { t.isolation_gap_of(u, c) } else { t.support_gap_of(u, c - ni) };
                    if closed[c] { g <= eps } else { g < -eps }
                })
                .collect()
        };
        let load = f.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(f64::MIN_POSITIVE);
        let mut u = from.displacement.clone();
        let mut closed = match predicted {
            Some(p) => p.to_vec(),
            None => t.contact_status(&u),
        };
        let (mut iterations, mut factorisations) = (0, 0);
        let started = std::time::Instant::now();
        let mut force = vec![0.0; n];
        let mut residual_ratio = f64::INFINITY;
        // The factorised stiffness and the status it was factorised for; a pass whose status differs from it in a
        // few contacts solves through a low-rank update instead of refactorising.
        let mut factored: Option<Factored> = self.last.lock().map_or(None, |mut l| l.take());
        // The friction state at the end of the last pass, for the secant springs of slipping contacts — not in a
        // load step from rest (gravity): there every plate unit is refactorised at once (gravity opens a few
        // contacts in each), and with the stick springs the repeated units stay equal and share their
        // factorisations (`crate::substructure`). Measured on the paper-class 10 m / 10 mm preload: 3 instead of 11
        // units factorised in the gravity step's second pass, for 15 instead of 14 iterations.
        let mut last_history: Option<Vec<f64>> = None;
        let from_rest = from.displacement.iter().chain(&from.history).all(|v| *v == 0.0);
        fn secant_history(from_rest: bool, h: &Option<Vec<f64>>) -> Option<&[f64]> {
            if from_rest { None } else { h.as_deref() }
        }
        // A part whose out-of-balance force is this far below the tolerance is not solved for: its correction is
        // then only the response to the interface's (−Z_j·δu_Γ), which keeps it balanced where it is linear.
        let negligible = NEGLIGIBLE * tolerance * load;
        // Where the time goes (for the trace): factorising, solving, evaluating forces.
        let (mut in_factorising, mut in_solving, mut in_forces) =
            (std::time::Duration::ZERO, std::time::Duration::ZERO, std::time::Duration::ZERO);
        for outer in 1..=MAX_STATUS_CHANGES {
            // Outer: the normal contact status. Inner: equilibrium with that status frozen (bilateral springs),
            // friction by return mapping, accelerated fixed point on the factorised stiffness.
            let clock = std::time::Instant::now();
            let update = match &factored {
                Some((llt, at, tangential)) => Self::status_change(t, at, &closed, tangential)
                    .and_then(|springs| LowRankUpdate::new(llt, n, &springs)),
                None => None,
            };
            in_factorising += clock.elapsed();
            if update.is_none() {
                let clock = std::time::Instant::now();
                let (old, tangential) = match factored.take() {
                    Some((factor, at, tangential)) => (
                        Some(factor),
                        self.secant_springs(
                            t,
                            &closed,
                            Some(&at),
                            tangential,
                            secant_history(from_rest, &last_history),
                            &from.history,
                        ),
                    ),
                    None => (
                        None,
                        self.secant_springs(
                            t,
                            &closed,
                            None,
                            vec![1.0; closed.len()],
                            secant_history(from_rest, &last_history),
                            &from.history,
                        ),
                    ),
                };
                factored = Some((
                    self.factorise(&self.values(t, &closed, &tangential), &closed, old)?,
                    closed.clone(),
                    tangential,
                ));
                factorisations += 1;
                in_factorising += clock.elapsed();
            }
            let Some((llt, _, _)) = &factored else { unreachable!("factorised above") };
            let factorised = started.elapsed();
            let mut anderson = Anderson::new(ANDERSON_DEPTH);
            let mut history = from.history.clone();
            let mut converged = false;
            for inner in 0..MAX_INNER {
                iterations += 1;
                let clock = std::time::Instant::now();
                t.elastic_forces(&u, &mut force, ContactMode::Frozen(&closed));
                history.copy_from_slice(&from.history);
                t.friction_forces(&u, &mut history, &mut force, ContactMode::Frozen(&closed));
                in_forces += clock.elapsed();
                let r: Vec<f64> = f.iter().zip(&force).map(|(a, b)| a - b).collect();
                residual_ratio = r.iter().fold(0.0f64, |m, v| m.max(v.abs())) / load;
                if !residual_ratio.is_finite() {
                    return Err(TrackError::Solver {
                        what: "static solve",
                        why: format!("non-finite out-of-balance force after {iterations} iterations"),
                    });
                }
                if residual_ratio <= tolerance {
                    converged = true;
                    break;
                }
                // A status that has already changed much is taken at once (after MIN_INNER solves): converging the
                // friction under a status about to be replaced costs solves and gains nothing. Measured on the
                // coarse 124.7 m track, 10 m / 10 mm, 2 increments: 936 iterations, 23 factorisations, 33.3 s when
                // every pass converged; 99 iterations, 19 factorisations, 12.1 s when any change ended a pass after
                // 2 solves — but on the paper-class mesh the last few contacts then flipped on unbalanced states
                // for tens of passes, so a few changes wait for the balance.
                if inner >= MIN_INNER {
                    let changes = status_of(&u, &closed).iter().zip(&closed).filter(|(a, b)| a != b).count();
                    if changes > closed.len() / MANY_CHANGES || (changes > 0 && residual_ratio <= EARLY_RESIDUAL) {
                        break;
                    }
                }
                let clock = std::time::Instant::now();
                let du = match &update {
                    Some(update) => update.solve(llt, &r, negligible),
                    None => llt.solve_vector_skipping(&r, negligible),
                };
                in_solving += clock.elapsed();
                anderson.step(&mut u, du);
            }
            last_history = Some(history.clone());
            let now = status_of(&u, &closed);
            let changed = now.iter().zip(&closed).filter(|(a, b)| a != b).count();
            if log::log_enabled!(log::Level::Debug) {
                let gaps: Vec<f64> = (0..closed.len())
                    .filter(|&c| now[c] != closed[c])
                    .map(|c| if c < ni { t.isolation_gap_of(&u, c) } else { t.support_gap_of(&u, c - ni) }.abs())
                    .collect();
                let over = |e: f64| gaps.iter().filter(|g| **g > e).count();
                log::debug!(
                    "status pass {outer}: residual/load {residual_ratio:e} after {iterations} iterations, {changed} contacts changed (|gap| > 1e-9/1e-8/1e-7/1e-6 m: {}/{}/{}/{}; isolation {}), {:?} ({} at {factorised:?}; {} unit solves; so far {in_factorising:?} factorising, {in_solving:?} solving, {in_forces:?} forces)",
                    over(1e-9),
                    over(1e-8),
                    over(1e-7),
                    over(1e-6),
                    (0..ni).filter(|&c| now[c] != closed[c]).count(),
                    started.elapsed(),
                    update.as_ref().map_or(
                        format!("{} units refactorised ({} factorised)", llt.refactorised(), llt.factorised()),
                        |u| format!("low-rank update of rank {}", u.rank())
                    ),
                    llt.part_solves(),
                );
            }
            if changed == 0 && converged {
                if let Ok(mut last) = self.last.lock() {
                    *last = factored;
                }
                return Ok(Equilibrium { displacement: u, history, iterations, factorisations });
            }
            closed = now;
        }
        Err(TrackError::Solver {
            what: "static equilibrium iteration",
            why: format!(
                "no equilibrium after {MAX_STATUS_CHANGES} contact-status passes: out-of-balance force / load {residual_ratio:e} (tolerance {tolerance:e})"
            ),
        })
    }
}

/// Smallest stick-spring scale of a slipping contact ([`StaticSolver::secant_springs`]).
const SECANT_FLOOR: f64 = 0.01;

/// Most contact-status passes per load step.
const MAX_STATUS_CHANGES: usize = 100;

/// Most equilibrium iterations per status pass.
const MAX_INNER: usize = 500;

/// Fewest inner iterations (solves) of a status pass before a changed status ends it.
const MIN_INNER: usize = 2;

/// A pass ends early on more than 1/MANY_CHANGES of the contacts changed, whatever the balance…
const MANY_CHANGES: usize = 1000;

/// …and on any change once the out-of-balance force is below this fraction of the largest load (a few contacts'
/// status judged from an unbalanced state would flip back and forth: measured on the paper-class mesh).
const EARLY_RESIDUAL: f64 = 1e-3;

/// Most contacts whose status may differ from the factorised one before the stiffness is refactorised; below it a
/// pass solves through a low-rank update ([`super::low_rank`]) of rank ≤ 3 × this.
const LOW_RANK_CONTACTS: usize = 32;

/// A part's out-of-balance force below this fraction of the tolerance (× the largest load) is not solved for.
const NEGLIGIBLE: f64 = 1e-3;

/// Depth of the Anderson acceleration.
const ANDERSON_DEPTH: usize = 6;

/// Anderson acceleration of the fixed-point map x ← x + g(x): with the differences ΔX, ΔG of the last m iterates
/// and updates, γ = argmin ‖g − ΔG·γ‖ and x ← x + g − (ΔX + ΔG)·γ.
struct Anderson {
    depth: usize,
    last: Option<(Vec<f64>, Vec<f64>)>,
    dx: std::collections::VecDeque<Vec<f64>>,
    dg: std::collections::VecDeque<Vec<f64>>,
    gram: Vec<Vec<f64>>,
}

impl Anderson {
    fn new(depth: usize) -> Self {
        Self { depth, last: None, dx: Default::default(), dg: Default::default(), gram: Vec::new() }
    }

    fn step(&mut self, x: &mut [f64], g: Vec<f64>) {
        let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
        if let Some((x0, g0)) = self.last.take() {
            self.dx.push_back(x.iter().zip(&x0).map(|(a, b)| a - b).collect());
            let new: Vec<f64> = g.iter().zip(&g0).map(|(a, b)| a - b).collect();
            // The Gram matrix ΔGᵀΔG is kept and bordered by the new column: 2m dot products per step, not m².
            let mut row: Vec<f64> = self.dg.iter().map(|d| dot(d, &new)).collect();
            row.push(dot(&new, &new));
            for (r, v) in self.gram.iter_mut().zip(&row) {
                r.push(*v);
            }
            self.gram.push(row);
            self.dg.push_back(new);
            if self.dx.len() > self.depth {
                self.dx.pop_front();
                self.dg.pop_front();
                self.gram.remove(0);
                for r in &mut self.gram {
                    r.remove(0);
                }
            }
        }
        self.last = Some((x.to_vec(), g.clone()));
        let m = self.dg.len();
        let gamma = if m > 0 {
            let a = nalgebra::DMatrix::<f64>::from_fn(m, m, |i, j| self.gram[i][j]);
            let b = nalgebra::DVector::<f64>::from_fn(m, |i, _| dot(&self.dg[i], &g));
            // Regularised normal equations (Tikhonov 1e-12 relative) keep nearly dependent histories harmless.
            let trace = (0..m).map(|i| a[(i, i)]).sum::<f64>().max(f64::MIN_POSITIVE);
            let a = a + nalgebra::DMatrix::<f64>::identity(m, m) * (1e-12 * trace);
            a.cholesky().map(|c| c.solve(&b))
        } else {
            None
        };
        for i in 0..x.len() {
            let mut step = g[i];
            if let Some(gamma) = &gamma {
                for k in 0..m {
                    step -= gamma[k] * (self.dx[k][i] + self.dg[k][i]);
                }
            }
            x[i] += step;
        }
    }
}
