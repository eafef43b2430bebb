//! The static solver's factorisation on a track, by fill-reducing order: the plate units and rail interface it is
//! substructured into, factor size, symbolic and numeric factorisation time, refactorising one unit, solves.
//!
//! `cargo run --release -p track-solver --example factorisation -- [coarse|paper]` (default paper).

#[path = "common/mesh.rs"]
mod mesh;

use std::time::Instant;
use track_solver::track::SlabTrack;
use track_solver::track::statics::StaticSolver;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    env_logger::init();
    let mesh = std::env::args().nth(1).unwrap_or_else(|| "paper".into());
    let parameters = mesh::parameters(&mesh)?;
    let track = SlabTrack::new(&parameters)?;
    let closed = vec![true; track.isolation.len() + track.support.len()];
    // The subgrade contacts of the middle plate unit opened (as a heave's crest would open some).
    let middle = 0.5 * track.layout.length;
    let plate = track.layout.plates.iter().position(|p| p.0 <= middle && middle <= p.1).unwrap_or(0);
    let (a, b) = track.layout.plates[plate];
    let ni = track.isolation.len();
    let mut opened = closed.clone();
    for (c, s) in track.support.iter().enumerate() {
        let x = track.solid.coordinates[s.node][0];
        if x > a + 0.25 * (b - a) && x < a + 0.5 * (b - a) {
            opened[ni + c] = false;
        }
    }
    let load = track.gravity_loads();
    // A load on the middle unit's nodes only.
    let x = track.dof_positions();
    let local: Vec<f64> = load.iter().zip(&x).map(|(f, x)| if *x > a && *x < b { *f } else { 0.0 }).collect();
    println!("{mesh} track: {} degrees of freedom, {} contacts", track.masses_len(), closed.len());
    println!(
        "| order | parts (distinct patterns) | interface | factor values | symbolic [s] | numeric [s] (units factorised) | one unit refactorised [s] | solve [s] | solve, one unit loaded [s] |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    for (name, nd) in [("nested dissection (METIS)", true), ("approximate minimum degree (faer)", false)] {
        let started = Instant::now();
        let solver = StaticSolver::with_ordering(&track, nd)?;
        let symbolic = started.elapsed().as_secs_f64();
        let started = Instant::now();
        let factor = solver.factorise_status(&track, &closed, None)?;
        let numeric = started.elapsed().as_secs_f64();
        let factorised = factor.factorised();
        let started = Instant::now();
        let u = factor.solve_vector(&load);
        let solve = started.elapsed().as_secs_f64();
        let started = Instant::now();
        let factor = solver.factorise_status(&track, &opened, Some(factor))?;
        let one = started.elapsed().as_secs_f64();
        let started = Instant::now();
        let _ = factor.solve_vector(&local);
        let solve_local = started.elapsed().as_secs_f64();
        let sag = u.iter().fold(0.0f64, |m, v| m.min(*v));
        println!(
            "| {name} | {} ({}) | {} | {} | {symbolic:.2} | {numeric:.2} ({}) | {one:.2} ({} part) | {solve:.3} | {solve_local:.3} | (lowest displacement {sag:.6e} m)",
            solver.pattern().parts(),
            solver.pattern().distinct_parts(),
            solver.pattern().interface_len(),
            solver.factor_len(),
            factorised,
            factor.refactorised()
        );
    }
    Ok(())
}
