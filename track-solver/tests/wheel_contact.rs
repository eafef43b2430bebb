//! The wheel–rail contact inside the track ([`track_solver::wheels`]) on the coarse no-frost track: one wheelset under
//! a constant load rolling at 300 km/h settles on its Hertz compression with the contact force equal to the load, and
//! the impulse it receives equals the integral of its wheels' contact forces.

use track_solver::integrator::Moment;
use track_solver::track::run::{RunControls, Workspace};
use track_solver::track::statics::{Equilibrium, StaticSolver};
use track_solver::track::variants::InitialState;
use track_solver::track::{SlabTrack, TrackModel, TrackParameters, TrackState};
use track_solver::wheels::{IntervalContact, RailSurface, WheelRail, WheelsetKinematics};
use wheel_rail::contact::ContactModel;
use wheel_rail::geometry::LinearGeometry;
use wheel_rail::hertz::{Elastic, HertzLaw, Tread};
use wheel_rail::saturation::Friction;

/// Wheelset mass (Table 1) [kg].
const MASS: f64 = 2400.0;
/// Load on the wheelset: its share of the car's weight, 2 × 78.48 kN [N].
const LOAD: f64 = 156_960.0;
/// 300 km/h [m/s].
const SPEED: f64 = 300.0 / 3.6;

fn track(plates: usize) -> (TrackModel, TrackState) {
    let track = SlabTrack::new(&TrackParameters { length: plates as f64 * 11.34, ..Default::default() }).unwrap();
    let gravity = StaticSolver::new(&track)
        .unwrap()
        .solve(&track, &track.gravity_loads(), &Equilibrium::at_rest(&track), 1e-9)
        .unwrap();
    let initial = InitialState::no_frost(&track, &gravity);
    TrackModel::new(track, &initial, 0.0, RunControls::default()).unwrap()
}

fn coupling() -> WheelRail<LinearGeometry> {
    WheelRail::new(
        ContactModel::new(
            LinearGeometry::crh3(0.15, 0.025, 0.008, 1.5e7).unwrap(),
            HertzLaw::new(Tread::Worn, 0.46).unwrap(),
            Elastic::STEEL,
            Friction::new(0.3).unwrap(),
        )
        .unwrap(),
        RailSurface::flat(),
    )
}

/// A rigid wheelset, vertical motion only, under `LOAD` and a dashpot to the ground (c = 5e5 N·s/m, ζ ≈ 0.5 on the
/// track's stiffness: it settles the bounce without changing the static equilibrium), coupled to the track by plain
/// Jacobi at macro step `h` (symplectic Euler on the wheelset). Returns per interval: (time, mean Fz on the wheelset,
/// the two wheels' mean Fz, last left-wheel compression and normal force, peak wheel force).
fn run(h: f64, duration: f64) -> Vec<[f64; 8]> {
    let (model, state) = track(3);
    run_on(&model, state, h, duration)
}

/// [`run`] on a given model and state; the row's last column is the wheelset's x.
fn run_on(model: &TrackModel, mut state: TrackState, h: f64, duration: f64) -> Vec<[f64; 8]> {
    let c = coupling();
    let mut work = Workspace::default();
    let x0 = 6.0;
    let rail0 = model.track().rail_point(0, x0, state.displacement(), state.velocity()).unwrap().displacement[2];
    let hertz = c.contact.hertz;
    let mut k = WheelsetKinematics {
        x: x0,
        vx: SPEED,
        z: rail0 - hertz.compression_at(0.5 * LOAD),
        omega: SPEED / c.nominal_radius(),
        ..Default::default()
    };
    let damping = 5e5;
    let mut rows = Vec::new();
    let steps = (duration / h).round() as usize;
    for _ in 0..steps {
        let inputs = [k];
        let t = state.time();
        let mut contact = IntervalContact::new(&c, model.track(), &inputs, t, h).unwrap();
        model
            .advance(&mut state, &mut work, h, |m: &Moment<'_>, f: &mut [f64]| contact.add_loads(model.track(), m, f))
            .unwrap();
        let report = contact.finish().unwrap()[0];
        let fz = report.wrench[2];
        k.vz += h * (fz - LOAD - damping * k.vz) / MASS;
        k.z += h * k.vz;
        k.x += h * k.vx;
        let l = report.wheels[0];
        rows.push([
            state.time(),
            fz,
            l.force[2],
            report.wheels[1].force[2],
            l.compression,
            hertz.evaluate(l.compression, 0.0).force(),
            l.peak_vertical_force.max(report.wheels[1].peak_vertical_force),
            k.x,
        ]);
    }
    rows
}

/// Settled (the last 0.1 s of 0.3 s, 8.3 m of rolling over 13 fastener bays): the mean contact force equals the load
/// within 0.5%, each wheel carries half, and the compression is Hertz's for the wheel's normal force
/// (N = F_z / cos δ0 for the centred wheelset on the 0.025 rad tread).
#[test]
fn a_rolling_wheelset_settles_on_its_hertz_compression_under_its_load() {
    let h = 1e-4;
    let rows = run(h, 0.3);
    let settled: Vec<&[f64; 8]> = rows.iter().filter(|r| r[0] > 0.2).collect();
    let mean = |c: usize| settled.iter().map(|r| r[c]).sum::<f64>() / settled.len() as f64;
    let (fz, left, right) = (mean(1), mean(2), mean(3));
    let spread = settled.iter().map(|r| (r[1] - LOAD).abs()).fold(0.0, f64::max);
    println!(
        "settled: mean Fz {fz:.1} N (load {LOAD}), left {left:.1} N, right {right:.1} N, largest deviation {spread:.1} N"
    );
    assert!((fz - LOAD).abs() < 5e-3 * LOAD, "mean contact force {fz} N against the load {LOAD} N");
    assert!((left - right).abs() < 1e-6 * LOAD, "the centred wheelset loads both wheels alike: {left} / {right}");
    let cos = 0.025_f64.cos();
    let hertz = coupling().contact.hertz;
    for r in &settled {
        let normal = r[2] / cos;
        let expected = hertz.compression_at(normal);
        // The last substep's compression against the interval's mean force: within the force's change over one
        // interval (a Hertz spring: δ ∝ N^{2/3}).
        assert!((r[4] - expected).abs() < 0.01 * expected, "compression {} m, Hertz {expected} m", r[4]);
        assert!((hertz.compression_at(r[5]) - r[4]).abs() < 1e-12, "the normal force is Hertz's of the compression");
    }
}

/// The impulse the wheelset receives over a run (Σ mean Fz · h) equals the integral of its wheels' contact forces
/// (Σ over wheels and intervals) to rounding.
#[test]
fn the_wheelset_receives_the_impulse_of_its_wheels() {
    let h = 1e-4;
    let rows = run(h, 0.05);
    let wheelset: f64 = rows.iter().map(|r| r[1] * h).sum();
    let wheels: f64 = rows.iter().map(|r| (r[2] + r[3]) * h).sum();
    println!("impulse {wheelset} N·s on the wheelset, {wheels} N·s from its wheels");
    assert!((wheelset - wheels).abs() <= 1e-12 * wheelset.abs(), "{wheelset} vs {wheels}");
    assert!(wheelset > 0.5 * LOAD * 0.05);
}

/// Over the 5 m / 10 mm Model-C heave (crest on the middle plate of three, implicit preload) the peak wheel force at
/// a 1e-4 s macro step is within 1% of the run at 2.5e-5 s: the contact at the fine step against the extrapolated
/// wheel makes the macro step a non-issue (`coupling-study.md`).
#[test]
fn the_peak_wheel_force_over_a_heave_does_not_depend_on_the_macro_step() {
    let mut track = SlabTrack::new(&TrackParameters { length: 3.0 * 11.34, ..Default::default() }).unwrap();
    let crest = track.layout.plates[1].0 + 0.5 * track.parameters.slab.length;
    let heave = wheel_rail::heave::CosineHeave::new(0.010, 5.0, crest).unwrap();
    let states = track_solver::track::variants::variants(&mut track, &heave, 2, 1e-6).unwrap();
    let (model, state) = TrackModel::new(track, &states[3], 0.0, RunControls::default()).unwrap();
    let peak = |h: f64| {
        let rows = run_on(&model, state.clone(), h, 0.22);
        let over: Vec<&[f64; 8]> = rows.iter().filter(|r| (r[7] - crest).abs() < 4.0).collect();
        assert!(over.len() > 10, "the run crosses the heave");
        over.iter().map(|r| r[6]).fold(f64::NEG_INFINITY, f64::max)
    };
    let (coarse, fine) = (peak(1e-4), peak(2.5e-5));
    println!("peak wheel force over the heave: {coarse:.1} N at h = 1e-4 s, {fine:.1} N at h = 2.5e-5 s");
    assert!((coarse - fine).abs() < 0.01 * fine, "{coarse} vs {fine} N");
    assert!(fine > 0.5 * LOAD * 1.001, "the heave raises the wheel force above the static share");
}

/// A wheelset outside the rails or with a non-finite input is refused before the interval runs, naming it.
#[test]
fn bad_wheelset_inputs_are_refused_before_stepping() {
    let (model, state) = track(2);
    let c = coupling();
    let ok = WheelsetKinematics { x: 5.0, vx: SPEED, omega: SPEED / 0.46, ..Default::default() };
    let off = [ok, WheelsetKinematics { x: 1e3, ..ok }];
    let e = IntervalContact::new(&c, model.track(), &off, state.time(), 1e-4).unwrap_err().to_string();
    assert!(e.contains("wheelset 2") && e.contains("outside the rails"), "{e}");
    let nan = [WheelsetKinematics { vy: f64::NAN, ..ok }];
    let e = IntervalContact::new(&c, model.track(), &nan, 0.0, 1e-4).unwrap_err().to_string();
    assert!(e.contains("wheelset 1") && e.contains("vy = NaN"), "{e}");
}
