//! The nonlinear suspension elements (bump stops, nonlinear damper curves) in the step's layout
//! ([`crate::lane_state`]).
//!
//! Each element's elongation is d = J_u·q_u − J_l·q_l + d_ref and its rate ḋ = J_u·v_u − J_l·v_l
//! ([`crate::suspension`]); its force F = F_s(d) + F_d(ḋ) acts as −F·J_u on the upper body and +F·J_l on the lower
//! one, so its accelerations are F·(−M⁻¹·J_u) and F·(M⁻¹·J_l). In the layout the signed row (J_u, −J_l) falls onto
//! at most a few registers; each keeps its row lanes and its scaled lanes −M⁻¹·(signed row), so an element costs a
//! few whole-register products, two sums across lanes and its force law. The forces are evaluated before the linear
//! part and applied after it, so that their chain of dependent operations overlaps the linear part's products.

use crate::dof::{NUM_BODIES, Pose};
use crate::lane_state::{self, LaneState, REGISTERS};
use crate::lanes::{LaneOps, Lanes};
use crate::suspension::{CompiledSuspension, Element};

/// The part of one element's row in one register.
#[derive(Debug, Clone, PartialEq)]
struct Row {
    register: usize,
    /// The signed kinematic row's lanes (J_u for the upper body, −J_l for the lower one).
    j: Lanes,
    /// −M⁻¹ times those lanes: the accelerations of a unit force.
    push: Lanes,
}

/// One element in the layout.
#[derive(Debug, Clone, PartialEq)]
struct LaneElement {
    rows: Vec<Row>,
    element: Element,
}

/// The most nonlinear elements a suspension may have: the CRH3 has two lateral bump stops and, with the nonlinear
/// yaw-damper curve, four yaw dampers.
pub const MAX_ELEMENTS: usize = 16;

/// The nonlinear elements of a suspension in the step's layout.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct NonlinearPart {
    elements: Vec<LaneElement>,
}

impl NonlinearPart {
    /// Lay out the nonlinear elements of `suspension` with the inverse masses `inverse_mass` [1/kg, 1/(kg·m²)].
    ///
    /// # Panics
    /// If the suspension has more than [`MAX_ELEMENTS`] nonlinear elements (no parameter set of the CRH3 has).
    pub fn new(suspension: &CompiledSuspension, inverse_mass: &Pose) -> Self {
        let elements = suspension
            .nonlinear_elements()
            .map(|(upper, lower, e)| {
                let (ju, jl) = e.rows();
                let mut signed = [[0.0; 6]; NUM_BODIES];
                for i in 0..6 {
                    signed[upper][i] += ju[i];
                    signed[lower][i] -= jl[i];
                }
                let j = lane_state::from_pose(&signed);
                let mut scaled = signed;
                for (row, inv) in scaled.iter_mut().zip(inverse_mass) {
                    for (x, i) in row.iter_mut().zip(inv) {
                        *x *= -i;
                    }
                }
                let push = lane_state::from_pose(&scaled);
                let rows = (0..REGISTERS)
                    .filter(|&r| j[r].iter().chain(&push[r]).any(|&x| x != 0.0))
                    .map(|r| Row { register: r, j: j[r], push: push[r] })
                    .collect();
                LaneElement { rows, element: e.clone() }
            })
            .collect::<Vec<_>>();
        assert!(elements.len() <= MAX_ELEMENTS, "{} nonlinear elements, at most {MAX_ELEMENTS}", elements.len());
        Self { elements }
    }

    /// The forces of the elements for poses `q` and rates `v` [N], written into `forces` (one per element, at most
    /// [`MAX_ELEMENTS`]).
    #[inline(always)]
    pub fn forces<O: LaneOps>(&self, o: O, q: &LaneState, v: &LaneState, forces: &mut [f64; MAX_ELEMENTS]) {
        for (e, f) in self.elements.iter().zip(forces.iter_mut()) {
            let (mut d, mut dv) = (o.splat(0.0), o.splat(0.0));
            for r in &e.rows {
                let j = o.load(&r.j);
                d = o.mul_add(j, o.load(&q[r.register]), d);
                dv = o.mul_add(j, o.load(&v[r.register]), dv);
            }
            *f = e.element.force(o.sum(d) + e.element.d_ref(), o.sum(dv));
        }
    }

    /// Add the accelerations of the element forces `forces` ([`Self::forces`]) to `a`.
    #[inline(always)]
    pub fn add_accelerations<O: LaneOps>(&self, o: O, forces: &[f64; MAX_ELEMENTS], a: &mut LaneState) {
        for (e, &f) in self.elements.iter().zip(forces) {
            let force = o.splat(f);
            for r in &e.rows {
                a[r.register] = o.store(o.mul_add(force, o.load(&r.push), o.load(&a[r.register])));
            }
        }
    }
}
