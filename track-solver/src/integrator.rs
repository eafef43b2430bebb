//! Explicit central-difference time integration with lumped mass (the paper's Eqs. 8–11, with Eq. 10 read as
//! u̇(t+Δt/2) = u̇(t−Δt/2) + Δt·ü(t), railway-data.md §4):
//!
//! ü_n = M⁻¹(F_ext(t_n) − F_int(u_n)),  u̇_{n+½} = u̇_{n−½} + Δt·ü_n (u̇_½ = u̇_0 + ½Δt·ü_0),  u_{n+1} = u_n + Δt·u̇_{n+½}.
//!
//! Time is t_n = t0 + n·Δt, counted in steps. Energy accounting at every step: kinetic ½Σm·u̇_{n−½}·u̇_{n+½} (the
//! product form, which with the internal energy ½uᵀKu is exactly conserved by the undamped central-difference
//! scheme; the square of the averaged velocity would oscillate by O((ωΔt)²)), internal (strain and hourglass) from the element forces, external work by the trapezoid
//! rule W += ½(F_{n−1} + F_n)·(u_n − u_{n−1}). Checked every `check_interval` steps: non-finite displacements, and an
//! energy blow-up (kinetic + internal larger than `blow_up_factor` × (external work + initial energy)), each reported
//! with the time, the step and the node where it is worst.

use crate::error::TrackError;
use crate::solid::Solid;

/// The state of an explicit run.
#[derive(Debug, Clone)]
pub struct ExplicitState {
    /// Displacements u_n [m].
    pub displacement: Vec<[f64; 3]>,
    /// Velocities u̇_{n−½} [m/s] (u̇_0 before the first step).
    pub velocity: Vec<[f64; 3]>,
    /// Steps taken.
    pub step: u64,
    /// Start time t0 [s].
    pub start_time: f64,
    /// Time step Δt [s].
    pub dt: f64,
    /// Energies after the last step [J].
    pub energy: Energies,
    previous_external: Vec<[f64; 3]>,
    previous_displacement: Vec<[f64; 3]>,
    initial_energy: Option<f64>,
}

/// Energy account [J].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Energies {
    /// Kinetic energy.
    pub kinetic: f64,
    /// Strain energy.
    pub strain: f64,
    /// Hourglass energy.
    pub hourglass: f64,
    /// Work done by the external forces.
    pub external_work: f64,
}

impl Energies {
    /// Kinetic + strain + hourglass − external work: constant for an undamped model.
    pub fn balance(&self) -> f64 {
        self.kinetic + self.strain + self.hourglass - self.external_work
    }
}

/// Run controls.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Checks {
    /// Steps between checks.
    pub check_interval: u64,
    /// Kinetic + internal energy above this many times (external work + initial energy) counts as a blow-up.
    pub blow_up_factor: f64,
}

impl Default for Checks {
    fn default() -> Self {
        Self { check_interval: 100, blow_up_factor: 100.0 }
    }
}

impl ExplicitState {
    /// At rest with initial displacements `u0` and velocities `v0`, time step `dt` [s].
    pub fn new(u0: Vec<[f64; 3]>, v0: Vec<[f64; 3]>, start_time: f64, dt: f64) -> Result<Self, TrackError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(TrackError::InvalidParameter { name: "time step [s]", value: dt, range: "finite and > 0" });
        }
        let n = u0.len();
        Ok(Self {
            previous_external: vec![[0.0; 3]; n],
            previous_displacement: u0.clone(),
            displacement: u0,
            velocity: v0,
            step: 0,
            start_time,
            dt,
            energy: Energies::default(),
            initial_energy: None,
        })
    }

    /// Time t_n = t0 + n·Δt [s].
    pub fn time(&self) -> f64 {
        self.start_time + self.step as f64 * self.dt
    }

    /// Take `steps` steps; `external(t, f)` adds the external forces at time t into f (zeroed before).
    pub fn advance(
        &mut self,
        solid: &Solid,
        steps: u64,
        checks: Checks,
        mut external: impl FnMut(f64, &mut [[f64; 3]]),
    ) -> Result<(), TrackError> {
        let n = solid.nodes();
        let mut f_int = vec![[0.0; 3]; n];
        let mut f_ext = vec![[0.0; 3]; n];
        let mut fixed = vec![[false; 3]; n];
        for &(node, c) in &solid.fixed {
            fixed[node][c] = true;
        }
        for _ in 0..steps {
            let t = self.time();
            let internal = solid.internal_forces(&self.displacement, &mut f_int);
            f_ext.iter_mut().for_each(|x| *x = [0.0; 3]);
            external(t, &mut f_ext);
            let mut work = 0.0;
            let mut kinetic = 0.0;
            let first = self.step == 0;
            for i in 0..n {
                for c in 0..3 {
                    work += 0.5 * (self.previous_external[i][c] + f_ext[i][c]) * (self.displacement[i][c] - self.previous_displacement[i][c]);
                    let a = if fixed[i][c] { 0.0 } else { (f_ext[i][c] - f_int[i][c]) / solid.mass[i] };
                    let old = self.velocity[i][c];
                    let new = if fixed[i][c] { 0.0 } else if first { old + 0.5 * self.dt * a } else { old + self.dt * a };
                    kinetic += 0.5 * solid.mass[i] * if first { old * old } else { old * new };
                    self.velocity[i][c] = new;
                    self.previous_displacement[i][c] = self.displacement[i][c];
                    self.displacement[i][c] += self.dt * new;
                    self.previous_external[i][c] = f_ext[i][c];
                }
            }
            self.energy = Energies {
                kinetic,
                strain: internal.strain,
                hourglass: internal.hourglass,
                external_work: self.energy.external_work + work,
            };
            let initial = *self.initial_energy.get_or_insert(kinetic + internal.strain + internal.hourglass);
            self.step += 1;
            if self.step % checks.check_interval.max(1) == 0 {
                self.check(initial, checks)?;
            }
        }
        Ok(())
    }

    fn check(&self, initial: f64, checks: Checks) -> Result<(), TrackError> {
        let worst = |values: &[[f64; 3]]| {
            values
                .iter()
                .enumerate()
                .map(|(i, v)| (i, v.iter().map(|x| if x.is_finite() { x.abs() } else { f64::INFINITY }).fold(0.0, f64::max)))
                .fold((0, 0.0), |b, c| if c.1 > b.1 { c } else { b })
        };
        let (node, size) = worst(&self.displacement);
        if !size.is_finite() {
            return Err(TrackError::Diverged { time: self.time(), step: self.step, node, why: "non-finite displacement".into() });
        }
        let e = &self.energy;
        let stored = e.kinetic + e.strain + e.hourglass;
        let scale = e.external_work.abs() + initial.abs();
        if stored > checks.blow_up_factor * scale.max(f64::MIN_POSITIVE) {
            let (node, _) = worst(&self.velocity);
            return Err(TrackError::Diverged {
                time: self.time(),
                step: self.step,
                node,
                why: format!(
                    "energy blow-up: kinetic + internal = {stored:e} J, {:.0}× the external work plus initial energy {scale:e} J \
(time step {:e} s too large for the stable limit?)",
                    stored / scale.max(f64::MIN_POSITIVE),
                    self.dt
                ),
            });
        }
        Ok(())
    }
}
