//! Track irregularity spectra: one-sided power spectral densities S(f) [m²/(1/m)] of the spatial frequency f [1/m].
//!
//! - Chinese HSR ballastless track, TB/T 3352-2014 (railway-data.md §1.1 [H]): piecewise S(f) = A/f^k, A and k per
//!   segment, tabulated in mm²/(1/m) and converted here; all four components (vertical profile, alignment,
//!   cross-level as a height difference, gauge).
//! - German high-speed low and high interference (railway-data.md §1.2 [H]), tabulated in Ω [rad/m] with
//!   S_Ω [m²/(rad/m)]; S(f) = 2π·S_Ω(2πf). The cross-level spectrum is an angle spectrum there; it is turned into the
//!   height difference across the rails with the factor (2b)², b = 0.75 m.

use crate::error::WheelRailError;

/// The four irregularity components.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Component {
    /// Vertical profile (mean of the two rails).
    Vertical,
    /// Alignment (mean lateral position of the two rails).
    Alignment,
    /// Cross-level: height difference, left rail minus right rail.
    CrossLevel,
    /// Gauge deviation: widening positive.
    Gauge,
}

impl Component {
    /// All four, in CSV order.
    pub const ALL: [Component; 4] =
        [Component::Vertical, Component::Alignment, Component::CrossLevel, Component::Gauge];
}

/// A one-sided PSD of one component.
pub trait Spectrum {
    /// S(f) [m²/(1/m)] at spatial frequency `f` [1/m] > 0.
    fn psd(&self, component: Component, f: f64) -> f64;
}

/// (A [mm²/(1/m)], k) per segment and the breakpoints [1/m] between them.
struct Piecewise {
    segments: &'static [(f64, f64)],
    breaks: &'static [f64],
}

impl Piecewise {
    fn eval_mm2(&self, f: f64) -> f64 {
        let i = self.breaks.iter().position(|&b| f < b).unwrap_or(self.breaks.len());
        let (a, k) = self.segments[i];
        a / f.powf(k)
    }
}

const CHINESE: [Piecewise; 4] = [
    Piecewise {
        segments: &[(1.0544e-5, 3.3891), (3.5588e-3, 1.9271), (1.9784e-2, 1.3643), (3.9488e-4, 3.4516)],
        breaks: &[0.0187, 0.0474, 0.1533],
    },
    Piecewise { segments: &[(3.9513e-3, 1.8670), (1.1047e-2, 1.5354), (7.5633e-4, 2.8171)], breaks: &[0.0450, 0.1234] },
    Piecewise { segments: &[(3.6148e-3, 1.7278), (4.3685e-2, 1.0461), (4.5867e-3, 2.0939)], breaks: &[0.0258, 0.1163] },
    Piecewise { segments: &[(5.4978e-2, 0.8282), (5.0701e-3, 1.9037), (1.8778e-4, 4.5948)], breaks: &[0.1090, 0.2938] },
];

/// The Chinese HSR ballastless-track spectrum, TB/T 3352-2014.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ChineseBallastless;

impl Spectrum for ChineseBallastless {
    fn psd(&self, component: Component, f: f64) -> f64 {
        let i = Component::ALL.iter().position(|c| *c == component).unwrap_or(0);
        CHINESE[i].eval_mm2(f) * 1e-6
    }
}

/// Interference level of the German spectra.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum German {
    /// Low interference.
    Low,
    /// High interference.
    High,
}

impl Spectrum for German {
    fn psd(&self, component: Component, f: f64) -> f64 {
        let (av, aa, ag) = match self {
            German::Low => (4.032e-7, 2.119e-7, 0.532e-7),
            German::High => (1.080e-6, 6.125e-7, 1.032e-7),
        };
        let (wc, wr, ws, b) = (0.8246_f64, 0.0206_f64, 0.4380_f64, 0.75_f64);
        let w = 2.0 * std::f64::consts::PI * f;
        let w2 = w * w;
        let base = (w2 + wr * wr) * (w2 + wc * wc);
        let s_omega = match component {
            Component::Vertical => av * wc * wc / base,
            Component::Alignment => aa * wc * wc / base,
            Component::CrossLevel => (2.0 * b).powi(2) * (av / (b * b)) * wc * wc * w2 / (base * (w2 + ws * ws)),
            Component::Gauge => ag * wc * wc * w2 / (base * (w2 + ws * ws)),
        };
        2.0 * std::f64::consts::PI * s_omega
    }
}

/// A wavelength band [m], as the spatial-frequency interval [1/λ_max, 1/λ_min].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Band {
    /// Lowest spatial frequency [1/m].
    pub f_min: f64,
    /// Highest spatial frequency [1/m].
    pub f_max: f64,
}

impl Band {
    /// Wavelengths from `shortest` to `longest` [m] (default 2–200 m).
    pub fn wavelengths(shortest: f64, longest: f64) -> Result<Self, WheelRailError> {
        if !(shortest.is_finite() && shortest > 0.0) {
            return Err(WheelRailError::InvalidParameter {
                name: "shortest wavelength [m]",
                value: shortest,
                range: "finite and > 0",
            });
        }
        if !(longest.is_finite() && longest > shortest) {
            return Err(WheelRailError::InvalidParameter {
                name: "longest wavelength [m]",
                value: longest,
                range: "finite and > the shortest wavelength (the band would be empty)",
            });
        }
        Ok(Self { f_min: 1.0 / longest, f_max: 1.0 / shortest })
    }

    /// Whether `f` lies in the band.
    pub fn contains(&self, f: f64) -> bool {
        f >= self.f_min && f <= self.f_max
    }
}

impl Default for Band {
    fn default() -> Self {
        Self { f_min: 1.0 / 200.0, f_max: 1.0 / 2.0 }
    }
}

/// ∫ S df over the band [m²] by the composite Simpson rule on a logarithmic grid (2000 intervals).
pub fn variance(spectrum: &dyn Spectrum, component: Component, band: &Band) -> f64 {
    let n = 2000;
    let (l0, l1) = (band.f_min.ln(), band.f_max.ln());
    let h = (l1 - l0) / n as f64;
    // ∫ S(f) df = ∫ S(e^u) e^u du
    let g = |u: f64| {
        let f = u.exp();
        spectrum.psd(component, f) * f
    };
    let mut sum = g(l0) + g(l1);
    for i in 1..n {
        sum += g(l0 + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    sum * h / 3.0
}

#[cfg(test)]
mod tests {
    use super::*;

    /// railway-data.md §1.1: theoretical RMS over 2–200 m 1.22 / 0.67 / 0.52 / 0.34 mm, over 2–120 m
    /// 0.72 / 0.53 / 0.45 / 0.33 mm (vertical, alignment, cross-level, gauge). Tolerance 2% (the sheet rounds to 0.01 mm).
    #[test]
    fn chinese_spectrum_rms_matches_the_data_sheet() {
        let wide = Band::wavelengths(2.0, 200.0).unwrap();
        let narrow = Band::wavelengths(2.0, 120.0).unwrap();
        let expected = [(1.22, 0.72), (0.67, 0.53), (0.52, 0.45), (0.34, 0.33)];
        for (c, (w, n)) in Component::ALL.iter().zip(expected) {
            let rw = variance(&ChineseBallastless, *c, &wide).sqrt() * 1e3;
            let rn = variance(&ChineseBallastless, *c, &narrow).sqrt() * 1e3;
            assert!((rw / w - 1.0).abs() < 0.02, "{c:?} 2–200 m: {rw} mm vs {w}");
            assert!((rn / n - 1.0).abs() < 0.02, "{c:?} 2–120 m: {rn} mm vs {n}");
        }
    }

    /// railway-data.md §1.2: RMS over 2–200 m, low 3.26 / 2.36 mm, high 5.33 / 4.02 mm (vertical / alignment).
    #[test]
    fn german_spectrum_rms_matches_the_data_sheet() {
        let band = Band::default();
        for (level, v, a) in [(German::Low, 3.26, 2.36), (German::High, 5.33, 4.02)] {
            let rv = variance(&level, Component::Vertical, &band).sqrt() * 1e3;
            let ra = variance(&level, Component::Alignment, &band).sqrt() * 1e3;
            assert!((rv / v - 1.0).abs() < 0.02, "{level:?} vertical {rv} mm vs {v}");
            assert!((ra / a - 1.0).abs() < 0.02, "{level:?} alignment {ra} mm vs {a}");
        }
    }

    #[test]
    fn the_chinese_spectrum_is_continuous_at_its_breakpoints() {
        for (c, p) in Component::ALL.iter().zip(CHINESE.iter()) {
            for &b in p.breaks {
                let (lo, hi) =
                    (ChineseBallastless.psd(*c, b * (1.0 - 1e-9)), ChineseBallastless.psd(*c, b * (1.0 + 1e-9)));
                assert!((lo / hi - 1.0).abs() < 0.005, "{c:?} at {b}: {lo} vs {hi}");
            }
        }
    }

    #[test]
    fn an_empty_band_is_rejected() {
        assert!(Band::wavelengths(2.0, 2.0).unwrap_err().to_string().contains("empty"));
        assert!(Band::wavelengths(-1.0, 200.0).is_err());
    }
}
