//! The static solver's Cholesky factorisation on a track, by fill-reducing order: factor size, symbolic and numeric
//! factorisation time, one solve.
//!
//! `cargo run --release -p track-solver --example factorisation -- [coarse|paper]` (default paper).

use std::time::Instant;
use track_solver::track::statics::StaticSolver;
use track_solver::track::{SlabTrack, TrackParameters};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mesh = std::env::args().nth(1).unwrap_or_else(|| "paper".into());
    let parameters = match mesh.as_str() {
        "coarse" => TrackParameters::default(),
        "paper" => TrackParameters::paper_class(),
        other => return Err(format!("mesh must be coarse or paper, not {other}").into()),
    };
    let track = SlabTrack::new(&parameters)?;
    let closed = vec![true; track.isolation.len() + track.support.len()];
    let load = track.gravity_loads();
    println!("{mesh} track: {} degrees of freedom, {} contacts", track.masses_len(), closed.len());
    println!("| order | factor values | symbolic [s] | numeric [s] | solve [s] |");
    println!("|---|---|---|---|---|");
    for (name, nd) in [("nested dissection (METIS)", true), ("approximate minimum degree (faer)", false)] {
        let started = Instant::now();
        let solver = StaticSolver::with_ordering(&track, nd)?;
        let symbolic = started.elapsed().as_secs_f64();
        let started = Instant::now();
        let factor = solver.factorise_status(&track, &closed)?;
        let numeric = started.elapsed().as_secs_f64();
        let started = Instant::now();
        let u = factor.solve_vector(&load);
        let solve = started.elapsed().as_secs_f64();
        let sag = u.iter().fold(0.0f64, |m, v| m.min(*v));
        println!("| {name} | {} | {symbolic:.2} | {numeric:.2} | {solve:.3} | (lowest displacement {sag:.6e} m)", solver.factor_len());
    }
    Ok(())
}
