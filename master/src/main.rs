//! `master`: run co-simulation cases. Thin: parse flags, load the case, run, report.

#![forbid(unsafe_code)]

use clap::{Parser, Subcommand};
use master::case::{DEFAULT_CASE, SingleCaseConfig};
use master::single::run_single;
use master::slave::FmiSlave;
use master::ssp::SystemStructure;
use master::system::{RunSettings, System};
use std::path::PathBuf;
use std::process::ExitCode;

/// Co-simulation master for the frost-heave vehicle–track FMUs (and any FMI 2.0 co-simulation FMU).
#[derive(Parser)]
#[command(name = "master", version)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Show what an FMU (.fmu) or an SSP system (.ssp or a directory) holds: variables, units, capabilities,
    /// components, parameter values, connections.
    Inspect {
        /// The FMU or system.
        path: PathBuf,
    },
    /// Check an SSP system without running it: every component's FMU and variable found, every connection from an
    /// output to an input of the same type and unit, every parameter value of its variable's type; lists the inputs
    /// that keep their start values.
    Check {
        /// The system (.ssp or a directory).
        system: PathBuf,
        /// A parameter value, component.variable=value (repeatable), checked like the system's own.
        #[arg(short = 'p', long = "parameter", value_name = "COMPONENT.NAME=VALUE")]
        parameters: Vec<String>,
    },
    /// Run an SSP 1.0 system (a .ssp archive or a directory holding SystemStructure.ssd) and record CSV.
    Run {
        /// The system.
        system: PathBuf,
        /// Stop time [s] (default: the system's default experiment).
        #[arg(long)]
        stop_time: Option<f64>,
        /// Macro step [s].
        #[arg(long, default_value_t = 1e-4)]
        step: f64,
        /// Co-simulation algorithm: jacobi, gauss-seidel, or variable (error-controlled step doubling with rollback
        /// through FMU states, from --step; every FMU must get and set its state).
        #[arg(long, default_value = "jacobi")]
        algorithm: String,
        /// Extrapolate a component's Real inputs, COMPONENT=ALPHA (repeatable; Jacobi): u = y_n + α·(y_n − y_(n−1)),
        /// α = 0.5 for outputs sampled at the communication point, 1 for outputs that are means over the last step.
        #[arg(long = "extrapolate", value_name = "COMPONENT=ALPHA")]
        extrapolate: Vec<String>,
        /// Relative tolerance of the variable-step algorithm's coupling-error estimate.
        #[arg(long, default_value_t = 1e-3)]
        tolerance: f64,
        /// A parameter value, component.variable=value (repeatable), applied after the system's own.
        #[arg(short = 'p', long = "parameter", value_name = "COMPONENT.NAME=VALUE")]
        parameters: Vec<String>,
        /// Variables to record, component.variable (repeatable); default every output of every component.
        #[arg(long = "record", value_name = "COMPONENT.NAME")]
        record: Vec<String>,
        /// CSV output path.
        #[arg(long, default_value = "out/system.csv")]
        output: PathBuf,
        /// Follow FMPy's simulate_ssp conventions (docs/fmpy-conventions.md): every input 0 in the first step, no
        /// linear transformations, the time accumulated, each row stamped with its step's start, no row at the
        /// start time, no stop time given to the FMUs; Jacobi only.
        #[arg(long)]
        fmpy_compatible: bool,
    },
    /// The main job: run a vehicle-over-track system of `cargo xtask dist` (default: Model-C, 5 m / 10 mm heave,
    /// 300 km/h, coarse mesh), record the signals of the paper's figures and draw them (SVG and PNG).
    Paper {
        /// The system.
        #[arg(default_value = master::paper::DEFAULT_SYSTEM)]
        system: PathBuf,
        /// Output folder for run.csv and the figures (default: out/ and the system's file stem).
        #[arg(long)]
        output: Option<PathBuf>,
        /// Stop time [s] (default: the system's default experiment).
        #[arg(long)]
        stop_time: Option<f64>,
        /// Macro step [s].
        #[arg(long, default_value_t = 1e-4)]
        step: f64,
        /// Co-simulation algorithm: gauss-seidel (the vehicle first, then the track on its new kinematics: within
        /// 0.12% of a 4× finer macro step over the heave, docs/coupled-runs.md) or jacobi (1.4%).
        #[arg(long, default_value = "gauss-seidel")]
        algorithm: String,
        /// A parameter value, component.variable=value (repeatable), applied after the system's own.
        #[arg(short = 'p', long = "parameter", value_name = "COMPONENT.NAME=VALUE")]
        parameters: Vec<String>,
    },
    /// Draw the paper's figures (SVG and PNG) from a CSV recorded by `master run` or `master paper`.
    Plot {
        /// The CSV.
        csv: PathBuf,
        /// Output folder (default: the CSV's folder).
        #[arg(long)]
        output: Option<PathBuf>,
    },
    /// Run one FMU alone with constant inputs and record its outputs to CSV.
    Single {
        /// Case file (JSON); without it, the embedded default case: the CRH3 vehicle under static wheel loads, 2 s.
        #[arg(long)]
        case: Option<PathBuf>,
        /// Override the case's FMU path.
        #[arg(long)]
        fmu: Option<PathBuf>,
        /// Override the case's CSV output path.
        #[arg(long)]
        output: Option<PathBuf>,
    },
}

/// Load `structure`, run it to the stop time and record into `output`: a progress bar on a terminal (indicatif draws
/// nothing when stderr is piped); Ctrl-C stops after the current step and keeps what was recorded.
fn run_system(
    structure: &SystemStructure,
    settings: &RunSettings,
    algorithm: &str,
    tolerance: f64,
    output: &std::path::Path,
) -> anyhow::Result<master::algorithm::RunSummary> {
    let stop = settings
        .stop_time
        .or(structure.default_experiment.stop_time)
        .ok_or_else(|| anyhow::anyhow!("the system has no default stop time: give --stop-time"))?;
    // The FMUs unpacked from the system's archive; removed when this returns, whichever way.
    let scratch = tempfile::Builder::new().prefix("master-").tempdir()?;
    let mut sys = System::load(structure, settings, scratch.path())?;
    let mut algo =
        master::algorithm::by_name(algorithm, &sys, settings.step_size, tolerance).map_err(|e| anyhow::anyhow!(e))?;
    let bar = indicatif::ProgressBar::new(0);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} steps, {elapsed} elapsed, {eta} to go")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let interrupted = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
    let flag = interrupted.clone();
    let _ = ctrlc::set_handler(move || flag.store(true, std::sync::atomic::Ordering::Relaxed));
    let mut progress = |done: u64, all: u64| {
        if done == 1 {
            bar.set_length(all);
        }
        if done.is_multiple_of(100) || done == all {
            bar.set_position(done);
        }
    };
    let controls = master::system::Controls { progress: &mut progress, stop: &interrupted };
    let outcome = master::system::run(&mut sys, algo.as_mut(), stop, settings.step_size, output, controls);
    bar.finish_and_clear();
    drop(sys); // the FMUs unloaded before their files go
    drop(scratch);
    Ok(outcome?)
}

/// `component.variable=value` flags as pairs.
fn parameter_pairs(flags: &[String]) -> anyhow::Result<Vec<(String, String)>> {
    flags
        .iter()
        .map(|p| {
            p.split_once('=')
                .map(|(n, v)| (n.to_string(), v.to_string()))
                .ok_or_else(|| anyhow::anyhow!("-p {p}: write component.variable=value"))
        })
        .collect()
}

fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Inspect { path } => {
            if path.extension().is_some_and(|e| e == "fmu") {
                print!("{}", master::inspect::fmu(&master::description::Description::from_fmu(&path)?));
            } else {
                print!("{}", master::inspect::system(&SystemStructure::read(&path)?));
            }
            Ok(())
        }
        Command::Check { system, parameters } => {
            let structure = SystemStructure::read(&system)?;
            let settings = RunSettings { parameters: parameter_pairs(&parameters)?, ..Default::default() };
            print!("{}", master::system::check(&structure, &settings)?);
            Ok(())
        }
        Command::Run {
            system,
            stop_time,
            step,
            algorithm,
            extrapolate,
            tolerance,
            parameters,
            record,
            output,
            fmpy_compatible,
        } => {
            let structure = SystemStructure::read(&system)?;
            let parameters = parameter_pairs(&parameters)?;
            let extrapolate = extrapolate
                .iter()
                .map(|e| {
                    let (c, a) =
                        e.split_once('=').ok_or_else(|| anyhow::anyhow!("--extrapolate {e}: write COMPONENT=ALPHA"))?;
                    let alpha: f64 =
                        a.trim().parse().map_err(|_| anyhow::anyhow!("--extrapolate {e}: {a:?} is not a number"))?;
                    Ok((c.to_string(), alpha))
                })
                .collect::<anyhow::Result<Vec<_>>>()?;
            let settings = RunSettings { stop_time, step_size: step, parameters, record, fmpy_compatible, extrapolate };
            let summary = run_system(&structure, &settings, &algorithm, tolerance, &output)?;
            let step =
                if algorithm == "variable" { format!("first step {step} s") } else { format!("macro step {step} s") };
            println!("{summary} ({algorithm}, {step})");
            Ok(())
        }
        Command::Paper { system, output, stop_time, step, algorithm, parameters } => {
            let structure = SystemStructure::read(&system)
                .map_err(|e| anyhow::anyhow!("{e}\n(the systems are written by `cargo xtask dist`)"))?;
            let dir = output.unwrap_or_else(|| {
                PathBuf::from("out").join(system.file_stem().unwrap_or_else(|| std::ffi::OsStr::new("system")))
            });
            let record = master::paper::record_list(&structure)?;
            let parameters = parameter_pairs(&parameters)?;
            let settings = RunSettings { stop_time, step_size: step, parameters, record, ..Default::default() };
            let csv = dir.join("run.csv");
            println!("running {} ({algorithm}, macro step {step} s) ...", system.display());
            let summary = run_system(&structure, &settings, &algorithm, 1e-3, &csv)?;
            println!("{summary}");
            print!("{}", master::paper::describe(&master::paper::draw_figures(&csv, &dir)?));
            println!("results in {}", dir.display());
            Ok(())
        }
        Command::Plot { csv, output } => {
            let dir = output.unwrap_or_else(|| csv.parent().map(PathBuf::from).unwrap_or_default());
            let figures = master::paper::draw_figures(&csv, &dir)?;
            if figures.is_empty() {
                anyhow::bail!("{} has none of the figures' columns", csv.display());
            }
            print!("{}", master::paper::describe(&figures));
            Ok(())
        }
        Command::Single { case, fmu, output } => {
            let (text, origin) = match &case {
                Some(path) => (std::fs::read_to_string(path)?, path.clone()),
                None => (DEFAULT_CASE.to_string(), PathBuf::from("<embedded default case>")),
            };
            let mut config = SingleCaseConfig::parse(&text, &origin)?;
            if let Some(f) = fmu {
                config.fmu = f;
            }
            if let Some(o) = output {
                config.output = o;
            }
            let case = config.validate()?;
            let mut slave = FmiSlave::load(&case.fmu, "single")?;
            let started = std::time::Instant::now();
            let report = run_single(&mut slave, &case)?;
            let wall = started.elapsed().as_secs_f64();
            let simulated = report.steps as f64 * case.step_size;
            println!(
                "{} steps, {simulated} s simulated in {wall:.3} s wall ({:.0}× real time); {}",
                report.steps,
                simulated / wall,
                report.summary
            );
            Ok(())
        }
    }
}

fn main() -> ExitCode {
    env_logger::Builder::from_env(env_logger::Env::default().default_filter_or("warn")).init();
    match run(Cli::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("master: {e:#}");
            ExitCode::FAILURE
        }
    }
}
