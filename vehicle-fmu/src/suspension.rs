//! Primary and secondary suspension as connectors between attachment points of two bodies.
//!
//! Kinematics (small rotations, track frame): a point p (body frame, relative to the body's centre of gravity) moves by
//! u(p) = r + θ × p with θ = (roll, pitch, yaw); for a wheelset the spin slot does not move the axle boxes (they sit on
//! bearings), so θ = (roll, 0, yaw). A connector's elongation is d = u_upper(p_upper) − u_lower(p_lower), per axis; the
//! force F = F_s(d) + F_d(ḋ) ([`crate::characteristic`]) acts as −F at the upper point and +F at the lower point, and its
//! moment p × F enters the rotational equations. With linear laws the stiffness matrix is Jᵀ·diag(k)·J, symmetric
//! (checked in the tests of [`crate::vehicle`]).
//!
//! Layout (railway-data.md §2; Table 1 values per axle box and per air spring):
//! - primary: one connector per axle box (8), at ±`primary_half_spacing`, wheelset-centre height, kx/ky/kz + cx/cy/cz;
//! - air springs: two per bogie, at ±`secondary_half_spacing`, from `secondary_bottom_height` on the bogie to
//!   `secondary_top_height` on the car body: kx/ky/kz and the lateral damping cy;
//! - secondary vertical dampers: two per bogie at ±`vertical_damper_half_spacing` (cz);
//! - yaw dampers: two per bogie, longitudinal, at ±`yaw_damper_half_spacing` (cx, linear or the generic EMU curve);
//! - lateral bump stop: one per bogie at the pivot, a dead band of ±`lateral_stop_clearance`;
//! - anti-roll bar: one per bogie, a torsion spring on the roll difference of car body and bogie.

use crate::characteristic::{DamperLaw, SpringLaw, generic_yaw_damper_curve};
use crate::dof::{Body, Pose};
use crate::params::VehicleParams;

/// A three-direction spring–damper between two bodies.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Connector {
    /// Name for reports, e.g. `primary.wheelset1.left`.
    pub name: String,
    /// Upper body (car body or bogie frame).
    pub upper: Body,
    /// Lower body (bogie frame or wheelset).
    pub lower: Body,
    /// Attachment on the upper body, relative to its centre of gravity [m].
    pub p_upper: [f64; 3],
    /// Attachment on the lower body, relative to its centre of gravity [m].
    pub p_lower: [f64; 3],
    /// Spring laws along x, y, z.
    pub spring: [SpringLaw; 3],
    /// Damper laws along x, y, z.
    pub damper: [DamperLaw; 3],
}

/// A torsion spring on the roll angle difference of two bodies (anti-roll bar).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RollBar {
    /// Upper body.
    pub upper: Body,
    /// Lower body.
    pub lower: Body,
    /// Torsional stiffness [N·m/rad].
    pub k: f64,
}

/// All suspension elements of the vehicle.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Suspension {
    /// Spring–damper connectors.
    pub connectors: Vec<Connector>,
    /// Anti-roll bars.
    pub roll_bars: Vec<RollBar>,
}

/// Nominal centre-of-gravity positions in the vehicle frame (origin at the car-body centre, at rail-top level) [m].
pub fn nominal_positions(p: &VehicleParams) -> [[f64; 3]; 7] {
    let xb = p.bogie_distance / 2.0;
    let xa = p.axle_distance / 2.0;
    [
        [0.0, 0.0, p.carbody_cg_height],
        [xb, 0.0, p.bogie_cg_height],
        [-xb, 0.0, p.bogie_cg_height],
        [xb + xa, 0.0, p.wheel_radius],
        [xb - xa, 0.0, p.wheel_radius],
        [-xb + xa, 0.0, p.wheel_radius],
        [-xb - xa, 0.0, p.wheel_radius],
    ]
}

fn linear_spring(k: f64) -> SpringLaw {
    if k > 0.0 { SpringLaw::Linear { k } } else { SpringLaw::None }
}

fn linear_damper(c: f64) -> DamperLaw {
    if c > 0.0 { DamperLaw::Linear { c } } else { DamperLaw::None }
}

/// A connector whose two ends sit at the given absolute (vehicle-frame) points.
fn connector(name: String, upper: Body, lower: Body, at_upper: [f64; 3], at_lower: [f64; 3], pos: &[[f64; 3]; 7],
    spring: [SpringLaw; 3], damper: [DamperLaw; 3]) -> Connector {
    let rel = |b: Body, a: [f64; 3]| {
        let c = pos[b.index()];
        [a[0] - c[0], a[1] - c[1], a[2] - c[2]]
    };
    Connector { name, upper, lower, p_upper: rel(upper, at_upper), p_lower: rel(lower, at_lower), spring, damper }
}

impl Suspension {
    /// The CRH3 suspension of [`VehicleParams`].
    pub fn new(p: &VehicleParams) -> Self {
        let pos = nominal_positions(p);
        let mut connectors = Vec::new();
        let sides = [(1.0, "left"), (-1.0, "right")];
        for ws in Body::WHEELSETS {
            let bogie = ws.bogie().unwrap_or(Body::Bogie1);
            let x = pos[ws.index()][0];
            for (s, side) in sides {
                let at = [x, s * p.primary_half_spacing, p.wheel_radius];
                connectors.push(connector(
                    format!("primary.{}.{side}", ws.name()),
                    bogie,
                    ws,
                    at,
                    at,
                    &pos,
                    [linear_spring(p.primary_kx), linear_spring(p.primary_ky), linear_spring(p.primary_kz)],
                    [linear_damper(p.primary_cx), linear_damper(p.primary_cy), linear_damper(p.primary_cz)],
                ));
            }
        }
        let yaw_law = || {
            if p.yaw_damper_curve == 1 { generic_yaw_damper_curve() } else { linear_damper(p.secondary_cx) }
        };
        for bogie in Body::BOGIES {
            let x = pos[bogie.index()][0];
            let (top, bottom) = (p.secondary_top_height, p.secondary_bottom_height);
            for (s, side) in sides {
                let y = s * p.secondary_half_spacing;
                connectors.push(connector(
                    format!("air_spring.{}.{side}", bogie.name()),
                    Body::CarBody,
                    bogie,
                    [x, y, top],
                    [x, y, bottom],
                    &pos,
                    [linear_spring(p.secondary_kx), linear_spring(p.secondary_ky), linear_spring(p.secondary_kz)],
                    [DamperLaw::None, linear_damper(p.secondary_cy), DamperLaw::None],
                ));
                let y = s * p.vertical_damper_half_spacing;
                connectors.push(connector(
                    format!("vertical_damper.{}.{side}", bogie.name()),
                    Body::CarBody,
                    bogie,
                    [x, y, top],
                    [x, y, bottom],
                    &pos,
                    [SpringLaw::None, SpringLaw::None, SpringLaw::None],
                    [DamperLaw::None, DamperLaw::None, linear_damper(p.secondary_cz)],
                ));
                let y = s * p.yaw_damper_half_spacing;
                connectors.push(connector(
                    format!("yaw_damper.{}.{side}", bogie.name()),
                    Body::CarBody,
                    bogie,
                    [x, y, bottom],
                    [x, y, bottom],
                    &pos,
                    [SpringLaw::None, SpringLaw::None, SpringLaw::None],
                    [yaw_law(), DamperLaw::None, DamperLaw::None],
                ));
            }
            if p.lateral_stop_stiffness > 0.0 {
                connectors.push(connector(
                    format!("lateral_stop.{}", bogie.name()),
                    Body::CarBody,
                    bogie,
                    [x, 0.0, p.secondary_bottom_height],
                    [x, 0.0, p.secondary_bottom_height],
                    &pos,
                    [
                        SpringLaw::None,
                        SpringLaw::DeadBand { clearance: p.lateral_stop_clearance, k: p.lateral_stop_stiffness },
                        SpringLaw::None,
                    ],
                    [DamperLaw::None, DamperLaw::None, DamperLaw::None],
                ));
            }
        }
        let roll_bars = if p.anti_roll_stiffness > 0.0 {
            Body::BOGIES.iter().map(|&b| RollBar { upper: Body::CarBody, lower: b, k: p.anti_roll_stiffness }).collect()
        } else {
            Vec::new()
        };
        Self { connectors, roll_bars }
    }

    /// A copy with every law replaced by a linear one of its largest tangent slope: the stiffest the suspension can
    /// get, used to bound the stable step.
    pub fn stiffest(&self) -> Self {
        let mut s = self.clone();
        for c in &mut s.connectors {
            for law in &mut c.spring {
                *law = linear_spring(law.max_stiffness());
            }
            for law in &mut c.damper {
                *law = linear_damper(law.max_damping());
            }
        }
        s
    }

    /// Add the suspension's generalized forces for poses `q` and rates `v` to `f`.
    #[inline]
    pub fn add_forces(&self, q: &Pose, v: &Pose, f: &mut Pose) {
        for c in &self.connectors {
            let (u, l) = (c.upper.index(), c.lower.index());
            let (wu, wl) = (c.upper.is_wheelset(), c.lower.is_wheelset());
            let du = point_motion(&q[u], &c.p_upper, wu);
            let dl = point_motion(&q[l], &c.p_lower, wl);
            let vu = point_motion(&v[u], &c.p_upper, wu);
            let vl = point_motion(&v[l], &c.p_lower, wl);
            let mut force = [0.0; 3];
            for k in 0..3 {
                force[k] = c.spring[k].force(du[k] - dl[k]) + c.damper[k].force(vu[k] - vl[k]);
            }
            apply(&mut f[u], [-force[0], -force[1], -force[2]], &c.p_upper, wu);
            apply(&mut f[l], force, &c.p_lower, wl);
        }
        for r in &self.roll_bars {
            let (u, l) = (r.upper.index(), r.lower.index());
            let m = r.k * (q[u][3] - q[l][3]);
            f[u][3] -= m;
            f[l][3] += m;
        }
    }
}

/// Displacement (or velocity) of body point `p` for pose (or rate) `q`: r + θ × p.
#[inline(always)]
pub fn point_motion(q: &[f64; 6], p: &[f64; 3], wheelset: bool) -> [f64; 3] {
    let (rx, ry, rz) = (q[3], if wheelset { 0.0 } else { q[4] }, q[5]);
    [q[0] + ry * p[2] - rz * p[1], q[1] + rz * p[0] - rx * p[2], q[2] + rx * p[1] - ry * p[0]]
}

/// Add force `force` acting at body point `p` to the generalized force `f` (force and moment p × F).
#[inline(always)]
fn apply(f: &mut [f64; 6], force: [f64; 3], p: &[f64; 3], wheelset: bool) {
    f[0] += force[0];
    f[1] += force[1];
    f[2] += force[2];
    f[3] += p[1] * force[2] - p[2] * force[1];
    if !wheelset {
        f[4] += p[2] * force[0] - p[0] * force[2];
    }
    f[5] += p[0] * force[1] - p[1] * force[0];
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_crh3_layout_has_every_element() {
        let s = Suspension::new(&VehicleParams::default());
        let count = |prefix: &str| s.connectors.iter().filter(|c| c.name.starts_with(prefix)).count();
        assert_eq!(count("primary."), 8);
        assert_eq!(count("air_spring."), 4);
        assert_eq!(count("vertical_damper."), 4);
        assert_eq!(count("yaw_damper."), 4);
        assert_eq!(count("lateral_stop."), 2);
        assert_eq!(s.roll_bars.len(), 2);
    }

    #[test]
    fn a_pure_bogie_lift_loads_every_primary_spring_equally() {
        let p = VehicleParams::default();
        let s = Suspension::new(&p);
        let mut q = [[0.0; 6]; 7];
        q[Body::Bogie1.index()][2] = 0.01;
        let mut f = [[0.0; 6]; 7];
        s.add_forces(&q, &[[0.0; 6]; 7], &mut f);
        // Four axle boxes at 1.04e6 N/m, plus the air springs pulling the bogie up against the car body (−2 × 0.4e6).
        let expected = -(4.0 * p.primary_kz + 2.0 * p.secondary_kz) * 0.01;
        assert!((f[Body::Bogie1.index()][2] - expected).abs() < 1e-6);
        assert!((f[Body::Wheelset1.index()][2] - 2.0 * p.primary_kz * 0.01).abs() < 1e-6);
        assert!(f[Body::Bogie1.index()][4].abs() < 1e-6, "symmetric lift gives no pitch moment");
    }
}
