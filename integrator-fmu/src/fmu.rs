//! The integrator model: y' = k·u, the input held over each communication step, so one step of length h is
//! y(t + h) = y(t) + k·u·h exactly. Value references: 0 `gain`, 1 `y0`, 2 `u`, 3 `y`.

use fmi2_export::{CallError, CoSimulation, Experiment, InstanceContext, ModelInfo, Variable, variable::number};
use std::sync::OnceLock;

static INFO: ModelInfo = ModelInfo {
    model_name: "Integrator",
    model_identifier: "Integrator",
    description: "y' = gain·u with u held over each step: a trivial model for measuring a master's overhead",
    author: "frost-heave vehicle-track project",
    version: env!("CARGO_PKG_VERSION"),
    default_start_time: 0.0,
    default_stop_time: 1.0,
    default_step_size: 1e-4,
};

const GAIN: u32 = 0;
const Y0: u32 = 1;
const U: u32 = 2;
const Y: u32 = 3;
/// The accepted range of `gain` [1/s] and of `y0` [1]: any finite value a test or benchmark needs, bounded so that
/// `min`/`max` can be declared.
const LIMIT: f64 = 1e12;

fn table() -> &'static [Variable] {
    static CELL: OnceLock<Vec<Variable>> = OnceLock::new();
    CELL.get_or_init(|| {
        number(vec![
            Variable::real_parameter("gain", "1/s", 1.0, -LIMIT, LIMIT, "Gain k of y' = k·u [1/s] (default 1)"),
            Variable::real_parameter("y0", "1", 0.0, -LIMIT, LIMIT, "Initial value of y [1] (default 0)"),
            Variable::real_input("u", "1", "Input u, held over each communication step [1]"),
            Variable::real_output("y", "1", "Integral y = y0 + ∫ k·u dt [1]"),
        ])
    })
}

/// One integrator: its parameters, its input and its state.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct IntegratorFmu {
    gain: f64,
    y0: f64,
    u: f64,
    y: f64,
}

impl CoSimulation for IntegratorFmu {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn variables() -> &'static [Variable] {
        table()
    }

    fn instantiate(_context: &InstanceContext) -> Result<Self, CallError> {
        Ok(Self { gain: 1.0, y0: 0.0, u: 0.0, y: 0.0 })
    }

    fn get_real(&mut self, vr: u32) -> Result<f64, CallError> {
        Ok(match vr {
            GAIN => self.gain,
            Y0 => self.y0,
            U => self.u,
            Y => self.y,
            _ => return Err(CallError::error(format!("value reference {vr} is not a Real of the integrator"))),
        })
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), CallError> {
        match vr {
            GAIN => self.gain = value,
            Y0 => {
                self.y0 = value;
                self.y = value;
            }
            U => self.u = value,
            _ => return Err(CallError::error(format!("value reference {vr} is not a settable Real"))),
        }
        Ok(())
    }

    fn exit_initialization(&mut self, _experiment: &Experiment) -> Result<(), CallError> {
        self.y = self.y0;
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64) -> Result<(), CallError> {
        self.y += self.gain * self.u * h;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2_export::testing::{Driver, Value, check_feedthrough};

    #[test]
    fn one_step_integrates_the_held_input() {
        let d = Driver::<IntegratorFmu>::instantiate("integrator").unwrap();
        d.set(GAIN, &Value::Real(-2.0)).unwrap();
        d.set(Y0, &Value::Real(3.0)).unwrap();
        d.initialise(0.0).unwrap();
        d.set(U, &Value::Real(0.5)).unwrap();
        d.step(0.0, 0.25).unwrap();
        assert_eq!(d.get(Y).unwrap(), Value::Real(3.0 - 2.0 * 0.5 * 0.25));
    }

    #[test]
    fn the_output_does_not_feed_through_as_declared() {
        let report = check_feedthrough::<IntegratorFmu>(|_| Ok(()), 1e-3).unwrap();
        assert!(report.is_exact(), "{report:?}");
    }
}
