//! Vehicle parameters: one table ([`SPECS`]) gives each parameter's name, unit, default, accepted range and source; the
//! struct, its defaults, validation and the FMI parameter list are generated from it.
//!
//! Sources: the paper's Table 1 (masses, inertias, suspension stiffness and damping, axle and bogie distance, wheel
//! radius) is authoritative; geometry Table 1 lacks comes from `railway-data.md` §2 with its confidence mark. Table 1's
//! primary values are per axle box (four per bogie), secondary values per air spring (two per bogie) [M].
//! Car-body pitch and yaw inertia default to 2.70e6 kg·m², the physical reading of Table 1's printed 2.70e5
//! (railway-data.md §2: a 25 m, 48 t body has ≈ M·L²/12 ≈ 2.5e6 kg·m²).
//!
//! Ranges are inclusive and are exactly what the FMU declares as `min` and `max`: a quantity that must be positive has
//! a small positive floor (1 kg, 1 kg·m², 1 N/m, 0.01 m) instead of an open bound at zero, which `min` cannot express.

use crate::error::VehicleError;

/// The description of one real parameter of [`VehicleParams`] (the export layer's table entry).
pub type ParamSpec = fmi2_export::RealParameter<VehicleParams>;

const BIG: f64 = 1e12;

fmi2_export::parameter_table! {
    /// Validated vehicle parameters, SI units. Each field's doc states its unit, default and source.
    pub struct VehicleParams;
    table SPECS;
    /// Car-body mass [kg] (default 48,000, Table 1).
    carbody_mass: "carbody.mass" ["kg"] = 48_000.0, 1.0, 1e6;
    /// Bogie-frame mass [kg] (default 3,200, Table 1).
    bogie_mass: "bogie.mass" ["kg"] = 3_200.0, 1.0, 1e5;
    /// Wheelset mass [kg] (default 2,400, Table 1).
    wheelset_mass: "wheelset.mass" ["kg"] = 2_400.0, 1.0, 1e5;
    /// Car-body roll inertia [kg·m²] (default 1.15e5, Table 1).
    carbody_ixx: "carbody.Ixx" ["kg.m2"] = 1.15e5, 1.0, 1e8;
    /// Car-body pitch inertia [kg·m²] (default 2.70e6: Table 1 prints 2.70e5, railway-data.md §2 explains the physical reading).
    carbody_iyy: "carbody.Iyy" ["kg.m2"] = 2.70e6, 1.0, 1e8;
    /// Car-body yaw inertia [kg·m²] (default 2.70e6, as for pitch).
    carbody_izz: "carbody.Izz" ["kg.m2"] = 2.70e6, 1.0, 1e8;
    /// Bogie-frame roll inertia [kg·m²] (default 3,200, Table 1).
    bogie_ixx: "bogie.Ixx" ["kg.m2"] = 3_200.0, 1.0, 1e7;
    /// Bogie-frame pitch inertia [kg·m²] (default 7,200, Table 1).
    bogie_iyy: "bogie.Iyy" ["kg.m2"] = 7_200.0, 1.0, 1e7;
    /// Bogie-frame yaw inertia [kg·m²] (default 6,800, Table 1).
    bogie_izz: "bogie.Izz" ["kg.m2"] = 6_800.0, 1.0, 1e7;
    /// Wheelset roll inertia [kg·m²] (default 1,200, Table 1).
    wheelset_ixx: "wheelset.Ixx" ["kg.m2"] = 1_200.0, 1.0, 1e6;
    /// Wheelset spin inertia about the axle [kg·m²] (default 120; not in Table 1 [L]: order of published wheelset data
    /// sets, e.g. the Manchester benchmark vehicle's ≈ 1.1e2).
    wheelset_iyy: "wheelset.Iyy" ["kg.m2"] = 120.0, 1.0, 1e6;
    /// Wheelset yaw inertia [kg·m²] (default 1,200, Table 1).
    wheelset_izz: "wheelset.Izz" ["kg.m2"] = 1_200.0, 1.0, 1e6;
    /// Primary longitudinal stiffness per axle box [N/m] (default 9.00e6, Table 1).
    primary_kx: "primary.kx" ["N/m"] = 9.0e6, 1.0, BIG;
    /// Primary lateral stiffness per axle box [N/m] (default 3.00e6, Table 1).
    primary_ky: "primary.ky" ["N/m"] = 3.0e6, 1.0, BIG;
    /// Primary vertical stiffness per axle box [N/m] (default 1.04e6, Table 1).
    primary_kz: "primary.kz" ["N/m"] = 1.04e6, 1.0, BIG;
    /// Primary longitudinal damping per axle box [N·s/m] (default 0, Table 1).
    primary_cx: "primary.cx" ["N.s/m"] = 0.0, 0.0, BIG;
    /// Primary lateral damping per axle box [N·s/m] (default 0, Table 1).
    primary_cy: "primary.cy" ["N.s/m"] = 0.0, 0.0, BIG;
    /// Primary vertical damping per axle box [N·s/m] (default 45e3, Table 1).
    primary_cz: "primary.cz" ["N.s/m"] = 45.0e3, 0.0, BIG;
    /// Secondary longitudinal stiffness per air spring [N/m] (default 0.24e6, Table 1).
    secondary_kx: "secondary.kx" ["N/m"] = 0.24e6, 1.0, BIG;
    /// Secondary lateral stiffness per air spring [N/m] (default 0.24e6, Table 1).
    secondary_ky: "secondary.ky" ["N/m"] = 0.24e6, 1.0, BIG;
    /// Secondary vertical stiffness per air spring [N/m] (default 0.40e6, Table 1).
    secondary_kz: "secondary.kz" ["N/m"] = 0.40e6, 1.0, BIG;
    /// Secondary longitudinal damping per side [N·s/m] (default 500e3, Table 1), acting in the yaw dampers
    /// (railway-data.md §2: Table 1's 500 kN·s/m likely stands for them); the slope of the linear yaw-damper law.
    secondary_cx: "secondary.cx" ["N.s/m"] = 500.0e3, 0.0, BIG;
    /// Secondary lateral damping per air spring [N·s/m] (default 30e3, Table 1).
    secondary_cy: "secondary.cy" ["N.s/m"] = 30.0e3, 0.0, BIG;
    /// Secondary vertical damping per side [N·s/m] (default 50e3, Table 1), in the vertical dampers.
    secondary_cz: "secondary.cz" ["N.s/m"] = 50.0e3, 0.0, BIG;
    /// Distance between the two wheelsets of a bogie [m] (default 2.50, Table 1).
    axle_distance: "geometry.axle_distance" ["m"] = 2.50, 0.01, 10.0;
    /// Distance between the bogie pivots [m] (default 17.375, Table 1).
    bogie_distance: "geometry.bogie_distance" ["m"] = 17.375, 0.01, 40.0;
    /// Nominal wheel rolling radius r0 [m] (default 0.46, Table 1).
    wheel_radius: "geometry.wheel_radius" ["m"] = 0.46, 0.01, 1.0;
    /// Car-body centre-of-gravity height above the rail top [m] (default 1.6, range 1.5–1.8, railway-data.md §2 [L]).
    carbody_cg_height: "geometry.carbody_cg_height" ["m"] = 1.6, 0.01, 5.0;
    /// Bogie-frame centre-of-gravity height above the rail top [m] (default 0.50, railway-data.md §2 [M]).
    bogie_cg_height: "geometry.bogie_cg_height" ["m"] = 0.50, 0.01, 2.0;
    /// Half lateral spacing of primary springs and dampers [m] (default 1.0, railway-data.md §2 [M]).
    primary_half_spacing: "geometry.primary_half_spacing" ["m"] = 1.0, 0.01, 2.0;
    /// Half lateral spacing of the air springs [m] (default 1.0, range 1.0–1.23, railway-data.md §2 [L]).
    secondary_half_spacing: "geometry.secondary_half_spacing" ["m"] = 1.0, 0.01, 2.0;
    /// Half lateral spacing of the secondary vertical dampers [m] (default 1.32, railway-data.md §2 [L]).
    vertical_damper_half_spacing: "geometry.vertical_damper_half_spacing" ["m"] = 1.32, 0.01, 2.0;
    /// Half lateral spacing of the yaw dampers [m] (default 1.3, railway-data.md §2 [M/L]).
    yaw_damper_half_spacing: "geometry.yaw_damper_half_spacing" ["m"] = 1.3, 0.01, 2.0;
    /// Height of the secondary suspension's upper attachment (car body side) above the rail top [m]
    /// (default 0.95, range 0.9–1.0, railway-data.md §2 [M]).
    secondary_top_height: "geometry.secondary_top_height" ["m"] = 0.95, 0.01, 3.0;
    /// Height of the secondary suspension's lower attachment (bogie side), also of the yaw dampers and the lateral bump
    /// stop, above the rail top [m] (default 0.70, range 0.63–0.8, railway-data.md §2 [M]).
    secondary_bottom_height: "geometry.secondary_bottom_height" ["m"] = 0.70, 0.01, 3.0;
    /// Anti-roll bar torsional stiffness per bogie [N·m/rad] (default 2.5e6, railway-data.md §2 generic [M/L]).
    anti_roll_stiffness: "secondary.anti_roll_stiffness" ["N.m/rad"] = 2.5e6, 0.0, BIG;
    /// Free lateral clearance of the secondary lateral bump stop per bogie [m] (default 0.04; no source in
    /// railway-data.md, engineering estimate [L]; inactive in static and small-amplitude runs).
    lateral_stop_clearance: "secondary.lateral_stop_clearance" ["m"] = 0.04, 0.0, 1.0;
    /// Stiffness of the secondary lateral bump stop beyond its clearance [N/m] (default 5e6, engineering estimate [L]).
    lateral_stop_stiffness: "secondary.lateral_stop_stiffness" ["N/m"] = 5.0e6, 0.0, BIG;
    /// Gravitational acceleration [m/s²] (default 9.81, the value behind the data sheet's 78.48 kN per wheel).
    gravity: "gravity" ["m/s2"] = 9.81, 0.0, 100.0;
    /// Running speed [m/s] (default 83.33 = 300 km/h, the paper's case).
    speed: "speed" ["m/s"] = 83.33, 0.0, 150.0;
    /// Initial longitudinal track position of wheelset 1 [m] (default 25.0: the whole vehicle starts on the paper's
    /// 120 m model with 5 m to spare behind the last wheelset).
    x0: "x0" ["m"] = 25.0, -1e7, 1e7;
    extra {
        /// Yaw-damper characteristic: 0 = linear with `secondary.cx` (Table 1), 1 = the generic EMU force–velocity
        /// curve of railway-data.md §2 [M/L] (13.2 kN at 0.01 m/s, 20.5 kN at 0.03 m/s, 25.75 kN from 0.2 m/s).
        yaw_damper_curve: i32 = 0;
        /// Suspension levelling (default on): the reference lengths of the air springs (levelling valves) and of
        /// the primary coil springs (their free length for the design load) are set so that the car body and the
        /// bogie frames sit at their design heights in static equilibrium. Off, every spring has its unloaded
        /// length at the design pose and the bodies sag under their weight (car body 0.358 m, bogie frames
        /// 0.064 m with the defaults: [`crate::equilibrium`]).
        levelling: bool = true;
    }
}

impl VehicleParams {
    /// The spec named `name`.
    pub fn spec(name: &str) -> Option<&'static ParamSpec> {
        SPECS.iter().find(|s| s.name == name)
    }

    /// Check every parameter and their consistency.
    pub fn validate(&self) -> Result<(), VehicleError> {
        fmi2_export::parameter::check_all(SPECS, self)?;
        if !(0..=1).contains(&self.yaw_damper_curve) {
            return Err(VehicleError::InvalidParameter {
                name: "secondary.yaw_damper_curve".into(),
                value: self.yaw_damper_curve as f64,
                unit: "1",
                range: "0 (linear) or 1 (generic EMU curve)".into(),
            });
        }
        if self.secondary_top_height <= self.secondary_bottom_height {
            return Err(VehicleError::Inconsistent(format!(
                "geometry.secondary_top_height = {} m must lie above geometry.secondary_bottom_height = {} m",
                self.secondary_top_height, self.secondary_bottom_height
            )));
        }
        if self.bogie_distance <= self.axle_distance {
            return Err(VehicleError::Inconsistent(format!(
                "geometry.bogie_distance = {} m must exceed geometry.axle_distance = {} m (bogies would overlap)",
                self.bogie_distance, self.axle_distance
            )));
        }
        Ok(())
    }

    /// Total vehicle mass [kg]: car body + 2 bogies + 4 wheelsets (64,000 kg by default).
    pub fn total_mass(&self) -> f64 {
        self.carbody_mass + 2.0 * self.bogie_mass + 4.0 * self.wheelset_mass
    }

    /// Static vertical wheel–rail force per wheelset [N]: total weight / 4 (156.96 kN by default).
    pub fn static_wheelset_load(&self) -> f64 {
        self.total_mass() * self.gravity / 4.0
    }

    /// Nominal rolling angular velocity Ω0 = V / r0 [rad/s].
    pub fn nominal_spin_rate(&self) -> f64 {
        self.speed / self.wheel_radius
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid_and_give_78_48_kn_per_wheel() {
        let p = VehicleParams::default();
        p.validate().unwrap();
        assert_eq!(p.total_mass(), 64_000.0);
        assert!((p.static_wheelset_load() / 2.0 - 78_480.0).abs() < 1e-6);
    }

    /// The declared range is the accepted one, to the last bit at both ends (issue 18: `carbody.mass` declared
    /// `min="0.0"` but refused 0).
    #[test]
    fn validation_accepts_exactly_the_declared_range() {
        for s in SPECS {
            assert!(s.check(s.min.next_down()).is_err() && s.check(s.max.next_up()).is_err(), "{}", s.name);
        }
        let problems = fmi2_export::parameter::check_table(SPECS);
        assert!(problems.is_empty(), "{problems:?}");
    }

    #[test]
    fn a_negative_mass_is_rejected_by_name() {
        let mut p = VehicleParams { carbody_mass: -1.0, ..Default::default() };
        let e = p.validate().unwrap_err().to_string();
        assert!(e.contains("carbody.mass") && e.contains("-1"), "{e}");
        p.carbody_mass = f64::NAN;
        assert!(p.validate().unwrap_err().to_string().contains("carbody.mass"));
    }
}
