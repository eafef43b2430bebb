//! The track FMU's parameters: one table ([`SPECS`]) with each parameter's FMI name, unit, default, accepted range
//! and source, mapped onto the solver's [`TrackParameters`] and the wheel–rail contact.
//!
//! Track defaults are those of [`TrackParameters::default`] (the paper's Table 2 and railway-data.md §3, with their
//! marks there; a test checks that the two agree). Contact defaults: friction 0.3 (dry rail, railway-data.md §4);
//! the linearised geometry's conicity 0.15, tread contact angle 0.025 rad, flange clearance 8 mm and flange stiffness
//! 15 MN/m have no verified source for the CRH3's wheels (railway-data.md §2 [L]: compute the conicity from the
//! profiles) and are engineering estimates to be set for the wheel–rail pair at hand.

use fmi2_export::IntegerParameter;
use track_solver::track::TrackParameters;
use track_solver::track::variants::Variant;
use wheel_rail::contact::ContactModel;
use wheel_rail::geometry::EitherGeometry;
use wheel_rail::heave::{CosineHeave, HeaveShape, MeasuredHeave};

const BIG: f64 = 1e13;

fmi2_export::parameter_table! {
    /// Validated track-FMU parameters, SI units. Each field's doc states its unit, default and source.
    pub struct TrackFmuParams;
    table SPECS;
    /// Frost-heave amplitude [m] (default 0.010, the paper's 10 mm case; Eq. 1).
    heave_amplitude: "heave.amplitude" ["m"] = 0.010, 0.0, 0.2;
    /// Frost-heave wavelength [m] (default 5, the paper's 5 m case; Eq. 1).
    heave_wavelength: "heave.wavelength" ["m"] = 5.0, 0.5, 500.0;
    /// Position of the heave crest along the track [m] (default 59.535: the middle of the first slab on the sixth of
    /// the default model's eleven foundation plates, as the paper-class run places it).
    heave_crest: "heave.crest" ["m"] = 59.535, 0.0, 1e5;
    /// Model length [m], rounded to whole foundation plates (default 124.74: eleven plates, the paper's ≈ 120 m).
    length: "track.length" ["m"] = 124.74, 11.34, 1e4;
    /// Rail Young's modulus [Pa] (default 205e9, Table 2).
    rail_young: "rail.young" ["Pa"] = 2.05e11, 1e6, 1e13;
    /// Rail density [kg/m³] (default 7830, Table 2).
    rail_density: "rail.density" ["kg/m3"] = 7830.0, 1.0, 1e5;
    /// Track-slab width [m] (default 2.50, Table 2).
    slab_width: "slab.width" ["m"] = 2.5, 1.6, 5.0;
    /// Track-slab depth [m] (default 0.21, Table 2).
    slab_depth: "slab.depth" ["m"] = 0.21, 0.02, 2.0;
    /// Track-slab Poisson's ratio [1] (default 0.20, Table 2).
    slab_poisson: "slab.poisson" ["1"] = 0.2, 0.0, 0.49;
    /// Self-compacting-concrete depth [m] (default 0.10, Table 2).
    scc_depth: "scc.depth" ["m"] = 0.10, 0.02, 2.0;
    /// Self-compacting-concrete density [kg/m³] (default 2500, Table 2).
    scc_density: "scc.density" ["kg/m3"] = 2500.0, 1.0, 1e5;
    /// Self-compacting-concrete Poisson's ratio [1] (default 0.20, Table 2).
    scc_poisson: "scc.poisson" ["1"] = 0.2, 0.0, 0.49;
    /// Foundation-plate width [m] (default 3.10, Table 2).
    plate_width: "plate.width" ["m"] = 3.1, 1.6, 10.0;
    /// Foundation-plate density [kg/m³] (default 2500, Table 2).
    plate_density: "plate.density" ["kg/m3"] = 2500.0, 1.0, 1e5;
    /// Foundation-plate Poisson's ratio [1] (default 0.20, Table 2).
    plate_poisson: "plate.poisson" ["1"] = 0.2, 0.0, 0.49;
    /// Concave-groove length along the track [m] (default 0.60, Table 2).
    groove_length: "groove.length" ["m"] = 0.6, 0.01, 5.0;
    /// Concave-groove width [m] (default 0.40, Table 2).
    groove_width: "groove.width" ["m"] = 0.4, 0.01, 3.0;
    /// Lateral element size of a custom mesh (`mesh = 2`) [m] (default 0.4, the coarse mesh's).
    mesh_lateral_size: "mesh.lateral_size" ["m"] = 0.4, 0.01, 2.5;
    /// Track-slab Young's modulus [Pa] (default 36.5e9, C60, Table 2).
    slab_young: "slab.young" ["Pa"] = 36.5e9, 1e6, 1e12;
    /// Track-slab density [kg/m³] (default 2500, Table 2).
    slab_density: "slab.density" ["kg/m3"] = 2500.0, 1.0, 1e5;
    /// Self-compacting-concrete Young's modulus [Pa] (default 32.5e9, C40, Table 2).
    scc_young: "scc.young" ["Pa"] = 32.5e9, 1e6, 1e12;
    /// Foundation-plate Young's modulus [Pa] (default 32.5e9, Table 2).
    plate_young: "plate.young" ["Pa"] = 32.5e9, 1e6, 1e12;
    /// Foundation-plate depth [m] (default 0.10 as Table 2 prints it; real plates are about 0.30 m).
    plate_depth: "plate.depth" ["m"] = 0.10, 0.02, 2.0;
    /// Fastener vertical stiffness [N/m] (default 40e6, WJ-7, railway-data.md §3 [M]).
    fastener_kz: "fastener.vertical_stiffness" ["N/m"] = 4e7, 1.0, BIG;
    /// Fastener vertical damping [N·s/m] (default 50e3, railway-data.md §3 [M]).
    fastener_cz: "fastener.vertical_damping" ["N.s/m"] = 5e4, 0.0, BIG;
    /// Fastener lateral stiffness [N/m] (default 30e6, railway-data.md §3 [M]).
    fastener_ky: "fastener.lateral_stiffness" ["N/m"] = 3e7, 1.0, BIG;
    /// Fastener lateral damping [N·s/m] (default 50e3, railway-data.md §3 [M]).
    fastener_cy: "fastener.lateral_damping" ["N.s/m"] = 5e4, 0.0, BIG;
    /// Subgrade stiffness per area [N/m³] (default 190e6, K30 of the HSR bed surface, railway-data.md §3 [L]).
    subgrade_k: "subgrade.stiffness" ["N/m3"] = 1.9e8, 1.0, BIG;
    /// Subgrade damping per area [N·s/m³] (default 80e3, railway-data.md §3 [L]).
    subgrade_c: "subgrade.damping" ["N.s/m3"] = 8e4, 0.0, BIG;
    /// Plate–subgrade friction coefficient [1] (default 0.5 [L]: the paper gives none).
    subgrade_friction: "subgrade.friction" ["1"] = 0.5, 0.0, 10.0;
    /// Isolation-layer friction coefficient [1] (default 0.5, paper §2.1).
    isolation_friction: "isolation.friction" ["1"] = 0.5, 0.0, 10.0;
    /// Groove-cushion stiffness per groove [N/m] (default 250e6, Table 2's 250 kN/mm).
    groove_stiffness: "groove.stiffness" ["N/m"] = 2.5e8, 1.0, BIG;
    /// Wheel–rail friction coefficient [1] (default 0.3, dry rail, railway-data.md §4).
    friction: "contact.friction" ["1"] = 0.3, 0.0, 1.0;
    /// Equivalent conicity of the linearised contact geometry [1] (default 0.15, engineering estimate [L]).
    conicity: "contact.conicity" ["1"] = 0.15, 0.0, 1.0;
    /// Tread contact angle of the linearised geometry [rad] (default 0.025, the 1:40 rail cant [L]).
    contact_angle: "contact.contact_angle" ["rad"] = 0.025, -1.0, 1.0;
    /// Lateral clearance before flange contact [m] (default 0.008 [L]).
    flange_clearance: "contact.flange_clearance" ["m"] = 0.008, 0.0, 0.1;
    /// Flange contact stiffness [N/m] (default 15e6 [L]).
    flange_stiffness: "contact.flange_stiffness" ["N/m"] = 1.5e7, 0.0, BIG;
    /// Nominal wheel rolling radius r0 [m] (default 0.46, Table 1), the reference of the wheelsets' z.
    wheel_radius: "wheel.radius" ["m"] = 0.46, 0.05, 2.0;
    /// Shortest wavelength of the track irregularity's band [m] (default 2: TB/T 3352-2014's band, railway-data.md §1).
    irregularity_shortest: "irregularity.shortest_wavelength" ["m"] = 2.0, 0.01, 100.0;
    /// Longest wavelength of the band [m] (default 200, TB/T 3352-2014).
    irregularity_longest: "irregularity.longest_wavelength" ["m"] = 200.0, 0.1, 1e4;
    /// Largest explicit substep as a share of the stable step 2/omega_max [1] (default 0.9, the margin every explicit
    /// run of the solver keeps); lower it for a convergence study in the substep.
    substep_safety: "solver.substep_safety" ["1"] = 0.9, 0.01, 0.99;
    extra {
        /// Model variant: 0 no frost, 1 Model-A (rail irregularity), 2 Model-B (irregularity and contact loss),
        /// 3 Model-C (the preloaded track), as the paper defines them (§2.2, [`track_solver::track::variants`]).
        variant: i32 = 0;
        /// Mesh: 0 coarse (0.315 m along the track, the fast default), 1 paper-class (0.105 m), 2 custom
        /// (`mesh.elements_per_bay`, `mesh.lateral_size`, `mesh.slab_layers`).
        mesh: i32 = 0;
        /// Custom mesh: concrete elements per 0.63 m fastener bay along the track (default 2, the coarse mesh's).
        mesh_elements_per_bay: i32 = 2;
        /// Custom mesh: element layers through the slab depth (default 1, the coarse mesh's).
        mesh_slab_layers: i32 = 1;
        /// Worker threads of the explicit step (0: one per core).
        threads: i32 = 0;
        /// Hertz contact constant: 0 worn tread (the paper's Eq. 4), 1 conical tread.
        tread: i32 = 0;
        /// Contact geometry: 0 linearised, 1 S1002/UIC60 profiles ([`track_slot::ContactChoice::geometry`]).
        geometry: i32 = 0;
        /// Coupling: 0 the wheel–rail contact inside the track (wheelset kinematics in, wrenches out), 1 rail state
        /// (wheel forces and positions in, rail surface out: for a vehicle with its own contact law).
        coupling: i32 = 0;
        /// Track irregularity: 0 none, 1 Chinese ballastless (TB/T 3352-2014), 2 German low, 3 German high.
        irregularity_spectrum: i32 = 0;
        /// Seed of the irregularity's random phases.
        irregularity_seed: i32 = 1;
        /// A measured irregularity CSV used instead of the spectrum (empty: none).
        irregularity_file: String = String::new();
        /// A measured heave profile CSV used instead of the cosine (empty: the cosine).
        heave_file: String = String::new();
        /// Preload cache directory (empty: no cache), [`crate::cache`].
        preload_cache: String = String::new();
    }
}

/// The subgrade's heave: the paper's cosine or a measured profile.
#[derive(Debug, Clone, PartialEq)]
pub enum Heave {
    /// Eq. 1.
    Cosine(CosineHeave),
    /// `heave.file`: x [m], z [m], linear between stations, the end values held beyond them.
    Measured(MeasuredHeave),
}

impl Heave {
    /// Where the heave is highest [m]: the probes of Positions A and B are placed by it.
    pub fn crest(&self) -> f64 {
        match self {
            Heave::Cosine(c) => 0.5 * (c.extent().0 + c.extent().1),
            Heave::Measured(m) => m.crest(),
        }
    }
}

impl HeaveShape for Heave {
    fn elevation(&self, x: f64) -> f64 {
        match self {
            Heave::Cosine(c) => c.elevation(x),
            Heave::Measured(m) => m.elevation(x),
        }
    }
}

/// The integer parameters.
pub const INTEGERS: &[IntegerParameter<TrackFmuParams>] = &[
    IntegerParameter {
        name: "variant",
        range: (0, 3),
        doc: "Model variant: 0 no frost, 1 Model-A (rail irregularity), 2 Model-B (irregularity and contact loss), \
3 Model-C (the preloaded track), as the paper defines them (section 2.2)",
        get: |p| p.variant,
        set: |p, v| p.variant = v,
    },
    IntegerParameter {
        name: "mesh",
        range: (0, 2),
        doc: "Mesh: 0 coarse (0.315 m along the track), 1 paper-class (0.105 m), 2 custom (mesh.elements_per_bay, \
mesh.lateral_size, mesh.slab_layers); a mesh larger than the available memory is refused at initialisation",
        get: |p| p.mesh,
        set: |p, v| p.mesh = v,
    },
    IntegerParameter {
        name: "mesh.elements_per_bay",
        range: (1, 63),
        doc: "Custom mesh (mesh = 2): concrete elements per 0.63 m fastener bay along the track (2: 0.315 m, 6: 0.105 m)",
        get: |p| p.mesh_elements_per_bay,
        set: |p, v| p.mesh_elements_per_bay = v,
    },
    IntegerParameter {
        name: "mesh.slab_layers",
        range: (1, 16),
        doc: "Custom mesh (mesh = 2): element layers through the slab depth",
        get: |p| p.mesh_slab_layers,
        set: |p, v| p.mesh_slab_layers = v,
    },
    IntegerParameter {
        name: "threads",
        range: (0, 256),
        doc: "Worker threads of the explicit step (0: one per core)",
        get: |p| p.threads,
        set: |p, v| p.threads = v,
    },
    IntegerParameter {
        name: "coupling",
        range: (0, 1),
        doc: "Coupling: 0 the wheel-rail contact inside the track (wheelset kinematics in, wrenches out), 1 rail state \
(wheel contact forces and positions in, rail surface position, velocity and slope out: for a vehicle with its own \
contact law)",
        get: |p| p.coupling,
        set: |p, v| p.coupling = v,
    },
    IntegerParameter {
        name: "irregularity.spectrum",
        range: (0, 3),
        doc: "Track irregularity on both rails: 0 none, 1 the Chinese HSR ballastless-track spectrum (TB/T 3352-2014), \
2 German low interference, 3 German high interference; sampled by inverse FFT over the track (irregularity.file, when \
given, is used instead)",
        get: |p| p.irregularity_spectrum,
        set: |p, v| p.irregularity_spectrum = v,
    },
    IntegerParameter {
        name: "irregularity.seed",
        range: (0, i32::MAX),
        doc: "Seed of the irregularity's random phases: the same seed, band and track give the same rails, bit for bit",
        get: |p| p.irregularity_seed,
        set: |p, v| p.irregularity_seed = v,
    },
    IntegerParameter {
        name: "contact.geometry",
        range: (0, 1),
        doc: "Contact geometry: 0 linearised (contact.conicity, contact_angle, flange_clearance, flange_stiffness), 1 the \
S1002 wheel on the UIC60 rail canted 1:40 (Manchester benchmark profiles, tabulated over +-15 mm; the four linearised \
parameters unused)",
        get: |p| p.geometry,
        set: |p, v| p.geometry = v,
    },
    IntegerParameter {
        name: "contact.tread",
        range: (0, 1),
        doc: "Hertz contact constant: 0 worn tread (the paper's Eq. 4), 1 conical tread",
        get: |p| p.tread,
        set: |p, v| p.tread = v,
    },
];

impl TrackFmuParams {
    /// Check every parameter: the reals against their table, the integers against theirs.
    pub fn validate(&self) -> Result<(), String> {
        fmi2_export::parameter::check_every(SPECS, INTEGERS, self).map_err(|e| e.to_string())?;
        if self.plate_width < self.slab_width {
            return Err(format!(
                "parameter plate.width = {} [m] is invalid: it must be ≥ slab.width = {} m (the slab rests on the plate)",
                self.plate_width, self.slab_width
            ));
        }
        Ok(())
    }

    /// The variant.
    pub fn variant(&self) -> Variant {
        match self.variant {
            1 => Variant::ModelA,
            2 => Variant::ModelB,
            3 => Variant::ModelC,
            _ => Variant::NoFrost,
        }
    }

    /// The solver's track parameters.
    pub fn track(&self) -> TrackParameters {
        let mut t = if self.mesh == 1 { TrackParameters::paper_class() } else { TrackParameters::default() };
        t.length = self.length;
        if self.mesh == 2 {
            t.mesh.elements_per_bay = self.mesh_elements_per_bay as usize;
            t.mesh.lateral_size = self.mesh_lateral_size;
            t.mesh.layers[0] = self.mesh_slab_layers as usize;
        }
        t.rail.young = self.rail_young;
        t.rail.density = self.rail_density;
        t.slab.width = self.slab_width;
        t.slab.depth = self.slab_depth;
        t.slab.material.poisson = self.slab_poisson;
        t.scc.width = self.slab_width;
        t.scc.depth = self.scc_depth;
        t.scc.material.density = self.scc_density;
        t.scc.material.poisson = self.scc_poisson;
        t.plate.width = self.plate_width;
        t.plate.material.density = self.plate_density;
        t.plate.material.poisson = self.plate_poisson;
        t.groove.length = self.groove_length;
        t.groove.width = self.groove_width;
        t.slab.material.young = self.slab_young;
        t.slab.material.density = self.slab_density;
        t.scc.material.young = self.scc_young;
        t.plate.material.young = self.plate_young;
        t.plate.depth = self.plate_depth;
        t.fastener.vertical_stiffness = self.fastener_kz;
        t.fastener.vertical_damping = self.fastener_cz;
        t.fastener.lateral_stiffness = self.fastener_ky;
        t.fastener.lateral_damping = self.fastener_cy;
        t.subgrade.stiffness = self.subgrade_k;
        t.subgrade.damping = self.subgrade_c;
        t.subgrade.friction = self.subgrade_friction;
        t.isolation.friction = self.isolation_friction;
        t.groove.stiffness = self.groove_stiffness;
        t
    }

    /// What the variant's start state depends on, the preload cache's key ([`crate::cache`]), with `heave` the
    /// one [`Self::heave`] gives.
    pub fn preload_input(&self, heave: &Heave) -> crate::cache::PreloadInput {
        let (cosine, measured) = match heave {
            _ if self.variant == 0 => ([0.0; 3], None),
            Heave::Cosine(_) => ([self.heave_amplitude, self.heave_wavelength, self.heave_crest], None),
            Heave::Measured(m) => ([0.0; 3], Some(m.clone())),
        };
        crate::cache::PreloadInput {
            version: env!("CARGO_PKG_VERSION").to_string(),
            track: self.track(),
            variant: self.variant(),
            heave: cosine,
            measured,
        }
    }

    /// The heave: the measured profile of `heave.file` when given, else the cosine of Eq. 1 (amplitude, wavelength,
    /// crest).
    pub fn heave(&self) -> Result<Heave, String> {
        if !self.heave_file.is_empty() {
            return MeasuredHeave::from_csv(std::path::Path::new(&self.heave_file))
                .map(Heave::Measured)
                .map_err(|e| format!("parameter heave.file = {:?}: {e}", self.heave_file));
        }
        CosineHeave::new(self.heave_amplitude, self.heave_wavelength, self.heave_crest)
            .map(Heave::Cosine)
            .map_err(|e| e.to_string())
    }

    /// The track-irregularity choices ([`track_slot::IrregularityChoice`]).
    pub fn irregularity(&self) -> track_slot::IrregularityChoice<'_> {
        track_slot::IrregularityChoice {
            spectrum: self.irregularity_spectrum,
            seed: self.irregularity_seed,
            shortest: self.irregularity_shortest,
            longest: self.irregularity_longest,
            file: &self.irregularity_file,
        }
    }

    /// The wheel–rail contact: linearised geometry, Hertz law of the chosen tread, steel, friction.
    pub fn contact(&self) -> Result<ContactModel<EitherGeometry>, String> {
        track_slot::ContactChoice {
            friction: self.friction,
            conicity: self.conicity,
            contact_angle: self.contact_angle,
            flange_clearance: self.flange_clearance,
            flange_stiffness: self.flange_stiffness,
            wheel_radius: self.wheel_radius,
            tread: self.tread,
            geometry: self.geometry,
        }
        .model()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The table's defaults are the solver's (so the FMU's defaults have the sources the solver documents).
    #[test]
    fn defaults_are_the_solvers_and_the_table_is_sound() {
        let p = TrackFmuParams::default();
        p.validate().unwrap();
        assert_eq!(p.track(), TrackParameters::default());
        assert!(
            fmi2_export::parameter::check_table(SPECS).is_empty(),
            "{:?}",
            fmi2_export::parameter::check_table(SPECS)
        );
        let t = track_solver::track::SlabTrack::new(&p.track()).unwrap();
        let plate = t.layout.plates[t.layout.plates.len() / 2];
        assert!((p.heave_crest - (plate.0 + 0.5 * t.parameters.slab.length)).abs() < 1e-9, "{plate:?}");
    }

    #[test]
    fn integers_out_of_range_are_refused_by_name() {
        let p = TrackFmuParams { variant: 4, ..Default::default() };
        let e = p.validate().unwrap_err();
        assert!(e.contains("variant = 4") && e.contains("≤ 3"), "{e}");
    }
}
