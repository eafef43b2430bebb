//! The run loop of a resolved system: initialisation, the macro steps of an algorithm with time from the step index
//! (t_n = t0 + n·h), the CSV rows, and the ends — normal, interrupted, ended by an FMU, or failed with the rows kept.

use super::System;
use crate::error::MasterError;
use crate::recorder::Recorder;
use crate::slave::CallFailure;
use std::path::Path;

/// How a run reports progress and learns that it should stop early.
pub struct Controls<'a> {
    /// Called after every macro step with (steps done, steps in all).
    pub progress: &'a mut dyn FnMut(u64, u64),
    /// Set (e.g. by a Ctrl-C handler) to stop after the current step.
    pub stop: &'a std::sync::atomic::AtomicBool,
}

/// Run `system` from its start time to `stop` with macro step `h` under `algorithm`, recording into `output`.
/// On a failed FMI call — or when `controls.stop` is set — the rows recorded so far stay in the CSV, a file beside it
/// (`….csv.incomplete`) says why, and the error names the call, the component and the time.
pub fn run(
    system: &mut System,
    algorithm: &mut dyn crate::algorithm::Algorithm,
    stop: f64,
    h: f64,
    output: &Path,
    controls: Controls,
) -> Result<crate::algorithm::RunSummary, MasterError> {
    if !(h.is_finite() && h > 0.0) {
        return Err(MasterError::InvalidValue { name: "step size", value: h, range: "finite and > 0 s" });
    }
    let t0 = system.start_time;
    if !(stop.is_finite() && stop > t0) {
        return Err(MasterError::InvalidValue {
            name: "stop time",
            value: stop,
            range: "finite and after the start time",
        });
    }
    let fmpy = system.fmpy_compatible;
    if system.members.iter().any(|m| m.extrapolation != 0.0) && algorithm.name() != "jacobi" {
        return Err(MasterError::Settings(format!(
            "input extrapolation predicts from the outputs of the last two communication points, as Jacobi hands \
             them on; the algorithm is {}",
            algorithm.name()
        )));
    }
    if fmpy && algorithm.name() != "jacobi" {
        return Err(MasterError::Settings(format!(
            "FMPy's conventions are those of its Jacobi loop (simulate_ssp); the algorithm is {}",
            algorithm.name()
        )));
    }
    // FMPy: `while time < stop_time: … time += step_size`, the time accumulated.
    let steps = if fmpy {
        let (mut n, mut t) = (0u64, t0);
        while t < stop {
            n += 1;
            t += h;
        }
        n
    } else {
        ((stop - t0) / h - 1e-9).ceil().max(1.0) as u64
    };
    let mut recorder = Recorder::create(output, &system.header())?;
    let incomplete = output.with_extension("csv.incomplete");
    let _ = std::fs::remove_file(&incomplete);
    let started = std::time::Instant::now();
    let fail = |recorder: &mut Recorder, who: &str, f: CallFailure, time: f64| {
        let written = format!("{} (incomplete: the run stopped here)", recorder.finish());
        let _ = std::fs::write(&incomplete, format!("{who}: {} failed at t = {time} s ({})\n", f.call, f.status));
        MasterError::Call { call: f.call, time, status: format!("{who}: {}", f.status), written }
    };
    // Initialise each component on its own start values and parameters; the links act from the first step on.
    for c in 0..system.members.len() {
        let who = system.members[c].name.clone();
        let m = &mut system.members[c];
        // FMPy calls fmi2SetupExperiment without a stop time.
        let stop_time = if fmpy { None } else { Some(stop) };
        let init = m.slave.enter_initialization(t0, stop_time).and_then(|_| m.slave.exit_initialization());
        init.map_err(|f| fail(&mut recorder, &who, f, t0))?;
    }
    // The links act from the first step on, with the outputs after initialisation; FMPy starts every connector at 0
    // instead and records no row before the first step.
    if !fmpy {
        for c in 0..system.members.len() {
            let who = system.members[c].name.clone();
            system.read_outputs(c).map_err(|f| fail(&mut recorder, &who, f, t0))?;
        }
    }
    let initialisation = started.elapsed().as_secs_f64();
    let mut row = Vec::new();
    if !fmpy {
        system.row_text(&mut row);
        recorder.record_fields(t0, &row)?;
    }
    let variable = !algorithm.fixed_step();
    let mut accumulated = t0;
    let mut rejected = 0u64;
    let mut n = 0u64;
    // Fixed step: `steps` steps. Variable step: until the stop time, each step as long as the algorithm takes it
    // (it is offered what is left), the last one ending at the stop time exactly.
    while if variable { accumulated < stop } else { n < steps } {
        // t_n = t0 + n·h from the step index; FMPy: the accumulated time, each row stamped with its step's start.
        let t = if fmpy || variable { accumulated } else { t0 + n as f64 * h };
        // FMPy hands every step the step size itself; the master the difference of the step's ends.
        let offered = if variable {
            stop - t
        } else if fmpy {
            h
        } else {
            (if n + 1 == steps { stop } else { t0 + (n + 1) as f64 * h }) - t
        };
        let taken = match algorithm.advance(system, t, offered) {
            Ok(a) => {
                rejected += a.rejected;
                a.taken
            }
            Err((c, f)) => {
                let who = system.members[c].name.clone();
                // A Discard from an FMU that has ended the simulation itself ends the run normally at the last
                // communication point every component reached.
                if f.discard && system.members[c].slave.terminated() == Ok(true) {
                    let at = system.members[c].slave.last_successful_time().unwrap_or(t);
                    for m in &mut system.members {
                        let _ = m.slave.terminate();
                    }
                    let wall = started.elapsed().as_secs_f64();
                    let per_component =
                        system.members.iter().map(|m| (m.name.clone(), m.step_time.as_secs_f64())).collect();
                    let written = format!("{} ({who} ended the simulation at t = {at} s)", recorder.finish());
                    return Ok(crate::algorithm::RunSummary {
                        steps: n,
                        rejected,
                        simulated: t - t0,
                        wall,
                        initialisation,
                        per_component,
                        written,
                    });
                }
                return Err(fail(&mut recorder, &who, f, t));
            }
        };
        let next = if fmpy {
            t + h
        } else if variable {
            if taken >= offered { stop } else { t + taken }
        } else if n + 1 == steps {
            stop
        } else {
            t0 + (n + 1) as f64 * h
        };
        let stamp = if fmpy { t } else { next };
        accumulated = next;
        n += 1;
        system.row_text(&mut row);
        recorder.record_fields(stamp, &row)?;
        let done = if variable { ((next - t0) / h).round() as u64 } else { n };
        (controls.progress)(done.min(steps), steps);
        let more = if variable { next < stop } else { n < steps };
        if controls.stop.load(std::sync::atomic::Ordering::Relaxed) && more {
            for m in &mut system.members {
                let _ = m.slave.terminate();
            }
            let written = format!("{} (incomplete: interrupted)", recorder.finish());
            let _ = std::fs::write(&incomplete, format!("interrupted at t = {next} s\n"));
            return Err(MasterError::Interrupted { time: next, written });
        }
    }
    for c in 0..system.members.len() {
        let who = system.members[c].name.clone();
        system.members[c].slave.terminate().map_err(|f| fail(&mut recorder, &who, f, stop))?;
    }
    let wall = started.elapsed().as_secs_f64();
    let per_component = system.members.iter().map(|m| (m.name.clone(), m.step_time.as_secs_f64())).collect();
    Ok(crate::algorithm::RunSummary {
        steps: n,
        rejected,
        simulated: if fmpy { accumulated - t0 } else { stop - t0 },
        wall,
        initialisation,
        per_component,
        written: recorder.finish(),
    })
}
