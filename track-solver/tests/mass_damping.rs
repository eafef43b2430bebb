//! Mass-proportional damping applied by the integrator in its node update ([`Structure::mass_damping`]): the same
//! run as the force α·m·u̇_{n−½} added by the structure itself, the closed-form decay of a damped oscillator, the
//! dissipation booked, and the refusal of a bad α.

use track_solver::error::TrackError;
use track_solver::integrator::{Checks, ExplicitState, StoredEnergy, Structure};

/// Independent mass–spring oscillators to the ground (masses m_i, stiffness k), damped by α either through
/// [`Structure::mass_damping`] (`in_update`) or as forces of their own in [`Structure::add_damping_forces`].
struct Oscillators {
    masses: Vec<f64>,
    k: f64,
    alpha: f64,
    in_update: bool,
}

impl Structure for Oscillators {
    fn dofs(&self) -> usize {
        self.masses.len()
    }
    fn masses(&self) -> Vec<f64> {
        self.masses.clone()
    }
    fn fixed_dofs(&self) -> Vec<usize> {
        Vec::new()
    }
    fn internal_forces(&self, u: &[f64], f: &mut [f64]) -> StoredEnergy {
        let mut strain = 0.0;
        for (f, u) in f.iter_mut().zip(u) {
            *f = self.k * u;
            strain += 0.5 * self.k * u * u;
        }
        StoredEnergy { strain, hourglass: 0.0, contact: 0.0 }
    }
    fn add_damping_forces(&self, _u: &[f64], v: &[f64], f: &mut [f64]) -> f64 {
        if self.in_update {
            return 0.0;
        }
        let mut power = 0.0;
        for ((f, v), m) in f.iter_mut().zip(v).zip(&self.masses) {
            let d = self.alpha * m * v;
            *f += d;
            power += d * v;
        }
        power
    }
    fn mass_damping(&self) -> f64 {
        if self.in_update { self.alpha } else { 0.0 }
    }
}

/// Eleven oscillators (masses 1–3 kg, so the update's groups of four and its remainder both run), ω = 100 rad/s for
/// the 1 kg one, ζ = α/(2ω) = 0.1 there; released from 1 mm at rest.
fn oscillators(in_update: bool) -> Oscillators {
    Oscillators { masses: (0..11).map(|i| 1.0 + 0.2 * i as f64).collect(), k: 1.0e4, alpha: 20.0, in_update }
}

fn run(s: &Oscillators, dt: f64, steps: u64) -> ExplicitState {
    let n = s.dofs();
    let mut state = ExplicitState::new(vec![1e-3; n], vec![0.0; n], 0.0, dt).unwrap();
    for _ in 0..steps / 100 {
        state.advance(s, 100, Checks::default(), |_, _| {}).unwrap();
    }
    state
}

/// The update's −α·u̇_{n−½} against the same damping as forces: the two differ only in rounding (the force enters
/// through M⁻¹, the update's term does not). Tolerance 1e-12 of the amplitude and of the dissipated energy.
#[test]
fn damping_in_the_update_is_the_damping_force() {
    let (a, b) = (run(&oscillators(true), 1e-4, 2000), run(&oscillators(false), 1e-4, 2000));
    for (x, y) in a.displacement.iter().zip(&b.displacement) {
        assert!((x - y).abs() <= 1e-12 * 1e-3, "{x} against {y}");
    }
    let (da, db) = (a.energy.dissipated, b.energy.dissipated);
    assert!(da > 0.0 && (da - db).abs() <= 1e-12 * db, "dissipated {da} J in the update, {db} J as forces");
}

/// The 1 kg oscillator against the closed form x(t) = x₀·e^(−αt/2)·(cos ω_d·t + α/(2ω_d)·sin ω_d·t),
/// ω_d = √(ω² − α²/4), over 0.2 s (three periods) at ωΔt = 0.001: within 1e-3 of x₀. The damping acts with the
/// velocity half a step before, which shifts the frequency by about αΔt/4 (5e-5 here), a phase error of 1e-3 rad
/// by ωt = 20, ≈ 1.4e-7 m at the decayed amplitude (measured: 1.24e-7 m; at ωΔt = 0.01, 1.25e-6 m); the scheme's own
/// (ωΔt)²/24 is smaller still. The energy account closes: kinetic + strain + dissipated = the initial strain
/// energy within 1% of the dissipated energy (the damping's work is booked at u̇_{n−½}, also an O(αΔt)
/// approximation).
#[test]
fn a_damped_oscillator_decays_as_the_closed_form() {
    let s = oscillators(true);
    let (dt, steps) = (1e-5, 20_000);
    let state = run(&s, dt, steps);
    let (w, alpha, x0) = ((s.k / s.masses[0]).sqrt(), s.alpha, 1e-3);
    let t = steps as f64 * dt;
    let wd = (w * w - 0.25 * alpha * alpha).sqrt();
    let exact = x0 * (-0.5 * alpha * t).exp() * ((wd * t).cos() + 0.5 * alpha / wd * (wd * t).sin());
    let got = state.displacement[0];
    println!("x(0.2 s) = {got:e} m, closed form {exact:e} m, difference {:e} m", got - exact);
    assert!((got - exact).abs() <= 1e-3 * x0, "x(0.2 s) = {got} m, closed form {exact} m");
    let e = state.energy;
    let initial: f64 = s.masses.iter().map(|_| 0.5 * s.k * x0 * x0).sum();
    let left = e.kinetic + e.strain + e.dissipated;
    assert!(e.dissipated > 0.5 * initial, "most of the energy is dissipated by 0.2 s: {e:?}");
    assert!(
        (left - initial).abs() <= 1e-2 * e.dissipated,
        "kinetic + strain + dissipated {left} J, initial {initial} J ({e:?})"
    );
}

/// A negative, non-finite or too large α (α·Δt ≥ 1) is refused before any step, naming the parameter.
#[test]
fn a_bad_mass_damping_is_refused() {
    for alpha in [-1.0, f64::NAN, f64::INFINITY, 2.0e4] {
        let s = Oscillators { alpha, ..oscillators(true) };
        let mut state = ExplicitState::new(vec![1e-3; 11], vec![0.0; 11], 0.0, 1e-4).unwrap();
        match state.advance(&s, 1, Checks::default(), |_, _| {}) {
            Err(TrackError::InvalidParameter { name, .. }) => assert!(name.contains("mass damping"), "{name}"),
            other => panic!("α = {alpha}: {other:?}"),
        }
        assert_eq!(state.step, 0, "no step taken");
    }
}

/// The highest mode by power iteration: for independent oscillators it is the lightest one's, ω² = k/m; holding that
/// one leaves the next lightest, its shape confined to it and of unit mass-weighted norm.
#[test]
fn the_highest_mode_and_the_mode_left_when_a_part_is_held() {
    use track_solver::integrator::{highest_mode, stable_step};
    let s = oscillators(true);
    let free = highest_mode(&s, &[]);
    assert!((free.omega_squared / (s.k / s.masses[0]) - 1.0).abs() < 1e-12, "ω² = {}", free.omega_squared);
    assert!((stable_step(&s) - 2.0 / free.omega_squared.sqrt() * (1.0 - 1e-3)).abs() < 1e-15);
    assert_eq!(free.stable_step(), stable_step(&s));
    let held = highest_mode(&s, &[0]);
    assert!((held.omega_squared / (s.k / s.masses[1]) - 1.0).abs() < 1e-12, "ω² = {}", held.omega_squared);
    let energy: Vec<f64> = held.shape.iter().zip(&s.masses).map(|(x, m)| m * x * x).collect();
    assert_eq!(energy[0], 0.0);
    assert!((energy[1] - 1.0).abs() < 1e-9, "share of the oscillator left {}", energy[1]);
}
