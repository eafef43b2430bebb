//! The slab track as an FMI 2.0 co-simulation model — the only module that sees the export layer.
//!
//! Initialisation (`fmi2ExitInitializationMode`): validate the parameters, build the track and bring it into the
//! variant's start state ([`TrackModel::build`]: the gravity equilibrium, or the frost-heave preload for Models A, B
//! and C), so that t = 0 is the start of the vehicle's settling and running. `fmi2DoStep(t, h)` advances the track
//! over h in equal explicit substeps with the wheel–rail contact evaluated at each of them against the wheelsets'
//! kinematics extrapolated from the inputs ([`track_solver::wheels`]); the outputs are the step's means.
//!
//! Saved states (`fmi2GetFMUstate`, serialised or not) hold the evolving state only — displacements, velocities,
//! friction history, energies, the clock, the inputs and the last outputs — not the mesh: the model (mesh, links,
//! preloaded variant) is shared by reference between an instance and its saved states, and a serialised state
//! restored into an instance with the same parameters takes the instance's model over; otherwise the model is rebuilt
//! from the parameters on the next step.

use crate::params::{INTEGERS, SPECS, TrackFmuParams};
use crate::variables::{Energy, PROBES, Probe, Role, WHEELSETS, default_inputs, interface};
use fmi2_export::{CallError, CoSimulation, Experiment, InstanceContext, ModelInfo, Variable};
use std::sync::Arc;
use track_slot::SlotValues;
use track_solver::track::paper_probes::{PaperProbes, PressurePeak};
use track_solver::track::run::{RunControls, Workspace};
use track_solver::track::{SlabTrack, TrackModel, TrackState};
use track_solver::wheels::rail_state::{self, SurfaceState, WheelLoad};
use track_solver::wheels::{IntervalContact, RailSurface, WheelRail};
use wheel_rail::geometry::EitherGeometry;

static INFO: ModelInfo = ModelInfo {
    model_name: "SlabTrack",
    model_identifier: "SlabTrack",
    description: "CRTS III slab track on a frost-heaved subgrade (Gao et al. 2020, Table 2: explicit finite elements; \
no frost, Model-A, -B, -C) with the wheel-rail contact of four wheelsets evaluated at the fine step; inputs are the \
wheelsets' kinematics, outputs their contact wrenches",
    author: "frost-heave vehicle-track project",
    version: env!("CARGO_PKG_VERSION"),
    default_start_time: 0.0,
    default_stop_time: 0.2,
    default_step_size: 1e-4,
};

fn error(e: impl std::fmt::Display) -> CallError {
    CallError::Error(e.to_string())
}

/// What the parameters build once: the track model, the contact law and the thread pool. Shared by an instance and
/// its saved states; never saved.
pub struct Shared {
    params: TrackFmuParams,
    probes: PaperProbes,
    model: TrackModel,
    coupling: WheelRail<EitherGeometry>,
    pool: rayon::ThreadPool,
}

impl std::fmt::Debug for Shared {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Shared").field("dofs", &self.model.track().masses_len()).finish()
    }
}

impl Shared {
    /// Build from validated parameters; returns the start state too.
    fn build(params: &TrackFmuParams, start_time: f64) -> Result<(Self, TrackState), CallError> {
        params.validate().map_err(error)?;
        let threads = if params.threads == 0 {
            std::thread::available_parallelism().map_or(1, |n| n.get())
        } else {
            params.threads as usize
        };
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().map_err(error)?;
        let contact = params.contact().map_err(error)?;
        let heave = params.heave().map_err(error)?;
        let track = params.track();
        let variant = params.variant();
        let cache = (!params.preload_cache.is_empty()).then(|| std::path::PathBuf::from(&params.preload_cache));
        let input = params.preload_input(&heave);
        let cached = cache.as_deref().and_then(|dir| crate::cache::load(dir, &input));
        let (model, state) = pool
            .install(|| {
                let (built, initial) = match cached {
                    Some(initial) => (SlabTrack::new(&track)?, initial),
                    None => {
                        let (built, initial) = TrackModel::start_state(&track, variant, Some(&heave))?;
                        if let Some(dir) = &cache {
                            crate::cache::store(dir, &input, &initial);
                        }
                        (built, initial)
                    }
                };
                TrackModel::new(
                    built,
                    &initial,
                    start_time,
                    RunControls { safety: params.substep_safety, ..RunControls::default() },
                )
            })
            .map_err(error)?;
        let model = model.with_parallel(threads > 1);
        // Model-A's imported irregularity is rail geometry the wheels see.
        let rail_x = &model.track().rails[0].x;
        let irregularity = [model.rail_irregularity(0).to_vec(), model.rail_irregularity(1).to_vec()];
        let mut surface = RailSurface::flat().with_vertical(rail_x, &irregularity).map_err(error)?;
        if let Some(r) = params.irregularity().profile(*rail_x.last().unwrap_or(&0.0)).map_err(error)? {
            surface = surface.with_irregularity(&r).map_err(error)?;
        }
        let coupling = WheelRail::new(contact, surface);
        let probes = PaperProbes::new(model.track(), heave.crest(), state.displacement());
        Ok((Self { params: params.clone(), probes, model, coupling, pool }, state))
    }
}

/// The running part.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Running {
    /// The model, shared; absent in a deserialised state until adopted or rebuilt.
    #[serde(skip)]
    shared: Option<Arc<Shared>>,
    /// Everything that evolves.
    state: TrackState,
    /// Position A's vertical displacement at the start of running [m].
    a_start: f64,
    /// The probe outputs at the end of the last step, in [`Probe`] order.
    probes: [f64; PROBES],
}

/// The probe outputs of `state` after a step whose Position B peak was `peak` and Position A mean acceleration
/// `a_mean`, in [`Probe`] order.
fn probe_values(shared: &Shared, state: &TrackState, a_start: f64, a_mean: f64, peak: &PressurePeak) -> [f64; PROBES] {
    let (p, u) = (&shared.probes, state.displacement());
    let mut out = [0.0; PROBES];
    out[Probe::AZ as usize] = p.a_displacement(u);
    out[Probe::AZRunning as usize] = p.a_displacement(u) - a_start;
    out[Probe::AAz as usize] = state.acceleration().get(3 * p.a_node + 2).copied().unwrap_or(0.0);
    out[Probe::AAzStep as usize] = a_mean;
    out[Probe::BPressure as usize] = peak.elastic;
    out[Probe::BPressureDamped as usize] = peak.damped;
    out[Probe::BX as usize] = peak.x;
    out[Probe::BTime as usize] = peak.time;
    out[Probe::BDeepest as usize] = p.deepest_pressure(shared.model.track(), u);
    out[Probe::PlateStress as usize] = p.plate_stress(shared.model.track(), u);
    out
}

/// The FMU instance's model.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct SlabTrackFmu {
    params: TrackFmuParams,
    slot: SlotValues,
    substep: f64,
    /// Rail-state inputs per wheelset and wheel: force x, y, z [N], contact x [m].
    rail_inputs: [[[f64; 4]; 2]; WHEELSETS],
    /// The rail surface under each wheel at the end of the last step.
    surface: [[SurfaceState; 2]; WHEELSETS],
    running: Option<Running>,
    #[serde(skip)]
    work: Workspace,
}

impl SlabTrackFmu {
    fn energy(&self, e: Energy) -> f64 {
        let Some(r) = &self.running else { return 0.0 };
        let a = r.state.energy();
        match e {
            Energy::Kinetic => a.kinetic,
            Energy::Stored => a.stored(),
            Energy::ExternalWork => a.external_work,
            Energy::Dissipated => a.dissipated,
        }
    }

    fn probe(&self, p: Probe) -> f64 {
        self.running.as_ref().map_or(0.0, |r| r.probes[p as usize])
    }

    fn not(vr: u32, what: &str) -> CallError {
        error(format!("value reference {vr} is not {what}"))
    }

    /// The shared model, rebuilt from the parameters if this state came without it.
    fn shared(&mut self) -> Result<Arc<Shared>, CallError> {
        let running = self.running.as_mut().ok_or_else(|| error("not initialised"))?;
        if let Some(s) = &running.shared {
            return Ok(s.clone());
        }
        log::info!("rebuilding the track model for a restored state");
        let (shared, fresh) = Shared::build(&self.params, 0.0)?;
        if fresh.dofs() != running.state.dofs() {
            return Err(error("the restored state does not fit the model its parameters build"));
        }
        let shared = Arc::new(shared);
        running.shared = Some(shared.clone());
        Ok(shared)
    }
}

impl CoSimulation for SlabTrackFmu {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn variables() -> &'static [Variable] {
        &interface().variables
    }

    fn instantiate(_context: &InstanceContext) -> Result<Self, CallError> {
        Ok(Self {
            params: TrackFmuParams::default(),
            slot: SlotValues::default(),
            substep: 0.0,
            rail_inputs: std::array::from_fn(|k| [[0.0, 0.0, 0.0, default_inputs()[k].x]; 2]),
            surface: [[SurfaceState::default(); 2]; WHEELSETS],
            running: None,
            work: Workspace::default(),
        })
    }

    fn get_real(&mut self, vr: u32) -> Result<f64, CallError> {
        match interface().roles[vr as usize] {
            Role::Real(i) => Ok((SPECS[i].get)(&self.params)),
            Role::Slot(role) => self.slot.get_real(role).map_err(|what| Self::not(vr, what)),
            Role::Energy(e) => Ok(self.energy(e)),
            Role::Substep => Ok(self.substep),
            Role::RailInput(k, w, c) => Ok(self.rail_inputs[k][w][c]),
            Role::Surface(k, w, c) => {
                let s = &self.surface[k][w];
                Ok([s.position[0], s.position[1], s.velocity[0], s.velocity[1], s.slope[0], s.slope[1]][c])
            }
            Role::Probe(p) => Ok(self.probe(p)),
            Role::Integer(_) | Role::PreloadCache | Role::IrregularityFile | Role::HeaveFile => {
                Err(Self::not(vr, "a Real"))
            }
        }
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), CallError> {
        match interface().roles[vr as usize] {
            Role::Real(i) => {
                SPECS[i].apply(&mut self.params, value).map_err(error)?;
                self.running = None;
                Ok(())
            }
            Role::Slot(role) => self.slot.set_real(role, value).map_err(|what| Self::not(vr, what)),
            Role::RailInput(k, w, c) => {
                self.rail_inputs[k][w][c] = value;
                Ok(())
            }
            _ => Err(Self::not(vr, "a settable Real")),
        }
    }

    fn get_integer(&mut self, vr: u32) -> Result<i32, CallError> {
        match interface().roles[vr as usize] {
            Role::Integer(i) => Ok((INTEGERS[i].get)(&self.params)),
            _ => Err(Self::not(vr, "an Integer")),
        }
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), CallError> {
        match interface().roles[vr as usize] {
            Role::Integer(i) => {
                INTEGERS[i].apply(&mut self.params, value).map_err(error)?;
                self.running = None;
                Ok(())
            }
            _ => Err(Self::not(vr, "a settable Integer")),
        }
    }

    fn get_string(&mut self, vr: u32) -> Result<String, CallError> {
        match interface().roles[vr as usize] {
            Role::PreloadCache => Ok(self.params.preload_cache.clone()),
            Role::IrregularityFile => Ok(self.params.irregularity_file.clone()),
            Role::HeaveFile => Ok(self.params.heave_file.clone()),
            _ => Err(Self::not(vr, "a String")),
        }
    }

    fn set_string(&mut self, vr: u32, value: &str) -> Result<(), CallError> {
        match interface().roles[vr as usize] {
            Role::PreloadCache => {
                self.params.preload_cache = value.to_string();
                self.running = None;
                Ok(())
            }
            Role::IrregularityFile => {
                self.params.irregularity_file = value.to_string();
                self.running = None;
                Ok(())
            }
            Role::HeaveFile => {
                self.params.heave_file = value.to_string();
                self.running = None;
                Ok(())
            }
            _ => Err(Self::not(vr, "a settable String")),
        }
    }

    fn get_boolean(&mut self, vr: u32) -> Result<bool, CallError> {
        match interface().roles[vr as usize] {
            Role::Slot(role) => self.slot.get_boolean(role).map_err(|what| Self::not(vr, what)),
            _ => Err(Self::not(vr, "a Boolean")),
        }
    }

    fn exit_initialization(&mut self, experiment: &Experiment) -> Result<(), CallError> {
        let (shared, state) = Shared::build(&self.params, experiment.start_time)?;
        log::info!(
            "slab track built: {} degrees of freedom, substep ≤ {:e} s",
            shared.model.track().masses_len(),
            shared.model.max_substep()
        );
        let a_start = shared.probes.a_displacement(state.displacement());
        let probes = probe_values(&shared, &state, a_start, 0.0, &PressurePeak::default());
        self.running = Some(Running { shared: Some(Arc::new(shared)), state, a_start, probes });
        self.slot.clear_reports();
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), CallError> {
        let shared = self.shared()?;
        let inputs = self.slot.inputs;
        let running = self.running.as_mut().ok_or_else(|| error("not initialised"))?;
        let track = shared.model.track();
        let work = &mut self.work;
        let state = &mut running.state;
        let probes = &shared.probes;
        let mut peak = PressurePeak::default();
        let a_before = probes.a_velocity(state.velocity());
        // Where each wheel is at the end of the step, for the rail-surface outputs.
        let mut ends = [[0.0; 2]; WHEELSETS];
        let done = if self.params.coupling == 1 {
            let loads: Vec<WheelLoad> = (0..WHEELSETS)
                .flat_map(|k| {
                    let (r, vx) = (&self.rail_inputs[k], inputs[k].vx);
                    (0..2).map(move |w| WheelLoad { rail: w, x: r[w][3], vx, force: [r[w][0], r[w][1], r[w][2]] })
                })
                .collect();
            rail_state::check_loads(track, &loads, t, h).map_err(error)?;
            for (i, l) in loads.iter().enumerate() {
                ends[i / 2][i % 2] = l.x + l.vx * h;
            }
            let done = shared
                .pool
                .install(|| {
                    shared.model.advance(state, work, h, |m, f| {
                        probes.sample(track, m, &mut peak);
                        rail_state::add_loads(track, &loads, t, m, f)
                    })
                })
                .map_err(error)?;
            self.slot.clear_reports();
            done
        } else {
            let mut contact = IntervalContact::new(&shared.coupling, track, &inputs, t, h).map_err(error)?;
            let done = shared
                .pool
                .install(|| {
                    shared.model.advance(state, work, h, |m, f| {
                        probes.sample(track, m, &mut peak);
                        contact.add_loads(track, m, f)
                    })
                })
                .map_err(error)?;
            let reports = contact.finish().map_err(error)?;
            for (k, r) in reports.into_iter().enumerate() {
                self.slot.reports[k] = r;
                let end = inputs[k].extrapolated(h);
                ends[k] = [shared.coupling.contact_x(&end, 0), shared.coupling.contact_x(&end, 1)];
            }
            done
        };
        for (k, end) in ends.iter().enumerate() {
            for (w, &x) in end.iter().enumerate() {
                // A wheel that ran off the rails during the step was refused before it; at the end it is on them.
                self.surface[k][w] = rail_state::surface_state(
                    track,
                    &shared.coupling.surface,
                    w,
                    x,
                    state.displacement(),
                    state.velocity(),
                )
                .map_err(error)?;
            }
        }
        let a_mean = (probes.a_velocity(state.velocity()) - a_before) / h;
        running.probes = probe_values(&shared, state, running.a_start, a_mean, &peak);
        self.substep = done.dt;
        Ok(())
    }

    fn restore(&mut self, current: &Self) {
        if let (Some(mine), Some(theirs)) = (self.running.as_mut(), current.running.as_ref())
            && mine.shared.is_none()
            && let Some(shared) = &theirs.shared
            && shared.params == self.params
            && shared.model.track().masses_len() == mine.state.dofs()
        {
            mine.shared = Some(shared.clone());
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_variable_table_follows_the_rules() {
        let problems = fmi2_export::variable::check_table(SlabTrackFmu::variables());
        assert!(problems.is_empty(), "{problems:#?}");
    }
}
