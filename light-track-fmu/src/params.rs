//! The light track's parameters: one table ([`SPECS`], [`INTEGERS`]) with each parameter's FMI name, unit, default,
//! accepted range and source.
//!
//! Rail and foundation defaults: the CHN60 rail on the slab track's WJ-7 fasteners with the slab held rigid
//! ([`WinklerRail::default`]). Geometry defaults: the paper's 5 m / 10 mm heave at the FE track's crest, here as rail
//! geometry (Model-A's reading, §2.2). Contact defaults: as the slab-track FMU's (friction 0.3, dry rail,
//! railway-data.md §4; the linearised geometry's conicity 0.15, tread angle 0.025 rad, flange clearance 8 mm and
//! flange stiffness 15 MN/m are engineering estimates [L]).

use fmi2_export::IntegerParameter;
use track_solver::light::{LightRails, LightTrack, WinklerRail};
use track_solver::wheels::RailSurface;
use wheel_rail::contact::ContactModel;
use wheel_rail::geometry::EitherGeometry;
use wheel_rail::heave::{CosineHeave, HeaveShape};

const BIG: f64 = 1e13;

fmi2_export::parameter_table! {
    /// Validated light-track parameters, SI units. Each field's doc states its unit, default and source.
    pub struct LightTrackParams;
    table SPECS;
    /// Length of the rails from x = 0 [m] (default 1000: room for a long run; the model costs nothing per metre).
    length: "track.length" ["m"] = 1000.0, 1.0, 1e7;
    /// Largest substep of the contact evaluation and of the rails' integration [s] (default 1e-5: a tenth of the
    /// usual 1e-4 s macro step, and a fiftieth of the Winkler rail's stable step under a 200 kN wheel).
    substep: "track.substep_max" ["s"] = 1e-5, 1e-8, 1e-3;
    /// Rail bending stiffness EI [N·m²] (default 6.595e6: CHN60, 205 GPa × 3.217e-5 m⁴, railway-data.md §3 [H]).
    bending_stiffness: "rail.bending_stiffness" ["N.m2"] = 2.05e11 * 3.217e-5, 1.0, BIG;
    /// Rail mass per length [kg/m] (default 60.64: CHN60, railway-data.md §3 [H]).
    rail_mass: "rail.mass_per_length" ["kg/m"] = 7830.0 * 7.745e-3, 0.1, 1e5;
    /// Foundation stiffness per length of rail [N/m²] (default 63.5e6: the 40 MN/m fastener over its 0.63 m
    /// spacing, railway-data.md §3 [M]).
    foundation_k: "foundation.stiffness" ["N/m2"] = 4e7 / 0.63, 1.0, BIG;
    /// Foundation damping per length of rail [N·s/m²] (default 79.4e3: the fastener's 50 kN·s/m over 0.63 m [M]).
    foundation_c: "foundation.damping" ["N.s/m2"] = 5e4 / 0.63, 0.0, BIG;
    /// Rail-geometry amplitude [m] (default 0.010, the paper's 10 mm heave, Eq. 1): + a heave, − a dip, 0 flat.
    geometry_amplitude: "geometry.amplitude" ["m"] = 0.010, -0.2, 0.2;
    /// Rail-geometry wavelength [m] (default 5, the paper's 5 m case).
    geometry_wavelength: "geometry.wavelength" ["m"] = 5.0, 0.01, 500.0;
    /// Position of the geometry's crest (or trough) [m] (default 59.535, the slab-track FMU's heave crest).
    geometry_crest: "geometry.crest" ["m"] = 59.535, 0.0, 1e7;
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
    extra {
        /// Rails: 0 rigid, 1 Winkler (the default: the rail's deflection under the wheels).
        rails: i32 = 1;
        /// Hertz contact constant: 0 worn tread (the paper's Eq. 4), 1 conical tread.
        tread: i32 = 0;
        /// Contact geometry: 0 linearised, 1 S1002/UIC60 profiles ([`track_slot::ContactChoice::geometry`]).
        geometry: i32 = 0;
        /// Track irregularity: 0 none, 1 Chinese ballastless (TB/T 3352-2014), 2 German low, 3 German high.
        irregularity_spectrum: i32 = 0;
        /// Seed of the irregularity's random phases.
        irregularity_seed: i32 = 1;
        /// A measured irregularity CSV used instead of the spectrum (empty: none).
        irregularity_file: String = String::new();
    }
}

/// The integer parameters.
pub const INTEGERS: &[IntegerParameter<LightTrackParams>] = &[
    IntegerParameter {
        name: "rails",
        range: (0, 1),
        doc: "Rails: 0 rigid, 1 Euler-Bernoulli beams on a Winkler foundation (the deflection under each wheel)",
        get: |p| p.rails,
        set: |p, v| p.rails = v,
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

impl LightTrackParams {
    /// Check every parameter against its range.
    pub fn validate(&self) -> Result<(), String> {
        fmi2_export::parameter::check_every(SPECS, INTEGERS, self).map_err(|e| e.to_string())
    }

    /// The track for `wheelsets` wheelsets.
    pub fn track(&self, wheelsets: usize) -> Result<LightTrack, String> {
        let rails = if self.rails == 1 {
            LightRails::Winkler(WinklerRail {
                bending_stiffness: self.bending_stiffness,
                mass_per_length: self.rail_mass,
                stiffness: self.foundation_k,
                damping: self.foundation_c,
            })
        } else {
            LightRails::Rigid
        };
        LightTrack::new(rails, (0.0, self.length), wheelsets, self.substep).map_err(|e| e.to_string())
    }

    /// What the wheels see of the rails: the track irregularity ([`Self::irregularity`]) and the rail geometry
    /// both rails carry, the cosine of Eq. 1 with the signed amplitude sampled at 1/200 of its wavelength
    /// (interpolated linearly between). Refused when the geometry does not lie on the rails.
    pub fn surface(&self) -> Result<RailSurface, String> {
        let mut surface = RailSurface::flat();
        if let Some(r) = self.irregularity().profile(self.length)? {
            surface = surface.with_irregularity(&r).map_err(|e| e.to_string())?;
        }
        if self.geometry_amplitude == 0.0 {
            return Ok(surface);
        }
        let (half, crest) = (0.5 * self.geometry_wavelength, self.geometry_crest);
        if crest - half < 0.0 || crest + half > self.length {
            return Err(format!(
                "parameter geometry.crest = {crest} [m] is invalid: the geometry [{}, {}] m must lie on the rails [0, {}] m",
                crest - half,
                crest + half,
                self.length
            ));
        }
        let shape = CosineHeave::new(self.geometry_amplitude.abs(), self.geometry_wavelength, crest)
            .map_err(|e| e.to_string())?;
        let sign = self.geometry_amplitude.signum();
        let n = 200;
        let x: Vec<f64> = (0..=n).map(|i| crest - half + self.geometry_wavelength * i as f64 / n as f64).collect();
        let z: Vec<f64> = x.iter().map(|&x| sign * shape.elevation(x)).collect();
        surface.with_vertical(&x, &[z.clone(), z]).map_err(|e| e.to_string())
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

    /// The wheel–rail contact ([`track_slot::ContactChoice`]).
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

    #[test]
    fn defaults_are_the_solvers_and_a_geometry_off_the_rails_is_refused() {
        let p = LightTrackParams::default();
        p.validate().unwrap();
        assert!(fmi2_export::parameter::check_table(SPECS).is_empty());
        match p.track(4).unwrap().rails() {
            LightRails::Winkler(w) => assert_eq!(*w, WinklerRail::default()),
            LightRails::Rigid => panic!("the default is Winkler"),
        }
        let s = p.surface().unwrap();
        assert!((s.at(0, 59.535).vertical - 0.010).abs() < 1e-12);
        let dip = LightTrackParams { geometry_amplitude: -0.001, ..p.clone() }.surface().unwrap();
        assert!((dip.at(1, 59.535).vertical + 0.001).abs() < 1e-12);
        let e = LightTrackParams { geometry_crest: 999.0, ..p }.surface().unwrap_err();
        assert!(e.contains("geometry.crest = 999"), "{e}");
    }

    /// A measured irregularity file and a spectrum's sample add to the geometry the wheels see.
    #[test]
    fn a_measured_file_or_a_spectrum_adds_to_the_rail_geometry() {
        let path = std::env::temp_dir().join(format!("light-track-irregularity-{}.csv", std::process::id()));
        let r = wheel_rail::irregularity::RailIrregularity {
            x: vec![0.0, 1000.0],
            vertical_left: vec![1e-3, 1e-3],
            vertical_right: vec![0.0, 2e-3],
            lateral_left: vec![0.0, 0.0],
            lateral_right: vec![0.0, 0.0],
        };
        r.write_csv(&path).unwrap();
        let p = LightTrackParams { irregularity_file: path.display().to_string(), ..Default::default() };
        let s = p.surface().unwrap();
        std::fs::remove_file(&path).unwrap();
        assert!((s.at(0, 59.535).vertical - (1e-3 + 0.010)).abs() < 1e-12);
        assert!((s.at(1, 500.0).vertical - 1e-3).abs() < 1e-12);
        let p = LightTrackParams { irregularity_spectrum: 1, ..Default::default() };
        let (a, b) = (p.surface().unwrap(), p.surface().unwrap());
        assert_eq!(a, b);
        assert!(a.at(0, 300.0).vertical != 0.0);
        let e = LightTrackParams { irregularity_file: "/nonexistent.csv".into(), ..Default::default() }
            .surface()
            .unwrap_err();
        assert!(e.contains("irregularity.file"), "{e}");
    }
}
