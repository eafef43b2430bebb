//! Static equilibrium on the wheels: the wheelsets rest at their nominal position on the rails (q = 0) and the car body
//! and bogie frames settle under gravity. Newton's method solves F(q) = 0 for their 18 coordinates with the Jacobian
//! of [`crate::linearise`]; the suspension sag is the result, not an assumption. Nonlinear laws (bump stops) are
//! handled by the iteration. With levelling ([`crate::params::VehicleParams::levelling`], the default) the design pose
//! is the equilibrium and the iteration ends where it starts.

use crate::dof::{Body, Pose};
use crate::error::VehicleError;
use crate::vehicle::Vehicle;
use nalgebra::{DMatrix, DVector};

/// Relative force residual at which the iteration stops (of the vehicle weight): 1e-12·W ≈ 6e-7 N, far below the
/// 1e-6 m/s² × 2400 kg the static-equilibrium check allows.
const TOLERANCE: f64 = 1e-12;

/// The static-equilibrium pose (wheelsets at zero) and the number of Newton iterations taken.
pub fn static_equilibrium(vehicle: &Vehicle) -> Result<(Pose, usize), VehicleError> {
    let suspended = [Body::CarBody, Body::Bogie1, Body::Bogie2];
    let n = 18;
    let weight = vehicle.params.total_mass() * vehicle.params.gravity.max(1.0);
    let zero = [[0.0; 6]; 7];
    let wr = [[0.0; 6]; 4];
    let residual = |q: &Pose| {
        let mut f = zero;
        vehicle.generalized_forces(q, &zero, &wr, &mut f);
        DVector::from_iterator(n, suspended.iter().flat_map(|b| f[b.index()]))
    };
    let mut q = zero;
    for iteration in 0..50 {
        let r = residual(&q);
        if r.amax() <= TOLERANCE * weight {
            return Ok((q, iteration));
        }
        // Jacobian of F w.r.t. the suspended coordinates by central differences.
        let h = 1e-6;
        let mut jac = DMatrix::zeros(n, n);
        for j in 0..n {
            let (b, a) = (suspended[j / 6].index(), j % 6);
            let (mut qp, mut qm) = (q, q);
            qp[b][a] += h;
            qm[b][a] -= h;
            let col = (residual(&qp) - residual(&qm)) / (2.0 * h);
            jac.set_column(j, &col);
        }
        let step = jac.lu().solve(&(-r)).ok_or_else(|| {
            VehicleError::Equilibrium("the suspension stiffness matrix is singular (a body is unsupported)".into())
        })?;
        for j in 0..n {
            q[suspended[j / 6].index()][j % 6] += step[j];
        }
    }
    Err(VehicleError::Equilibrium(format!(
        "Newton's method did not reach a residual of {:e} N in 50 iterations",
        TOLERANCE * weight
    )))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::VehicleParams;

    /// Closed form for the symmetric vehicle without levelling: the car body sinks by its weight over the 4 air
    /// springs plus the bogie sag (0.358 m); each bogie sinks by (its half car load + its weight) over 4 axle boxes
    /// (0.064 m).
    #[test]
    fn sag_matches_the_hand_calculation() {
        let p = VehicleParams { levelling: false, ..Default::default() };
        let v = Vehicle::new(p.clone()).unwrap();
        let (q, _) = static_equilibrium(&v).unwrap();
        let g = p.gravity;
        let bogie_sag = (p.carbody_mass / 2.0 + p.bogie_mass) * g / (4.0 * p.primary_kz);
        let car_sag = p.carbody_mass * g / (4.0 * p.secondary_kz) + bogie_sag;
        let zb = q[Body::Bogie1.index()][2];
        let zc = q[Body::CarBody.index()][2];
        assert!((zb + bogie_sag).abs() < 1e-9 * bogie_sag, "bogie {zb} vs −{bogie_sag}");
        assert!((zc + car_sag).abs() < 1e-9 * car_sag, "car body {zc} vs −{car_sag}");
        assert!(q[Body::CarBody.index()][4].abs() < 1e-12, "no pitch for the symmetric car");
        assert!((car_sag - 0.358).abs() < 5e-4 && (bogie_sag - 0.064).abs() < 5e-4, "{car_sag} {bogie_sag}");
    }

    /// With levelling the design pose is the equilibrium: every suspended body within 1e-9 m (and rad) of it.
    #[test]
    fn a_levelled_vehicle_rests_at_its_design_pose() {
        let v = Vehicle::new(VehicleParams::default()).unwrap();
        let (q, _) = static_equilibrium(&v).unwrap();
        for b in [Body::CarBody, Body::Bogie1, Body::Bogie2] {
            for (a, x) in q[b.index()].iter().enumerate() {
                assert!(x.abs() < 1e-9, "{b:?} slot {a}: {x}");
            }
        }
    }
}
