//! `master`: run co-simulation cases. Thin: parse flags, load the case, run, report.

#![forbid(unsafe_code)]

use clap::{Parser, Subcommand};
use master::case::{DEFAULT_CASE, SingleCaseConfig};
use master::single::run_single;
use master::slave::FmiSlave;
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

fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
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
