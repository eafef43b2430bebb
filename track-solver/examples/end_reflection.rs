//! Do the model's ends send waves back into the region of interest? A broadband vertical hammer blow on both rails (a
//! Ricker wavelet of 100 Hz centre frequency, 50 kN peak per rail, content to ≈ 300 Hz: above the rail-on-fastener
//! cut-on, where rail waves propagate), from the gravity equilibrium, and the rail's vertical response at two
//! points, in two cases:
//! - the blow at the middle of the track, observed there and 10 m away (the edge of a 20 m heave zone);
//! - the blow 15 m from the start of the track (where a car's last axle starts in `paper_run`), observed there and
//!   at the middle (the region of interest).
//!
//! Each case runs on the default model (11 plates, 124.7 m) with the absorbing rail ends (six dashpots per end), on
//! the same with free rail ends, and on the reference: 23 plates, with the blow and the observation points at the
//! same places relative to the plates, 6 plates farther from both ends (middle case) or 12 plates farther from the
//! start end (end case). Within the window no reflection from the reference's ends comes back (bending group speed
//! at 300 Hz ≈ 1.6 km/s: 68 m out and back takes ≥ 0.085 s more than on the short model).
//!
//! The concrete needs no absorber: slabs and foundation plates are separate units with gaps between them and the
//! subgrade is a local (Winkler) support, so the rails are the only waveguide along the track.
//!
//! `cargo run --release -p track-solver --example end_reflection -- [window s]` (default 0.15) writes
//! `docs/end-reflection/` (CSV, SVG, Markdown).

use plotters::prelude::{BLACK, BLUE, RED};
use std::fmt::Write as _;
use std::time::Instant;
use track_solver::integrator::{Checks, ExplicitState, Structure};
use track_solver::rail::RailLoad;
use track_solver::track::statics::{Equilibrium, StaticSolver};
use track_solver::track::{SlabTrack, TrackParameters};

#[path = "common/plot.rs"]
mod plot;

/// Centre frequency of the blow [Hz].
const FREQUENCY: f64 = 100.0;
/// Peak force per rail [N].
const PEAK: f64 = 50e3;
/// Distance of the second observation point from the blow [m].
const AWAY: f64 = 10.0;
/// Sampling interval of the record [s].
const SAMPLE: f64 = 2e-4;

/// The Ricker wavelet (1 − 2a)·e^(−a), a = (π f (t − t₀))², t₀ = 1.5/f.
fn ricker(t: f64) -> f64 {
    let a = (std::f64::consts::PI * FREQUENCY * (t - 1.5 / FREQUENCY)).powi(2);
    (1.0 - 2.0 * a) * (-a).exp()
}

/// Where a case puts the blow and the two observation points, from the start of the 11-plate model [m], and how many
/// plates the reference adds before the start.
#[derive(Clone, Copy)]
struct Case {
    name: &'static str,
    blow: f64,
    observe: [f64; 2],
    observe_names: [&'static str; 2],
    shift_plates: usize,
}

/// A run's record rows, the model length [m] and the wall-clock time [s].
type Record = (Vec<[f64; 3]>, f64, f64);

/// One run: the record (time, rail 0 vertical displacement change at the two observation points [m]), the model
/// length and the wall-clock time.
fn run(
    plates: usize,
    absorbing: bool,
    window: f64,
    case: &Case,
    shift: usize,
) -> Result<Record, Box<dyn std::error::Error>> {
    let wall = Instant::now();
    let mut p = TrackParameters::default();
    let plate_length = p.slab_period() * p.slabs_per_plate as f64;
    p.length = plates as f64 * plate_length;
    p.rail_end_dashpots = if absorbing { p.rail_end_dashpots } else { None };
    let track = SlabTrack::new(&p)?;
    let gravity = track.gravity_loads();
    let rest = StaticSolver::new(&track)?.solve(&track, &gravity, &Equilibrium::at_rest(&track), 1e-9)?;
    let dt = 0.9 * track_solver::integrator::stable_step(&track);
    let mut state = ExplicitState::new(rest.displacement.clone(), vec![0.0; track.dofs()], 0.0, dt)?;
    state.history = rest.history.clone();
    let offset = shift as f64 * plate_length;
    let (blow, observe) = (case.blow + offset, case.observe.map(|x| x + offset));
    let at_rest = |x: f64| track.rail_point(0, x, &rest.displacement, &rest.displacement).map(|r| r.displacement[2]);
    let base = [at_rest(observe[0])?, at_rest(observe[1])?];
    let every = ((SAMPLE / dt).round() as u64).max(1);
    let mut rows = vec![[0.0; 3]];
    while state.time() < window {
        state.advance(&track, every, Checks::default(), |t, f| {
            f.copy_from_slice(&gravity);
            let load = RailLoad { force: [0.0, 0.0, -PEAK * ricker(t)], torque: 0.0 };
            for rail in 0..2 {
                // Inside the model by construction.
                track.add_rail_load(rail, blow, &load, f).expect("the blow is on the rail");
            }
        })?;
        let at = |x: f64| track.rail_point(0, x, &state.displacement, &state.velocity).map(|r| r.displacement[2]);
        rows.push([state.time(), at(observe[0])? - base[0], at(observe[1])? - base[1]]);
    }
    Ok((rows, track.layout.length, wall.elapsed().as_secs_f64()))
}

/// The largest difference from the reference over the record at each observation point [m].
fn deviation(a: &[[f64; 3]], reference: &[[f64; 3]]) -> [f64; 2] {
    std::array::from_fn(|c| a.iter().zip(reference).fold(0.0f64, |m, (x, y)| m.max((x[c + 1] - y[c + 1]).abs())))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    env_logger::init();
    let window: f64 = std::env::args().nth(1).map(|s| s.parse()).transpose()?.unwrap_or(0.15);
    let defaults = TrackParameters::default();
    let short = 11.0 * defaults.slab_period() * defaults.slabs_per_plate as f64;
    let middle = 0.5 * short;
    let cases = [
        Case {
            name: "middle",
            blow: middle,
            observe: [middle, middle + AWAY],
            observe_names: ["at the blow", "10 m away"],
            shift_plates: 6,
        },
        Case {
            name: "near-start",
            blow: 15.0,
            observe: [15.0, middle],
            observe_names: ["at the blow", "at the middle"],
            shift_plates: 12,
        },
    ];
    let dir = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../docs/end-reflection");
    std::fs::create_dir_all(&dir)?;
    let mut md = String::new();
    writeln!(md, "# Do the model ends reflect? (coarse mesh)\n")?;
    writeln!(md, "Written by `cargo run --release -p track-solver --example end_reflection -- {window}`.\n")?;
    writeln!(
        md,
        "A vertical hammer blow (Ricker wavelet, {FREQUENCY} Hz centre frequency, {:.0} kN peak per rail) on both rails, from the gravity equilibrium; the change of rail 0's vertical displacement at two points over {window} s. Models: {short:.2} m (11 plates) with absorbing rail ends (six dashpots per end), the same with free rail ends, and the reference of 23 plates with the blow and the points at the same places relative to the plates but farther from the ends, so that no reflection from its ends returns within the window. Entries: the largest difference from the reference over the window [µm], and in brackets relative to the reference's peak at the blow.\n",
        PEAK * 1e-3
    )?;
    writeln!(md, "| case | model | point 1 | point 2 |\n|---|---|---|---|")?;
    // The largest difference anywhere, relative to the blow's peak, with absorbing and with free ends.
    let (mut worst_absorbing, mut worst_free, mut decay) = (0.0f64, 0.0f64, f64::NAN);
    for case in &cases {
        let (absorbing, length, t_abs) = run(11, true, window, case, 0)?;
        let (free, _, t_free) = run(11, false, window, case, 0)?;
        let (reference, long, t_ref) = run(23, true, window, case, case.shift_plates)?;
        let n = absorbing.len().min(free.len()).min(reference.len());
        let (absorbing, free, reference) = (&absorbing[..n], &free[..n], &reference[..n]);
        let mut csv = csv::Writer::from_path(dir.join(format!("{}.csv", case.name)))?;
        let [p1, p2] = case.observe_names;
        csv.write_record([
            "time [s]".to_string(),
            format!("absorbing ends: rail 0 vertical displacement change {p1} [m]"),
            format!("absorbing ends: the same {p2} [m]"),
            format!("free ends: {p1} [m]"),
            format!("free ends: {p2} [m]"),
            format!("reference (23 plates): {p1} [m]"),
            format!("reference: {p2} [m]"),
        ])?;
        for ((a, f), r) in absorbing.iter().zip(free).zip(reference) {
            csv.write_record([a[0], a[1], a[2], f[1], f[2], r[1], r[2]].iter().map(|v| v.to_string()))?;
        }
        csv.flush()?;
        let t: Vec<f64> = reference.iter().map(|r| r[0]).collect();
        for (c, point) in [(1, p1), (2, p2)] {
            let mm = |rows: &[[f64; 3]]| rows.iter().map(|r| r[c] * 1e3).collect::<Vec<f64>>();
            let series = [
                ("absorbing ends", mm(absorbing), BLUE),
                ("free ends", mm(free), RED),
                ("reference, 23 plates", mm(reference), BLACK),
            ];
            let title = format!("{}: rail vertical displacement change {point}", case.name);
            let file = format!("{}-{}.svg", case.name, point.replace(' ', "-"));
            plot::lines(
                &dir.join(file),
                &title,
                "time [s]",
                "w [mm]",
                &t,
                &series,
                &plot::Style { size: (1000, 420), stroke: 1, legend: true },
            )?;
        }
        let [a1, a2] = deviation(absorbing, reference);
        let [f1, f2] = deviation(free, reference);
        let peaks: [f64; 2] = std::array::from_fn(|c| reference.iter().fold(0.0f64, |m, r| m.max(r[c + 1].abs())));
        let scale = peaks[0].max(f64::MIN_POSITIVE);
        let cell = |d: f64| format!("{:.4} µm ({:.3}%)", d * 1e6, 100.0 * d / scale);
        if case.name == "middle" {
            decay = peaks[1] / scale;
        }
        worst_absorbing = worst_absorbing.max(a1.max(a2) / scale);
        worst_free = worst_free.max(f1.max(f2) / scale);
        let blow_at = if case.name == "middle" {
            format!("blow at the middle ({:.2} m)", case.blow)
        } else {
            format!("blow {:.0} m from the start", case.blow)
        };
        writeln!(
            md,
            "| {blow_at}; point 1 {p1}, point 2 {p2} | {length:.2} m, absorbing ends | {} | {} |",
            cell(a1),
            cell(a2)
        )?;
        writeln!(md, "| | {length:.2} m, free ends | {} | {} |", cell(f1), cell(f2))?;
        writeln!(md, "| | reference {long:.2} m: peak | {:.2} µm | {:.4} µm |", peaks[0] * 1e6, peaks[1] * 1e6)?;
        eprintln!("{}: wall clock {t_abs:.1} s, {t_free:.1} s, {t_ref:.1} s", case.name);
    }
    writeln!(
        md,
        "\nThe ends change the response by at most {:.3}% of the blow's peak with absorbing ends and {:.3}% with free ends. The rail's waves die out along the fastened track (10 m from the blow the reference peaks at {:.2}% of its peak at the blow), so the model's length keeps reflections out of the region of interest, and the dashpots take away {:.0}% of the little that comes back.",
        100.0 * worst_absorbing,
        100.0 * worst_free,
        100.0 * decay,
        100.0 * (1.0 - worst_absorbing / worst_free.max(f64::MIN_POSITIVE))
    )?;
    writeln!(md, "\nPlots: `<case>-<point>.svg`; data: `<case>.csv` (case `middle` or `near-start`).")?;
    std::fs::write(dir.join("end-reflection.md"), &md)?;
    print!("{md}");
    Ok(())
}
