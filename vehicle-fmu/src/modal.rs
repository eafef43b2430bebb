//! Eigen-analysis of the linearised vehicle, independent of the time integration: the first-order form
//! ẏ = A·y with y = (q, q̇), A = [[0, I], [−M⁻¹K, −M⁻¹C]], solved by faer's general eigendecomposition.
//!
//! A mode is a pair of eigenvalues with the characteristic polynomial s² + 2ζω_n·s + ω_n²:
//! - oscillatory: λ = −ζω_n ± iω_n√(1−ζ²), so f_n = |λ|/2π and ζ = −Re λ/|λ|;
//! - overdamped (ζ > 1, e.g. the bogie modes on Table 1's primary dampers): two real eigenvalues λa, λb with the same
//!   mode shape (paired by the mass-weighted modal assurance criterion), so ω_n = √(λa·λb), ζ = −(λa + λb)/(2ω_n).
//!
//! A mode is named by the DOF with the largest share of modal kinetic energy m_i·|λφ_i|², and carries the real initial
//! state that excites it alone: q(0) = Re φ, q̇(0) = Re(λφ) for a complex pair, the mean of the two real modes otherwise
//! (φ scaled so that the dominant DOF is 1).

use crate::dof::Dof;
use crate::linearise::Linearised;
use faer::Mat;

/// One vibration mode.
#[derive(Debug, Clone)]
pub struct Mode {
    /// The two eigenvalues (re, im) [1/s]: a conjugate pair, or two real ones.
    pub eigenvalues: [(f64, f64); 2],
    /// Undamped natural frequency f_n = ω_n/2π [Hz].
    pub frequency: f64,
    /// Damping ratio ζ [1] (> 1 when overdamped).
    pub damping_ratio: f64,
    /// Initial displacements exciting only this mode, dominant DOF = 1 [m or rad].
    pub initial_displacement: Vec<f64>,
    /// Initial rates that go with them [m/s or rad/s].
    pub initial_rate: Vec<f64>,
    /// DOF with the largest modal kinetic energy.
    pub dominant: Dof,
    /// Its share of the modal kinetic energy [1].
    pub dominance: f64,
}

/// Add a spring and damper to ground on one DOF (e.g. a linear wheel–rail support of the wheelsets).
pub fn add_ground_support(lin: &mut Linearised, dof: Dof, stiffness: f64, damping: f64) {
    if let Some(i) = lin.dofs.iter().position(|d| *d == dof) {
        lin.stiffness[(i, i)] += stiffness;
        lin.damping[(i, i)] += damping;
    }
}

/// Index and share of the DOF with the largest m_i·|φ_i|².
fn dominant(mass: &[f64], shape: impl Fn(usize) -> f64) -> (usize, f64) {
    let energy: Vec<f64> = (0..mass.len()).map(|i| mass[i] * shape(i)).collect();
    let total: f64 = energy.iter().sum();
    let (i, e) = energy.iter().enumerate().fold((0, 0.0), |b, (i, &e)| if e > b.1 { (i, e) } else { b });
    (i, if total > 0.0 { e / total } else { 0.0 })
}

/// Mass-weighted modal assurance criterion of two real shapes.
fn mac(mass: &[f64], a: &[f64], b: &[f64]) -> f64 {
    let dot = |x: &[f64], y: &[f64]| (0..mass.len()).map(|i| mass[i] * x[i] * y[i]).sum::<f64>();
    let ab = dot(a, b);
    ab * ab / (dot(a, a) * dot(b, b))
}

/// All modes of `lin` with a non-zero natural frequency, sorted by frequency.
pub fn modes(lin: &Linearised) -> Vec<Mode> {
    let n = lin.mass.len();
    let mass: Vec<f64> = lin.mass.iter().copied().collect();
    let a = Mat::<f64>::from_fn(2 * n, 2 * n, |i, j| {
        if i < n {
            if j == i + n { 1.0 } else { 0.0 }
        } else if j < n {
            -lin.stiffness[(i - n, j)] / lin.mass[i - n]
        } else {
            -lin.damping[(i - n, j - n)] / lin.mass[i - n]
        }
    });
    let Ok(evd) = a.eigen() else { return Vec::new() };
    let (s, u) = (evd.S().column_vector(), evd.U());
    let scale = (0..2 * n).map(|k| s[k].re.hypot(s[k].im)).fold(0.0, f64::max);
    let mut out = Vec::new();
    let mut reals: Vec<(f64, Vec<f64>)> = Vec::new();
    for k in 0..2 * n {
        let lam = s[k];
        let magnitude = lam.re.hypot(lam.im);
        if magnitude <= 1e-9 * scale {
            continue; // rigid-body motion (free spin)
        }
        if lam.im.abs() <= 1e-9 * magnitude {
            let (imax, _) = dominant(&mass, |i| u[(i, k)].re * u[(i, k)].re);
            let pivot = u[(imax, k)].re;
            reals.push((lam.re, (0..n).map(|i| u[(i, k)].re / pivot).collect()));
            continue;
        }
        if lam.im < 0.0 {
            continue; // the conjugate of another
        }
        let (imax, share) = dominant(&mass, |i| u[(i, k)].re * u[(i, k)].re + u[(i, k)].im * u[(i, k)].im);
        let p = u[(imax, k)];
        let p2 = p.re * p.re + p.im * p.im;
        // φ / pivot
        let shape: Vec<(f64, f64)> = (0..n)
            .map(|i| {
                let v = u[(i, k)];
                ((v.re * p.re + v.im * p.im) / p2, (v.im * p.re - v.re * p.im) / p2)
            })
            .collect();
        out.push(Mode {
            eigenvalues: [(lam.re, lam.im), (lam.re, -lam.im)],
            frequency: magnitude / (2.0 * std::f64::consts::PI),
            damping_ratio: -lam.re / magnitude,
            initial_displacement: shape.iter().map(|(re, _)| *re).collect(),
            initial_rate: shape.iter().map(|(re, im)| lam.re * re - lam.im * im).collect(),
            dominant: lin.dofs[imax],
            dominance: share,
        });
    }
    // Pair the real eigenvalues of each overdamped mode by the shape they share.
    let mut used = vec![false; reals.len()];
    for i in 0..reals.len() {
        if used[i] {
            continue;
        }
        let best = (0..reals.len())
            .filter(|&j| j != i && !used[j])
            .map(|j| (j, mac(&mass, &reals[i].1, &reals[j].1)))
            .fold(None, |b: Option<(usize, f64)>, c| if b.is_none_or(|b| c.1 > b.1) { Some(c) } else { b });
        let Some((j, m)) = best.filter(|b| b.1 > 0.8) else { continue };
        let _ = m;
        used[i] = true;
        used[j] = true;
        let ((la, pa), (lb, pb)) = (&reals[i], &reals[j]);
        let wn = (la * lb).sqrt();
        let q0: Vec<f64> = (0..n).map(|k| 0.5 * (pa[k] + pb[k])).collect();
        let (imax, share) = dominant(&mass, |k| q0[k] * q0[k]);
        out.push(Mode {
            eigenvalues: [(*la, 0.0), (*lb, 0.0)],
            frequency: wn / (2.0 * std::f64::consts::PI),
            damping_ratio: -(la + lb) / (2.0 * wn),
            initial_rate: (0..n).map(|k| 0.5 * (la * pa[k] + lb * pb[k])).collect(),
            initial_displacement: q0,
            dominant: lin.dofs[imax],
            dominance: share,
        });
    }
    out.sort_by(|x, y| x.frequency.total_cmp(&y.frequency));
    out
}
