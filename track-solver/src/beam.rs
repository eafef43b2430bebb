//! An Euler–Bernoulli beam in the vertical plane on a Winkler foundation — the rail's vertical bending, used for the
//! closed-form verification cases of fem-verification-and-performance.md §2 (moving load, tensionless foundation).
//!
//! Degrees of freedom per node: deflection w (up) and rotation θ = dw/dx. Element stiffness (EI/L³)·[[12, 6L, −12, 6L],
//! [6L, 4L², −6L, 2L²], [−12, −6L, 12, −6L], [6L, 2L², −6L, 4L²]]. Lumped mass m·L per node (half at the ends) and
//! rotary inertia m·L³/12 at every node (the second moment of an interior node's share of the beam; kept at the ends too). The foundation is
//! lumped to the nodes: stiffness k·L and damping c·L per node (half at the ends), pushing the beam towards the
//! foundation surface z_s(x); a tensionless foundation only pushes (when w < z_s), and its damping acts only where it is
//! in contact. An optional mass-proportional damping serves relaxation to a static state. Loads between nodes are distributed
//! by the cubic Hermite shape functions (consistent nodal forces and moments).

use crate::error::TrackError;
use crate::integrator::{StoredEnergy, Structure};

/// The foundation under the beam.
#[derive(Debug, Clone, PartialEq)]
pub struct Foundation {
    /// Stiffness per length k [N/m²].
    pub stiffness: f64,
    /// Damping per length c [N·s/m²].
    pub damping: f64,
    /// Compression only (a gap opens where the beam lifts off).
    pub tensionless: bool,
    /// Surface elevation at each node [m] (zero: flat).
    pub surface: Vec<f64>,
}

/// A uniform beam on a foundation, nodes at x_i = i·L.
#[derive(Debug, Clone)]
pub struct BeamOnFoundation {
    /// Number of nodes.
    pub nodes: usize,
    /// Element length L [m].
    pub spacing: f64,
    /// Bending stiffness EI [N·m²].
    pub bending_stiffness: f64,
    /// Mass per length m [kg/m].
    pub mass_per_length: f64,
    /// Foundation.
    pub foundation: Foundation,
    /// Fixed degrees of freedom (2·node + 0 for w, + 1 for θ).
    pub fixed: Vec<usize>,
    /// Mass-proportional damping rate α [1/s] (force α·m·u̇ on every degree of freedom; 0 by default), for relaxation
    /// to a static state; the integrator applies it in its node update ([`crate::integrator::Structure::mass_damping`]).
    pub mass_damping: f64,
    element: [[f64; 4]; 4],
}

impl BeamOnFoundation {
    /// A beam of `elements` elements of length `spacing` on `foundation` (surface zero).
    pub fn new(
        elements: usize,
        spacing: f64,
        bending_stiffness: f64,
        mass_per_length: f64,
        stiffness: f64,
        damping: f64,
        tensionless: bool,
    ) -> Result<Self, TrackError> {
        let check = |name: &'static str, v: f64, zero_ok: bool| {
            if v.is_finite() && (v > 0.0 || (zero_ok && v == 0.0)) {
                Ok(v)
            } else {
                Err(TrackError::InvalidParameter {
                    name,
                    value: v,
                    range: if zero_ok { "finite and ≥ 0" } else { "finite and > 0" },
                })
            }
        };
        if elements == 0 {
            return Err(TrackError::InvalidParameter { name: "beam elements", value: 0.0, range: "≥ 1" });
        }
        let l = check("beam element length [m]", spacing, false)?;
        let ei = check("bending stiffness EI [N·m²]", bending_stiffness, false)?;
        check("mass per length [kg/m]", mass_per_length, false)?;
        check("foundation stiffness [N/m²]", stiffness, true)?;
        check("foundation damping [N·s/m²]", damping, true)?;
        let s = ei / (l * l * l);
        let element = [
            [12.0 * s, 6.0 * l * s, -12.0 * s, 6.0 * l * s],
            [6.0 * l * s, 4.0 * l * l * s, -6.0 * l * s, 2.0 * l * l * s],
            [-12.0 * s, -6.0 * l * s, 12.0 * s, -6.0 * l * s],
            [6.0 * l * s, 2.0 * l * l * s, -6.0 * l * s, 4.0 * l * l * s],
        ];
        Ok(Self {
            nodes: elements + 1,
            spacing: l,
            bending_stiffness: ei,
            mass_per_length,
            foundation: Foundation { stiffness, damping, tensionless, surface: vec![0.0; elements + 1] },
            fixed: Vec::new(),
            mass_damping: 0.0,
            element,
        })
    }

    fn share(&self, node: usize) -> f64 {
        if node == 0 || node + 1 == self.nodes { 0.5 } else { 1.0 }
    }

    /// Add a vertical force `p` [N] (+ up) at position `x` [m] as consistent nodal loads into `f`.
    pub fn add_point_load(&self, x: f64, p: f64, f: &mut [f64]) {
        let l = self.spacing;
        let e = ((x / l).floor().max(0.0) as usize).min(self.nodes - 2);
        let s = ((x - e as f64 * l) / l).clamp(0.0, 1.0);
        let n = [
            1.0 - 3.0 * s * s + 2.0 * s * s * s,
            l * (s - 2.0 * s * s + s * s * s),
            3.0 * s * s - 2.0 * s * s * s,
            l * (-s * s + s * s * s),
        ];
        for k in 0..4 {
            f[2 * e + k] += p * n[k];
        }
    }

    /// Deflection at `x` [m] by the Hermite interpolation of the nodal values.
    pub fn deflection_at(&self, u: &[f64], x: f64) -> f64 {
        let l = self.spacing;
        let e = ((x / l).floor().max(0.0) as usize).min(self.nodes - 2);
        let s = ((x - e as f64 * l) / l).clamp(0.0, 1.0);
        let n = [
            1.0 - 3.0 * s * s + 2.0 * s * s * s,
            l * (s - 2.0 * s * s + s * s * s),
            3.0 * s * s - 2.0 * s * s * s,
            l * (-s * s + s * s * s),
        ];
        (0..4).map(|k| n[k] * u[2 * e + k]).sum()
    }
}

impl Structure for BeamOnFoundation {
    fn dofs(&self) -> usize {
        2 * self.nodes
    }

    fn masses(&self) -> Vec<f64> {
        let (m, l) = (self.mass_per_length, self.spacing);
        (0..self.nodes)
            .flat_map(|i| {
                let share = self.share(i);
                [m * l * share, m * l * l * l / 12.0]
            })
            .collect()
    }

    fn fixed_dofs(&self) -> Vec<usize> {
        self.fixed.clone()
    }

    fn internal_forces(&self, u: &[f64], f: &mut [f64]) -> StoredEnergy {
        f.iter_mut().for_each(|x| *x = 0.0);
        let mut strain = 0.0;
        for e in 0..self.nodes - 1 {
            let ue = [u[2 * e], u[2 * e + 1], u[2 * e + 2], u[2 * e + 3]];
            for r in 0..4 {
                let fr: f64 = (0..4).map(|c| self.element[r][c] * ue[c]).sum();
                f[2 * e + r] += fr;
                strain += 0.5 * fr * ue[r];
            }
        }
        let kl = self.foundation.stiffness * self.spacing;
        for i in 0..self.nodes {
            let gap = u[2 * i] - self.foundation.surface[i];
            if self.foundation.tensionless && gap >= 0.0 {
                continue;
            }
            let k = kl * self.share(i);
            f[2 * i] += k * gap;
            strain += 0.5 * k * gap * gap;
        }
        StoredEnergy { strain, hourglass: 0.0, contact: 0.0 }
    }

    fn add_damping_forces(&self, u: &[f64], v: &[f64], f: &mut [f64]) -> f64 {
        let cl = self.foundation.damping * self.spacing;
        let mut power = 0.0;
        for i in 0..self.nodes {
            let open = self.foundation.tensionless && u[2 * i] - self.foundation.surface[i] >= 0.0;
            if cl != 0.0 && !open {
                let d = cl * self.share(i) * v[2 * i];
                f[2 * i] += d;
                power += d * v[2 * i];
            }
        }
        power
    }

    fn mass_damping(&self) -> f64 {
        self.mass_damping
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Statics of the element and the foundation: a rigid lift of the whole beam stores only foundation energy, and a
    /// tensionless foundation pushes where the beam is below its surface only.
    #[test]
    fn foundation_springs_push_only_in_compression_when_tensionless() {
        let mut beam = BeamOnFoundation::new(10, 0.5, 1e6, 60.0, 1e7, 0.0, true).unwrap();
        beam.foundation.surface[3] = 1e-3;
        let mut u = vec![0.0; beam.dofs()];
        for i in 0..beam.nodes {
            u[2 * i] = 2e-4; // lifted everywhere: only node 3 (surface 1 mm) is pressed
        }
        let mut f = vec![0.0; beam.dofs()];
        let e = beam.internal_forces(&u, &mut f);
        for i in 0..beam.nodes {
            let expected = if i == 3 { 1e7 * 0.5 * (2e-4 - 1e-3) } else { 0.0 };
            assert!((f[2 * i] - expected).abs() < 1e-6, "node {i}: {} vs {expected}", f[2 * i]);
        }
        assert!((e.strain - 0.5 * 1e7 * 0.5 * 8e-4 * 8e-4).abs() < 1e-9);
        beam.foundation.tensionless = false;
        beam.internal_forces(&u, &mut f);
        assert!((f[0] - 1e7 * 0.25 * 2e-4).abs() < 1e-6, "bonded: the end node's half spring pulls down");
    }

    #[test]
    fn point_loads_are_statically_equivalent() {
        let beam = BeamOnFoundation::new(4, 1.0, 1e6, 60.0, 1e7, 0.0, false).unwrap();
        let mut f = vec![0.0; beam.dofs()];
        beam.add_point_load(1.3, -1000.0, &mut f);
        let force: f64 = (0..beam.nodes).map(|i| f[2 * i]).sum();
        let moment: f64 = (0..beam.nodes).map(|i| f[2 * i] * i as f64 + f[2 * i + 1]).sum();
        assert!((force + 1000.0).abs() < 1e-9 && (moment + 1300.0).abs() < 1e-9, "{force} {moment}");
        assert!(BeamOnFoundation::new(4, -1.0, 1e6, 60.0, 1e7, 0.0, false).unwrap_err().to_string().contains("length"));
    }
}
