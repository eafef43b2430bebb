//! The paper-class run: the explicit Model-C preload of a heave on the paper-class mesh (gravity settling, the heave
//! ramped and relaxed — [`track_solver::track::preload::explicit`]), then one CRH3 car's eight static wheel loads
//! (78.48 kN each, axles 2.5 m apart in a bogie, bogie centres 17.375 m apart; railway-data.md §2) running at
//! 300 km/h over the heave on the undamped-by-relaxation track (fastener, subgrade and rail-end damping only).
//! Records Position A (slab end over the plate end nearest the crest: vertical displacement, and acceleration both
//! instantaneous and averaged over the 0.5 ms record interval and over 5 ms),
//! Position B (plate–subgrade contact pressure where the preload's gap is largest) and the rail under the leading
//! wheel; writes `docs/paper-run/` (CSV, SVG, Markdown with the wall-clock time).
//!
//! `cargo run --release -p track-solver --example paper_run -- [coarse|paper] [wavelength m] [amplitude m] [run s]`
//! (defaults: paper, 5, 0.010, 0.8; `PLATE_DEPTH` [m] overrides the foundation plate's 0.10 m of Table 2, and the
//! output names then carry it). The loads enter with a smooth 0.05 s ramp so that their sudden appearance
//! does not shake the track; the leading axle starts 25 m from the model's start.
//!
//! `MODEL=B` runs the paper's Model-B instead ([`track_solver::track::variants`]): the gravity state G with the
//! plate–subgrade gaps of the implicit preload imported as voids, the structure unstressed by the heave, settled
//! under gravity before the loads ([`track_solver::track::preload::settle`]: the plate over the voids sinks into
//! them); the output names then end in `-model-b`. (Model-A differs from no frost only by the rail irregularity,
//! which constant wheel loads do not feel.)

#[path = "common/mesh.rs"]
mod mesh;

use plotters::prelude::BLUE;
use std::fmt::Write as _;
use std::time::Instant;
use track_solver::integrator::{Checks, ExplicitState, Structure, stable_step};
use track_solver::rail::RailLoad;
use track_solver::track::preload::{self, ExplicitControls};
use track_solver::track::run::{RunControls, Workspace};
use track_solver::track::variants::Variant;
use track_solver::track::{SlabTrack, TrackModel, variants};
use wheel_rail::heave::CosineHeave;

/// Static wheel load of the CRH3 (64 t on 8 wheels) [N] (railway-data.md §2).
const WHEEL_LOAD: f64 = 78_480.0;
/// Axle positions behind the leading axle [m]: 2.5 m axle distance, 17.375 m bogie distance (paper Table 1).
const AXLES: [f64; 4] = [0.0, 2.5, 17.375, 19.875];
/// Speed [m/s] (300 km/h, paper §3).
const SPEED: f64 = 300.0 / 3.6;
/// Load ramp [s].
const RAMP: f64 = 0.05;
/// Leading axle at the start of the run [m].
const START: f64 = 25.0;
/// Record intervals of the longer acceleration average (ten: 5 ms at the 0.5 ms record interval, a 200 Hz window).
const AVERAGE_INTERVALS: usize = 10;

#[path = "common/plot.rs"]
mod plot;

fn plot(
    path: &std::path::Path,
    title: &str,
    y_label: &str,
    t: &[f64],
    y: &[f64],
) -> Result<(), Box<dyn std::error::Error>> {
    let series = [("", y.to_vec(), BLUE)];
    plot::lines(
        path,
        title,
        "time since the loads started [s]",
        y_label,
        t,
        &series,
        &plot::Style { size: (1000, 380), stroke: 1, legend: false },
    )
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    env_logger::init();
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mesh = args.first().map(String::as_str).unwrap_or("paper");
    let wavelength: f64 = args.get(1).map(|s| s.parse()).transpose()?.unwrap_or(5.0);
    let amplitude: f64 = args.get(2).map(|s| s.parse()).transpose()?.unwrap_or(0.010);
    let run_time: f64 = args.get(3).map(|s| s.parse()).transpose()?.unwrap_or(0.8);
    let mut parameters = mesh::parameters(mesh)?;
    // PLATE_DEPTH [m] overrides the foundation plate's depth (Table 2 prints 0.10 m; the data sheet's real plate is
    // 0.30 m) — the sensitivity study, as in `preload_study`; the output names carry it.
    let plate_depth: Option<f64> = std::env::var("PLATE_DEPTH").ok().map(|s| s.parse()).transpose()?;
    if let Some(d) = plate_depth {
        parameters.plate.depth = d;
    }
    let wall = Instant::now();
    let mut track = SlabTrack::new(&parameters)?;
    track.solid.parallel = true;
    let (hex, beams) = track.element_count();
    let plate = track.layout.plates[track.layout.plates.len() / 2];
    let crest = plate.0 + 0.5 * parameters.slab.length;
    let heave = CosineHeave::new(amplitude, wavelength, crest)?;
    let end = START + SPEED * run_time;
    if START - AXLES[3] < 1.0 || end > track.layout.length - 1.0 {
        return Err(format!(
            "the car must stay on the model: axles from {:.1} m to {end:.1} m on a {:.1} m track",
            START - AXLES[3],
            track.layout.length
        )
        .into());
    }
    let built = wall.elapsed().as_secs_f64();
    let model_b = match std::env::var("MODEL").as_deref() {
        Ok("B") => true,
        Ok("C") | Err(_) => false,
        Ok(other) => return Err(format!("MODEL must be B or C, not {other}").into()),
    };
    let preload_start = Instant::now();
    let controls = ExplicitControls::default();
    // (state, the start phase's row label, its steps, kinetic/stored and out-of-balance/load at its end)
    let (state, start_phase, start_steps, (kinetic_ratio, residual_ratio)) = if model_b {
        let states = variants::variants(&mut track, &heave, 2, 1e-6)?;
        let b = &states[2];
        b.apply_surface(&mut track);
        let n = track.dofs();
        let mut state =
            ExplicitState::new(b.displacement.clone(), vec![0.0; n], 0.0, controls.safety * stable_step(&track))?;
        state.steady_load = track.gravity_loads();
        state.history.clone_from(&b.history);
        let (steps, ratios) = preload::settle(&track, &mut state, &controls)?;
        (
            state,
            "implicit preload, Model-B voids under the gravity state, settled under gravity".to_string(),
            steps,
            ratios,
        )
    } else {
        let (state, report) = preload::explicit(&mut track, &heave, &controls)?;
        (
            state,
            format!("explicit preload (gravity, {} s heave ramp, relaxation)", controls.ramp_time),
            report.steps[0] + report.steps[1],
            (report.kinetic_ratio, report.residual_ratio),
        )
    };
    let t_preload = preload_start.elapsed().as_secs_f64();
    let preload_time = state.time();
    let a_node = track.position_a(crest);
    let b_support = track.position_b(&state.displacement);
    // The isolation pair and the support node under Position A (nearest in plan), to tell the slab unit's motion
    // from the plate's.
    let plan = |n: usize| [track.solid.coordinates[n][0], track.solid.coordinates[n][1]];
    let near = |n: usize, at: [f64; 2]| (plan(n)[0] - at[0]).powi(2) + (plan(n)[1] - at[1]).powi(2);
    let a_plan = plan(a_node);
    let a_pair = (0..track.isolation.len())
        .min_by(|&i, &j| near(track.isolation[i].upper, a_plan).total_cmp(&near(track.isolation[j].upper, a_plan)))
        .unwrap_or(0);
    let a_support = (0..track.support.len())
        .min_by(|&i, &j| near(track.support[i].node, a_plan).total_cmp(&near(track.support[j].node, a_plan)))
        .unwrap_or(0);
    let t0 = state.time();
    let steps = (run_time / state.dt).ceil() as u64;
    let record_every = ((0.5e-3 / state.dt).round() as u64).max(1);
    let checks = Checks { check_interval: record_every, blow_up_factor: 1e6 };
    // The moving-load phase runs through the facade, one record interval per call: record_every substeps of
    // (record_every·Δt resolved to the picosecond)/record_every, the preload's Δt to within 1e-9.
    let dt = state.dt;
    let variant = if model_b { Variant::ModelB } else { Variant::ModelC };
    let (model, mut run) =
        TrackModel::continuing(track, variant, state, RunControls { safety: controls.safety, checks })?;
    let track = model.track();
    let mut work = Workspace::default();
    let mut rows: Vec<[f64; 11]> = Vec::new();
    // Position A's velocity u̇_{n−½} at the start and at every record, for its accelerations averaged over the last
    // record interval and over the last ten: (u̇ now − u̇ then)/(t now − t then) is exactly the mean of the steps'
    // accelerations in between — what an accelerometer read through a moving-average (box) filter of that length
    // reports, where the instantaneous nodal acceleration also carries the clapping's content up to the mesh's
    // highest frequencies.
    let mut a_velocity = vec![(t0, run.velocity()[3 * a_node + 2])];
    let averaged = |history: &[(f64, f64)], intervals: usize| match history.len().checked_sub(intervals + 1) {
        Some(then) => {
            let ((t1, v1), (t2, v2)) = (history[then], history[history.len() - 1]);
            (v2 - v1) / (t2 - t1)
        }
        None => f64::NAN,
    };
    // The preload's heave does work through the rising ground that is not external work, so the balance is taken
    // over the moving-load phase: (change of the balance) / (external work in the phase).
    let (balance0, work0) = (run.energy().balance(), run.energy().external_work);
    let run_start = Instant::now();
    let mut failure = None;
    let mut taken = 0;
    while taken < steps {
        let k = record_every.min(steps - taken);
        // Gravity is the preloaded state's steady load; the closure adds the wheel loads.
        let result = model.advance(&mut run, &mut work, k as f64 * dt, |m, f| {
            let t = m.time;
            let s = ((t - t0) / RAMP).clamp(0.0, 1.0);
            let weight = s * s * (3.0 - 2.0 * s);
            let lead = START + SPEED * (t - t0);
            for offset in AXLES {
                for rail in 0..2 {
                    // On the model by construction (checked above); a failure here would be a bug, so it panics.
                    track
                        .add_rail_load(
                            rail,
                            lead - offset,
                            &RailLoad { force: [0.0, 0.0, -weight * WHEEL_LOAD], torque: 0.0 },
                            f,
                        )
                        .expect("wheel on the rail");
                }
            }
        });
        if let Err(e) = result {
            failure = Some(e);
            break;
        }
        taken += k;
        let t = run.time() - t0;
        let lead = START + SPEED * t;
        let rail = track.rail_point(0, lead, run.displacement(), run.velocity())?;
        let pressure = b_support.map_or(f64::NAN, |i| track.contact_pressure(run.displacement(), i));
        let e = run.energy();
        a_velocity.push((run.time(), run.velocity()[3 * a_node + 2]));
        rows.push([
            t,
            run.displacement()[3 * a_node + 2],
            run.acceleration()[3 * a_node + 2],
            pressure,
            rail.displacement[2],
            (e.balance() - balance0) / (e.external_work - work0).abs().max(f64::MIN_POSITIVE),
            track.isolation_gap_of(run.displacement(), a_pair),
            track.support_gap_of(run.displacement(), a_support),
            e.hourglass / (e.strain + e.hourglass).max(f64::MIN_POSITIVE),
            averaged(&a_velocity, 1),
            averaged(&a_velocity, AVERAGE_INTERVALS),
        ]);
    }
    let t_run = run_start.elapsed().as_secs_f64();
    let total = wall.elapsed().as_secs_f64();
    let dir = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../docs/paper-run");
    std::fs::create_dir_all(&dir)?;
    let mut name = format!("{mesh}-{wavelength}m-{:.0}mm", amplitude * 1e3);
    if let Some(d) = plate_depth {
        name.push_str(&format!("-plate-{:.0}mm", d * 1e3));
    }
    if model_b {
        name.push_str("-model-b");
    }
    let mut csv = csv::Writer::from_path(dir.join(format!("{name}.csv")))?;
    csv.write_record([
        "time since the loads started [s]",
        "Position A slab vertical displacement [m]",
        "Position A slab vertical acceleration [m/s^2]",
        "Position B contact pressure [Pa]",
        "rail 0 vertical displacement under the leading wheel [m]",
        "energy balance change / external work, moving-load phase [1]",
        "isolation-layer gap under Position A [m]",
        "plate-subgrade gap under Position A [m]",
        "hourglass / (strain + hourglass) energy [1]",
        "Position A slab vertical acceleration averaged over the record interval [m/s^2]",
        "Position A slab vertical acceleration averaged over ten record intervals [m/s^2]",
    ])?;
    for r in &rows {
        csv.write_record(r.iter().map(|v| v.to_string()))?;
    }
    csv.flush()?;
    let col = |c: usize| rows.iter().map(|r| r[c]).collect::<Vec<f64>>();
    let t = col(0);
    if t.len() > 1 {
        plot(
            &dir.join(format!("{name}-position-a-displacement.svg")),
            &format!("Position A slab vertical displacement, {name}"),
            "w [mm]",
            &t,
            &col(1).iter().map(|v| v * 1e3).collect::<Vec<_>>(),
        )?;
        plot(
            &dir.join(format!("{name}-position-a-acceleration.svg")),
            &format!("Position A slab vertical acceleration, {name}"),
            "a [m/s²]",
            &t,
            &col(2),
        )?;
        plot(
            &dir.join(format!("{name}-position-b-pressure.svg")),
            &format!("Position B plate–subgrade contact pressure, {name}"),
            "p [kPa]",
            &t,
            &col(3).iter().map(|v| v * 1e-3).collect::<Vec<_>>(),
        )?;
    }
    // NaN (the averages' first rows) is skipped: f64::min and max return the other operand.
    let range = |c: usize| col(c).iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(*v), b.max(*v)));
    let simulated = run.time();
    let mut md = String::new();
    writeln!(
        md,
        "# Paper-class run {name}: {}, then one CRH3 car at 300 km/h\n",
        if model_b { "Model-B" } else { "Model-C preload" }
    )?;
    writeln!(
        md,
        "Model: {:.2} m, {hex} hex8 + {beams} rail elements, {} degrees of freedom, foundation plate {:.2} m deep, built in {built:.1} s. Heave {:.0} mm over {wavelength} m, crest at x = {crest:.3} m.\n",
        track.layout.length,
        track.masses_len(),
        parameters.plate.depth,
        amplitude * 1e3
    )?;
    writeln!(md, "| phase | simulated [s] | steps | wall clock [s] |\n|---|---|---|---|")?;
    writeln!(md, "| {start_phase} | {preload_time:.4} | {start_steps} | {t_preload:.1} |")?;
    writeln!(md, "| moving loads | {:.4} | {taken} | {t_run:.1} |", simulated - preload_time)?;
    writeln!(md, "| total (incl. building) | {simulated:.4} | {} | {total:.1} |\n", run.substeps())?;
    writeln!(
        md,
        "Δt = {:.4e} s (0.9 × the stable step), 2 threads; {:.1} µs per step, {:.1} ns per hex8 element-cycle in the moving-load phase.\n",
        dt,
        t_run / taken.max(1) as f64 * 1e6,
        t_run / (taken.max(1) as f64 * hex as f64) * 1e9
    )?;
    writeln!(
        md,
        "{} end: kinetic/stored {kinetic_ratio:.1e}, out-of-balance/load {residual_ratio:.1e}.",
        if model_b { "Settling" } else { "Preload" }
    )?;
    let (a_lo, a_hi) = range(1);
    let (acc_lo, acc_hi) = range(2);
    let (p_lo, p_hi) = range(3);
    let (w_lo, w_hi) = range(4);
    let (b_lo, b_hi) = range(5);
    let (_, iso_hi) = range(6);
    let (sub_lo, sub_hi) = range(7);
    let (hg_lo, hg_hi) = range(8);
    let (avg1_lo, avg1_hi) = range(9);
    let (avg10_lo, avg10_hi) = range(10);
    writeln!(
        md,
        "Position A (node {a_node}, x = {:.3} m): displacement {:.3} to {:.3} mm, acceleration {acc_lo:.2} to {acc_hi:.2} m/s². Position B: {}. Rail under the leading wheel: {:.3} to {:.3} mm. Energy balance change / external work in the moving-load phase: {b_lo:.2e} to {b_hi:.2e}.\n",
        track.solid.coordinates[a_node][0],
        a_lo * 1e3,
        a_hi * 1e3,
        match b_support {
            Some(i) => format!(
                "support node at x = {:.3} m, contact pressure {:.1} to {:.1} kPa",
                track.solid.coordinates[track.support[i].node][0],
                p_lo * 1e-3,
                p_hi * 1e-3
            ),
            None => "no contact loss".into(),
        },
        w_lo * 1e3,
        w_hi * 1e3
    )?;
    let interval = record_every as f64 * dt;
    writeln!(
        md,
        "Position A acceleration averaged over {:.2} ms (the record interval): {avg1_lo:.2} to {avg1_hi:.2} m/s²; over {:.1} ms: {avg10_lo:.2} to {avg10_hi:.2} m/s² (the mean of the steps' accelerations in each window, from the velocity: what a box-filtered accelerometer reads; the paper does not state how its accelerations were sampled or filtered).\n",
        interval * 1e3,
        AVERAGE_INTERVALS as f64 * interval * 1e3
    )?;
    let off = if iso_hi > 1e-6 {
        " (slab unit off the plate)"
    } else {
        " (slab unit on the plate throughout: gap ≤ 1 µm)"
    };
    writeln!(
        md,
        "Under Position A: isolation-layer gap up to {:.3} mm{off}, plate–subgrade gap {:.3} to {:.3} mm.\n",
        iso_hi * 1e3,
        sub_lo * 1e3,
        sub_hi * 1e3
    )?;
    writeln!(
        md,
        "Hourglass share of the stored strain energy (assumed-strain stabilisation: the physical bending part of the one-point element): {:.2}% to {:.2}%.\n",
        hg_lo * 100.0,
        hg_hi * 100.0
    )?;
    // After the last axle has passed Position A: how much the slab end still moves.
    let passed = (track.solid.coordinates[a_node][0] + AXLES[3] - START) / SPEED + 0.05;
    let after: Vec<f64> = rows.iter().filter(|r| r[0] > passed).map(|r| r[1]).collect();
    if after.len() > 1 {
        let (lo, hi) = after.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(*v), b.max(*v)));
        let preloaded = rows.first().map_or(f64::NAN, |r| r[1]);
        let reading = if hi - lo > 1e-3 {
            "the slab unit over the crest keeps rocking with its contacts open, resisted only by the fasteners' dampers — the concrete has no material damping in this model; damping the closed contacts (ζ = 0.2, an experiment on the coarse mesh) left the rocking unchanged (the paper reports a 4.38 mm upturn and slab accelerations of ≈ 30 m/s² in Model-B)"
        } else {
            "the track has settled to within 1 mm"
        };
        writeln!(
            md,
            "After the last axle has passed Position A (from t = {passed:.3} s on) the slab end moves between {:.3} and {:.3} mm ({}: {:.3} mm): {reading}.\n",
            lo * 1e3,
            hi * 1e3,
            if model_b { "settled" } else { "preloaded" },
            preloaded * 1e3
        )?;
    }
    if let Some(e) = &failure {
        writeln!(
            md,
            "**The run stopped early** after {taken} of {steps} moving-load steps: {e}. The rows above are what it wrote.\n"
        )?;
    }
    writeln!(
        md,
        "Files: `{name}.csv` (every {record_every} steps), `{name}-position-a-displacement.svg`, `{name}-position-a-acceleration.svg`, `{name}-position-b-pressure.svg`.\n"
    )?;
    let mut env = plate_depth.map_or(String::new(), |d| format!("PLATE_DEPTH={d} "));
    if model_b {
        env.push_str("MODEL=B ");
    }
    writeln!(
        md,
        "Produced by `{env}cargo run --release -p track-solver --example paper_run -- {mesh} {wavelength} {amplitude} {run_time}`."
    )?;
    std::fs::write(dir.join(format!("{name}.md")), &md)?;
    println!("{md}");
    match failure {
        Some(e) => Err(format!("run failed after {taken} steps: {e} (results so far in {})", dir.display()).into()),
        None => Ok(()),
    }
}
