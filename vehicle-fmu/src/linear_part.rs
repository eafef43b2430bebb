//! The linear part of the internal accelerations, in the form the integrator evaluates once per substep.
//!
//! Every linear suspension element (F = k·d + c·ḋ along one axis, d = J_u·q_u − J_l·q_l), the anti-roll bars and the
//! gyroscopic moments of the spinning wheelsets (I_x·φ̈ ∋ H·ψ̇, I_z·ψ̈ ∋ −H·φ̇, [`crate::vehicle`]) enter the
//! accelerations linearly, so together with the constant static load they are
//!
//! a_lin(q, v) = M⁻¹·f_static − M⁻¹·K·q − M⁻¹·C·v,
//!
//! with K = Σ k·Jᵀ·J plus the bars, C = Σ c·Jᵀ·J plus the gyroscopic terms. The matrices are built once by applying
//! the element form ([`CompiledSuspension::add_linear_forces`]) to unit poses and rates, column by column.
//!
//! **The vehicle's layout.** The suspension couples the car body with the bogie frames and each bogie frame with its
//! two wheelsets, nothing else. A vehicle symmetric about its centre plane (every element has its mirror image, as
//! the CRH3's left and right elements do) moreover couples the in-plane slots (x, z, pitch) only with in-plane slots
//! and the out-of-plane ones (y, roll, yaw) only with out-of-plane ones. With both, the accelerations fall into ten
//! groups of at most four rows, each the width of one AVX2 register:
//!
//! | group | rows (lanes) | fed by the slots of |
//! |---|---|---|
//! | car body, in-plane / out-of-plane | x, z, pitch / y, roll, yaw | car body, bogie 1, bogie 2 (that half) |
//! | bogie frame, in-plane / out-of-plane | the same | car body, the bogie, its two wheelsets (that half) |
//! | wheelset | y, z, roll, yaw | the wheelset, its bogie (all six slots) |
//!
//! 228 columns of four coefficients in all. The layout is fixed, so the evaluation is straight-line code with every
//! index a constant: the poses are read once per use from fixed places, the partial sums stay in registers. A
//! group's sum runs in two partial sums (pose columns, rate columns), added at the end with its constant.
//! [`LinearPart::new`] checks that every non-zero coefficient has its place in the layout; a suspension that does not
//! fit (one not symmetric about its centre plane) is evaluated as the dense 42 × 84 product instead, slower and
//! equally exact.
//!
//! The result equals the element form to rounding (only the order of the sums differs; checked in the tests). The
//! evaluation is inlined into the integrator's step, which is compiled twice — for the x86-64 baseline and for AVX2,
//! chosen at run time ([`crate::vehicle::Vehicle::advance`]) — with the same products and sums in the same order
//! (no fused multiply–add), so both give the same bits.

use crate::dof::{Body, NUM_BODIES, Pose};
use crate::lanes::{LaneOps, Lanes};
use crate::suspension::CompiledSuspension;

/// Marks a lane that maps to no slot.
const PAD: usize = usize::MAX;

/// The slots of the in-plane and the out-of-plane half of a six-slot body.
const HALVES: [[usize; 3]; 2] = [[0, 2, 4], [1, 3, 5]];
/// A half's rows in the four lanes.
const HALF_LANES: [[usize; 4]; 2] = [[0, 2, 4, PAD], [1, 3, 5, PAD]];
/// A wheelset's rows in the four lanes: its x is prescribed and its spin has no internal force.
const WHEELSET_LANES: [usize; 4] = [1, 2, 3, 5];
/// All six slots of a source.
const ALL_SLOTS: [usize; 6] = [0, 1, 2, 3, 4, 5];
const CARBODY: usize = Body::CarBody.index();
const BOGIES: [usize; 2] = [Body::Bogie1.index(), Body::Bogie2.index()];
/// The wheelsets of each bogie frame.
const WHEELSETS_OF: [[usize; 2]; 2] =
    [[Body::Wheelset1.index(), Body::Wheelset2.index()], [Body::Wheelset3.index(), Body::Wheelset4.index()]];

/// The coefficients by which `C` slots of one source (pose and rate) feed the four lanes of a group.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Feed<const C: usize> {
    q: [Lanes; C],
    v: [Lanes; C],
}

/// One group: its constant (M⁻¹·f_static) and its `S` feeds.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Group<const C: usize, const S: usize> {
    constant: Lanes,
    feeds: [Feed<C>; S],
}

impl<const C: usize, const S: usize> Group<C, S> {
    /// The group's accelerations for the sources' slots (`q`, `v`, in the order of the feeds).
    #[inline(always)]
    fn evaluate<O: LaneOps>(&self, o: O, q: [[f64; C]; S], v: [[f64; C]; S]) -> Lanes {
        // Four partial sums (pose and rate columns, even and odd), so that the multiply–adds do not wait on each other.
        let mut partial = [o.splat(0.0); 4];
        for s in 0..S {
            let f = &self.feeds[s];
            for c in 0..C {
                let k = (s * C + c) % 2;
                partial[k] = o.add(partial[k], o.mul(o.load(&f.q[c]), o.splat(q[s][c])));
                partial[2 + k] = o.add(partial[2 + k], o.mul(o.load(&f.v[c]), o.splat(v[s][c])));
            }
        }
        let sum = o.add(o.add(partial[0], partial[1]), o.add(partial[2], partial[3]));
        o.store(o.add(o.load(&self.constant), sum))
    }

    /// Fill the group of target `body` with rows `lanes` from the sources `(body, slots)`, marking what it covers.
    fn build(
        m: &Matrices,
        body: usize,
        lanes: [usize; 4],
        sources: [(usize, [usize; C]); S],
        covered: &mut Coverage,
    ) -> Self {
        let constant = lanes.map(|r| if r == PAD { 0.0 } else { m.constant[body][r] });
        for r in lanes.into_iter().filter(|&r| r != PAD) {
            covered.constant[body][r] = true;
            for (s, slots) in sources {
                for c in slots {
                    covered.column[s][c][body][r] = true;
                }
            }
        }
        let feeds = sources.map(|(s, slots)| Feed {
            q: slots.map(|c| lanes.map(|r| if r == PAD { 0.0 } else { m.q[s][c][body][r] })),
            v: slots.map(|c| lanes.map(|r| if r == PAD { 0.0 } else { m.v[s][c][body][r] })),
        });
        Self { constant, feeds }
    }
}

/// Add `lanes` to the slots `rows` of `out`.
#[inline(always)]
fn scatter(out: &mut [f64; 6], rows: [usize; 4], lanes: Lanes) {
    for l in 0..4 {
        if rows[l] != PAD {
            out[rows[l]] += lanes[l];
        }
    }
}

/// Column (s, c) of a matrix: the accelerations of every slot for a unit value of slot c of body s.
type Columns = [[Pose; 6]; NUM_BODIES];

/// a_lin's coefficients: constant M⁻¹·f_static, pose columns −M⁻¹·K, rate columns −M⁻¹·C. Evaluated as they are
/// (the dense product) for a suspension that does not fit the layout.
#[derive(Debug, Clone, PartialEq)]
struct Matrices {
    constant: Pose,
    q: Box<Columns>,
    v: Box<Columns>,
}

/// Which coefficients the layout holds.
struct Coverage {
    constant: [[bool; 6]; NUM_BODIES],
    column: Box<[[[[bool; 6]; NUM_BODIES]; 6]; NUM_BODIES]>,
}

/// The ten groups of the layout (module documentation).
#[derive(Debug, Clone, PartialEq)]
struct Layout {
    /// In-plane and out-of-plane half; fed by the car body and bogies 1 and 2.
    carbody: [Group<3, 3>; 2],
    /// Per bogie frame, per half; fed by the car body, the bogie frame and its two wheelsets.
    bogies: [[Group<3, 4>; 2]; 2],
    /// Per wheelset; fed by the wheelset and its bogie frame.
    wheelsets: [Group<6, 2>; 4],
}

impl Layout {
    /// The layout of `m`, or None if a non-zero coefficient has no place in it.
    fn new(m: &Matrices) -> Option<Self> {
        let mut covered = Coverage {
            constant: [[false; 6]; NUM_BODIES],
            column: Box::new([[[[false; 6]; NUM_BODIES]; 6]; NUM_BODIES]),
        };
        let layout = Self {
            carbody: std::array::from_fn(|h| {
                let sources = [CARBODY, BOGIES[0], BOGIES[1]].map(|s| (s, HALVES[h]));
                Group::build(m, CARBODY, HALF_LANES[h], sources, &mut covered)
            }),
            bogies: std::array::from_fn(|b| {
                std::array::from_fn(|h| {
                    let [w1, w2] = WHEELSETS_OF[b];
                    let sources = [CARBODY, BOGIES[b], w1, w2].map(|s| (s, HALVES[h]));
                    Group::build(m, BOGIES[b], HALF_LANES[h], sources, &mut covered)
                })
            }),
            wheelsets: std::array::from_fn(|k| {
                let w = WHEELSETS_OF[k / 2][k % 2];
                let sources = [(w, ALL_SLOTS), (BOGIES[k / 2], ALL_SLOTS)];
                Group::build(m, w, WHEELSET_LANES, sources, &mut covered)
            }),
        };
        let mut fits = true;
        for body in 0..NUM_BODIES {
            for r in 0..6 {
                fits &= covered.constant[body][r] || m.constant[body][r] == 0.0;
                for s in 0..NUM_BODIES {
                    for c in 0..6 {
                        fits &=
                            covered.column[s][c][body][r] || (m.q[s][c][body][r] == 0.0 && m.v[s][c][body][r] == 0.0);
                    }
                }
            }
        }
        fits.then_some(layout)
    }

    #[inline(always)]
    fn add_accelerations<O: LaneOps>(&self, o: O, q: &Pose, v: &Pose, a: &mut Pose) {
        let half = |p: &Pose, body: usize, h: usize| HALVES[h].map(|c| p[body][c]);
        for h in 0..2 {
            let sources = [CARBODY, BOGIES[0], BOGIES[1]];
            let lanes = self.carbody[h].evaluate(o, sources.map(|s| half(q, s, h)), sources.map(|s| half(v, s, h)));
            scatter(&mut a[CARBODY], HALF_LANES[h], lanes);
        }
        for b in 0..2 {
            let [w1, w2] = WHEELSETS_OF[b];
            let sources = [CARBODY, BOGIES[b], w1, w2];
            for h in 0..2 {
                let lanes =
                    self.bogies[b][h].evaluate(o, sources.map(|s| half(q, s, h)), sources.map(|s| half(v, s, h)));
                scatter(&mut a[BOGIES[b]], HALF_LANES[h], lanes);
            }
        }
        for k in 0..4 {
            let w = WHEELSETS_OF[k / 2][k % 2];
            let sources = [w, BOGIES[k / 2]];
            let lanes = self.wheelsets[k].evaluate(o, sources.map(|s| q[s]), sources.map(|s| v[s]));
            scatter(&mut a[w], WHEELSET_LANES, lanes);
        }
    }
}

impl Matrices {
    /// Add a_lin(q, v) as the dense product.
    #[inline(always)]
    fn add_accelerations(&self, q: &Pose, v: &Pose, a: &mut Pose) {
        let mut sum = self.constant;
        for s in 0..NUM_BODIES {
            for c in 0..6 {
                let (x, y) = (q[s][c], v[s][c]);
                for body in 0..NUM_BODIES {
                    for r in 0..6 {
                        sum[body][r] += self.q[s][c][body][r] * x + self.v[s][c][body][r] * y;
                    }
                }
            }
        }
        for body in 0..NUM_BODIES {
            for r in 0..6 {
                a[body][r] += sum[body][r];
            }
        }
    }
}

/// The linear part of the accelerations (module documentation); the default is empty (no term).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct LinearPart(Form);

#[derive(Debug, Clone, PartialEq, Default)]
enum Form {
    /// No term.
    #[default]
    Empty,
    /// The vehicle's layout (a vehicle symmetric about its centre plane).
    Layout(Box<Layout>),
    /// Any other suspension.
    Dense(Box<Matrices>),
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
        let zero = [[0.0; 6]; NUM_BODIES];
        let mut minus_k: Box<Columns> = Box::new([[zero; 6]; NUM_BODIES]);
        let mut minus_c: Box<Columns> = Box::new([[zero; 6]; NUM_BODIES]);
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
        // Row by row times M⁻¹.
        let scale = |p: &mut Pose| {
            for (row, inv) in p.iter_mut().zip(inverse_mass) {
                for (x, i) in row.iter_mut().zip(inv) {
                    *x *= i;
                }
            }
        };
        minus_k.as_flattened_mut().iter_mut().chain(minus_c.as_flattened_mut()).for_each(scale);
        let mut constant = *static_load;
        scale(&mut constant);
        let m = Matrices { constant, q: minus_k, v: minus_c };
        match Layout::new(&m) {
            Some(layout) => Self(Form::Layout(Box::new(layout))),
            None => Self(Form::Dense(Box::new(m))),
        }
    }

    /// Add a_lin(q, v) (module documentation) to `a`. Inlined into its caller, so that it is compiled for the
    /// caller's instruction set ([`crate::vehicle::Vehicle::advance`] chooses AVX2 at run time), with the lane
    /// operations `o` ([`crate::lanes`]).
    #[inline(always)]
    pub fn add_accelerations<O: LaneOps>(&self, o: O, q: &Pose, v: &Pose, a: &mut Pose) {
        match &self.0 {
            Form::Empty => {}
            Form::Layout(layout) => layout.add_accelerations(o, q, v, a),
            Form::Dense(dense) => dense.add_accelerations(q, v, a),
        }
    }

    /// Whether the vehicle's layout is used (a vehicle symmetric about its centre plane), not the dense product.
    pub fn is_split(&self) -> bool {
        matches!(self.0, Form::Layout(_))
    }
}
