//! Eigen-analysis of the linearised vehicle, independent of the time integration: the first-order form
//! ẏ = A·y with y = (q, q̇), A = [[0, I], [−M⁻¹K, −M⁻¹C]], solved by faer's general eigendecomposition. Each complex
//! pair λ = −ζω_n ± iω_n√(1−ζ²) gives the undamped natural frequency f_n = |λ|/2π and the damping ratio ζ = −Re λ/|λ|.
//! A mode is named by the DOF with the largest share of modal kinetic energy m_i·|λφ_i|².

use crate::dof::{Axis, Body, Dof};
use crate::linearise::Linearised;
use faer::Mat;

/// One vibration mode.
#[derive(Debug, Clone)]
pub struct Mode {
    /// Eigenvalue (upper half plane member of the pair) [1/s].
    pub eigenvalue: (f64, f64),
    /// Undamped natural frequency [Hz].
    pub frequency: f64,
    /// Damping ratio [1].
    pub damping_ratio: f64,
    /// Displacement part of the eigenvector, (re, im) per DOF, scaled so the dominant DOF is 1 + 0i.
    pub shape: Vec<(f64, f64)>,
    /// DOF with the largest modal kinetic energy.
    pub dominant: Dof,
    /// Share of that DOF in the modal kinetic energy [1].
    pub dominance: f64,
}

/// Add a spring and damper to ground on one DOF (e.g. a linear wheel–rail support of the wheelsets).
pub fn add_ground_support(lin: &mut Linearised, dof: Dof, stiffness: f64, damping: f64) {
    if let Some(i) = lin.dofs.iter().position(|d| *d == dof) {
        lin.stiffness[(i, i)] += stiffness;
        lin.damping[(i, i)] += damping;
    }
}

/// All oscillatory modes (complex pairs) of `lin`, sorted by frequency.
pub fn modes(lin: &Linearised) -> Vec<Mode> {
    let n = lin.mass.len();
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
    let (s, u) = (evd.S(), evd.U());
    let mut out = Vec::new();
    for k in 0..2 * n {
        let lam = s.column_vector()[k];
        if lam.im <= 1e-9 * (1.0 + lam.re.abs()) {
            continue;
        }
        let mag = (lam.re * lam.re + lam.im * lam.im).sqrt();
        let energy: Vec<f64> = (0..n)
            .map(|i| {
                let v = u[(i + n, k)];
                lin.mass[i] * (v.re * v.re + v.im * v.im)
            })
            .collect();
        let total: f64 = energy.iter().sum();
        let (imax, emax) = energy.iter().enumerate().fold((0, 0.0), |best, (i, &e)| if e > best.1 { (i, e) } else { best });
        let pivot = u[(imax, k)];
        let p2 = pivot.re * pivot.re + pivot.im * pivot.im;
        let shape = (0..n)
            .map(|i| {
                let v = u[(i, k)];
                // v / pivot
                ((v.re * pivot.re + v.im * pivot.im) / p2, (v.im * pivot.re - v.re * pivot.im) / p2)
            })
            .collect();
        out.push(Mode {
            eigenvalue: (lam.re, lam.im),
            frequency: mag / (2.0 * std::f64::consts::PI),
            damping_ratio: -lam.re / mag,
            shape,
            dominant: lin.dofs[imax],
            dominance: if total > 0.0 { emax / total } else { 0.0 },
        });
    }
    out.sort_by(|x, y| x.frequency.total_cmp(&y.frequency));
    out
}

/// The lowest-frequency mode dominated by `dof`'s motion (bounce = z, pitch, roll of a body).
pub fn mode_of(modes: &[Mode], body: Body, axis: Axis) -> Option<&Mode> {
    modes.iter().find(|m| m.dominant == Dof { body, axis })
}
