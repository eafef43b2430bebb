//! The track FMU's variable table and what each entry means ([`Role`]); the value reference is the index. Inputs are
//! the vehicle slot's wheelset kinematics (`modelDescription/README.md`), outputs the contact wrenches the slot's
//! vehicle takes as inputs, per-wheel contact results and the track's energy account.

use crate::params::{INTEGERS, SPECS};
use fmi2_export::{Kind, Variable, variable::number};
use std::sync::OnceLock;
use track_solver::wheels::WheelsetKinematics;

/// Wheelsets of the slot.
pub const WHEELSETS: usize = 4;

/// The slot's kinematics: (suffix, unit, description).
const KINEMATICS: [(&str, &str, &str); 11] = [
    ("x", "m", "longitudinal position of the centre from the start of the track model"),
    ("vx", "m/s", "longitudinal velocity (> 0)"),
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

/// The paper's probes ([`track_solver::track::paper_probes`]); the discriminant indexes the saved probe values.
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(usize)]
pub enum Probe {
    /// Position A vertical displacement, total.
    AZ,
    /// Position A vertical displacement relative to the start of running.
    AZRunning,
    /// Position A vertical acceleration of the last substep.
    AAz,
    /// Position A vertical acceleration averaged over the step.
    AAzStep,
    /// Largest elastic pressure over the zone and the step.
    BPressure,
    /// The same with the dashpot term.
    BPressureDamped,
    /// Where the largest elastic pressure occurred.
    BX,
    /// When.
    BTime,
    /// The deepest-gap node's pressure at the end of the step.
    BDeepest,
}

/// An energy of the track's account.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Energy {
    /// Kinetic.
    Kinetic,
    /// Stored (strain, hourglass, contact).
    Stored,
    /// Work of the external loads (the wheels).
    ExternalWork,
    /// Dissipated.
    Dissipated,
}

/// What a variable is to the model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Role {
    /// Index into [`SPECS`].
    Real(usize),
    /// Index into [`INTEGERS`].
    Integer(usize),
    /// Kinematic input `c` of wheelset `k`.
    Input(usize, usize),
    /// Wrench component `c` on wheelset `k`.
    Wrench(usize, usize),
    /// Quantity of wheel `w` (0 left, 1 right) of wheelset `k`.
    Wheel(usize, usize, WheelQuantity),
    /// An energy.
    Energy(Energy),
    /// The last step's substep [s].
    Substep,
    /// `preload.cache` (String).
    PreloadCache,
    /// A probe of the paper (Positions A and B).
    Probe(Probe),
    /// Rail-state input `c` (force x, y, z; contact x) of wheel `w` of wheelset `k`.
    RailInput(usize, usize, usize),
    /// Rail-surface output `c` ([`SURFACE`]) under wheel `w` of wheelset `k`.
    Surface(usize, usize, usize),
}

/// The rail-surface outputs: (suffix, unit, description).
pub const SURFACE: [(&str, &str, &str); 6] = [
    ("surface_y", "m", "lateral position of the rail surface (rail displacement plus irregularity)"),
    ("surface_z", "m", "vertical position of the rail surface (rail displacement plus irregularity)"),
    ("surface_vy", "m/s", "lateral velocity of the rail"),
    ("surface_vz", "m/s", "vertical velocity of the rail"),
    ("surface_slope_y", "1", "lateral slope of the rail surface along x"),
    ("surface_slope_z", "1", "vertical slope of the rail surface along x"),
];

/// The rail-state inputs per wheel: (suffix, unit, description).
const RAIL_INPUTS: [(&str, &str, &str); 4] = [
    ("force_x", "N", "longitudinal force of the rail on the wheel"),
    ("force_y", "N", "lateral force of the rail on the wheel"),
    ("force_z", "N", "vertical force of the rail on the wheel (+ up: the wheel load)"),
    ("contact_x", "m", "position of the wheel's contact point along the track"),
];

/// The table and the roles, index-aligned.
pub struct Interface {
    /// FMI variables.
    pub variables: Vec<Variable>,
    /// Role of each variable.
    pub roles: Vec<Role>,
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

fn build() -> Interface {
    let mut vars = Vec::new();
    let mut roles = Vec::new();
    for (i, s) in SPECS.iter().enumerate() {
        vars.push(s.variable());
        roles.push(Role::Real(i));
    }
    for (i, s) in INTEGERS.iter().enumerate() {
        let default = (s.get)(&crate::params::TrackFmuParams::default());
        vars.push(Variable::integer_parameter(s.name, default, s.range.0, s.range.1, s.doc));
        roles.push(Role::Integer(i));
    }
    vars.push(Variable::string_parameter(
        "preload.cache",
        "",
        "Preload cache directory: the variant's start state is kept there, keyed by a hash of every parameter it depends \
on, and reused by the next run with the same track (empty: no cache)",
    ));
    roles.push(Role::PreloadCache);
    let starts = default_inputs();
    for (k, start) in starts.iter().enumerate() {
        for (c, (name, unit, what)) in KINEMATICS.iter().enumerate() {
            vars.push(
                Variable::real_input(
                    format!("wheelset{}.{name}", k + 1),
                    unit,
                    format!("Wheelset {} {what} (from the vehicle; extrapolated linearly over the step)", k + 1),
                )
                .with_start(start.values()[c]),
            );
            roles.push(Role::Input(k, c));
        }
    }
    for (k, start) in starts.iter().enumerate() {
        for (w, side) in ["left", "right"].iter().enumerate() {
            for (c, (name, unit, what)) in RAIL_INPUTS.iter().enumerate() {
                let value = if c == 3 { start.x } else { 0.0 };
                vars.push(
                    Variable::real_input(
                        format!("wheelset{}.{side}.{name}", k + 1),
                        unit,
                        format!("Rail-state coupling (coupling = 1) only: {what}, {side} wheel of wheelset {}; held over the step, the position moved on with wheelset{}.vx", k + 1, k + 1),
                    )
                    .with_start(value),
                );
                roles.push(Role::RailInput(k, w, c));
            }
        }
    }
    for k in 0..WHEELSETS {
        for (w, side) in ["left", "right"].iter().enumerate() {
            for (c, (name, unit, what)) in SURFACE.iter().enumerate() {
                vars.push(Variable::real_output(
                    format!("wheelset{}.{side}.{name}", k + 1),
                    unit,
                    format!("Under the {side} wheel of wheelset {} at the end of the step: {what}", k + 1),
                ));
                roles.push(Role::Surface(k, w, c));
            }
        }
        for (c, (name, unit, what)) in WRENCH.iter().enumerate() {
            vars.push(Variable::real_output(
                format!("wheelset{}.{name}", k + 1),
                unit,
                format!(
                    "Wheel-rail wrench on wheelset {}: {what}; track frame, about the wheelset centre, mean over the last step (impulse / h)",
                    k + 1
                ),
            ));
            roles.push(Role::Wrench(k, c));
        }
        for (w, side) in ["left", "right"].iter().enumerate() {
            let n = format!("wheelset{}.{side}", k + 1);
            let mut out = |suffix: &str, unit: &'static str, what: String, q: WheelQuantity| {
                vars.push(Variable::real_output(format!("{n}.{suffix}"), unit, what));
                roles.push(Role::Wheel(k, w, q));
            };
            for (c, axis) in ["Fx", "Fy", "Fz"].iter().enumerate() {
                out(
                    axis,
                    "N",
                    format!("Force of the rail on the {side} wheel along {}, mean over the last step", &axis[1..]),
                    WheelQuantity::Force(c),
                );
            }
            out(
                "Fz_peak",
                "N",
                format!("Largest vertical force on the {side} wheel over the last step's substeps"),
                WheelQuantity::PeakFz,
            );
            out(
                "compression",
                "m",
                format!("Hertz compression of the {side} wheel at the end of the step (negative: the gap)"),
                WheelQuantity::Compression,
            );
            for (c, what) in ["creep_x", "creep_y"].iter().enumerate() {
                out(
                    what,
                    "1",
                    format!("Creepage {} of the {side} wheel at the end of the step", &what[6..]),
                    WheelQuantity::Creepage(c),
                );
            }
            out(
                "spin",
                "1/m",
                format!("Spin creepage of the {side} wheel at the end of the step"),
                WheelQuantity::Creepage(2),
            );
            out(
                "rail_z",
                "m",
                format!("Vertical displacement of the {side} rail under the wheel at the end of the step"),
                WheelQuantity::RailZ,
            );
            vars.push(Variable::boolean_output(
                format!("{n}.in_contact"),
                format!("The {side} wheel touches its rail at the end of the step"),
            ));
            roles.push(Role::Wheel(k, w, WheelQuantity::InContact));
        }
    }
    for (name, what, e) in [
        ("energy.kinetic", "Kinetic energy of the track", Energy::Kinetic),
        ("energy.stored", "Strain, hourglass and contact energy stored in the track", Energy::Stored),
        ("energy.external_work", "Work done on the track by the wheels since the start", Energy::ExternalWork),
        ("energy.dissipated", "Energy dissipated in the track since the start", Energy::Dissipated),
    ] {
        vars.push(Variable::real_output(name, "J", what));
        roles.push(Role::Energy(e));
    }
    for (name, unit, what, p) in [
        (
            "positionA.z",
            "m",
            "Position A (slab end over the plate end nearest the heave crest, paper Figure 7): vertical displacement from the undeformed mesh, end of step",
            Probe::AZ,
        ),
        (
            "positionA.z_running",
            "m",
            "Position A vertical displacement relative to the start of running (t = start time), end of step",
            Probe::AZRunning,
        ),
        (
            "positionA.az",
            "m/s2",
            "Position A vertical acceleration of the step's last substep (unfiltered)",
            Probe::AAz,
        ),
        (
            "positionA.az_step",
            "m/s2",
            "Position A vertical acceleration averaged over the step: velocity change / h",
            Probe::AAzStep,
        ),
        (
            "positionB.pressure",
            "Pa",
            "Position B: largest plate-subgrade contact pressure k_s*<-gap> over every support node with a start gap (the contact-loss zone) and over the step's substeps",
            Probe::BPressure,
        ),
        (
            "positionB.pressure_damped",
            "Pa",
            "Position B: the same with the subgrade dashpot term",
            Probe::BPressureDamped,
        ),
        (
            "positionB.x",
            "m",
            "Position B: where along the track the largest elastic pressure of the step occurred (0: the zone stayed open)",
            Probe::BX,
        ),
        ("positionB.time", "s", "Position B: when in the step it occurred", Probe::BTime),
        (
            "positionB.deepest_pressure",
            "Pa",
            "Contact pressure at the support node with the deepest start gap, end of step",
            Probe::BDeepest,
        ),
    ] {
        vars.push(Variable::real_output(name, unit, what));
        roles.push(Role::Probe(p));
    }
    vars.push(Variable::real_output("track.substep", "s", "The explicit substep of the last communication step"));
    roles.push(Role::Substep);
    Interface { variables: number(vars), roles }
}

/// The interface, built on first use.
pub fn interface() -> &'static Interface {
    static CELL: OnceLock<Interface> = OnceLock::new();
    CELL.get_or_init(build)
}

/// Value reference of the variable called `name`.
pub fn value_reference(name: &str) -> Option<u32> {
    interface().variables.iter().find(|v| v.name == name).map(|v| v.value_reference)
}

/// Whether a variable is a Real output.
pub fn is_real_output(v: &Variable) -> bool {
    matches!(v.kind, Kind::Real { .. }) && v.causality == fmi2_export::Causality::Output
}
