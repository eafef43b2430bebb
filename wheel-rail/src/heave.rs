//! Frost-heave shapes of the subgrade surface.
//!
//! The paper's Eq. 1, an upper-convex cosine: y = f0·[½ − ½·cos(2πZ/L)] for Z in the frozen ground, 0 elsewhere, with Z
//! measured from the start of the frozen zone, f0 the amplitude and L the wavelength (the length of the heave). Here a
//! heave is placed by its crest x_c: Z = x − (x_c − L/2) for |x − x_c| ≤ L/2. Several heaves along a line add up; a
//! measured heave profile is read from CSV (`x [m]`, `z [m]`), interpolated linearly, and holds its end values outside
//! its range.

use crate::error::{WheelRailError, non_negative, positive};
use std::path::Path;

/// A heave elevation profile along the track.
pub trait HeaveShape {
    /// Elevation of the subgrade surface at track position `x` [m], upward [m].
    fn elevation(&self, x: f64) -> f64;
}

/// One upper-convex cosine heave (paper Eq. 1).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CosineHeave {
    amplitude: f64,
    wavelength: f64,
    crest: f64,
}

impl CosineHeave {
    /// A heave of amplitude f0 [m] (paper: 10 mm), wavelength L [m] (paper: 5, 10, 20 m) and crest position [m].
    pub fn new(amplitude: f64, wavelength: f64, crest: f64) -> Result<Self, WheelRailError> {
        if !crest.is_finite() {
            return Err(WheelRailError::InvalidParameter {
                name: "heave crest position [m]",
                value: crest,
                range: "finite",
            });
        }
        Ok(Self {
            amplitude: non_negative("heave amplitude f0 [m]", amplitude)?,
            wavelength: positive("heave wavelength L [m]", wavelength)?,
            crest,
        })
    }

    /// Where the frozen zone begins and ends [m].
    pub fn extent(&self) -> (f64, f64) {
        (self.crest - 0.5 * self.wavelength, self.crest + 0.5 * self.wavelength)
    }

    /// Amplitude f0 [m].
    pub fn amplitude(&self) -> f64 {
        self.amplitude
    }
}

impl HeaveShape for CosineHeave {
    #[inline]
    fn elevation(&self, x: f64) -> f64 {
        let (start, end) = self.extent();
        if x < start || x > end {
            return 0.0;
        }
        let z = x - start;
        self.amplitude * (0.5 - 0.5 * (2.0 * std::f64::consts::PI * z / self.wavelength).cos())
    }
}

/// Several heaves along a line; their elevations add.
#[derive(Debug, Clone, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct HeaveLine {
    /// The heaves.
    pub heaves: Vec<CosineHeave>,
}

impl HeaveShape for HeaveLine {
    fn elevation(&self, x: f64) -> f64 {
        self.heaves.iter().map(|h| h.elevation(x)).sum()
    }
}

/// A measured heave profile: strictly increasing stations x [m] with elevations z [m].
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct MeasuredHeave {
    x: Vec<f64>,
    z: Vec<f64>,
}

impl MeasuredHeave {
    /// From stations and elevations; x strictly increasing, all finite, at least two points.
    pub fn new(x: Vec<f64>, z: Vec<f64>) -> Result<Self, String> {
        if x.len() != z.len() || x.len() < 2 {
            return Err(format!("needs at least two (x, z) pairs of equal count; got {} x and {} z", x.len(), z.len()));
        }
        for i in 0..x.len() {
            if !(x[i].is_finite() && z[i].is_finite()) {
                return Err(format!("row {}: x = {}, z = {} must be finite", i + 1, x[i], z[i]));
            }
            if i > 0 && x[i] <= x[i - 1] {
                return Err(format!("row {}: x = {} m does not increase (previous {} m)", i + 1, x[i], x[i - 1]));
            }
        }
        Ok(Self { x, z })
    }

    /// The stations [m] and elevations [m].
    pub fn stations(&self) -> (&[f64], &[f64]) {
        (&self.x, &self.z)
    }

    /// Where the elevation is highest [m] (the first such station).
    pub fn crest(&self) -> f64 {
        let i = (0..self.z.len()).fold(0, |best, i| if self.z[i] > self.z[best] { i } else { best });
        self.x[i]
    }

    /// Read a CSV file with a header row and two columns, x [m] and z [m].
    pub fn from_csv(path: &Path) -> Result<Self, WheelRailError> {
        let fail = |why: String| WheelRailError::File { path: path.display().to_string(), why };
        let mut reader = csv::Reader::from_path(path).map_err(|e| fail(e.to_string()))?;
        let (mut x, mut z) = (Vec::new(), Vec::new());
        for (i, record) in reader.records().enumerate() {
            let record = record.map_err(|e| fail(e.to_string()))?;
            let field = |k: usize| -> Result<f64, WheelRailError> {
                record
                    .get(k)
                    .and_then(|s| s.trim().parse::<f64>().ok())
                    .ok_or_else(|| fail(format!("row {}: column {} is not a number", i + 1, k + 1)))
            };
            x.push(field(0)?);
            z.push(field(1)?);
        }
        Self::new(x, z).map_err(fail)
    }
}

impl HeaveShape for MeasuredHeave {
    fn elevation(&self, x: f64) -> f64 {
        let n = self.x.len();
        if x <= self.x[0] {
            return self.z[0];
        }
        if x >= self.x[n - 1] {
            return self.z[n - 1];
        }
        let i = self.x.partition_point(|&xi| xi <= x);
        let (x0, x1, z0, z1) = (self.x[i - 1], self.x[i], self.z[i - 1], self.z[i]);
        z0 + (z1 - z0) * (x - x0) / (x1 - x0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cosine_heave_of_eq_1() {
        let h = CosineHeave::new(0.010, 5.0, 60.0).unwrap();
        assert_eq!(h.elevation(60.0), 0.010);
        assert_eq!(h.elevation(57.4), 0.0);
        assert!(h.elevation(57.5).abs() < 1e-18);
        assert!((h.elevation(58.75) - 0.005).abs() < 1e-15, "half height a quarter wavelength from the start");
        assert!(CosineHeave::new(0.01, 0.0, 1.0).unwrap_err().to_string().contains("wavelength"));
        assert!(CosineHeave::new(-0.01, 5.0, 1.0).unwrap_err().to_string().contains("-0.01"));
    }

    #[test]
    fn heaves_add_and_measured_profiles_interpolate() {
        let line = HeaveLine {
            heaves: vec![CosineHeave::new(0.01, 5.0, 10.0).unwrap(), CosineHeave::new(0.02, 10.0, 30.0).unwrap()],
        };
        assert_eq!(line.elevation(10.0), 0.01);
        assert_eq!(line.elevation(30.0), 0.02);
        let m = MeasuredHeave::new(vec![0.0, 1.0, 3.0], vec![0.0, 0.002, 0.0]).unwrap();
        assert!((m.elevation(2.0) - 0.001).abs() < 1e-15);
        assert_eq!(m.elevation(-1.0), 0.0);
        let e = MeasuredHeave::new(vec![0.0, 2.0, 1.0], vec![0.0; 3]).unwrap_err();
        assert!(e.contains("row 3") && e.contains("does not increase"), "{e}");
    }

    #[test]
    fn a_measured_profile_is_read_from_csv() {
        let path = std::env::temp_dir().join(format!("heave_{}.csv", std::process::id()));
        std::fs::write(&path, "x [m],z [m]\n0,0\n5,0.01\n10,0\n").unwrap();
        let m = MeasuredHeave::from_csv(&path).unwrap();
        assert!((m.elevation(2.5) - 0.005).abs() < 1e-15);
        std::fs::write(&path, "x [m],z [m]\n0,0\n5,abc\n").unwrap();
        let e = MeasuredHeave::from_csv(&path).unwrap_err().to_string();
        assert!(e.contains("row 2") && e.contains("column 2"), "{e}");
        let _ = std::fs::remove_file(&path);
    }
}
