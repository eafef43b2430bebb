//! The track FMU's variable table and what each entry means ([`Role`]); the value reference is the index. Inputs are
//! the vehicle slot's wheelset kinematics (`modelDescription/README.md`), outputs the contact wrenches the slot's
//! vehicle takes as inputs, per-wheel contact results and the track's energy account.

use crate::params::{INTEGERS, SPECS};
use fmi2_export::{Variable, variable::number};
use std::sync::OnceLock;
pub use track_slot::{SIDES, SlotRole, WHEELSETS, WheelQuantity, default_inputs, is_real_output};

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
    /// The foundation plate's longitudinal top-surface stress at the crest, end of step.
    PlateStress,
}

/// Number of [`Probe`]s.
pub const PROBES: usize = 10;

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
    /// A variable of the vehicle slot: kinematics in, wrenches and wheel results out ([`track_slot`]).
    Slot(SlotRole),
    /// An energy.
    Energy(Energy),
    /// The last step's substep [s].
    Substep,
    /// `preload.cache` (String).
    PreloadCache,
    /// `irregularity.file` (String).
    IrregularityFile,
    /// `heave.file` (String).
    HeaveFile,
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

fn build() -> Interface {
    let mut vars = Vec::new();
    let mut roles = Vec::new();
    for (i, s) in SPECS.iter().enumerate() {
        vars.push(s.variable());
        roles.push(Role::Real(i));
    }
    for (i, s) in INTEGERS.iter().enumerate() {
        vars.push(s.variable(&crate::params::TrackFmuParams::default()));
        roles.push(Role::Integer(i));
    }
    vars.push(Variable::string_parameter(
        "preload.cache",
        "",
        "Preload cache directory: the variant's start state is kept there, keyed by a hash of every parameter it depends \
on, and reused by the next run with the same track (empty: no cache)",
    ));
    roles.push(Role::PreloadCache);
    vars.push(track_slot::irregularity_file_variable());
    roles.push(Role::IrregularityFile);
    vars.push(Variable::string_parameter(
        "heave.file",
        "",
        "Measured frost-heave profile CSV (header row; columns x [m], z [m], upward; linear between stations, the end \
values held beyond them) used instead of the cosine of heave.amplitude, heave.wavelength and heave.crest; the probes \
are placed at its highest station (empty: the cosine)",
    ));
    roles.push(Role::HeaveFile);
    for (v, role) in track_slot::kinematics_inputs() {
        vars.push(v);
        roles.push(Role::Slot(role));
    }
    let starts = default_inputs();
    for (k, start) in starts.iter().enumerate() {
        for (w, side) in SIDES.iter().enumerate() {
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
        for (w, side) in SIDES.iter().enumerate() {
            for (c, (name, unit, what)) in SURFACE.iter().enumerate() {
                vars.push(Variable::real_output(
                    format!("wheelset{}.{side}.{name}", k + 1),
                    unit,
                    format!("Under the {side} wheel of wheelset {} at the end of the step: {what}", k + 1),
                ));
                roles.push(Role::Surface(k, w, c));
            }
        }
        for (v, role) in track_slot::contact_outputs(k) {
            vars.push(v);
            roles.push(Role::Slot(role));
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
        (
            "plate.stress_crest",
            "Pa",
            "Foundation plate at the heave crest: longitudinal stress sigma_xx on its top surface at the track centre line (+ tension), end of step",
            Probe::PlateStress,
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
    track_slot::value_reference(&interface().variables, name)
}
