//! Linear elastic isotropic material: σ = λ·tr(ε)·I + 2μ·ε, λ = Eν/((1+ν)(1−2ν)), μ = E/(2(1+ν)).
//! Table 2 of the paper gives E, ν and ρ of every layer (slab 36.5 GPa, SCC and foundation plate 32.5 GPa, ν = 0.2,
//! ρ = 2500 kg/m³; rail 205 GPa, ν = 0.3, ρ = 7830 kg/m³).

use crate::error::TrackError;

/// An isotropic linear elastic material.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Elastic {
    /// Young's modulus E [Pa].
    pub young: f64,
    /// Poisson's ratio ν [1].
    pub poisson: f64,
    /// Density ρ [kg/m³].
    pub density: f64,
}

impl Elastic {
    /// Check the values: E > 0, −1 < ν < 0.5, ρ > 0.
    pub fn new(young: f64, poisson: f64, density: f64) -> Result<Self, TrackError> {
        if !(young.is_finite() && young > 0.0) {
            return Err(TrackError::InvalidParameter {
                name: "Young's modulus [Pa]",
                value: young,
                range: "finite and > 0",
            });
        }
        if !(poisson > -1.0 && poisson < 0.5) {
            return Err(TrackError::InvalidParameter {
                name: "Poisson's ratio",
                value: poisson,
                range: "in (−1, 0.5)",
            });
        }
        if !(density.is_finite() && density > 0.0) {
            return Err(TrackError::InvalidParameter {
                name: "density [kg/m³]",
                value: density,
                range: "finite and > 0",
            });
        }
        Ok(Self { young, poisson, density })
    }

    /// Lamé's first parameter λ [Pa].
    pub fn lambda(&self) -> f64 {
        self.young * self.poisson / ((1.0 + self.poisson) * (1.0 - 2.0 * self.poisson))
    }

    /// Shear modulus μ [Pa].
    pub fn mu(&self) -> f64 {
        self.young / (2.0 * (1.0 + self.poisson))
    }

    /// Dilatational (P-wave) speed √((λ + 2μ)/ρ) [m/s], which bounds the stable step of an element.
    pub fn dilatational_speed(&self) -> f64 {
        ((self.lambda() + 2.0 * self.mu()) / self.density).sqrt()
    }
}
