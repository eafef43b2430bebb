//! Eigen-analysis of the linearised vehicle, independent of the time integration: the first-order form
//! ẏ = A·y with y = (q, q̇), A = [[0, I], [−M⁻¹K, −M⁻¹C]], solved by faer's general eigendecomposition.
//!
//! A mode is a pair of eigenvalues with the characteristic polynomial s² + 2ζω_n·s + ω_n²:
//! - oscillatory: λ = −ζω_n ± iω_n√(1−ζ²), so f_n = |λ|/2π and ζ = −Re λ/|λ|;
//! - overdamped (ζ > 1, e.g. the bogie modes on Table 1's primary dampers): two real eigenvalues λa, λb with the same
//!   mode shape (paired by the mass-weighted modal assurance criterion), so ω_n = √(λa·λb), ζ = −(λa + λb)/(2ω_n).
//!
//! A mode's DOF shares are its shares of modal kinetic energy, m_i·|λφ_i|² (∝ m_i·|φ_i|²). It is named by its
//! shares summed over bodies of one kind ("bogie pitch" for bogie1.pitch + bogie2.pitch): the largest such motion,
//! whether the two largest members of that kind move in phase or against each other, and the second motion when it
//! holds at least a fifth ([`Mode::name`]). It carries the real initial state that excites it alone: q(0) = Re φ,
//! q̇(0) = Re(λφ) for a complex pair, the mean of the two real modes otherwise (φ scaled so that the dominant DOF is 1).
//!
//! [`ModalBasis::free_response`] is the free motion from any initial state by modal superposition,
//! y(t) = V·e^{Λt}·V⁻¹·y(0): the reference for free decays that excite several modes at once (a pure single-DOF
//! offset).

use crate::dof::{Axis, Body, Dof};
use crate::linearise::Linearised;
use faer::linalg::solvers::{PartialPivLu, Solve};
use faer::{Mat, c64};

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
    /// Every DOF's share of the modal kinetic energy, largest first [1].
    pub shares: Vec<(Dof, f64)>,
    /// Name from the shares (module documentation), e.g. "bogie pitch, anti-phase".
    pub name: String,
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

/// The motion a DOF stands for, in words.
fn motion(axis: Axis, body: Body) -> &'static str {
    match axis {
        Axis::X => "longitudinal",
        Axis::Y => "lateral",
        Axis::Z => "bounce",
        Axis::Roll => "roll",
        Axis::Pitch if body.is_wheelset() => "spin",
        Axis::Pitch => "pitch",
        Axis::Yaw => "yaw",
    }
}

/// The kind of a body, in words.
fn kind(body: Body) -> &'static str {
    match body {
        Body::CarBody => "car-body",
        b if b.is_wheelset() => "wheelset",
        _ => "bogie",
    }
}

/// Every DOF's m_i·|φ_i|² as a share of their sum.
fn energy_shares(mass: &[f64], shape: &[(f64, f64)]) -> Vec<f64> {
    let energy: Vec<f64> = (0..mass.len()).map(|i| mass[i] * (shape[i].0.powi(2) + shape[i].1.powi(2))).collect();
    let total: f64 = energy.iter().sum();
    energy.iter().map(|e| e / total).collect()
}

/// Every DOF's share, largest first.
fn shares_of(dofs: &[Dof], mass: &[f64], shape: &[(f64, f64)]) -> Vec<(Dof, f64)> {
    let mut out: Vec<(Dof, f64)> = dofs.iter().copied().zip(energy_shares(mass, shape)).collect();
    out.sort_by(|a, b| b.1.total_cmp(&a.1));
    out
}

/// Name a mode from its DOFs, their masses and its complex shape (module documentation).
fn mode_name(dofs: &[Dof], mass: &[f64], shape: &[(f64, f64)]) -> String {
    let share = energy_shares(mass, shape);
    // (kind, axis, a body of that kind, summed share), largest first.
    let mut groups: Vec<(&str, Axis, Body, f64)> = Vec::new();
    for (i, d) in dofs.iter().enumerate() {
        let k = kind(d.body);
        match groups.iter_mut().find(|g| g.0 == k && g.1 == d.axis) {
            Some(g) => g.3 += share[i],
            None => groups.push((k, d.axis, d.body, share[i])),
        }
    }
    groups.sort_by(|a, b| b.3.total_cmp(&a.3));
    let (k, axis, body, _) = groups[0];
    // The group's two largest members: in phase when Re(φ_a·conj φ_b) > 0, named only if the second holds at least
    // a fifth of the first's share.
    let mut members: Vec<usize> =
        (0..dofs.len()).filter(|&i| kind(dofs[i].body) == k && dofs[i].axis == axis).collect();
    members.sort_by(|a, b| share[*b].total_cmp(&share[*a]));
    let phase = match members[..] {
        [a, b, ..] if share[b] >= 0.2 * share[a] => {
            let dot = shape[a].0 * shape[b].0 + shape[a].1 * shape[b].1;
            if dot > 0.0 { ", in phase" } else { ", anti-phase" }
        }
        _ => "",
    };
    let mut name = format!("{k} {}{phase}", motion(axis, body));
    if let Some(&(k2, axis2, body2, share2)) = groups.get(1)
        && share2 >= 0.2
    {
        name += &format!(", with {k2} {}", motion(axis2, body2));
    }
    name
}

/// The first-order system matrix A = [[0, I], [−M⁻¹K, −M⁻¹C]].
fn first_order(lin: &Linearised) -> Mat<f64> {
    let n = lin.mass.len();
    Mat::<f64>::from_fn(2 * n, 2 * n, |i, j| {
        if i < n {
            if j == i + n { 1.0 } else { 0.0 }
        } else if j < n {
            -lin.stiffness[(i - n, j)] / lin.mass[i - n]
        } else {
            -lin.damping[(i - n, j - n)] / lin.mass[i - n]
        }
    })
}

/// The complete eigendecomposition of the first-order form, for free responses by modal superposition.
pub struct ModalBasis {
    /// Eigenvalues λ_k [1/s].
    eigenvalues: Vec<c64>,
    /// Eigenvectors, one per column (2n rows).
    vectors: Mat<c64>,
    /// LU factors of the eigenvector matrix, for V⁻¹·y(0).
    lu: PartialPivLu<c64>,
    /// Number of DOFs n.
    n: usize,
}

impl ModalBasis {
    /// The decomposition of `lin`; `None` when faer's eigensolver fails.
    pub fn new(lin: &Linearised) -> Option<Self> {
        let evd = first_order(lin).eigen().ok()?;
        let eigenvalues = evd.S().column_vector().iter().copied().collect();
        let vectors = evd.U().to_owned();
        let lu = vectors.partial_piv_lu();
        Some(Self { eigenvalues, vectors, lu, n: lin.mass.len() })
    }

    /// DOF `dof`'s free motion [m or rad] at each of `times` [s] from initial displacements `q0` and rates `v0`:
    /// q_dof(t) = Re Σ_k V[dof, k]·c_k·e^{λ_k t} with V·c = y(0).
    pub fn free_response(&self, q0: &[f64], v0: &[f64], dof: usize, times: &[f64]) -> Vec<f64> {
        let n = self.n;
        let mut c = Mat::<c64>::from_fn(2 * n, 1, |i, _| c64::new(if i < n { q0[i] } else { v0[i - n] }, 0.0));
        self.lu.solve_in_place(c.as_mut());
        times
            .iter()
            .map(|&t| {
                (0..2 * n)
                    .map(|k| {
                        let l = self.eigenvalues[k];
                        let growth = (l.re * t).exp();
                        let e = c64::new(growth * (l.im * t).cos(), growth * (l.im * t).sin());
                        (self.vectors[(dof, k)] * c[(k, 0)] * e).re
                    })
                    .sum()
            })
            .collect()
    }
}

/// All modes of `lin` with a non-zero natural frequency, sorted by frequency.
pub fn modes(lin: &Linearised) -> Vec<Mode> {
    let n = lin.mass.len();
    let mass: Vec<f64> = lin.mass.iter().copied().collect();
    let Ok(evd) = first_order(lin).eigen() else { return Vec::new() };
    let (s, u) = (evd.S().column_vector(), evd.U());
    let scale = (0..2 * n).map(|k| s[k].re.hypot(s[k].im)).fold(0.0, f64::max);
    let mut out = Vec::new();
    let mut reals: Vec<(f64, Vec<f64>)> = Vec::new();
    for k in 0..2 * n {
        let lam = s[k];
        let magnitude = lam.re.hypot(lam.im);
        if magnitude <= 1e-7 * scale {
            continue; // rigid-body motion (free spin)
        }
        if lam.im.abs() <= 1e-9 * magnitude {
            // A real mode, scaled to a unit mass-weighted norm with its largest-energy component positive, so that
            // the two roots of an overdamped mode average into one shape.
            let norm = (0..n).map(|i| mass[i] * u[(i, k)].re * u[(i, k)].re).sum::<f64>().sqrt();
            let (imax, _) = dominant(&mass, |i| u[(i, k)].re * u[(i, k)].re);
            let sign = u[(imax, k)].re.signum();
            reals.push((lam.re, (0..n).map(|i| sign * u[(i, k)].re / norm).collect()));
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
            shares: shares_of(&lin.dofs, &mass, &shape),
            name: mode_name(&lin.dofs, &mass, &shape),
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
        let Some((j, _)) = best.filter(|b| b.1 > 0.8) else { continue };
        used[i] = true;
        used[j] = true;
        let ((la, pa), (lb, pb)) = (&reals[i], &reals[j]);
        // Same orientation (mass-weighted dot product ≥ 0), then the mean, scaled so that its dominant DOF is 1.
        let dot: f64 = (0..n).map(|k| mass[k] * pa[k] * pb[k]).sum();
        let sb = if dot < 0.0 { -1.0 } else { 1.0 };
        let mean: Vec<f64> = (0..n).map(|k| 0.5 * (pa[k] + sb * pb[k])).collect();
        let (imax, share) = dominant(&mass, |k| mean[k] * mean[k]);
        let to_unit = 1.0 / mean[imax];
        let wn = (la * lb).sqrt();
        let q0: Vec<f64> = mean.iter().map(|x| to_unit * x).collect();
        let shape: Vec<(f64, f64)> = q0.iter().map(|x| (*x, 0.0)).collect();
        out.push(Mode {
            eigenvalues: [(*la, 0.0), (*lb, 0.0)],
            frequency: wn / (2.0 * std::f64::consts::PI),
            damping_ratio: -(la + lb) / (2.0 * wn),
            initial_rate: (0..n).map(|k| 0.5 * to_unit * (la * pa[k] + lb * sb * pb[k])).collect(),
            dominant: lin.dofs[imax],
            dominance: share,
            shares: shares_of(&lin.dofs, &mass, &shape),
            name: mode_name(&lin.dofs, &mass, &shape),
            initial_displacement: q0,
        });
    }
    out.sort_by(|x, y| x.frequency.total_cmp(&y.frequency));
    out
}
