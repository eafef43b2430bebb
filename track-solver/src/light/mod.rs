//! The light tracks: the vehicle slot's wheels on a pair of rigid rails, or on two Winkler-supported rails
//! ([`winkler`]), with the same contact code as the FE slab track ([`crate::wheels`]) and the same rail geometry
//! (irregularity, the heave as rail geometry). A hundred times cheaper per step than the coarse FE track
//! (`docs/benchmarks.md`) and over a thousand times cheaper than the paper-class one (`docs/coupled-runs.md`) — for
//! ride and safety studies and as the cheap partner of a co-simulation master.
//!
//! Unknowns: none on rigid rails; on Winkler rails the vertical deflection w and its rate under each wheel, rail r of
//! wheelset s at index r·S + s (S wheelsets), moving with the wheels. The stiffness between a rail's wheels is
//! computed for their positions at the start of each communication interval (they move together, so it holds over
//! it). Wheels that (nearly) coincide ride on one rail point ([`winkler::RailPoints`]): the point takes the sum of
//! their loads and carries the unknowns of its first wheel, which the others copy after every substep. [`LightTrack::advance`] covers an interval h in n equal substeps on the communication clock of
//! [`crate::clock`] (the same rule as the FE track: n the smallest count with h/n ≤ the largest substep), by the
//! central difference (leapfrog) u̇_{n+½} = u̇_{n−½} + Δt·M⁻¹(f_n − K·(u_n + (c/k)·u̇_{n−½})), u_{n+1} = u_n + Δt·u̇_{n+½};
//! the load closure sees the time and (u_n, u̇_{n−½}) at every substep, as on the FE track.
//!
//! A rail point reports the rail's deflection under the wheel and its rate along the wheel (the unknowns move with
//! it), with zero slope, as [`crate::wheels::rails`] asks of such a track.

pub mod winkler;

use crate::clock::{Clock, Interval};
use crate::error::TrackError;
use crate::integrator::Moment;
use crate::rail::{RailLoad, RailPoint};
use crate::wheels::rails::{Rails, WheelId};
pub use winkler::{RailPoints, WinklerRail};

/// The rails of a light track.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum LightRails {
    /// Rigid rails: the rail surface is its geometry alone.
    Rigid,
    /// Each rail an Euler–Bernoulli beam on a Winkler foundation ([`winkler`]).
    Winkler(WinklerRail),
}

/// A light track: model data only, shared by reference while it runs.
#[derive(Debug, Clone, PartialEq)]
pub struct LightTrack {
    rails: LightRails,
    span: (f64, f64),
    wheelsets: usize,
    max_substep: f64,
}

/// Everything of a light track that evolves; `Clone` and serialisable.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct LightState {
    displacement: Vec<f64>,
    velocity: Vec<f64>,
    clock: Clock,
    substeps: u64,
}

/// The vectors a call reuses; never saved.
#[derive(Debug, Clone, Default)]
pub struct LightWorkspace {
    points: RailPoints,
    force: Vec<f64>,
    point_force: Vec<f64>,
}

impl LightTrack {
    /// Rails `rails` over `span` = [first, last] [m] under `wheelsets` wheelsets, substeps ≤ `max_substep` [s].
    pub fn new(rails: LightRails, span: (f64, f64), wheelsets: usize, max_substep: f64) -> Result<Self, TrackError> {
        if let LightRails::Winkler(w) = &rails {
            w.validate()?;
        }
        if !(span.0.is_finite() && span.1.is_finite() && span.1 > span.0) {
            return Err(TrackError::InvalidParameter {
                name: "light track end [m]",
                value: span.1,
                range: "finite and beyond its start",
            });
        }
        if wheelsets == 0 {
            return Err(TrackError::InvalidParameter { name: "wheelsets", value: 0.0, range: "≥ 1" });
        }
        if !(max_substep.is_finite() && max_substep > 0.0) {
            return Err(TrackError::InvalidParameter {
                name: "light track substep [s]",
                value: max_substep,
                range: "finite and > 0",
            });
        }
        Ok(Self { rails, span, wheelsets, max_substep })
    }

    /// The rails.
    pub fn rails(&self) -> &LightRails {
        &self.rails
    }

    /// The largest substep [s].
    pub fn max_substep(&self) -> f64 {
        self.max_substep
    }

    /// Unknowns: 0 on rigid rails, two per wheelset on Winkler rails.
    pub fn dofs(&self) -> usize {
        match self.rails {
            LightRails::Rigid => 0,
            LightRails::Winkler(_) => 2 * self.wheelsets,
        }
    }

    /// The rails at rest (undeflected) at time `start` [s].
    pub fn start(&self, start: f64) -> LightState {
        LightState {
            displacement: vec![0.0; self.dofs()],
            velocity: vec![0.0; self.dofs()],
            clock: Clock::at(start),
            substeps: 0,
        }
    }

    /// Advance `state` over `h` [s] (module documentation) with the wheelsets at `positions` [m] at the interval's
    /// start; `loads` adds the wheels' loads into a zeroed vector at every substep, seeing the time and the state.
    pub fn advance(
        &self,
        state: &mut LightState,
        work: &mut LightWorkspace,
        positions: &[f64],
        h: f64,
        mut loads: impl FnMut(&Moment<'_>, &mut [f64]),
    ) -> Result<Interval, TrackError> {
        if state.displacement.len() != self.dofs() || positions.len() != self.wheelsets {
            return Err(TrackError::InvalidParameter {
                name: "light track state or positions (count)",
                value: positions.len() as f64,
                range: "a state of this track and one position per wheelset",
            });
        }
        let i = state.clock.interval(h, self.max_substep)?;
        let n = self.dofs();
        work.force.resize(n, 0.0);
        let winkler = match &self.rails {
            LightRails::Rigid => None,
            LightRails::Winkler(w) => {
                work.points = w.points_at(positions)?;
                Some((w.point_mass(), w.damping / w.stiffness))
            }
        };
        let s = self.wheelsets;
        for step in 0..i.substeps {
            let time = i.start + step as f64 * i.dt;
            work.force.iter_mut().for_each(|f| *f = 0.0);
            let m = Moment { time, displacement: &state.displacement, velocity: &state.velocity };
            loads(&m, &mut work.force);
            if let Some((mass, ratio)) = winkler {
                let (u, v, points) = (&mut state.displacement, &mut state.velocity, &work.points);
                let (k, first) = (&points.stiffness, &points.first_wheel);
                let c = first.len();
                for rail in 0..2 {
                    let o = rail * s;
                    // Each point's load: its wheels' loads, in wheel order.
                    work.point_force.clear();
                    work.point_force.resize(c, 0.0);
                    for (w, &p) in points.point_of.iter().enumerate() {
                        work.point_force[p] += work.force[o + w];
                    }
                    for a in 0..c {
                        let elastic: f64 =
                            (0..c).map(|b| k[a * c + b] * (u[o + first[b]] + ratio * v[o + first[b]])).sum();
                        work.point_force[a] -= elastic;
                    }
                    for (p, &w) in first.iter().enumerate() {
                        v[o + w] += i.dt * work.point_force[p] / mass;
                        u[o + w] += i.dt * v[o + w];
                    }
                    for (w, &p) in points.point_of.iter().enumerate() {
                        let (uf, vf) = (u[o + first[p]], v[o + first[p]]);
                        u[o + w] = uf;
                        v[o + w] = vf;
                    }
                }
                if let Some(d) = (0..n).find(|&d| !u[d].is_finite()) {
                    return Err(TrackError::InvalidParameter {
                        name: "light track rail deflection [m] (diverged: substep above the stable limit?)",
                        value: u[d],
                        range: "finite",
                    });
                }
            }
        }
        state.clock.finish(&i);
        state.substeps += i.substeps;
        Ok(i)
    }
}

impl LightState {
    /// Time of the last communication point [s].
    pub fn time(&self) -> f64 {
        self.clock.time()
    }

    /// Deflections under the wheels [m] (rail r of wheelset s at r·S + s; empty on rigid rails).
    pub fn displacement(&self) -> &[f64] {
        &self.displacement
    }

    /// Their rates [m/s].
    pub fn velocity(&self) -> &[f64] {
        &self.velocity
    }

    /// Substeps taken since the start.
    pub fn substeps(&self) -> u64 {
        self.substeps
    }
}

impl LightTrack {
    fn index(&self, wheel: WheelId) -> Result<usize, TrackError> {
        if wheel.wheelset >= self.wheelsets || wheel.rail > 1 {
            return Err(TrackError::InvalidParameter {
                name: "wheelset index",
                value: wheel.wheelset as f64,
                range: "one of the light track's wheelsets and rail 0 or 1",
            });
        }
        Ok(wheel.rail * self.wheelsets + wheel.wheelset)
    }
}

impl Rails for LightTrack {
    fn span(&self) -> (f64, f64) {
        self.span
    }

    #[inline]
    fn point(&self, wheel: WheelId, _x: f64, m: &Moment<'_>) -> Result<RailPoint, TrackError> {
        let d = self.index(wheel)?;
        Ok(match self.rails {
            LightRails::Rigid => RailPoint::default(),
            LightRails::Winkler(_) => RailPoint {
                displacement: [0.0, 0.0, m.displacement[d]],
                velocity: [0.0, 0.0, m.velocity[d]],
                ..RailPoint::default()
            },
        })
    }

    #[inline]
    fn add_load(&self, wheel: WheelId, _x: f64, load: &RailLoad, f: &mut [f64]) -> Result<(), TrackError> {
        let d = self.index(wheel)?;
        if let LightRails::Winkler(_) = self.rails {
            f[d] += load.force[2];
        }
        Ok(())
    }
}
