//! One wheel's complete contact evaluation, as the track solver calls it at every fine step: geometry lookup, Hertz
//! normal force, contact ellipse, Kalker creep forces and their saturation, and the resulting force on the wheel in
//! the track frame. The pieces and their sources are in [`crate::geometry`], [`crate::hertz`], [`crate::kalker`],
//! [`crate::creepage`] and [`crate::saturation`].
//!
//! Force on the wheel (track frame, x forward, y left, z up): F = N·n + Tx·e_x + Ty·t + flange force·e_y, with
//! n = (0, −s·sin δ, cos δ) and t = (0, cos δ, s·sin δ) as in [`crate::creepage`]; the spin moment Mz acts about n.

use crate::creepage::{Creepages, Side, WheelsetMotion, creepages_at};
use crate::error::WheelRailError;
use crate::geometry::{ContactGeometry, WheelGeometry};
use crate::hertz::{Compliance, Elastic, HertzLaw, NormalContact, Radii};
use crate::kalker::{CreepCoefficients, KalkerTable, shear_modulus};
use crate::saturation::Friction;

/// Everything needed to evaluate contacts, fixed for a run; `G` is the linearised geometry or real-profile tables.
/// What depends on the material alone (the bodies' compliance, the shear modulus, Kalker's table at its Poisson's
/// ratio) is worked out once in [`ContactModel::new`], not at every evaluation; the results are the same bits.
#[derive(Debug, Clone, PartialEq)]
pub struct ContactModel<G: ContactGeometry> {
    /// Geometry.
    pub geometry: G,
    /// Normal law.
    pub hertz: HertzLaw,
    /// Friction.
    pub friction: Friction,
    material: Elastic,
    compliance: Compliance,
    shear: f64,
    kalker: KalkerTable,
}

/// The result for one wheel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelForces {
    /// Normal contact state.
    pub normal: NormalContact,
    /// Creepages used.
    pub creepages: Creepages,
    /// Saturated creep forces in the contact plane (Tx, Ty [N]) and spin moment Mz [N·m].
    pub creep: (f64, f64, f64),
    /// Force on the wheel in the track frame [N].
    pub force: [f64; 3],
    /// The contact angle's (sin δ, cos δ) [1].
    pub angle: (f64, f64),
}

impl<G: ContactGeometry> ContactModel<G> {
    /// The contact of wheels and rails of steel `material` (wheel and rail alike) with this geometry, normal law and
    /// friction; the material is validated (Young's modulus > 0, Poisson's ratio in [0, 0.5)).
    pub fn new(geometry: G, hertz: HertzLaw, material: Elastic, friction: Friction) -> Result<Self, WheelRailError> {
        Ok(Self {
            geometry,
            hertz,
            friction,
            compliance: Compliance::of(&material, &material)?,
            shear: shear_modulus(material.young, material.poisson),
            kalker: KalkerTable::new(material.poisson)?,
            material,
        })
    }

    /// Wheel and rail material.
    pub fn material(&self) -> Elastic {
        self.material
    }

    /// Evaluate wheel `side` at wheelset lateral displacement `y` [m] relative to the rail, elastic compression
    /// `compression` [m] and its rate [m/s], with wheelset `motion` and the rail's (lateral, vertical) velocity.
    #[inline]
    pub fn evaluate(
        &self,
        side: Side,
        y: f64,
        compression: f64,
        compression_rate: f64,
        motion: &WheelsetMotion,
        rail_velocity: (f64, f64),
    ) -> Result<WheelForces, WheelRailError> {
        let g = self.geometry.wheel(side, y);
        self.evaluate_at(side, &g, compression, compression_rate, motion, rail_velocity)
    }

    /// [`Self::evaluate`] with the wheel's geometry `g` already looked up (`self.geometry.wheel(side, y)`), for a
    /// caller that needs it too.
    #[inline]
    pub fn evaluate_at(
        &self,
        side: Side,
        g: &WheelGeometry,
        compression: f64,
        compression_rate: f64,
        motion: &WheelsetMotion,
        rail_velocity: (f64, f64),
    ) -> Result<WheelForces, WheelRailError> {
        let s = side.sign();
        let angle = g.point.contact_angle.sin_cos();
        let (sin_d, cos_d) = angle;
        let normal = self.hertz.evaluate(compression, compression_rate);
        let xi = creepages_at(motion, &g.point, rail_velocity, angle)?;
        let n = normal.force();
        let creep = if n > 0.0 {
            let radii = Radii {
                wheel_rolling: g.point.rolling_radius,
                wheel_profile: g.wheel_profile_radius,
                rail_profile: g.rail_profile_radius,
            };
            let e = self.compliance.ellipse(n, &radii)?;
            let c = self.kalker.coefficients(e.rolling, e.lateral)?;
            let f = CreepCoefficients::new(e.rolling, e.lateral, self.shear, &c);
            self.friction.saturate(f.forces(xi.longitudinal, xi.lateral, xi.spin), n)
        } else {
            (0.0, 0.0, 0.0)
        };
        let (tx, ty, _) = creep;
        let force = [tx, -s * sin_d * n + cos_d * ty + g.flange_force, cos_d * n + s * sin_d * ty];
        Ok(WheelForces { normal, creepages: xi, creep, force, angle })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::LinearGeometry;
    use crate::hertz::Tread;

    pub(crate) fn model() -> ContactModel<LinearGeometry> {
        ContactModel::new(
            LinearGeometry::crh3(0.15, 0.025, 0.008, 1.5e7).unwrap(),
            HertzLaw::new(Tread::Worn, 0.46).unwrap(),
            Elastic::STEEL,
            Friction::new(0.3).unwrap(),
        )
        .unwrap()
    }

    #[test]
    fn static_load_on_a_free_rolling_wheel_is_vertical_with_no_creep_force() {
        // On a tread with zero contact angle there is no spin either.
        let mut m = model();
        m.geometry.contact_angle = 0.0;
        let delta = m.hertz.compression_at(78_480.0);
        let motion = WheelsetMotion { speed: 83.33, spin: 83.33 / 0.46, ..Default::default() };
        let r = m.evaluate(Side::Left, 0.0, delta, 0.0, &motion, (0.0, 0.0)).unwrap();
        assert!((r.normal.force() - 78_480.0).abs() < 1e-6);
        assert!((r.force[2] - 78_480.0).abs() < 1e-6 && r.force[1].abs() < 1e-9);
        assert_eq!(r.creep, (0.0, 0.0, 0.0));
    }

    #[test]
    fn a_yawed_wheelset_feels_a_lateral_creep_force_bounded_by_friction() {
        let m = model();
        let delta = m.hertz.compression_at(78_480.0);
        let motion = WheelsetMotion { speed: 83.33, spin: 83.33 / 0.46, yaw: 0.01, ..Default::default() };
        let r = m.evaluate(Side::Right, 0.0, delta, 0.0, &motion, (0.0, 0.0)).unwrap();
        assert!(r.creep.1 > 0.0, "ξy = −ψ < 0 gives Ty > 0");
        assert!(r.creep.0.hypot(r.creep.1) <= 0.3 * 78_480.0 * (1.0 + 1e-12));
        let off = m.evaluate(Side::Right, 0.0, -1e-5, 0.0, &motion, (0.0, 0.0)).unwrap();
        assert_eq!(off.force, [0.0, 0.0, 0.0]);
    }

    /// With S1002/UIC60 tables: the centred wheelset under its static load is pushed inwards on each wheel by the
    /// 1:40 contact angle, and the two lateral components cancel.
    #[test]
    fn real_profile_contacts_balance_for_the_centred_wheelset() {
        let rows =
            crate::contact_table::contact_table(&crate::contact_table::tests::benchmark_pair(), 0.005, 0.0005).unwrap();
        let m = ContactModel::new(
            crate::geometry::TabulatedGeometry::new(rows).unwrap(),
            HertzLaw::new(Tread::Worn, 0.46).unwrap(),
            Elastic::STEEL,
            Friction::new(0.3).unwrap(),
        )
        .unwrap();
        let delta = m.hertz.compression_at(78_480.0);
        let motion = WheelsetMotion { speed: 83.33, spin: 83.33 / 0.4599, ..Default::default() };
        let l = m.evaluate(Side::Left, 0.0, delta, 0.0, &motion, (0.0, 0.0)).unwrap();
        let r = m.evaluate(Side::Right, 0.0, delta, 0.0, &motion, (0.0, 0.0)).unwrap();
        assert!(l.force[1] < 0.0 && r.force[1] > 0.0, "inwards: {} {}", l.force[1], r.force[1]);
        assert!((l.force[1] + r.force[1]).abs() < 1e-6 * l.force[2]);
        assert!((l.force[2] - r.force[2]).abs() < 1e-6 * l.force[2]);
    }
}
