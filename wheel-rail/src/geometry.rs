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
    /// The contact point.
    pub point: ContactPoint,
    /// Lateral flange force on the wheelset [N] (+y), zero before the clearance closes (linearised geometry only; real
    /// profiles put the flange force into the normal force at the flange's contact angle).
    pub flange_force: f64,
    /// Wheel transverse profile radius at the contact [m] (None: straight), negative when concave.
    pub wheel_profile_radius: Option<f64>,
    /// Rail transverse profile radius at the contact [m].
    pub rail_profile_radius: f64,
}

/// A source of contact geometry: the linearised model or tables from real profiles.
pub trait ContactGeometry {
    /// The geometry of wheel `side` at wheelset lateral displacement `y` [m] relative to the track.
    fn wheel(&self, side: Side, y: f64) -> WheelGeometry;
}

impl LinearGeometry {
    /// The CRH3 wheelset's geometry (r0 = 0.46 m, b0 = 0.7465 m, wheel-profile radius 0.50 m, rail crown 0.30 m; see
    /// the module documentation) with the given conicity [1], tread contact angle [rad], flange clearance [m] and
    /// flange stiffness [N/m], validated.
    pub fn crh3(
        conicity: f64,
        contact_angle: f64,
        flange_clearance: f64,
        flange_stiffness: f64,
    ) -> Result<Self, WheelRailError> {
        LinearGeometry {
            rolling_radius: 0.46,
            half_base: 0.7465,
            conicity,
            contact_angle,
            flange_clearance,
            flange_stiffness,
            wheel_profile_radius: Some(0.5),
            rail_crown_radius: 0.3,
        }
        .validated()
    }

    /// Check every field.
    pub fn validated(self) -> Result<Self, WheelRailError> {
        positive("rolling radius r0 [m]", self.rolling_radius)?;
        positive("half base b0 [m]", self.half_base)?;
        non_negative("equivalent conicity λ", self.conicity)?;
        if !(self.contact_angle.is_finite() && self.contact_angle.abs() < std::f64::consts::FRAC_PI_2) {
            return Err(WheelRailError::InvalidParameter {
                name: "contact angle δ0 [rad]",
                value: self.contact_angle,
                range: "|δ0| < π/2",
            });
        }
        non_negative("flange clearance [m]", self.flange_clearance)?;
        non_negative("flange stiffness [N/m]", self.flange_stiffness)?;
        positive("rail crown radius [m]", self.rail_crown_radius)?;
        if let Some(r) = self.wheel_profile_radius {
            positive("wheel profile radius [m]", r)?;
        }
        Ok(self)
    }
}

impl ContactGeometry for LinearGeometry {
    #[inline]
    fn wheel(&self, side: Side, y: f64) -> WheelGeometry {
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
            wheel_profile_radius: self.wheel_profile_radius,
            rail_profile_radius: self.rail_crown_radius,
        }
    }
}

/// Contact geometry from real profiles: a [`crate::contact_table`] interpolated linearly in the lateral displacement.
/// Curvatures are bounded for the Hertz ellipse: the wheel's concave curvature is limited to 90% of the rail's convex
/// one (a conformal contact beyond that is outside Hertz theory), and radii above 1 km count as straight.
#[derive(Debug, Clone, PartialEq)]
pub struct TabulatedGeometry {
    rows: Vec<crate::contact_table::ContactRow>,
    step: f64,
}

impl TabulatedGeometry {
    /// From a contact table with uniform steps (as [`crate::contact_table::contact_table`] makes).
    pub fn new(rows: Vec<crate::contact_table::ContactRow>) -> Result<Self, WheelRailError> {
        if rows.len() < 2 {
            return Err(WheelRailError::InvalidParameter {
                name: "contact table rows",
                value: rows.len() as f64,
                range: "≥ 2",
            });
        }
        let step = rows[1].lateral - rows[0].lateral;
        positive("contact table step [m]", step)?;
        Ok(Self { rows, step })
    }

    /// The row pair around `y` and the weight of the upper one (clamped to the table).
    #[inline]
    fn locate(&self, y: f64) -> (usize, f64) {
        let t = ((y - self.rows[0].lateral) / self.step).clamp(0.0, (self.rows.len() - 1) as f64);
        let i = (t.floor() as usize).min(self.rows.len() - 2);
        (i, t - i as f64)
    }

    /// Wheelset roll angle [rad] and centre height [m] with both wheels on rigid rails, at `y` [m].
    pub fn rest(&self, y: f64) -> (f64, f64) {
        let (i, w) = self.locate(y);
        let (a, b) = (&self.rows[i], &self.rows[i + 1]);
        (a.roll + w * (b.roll - a.roll), a.centre_height + w * (b.centre_height - a.centre_height))
    }
}

impl ContactGeometry for TabulatedGeometry {
    #[inline]
    fn wheel(&self, side: Side, y: f64) -> WheelGeometry {
        let (i, w) = self.locate(y);
        let pick = |r: &crate::contact_table::ContactRow| match side {
            Side::Left => r.left,
            Side::Right => r.right,
        };
        let (a, b) = (pick(&self.rows[i]), pick(&self.rows[i + 1]));
        let lerp = |x: f64, z: f64| x + w * (z - x);
        let (ya, yb) = (self.rows[i].lateral, self.rows[i + 1].lateral);
        let rail_k = lerp(a.rail_curvature, b.rail_curvature).max(1e-3);
        let wheel_k = lerp(a.wheel_curvature, b.wheel_curvature).max(-0.9 * rail_k);
        WheelGeometry {
            point: ContactPoint {
                side,
                lateral_offset: lerp(a.track_position - ya, b.track_position - yb),
                rolling_radius: lerp(a.rolling_radius, b.rolling_radius),
                contact_angle: lerp(a.contact_angle, b.contact_angle),
            },
            flange_force: 0.0,
            wheel_profile_radius: if wheel_k.abs() < 1e-3 { None } else { Some(1.0 / wheel_k) },
            rail_profile_radius: 1.0 / rail_k,
        }
    }
}

/// Either geometry, chosen at run time (a parameter of an FMU).
#[derive(Debug, Clone, PartialEq)]
pub enum EitherGeometry {
    /// The linearised geometry.
    Linear(LinearGeometry),
    /// Real profiles' contact table.
    Tabulated(TabulatedGeometry),
}

impl ContactGeometry for EitherGeometry {
    #[inline]
    fn wheel(&self, side: Side, y: f64) -> WheelGeometry {
        match self {
            EitherGeometry::Linear(g) => g.wheel(side, y),
            EitherGeometry::Tabulated(g) => g.wheel(side, y),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn geometry() -> LinearGeometry {
        LinearGeometry::crh3(0.15, 0.025, 0.008, 1.5e7).unwrap()
    }

    #[test]
    fn rolling_radius_difference_is_twice_conicity_times_displacement() {
        let g = geometry();
        let y = 0.004;
        let dr = g.wheel(Side::Left, y).point.rolling_radius - g.wheel(Side::Right, y).point.rolling_radius;
        assert!((dr - 2.0 * 0.15 * y).abs() < 1e-15);
    }

    #[test]
    fn tabulated_geometry_reproduces_its_rows_and_interpolates() {
        let rows =
            crate::contact_table::contact_table(&crate::contact_table::tests::benchmark_pair(), 0.004, 0.001).unwrap();
        let t = TabulatedGeometry::new(rows.clone()).unwrap();
        let at = t.wheel(Side::Left, 0.002);
        assert!((at.point.rolling_radius - rows[6].left.rolling_radius).abs() < 1e-15);
        let mid = t.wheel(Side::Right, 0.0025).point.rolling_radius;
        let expected = 0.5 * (rows[6].right.rolling_radius + rows[7].right.rolling_radius);
        assert!((mid - expected).abs() < 1e-12);
        assert!(
            t.wheel(Side::Left, 0.0).point.lateral_offset > 0.7
                && t.wheel(Side::Right, 0.0).point.lateral_offset < -0.7
        );
        assert!(TabulatedGeometry::new(rows[..1].to_vec()).is_err());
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
