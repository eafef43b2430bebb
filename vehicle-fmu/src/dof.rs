//! Typed indices of the vehicle's bodies and degrees of freedom.
//!
//! Every body carries a six-slot pose (x, y, z, roll, pitch, yaw) in the track frame — x along the track in the running
//! direction, y lateral to the left, z vertically up, rotations right-handed about those axes — measured from the body's
//! nominal position in a frame that moves with the running speed. Car body and bogie frames use all six slots
//! (6 DOF each). A wheelset's longitudinal motion is prescribed by the running speed, so its x slot is no DOF; its pitch
//! slot is the spin perturbation β (the rotation about the axle beyond the nominal rolling V·t/r0): 5 DOF each
//! (lateral, vertical, roll, yaw, spin). 3·6 + 4·5 = 38 DOF, as in the paper (§2.1.1).

/// A rigid body of the vehicle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[repr(usize)]
pub enum Body {
    /// The car body.
    CarBody = 0,
    /// The leading bogie frame (bogie 1).
    Bogie1 = 1,
    /// The trailing bogie frame (bogie 2).
    Bogie2 = 2,
    /// Wheelset 1 (leading wheelset of bogie 1).
    Wheelset1 = 3,
    /// Wheelset 2 (trailing wheelset of bogie 1).
    Wheelset2 = 4,
    /// Wheelset 3 (leading wheelset of bogie 2).
    Wheelset3 = 5,
    /// Wheelset 4 (trailing wheelset of bogie 2).
    Wheelset4 = 6,
}

/// Number of bodies.
pub const NUM_BODIES: usize = 7;
/// Number of degrees of freedom.
pub const NUM_DOF: usize = 38;

impl Body {
    /// All bodies, in index order.
    pub const ALL: [Body; NUM_BODIES] =
        [Body::CarBody, Body::Bogie1, Body::Bogie2, Body::Wheelset1, Body::Wheelset2, Body::Wheelset3, Body::Wheelset4];
    /// The four wheelsets, front to rear.
    pub const WHEELSETS: [Body; 4] = [Body::Wheelset1, Body::Wheelset2, Body::Wheelset3, Body::Wheelset4];
    /// The two bogie frames, front to rear.
    pub const BOGIES: [Body; 2] = [Body::Bogie1, Body::Bogie2];

    /// Index in a [`Pose`].
    pub const fn index(self) -> usize {
        self as usize
    }

    /// Whether the body is a wheelset (prescribed x, spin in the pitch slot).
    pub const fn is_wheelset(self) -> bool {
        self as usize >= 3
    }

    /// Name used in FMI variables and CSV columns.
    pub const fn name(self) -> &'static str {
        match self {
            Body::CarBody => "carbody",
            Body::Bogie1 => "bogie1",
            Body::Bogie2 => "bogie2",
            Body::Wheelset1 => "wheelset1",
            Body::Wheelset2 => "wheelset2",
            Body::Wheelset3 => "wheelset3",
            Body::Wheelset4 => "wheelset4",
        }
    }

    /// The bogie a wheelset runs in (None for car body and bogies).
    pub const fn bogie(self) -> Option<Body> {
        match self {
            Body::Wheelset1 | Body::Wheelset2 => Some(Body::Bogie1),
            Body::Wheelset3 | Body::Wheelset4 => Some(Body::Bogie2),
            _ => None,
        }
    }
}

/// One slot of a body pose.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[repr(usize)]
pub enum Axis {
    /// Longitudinal displacement [m].
    X = 0,
    /// Lateral displacement [m].
    Y = 1,
    /// Vertical displacement [m].
    Z = 2,
    /// Roll, about x [rad].
    Roll = 3,
    /// Pitch, about y [rad] (spin perturbation β for wheelsets).
    Pitch = 4,
    /// Yaw, about z [rad].
    Yaw = 5,
}

impl Axis {
    /// All axes, in slot order.
    pub const ALL: [Axis; 6] = [Axis::X, Axis::Y, Axis::Z, Axis::Roll, Axis::Pitch, Axis::Yaw];

    /// Whether the slot is a rotation.
    pub const fn is_rotation(self) -> bool {
        self as usize >= 3
    }

    /// Name of this slot on `body` (a wheelset's pitch slot is its "spin").
    pub const fn name_on(self, body: Body) -> &'static str {
        match self {
            Axis::X => "x",
            Axis::Y => "y",
            Axis::Z => "z",
            Axis::Roll => "roll",
            Axis::Pitch if body.is_wheelset() => "spin",
            Axis::Pitch => "pitch",
            Axis::Yaw => "yaw",
        }
    }
}

/// Poses of all bodies: `pose[body][axis]`.
pub type Pose = [[f64; 6]; NUM_BODIES];

/// A degree of freedom: one (body, axis) pair that is free.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Dof {
    /// The body.
    pub body: Body,
    /// The slot.
    pub axis: Axis,
}

impl Dof {
    /// Whether (body, axis) is a degree of freedom (every slot but a wheelset's x).
    pub const fn is_free(body: Body, axis: Axis) -> bool {
        !(body.is_wheelset() && matches!(axis, Axis::X))
    }

    /// All 38 DOF in a fixed order: bodies in index order, slots in axis order.
    pub fn all() -> Vec<Dof> {
        let mut out = Vec::with_capacity(NUM_DOF);
        for body in Body::ALL {
            for axis in Axis::ALL {
                if Dof::is_free(body, axis) {
                    out.push(Dof { body, axis });
                }
            }
        }
        out
    }

    /// Name, e.g. `carbody.z` or `wheelset2.spin`.
    pub fn name(self) -> String {
        format!("{}.{}", self.body.name(), self.axis.name_on(self.body))
    }

    /// SI unit of the displacement.
    pub fn unit(self) -> &'static str {
        if self.axis.is_rotation() { "rad" } else { "m" }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn there_are_38_dof_as_in_table_1() {
        assert_eq!(Dof::all().len(), NUM_DOF);
        assert_eq!(Dof::all().iter().filter(|d| d.body.is_wheelset()).count(), 20);
    }
}
