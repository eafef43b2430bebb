//! Parameters of the CRTS III slab-track model, with their defaults and sources, and their validation.
//!
//! Sources: the paper's Table 2 (layer dimensions and materials, groove cushion), railway-data.md §3 (rail, fasteners,
//! subgrade), fem-verification-and-performance.md §1 (penalty and mesh rules). Marks: [H] checked, [M] one source,
//! [L] estimate — as in the data sheet.

use crate::error::TrackError;
use crate::material::Elastic;
use crate::rail::RailSection;

/// The slab track.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TrackParameters {
    /// Model length [m], rounded to whole foundation plates (paper: 120 m; default 11 plates = 124.74 m).
    pub length: f64,
    /// Track slab: 5.60 × 2.50 × 0.21 m (Table 2), slab gap 0.07 m [L].
    pub slab: Layer,
    /// Gap between slabs (and between foundation plates, which end at slab gaps) [m] (0.07 [L]).
    pub slab_gap: f64,
    /// Self-compacting concrete layer, bonded to the slab: depth 0.10 m (Table 2). It is cast under each slab and
    /// takes the slab's plan: only its depth and material are used.
    pub scc: Layer,
    /// Foundation plate: 3.10 m wide, 0.10 m deep as Table 2 prints it (real plates ≈ 0.30 m; a parameter), length
    /// from `slabs_per_plate`.
    pub plate: Layer,
    /// Slabs per foundation plate (2, paper §2.1).
    pub slabs_per_plate: usize,
    /// Rails.
    pub rail: RailSection,
    /// Lateral position of each rail's node line, ± [m] (0.7465 m: the wheel–rail contact half-spacing b₀,
    /// railway-data.md §2 [H]).
    pub rail_half_spacing: f64,
    /// Height of the rail's node line (neutral axis) above the slab top [m] (0.11: pad and plate ≈ 0.03 m plus the
    /// CHN60 neutral axis ≈ 0.08 m above the foot [L]); geometry only — the fasteners act at the nodes.
    pub rail_height: f64,
    /// Absorbing rail ends: the reference frequency of the end dashpots [Hz] (500: above the rail-on-fastener cut-on
    /// ≈ 160 Hz, where the rail's waves propagate; [`crate::rail::Rail::end_dashpots`]); `None` leaves the ends free.
    /// The concrete needs none: slab and plate gaps stop its waves, and the subgrade damps them.
    pub rail_end_dashpots: Option<f64>,
    /// Fasteners.
    pub fastener: Fastener,
    /// Grooves of the foundation plate with their cushions (two per slab).
    pub groove: Groove,
    /// The isolation layer between SCC and foundation plate.
    pub isolation: Interface,
    /// The subgrade under the foundation plates.
    pub subgrade: Subgrade,
    /// Mesh density.
    pub mesh: MeshDensity,
    /// Gravity [m/s²] (9.81).
    pub gravity: f64,
    /// Memory the model may use [B] (default: the machine's available memory; a larger model is refused before it
    /// is built).
    pub memory_limit: Option<f64>,
}

/// A concrete layer.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Layer {
    /// Length along the track [m] (the foundation plate's follows from the slabs).
    pub length: f64,
    /// Width [m].
    pub width: f64,
    /// Depth [m].
    pub depth: f64,
    /// Material.
    pub material: Elastic,
}

/// A fastener (WJ-7 per the paper), a spring–damper in three directions plus roll between the rail node and the slab
/// top under it.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Fastener {
    /// Spacing [m] (0.63 [M]; the slab length plus gap must be a whole number of spacings).
    pub spacing: f64,
    /// Vertical stiffness [N/m] (40 MN/m [M], suggested default of railway-data.md §3).
    pub vertical_stiffness: f64,
    /// Vertical damping [N·s/m] (50 kN·s/m [M]).
    pub vertical_damping: f64,
    /// Lateral stiffness [N/m] (30 MN/m [M]).
    pub lateral_stiffness: f64,
    /// Lateral damping [N·s/m] (50 kN·s/m [M]).
    pub lateral_damping: f64,
    /// Longitudinal stiffness [N/m] (30 MN/m, taken equal to the lateral [L]; the data sheet only bounds the
    /// longitudinal resistance, > 9 kN per fastening).
    pub longitudinal_stiffness: f64,
    /// Longitudinal damping [N·s/m] (50 kN·s/m [L]).
    pub longitudinal_damping: f64,
    /// Rail-foot width over which the pad resists roll [m] (0.15, CHN60 foot [M]): roll stiffness k_v·b²/12, roll
    /// damping c_v·b²/12.
    pub foot_width: f64,
}

/// The concave grooves of the foundation plate and their cushions, the limiting structure.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Groove {
    /// Length along the track [m] (0.60, Table 2).
    pub length: f64,
    /// Width [m] (0.40, Table 2).
    pub width: f64,
    /// Cushion stiffness per groove, longitudinal and lateral each [N/m] (250 kN/mm, Table 2).
    pub stiffness: f64,
}

/// A compression-only penalty interface with Coulomb friction.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Interface {
    /// Friction coefficient μ [1] (isolation layer: 0.5, paper §2.1).
    pub friction: f64,
    /// Normal penalty stiffness per area [Pa/m] (1e11: a third of the SCC layer's E/h, so the interface adds
    /// ≈ 0.3% compliance, and its frequency stays below the concrete elements' — fem-verification §1 [L]).
    pub normal_stiffness: f64,
    /// Tangential (stick) penalty stiffness per area [Pa/m] (1e10 [L]).
    pub tangential_stiffness: f64,
}

/// The elastic subgrade support, compression-only with Coulomb friction, whose surface carries the heave.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Subgrade {
    /// Per-area stiffness [Pa/m] (190 MPa/m: K30 of the HSR bed surface, the top of the 60–190 MPa/m range of
    /// railway-data.md §3 [L]).
    pub stiffness: f64,
    /// Per-area damping [Pa·s/m] (80 kN·s/m³, mid of the 50–100 range [L]); acts where in contact.
    pub damping: f64,
    /// Friction coefficient [1] (0.5 [L]: the paper gives none; taken as the isolation layer's).
    pub friction: f64,
    /// Per-area tangential stiffness [Pa/m] (95 MPa/m: half the normal, a usual shear-to-normal ratio for granular
    /// beds [L]).
    pub tangential_stiffness: f64,
}

/// Mesh density.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct MeshDensity {
    /// Concrete elements per fastener bay along the track (≥ 1; 2 → 0.315 m, the coarse test default; 6 →
    /// 0.105 m, paper-class).
    pub elements_per_bay: usize,
    /// Target lateral element size [m] (0.4 coarse, 0.1 paper-class).
    pub lateral_size: f64,
    /// Element layers through the slab, SCC and plate depths (1, 1, 1 coarse; 2, 1, 1 paper-class).
    pub layers: [usize; 3],
    /// Rail elements per fastener bay (≥ 4, issue 4: at most a quarter of the spacing; 4 in both meshes — the
    /// rail's stable step falls with the square of its element length).
    pub rail_elements_per_bay: usize,
}

impl MeshDensity {
    /// The coarse mesh for tests (≈ 0.3 m).
    pub fn coarse() -> Self {
        Self { elements_per_bay: 2, lateral_size: 0.4, layers: [1, 1, 1], rail_elements_per_bay: 4 }
    }

    /// The paper-class mesh (≈ 0.1 m).
    pub fn paper_class() -> Self {
        Self { elements_per_bay: 6, lateral_size: 0.1, layers: [2, 1, 1], rail_elements_per_bay: 4 }
    }
}

impl Default for TrackParameters {
    fn default() -> Self {
        let slab = Elastic { young: 36.5e9, poisson: 0.2, density: 2500.0 };
        let cast = Elastic { young: 32.5e9, poisson: 0.2, density: 2500.0 };
        Self {
            length: 124.74,
            slab: Layer { length: 5.6, width: 2.5, depth: 0.21, material: slab },
            slab_gap: 0.07,
            scc: Layer { length: 5.6, width: 2.5, depth: 0.10, material: cast },
            plate: Layer { length: 11.27, width: 3.1, depth: 0.10, material: cast },
            slabs_per_plate: 2,
            rail: RailSection::chn60(),
            rail_half_spacing: 0.7465,
            rail_height: 0.11,
            rail_end_dashpots: Some(500.0),
            fastener: Fastener {
                spacing: 0.63,
                vertical_stiffness: 4e7,
                vertical_damping: 5e4,
                lateral_stiffness: 3e7,
                lateral_damping: 5e4,
                longitudinal_stiffness: 3e7,
                longitudinal_damping: 5e4,
                foot_width: 0.15,
            },
            groove: Groove { length: 0.6, width: 0.4, stiffness: 2.5e8 },
            isolation: Interface { friction: 0.5, normal_stiffness: 1e11, tangential_stiffness: 1e10 },
            subgrade: Subgrade { stiffness: 1.9e8, damping: 8e4, friction: 0.5, tangential_stiffness: 9.5e7 },
            mesh: MeshDensity::coarse(),
            gravity: 9.81,
            memory_limit: None,
        }
    }
}

fn positive(name: &'static str, value: f64) -> Result<f64, TrackError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(TrackError::InvalidParameter { name, value, range: "finite and > 0" })
    }
}

fn non_negative(name: &'static str, value: f64) -> Result<f64, TrackError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(TrackError::InvalidParameter { name, value, range: "finite and ≥ 0" })
    }
}

fn material(layer: &'static str, m: &Elastic) -> Result<(), TrackError> {
    Elastic::new(m.young, m.poisson, m.density).map(|_| ()).map_err(|e| match e {
        TrackError::InvalidParameter { value, range, name } => TrackError::InvalidParameter {
            name: match (layer, name.starts_with("Young"), name.starts_with("Poisson")) {
                ("slab", true, _) => "slab Young's modulus [Pa]",
                ("slab", _, true) => "slab Poisson's ratio",
                ("slab", _, _) => "slab density [kg/m³]",
                ("scc", true, _) => "SCC Young's modulus [Pa]",
                ("scc", _, true) => "SCC Poisson's ratio",
                ("scc", _, _) => "SCC density [kg/m³]",
                (_, true, _) => "foundation-plate Young's modulus [Pa]",
                (_, _, true) => "foundation-plate Poisson's ratio",
                _ => "foundation-plate density [kg/m³]",
            },
            value,
            range,
        },
        other => other,
    })
}

impl TrackParameters {
    /// The paper-class model: the defaults with the ≈ 0.1 m mesh.
    pub fn paper_class() -> Self {
        Self { mesh: MeshDensity::paper_class(), ..Self::default() }
    }

    /// Period of the slab pattern, slab length + gap [m].
    pub fn slab_period(&self) -> f64 {
        self.slab.length + self.slab_gap
    }

    /// Number of foundation plates the model length rounds to (≥ 1).
    pub fn plates(&self) -> usize {
        ((self.length / (self.slab_period() * self.slabs_per_plate as f64)).round() as usize).max(1)
    }

    /// The model's length after rounding to whole plates [m].
    pub fn model_length(&self) -> f64 {
        self.plates() as f64 * self.slabs_per_plate as f64 * self.slab_period()
    }

    /// Check every value and the fit of the components; the message names the parameter, its value and the range.
    pub fn validate(&self) -> Result<(), TrackError> {
        positive("model length [m]", self.length)?;
        positive("slab length [m]", self.slab.length)?;
        positive("slab width [m]", self.slab.width)?;
        positive("slab depth [m]", self.slab.depth)?;
        positive("SCC depth [m]", self.scc.depth)?;
        positive("foundation-plate width [m]", self.plate.width)?;
        positive("foundation-plate depth [m]", self.plate.depth)?;
        non_negative("slab gap [m]", self.slab_gap)?;
        material("slab", &self.slab.material)?;
        material("scc", &self.scc.material)?;
        material("plate", &self.plate.material)?;
        self.rail.validate()?;
        positive("rail half-spacing [m]", self.rail_half_spacing)?;
        non_negative("rail height above the slab [m]", self.rail_height)?;
        let f = &self.fastener;
        positive("fastener spacing [m]", f.spacing)?;
        positive("fastener vertical stiffness [N/m]", f.vertical_stiffness)?;
        positive("fastener lateral stiffness [N/m]", f.lateral_stiffness)?;
        positive("fastener longitudinal stiffness [N/m]", f.longitudinal_stiffness)?;
        non_negative("fastener vertical damping [N·s/m]", f.vertical_damping)?;
        non_negative("fastener lateral damping [N·s/m]", f.lateral_damping)?;
        non_negative("fastener longitudinal damping [N·s/m]", f.longitudinal_damping)?;
        positive("rail foot width [m]", f.foot_width)?;
        positive("groove length [m]", self.groove.length)?;
        positive("groove width [m]", self.groove.width)?;
        positive("groove cushion stiffness [N/m]", self.groove.stiffness)?;
        non_negative("isolation-layer friction coefficient", self.isolation.friction)?;
        positive("isolation-layer normal stiffness [Pa/m]", self.isolation.normal_stiffness)?;
        positive("isolation-layer tangential stiffness [Pa/m]", self.isolation.tangential_stiffness)?;
        positive("subgrade stiffness [Pa/m]", self.subgrade.stiffness)?;
        non_negative("subgrade damping [Pa·s/m]", self.subgrade.damping)?;
        non_negative("subgrade friction coefficient", self.subgrade.friction)?;
        positive("subgrade tangential stiffness [Pa/m]", self.subgrade.tangential_stiffness)?;
        positive("gravity [m/s²]", self.gravity)?;
        positive("lateral element size [m]", self.mesh.lateral_size)?;
        if self.slabs_per_plate == 0 {
            return Err(TrackError::InvalidParameter {
                name: "slabs per foundation plate", value: 0.0, range: "≥ 1"
            });
        }
        if self.mesh.elements_per_bay == 0 {
            return Err(TrackError::InvalidParameter {
                name: "concrete elements per fastener bay",
                value: 0.0,
                range: "≥ 1",
            });
        }
        if self.mesh.rail_elements_per_bay < 4 {
            return Err(TrackError::InvalidParameter {
                name: "rail elements per fastener bay",
                value: self.mesh.rail_elements_per_bay as f64,
                range: "≥ 4 (rail elements at most a quarter of the fastener spacing)",
            });
        }
        if let Some(l) = self.mesh.layers.iter().find(|l| **l == 0) {
            return Err(TrackError::InvalidParameter {
                name: "element layers (slab, SCC, plate)",
                value: *l as f64,
                range: "≥ 1 each",
            });
        }
        // Fit of the components.
        if self.slab.width > self.plate.width {
            return Err(TrackError::InvalidParameter {
                name: "slab width [m]",
                value: self.slab.width,
                range: "≤ the foundation-plate width (the slab would overhang the plate)",
            });
        }
        if self.rail_half_spacing >= 0.5 * self.slab.width {
            return Err(TrackError::InvalidParameter {
                name: "rail half-spacing [m]",
                value: self.rail_half_spacing,
                range: "< half the slab width",
            });
        }
        let bays = self.slab_period() / f.spacing;
        if (bays - bays.round()).abs() * f.spacing > 1e-6 || bays.round() < 1.0 {
            return Err(TrackError::InvalidParameter {
                name: "slab length + gap [m]",
                value: self.slab_period(),
                range: "a whole number of fastener spacings (the fastener pattern repeats from slab to slab)",
            });
        }
        let end = 0.5 * (self.slab.length - (bays.round() - 1.0) * f.spacing);
        if end <= 0.0 {
            return Err(TrackError::InvalidParameter {
                name: "slab gap [m]",
                value: self.slab_gap,
                range: "< one fastener spacing",
            });
        }
        if self.groove.length > 0.5 * self.slab.length || self.groove.width > self.slab.width {
            return Err(TrackError::InvalidParameter {
                name: "groove length [m]",
                value: self.groove.length,
                range: "≤ half the slab length, and the groove width ≤ the SCC width (two grooves per slab)",
            });
        }
        if let Some(f) = self.rail_end_dashpots {
            positive("rail end-dashpot frequency [Hz]", f)?;
        }
        if let Some(limit) = self.memory_limit {
            positive("memory limit [B]", limit)?;
        }
        Ok(())
    }
}
