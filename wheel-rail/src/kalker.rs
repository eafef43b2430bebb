//! Kalker's linear creep theory (paper Eq. 5, with Eq. 7 corrected).
//!
//! Creep forces from the creepages ξx, ξy and the spin ξsp [1/m]:
//! Tx = −f11·ξx,  Ty = −f22·ξy − f23·ξsp,  Mz = f23·ξy − f33·ξsp,
//! with f11 = G·ab·C11, f22 = G·ab·C22, f23 = G·(ab)^{3/2}·C23, f33 = G·(ab)²·C33, where G = E/(2(1 + ν)) is the
//! **shear** modulus and a, b the semi-axes along and across the rolling direction. The paper's Eq. 7 prints E for G,
//! (ab)^{2/3} for (ab)^{3/2}, and C23 for C33 in f33 (railway-data.md §4); the forms above are the correct ones.
//!
//! Coefficients: Kalker (1990), table E.3, at ν = 0, 0.25, 0.5 (railway-data.md §4 [H]), interpolated linearly between
//! rows in the ratio coordinate s = a/b for a ≤ b and s = 2 − b/a for a > b (continuous across every row), and in ν
//! by the quadratic through the three tabulated values of 1/C (the careful choice of railway-data.md §4). Below
//! a/b = 0.1 the a ≪ b asymptotes take over, blended so that C is continuous at 0.1 and tends to the asymptote:
//! C11 = π²/(4(1−ν)), C22 = π²/4, C23 = π√g/(3(1−ν))·(1 + ν(ln(16/g) − 5)), C33 = π²/(16(1−ν)g), g = a/b.
//! Beyond b/a = 0.1 no coefficient is known here and the ratio is rejected.

use crate::error::{WheelRailError, positive};

/// Kalker's coefficients C11, C22, C23, C33 [1].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KalkerCoefficients {
    /// Longitudinal.
    pub c11: f64,
    /// Lateral.
    pub c22: f64,
    /// Lateral–spin.
    pub c23: f64,
    /// Spin.
    pub c33: f64,
}

/// One table row: ratio coordinate s, then C11, C22, C23, C33 each at ν = 0, 0.25, 0.5.
type Row = (f64, [[f64; 3]; 4]);

/// Kalker (1990) table E.3 as printed in railway-data.md §4 (rows a/b = 0.1…1.0, then b/a = 0.9…0.1 as s = 2 − b/a).
#[allow(clippy::approx_constant)] // the printed 3.14 entries are table values, not π
const TABLE: [Row; 19] = [
    (0.1, [[2.51, 3.31, 4.85], [2.51, 2.52, 2.53], [0.334, 0.473, 0.731], [6.42, 8.28, 11.7]]),
    (0.2, [[2.59, 3.37, 4.81], [2.59, 2.63, 2.66], [0.483, 0.603, 0.809], [3.46, 4.27, 5.66]]),
    (0.3, [[2.68, 3.44, 4.80], [2.68, 2.75, 2.81], [0.607, 0.715, 0.889], [2.49, 2.96, 3.72]]),
    (0.4, [[2.78, 3.53, 4.82], [2.78, 2.88, 2.98], [0.720, 0.823, 0.977], [2.02, 2.32, 2.77]]),
    (0.5, [[2.88, 3.62, 4.83], [2.88, 3.01, 3.14], [0.827, 0.929, 1.07], [1.74, 1.93, 2.22]]),
    (0.6, [[2.98, 3.72, 4.91], [2.98, 3.14, 3.31], [0.930, 1.03, 1.18], [1.56, 1.68, 1.86]]),
    (0.7, [[3.09, 3.81, 4.97], [3.09, 3.28, 3.48], [1.03, 1.14, 1.29], [1.43, 1.50, 1.60]]),
    (0.8, [[3.19, 3.91, 5.05], [3.19, 3.41, 3.65], [1.13, 1.25, 1.40], [1.34, 1.37, 1.42]]),
    (0.9, [[3.29, 4.01, 5.12], [3.29, 3.54, 3.82], [1.23, 1.36, 1.51], [1.27, 1.27, 1.27]]),
    (1.0, [[3.40, 4.12, 5.20], [3.40, 3.67, 3.98], [1.33, 1.47, 1.63], [1.21, 1.19, 1.16]]),
    (1.1, [[3.51, 4.22, 5.30], [3.51, 3.81, 4.16], [1.44, 1.59, 1.77], [1.16, 1.11, 1.06]]),
    (1.2, [[3.65, 4.36, 5.42], [3.65, 3.99, 4.39], [1.58, 1.75, 1.94], [1.10, 1.04, 0.954]]),
    (1.3, [[3.82, 4.54, 5.58], [3.82, 4.21, 4.67], [1.76, 1.95, 2.18], [1.05, 0.965, 0.852]]),
    (1.4, [[4.06, 4.78, 5.80], [4.06, 4.50, 5.04], [2.01, 2.23, 2.50], [1.01, 0.892, 0.751]]),
    (1.5, [[4.37, 5.10, 6.11], [4.37, 4.90, 5.56], [2.35, 2.62, 2.96], [0.958, 0.819, 0.650]]),
    (1.6, [[4.84, 5.57, 6.57], [4.84, 5.48, 6.31], [2.88, 3.24, 3.70], [0.912, 0.747, 0.549]]),
    (1.7, [[5.57, 6.34, 7.34], [5.57, 6.40, 7.51], [3.79, 4.32, 5.01], [0.868, 0.674, 0.446]]),
    (1.8, [[6.96, 7.78, 8.82], [6.96, 8.14, 9.79], [5.72, 6.63, 7.89], [0.828, 0.601, 0.341]]),
    (1.9, [[10.7, 11.7, 12.9], [10.7, 12.8, 16.0], [12.2, 14.6, 18.0], [0.795, 0.526, 0.228]]),
];

/// The quadratic in 1/C through (0, 1/C0), (0.25, 1/C1), (0.5, 1/C2), evaluated at ν.
fn in_poisson(c: [f64; 3], nu: f64) -> f64 {
    let y = c.map(|x| 1.0 / x);
    let t = nu / 0.25;
    let inverse = y[0] + t * (y[1] - y[0]) + 0.5 * t * (t - 1.0) * (y[2] - 2.0 * y[1] + y[0]);
    1.0 / inverse
}

/// The a ≪ b asymptotes at g = a/b.
fn asymptotes(g: f64, nu: f64) -> [f64; 4] {
    let pi2 = std::f64::consts::PI * std::f64::consts::PI;
    [
        pi2 / (4.0 * (1.0 - nu)),
        pi2 / 4.0,
        std::f64::consts::PI * g.sqrt() / (3.0 * (1.0 - nu)) * (1.0 + nu * ((16.0 / g).ln() - 5.0)),
        pi2 / (16.0 * (1.0 - nu) * g),
    ]
}

/// Kalker's table resolved at one Poisson's ratio: every row's four coefficients interpolated in ν once (the
/// quadratic in 1/C of [`in_poisson`]), and the blend factors of the a ≪ b asymptotes at a/b = 0.1, so that a
/// contact evaluated at every fine step only interpolates in the ratio: the same bits as interpolating in ν at
/// every call (a test compares the two).
#[derive(Debug, Clone, PartialEq)]
pub struct KalkerTable {
    nu: f64,
    rows: [(f64, [f64; 4]); 19],
    blend: [f64; 4],
}

impl KalkerTable {
    /// The table at Poisson's ratio `nu` (in [0, 0.5]).
    pub fn new(nu: f64) -> Result<Self, WheelRailError> {
        if !(0.0..=0.5).contains(&nu) {
            return Err(WheelRailError::InvalidParameter { name: "Poisson's ratio", value: nu, range: "in [0, 0.5]" });
        }
        let rows = TABLE.map(|(s, r)| (s, r.map(|c| in_poisson(c, nu))));
        let (edge, far) = (interpolate(&rows, 0.1), asymptotes(0.1, nu));
        let blend = std::array::from_fn(|k| edge[k] / far[k] - 1.0);
        Ok(Self { nu, rows, blend })
    }

    /// Kalker's coefficients for semi-axes `a` (rolling direction) and `b` (lateral) [m].
    pub fn coefficients(&self, a: f64, b: f64) -> Result<KalkerCoefficients, WheelRailError> {
        positive("contact semi-axis a [m]", a)?;
        positive("contact semi-axis b [m]", b)?;
        let g = a / b;
        let s = if g <= 1.0 { g } else { 2.0 - 1.0 / g };
        if s > 1.9 + 1e-12 {
            return Err(WheelRailError::InvalidParameter {
                name: "contact ellipse ratio a/b",
                value: g,
                range: "≤ 10 (b/a ≥ 0.1, the end of Kalker's table)",
            });
        }
        let c = if s >= 0.1 {
            interpolate(&self.rows, s)
        } else {
            // Blend the asymptote into the table value at a/b = 0.1: continuous there, exact as g → 0.
            let here = asymptotes(g, self.nu);
            let w = g / 0.1;
            std::array::from_fn(|k| here[k] * (1.0 + w * self.blend[k]))
        };
        Ok(KalkerCoefficients { c11: c[0], c22: c[1], c23: c[2], c33: c[3] })
    }
}

/// The rows of a resolved table interpolated linearly at the ratio coordinate `s`.
fn interpolate(rows: &[(f64, [f64; 4]); 19], s: f64) -> [f64; 4] {
    let i = rows.iter().position(|r| r.0 >= s - 1e-12).unwrap_or(rows.len() - 1).max(1);
    let (s0, c0) = rows[i - 1];
    let (s1, c1) = rows[i];
    let w = ((s - s0) / (s1 - s0)).clamp(0.0, 1.0);
    std::array::from_fn(|k| c0[k] + w * (c1[k] - c0[k]))
}

/// Kalker's coefficients for semi-axes `a` (rolling direction) and `b` (lateral) [m] and Poisson's ratio `nu`
/// (resolves the table at `nu` for this one call: a contact evaluated repeatedly keeps a [`KalkerTable`]).
pub fn coefficients(a: f64, b: f64, nu: f64) -> Result<KalkerCoefficients, WheelRailError> {
    KalkerTable::new(nu)?.coefficients(a, b)
}

/// Kalker's creep coefficients of a contact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CreepCoefficients {
    /// f11 [N].
    pub f11: f64,
    /// f22 [N].
    pub f22: f64,
    /// f23 [N·m].
    pub f23: f64,
    /// f33 [N·m²].
    pub f33: f64,
}

impl CreepCoefficients {
    /// From semi-axes a, b [m], shear modulus `shear` [Pa] and the coefficients.
    pub fn new(a: f64, b: f64, shear: f64, c: &KalkerCoefficients) -> Self {
        let ab = a * b;
        Self {
            f11: shear * ab * c.c11,
            f22: shear * ab * c.c22,
            f23: shear * ab * ab.sqrt() * c.c23,
            f33: shear * ab * ab * c.c33,
        }
    }

    /// Linear creep forces (Tx [N], Ty [N], Mz [N·m]) for creepages ξx, ξy [1] and spin ξsp [1/m].
    #[inline]
    pub fn forces(&self, xi_x: f64, xi_y: f64, xi_spin: f64) -> (f64, f64, f64) {
        (-self.f11 * xi_x, -self.f22 * xi_y - self.f23 * xi_spin, self.f23 * xi_y - self.f33 * xi_spin)
    }
}

/// Shear modulus G = E/(2(1 + ν)) [Pa].
pub fn shear_modulus(young: f64, poisson: f64) -> f64 {
    young / (2.0 * (1.0 + poisson))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// railway-data.md §4 worked example: a = 6.66 mm, b = 5.01 mm, ν = 0.3 → C11 = 4.62, C22 = 4.18, C23 = 1.89; C33 = 1.00
    /// (the sheet quotes it at ν = 0.25); f11 = 12.2 MN, f22 = 11.0 MN, f23 = 28.7 kN·m, f33 = 88 N·m² with
    /// G = 2.06e11/2.6 Pa. Tolerance 1%.
    #[test]
    fn the_worked_example_coefficients() {
        let (a, b) = (6.66e-3, 5.01e-3);
        let c = coefficients(a, b, 0.3).unwrap();
        for (got, want, what) in [(c.c11, 4.62, "C11"), (c.c22, 4.18, "C22"), (c.c23, 1.89, "C23")] {
            assert!((got / want - 1.0).abs() < 0.01, "{what} = {got}, sheet {want}");
        }
        let c33 = coefficients(a, b, 0.25).unwrap().c33;
        assert!((c33 / 1.00 - 1.0).abs() < 0.01, "C33 = {c33}");
        let g = shear_modulus(2.06e11, 0.3);
        let f = CreepCoefficients::new(a, b, g, &KalkerCoefficients { c33, ..c });
        for (got, want, what) in
            [(f.f11, 12.2e6, "f11"), (f.f22, 11.0e6, "f22"), (f.f23, 28.7e3, "f23"), (f.f33, 88.0, "f33")]
        {
            assert!((got / want - 1.0).abs() < 0.01, "{what} = {got}, sheet {want}");
        }
    }

    #[test]
    fn table_rows_are_reproduced_exactly_at_the_tabulated_poisson_ratios() {
        let c = coefficients(0.5, 1.0, 0.25).unwrap();
        assert!((c.c11 - 3.62).abs() < 1e-12 && (c.c33 - 1.93).abs() < 1e-12);
        let c = coefficients(1.0, 0.3, 0.5).unwrap(); // b/a = 0.3
        assert!((c.c22 - 7.51).abs() < 1e-12 && (c.c23 - 5.01).abs() < 1e-12);
    }

    #[test]
    fn ratios_beyond_the_table_are_rejected_by_value() {
        let e = coefficients(1.0, 0.05, 0.3).unwrap_err().to_string();
        assert!(e.contains("a/b") && e.contains("20"), "{e}");
        assert!(coefficients(1.0, 1.0, 0.6).unwrap_err().to_string().contains("Poisson"));
        assert!(coefficients(-1.0, 1.0, 0.3).is_err());
    }

    /// The table resolved at ν gives the bits of the coefficients interpolated in ν at every call (the form before
    /// the table was resolved once), over the whole ratio range, the a ≪ b blend included.
    #[test]
    fn the_resolved_table_gives_the_bits_of_the_per_call_interpolation() {
        fn per_call(a: f64, b: f64, nu: f64) -> [f64; 4] {
            let direct = |s: f64| -> [f64; 4] {
                let i = TABLE.iter().position(|r| r.0 >= s - 1e-12).unwrap_or(TABLE.len() - 1).max(1);
                let ((s0, r0), (s1, r1)) = (TABLE[i - 1], TABLE[i]);
                let w = ((s - s0) / (s1 - s0)).clamp(0.0, 1.0);
                std::array::from_fn(|k| {
                    let (c0, c1) = (in_poisson(r0[k], nu), in_poisson(r1[k], nu));
                    c0 + w * (c1 - c0)
                })
            };
            let g = a / b;
            let s = if g <= 1.0 { g } else { 2.0 - 1.0 / g };
            if s >= 0.1 {
                return direct(s);
            }
            let (edge, far, here) = (direct(0.1), asymptotes(0.1, nu), asymptotes(g, nu));
            std::array::from_fn(|k| here[k] * (1.0 + g / 0.1 * (edge[k] / far[k] - 1.0)))
        }
        for nu in [0.0, 0.25, 0.3, 0.5] {
            let table = KalkerTable::new(nu).unwrap();
            for i in 0..=2000 {
                let b = 1e-4 + (2e-2 - 1e-4) * i as f64 / 2000.0; // a/b from 10 to 0.05
                let c = table.coefficients(1e-3, b).unwrap();
                let want = per_call(1e-3, b, nu);
                assert_eq!(
                    [c.c11, c.c22, c.c23, c.c33].map(f64::to_bits),
                    want.map(f64::to_bits),
                    "ν {nu}, a/b {}",
                    1e-3 / b
                );
            }
        }
    }

    proptest::proptest! {
        /// The interpolated coefficients are continuous in the ratio across every table row, and continuous where the
        /// asymptotes take over (a/b = 0.1).
        #[test]
        fn coefficients_are_continuous_across_rows(row in 0usize..19, nu in 0.0f64..0.5) {
            let s = TABLE[row].0;
            let eps = 1e-9;
            let ratio = |s: f64| if s <= 1.0 { s } else { 1.0 / (2.0 - s) };
            let below = coefficients(ratio(s - eps), 1.0, nu).unwrap();
            let above = coefficients(ratio((s + eps).min(1.9)), 1.0, nu).unwrap();
            for (x, y) in [(below.c11, above.c11), (below.c22, above.c22), (below.c23, above.c23), (below.c33, above.c33)] {
                proptest::prop_assert!((x - y).abs() < 1e-6 * x.abs().max(1.0), "{} vs {}", x, y);
            }
        }

        /// Creep forces vanish at zero creepage and oppose a pure longitudinal or lateral creepage.
        #[test]
        fn creep_forces_vanish_at_zero_creepage(a in 1e-3f64..1e-2, b in 1e-3f64..1e-2, xi in -0.01f64..0.01) {
            let c = coefficients(a, b, 0.3).unwrap();
            let f = CreepCoefficients::new(a, b, shear_modulus(2.06e11, 0.3), &c);
            proptest::prop_assert_eq!(f.forces(0.0, 0.0, 0.0), (0.0, 0.0, 0.0));
            proptest::prop_assert!(f.forces(xi, 0.0, 0.0).0 * xi <= 0.0);
            proptest::prop_assert!(f.forces(0.0, xi, 0.0).1 * xi <= 0.0);
        }
    }
}
