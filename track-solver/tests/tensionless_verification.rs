//! A heavy beam on a tensionless (compression-only) foundation by the implicit active-set solver
//! (fem-verification-and-performance.md §2.3; closed forms checked there against a 6000-element model):
//! EI = 1.5e8 N·m², k = 1e8 N/m², q = 3e4 N/m.
//! (a) A point uplift force F: lift-off half-length L and uplift at the load — F = 1e5 N: 0.474 m, 0.0241 mm;
//!     3e5 N: 5.901 m, 8.7999 mm; 1e6 N: 23.43 m, 1085.45 mm. Tolerance: one element on L, 1% on the uplift.
//! (b) A cosine heave d(x) = (A/2)(1 + cos 2πx/λ), |x| < λ/2, λ = 10 m: full contact while A < A* = 3.434 mm (2%);
//!     at A = 10 mm gaps over 2.0–6.1 m from the crest (one element plus the 0.1 m the closed form is rounded to).

use track_solver::beam::BeamOnFoundation;
use track_solver::integrator::Structure;
use track_solver::statics::{StaticSolution, solve};

const EI: f64 = 1.5e8;
const K: f64 = 1e8;
const Q: f64 = 3e4;
const DX: f64 = 0.05;

/// A beam of half-length `half` centred at x = half with the surface `surface(ξ)` (ξ from the centre), its weight
/// and an uplift force `force` at the centre.
fn static_state(half: f64, force: f64, surface: impl Fn(f64) -> f64) -> (BeamOnFoundation, StaticSolution) {
    static_state_with(half, force, surface, DX)
}

fn static_state_with(
    half: f64,
    force: f64,
    surface: impl Fn(f64) -> f64,
    dx: f64,
) -> (BeamOnFoundation, StaticSolution) {
    let elements = (2.0 * half / dx).round() as usize;
    let mut beam = BeamOnFoundation::new(elements, dx, EI, Q / 9.81, K, 0.0, true).unwrap();
    for i in 0..beam.nodes {
        beam.foundation.surface[i] = surface(i as f64 * dx - half);
    }
    let mut loads = vec![0.0; beam.dofs()];
    for i in 0..beam.nodes {
        let share = if i == 0 || i + 1 == beam.nodes { 0.5 } else { 1.0 };
        loads[2 * i] -= Q * dx * share;
    }
    beam.add_point_load(half, force, &mut loads);
    let solution = solve(&beam, &loads).unwrap();
    (beam, solution)
}

#[test]
fn point_uplift_force_lift_off_length_and_uplift() {
    for (force, length, uplift) in [(1e5, 0.474, 0.0241e-3), (3e5, 5.901, 8.7999e-3), (1e6, 23.43, 1085.45e-3)] {
        let half = length + 20.0;
        let (beam, s) = static_state(half, force, |_| 0.0);
        let centre = (half / DX).round() as usize;
        let mut last = centre;
        while last + 1 < beam.nodes && !s.in_contact[last + 1] {
            last += 1;
        }
        let measured = (last - centre) as f64 * DX;
        let w = s.displacement[2 * centre];
        println!(
            "F = {force:e}: lift-off {measured:.3} m vs {length}; uplift {w:e} vs {uplift:e} ({} iterations)",
            s.iterations
        );
        assert!(!s.in_contact[centre], "F = {force}: the beam lifts at the load");
        assert!((measured - length).abs() <= DX, "F = {force}: lift-off half-length {measured} m vs {length} m");
        assert!((w / uplift - 1.0).abs() < 0.01, "F = {force}: uplift {w} vs {uplift}");
    }
}

#[test]
fn cosine_heave_opens_gaps_above_the_onset_amplitude() {
    let lambda = 10.0;
    let a_star = 3.434e-3;
    let heave = |a: f64| {
        move |x: f64| {
            if x.abs() < lambda / 2.0 { 0.5 * a * (1.0 + (2.0 * std::f64::consts::PI * x / lambda).cos()) } else { 0.0 }
        }
    };
    let gap_nodes = |a: f64| static_state(25.0, 0.0, heave(a)).1.in_contact.iter().filter(|c| !**c).count();
    assert_eq!(gap_nodes(0.98 * a_star), 0, "full contact just below A*");
    assert!(gap_nodes(1.02 * a_star) > 0, "a gap just above A*");
    let (beam, s) = static_state(25.0, 0.0, heave(10e-3));
    let centre = (25.0 / DX).round() as usize;
    let open: Vec<f64> = (centre..beam.nodes).filter(|&i| !s.in_contact[i]).map(|i| (i - centre) as f64 * DX).collect();
    let (first, last) = (open[0], open[open.len() - 1]);
    println!("A = 10 mm: gap from {first} m to {last} m");
    assert!((first - 2.0).abs() <= 0.05 + DX && (last - 6.1).abs() <= 0.05 + DX, "gap {first}–{last} m vs 2.0–6.1 m");
}

/// Bonded foundation (fem-verification-and-performance.md §2.2, Hetényi): a periodic cosine uplift A·cos κx of the
/// foundation surface lifts the weightless beam by A·cos κx / (1 + EI·κ⁴/k). Tolerance 0.5%.
#[test]
fn bonded_beam_follows_a_cosine_uplift_with_the_hetenyi_ratio() {
    let (a, wavelength) = (5e-3, 8.0);
    let kappa = 2.0 * std::f64::consts::PI / wavelength;
    let length = 10.0 * wavelength;
    let elements = (length / DX).round() as usize;
    let mut beam = BeamOnFoundation::new(elements, DX, EI, Q / 9.81, K, 0.0, false).unwrap();
    for i in 0..beam.nodes {
        beam.foundation.surface[i] = a * (kappa * i as f64 * DX).cos();
    }
    let s = solve(&beam, &vec![0.0; beam.dofs()]).unwrap();
    let expected = a / (1.0 + EI * kappa.powi(4) / K);
    // Away from the free ends (five wavelengths in), at a crest.
    let crest = (5.0 * wavelength / DX).round() as usize;
    let w = s.displacement[2 * crest];
    assert!((w / expected - 1.0).abs() < 0.005, "crest {w} vs {expected}");
    assert!(s.in_contact.iter().all(|c| *c));
}

/// The two preload methods agree (the paper's Figure 8 check, on the beam limit): the explicit scheme, relaxed from
/// rest with mass-proportional and contact damping until kinetic/stored energy ≤ 1e-8, and the implicit
/// active-set solve give the same deflection within 2% of its largest value, for the point uplift and the 10 mm
/// cosine heave.
#[test]
fn explicit_relaxation_and_implicit_statics_agree() {
    use track_solver::integrator::{ExplicitState, relax, stable_step};
    let lambda = 10.0;
    let heave = move |x: f64| {
        if x.abs() < lambda / 2.0 { 0.5 * 10e-3 * (1.0 + (2.0 * std::f64::consts::PI * x / lambda).cos()) } else { 0.0 }
    };
    let flat = |_: f64| 0.0;
    type Surface<'a> = &'a dyn Fn(f64) -> f64;
    let cases: [(&str, f64, Surface); 2] = [("uplift 3e5 N", 3e5, &flat), ("heave 10 mm", 0.0, &heave)];
    for (name, force, surface) in cases {
        // A coarser mesh (0.1 m) keeps the explicit run short: the stable step grows with the square of the spacing.
        let dx = 0.1;
        let (implicit_beam, implicit) = static_state_with(11.0, force, surface, dx);
        let mut beam = implicit_beam.clone();
        // Contact damping near critical for a node on its spring; mass damping for the slow lifted spans.
        beam.foundation.damping = 2.0 * (K * Q / 9.81).sqrt();
        beam.mass_damping = 8.0;
        let mut loads = vec![0.0; beam.dofs()];
        for i in 0..beam.nodes {
            let share = if i == 0 || i + 1 == beam.nodes { 0.5 } else { 1.0 };
            loads[2 * i] -= Q * dx * share;
        }
        beam.add_point_load(11.0, force, &mut loads);
        let n = beam.dofs();
        let mut u0 = vec![0.0; n];
        for i in 0..beam.nodes {
            u0[2 * i] = beam.foundation.surface[i] - Q / K;
        }
        let mut state = ExplicitState::new(u0, vec![0.0; n], 0.0, 0.9 * stable_step(&beam)).unwrap();
        let steps = relax(&beam, &mut state, 1e-8, 500, 3_000_000, |_, f| f.copy_from_slice(&loads)).unwrap();
        let scale = (0..beam.nodes).map(|i| implicit.displacement[2 * i].abs()).fold(0.0, f64::max);
        let worst = (0..beam.nodes)
            .map(|i| (state.displacement[2 * i] - implicit.displacement[2 * i]).abs())
            .fold(0.0, f64::max);
        println!("{name}: {steps} steps, largest difference {worst:e} m of {scale:e} m");
        assert!(worst <= 0.02 * scale, "{name}: explicit and implicit differ by {worst} m (2% of {scale} m allowed)");
    }
}
