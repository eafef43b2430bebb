//! `cargo xtask …`: packaging and reports.
//!
//! - `dist [--profile P]`: build the FMU libraries (in the release profile unless another is named: the test command
//!   packages the dev profile's, whose dependencies the tests build anyway), write each
//!   `modelDescription/<id>/modelDescription.xml` and zip `dist/<id>.fmu` (modelDescription.xml at the root,
//!   `binaries/linux64/<id>.so`), then the SSP systems of the paper's runs into `dist/systems/` (`systems.rs`).
//! - `model-descriptions [--check]`: write (or check) the committed modelDescription.xml files.
//! - `bench-report`: collect criterion's estimates from `target/criterion` into `docs/benchmarks.md`.

#![forbid(unsafe_code)]

mod bench_report;
mod package;
mod systems;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// Project tasks.
#[derive(Parser)]
#[command(name = "xtask")]
struct Cli {
    #[command(subcommand)]
    task: Task,
}

#[derive(Subcommand)]
enum Task {
    /// Build and package every FMU into dist/.
    Dist {
        /// The cargo profile the FMU libraries are built in.
        #[arg(long, default_value = "release")]
        profile: String,
    },
    /// Write modelDescription/<id>/modelDescription.xml for every FMU.
    ModelDescriptions {
        /// Only check that the committed files are current; exit 1 if one is stale.
        #[arg(long)]
        check: bool,
    },
    /// Write docs/benchmarks.md from the criterion results in target/criterion.
    BenchReport,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.task {
        Task::Dist { profile } => package::dist(&profile),
        Task::ModelDescriptions { check } => package::model_descriptions(check),
        Task::BenchReport => bench_report::write(),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: {e:#}");
            ExitCode::FAILURE
        }
    }
}
