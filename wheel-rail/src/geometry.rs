//! Linearised wheel–rail contact geometry (option (a) of the contact geometry: for speed and for comparison with the
//! real-profile tables): with the wheelset's lateral displacement y relative to the track (+y left) and wheel side s,
//!
//! - rolling radius r_s = r0 + s·λ·y (equivalent conicity λ: the wheel moving towards its flange rolls on a larger
//!   radius);
//! - contact angle δ_s = δ0 on the tread, constant;
//! - contact point at y_c = s·b0 + y in the track, s·b0 from the wheelset centre;
//! - flange contact beyond the flange clearance: a lateral spring k_f·(s·y − clearance) pushing the wheelset back.
//!
//! Defaults: r0 = 0.46 m (Table 1), b0 = 0.7465 m (railway-data.md §2 [H]), wheel-profile and rail-crown radii for the
//! Hertz ellipse 0.50 m and 0.30 m (the worked example's crown, [M]); conicity, contact angle, clearance and flange
//! stiffness have no verified number (railway-data.md §2 [L]: compute the conicity from the profiles) and must be
//! given.

use crate::creepage::{ContactPoint, Side};
use crate::error::{WheelRailError, non_negative, positive};

/// The linearised geometry of one wheelset on its track.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct LinearGeometry {
    /// Nominal rolling radius r0 [m].
    pub rolling_radius: f64,
    /// Half distance of the rolling circles b0 [m].
    pub half_base: f64,
    /// Equivalent conicity λ [1].
    pub conicity: f64,
    /// Tread contact angle δ0 [rad].
    pub contact_angle: f64,
    /// Lateral clearance before flange contact [m].
    pub flange_clearance: f64,
    /// Lateral flange contact stiffness [N/m].
    pub flange_stiffness: f64,
    /// Wheel transverse profile radius for the ellipse [m] (None: conical).
    pub wheel_profile_radius: Option<f64>,
    /// Rail crown radius for the ellipse [m].
    pub rail_crown_radius: f64,
}

/// What the geometry says about one wheel at a lateral displacement.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelGeometry {
    /// The tread contact point.
    pub point: ContactPoint,
    /// Lateral flange force on the wheelset [N] (+y), zero before the clearance closes.
    pub flange_force: f64,
}

impl LinearGeometry {
    /// Check every field.
    pub fn validated(self) -> Result<Self, WheelRailError> {
        positive("rolling radius r0 [m]", self.rolling_radius)?;
        positive("half base b0 [m]", self.half_base)?;
        non_negative("equivalent conicity λ", self.conicity)?;
        if !(self.contact_angle.is_finite() && self.contact_angle.abs() < std::f64::consts::FRAC_PI_2) {
            return Err(WheelRailError::InvalidParameter { name: "contact angle δ0 [rad]", value: self.contact_angle, range: "|δ0| < π/2" });
        }
        non_negative("flange clearance [m]", self.flange_clearance)?;
        non_negative("flange stiffness [N/m]", self.flange_stiffness)?;
        positive("rail crown radius [m]", self.rail_crown_radius)?;
        if let Some(r) = self.wheel_profile_radius {
            positive("wheel profile radius [m]", r)?;
        }
        Ok(self)
    }

    /// The geometry of wheel `side` at wheelset lateral displacement `y` [m].
    #[inline]
    pub fn wheel(&self, side: Side, y: f64) -> WheelGeometry {
        let s = side.sign();
        let excess = s * y - self.flange_clearance;
        WheelGeometry {
            point: ContactPoint {
                side,
                lateral_offset: s * self.half_base,
                rolling_radius: self.rolling_radius + s * self.conicity * y,
                contact_angle: self.contact_angle,
            },
            flange_force: if excess > 0.0 { -s * self.flange_stiffness * excess } else { 0.0 },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn geometry() -> LinearGeometry {
        LinearGeometry {
            rolling_radius: 0.46,
            half_base: 0.7465,
            conicity: 0.15,
            contact_angle: 0.025,
            flange_clearance: 0.008,
            flange_stiffness: 1.5e7,
            wheel_profile_radius: Some(0.5),
            rail_crown_radius: 0.3,
        }
        .validated()
        .unwrap()
    }

    #[test]
    fn rolling_radius_difference_is_twice_conicity_times_displacement() {
        let g = geometry();
        let y = 0.004;
        let dr = g.wheel(Side::Left, y).point.rolling_radius - g.wheel(Side::Right, y).point.rolling_radius;
        assert!((dr - 2.0 * 0.15 * y).abs() < 1e-15);
    }

    #[test]
    fn the_flange_pushes_back_beyond_the_clearance_only() {
        let g = geometry();
        assert_eq!(g.wheel(Side::Left, 0.007).flange_force, 0.0);
        assert!((g.wheel(Side::Left, 0.009).flange_force + 1.5e4).abs() < 1e-6);
        assert!((g.wheel(Side::Right, -0.009).flange_force - 1.5e4).abs() < 1e-6);
        assert!(LinearGeometry { conicity: -0.1, ..g }.validated().unwrap_err().to_string().contains("conicity"));
    }
}
