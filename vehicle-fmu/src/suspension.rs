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

/// A connector between the bodies `upper` and `lower`, each end given as (body, absolute vehicle-frame point).
fn connector(
    name: String,
    (upper, at_upper): (Body, [f64; 3]),
    (lower, at_lower): (Body, [f64; 3]),
    pos: &[[f64; 3]; 7],
    spring: [SpringLaw; 3],
    damper: [DamperLaw; 3],
) -> Connector {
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
                    (bogie, at),
                    (ws, at),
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
                    (Body::CarBody, [x, y, top]),
                    (bogie, [x, y, bottom]),
                    &pos,
                    [linear_spring(p.secondary_kx), linear_spring(p.secondary_ky), linear_spring(p.secondary_kz)],
                    [DamperLaw::None, linear_damper(p.secondary_cy), DamperLaw::None],
                ));
                let y = s * p.vertical_damper_half_spacing;
                connectors.push(connector(
                    format!("vertical_damper.{}.{side}", bogie.name()),
                    (Body::CarBody, [x, y, top]),
                    (bogie, [x, y, bottom]),
                    &pos,
                    [SpringLaw::None, SpringLaw::None, SpringLaw::None],
                    [DamperLaw::None, DamperLaw::None, linear_damper(p.secondary_cz)],
                ));
                let y = s * p.yaw_damper_half_spacing;
                connectors.push(connector(
                    format!("yaw_damper.{}.{side}", bogie.name()),
                    (Body::CarBody, [x, y, bottom]),
                    (bogie, [x, y, bottom]),
                    &pos,
                    [SpringLaw::None, SpringLaw::None, SpringLaw::None],
                    [yaw_law(), DamperLaw::None, DamperLaw::None],
                ));
            }
            if p.lateral_stop_stiffness > 0.0 {
                connectors.push(connector(
                    format!("lateral_stop.{}", bogie.name()),
                    (Body::CarBody, [x, 0.0, p.secondary_bottom_height]),
                    (bogie, [x, 0.0, p.secondary_bottom_height]),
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

    /// Add the suspension's generalized forces for poses `q` and rates `v` to `f`, connector by connector: the
    /// reference form of [`CompiledSuspension::add_forces`], which the tests compare it with.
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

/// One active direction of one connector, with its kinematic row: the elongation is d = J_u·q_u − J_l·q_l.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Element {
    j_upper: [f64; 6],
    j_lower: [f64; 6],
    law: ElementLaw,
    /// Elongation added before the spring law, d + d_ref (levelling: [`CompiledSuspension::shift_references`]) [m].
    d_ref: f64,
}

impl Element {
    /// The kinematic rows of the upper and the lower body (d = J_u·q_u − J_l·q_l).
    pub(crate) fn rows(&self) -> (&[f64; 6], &[f64; 6]) {
        (&self.j_upper, &self.j_lower)
    }

    /// The reference shift added to the elongation [m].
    pub(crate) fn d_ref(&self) -> f64 {
        self.d_ref
    }

    /// The force F = F_s(d) + F_d(ḋ) for elongation `d` (reference shift included) and its rate `dv`.
    #[inline(always)]
    pub(crate) fn force(&self, d: f64, dv: f64) -> f64 {
        match &self.law {
            ElementLaw::Linear { k, c } => k * d + c * dv,
            ElementLaw::General { spring, damper } => spring.force(d) + damper.force(dv),
        }
    }
}

/// A linear element along one axis: F = k·d + c·ḋ. Its kinematic rows have three non-zeros each — the translation
/// along the axis (coefficient 1) and two rotations (coefficients `a`, `b`; see [`kinematic_row`]) — so only those are
/// stored and the slot indices are constants of the axis.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
struct LinearElement {
    a_upper: f64,
    b_upper: f64,
    a_lower: f64,
    b_lower: f64,
    k: f64,
    c: f64,
}

/// The two rotation slots whose coefficients a kinematic row along `axis` carries: x → (pitch, yaw), y → (roll, yaw),
/// z → (roll, pitch).
const ROTATION_SLOTS: [(usize, usize); 3] = [(4, 5), (3, 5), (3, 4)];

/// Forces of the linear elements along axis `T` (rotation slots `R1`, `R2`) between two bodies.
#[inline(always)]
fn add_linear_axis<const T: usize, const R1: usize, const R2: usize>(
    elements: &[LinearElement],
    (qu, ql, vu, vl): (&[f64; 6], &[f64; 6], &[f64; 6], &[f64; 6]),
    fu: &mut [f64; 6],
    fl: &mut [f64; 6],
) {
    for e in elements {
        let d = (qu[T] + e.a_upper * qu[R1] + e.b_upper * qu[R2]) - (ql[T] + e.a_lower * ql[R1] + e.b_lower * ql[R2]);
        let dv = (vu[T] + e.a_upper * vu[R1] + e.b_upper * vu[R2]) - (vl[T] + e.a_lower * vl[R1] + e.b_lower * vl[R2]);
        let force = e.k * d + e.c * dv;
        fu[T] -= force;
        fu[R1] -= force * e.a_upper;
        fu[R2] -= force * e.b_upper;
        fl[T] += force;
        fl[R1] += force * e.a_lower;
        fl[R2] += force * e.b_lower;
    }
}

/// The elements between one pair of bodies. Accumulating a group's forces in locals and writing each body once
/// keeps the loop free of store-to-load dependencies through the force array.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
struct Group {
    upper: usize,
    lower: usize,
    /// Linear elements along x, y and z.
    linear: [Vec<LinearElement>; 3],
    elements: Vec<Element>,
}

/// The law of an element; linear laws skip the dispatch of the general ones.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
enum ElementLaw {
    Linear { k: f64, c: f64 },
    General { spring: SpringLaw, damper: DamperLaw },
}

/// The suspension flattened into active elements, for the hot loop: a connector direction with neither spring nor
/// damper costs nothing, and the kinematic rows are computed once.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CompiledSuspension {
    groups: Vec<Group>,
    roll_bars: Vec<RollBar>,
}

/// Kinematic row of direction `axis` at body point `p`: component `axis` of r + θ × p (pitch slot zero on wheelsets).
fn kinematic_row(axis: usize, p: &[f64; 3], wheelset: bool) -> [f64; 6] {
    let mut j = match axis {
        0 => [1.0, 0.0, 0.0, 0.0, p[2], -p[1]],
        1 => [0.0, 1.0, 0.0, -p[2], 0.0, p[0]],
        _ => [0.0, 0.0, 1.0, p[1], -p[0], 0.0],
    };
    if wheelset {
        j[4] = 0.0;
    }
    j
}

#[inline(always)]
fn dot6(a: &[f64; 6], b: &[f64; 6]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] + a[4] * b[4] + a[5] * b[5]
}

impl Suspension {
    /// Flatten into active elements.
    pub fn compile(&self) -> CompiledSuspension {
        let mut groups: Vec<Group> = Vec::new();
        for c in &self.connectors {
            for axis in 0..3 {
                let (s, d) = (&c.spring[axis], &c.damper[axis]);
                if matches!((s, d), (SpringLaw::None, DamperLaw::None)) {
                    continue;
                }
                let law = match (s, d) {
                    (SpringLaw::Linear { k } | SpringLaw::DeadBand { k, clearance: 0.0 }, DamperLaw::Linear { c }) => {
                        ElementLaw::Linear { k: *k, c: *c }
                    }
                    (SpringLaw::Linear { k }, DamperLaw::None) => ElementLaw::Linear { k: *k, c: 0.0 },
                    (SpringLaw::None, DamperLaw::Linear { c }) => ElementLaw::Linear { k: 0.0, c: *c },
                    _ => ElementLaw::General { spring: s.clone(), damper: d.clone() },
                };
                let (upper, lower) = (c.upper.index(), c.lower.index());
                let at = match groups.iter().position(|g| g.upper == upper && g.lower == lower) {
                    Some(i) => i,
                    None => {
                        groups.push(Group {
                            upper,
                            lower,
                            linear: [Vec::new(), Vec::new(), Vec::new()],
                            elements: Vec::new(),
                        });
                        groups.len() - 1
                    }
                };
                let j_upper = kinematic_row(axis, &c.p_upper, c.upper.is_wheelset());
                let j_lower = kinematic_row(axis, &c.p_lower, c.lower.is_wheelset());
                match law {
                    ElementLaw::Linear { k, c } => {
                        let (r1, r2) = ROTATION_SLOTS[axis];
                        groups[at].linear[axis].push(LinearElement {
                            a_upper: j_upper[r1],
                            b_upper: j_upper[r2],
                            a_lower: j_lower[r1],
                            b_lower: j_lower[r2],
                            k,
                            c,
                        });
                    }
                    law => groups[at].elements.push(Element { j_upper, j_lower, law, d_ref: 0.0 }),
                }
            }
        }
        CompiledSuspension { groups, roll_bars: self.roll_bars.clone() }
    }
}

impl CompiledSuspension {
    /// Add the suspension's generalized forces for poses `q` and rates `v` to `f`: per element, d = J_u·q_u − J_l·q_l,
    /// ḋ likewise, F = F_s(d) + F_d(ḋ), and −F·J_u, +F·J_l as generalized forces (virtual work of the force pair).
    #[inline]
    pub fn add_forces(&self, q: &Pose, v: &Pose, f: &mut Pose) {
        self.add_linear_forces(q, v, f);
        self.add_nonlinear_forces(q, v, f);
    }

    /// Add the generalized forces of the linear elements and the anti-roll bars (linear in `q` and `v`).
    pub fn add_linear_forces(&self, q: &Pose, v: &Pose, f: &mut Pose) {
        for g in &self.groups {
            let (u, l) = (g.upper, g.lower);
            let (qu, ql, vu, vl) = (q[u], q[l], v[u], v[l]);
            let (mut fu, mut fl) = ([0.0; 6], [0.0; 6]);
            let state = (&qu, &ql, &vu, &vl);
            add_linear_axis::<0, 4, 5>(&g.linear[0], state, &mut fu, &mut fl);
            add_linear_axis::<1, 3, 5>(&g.linear[1], state, &mut fu, &mut fl);
            add_linear_axis::<2, 3, 4>(&g.linear[2], state, &mut fu, &mut fl);
            for i in 0..6 {
                f[u][i] += fu[i];
                f[l][i] += fl[i];
            }
        }
        for r in &self.roll_bars {
            let (u, l) = (r.upper.index(), r.lower.index());
            let m = r.k * (q[u][3] - q[l][3]);
            f[u][3] -= m;
            f[l][3] += m;
        }
    }

    /// Add the generalized forces of the nonlinear elements (bump stops, nonlinear damper curves).
    #[inline(always)]
    pub fn add_nonlinear_forces(&self, q: &Pose, v: &Pose, f: &mut Pose) {
        for g in &self.groups {
            if g.elements.is_empty() {
                continue;
            }
            let (u, l) = (g.upper, g.lower);
            let (qu, ql, vu, vl) = (&q[u], &q[l], &v[u], &v[l]);
            for e in &g.elements {
                let d = dot6(&e.j_upper, qu) - dot6(&e.j_lower, ql) + e.d_ref;
                let dv = dot6(&e.j_upper, vu) - dot6(&e.j_lower, vl);
                let force = e.force(d, dv);
                for i in 0..6 {
                    f[u][i] -= force * e.j_upper[i];
                    f[l][i] += force * e.j_lower[i];
                }
            }
        }
    }

    /// The nonlinear elements (bump stops, nonlinear damper curves), each with the bodies it connects (upper, lower).
    pub(crate) fn nonlinear_elements(&self) -> impl Iterator<Item = (usize, usize, &Element)> {
        self.groups.iter().flat_map(|g| g.elements.iter().map(move |e| (g.upper, g.lower, e)))
    }

    /// Shift the reference length of every nonlinear element so that its spring sees at pose 0 the elongation it has
    /// at pose `q_ref`: d → d + d(q_ref). The linear elements are left alone (their shift is a constant generalized
    /// force, which [`crate::vehicle::Vehicle`] folds into its static load).
    pub fn shift_references(&mut self, q_ref: &Pose) {
        for g in &mut self.groups {
            let (qu, ql) = (q_ref[g.upper], q_ref[g.lower]);
            for e in &mut g.elements {
                e.d_ref += dot6(&e.j_upper, &qu) - dot6(&e.j_lower, &ql);
            }
        }
    }

    /// Number of active elements.
    pub fn len(&self) -> usize {
        self.groups.iter().map(|g| g.linear.iter().map(Vec::len).sum::<usize>() + g.elements.len()).sum()
    }

    /// Whether there is no element.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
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

    /// The compiled elements reproduce the connector-by-connector forces for arbitrary poses and rates (a fixed
    /// pseudo-random sample), including the bump stops beyond their clearance.
    #[test]
    fn compiled_elements_match_the_connector_forces() {
        let p = VehicleParams { yaw_damper_curve: 1, ..Default::default() };
        let s = Suspension::new(&p);
        let c = s.compile();
        let mut seed = 12345_u64;
        let mut rnd = |scale: f64| {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 2.0 * scale
        };
        for _ in 0..20 {
            let (mut q, mut v) = ([[0.0; 6]; 7], [[0.0; 6]; 7]);
            for b in 0..7 {
                for a in 0..6 {
                    q[b][a] = rnd(if a < 3 { 0.1 } else { 0.02 });
                    v[b][a] = rnd(if a < 3 { 0.5 } else { 0.1 });
                }
            }
            let (mut f1, mut f2) = ([[0.0; 6]; 7], [[0.0; 6]; 7]);
            s.add_forces(&q, &v, &mut f1);
            c.add_forces(&q, &v, &mut f2);
            for b in 0..7 {
                for a in 0..6 {
                    assert!(
                        (f1[b][a] - f2[b][a]).abs() <= 1e-9 * (1.0 + f1[b][a].abs()),
                        "{b} {a}: {} vs {}",
                        f1[b][a],
                        f2[b][a]
                    );
                }
            }
        }
    }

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
