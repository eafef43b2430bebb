//! What limits the explicit step of a slab track: the stable step 2/ω_max, the substeps a 1e-4 s communication step
//! then takes, and the parts the highest mode lives in (its kinetic-energy shares m·x², by rail motion and by
//! concrete component, layer height and direction) — for the whole track and again with the rails held, which gives
//! the limit of the concrete and its interfaces alone (what a rail integrated at its own, shorter substep would leave).
//!
//! `cargo run --release -p track-solver --example stable_step_limits -- [coarse|paper]` (default coarse).

#[path = "common/mesh.rs"]
mod mesh;

use std::collections::BTreeMap;
use track_solver::integrator::highest_mode;
use track_solver::rail::RAIL_DOFS;
use track_solver::track::SlabTrack;
use track_solver::track::links::Component;
use track_solver::track::run::RunControls;

/// Communication step the substep counts are given for [s].
const MACRO_STEP: f64 = 1e-4;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mesh = std::env::args().nth(1).unwrap_or_else(|| "coarse".into());
    let parameters = mesh::parameters(&mesh)?;
    let track = SlabTrack::new(&parameters)?;
    let rails: Vec<usize> = (track.rail_offset(0)..track.masses_len()).collect();
    println!("{mesh} track: {} degrees of freedom, {} of them in the rails", track.masses_len(), rails.len());
    println!();
    println!(
        "| held | stable step [s] | substeps of {MACRO_STEP:e} s (safety {}) | largest shares of the highest mode |",
        RunControls::default().safety
    );
    println!("|---|---|---|---|");
    for (held, name) in [(&[][..], "nothing"), (&rails[..], "the rails")] {
        let mode = highest_mode(&track, held);
        // As `stable_step` gives it and the track model takes its substeps.
        let step = mode.stable_step();
        let substeps = track_solver::clock::substeps(MACRO_STEP, RunControls::default().safety * step)?;
        let shares = shares(&track, &mode.shape);
        let listed: Vec<String> =
            shares.iter().take(4).map(|(part, share)| format!("{part} {:.1}%", 100.0 * share)).collect();
        println!("| {name} | {step:.4e} | {substeps} | {} |", listed.join(", "));
    }
    Ok(())
}

/// The mode's kinetic-energy shares m·x² / Σ m·x², by part, largest first.
fn shares(track: &SlabTrack, shape: &[f64]) -> Vec<(String, f64)> {
    let mass = track_solver::integrator::Structure::masses(track);
    let first_rail = track.rail_offset(0);
    let mut by_part = BTreeMap::<String, f64>::new();
    let total: f64 = shape.iter().zip(&mass).map(|(x, m)| m * x * x).sum();
    for (k, (x, m)) in shape.iter().zip(&mass).enumerate() {
        let part = if k >= first_rail {
            let motion =
                ["axial", "lateral", "vertical", "torsion", "vertical-bending rotation", "lateral-bending rotation"];
            format!("rail {}", motion[(k - first_rail) % RAIL_DOFS])
        } else {
            let node = k / 3;
            let kind = match track.component[node] {
                Component::Slab(_) => "slab unit",
                Component::Plate(_) => "plate",
            };
            format!("{kind} z = {:.3} m {}", track.solid.coordinates[node][2], ["x", "y", "z"][k % 3])
        };
        *by_part.entry(part).or_default() += m * x * x / total;
    }
    let mut out: Vec<(String, f64)> = by_part.into_iter().collect();
    out.sort_by(|a, b| b.1.total_cmp(&a.1));
    out
}
