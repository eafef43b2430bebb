//! One wheel on its deformed rail, evaluated at every fine step, and the accumulation over a communication interval.
//!
//! Wheel s (s = +1 left on rail 0, −1 right on rail 1) of a wheelset with extrapolated kinematics
//! ([`super::kinematics`]) touches its rail at x_c = x − y_c·ψ, y_c the contact point's lateral offset from the
//! wheelset centre (≈ s·b0). With the rail's state there ([`crate::rail::Rail::point`], Hermite shape functions: the
//! neutral axis's displacement w, velocity and slope) and the surface offsets r ([`super::geometry`]):
//!
//! - lateral position relative to the rail: y_rel = y − (v_rail + r_y); the geometry gives the rolling radius r_s,
//!   contact angle and offset y_c there ([`wheel_rail::geometry`]);
//! - compression δ = (w_rail + r_z) − (z + y_c·φ − (r_s − r0)), its rate
//!   δ̇ = ẇ_rail + V·(w′_rail + r′_z) − (ż + y_c·φ̇);
//! - the wheel's force F ([`wheel_rail::contact::ContactModel::evaluate`]: Hertz normal force with the paper's Eq. 4
//!   G, Kalker creep with Shen–Hedrick–Elkins saturation; δ ≤ 0 is loss of contact, zero force);
//! - −F on the rail at x_c as consistent nodal loads (at the rail's axis: the torque of a lateral force applied at the
//!   head is not modelled);
//! - the wrench on the wheelset about its centre: ΣF and Σ(r_c × F + M_sp·n), r_c = (x_c − x, y_c, −r_s).
//!
//! The interval's outputs are means over its n equal substeps, (1/n)·Σ F_k = (impulse over the interval)/h, so the
//! vehicle receives exactly the impulse the rails received; the peak vertical force is the largest over the
//! substeps; compression, creepages and contact flag are those of the last substep.

use wheel_rail::contact::ContactModel;
use wheel_rail::creepage::{Side, WheelsetMotion};
use wheel_rail::geometry::ContactGeometry;

use super::geometry::RailSurface;
use super::kinematics::WheelsetKinematics;
use super::rails::{Rails, WheelId};
use crate::error::TrackError;
use crate::integrator::Moment;
use crate::rail::RailLoad;

/// The contact law and the rail surfaces, fixed for a run.
#[derive(Debug, Clone)]
pub struct WheelRail<G: ContactGeometry> {
    /// Geometry, normal law, material and friction.
    pub contact: ContactModel<G>,
    /// What the wheels see of the rails besides their displacement.
    pub surface: RailSurface,
    /// r0: the rolling radius of the centred wheelset, from which the slot's z is measured [m].
    nominal_radius: f64,
    /// y_c0: the lateral offset of each wheel's contact point on the centred wheelset (left, right) [m], where the
    /// wheel meets its rail along x (computed once: the geometry is fixed for a run).
    centred_offset: [f64; 2],
}

/// One wheel's results over an interval.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct WheelReport {
    /// Mean force on the wheel over the interval, track frame (x, y, z) [N]; z is the vertical wheel load.
    pub force: [f64; 3],
    /// Largest vertical force on the wheel over the interval's substeps [N].
    pub peak_vertical_force: f64,
    /// Compression at the last substep [m] (negative: the gap).
    pub compression: f64,
    /// Creepages at the last substep: longitudinal, lateral [1], spin [1/m].
    pub creepages: [f64; 3],
    /// In contact at the last substep.
    pub in_contact: bool,
    /// Substeps of the interval out of contact.
    pub separated_substeps: u64,
    /// Vertical displacement of the rail under the wheel at the last substep [m].
    pub rail_displacement: f64,
}

/// One wheelset's results over an interval.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct WheelsetReport {
    /// Mean wrench on the wheelset about its centre, track frame: Fx, Fy, Fz [N], Mx, My, Mz [N·m].
    pub wrench: [f64; 6],
    /// Left wheel (rail 0) and right wheel (rail 1).
    pub wheels: [WheelReport; 2],
}

const SIDES: [(Side, usize); 2] = [(Side::Left, 0), (Side::Right, 1)];

impl<G: ContactGeometry> WheelRail<G> {
    /// The coupling with `contact` and `surface`; r0 is the geometry's rolling radius of the centred wheelset.
    pub fn new(contact: ContactModel<G>, surface: RailSurface) -> Self {
        let nominal_radius = contact.geometry.wheel(Side::Left, 0.0).point.rolling_radius;
        let centred_offset = SIDES.map(|(side, _)| contact.geometry.wheel(side, 0.0).point.lateral_offset);
        Self { contact, surface, nominal_radius, centred_offset }
    }

    /// r0 [m].
    pub fn nominal_radius(&self) -> f64 {
        self.nominal_radius
    }

    /// Where wheel `side` (0 left, 1 right) of a wheelset with kinematics `k` touches its rail: x_c = x − y_c0·ψ.
    pub fn contact_x(&self, k: &WheelsetKinematics, side: usize) -> f64 {
        k.x - self.centred_offset[side] * k.yaw
    }

    /// One wheel at kinematics `k` on the state `m`: (rail, x_c, force on the wheel, wrench contribution, report).
    #[inline]
    fn wheel<R: Rails>(
        &self,
        track: &R,
        m: &Moment<'_>,
        k: &WheelsetKinematics,
        side: Side,
        id: WheelId,
    ) -> Result<(f64, [f64; 3], [f64; 6], WheelReport), String> {
        let x_c = k.x - self.centred_offset[id.rail] * k.yaw;
        let rp = track.point(id, x_c, m).map_err(|e| e.to_string())?;
        let off = self.surface.at(id.rail, x_c);
        let y_rel = k.y - (rp.displacement[1] + off.lateral);
        let g = self.contact.geometry.wheel(side, y_rel);
        let (y_c, r_s) = (g.point.lateral_offset, g.point.rolling_radius);
        let rail_z = rp.displacement[2] + off.vertical;
        let delta = rail_z - (k.z + y_c * k.roll - (r_s - self.nominal_radius));
        let rate = rp.velocity[2] + k.vx * (rp.vertical_slope + off.vertical_slope) - (k.vz + y_c * k.vroll);
        let motion = WheelsetMotion {
            speed: k.vx,
            spin: k.omega,
            lateral_rate: k.vy,
            vertical_rate: k.vz,
            roll_rate: k.vroll,
            yaw: k.yaw,
            yaw_rate: k.vyaw,
        };
        let r = self
            .contact
            .evaluate_at(side, &g, delta, rate, &motion, (rp.velocity[1], rp.velocity[2]))
            .map_err(|e| e.to_string())?;
        let f = r.force;
        let arm = [x_c - k.x, y_c, -r_s];
        let (sin_d, cos_d) = r.angle;
        let spin = r.creep.2;
        let s = side.sign();
        let wrench = [
            f[0],
            f[1],
            f[2],
            arm[1] * f[2] - arm[2] * f[1],
            arm[2] * f[0] - arm[0] * f[2] - spin * s * sin_d,
            arm[0] * f[1] - arm[1] * f[0] + spin * cos_d,
        ];
        let in_contact = r.normal.force() > 0.0;
        let report = WheelReport {
            force: f,
            peak_vertical_force: f[2],
            compression: delta,
            creepages: [r.creepages.longitudinal, r.creepages.lateral, r.creepages.spin],
            in_contact,
            separated_substeps: u64::from(!in_contact),
            rail_displacement: rp.displacement[2],
        };
        Ok((x_c, f, wrench, report))
    }
}

/// The contact over one communication interval: the wheelsets' kinematics at its start t_c, extrapolated to each
/// substep, and the sums of the results. Used as the load closure of [`crate::track::TrackModel::advance`]
/// ([`Self::add_loads`]), then [`Self::finish`]ed.
#[derive(Debug)]
pub struct IntervalContact<'a, G: ContactGeometry> {
    coupling: &'a WheelRail<G>,
    inputs: &'a [WheelsetKinematics],
    start: f64,
    sums: Vec<WheelsetReport>,
    substeps: u64,
    failure: Option<TrackError>,
}

impl<'a, G: ContactGeometry> IntervalContact<'a, G> {
    /// The interval from `start` over `h` [s] of the wheelsets `inputs` (front first) on `track`: every input finite
    /// with a positive speed, and every wheel on the rails over the whole interval (checked at both ends), else an
    /// error naming the wheelset — before any step is taken.
    pub fn new(
        coupling: &'a WheelRail<G>,
        track: &impl Rails,
        inputs: &'a [WheelsetKinematics],
        start: f64,
        h: f64,
    ) -> Result<Self, TrackError> {
        let (first, last) = track.span();
        for (i, k) in inputs.iter().enumerate() {
            k.check(i + 1, start)?;
            for tau in [0.0, h] {
                let e = k.extrapolated(tau);
                for (side, _) in SIDES {
                    let x_c = e.x - coupling.contact.geometry.wheel(side, 0.0).point.lateral_offset * e.yaw;
                    if !(x_c >= first && x_c <= last) {
                        return Err(TrackError::Wheel {
                            wheelset: i + 1,
                            time: start + tau,
                            why: format!(
                                "its contact point at x = {x_c} m is outside the rails [{first}, {last}] m (x input {} m)",
                                k.x
                            ),
                        });
                    }
                }
            }
        }
        Ok(Self {
            coupling,
            inputs,
            start,
            sums: vec![WheelsetReport::default(); inputs.len()],
            substeps: 0,
            failure: None,
        })
    }

    /// Evaluate every wheel at substep `m` and add the rail loads to `f` (the load closure's body). A failure is
    /// kept for [`Self::finish`] and no further loads are added.
    pub fn add_loads(&mut self, track: &impl Rails, m: &Moment<'_>, f: &mut [f64]) {
        if self.failure.is_some() {
            return;
        }
        self.substeps += 1;
        let tau = m.time - self.start;
        for (i, input) in self.inputs.iter().enumerate() {
            let k = input.extrapolated(tau);
            let sum = &mut self.sums[i];
            for (w, &(side, rail)) in SIDES.iter().enumerate() {
                let id = WheelId { wheelset: i, rail };
                let (x_c, force, wrench, now) = match self.coupling.wheel(track, m, &k, side, id) {
                    Ok(r) => r,
                    Err(why) => {
                        self.failure = Some(TrackError::Wheel { wheelset: i + 1, time: m.time, why });
                        return;
                    }
                };
                let load = RailLoad { force: [-force[0], -force[1], -force[2]], torque: 0.0 };
                if let Err(e) = track.add_load(id, x_c, &load, f) {
                    self.failure = Some(TrackError::Wheel { wheelset: i + 1, time: m.time, why: e.to_string() });
                    return;
                }
                for c in 0..6 {
                    sum.wrench[c] += wrench[c];
                }
                let acc = &mut sum.wheels[w];
                for c in 0..3 {
                    acc.force[c] += force[c];
                }
                acc.peak_vertical_force =
                    if self.substeps == 1 { now.peak_vertical_force } else { acc.peak_vertical_force.max(force[2]) };
                acc.separated_substeps += now.separated_substeps;
                acc.compression = now.compression;
                acc.creepages = now.creepages;
                acc.in_contact = now.in_contact;
                acc.rail_displacement = now.rail_displacement;
            }
        }
    }

    /// The interval's results: sums turned into means over the substeps; the first failure if there was one.
    pub fn finish(self) -> Result<Vec<WheelsetReport>, TrackError> {
        if let Some(e) = self.failure {
            return Err(e);
        }
        let n = self.substeps.max(1) as f64;
        Ok(self
            .sums
            .into_iter()
            .map(|mut r| {
                r.wrench.iter_mut().for_each(|c| *c /= n);
                for w in &mut r.wheels {
                    w.force.iter_mut().for_each(|c| *c /= n);
                }
                r
            })
            .collect())
    }
}
