//! The light track's variable table and what each entry means ([`Role`]); the value reference is the index. Inputs
//! are the vehicle slot's wheelset kinematics, outputs the contact wrenches and per-wheel results
//! ([`track_slot`], the same as the slab-track FMU's).

use crate::params::{INTEGERS, LightTrackParams, SPECS};
use fmi2_export::{Variable, variable::number};
use std::sync::OnceLock;
pub use track_slot::{SlotRole, WHEELSETS};

/// What a variable is to the model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Role {
    /// Index into [`SPECS`].
    Real(usize),
    /// Index into [`INTEGERS`].
    Integer(usize),
    /// A variable of the vehicle slot.
    Slot(SlotRole),
    /// The last step's substep [s].
    Substep,
    /// `irregularity.file` (String).
    IrregularityFile,
}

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
        vars.push(s.variable(&LightTrackParams::default()));
        roles.push(Role::Integer(i));
    }
    vars.push(track_slot::irregularity_file_variable());
    roles.push(Role::IrregularityFile);
    let slot = track_slot::kinematics_inputs().into_iter().chain((0..WHEELSETS).flat_map(track_slot::contact_outputs));
    for (v, role) in slot {
        vars.push(v);
        roles.push(Role::Slot(role));
    }
    vars.push(Variable::real_output("track.substep", "s", "The substep of the last communication step"));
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
