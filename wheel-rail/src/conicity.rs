//! Equivalent conicity from a rolling-radius-difference function Δr(y), following EN 15302.
//!
//! The kinematic (Klingel) motion of a free wheelset, y″ = −Δr(y)/(2·b0·r0) along the track, is periodic; a cone of
//! conicity γ gives the wavelength L = 2π·√(b0·r0/γ). EN 15302 defines the equivalent conicity at amplitude ŷ as the
//! conicity of the cone with the same wavelength as the real profiles' motion of amplitude ŷ:
//! γe(ŷ) = b0·r0·(2π/L(ŷ))². [`by_integration`] integrates the motion with the tabulated Δr (classical RK4, 4000
//! steps per half wavelength) and measures half a wavelength (y′ from 0 back to 0); b0·r0 cancels from γe.
//! [`by_harmonic_linearisation`] is the describing-function estimate γe = (1/(2πŷ))·∫₀^{2π} Δr(ŷ·sin θ)·sin θ dθ,
//! which equals the cone's γ for a linear Δr and is shown beside it for comparison.

use crate::contact_table::ContactRow;
use crate::error::{WheelRailError, positive};

/// Δr(y) by linear interpolation in a contact table (sorted by lateral displacement).
pub fn radius_difference(rows: &[ContactRow], y: f64) -> Option<f64> {
    let (first, last) = (rows.first()?, rows.last()?);
    if y < first.lateral || y > last.lateral {
        return None;
    }
    let i = rows.partition_point(|r| r.lateral <= y).clamp(1, rows.len() - 1);
    let (a, b) = (&rows[i - 1], &rows[i]);
    let w = (y - a.lateral) / (b.lateral - a.lateral);
    Some(a.radius_difference() + w * (b.radius_difference() - a.radius_difference()))
}

fn check_amplitude(rows: &[ContactRow], amplitude: f64) -> Result<(), WheelRailError> {
    positive("conicity amplitude ŷ [m]", amplitude)?;
    let reach = rows.first().map(|r| -r.lateral).unwrap_or(0.0).min(rows.last().map(|r| r.lateral).unwrap_or(0.0));
    if amplitude > reach {
        return Err(WheelRailError::InvalidParameter {
            name: "conicity amplitude ŷ [m]",
            value: amplitude,
            range: "within the contact table's lateral range",
        });
    }
    Ok(())
}

/// EN 15302 equivalent conicity at amplitude `amplitude` [m] by integrating the kinematic motion.
pub fn by_integration(rows: &[ContactRow], amplitude: f64) -> Result<f64, WheelRailError> {
    check_amplitude(rows, amplitude)?;
    let (b0, r0) = (0.75, 0.46); // cancel from γe; any positive values give the same result
    let accel = |y: f64| -radius_difference(rows, y.clamp(-amplitude, amplitude)).unwrap_or(0.0) / (2.0 * b0 * r0);
    // Guess the half wavelength from the secant conicity, then integrate with 4000 steps over it.
    let secant = (radius_difference(rows, amplitude).unwrap_or(0.0) / (2.0 * amplitude)).max(1e-6);
    let guess = std::f64::consts::PI * (b0 * r0 / secant).sqrt();
    let h = guess / 4000.0;
    let (mut y, mut v, mut s) = (amplitude, 0.0, 0.0);
    for _ in 0..400_000 {
        let (k1y, k1v) = (v, accel(y));
        let (k2y, k2v) = (v + 0.5 * h * k1v, accel(y + 0.5 * h * k1y));
        let (k3y, k3v) = (v + 0.5 * h * k2v, accel(y + 0.5 * h * k2y));
        let (k4y, k4v) = (v + h * k3v, accel(y + h * k3y));
        let (ny, nv) =
            (y + h / 6.0 * (k1y + 2.0 * k2y + 2.0 * k3y + k4y), v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v));
        if v < 0.0 && nv >= 0.0 {
            // y′ back to zero: half a wavelength; interpolate the crossing within the step.
            let half = s + h * (-v) / (nv - v);
            let wavelength = 2.0 * half;
            return Ok(b0 * r0 * (2.0 * std::f64::consts::PI / wavelength).powi(2));
        }
        (y, v, s) = (ny, nv, s + h);
    }
    Err(WheelRailError::InvalidParameter {
        name: "conicity amplitude ŷ [m]",
        value: amplitude,
        range: "one where Δr turns the wheelset back (no kinematic oscillation was found)",
    })
}

/// The describing-function estimate of the equivalent conicity at `amplitude` [m] (Simpson's rule, 720 intervals).
pub fn by_harmonic_linearisation(rows: &[ContactRow], amplitude: f64) -> Result<f64, WheelRailError> {
    check_amplitude(rows, amplitude)?;
    let n = 720;
    let h = 2.0 * std::f64::consts::PI / n as f64;
    let f = |t: f64| radius_difference(rows, amplitude * t.sin()).unwrap_or(0.0) * t.sin();
    let mut sum = f(0.0) + f(2.0 * std::f64::consts::PI);
    for i in 1..n {
        sum += f(i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    Ok(sum * h / 3.0 / (2.0 * std::f64::consts::PI * amplitude))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact_table::{WheelContact, contact_table, tests::benchmark_pair};

    fn cone(gamma: f64) -> Vec<ContactRow> {
        let wheel = |r: f64| WheelContact {
            track_position: 0.0,
            wheel_coordinate: 0.0,
            rolling_radius: r,
            contact_angle: 0.0,
            wheel_curvature: 0.0,
            rail_curvature: 0.0,
        };
        (-100..=100)
            .map(|k| {
                let y = k as f64 * 1e-4;
                ContactRow {
                    lateral: y,
                    roll: 0.0,
                    centre_height: 0.0,
                    left: wheel(0.46 + gamma * y),
                    right: wheel(0.46 - gamma * y),
                }
            })
            .collect()
    }

    /// A cone of conicity 0.2: both methods return 0.2 (Klingel's closed form) within 1e-4 relative.
    #[test]
    fn a_cone_has_its_own_conicity() {
        let rows = cone(0.2);
        for a in [0.001, 0.003, 0.006] {
            let gi = by_integration(&rows, a).unwrap();
            let gh = by_harmonic_linearisation(&rows, a).unwrap();
            assert!((gi / 0.2 - 1.0).abs() < 1e-4, "integration {gi} at {a}");
            assert!((gh / 0.2 - 1.0).abs() < 1e-4, "harmonic {gh} at {a}");
        }
        assert!(by_integration(&rows, 0.02).unwrap_err().to_string().contains("range"));
    }

    /// S1002 / UIC60 1:40, 1435 mm gauge, 1360 mm back-to-back: the EN 15302 conicity at amplitudes 1–6 mm, written to
    /// docs/equivalent-conicity.md with `UPDATE_DOCS=1`. The plausibility band 0.05–0.5 at 3 mm is the range of new
    /// S1002 wheels on 1:40 rails in service; a sign or scale error in the contact search lands outside it.
    #[test]
    fn s1002_on_uic60_equivalent_conicity_report() {
        let rows = contact_table(&benchmark_pair(), 0.010, 0.0001).unwrap();
        let mut table = String::from(
            "| amplitude ŷ [mm] | γe, EN 15302 integration [1] | γe, harmonic linearisation [1] | Δr(ŷ) [mm] |\n|---|---|---|---|\n",
        );
        let mut at3 = 0.0;
        for a_mm in [1.0, 2.0, 3.0, 4.0, 5.0, 6.0] {
            let a = a_mm * 1e-3;
            let gi = by_integration(&rows, a).unwrap();
            let gh = by_harmonic_linearisation(&rows, a).unwrap();
            if a_mm == 3.0 {
                at3 = gi;
            }
            table +=
                &format!("| {a_mm:.0} | {gi:.4} | {gh:.4} | {:.4} |\n", radius_difference(&rows, a).unwrap() * 1e3);
        }
        let report = format!(
            "# Equivalent conicity of S1002 on UIC60 1:40\n\nWritten by `UPDATE_DOCS=1 cargo test -p wheel-rail conicity` \
(wheel-rail/src/conicity.rs) from the Manchester-benchmark profiles in `wheel-rail/data/profiles` (S1002 wheel, UIC60 rail \
already canted 1:40), gauge 1435 mm, back-to-back 1360 mm, wheel radius 0.46 m at the tread datum (70 mm from the flange \
back); contact table every 0.1 mm of lateral displacement, one contact point per wheel.\n\n{table}"
        );
        println!("{report}");
        if std::env::var_os("UPDATE_DOCS").is_some() {
            let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/equivalent-conicity.md");
            std::fs::write(path, &report).unwrap();
        }
        assert!(at3 > 0.05 && at3 < 0.5, "γe(3 mm) = {at3}");
    }
}
