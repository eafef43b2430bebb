//! Linearisation of the equations of motion about a pose, by central differences of the generalized forces:
//! K = −∂F/∂q, C = −∂F/∂q̇ (C includes the gyroscopic coupling, skew-symmetric), M diagonal — in the order of
//! [`Dof::all`]. Used for the stable substep and for the eigen-analysis of [`crate::modal`]; it evaluates the force
//! function only and is independent of the time integration.

use crate::dof::{Dof, Pose};
use crate::vehicle::Vehicle;
use nalgebra::{DMatrix, DVector, SymmetricEigen};

/// The linearised model M·q̈ + C·q̇ + K·q = 0 about a pose.
#[derive(Debug, Clone)]
pub struct Linearised {
    /// The DOF behind every row and column.
    pub dofs: Vec<Dof>,
    /// Diagonal of M [kg, kg·m²].
    pub mass: DVector<f64>,
    /// Stiffness matrix.
    pub stiffness: DMatrix<f64>,
    /// Damping (and gyroscopic) matrix.
    pub damping: DMatrix<f64>,
}

/// Perturbation for the central differences [m, rad, m/s, rad/s]; the suspension is linear within it unless a law has
/// a break point closer than this.
const STEP: f64 = 1e-6;

/// Linearise `vehicle` about pose `q0` at rest with zero wheel–rail input perturbation.
pub fn linearise(vehicle: &Vehicle, q0: &Pose) -> Linearised {
    let dofs = Dof::all();
    let n = dofs.len();
    let zero = [[0.0; 6]; 7];
    let wr = [[0.0; 6]; 4];
    let column = |perturb: &dyn Fn(&mut Pose, &mut Pose, f64), j: usize, out: &mut DMatrix<f64>| {
        let (mut qp, mut vp, mut qm, mut vm) = (*q0, zero, *q0, zero);
        perturb(&mut qp, &mut vp, STEP);
        perturb(&mut qm, &mut vm, -STEP);
        let (mut fp, mut fm) = (zero, zero);
        vehicle.generalized_forces(&qp, &vp, &wr, &mut fp);
        vehicle.generalized_forces(&qm, &vm, &wr, &mut fm);
        for (i, d) in dofs.iter().enumerate() {
            let (b, a) = (d.body.index(), d.axis as usize);
            out[(i, j)] = -(fp[b][a] - fm[b][a]) / (2.0 * STEP);
        }
    };
    let mut stiffness = DMatrix::zeros(n, n);
    let mut damping = DMatrix::zeros(n, n);
    for (j, d) in dofs.iter().enumerate() {
        let (b, a) = (d.body.index(), d.axis as usize);
        column(&|q, _v, s| q[b][a] += s, j, &mut stiffness);
        column(&|_q, v, s| v[b][a] += s, j, &mut damping);
    }
    let mass = DVector::from_iterator(n, dofs.iter().map(|d| vehicle.mass[d.body.index()][d.axis as usize]));
    Linearised { dofs, mass, stiffness, damping }
}

impl Linearised {
    /// Largest eigenvalue of the symmetric part of M^{-1/2}·A·M^{-1/2}.
    fn max_scaled_eigenvalue(&self, a: &DMatrix<f64>) -> f64 {
        let n = self.mass.len();
        let s = DMatrix::from_fn(n, n, |i, j| 0.5 * (a[(i, j)] + a[(j, i)]) / (self.mass[i] * self.mass[j]).sqrt());
        SymmetricEigen::new(s).eigenvalues.max()
    }

    /// Highest undamped circular frequency ω_max [rad/s].
    pub fn max_circular_frequency(&self) -> f64 {
        self.max_scaled_eigenvalue(&self.stiffness).max(0.0).sqrt()
    }

    /// Largest damping rate c/m [1/s] of the symmetric damping.
    pub fn max_damping_rate(&self) -> f64 {
        self.max_scaled_eigenvalue(&self.damping).max(0.0)
    }
}

/// The largest stable substep of the semi-implicit Euler method [s] for the linearised model: the largest Δt with
/// Δt·c ≤ 2 and ω²Δt² + 2cΔt ≤ 4 (the unit-circle conditions of v' = v + Δt(−ω²q − cv), q' = q + Δt·v'), taken with
/// ω = ω_max and c = the largest damping rate, which bounds every mode.
pub fn stable_substep(lin: &Linearised) -> f64 {
    let w = lin.max_circular_frequency();
    let c = lin.max_damping_rate();
    let by_damping = if c > 0.0 { 2.0 / c } else { f64::INFINITY };
    let by_both = if w > 0.0 { (-c + (c * c + 4.0 * w * w).sqrt()) / (w * w) } else { by_damping };
    by_damping.min(by_both)
}
