//! The rail-state coupling, for vehicles that carry their own wheel–rail contact law: the vehicle gives each wheel's
//! contact force and position, the track applies the force to its rail (−F, at the wheel's position moved on with the
//! wheelset's speed across the interval, held over it) and returns the rail surface's state at the wheels' positions
//! at the end of the interval — position (the rail's displacement plus the surface offsets: irregularity, Model-A's
//! imported geometry), the rail's material velocity and the surface's slope along x. The coupling-study caveat holds:
//! the stiff contact then lives on the vehicle side, across the macro step, which needs a small macro step
//! (`../shared/reference/coupling-study.md`).

use super::geometry::RailSurface;
use crate::error::TrackError;
use crate::integrator::Moment;
use crate::rail::RailLoad;
use crate::track::SlabTrack;

/// One wheel's load on its rail over an interval.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct WheelLoad {
    /// Rail: 0 left (y = +b), 1 right.
    pub rail: usize,
    /// Contact position along the track at the start of the interval [m].
    pub x: f64,
    /// Its speed along the track [m/s] (≥ 0).
    pub vx: f64,
    /// Force of the rail on the wheel, track frame [N] (the rail receives −F).
    pub force: [f64; 3],
}

/// The rail surface at a wheel's position.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct SurfaceState {
    /// Lateral and vertical position of the rail surface: the rail's displacement plus the surface offsets [m].
    pub position: [f64; 2],
    /// The rail's lateral and vertical material velocity [m/s].
    pub velocity: [f64; 2],
    /// The surface's lateral and vertical slope along x [1].
    pub slope: [f64; 2],
}

/// Check the loads (finite, on a rail, the speed ≥ 0, on the track over the whole interval `h`), naming the wheelset
/// (`index / 2 + 1`) and the time.
pub fn check_loads(track: &SlabTrack, loads: &[WheelLoad], start: f64, h: f64) -> Result<(), TrackError> {
    let (first, last) = (track.rails[0].x[0], *track.rails[0].x.last().unwrap_or(&0.0));
    for (i, l) in loads.iter().enumerate() {
        let fail = |why: String| Err(TrackError::Wheel { wheelset: i / 2 + 1, time: start, why });
        if !(l.x.is_finite() && l.vx.is_finite() && l.force.iter().all(|f| f.is_finite())) {
            return fail(format!("rail-state input not finite (x {} m, vx {} m/s, force {:?} N)", l.x, l.vx, l.force));
        }
        if l.rail > 1 || l.vx < 0.0 {
            return fail(format!("rail {} must be 0 or 1 and vx = {} m/s ≥ 0", l.rail, l.vx));
        }
        for x in [l.x, l.x + l.vx * h] {
            if !(x >= first && x <= last) {
                return fail(format!("its wheel at x = {x} m is outside the rails [{first}, {last}] m"));
            }
        }
    }
    Ok(())
}

/// Add the loads at substep `m` of the interval that started at `start` to `f`.
pub fn add_loads(track: &SlabTrack, loads: &[WheelLoad], start: f64, m: &Moment<'_>, f: &mut [f64]) {
    let tau = m.time - start;
    for l in loads {
        let load = RailLoad { force: [-l.force[0], -l.force[1], -l.force[2]], torque: 0.0 };
        // On the rails by `check_loads`; a load that is not is left out rather than stopping the step.
        let _ = track.add_rail_load(l.rail, l.x + l.vx * tau, &load, f);
    }
}

/// The rail surface of `rail` at `x` for displacements `u` and velocities `v`.
pub fn surface_state(
    track: &SlabTrack,
    surface: &RailSurface,
    rail: usize,
    x: f64,
    u: &[f64],
    v: &[f64],
) -> Result<SurfaceState, TrackError> {
    let p = track.rail_point(rail, x, u, v)?;
    let o = surface.at(rail, x);
    Ok(SurfaceState {
        position: [p.displacement[1] + o.lateral, p.displacement[2] + o.vertical],
        velocity: [p.velocity[1], p.velocity[2]],
        slope: [p.lateral_slope + o.lateral_slope, p.vertical_slope + o.vertical_slope],
    })
}
