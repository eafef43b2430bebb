//! The reference stiffness behind the assumed-strain hourglass stabilisation: the 8-node hexahedron with Wilson's
//! incompatible modes in Taylor's form (Wilson, Taylor, Doherty & Ghaboussi 1973; Taylor, Beresford & Wilson, IJNME
//! 10:1211, 1976), integrated with 2×2×2 Gauss points and the nine internal modes condensed out.
//!
//! Displacements u = Σ_I N_I u_I + Σ_k P_k α_k with P = (1 − ξ², 1 − η², 1 − ζ²) per direction; Taylor's correction
//! evaluates the internal-mode gradients with the centre Jacobian, ∂P_k/∂x = (det J₀/det J)·J₀⁻ᵀ·∂P_k/∂ξ, so that
//! ∫ ∂P_k/∂x dV = 0 and the element passes the patch test on distorted meshes. K = K_uu − K_uα·K_αα⁻¹·K_αu. For
//! rectangular boxes the element reproduces pure bending exactly (ν = 0), which is what one-point elements lack in thin
//! layers; Belytschko & Bindeman (CMAME 105:225, 1993) derive their assumed-strain stabilisation from the same field
//! (fem-verification-and-performance.md §1).

use nalgebra::{SMatrix, SVector};

use super::hex8::XI;
use crate::material::Elastic;

type Matrix24 = SMatrix<f64, 24, 24>;

/// The condensed 24×24 stiffness (node-major: 3·I + direction) of the element with nodes at `x`. `None` when the
/// geometry is degenerate (a non-positive Jacobian; [`super::hex8::Hex8::new`] reports that case first).
pub fn incompatible_mode_stiffness(x: &[[f64; 3]; 8], material: &Elastic) -> Option<Matrix24> {
    let d = elasticity(material);
    let centre = jacobian(x, &[0.0; 3]);
    let det0 = determinant(&centre);
    let adj0 = adjugate(&centre);
    let gauss = 1.0 / 3f64.sqrt();
    let mut kuu = Matrix24::zeros();
    let mut kua = SMatrix::<f64, 24, 9>::zeros();
    let mut kaa = SMatrix::<f64, 9, 9>::zeros();
    for gp in XI.iter() {
        let p = [gp[0] * gauss, gp[1] * gauss, gp[2] * gauss];
        let j = jacobian(x, &p);
        let det = determinant(&j);
        if !(det > 0.0 && det0 > 0.0) {
            return None;
        }
        let adj = adjugate(&j);
        let dn = shape_derivatives(&p);
        let mut b = SMatrix::<f64, 6, 24>::zeros();
        for (i, dni) in dn.iter().enumerate() {
            let g: [f64; 3] = std::array::from_fn(|m| (0..3).map(|k| adj[m][k] * dni[k]).sum::<f64>() / det);
            fill_strain_columns(&mut b, 3 * i, g);
        }
        let mut gm = SMatrix::<f64, 6, 9>::zeros();
        for k in 0..3 {
            let mut dp = [0.0; 3];
            dp[k] = -2.0 * p[k];
            // Taylor: (det J₀ / det J)·J₀⁻¹·∂P/∂ξ = adj(J₀)·∂P/∂ξ / det J
            let g: [f64; 3] = std::array::from_fn(|m| (0..3).map(|n| adj0[m][n] * dp[n]).sum::<f64>() / det);
            fill_strain_columns(&mut gm, 3 * k, g);
        }
        let db = d * b;
        let dg = d * gm;
        kuu += b.transpose() * db * det;
        kua += b.transpose() * dg * det;
        kaa += gm.transpose() * dg * det;
    }
    let kaa_inverse = kaa.try_inverse()?;
    Some(kuu - kua * kaa_inverse * kua.transpose())
}

/// Isotropic elasticity in Voigt order (xx, yy, zz, xy, yz, zx) with engineering shear strains.
fn elasticity(material: &Elastic) -> SMatrix<f64, 6, 6> {
    let (l, m) = (material.lambda(), material.mu());
    let mut d = SMatrix::<f64, 6, 6>::zeros();
    for i in 0..3 {
        for j in 0..3 {
            d[(i, j)] = l + if i == j { 2.0 * m } else { 0.0 };
        }
        d[(3 + i, 3 + i)] = m;
    }
    d
}

/// Strain-displacement columns for one vector unknown with gradient `g` = ∂φ/∂x.
fn fill_strain_columns<const C: usize>(b: &mut SMatrix<f64, 6, C>, column: usize, g: [f64; 3]) {
    for i in 0..3 {
        b[(i, column + i)] = g[i];
    }
    // xy, yz, zx
    b[(3, column)] = g[1];
    b[(3, column + 1)] = g[0];
    b[(4, column + 1)] = g[2];
    b[(4, column + 2)] = g[1];
    b[(5, column + 2)] = g[0];
    b[(5, column)] = g[2];
}

/// ∂N_I/∂ξ_k at natural point `p`.
pub(crate) fn shape_derivatives(p: &[f64; 3]) -> [[f64; 3]; 8] {
    std::array::from_fn(|i| {
        let n = XI[i];
        let f = |k: usize| 1.0 + n[k] * p[k];
        [n[0] * f(1) * f(2) / 8.0, n[1] * f(0) * f(2) / 8.0, n[2] * f(0) * f(1) / 8.0]
    })
}

/// J_km = ∂x_m/∂ξ_k at natural point `p`.
pub(crate) fn jacobian(x: &[[f64; 3]; 8], p: &[f64; 3]) -> [[f64; 3]; 3] {
    let dn = shape_derivatives(p);
    let mut j = [[0.0; 3]; 3];
    for i in 0..8 {
        for k in 0..3 {
            for m in 0..3 {
                j[k][m] += dn[i][k] * x[i][m];
            }
        }
    }
    j
}

pub(crate) fn determinant(j: &[[f64; 3]; 3]) -> f64 {
    j[0][0] * (j[1][1] * j[2][2] - j[1][2] * j[2][1]) - j[0][1] * (j[1][0] * j[2][2] - j[1][2] * j[2][0])
        + j[0][2] * (j[1][0] * j[2][1] - j[1][1] * j[2][0])
}

/// adj(J) = det(J)·J⁻¹.
pub(crate) fn adjugate(j: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    [
        [
            j[1][1] * j[2][2] - j[1][2] * j[2][1],
            j[0][2] * j[2][1] - j[0][1] * j[2][2],
            j[0][1] * j[1][2] - j[0][2] * j[1][1],
        ],
        [
            j[1][2] * j[2][0] - j[1][0] * j[2][2],
            j[0][0] * j[2][2] - j[0][2] * j[2][0],
            j[0][2] * j[1][0] - j[0][0] * j[1][2],
        ],
        [
            j[1][0] * j[2][1] - j[1][1] * j[2][0],
            j[0][1] * j[2][0] - j[0][0] * j[2][1],
            j[0][0] * j[1][1] - j[0][1] * j[1][0],
        ],
    ]
}

/// Apply a 24×24 matrix to nodal vectors.
pub(crate) fn apply(k: &Matrix24, u: &[[f64; 3]; 8]) -> [[f64; 3]; 8] {
    let v = SVector::<f64, 24>::from_fn(|r, _| u[r / 3][r % 3]);
    let f = k * v;
    std::array::from_fn(|i| [f[3 * i], f[3 * i + 1], f[3 * i + 2]])
}
