//! The 8-node hexahedron, linear small strain, one-point (uniform-strain) integration with Flanagan–Belytschko
//! hourglass control (Flanagan & Belytschko, IJNME 17:679, 1981; fem-verification-and-performance.md §1).
//!
//! Geometry never changes (small strain), so everything is computed once per element:
//! - the uniform-strain gradient b̄_iI = (1/V)·∫ ∂N_I/∂x_i dV and the volume V, both exact by 2×2×2 Gauss quadrature
//!   (the integrand adj(J)ᵀ·∂N/∂ξ is at most cubic in each natural coordinate); with b̄, a linear displacement field
//!   gives its exact strain and an interior node of a patch is in equilibrium under constant stress;
//! - the projected hourglass vectors γ_αI = Γ_αI − (Σ_J Γ_αJ·x_jJ)·b̄_jI for the four hourglass base vectors Γ_α
//!   (ηζ, ζξ, ξη, ξηζ at the nodes), orthogonal to every linear field, so the patch test sees no hourglass force.
//!
//! Internal force of displacements u: ε = sym(Σ_I u_I ⊗ b̄_I), σ = D·ε, f_iI = V·σ_ij·b̄_jI, plus the stiffness-type
//! hourglass force f_iI = −Q·Σ_α γ_αI·(Σ_J γ_αJ·u_iJ) with Q = κ·(λ + 2μ)·V·(Σ b̄·b̄)/8 (κ the hourglass coefficient,
//! default 0.05 — between the LS-DYNA type-4 default 0.1 and the 0.03 often used for bending of thin layers; [M]).
//! Node order: bottom face (ζ = −1) counter-clockwise seen from above, then the top face likewise.

use crate::error::TrackError;
use crate::material::Elastic;

/// Natural coordinates of the nodes.
const XI: [[f64; 3]; 8] = [
    [-1.0, -1.0, -1.0],
    [1.0, -1.0, -1.0],
    [1.0, 1.0, -1.0],
    [-1.0, 1.0, -1.0],
    [-1.0, -1.0, 1.0],
    [1.0, -1.0, 1.0],
    [1.0, 1.0, 1.0],
    [-1.0, 1.0, 1.0],
];

/// Hourglass base vectors ηζ, ζξ, ξη, ξηζ at the nodes.
fn base_vectors() -> [[f64; 8]; 4] {
    let mut g = [[0.0; 8]; 4];
    for (i, n) in XI.iter().enumerate() {
        g[0][i] = n[1] * n[2];
        g[1][i] = n[2] * n[0];
        g[2][i] = n[0] * n[1];
        g[3][i] = n[0] * n[1] * n[2];
    }
    g
}

/// A precomputed element.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Hex8 {
    /// Node indices.
    pub nodes: [usize; 8],
    /// Volume [m³].
    pub volume: f64,
    /// Uniform-strain gradients b̄_I [1/m].
    pub gradient: [[f64; 3]; 8],
    /// Projected hourglass vectors γ_α [1].
    pub hourglass: [[f64; 8]; 4],
    /// Hourglass stiffness Q [N/m].
    pub hourglass_stiffness: f64,
    lambda: f64,
    mu: f64,
}

/// The internal force of one element, split for energy accounting.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElementForces {
    /// Nodal forces [N], physical plus hourglass.
    pub force: [[f64; 3]; 8],
    /// Stress (σxx, σyy, σzz, σxy, σyz, σzx) [Pa].
    pub stress: [f64; 6],
    /// The hourglass part of the nodal forces [N].
    pub hourglass_force: [[f64; 3]; 8],
}

impl Hex8 {
    /// Precompute element `index` with nodes `nodes` at coordinates `x`.
    pub fn new(index: usize, nodes: [usize; 8], x: &[[f64; 3]; 8], material: &Elastic, hourglass_coefficient: f64) -> Result<Self, TrackError> {
        let gauss = 1.0 / 3f64.sqrt();
        let mut volume = 0.0;
        let mut integral = [[0.0; 3]; 8];
        for gp in XI.iter() {
            let p = [gp[0] * gauss, gp[1] * gauss, gp[2] * gauss];
            // dN_I/dξ_k at p
            let mut dn = [[0.0; 3]; 8];
            for (i, n) in XI.iter().enumerate() {
                let f = |k: usize| 1.0 + n[k] * p[k];
                dn[i] = [n[0] * f(1) * f(2) / 8.0, n[1] * f(0) * f(2) / 8.0, n[2] * f(0) * f(1) / 8.0];
            }
            // J_kj = Σ_I dN_I/dξ_k · x_jI
            let mut j = [[0.0; 3]; 3];
            for i in 0..8 {
                for k in 0..3 {
                    for m in 0..3 {
                        j[k][m] += dn[i][k] * x[i][m];
                    }
                }
            }
            let det = j[0][0] * (j[1][1] * j[2][2] - j[1][2] * j[2][1]) - j[0][1] * (j[1][0] * j[2][2] - j[1][2] * j[2][0])
                + j[0][2] * (j[1][0] * j[2][1] - j[1][1] * j[2][0]);
            if !(det > 0.0) {
                return Err(TrackError::BadElement {
                    element: index,
                    why: format!("Jacobian determinant {det:e} ≤ 0 at a Gauss point (inverted or degenerate; check the node order)"),
                });
            }
            // adj(J) = det·J⁻¹; ∂N/∂x·det = adj(J)·∂N/∂ξ (weights 1)
            let adj = [
                [j[1][1] * j[2][2] - j[1][2] * j[2][1], j[0][2] * j[2][1] - j[0][1] * j[2][2], j[0][1] * j[1][2] - j[0][2] * j[1][1]],
                [j[1][2] * j[2][0] - j[1][0] * j[2][2], j[0][0] * j[2][2] - j[0][2] * j[2][0], j[0][2] * j[1][0] - j[0][0] * j[1][2]],
                [j[1][0] * j[2][1] - j[1][1] * j[2][0], j[0][1] * j[2][0] - j[0][0] * j[2][1], j[0][0] * j[1][1] - j[0][1] * j[1][0]],
            ];
            volume += det;
            for i in 0..8 {
                for m in 0..3 {
                    integral[i][m] += adj[m][0] * dn[i][0] + adj[m][1] * dn[i][1] + adj[m][2] * dn[i][2];
                }
            }
        }
        let gradient = integral.map(|g| g.map(|v| v / volume));
        let mut hourglass = base_vectors();
        for h in hourglass.iter_mut() {
            let mut hx = [0.0; 3];
            for i in 0..8 {
                for m in 0..3 {
                    hx[m] += h[i] * x[i][m];
                }
            }
            for i in 0..8 {
                h[i] -= hx[0] * gradient[i][0] + hx[1] * gradient[i][1] + hx[2] * gradient[i][2];
            }
        }
        let bb: f64 = gradient.iter().flatten().map(|v| v * v).sum();
        let (lambda, mu) = (material.lambda(), material.mu());
        Ok(Self {
            nodes,
            volume,
            gradient,
            hourglass,
            hourglass_stiffness: hourglass_coefficient * (lambda + 2.0 * mu) * volume * bb / 8.0,
            lambda,
            mu,
        })
    }

    /// Internal forces for nodal displacements `u`.
    #[inline]
    pub fn internal_forces(&self, u: &[[f64; 3]; 8]) -> ElementForces {
        let mut grad = [[0.0; 3]; 3]; // ∂u_i/∂x_j
        for n in 0..8 {
            for i in 0..3 {
                for j in 0..3 {
                    grad[i][j] += u[n][i] * self.gradient[n][j];
                }
            }
        }
        let trace = grad[0][0] + grad[1][1] + grad[2][2];
        let (l, m) = (self.lambda, self.mu);
        let s = [
            [l * trace + 2.0 * m * grad[0][0], m * (grad[0][1] + grad[1][0]), m * (grad[0][2] + grad[2][0])],
            [m * (grad[0][1] + grad[1][0]), l * trace + 2.0 * m * grad[1][1], m * (grad[1][2] + grad[2][1])],
            [m * (grad[0][2] + grad[2][0]), m * (grad[1][2] + grad[2][1]), l * trace + 2.0 * m * grad[2][2]],
        ];
        let mut force = [[0.0; 3]; 8];
        for n in 0..8 {
            for i in 0..3 {
                force[n][i] = self.volume * (s[i][0] * self.gradient[n][0] + s[i][1] * self.gradient[n][1] + s[i][2] * self.gradient[n][2]);
            }
        }
        let mut hourglass_force = [[0.0; 3]; 8];
        for g in &self.hourglass {
            for i in 0..3 {
                let q: f64 = (0..8).map(|n| g[n] * u[n][i]).sum();
                for n in 0..8 {
                    hourglass_force[n][i] += self.hourglass_stiffness * g[n] * q;
                }
            }
        }
        for n in 0..8 {
            for i in 0..3 {
                force[n][i] += hourglass_force[n][i];
            }
        }
        ElementForces { force, stress: [s[0][0], s[1][1], s[2][2], s[0][1], s[1][2], s[2][0]], hourglass_force }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// MacNeal & Harder (1985) patch (fem-verification-and-performance.md §2.5): the unit cube split into seven
    /// distorted hexahedra around eight interior nodes.
    fn patch() -> (Vec<[f64; 3]>, Vec<[usize; 8]>) {
        let mut x = vec![
            [0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0], [1.0, 0.0, 1.0], [1.0, 1.0, 1.0], [0.0, 1.0, 1.0],
        ];
        x.extend([
            [0.249, 0.342, 0.192], [0.826, 0.288, 0.288], [0.850, 0.649, 0.263], [0.273, 0.750, 0.230],
            [0.320, 0.186, 0.643], [0.677, 0.305, 0.683], [0.788, 0.693, 0.644], [0.165, 0.745, 0.702],
        ]);
        let elements = vec![
            [8, 9, 10, 11, 12, 13, 14, 15],
            [0, 1, 2, 3, 8, 9, 10, 11],
            [12, 13, 14, 15, 4, 5, 6, 7],
            [0, 1, 9, 8, 4, 5, 13, 12],
            [11, 10, 2, 3, 15, 14, 6, 7],
            [0, 8, 11, 3, 4, 12, 15, 7],
            [9, 1, 2, 10, 13, 5, 6, 14],
        ];
        (x, elements)
    }

    /// The patch test: under u = 1e-3(2x+y+z)/2, v = 1e-3(x+2y+z)/2, w = 1e-3(x+y+2z)/2 with E = 1e6, ν = 0.25 every
    /// element carries σ = 2000, τ = 400 exactly, the interior nodes are in equilibrium and no hourglass force acts
    /// (tolerance 1e-10 relative).
    #[test]
    fn macneal_harder_patch_test_is_exact() {
        let (x, elements) = patch();
        let material = Elastic::new(1e6, 0.25, 1.0).unwrap();
        let exact = |p: &[f64; 3]| {
            [
                1e-3 * (2.0 * p[0] + p[1] + p[2]) / 2.0,
                1e-3 * (p[0] + 2.0 * p[1] + p[2]) / 2.0,
                1e-3 * (p[0] + p[1] + 2.0 * p[2]) / 2.0,
            ]
        };
        let mut nodal = vec![[0.0; 3]; x.len()];
        let mut volume = 0.0;
        for (e, nodes) in elements.iter().enumerate() {
            let xe = nodes.map(|n| x[n]);
            let h = Hex8::new(e, *nodes, &xe, &material, 0.05).unwrap();
            volume += h.volume;
            let r = h.internal_forces(&xe.map(|p| exact(&p)));
            for (k, want) in [2000.0, 2000.0, 2000.0, 400.0, 400.0, 400.0].iter().enumerate() {
                assert!((r.stress[k] - want).abs() < 1e-10 * 2000.0, "element {e} stress {k}: {}", r.stress[k]);
            }
            for f in r.hourglass_force.iter().flatten() {
                assert!(f.abs() < 1e-10 * 2000.0, "hourglass force {f} in element {e}");
            }
            for (i, &n) in nodes.iter().enumerate() {
                for c in 0..3 {
                    nodal[n][c] += r.force[i][c];
                }
            }
        }
        assert!((volume - 1.0).abs() < 1e-12, "the seven elements fill the cube: {volume}");
        for n in 8..16 {
            for c in 0..3 {
                assert!(nodal[n][c].abs() < 1e-10 * 2000.0, "interior node {n} force {}", nodal[n][c]);
            }
        }
    }

    /// A single cube in an hourglass mode: no strain, hence no stress, but a restoring hourglass force.
    #[test]
    fn an_hourglass_mode_is_resisted_without_stress() {
        let x = XI.map(|n| [0.5 * (n[0] + 1.0), 0.5 * (n[1] + 1.0), 0.5 * (n[2] + 1.0)]);
        let material = Elastic::new(1e6, 0.25, 1.0).unwrap();
        let h = Hex8::new(0, [0, 1, 2, 3, 4, 5, 6, 7], &x, &material, 0.05).unwrap();
        let g = base_vectors();
        let u: [[f64; 3]; 8] = std::array::from_fn(|i| [1e-3 * g[2][i], 0.0, 0.0]);
        let r = h.internal_forces(&u);
        assert!(r.stress.iter().all(|s| s.abs() < 1e-9), "{:?}", r.stress);
        let work: f64 = (0..8).map(|i| r.force[i][0] * u[i][0]).sum();
        assert!(work > 0.0, "the hourglass force resists: work {work}");
        let inverted = [x[4], x[5], x[6], x[7], x[0], x[1], x[2], x[3]];
        assert!(Hex8::new(3, [0; 8], &inverted, &material, 0.05).unwrap_err().to_string().contains("element 3"));
    }
}
