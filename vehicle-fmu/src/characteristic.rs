//! Force laws of one connector direction: a spring law F_s(d) and a damper law F_d(v), so that bump stops, saturating
//! yaw dampers or any measured curve are data, not code.
//!
//! Sign convention: d is the elongation of the connector along the axis (upper body point minus lower body point, track
//! frame), v its rate; the laws return the force that resists them, F = F_s(d) + F_d(v), applied as −F to the upper body
//! and +F to the lower one.

/// A spring characteristic.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum SpringLaw {
    /// No spring.
    None,
    /// F = k·d.
    Linear {
        /// Stiffness [N/m] (or [N·m/rad] for rotational connectors).
        k: f64,
    },
    /// Bump stop: no force within ±clearance, F = k·(|d| − clearance)·sign(d) beyond.
    DeadBand {
        /// Free clearance [m].
        clearance: f64,
        /// Stiffness beyond the clearance [N/m].
        k: f64,
    },
    /// Piecewise-linear, odd-symmetric: F(d) through the points (0, 0), (d_i, F_i) with d_i increasing and positive,
    /// continued with the last segment's slope.
    Table(Vec<(f64, f64)>),
}

/// A damper characteristic.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum DamperLaw {
    /// No damper.
    None,
    /// F = c·v.
    Linear {
        /// Damping [N·s/m].
        c: f64,
    },
    /// Piecewise-linear, odd-symmetric force–velocity curve through (0, 0) and (v_i, F_i), constant beyond the last
    /// point (a blow-off valve).
    Table(Vec<(f64, f64)>),
}

/// Odd-symmetric interpolation through (0,0) and `points`; beyond the last point either the last slope continues
/// (`extrapolate`) or the last value holds.
fn odd_table(points: &[(f64, f64)], x: f64, extrapolate: bool) -> f64 {
    let a = x.abs();
    let mut prev = (0.0, 0.0);
    for &(xi, fi) in points {
        if a <= xi {
            let f = prev.1 + (fi - prev.1) * (a - prev.0) / (xi - prev.0);
            return f.copysign(x);
        }
        prev = (xi, fi);
    }
    let f = match (extrapolate, points.len()) {
        (_, 0) => 0.0,
        (true, 1) => prev.1 / prev.0 * a,
        (true, n) => {
            let (x0, f0) = points[n - 2];
            prev.1 + (prev.1 - f0) / (prev.0 - x0) * (a - prev.0)
        }
        (false, _) => prev.1,
    };
    f.copysign(x)
}

impl SpringLaw {
    /// Spring force at elongation `d`.
    #[inline]
    pub fn force(&self, d: f64) -> f64 {
        match self {
            SpringLaw::None => 0.0,
            SpringLaw::Linear { k } => k * d,
            SpringLaw::DeadBand { clearance, k } => {
                let excess = d.abs() - clearance;
                if excess > 0.0 { (k * excess).copysign(d) } else { 0.0 }
            }
            SpringLaw::Table(points) => odd_table(points, d, true),
        }
    }

    /// Largest tangent stiffness over all elongations (for the stable step).
    pub fn max_stiffness(&self) -> f64 {
        match self {
            SpringLaw::None => 0.0,
            SpringLaw::Linear { k } | SpringLaw::DeadBand { k, .. } => *k,
            SpringLaw::Table(p) => max_slope(p),
        }
    }
}

impl DamperLaw {
    /// Damper force at velocity `v`.
    #[inline]
    pub fn force(&self, v: f64) -> f64 {
        match self {
            DamperLaw::None => 0.0,
            DamperLaw::Linear { c } => c * v,
            DamperLaw::Table(points) => odd_table(points, v, false),
        }
    }

    /// Largest tangent damping over all velocities (for the stable step).
    pub fn max_damping(&self) -> f64 {
        match self {
            DamperLaw::None => 0.0,
            DamperLaw::Linear { c } => *c,
            DamperLaw::Table(p) => max_slope(p),
        }
    }
}

fn max_slope(points: &[(f64, f64)]) -> f64 {
    let mut prev = (0.0, 0.0);
    let mut best: f64 = 0.0;
    for &(x, f) in points {
        best = best.max(((f - prev.1) / (x - prev.0)).abs());
        prev = (x, f);
    }
    best
}

/// The generic EMU yaw-damper curve of railway-data.md §2 [M/L]: 13.2 kN at 0.01 m/s, 20.5 kN at 0.03 m/s, 25.75 kN at
/// 0.2 m/s and above.
pub fn generic_yaw_damper_curve() -> DamperLaw {
    DamperLaw::Table(vec![(0.01, 13.2e3), (0.03, 20.5e3), (0.2, 25.75e3)])
}

/// Check that a table's abscissae are positive and increasing.
pub fn check_table(points: &[(f64, f64)]) -> Result<(), String> {
    let mut prev = 0.0;
    for &(x, f) in points {
        if !(x.is_finite() && f.is_finite() && x > prev) {
            return Err(format!("table abscissae must be finite, positive and increasing; got {x} after {prev}"));
        }
        prev = x;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dead_band_is_free_inside_and_linear_outside() {
        let s = SpringLaw::DeadBand { clearance: 0.04, k: 5e6 };
        assert_eq!(s.force(0.03), 0.0);
        assert!((s.force(0.05) - 5e4).abs() < 1e-6);
        assert!((s.force(-0.05) + 5e4).abs() < 1e-6);
    }

    #[test]
    fn yaw_damper_curve_passes_its_points_and_saturates() {
        let d = generic_yaw_damper_curve();
        assert!((d.force(0.01) - 13.2e3).abs() < 1e-9);
        assert!((d.force(-0.03) + 20.5e3).abs() < 1e-9);
        assert_eq!(d.force(0.5), 25.75e3);
        assert!((d.force(0.005) - 6.6e3).abs() < 1e-9);
        assert!((d.max_damping() - 1.32e6).abs() < 1e-6);
    }

    #[test]
    fn spring_table_extrapolates_with_the_last_slope() {
        let s = SpringLaw::Table(vec![(0.01, 1e4), (0.02, 3e4)]);
        assert!((s.force(0.03) - 5e4).abs() < 1e-9);
        assert!((s.force(-0.005) + 5e3).abs() < 1e-9);
        assert!(check_table(&[(0.02, 1.0), (0.01, 2.0)]).is_err());
    }
}
