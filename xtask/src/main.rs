//! `cargo xtask …`: packaging and reports.
//!
//! - `dist [--profile P] [--no-build]`: build the FMU libraries (in the release profile unless another is named; the
//!   test command packages those its own workspace build of the dev profile left, `--no-build`), write each
//!   `modelDescription/<id>/modelDescription.xml` and zip `dist/<id>.fmu` (modelDescription.xml at the root,
//!   `binaries/linux64/<id>.so`), then the SSP systems of the paper's runs into `dist/systems/` (`systems.rs`);
//!   `dist/BUILD_PROFILE` names the profile, so that the benchmarks refuse the test command's dev-profile FMUs.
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
        /// Package the libraries a build of the workspace in that profile left, without building them.
        #[arg(long)]
        no_build: bool,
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
        Task::Dist { profile, no_build } => package::dist(&profile, !no_build),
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
