//! The equations of motion of the 38-DOF vehicle (paper Eq. 2, M·ẍ + C(ẋ)·ẋ + K·x = F):
//!
//! M·q̈ = F_susp(q, q̇) + F_grav + F_wr + F_gyro, with M diagonal (masses and principal inertias about each centre of
//! gravity), F_susp from [`crate::suspension`], F_grav = −m·g along z, F_wr the wheel–rail wrench input on each wheelset
//! (track frame, about the wheelset centre) and F_gyro the gyroscopic moments of the spinning wheelsets,
//! H = I_y·Ω0 about the axle: I_x·φ̈ = M_x + H·ψ̇ and I_z·ψ̈ = M_z − H·φ̇ (from I·ω̇ + ω × H = M, small angles).
//!
//! Levelling ([`VehicleParams::levelling`]): with q_s the static equilibrium of the unlevelled vehicle, every spring's
//! reference length is shifted by its elongation there, so F_susp,lev(q, q̇) = F_susp(q + q_s, q̇) for the spring
//! parts. For the linear elements this is F_susp,lin(q, q̇) + F_susp,lin(q_s, 0), a constant added to the gravity
//! load once ([`Vehicle::static_load`]); the nonlinear ones carry the shift inside ([`CompiledSuspension::shift_references`]).
//! The design pose q = 0 is then the static equilibrium, and the dynamics about it are those of the unlevelled vehicle
//! about q_s.
//!
//! Wheelset x is prescribed (x = x0 − offset + V·t), so its longitudinal force is reacted by that constraint; the spin
//! slot obeys I_y·β̈ = M_y.

use crate::dof::{Axis, Body, NUM_BODIES, Pose};
use crate::error::VehicleError;
use crate::params::VehicleParams;
use crate::suspension::{CompiledSuspension, Suspension, nominal_positions};

/// Wheel–rail wrench on each wheelset: (Fx, Fy, Fz, Mx, My, Mz) [N, N·m], track frame, about the wheelset centre.
pub type Wrenches = [[f64; 6]; 4];

/// The vehicle model: parameters and everything derived from them once.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Vehicle {
    /// The parameters it was built from.
    pub params: VehicleParams,
    /// The suspension.
    pub suspension: Suspension,
    /// Its flattened form used in the force evaluation.
    compiled: CompiledSuspension,
    /// Mass or inertia of every slot [kg or kg·m²].
    pub mass: Pose,
    /// 1 / mass, 0 for prescribed slots.
    inverse_mass: Pose,
    /// Nominal centre-of-gravity positions, vehicle frame [m].
    pub nominal: [[f64; 3]; NUM_BODIES],
    /// Spin angular momentum of a wheelset, I_y·V/r0 [kg·m²/s].
    spin_momentum: f64,
    /// Generalized forces that do not depend on the state: gravity and, with levelling, the springs' preload [N, N·m].
    static_load: Pose,
}

impl Vehicle {
    /// Build from validated parameters.
    pub fn new(params: VehicleParams) -> Result<Self, VehicleError> {
        params.validate()?;
        let p = &params;
        let rigid = |m: f64, ixx: f64, iyy: f64, izz: f64| [m, m, m, ixx, iyy, izz];
        let mut mass = [[0.0; 6]; NUM_BODIES];
        mass[0] = rigid(p.carbody_mass, p.carbody_ixx, p.carbody_iyy, p.carbody_izz);
        for b in Body::BOGIES {
            mass[b.index()] = rigid(p.bogie_mass, p.bogie_ixx, p.bogie_iyy, p.bogie_izz);
        }
        for w in Body::WHEELSETS {
            mass[w.index()] = rigid(p.wheelset_mass, p.wheelset_ixx, p.wheelset_iyy, p.wheelset_izz);
        }
        let mut inverse_mass = [[0.0; 6]; NUM_BODIES];
        for b in Body::ALL {
            for a in Axis::ALL {
                if crate::dof::Dof::is_free(b, a) {
                    inverse_mass[b.index()][a as usize] = 1.0 / mass[b.index()][a as usize];
                }
            }
        }
        let mut static_load = [[0.0; 6]; NUM_BODIES];
        for b in 0..NUM_BODIES {
            static_load[b][2] = -mass[b][0] * p.gravity;
        }
        let mut vehicle = Self {
            compiled: Suspension::new(p).compile(),
            suspension: Suspension::new(p),
            nominal: nominal_positions(p),
            spin_momentum: p.wheelset_iyy * p.nominal_spin_rate(),
            mass,
            inverse_mass,
            static_load,
            params,
        };
        if vehicle.params.levelling {
            let (sag, _) = crate::equilibrium::static_equilibrium(&vehicle)?;
            vehicle.level(&sag);
        }
        Ok(vehicle)
    }

    /// Shift the springs' reference lengths so that pose `q_s` of the unlevelled vehicle becomes pose 0 (module doc).
    fn level(&mut self, q_s: &Pose) {
        let zero = [[0.0; 6]; NUM_BODIES];
        let mut at_sag = zero;
        self.compiled.add_forces(q_s, &zero, &mut at_sag);
        self.compiled.shift_references(q_s);
        let mut shifted = zero;
        self.compiled.add_forces(&zero, &zero, &mut shifted);
        for b in 0..NUM_BODIES {
            for k in 0..6 {
                self.static_load[b][k] += at_sag[b][k] - shifted[b][k];
            }
        }
    }

    /// The generalized forces that do not depend on the state: gravity and the levelling preload [N, N·m].
    pub fn static_load(&self) -> &Pose {
        &self.static_load
    }

    /// Generalized forces (forces and moments about each centre of gravity) for poses `q`, rates `v` and wheel–rail
    /// wrenches `wr`, written into `f`.
    #[inline]
    pub fn generalized_forces(&self, q: &Pose, v: &Pose, wr: &Wrenches, f: &mut Pose) {
        *f = self.static_load;
        self.compiled.add_forces(q, v, f);
        for (k, w) in Body::WHEELSETS.iter().enumerate() {
            let i = w.index();
            let h = self.spin_momentum;
            f[i][1] += wr[k][1];
            f[i][2] += wr[k][2];
            f[i][3] += wr[k][3] + h * v[i][5];
            f[i][4] += wr[k][4];
            f[i][5] += wr[k][5] - h * v[i][3];
        }
    }

    /// Accelerations q̈ = M⁻¹·F (zero in prescribed slots), written into `a`.
    #[inline]
    pub fn accelerations(&self, q: &Pose, v: &Pose, wr: &Wrenches, a: &mut Pose) {
        self.generalized_forces(q, v, wr, a);
        self.scale_by_inverse_mass(a);
    }

    /// The internal part of the accelerations (suspension, gravity, gyroscopic moments), without the wheel–rail input.
    #[inline]
    pub fn internal_accelerations(&self, q: &Pose, v: &Pose, a: &mut Pose) {
        self.generalized_forces(q, v, &[[0.0; 6]; 4], a);
        self.scale_by_inverse_mass(a);
    }

    /// The accelerations the wheel–rail wrenches alone cause (they enter linearly).
    pub fn input_accelerations(&self, wr: &Wrenches) -> Pose {
        let mut a = [[0.0; 6]; NUM_BODIES];
        for (k, w) in Body::WHEELSETS.iter().enumerate() {
            let i = w.index();
            for c in 1..6 {
                a[i][c] = wr[k][c] * self.inverse_mass[i][c];
            }
        }
        a
    }

    #[inline]
    fn scale_by_inverse_mass(&self, a: &mut Pose) {
        for b in 0..NUM_BODIES {
            for k in 0..6 {
                a[b][k] *= self.inverse_mass[b][k];
            }
        }
    }

    /// Acceleration [m/s²] of the car-body point at `x` [m] forward of the car-body centre of gravity (same height),
    /// vertical and lateral: a(p) = a_cg + α × p.
    pub fn carbody_point_acceleration(a: &Pose, x: f64) -> (f64, f64) {
        let c = &a[Body::CarBody.index()];
        (c[2] - c[4] * x, c[1] + c[5] * x)
    }

    /// The same vehicle with a different suspension (e.g. [`Suspension::stiffest`]), for linearisation: the static load
    /// is kept as it is and nonlinear elements lose their levelling shift, so only its derivatives are meaningful.
    pub fn with_suspension(&self, suspension: Suspension) -> Self {
        let mut v = self.clone();
        v.compiled = suspension.compile();
        v.suspension = suspension;
        v
    }

    /// Longitudinal offset of each wheelset behind wheelset 1 [m]: 0, a, l, l + a.
    pub fn wheelset_offsets(&self) -> [f64; 4] {
        let x1 = self.nominal[Body::Wheelset1.index()][0];
        let mut out = [0.0; 4];
        for (k, w) in Body::WHEELSETS.iter().enumerate() {
            out[k] = x1 - self.nominal[w.index()][0];
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linearise::linearise;

    #[test]
    fn linear_suspension_stiffness_is_symmetric() {
        let v = Vehicle::new(VehicleParams::default()).unwrap();
        let lin = linearise(&v, &[[0.0; 6]; 7]);
        let n = lin.stiffness.nrows();
        let scale = lin.stiffness.amax();
        for i in 0..n {
            for j in 0..n {
                let d = (lin.stiffness[(i, j)] - lin.stiffness[(j, i)]).abs();
                assert!(d <= 1e-9 * scale, "K[{i},{j}] asymmetric by {d}");
            }
        }
    }

    #[test]
    fn gravity_alone_pulls_every_body_down_at_g() {
        let v = Vehicle::new(VehicleParams { levelling: false, ..Default::default() }).unwrap();
        let mut a = [[0.0; 6]; 7];
        v.accelerations(&[[0.0; 6]; 7], &[[0.0; 6]; 7], &[[0.0; 6]; 4], &mut a);
        for b in Body::ALL {
            assert!((a[b.index()][2] + 9.81).abs() < 1e-12, "{b:?}");
        }
    }
}
