//! Hertz normal contact (paper Eq. 3) and the Hertz contact ellipse.
//!
//! Normal force from the elastic compression δ: p = (δ/G)^{3/2} for δ > 0, and no force (loss of contact, a state of
//! its own) for δ ≤ 0; no tension ever. Optional contact damping adds c·δ̇ while in contact, clamped so that the total
//! stays compressive. The contact constant G [m/N^{2/3}] of a wheel of radius R (railway-data.md §4 [H]):
//! worn/LM tread G = 3.86·R^{−0.115}·10⁻⁸ (paper Eq. 4), conical tread G = 4.57·R^{−0.149}·10⁻⁸. Inverse and
//! tangent: δ = G·p^{2/3}, k = dp/dδ = (3/2)·p/δ.
//!
//! Ellipse (Johnson, Contact Mechanics, §4.2; railway-data.md §4): with the relative curvatures A = ½/R_w,roll (the rail
//! is straight along the track) and B = ½(1/R_w,profile + 1/R_r) (a concave radius is negative), cos θ = |B − A|/(A + B),
//! the semi-axes are m·c and n·c with c = [3πN(k_w + k_r)/(4(A + B))]^{1/3}, k = (1 − ν²)/(πE), m and n from θ by the
//! tabulated Hertz coefficients; the larger semi-axis lies in the direction of the smaller curvature. Peak pressure
//! p0 = 3N/(2πab).

use crate::error::{WheelRailError, positive};

/// Which published contact-constant formula to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Tread {
    /// Worn (LM) tread: G = 3.86·R^{−0.115}·10⁻⁸ (the paper's Eq. 4).
    Worn,
    /// Conical tread: G = 4.57·R^{−0.149}·10⁻⁸.
    Conical,
}

/// The state of one wheel–rail normal contact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum NormalContact {
    /// Wheel and rail apart (δ ≤ 0): no force.
    Separated,
    /// In contact with this compressive force [N] (> 0) and compression [m].
    Loaded {
        /// Normal force [N].
        force: f64,
        /// Elastic compression δ [m].
        compression: f64,
    },
}

impl NormalContact {
    /// The normal force [N] (0 when separated).
    pub fn force(&self) -> f64 {
        match self {
            NormalContact::Separated => 0.0,
            NormalContact::Loaded { force, .. } => *force,
        }
    }
}

/// The Hertz normal contact law of one wheel.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct HertzLaw {
    constant: f64,
    damping: f64,
}

impl HertzLaw {
    /// The law of a wheel of rolling radius `wheel_radius` [m] with the given tread formula.
    pub fn new(tread: Tread, wheel_radius: f64) -> Result<Self, WheelRailError> {
        let r = positive("wheel radius [m]", wheel_radius)?;
        let g = match tread {
            Tread::Worn => 3.86e-8 * r.powf(-0.115),
            Tread::Conical => 4.57e-8 * r.powf(-0.149),
        };
        Self::with_constant(g)
    }

    /// The law with contact constant `g` [m/N^{2/3}].
    pub fn with_constant(g: f64) -> Result<Self, WheelRailError> {
        Ok(Self { constant: positive("Hertz contact constant G [m/N^(2/3)]", g)?, damping: 0.0 })
    }

    /// Add contact damping `c` [N·s/m] (default 0).
    pub fn with_damping(mut self, c: f64) -> Result<Self, WheelRailError> {
        self.damping = crate::error::non_negative("contact damping [N·s/m]", c)?;
        Ok(self)
    }

    /// Contact constant G [m/N^{2/3}].
    pub fn constant(&self) -> f64 {
        self.constant
    }

    /// The contact state for compression `delta` [m] and its rate [m/s].
    #[inline]
    pub fn evaluate(&self, delta: f64, rate: f64) -> NormalContact {
        if delta.is_nan() || delta <= 0.0 {
            return NormalContact::Separated;
        }
        let x = delta / self.constant;
        let elastic = x * x.sqrt();
        let force = (elastic + self.damping * rate).max(0.0);
        if force > 0.0 { NormalContact::Loaded { force, compression: delta } } else { NormalContact::Separated }
    }

    /// Compression δ = G·p^{2/3} [m] under a static force `p` [N].
    pub fn compression_at(&self, p: f64) -> f64 {
        self.constant * p.max(0.0).powf(2.0 / 3.0)
    }

    /// Tangent stiffness dp/dδ = (3/2)·p/δ [N/m] at static force `p` [N].
    pub fn stiffness_at(&self, p: f64) -> f64 {
        if p <= 0.0 { 0.0 } else { 1.5 * p / self.compression_at(p) }
    }
}

/// Elastic constants of a body.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Elastic {
    /// Young's modulus [Pa] (wheel and rail steel: 2.06e11 in railway-data.md §4; the paper's rail: 2.05e11).
    pub young: f64,
    /// Poisson's ratio [1] (0.3).
    pub poisson: f64,
}

impl Elastic {
    /// Wheel and rail steel of railway-data.md §4's worked example: E = 2.06e11 Pa, ν = 0.3.
    pub const STEEL: Elastic = Elastic { young: 2.06e11, poisson: 0.3 };

    fn compliance(&self) -> Result<f64, WheelRailError> {
        positive("Young's modulus [Pa]", self.young)?;
        if !(self.poisson >= 0.0 && self.poisson < 0.5) {
            return Err(WheelRailError::InvalidParameter {
                name: "Poisson's ratio",
                value: self.poisson,
                range: "in [0, 0.5)",
            });
        }
        Ok((1.0 - self.poisson * self.poisson) / (std::f64::consts::PI * self.young))
    }
}

/// Principal radii at the contact point [m]; `None` is a flat (infinite-radius) direction, a negative radius concave.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Radii {
    /// Wheel rolling radius.
    pub wheel_rolling: f64,
    /// Wheel transverse profile radius (None for a conical tread).
    pub wheel_profile: Option<f64>,
    /// Rail transverse profile radius (crown radius, positive).
    pub rail_profile: f64,
}

/// The Hertz contact ellipse.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ellipse {
    /// Semi-axis along the rolling direction [m] (Kalker's a).
    pub rolling: f64,
    /// Semi-axis across the rail [m] (Kalker's b).
    pub lateral: f64,
    /// Auxiliary angle θ [deg].
    pub theta: f64,
    /// Peak pressure p0 [Pa].
    pub peak_pressure: f64,
}

/// Hertz coefficients m(θ), n(θ) (railway-data.md §4 [H]).
const HERTZ_TABLE: [(f64, f64, f64); 11] = [
    (1.0, 36.89, 0.131),
    (10.0, 6.612, 0.319),
    (20.0, 3.80, 0.412),
    (30.4, 2.70, 0.496),
    (40.0, 2.13, 0.567),
    (45.57, 1.91, 0.608),
    (50.0, 1.754, 0.641),
    (60.0, 1.49, 0.717),
    (70.0, 1.284, 0.802),
    (80.0, 1.128, 0.893),
    (90.0, 1.0, 1.0),
];

/// m and n at θ [deg] by linear interpolation in the table.
pub fn hertz_coefficients(theta: f64) -> Result<(f64, f64), WheelRailError> {
    if !(theta >= HERTZ_TABLE[0].0 && theta <= 90.0) {
        return Err(WheelRailError::InvalidParameter {
            name: "Hertz angle θ [deg]",
            value: theta,
            range: "within the table, 1° to 90° (the ellipse would be more elongated than 1:280)",
        });
    }
    let i = HERTZ_TABLE.iter().position(|r| r.0 >= theta).unwrap_or(HERTZ_TABLE.len() - 1).max(1);
    let (t0, m0, n0) = HERTZ_TABLE[i - 1];
    let (t1, m1, n1) = HERTZ_TABLE[i];
    let s = (theta - t0) / (t1 - t0);
    Ok((m0 + s * (m1 - m0), n0 + s * (n1 - n0)))
}

/// The contact ellipse under normal force `force` [N].
pub fn ellipse(force: f64, radii: &Radii, wheel: &Elastic, rail: &Elastic) -> Result<Ellipse, WheelRailError> {
    let compliance = Compliance::of(wheel, rail)?;
    compliance.ellipse(force, radii)
}

/// The two bodies' summed elastic compliance k_w + k_r, k = (1 − ν²)/(πE) [1/Pa], validated once for a contact
/// evaluated at every fine step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Compliance(f64);

impl Compliance {
    /// The compliance of a wheel and a rail.
    pub fn of(wheel: &Elastic, rail: &Elastic) -> Result<Self, WheelRailError> {
        Ok(Self(wheel.compliance()? + rail.compliance()?))
    }

    /// The contact ellipse of these bodies under normal force `force` [N] (the bits of [`ellipse`]).
    pub fn ellipse(&self, force: f64, radii: &Radii) -> Result<Ellipse, WheelRailError> {
        positive("normal force [N]", force)?;
        let rw = positive("wheel rolling radius [m]", radii.wheel_rolling)?;
        let rr = positive("rail profile radius [m]", radii.rail_profile)?;
        let wp = match radii.wheel_profile {
            None => 0.0,
            Some(r) if r.is_finite() && r != 0.0 => 1.0 / r,
            Some(r) => {
                return Err(WheelRailError::InvalidParameter {
                    name: "wheel profile radius [m]",
                    value: r,
                    range: "finite and ≠ 0",
                });
            }
        };
        let a_curv = 0.5 / rw;
        let b_curv = 0.5 * (wp + 1.0 / rr);
        if b_curv <= 0.0 {
            return Err(WheelRailError::InvalidParameter {
                name: "transverse relative curvature [1/m]",
                value: b_curv,
                range: "> 0 (a concave wheel profile must be less curved than the rail crown)",
            });
        }
        let theta = ((b_curv - a_curv).abs() / (a_curv + b_curv)).acos().to_degrees();
        let (m, n) = hertz_coefficients(theta)?;
        let c = (3.0 * std::f64::consts::PI * force * self.0 / (4.0 * (a_curv + b_curv))).cbrt();
        // The larger semi-axis lies along the smaller relative curvature.
        let (rolling, lateral) = if a_curv <= b_curv { (m * c, n * c) } else { (n * c, m * c) };
        Ok(Ellipse {
            rolling,
            lateral,
            theta,
            peak_pressure: 3.0 * force / (2.0 * std::f64::consts::PI * rolling * lateral),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// railway-data.md §4: R = 0.46 m, worn G = 4.221e-8, conical 5.131e-8; static compression at 78.48 kN 0.0774 mm
    /// (worn) / 0.0940 mm (conical); linearised stiffness 1.52e9 N/m (worn). Tolerance 1%.
    #[test]
    fn static_compression_and_stiffness_of_the_data_sheet() {
        let worn = HertzLaw::new(Tread::Worn, 0.46).unwrap();
        let conical = HertzLaw::new(Tread::Conical, 0.46).unwrap();
        assert!((worn.constant() / 4.221e-8 - 1.0).abs() < 1e-3);
        assert!((conical.constant() / 5.131e-8 - 1.0).abs() < 1e-3);
        assert!((worn.compression_at(78_480.0) / 0.0774e-3 - 1.0).abs() < 0.01);
        assert!((conical.compression_at(78_480.0) / 0.0940e-3 - 1.0).abs() < 0.01);
        assert!((worn.stiffness_at(78_480.0) / 1.52e9 - 1.0).abs() < 0.01);
        let back = worn.evaluate(worn.compression_at(78_480.0), 0.0).force();
        assert!((back - 78_480.0).abs() < 1e-6);
    }

    /// railway-data.md §4 worked example: N = 78.48 kN, conical wheel R = 0.46 m, rail crown 0.30 m, E = 2.06e11 Pa,
    /// ν = 0.3 → θ = 77.8°, a = 6.66 mm (rolling), b = 5.01 mm, p0 ≈ 1.13 GPa. Tolerance 1%.
    #[test]
    fn the_worked_example_ellipse() {
        let radii = Radii { wheel_rolling: 0.46, wheel_profile: None, rail_profile: 0.30 };
        let e = ellipse(78_480.0, &radii, &Elastic::STEEL, &Elastic::STEEL).unwrap();
        assert!((e.theta / 77.8 - 1.0).abs() < 0.01, "θ = {}", e.theta);
        assert!((e.rolling / 6.66e-3 - 1.0).abs() < 0.01, "a = {}", e.rolling);
        assert!((e.lateral / 5.01e-3 - 1.0).abs() < 0.01, "b = {}", e.lateral);
        assert!((e.peak_pressure / 1.13e9 - 1.0).abs() < 0.01, "p0 = {}", e.peak_pressure);
    }

    #[test]
    fn bad_inputs_name_the_value() {
        assert!(HertzLaw::new(Tread::Worn, -0.46).unwrap_err().to_string().contains("wheel radius"));
        assert!(HertzLaw::with_constant(-1e-8).unwrap_err().to_string().contains("-0.00000001"));
        let radii = Radii { wheel_rolling: 0.46, wheel_profile: Some(-0.2), rail_profile: 0.3 };
        assert!(ellipse(1e4, &radii, &Elastic::STEEL, &Elastic::STEEL).is_err());
    }

    proptest::proptest! {
        /// The Hertz force is zero in separation, positive in contact, and increases with compression.
        #[test]
        fn hertz_force_is_monotone_and_zero_in_separation(d1 in -1e-3f64..1e-3, d2 in -1e-3f64..1e-3) {
            let law = HertzLaw::new(Tread::Worn, 0.46).unwrap();
            let (lo, hi) = if d1 < d2 { (d1, d2) } else { (d2, d1) };
            let (flo, fhi) = (law.evaluate(lo, 0.0).force(), law.evaluate(hi, 0.0).force());
            proptest::prop_assert!(flo <= fhi);
            if lo <= 0.0 { proptest::prop_assert_eq!(law.evaluate(lo, 0.0), NormalContact::Separated); }
            if hi > 0.0 { proptest::prop_assert!(fhi > 0.0); }
        }

        /// Damping never pulls: the total force is never negative.
        #[test]
        fn damped_contact_never_pulls(d in 0.0f64..1e-4, rate in -10.0f64..10.0) {
            let law = HertzLaw::new(Tread::Worn, 0.46).unwrap().with_damping(2e5).unwrap();
            proptest::prop_assert!(law.evaluate(d, rate).force() >= 0.0);
        }
    }
}
