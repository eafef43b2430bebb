//! The vehicle as an FMI 2.0 co-simulation model: value-reference roles, get/set, initialisation and step — the only
//! module that sees the export layer (the role of a Reference-FMUs `model.c`).
//!
//! Initialisation (`fmi2ExitInitializationMode`): validate the parameters, build the vehicle, solve the static
//! equilibrium on the wheels (wheelsets at their nominal position, car body and bogies sagged by Newton's method), add
//! the `initial.*` offsets and rates, and choose the internal substep: half the stability limit of the stiffest
//! linearised suspension, capped at 1e-4 s for accuracy. `fmi2DoStep(t, h)` then runs ⌈h / substep⌉ equal substeps of
//! the modified velocity Verlet method ([`crate::integrator::advance_verlet`]) with the wheel–rail wrenches held
//! constant, as set by the master for this step. Output accelerations are evaluated from the state and inputs at the
//! communication point.

pub mod variables;

use crate::dof::{Axis, Body, Pose};
use crate::equilibrium::static_equilibrium;
use crate::integrator::{Vector, substeps_for};
use crate::lane_state;
use crate::linearise::{linearise, stable_substep};
use crate::params::{SPECS, VehicleParams};
use crate::vehicle::{Motion, Vehicle, Wrenches};
use fmi2_export::{CallError, CoSimulation, Experiment, InstanceContext, ModelInfo, Variable};
use variables::{Output, Role, interface};

/// Accuracy cap on the internal substep [s]: at 1e-4 s the identified frequency and damping ratio of the car-body and
/// bogie modes agree with the eigen-analysis well within 1% (`docs/modal-check.md`).
pub const MAX_SUBSTEP: f64 = 1e-4;

static INFO: ModelInfo = ModelInfo {
    model_name: "CRH3Vehicle",
    model_identifier: "CRH3Vehicle",
    description: "38-DOF CRH3 high-speed vehicle (Gao et al. 2020, Table 1): car body, two bogies, four wheelsets, \
primary and secondary suspension; inputs are the wheel-rail wrenches on the wheelsets",
    author: "frost-heave vehicle-track project",
    version: env!("CARGO_PKG_VERSION"),
    default_start_time: 0.0,
    default_stop_time: 2.0,
    default_step_size: 1e-4,
};

/// The running part: built at the end of initialisation.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Running {
    /// The vehicle.
    pub vehicle: Vehicle,
    /// Poses, rates and the internal accelerations the integrator carries, in the step's layout.
    pub motion: Motion,
    /// Internal substep limit [s].
    pub max_substep: f64,
    /// Time of the state [s].
    pub time: f64,
    /// Start time [s].
    pub start_time: f64,
}

/// The FMU instance's model state.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct VehicleFmu {
    params: VehicleParams,
    initial_offset: Pose,
    initial_rate: Pose,
    inputs: Wrenches,
    running: Option<Running>,
    /// Accelerations for the current state and inputs; recomputed on demand, so not part of the saved state.
    #[serde(skip)]
    accelerations: Option<Pose>,
}

fn error(e: impl std::fmt::Display) -> CallError {
    CallError::Error(e.to_string())
}

impl VehicleFmu {
    /// Build the running state from the parameters (the work of `fmi2ExitInitializationMode`).
    fn initialise(&mut self, start_time: f64) -> Result<(), CallError> {
        let vehicle = Vehicle::new(self.params.clone()).map_err(error)?;
        let (equilibrium, _) = static_equilibrium(&vehicle).map_err(error)?;
        let stiffest = vehicle.with_suspension(vehicle.suspension.stiffest());
        let limit = stable_substep(&linearise(&stiffest, &equilibrium));
        let mut q = equilibrium;
        q.add_scaled(1.0, &self.initial_offset);
        let motion = vehicle.motion(&q, &self.initial_rate);
        self.running = Some(Running {
            vehicle,
            motion,
            max_substep: (0.5 * limit).min(MAX_SUBSTEP),
            time: start_time,
            start_time,
        });
        self.accelerations = None;
        Ok(())
    }

    fn running(&mut self) -> Result<&Running, CallError> {
        if self.running.is_none() {
            self.initialise(0.0)?;
        }
        self.running.as_ref().ok_or_else(|| error("not initialised"))
    }

    fn accelerations(&mut self) -> Result<Pose, CallError> {
        if let Some(a) = self.accelerations {
            return Ok(a);
        }
        let inputs = self.inputs;
        let r = self.running()?;
        let mut a = [[0.0; 6]; 7];
        r.vehicle.accelerations(&r.motion.pose(), &r.motion.rate(), &inputs, &mut a);
        self.accelerations = Some(a);
        Ok(a)
    }

    fn output(&mut self, o: Output) -> Result<f64, CallError> {
        Ok(match o {
            Output::WheelsetX(k) => {
                let r = self.running()?;
                let p = &r.vehicle.params;
                p.x0 - r.vehicle.wheelset_offsets()[k] + p.speed * (r.time - r.start_time)
            }
            Output::WheelsetVx(_) => self.params.speed,
            Output::WheelsetOmega(k) => {
                let r = self.running()?;
                r.vehicle.params.nominal_spin_rate()
                    + lane_state::get(&r.motion.v, Body::WHEELSETS[k].index(), Axis::Pitch as usize)
            }
            Output::Position(b, a) => lane_state::get(&self.running()?.motion.q, b.index(), a as usize),
            Output::Rate(b, a) => lane_state::get(&self.running()?.motion.v, b.index(), a as usize),
            Output::Acceleration(b, a) => self.accelerations()?[b.index()][a as usize],
            Output::CarbodyPoint(i, vertical) => {
                let half = self.params.bogie_distance / 2.0;
                let x = [0.0, half, -half][i];
                let (az, ay) = Vehicle::carbody_point_acceleration(&self.accelerations()?, x);
                if vertical { az } else { ay }
            }
        })
    }
}

impl CoSimulation for VehicleFmu {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn variables() -> &'static [Variable] {
        &interface().variables
    }

    fn instantiate(_context: &InstanceContext) -> Result<Self, CallError> {
        Ok(Self {
            params: VehicleParams::default(),
            initial_offset: [[0.0; 6]; 7],
            initial_rate: [[0.0; 6]; 7],
            inputs: [[0.0; 6]; 4],
            running: None,
            accelerations: None,
        })
    }

    fn get_real(&mut self, vr: u32) -> Result<f64, CallError> {
        match interface().roles[vr as usize] {
            Role::Parameter(i) => Ok((SPECS[i].get)(&self.params)),
            Role::InitialOffset(b, a) => Ok(self.initial_offset[b.index()][a as usize]),
            Role::InitialRate(b, a) => Ok(self.initial_rate[b.index()][a as usize]),
            Role::Input(k, c) => Ok(self.inputs[k][c]),
            Role::Output(o) => self.output(o),
            Role::YawDamperCurve | Role::Levelling => Err(error(format!("value reference {vr} is not a Real"))),
        }
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), CallError> {
        match interface().roles[vr as usize] {
            Role::Parameter(i) => {
                SPECS[i].apply(&mut self.params, value).map_err(error)?;
                self.running = None;
            }
            Role::InitialOffset(b, a) => {
                self.initial_offset[b.index()][a as usize] = value;
                self.running = None;
            }
            Role::InitialRate(b, a) => {
                self.initial_rate[b.index()][a as usize] = value;
                self.running = None;
            }
            Role::Input(k, c) => self.inputs[k][c] = value,
            Role::Output(_) | Role::YawDamperCurve | Role::Levelling => {
                return Err(error(format!("value reference {vr} is not a settable Real")));
            }
        }
        self.accelerations = None;
        Ok(())
    }

    fn get_integer(&mut self, vr: u32) -> Result<i32, CallError> {
        match interface().roles[vr as usize] {
            Role::YawDamperCurve => Ok(self.params.yaw_damper_curve),
            _ => Err(error(format!("value reference {vr} is not an integer"))),
        }
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), CallError> {
        match interface().roles[vr as usize] {
            Role::YawDamperCurve => {
                self.params.yaw_damper_curve = value;
                self.running = None;
                Ok(())
            }
            _ => Err(error(format!("value reference {vr} is not an integer"))),
        }
    }

    fn get_boolean(&mut self, vr: u32) -> Result<bool, CallError> {
        match interface().roles[vr as usize] {
            Role::Levelling => Ok(self.params.levelling),
            _ => Err(error(format!("value reference {vr} is not a Boolean"))),
        }
    }

    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), CallError> {
        match interface().roles[vr as usize] {
            Role::Levelling => {
                self.params.levelling = value;
                self.running = None;
                self.accelerations = None;
                Ok(())
            }
            _ => Err(error(format!("value reference {vr} is not a Boolean"))),
        }
    }

    fn exit_initialization(&mut self, experiment: &Experiment) -> Result<(), CallError> {
        self.initialise(experiment.start_time)
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), CallError> {
        let inputs = self.inputs;
        let r = self.running.as_mut().ok_or_else(|| error("not initialised"))?;
        let n = substeps_for(h, r.max_substep);
        let dt = h / n as f64;
        let external = r.vehicle.input_accelerations(&inputs);
        let finite = r.vehicle.advance(&mut r.motion, &external, dt, n);
        r.time = t + h;
        self.accelerations = None;
        if !finite {
            let (q, v) = (r.motion.pose(), r.motion.rate());
            let bad = crate::dof::Dof::all()
                .into_iter()
                .find(|d| {
                    !(q[d.body.index()][d.axis as usize].is_finite() && v[d.body.index()][d.axis as usize].is_finite())
                })
                .map(|d| d.name())
                .unwrap_or_default();
            return Err(error(crate::error::VehicleError::NonFinite { time: t + h, what: bad }));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Regression (issue 18): `wheelsetK.az` moved by 1e4 N / 2400 kg when `wheelsetK.Fz` was raised without a step,
    /// while `<Outputs>` declared no dependency. Every output must move under exactly the inputs it declares.
    #[test]
    fn the_declared_output_dependencies_are_true() {
        use fmi2_export::testing::{Value, check_feedthrough};
        let static_loads = |d: &fmi2_export::testing::Driver<VehicleFmu>| {
            (1..=4).try_for_each(|k| d.set_by_name(&format!("wheelset{k}.Fz"), &Value::Real(156_960.0)))
        };
        let report = check_feedthrough::<VehicleFmu>(static_loads, 1e-4).unwrap();
        assert!(report.is_exact(), "{report:#?}");
    }

    #[test]
    fn the_variable_table_follows_the_rules() {
        let problems = fmi2_export::variable::check_table(VehicleFmu::variables());
        assert!(problems.is_empty(), "{problems:#?}");
    }
}
