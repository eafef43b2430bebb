//! The quasi-static frost-heave preload (paper §2.3) by two independent methods, and the profiles the paper
//! compares (Figure 8): the rail's vertical deformation and the foundation plate's longitudinal stress along x.
//!
//! Both methods load in the same order: gravity on the flat subgrade, then the heave raised on the subgrade surface
//! with gravity acting. (a) Explicit: central difference; gravity settled with relaxation damping (mass-proportional
//! α and contact dashpots ζ on the closed interface springs); then the heave ramped by a smooth step
//! r(τ) = 3τ² − 2τ³ over the ramp time with the mass-proportional damping off (`ramp_mass_damping`, 0) — it would
//! drag the track behind the rising ground and make the friction slip off the quasi-static path — and the subgrade
//! dashpots acting on the velocity relative to the rising ground; then held with α on until the kinetic energy is at
//! most `kinetic_tolerance` × the stored energy *and* the largest out-of-balance force is at most
//! `residual_tolerance` × the largest load (the energy ratio alone is a weak criterion for slow creeping modes).
//! (b) Implicit: gravity, then the heave in equal increments, each a static solve ([`super::statics`]).
//! Friction makes the end state depend on the path: the faster the ramp, the more the dynamics let the interfaces
//! slip where a static path would stick (measured: [`ExplicitControls::ramp_time`]).
//!
//! A heave must lie inside the model: its elevation at both model ends must be zero (else the flat ends would not
//! be a valid boundary), which is checked before any work.

use wheel_rail::heave::HeaveShape;

use super::forces::Relaxed;
use super::model::{Component, SlabTrack};
use super::predictor::{CoarseTrack, StatusPredictor};
use super::relaxation::Relaxation;
use super::statics::{Equilibrium, StaticSolver};
use crate::error::TrackError;
use crate::integrator::{Checks, ExplicitState, Structure};
use crate::rail::RAIL_DOFS;

/// Controls of the explicit preload.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExplicitControls {
    /// Time step as a fraction of the stable limit 2/ω_max (0.9).
    pub safety: f64,
    /// Mass-proportional damping α [1/s] (200: near critical for the plates' bending on the subgrade, ≈ 30 Hz).
    pub mass_damping: f64,
    /// Contact damping ratio ζ of the closed interface springs (0.5).
    pub contact_damping: f64,
    /// Heave ramp duration [s] (0.4). Measured on the coarse four-plate track, 10 m / 10 mm: largest plate-stress
    /// difference from the implicit (static-path) preload 6.3% with a 0.05 s ramp, 4.8% with 0.2 s, 1.4% with 0.4 s.
    pub ramp_time: f64,
    /// Mass-proportional damping while the heave rises [1/s] (0).
    pub ramp_mass_damping: f64,
    /// Gravity ramp duration [s] (0: gravity at once; a 0.05 s ramp changed the heaved state by < 1e-5).
    pub gravity_ramp_time: f64,
    /// Kinetic / stored energy at convergence (1e-4, issue 4).
    pub kinetic_tolerance: f64,
    /// Largest out-of-balance force / largest load at convergence (1e-3).
    pub residual_tolerance: f64,
    /// Steps between convergence checks (200).
    pub check_interval: u64,
    /// Give up after this many steps per phase (2e6).
    pub max_steps: u64,
}

impl Default for ExplicitControls {
    fn default() -> Self {
        Self {
            safety: 0.9,
            mass_damping: 200.0,
            contact_damping: 0.5,
            ramp_time: 0.4,
            ramp_mass_damping: 0.0,
            gravity_ramp_time: 0.0,
            kinetic_tolerance: 1e-4,
            residual_tolerance: 1e-3,
            check_interval: 200,
            max_steps: 2_000_000,
        }
    }
}

/// What the explicit preload did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExplicitReport {
    /// Time step [s].
    pub dt: f64,
    /// Steps of the gravity phase and of the heave phase.
    pub steps: [u64; 2],
    /// Kinetic / stored energy at the end.
    pub kinetic_ratio: f64,
    /// Largest out-of-balance force / largest load at the end.
    pub residual_ratio: f64,
}

/// Check that `heave` vanishes at both ends of the model.
pub fn check_heave(track: &SlabTrack, heave: &dyn HeaveShape) -> Result<(), TrackError> {
    for x in [0.0, track.layout.length] {
        let z = heave.elevation(x);
        if !z.is_finite() || z.abs() > 1e-12 {
            return Err(TrackError::InvalidParameter {
                name: "heave elevation at a model end [m] (heave larger than the model?)",
                value: z,
                range: "0: the heave must lie inside the model [0, length]",
            });
        }
    }
    Ok(())
}

/// The implicit preload: gravity, then the heave in `increments` equal steps, each converged to `tolerance`
/// (largest out-of-balance force / largest load), with the contact status predicted as
/// [`StatusPredictor::for_track`] chooses. Returns the gravity and the heaved equilibria; leaves the heave on the
/// track's surface.
pub fn implicit(
    track: &mut SlabTrack,
    heave: &dyn HeaveShape,
    increments: usize,
    tolerance: f64,
) -> Result<(Equilibrium, Equilibrium), TrackError> {
    let predictor = StatusPredictor::for_track(track);
    implicit_with(track, heave, increments, tolerance, predictor)
}

/// [`implicit`] with the heave increments' first contact status taken as `predictor` says ([`super::predictor`]).
pub fn implicit_with(
    track: &mut SlabTrack,
    heave: &dyn HeaveShape,
    increments: usize,
    tolerance: f64,
    predictor: StatusPredictor,
) -> Result<(Equilibrium, Equilibrium), TrackError> {
    check_heave(track, heave)?;
    if increments == 0 {
        return Err(TrackError::InvalidParameter { name: "heave increments", value: 0.0, range: "≥ 1" });
    }
    // The prediction (a coarse track's whole preload) and the fine solver's analysis are independent: run together.
    let coarse = match predictor {
        StatusPredictor::Previous => None,
        StatusPredictor::Coarse(mesh) => {
            Some(CoarseTrack::new(track, &mesh, |coarse| heave_elevations(coarse, heave))?)
        }
    };
    // The same path on the coarse track, its status at the end of every load step.
    let coarse_path = |coarse: &mut SlabTrack, target: &[f64]| {
        let solver = StaticSolver::new(coarse)?;
        heave_path(coarse, &solver, target, increments, tolerance, &[]).map(|(_, _, status)| status)
    };
    let (predicted, solver) = rayon::join(
        || coarse.map_or(Ok(Vec::new()), |c| c.predicted_status(track, coarse_path)),
        || StaticSolver::new(track),
    );
    let target = heave_elevations(track, heave);
    let (settled, state, _) = heave_path(track, &solver?, &target, increments, tolerance, &predicted?)?;
    Ok((settled, state))
}

/// The heave's elevation at each support node of `track` [m].
pub(super) fn heave_elevations(track: &SlabTrack, heave: &dyn HeaveShape) -> Vec<f64> {
    track.support.iter().map(|s| heave.elevation(track.solid.coordinates[s.node][0])).collect()
}

/// The implicit load path of `track` with its `solver`: gravity on the flat subgrade, then the heave (elevations
/// `target` at the support nodes) in `increments` equal steps. With
/// `predicted` (the status at the end of gravity and of each increment, from a coarser mesh: [`super::predictor`]),
/// increment k starts from the predicted status where the heave has changed the prediction (at increment k or
/// before), and from the status of the previous equilibrium elsewhere. Returns the gravity and the heaved equilibria (the
/// latter with the iterations and factorisations of all heave increments) and the contact status at the end of
/// gravity and of each increment.
pub(super) fn heave_path(
    track: &mut SlabTrack,
    solver: &StaticSolver,
    target: &[f64],
    increments: usize,
    tolerance: f64,
    predicted: &[Vec<bool>],
) -> Result<(Equilibrium, Equilibrium, Vec<Vec<bool>>), TrackError> {
    track.set_surface(|_| 0.0);
    let loads = track.gravity_loads();
    let settled = solver.solve(track, &loads, &Equilibrium::at_rest(track), tolerance)?;
    let mut state = settled.clone();
    let (mut iterations, mut factorisations) = (0, 0);
    let mut status = vec![track.contact_status(&settled.displacement)];
    for step in 1..=increments {
        let r = step as f64 / increments as f64;
        for (s, z) in track.surface.iter_mut().zip(target) {
            *s = r * z;
        }
        let start = predicted.get(step).map(|after| {
            let mut status = track.contact_status(&state.displacement);
            for (c, s) in status.iter_mut().enumerate() {
                if predicted[1..=step].iter().any(|p| p[c] != predicted[0][c]) {
                    *s = after[c];
                }
            }
            status
        });
        state = solver.solve_predicted(track, &loads, &state, tolerance, start.as_deref())?;
        iterations += state.iterations;
        factorisations += state.factorisations;
        status.push(track.contact_status(&state.displacement));
    }
    state.iterations = iterations;
    state.factorisations = factorisations;
    Ok((settled, state, status))
}

/// Kinetic/stored energy and residual/load of an explicit state.
fn convergence(track: &SlabTrack, state: &ExplicitState, loads: &[f64], scratch: &mut [f64]) -> (f64, f64) {
    let masses = &track.masses;
    let kinetic: f64 = 0.5 * state.velocity.iter().zip(masses).map(|(v, m)| m * v * v).sum::<f64>();
    let stored = track.internal_forces(&state.displacement, scratch);
    let mut history = state.history.clone();
    if history.len() == track.history_len() {
        track.add_history_forces(&state.displacement, &mut history, scratch);
    }
    let load = loads.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(f64::MIN_POSITIVE);
    let residual = loads.iter().zip(scratch.iter()).fold(0.0f64, |m, (f, g)| m.max((f - g).abs()));
    (kinetic / (stored.strain + stored.hourglass + stored.contact).abs().max(f64::MIN_POSITIVE), residual / load)
}

/// The explicit preload (see the module documentation), with the controls' relaxation damping
/// ([`super::relaxation`]). Leaves the heave on the track's surface. The returned state carries gravity as its steady load
/// ([`ExplicitState::steady_load`]), so a run continued from it adds only its own loads.
pub fn explicit(
    track: &mut SlabTrack,
    heave: &dyn HeaveShape,
    controls: &ExplicitControls,
) -> Result<(ExplicitState, ExplicitReport), TrackError> {
    check_heave(track, heave)?;
    let mut relaxation = Relaxation {
        mass_damping: controls.mass_damping,
        contact_damping: controls.contact_damping,
        surface_rate: Vec::new(),
    };
    track.set_surface(|_| 0.0);
    let n = track.dofs();
    let dt = controls.safety * crate::integrator::stable_step(&*track);
    let loads = track.gravity_loads();
    let mut state = ExplicitState::new(vec![0.0; n], vec![0.0; n], 0.0, dt)?;
    state.steady_load = loads.clone();
    let checks = Checks { check_interval: controls.check_interval, blow_up_factor: 1e6 };
    let mut scratch = vec![0.0; n];
    let target: Vec<f64> = track.support.iter().map(|s| heave.elevation(track.solid.coordinates[s.node][0])).collect();
    let mut steps = [0u64; 2];
    let mut ratios = (f64::INFINITY, f64::INFINITY);
    let result = (|| {
        for phase in 0..2 {
            let start = state.step;
            let ramp_steps = if phase == 1 { (controls.ramp_time / dt).ceil() as u64 } else { 0 };
            loop {
                let taken = state.step - start;
                if phase == 1 {
                    let tau = ((taken as f64) / ramp_steps.max(1) as f64).min(1.0);
                    let r = tau * tau * (3.0 - 2.0 * tau);
                    for (s, z) in track.surface.iter_mut().zip(&target) {
                        *s = r * z;
                    }
                    // The ground's rate, for the subgrade dashpots, and the damping of the ramp.
                    let rate = if tau < 1.0 { 6.0 * tau * (1.0 - tau) / controls.ramp_time } else { 0.0 };
                    relaxation.surface_rate = target.iter().map(|z| rate * z).collect();
                    relaxation.mass_damping =
                        if tau < 1.0 { controls.ramp_mass_damping } else { controls.mass_damping };
                }
                let weight = if phase == 0 && controls.gravity_ramp_time > 0.0 {
                    let tau = ((taken as f64) * dt / controls.gravity_ramp_time).min(1.0);
                    tau * tau * (3.0 - 2.0 * tau)
                } else {
                    1.0
                };
                // Gravity is the steady load; while it is ramped the closure takes back the part not yet applied.
                let relaxed = Relaxed { track: &*track, relaxation: &relaxation };
                state.advance(&relaxed, controls.check_interval, checks, |_, f| {
                    if weight < 1.0 {
                        for (f, l) in f.iter_mut().zip(&loads) {
                            *f = (weight - 1.0) * l;
                        }
                    }
                })?;
                let gravity_steps = if phase == 0 { (controls.gravity_ramp_time / dt).ceil() as u64 } else { 0 };
                if taken >= ramp_steps.max(gravity_steps) {
                    ratios = convergence(track, &state, &loads, &mut scratch);
                    if ratios.0 <= controls.kinetic_tolerance && ratios.1 <= controls.residual_tolerance {
                        break;
                    }
                }
                if taken > controls.max_steps {
                    return Err(TrackError::Diverged {
                        time: state.time(),
                        step: state.step,
                        dof: 0,
                        why: format!(
                            "explicit preload ({}) did not settle in {} steps: kinetic/stored {:e}, residual/load {:e}",
                            if phase == 0 { "gravity" } else { "heave" },
                            controls.max_steps,
                            ratios.0,
                            ratios.1
                        ),
                    });
                }
            }
            steps[phase] = state.step - start;
        }
        Ok(())
    })();
    result?;
    Ok((state, ExplicitReport { dt, steps, kinetic_ratio: ratios.0, residual_ratio: ratios.1 }))
}

/// Relaxes `state` under its steady load ([`ExplicitState::steady_load`], gravity) on the track's present subgrade
/// surface to equilibrium, with the controls' damping (`mass_damping`, `contact_damping`) and both convergence
/// criteria of the explicit preload (`kinetic_tolerance` and `residual_tolerance`, checked every `check_interval`
/// steps, at most `max_steps`). For a start that is not in equilibrium before a run: Model-B's state G over the
/// imported voids ([`super::variants`]), where gravity settles the unsupported plate into them. Returns the steps
/// taken and the two ratios reached.
pub fn settle(
    track: &SlabTrack,
    state: &mut ExplicitState,
    controls: &ExplicitControls,
) -> Result<(u64, (f64, f64)), TrackError> {
    let n = track.dofs();
    if state.steady_load.len() != n {
        return Err(TrackError::InvalidParameter {
            name: "settled state's steady load length",
            value: state.steady_load.len() as f64,
            range: "the track's number of degrees of freedom (the gravity loads)",
        });
    }
    let relaxation = Relaxation {
        mass_damping: controls.mass_damping,
        contact_damping: controls.contact_damping,
        surface_rate: Vec::new(),
    };
    let relaxed = Relaxed { track, relaxation: &relaxation };
    let loads = state.steady_load.clone();
    let checks = Checks { check_interval: controls.check_interval, blow_up_factor: 1e6 };
    let mut scratch = vec![0.0; n];
    let start = state.step;
    loop {
        state.advance(&relaxed, controls.check_interval, checks, |_, _| {})?;
        let ratios = convergence(track, state, &loads, &mut scratch);
        if ratios.0 <= controls.kinetic_tolerance && ratios.1 <= controls.residual_tolerance {
            return Ok((state.step - start, ratios));
        }
        if state.step - start > controls.max_steps {
            return Err(TrackError::Diverged {
                time: state.time(),
                step: state.step,
                dof: 0,
                why: format!(
                    "settling did not converge in {} steps: kinetic/stored {:e}, residual/load {:e}",
                    controls.max_steps, ratios.0, ratios.1
                ),
            });
        }
    }
}

/// Profiles along the track of a (preloaded) state.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Profiles {
    /// Rail node positions [m].
    pub rail_x: Vec<f64>,
    /// Vertical displacement of rail 0 at its nodes [m].
    pub rail_vertical: Vec<f64>,
    /// Element-centre positions of the plate's centre-line row [m].
    pub plate_x: Vec<f64>,
    /// Longitudinal stress σ_xx at the plate's top surface along its centre line [Pa].
    pub plate_stress: Vec<f64>,
    /// Support-node positions on the centre line [m].
    pub gap_x: Vec<f64>,
    /// Gap between the plate bottom and the subgrade surface on the centre line [m] (0 in contact).
    pub gap: Vec<f64>,
}

impl SlabTrack {
    /// The paper's comparison profiles (Figure 8) and the gap profile of displacements `u`.
    pub fn profiles(&self, u: &[f64]) -> Profiles {
        let off = self.rail_offset(0);
        let rail_vertical = (0..self.rails[0].nodes()).map(|i| u[off + RAIL_DOFS * i + 2]).collect();
        // The plate element row next to y = 0 (its lower side), in the top layer.
        let top = self.parameters.plate.depth;
        let (u3, _) = u[..3 * self.solid.nodes()].as_chunks::<3>();
        let mut plate = Vec::new();
        for (e, nodes) in self.solid.connectivity().iter().enumerate() {
            let n0 = nodes[0] as usize;
            if !matches!(self.component[n0], Component::Plate(_)) {
                continue;
            }
            let (c0, c6) = (self.solid.coordinates[n0], self.solid.coordinates[nodes[6] as usize]);
            if (c6[1]).abs() < 1e-9 && (c6[2] - top).abs() < 1e-9 {
                let stress = self.solid.stress_at(e, [0.0, 0.0, 1.0], u3);
                plate.push((0.5 * (c0[0] + c6[0]), stress[0]));
            }
        }
        plate.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut gaps: Vec<(f64, f64)> = self
            .support
            .iter()
            .enumerate()
            .filter(|(_, s)| self.solid.coordinates[s.node][1].abs() < 1e-9)
            .map(|(i, s)| (self.solid.coordinates[s.node][0], self.support_gap_of(u, i).max(0.0)))
            .collect();
        gaps.sort_by(|a, b| a.0.total_cmp(&b.0));
        Profiles {
            rail_x: self.rails[0].x.clone(),
            rail_vertical,
            plate_x: plate.iter().map(|p| p.0).collect(),
            plate_stress: plate.iter().map(|p| p.1).collect(),
            gap_x: gaps.iter().map(|g| g.0).collect(),
            gap: gaps.iter().map(|g| g.1).collect(),
        }
    }
}
