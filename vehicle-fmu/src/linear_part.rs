//! The linear part of the internal accelerations as block matrices, the form the integrator evaluates once per
//! substep.
//!
//! Every linear suspension element (F = k·d + c·ḋ along one axis, d = J_u·q_u − J_l·q_l), the anti-roll bars and the
//! gyroscopic moments of the spinning wheelsets (I_x·φ̈ ∋ H·ψ̇, I_z·ψ̈ ∋ −H·φ̇, [`crate::vehicle`]) enter the
//! accelerations linearly, so together with the constant static load they are
//!
//! a_lin(q, v) = M⁻¹·f_static − M⁻¹·K·q − M⁻¹·C·v,
//!
//! with K = Σ k·Jᵀ·J plus the bars, C = Σ c·Jᵀ·J plus the gyroscopic terms. The matrices are built once by applying
//! the element form ([`CompiledSuspension::add_linear_forces`]) to unit poses and rates, column by column, and kept
//! as dense 6-column blocks per pair of coupled bodies (a body and itself, car body–bogie, bogie–wheelset): 19 blocks
//! for the CRH3 instead of 38 × 76 numbers. A body's rows that can move (non-zero inverse mass and a non-zero entry)
//! are packed into the lanes of one block row: the car body and the bogie frames use six of eight lanes, a wheelset
//! its lateral, vertical, roll and yaw rows in four (its spin row has no internal force). The nonlinear elements
//! (bump stops, a nonlinear yaw-damper curve) stay in element form and are added on top.
//!
//! The result equals the element form to rounding (only the order of the sums differs; checked in the tests). The
//! evaluation is inlined into the integrator's step, which is compiled twice — for the x86-64 baseline and for AVX2,
//! chosen at run time ([`crate::vehicle::Vehicle::advance`]) — with the same products and sums in the same order
//! (no fused multiply–add), so both give the same bits.

use crate::dof::{NUM_BODIES, Pose};
use crate::suspension::CompiledSuspension;

/// Marks a lane that maps to no slot.
const PAD: usize = usize::MAX;

/// The coupling of one block row to one source body: column c of `q` (of `v`) multiplies slot c of the source's pose
/// (rate); lane l is the target row `rows[l]` of [`BlockRow`].
#[derive(Debug, Clone, PartialEq)]
struct Block<const L: usize> {
    source: usize,
    q: [[f64; L]; 6],
    v: [[f64; L]; 6],
}

/// The rows of one body packed into `L` lanes, with the constant term and the blocks that feed them.
#[derive(Debug, Clone, PartialEq)]
struct BlockRow<const L: usize> {
    body: usize,
    /// Whether the row is split in two halves of four lanes that do not couple ([`IN_PLANE`]).
    split: bool,
    /// The slot each lane writes, [`PAD`] for an unused lane.
    rows: [usize; L],
    /// M⁻¹·f_static in the lanes.
    constant: [f64; L],
    blocks: Vec<Block<L>>,
}

/// The lanes of a six-row body: the in-plane slots (x, z, pitch) in the low half, the out-of-plane ones (y, roll, yaw)
/// in the high half. A vehicle symmetric about its centre plane (every element has its mirror image, as the CRH3's
/// left and right elements are) couples in-plane slots only with in-plane slots, so each source column feeds one
/// half; [`LinearPart::new`] checks that every other coefficient is exactly zero before it uses the split.
const SPLIT_LANES: [usize; 8] = [0, 2, 4, PAD, 1, 3, 5, PAD];
/// Whether slot c is in-plane (x, z, pitch).
const IN_PLANE: [bool; 6] = [true, false, true, false, true, false];

impl BlockRow<8> {
    /// [`BlockRow::evaluate`] for a split row: each column only into its half, in the same four partial sums.
    #[inline(always)]
    fn evaluate_split(&self, q: &Pose, v: &Pose, a: &mut Pose) {
        let mut partial = [[0.0; 4]; 4];
        for b in &self.blocks {
            let (qs, vs) = (&q[b.source], &v[b.source]);
            for c in 0..6 {
                let (x, y) = (qs[c], vs[c]);
                let (half, offset) = if IN_PLANE[c] { (0, 0) } else { (1, 4) };
                for l in 0..4 {
                    partial[half][l] += b.q[c][offset + l] * x;
                    partial[2 + half][l] += b.v[c][offset + l] * y;
                }
            }
        }
        // A split row's lanes are SPLIT_LANES, so the slots are constants here.
        let out = &mut a[self.body];
        for half in 0..2 {
            for l in 0..3 {
                let lane = 4 * half + l;
                out[SPLIT_LANES[lane]] += self.constant[lane] + (partial[half][l] + partial[2 + half][l]);
            }
        }
    }
}

impl<const L: usize> BlockRow<L> {
    /// The accelerations of this row's slots: the constant plus every block times its source's pose and rate. The
    /// sums run in four independent partial sums (pose and rate columns, even and odd), added at the end, so that
    /// the additions do not wait on each other.
    #[inline(always)]
    fn evaluate(&self, q: &Pose, v: &Pose, a: &mut Pose) {
        let mut partial = [[0.0; L]; 4];
        for b in &self.blocks {
            let (qs, vs) = (&q[b.source], &v[b.source]);
            for c in 0..6 {
                let (x, y) = (qs[c], vs[c]);
                let (pq, pv) = (c % 2, 2 + c % 2);
                for l in 0..L {
                    partial[pq][l] += b.q[c][l] * x;
                    partial[pv][l] += b.v[c][l] * y;
                }
            }
        }
        let mut acc = self.constant;
        for l in 0..L {
            acc[l] += (partial[0][l] + partial[1][l]) + (partial[2][l] + partial[3][l]);
        }
        let out = &mut a[self.body];
        for l in 0..L {
            if self.rows[l] != PAD {
                out[self.rows[l]] += acc[l];
            }
        }
    }
}

/// The linear part of the accelerations (module documentation); the default is empty (no term).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct LinearPart {
    /// Bodies with more than four moving rows (car body, bogie frames).
    wide: Vec<BlockRow<8>>,
    /// Bodies with at most four (wheelsets).
    narrow: Vec<BlockRow<4>>,
}

impl LinearPart {
    /// Build from the compiled suspension, the static load [N, N·m], the inverse masses [1/kg, 1/(kg·m²)] (zero in
    /// prescribed slots) and the spin angular momentum of a wheelset H [kg·m²/s] for the bodies `wheelsets`.
    pub fn new(
        suspension: &CompiledSuspension,
        static_load: &Pose,
        inverse_mass: &Pose,
        spin_momentum: f64,
        wheelsets: &[usize],
    ) -> Self {
        // Column (s, c) of −K (of −C): the generalized forces of a unit pose (rate) in slot c of body s.
        let zero = [[0.0; 6]; NUM_BODIES];
        let mut minus_k = [[zero; 6]; NUM_BODIES];
        let mut minus_c = [[zero; 6]; NUM_BODIES];
        for s in 0..NUM_BODIES {
            for c in 0..6 {
                let mut unit = zero;
                unit[s][c] = 1.0;
                suspension.add_linear_forces(&unit, &zero, &mut minus_k[s][c]);
                suspension.add_linear_forces(&zero, &unit, &mut minus_c[s][c]);
            }
        }
        for &w in wheelsets {
            minus_c[w][5][w][3] += spin_momentum;
            minus_c[w][3][w][5] -= spin_momentum;
        }
        let coefficient = |m: &[[Pose; 6]; NUM_BODIES], s: usize, c: usize, body: usize, r: usize| {
            if r == PAD { 0.0 } else { m[s][c][body][r] * inverse_mass[body][r] }
        };
        let mut wide = Vec::new();
        let mut narrow = Vec::new();
        for body in 0..NUM_BODIES {
            let moving: Vec<usize> = (0..6)
                .filter(|&r| {
                    inverse_mass[body][r] != 0.0
                        && (static_load[body][r] != 0.0
                            || (0..NUM_BODIES).any(|s| {
                                (0..6).any(|c| minus_k[s][c][body][r] != 0.0 || minus_c[s][c][body][r] != 0.0)
                            }))
                })
                .collect();
            let sources: Vec<usize> = (0..NUM_BODIES)
                .filter(|&s| {
                    (0..6)
                        .any(|c| moving.iter().any(|&r| minus_k[s][c][body][r] != 0.0 || minus_c[s][c][body][r] != 0.0))
                })
                .collect();
            macro_rules! block_row {
                ($lanes:literal, $split:expr) => {{
                    let mut rows = [PAD; $lanes];
                    if $split {
                        rows.copy_from_slice(&SPLIT_LANES[..$lanes]);
                    } else {
                        rows[..moving.len()].copy_from_slice(&moving);
                    }
                    let constant =
                        rows.map(|r| if r == PAD { 0.0 } else { static_load[body][r] * inverse_mass[body][r] });
                    let blocks = sources
                        .iter()
                        .map(|&s| Block {
                            source: s,
                            q: std::array::from_fn(|c| rows.map(|r| coefficient(&minus_k, s, c, body, r))),
                            v: std::array::from_fn(|c| rows.map(|r| coefficient(&minus_c, s, c, body, r))),
                        })
                        .collect();
                    BlockRow { body, split: $split, rows, constant, blocks }
                }};
            }
            // The split needs all six rows moving and no coupling between the halves.
            let decoupled = moving.len() == 6
                && sources.iter().all(|&s| {
                    (0..6).all(|c| {
                        (0..6).all(|r| {
                            IN_PLANE[c] == IN_PLANE[r]
                                || (minus_k[s][c][body][r] == 0.0 && minus_c[s][c][body][r] == 0.0)
                        })
                    })
                });
            match moving.len() {
                0 => {}
                1..=4 => narrow.push(block_row!(4, false)),
                _ => wide.push(block_row!(8, decoupled)),
            }
        }
        Self { wide, narrow }
    }

    /// Add a_lin(q, v) (module documentation) to `a`. Inlined into its caller, so that it is compiled for the
    /// caller's instruction set ([`crate::vehicle::Vehicle::advance`] chooses AVX2 at run time).
    #[inline(always)]
    pub fn add_accelerations(&self, q: &Pose, v: &Pose, a: &mut Pose) {
        for row in &self.wide {
            if row.split { row.evaluate_split(q, v, a) } else { row.evaluate(q, v, a) }
        }
        for row in &self.narrow {
            row.evaluate(q, v, a);
        }
    }

    /// Whether every six-row body is evaluated in two uncoupled halves (a vehicle symmetric about its centre plane).
    pub fn is_split(&self) -> bool {
        self.wide.iter().all(|r| r.split)
    }

    /// Number of coupling blocks.
    pub fn blocks(&self) -> usize {
        self.wide.iter().map(|r| r.blocks.len()).sum::<usize>()
            + self.narrow.iter().map(|r| r.blocks.len()).sum::<usize>()
    }
}
