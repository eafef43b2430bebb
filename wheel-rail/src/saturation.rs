//! Shen–Hedrick–Elkins saturation of the linear creep forces (Shen, Hedrick & Elkins, VSD 12, 1983;
//! railway-data.md §4 [H]): with F = √(Tx² + Ty²) and the friction limit μN,
//! F′ = μN·[(F/μN) − (F/μN)²/3 + (F/μN)³/27] for F ≤ 3μN, F′ = μN beyond; Tx, Ty and Mz are scaled by F′/F.
//! The curve is monotone and reaches μN with zero slope at F = 3μN, so |F′| ≤ μN always.

use crate::error::{WheelRailError, non_negative};

/// Coulomb friction between wheel and rail.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Friction {
    mu: f64,
}

impl Friction {
    /// Friction coefficient μ [1] (dry rail 0.3–0.35, railway-data.md §4).
    pub fn new(mu: f64) -> Result<Self, WheelRailError> {
        Ok(Self { mu: non_negative("friction coefficient μ", mu)? })
    }

    /// μ [1].
    pub fn coefficient(&self) -> f64 {
        self.mu
    }

    /// Saturate the linear creep forces (Tx [N], Ty [N], Mz [N·m]) at normal force `normal` [N].
    #[inline]
    pub fn saturate(&self, (tx, ty, mz): (f64, f64, f64), normal: f64) -> (f64, f64, f64) {
        let limit = self.mu * normal.max(0.0);
        let f = tx.hypot(ty);
        if f == 0.0 || limit == 0.0 {
            return if limit == 0.0 { (0.0, 0.0, 0.0) } else { (tx, ty, mz) };
        }
        let x = f / limit;
        let saturated = if x <= 3.0 { limit * (x - x * x / 3.0 + x * x * x / 27.0) } else { limit };
        let scale = saturated / f;
        (tx * scale, ty * scale, mz * scale)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_forces_pass_and_large_ones_reach_mu_n() {
        let f = Friction::new(0.3).unwrap();
        let (tx, ty, _) = f.saturate((10.0, 0.0, 0.0), 1e5);
        // F/μN = 3.3e-4: the curve bends by (F/μN)/3 = 1.1e-4 relative.
        assert!((tx / 10.0 - 1.0).abs() < 2e-4 && ty == 0.0);
        let (tx, ty, _) = f.saturate((3e5, 4e5, 1.0), 1e5);
        assert!((tx.hypot(ty) - 3e4).abs() < 1e-9);
        assert!(Friction::new(-0.1).unwrap_err().to_string().contains("μ = -0.1"));
    }

    proptest::proptest! {
        /// |creep force| ≤ μN after saturation, for any linear force and load.
        #[test]
        fn saturated_force_never_exceeds_mu_n(tx in -1e7f64..1e7, ty in -1e7f64..1e7, n in 0.0f64..3e5, mu in 0.0f64..0.6) {
            let (sx, sy, _) = Friction::new(mu).unwrap().saturate((tx, ty, 0.0), n);
            proptest::prop_assert!(sx.hypot(sy) <= mu * n * (1.0 + 1e-12) + 1e-9);
        }
    }
}
