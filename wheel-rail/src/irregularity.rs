//! Random track irregularity samples from a spectrum, and the left/right rail irregularities.
//!
//! Two generators (railway-data.md §1.3 [H]), both seeded (ChaCha8, one stream per component: the same seed and
//! parameters give the same profile, bit for bit, on every run and platform):
//! - harmonic superposition: z(x) = Σ √(2·P_k)·cos(2πf_k·x + φ_k), f_k the bin centres of width Δf in the band,
//!   φ_k uniform in [0, 2π);
//! - inverse FFT: N points at Δx, Δf = 1/(NΔx), X_k = N·√(P_k/2)·e^{iφ_k} for 0 < k < N/2, X_{N−k} = conj(X_k),
//!   z = Re(ifft X) with the 1/N of the inverse transform. (An amplitude of N·√P_k, missing the /2, gives √2 too much
//!   RMS — the pitfall the data sheet warns of; the tests catch it.)
//!
//! P_k is the power of bin k: ∫ S df over the bin [f_k − Δf/2, f_k + Δf/2] cut to the band (Simpson's rule), which is
//! the data sheet's S(f_k)·Δf where S is smooth but stays exact where it is steep (S ∝ f^−3.4 at 200 m wavelength) and
//! at the band edges, so the sample variance is ∫ S df over the band.
//!
//! Rails (sign convention of this crate, track frame with y to the left and z up): cross-level c is the left rail's
//! height minus the right rail's, gauge deviation g is positive when the track is wider, so
//! z_L = v + c/2, z_R = v − c/2, y_L = a + g/2, y_R = a − g/2 (v vertical profile, a alignment).

use crate::error::WheelRailError;
use crate::spectrum::{Band, Component, Spectrum};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rustfft::{FftPlanner, num_complex::Complex};
use std::path::Path;

/// How to turn a spectrum into a sample.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Method {
    /// Harmonic superposition with frequency bins of this width [1/m] (railway-data.md: ≈ 0.001).
    Harmonic {
        /// Δf [1/m].
        bin_width: f64,
    },
    /// Inverse FFT on the sample grid.
    InverseFft,
}

/// What to sample.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Sampling {
    /// Number of points.
    pub points: usize,
    /// Spacing [m].
    pub spacing: f64,
    /// Wavelength band.
    pub band: Band,
    /// Seed of the random phases.
    pub seed: u64,
    /// Generator.
    pub method: Method,
}

fn rng_for(seed: u64, component: Component) -> ChaCha8Rng {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(Component::ALL.iter().position(|c| *c == component).unwrap_or(0) as u64);
    rng
}

/// Power [m²] of the bin of width `width` centred on `f`, cut to the band.
fn bin_power(spectrum: &dyn Spectrum, component: Component, f: f64, width: f64, band: &Band) -> f64 {
    let (lo, hi) = ((f - 0.5 * width).max(band.f_min), (f + 0.5 * width).min(band.f_max));
    if hi <= lo {
        return 0.0;
    }
    let n = 8;
    let h = (hi - lo) / n as f64;
    let mut sum = spectrum.psd(component, lo) + spectrum.psd(component, hi);
    for i in 1..n {
        sum += spectrum.psd(component, lo + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    sum * h / 3.0
}

fn check(s: &Sampling) -> Result<(), WheelRailError> {
    if s.points < 2 {
        return Err(WheelRailError::InvalidParameter {
            name: "number of points",
            value: s.points as f64,
            range: "≥ 2",
        });
    }
    crate::error::positive("sample spacing [m]", s.spacing)?;
    if let Method::Harmonic { bin_width } = s.method {
        crate::error::positive("harmonic bin width [1/m]", bin_width)?;
        if bin_width >= s.band.f_max - s.band.f_min {
            return Err(WheelRailError::InvalidParameter {
                name: "harmonic bin width [1/m]",
                value: bin_width,
                range: "smaller than the band's width",
            });
        }
    }
    Ok(())
}

/// One component's sample z(x_i), x_i = i·spacing [m].
pub fn sample(spectrum: &dyn Spectrum, component: Component, s: &Sampling) -> Result<Vec<f64>, WheelRailError> {
    check(s)?;
    let mut rng = rng_for(s.seed, component);
    let two_pi = 2.0 * std::f64::consts::PI;
    match s.method {
        Method::Harmonic { bin_width } => {
            let mut z = vec![0.0; s.points];
            let bins = ((s.band.f_max - s.band.f_min) / bin_width).floor() as usize;
            for k in 0..bins {
                let f = s.band.f_min + (k as f64 + 0.5) * bin_width;
                let amplitude = (2.0 * bin_power(spectrum, component, f, bin_width, &s.band)).sqrt();
                let phase = two_pi * rng.random::<f64>();
                for (i, zi) in z.iter_mut().enumerate() {
                    *zi += amplitude * (two_pi * f * i as f64 * s.spacing + phase).cos();
                }
            }
            Ok(z)
        }
        Method::InverseFft => {
            let n = s.points;
            let df = 1.0 / (n as f64 * s.spacing);
            let mut x = vec![Complex::new(0.0, 0.0); n];
            for k in 1..n.div_ceil(2) {
                let f = k as f64 * df;
                let phase = two_pi * rng.random::<f64>();
                let power = bin_power(spectrum, component, f, df, &s.band);
                if power > 0.0 {
                    x[k] = Complex::from_polar(n as f64 * (power / 2.0).sqrt(), phase);
                    x[n - k] = x[k].conj();
                }
            }
            FftPlanner::<f64>::new().plan_fft_inverse(n).process(&mut x);
            Ok(x.iter().map(|c| c.re / n as f64).collect())
        }
    }
}

/// The irregularity of both rails along the track [m].
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RailIrregularity {
    /// Stations [m], strictly increasing.
    pub x: Vec<f64>,
    /// Left rail vertical, +z up.
    pub vertical_left: Vec<f64>,
    /// Right rail vertical.
    pub vertical_right: Vec<f64>,
    /// Left rail lateral, +y left.
    pub lateral_left: Vec<f64>,
    /// Right rail lateral.
    pub lateral_right: Vec<f64>,
}

const HEADER: [&str; 5] = ["x [m]", "vertical_left [m]", "vertical_right [m]", "lateral_left [m]", "lateral_right [m]"];

impl RailIrregularity {
    /// Sample all four components and combine them into the two rails.
    pub fn generate(spectrum: &dyn Spectrum, s: &Sampling) -> Result<Self, WheelRailError> {
        let v = sample(spectrum, Component::Vertical, s)?;
        let a = sample(spectrum, Component::Alignment, s)?;
        let c = sample(spectrum, Component::CrossLevel, s)?;
        let g = sample(spectrum, Component::Gauge, s)?;
        let n = s.points;
        Ok(Self {
            x: (0..n).map(|i| i as f64 * s.spacing).collect(),
            vertical_left: (0..n).map(|i| v[i] + 0.5 * c[i]).collect(),
            vertical_right: (0..n).map(|i| v[i] - 0.5 * c[i]).collect(),
            lateral_left: (0..n).map(|i| a[i] + 0.5 * g[i]).collect(),
            lateral_right: (0..n).map(|i| a[i] - 0.5 * g[i]).collect(),
        })
    }

    /// Write CSV: x and the four rail irregularities, units in the header.
    pub fn write_csv(&self, path: &Path) -> Result<(), WheelRailError> {
        let fail =
            |e: &dyn std::fmt::Display| WheelRailError::File { path: path.display().to_string(), why: e.to_string() };
        let mut w = csv::Writer::from_path(path).map_err(|e| fail(&e))?;
        w.write_record(HEADER).map_err(|e| fail(&e))?;
        for i in 0..self.x.len() {
            let row =
                [self.x[i], self.vertical_left[i], self.vertical_right[i], self.lateral_left[i], self.lateral_right[i]];
            w.write_record(row.iter().map(|v| format!("{v:e}"))).map_err(|e| fail(&e))?;
        }
        w.flush().map_err(|e| fail(&e))
    }

    /// Read CSV written by [`RailIrregularity::write_csv`] (or any file with those five columns in that order).
    pub fn read_csv(path: &Path) -> Result<Self, WheelRailError> {
        let fail = |why: String| WheelRailError::File { path: path.display().to_string(), why };
        let mut r = csv::Reader::from_path(path).map_err(|e| fail(e.to_string()))?;
        let mut cols: [Vec<f64>; 5] = Default::default();
        for (i, rec) in r.records().enumerate() {
            let rec = rec.map_err(|e| fail(e.to_string()))?;
            for (k, col) in cols.iter_mut().enumerate() {
                let v = rec.get(k).and_then(|s| s.trim().parse::<f64>().ok()).filter(|v| v.is_finite());
                col.push(v.ok_or_else(|| {
                    fail(format!("row {}: column {} ({}) is not a finite number", i + 1, k + 1, HEADER[k]))
                })?);
            }
        }
        if let Some(i) = (1..cols[0].len()).find(|&i| cols[0][i] <= cols[0][i - 1]) {
            return Err(fail(format!("row {}: x = {} m does not increase", i + 1, cols[0][i])));
        }
        let [x, vertical_left, vertical_right, lateral_left, lateral_right] = cols;
        Ok(Self { x, vertical_left, vertical_right, lateral_left, lateral_right })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spectrum::{ChineseBallastless, variance};

    fn rms(z: &[f64]) -> f64 {
        let mean = z.iter().sum::<f64>() / z.len() as f64;
        (z.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / z.len() as f64).sqrt()
    }

    /// 2000 m at 0.25 m: one period of the harmonic bins (Δf = 0.001 1/m, centres at odd multiples of 0.0005 1/m), so
    /// both generators' samples put their power exactly on FFT bins.
    fn sampling(method: Method) -> Sampling {
        Sampling { points: 8000, spacing: 0.25, band: Band::default(), seed: 7, method }
    }

    /// Each component's RMS equals √∫S df over the band within 3%, for both generators.
    #[test]
    fn sample_rms_matches_the_spectrum() {
        for method in [Method::Harmonic { bin_width: 0.001 }, Method::InverseFft] {
            for c in Component::ALL {
                let z = sample(&ChineseBallastless, c, &sampling(method)).unwrap();
                let expected = variance(&ChineseBallastless, c, &Band::default()).sqrt();
                assert!((rms(&z) / expected - 1.0).abs() < 0.03, "{method:?} {c:?}: {} vs {expected}", rms(&z));
            }
        }
    }

    /// The one-sided periodogram P_k = 2|Z_k|²Δx/N, integrated over each octave of the band, equals ∫S df over that
    /// octave within 10%. An amplitude off by √2 doubles every band's power and fails by 100%.
    #[test]
    fn periodogram_follows_the_spectrum_octave_by_octave() {
        for method in [Method::Harmonic { bin_width: 0.001 }, Method::InverseFft] {
            let s = sampling(method);
            let z = sample(&ChineseBallastless, Component::Vertical, &s).unwrap();
            let n = z.len();
            let mut spectrum: Vec<Complex<f64>> = z.iter().map(|v| Complex::new(*v, 0.0)).collect();
            FftPlanner::<f64>::new().plan_fft_forward(n).process(&mut spectrum);
            let df = 1.0 / (n as f64 * s.spacing);
            let mut lo = 1.0 / 200.0;
            while lo * 2.0 <= 0.5 + 1e-12 {
                let hi = lo * 2.0;
                let measured: f64 = (1..n / 2)
                    .filter(|k| (*k as f64 * df) >= lo && (*k as f64 * df) < hi)
                    .map(|k| 2.0 * spectrum[k].norm_sqr() * s.spacing / n as f64 * df)
                    .sum();
                let expected = variance(&ChineseBallastless, Component::Vertical, &Band { f_min: lo, f_max: hi });
                assert!(
                    (measured / expected - 1.0).abs() < 0.10,
                    "{method:?} octave {lo}–{hi}: {measured} vs {expected}"
                );
                lo = hi;
            }
        }
    }

    #[test]
    fn the_same_seed_gives_the_same_profile_bit_for_bit() {
        let s = Sampling { points: 1024, spacing: 0.125, band: Band::default(), seed: 42, method: Method::InverseFft };
        let a = RailIrregularity::generate(&ChineseBallastless, &s).unwrap();
        let b = RailIrregularity::generate(&ChineseBallastless, &s).unwrap();
        assert_eq!(a, b);
        let other = RailIrregularity::generate(&ChineseBallastless, &Sampling { seed: 43, ..s }).unwrap();
        assert_ne!(a.vertical_left, other.vertical_left);
    }

    #[test]
    fn rails_combine_by_the_documented_convention_and_round_trip_through_csv() {
        let s = Sampling { points: 512, spacing: 0.25, band: Band::default(), seed: 1, method: Method::InverseFft };
        let r = RailIrregularity::generate(&ChineseBallastless, &s).unwrap();
        let c = sample(&ChineseBallastless, Component::CrossLevel, &s).unwrap();
        let g = sample(&ChineseBallastless, Component::Gauge, &s).unwrap();
        for i in 0..512 {
            assert!((r.vertical_left[i] - r.vertical_right[i] - c[i]).abs() < 1e-15);
            assert!((r.lateral_left[i] - r.lateral_right[i] - g[i]).abs() < 1e-15);
        }
        let path = std::env::temp_dir().join(format!("irregularity_{}.csv", std::process::id()));
        r.write_csv(&path).unwrap();
        let back = RailIrregularity::read_csv(&path).unwrap();
        assert_eq!(back, r, "the {{:e}} format round-trips f64 exactly");
        let _ = std::fs::remove_file(&path);
    }

    #[test]
    fn bad_sampling_is_rejected() {
        let s = Sampling { points: 1, spacing: 0.25, band: Band::default(), seed: 1, method: Method::InverseFft };
        assert!(sample(&ChineseBallastless, Component::Vertical, &s).unwrap_err().to_string().contains("points"));
        let s = Sampling { points: 100, spacing: -0.25, ..s };
        assert!(sample(&ChineseBallastless, Component::Vertical, &s).unwrap_err().to_string().contains("spacing"));
    }
}
