//! The assembled CRTS III slab track (coarse mesh): statics under gravity and the frost-heave preload.

use track_solver::integrator::Structure;
use track_solver::track::statics::{Equilibrium, StaticSolver};
use track_solver::track::{SlabTrack, TrackParameters};

fn short_track(plates: usize) -> SlabTrack {
    SlabTrack::new(&TrackParameters { length: plates as f64 * 11.34, ..Default::default() }).unwrap()
}

/// Under gravity on a flat subgrade the subgrade carries the whole weight, every contact stays closed, and every plate node settles by 0.5–1.5 times the mean settlement, weight per area over the subgrade stiffness
/// (the slabs load the plate's middle).
#[test]
fn gravity_is_carried_by_the_subgrade() {
    let track = short_track(2);
    let (hex, beams) = track.element_count();
    println!("{} hex8, {} rail elements, {} dofs, {} shapes", hex, beams, track.dofs(), track.solid.shapes().len());
    for parameters in [TrackParameters::default(), TrackParameters::paper_class()] {
        let t = SlabTrack::new(&parameters).unwrap();
        assert!(
            t.solid.shapes().iter().all(|h| h.box_scale.is_some()),
            "every element shape of the track runs the box kernel"
        );
    }
    let solver = StaticSolver::new(&track).unwrap();
    let loads = track.gravity_loads();
    let weight: f64 = -loads
        .iter()
        .step_by(1)
        .enumerate()
        .filter(|(i, _)| *i < 3 * track.solid.nodes() && i % 3 == 2)
        .map(|(_, v)| v)
        .sum::<f64>()
        - (0..2)
            .map(|r| (0..track.rails[r].nodes()).map(|n| loads[track.rail_offset(r) + 6 * n + 2]).sum::<f64>())
            .sum::<f64>();
    let s = solver.solve(&track, &loads, &Equilibrium::at_rest(&track), 1e-9).unwrap();
    let k = track.parameters.subgrade.stiffness;
    let reaction: f64 = track
        .support
        .iter()
        .enumerate()
        .map(|(i, n)| -k * n.area * track.support_gap_of(&s.displacement, i).min(0.0))
        .sum();
    println!("weight {weight:.1} N, subgrade reaction {reaction:.1} N, {} iterations", s.iterations);
    assert!((reaction / weight - 1.0).abs() < 1e-6, "reaction {reaction} vs weight {weight}");
    let open = (0..track.isolation.len()).filter(|&i| track.isolation_gap_of(&s.displacement, i) >= 0.0).count()
        + (0..track.support.len()).filter(|&i| track.support_gap_of(&s.displacement, i) >= 0.0).count();
    assert_eq!(open, 0, "every contact stays closed under gravity");
    let area = track.layout.length * track.parameters.plate.width;
    let expected = -weight / area / k;
    let settlement: Vec<f64> = track.support.iter().map(|n| s.displacement[3 * n.node + 2]).collect();
    let (low, high) = settlement.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &w| (a.min(w), b.max(w)));
    println!("settlement {low:e} … {high:e} m, mean {expected:e} m");
    assert!(
        high < 0.0 && low / expected < 1.5 && high / expected > 0.5,
        "settlement {low} … {high} vs mean {expected}"
    );
}

/// The static solver orders each plate unit of the coarse track by nested dissection of its node graph: the factors
/// have fewer values than in faer's minimum-degree order (measured 10.7e6 against 12.5e6; the paper-class mesh 2.65e8
/// against 4.30e8,
/// `cargo run --release -p track-solver --example factorisation`), and both orders give the same settlement.
#[test]
fn nested_dissection_fills_less_than_minimum_degree() {
    let track = SlabTrack::new(&TrackParameters::default()).unwrap();
    let (nd, amd) = (StaticSolver::new(&track).unwrap(), StaticSolver::with_ordering(&track, false).unwrap());
    println!("factor values: nested dissection {}, minimum degree {}", nd.factor_len(), amd.factor_len());
    assert!((nd.factor_len() as f64) < 0.95 * amd.factor_len() as f64, "{} vs {}", nd.factor_len(), amd.factor_len());
    let closed = vec![true; track.isolation.len() + track.support.len()];
    let load = track.gravity_loads();
    let (a, b) = (
        nd.factorise_status(&track, &closed, None).unwrap().solve_vector(&load),
        amd.factorise_status(&track, &closed, None).unwrap().solve_vector(&load),
    );
    let scale = a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(a.iter().zip(&b).all(|(p, q)| (p - q).abs() <= 1e-9 * scale));
}

/// The static solver splits the track into its plate units, which couple only through one rail node per rail
/// between units (3 units: 2 cuts × 2 rails × 6 DOF = 24 interface unknowns). Opening contacts under the middle unit
/// refactorises that unit alone, and its solve equals a fresh factorisation's to 1e-12.
#[test]
fn a_contact_change_refactorises_only_its_plate_unit() {
    let track = short_track(3);
    let solver = StaticSolver::new(&track).unwrap();
    assert_eq!((solver.pattern().parts(), solver.pattern().interface_len()), (3, 24));
    let closed = vec![true; track.isolation.len() + track.support.len()];
    let first = solver.factorise_status(&track, &closed, None).unwrap();
    assert_eq!(first.refactorised(), 3);
    let (a, b) = track.layout.plates[1];
    let ni = track.isolation.len();
    let mut opened = closed.clone();
    for (c, s) in track.support.iter().enumerate() {
        let x = track.solid.coordinates[s.node][0];
        if x > a + 0.3 * (b - a) && x < a + 0.6 * (b - a) {
            opened[ni + c] = false;
        }
    }
    // The units are ordered in parallel, and the orders are reproducible (METIS's calls are serialised).
    assert_eq!(StaticSolver::new(&track).unwrap().factor_len(), solver.factor_len());
    let reused = solver.factorise_status(&track, &opened, Some(first)).unwrap();
    // One plate unit: no interface, the Schur complement is empty.
    let single = short_track(1);
    let one = StaticSolver::new(&single).unwrap();
    assert_eq!((one.pattern().parts(), one.pattern().interface_len()), (1, 0));
    let settled = one.solve(&single, &single.gravity_loads(), &Equilibrium::at_rest(&single), 1e-9).unwrap();
    assert!(settled.displacement.iter().all(|u| u.is_finite() && u.abs() < 1e-3));
    assert_eq!(reused.refactorised(), 1, "only the middle unit's contacts changed");
    let fresh = solver.factorise_status(&track, &opened, None).unwrap();
    let load = track.gravity_loads();
    let (u, v) = (reused.solve_vector(&load), fresh.solve_vector(&load));
    let scale = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    assert!(u.iter().zip(&v).all(|(p, q)| (p - q).abs() <= 1e-12 * scale));
}

/// The paper's 10 m / 10 mm heave, crest under the quarter point of a plate (mid-slab), by the implicit method:
/// the crest lifts the rail by nearly the amplitude, gaps open on the heave's flanks and nowhere far from it.
#[test]
fn implicit_heave_preload_lifts_the_track_and_opens_gaps() {
    let mut track = short_track(4);
    let crest = track.layout.slabs[2].0 + 0.5 * track.parameters.slab.length;
    let heave = wheel_rail::heave::CosineHeave::new(0.010, 10.0, crest).unwrap();
    let start = std::time::Instant::now();
    let (_, heaved) = track_solver::track::preload::implicit(&mut track, &heave, 10, 1e-6).unwrap();
    println!(
        "implicit preload {:?}, {} iterations, {} factorisations",
        start.elapsed(),
        heaved.iterations,
        heaved.factorisations
    );
    let p = track.profiles(&heaved.displacement);
    let peak = p.rail_vertical.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let at = p.rail_x[p.rail_vertical.iter().position(|w| *w == peak).unwrap()];
    println!("rail peak {peak:e} m at {at} m (crest {crest})");
    let gaps: Vec<f64> = p.gap_x.iter().zip(&p.gap).filter(|(_, g)| **g > 1e-6).map(|(x, _)| *x).collect();
    println!("gaps > 1 µm from {:?} to {:?}", gaps.first(), gaps.last());
    for (x, g) in p.gap_x.iter().zip(&p.gap).step_by(4) {
        println!("x {x:.3} gap {:.3} mm", g * 1e3);
    }
    assert!(peak > 0.008 && peak < 0.0105 && (at - crest).abs() < 1.5, "rail peak {peak} at {at}");
    assert!(!gaps.is_empty() && gaps.iter().all(|x| (x - crest).abs() < 8.0), "gaps near the heave only: {gaps:?}");
}

/// The paper's Figure 8 check on the coarse mesh (three plates, 34 m): the explicit (ramped, damped, relaxed) and
/// implicit preloads of the 10 m / 10 mm heave agree within 2% of the peak on the rail's vertical deformation and the
/// foundation plate's longitudinal top-surface stress along the whole track.
#[test]
fn explicit_and_implicit_preloads_agree() {
    let mut track = short_track(3);
    let crest = track.layout.slabs[2].0 + 0.5 * track.parameters.slab.length;
    let heave = wheel_rail::heave::CosineHeave::new(0.010, 10.0, crest).unwrap();
    let start = std::time::Instant::now();
    let (_, implicit) = track_solver::track::preload::implicit(&mut track, &heave, 10, 1e-6).unwrap();
    let t_implicit = start.elapsed();
    let start = std::time::Instant::now();
    let controls = track_solver::track::preload::ExplicitControls::default();
    let (state, report) = track_solver::track::preload::explicit(&mut track, &heave, &controls).unwrap();
    println!("implicit {t_implicit:?}; explicit {:?}: {report:?}", start.elapsed());
    let (a, b) = (track.profiles(&implicit.displacement), track.profiles(&state.displacement));
    let worst = |x: &[f64], y: &[f64]| {
        let peak = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        x.iter().zip(y).fold(0.0f64, |m, (p, q)| m.max((p - q).abs())) / peak
    };
    let rail = worst(&a.rail_vertical, &b.rail_vertical);
    let stress = worst(&a.plate_stress, &b.plate_stress);
    println!("largest difference / peak: rail {rail:.4}, plate stress {stress:.4}");
    if std::env::var_os("PRINT_PROFILES").is_some() {
        for i in 0..a.plate_x.len() {
            println!("{:.3} {:.4e} {:.4e}", a.plate_x[i], a.plate_stress[i], b.plate_stress[i]);
        }
    }
    assert!(rail <= 0.02 && stress <= 0.02, "rail {rail}, plate stress {stress}");
}

/// The four variants for the paper's main case, 5 m / 10 mm: gaps under the plates in B and C only (B's equal to
/// C's to 1 nm), heave-induced plate stress in C only (A and B carry gravity's, within 5% of the no-frost peak), and
/// the same rail geometry (displacement + imported irregularity) in A, B and C to 1 nm.
#[test]
fn variants_differ_only_where_the_paper_says() {
    use track_solver::track::variants::{Variant, variants};
    let mut track = short_track(3);
    let crest = track.layout.slabs[2].0 + 0.5 * track.parameters.slab.length;
    let heave = wheel_rail::heave::CosineHeave::new(0.010, 5.0, crest).unwrap();
    let start = std::time::Instant::now();
    let states = variants(&mut track, &heave, 2, 1e-6).unwrap();
    println!("variants in {:?}", start.elapsed());
    let mut peaks = std::collections::HashMap::new();
    for s in &states {
        track.surface.clone_from(&s.surface);
        let p = track.profiles(&s.displacement);
        let max_gap = p.gap.iter().cloned().fold(0.0, f64::max);
        let stress = p.plate_stress.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        println!("{:?}: largest gap {:.3} mm, largest plate stress {:.3} MPa", s.variant, max_gap * 1e3, stress * 1e-6);
        peaks.insert(s.variant, (max_gap, stress));
    }
    let (none, a, b, c) =
        (peaks[&Variant::NoFrost], peaks[&Variant::ModelA], peaks[&Variant::ModelB], peaks[&Variant::ModelC]);
    assert!(none.0 < 1e-6 && a.0 < 1e-6, "no gaps without contact loss: {none:?} {a:?}");
    assert!(b.0 > 1e-4 && (b.0 - c.0).abs() < 1e-9, "gaps in B as in C: {b:?} {c:?}");
    assert!(
        (a.1 / none.1 - 1.0).abs() < 0.05 && (b.1 / none.1 - 1.0).abs() < 0.05,
        "A, B unstressed: {none:?} {a:?} {b:?}"
    );
    assert!(c.1 > 3.0 * none.1, "C carries the heave's bending: {c:?} vs {none:?}");
    for r in 0..2 {
        let geometry: Vec<Vec<f64>> = states[1..].iter().map(|s| s.rail_geometry(&track, r)).collect();
        for g in &geometry[1..] {
            let d = g.iter().zip(&geometry[0]).fold(0.0f64, |m, (p, q)| m.max((p - q).abs()));
            assert!(d < 1e-9, "rail {r}: geometry differs by {d} m");
        }
        let lift = geometry[0].iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        assert!(lift > 0.005, "the heave lifts rail {r}: {lift}");
    }
}

/// Model-B's start settled explicitly ([`track_solver::track::preload::settle`]) reaches the static equilibrium the
/// implicit solver finds from the same state on the same voided surface: the plate over the voids sinks into them
/// and the vertical displacements of the plate's support nodes agree within 2% of the largest sag (the Figure 8
/// criterion); both convergence criteria are met, and a state without the gravity loads is refused.
#[test]
fn model_b_settles_to_the_static_equilibrium() {
    use track_solver::integrator::{ExplicitState, stable_step};
    use track_solver::track::preload::{ExplicitControls, settle};
    use track_solver::track::variants::variants;
    let mut track = short_track(3);
    let crest = track.layout.slabs[2].0 + 0.5 * track.parameters.slab.length;
    let heave = wheel_rail::heave::CosineHeave::new(0.010, 5.0, crest).unwrap();
    let states = variants(&mut track, &heave, 2, 1e-6).unwrap();
    let b = &states[2];
    b.apply_surface(&mut track);
    let n = track.dofs();
    let loads = track.gravity_loads();
    let controls = ExplicitControls::default();
    let dt = controls.safety * stable_step(&track);
    let mut bare = ExplicitState::new(b.displacement.clone(), vec![0.0; n], 0.0, dt).unwrap();
    let refused = settle(&track, &mut bare, &controls).unwrap_err().to_string();
    assert!(refused.contains("steady load length"), "{refused}");
    let mut state = ExplicitState::new(b.displacement.clone(), vec![0.0; n], 0.0, dt).unwrap();
    state.steady_load.clone_from(&loads);
    state.history.clone_from(&b.history);
    let (steps, (kinetic, residual)) = settle(&track, &mut state, &controls).unwrap();
    assert!(kinetic <= controls.kinetic_tolerance && residual <= controls.residual_tolerance, "{kinetic} {residual}");
    let from = Equilibrium {
        displacement: b.displacement.clone(),
        history: b.history.clone(),
        iterations: 0,
        factorisations: 0,
    };
    let implicit = StaticSolver::new(&track).unwrap().solve(&track, &loads, &from, 1e-6).unwrap();
    let sag = |u: &[f64]| {
        track.support.iter().map(|s| u[3 * s.node + 2] - b.displacement[3 * s.node + 2]).collect::<Vec<f64>>()
    };
    let (explicit_sag, implicit_sag) = (sag(&state.displacement), sag(&implicit.displacement));
    let largest = implicit_sag.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let worst = explicit_sag.iter().zip(&implicit_sag).fold(0.0f64, |m, (e, i)| m.max((e - i).abs()));
    let void = (0..track.support.len()).map(|i| track.support_gap_of(&b.displacement, i)).fold(0.0f64, f64::max);
    println!(
        "settled in {steps} steps; largest sag into the voids {:.3} mm (deepest void {:.3} mm); explicit vs implicit {:.2}% of it",
        largest * 1e3,
        void * 1e3,
        100.0 * worst / largest
    );
    assert!(largest > 1e-5 && largest < void, "the plate sinks into the voids, not through them: {largest} of {void}");
    assert!(worst <= 0.02 * largest, "explicit vs implicit: {worst} m of {largest} m");
}

/// A dynamic case: from the gravity equilibrium, a 100 kN wheel load on each rail runs at 300 km/h over the
/// undamped track (fasteners' and subgrade's dampers off, friction on) for 0.05 s. The energy account balances —
/// kinetic + strain + hourglass + contact + dissipated − external work stays within 1% of the largest of the stored
/// energy and the external work — and the rail under the load deflects by the order the track's stiffness implies.
#[test]
fn moving_wheel_loads_keep_the_energy_balance() {
    use track_solver::integrator::{Checks, ExplicitState};
    use track_solver::rail::RailLoad;
    let mut p = TrackParameters { length: 2.0 * 11.34, ..Default::default() };
    p.fastener.vertical_damping = 0.0;
    p.fastener.lateral_damping = 0.0;
    p.fastener.longitudinal_damping = 0.0;
    p.subgrade.damping = 0.0;
    if std::env::var_os("NO_FRICTION").is_some() {
        p.isolation.friction = 0.0;
        p.subgrade.friction = 0.0;
    }
    let track = SlabTrack::new(&p).unwrap();
    let solver = StaticSolver::new(&track).unwrap();
    let gravity = track.gravity_loads();
    let rest = solver.solve(&track, &gravity, &Equilibrium::at_rest(&track), 1e-9).unwrap();
    let dt = 0.9 * track_solver::integrator::stable_step(&track);
    let n = track.dofs();
    let mut state = ExplicitState::new(rest.displacement.clone(), vec![0.0; n], 0.0, dt).unwrap();
    state.history = rest.history.clone();
    let (speed, x0, load) = (83.33, 6.0, 1e5);
    let mut worst: f64 = 0.0;
    let mut scale: f64 = 0.0;
    let mut start = None;
    let mut deflection: f64 = 0.0;
    while state.time() < 0.05 {
        state
            .advance(&track, 20, Checks::default(), |t, f| {
                f.copy_from_slice(&gravity);
                for r in 0..2 {
                    track
                        .add_rail_load(r, x0 + speed * t, &RailLoad { force: [0.0, 0.0, -load], torque: 0.0 }, f)
                        .unwrap();
                }
            })
            .unwrap();
        let e = state.energy;
        let start = *start.get_or_insert(e.balance());
        scale = scale.max(e.stored()).max(e.external_work.abs());
        worst = worst.max((e.balance() - start).abs());
        let x = x0 + speed * state.time();
        let w = track.rail_point(0, x, &state.displacement, &state.velocity).unwrap().displacement[2]
            - track.rail_point(0, x, &rest.displacement, &rest.displacement).unwrap().displacement[2];
        deflection = deflection.min(w);
    }
    println!(
        "energy drift {:.2e} of {scale:e} J; rail deflection under the load {:.3} mm; {} steps of {dt:e} s",
        worst / scale,
        deflection * 1e3,
        state.step
    );
    assert!(worst <= 0.01 * scale, "energy drift {worst} J of {scale} J");
    assert!(deflection < -0.3e-3 && deflection > -3e-3, "rail deflection {deflection} m");
}

/// Two and three threads give bitwise the same explicit run and energy account as one: each slab unit and plate is
/// an independent block whose forces are summed in a fixed order, whichever thread runs it.
#[test]
fn two_threads_are_bitwise_identical_to_one() {
    use track_solver::integrator::{Checks, ExplicitState};
    let mut track = short_track(2);
    assert_eq!(track.solid.blocks().len(), 4 + 2, "one block per slab unit and per plate");
    let n = track.dofs();
    let dt = 0.9 * track_solver::integrator::stable_step(&track);
    let gravity = track.gravity_loads();
    let run = |track: &SlabTrack, threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| {
            let mut state = ExplicitState::new(vec![0.0; n], vec![0.0; n], 0.0, dt).unwrap();
            state.advance(track, 300, Checks::default(), |_, f| f.copy_from_slice(&gravity)).unwrap();
            state
        })
    };
    let one = run(&track, 1);
    track.solid.parallel = true;
    for threads in [2, 3] {
        let many = run(&track, threads);
        assert!(
            one.displacement.iter().zip(&many.displacement).all(|(a, b)| a.to_bits() == b.to_bits()),
            "{threads} threads"
        );
        assert!(one.velocity.iter().zip(&many.velocity).all(|(a, b)| a.to_bits() == b.to_bits()), "{threads} threads");
        assert_eq!(one.energy, many.energy, "{threads} threads: the energy account");
    }
    assert!(one.displacement.iter().any(|u| *u != 0.0));
}

/// Two parallel runs side by side on one two-thread pool (cases swept together) finish, each bitwise the run it gives
/// alone: the keepers and the unit team of one call may run on the thread of the other without waiting for it.
#[test]
fn parallel_runs_side_by_side_finish_with_their_own_results() {
    use track_solver::integrator::{Checks, ExplicitState};
    let (send, receive) = std::sync::mpsc::channel();
    // On a thread of its own, so that a hang fails the test by the timeout below instead of blocking it.
    std::thread::spawn(move || {
        let mut track = short_track(2);
        track.solid.parallel = true;
        let n = track.dofs();
        let dt = 0.9 * track_solver::integrator::stable_step(&track);
        let gravity = track.gravity_loads();
        let run = |scale: f64| {
            let mut state = ExplicitState::new(vec![0.0; n], vec![0.0; n], 0.0, dt).unwrap();
            for _ in 0..20 {
                state
                    .advance(&track, 15, Checks::default(), |_, f| {
                        f.iter_mut().zip(&gravity).for_each(|(f, g)| *f = scale * g)
                    })
                    .unwrap();
            }
            state
        };
        let pool = rayon::ThreadPoolBuilder::new().num_threads(2).build().unwrap();
        let alone = [1.0, 2.0].map(|scale| pool.install(|| run(scale)));
        let (a, b) = pool.install(|| rayon::join(|| run(1.0), || run(2.0)));
        let _ = send.send((alone, [a, b]));
    });
    let (alone, together) =
        receive.recv_timeout(std::time::Duration::from_secs(120)).expect("the two runs finish within 120 s");
    for (k, (t, a)) in together.iter().zip(&alone).enumerate() {
        assert!(t.displacement.iter().zip(&a.displacement).all(|(x, y)| x.to_bits() == y.to_bits()), "run {k}");
        assert_eq!(t.energy, a.energy, "run {k}");
        assert!(t.displacement.iter().any(|u| *u != 0.0));
    }
}

/// Bad input is refused before anything is built or stepped, with the parameter, its value and the accepted range.
#[test]
fn bad_track_input_is_refused_with_clear_messages() {
    let refuse = |p: TrackParameters, words: &[&str]| {
        let e = SlabTrack::new(&p).unwrap_err().to_string();
        for w in words {
            assert!(e.contains(w), "{w:?} in {e:?}");
        }
    };
    let base = TrackParameters::default();
    refuse(TrackParameters { length: -1.0, ..base.clone() }, &["model length", "-1", "> 0"]);
    let mut p = base.clone();
    p.slab.depth = 0.0;
    refuse(p, &["slab depth", "0", "> 0"]);
    let mut p = base.clone();
    p.plate.material.young = -3e10;
    refuse(p, &["foundation-plate Young's modulus", "-30000000000"]);
    let mut p = base.clone();
    p.slab.width = 3.5;
    refuse(p, &["slab width", "3.5", "overhang"]);
    let mut p = base.clone();
    p.slab.length = 5.5;
    refuse(p, &["slab length + gap", "fastener spacings"]);
    let mut p = base.clone();
    p.rail_half_spacing = 1.3;
    refuse(p, &["rail half-spacing", "1.3", "half the slab width"]);
    let mut p = TrackParameters::paper_class();
    p.memory_limit = Some(1e6);
    refuse(p, &["estimated model memory", "mesh too fine", "coarsen"]);
    let mut p = base.clone();
    p.mesh.rail_elements_per_bay = 2;
    refuse(p, &["rail elements per fastener bay", "quarter"]);
    // a heave reaching past the model's end
    let mut track = short_track(2);
    let heave = wheel_rail::heave::CosineHeave::new(0.01, 30.0, 11.0).unwrap();
    let e = track_solver::track::preload::implicit(&mut track, &heave, 1, 1e-6).unwrap_err().to_string();
    assert!(e.contains("heave") && e.contains("inside the model"), "{e}");
}

/// The static solve's factor stage of the memory guard: a limit the model and the assembly fit but the factor does
/// not is refused by name when the solver is built, before any factorisation; a limit equal to the factor's estimate
/// is accepted.
#[test]
fn a_limit_below_the_factor_memory_is_refused_by_the_solver() {
    use track_solver::track::statics::StaticSolver;
    let parameters = TrackParameters { length: 2.0 * 11.34, ..Default::default() };
    let needed = StaticSolver::new(&SlabTrack::new(&parameters).unwrap()).unwrap().factor_memory();
    let limited = |limit: f64| {
        // The model's own estimate (mesh, element data, assembly) is below the factor's: the model is built.
        SlabTrack::new(&TrackParameters { memory_limit: Some(limit), ..parameters.clone() })
            .expect("the model stage fits the limit")
    };
    let refused = StaticSolver::new(&limited(needed - 1.0)).err().expect("refused").to_string();
    assert!(refused.contains("static-solve factor memory") && refused.contains("mesh too fine"), "{refused}");
    assert!(refused.contains(&format!("{}", needed)), "the estimate named: {refused}");
    assert!(StaticSolver::new(&limited(needed)).is_ok());
}

/// Gravity as the integrator's steady load gives bitwise the same run as gravity copied into the load vector by the
/// closure every step (rail-end dashpots, contacts and friction acting, the update in several parallel chunks); a
/// steady load of the wrong length is refused with its length named.
#[test]
fn a_steady_load_is_the_same_as_a_load_copied_every_step() {
    use track_solver::integrator::{Checks, ExplicitState};
    let mut track = short_track(2);
    track.solid.parallel = true;
    let n = track.dofs();
    assert!(n > 8192, "several update chunks of 8192: {n} degrees of freedom");
    let dt = 0.9 * track_solver::integrator::stable_step(&track);
    let gravity = track.gravity_loads();
    let checks = Checks { check_interval: 50, blow_up_factor: 1e6 };
    let mut copied = ExplicitState::new(vec![0.0; n], vec![0.0; n], 0.0, dt).unwrap();
    copied.advance(&track, 300, checks, |_, f| f.copy_from_slice(&gravity)).unwrap();
    let mut steady = ExplicitState::new(vec![0.0; n], vec![0.0; n], 0.0, dt).unwrap();
    steady.steady_load = gravity.clone();
    steady.advance(&track, 300, checks, |_, _| {}).unwrap();
    assert!(copied.displacement.iter().zip(&steady.displacement).all(|(a, b)| a.to_bits() == b.to_bits()));
    assert!(copied.velocity.iter().zip(&steady.velocity).all(|(a, b)| a.to_bits() == b.to_bits()));
    assert_eq!(copied.energy, steady.energy);
    assert!(copied.energy.external_work > 0.0);
    steady.steady_load.truncate(10);
    let e = steady.advance(&track, 1, checks, |_, _| {}).unwrap_err();
    assert!(e.to_string().contains("steady load length = 10"), "{e}");
}
