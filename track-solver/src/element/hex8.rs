//! The 8-node hexahedron, linear small strain, one-point (uniform-strain) integration with hourglass stabilisation
//! (Flanagan & Belytschko, IJNME 17:679, 1981; Belytschko & Bindeman, CMAME 105:225, 1993;
//! fem-verification-and-performance.md §1).
//!
//! Geometry never changes (small strain), so everything is computed once per element shape:
//! - the uniform-strain gradient b̄_iI = (1/V)·∫ ∂N_I/∂x_i dV and the volume V, both exact by 2×2×2 Gauss quadrature
//!   (the integrand adj(J)ᵀ·∂N/∂ξ is at most cubic in each natural coordinate); with b̄, a linear displacement field
//!   gives its exact strain and an interior node of a patch is in equilibrium under constant stress;
//! - hourglass vectors γ_α orthogonal to every linear field (Σ_I γ_αI = 0, Σ_I γ_αI·x_jI = 0), so the patch test sees
//!   no hourglass force, and a 12×12 hourglass stiffness K_q acting on the hourglass coordinates q_iα = Σ_I γ_αI·u_iI.
//!
//! Internal force of displacements u: ε = sym(Σ_I u_I ⊗ b̄_I), σ = D·ε, f_iI = V·σ_ij·b̄_jI, plus the hourglass force
//! f_iI = Σ_α γ_αI·(K_q·q)_iα with energy ½·qᵀK_q q. Two stabilisations ([`Stabilisation`]):
//! - `Stiffness { coefficient: κ }` — Flanagan–Belytschko: γ_α = Γ_α − (Γ_α·x_j)·b̄_j for the four base vectors Γ_α
//!   (ηζ, ζξ, ξη, ξηζ at the nodes) and K_q = Q·I, Q = κ·(λ + 2μ)·V·(Σ b̄·b̄)/8 (κ = 0.05 is between the LS-DYNA type-4
//!   default 0.1 and the 0.03 often used for thin layers; [M]). Too soft in bending with few elements per layer.
//! - `AssumedStrain` — the physical stabilisation: γ_α the exact dual of Γ_α in the basis {1, x, y, z, Γ_1..Γ_4}
//!   (γ_α·Γ_β = δ_αβ), and K_q[(i,α),(j,β)] = (Γ_α e_i)ᵀ·K_ref·(Γ_β e_j) with K_ref the incompatible-mode element
//!   ([`super::reference`]), whose strain field in the hourglass modes is the linear strain of bending. A box then
//!   bends exactly (ν = 0) with one element through the thickness, as Belytschko–Bindeman's stabilisation does. The
//!   energy it stores is physical bending energy; the energy account still reports it as "hourglass", as LS-DYNA does.
//!
//! Node order: bottom face (ζ = −1) counter-clockwise seen from above, then the top face likewise.

use crate::error::TrackError;
use crate::material::Elastic;

use super::box_kernel::{BoxShape, SLOT};
use super::reference::{adjugate, determinant, incompatible_mode_stiffness, jacobian, shape_derivatives};
use seq_macro::seq;

/// Natural coordinates of the nodes.
pub(crate) const XI: [[f64; 3]; 8] = [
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

/// How the hourglass modes are stabilised.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Stabilisation {
    /// Flanagan–Belytschko stiffness control with coefficient κ in [0, 0.5].
    Stiffness {
        /// Hourglass coefficient κ [1].
        coefficient: f64,
    },
    /// Assumed-strain (incompatible-mode) stabilisation: physical bending stiffness, no coefficient.
    AssumedStrain,
}

/// The (row, column) entries of K_q that an axis-parallel box's assumed-strain stabilisation fills (index
/// 4·direction + mode): each mode couples to itself and to the modes of the other directions whose strains combine
/// with its own (shear and Poisson coupling).
pub const BOX_PATTERN: [(u8, u8); 24] = [
    (0, 0),
    (0, 5),
    (0, 10),
    (1, 1),
    (1, 4),
    (2, 2),
    (2, 8),
    (3, 3),
    (4, 1),
    (4, 4),
    (5, 0),
    (5, 5),
    (5, 10),
    (6, 6),
    (6, 9),
    (7, 7),
    (8, 2),
    (8, 8),
    (9, 6),
    (9, 9),
    (10, 0),
    (10, 5),
    (10, 10),
    (11, 11),
];

/// A precomputed element shape and material (shared by all elements of the same shape).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Hex8 {
    /// Volume [m³].
    pub volume: f64,
    /// Uniform-strain gradients b̄_I [1/m].
    pub gradient: [[f64; 3]; 8],
    /// Hourglass vectors γ_α [1].
    pub hourglass: [[f64; 8]; 4],
    /// Hourglass stiffness K_q [N/m], index 4·direction + mode.
    pub hourglass_stiffness: [[f64; 12]; 12],
    /// The entries of K_q above 1e-12 of its largest, (row, column, value): 24 of 144 for a box.
    pub hourglass_entries: Vec<(u8, u8, f64)>,
    /// For an axis-parallel box with edges L_j: c_j = 1/(4L_j), where b̄_Ij = ξ_Ij·c_j and γ_α = Γ_α/8 — the
    /// kernel then works in the basis {1, ξ, η, ζ, ηζ, ζξ, ξη, ξηζ} with two 8-point Walsh–Hadamard butterflies per
    /// direction instead of dense products.
    pub box_scale: Option<[f64; 3]>,
    /// A box's K_q entries at [`BOX_PATTERN`] divided by 64, for the box kernel (a constant pattern the compiler
    /// unrolls): the kernel's hourglass coordinates q = a/8 and forces g = K_q·q/8 ([`super::box_kernel`]) with both
    /// eighths folded into the entries — exact, 1/64 being a power of two, so the forces are bitwise those of the
    /// unfolded form and 24 multiplications per batch fewer.
    pub box_hourglass: [f64; 24],
    lambda: f64,
    mu: f64,
}

/// Energies of a state [J].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct InternalEnergy {
    /// Strain energy of the physical stresses.
    pub strain: f64,
    /// Energy stored in the hourglass springs.
    pub hourglass: f64,
}

impl InternalEnergy {
    /// The energies of two parts added (`self` first).
    pub fn then(self, other: Self) -> Self {
        Self { strain: self.strain + other.strain, hourglass: self.hourglass + other.hourglass }
    }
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
    /// Precompute element `index` (for messages) with nodes at coordinates `x`.
    pub fn new(
        index: usize,
        x: &[[f64; 3]; 8],
        material: &Elastic,
        stabilisation: Stabilisation,
    ) -> Result<Self, TrackError> {
        let gauss = 1.0 / 3f64.sqrt();
        let mut volume = 0.0;
        let mut integral = [[0.0; 3]; 8];
        for gp in XI.iter() {
            let p = [gp[0] * gauss, gp[1] * gauss, gp[2] * gauss];
            let dn = shape_derivatives(&p);
            let j = jacobian(x, &p);
            let det = determinant(&j);
            if det.is_nan() || det <= 0.0 {
                return Err(TrackError::BadElement {
                    element: index,
                    why: format!(
                        "Jacobian determinant {det:e} ≤ 0 at a Gauss point (inverted or degenerate; check the node order)"
                    ),
                });
            }
            // ∂N/∂x·det = adj(J)·∂N/∂ξ (weights 1)
            let adj = adjugate(&j);
            volume += det;
            for i in 0..8 {
                for m in 0..3 {
                    integral[i][m] += adj[m][0] * dn[i][0] + adj[m][1] * dn[i][1] + adj[m][2] * dn[i][2];
                }
            }
        }
        let gradient = integral.map(|g| g.map(|v| v / volume));
        let (lambda, mu) = (material.lambda(), material.mu());
        let base = base_vectors();
        let (hourglass, hourglass_stiffness) = match stabilisation {
            Stabilisation::Stiffness { coefficient } => {
                if !(0.0..=0.5).contains(&coefficient) {
                    return Err(TrackError::InvalidParameter {
                        name: "hourglass coefficient",
                        value: coefficient,
                        range: "in [0, 0.5]",
                    });
                }
                let mut gamma = base;
                for h in gamma.iter_mut() {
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
                let q = coefficient * (lambda + 2.0 * mu) * volume * bb / 8.0;
                let mut k = [[0.0; 12]; 12];
                for (r, row) in k.iter_mut().enumerate() {
                    row[r] = q;
                }
                (gamma, k)
            }
            Stabilisation::AssumedStrain => {
                let gamma = dual_hourglass_vectors(x, &base).ok_or_else(|| TrackError::BadElement {
                    element: index,
                    why: "the hourglass base is degenerate for this geometry".into(),
                })?;
                let reference = incompatible_mode_stiffness(x, material).ok_or_else(|| TrackError::BadElement {
                    element: index,
                    why: "the incompatible-mode reference stiffness is singular".into(),
                })?;
                let mut k = [[0.0; 12]; 12];
                for i in 0..3 {
                    for a in 0..4 {
                        let mut mode = [[0.0; 3]; 8];
                        for n in 0..8 {
                            mode[n][i] = base[a][n];
                        }
                        let f = super::reference::apply(&reference, &mode);
                        for j in 0..3 {
                            for b in 0..4 {
                                k[4 * j + b][4 * i + a] = (0..8).map(|n| base[b][n] * f[n][j]).sum();
                            }
                        }
                    }
                }
                (gamma, k)
            }
        };
        let largest = hourglass_stiffness.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
        let hourglass_entries = (0..12)
            .flat_map(|r| (0..12).map(move |c| (r, c)))
            .filter(|&(r, c)| hourglass_stiffness[r][c].abs() > 1e-12 * largest)
            .map(|(r, c)| (r as u8, c as u8, hourglass_stiffness[r][c]))
            .collect();
        let scale: [f64; 3] = std::array::from_fn(|j| gradient[0][j].abs());
        let is_box = stabilisation == Stabilisation::AssumedStrain
            && (0..8).all(|n| (0..3).all(|j| (gradient[n][j] - XI[n][j] * scale[j]).abs() <= 1e-12 * scale[j]))
            && (0..4).all(|a| (0..8).all(|n| (hourglass[a][n] - base[a][n] / 8.0).abs() <= 1e-12));
        // A box's K_q has the fixed pattern BOX_PATTERN (measured: 24 entries for every box); anything outside it
        // sends the element to the general kernel.
        let in_pattern = |r: usize, c: usize| BOX_PATTERN.contains(&(r as u8, c as u8));
        let fits =
            (0..12).all(|r| (0..12).all(|c| in_pattern(r, c) || hourglass_stiffness[r][c].abs() <= 1e-12 * largest));
        let box_scale = (is_box && fits).then_some(scale);
        let box_hourglass = BOX_PATTERN.map(|(r, c)| hourglass_stiffness[r as usize][c as usize] / 64.0);
        Ok(Self {
            volume,
            gradient,
            hourglass,
            hourglass_stiffness,
            hourglass_entries,
            box_scale,
            box_hourglass,
            lambda,
            mu,
        })
    }

    /// Stress (σxx, σyy, σzz, σxy, σyz, σzx) [Pa] of a displacement gradient ∂u_i/∂x_j.
    pub fn stress_of_gradient(&self, grad: &[[f64; 3]; 3]) -> [f64; 6] {
        let trace = grad[0][0] + grad[1][1] + grad[2][2];
        let (l, m) = (self.lambda, self.mu);
        [
            l * trace + 2.0 * m * grad[0][0],
            l * trace + 2.0 * m * grad[1][1],
            l * trace + 2.0 * m * grad[2][2],
            m * (grad[0][1] + grad[1][0]),
            m * (grad[1][2] + grad[2][1]),
            m * (grad[2][0] + grad[0][2]),
        ]
    }

    /// Nodal forces (physical plus hourglass) for nodal displacements `u`, without the split kept for the energy
    /// account: the kernel of the explicit steps between checks.
    #[inline(always)]
    pub fn forces(&self, u: &[[f64; 3]; 8]) -> [[f64; 3]; 8] {
        self.forces_with::<false>(u).0
    }

    /// [`Self::forces`] and the energies stored by them: strain ½V·σ:∇u and hourglass ½q·K_q·q [J] — the same
    /// account as [`Self::internal_forces`] (½ f·u of each part) at the lean kernel's cost.
    #[inline(always)]
    pub fn forces_and_energy(&self, u: &[[f64; 3]; 8]) -> ([[f64; 3]; 8], InternalEnergy) {
        let (f, [strain, hourglass]) = self.forces_with::<true>(u);
        (f, InternalEnergy { strain, hourglass })
    }

    /// The lean kernel; with `ENERGY` it also returns (strain, hourglass) energy.
    #[inline(always)]
    fn forces_with<const ENERGY: bool>(&self, u: &[[f64; 3]; 8]) -> ([[f64; 3]; 8], [f64; 2]) {
        if let Some(shape) = self.box_shape() {
            return self.box_forces::<ENERGY>(u, &shape);
        }
        let mut grad = [[0.0; 3]; 3];
        for n in 0..8 {
            for i in 0..3 {
                for j in 0..3 {
                    grad[i][j] += u[n][i] * self.gradient[n][j];
                }
            }
        }
        let trace = grad[0][0] + grad[1][1] + grad[2][2];
        let (l, m) = (self.lambda * self.volume, self.mu * self.volume);
        let (sxy, syz, szx) =
            (m * (grad[0][1] + grad[1][0]), m * (grad[1][2] + grad[2][1]), m * (grad[0][2] + grad[2][0]));
        let s = [
            [l * trace + 2.0 * m * grad[0][0], sxy, szx],
            [sxy, l * trace + 2.0 * m * grad[1][1], syz],
            [szx, syz, l * trace + 2.0 * m * grad[2][2]],
        ];
        let mut q = [0.0; 12];
        for i in 0..3 {
            for a in 0..4 {
                let g = &self.hourglass[a];
                q[4 * i + a] = g[0] * u[0][i]
                    + g[1] * u[1][i]
                    + g[2] * u[2][i]
                    + g[3] * u[3][i]
                    + g[4] * u[4][i]
                    + g[5] * u[5][i]
                    + g[6] * u[6][i]
                    + g[7] * u[7][i];
            }
        }
        let mut k = [0.0; 12];
        for &(r, c, v) in &self.hourglass_entries {
            k[r as usize] += v * q[c as usize];
        }
        let energy = if ENERGY { energies(&s, &grad, &q, &k) } else { [0.0; 2] };
        let mut force = [[0.0; 3]; 8];
        for n in 0..8 {
            let b = &self.gradient[n];
            for i in 0..3 {
                force[n][i] = s[i][0] * b[0]
                    + s[i][1] * b[1]
                    + s[i][2] * b[2]
                    + self.hourglass[0][n] * k[4 * i]
                    + self.hourglass[1][n] * k[4 * i + 1]
                    + self.hourglass[2][n] * k[4 * i + 2]
                    + self.hourglass[3][n] * k[4 * i + 3];
            }
        }
        (force, energy)
    }

    /// The box kernel's shape data, if this is a box ([`Hex8::box_scale`]).
    #[inline(always)]
    pub(crate) fn box_shape(&self) -> Option<BoxShape<'_>> {
        self.box_scale.map(|scale| BoxShape {
            scale,
            lambda_volume: self.lambda * self.volume,
            mu_volume: self.mu * self.volume,
            hourglass: &self.box_hourglass,
        })
    }

    /// [`Self::forces`] of a box: the one-lane case of [`super::box_kernel::box_forces`].
    #[inline(always)]
    fn box_forces<const ENERGY: bool>(&self, u: &[[f64; 3]; 8], shape: &BoxShape<'_>) -> ([[f64; 3]; 8], [f64; 2]) {
        let mut w = [[[0.0; 1]; 8]; 3];
        seq!(N in 0..8 {
            seq!(I in 0..3 {
                w[I][SLOT[N]] = [u[N][I]];
            });
        });
        let (r, [[strain], [hourglass]]) = super::box_kernel::box_forces::<super::box_kernel::Portable<1>, ENERGY>(
            super::box_kernel::Portable,
            shape,
            w,
        );
        let mut f = [[0.0; 3]; 8];
        seq!(N in 0..8 {
            seq!(I in 0..3 {
                f[N][I] = r[I][SLOT[N]][0];
            });
        });
        (f, [strain, hourglass])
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
        let stress = self.stress_of_gradient(&grad);
        let s =
            [[stress[0], stress[3], stress[5]], [stress[3], stress[1], stress[4]], [stress[5], stress[4], stress[2]]];
        let mut force = [[0.0; 3]; 8];
        for n in 0..8 {
            for i in 0..3 {
                force[n][i] = self.volume
                    * (s[i][0] * self.gradient[n][0] + s[i][1] * self.gradient[n][1] + s[i][2] * self.gradient[n][2]);
            }
        }
        let mut q = [0.0; 12];
        for i in 0..3 {
            for (a, g) in self.hourglass.iter().enumerate() {
                q[4 * i + a] = (0..8).map(|n| g[n] * u[n][i]).sum();
            }
        }
        let mut hourglass_force = [[0.0; 3]; 8];
        for i in 0..3 {
            for (a, g) in self.hourglass.iter().enumerate() {
                let row = &self.hourglass_stiffness[4 * i + a];
                let s: f64 = row.iter().zip(&q).map(|(k, q)| k * q).sum();
                for n in 0..8 {
                    hourglass_force[n][i] += g[n] * s;
                }
            }
        }
        for n in 0..8 {
            for i in 0..3 {
                force[n][i] += hourglass_force[n][i];
            }
        }
        ElementForces { force, stress, hourglass_force }
    }
}

/// Strain energy ½Σ s_ij·∇u_ij (s = V·σ, symmetric) and hourglass energy ½Σ q_r·k_r (k = K_q·q) [J].
#[inline(always)]
fn energies(s: &[[f64; 3]; 3], grad: &[[f64; 3]; 3], q: &[f64; 12], k: &[f64; 12]) -> [f64; 2] {
    let mut strain = 0.0;
    for i in 0..3 {
        for j in 0..3 {
            strain += s[i][j] * grad[i][j];
        }
    }
    let hourglass: f64 = q.iter().zip(k).map(|(a, b)| a * b).sum();
    [0.5 * strain, 0.5 * hourglass]
}

/// The dual of the hourglass base in the nodal basis {1, x, y, z, Γ_1..Γ_4}: the rows of its inverse that belong to
/// the Γ_α, so γ_α·Γ_β = δ_αβ and γ_α is orthogonal to every linear field.
fn dual_hourglass_vectors(x: &[[f64; 3]; 8], base: &[[f64; 8]; 4]) -> Option<[[f64; 8]; 4]> {
    let a = nalgebra::SMatrix::<f64, 8, 8>::from_fn(|n, c| match c {
        0 => 1.0,
        1..=3 => x[n][c - 1] - x[0][c - 1],
        _ => base[c - 4][n],
    });
    let inverse = a.try_inverse()?;
    Some(std::array::from_fn(|alpha| std::array::from_fn(|n| inverse[(4 + alpha, n)])))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// MacNeal & Harder (1985) patch (fem-verification-and-performance.md §2.5): the unit cube split into seven
    /// distorted hexahedra around eight interior nodes.
    fn patch() -> (Vec<[f64; 3]>, Vec<[usize; 8]>) {
        let mut x = vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [1.0, 1.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
            [1.0, 0.0, 1.0],
            [1.0, 1.0, 1.0],
            [0.0, 1.0, 1.0],
        ];
        x.extend([
            [0.249, 0.342, 0.192],
            [0.826, 0.288, 0.288],
            [0.850, 0.649, 0.263],
            [0.273, 0.750, 0.230],
            [0.320, 0.186, 0.643],
            [0.677, 0.305, 0.683],
            [0.788, 0.693, 0.644],
            [0.165, 0.745, 0.702],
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
        for stabilisation in [Stabilisation::Stiffness { coefficient: 0.05 }, Stabilisation::AssumedStrain] {
            patch_test(stabilisation);
        }
    }

    fn patch_test(stabilisation: Stabilisation) {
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
            let h = Hex8::new(e, &xe, &material, stabilisation).unwrap();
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
        // The lean kernel gives the same forces.
        for (e, nodes) in elements.iter().enumerate() {
            let xe = nodes.map(|n| x[n]);
            let h = Hex8::new(e, &xe, &material, stabilisation).unwrap();
            let u: [[f64; 3]; 8] = std::array::from_fn(|i| {
                [1e-3 * xe[i][1] * xe[i][2], -2e-3 * xe[i][0] * xe[i][2], 1e-3 * xe[i][0] * xe[i][1]]
            });
            let (a, b) = (h.forces(&u), h.internal_forces(&u).force);
            for i in 0..8 {
                for c in 0..3 {
                    assert!(
                        (a[i][c] - b[i][c]).abs() <= 1e-12 * b.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs())),
                        "{a:?} {b:?}"
                    );
                }
            }
        }
        for n in 8..16 {
            for c in 0..3 {
                assert!(nodal[n][c].abs() < 1e-10 * 2000.0, "interior node {n} force {}", nodal[n][c]);
            }
        }
    }

    /// A single cube in each hourglass mode and direction: no strain, hence no stress, but a restoring hourglass
    /// force with both stabilisations (the assumed-strain one included: its reference element has no zero-energy mode).
    #[test]
    fn every_hourglass_mode_is_resisted_without_stress() {
        let x = XI.map(|n| [0.5 * (n[0] + 1.0), 0.5 * (n[1] + 1.0), 0.5 * (n[2] + 1.0)]);
        let material = Elastic::new(1e6, 0.25, 1.0).unwrap();
        for stabilisation in [Stabilisation::Stiffness { coefficient: 0.05 }, Stabilisation::AssumedStrain] {
            let h = Hex8::new(0, &x, &material, stabilisation).unwrap();
            let g = base_vectors();
            for mode in 0..4 {
                for direction in 0..3 {
                    let u: [[f64; 3]; 8] = std::array::from_fn(|i| {
                        let mut v = [0.0; 3];
                        v[direction] = 1e-3 * g[mode][i];
                        v
                    });
                    let r = h.internal_forces(&u);
                    assert!(r.stress.iter().all(|s| s.abs() < 1e-9), "{:?}", r.stress);
                    let work: f64 = (0..8).map(|i| (0..3).map(|c| r.force[i][c] * u[i][c]).sum::<f64>()).sum();
                    assert!(work > 1e-9, "{stabilisation:?} mode {mode} direction {direction}: work {work}");
                }
            }
        }
        let inverted = [x[4], x[5], x[6], x[7], x[0], x[1], x[2], x[3]];
        let e = Hex8::new(3, &inverted, &material, Stabilisation::AssumedStrain).unwrap_err().to_string();
        assert!(e.contains("element 3"), "{e}");
        let e = Hex8::new(0, &x, &material, Stabilisation::Stiffness { coefficient: 0.7 }).unwrap_err().to_string();
        assert!(e.contains("hourglass coefficient") && e.contains("0.7"), "{e}");
    }

    /// The box kernel (Walsh butterflies) gives the forces of the general one to 1e-12, and is used for boxes only.
    #[test]
    fn box_kernel_matches_the_general_forces() {
        let material = Elastic::new(3.25e10, 0.2, 2500.0).unwrap();
        let x = XI.map(|n| [1.0 + 0.15 * (n[0] + 1.0), -0.3 + 0.2 * (n[1] + 1.0), 0.05 * (n[2] + 1.0)]);
        let h = Hex8::new(0, &x, &material, Stabilisation::AssumedStrain).unwrap();
        assert!(h.box_scale.is_some(), "a box");
        let u: [[f64; 3]; 8] = std::array::from_fn(|i| {
            [((i * 7 + 1) as f64).sin() * 1e-4, ((i * 3 + 2) as f64).cos() * 1e-4, ((i * 5) as f64).sin() * 1e-4]
        });
        let (a, b) = (h.forces(&u), h.internal_forces(&u).force);
        let scale = b.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
        for i in 0..8 {
            for c in 0..3 {
                assert!((a[i][c] - b[i][c]).abs() <= 1e-12 * scale, "node {i} {c}: {} vs {}", a[i][c], b[i][c]);
            }
        }
        let (patch_x, elements) = patch();
        let xe = elements[0].map(|n| patch_x[n]);
        assert!(
            Hex8::new(0, &xe, &material, Stabilisation::AssumedStrain).unwrap().box_scale.is_none(),
            "a distorted element is no box"
        );
        // Every box, whatever its proportions and Poisson's ratio, fills only BOX_PATTERN and runs the box kernel.
        for nu in [0.0, 0.2, 0.3, 0.45] {
            let material = Elastic::new(3.25e10, nu, 2500.0).unwrap();
            for size in [[0.15, 0.2, 0.05], [0.1575, 0.1, 0.105], [1.0, 0.01, 0.3], [0.05, 2.0, 0.05]] {
                let x = XI.map(|n| [size[0] * (n[0] + 1.0), size[1] * (n[1] + 1.0), size[2] * (n[2] + 1.0)]);
                let h = Hex8::new(0, &x, &material, Stabilisation::AssumedStrain).unwrap();
                assert!(h.box_scale.is_some(), "box {size:?}, ν = {nu}");
                let (a, b) = (h.forces(&u), h.internal_forces(&u).force);
                let scale = b.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
                assert!(
                    (0..8).all(|i| (0..3).all(|c| (a[i][c] - b[i][c]).abs() <= 1e-12 * scale)),
                    "box {size:?}, ν = {nu}"
                );
            }
        }
    }

    /// What the "hourglass" energy of the assumed-strain element is: on a box the one-point element with its
    /// stabilisation stores exactly the energy ½uᵀK_ref u of the fully integrated incompatible-mode element
    /// (1e-12 relative, for random displacements, four proportions, ν = 0…0.45) — the constant-strain and the
    /// hourglass modes are orthogonal in K_ref over a box — so none of the energy the account books as hourglass is
    /// artificial: it is the element's bending energy. Every element of the slab track is a box (tested in
    /// `tests/slab_track.rs`), so the 2% criterion for spurious hourglass energy holds there with 0%. On a distorted element
    /// the two differ (printed).
    #[test]
    fn assumed_strain_energy_is_the_reference_element_energy_on_boxes() {
        let u: [[f64; 3]; 8] = std::array::from_fn(|i| {
            [((i * 7 + 1) as f64).sin() * 1e-4, ((i * 3 + 2) as f64).cos() * 1e-4, ((i * 5) as f64).sin() * 1e-4]
        });
        let reference_energy = |x: &[[f64; 3]; 8], material: &Elastic| {
            let k = incompatible_mode_stiffness(x, material).unwrap();
            let f = super::super::reference::apply(&k, &u);
            0.5 * (0..8).map(|n| (0..3).map(|c| f[n][c] * u[n][c]).sum::<f64>()).sum::<f64>()
        };
        for nu in [0.0, 0.2, 0.45] {
            let material = Elastic::new(3.25e10, nu, 2500.0).unwrap();
            for size in [[0.15, 0.2, 0.05], [0.1575, 0.1, 0.105], [1.0, 0.01, 0.3], [0.05, 2.0, 0.05]] {
                let x = XI.map(|n| [size[0] * (n[0] + 1.0), size[1] * (n[1] + 1.0), size[2] * (n[2] + 1.0)]);
                let h = Hex8::new(0, &x, &material, Stabilisation::AssumedStrain).unwrap();
                let (_, e) = h.forces_and_energy(&u);
                let exact = reference_energy(&x, &material);
                assert!(e.hourglass > 1e-3 * e.strain, "the field has hourglass content: {e:?}");
                assert!(
                    (e.strain + e.hourglass - exact).abs() <= 1e-12 * exact,
                    "box {size:?}, ν = {nu}: {e:?} vs {exact}"
                );
            }
        }
        let (patch_x, elements) = patch();
        let material = Elastic::new(3.25e10, 0.2, 2500.0).unwrap();
        let xe = elements[0].map(|n| patch_x[n]);
        let (_, e) = Hex8::new(0, &xe, &material, Stabilisation::AssumedStrain).unwrap().forces_and_energy(&u);
        let exact = reference_energy(&xe, &material);
        println!(
            "distorted element: one-point + stabilisation {:.6e} J, reference {exact:.6e} J ({:+.2}%)",
            e.strain + e.hourglass,
            100.0 * (e.strain + e.hourglass - exact) / exact
        );
    }

    /// The lean kernel's energies equal ½ f·u of the physical and of the hourglass part of the general forces, to
    /// 1e-12 relative, on a box and on a distorted element, for both stabilisations.
    #[test]
    fn lean_kernel_energies_match_the_split_forces() {
        let material = Elastic::new(3.25e10, 0.2, 2500.0).unwrap();
        let (patch_x, elements) = patch();
        let boxed = XI.map(|n| [1.0 + 0.15 * (n[0] + 1.0), -0.3 + 0.2 * (n[1] + 1.0), 0.05 * (n[2] + 1.0)]);
        let distorted = elements[0].map(|n| patch_x[n]);
        let u: [[f64; 3]; 8] = std::array::from_fn(|i| {
            [((i * 7 + 1) as f64).sin() * 1e-4, ((i * 3 + 2) as f64).cos() * 1e-4, ((i * 5) as f64).sin() * 1e-4]
        });
        for x in [boxed, distorted] {
            for stabilisation in [Stabilisation::AssumedStrain, Stabilisation::Stiffness { coefficient: 0.05 }] {
                let h = Hex8::new(0, &x, &material, stabilisation).unwrap();
                let r = h.internal_forces(&u);
                let dot = |f: &[[f64; 3]; 8]| {
                    0.5 * (0..8).map(|n| (0..3).map(|c| f[n][c] * u[n][c]).sum::<f64>()).sum::<f64>()
                };
                let hourglass = dot(&r.hourglass_force);
                let strain = dot(&r.force) - hourglass;
                let (_, e) = h.forces_and_energy(&u);
                let scale = strain.abs() + hourglass.abs();
                assert!(hourglass > 1e-6 * scale, "the displacements excite the hourglass modes");
                assert!((e.strain - strain).abs() <= 1e-12 * scale, "strain {} vs {strain}", e.strain);
                assert!((e.hourglass - hourglass).abs() <= 1e-12 * scale, "hourglass {} vs {hourglass}", e.hourglass);
            }
        }
    }

    /// Pure bending of a box beam with one element through its depth (ν = 0, so the exact field is u_x = −κ·x·z,
    /// u_z = κx²/2 with z from the mid-plane): with the assumed-strain stabilisation the interior nodes are in
    /// equilibrium and the energy is ½EIκ²L to 1e-10; Flanagan–Belytschko control with κ = 0.05 stores far less (the
    /// element is too soft in bending), which is why the slab and plate use the former.
    #[test]
    fn assumed_strain_bends_exactly_with_one_element_through_the_depth() {
        let (length, depth, width, elements) = (2.0_f64, 0.2_f64, 0.3_f64, 10);
        let material = Elastic::new(3e10, 0.0, 2500.0).unwrap();
        let curvature = 1e-3;
        let field = |p: [f64; 3]| [-curvature * p[0] * p[2], 0.0, 0.5 * curvature * p[0] * p[0]];
        let exact = 0.5 * material.young * width * depth.powi(3) / 12.0 * curvature * curvature * length;
        let mut energies = Vec::new();
        for stabilisation in [Stabilisation::AssumedStrain, Stabilisation::Stiffness { coefficient: 0.05 }] {
            let dx = length / elements as f64;
            let mut energy = 0.0;
            let mut nodal = std::collections::HashMap::<(i64, i64), [f64; 3]>::new();
            for e in 0..elements {
                let x: [[f64; 3]; 8] = std::array::from_fn(|i| {
                    let n = XI[i];
                    [dx * (e as f64 + 0.5 * (n[0] + 1.0)), 0.5 * width * n[1], 0.5 * depth * n[2]]
                });
                let h = Hex8::new(e, &x, &material, stabilisation).unwrap();
                let u = x.map(field);
                let r = h.internal_forces(&u);
                for i in 0..8 {
                    energy += 0.5 * (0..3).map(|c| r.force[i][c] * u[i][c]).sum::<f64>();
                    let key =
                        ((x[i][0] / dx).round() as i64, (x[i][2] * 1e3).round() as i64 * 10 + (x[i][1] > 0.0) as i64);
                    let f = nodal.entry(key).or_insert([0.0; 3]);
                    for c in 0..3 {
                        f[c] += r.force[i][c];
                    }
                }
            }
            energies.push(energy);
            if stabilisation == Stabilisation::AssumedStrain {
                assert!((energy / exact - 1.0).abs() < 1e-10, "bending energy {energy} vs {exact}");
                for ((ix, _), f) in &nodal {
                    if *ix > 0 && *ix < elements as i64 {
                        assert!(
                            f.iter().all(|v| v.abs() < 1e-10 * material.young * depth * curvature * depth),
                            "interior node force {f:?}"
                        );
                    }
                }
            }
        }
        println!(
            "pure bending energy / exact: assumed strain {:.6}, FB κ = 0.05 {:.4}",
            energies[0] / exact,
            energies[1] / exact
        );
        assert!(energies[1] / exact < 0.5, "FB control is soft in bending: {}", energies[1] / exact);
    }
}
