//! Contact geometry from real profiles: a rigid wheelset with both wheels on their rails, tabulated against its
//! lateral displacement y (track frame, +y left), and each wheel's contact over lateral displacement and roll
//! ([`contact_grid`]) for rails that move on their own.
//!
//! Placement (railway-data.md §2, §4): the profiles are given for one side with their lateral coordinate towards the
//! track centre and z down ([`crate::profile`]); the rail must already carry its cant (the benchmark UIC60 does, 1:40).
//! The rail's gauge point, 14 mm below the top of rail on the gauge side, sits at half the gauge from the track centre;
//! the wheel's flange back sits at half the back-to-back distance, and the wheel radius at the tread datum (the
//! profile origin, `datum_to_flange_back` inside the flange back; 70 mm for S1002) is r0. The right side mirrors the
//! left.
//!
//! Contact search: for a roll angle φ, a wheel point at lateral η from the wheelset centre and radius r0 + z_w lies at
//! Y = y + η·cos φ + (r0 + z_w)·sin φ, Z = z_c + η·sin φ − (r0 + z_w)·cos φ; its gap to the rail surface is
//! Z − Z_rail(Y), minimised over a 0.1 mm grid of the wheel profile (one contact point per wheel: the minimum; tread and
//! flange two-point contact is not split). The roll φ that lets both wheels touch solves gap_L(φ) = gap_R(φ) (the
//! left gap grows with φ, the right one shrinks) by bisection; then z_c = −gap. At each contact point: rolling radius
//! r0 + z_w, contact angle δ = atan(dz_rail/du) (u towards the track centre, z down: positive where the contact normal
//! on the wheel tilts towards the flange, as in [`crate::creepage`]; ≈ 1/40 on the tread), and the transverse curvatures
//! of wheel and rail (least-squares parabola over ±2 mm, κ = z″/(1 + z′²)^{3/2}).

use crate::error::{WheelRailError, positive};
use crate::profile::{Profile, ProfileKind};

/// A wheelset's profiles on its track.
#[derive(Debug, Clone)]
pub struct ProfilePair {
    /// Wheel profile.
    pub wheel: Profile,
    /// Rail profile, canted: the benchmark UIC60 file already is; for an upright profile use
    /// [`Profile::rotated`] with atan(1/40).
    pub rail: Profile,
    /// Track gauge [m] (1.435).
    pub gauge: f64,
    /// Back-to-back distance of the wheels [m] (1.360).
    pub back_to_back: f64,
    /// Distance from the flange back to the tread datum, the wheel profile's origin [m] (S1002: 0.070).
    pub datum_to_flange_back: f64,
    /// Wheel radius at the tread datum [m] (0.46).
    pub nominal_radius: f64,
}

impl ProfilePair {
    /// The Manchester-benchmark S1002 wheel and UIC60 rail (already canted 1:40) read from `dir`
    /// (`MBench_S1002_v3.prw`, `MBench_UIC60_v3.prr`), on 1435 mm gauge with 1360 mm back-to-back, the S1002 tread datum
    /// 70 mm from the flange back, wheel radius 0.46 m (Table 1) — railway-data.md §2's documented stand-in for LMA on
    /// CHN60.
    pub fn manchester_benchmark(dir: &std::path::Path) -> Result<Self, WheelRailError> {
        Ok(Self {
            wheel: Profile::read(&dir.join("MBench_S1002_v3.prw"))?,
            rail: Profile::read(&dir.join("MBench_UIC60_v3.prr"))?,
            gauge: 1.435,
            back_to_back: 1.360,
            datum_to_flange_back: 0.070,
            nominal_radius: 0.46,
        })
    }
}

impl ProfilePair {
    /// [`Self::manchester_benchmark`] from the copies of the two profile files built into this crate (so an FMU
    /// needs no files beside it).
    pub fn manchester_benchmark_embedded() -> Result<Self, WheelRailError> {
        Ok(Self {
            wheel: Profile::parse_simpack(include_str!("../data/profiles/MBench_S1002_v3.prw"), "MBench_S1002_v3.prw")?,
            rail: Profile::parse_simpack(include_str!("../data/profiles/MBench_UIC60_v3.prr"), "MBench_UIC60_v3.prr")?,
            gauge: 1.435,
            back_to_back: 1.360,
            datum_to_flange_back: 0.070,
            nominal_radius: 0.46,
        })
    }
}

/// One wheel's contact in a table row.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelContact {
    /// Lateral position of the contact point in the track [m] (+y left).
    pub track_position: f64,
    /// Lateral position on the wheel profile (profile coordinate, towards the flange) [m].
    pub wheel_coordinate: f64,
    /// Rolling radius [m].
    pub rolling_radius: f64,
    /// Contact angle [rad], positive where the normal on the wheel tilts towards its flange (the track centre).
    pub contact_angle: f64,
    /// Wheel transverse curvature [1/m], positive convex towards the rail.
    pub wheel_curvature: f64,
    /// Rail transverse curvature [1/m], positive convex (a crown).
    pub rail_curvature: f64,
}

/// One row of the contact table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactRow {
    /// Wheelset lateral displacement [m].
    pub lateral: f64,
    /// Wheelset roll angle [rad].
    pub roll: f64,
    /// Height of the wheelset centre above the z = 0 level of the rail profiles [m].
    pub centre_height: f64,
    /// Left wheel.
    pub left: WheelContact,
    /// Right wheel.
    pub right: WheelContact,
}

impl ContactRow {
    /// Rolling-radius difference r_L − r_R [m].
    pub fn radius_difference(&self) -> f64 {
        self.left.rolling_radius - self.right.rolling_radius
    }
}

/// Where the rail's gauge point is: its profile coordinate [m].
fn gauge_point(rail: &Profile) -> Result<f64, WheelRailError> {
    let top = rail.points().map(|p| p.1).fold(f64::INFINITY, f64::min);
    let target = top + 0.014;
    let pts: Vec<(f64, f64)> = rail.points().collect();
    // The gauge side is towards +y (the flange side): the last crossing of z = top + 14 mm.
    for w in pts.windows(2).rev() {
        let ((y0, z0), (y1, z1)) = (w[0], w[1]);
        if (z0 - target) * (z1 - target) <= 0.0 && z1 != z0 {
            return Ok(y0 + (target - z0) * (y1 - y0) / (z1 - z0));
        }
    }
    Err(WheelRailError::File {
        path: "rail profile".into(),
        why: format!("no gauge point: the profile does not reach 14 mm below its top ({top} m) on the gauge side"),
    })
}

struct Placed<'a> {
    pair: &'a ProfilePair,
    /// Track position of the wheel profile origin, left side [m] (from the wheelset centre).
    wheel_origin: f64,
    /// Track position of the rail profile origin, left side [m].
    rail_origin: f64,
    /// Wheel profile coordinates of the search grid.
    grid: Vec<f64>,
}

impl<'a> Placed<'a> {
    fn new(pair: &'a ProfilePair) -> Result<Self, WheelRailError> {
        positive("gauge [m]", pair.gauge)?;
        positive("back-to-back distance [m]", pair.back_to_back)?;
        positive("wheel radius at the tread datum [m]", pair.nominal_radius)?;
        if pair.wheel.kind != ProfileKind::Wheel || pair.rail.kind != ProfileKind::Rail {
            return Err(WheelRailError::InvalidParameter {
                name: "profile kinds (wheel, rail)",
                value: f64::NAN,
                range: "a wheel and a rail",
            });
        }
        let (lo, hi) = pair.wheel.range();
        let n = ((hi - lo) / 1e-4).floor() as usize;
        Ok(Self {
            pair,
            wheel_origin: 0.5 * pair.back_to_back + pair.datum_to_flange_back,
            rail_origin: 0.5 * pair.gauge + gauge_point(&pair.rail)?,
            grid: (0..=n).map(|i| lo + i as f64 * 1e-4).collect(),
        })
    }

    /// Minimum gap and the wheel coordinate where it occurs, for side s (+1 left) at lateral y, roll φ, z_c = 0.
    fn gap(&self, s: f64, y: f64, phi: f64) -> Option<(f64, f64)> {
        let (sin, cos) = phi.sin_cos();
        let r0 = self.pair.nominal_radius;
        let mut best: Option<(f64, f64)> = None;
        for &u in &self.grid {
            let Some(zw) = self.pair.wheel.z_at(u) else { continue };
            // Lateral from the wheelset centre, mirrored for the right side.
            let eta = s * (self.wheel_origin - u);
            let radius = r0 + zw;
            let track_y = y + eta * cos + radius * sin;
            let height = eta * sin - radius * cos;
            let rail_u = self.rail_origin - s * track_y;
            let Some(zr) = self.pair.rail.z_at(rail_u) else { continue };
            let g = height - (-zr);
            if best.is_none_or(|b| g < b.0) {
                best = Some((g, u));
            }
        }
        best
    }

    fn contact(&self, s: f64, y: f64, phi: f64, u: f64) -> WheelContact {
        let (sin, cos) = phi.sin_cos();
        let zw = self.pair.wheel.z_at(u).unwrap_or(0.0);
        let radius = self.pair.nominal_radius + zw;
        let eta = s * (self.wheel_origin - u);
        let track_y = y + eta * cos + radius * sin;
        let rail_u = self.rail_origin - s * track_y;
        let (rail_slope, rail_second) = self.pair.rail.local_shape(rail_u, 2e-3);
        let (wheel_slope, wheel_second) = self.pair.wheel.local_shape(u, 2e-3);
        let curvature = |slope: f64, second: f64| second / (1.0 + slope * slope).powf(1.5);
        WheelContact {
            track_position: track_y,
            wheel_coordinate: u,
            rolling_radius: radius,
            contact_angle: rail_slope.atan(),
            wheel_curvature: -curvature(wheel_slope, wheel_second),
            rail_curvature: curvature(rail_slope, rail_second),
        }
    }
}

/// One wheel's contact at a given lateral displacement `y` [m] and roll `roll` [rad] of the wheelset relative to its
/// rails, and the vertical clearance [m] left at that pose with the wheelset centre at the z = 0 level of the rail
/// profiles (negative: the wheel would sink into the rail by that much) — the entry of a table over (y, φ) for a track
/// whose rails move and roll on their own.
pub fn wheel_contact(
    pair: &ProfilePair,
    side: crate::creepage::Side,
    y: f64,
    roll: f64,
) -> Result<(WheelContact, f64), WheelRailError> {
    let placed = Placed::new(pair)?;
    let s = side.sign();
    let (gap, u) = placed.gap(s, y, roll).ok_or(WheelRailError::InvalidParameter {
        name: "wheelset lateral displacement [m]",
        value: y,
        range: "where the wheel lies over its rail",
    })?;
    Ok((placed.contact(s, y, roll, u), gap))
}

/// The (left, right) wheels' contact and clearance [m] at one lateral displacement and roll.
pub type WheelPairContact = [(WheelContact, f64); 2];

/// A table over lateral displacement and roll: `grid[i][j]` is the (left, right) contact and clearance at
/// `lateral[i]`, `roll[j]` ([`wheel_contact`]).
pub fn contact_grid(
    pair: &ProfilePair,
    lateral: &[f64],
    roll: &[f64],
) -> Result<Vec<Vec<WheelPairContact>>, WheelRailError> {
    use crate::creepage::Side;
    lateral
        .iter()
        .map(|&y| {
            roll.iter()
                .map(|&phi| Ok([wheel_contact(pair, Side::Left, y, phi)?, wheel_contact(pair, Side::Right, y, phi)?]))
                .collect()
        })
        .collect()
}

/// The contact table for lateral displacements from −`y_max` to `y_max` [m] in steps of `step` [m].
pub fn contact_table(pair: &ProfilePair, y_max: f64, step: f64) -> Result<Vec<ContactRow>, WheelRailError> {
    positive("table half range [m]", y_max)?;
    positive("table step [m]", step)?;
    let placed = Placed::new(pair)?;
    let n = (y_max / step).round() as i64;
    let mut rows = Vec::with_capacity(2 * n as usize + 1);
    for k in -n..=n {
        let y = k as f64 * step;
        // (left − right minimum gap [m], left and right (gap [m], wheel coordinate [m]))
        type Difference = (f64, (f64, f64), (f64, f64));
        let difference = |phi: f64| -> Result<Difference, WheelRailError> {
            let miss = || WheelRailError::InvalidParameter {
                name: "wheelset lateral displacement [m]",
                value: y,
                range: "where both wheels lie over their rails",
            };
            let l = placed.gap(1.0, y, phi).ok_or_else(miss)?;
            let r = placed.gap(-1.0, y, phi).ok_or_else(miss)?;
            Ok((l.0 - r.0, l, r))
        };
        let (mut lo, mut hi) = (-0.05, 0.05);
        if difference(lo)?.0 > 0.0 || difference(hi)?.0 < 0.0 {
            return Err(WheelRailError::InvalidParameter {
                name: "wheelset lateral displacement [m]",
                value: y,
                range: "a displacement where a roll of ±0.05 rad brings both wheels onto their rails",
            });
        }
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if difference(mid)?.0 > 0.0 { hi = mid } else { lo = mid }
        }
        let phi = 0.5 * (lo + hi);
        let (_, l, r) = difference(phi)?;
        rows.push(ContactRow {
            lateral: y,
            roll: phi,
            centre_height: -l.0,
            left: placed.contact(1.0, y, phi, l.1),
            right: placed.contact(-1.0, y, phi, r.1),
        });
    }
    Ok(rows)
}

#[cfg(test)]
mod embedded_tests {
    use super::*;

    #[test]
    fn the_embedded_profiles_are_the_files() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("data/profiles");
        let a = ProfilePair::manchester_benchmark(&dir).unwrap();
        let b = ProfilePair::manchester_benchmark_embedded().unwrap();
        assert!(a.wheel.points().eq(b.wheel.points()) && a.rail.points().eq(b.rail.points()));
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    pub(crate) fn benchmark_pair() -> ProfilePair {
        ProfilePair::manchester_benchmark(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("data/profiles"))
            .unwrap()
    }

    /// S1002 on UIC60 1:40, 1435 mm gauge, 1360 mm back-to-back: symmetric for the centred wheelset, rolling-radius
    /// difference growing monotonically with the lateral displacement until flange contact.
    #[test]
    fn s1002_on_uic60_tables_are_symmetric_and_monotone_until_flange_contact() {
        let rows = contact_table(&benchmark_pair(), 0.010, 0.0005).unwrap();
        let centre = rows.iter().find(|r| r.lateral == 0.0).unwrap();
        assert!(centre.radius_difference().abs() < 1e-9, "Δr(0) = {}", centre.radius_difference());
        assert!(centre.roll.abs() < 1e-9);
        assert!((centre.left.contact_angle - centre.right.contact_angle).abs() < 1e-9);
        assert!((centre.left.track_position + centre.right.track_position).abs() < 1e-9);
        for (a, b) in rows.iter().zip(rows.iter().rev()) {
            assert!(
                (a.radius_difference() + b.radius_difference()).abs() < 1e-9,
                "antisymmetric Δr at y = {}",
                a.lateral
            );
        }
        let mut previous = 0.0;
        for r in rows.iter().filter(|r| r.lateral >= 0.0) {
            if r.left.contact_angle > 0.6 {
                break; // flange contact
            }
            assert!(
                r.radius_difference() >= previous - 1e-7,
                "Δr falls at y = {}: {} < {previous}",
                r.lateral,
                r.radius_difference()
            );
            previous = r.radius_difference();
        }
        assert!(previous > 0.0);
    }

    /// Over (y, φ): the right wheel at (−y, −φ) mirrors the left at (y, φ), and at the rigid-wheelset roll of the
    /// one-dimensional table both clearances agree with its centre height.
    #[test]
    fn the_lateral_and_roll_grid_is_mirror_symmetric_and_matches_the_table() {
        let pair = benchmark_pair();
        let ys = [-0.004, 0.0, 0.004];
        let rolls = [-0.002, 0.0, 0.002];
        let grid = contact_grid(&pair, &ys, &rolls).unwrap();
        for i in 0..3 {
            for j in 0..3 {
                let (left, gl) = grid[i][j][0];
                let (right, gr) = grid[2 - i][2 - j][1];
                assert!((left.rolling_radius - right.rolling_radius).abs() < 1e-12);
                assert!((left.track_position + right.track_position).abs() < 1e-12);
                assert!((gl - gr).abs() < 1e-12);
            }
        }
        let rows = contact_table(&pair, 0.004, 0.004).unwrap();
        let row = rows.last().unwrap();
        let (l, gl) = wheel_contact(&pair, crate::creepage::Side::Left, row.lateral, row.roll).unwrap();
        let (_, gr) = wheel_contact(&pair, crate::creepage::Side::Right, row.lateral, row.roll).unwrap();
        assert!((gl + row.centre_height).abs() < 1e-12 && (gr + row.centre_height).abs() < 1e-9);
        assert!((l.rolling_radius - row.left.rolling_radius).abs() < 1e-12);
    }
}
