//! The vehicle's state in the layout of its step: twelve registers of four lanes, the width of one AVX2 register.
//!
//! A [`Pose`] holds six slots per body. The step ([`crate::vehicle::Vehicle::advance`]) keeps poses, rates and
//! accelerations instead in the rows of the linear part's groups ([`crate::linear_part`]), so that each group's
//! result is one whole register and the Verlet updates run register by register:
//!
//! | register | lanes |
//! |---|---|
//! | 0, 1 | car body: (x, z, pitch, —), (y, roll, yaw, —) |
//! | 2, 3 | bogie 1: the same two halves |
//! | 4, 5 | bogie 2: the same two halves |
//! | 6 … 9 | wheelset 1 … 4: (y, z, roll, yaw) |
//! | 10 | the wheelsets' x, wheelset 1 … 4 |
//! | 11 | the wheelsets' spin (pitch slot), wheelset 1 … 4 |
//!
//! Lanes marked — belong to no slot and stay zero. The arithmetic on a register is the same lane by lane as on the
//! slots of a pose, so converting a pose in, stepping and converting out gives the bits stepping the pose gives.

use crate::dof::{NUM_BODIES, Pose};
use crate::lanes::Lanes;

/// Number of registers.
pub const REGISTERS: usize = 12;

/// Poses, rates or accelerations of every slot in the step's layout (module documentation).
pub type LaneState = [Lanes; REGISTERS];

/// The register of the wheelsets' x slots.
pub const WHEELSET_X: usize = 10;
/// The register of the wheelsets' spin slots.
pub const WHEELSET_SPIN: usize = 11;

/// Where slot `axis` of body `body` (indices of a [`Pose`]) lives: (register, lane).
pub const fn place(body: usize, axis: usize) -> (usize, usize) {
    if body < 3 {
        // In-plane slots 0, 2, 4 and out-of-plane slots 1, 3, 5 of the car body and bogie frames.
        (2 * body + axis % 2, axis / 2)
    } else {
        let k = body - 3;
        match axis {
            0 => (WHEELSET_X, k),
            4 => (WHEELSET_SPIN, k),
            5 => (6 + k, 3),
            _ => (6 + k, axis - 1),
        }
    }
}

/// The slot (body, axis) a lane holds, or None for a lane of no slot.
pub const fn slot_of(register: usize, lane: usize) -> Option<(usize, usize)> {
    match register {
        0..=5 if lane < 3 => Some((register / 2, 2 * lane + register % 2)),
        0..=5 => None,
        6..=9 => Some((register - 3, [1, 2, 3, 5][lane])),
        WHEELSET_X => Some((3 + lane, 0)),
        _ => Some((3 + lane, 4)),
    }
}

/// The pose `p` in the step's layout.
pub fn from_pose(p: &Pose) -> LaneState {
    let mut s = [[0.0; 4]; REGISTERS];
    for body in 0..NUM_BODIES {
        for axis in 0..6 {
            let (r, l) = place(body, axis);
            s[r][l] = p[body][axis];
        }
    }
    s
}

/// The pose a state in the step's layout holds.
pub fn to_pose(s: &LaneState) -> Pose {
    let mut p = [[0.0; 6]; NUM_BODIES];
    for body in 0..NUM_BODIES {
        for axis in 0..6 {
            let (r, l) = place(body, axis);
            p[body][axis] = s[r][l];
        }
    }
    p
}

/// The value of slot (`body`, `axis`) in `s`.
#[inline]
pub fn get(s: &LaneState, body: usize, axis: usize) -> f64 {
    let (r, l) = place(body, axis);
    s[r][l]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_slot_has_its_own_lane_and_back() {
        let mut seen = [[false; 4]; REGISTERS];
        for body in 0..NUM_BODIES {
            for axis in 0..6 {
                let (r, l) = place(body, axis);
                assert!(!seen[r][l], "lane ({r}, {l}) taken twice");
                seen[r][l] = true;
                assert_eq!(slot_of(r, l), Some((body, axis)));
            }
        }
        for r in 0..REGISTERS {
            for l in 0..4 {
                assert_eq!(seen[r][l], slot_of(r, l).is_some(), "lane ({r}, {l})");
            }
        }
        let mut p = [[0.0; 6]; NUM_BODIES];
        for (i, x) in p.as_flattened_mut().iter_mut().enumerate() {
            *x = i as f64 + 0.5;
        }
        assert_eq!(to_pose(&from_pose(&p)), p);
    }
}
