//! A rail on a Winkler foundation seen from the wheels: the deflections at the wheels' contact points as unknowns
//! that move with the wheels (Hetényi 1946, *Beams on Elastic Foundation*, ch. 2; the classic light track of vehicle
//! dynamics).
//!
//! Statics, exact: an Euler–Bernoulli rail (bending stiffness EI) on a foundation of stiffness k per length under a
//! point load P deflects w(ξ) = P·β/(2k)·η(β|ξ|) at a distance ξ from the load, β = (k/4EI)^{1/4},
//! η(u) = e^{−u}(cos u + sin u). The deflections w_i under
//! loads P_j at the wheels x_j superpose: w = F·P with the flexibility F_ij = β/(2k)·η(β|x_i − x_j|), so the stiffness
//! seen by the wheels is K = F⁻¹ (symmetric positive definite: F is the Green's function of a positive operator).
//!
//! Dynamics, one mode per wheel: M·ẅ + C·ẇ + K·w = P with the rail's mass over 2/β at each wheel, m = 2ρA/β, and the
//! stiffness-proportional damping C = (c/k)·K of a foundation damping c per length. For a single wheel this is the
//! rail's static stiffness 2k/β with the beam's cut-on frequency √(k/ρA) (the frequency of the foundation under
//! the rail's mass per length: waves below it do not travel) and the damping ratio c/(2√(kρA)) of the foundation.
//! Above the cut-on frequency the real rail radiates waves this model does not carry; it is the light track, not
//! the FE one. Lateral: the rails are rigid.
//!
//! Wheels closer than [`SHARED_POINT`]/β share one rail point (F is singular for coincident wheels, and near them
//! K grows as 1/(βΔx)²): η(u) = 1 − u² + O(u³), so two loads that close deflect the rail under each other within
//! 0.25% of the deflection under themselves. A master that steps every FMU before it connects any (FMPy's
//! `simulate_ssp`) gives the track all wheelsets at x = 0 in its first step; they then ride on one point.

use crate::error::TrackError;

/// Wheels closer than this many 1/β share one rail point (module documentation).
pub const SHARED_POINT: f64 = 0.05;

/// The rail points under a rail's wheels: the point each wheel rides on, and the stiffness between the points.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RailPoints {
    /// The point of each wheel; points are numbered in the order of their first wheel.
    pub point_of: Vec<usize>,
    /// The first wheel of each point (whose unknowns carry the point's).
    pub first_wheel: Vec<usize>,
    /// The stiffness K = F⁻¹ between the points [N/m] (row-major, points × points).
    pub stiffness: Vec<f64>,
}

/// A rail on a Winkler foundation (per rail).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct WinklerRail {
    /// Bending stiffness EI [N·m²].
    pub bending_stiffness: f64,
    /// Mass per length ρA [kg/m].
    pub mass_per_length: f64,
    /// Foundation stiffness per length k [N/m²].
    pub stiffness: f64,
    /// Foundation damping per length c [N·s/m²].
    pub damping: f64,
}

impl Default for WinklerRail {
    /// The CHN60 rail on the slab track's WJ-7 fasteners with the slab held rigid: EI = 205 GPa × 3.217e-5 m⁴ and
    /// ρA = 7830 kg/m³ × 7.745e-3 m² ([`crate::rail::RailSection::chn60`]), k = 40 MN/m / 0.63 m and
    /// c = 50 kN·s/m / 0.63 m (the fastener and its spacing, [`crate::track::TrackParameters`]).
    fn default() -> Self {
        Self {
            bending_stiffness: 2.05e11 * 3.217e-5,
            mass_per_length: 7830.0 * 7.745e-3,
            stiffness: 4e7 / 0.63,
            damping: 5e4 / 0.63,
        }
    }
}

impl WinklerRail {
    /// Every property finite and > 0 (the damping ≥ 0).
    pub fn validate(&self) -> Result<Self, TrackError> {
        for (name, value, zero_ok) in [
            ("rail bending stiffness EI [N·m²]", self.bending_stiffness, false),
            ("rail mass per length [kg/m]", self.mass_per_length, false),
            ("foundation stiffness per length k [N/m²]", self.stiffness, false),
            ("foundation damping per length c [N·s/m²]", self.damping, true),
        ] {
            if !(value.is_finite() && (value > 0.0 || (zero_ok && value == 0.0))) {
                let range = if zero_ok { "finite and ≥ 0" } else { "finite and > 0" };
                return Err(TrackError::InvalidParameter { name, value, range });
            }
        }
        Ok(*self)
    }

    /// β = (k/4EI)^{1/4} [1/m].
    pub fn beta(&self) -> f64 {
        (self.stiffness / (4.0 * self.bending_stiffness)).powf(0.25)
    }

    /// Deflection at distance `xi` [m] from a unit load [m/N]: β/(2k)·η(β|ξ|).
    pub fn influence(&self, xi: f64) -> f64 {
        let b = self.beta();
        let u = b * xi.abs();
        b / (2.0 * self.stiffness) * (-u).exp() * (u.cos() + u.sin())
    }

    /// The mass at each wheel, 2ρA/β [kg].
    pub fn point_mass(&self) -> f64 {
        2.0 * self.mass_per_length / self.beta()
    }

    /// The stiffness K = F⁻¹ [N/m] (row-major, n × n) the wheels at `x` [m] see; refused if two wheels share a
    /// position (F singular).
    pub fn stiffness_at(&self, x: &[f64]) -> Result<Vec<f64>, TrackError> {
        let n = x.len();
        let f = nalgebra::DMatrix::from_fn(n, n, |i, j| self.influence(x[i] - x[j]));
        let k = f.cholesky().map(|c| c.inverse()).ok_or(TrackError::InvalidParameter {
            name: "wheel positions on a Winkler rail [m] (flexibility not positive definite)",
            value: x.first().copied().unwrap_or(0.0),
            range: "distinct positions",
        })?;
        // Symmetric to the last bit (the inverse of a Cholesky factor is only to rounding).
        Ok((0..n * n).map(|e| 0.5 * (k[(e / n, e % n)] + k[(e % n, e / n)])).collect())
    }

    /// The rail points under wheels at `x` [m] (module documentation: wheels closer than [`SHARED_POINT`]/β share
    /// one) and the stiffness between them. Distinct wheels each get their own point, in order, and then the
    /// stiffness is [`Self::stiffness_at`]'s to the last bit.
    pub fn points_at(&self, x: &[f64]) -> Result<RailPoints, TrackError> {
        let close = SHARED_POINT / self.beta();
        let mut points = RailPoints::default();
        for (i, &xi) in x.iter().enumerate() {
            if !xi.is_finite() {
                return Err(TrackError::InvalidParameter {
                    name: "wheel position on a Winkler rail [m]",
                    value: xi,
                    range: "finite",
                });
            }
            match points.first_wheel.iter().position(|&w| (x[w] - xi).abs() < close) {
                Some(p) => points.point_of.push(p),
                None => {
                    points.point_of.push(points.first_wheel.len());
                    points.first_wheel.push(i);
                }
            }
        }
        let at: Vec<f64> = points.first_wheel.iter().map(|&w| x[w]).collect();
        points.stiffness = self.stiffness_at(&at)?;
        Ok(points)
    }

    /// The largest natural frequency of the wheels' points with a contact stiffness `contact` [N/m] at each
    /// [rad/s]: √(λ_max(K + k_c·I)/m), λ_max bounded by the largest row sum of |K| (Gershgorin).
    pub fn highest_frequency(&self, stiffness: &[f64], n: usize, contact: f64) -> f64 {
        let row = (0..n).map(|i| (0..n).map(|j| stiffness[i * n + j].abs()).sum::<f64>()).fold(0.0, f64::max);
        ((row + contact) / self.point_mass()).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_wheel_sees_the_closed_form_stiffness_and_two_wheels_a_symmetric_one() {
        let r = WinklerRail::default();
        let k = r.stiffness_at(&[3.0]).unwrap();
        assert!((k[0] - 2.0 * r.stiffness / r.beta()).abs() < 1e-9 * k[0]);
        let k = r.stiffness_at(&[0.0, 2.5]).unwrap();
        assert_eq!(k[1], k[2]);
        // K·F = I.
        let f = [r.influence(0.0), r.influence(2.5)];
        assert!((k[0] * f[0] + k[1] * f[1] - 1.0).abs() < 1e-12 && (k[0] * f[1] + k[1] * f[0]).abs() < 1e-12);
        assert!(r.stiffness_at(&[1.0, 1.0]).is_err());
        // Coincident wheels share a point whose stiffness is one wheel's; distinct ones keep the plain stiffness.
        let shared = r.points_at(&[1.0, 4.0, 1.0]).unwrap();
        assert_eq!((shared.point_of, shared.first_wheel), (vec![0, 1, 0], vec![0, 1]));
        assert_eq!(shared.stiffness, r.stiffness_at(&[1.0, 4.0]).unwrap());
        let apart = r.points_at(&[0.0, 2.5]).unwrap();
        assert_eq!((apart.point_of, apart.stiffness), (vec![0, 1], r.stiffness_at(&[0.0, 2.5]).unwrap()));
        let near = 0.99 * SHARED_POINT / r.beta();
        assert_eq!(r.points_at(&[0.0, near]).unwrap().first_wheel, vec![0]);
        assert!(r.points_at(&[0.0, f64::NAN]).is_err());
        assert!(WinklerRail { stiffness: -1.0, ..r }.validate().is_err());
    }
}
