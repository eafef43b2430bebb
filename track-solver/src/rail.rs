//! A rail as a 3-D Euler–Bernoulli frame: axial stretching, torsion, vertical and lateral bending, linear, small
//! displacement (railway-data.md §3; the fastener spacing 0.63 m is split into at least four elements by the track mesh).
//!
//! Axes: x along the track, y lateral, z up. Six degrees of freedom per node (u_x, u_y, u_z, θ_x, θ_y, θ_z). Vertical
//! bending uses the slope w' = −θ_y, lateral bending v' = θ_z (right-hand rotations). Element stiffness of length L:
//! axial (EA/L)[[1, −1], [−1, 1]], torsion (GK/L)[[1, −1], [−1, 1]], each bending plane
//! (EI/L³)[[12, 6L, −12, 6L], [6L, 4L², −6L, 2L²], [−12, −6L, 12, −6L], [6L, 2L², −6L, 4L²]] in (w₁, w₁', w₂, w₂').
//! Lumped mass ρA·L/2 per node and element; rotary inertia ρJ_p·L/2 for torsion and ρ·max(I, A·L²/4)·L/2 per node and
//! element for the bending rotations: the physical (Rayleigh-beam) rotary inertia where it is larger, otherwise the
//! numerical floor A·L²/4. The floor brings the uniform-rotation mode (ω² = 12EI/(L·J)) down to the highest
//! translational one (ω² = 48EI/(ρA·L⁴)); measured for CHN60 at L = 0.1575 m the rail's stable step rises from
//! 1.19e-5 s (J = ρA·L³/24) to 1.75e-5 s (the translational bound is 2.17e-5 s). The floor is 1.5 × I_y (vertical bending carries 1.5× its physical rotary inertia, a Rayleigh correction that only
//! matters at wavelengths of a few element lengths).
//! Loads between nodes go to the nodes by the element shape functions (linear for axial force and torque, cubic
//! Hermite for the transverse forces); the rail state at any x is interpolated the same way.

use crate::error::TrackError;

/// Cross-section and material of a rail.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RailSection {
    /// Cross-section area A [m²].
    pub area: f64,
    /// Second moment for vertical bending I_y [m⁴].
    pub vertical_inertia: f64,
    /// Second moment for lateral bending I_z [m⁴].
    pub lateral_inertia: f64,
    /// Polar second moment J_p [m⁴] (rotary inertia in torsion).
    pub polar_inertia: f64,
    /// Torsional rigidity G·K [N·m²/rad].
    pub torsional_rigidity: f64,
    /// Young's modulus E [Pa].
    pub young: f64,
    /// Density ρ [kg/m³].
    pub density: f64,
}

impl RailSection {
    /// CHN60 (railway-data.md §3): A = 7.745e-3 m² [H], I_y = 3.217e-5 m⁴ [H], I_z = 5.24e-6 m⁴ [H],
    /// J_p = 3.741e-5 m⁴ [M], GK = 1.9587e5 N·m²/rad [M]; E = 205 GPa and ρ = 7830 kg/m³ from the paper's Table 2
    /// (mass 60.64 kg/m).
    pub fn chn60() -> Self {
        Self {
            area: 7.745e-3,
            vertical_inertia: 3.217e-5,
            lateral_inertia: 5.24e-6,
            polar_inertia: 3.741e-5,
            torsional_rigidity: 1.9587e5,
            young: 2.05e11,
            density: 7830.0,
        }
    }

    /// Every property finite and > 0.
    pub fn validate(&self) -> Result<(), TrackError> {
        for (name, value) in [
            ("rail area [m²]", self.area),
            ("rail vertical second moment [m⁴]", self.vertical_inertia),
            ("rail lateral second moment [m⁴]", self.lateral_inertia),
            ("rail polar second moment [m⁴]", self.polar_inertia),
            ("rail torsional rigidity [N·m²/rad]", self.torsional_rigidity),
            ("rail Young's modulus [Pa]", self.young),
            ("rail density [kg/m³]", self.density),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(TrackError::InvalidParameter { name, value, range: "finite and > 0" });
            }
        }
        Ok(())
    }

    /// Mass per length ρA [kg/m].
    pub fn mass_per_length(&self) -> f64 {
        self.density * self.area
    }
}

/// Forces on the rail at one point: [F_x, F_y, F_z] [N] and the torque about the rail axis M_x [N·m].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RailLoad {
    /// Force [N].
    pub force: [f64; 3],
    /// Torque about x [N·m].
    pub torque: f64,
}

/// The rail's state at a point.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RailPoint {
    /// Displacement (u_x, u_y, u_z) [m].
    pub displacement: [f64; 3],
    /// Velocity [m/s].
    pub velocity: [f64; 3],
    /// Roll (rotation about x) [rad].
    pub roll: f64,
    /// Vertical slope dw/dx [1].
    pub vertical_slope: f64,
    /// Lateral slope dv/dx [1].
    pub lateral_slope: f64,
}

/// One rail: nodes at increasing x, at lateral position y and height z (the rail's neutral axis).
#[derive(Debug, Clone, PartialEq)]
pub struct Rail {
    /// Node positions along the track [m].
    pub x: Vec<f64>,
    /// Lateral position [m].
    pub y: f64,
    /// Height of the node line [m].
    pub z: f64,
    /// Section.
    pub section: RailSection,
}

/// Degrees of freedom per rail node.
pub const RAIL_DOFS: usize = 6;

impl Rail {
    /// A rail with nodes at `x` (strictly increasing, at least two).
    pub fn new(x: Vec<f64>, y: f64, z: f64, section: RailSection) -> Result<Self, TrackError> {
        section.validate()?;
        if x.len() < 2 {
            return Err(TrackError::InvalidParameter { name: "rail nodes", value: x.len() as f64, range: "≥ 2" });
        }
        if let Some(w) = x.windows(2).find(|w| {
            w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater) || !w[0].is_finite() || !w[1].is_finite()
        }) {
            return Err(TrackError::InvalidParameter {
                name: "rail element length [m]",
                value: w[1] - w[0],
                range: "finite and > 0 (nodes strictly increasing)",
            });
        }
        Ok(Self { x, y, z, section })
    }

    /// Number of nodes.
    pub fn nodes(&self) -> usize {
        self.x.len()
    }

    /// Lumped masses and rotary inertias of the rail's degrees of freedom (6 per node) [kg, kg·m²].
    pub fn masses(&self) -> Vec<f64> {
        let mut m = vec![0.0; RAIL_DOFS * self.nodes()];
        let rho_a = self.section.mass_per_length();
        let rho_j = self.section.density * self.section.polar_inertia;
        for (e, w) in self.x.windows(2).enumerate() {
            let l = w[1] - w[0];
            for n in [e, e + 1] {
                for c in 0..3 {
                    m[RAIL_DOFS * n + c] += 0.5 * rho_a * l;
                }
                m[RAIL_DOFS * n + 3] += 0.5 * rho_j * l;
                let floor = self.section.area * l * l / 4.0;
                m[RAIL_DOFS * n + 4] += 0.5 * self.section.density * l * self.section.vertical_inertia.max(floor);
                m[RAIL_DOFS * n + 5] += 0.5 * self.section.density * l * self.section.lateral_inertia.max(floor);
            }
        }
        m
    }

    /// Add the elastic forces of displacements `u` (6 per node) to `f`; returns the strain energy [J].
    pub fn add_internal_forces(&self, u: &[f64], f: &mut [f64]) -> f64 {
        let mut energy = 0.0;
        for (e, w) in self.x.windows(2).enumerate() {
            let range = RAIL_DOFS * e..RAIL_DOFS * (e + 2);
            energy += self.add_element_forces(w[1] - w[0], &u[range.clone()], &mut f[range]);
        }
        energy
    }

    /// Add the forces of one element of length `l` with the 12 end-node displacements `u` to `f`; returns its
    /// strain energy [J].
    fn add_element_forces(&self, l: f64, u: &[f64], f: &mut [f64]) -> f64 {
        let s = &self.section;
        let (ea, gk, eiy, eiz) =
            (s.young * s.area, s.torsional_rigidity, s.young * s.vertical_inertia, s.young * s.lateral_inertia);
        let (a, b) = (0, RAIL_DOFS);
        let mut energy = 0.0;
        // axial and torsion
        for (c, k) in [(0, ea / l), (3, gk / l)] {
            let d = u[b + c] - u[a + c];
            f[a + c] -= k * d;
            f[b + c] += k * d;
            energy += 0.5 * k * d * d;
        }
        // vertical (w = u_z, w' = −θ_y) and lateral (v = u_y, v' = θ_z) bending
        for (c, r, sign, ei) in [(2, 4, -1.0, eiy), (1, 5, 1.0, eiz)] {
            let q = [u[a + c], sign * u[a + r], u[b + c], sign * u[b + r]];
            let g = bending(ei, l, &q);
            f[a + c] += g[0];
            f[a + r] += sign * g[1];
            f[b + c] += g[2];
            f[b + r] += sign * g[3];
            energy += 0.5 * (0..4).map(|k| g[k] * q[k]).sum::<f64>();
        }
        energy
    }

    /// The element holding `x` and the local coordinate s ∈ [0, 1]; `None` outside the rail.
    pub fn locate(&self, x: f64) -> Option<(usize, f64)> {
        let (first, last) = (self.x[0], *self.x.last().unwrap_or(&self.x[0]));
        if !(x >= first && x <= last) {
            return None;
        }
        let e = self.x.partition_point(|&p| p <= x).saturating_sub(1).min(self.nodes() - 2);
        let l = self.x[e + 1] - self.x[e];
        Some((e, ((x - self.x[e]) / l).clamp(0.0, 1.0)))
    }

    /// The element at `x` as (first degrees of freedom of its two nodes, local coordinate, length); outside the rail
    /// an error naming `what`.
    fn element_at(&self, x: f64, what: &'static str) -> Result<((usize, usize), f64, f64), TrackError> {
        let (e, s) = self.locate(x).ok_or(TrackError::InvalidParameter {
            name: what,
            value: x,
            range: "within the rail's extent",
        })?;
        Ok(((RAIL_DOFS * e, RAIL_DOFS * (e + 1)), s, self.x[e + 1] - self.x[e]))
    }

    /// Add `load` at `x` to the nodal forces `f` (consistent nodal loads). Outside the rail it is an error.
    pub fn add_load(&self, x: f64, load: &RailLoad, f: &mut [f64]) -> Result<(), TrackError> {
        let ((a, b), s, l) = self.element_at(x, "rail load position [m]")?;
        let h = hermite(s, l);
        let lin = [1.0 - s, s];
        for (k, node) in [a, b].into_iter().enumerate() {
            f[node] += lin[k] * load.force[0];
            f[node + 3] += lin[k] * load.torque;
            f[node + 2] += h[2 * k] * load.force[2];
            f[node + 4] -= h[2 * k + 1] * load.force[2];
            f[node + 1] += h[2 * k] * load.force[1];
            f[node + 5] += h[2 * k + 1] * load.force[1];
        }
        Ok(())
    }

    /// The rail's state at `x` from nodal displacements `u` and velocities `v`.
    pub fn point(&self, u: &[f64], v: &[f64], x: f64) -> Result<RailPoint, TrackError> {
        let ((a, b), s, l) = self.element_at(x, "rail probe position [m]")?;
        let h = hermite(s, l);
        let dh = hermite_slope(s, l);
        let lin = [1.0 - s, s];
        let transverse = |q: &[f64], c: usize, r: usize, sign: f64, n: &[f64; 4]| {
            n[0] * q[a + c] + n[1] * sign * q[a + r] + n[2] * q[b + c] + n[3] * sign * q[b + r]
        };
        let axial = |q: &[f64], c: usize| lin[0] * q[a + c] + lin[1] * q[b + c];
        Ok(RailPoint {
            displacement: [axial(u, 0), transverse(u, 1, 5, 1.0, &h), transverse(u, 2, 4, -1.0, &h)],
            velocity: [axial(v, 0), transverse(v, 1, 5, 1.0, &h), transverse(v, 2, 4, -1.0, &h)],
            roll: axial(u, 3),
            vertical_slope: transverse(u, 2, 4, -1.0, &dh),
            lateral_slope: transverse(u, 1, 5, 1.0, &dh),
        })
    }
}

impl Rail {
    /// The stiffness as triplets (row, column, value) with the rail's degrees of freedom starting at `offset`,
    /// element by element (each element's 12×12 matrix from its linear force function).
    pub fn stiffness_triplets(&self, offset: usize, out: &mut Vec<(usize, usize, f64)>) {
        let mut u = [0.0; 2 * RAIL_DOFS];
        for (e, w) in self.x.windows(2).enumerate() {
            for j in 0..2 * RAIL_DOFS {
                u[j] = 1.0;
                let mut f = [0.0; 2 * RAIL_DOFS];
                self.add_element_forces(w[1] - w[0], &u, &mut f);
                u[j] = 0.0;
                for (i, v) in f.iter().enumerate() {
                    if *v != 0.0 {
                        out.push((offset + RAIL_DOFS * e + i, offset + RAIL_DOFS * e + j, *v));
                    }
                }
            }
        }
    }
}

impl Rail {
    /// Dashpots for a rail end that let waves leave the model (per degree of freedom u_x, u_y, u_z, θ_x, θ_y, θ_z)
    /// [N·s/m, N·m·s/rad]: the impedances of the rail continuing beyond the end. Axial ρA·c₀ (c₀ = √(E/ρ)) and
    /// torsion √(GK·ρJ_p) are exact for every frequency; bending is dispersive, and the dashpots
    /// c_w = (EI)^¼(ρA)^¾·ω^½ on the displacement and c_θ = (EI)^¾(ρA)^¼·ω^−½ on the rotation absorb a propagating
    /// wave of angular frequency ω exactly (from V = −EI·w‴ and M = EI·w″ of a wave running out of the end), and
    /// others partly. The rotational c_θ on the end node's rotary inertia exceeds the explicit damping limit
    /// c·Δt/m < 2 on the track's step (≈ 3.5 for CHN60 at 500 Hz), so all six act as grounded dashpots that the
    /// integrator applies time-centred ([`crate::integrator::Structure::grounded_dashpots`]).
    pub fn end_dashpots(&self, frequency: f64) -> [f64; 6] {
        let s = &self.section;
        let rho_a = s.mass_per_length();
        let omega = 2.0 * std::f64::consts::PI * frequency;
        let bending = |i: f64| {
            let ei = s.young * i;
            (ei.powf(0.25) * rho_a.powf(0.75) * omega.sqrt(), ei.powf(0.75) * rho_a.powf(0.25) / omega.sqrt())
        };
        let (vw, vt) = bending(s.vertical_inertia);
        let (lw, lt) = bending(s.lateral_inertia);
        [
            rho_a * (s.young / s.density).sqrt(),
            lw,
            vw,
            (s.torsional_rigidity * s.density * s.polar_inertia).sqrt(),
            vt,
            lt,
        ]
    }
}

/// Nodal forces of one bending plane for (w₁, w₁', w₂, w₂').
#[inline]
fn bending(ei: f64, l: f64, q: &[f64; 4]) -> [f64; 4] {
    let s = ei / (l * l * l);
    let (a, b, c, d) = (q[0], l * q[1], q[2], l * q[3]);
    [
        s * (12.0 * a + 6.0 * b - 12.0 * c + 6.0 * d),
        s * l * (6.0 * a + 4.0 * b - 6.0 * c + 2.0 * d),
        s * (-12.0 * a - 6.0 * b + 12.0 * c - 6.0 * d),
        s * l * (6.0 * a + 2.0 * b - 6.0 * c + 4.0 * d),
    ]
}

/// Cubic Hermite shape functions (w₁, w₁', w₂, w₂') at local coordinate s of an element of length l.
fn hermite(s: f64, l: f64) -> [f64; 4] {
    [
        1.0 - 3.0 * s * s + 2.0 * s * s * s,
        l * (s - 2.0 * s * s + s * s * s),
        3.0 * s * s - 2.0 * s * s * s,
        l * (-s * s + s * s * s),
    ]
}

/// d/dx of [`hermite`].
fn hermite_slope(s: f64, l: f64) -> [f64; 4] {
    [(-6.0 * s + 6.0 * s * s) / l, 1.0 - 4.0 * s + 3.0 * s * s, (6.0 * s - 6.0 * s * s) / l, -2.0 * s + 3.0 * s * s]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrator::{Checks, ExplicitState, StoredEnergy, Structure};
    use crate::statics::LinearSystem;

    /// A free rail with optional end dashpots at a frequency [Hz] on its first `motions` degrees of freedom.
    struct FreeRail(Rail, Option<(f64, usize)>);

    impl Structure for FreeRail {
        fn dofs(&self) -> usize {
            RAIL_DOFS * self.0.nodes()
        }
        fn masses(&self) -> Vec<f64> {
            self.0.masses()
        }
        fn fixed_dofs(&self) -> Vec<usize> {
            Vec::new()
        }
        fn internal_forces(&self, u: &[f64], f: &mut [f64]) -> StoredEnergy {
            f.iter_mut().for_each(|x| *x = 0.0);
            StoredEnergy { strain: self.0.add_internal_forces(u, f), ..Default::default() }
        }
        fn grounded_dashpots(&self) -> Vec<(usize, f64)> {
            let Some((frequency, motions)) = self.1 else { return Vec::new() };
            let c = self.0.end_dashpots(frequency);
            [0, self.0.nodes() - 1]
                .iter()
                .flat_map(|node| (0..motions).map(move |k| (RAIL_DOFS * node + k, c[k])))
                .collect()
        }
    }

    /// End dashpots let waves leave: a 500 Hz force burst (Ricker wavelet) at the middle of a free 40 m rail, then
    /// the energy left in the rail once its waves have run past both ends, against the rail with free ends. Vertical:
    /// with all six dashpots at most 2% is left (measured 0.58%), less than with the four translational and torsional
    /// ones alone (measured 9.9%: the rotation carries part of a bending wave's energy flux); lateral at most 3%
    /// (measured 1.02%, 32.8% with four); axial at most 1% (measured 0.00%). The time-centred dashpots close the energy account: kinetic + strain +
    /// dissipated − external work within 1e-3 of the work put in.
    #[test]
    fn end_dashpots_absorb_outgoing_waves() {
        let rail = Rail::new((0..=254).map(|i| 0.1575 * i as f64).collect(), 0.75, 0.0, RailSection::chn60()).unwrap();
        let middle = 0.5 * 254.0 * 0.1575;
        let left = |dashpots: Option<(f64, usize)>, direction: usize| {
            let structure = FreeRail(rail.clone(), dashpots);
            let n = structure.dofs();
            let dt = 0.9 * crate::integrator::stable_step(&structure);
            let mut state = ExplicitState::new(vec![0.0; n], vec![0.0; n], 0.0, dt).unwrap();
            let (f0, t0) = (500.0, 3e-3);
            let ricker = |t: f64| {
                let a = (std::f64::consts::PI * f0 * (t - t0)).powi(2);
                1e4 * (1.0 - 2.0 * a) * (-a).exp()
            };
            let end = 0.04; // bending group speed at 500 Hz ≈ 2 km/s: 20 m in 10 ms, and slower low frequencies
            while state.time() < end {
                state
                    .advance(&structure, 10, Checks::default(), |t, f| {
                        let mut load = RailLoad::default();
                        load.force[direction] = ricker(t);
                        rail.add_load(middle, &load, f).unwrap();
                    })
                    .unwrap();
            }
            let e = state.energy;
            assert!(e.balance().abs() <= 1e-3 * e.external_work.abs(), "energy account {e:?}");
            e.kinetic + e.strain
        };
        for (direction, limit) in [(2, 0.02), (1, 0.03), (0, 0.01)] {
            let open = left(None, direction);
            let (four, six) = (left(Some((500.0, 4)), direction), left(Some((500.0, 6)), direction));
            println!(
                "direction {direction}: energy left {:.2}% with six dashpots, {:.2}% with four",
                100.0 * six / open,
                100.0 * four / open
            );
            assert!(six <= limit * open, "direction {direction}: {six} vs {open}");
            if direction > 0 {
                assert!(six < four, "the rotational dashpots absorb: {six} vs {four}");
            }
        }
    }

    /// Statics of a 1.26 m rail (eight 0.1575 m elements) against beam theory, exact at the nodes for cubic
    /// elements (tolerance 1e-9): simply supported with a mid-span vertical force, w = PL³/(48EI_y), and a lateral
    /// one, v = PL³/(48EI_z); clamped at one end with an end torque, θ = TL/GK, and an axial force, u = FL/EA.
    #[test]
    fn statics_match_beam_theory_in_every_direction() {
        let rail = Rail::new((0..9).map(|i| 0.1575 * i as f64).collect(), 0.75, 0.0, RailSection::chn60()).unwrap();
        let s = RailSection::chn60();
        let (n, l) = (rail.nodes(), 8.0 * 0.1575);
        let mut k = Vec::new();
        rail.stiffness_triplets(0, &mut k);
        let last = RAIL_DOFS * (n - 1);
        // simply supported: both ends held in x, y, z, torsion at one end
        let system = LinearSystem::new(RAIL_DOFS * n, &k, &[0, 1, 2, 3, last + 1, last + 2]).unwrap();
        let mut f = vec![0.0; RAIL_DOFS * n];
        rail.add_load(0.5 * l, &RailLoad { force: [0.0, 1e4, -1e5], torque: 0.0 }, &mut f).unwrap();
        let u = system.solve(&f);
        let p = rail.point(&u, &u, 0.5 * l).unwrap();
        let w = -1e5 * l.powi(3) / (48.0 * s.young * s.vertical_inertia);
        let v = 1e4 * l.powi(3) / (48.0 * s.young * s.lateral_inertia);
        assert!((p.displacement[2] / w - 1.0).abs() < 1e-9, "{} vs {w}", p.displacement[2]);
        assert!((p.displacement[1] / v - 1.0).abs() < 1e-9, "{} vs {v}", p.displacement[1]);
        assert!(p.vertical_slope.abs() < 1e-12 && p.lateral_slope.abs() < 1e-12);
        let end = rail.point(&u, &u, 0.0).unwrap();
        let slope = w * 3.0 / l; // PL²/(16EI) = 3w/L at the support
        assert!((end.vertical_slope / slope - 1.0).abs() < 1e-9, "{} vs {slope}", end.vertical_slope);
        // cantilever in torsion and tension
        let system = LinearSystem::new(RAIL_DOFS * n, &k, &[0, 1, 2, 3, 4, 5]).unwrap();
        let mut f = vec![0.0; RAIL_DOFS * n];
        rail.add_load(l, &RailLoad { force: [2e5, 0.0, 0.0], torque: 1e3 }, &mut f).unwrap();
        let u = system.solve(&f);
        let p = rail.point(&u, &u, l).unwrap();
        assert!((p.roll / (1e3 * l / s.torsional_rigidity) - 1.0).abs() < 1e-9, "{}", p.roll);
        assert!((p.displacement[0] / (2e5 * l / (s.young * s.area)) - 1.0).abs() < 1e-9);
    }

    /// Rigid-body motions (translation, rotation about y and z) store no energy; a load's nodal forces and moments
    /// are statically equivalent to it.
    #[test]
    fn rigid_motions_are_free_and_loads_are_equivalent() {
        let rail = Rail::new((0..9).map(|i| 0.1575 * i as f64).collect(), 0.75, 0.0, RailSection::chn60()).unwrap();
        let n = rail.nodes();
        let mut u = vec![0.0; RAIL_DOFS * n];
        for (i, &x) in rail.x.iter().enumerate() {
            let (ty, tz) = (1e-3, -2e-3); // rotations about y and z
            u[RAIL_DOFS * i] = 1e-3;
            u[RAIL_DOFS * i + 1] = 2e-3 + tz * x;
            u[RAIL_DOFS * i + 2] = 3e-3 - ty * x;
            u[RAIL_DOFS * i + 3] = 4e-3;
            u[RAIL_DOFS * i + 4] = ty;
            u[RAIL_DOFS * i + 5] = tz;
        }
        let mut f = vec![0.0; RAIL_DOFS * n];
        let energy = rail.add_internal_forces(&u, &mut f);
        assert!(energy.abs() < 1e-6 && f.iter().all(|v| v.abs() < 1e-3), "{energy} {f:?}");
        let mut f = vec![0.0; RAIL_DOFS * n];
        let load = RailLoad { force: [1.0, 2.0, -3.0], torque: 0.5 };
        let x0 = 0.4;
        rail.add_load(x0, &load, &mut f).unwrap();
        let sum = |c: usize| (0..n).map(|i| f[RAIL_DOFS * i + c]).sum::<f64>();
        assert!(
            (sum(0) - 1.0).abs() < 1e-12
                && (sum(1) - 2.0).abs() < 1e-12
                && (sum(2) + 3.0).abs() < 1e-12
                && (sum(3) - 0.5).abs() < 1e-12
        );
        // moments about the origin: M_y = −Σ x·F_z + Σ M_y, M_z = Σ x·F_y + Σ M_z
        let my: f64 = (0..n).map(|i| -rail.x[i] * f[RAIL_DOFS * i + 2] + f[RAIL_DOFS * i + 4]).sum();
        let mz: f64 = (0..n).map(|i| rail.x[i] * f[RAIL_DOFS * i + 1] + f[RAIL_DOFS * i + 5]).sum();
        assert!((my - 3.0 * x0).abs() < 1e-12 && (mz - 2.0 * x0).abs() < 1e-12, "{my} {mz}");
        assert!(rail.add_load(5.0, &load, &mut f).unwrap_err().to_string().contains("rail load position"));
        assert!(
            Rail::new(vec![0.0, 0.0], 0.0, 0.0, RailSection::chn60())
                .unwrap_err()
                .to_string()
                .contains("element length")
        );
    }
}
