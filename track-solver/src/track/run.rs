//! The one public way to run a slab track: an immutable model, a state and a workspace kept apart (the split of
//! rapier's `PhysicsPipeline` and of the FMI Reference FMUs' `setFMUState`, where the saved state is the model's data,
//! not the instance).
//!
//! - [`TrackModel`]: the mesh, links and parameters ([`SlabTrack`]), the variant's subgrade surface and rail
//!   irregularity (fixed while a variant runs: the preload is what moves the surface), and the step's set-up
//!   (inverse masses, fixed degrees of freedom, rail-end dashpots, gravity as the steady load, the concrete's node
//!   table: [`crate::integrator::Setup`]), all computed once. Shared by reference: nothing in it changes while it
//!   runs.
//! - [`TrackState`]: everything that evolves — displacements, velocities, friction history, the energy account and
//!   the clock. `Clone` and serialisable, nothing else; a clone or a deserialised copy continues bitwise.
//! - [`Workspace`]: the force vectors a call reuses; never saved, never cloned.
//!
//! [`TrackModel::advance`] covers a communication interval h in n equal substeps Δt = h/n, n the smallest count with
//! Δt ≤ the model's largest substep (a safety factor times the stable step 2/ω_max). The clock counts communication
//! points in whole picoseconds from the start time, t = t0 + k/10¹² s (k an integer, the division correctly
//! rounded), so every communication point is hit exactly whatever the sequence of h: one interval of 1e-4 s and ten
//! of 1e-5 s end at the same time to the last bit. An h is resolved to the picosecond (an h of 1/3 ms runs as
//! 333 333 333 ps). Across a change of Δt the central difference takes the velocity step ½(Δt_{n−½} + Δt_{n+½}).
//!
//! [`TrackModel::build`] is the one way from parameters to a runnable track: the variant's start state (gravity
//! equilibrium, or the implicit preload and, for Model-B, the settling into the voids) wrapped in a model.
//!
//! The external-load closure sees the time and the state (u_n, u̇_{n−½}) at every substep ([`Moment`]), which is
//! what a wheel–rail contact evaluated at the fine step needs; it adds its loads to a zeroed vector, on top of
//! gravity. It loads the rails only (a load on the concrete is an error, [`TrackError::UnloadedDof`]), so the node
//! update skips the concrete's external forces ([`Setup::with_loaded_dofs`]).

use wheel_rail::heave::HeaveShape;

use super::model::SlabTrack;
use super::params::TrackParameters;
use super::preload::{self, ExplicitControls};
use super::statics::{Equilibrium, StaticSolver};
use super::variants::{InitialState, Variant};
use crate::clock::Clock;
use crate::error::TrackError;
use crate::integrator::{self, Checks, Energies, ExplicitState, Moment, Setup, Structure, stable_step};

/// How a model is run: the substep's share of the stable step and the integrator's checks.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunControls {
    /// Largest substep as a fraction of the stable step 2/ω_max (0.9, as every explicit run of this crate).
    pub safety: f64,
    /// The integrator's divergence checks ([`Checks`]; the energy blow-up factor is relative to the work done, and a
    /// preloaded track starts with stored energy, so the default here is 1e6 as in the paper-class run).
    pub checks: Checks,
}

impl RunControls {
    /// Refuse a safety factor outside (0, 1).
    fn check(&self) -> Result<(), TrackError> {
        if !(self.safety.is_finite() && self.safety > 0.0 && self.safety < 1.0) {
            return Err(TrackError::InvalidParameter {
                name: "substep safety factor",
                value: self.safety,
                range: "(0, 1)",
            });
        }
        Ok(())
    }
}

impl Default for RunControls {
    fn default() -> Self {
        Self { safety: 0.9, checks: Checks { check_interval: 100, blow_up_factor: 1e6 } }
    }
}

/// A track ready to run: model data only (module documentation).
#[derive(Debug, Clone)]
pub struct TrackModel {
    track: SlabTrack,
    variant: Variant,
    rail_irregularity: [Vec<f64>; 2],
    setup: Setup,
    stable_step: f64,
    controls: RunControls,
}

/// Everything of a run that evolves (module documentation).
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct TrackState {
    explicit: ExplicitState,
    clock: Clock,
    /// Degrees of freedom of the model it belongs to (checked on every call).
    dofs: usize,
}

/// The vectors a call reuses; never saved, never cloned ([`integrator::Workspace`]).
#[derive(Debug, Default, Clone)]
pub struct Workspace {
    explicit: integrator::Workspace,
}

/// What one [`TrackModel::advance`] did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Advanced {
    /// Substeps taken.
    pub substeps: u64,
    /// Their length Δt [s].
    pub dt: f64,
    /// Time at the end, the next communication point [s].
    pub time: f64,
}

impl TrackModel {
    /// The model of `initial` (a variant from [`super::variants::variants`], or any state of the track) on `track`:
    /// its subgrade surface goes on the track, its displacements and friction history into the returned state, at
    /// rest at time `start_time`.
    pub fn new(
        mut track: SlabTrack,
        initial: &InitialState,
        start_time: f64,
        controls: RunControls,
    ) -> Result<(Self, TrackState), TrackError> {
        let n = track.dofs();
        if initial.displacement.len() != n || initial.surface.len() != track.support.len() {
            return Err(TrackError::InvalidParameter {
                name: "initial state size (degrees of freedom)",
                value: initial.displacement.len() as f64,
                range: "the track's number of degrees of freedom (a state of another mesh?)",
            });
        }
        for r in 0..2 {
            if initial.rail_irregularity[r].len() != track.rails[r].nodes() {
                return Err(TrackError::InvalidParameter {
                    name: "rail irregularity size (rail nodes)",
                    value: initial.rail_irregularity[r].len() as f64,
                    range: "the rail's number of nodes",
                });
            }
        }
        controls.check()?;
        if !start_time.is_finite() {
            return Err(TrackError::InvalidParameter { name: "start time [s]", value: start_time, range: "finite" });
        }
        initial.apply_surface(&mut track);
        let stable = stable_step(&track);
        let setup = rail_loaded_setup(&track)?;
        let mut explicit = ExplicitState::new(initial.displacement.clone(), vec![0.0; n], start_time, stable)?;
        explicit.history.clone_from(&initial.history);
        let model = Self {
            variant: initial.variant,
            rail_irregularity: initial.rail_irregularity.clone(),
            setup,
            stable_step: stable,
            controls,
            track,
        };
        Ok((model, TrackState { explicit, clock: Clock::at(start_time), dofs: n }))
    }

    /// The model of `track` in the state an explicit run left it — the explicit preload ([`preload::explicit`]) or
    /// the settling ([`preload::settle`]) — continuing that run: its displacements, velocities, friction history,
    /// energy account and time (the clock starts there). The track's surface is the variant's (Model-C's heave, or
    /// Model-B's voids); `variant` names it and `rail_irregularity` holds Model-A's imported geometry (none: zeros).
    /// The state's own steady load, if any, is dropped: the model's gravity takes its place.
    pub fn continuing(
        track: SlabTrack,
        variant: Variant,
        mut explicit: ExplicitState,
        controls: RunControls,
    ) -> Result<(Self, TrackState), TrackError> {
        let n = track.dofs();
        if explicit.displacement.len() != n || explicit.velocity.len() != n {
            return Err(TrackError::InvalidParameter {
                name: "explicit state size (degrees of freedom)",
                value: explicit.displacement.len() as f64,
                range: "the track's number of degrees of freedom",
            });
        }
        controls.check()?;
        explicit.steady_load = Vec::new();
        let start = explicit.time();
        let model = Self {
            variant,
            rail_irregularity: std::array::from_fn(|r| vec![0.0; track.rails[r].nodes()]),
            setup: rail_loaded_setup(&track)?,
            stable_step: stable_step(&track),
            controls,
            track,
        };
        Ok((model, TrackState { explicit, clock: Clock::at(start), dofs: n }))
    }

    /// Build the track of `parameters` and bring it into the start state of `variant` under `heave` (required for
    /// Models A, B and C, ignored for no frost): the one way to a runnable track. No frost: the gravity equilibrium by a static solve. Models A, B, C:
    /// the implicit preload in two heave increments to 1e-6 of the largest load ([`super::variants::variants`]), and
    /// for Model-B the settling of the plate into the imported voids under gravity ([`preload::settle`], the
    /// explicit preload's default controls). The heave must lie inside the model (checked first).
    pub fn build(
        parameters: &TrackParameters,
        variant: Variant,
        heave: Option<&dyn HeaveShape>,
        start_time: f64,
        controls: RunControls,
    ) -> Result<(Self, TrackState), TrackError> {
        let (track, initial) = Self::start_state(parameters, variant, heave)?;
        Self::new(track, &initial, start_time, controls)
    }

    /// The work of [`Self::build`] before the model is wrapped: the built track and the variant's start state (what a
    /// preload cache keeps).
    pub fn start_state(
        parameters: &TrackParameters,
        variant: Variant,
        heave: Option<&dyn HeaveShape>,
    ) -> Result<(SlabTrack, InitialState), TrackError> {
        let mut track = SlabTrack::new(parameters)?;
        let initial = match (variant, heave) {
            (Variant::NoFrost, _) => {
                let solver = StaticSolver::new(&track)?;
                let gravity = solver.solve(&track, &track.gravity_loads(), &Equilibrium::at_rest(&track), 1e-9)?;
                InitialState::no_frost(&track, &gravity)
            }
            (_, None) => {
                return Err(TrackError::InvalidParameter {
                    name: "heave (none given for a frost variant)",
                    value: f64::NAN,
                    range: "a heave shape for Models A, B and C",
                });
            }
            (_, Some(heave)) => {
                preload::check_heave(&track, heave)?;
                let [_, a, b, c] = super::variants::variants(&mut track, heave, 2, 1e-6)?;
                match variant {
                    Variant::ModelA => a,
                    Variant::ModelC => c,
                    _ => {
                        log::info!("settling Model-B's plates into the imported voids");
                        b.apply_surface(&mut track);
                        let settle = ExplicitControls::default();
                        let n = track.dofs();
                        let dt = settle.safety * stable_step(&track);
                        let mut state = ExplicitState::new(b.displacement.clone(), vec![0.0; n], 0.0, dt)?;
                        state.steady_load = track.gravity_loads();
                        state.history.clone_from(&b.history);
                        preload::settle(&track, &mut state, &settle)?;
                        InitialState { displacement: state.displacement, history: state.history, ..b }
                    }
                }
            }
        };
        Ok((track, initial))
    }

    /// The same model with the explicit step's element loop run in parallel on the current rayon pool (or not);
    /// results are bitwise the same either way.
    pub fn with_parallel(mut self, parallel: bool) -> Self {
        self.track.solid.parallel = parallel;
        self
    }

    /// The track (mesh, links, parameters, the variant's surface).
    pub fn track(&self) -> &SlabTrack {
        &self.track
    }

    /// The variant it runs.
    pub fn variant(&self) -> Variant {
        self.variant
    }

    /// The variant's vertical rail irregularity per node of rail `r` [m] (added to the rail where wheels meet it).
    pub fn rail_irregularity(&self, r: usize) -> &[f64] {
        &self.rail_irregularity[r]
    }

    /// The stable step 2/ω_max [s] ([`stable_step`]).
    pub fn stable_step(&self) -> f64 {
        self.stable_step
    }

    /// The largest substep, safety × the stable step [s].
    pub fn max_substep(&self) -> f64 {
        self.controls.safety * self.stable_step
    }

    /// The substeps an interval `h` [s] takes: the smallest n with h/n ≤ [`Self::max_substep`] ([`Clock::interval`]).
    pub fn substeps(&self, h: f64) -> Result<u64, TrackError> {
        crate::clock::substeps(h, self.max_substep())
    }

    /// Advance `state` over the communication interval `h` [s] (module documentation). `loads` adds the external
    /// loads at each substep (beside gravity) into a zeroed vector, seeing the time and the state; it may load the
    /// rails' degrees of freedom only ([`TrackError::UnloadedDof`] otherwise). On failure the
    /// state is where the failing substep left it and the error names the time, the step and the place.
    pub fn advance(
        &self,
        state: &mut TrackState,
        work: &mut Workspace,
        h: f64,
        loads: impl FnMut(&Moment<'_>, &mut [f64]),
    ) -> Result<Advanced, TrackError> {
        if state.dofs != self.track.dofs() {
            return Err(TrackError::InvalidParameter {
                name: "state size (degrees of freedom)",
                value: state.dofs as f64,
                range: "the model's number of degrees of freedom (a state of another model?)",
            });
        }
        let i = state.clock.interval(h, self.max_substep())?;
        let interval = (i.start, i.end, i.dt);
        state.explicit.advance_interval(
            &self.track,
            &self.setup,
            &[],
            &mut work.explicit,
            interval,
            i.substeps,
            self.controls.checks,
            loads,
        )?;
        state.clock.finish(&i);
        Ok(Advanced { substeps: i.substeps, dt: i.dt, time: i.end })
    }
}

/// The step's set-up of `track` with its external loads on the rails alone (module documentation) and gravity as
/// its steady load.
fn rail_loaded_setup(track: &SlabTrack) -> Result<Setup, TrackError> {
    Setup::of(track)?.with_loaded_dofs(track.rail_dofs())?.with_steady_load(track.gravity_loads())
}

impl TrackState {
    /// Time of the last communication point [s].
    pub fn time(&self) -> f64 {
        self.clock.time()
    }

    /// Displacements u [m, rad] (degrees of freedom as [`SlabTrack`] numbers them).
    pub fn displacement(&self) -> &[f64] {
        &self.explicit.displacement
    }

    /// Velocities u̇_{n−½} [m/s, rad/s] of the last substep.
    pub fn velocity(&self) -> &[f64] {
        &self.explicit.velocity
    }

    /// Accelerations of the last substep [m/s², rad/s²] (empty before the first).
    pub fn acceleration(&self) -> &[f64] {
        &self.explicit.acceleration
    }

    /// Friction history (the interfaces' sticking-spring states).
    pub fn history(&self) -> &[f64] {
        &self.explicit.history
    }

    /// The energy account since the start [J].
    pub fn energy(&self) -> Energies {
        self.explicit.energy
    }

    /// Substeps taken since the start.
    pub fn substeps(&self) -> u64 {
        self.explicit.step
    }

    /// Degrees of freedom.
    pub fn dofs(&self) -> usize {
        self.dofs
    }
}
