//! The paper's Figure 8 check as a study: preload a heave by the implicit and the explicit method, compare the rail's
//! vertical deformation and the foundation plate's longitudinal stress along the track, and write the profiles (CSV),
//! plots (SVG) and a summary (Markdown) to `docs/preload/`.
//!
//! `cargo run --release -p track-solver --example preload_study -- [coarse|paper] [wavelength m] [amplitude m] [implicit-only]`
//! (defaults: paper, 10, 0.010; `HEAVE_INCREMENTS`, default 2, sets the implicit heave steps — on the coarse
//! four-plate track 1 and 10 increments differ by 0.4% in plate stress; `PLATE_DEPTH` [m] overrides the foundation
//! plate's depth, 0.10 m by default as Table 2 prints it).

#[path = "common/mesh.rs"]
mod mesh;

use plotters::prelude::{BLACK, BLUE, RED, RGBColor};
use std::fmt::Write as _;
use std::time::Instant;
use track_solver::track::SlabTrack;
use track_solver::track::preload::{self, ExplicitControls, Profiles};
use wheel_rail::heave::CosineHeave;

#[path = "common/plot.rs"]
mod plot;

fn plot(
    path: &std::path::Path,
    title: &str,
    y_label: &str,
    x: &[f64],
    series: &[(&str, Vec<f64>, RGBColor)],
) -> Result<(), Box<dyn std::error::Error>> {
    plot::lines(
        path,
        title,
        "x along the track [m]",
        y_label,
        x,
        series,
        &plot::Style { size: (1000, 420), stroke: 2, legend: true },
    )
}

fn worst(a: &[f64], b: &[f64]) -> f64 {
    let peak = a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    a.iter().zip(b).fold(0.0f64, |m, (p, q)| m.max((p - q).abs())) / peak
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    env_logger::init();
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mesh = args.first().map(String::as_str).unwrap_or("paper");
    let wavelength: f64 = args.get(1).map(|s| s.parse()).transpose()?.unwrap_or(10.0);
    let amplitude: f64 = args.get(2).map(|s| s.parse()).transpose()?.unwrap_or(0.010);
    let implicit_only = args.get(3).is_some_and(|s| s == "implicit-only");
    let increments: usize = std::env::var("HEAVE_INCREMENTS").ok().map(|s| s.parse()).transpose()?.unwrap_or(2);
    let mut parameters = mesh::parameters(mesh)?;
    // PLATE_DEPTH [m] overrides the foundation plate's depth (Table 2 prints 0.10 m; the data sheet's real plate is
    // 0.30 m) — the sensitivity study; the output names carry it.
    let plate_depth: Option<f64> = std::env::var("PLATE_DEPTH").ok().map(|s| s.parse()).transpose()?;
    if let Some(d) = plate_depth {
        parameters.plate.depth = d;
    }
    let built = Instant::now();
    let mut track = SlabTrack::new(&parameters)?;
    track.solid.parallel = true;
    let (hex, beams) = track.element_count();
    let crest = {
        // under the quarter point of the middle foundation plate: the middle of its first slab (paper §2.3)
        let plate = track.layout.plates[track.layout.plates.len() / 2];
        plate.0 + 0.5 * parameters.slab.length
    };
    let heave = CosineHeave::new(amplitude, wavelength, crest)?;
    let name = match plate_depth {
        Some(d) => format!("{mesh}-{wavelength}m-{:.0}mm-plate-{:.0}mm", amplitude * 1e3, d * 1e3),
        None => format!("{mesh}-{wavelength}m-{:.0}mm", amplitude * 1e3),
    };
    let mut summary = String::new();
    writeln!(summary, "# Preload {name}: explicit vs implicit (paper Figure 8)\n")?;
    writeln!(
        summary,
        "Model: {:.2} m, {hex} hex8 + {beams} rail elements, {} degrees of freedom, foundation plate {:.2} m deep, built in {:.1} s. Heave: {:.0} mm over {wavelength} m, crest at x = {crest:.3} m (quarter point of the middle plate).\n",
        track.layout.length,
        track.masses_len(),
        parameters.plate.depth,
        built.elapsed().as_secs_f64(),
        amplitude * 1e3
    )?;
    let start = Instant::now();
    let (_, implicit) = preload::implicit(&mut track, &heave, increments, 1e-6)?;
    let t_implicit = start.elapsed().as_secs_f64();
    writeln!(
        summary,
        "- implicit: {increments} heave increments, out-of-balance ≤ 1e-6 of the largest load, {} iterations, {} factorisations, {t_implicit:.1} s",
        implicit.iterations, implicit.factorisations
    )?;
    println!("implicit {t_implicit:.1} s");
    let a = track.profiles(&implicit.displacement);
    let b: Option<Profiles> = if implicit_only {
        None
    } else {
        let start = Instant::now();
        let controls = ExplicitControls::default();
        let (state, report) = preload::explicit(&mut track, &heave, &controls)?;
        let t = start.elapsed().as_secs_f64();
        writeln!(
            summary,
            "- explicit: Δt = {:.3e} s, {} + {} steps (gravity, heave with a {} s ramp), kinetic/stored {:.1e}, out-of-balance/load {:.1e}, {t:.1} s on 2 threads",
            report.dt,
            report.steps[0],
            report.steps[1],
            controls.ramp_time,
            report.kinetic_ratio,
            report.residual_ratio
        )?;
        println!("explicit {t:.1} s");
        Some(track.profiles(&state.displacement))
    };
    let dir = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../docs/preload");
    std::fs::create_dir_all(&dir)?;
    if let Some(b) = &b {
        let (rail, stress) = (worst(&a.rail_vertical, &b.rail_vertical), worst(&a.plate_stress, &b.plate_stress));
        writeln!(
            summary,
            "\nLargest difference along the whole track, relative to the peak: rail vertical deformation {:.2}%, plate longitudinal top-surface stress {:.2}% (criterion: 2%).",
            rail * 100.0,
            stress * 100.0
        )?;
    }
    let peak = a.rail_vertical.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let gaps: Vec<f64> = a.gap_x.iter().zip(&a.gap).filter(|(_, g)| **g > 1e-6).map(|(x, _)| *x).collect();
    writeln!(
        summary,
        "Rail lifted by up to {:.3} mm; largest plate gap {:.3} mm; gaps over 1 µm between x = {:.2} and {:.2} m; plate stress {:.3} to {:.3} MPa (implicit).\n",
        peak * 1e3,
        a.gap.iter().cloned().fold(0.0, f64::max) * 1e3,
        gaps.first().copied().unwrap_or(f64::NAN),
        gaps.last().copied().unwrap_or(f64::NAN),
        a.plate_stress.iter().cloned().fold(f64::INFINITY, f64::min) * 1e-6,
        a.plate_stress.iter().cloned().fold(f64::NEG_INFINITY, f64::max) * 1e-6
    )?;
    writeln!(
        summary,
        "Profiles: `{name}-rail.csv`, `{name}-plate.csv`, `{name}-gap.csv`; plots: `{name}-rail.svg`, `{name}-stress.svg`, `{name}-gap.svg`.\n"
    )?;
    let env = match plate_depth {
        Some(d) => format!("PLATE_DEPTH={d} "),
        None => String::new(),
    };
    writeln!(
        summary,
        "Produced by `{env}cargo run --release -p track-solver --example preload_study -- {mesh} {wavelength} {amplitude}`."
    )?;
    let mut csv = csv::Writer::from_path(dir.join(format!("{name}-rail.csv")))?;
    csv.write_record(["x [m]", "rail vertical implicit [m]", "rail vertical explicit [m]"])?;
    for i in 0..a.rail_x.len() {
        csv.write_record([
            a.rail_x[i].to_string(),
            a.rail_vertical[i].to_string(),
            b.as_ref().map_or(String::new(), |b| b.rail_vertical[i].to_string()),
        ])?;
    }
    let mut csv = csv::Writer::from_path(dir.join(format!("{name}-plate.csv")))?;
    csv.write_record(["x [m]", "plate longitudinal stress implicit [Pa]", "plate longitudinal stress explicit [Pa]"])?;
    for i in 0..a.plate_x.len() {
        csv.write_record([
            a.plate_x[i].to_string(),
            a.plate_stress[i].to_string(),
            b.as_ref().map_or(String::new(), |b| b.plate_stress[i].to_string()),
        ])?;
    }
    let mut csv = csv::Writer::from_path(dir.join(format!("{name}-gap.csv")))?;
    csv.write_record(["x [m]", "plate-subgrade gap implicit [m]", "subgrade surface [m]"])?;
    for i in 0..a.gap_x.len() {
        csv.write_record([
            a.gap_x[i].to_string(),
            a.gap[i].to_string(),
            wheel_rail::heave::HeaveShape::elevation(&heave, a.gap_x[i]).to_string(),
        ])?;
    }
    let mm = |v: &[f64]| v.iter().map(|x| x * 1e3).collect::<Vec<f64>>();
    let mpa = |v: &[f64]| v.iter().map(|x| x * 1e-6).collect::<Vec<f64>>();
    let mut rail = vec![("implicit", mm(&a.rail_vertical), BLUE)];
    let mut stress = vec![("implicit", mpa(&a.plate_stress), BLUE)];
    if let Some(b) = &b {
        rail.push(("explicit", mm(&b.rail_vertical), RED));
        stress.push(("explicit", mpa(&b.plate_stress), RED));
    }
    plot(
        &dir.join(format!("{name}-rail.svg")),
        &format!("Rail vertical deformation, {name}"),
        "w [mm]",
        &a.rail_x,
        &rail,
    )?;
    plot(
        &dir.join(format!("{name}-stress.svg")),
        &format!("Foundation-plate longitudinal stress (top surface, centre line), {name}"),
        "σxx [MPa]",
        &a.plate_x,
        &stress,
    )?;
    let surface: Vec<f64> =
        a.gap_x.iter().map(|x| wheel_rail::heave::HeaveShape::elevation(&heave, *x) * 1e3).collect();
    let bottom: Vec<f64> = a.gap.iter().zip(&surface).map(|(g, s)| g * 1e3 + s).collect();
    plot(
        &dir.join(format!("{name}-gap.svg")),
        &format!("Subgrade surface and plate bottom (centre line), {name}"),
        "z [mm]",
        &a.gap_x,
        &[("subgrade surface (heave)", surface, BLACK), ("plate bottom", bottom, BLUE)],
    )?;
    std::fs::write(dir.join(format!("{name}.md")), &summary)?;
    println!("{summary}");
    Ok(())
}
