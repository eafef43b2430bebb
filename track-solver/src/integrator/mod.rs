//! Explicit central-difference time integration with lumped mass (the paper's Eqs. 8–11, with Eq. 10 read as
//! u̇(t+Δt/2) = u̇(t−Δt/2) + Δt·ü(t), railway-data.md §4):
//!
//! ü_n = M⁻¹(F_ext(t_n) − F_int(u_n)),  u̇_{n+½} = u̇_{n−½} + Δt·ü_n (u̇_½ = u̇_0 + ½Δt·ü_0),  u_{n+1} = u_n + Δt·u̇_{n+½}.
//!
//! Time is t_n = t0 + n·Δt, counted in steps. Energy account: external work by the trapezoid rule
//! W += ½(F_{n−1} + F_n)·(u_n − u_{n−1}) and the dissipation at every step; kinetic ½Σm·u̇_{n−½}·u̇_{n+½} (the
//! product form, which with the internal energy ½uᵀKu is exactly conserved by the undamped central-difference
//! scheme; the square of the averaged velocity would oscillate by O((ωΔt)²)) and internal (strain and hourglass)
//! energy from the element forces on the first step, on check steps and on the last step of each call — so the
//! account is exact wherever it can be read. The trapezoid is regrouped as ½F_n·(Δu_n + Δu_{n+1}) less the half
//! still pending, so no copy of F_{n−1} is kept. Checked every `check_interval` steps: non-finite displacements,
//! and an energy blow-up (kinetic + internal larger than `blow_up_factor` × (external work + initial energy)), each
//! reported with the time, the step and the degree of freedom where it is worst. Damping forces act with the
//! velocity of the half step before (u̇_{n−½}), as usual in explicit codes; they join the internal forces and their
//! work Δt·Σf_d·u̇_{n−½} is booked as dissipation. Mass-proportional damping α·m·u̇_{n−½} ([`Structure::mass_damping`],
//! dynamic relaxation's) is the same force, applied in the node update as the acceleration −α·u̇_{n−½}.
//!
//! A step is one call of [`Structure::forces_and_update`] after the external forces: by default all forces, then
//! the node update ([`NodeUpdate`]) in fixed chunks; the hex8 solid and the slab track instead update each node inside
//! their element loop once its forces are complete. The inverse masses and force vectors are kept in the state from
//! one call to the next. A set-up may name the degrees of freedom the external loads act on
//! ([`Setup::with_loaded_dofs`]; the slab track's runs load its rails only): the update then neither reads nor clears
//! the others' external forces, which stay zero (checked at every check step).

use crate::error::TrackError;

mod busy;
mod setup;
mod update;
pub use setup::Setup;
use update::{CHUNK, Pass};
pub use update::{NodeUpdate, UpdateSlices, UpdateSums};

/// What the integrator advances: degrees of freedom with lumped masses, elastic internal forces and (optionally)
/// damping forces. The physics lives in the implementors (hex8 solids, beams on foundations, …).
pub trait Structure {
    /// Number of degrees of freedom.
    fn dofs(&self) -> usize;
    /// Lumped mass or rotational inertia of each degree of freedom [kg or kg·m²].
    fn masses(&self) -> Vec<f64>;
    /// The inverse of each lumped mass into `out` (cleared first) [1/kg or 1/(kg·m²)]. Default: from
    /// [`Self::masses`]; a structure that keeps its masses overrides it, so a call of [`ExplicitState::advance`]
    /// allocates nothing of the structure's size.
    fn inverse_masses(&self, out: &mut Vec<f64>) {
        out.clear();
        out.extend(self.masses().iter().map(|m| 1.0 / m));
    }
    /// Degrees of freedom held at zero.
    fn fixed_dofs(&self) -> Vec<usize>;
    /// Elastic internal forces of displacements `u` into `f` (overwritten), and the stored energies.
    fn internal_forces(&self, u: &[f64], f: &mut [f64]) -> StoredEnergy;
    /// The same forces without the energy account, for the steps between checks (default: [`Self::internal_forces`]).
    fn forces(&self, u: &[f64], f: &mut [f64]) {
        self.internal_forces(u, f);
    }
    /// Add damping forces of velocities `v` at displacements `u` to `f` (default: none) and return their power
    /// Σ f_d·v [W] (the integrator books Δt times it as dissipation); `u` lets contact damping act only where a
    /// contact is closed.
    fn add_damping_forces(&self, _u: &[f64], _v: &[f64], _f: &mut [f64]) -> f64 {
        0.0
    }
    /// Mass-proportional damping α [1/s] (default 0): the force α·m·u̇_{n−½} against every degree of freedom's motion,
    /// as for dynamic relaxation. The integrator applies it in the node update itself, as the acceleration
    /// −α·u̇_{n−½} (no pass over a force vector), and books its power α·m·u̇²_{n−½} as dissipation, as it books
    /// [`Self::add_damping_forces`]'. [`ExplicitState::advance`] refuses α·Δt ≥ 1 (alone the damping is stable for
    /// α·Δt < 2, less with stiffness; the preload's α = 200 s⁻¹ at Δt ≈ 1.6e-5 s is α·Δt ≈ 3e-3).
    fn mass_damping(&self) -> f64 {
        0.0
    }
    /// Dashpots from single degrees of freedom to the ground, (degree of freedom, c [N·s/m or N·m·s/rad]) (default
    /// none). The integrator applies them time-centred, F = c·(u̇_{n−½} + u̇_{n+½})/2, solved for u̇_{n+½} on their
    /// degree of freedom, so they are stable for any c (an absorbing boundary's dashpot on a light node exceeds
    /// the explicit limit c·Δt/m < 2 that [`Self::add_damping_forces`] is bound by).
    fn grounded_dashpots(&self) -> Vec<(usize, f64)> {
        Vec::new()
    }
    /// Number of history variables (friction states) the structure keeps in an [`ExplicitState`] (default 0).
    fn history_len(&self) -> usize {
        0
    }
    /// Add the history-dependent forces (Coulomb friction by return mapping) of displacements `u` to `f`, updating
    /// `history`; called once per step. Returns the energy stored in the history springs and the energy dissipated
    /// by slip in this step.
    fn add_history_forces(&self, _u: &[f64], _history: &mut [f64], _f: &mut [f64]) -> HistoryEnergy {
        HistoryEnergy::default()
    }
    /// Whether the integrator may update the degrees of freedom in parallel on the current rayon pool (default
    /// false). The update runs in fixed chunks whose partial sums are added in order, so results do not depend on
    /// the number of threads.
    fn parallel(&self) -> bool {
        false
    }
    /// The linear(ised) force operator that bounds the stable step: every contact closed, every friction spring
    /// sticking. Default: the internal forces.
    fn linearised_forces(&self, u: &[f64], f: &mut [f64]) {
        self.internal_forces(u, f);
    }
    /// One step's forces and node update: the internal forces of `s`'s displacements (the stored energies with
    /// `account`), the history and the damping forces, then `update` applied once to every degree of freedom.
    ///
    /// The internal forces of `s` arrive zeroed: the update zeroes each one in the loop that reads it, so a structure
    /// may accumulate into them (the default overwrites them). Default: [`Self::internal_forces`] or
    /// [`Self::forces`], [`Self::add_history_forces`], [`Self::add_damping_forces`] over the whole vector, then the
    /// update in fixed chunks (in parallel if [`Self::parallel`]). A structure may instead update each node as soon as
    /// its forces are complete, while they are in cache ([`crate::solid::Solid`] and the slab track do): the state is
    /// the same, the sums are added in the structure's fixed order of ranges.
    fn forces_and_update(
        &self,
        s: UpdateSlices<'_>,
        history: &mut [f64],
        update: &NodeUpdate,
        account: bool,
    ) -> StepForces {
        let elastic = if account {
            Some(self.internal_forces(s.u, s.fi))
        } else {
            self.forces(s.u, s.fi);
            None
        };
        let friction = self.add_history_forces(s.u, history, s.fi);
        let damping_power = self.add_damping_forces(s.u, s.v, s.fi);
        let chunks = s.chunks(CHUNK);
        let sums: Vec<UpdateSums> = if self.parallel() {
            use rayon::prelude::*;
            chunks.into_par_iter().map(|c| update.apply(c)).collect()
        } else {
            chunks.into_iter().map(|c| update.apply(c)).collect()
        };
        StepForces { elastic, friction, damping_power, sums: UpdateSums::total(sums) }
    }
}

/// What [`Structure::forces_and_update`] reports of a step.
#[derive(Debug, Clone, Copy, Default)]
pub struct StepForces {
    /// The stored energies of the internal forces, if the step was to account for them.
    pub elastic: Option<StoredEnergy>,
    /// The history forces' energies.
    pub friction: HistoryEnergy,
    /// The damping forces' power Σ f_d·u̇_{n−½} [W].
    pub damping_power: f64,
    /// The update's sums.
    pub sums: UpdateSums,
}

/// What the grounded dashpots change in a step's account.
#[derive(Debug, Clone, Copy, Default)]
struct GroundedCorrection {
    /// Energy they dissipate, h·c·ū̇² (from ½m(u̇_{n+½}² − u̇_{n−½}²) = h·F·ū̇) [J].
    dissipated: f64,
    /// The change of F_ext·u̇_{n+½} on their degrees of freedom [W].
    work: f64,
    /// The change of the kinetic energy ½m·u̇_{n−½}·u̇_{n+½} [J].
    kinetic: f64,
}

/// Energy of history-dependent forces [J].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HistoryEnergy {
    /// Stored in the (sticking) friction springs.
    pub stored: f64,
    /// Dissipated by slip in the step.
    pub dissipated: f64,
}

/// Energy stored in the structure [J].
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct StoredEnergy {
    /// Strain energy of the physical stresses (and of springs).
    pub strain: f64,
    /// Energy stored in hourglass control.
    pub hourglass: f64,
    /// Energy stored in penalty contacts (and, in an explicit state, in sticking friction springs).
    pub contact: f64,
}

/// The stable step of an undamped structure, 2/ω_max [s], ω_max by power iteration on M⁻¹K ([`highest_mode`]). The
/// Rayleigh quotient approaches ω_max² from below, so the step approaches the limit from above: it is scaled by
/// 1 − 1e-3, and callers apply their own safety factor (0.9 in practice); the tests check that 1.01× the result
/// diverges and 0.99× does not.
pub fn stable_step<S: Structure>(structure: &S) -> f64 {
    highest_mode(structure, &[]).stable_step()
}

/// The highest mode of an undamped structure as power iteration on M⁻¹K finds it.
#[derive(Debug, Clone, PartialEq)]
pub struct HighestMode {
    /// Its Rayleigh quotient ω² [1/s²] (from below).
    pub omega_squared: f64,
    /// Its shape, scaled to unit mass-weighted norm (Σ m·x² = 1 over the last iterate's image).
    pub shape: Vec<f64>,
}

impl HighestMode {
    /// The stable step this mode allows, 2/ω scaled by 1 − 1e-3 ([`stable_step`]) [s].
    pub fn stable_step(&self) -> f64 {
        2.0 / self.omega_squared.sqrt() * (1.0 - 1e-3)
    }
}

/// The highest mode of M⁻¹K by 500 power iterations from a fixed pseudo-random start, with the structure's fixed
/// degrees of freedom and `held` ones kept at zero (holding a part shows the limit of the rest).
pub fn highest_mode<S: Structure>(structure: &S, held: &[usize]) -> HighestMode {
    let n = structure.dofs();
    let mass = structure.masses();
    let mut fixed = structure.fixed_dofs();
    fixed.extend_from_slice(held);
    let mut seed = 0x9E37_79B9_7F4A_7C15_u64;
    let mut x: Vec<f64> = (0..n)
        .map(|_| {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        })
        .collect();
    let mut f = vec![0.0; n];
    let mut lambda = 0.0;
    for _ in 0..500 {
        for &d in &fixed {
            x[d] = 0.0;
        }
        structure.linearised_forces(&x, &mut f);
        let (mut num, mut den, mut norm) = (0.0, 0.0, 0.0);
        for i in 0..n {
            num += x[i] * f[i];
            den += mass[i] * x[i] * x[i];
            f[i] /= mass[i];
            norm += mass[i] * f[i] * f[i];
        }
        lambda = num / den;
        let scale = 1.0 / norm.sqrt();
        for i in 0..n {
            x[i] = f[i] * scale;
        }
    }
    for &d in &fixed {
        x[d] = 0.0;
    }
    HighestMode { omega_squared: lambda, shape: x }
}

/// The state of an explicit run: everything that evolves and nothing else, so that a clone or a serialised copy is
/// a complete, restorable state (the work vectors of the last call live in a [`Workspace`] that is neither cloned
/// nor saved).
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct ExplicitState {
    /// Displacements u_n [m or rad].
    pub displacement: Vec<f64>,
    /// Velocities u̇_{n−½} [m/s or rad/s] (u̇_0 before the first step).
    pub velocity: Vec<f64>,
    /// Steps taken.
    pub step: u64,
    /// Time of step [`Self::segment_step`] [s]: the start time t0, or the start of the last communication interval
    /// ([`Self::advance_interval`]).
    pub start_time: f64,
    /// Time step Δt of the current segment [s].
    pub dt: f64,
    /// Energies after the last step [J].
    pub energy: Energies,
    /// History variables of the structure (friction states; allocated on the first step).
    pub history: Vec<f64>,
    /// Accelerations ü_{n−1} of the last step taken [m/s² or rad/s²] (allocated on the first step; written on the
    /// last step of each [`Self::advance`] call, which is where probes read them).
    pub acceleration: Vec<f64>,
    /// Constant external forces [N or N·m] acting at every step besides those of the `external` closure of
    /// [`Self::advance`] (empty: none; otherwise one per degree of freedom) — gravity, say, which the update then
    /// reads in parallel instead of the closure copying it into the load vector every step. A model whose steady
    /// load is part of the model, not of the state, passes it to [`Self::advance_interval`] instead.
    pub steady_load: Vec<f64>,
    /// ½F_{n−1}·Δu_n: the half of the last trapezoid of the external work that the current step books (the
    /// trapezoid sum ½(F_{n−1}+F_n)·Δu_n, regrouped so no copy of F_{n−1} is kept).
    pending_work: f64,
    initial_energy: Option<f64>,
    elastic: StoredEnergy,
    /// The step count at which the current segment (of constant Δt) began: t_n = start_time + (n − segment_step)·Δt.
    segment_step: u64,
    /// Δt of the step before, Δt_{n−½} (Δu_n = Δt_{n−½}·u̇_{n−½}; zero before the first step).
    last_dt: f64,
    /// The work vectors of [`Self::advance`] (not of [`Self::advance_interval`], whose caller keeps its own).
    #[serde(skip)]
    work: Workspace,
}

/// Vectors an advance reuses from call to call: the internal and external force vectors (zero between calls). Never
/// saved or cloned: a clone or a deserialised state starts with an empty one, which the next call sizes.
#[derive(Debug, Default)]
pub struct Workspace {
    internal: Vec<f64>,
    external: Vec<f64>,
}

impl Clone for Workspace {
    /// An empty workspace: the vectors are scratch, not state.
    fn clone(&self) -> Self {
        Self::default()
    }
}

/// What the external-load closure of an advance sees at the start of each step: the time t_n and the state
/// (u_n, u̇_{n−½}) — the rails' displacement and velocity a wheel–rail contact needs at every step.
#[derive(Debug, Clone, Copy)]
pub struct Moment<'a> {
    /// Time t_n [s].
    pub time: f64,
    /// Displacements u_n [m or rad].
    pub displacement: &'a [f64],
    /// Velocities u̇_{n−½} [m/s or rad/s] (u̇_0 on the first step).
    pub velocity: &'a [f64],
}

/// Energy account [J].
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct Energies {
    /// Kinetic energy.
    pub kinetic: f64,
    /// Strain energy.
    pub strain: f64,
    /// Hourglass energy.
    pub hourglass: f64,
    /// Energy stored in penalty contacts and sticking friction springs.
    pub contact: f64,
    /// Work done by the external forces.
    pub external_work: f64,
    /// Energy dissipated by damping.
    pub dissipated: f64,
}

impl Energies {
    /// Kinetic + strain + hourglass + contact + dissipated − external work: constant.
    pub fn balance(&self) -> f64 {
        self.kinetic + self.stored() + self.dissipated - self.external_work
    }

    /// Strain + hourglass + contact energy.
    pub fn stored(&self) -> f64 {
        self.strain + self.hourglass + self.contact
    }
}

/// Run controls.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Checks {
    /// Steps between checks.
    pub check_interval: u64,
    /// Kinetic + internal energy above this many times (external work + initial energy) counts as a blow-up.
    pub blow_up_factor: f64,
}

impl Default for Checks {
    fn default() -> Self {
        Self { check_interval: 100, blow_up_factor: 100.0 }
    }
}

/// Dynamic relaxation with viscous damping (Underwood 1983): run the structure's damped explicit scheme under
/// constant loads until the kinetic energy ½Σm·u̇² is at most `tolerance` × the stored energy, sampled every `window`
/// steps. (Kinetic damping — zeroing the velocities at kinetic-energy peaks — pumps energy into modes near the stable
/// limit, whose central-difference "kinetic" term u̇_{n−½}·u̇_{n+½} is negative, and is not used.) Returns the steps
/// taken; fails after `max_steps` with the ratio reached.
pub fn relax<S: Structure>(
    structure: &S,
    state: &mut ExplicitState,
    tolerance: f64,
    window: u64,
    max_steps: u64,
    mut external: impl FnMut(f64, &mut [f64]),
) -> Result<u64, TrackError> {
    let mass = structure.masses();
    let checks = Checks { check_interval: window.max(1), blow_up_factor: 1e9 };
    let kinetic = |v: &[f64]| 0.5 * v.iter().zip(&mass).map(|(v, m)| m * v * v).sum::<f64>();
    let mut ratio = f64::INFINITY;
    let window = window.max(1);
    for taken in (window..=max_steps).step_by(window as usize) {
        state.advance(structure, window, checks, &mut external)?;
        let stored = state.energy.stored().abs().max(f64::MIN_POSITIVE);
        ratio = kinetic(&state.velocity) / stored;
        if ratio <= tolerance {
            return Ok(taken);
        }
    }
    Err(TrackError::Diverged {
        time: state.time(),
        step: state.step,
        dof: 0,
        why: format!(
            "dynamic relaxation did not settle in {max_steps} steps: kinetic/stored energy {ratio:e} > {tolerance:e}"
        ),
    })
}

impl ExplicitState {
    /// At rest with initial displacements `u0` and velocities `v0`, time step `dt` [s].
    pub fn new(u0: Vec<f64>, v0: Vec<f64>, start_time: f64, dt: f64) -> Result<Self, TrackError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(TrackError::InvalidParameter { name: "time step [s]", value: dt, range: "finite and > 0" });
        }
        Ok(Self {
            pending_work: 0.0,
            steady_load: Vec::new(),
            displacement: u0,
            velocity: v0,
            step: 0,
            start_time,
            dt,
            energy: Energies::default(),
            history: Vec::new(),
            acceleration: Vec::new(),
            initial_energy: None,
            elastic: StoredEnergy::default(),
            segment_step: 0,
            last_dt: 0.0,
            work: Workspace::default(),
        })
    }

    /// Time t_n = t_s + (n − n_s)·Δt [s], counted in steps from the start of the current segment (t_s, n_s): the
    /// start time and step 0, or the start of the last [`Self::advance_interval`] call.
    pub fn time(&self) -> f64 {
        self.start_time + (self.step - self.segment_step) as f64 * self.dt
    }

    /// Take `steps` steps; `external(t, f)` adds the external forces at time t into f (zeroed before), to which the
    /// steady load ([`Self::steady_load`]) is added.
    pub fn advance<S: Structure>(
        &mut self,
        structure: &S,
        steps: u64,
        checks: Checks,
        mut external: impl FnMut(f64, &mut [f64]),
    ) -> Result<(), TrackError> {
        self.advance_observing(structure, steps, checks, |m, f| external(m.time, f))
    }

    /// [`Self::advance`] with the external-load closure seeing the state at each step ([`Moment`]).
    pub fn advance_observing<S: Structure>(
        &mut self,
        structure: &S,
        steps: u64,
        checks: Checks,
        mut external: impl FnMut(&Moment<'_>, &mut [f64]),
    ) -> Result<(), TrackError> {
        // The state's steady load goes into the set-up, so the node table serves it (handed to the run as an
        // argument, it would leave the table unused).
        let mut setup = Setup::of(structure)?;
        if !self.steady_load.is_empty() {
            setup = setup.with_steady_load(self.steady_load.clone())?;
        }
        let mut work = std::mem::take(&mut self.work);
        let result = self.run(structure, &setup, &[], steps, checks, &mut external, &mut work);
        self.work = work;
        result
    }

    /// Advance over one communication interval from `start` to `end` in `substeps` steps of `dt`, with the set-up,
    /// steady load and workspace the caller keeps (a model computes them once). `start` is the time the state is at
    /// and `end` ≈ start + substeps·dt, both counted exactly by the caller (`dt` is the interval's exact length over
    /// `substeps`, not the difference of the two rounded times, so equal intervals give equal steps); inside the
    /// interval t = start + k·dt, and after the call [`Self::time`] is exactly `end`: communication points carry no
    /// rounding drift. The step before the interval may have had another Δt; the velocity step across the change is
    /// ½(Δt_{n−½} + Δt_{n+½}), the central difference on a non-uniform grid.
    #[allow(clippy::too_many_arguments)] // the interval, what the caller keeps, and the load closure
    pub fn advance_interval<S: Structure>(
        &mut self,
        structure: &S,
        setup: &Setup,
        steady: &[f64],
        work: &mut Workspace,
        (start, end, dt): (f64, f64, f64),
        substeps: u64,
        checks: Checks,
        mut external: impl FnMut(&Moment<'_>, &mut [f64]),
    ) -> Result<(), TrackError> {
        if !(dt.is_finite() && dt > 0.0 && substeps > 0 && start.is_finite() && end > start) {
            return Err(TrackError::InvalidParameter {
                name: "communication interval's substep [s]",
                value: dt,
                range: "finite and > 0, in at least one substep, with an end after the start",
            });
        }
        self.start_time = start;
        self.segment_step = self.step;
        self.dt = dt;
        let result = self.run(structure, setup, steady, substeps, checks, &mut external, work);
        if result.is_ok() {
            self.start_time = end;
            self.segment_step = self.step;
        }
        result
    }

    /// The steps of an advance: checks the sizes, sizes the workspace and runs the structure on the current pool.
    #[allow(clippy::too_many_arguments)] // the set-up and what the caller keeps
    fn run<S: Structure>(
        &mut self,
        structure: &S,
        setup: &Setup,
        steady: &[f64],
        steps: u64,
        checks: Checks,
        external: &mut impl FnMut(&Moment<'_>, &mut [f64]),
        work: &mut Workspace,
    ) -> Result<(), TrackError> {
        let n = structure.dofs();
        if self.displacement.len() != n || self.velocity.len() != n {
            return Err(TrackError::InvalidParameter {
                name: "state length",
                value: self.displacement.len() as f64,
                range: "the structure's number of degrees of freedom",
            });
        }
        if setup.dofs() != n {
            return Err(TrackError::InvalidParameter {
                name: "set-up size (number of degrees of freedom)",
                value: setup.dofs() as f64,
                range: "the structure's number of degrees of freedom",
            });
        }
        if !steady.is_empty() && steady.len() != n {
            return Err(TrackError::InvalidParameter {
                name: "steady load length",
                value: steady.len() as f64,
                range: "0 or the structure's number of degrees of freedom",
            });
        }
        if !steady.is_empty() && !setup.steady.is_empty() {
            return Err(TrackError::InvalidParameter {
                name: "steady load length (the set-up carries one already)",
                value: steady.len() as f64,
                range: "0 with a set-up that carries its steady load (Setup::with_steady_load)",
            });
        }
        // Fixed degrees of freedom hold their velocity at zero (their inverse mass is zero in the set-up).
        for &d in &setup.fixed {
            self.velocity[d] = 0.0;
        }
        // The force vectors are zero between calls: every step's update zeroes each entry it reads, and a call ends
        // only after a whole step (a failed step leaves them dirty, so the workspace is cleared on failure).
        // They are zeroed here only when new or resized, which saves two passes over them per call.
        for v in [&mut work.internal, &mut work.external] {
            if v.len() != n {
                v.clear();
                v.resize(n, 0.0);
            }
            debug_assert!(v.iter().all(|&x| x == 0.0), "force vectors left non-zero by the last call");
        }
        // A parallel structure's call runs with the pool's other workers kept from sleeping between its regions.
        let result = if structure.parallel() {
            busy::with_workers_busy(|| self.steps(structure, setup, steady, steps, checks, external, work))
        } else {
            self.steps(structure, setup, steady, steps, checks, external, work)
        };
        if result.is_err() {
            *work = Workspace::default();
        }
        result
    }

    /// The steps with the work vectors set up: zeroed internal and external forces.
    #[allow(clippy::too_many_arguments)] // as `run`
    fn steps<S: Structure>(
        &mut self,
        structure: &S,
        setup: &Setup,
        steady: &[f64],
        steps: u64,
        checks: Checks,
        external: &mut impl FnMut(&Moment<'_>, &mut [f64]),
        work: &mut Workspace,
    ) -> Result<(), TrackError> {
        let n = structure.dofs();
        let (inverse, f_int, f_ext) = (&setup.inverse, &mut work.internal, &mut work.external);
        // The steady load is the set-up's or the caller's (`run` refuses both); the node table serves the update only
        // with the steady load it was made for.
        let (steady, table): (&[f64], (&[f64], &[f64])) = match (steady.is_empty(), setup.steady.is_empty()) {
            (true, false) => (&setup.steady, (&setup.nodes.inverse, &setup.nodes.steady_z)),
            (true, true) => (&[], (&setup.nodes.inverse, &[])),
            (false, _) => (steady, (&[], &[])),
        };
        let dashpots = &setup.dashpots;
        if self.history.len() != structure.history_len() {
            self.history = vec![0.0; structure.history_len()];
        }
        if self.acceleration.len() != n {
            self.acceleration = vec![0.0; n];
        }
        let alpha = structure.mass_damping();
        if !(alpha.is_finite() && alpha >= 0.0 && alpha * self.dt < 1.0) {
            return Err(TrackError::InvalidParameter {
                name: "mass damping α [1/s]",
                value: alpha,
                range: "finite, ≥ 0 and < 1/Δt",
            });
        }
        let mut before = vec![(0.0, 0.0); dashpots.len()]; // (u̇_{n−½}, F_ext) of each dashpot's degree of freedom
        let interval = checks.check_interval.max(1);
        for taken in 0..steps {
            let t = self.time();
            // Stored and kinetic energies are evaluated on the first step, on check steps and on the last step of
            // the call; in between they keep their last value (work and dissipation are accumulated every step).
            let last = taken + 1 == steps;
            let account = self.step == 0 || (self.step + 1).is_multiple_of(interval) || last;
            // The external forces first: a structure that fuses the update into its force loop updates nodes
            // before its loop ends. f_ext is zero here: allocated so, and zeroed by the update that read it.
            external(&Moment { time: t, displacement: &self.displacement, velocity: &self.velocity }, f_ext);
            let first = self.step == 0;
            // The velocity step ½(Δt_{n−½} + Δt_{n+½}) (Δt at a constant step, exactly; ½Δt on the first step) and
            // Δu_n = u_n − u_{n−1} = Δt_{n−½}·u̇_{n−½} (zero before the first step).
            let dt = self.dt;
            let (half, shift) = if first { (0.5 * dt, 0.0) } else { (0.5 * (self.last_dt + dt), self.last_dt) };
            for (b, &(d, _)) in before.iter_mut().zip(dashpots) {
                *b = (self.velocity[d], f_ext[d] + steady.get(d).copied().unwrap_or(0.0));
            }
            let update = NodeUpdate { pass: Pass { half, dt, shift, account, first, last, alpha } };
            let slices = UpdateSlices {
                u: &mut self.displacement,
                v: &mut self.velocity,
                acc: &mut self.acceleration,
                fe: f_ext,
                fi: f_int,
                w: inverse,
                steady,
                node_w: table.0,
                node_steady: table.1,
                loaded: setup.loaded.clone(),
            };
            let step = structure.forces_and_update(slices, &mut self.history, &update, account);
            let mut stored = match step.elastic {
                Some(e) => {
                    self.elastic = e;
                    e
                }
                None => self.elastic,
            };
            let friction = step.friction;
            stored.contact += friction.stored;
            // Damping forces join the internal ones (they are subtracted alike); their work over the step is the
            // power at u̇_{n−½} times Δt.
            let damping_power = step.damping_power + step.sums.damping;
            let (behind, mut ahead, mut kinetic) = (step.sums.behind, step.sums.ahead, step.sums.kinetic);
            let grounded = self.grounded_dashpot_correction(dashpots, &before, inverse, half, account && !first);
            ahead += dt * grounded.work;
            kinetic += grounded.kinetic;
            // Trapezoid ½(F_{n−1} + F_n)·Δu_n = (the pending ½F_{n−1}·Δu_n) + ½F_n·Δu_n; ½F_n·Δu_{n+1} is pending.
            let work = self.pending_work + 0.5 * behind;
            self.pending_work = 0.5 * ahead;
            let kinetic = if account { kinetic } else { self.energy.kinetic };
            self.energy = Energies {
                kinetic,
                strain: stored.strain,
                hourglass: stored.hourglass,
                contact: stored.contact,
                external_work: self.energy.external_work + work,
                dissipated: self.energy.dissipated + shift * damping_power + friction.dissipated + grounded.dissipated,
            };
            let initial =
                *self.initial_energy.get_or_insert(kinetic + stored.strain + stored.hourglass + stored.contact);
            self.step += 1;
            self.last_dt = dt;
            let check_step = self.step.is_multiple_of(interval);
            if check_step {
                self.check(initial, checks)?;
            }
            // A scan of the unloaded forces costs a pass over memory (1.4% of a paper-class step if it ran at the end
            // of every 7-substep call), so it runs at the check steps, and in debug builds at every call's end too.
            if (check_step || (cfg!(debug_assertions) && last))
                && let Some((dof, value)) = setup.load_outside(f_ext)
            {
                return Err(TrackError::UnloadedDof {
                    dof,
                    value,
                    time: t,
                    step: self.step - 1,
                    loaded: setup.loaded.clone(),
                });
            }
        }
        Ok(())
    }

    /// The time-centred grounded dashpots: the update has taken u̇* = u̇_{n−½} + h·a without them; with
    /// m(u̇_{n+½} − u̇_{n−½}) = h·(F − c·ū̇), ū̇ = (u̇_{n−½} + u̇_{n+½})/2, the velocity is
    /// u̇_{n+½} = (u̇* − β·u̇_{n−½})/(1 + β), β = h·c/(2m), and the displacement moves by Δt times the change.
    /// `before` holds each degree of freedom's (u̇_{n−½}, F_ext).
    fn grounded_dashpot_correction(
        &mut self,
        dashpots: &[(usize, f64)],
        before: &[(f64, f64)],
        inverse: &[f64],
        h: f64,
        kinetic: bool,
    ) -> GroundedCorrection {
        let mut out = GroundedCorrection::default();
        for (&(d, c), &(old, external)) in dashpots.iter().zip(before) {
            let w = inverse[d];
            if w == 0.0 || c == 0.0 {
                continue;
            }
            let beta = 0.5 * h * c * w;
            let free = self.velocity[d];
            let new = (free - beta * old) / (1.0 + beta);
            self.velocity[d] = new;
            self.displacement[d] += self.dt * (new - free);
            self.acceleration[d] = (new - old) / h;
            let mean = 0.5 * (old + new);
            out.dissipated += h * c * mean * mean;
            out.work += external * (new - free);
            if kinetic {
                out.kinetic += 0.5 / w * old * (new - free);
            }
        }
        out
    }

    fn check(&self, initial: f64, checks: Checks) -> Result<(), TrackError> {
        let worst = |values: &[f64]| {
            values
                .iter()
                .enumerate()
                .map(|(i, x)| (i, if x.is_finite() { x.abs() } else { f64::INFINITY }))
                .fold((0, 0.0), |b, c| if c.1 > b.1 { c } else { b })
        };
        let (dof, size) = worst(&self.displacement);
        if !size.is_finite() {
            return Err(TrackError::Diverged {
                time: self.time(),
                step: self.step,
                dof,
                why: "non-finite displacement".into(),
            });
        }
        let e = &self.energy;
        let stored = e.kinetic + e.stored();
        let scale = e.external_work.abs() + initial.abs();
        if stored > checks.blow_up_factor * scale.max(f64::MIN_POSITIVE) {
            let (dof, _) = worst(&self.velocity);
            return Err(TrackError::Diverged {
                time: self.time(),
                step: self.step,
                dof,
                why: format!(
                    "energy blow-up: kinetic + internal = {stored:e} J, {:.0}× the external work plus initial energy {scale:e} J \
(time step {:e} s too large for the stable limit?)",
                    stored / scale.max(f64::MIN_POSITIVE),
                    self.dt
                ),
            });
        }
        Ok(())
    }
}
