//! The stepping facade ([`track_solver::track::run`]): exact communication points, the fixed-step runs reproduced
//! bitwise, variable intervals with a closed energy account, states that continue bitwise after a clone or a
//! serialised round trip, and bad input refused.

use track_solver::integrator::{Checks, ExplicitState};
use track_solver::rail::RailLoad;
use track_solver::track::run::{RunControls, Workspace};
use track_solver::track::statics::Equilibrium;
use track_solver::track::variants::{InitialState, Variant};
use track_solver::track::{SlabTrack, TrackModel, TrackParameters, TrackState};

/// Two plates of the coarse mesh, no frost, at its gravity equilibrium; no fastener or subgrade damping, so the
/// energy account is a tight check.
fn no_frost() -> (TrackModel, TrackState) {
    let mut p = TrackParameters { length: 2.0 * 11.34, ..Default::default() };
    p.fastener.vertical_damping = 0.0;
    p.fastener.lateral_damping = 0.0;
    p.fastener.longitudinal_damping = 0.0;
    p.subgrade.damping = 0.0;
    TrackModel::build(&p, Variant::NoFrost, None, 0.0, RunControls::default()).unwrap()
}

/// One wheel load of 100 kN on each rail, from x = 6 m at 300 km/h.
fn moving_load(model: &TrackModel, t: f64, f: &mut [f64]) {
    for r in 0..2 {
        model.track().add_rail_load(r, 6.0 + 83.33 * t, &RailLoad { force: [0.0, 0.0, -1e5], torque: 0.0 }, f).unwrap();
    }
}

fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

/// One interval of 1e-4 s and ten of 1e-5 s end at the same time to the last bit (the clock counts picoseconds), and
/// the two runs agree to the accuracy of their different substeps.
#[test]
fn communication_points_are_hit_exactly() {
    let (model, start) = no_frost();
    let (mut one, mut ten) = (start.clone(), start);
    let mut work = Workspace::default();
    let load = |m: &track_solver::integrator::Moment<'_>, f: &mut [f64]| moving_load(&model, m.time, f);
    for _ in 0..20 {
        model.advance(&mut one, &mut work, 1e-4, load).unwrap();
        for _ in 0..10 {
            model.advance(&mut ten, &mut work, 1e-5, load).unwrap();
        }
        assert_eq!(one.time().to_bits(), ten.time().to_bits(), "{} vs {}", one.time(), ten.time());
    }
    assert_eq!(one.time(), 2e-3, "the clock's times are the decimal times, correctly rounded");
    assert!(model.substeps(1e-4).unwrap() > 1, "1e-4 s is more than one substep of the coarse mesh");
    let scale = one.displacement().iter().fold(0.0_f64, |m, u| m.max(u.abs()));
    let worst = one.displacement().iter().zip(ten.displacement()).fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
    assert!(worst < 5e-3 * scale, "the runs differ by {worst} m of {scale} m");
}

/// A fixed-step run through the facade is bitwise the run of [`ExplicitState::advance`] at the same Δt under the same
/// (time-independent) loads: the facade changes who keeps what, not the arithmetic.
#[test]
fn a_fixed_step_run_is_bitwise_the_explicit_state_run() {
    let (model, mut state) = no_frost();
    let h = 1e-4;
    let n = model.substeps(h).unwrap();
    let mut old =
        ExplicitState::new(state.displacement().to_vec(), vec![0.0; state.dofs()], 0.0, h / n as f64).unwrap();
    old.history = state.history().to_vec();
    old.steady_load = model.track().gravity_loads();
    let push = |f: &mut [f64]| {
        f[model.track().rail_offset(0) + 6 * 10 + 2] -= 1e5;
    };
    let mut work = Workspace::default();
    for _ in 0..10 {
        model.advance(&mut state, &mut work, h, |_, f| push(f)).unwrap();
        old.advance(model.track(), n, RunControls::default().checks, |_, f| push(f)).unwrap();
    }
    assert!(same_bits(state.displacement(), &old.displacement));
    assert!(same_bits(state.velocity(), &old.velocity));
    assert_eq!(state.energy(), old.energy);
    assert!((state.time() - old.time()).abs() < 1e-15, "{} vs {}", state.time(), old.time());
}

/// Intervals of changing length (1e-4, 3e-5, 7e-5 s, repeated) keep the energy account closed as the constant step
/// does (the velocity step across a change is the mean of the two Δt), and give the same rail deflection.
#[test]
fn variable_intervals_keep_the_energy_account() {
    let (model, start) = no_frost();
    let rest = start.displacement().to_vec();
    let mut work = Workspace::default();
    let run = |intervals: &[f64], work: &mut Workspace| {
        let mut state = start.clone();
        let (mut worst, mut scale, mut deflection, mut balance0) = (0.0_f64, 0.0_f64, 0.0_f64, None);
        let mut k = 0;
        while state.time() < 0.03 {
            let h = intervals[k % intervals.len()];
            k += 1;
            model.advance(&mut state, work, h, |m, f| moving_load(&model, m.time, f)).unwrap();
            let e = state.energy();
            let b0 = *balance0.get_or_insert(e.balance());
            scale = scale.max(e.stored()).max(e.external_work.abs());
            worst = worst.max((e.balance() - b0).abs());
            let x = 6.0 + 83.33 * state.time();
            let at = |u: &[f64]| model.track().rail_point(0, x, u, u).unwrap().displacement[2];
            deflection = deflection.min(at(state.displacement()) - at(&rest));
        }
        (worst / scale, deflection)
    };
    let (drift_fixed, w_fixed) = run(&[1e-4], &mut work);
    let (drift_varied, w_varied) = run(&[1e-4, 3e-5, 7e-5], &mut work);
    println!(
        "energy drift {drift_fixed:.2e} (fixed h), {drift_varied:.2e} (varied h); deflection {w_fixed} / {w_varied} m"
    );
    assert!(drift_fixed < 0.01 && drift_varied < 0.01, "energy drift {drift_fixed} / {drift_varied}");
    assert!(w_fixed < -0.3e-3, "rail deflection {w_fixed} m");
    assert!((w_varied - w_fixed).abs() < 0.01 * w_fixed.abs(), "deflection {w_varied} vs {w_fixed} m");
}

/// A clone and a serialised copy (bincode) of a running state continue bitwise as the original, also with a fresh
/// workspace.
#[test]
fn clones_and_serialised_states_continue_bitwise() {
    let (model, mut state) = no_frost();
    let mut work = Workspace::default();
    let load = |m: &track_solver::integrator::Moment<'_>, f: &mut [f64]| moving_load(&model, m.time, f);
    for _ in 0..5 {
        model.advance(&mut state, &mut work, 1e-4, load).unwrap();
    }
    let mut clone = state.clone();
    let bytes = bincode::serialize(&state).unwrap();
    let mut restored: TrackState = bincode::deserialize(&bytes).unwrap();
    println!(
        "serialised state: {} B for {} degrees of freedom ({:.1} B each)",
        bytes.len(),
        state.dofs(),
        bytes.len() as f64 / state.dofs() as f64
    );
    let mut fresh = Workspace::default();
    for _ in 0..5 {
        model.advance(&mut state, &mut work, 1e-4, load).unwrap();
        model.advance(&mut clone, &mut fresh, 1e-4, load).unwrap();
        model.advance(&mut restored, &mut Workspace::default(), 1e-4, load).unwrap();
    }
    for other in [&clone, &restored] {
        assert!(same_bits(state.displacement(), other.displacement()));
        assert!(same_bits(state.velocity(), other.velocity()));
        assert!(same_bits(state.history(), other.history()));
        assert_eq!(state.energy(), other.energy());
        assert_eq!(state.time().to_bits(), other.time().to_bits());
    }
}

/// The load closure sees every substep's time, in order, and the state the substep starts from.
#[test]
fn the_load_closure_sees_each_substep() {
    let (model, mut state) = no_frost();
    let mut work = Workspace::default();
    model.advance(&mut state, &mut work, 1e-4, |_, _| {}).unwrap();
    let before = state.displacement().to_vec();
    let mut seen = Vec::new();
    let done = model
        .advance(&mut state, &mut work, 1e-4, |m, _| {
            if seen.is_empty() {
                assert!(same_bits(m.displacement, &before), "the first substep starts from the state");
            }
            seen.push(m.time);
        })
        .unwrap();
    assert_eq!(seen.len() as u64, done.substeps);
    assert_eq!(seen[0], 1e-4);
    for (k, t) in seen.iter().enumerate() {
        assert!((t - (1e-4 + k as f64 * done.dt)).abs() < 1e-18, "substep {k} at {t}");
    }
    assert!(done.dt <= model.max_substep());
    assert_eq!(done.time, 2e-4);
}

/// Bad intervals and foreign states are refused with the quantity, its value and the accepted range; a refused call
/// leaves the state where it was.
#[test]
fn bad_intervals_and_foreign_states_are_refused() {
    let (model, mut state) = no_frost();
    let mut work = Workspace::default();
    for h in [0.0, -1e-4, f64::NAN, f64::INFINITY, 1e-13] {
        let e = model.advance(&mut state, &mut work, h, |_, _| {}).unwrap_err().to_string();
        assert!(e.contains("communication step h") && e.contains("1e-12"), "{e}");
    }
    assert_eq!(state.time(), 0.0);
    assert_eq!(state.substeps(), 0);
    let other = SlabTrack::new(&TrackParameters { length: 3.0 * 11.34, ..Default::default() }).unwrap();
    let e = TrackModel::new(
        other,
        &InitialState::no_frost(model.track(), &Equilibrium::at_rest(model.track())),
        0.0,
        RunControls::default(),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("another mesh"), "{e}");
    let e = TrackModel::build(&TrackParameters::default(), Variant::ModelC, None, 0.0, RunControls::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("heave"), "{e}");
    let outside = wheel_rail::heave::CosineHeave::new(0.01, 5.0, 1.0).unwrap();
    let e =
        TrackModel::build(&TrackParameters::default(), Variant::ModelC, Some(&outside), 0.0, RunControls::default())
            .unwrap_err()
            .to_string();
    assert!(e.contains("heave must lie inside the model"), "{e}");
    let _ = Checks::default();
}

/// The facade's loads act on the rails (its node update skips the concrete's external forces): a load on a concrete
/// node is refused with its degree of freedom and value at the next check step, and a load on the rails is not.
#[test]
fn a_load_on_the_concrete_is_refused_by_degree_of_freedom() {
    let (model, mut state) = no_frost();
    let mut work = Workspace::default();
    let rails = model.track().rail_dofs();
    let on_rail = rails.start + 2;
    model.advance(&mut state, &mut work, 1e-4, |_, f| f[on_rail] -= 1e3).unwrap();
    let concrete = 3 * 7 + 2; // node 7, vertical
    assert!(concrete < rails.start);
    let mut once = true;
    let interval = RunControls::default().checks.check_interval;
    let mut failure = None;
    for _ in 0..interval {
        let bad = |_: &track_solver::integrator::Moment<'_>, f: &mut [f64]| {
            if std::mem::take(&mut once) {
                f[concrete] -= 250.0;
            }
        };
        if let Err(e) = model.advance(&mut state, &mut work, 1e-4, bad) {
            failure = Some(e);
            break;
        }
    }
    let e = failure.expect("the load on the concrete is found");
    assert!(
        matches!(e, track_solver::TrackError::UnloadedDof { dof, value, ref loaded, step, .. }
            if dof == concrete && value == -250.0 && *loaded == rails && step < 2 * interval),
        "{e:?}"
    );
    let text = e.to_string();
    assert!(text.contains("degree of freedom 23") && text.contains("-250"), "{text}");
}
