//! One FMU alone: set parameters and constant inputs, initialise, step with a fixed communication step
//! (t_n = t0 + n·h, counted in steps), record outputs.

use crate::case::SingleCase;
use crate::error::MasterError;
use crate::recorder::Recorder;
use crate::slave::{CallFailure, Slave};

/// What a finished run did.
#[derive(Debug, Clone, PartialEq)]
pub struct RunReport {
    /// Steps taken.
    pub steps: u64,
    /// Rows recorded.
    pub rows: usize,
    /// Where.
    pub summary: String,
}

/// Run `case` on `slave`.
pub fn run_single(slave: &mut dyn Slave, case: &SingleCase) -> Result<RunReport, MasterError> {
    let model = slave.description().model_name.clone();
    let var_error = |why: String| MasterError::Variable { fmu: model.clone(), why };
    // Resolve names to value references once.
    let mut parameters = (Vec::new(), Vec::new());
    let mut inputs = (Vec::new(), Vec::new());
    for (name, value) in &case.set {
        let v = slave.description().variable(name).ok_or_else(|| var_error(format!("no variable named {name:?}")))?;
        if v.base_type != "Real" {
            return Err(var_error(format!("{name} is {}, only Real values can be set by a case", v.base_type)));
        }
        match v.causality.as_str() {
            "parameter" => {
                parameters.0.push(v.value_reference);
                parameters.1.push(*value);
            }
            "input" => {
                inputs.0.push(v.value_reference);
                inputs.1.push(*value);
            }
            other => {
                return Err(var_error(format!("{name} has causality {other}; only parameters and inputs can be set")));
            }
        }
    }
    let columns: Vec<(String, String, u32)> = if case.outputs.is_empty() {
        slave.description().real_outputs().map(|v| (v.name.clone(), v.unit.clone(), v.value_reference)).collect()
    } else {
        case.outputs
            .iter()
            .map(|n| {
                slave
                    .description()
                    .variable(n)
                    .map(|v| (v.name.clone(), v.unit.clone(), v.value_reference))
                    .ok_or_else(|| var_error(format!("no output named {n:?}")))
            })
            .collect::<Result<_, _>>()?
    };
    let header: Vec<(String, String)> = columns.iter().map(|(n, u, _)| (n.clone(), u.clone())).collect();
    let vrs: Vec<u32> = columns.iter().map(|c| c.2).collect();
    let mut recorder = Recorder::create(&case.output, &header)?;
    let mut values = vec![0.0; vrs.len()];
    let t0 = case.start_time;
    let stop = t0 + case.steps as f64 * case.step_size;
    let fail = |recorder: &mut Recorder, f: CallFailure, time: f64| MasterError::Call {
        call: f.call,
        time,
        status: f.status,
        written: recorder.finish(),
    };
    let init = (|| {
        slave.set_reals(&parameters.0, &parameters.1)?;
        slave.enter_initialization(t0, Some(stop))?;
        slave.set_reals(&inputs.0, &inputs.1)?;
        slave.exit_initialization()?;
        slave.get_reals(&vrs, &mut values)
    })();
    init.map_err(|f| fail(&mut recorder, f, t0))?;
    recorder.record(t0, &values)?;
    for n in 0..case.steps {
        let t = t0 + n as f64 * case.step_size;
        let next = t0 + (n + 1) as f64 * case.step_size;
        slave.do_step(t, next - t).map_err(|f| fail(&mut recorder, f, t))?;
        if (n + 1) % case.record_every == 0 || n + 1 == case.steps {
            slave.get_reals(&vrs, &mut values).map_err(|f| fail(&mut recorder, f, next))?;
            recorder.record(next, &values)?;
        }
    }
    slave.terminate().map_err(|f| fail(&mut recorder, f, stop))?;
    let summary = recorder.finish();
    Ok(RunReport { steps: case.steps, rows: recorder.rows(), summary })
}
