#![doc = include_str!("../README.md")]
#![deny(missing_docs)]

use fmi2_export::{Causality, Kind, Variable};
use track_solver::wheels::{WheelsetKinematics, WheelsetReport};
use wheel_rail::contact::ContactModel;
use wheel_rail::contact_table::{ProfilePair, contact_table};
use wheel_rail::geometry::{EitherGeometry, LinearGeometry, TabulatedGeometry};
use wheel_rail::hertz::{Elastic, HertzLaw, Tread};
use wheel_rail::irregularity::{Method, RailIrregularity, Sampling};
use wheel_rail::saturation::Friction;
use wheel_rail::spectrum::{Band, ChineseBallastless, German, Spectrum};

/// Wheelsets of the slot.
pub const WHEELSETS: usize = 4;

/// The slot's kinematics: (suffix, unit, description).
const KINEMATICS: [(&str, &str, &str); 11] = [
    ("x", "m", "longitudinal position of the centre from the start of the track model"),
    ("vx", "m/s", "longitudinal velocity (≥ 0)"),
    ("y", "m", "lateral displacement of the centre, +y left"),
    ("z", "m", "vertical displacement of the centre from r0 above the undeformed rail, +z up"),
    ("roll", "rad", "roll angle"),
    ("yaw", "rad", "yaw angle"),
    ("vy", "m/s", "lateral velocity"),
    ("vz", "m/s", "vertical velocity"),
    ("vroll", "rad/s", "roll rate"),
    ("vyaw", "rad/s", "yaw rate"),
    ("omega", "rad/s", "rolling angular velocity about the axle"),
];

/// The wrench components.
const WRENCH: [(&str, &str, &str); 6] = [
    ("Fx", "N", "longitudinal force"),
    ("Fy", "N", "lateral force, +y left"),
    ("Fz", "N", "vertical force, +z up"),
    ("Mx", "N.m", "moment about x"),
    ("My", "N.m", "moment about y"),
    ("Mz", "N.m", "moment about z"),
];

/// The wheels' names, index 0 left (rail 0), 1 right.
pub const SIDES: [&str; 2] = ["left", "right"];

/// A per-wheel output.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum WheelQuantity {
    /// Mean force on the wheel over the last step, component 0..3 (x, y, z).
    Force(usize),
    /// Largest vertical force over the last step's substeps.
    PeakFz,
    /// Compression at the end of the step.
    Compression,
    /// Creepage component (longitudinal, lateral, spin) at the end of the step.
    Creepage(usize),
    /// Rail vertical displacement under the wheel at the end of the step.
    RailZ,
    /// In contact at the end of the step (Boolean).
    InContact,
}

/// A slot variable's meaning.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SlotRole {
    /// Kinematic input `c` ([`WheelsetKinematics::NAMES`]) of wheelset `k`.
    Input(usize, usize),
    /// Wrench component `c` on wheelset `k`.
    Wrench(usize, usize),
    /// Quantity of wheel `w` (0 left, 1 right) of wheelset `k`.
    Wheel(usize, usize, WheelQuantity),
}

/// The names of the slot's kinematics (vehicle → track), wheelset by wheelset: `wheelset1.x` … `wheelset4.omega`.
pub fn kinematics_names() -> Vec<String> {
    kinematics_signals().into_iter().map(|(n, _)| n).collect()
}

/// The slot's kinematics with their units: (`wheelset1.x`, `m`) … (`wheelset4.omega`, `rad/s`).
pub fn kinematics_signals() -> Vec<(String, &'static str)> {
    (1..=WHEELSETS).flat_map(|k| KINEMATICS.iter().map(move |(n, u, _)| (format!("wheelset{k}.{n}"), *u))).collect()
}

/// The slot's wrench components with their units: (`wheelset1.Fx`, `N`) … (`wheelset4.Mz`, `N.m`).
pub fn wrench_signals() -> Vec<(String, &'static str)> {
    (1..=WHEELSETS).flat_map(|k| WRENCH.iter().map(move |(n, u, _)| (format!("wheelset{k}.{n}"), *u))).collect()
}

/// The names of the slot's wrench components (track → vehicle): `wheelset1.Fx` … `wheelset4.Mz`.
pub fn wrench_names() -> Vec<String> {
    wrench_signals().into_iter().map(|(n, _)| n).collect()
}

/// Start values of the inputs: the CRH3 of the vehicle FMU's defaults at rest on its wheels (wheelset 1 at 25 m,
/// 2.5 m axle and 17.375 m bogie distance, 300 km/h, pure rolling on r0 = 0.46 m).
pub fn default_inputs() -> [WheelsetKinematics; WHEELSETS] {
    let speed = 83.33;
    [0.0, 2.5, 17.375, 19.875].map(|offset| WheelsetKinematics {
        x: 25.0 - offset,
        vx: speed,
        omega: speed / 0.46,
        ..Default::default()
    })
}

/// The kinematics inputs of every wheelset, started at [`default_inputs`].
pub fn kinematics_inputs() -> Vec<(Variable, SlotRole)> {
    let starts = default_inputs();
    let mut out = Vec::new();
    for (k, start) in starts.iter().enumerate() {
        for (c, (name, unit, what)) in KINEMATICS.iter().enumerate() {
            let v = Variable::real_input(
                format!("wheelset{}.{name}", k + 1),
                unit,
                format!("Wheelset {} {what} (from the vehicle; extrapolated linearly over the step)", k + 1),
            )
            .with_start(start.values()[c]);
            out.push((v, SlotRole::Input(k, c)));
        }
    }
    out
}

/// The contact outputs of wheelset `k` (from 0): its wrench, then each wheel's results.
pub fn contact_outputs(k: usize) -> Vec<(Variable, SlotRole)> {
    let mut out = Vec::new();
    for (c, (name, unit, what)) in WRENCH.iter().enumerate() {
        let v = Variable::real_output(
            format!("wheelset{}.{name}", k + 1),
            unit,
            format!(
                "Wheel-rail wrench on wheelset {}: {what}; track frame, about the wheelset centre, mean over the last step (impulse / h)",
                k + 1
            ),
        );
        out.push((v, SlotRole::Wrench(k, c)));
    }
    for (w, side) in SIDES.iter().enumerate() {
        let n = format!("wheelset{}.{side}", k + 1);
        let mut real = |suffix: &str, unit: &'static str, what: String, q: WheelQuantity| {
            out.push((Variable::real_output(format!("{n}.{suffix}"), unit, what), SlotRole::Wheel(k, w, q)));
        };
        for (c, axis) in ["Fx", "Fy", "Fz"].iter().enumerate() {
            real(
                axis,
                "N",
                format!("Force of the rail on the {side} wheel along {}, mean over the last step", &axis[1..]),
                WheelQuantity::Force(c),
            );
        }
        real(
            "Fz_peak",
            "N",
            format!("Largest vertical force on the {side} wheel over the last step's substeps"),
            WheelQuantity::PeakFz,
        );
        real(
            "compression",
            "m",
            format!("Hertz compression of the {side} wheel at the end of the step (negative: the gap)"),
            WheelQuantity::Compression,
        );
        for (c, what) in ["creep_x", "creep_y"].iter().enumerate() {
            real(
                what,
                "1",
                format!("Creepage {} of the {side} wheel at the end of the step", &what[6..]),
                WheelQuantity::Creepage(c),
            );
        }
        real(
            "spin",
            "1/m",
            format!("Spin creepage of the {side} wheel at the end of the step"),
            WheelQuantity::Creepage(2),
        );
        real(
            "rail_z",
            "m",
            format!("Vertical displacement of the {side} rail under the wheel at the end of the step"),
            WheelQuantity::RailZ,
        );
        out.push((
            Variable::boolean_output(
                format!("{n}.in_contact"),
                format!("The {side} wheel touches its rail at the end of the step"),
            ),
            SlotRole::Wheel(k, w, WheelQuantity::InContact),
        ));
    }
    out
}

/// The slot's values in an instance: the inputs and the last step's results.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SlotValues {
    /// Each wheelset's kinematics as last set.
    pub inputs: [WheelsetKinematics; WHEELSETS],
    /// Each wheelset's results of the last step.
    pub reports: [WheelsetReport; WHEELSETS],
}

impl Default for SlotValues {
    fn default() -> Self {
        Self { inputs: default_inputs(), reports: [WheelsetReport::default(); WHEELSETS] }
    }
}

impl SlotValues {
    /// The Real value of `role`; `Err` names what it is not (a Boolean).
    pub fn get_real(&self, role: SlotRole) -> Result<f64, &'static str> {
        Ok(match role {
            SlotRole::Input(k, c) => self.inputs[k].values()[c],
            SlotRole::Wrench(k, c) => self.reports[k].wrench[c],
            SlotRole::Wheel(k, w, q) => {
                let r = &self.reports[k].wheels[w];
                match q {
                    WheelQuantity::Force(c) => r.force[c],
                    WheelQuantity::PeakFz => r.peak_vertical_force,
                    WheelQuantity::Compression => r.compression,
                    WheelQuantity::Creepage(c) => r.creepages[c],
                    WheelQuantity::RailZ => r.rail_displacement,
                    WheelQuantity::InContact => return Err("a Real"),
                }
            }
        })
    }

    /// Set an input; `Err` for an output.
    pub fn set_real(&mut self, role: SlotRole, value: f64) -> Result<(), &'static str> {
        let SlotRole::Input(k, c) = role else { return Err("a settable Real") };
        let mut v = self.inputs[k].values();
        v[c] = value;
        self.inputs[k] = WheelsetKinematics::from_values(v);
        Ok(())
    }

    /// The Boolean value of `role` (the in-contact flags).
    pub fn get_boolean(&self, role: SlotRole) -> Result<bool, &'static str> {
        match role {
            SlotRole::Wheel(k, w, WheelQuantity::InContact) => Ok(self.reports[k].wheels[w].in_contact),
            _ => Err("a Boolean"),
        }
    }

    /// Forget the results (before the first step).
    pub fn clear_reports(&mut self) {
        self.reports = [WheelsetReport::default(); WHEELSETS];
    }
}

/// The contact choices a track FMU offers as parameters (each FMU's table gives their defaults and sources).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactChoice {
    /// Wheel–rail friction coefficient [1].
    pub friction: f64,
    /// Equivalent conicity of the linearised geometry [1].
    pub conicity: f64,
    /// Tread contact angle [rad].
    pub contact_angle: f64,
    /// Lateral clearance before flange contact [m].
    pub flange_clearance: f64,
    /// Flange contact stiffness [N/m].
    pub flange_stiffness: f64,
    /// Nominal rolling radius r0 [m].
    pub wheel_radius: f64,
    /// Hertz contact constant: 0 worn tread (the paper's Eq. 4), 1 conical tread.
    pub tread: i32,
    /// Geometry: 0 linearised (conicity, contact angle, flange clearance and stiffness as given), 1 the S1002 wheel on
    /// the UIC60 rail canted 1:40 (the Manchester benchmark profiles, railway-data.md §2's stand-in for LMA on
    /// CHN60), tabulated over ±15 mm at 0.1 mm (the four linearised parameters then unused).
    pub geometry: i32,
}

impl ContactChoice {
    /// The wheel–rail contact: the chosen geometry, the Hertz law of the tread, steel on steel, the friction.
    pub fn model(&self) -> Result<ContactModel<EitherGeometry>, String> {
        let geometry = if self.geometry == 1 {
            let embedded = ProfilePair::manchester_benchmark_embedded().map_err(|e| e.to_string())?;
            let pair = ProfilePair { nominal_radius: self.wheel_radius, ..embedded };
            let rows = contact_table(&pair, 0.015, 1e-4).map_err(|e| format!("S1002/UIC60 contact table: {e}"))?;
            EitherGeometry::Tabulated(TabulatedGeometry::new(rows).map_err(|e| e.to_string())?)
        } else {
            let mut g =
                LinearGeometry::crh3(self.conicity, self.contact_angle, self.flange_clearance, self.flange_stiffness)
                    .map_err(|e| e.to_string())?;
            g.rolling_radius = self.wheel_radius;
            EitherGeometry::Linear(g.validated().map_err(|e| e.to_string())?)
        };
        let tread = if self.tread == 1 { Tread::Conical } else { Tread::Worn };
        ContactModel::new(
            geometry,
            HertzLaw::new(tread, self.wheel_radius).map_err(|e| e.to_string())?,
            Elastic::STEEL,
            Friction::new(self.friction).map_err(|e| e.to_string())?,
        )
        .map_err(|e| e.to_string())
    }
}

/// The track-irregularity choices a track FMU offers as parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IrregularityChoice<'a> {
    /// 0 none, 1 the Chinese HSR ballastless-track spectrum (TB/T 3352-2014), 2 the German low-interference
    /// spectrum, 3 the German high-interference one (railway-data.md §1).
    pub spectrum: i32,
    /// Seed of the random phases (the same seed, band and length give the same rails, bit for bit).
    pub seed: i32,
    /// Shortest wavelength of the band [m].
    pub shortest: f64,
    /// Longest wavelength of the band [m].
    pub longest: f64,
    /// A measured irregularity CSV (`x [m]`, `vertical_left [m]`, `vertical_right [m]`, `lateral_left [m]`,
    /// `lateral_right [m]`); when given it is used instead of the spectrum. Empty: none.
    pub file: &'a str,
}

impl IrregularityChoice<'_> {
    /// The rails' irregularity over [0, `length`] m: read from the file, or sampled from the spectrum by inverse FFT
    /// at a twentieth of the shortest wavelength (at most 0.25 m; interpolated linearly between the samples);
    /// `None` when there is none. Errors name the parameter.
    pub fn profile(&self, length: f64) -> Result<Option<RailIrregularity>, String> {
        if !self.file.is_empty() {
            let r = RailIrregularity::read_csv(std::path::Path::new(self.file))
                .map_err(|e| format!("parameter irregularity.file = {:?}: {e}", self.file))?;
            return Ok(Some(r));
        }
        let spectrum: &dyn Spectrum = match self.spectrum {
            0 => return Ok(None),
            1 => &ChineseBallastless,
            2 => &German::Low,
            _ => &German::High,
        };
        let band = Band::wavelengths(self.shortest, self.longest).map_err(|e| {
            format!(
                "parameters irregularity.shortest_wavelength = {} m and irregularity.longest_wavelength = {} m: {e}",
                self.shortest, self.longest
            )
        })?;
        let spacing = (self.shortest / 20.0).min(0.25);
        let sampling = Sampling {
            points: (length / spacing).ceil() as usize + 1,
            spacing,
            band,
            seed: u64::from(self.seed.unsigned_abs()),
            method: Method::InverseFft,
        };
        RailIrregularity::generate(spectrum, &sampling).map(Some).map_err(|e| format!("track irregularity: {e}"))
    }
}

/// The String parameter `irregularity.file` ([`IrregularityChoice::file`]).
pub fn irregularity_file_variable() -> Variable {
    Variable::string_parameter(
        "irregularity.file",
        "",
        "Measured track irregularity CSV (columns x [m], vertical_left [m], vertical_right [m], lateral_left [m], \
lateral_right [m]; linear between stations, zero outside), used instead of irregularity.spectrum (empty: none)",
    )
}

/// Value reference of the variable called `name` in `variables`.
pub fn value_reference(variables: &[Variable], name: &str) -> Option<u32> {
    variables.iter().find(|v| v.name == name).map(|v| v.value_reference)
}

/// Whether a variable is a Real output.
pub fn is_real_output(v: &Variable) -> bool {
    matches!(v.kind, Kind::Real { .. }) && v.causality == Causality::Output
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn irregularity_is_seeded_covers_the_track_and_names_bad_parameters() {
        let choice = IrregularityChoice { spectrum: 1, seed: 7, shortest: 2.0, longest: 200.0, file: "" };
        let a = choice.profile(150.0).unwrap().unwrap();
        assert_eq!(a, choice.profile(150.0).unwrap().unwrap());
        assert!(*a.x.last().unwrap() >= 150.0 && a.x[0] == 0.0);
        let rms = (a.vertical_left.iter().map(|z| z * z).sum::<f64>() / a.x.len() as f64).sqrt();
        assert!(rms > 1e-5 && rms < 1e-2, "{rms}");
        assert_ne!(a, IrregularityChoice { seed: 8, ..choice }.profile(150.0).unwrap().unwrap());
        assert!(IrregularityChoice { spectrum: 0, ..choice }.profile(150.0).unwrap().is_none());
        let e = IrregularityChoice { longest: 1.0, ..choice }.profile(150.0).unwrap_err();
        assert!(e.contains("irregularity.longest_wavelength = 1"), "{e}");
        let e = IrregularityChoice { file: "/nonexistent.csv", ..choice }.profile(150.0).unwrap_err();
        assert!(e.contains("irregularity.file"), "{e}");
    }

    #[test]
    fn inputs_round_trip_and_outputs_refuse_writes() {
        let mut s = SlotValues::default();
        let inputs = kinematics_inputs();
        assert_eq!(inputs.len(), WHEELSETS * 11);
        s.set_real(SlotRole::Input(2, 3), -1e-4).unwrap();
        assert_eq!(s.get_real(SlotRole::Input(2, 3)).unwrap(), -1e-4);
        assert_eq!(s.inputs[2].z, -1e-4);
        assert!(s.set_real(SlotRole::Wrench(0, 2), 1.0).is_err());
        let outputs = contact_outputs(0);
        let flag = outputs.iter().find(|(v, _)| v.name == "wheelset1.left.in_contact").unwrap().1;
        assert!(s.get_real(flag).is_err() && !s.get_boolean(flag).unwrap());
    }
}
