//! The light track as an FMI 2.0 co-simulation model — the only module that sees the export layer.
//!
//! Initialisation (`fmi2ExitInitializationMode`): validate the parameters and build the rails, their geometry and
//! the contact; the rails start at rest, undeflected. `fmi2DoStep(t, h)` advances over h in equal substeps with the
//! wheel–rail contact evaluated at each against the wheelsets' kinematics extrapolated from the inputs — the slab
//! track's contact code on rigid or Winkler rails ([`track_solver::light`]); the outputs are the step's means.
//! Saved states hold the rails' deflections and rates, the clock, the inputs and the last outputs; the rails and the
//! contact are rebuilt from the parameters when a state arrives without them.

use crate::params::{INTEGERS, LightTrackParams, SPECS};
use crate::variables::{Role, WHEELSETS, interface};
use fmi2_export::{CallError, CoSimulation, Experiment, InstanceContext, ModelInfo, Variable};
use std::sync::Arc;
use track_slot::SlotValues;
use track_solver::light::{LightState, LightTrack, LightWorkspace};
use track_solver::wheels::{IntervalContact, WheelRail};
use wheel_rail::geometry::EitherGeometry;

static INFO: ModelInfo = ModelInfo {
    model_name: "LightTrack",
    model_identifier: "LightTrack",
    description: "The vehicle slot's four wheelsets on a pair of rigid or Winkler-supported rails with rail geometry \
(a heave or a dip), with the slab track's wheel-rail contact evaluated at the fine step; inputs are the wheelsets' \
kinematics, outputs their contact wrenches",
    author: "frost-heave vehicle-track project",
    version: env!("CARGO_PKG_VERSION"),
    default_start_time: 0.0,
    default_stop_time: 1.0,
    default_step_size: 1e-4,
};

fn error(e: impl std::fmt::Display) -> CallError {
    CallError::Error(e.to_string())
}

/// What the parameters build: the rails and the contact. Never saved.
#[derive(Debug)]
struct Shared {
    track: LightTrack,
    coupling: WheelRail<EitherGeometry>,
}

impl Shared {
    fn build(params: &LightTrackParams) -> Result<Self, CallError> {
        params.validate().map_err(error)?;
        let track = params.track(WHEELSETS).map_err(error)?;
        let coupling = WheelRail::new(params.contact().map_err(error)?, params.surface().map_err(error)?);
        Ok(Self { track, coupling })
    }
}

/// The running part.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
struct Running {
    #[serde(skip)]
    shared: Option<Arc<Shared>>,
    state: LightState,
}

/// The FMU instance's model.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct LightTrackFmu {
    params: LightTrackParams,
    slot: SlotValues,
    substep: f64,
    running: Option<Running>,
    #[serde(skip)]
    work: LightWorkspace,
}

impl LightTrackFmu {
    fn not(vr: u32, what: &str) -> CallError {
        error(format!("value reference {vr} is not {what}"))
    }
}

impl CoSimulation for LightTrackFmu {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn variables() -> &'static [Variable] {
        &interface().variables
    }

    fn instantiate(_context: &InstanceContext) -> Result<Self, CallError> {
        Ok(Self {
            params: LightTrackParams::default(),
            slot: SlotValues::default(),
            substep: 0.0,
            running: None,
            work: LightWorkspace::default(),
        })
    }

    fn get_real(&mut self, vr: u32) -> Result<f64, CallError> {
        match interface().roles[vr as usize] {
            Role::Real(i) => Ok((SPECS[i].get)(&self.params)),
            Role::Slot(role) => self.slot.get_real(role).map_err(|what| Self::not(vr, what)),
            Role::Substep => Ok(self.substep),
            Role::Integer(_) | Role::IrregularityFile => Err(Self::not(vr, "a Real")),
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
            Role::IrregularityFile => Ok(self.params.irregularity_file.clone()),
            _ => Err(Self::not(vr, "a String")),
        }
    }

    fn set_string(&mut self, vr: u32, value: &str) -> Result<(), CallError> {
        match interface().roles[vr as usize] {
            Role::IrregularityFile => {
                self.params.irregularity_file = value.to_string();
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
        let shared = Shared::build(&self.params)?;
        let state = shared.track.start(experiment.start_time);
        log::info!(
            "light track built: {} rails, {} unknowns, substep ≤ {:e} s",
            if self.params.rails == 1 { "Winkler" } else { "rigid" },
            shared.track.dofs(),
            shared.track.max_substep()
        );
        self.running = Some(Running { shared: Some(Arc::new(shared)), state });
        self.slot.clear_reports();
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), CallError> {
        let running = self.running.as_mut().ok_or_else(|| error("not initialised"))?;
        let shared = match &running.shared {
            Some(s) => s.clone(),
            None => {
                let s = Arc::new(Shared::build(&self.params)?);
                if s.track.dofs() != running.state.displacement().len() {
                    return Err(error("the restored state does not fit the rails its parameters build"));
                }
                running.shared = Some(s.clone());
                s
            }
        };
        let inputs = self.slot.inputs;
        let track = &shared.track;
        let mut contact = IntervalContact::new(&shared.coupling, track, &inputs, t, h).map_err(error)?;
        let positions = inputs.map(|k| k.x);
        let done = track
            .advance(&mut running.state, &mut self.work, &positions, h, |m, f| contact.add_loads(track, m, f))
            .map_err(error)?;
        for (k, r) in contact.finish().map_err(error)?.into_iter().enumerate() {
            self.slot.reports[k] = r;
        }
        self.substep = done.dt;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_variable_table_follows_the_rules() {
        let problems = fmi2_export::variable::check_table(LightTrackFmu::variables());
        assert!(problems.is_empty(), "{problems:#?}");
    }
}
