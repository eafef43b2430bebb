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
use crate::lane_state::{self, LaneState};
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
    /// The accelerations the wheel–rail inputs cause, in the step's layout; kept up to date as the inputs are set.
    pub input_accelerations: LaneState,
    /// The substeps of the last communication step size; derived, so not saved.
    #[serde(skip)]
    pub plan: SubstepPlan,
}

/// The substeps of one communication step size h: n equal substeps of h / n, computed again only when h changes.
#[derive(Debug, Clone, Copy)]
pub struct SubstepPlan {
    /// The step size the plan is for [s] (NaN: none yet).
    pub h: f64,
    /// Substeps per step.
    pub n: u64,
    /// Substep [s].
    pub dt: f64,
}

impl Default for SubstepPlan {
    fn default() -> Self {
        Self { h: f64::NAN, n: 1, dt: f64::NAN }
    }
}

/// The FMU instance's model state.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct VehicleFmu {
    params: VehicleParams,
    initial_offset: Pose,
    initial_rate: Pose,
    inputs: Wrenches,
    running: Option<Running>,
    /// Accelerations for the current state and inputs, in the step's layout; recomputed on demand, so not part of the
    /// saved state.
    #[serde(skip)]
    accelerations: Option<LaneState>,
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
        let input_accelerations = vehicle.input_accelerations(&self.inputs);
        self.running = Some(Running {
            vehicle,
            motion,
            max_substep: (0.5 * limit).min(MAX_SUBSTEP),
            time: start_time,
            start_time,
            input_accelerations,
            plan: SubstepPlan::default(),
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

    fn accelerations(&mut self) -> Result<&LaneState, CallError> {
        if self.accelerations.is_none() {
            let r = self.running()?;
            self.accelerations = Some(r.vehicle.accelerations_of(&r.motion, &r.input_accelerations));
        }
        self.accelerations.as_ref().ok_or_else(|| error("no accelerations"))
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
            Output::Acceleration(b, a) => lane_state::get(self.accelerations()?, b.index(), a as usize),
            Output::CarbodyPoint(i, vertical) => {
                let half = self.params.bogie_distance / 2.0;
                let x = [0.0, half, -half][i];
                let (az, ay) = Vehicle::carbody_point_acceleration(self.accelerations()?, x);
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
            Role::Input(k, c) => {
                self.inputs[k][c] = value;
                if let Some(r) = self.running.as_mut() {
                    r.vehicle.set_input_acceleration(&mut r.input_accelerations, k, c, value);
                }
            }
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
        let r = self.running.as_mut().ok_or_else(|| error("not initialised"))?;
        if h != r.plan.h {
            let n = substeps_for(h, r.max_substep);
            r.plan = SubstepPlan { h, n, dt: h / n as f64 };
        }
        let finite = r.vehicle.advance(&mut r.motion, &r.input_accelerations, r.plan.dt, r.plan.n);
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

    /// The input accelerations are kept up to date as the inputs are set (also before initialisation) and the substep
    /// plan as the step size changes: the FMU's steps equal, bit for bit, steps whose input accelerations are rebuilt
    /// from the wrenches and whose substeps are computed anew every step.
    #[test]
    fn inputs_kept_up_to_date_as_set_give_the_steps_of_inputs_rebuilt_each_step() {
        let context = InstanceContext { instance_name: "inputs".into(), resource_dir: None };
        let mut fmu = VehicleFmu::instantiate(&context).unwrap();
        let inputs: Vec<(u32, usize, usize)> = interface()
            .roles
            .iter()
            .enumerate()
            .filter_map(|(vr, role)| match role {
                Role::Input(k, c) => Some((vr as u32, *k, *c)),
                _ => None,
            })
            .collect();
        assert_eq!(inputs.len(), 24);
        for &(vr, _, c) in &inputs {
            fmu.set_real(vr, if c == 2 { 156_960.0 } else { 0.0 }).unwrap();
        }
        fmu.exit_initialization(&Experiment::default()).unwrap();
        let mut reference = fmu.running.clone().unwrap();
        let start = reference.motion;
        let mut t = 0.0;
        for step in 0..300 {
            // Step sizes of one, then three, then one substep again.
            let h = if (100..200).contains(&step) { 3e-4 } else { 1e-4 };
            let mut wrenches = [[0.0; 6]; 4];
            for &(vr, k, c) in &inputs {
                let base = if c == 2 { 156_960.0 } else { 0.0 };
                let value = base + 1e3 * (1.0 + c as f64) * ((7.0 + 3.0 * k as f64 + c as f64) * t).sin();
                fmu.set_real(vr, value).unwrap();
                wrenches[k][c] = value;
            }
            fmu.do_step(t, h).unwrap();
            let n = substeps_for(h, reference.max_substep);
            let external = reference.vehicle.input_accelerations(&wrenches);
            assert!(reference.vehicle.advance(&mut reference.motion, &external, h / n as f64, n));
            assert_eq!(fmu.running.as_ref().unwrap().motion, reference.motion, "step {step}");
            t += h;
        }
        assert_ne!(reference.motion.q, start.q, "the run must move");
    }

    /// The acceleration outputs, evaluated in the step's layout, equal the element form M⁻¹·F(q, v, inputs) of the
    /// current state to 1e-12 of the largest (car-body points from the car body's, a = a_cg + α × p).
    #[test]
    fn the_acceleration_outputs_are_the_element_form_accelerations() {
        let context = InstanceContext { instance_name: "accelerations".into(), resource_dir: None };
        let mut fmu = VehicleFmu::instantiate(&context).unwrap();
        fmu.exit_initialization(&Experiment::default()).unwrap();
        let roles = &interface().roles;
        let vr_of = |wanted: Role| roles.iter().position(|r| *r == wanted).unwrap() as u32;
        let mut t = 0.0;
        for step in 0..400 {
            let s = step as f64;
            for k in 0..4 {
                fmu.set_real(vr_of(Role::Input(k, 1)), 2e4 * (0.05 * s + k as f64).sin()).unwrap();
                fmu.set_real(vr_of(Role::Input(k, 2)), 156_960.0 + 3e4 * (0.03 * s).cos()).unwrap();
                fmu.set_real(vr_of(Role::Input(k, 5)), 1e3 * (0.07 * s).sin()).unwrap();
            }
            fmu.do_step(t, 1e-4).unwrap();
            t += 1e-4;
        }
        let r = fmu.running.clone().unwrap();
        let mut expected = [[0.0; 6]; 7];
        r.vehicle.accelerations(&r.motion.pose(), &r.motion.rate(), &fmu.inputs, &mut expected);
        let scale = expected.as_flattened().iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        assert!(scale > 1.0, "the run must accelerate: {scale}");
        let mut checked = 0;
        for (vr, role) in roles.iter().enumerate() {
            let Role::Output(o) = *role else { continue };
            let want = match o {
                Output::Acceleration(b, a) => expected[b.index()][a as usize],
                Output::CarbodyPoint(i, vertical) => {
                    let x = [0.0, 0.5, -0.5][i] * fmu.params.bogie_distance;
                    let c = &expected[Body::CarBody.index()];
                    if vertical { c[2] - c[4] * x } else { c[1] + c[5] * x }
                }
                _ => continue,
            };
            let got = fmu.get_real(vr as u32).unwrap();
            assert!((got - want).abs() <= 1e-12 * scale, "value reference {vr}: {got} vs {want}");
            checked += 1;
        }
        assert!(checked >= 20, "{checked} acceleration outputs");
    }

    #[test]
    fn the_variable_table_follows_the_rules() {
        let problems = fmi2_export::variable::check_table(VehicleFmu::variables());
        assert!(problems.is_empty(), "{problems:#?}");
    }
}
