//! The beam limit of the solver against closed forms (fem-verification-and-performance.md §2.1): a constant load
//! moving at speed v along an Euler–Bernoulli beam on a Winkler foundation. β = (k/4EI)^{1/4},
//! v_cr = (4kEI/m²)^{1/4}, α = v/v_cr, w0 = Pβ/(2k); in the steady state the deflection under the load is
//! w0/√(1−α²) and the deflection oscillates with wavenumber b = β√(1+α²). Tolerance 1%.

use track_solver::beam::BeamOnFoundation;
use track_solver::integrator::{Checks, ExplicitState, Structure, stable_step};

/// CHN60 vertical bending (railway-data.md §3: E = 205 GPa, Iy = 3.217e-5 m⁴, 60.64 kg/m) on k = 5e7 N/m².
const EI: f64 = 205e9 * 3.217e-5;
const MASS: f64 = 60.64;
const K: f64 = 5e7;

fn run(alpha: f64) -> (f64, f64, f64, f64) {
    let beta = (K / (4.0 * EI)).powf(0.25);
    let v_cr = (4.0 * K * EI / (MASS * MASS)).powf(0.25);
    let speed = alpha * v_cr;
    let (length, dx) = (80.0, 0.1);
    // Light foundation damping (2% of critical) lets the start-up transient die out.
    let damping = 2.0 * 0.02 * (K * MASS).sqrt();
    let beam = BeamOnFoundation::new((length / dx) as usize, dx, EI, MASS, K, damping, false).unwrap();
    let p = 1e5;
    let dt = 0.9 * stable_step(&beam);
    let (x_start, ramp, x_end) = (5.0, 20.0, 65.0);
    let n = beam.dofs();
    let mut state = ExplicitState::new(vec![0.0; n], vec![0.0; n], 0.0, dt).unwrap();
    let steps = ((x_end - x_start) / speed / dt).round() as u64;
    let position = |t: f64| x_start + speed * t;
    for _ in 0..steps {
        state
            .advance(&beam, 1, Checks::default(), |t, f| {
                let travelled = speed * t;
                let scale =
                    if travelled < ramp { 0.5 - 0.5 * (std::f64::consts::PI * travelled / ramp).cos() } else { 1.0 };
                beam.add_point_load(position(t), -p * scale, f);
            })
            .unwrap();
    }
    let x_load = position(state.time());
    let under = -beam.deflection_at(&state.displacement, x_load);
    // Zeros of the deflection ahead of and behind the load: consecutive zeros are π/b apart; averaging the two sides
    // cancels the first-order effect of the light damping, which shifts them in opposite directions.
    let spacing = |direction: f64| {
        let mut zeros = Vec::new();
        let h = 0.001 * direction;
        let mut previous = beam.deflection_at(&state.displacement, x_load);
        let mut x = x_load;
        while (x - x_load).abs() < 10.0 && zeros.len() < 2 {
            let next = beam.deflection_at(&state.displacement, x + h);
            if previous.signum() != next.signum() {
                zeros.push(x + h * previous / (previous - next));
            }
            previous = next;
            x += h;
        }
        (zeros[1] - zeros[0]).abs()
    };
    let wavelength = spacing(1.0) + spacing(-1.0);
    let w0 = p * beta / (2.0 * K);
    (
        under,
        w0 / (1.0 - alpha * alpha).sqrt(),
        wavelength,
        2.0 * std::f64::consts::PI / (beta * (1.0 + alpha * alpha).sqrt()),
    )
}

#[test]
fn moving_load_on_a_winkler_beam_matches_the_closed_form() {
    for alpha in [0.3, 0.6] {
        let (w, w_exact, wavelength, wavelength_exact) = run(alpha);
        println!("α = {alpha}: w(0) {w:e} vs {w_exact:e}; wavelength {wavelength} vs {wavelength_exact}");
        assert!((w / w_exact - 1.0).abs() < 0.01, "α = {alpha}: w(0) = {w} vs {w_exact}");
        assert!(
            (wavelength / wavelength_exact - 1.0).abs() < 0.01,
            "α = {alpha}: wavelength {wavelength} vs {wavelength_exact}"
        );
    }
}
