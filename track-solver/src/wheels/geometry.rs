//! What the wheels see of each rail besides its own displacement: the sum of piecewise-linear profiles along x —
//! the variant's imported vertical irregularity (Model-A's r_A per rail node, [`crate::track::variants`]) and
//! track irregularity samples (the Chinese ballastless spectrum of the `wheel-rail` crate, seeded, or a measured
//! CSV: [`wheel_rail::irregularity::RailIrregularity`]). Each profile is zero outside its stations. Rail 0 is the
//! left rail (y = +b), rail 1 the right.

use wheel_rail::irregularity::RailIrregularity;

use crate::error::TrackError;

/// One profile: stations and, per rail, vertical (+z) and lateral (+y) offsets [m].
#[derive(Debug, Clone, PartialEq, Default, serde::Serialize, serde::Deserialize)]
struct Profile {
    x: Vec<f64>,
    vertical: [Vec<f64>; 2],
    lateral: [Vec<f64>; 2],
}

/// The rail-surface offsets at one point of one rail.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SurfaceOffset {
    /// Vertical offset [m], +z.
    pub vertical: f64,
    /// Lateral offset [m], +y.
    pub lateral: f64,
    /// d(vertical)/dx [1].
    pub vertical_slope: f64,
    /// d(lateral)/dx [1].
    pub lateral_slope: f64,
}

impl Profile {
    #[inline]
    fn add_at(&self, rail: usize, x: f64, out: &mut SurfaceOffset) {
        let n = self.x.len();
        if n < 2 || !(x >= self.x[0] && x <= self.x[n - 1]) {
            return;
        }
        let i = self.x.partition_point(|&p| p <= x).saturating_sub(1).min(n - 2);
        let l = self.x[i + 1] - self.x[i];
        let s = (x - self.x[i]) / l;
        let (v, w) = (&self.vertical[rail], &self.lateral[rail]);
        out.vertical += v[i] + s * (v[i + 1] - v[i]);
        out.lateral += w[i] + s * (w[i + 1] - w[i]);
        out.vertical_slope += (v[i + 1] - v[i]) / l;
        out.lateral_slope += (w[i + 1] - w[i]) / l;
    }
}

/// The rail surfaces' offsets: a sum of profiles (none: the rails as they are).
#[derive(Debug, Clone, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct RailSurface {
    profiles: Vec<Profile>,
}

fn check_stations(x: &[f64], what: &'static str) -> Result<(), TrackError> {
    if let Some(i) = (0..x.len()).find(|&i| !x[i].is_finite() || (i > 0 && x[i] <= x[i - 1])) {
        return Err(TrackError::InvalidParameter {
            name: what,
            value: x[i],
            range: "finite stations in strictly increasing order",
        });
    }
    Ok(())
}

impl RailSurface {
    /// No offsets.
    pub fn flat() -> Self {
        Self::default()
    }

    /// Add a vertical offset per rail node (`x` the rail's nodes, `vertical` per rail), e.g. Model-A's imported
    /// irregularity.
    pub fn with_vertical(mut self, x: &[f64], vertical: &[Vec<f64>; 2]) -> Result<Self, TrackError> {
        check_stations(x, "rail irregularity station [m]")?;
        for v in vertical {
            if v.len() != x.len() || v.iter().any(|z| !z.is_finite()) {
                return Err(TrackError::InvalidParameter {
                    name: "rail irregularity values (count)",
                    value: v.len() as f64,
                    range: "one finite value per station",
                });
            }
        }
        if vertical.iter().any(|v| v.iter().any(|z| *z != 0.0)) {
            let zero = vec![0.0; x.len()];
            self.profiles.push(Profile { x: x.to_vec(), vertical: vertical.clone(), lateral: [zero.clone(), zero] });
        }
        Ok(self)
    }

    /// Add track irregularity samples (both rails, vertical and lateral).
    pub fn with_irregularity(mut self, r: &RailIrregularity) -> Result<Self, TrackError> {
        check_stations(&r.x, "track irregularity station [m]")?;
        let columns = [&r.vertical_left, &r.vertical_right, &r.lateral_left, &r.lateral_right];
        if columns.iter().any(|c| c.len() != r.x.len() || c.iter().any(|z| !z.is_finite())) {
            return Err(TrackError::InvalidParameter {
                name: "track irregularity values (count)",
                value: r.x.len() as f64,
                range: "one finite value per station in each of the four columns",
            });
        }
        self.profiles.push(Profile {
            x: r.x.clone(),
            vertical: [r.vertical_left.clone(), r.vertical_right.clone()],
            lateral: [r.lateral_left.clone(), r.lateral_right.clone()],
        });
        Ok(self)
    }

    /// The offsets of rail `rail` (0 left, 1 right) at `x` [m].
    #[inline]
    pub fn at(&self, rail: usize, x: f64) -> SurfaceOffset {
        let mut out = SurfaceOffset::default();
        for p in &self.profiles {
            p.add_at(rail, x, &mut out);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn profiles_add_up_interpolate_linearly_and_vanish_outside() {
        let x = [0.0, 1.0, 2.0];
        let s = RailSurface::flat().with_vertical(&x, &[vec![0.0, 1e-3, 0.0], vec![0.0, 0.0, 2e-3]]).unwrap();
        let r = RailIrregularity {
            x: vec![0.5, 1.5],
            vertical_left: vec![1e-4, 1e-4],
            vertical_right: vec![0.0, 0.0],
            lateral_left: vec![0.0, 2e-4],
            lateral_right: vec![0.0, 0.0],
        };
        let s = s.with_irregularity(&r).unwrap();
        let a = s.at(0, 0.75);
        assert!((a.vertical - (0.75e-3 + 1e-4)).abs() < 1e-15);
        assert!((a.vertical_slope - 1e-3).abs() < 1e-15);
        assert!((a.lateral - 0.5e-4).abs() < 1e-15 && (a.lateral_slope - 2e-4).abs() < 1e-15);
        assert_eq!(s.at(1, 1.5).vertical, 1e-3);
        assert_eq!(s.at(0, 3.0), SurfaceOffset::default());
        assert!(RailSurface::flat().with_vertical(&[0.0, 0.0], &[vec![0.0; 2], vec![0.0; 2]]).is_err());
    }
}
