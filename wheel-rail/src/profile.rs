//! Wheel and rail cross-section profiles.
//!
//! Read from SIMPACK `.prw` (wheel) and `.prr` (rail) files — the points between `point.begin` and `point.end`, lengths
//! divided by `units.len.f`, y mirrored where `mirror.y = 1` (so wheel and rail share SIMPACK's profile frame, gauge side
//! at −y) — or from plain two-column text files (y, z in mm, comma, tab or space separated, `#` or `!` comments), which
//! must already be in this crate's frame. This crate's profile frame: y lateral, positive **towards the track centre**
//! (the wheel's flange side, the rail's gauge side; SIMPACK's y reversed), z positive **downwards**, metres. A profile is kept sorted by y and must be a function of y over its
//! range after that (strictly increasing y); vertical flange backs and rail sides are trimmed to where y increases.

use crate::error::WheelRailError;
use std::path::Path;

/// What kind of profile.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ProfileKind {
    /// A wheel (SIMPACK type 1).
    Wheel,
    /// A rail (SIMPACK type 0).
    Rail,
}

/// A profile z(y) [m], y towards the track centre, z down.
#[derive(Debug, Clone, PartialEq)]
pub struct Profile {
    /// Wheel or rail.
    pub kind: ProfileKind,
    y: Vec<f64>,
    z: Vec<f64>,
}

impl Profile {
    /// From points [m] in any order along y; y must be strictly monotonic once sorted (duplicates rejected).
    pub fn from_points(kind: ProfileKind, points: Vec<(f64, f64)>, origin: &str) -> Result<Self, WheelRailError> {
        let fail = |why: String| WheelRailError::File { path: origin.to_string(), why };
        if points.len() < 5 {
            return Err(fail(format!("only {} points; a profile needs at least 5", points.len())));
        }
        if let Some((i, p)) = points.iter().enumerate().find(|(_, p)| !(p.0.is_finite() && p.1.is_finite())) {
            return Err(fail(format!("point {}: ({}, {}) is not finite", i + 1, p.0, p.1)));
        }
        // Keep the longest run in which y is strictly monotonic (drops vertical flange backs and rail sides).
        let mut best = (0, 1);
        let mut start = 0;
        for i in 1..points.len() {
            let same_direction = |j: usize| (points[j].0 - points[j - 1].0).signum();
            if points[i].0 == points[i - 1].0 || (i - start >= 2 && same_direction(i) != same_direction(i - 1)) {
                start = if points[i].0 == points[i - 1].0 { i } else { i - 1 };
            }
            if i + 1 - start > best.1 - best.0 {
                best = (start, i + 1);
            }
        }
        let mut run: Vec<(f64, f64)> = points[best.0..best.1].to_vec();
        if run.len() < points.len() / 2 {
            return Err(fail(format!(
                "not a function of y: the longest run of monotonic y has {} of {} points (rows {}–{})",
                run.len(),
                points.len(),
                best.0 + 1,
                best.1
            )));
        }
        run.sort_by(|a, b| a.0.total_cmp(&b.0));
        let (y, z) = run.into_iter().unzip();
        Ok(Self { kind, y, z })
    }

    /// Read a SIMPACK `.prw`/`.prr` file, or a plain two-column file (mm) for any other extension.
    pub fn read(path: &Path) -> Result<Self, WheelRailError> {
        let origin = path.display().to_string();
        let text = std::fs::read_to_string(path)
            .map_err(|e| WheelRailError::File { path: origin.clone(), why: e.to_string() })?;
        let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("").to_ascii_lowercase();
        match ext.as_str() {
            "prw" | "prr" => Self::parse_simpack(&text, &origin),
            _ => {
                let kind = if ext.contains('w') { ProfileKind::Wheel } else { ProfileKind::Rail };
                Self::parse_columns(&text, 1e3, kind, &origin)
            }
        }
    }

    /// Parse SIMPACK profile text.
    pub fn parse_simpack(text: &str, origin: &str) -> Result<Self, WheelRailError> {
        let fail = |why: String| WheelRailError::File { path: origin.to_string(), why };
        let setting = |key: &str| {
            text.lines().map(str::trim).find(|l| l.starts_with(key)).and_then(|l| {
                l.split('=').nth(1).and_then(|v| v.split('!').next()).map(|v| v.trim().trim_matches('\'').to_string())
            })
        };
        let kind = match setting("type").as_deref().map(str::trim) {
            Some("1") => ProfileKind::Wheel,
            Some("0") => ProfileKind::Rail,
            other => return Err(fail(format!("header type = {other:?}; expected 0 (rail) or 1 (wheel)"))),
        };
        let factor: f64 = setting("units.len.f")
            .map(|v| v.parse().map_err(|_| fail(format!("units.len.f = {v:?} is not a number"))))
            .transpose()?
            .unwrap_or(1.0);
        if !(factor.is_finite() && factor > 0.0) {
            return Err(fail(format!("units.len.f = {factor} must be > 0")));
        }
        let mirror = matches!(setting("mirror.y").as_deref().map(str::trim), Some("1"));
        let begin = text.find("point.begin").ok_or_else(|| fail("no point.begin".into()))?;
        let end = text[begin..].find("point.end").map(|e| begin + e).ok_or_else(|| fail("no point.end".into()))?;
        let block = &text[begin + "point.begin".len()..end];
        let raw = Self::parse_columns(block, factor, kind, origin)?;
        // SIMPACK frame: y_simpack = ±y_file (mirror.y); this crate's frame: y = −y_simpack.
        let sign = if mirror { 1.0 } else { -1.0 };
        Self::from_points(kind, raw.points().map(|(y, z)| (sign * y, z)).collect(), origin)
    }

    /// Parse lines of two numbers (lengths in units of 1/`factor` m); comment lines start with `!` or `#`.
    pub fn parse_columns(text: &str, factor: f64, kind: ProfileKind, origin: &str) -> Result<Self, WheelRailError> {
        let mut points = Vec::new();
        for (n, line) in text.lines().enumerate() {
            let line = line.trim();
            if line.is_empty() || line.starts_with('!') || line.starts_with('#') {
                continue;
            }
            let mut fields = line.split(|c: char| c == ',' || c.is_whitespace()).filter(|s| !s.is_empty());
            let mut next = || fields.next().and_then(|s| s.parse::<f64>().ok());
            match (next(), next()) {
                (Some(y), Some(z)) => points.push((y / factor, z / factor)),
                _ => {
                    return Err(WheelRailError::File {
                        path: origin.into(),
                        why: format!("line {}: {line:?} is not two numbers", n + 1),
                    });
                }
            }
        }
        Self::from_points(kind, points, origin)
    }

    /// The profile rotated by `angle` [rad] about its origin so that every slope dz/dy grows by tan(angle): a rail
    /// inclined towards the track centre by 1:40 is `rotated((1.0f64 / 40.0).atan())`.
    pub fn rotated(&self, angle: f64) -> Result<Self, WheelRailError> {
        let (sin, cos) = angle.sin_cos();
        let points = self.points().map(|(y, z)| (y * cos - z * sin, z * cos + y * sin)).collect();
        Self::from_points(self.kind, points, "rotated profile")
    }

    /// Range of y [m].
    pub fn range(&self) -> (f64, f64) {
        (self.y[0], self.y[self.y.len() - 1])
    }

    /// z at y [m] (linear interpolation; None outside the range).
    #[inline]
    pub fn z_at(&self, y: f64) -> Option<f64> {
        let (lo, hi) = self.range();
        if !(y >= lo && y <= hi) {
            return None;
        }
        let i = self.y.partition_point(|&v| v <= y).clamp(1, self.y.len() - 1);
        let (y0, y1, z0, z1) = (self.y[i - 1], self.y[i], self.z[i - 1], self.z[i]);
        Some(z0 + (z1 - z0) * (y - y0) / (y1 - y0))
    }

    /// The points.
    pub fn points(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.y.iter().copied().zip(self.z.iter().copied())
    }

    /// Slope dz/dy and curvature d²z/dy² at y from a least-squares parabola over ±`half_window` [m].
    pub fn local_shape(&self, y: f64, half_window: f64) -> (f64, f64) {
        let (mut s0, mut s1, mut s2, mut s3, mut s4, mut t0, mut t1, mut t2) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
        for (py, pz) in self.points().filter(|(py, _)| (py - y).abs() <= half_window) {
            let d = py - y;
            let (d2, d3, d4) = (d * d, d * d * d, d * d * d * d);
            s0 += 1.0;
            s1 += d;
            s2 += d2;
            s3 += d3;
            s4 += d4;
            t0 += pz;
            t1 += pz * d;
            t2 += pz * d2;
        }
        // Normal equations for z ≈ c0 + c1·d + c2·d².
        let m = solve3([[s0, s1, s2], [s1, s2, s3], [s2, s3, s4]], [t0, t1, t2]);
        match m {
            Some([_, c1, c2]) => (c1, 2.0 * c2),
            None => (0.0, 0.0),
        }
    }
}

/// Solve a 3×3 system by Cramer's rule (None when singular).
fn solve3(a: [[f64; 3]; 3], b: [f64; 3]) -> Option<[f64; 3]> {
    let det = |m: [[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let d = det(a);
    if d.abs() < 1e-300 {
        return None;
    }
    let mut out = [0.0; 3];
    for (k, slot) in out.iter_mut().enumerate() {
        let mut m = a;
        for r in 0..3 {
            m[r][k] = b[r];
        }
        *slot = det(m) / d;
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn shared(name: &str) -> std::path::PathBuf {
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("data/profiles").join(name)
    }

    #[test]
    fn the_benchmark_profiles_are_read() {
        let w = Profile::read(&shared("MBench_S1002_v3.prw")).unwrap();
        let r = Profile::read(&shared("MBench_UIC60_v3.prr")).unwrap();
        assert_eq!(w.kind, ProfileKind::Wheel);
        assert_eq!(r.kind, ProfileKind::Rail);
        let (lo, hi) = w.range();
        assert!(lo < -0.05 && hi > 0.06, "wheel y range {lo}–{hi}");
        // S1002: the flange tip is 28 mm below the tread datum.
        let tip = w.points().map(|p| p.1).fold(f64::MIN, f64::max);
        assert!((tip - 0.028).abs() < 0.5e-3, "flange depth {tip}");
        // UIC60 rail head: 72 mm wide.
        let (rl, rh) = r.range();
        assert!((rh - rl - 0.072).abs() < 3e-3, "head width {}", rh - rl);
    }

    #[test]
    fn an_unreadable_profile_names_the_file() {
        let e = Profile::read(std::path::Path::new("/nonexistent/wheel.prw")).unwrap_err().to_string();
        assert!(e.contains("/nonexistent/wheel.prw"), "{e}");
        let e =
            Profile::parse_simpack("header.begin\n type = 1\n header.end\n", "nopoints.prw").unwrap_err().to_string();
        assert!(e.contains("nopoints.prw") && e.contains("point.begin"), "{e}");
    }

    #[test]
    fn rotation_adds_the_cant_to_every_slope() {
        let flat: Vec<(f64, f64)> = (-10..=10).map(|i| (i as f64 * 1e-3, 0.0)).collect();
        let p = Profile::from_points(ProfileKind::Rail, flat, "flat").unwrap().rotated((1.0f64 / 40.0).atan()).unwrap();
        let (slope, _) = p.local_shape(0.0, 0.004);
        assert!((slope - 1.0 / 40.0).abs() < 1e-12, "{slope}");
    }

    #[test]
    fn a_plain_two_column_profile_and_its_errors() {
        let text = "# y z in mm\n-10, 0.5\n-5 0.125\n0\t0\n5,0.125\n10,0.5\n";
        let p = Profile::parse_columns(text, 1e3, ProfileKind::Rail, "test").unwrap();
        assert_eq!(p.z_at(0.0), Some(0.0));
        let (slope, curvature) = p.local_shape(0.0, 0.011);
        assert!(slope.abs() < 1e-9 && (curvature - 10.0).abs() < 1e-6, "z = 5 y² (m): {slope} {curvature}");
        let bad =
            Profile::parse_columns("1 2\nthree four\n", 1e3, ProfileKind::Rail, "bad.txt").unwrap_err().to_string();
        assert!(bad.contains("line 2"), "{bad}");
        let zigzag: Vec<(f64, f64)> = (0..20).map(|i| (if i % 2 == 0 { i as f64 } else { -(i as f64) }, 0.0)).collect();
        assert!(
            Profile::from_points(ProfileKind::Rail, zigzag, "zigzag")
                .unwrap_err()
                .to_string()
                .contains("not a function")
        );
    }
}
