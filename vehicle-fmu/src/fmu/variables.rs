//! The FMI variable table of the vehicle FMU and what each entry means to the model ([`Role`]). Built once; the value
//! reference of a variable is its index. The table is the vehicle-slot contract of `modelDescription/README.md`.

use crate::dof::{Axis, Body, Dof};
use crate::params::{SPECS, VehicleParams};
use fmi2_export::{Dependency, DependencyKind, Kind, Variable, variable::number};
use std::sync::OnceLock;

/// Wrench components of the wheel–rail input.
pub const WRENCH: [(&str, &str, &str); 6] = [
    ("Fx", "N", "longitudinal force (reacted by the prescribed longitudinal motion)"),
    ("Fy", "N", "lateral force, +y to the left"),
    ("Fz", "N", "vertical force, +z up (the static share is +156.96 kN)"),
    ("Mx", "N.m", "moment about x (roll)"),
    ("My", "N.m", "moment about y (drives the spin)"),
    ("Mz", "N.m", "moment about z (yaw)"),
];

/// Where an output comes from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Output {
    /// Wheelset k's longitudinal track position [m].
    WheelsetX(usize),
    /// Wheelset k's longitudinal velocity [m/s].
    WheelsetVx(usize),
    /// Wheelset k's rolling angular velocity Ω = V/r0 + β̇ [rad/s].
    WheelsetOmega(usize),
    /// A pose slot of a body.
    Position(Body, Axis),
    /// A rate slot of a body.
    Rate(Body, Axis),
    /// An acceleration slot of a body at its centre of gravity.
    Acceleration(Body, Axis),
    /// Car-body acceleration at a point `x` forward of its centre: (index 0/1/2 = centre/front/rear, vertical?).
    CarbodyPoint(usize, bool),
}

/// What a variable is to the model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Role {
    /// Index into [`SPECS`].
    Parameter(usize),
    /// `secondary.yaw_damper_curve`.
    YawDamperCurve,
    /// `levelling` (Boolean).
    Levelling,
    /// Initial displacement offset from static equilibrium.
    InitialOffset(Body, Axis),
    /// Initial rate.
    InitialRate(Body, Axis),
    /// Wheel–rail wrench component `c` on wheelset `k`.
    Input(usize, usize),
    /// An output.
    Output(Output),
}

/// The table and the roles, index-aligned.
pub struct Interface {
    /// FMI variables.
    pub variables: Vec<Variable>,
    /// Role of each variable.
    pub roles: Vec<Role>,
}

const POINTS: [&str; 3] = ["centre", "front", "rear"];

fn build() -> Interface {
    let mut vars = Vec::new();
    let mut roles = Vec::new();
    let defaults = VehicleParams::default();
    for (i, s) in SPECS.iter().enumerate() {
        vars.push(s.variable());
        roles.push(Role::Parameter(i));
    }
    vars.push(Variable::integer_parameter(
        "secondary.yaw_damper_curve",
        0,
        0,
        1,
        "Yaw-damper law: 0 = linear with secondary.cx (Table 1), 1 = generic EMU curve of railway-data.md §2",
    ));
    roles.push(Role::YawDamperCurve);
    vars.push(Variable::boolean_parameter(
        "levelling",
        defaults.levelling,
        "Suspension levelling: true = air springs and primary springs set so that car body and bogie frames sit at \
their design heights in static equilibrium; false = unloaded spring lengths at the design pose (car body sags 0.358 m)",
    ));
    roles.push(Role::Levelling);
    for d in Dof::all() {
        let what = format!("Initial {} offset from the static equilibrium (free-decay tests; default 0)", d.name());
        vars.push(Variable::real_parameter(format!("initial.{}", d.name()), d.unit(), 0.0, -1.0, 1.0, what));
        roles.push(Role::InitialOffset(d.body, d.axis));
        let unit = if d.axis.is_rotation() { "rad/s" } else { "m/s" };
        let what = format!("Initial rate of {} (default 0)", d.name());
        vars.push(Variable::real_parameter(format!("initial.{}_rate", d.name()), unit, 0.0, -100.0, 100.0, what));
        roles.push(Role::InitialRate(d.body, d.axis));
    }
    let mut input_vr = [[0_u32; 6]; 4];
    for (k, w) in Body::WHEELSETS.iter().enumerate() {
        for (c, (comp, unit, what)) in WRENCH.iter().enumerate() {
            input_vr[k][c] = vars.len() as u32;
            vars.push(Variable::real_input(
                format!("{}.{comp}", w.name()),
                unit,
                format!("Total wheel–rail wrench on {}: {what}; track frame, about the wheelset centre", w.name()),
            ));
            roles.push(Role::Input(k, c));
        }
    }
    let mut out = |name: String, unit: &'static str, description: String, o: Output| {
        vars.push(Variable::real_output(name, unit, description));
        roles.push(Role::Output(o));
    };
    for (k, w) in Body::WHEELSETS.iter().enumerate() {
        let n = w.name();
        out(format!("{n}.x"), "m", format!("Longitudinal track position of the {n} centre"), Output::WheelsetX(k));
        out(
            format!("{n}.vx"),
            "m/s",
            format!("Longitudinal velocity of {n} (the running speed)"),
            Output::WheelsetVx(k),
        );
        for (axis, unit, what) in [
            (Axis::Y, "m", "lateral displacement of the centre, +y left"),
            (
                Axis::Z,
                "m",
                "vertical displacement of the centre from its nominal height r0 above the undeformed rail, +z up",
            ),
            (Axis::Roll, "rad", "roll angle, right-handed about x"),
            (Axis::Yaw, "rad", "yaw angle, right-handed about z"),
        ] {
            out(format!("{n}.{}", axis.name_on(*w)), unit, format!("{n} {what}"), Output::Position(*w, axis));
        }
        for (axis, unit) in [(Axis::Y, "m/s"), (Axis::Z, "m/s"), (Axis::Roll, "rad/s"), (Axis::Yaw, "rad/s")] {
            let s = axis.name_on(*w);
            out(format!("{n}.v{s}"), unit, format!("Rate of {n}.{s}"), Output::Rate(*w, axis));
        }
        out(
            format!("{n}.omega"),
            "rad/s",
            format!("Rolling angular velocity of {n} about its axle, V/r0 + spin rate"),
            Output::WheelsetOmega(k),
        );
        for axis in [Axis::Y, Axis::Z] {
            let s = axis.name_on(*w);
            out(
                format!("{n}.a{s}"),
                "m/s2",
                format!("Acceleration of the {n} centre along {s} (depends directly on {n}.F{s}, by 1/mass)"),
                Output::Acceleration(*w, axis),
            );
        }
    }
    for b in [Body::CarBody, Body::Bogie1, Body::Bogie2] {
        let n = b.name();
        for axis in Axis::ALL {
            let s = axis.name_on(b);
            let unit = if axis.is_rotation() { "rad" } else { "m" };
            out(
                format!("{n}.{s}"),
                unit,
                format!("{n} {s} displacement from its design position (0 in static equilibrium with levelling)"),
                Output::Position(b, axis),
            );
        }
    }
    for (i, p) in POINTS.iter().enumerate() {
        let where_ = match i {
            0 => "at its centre of gravity".to_string(),
            1 => "above the bogie-1 pivot (CG height)".to_string(),
            _ => "above the bogie-2 pivot (CG height)".to_string(),
        };
        out(
            format!("carbody.az_{p}"),
            "m/s2",
            format!("Car-body vertical acceleration {where_}"),
            Output::CarbodyPoint(i, true),
        );
        out(
            format!("carbody.ay_{p}"),
            "m/s2",
            format!("Car-body lateral acceleration {where_}"),
            Output::CarbodyPoint(i, false),
        );
    }
    for b in Body::BOGIES {
        let n = b.name();
        for axis in [Axis::Y, Axis::Z, Axis::Roll, Axis::Pitch, Axis::Yaw] {
            let s = axis.name_on(b);
            let unit = if axis.is_rotation() { "rad/s2" } else { "m/s2" };
            out(
                format!("{n}.a{s}"),
                unit,
                format!("Bogie-frame acceleration of {n} along {s}"),
                Output::Acceleration(b, axis),
            );
        }
    }
    // Direct feed-through: a wheelset's lateral and vertical accelerations at the communication point include the
    // wheel–rail force set for the coming step, a = a_int(q, v) + F/m; nothing else reads an input before a step.
    for (v, role) in vars.iter_mut().zip(&roles) {
        if let Role::Output(Output::Acceleration(b, axis @ (Axis::Y | Axis::Z))) = role
            && let Some(k) = Body::WHEELSETS.iter().position(|w| w == b)
        {
            v.dependencies = vec![Dependency { input: input_vr[k][*axis as usize], kind: DependencyKind::Fixed }];
        }
    }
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
pub fn is_output(v: &Variable) -> bool {
    matches!(v.kind, Kind::Real { .. }) && v.causality == fmi2_export::Causality::Output
}
