//! The paper-class slab track's explicit steps as the track model runs them (loads on the rails, gravity the
//! set-up's steady load, so the node update reads the concrete's inverse masses and gravity from the node table),
//! or with gravity handed to every call (`--per-call-gravity`: the update then reads the per-degree-of-freedom
//! vectors, as it did before the node table), for measuring what the table saves: wall time per step, and — run
//! under `valgrind --tool=cachegrind --cache-sim=yes` with the machine's L1d and L3 given — the cache misses of
//! each function. Prints the track's counts and a hash of the final state's bits (displacements, velocities,
//! accelerations, energies), equal for both ways — and for two builds whose steps must give the same bits (the batch
//! plan's before and after were compared so, `docs/track-solver-performance.md`). Two calls of the given number of
//! steps run; the second is timed (the difference of two runs with different step counts gives a step's cache misses
//! without the set-up's).
//!
//! `cargo run --release -p track-solver --example step_memory -- [--length 158.76] [--steps 20] [--threads 1]
//! [--per-call-gravity]` (158.76 m: the track of the coupled systems, `xtask/src/systems.rs`).

use std::hash::{Hash, Hasher};
use track_solver::integrator::{Checks, ExplicitState, Setup, Structure, Workspace};
use track_solver::track::{SlabTrack, TrackParameters};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let value = |flag: &str, default: f64| {
        args.iter()
            .position(|a| a == flag)
            .and_then(|i| args.get(i + 1))
            .map_or(default, |v| v.parse().unwrap_or_else(|_| panic!("{flag} {v}: a number is expected")))
    };
    let length = value("--length", 158.76);
    let steps = value("--steps", 20.0) as u64;
    let threads = value("--threads", 1.0) as usize;
    let per_call = args.iter().any(|a| a == "--per-call-gravity");
    let mut track = SlabTrack::new(&TrackParameters { length, ..TrackParameters::paper_class() }).unwrap();
    track.solid.parallel = threads > 1;
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
    let n = track.dofs();
    // The coupled runs' substep: 1e-4 s in 7 (0.9 × the stable step 1.7534e-5 s, docs/track-solver-performance.md).
    let dt = 1e-4 / 7.0;
    let rails = Setup::of(&track).unwrap().with_loaded_dofs(track.rail_dofs()).unwrap();
    let (setup, gravity) = if per_call {
        (rails, track.gravity_loads())
    } else {
        (rails.with_steady_load(track.gravity_loads()).unwrap(), Vec::new())
    };
    println!(
        "{length} m, {} hex8, {n} degrees of freedom, {} isolation pairs, {} support nodes, node table {} nodes, \
         {threads} threads, gravity {}",
        track.solid.elements(),
        track.isolation.len(),
        track.support.len(),
        if per_call { 0 } else { setup.table_nodes() },
        if per_call { "per call" } else { "in the set-up" }
    );
    let mut state = ExplicitState::new(vec![0.0; n], vec![0.0; n], 0.0, dt).unwrap();
    let mut work = Workspace::default();
    let dof = track.rail_offset(0) + 2;
    let checks = Checks { check_interval: 100, blow_up_factor: 1e12 };
    let mut call = |state: &mut ExplicitState| {
        let t = state.time();
        let interval = (t, t + steps as f64 * dt, dt);
        pool.install(|| {
            state.advance_interval(&track, &setup, &gravity, &mut work, interval, steps, checks, |_, f| f[dof] = -1.0)
        })
        .unwrap();
    };
    // The first call sizes the work vectors; the second is timed.
    call(&mut state);
    let started = std::time::Instant::now();
    call(&mut state);
    let per_step = started.elapsed().as_secs_f64() / steps as f64;
    let mut hash = std::collections::hash_map::DefaultHasher::new();
    let e = state.energy;
    let energies = [e.kinetic, e.strain, e.hourglass, e.contact, e.external_work, e.dissipated];
    for x in state.displacement.iter().chain(&state.velocity).chain(&state.acceleration).chain(&energies) {
        x.to_bits().hash(&mut hash);
    }
    println!("{:.3} ms per step; state hash {:016x}", per_step * 1e3, hash.finish());
}
