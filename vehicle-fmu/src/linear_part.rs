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
//! groups of at most four rows, each one register of the step's layout ([`crate::lane_state`]):
//!
//! | group | rows (lanes) | fed by |
//! |---|---|---|
//! | car body, in-plane / out-of-plane | x, z, pitch / y, roll, yaw | that half of the car body and both bogies |
//! | bogie frame, in-plane | x, z, pitch | in-plane half of the car body and the bogie; x, z of its wheelsets |
//! | bogie frame, out-of-plane | y, roll, yaw | that half of the car body, the bogie and its wheelsets |
//! | wheelset | y, z, roll, yaw | its own y, z, roll, yaw; its bogie's slots but x |
//!
//! A wheelset's spin slot has no kinematic coefficient in any element, and its x and its bogie's x reach its rows only
//! through yaw, where the left and right elements cancel; so those columns are left out. 196 columns of four
//! coefficients (98 from poses, 98 from rates) in all. The layout is fixed, so the evaluation is straight-line code
//! with every index a constant: each source is broadcast from its fixed place and multiplied into the group's
//! register with one fused multiply–add, in two partial sums (pose columns, rate columns). [`LinearPart::new`] checks
//! that every non-zero coefficient has its place in the layout; a suspension that does not fit (one not symmetric
//! about its centre plane) is evaluated as the dense 42 × 84 product instead, slower and equally exact.
//!
//! The result equals the element form to rounding (only the order of the sums and their rounding differ; checked in
//! the tests). The evaluation is inlined into the integrator's step, which is compiled three times — for the x86-64
//! baseline, for AVX2 with FMA and for AVX-512, chosen at run time ([`crate::vehicle::Vehicle::advance`]) — with
//! the same operations in the same order, each multiply–add rounded once in all ([`crate::lanes`]), so all give the
//! same bits. The AVX-512 build evaluates each group with its pose and rate columns side by side in one register of
//! eight lanes ([`crate::pair_lanes`], [`paired`]): the same products and sums, half the loads.

use crate::dof::{Body, NUM_BODIES, Pose};
use crate::lane_state::{self, LaneState};
use crate::lanes::{LaneOps, Lanes};
use crate::pair_lanes::PairOps;
use crate::suspension::CompiledSuspension;

mod paired;

/// The in-plane slots (x, z, pitch) and the out-of-plane slots (y, roll, yaw) of a car body or bogie frame.
const IN_PLANE: [usize; 3] = [0, 2, 4];
const OUT_OF_PLANE: [usize; 3] = [1, 3, 5];
/// The slots of a wheelset that feed its bogie frame's halves: its x and z (its spin slot has no kinematic
/// coefficient in any element), and y, roll, yaw.
const WHEELSET_IN_PLANE: [usize; 2] = [0, 2];
/// The slots of a wheelset that feed its own rows: y, z, roll, yaw (its x feeds only yaw, and for a vehicle
/// symmetric about its centre plane the left and right elements' terms cancel; its spin feeds nothing).
const WHEELSET_OWN: [usize; 4] = [1, 2, 3, 5];
/// The slots of a bogie frame that feed a wheelset's rows: all but x (x feeds only the wheelset's yaw, which
/// cancels as above).
const BOGIE_TO_WHEELSET: [usize; 5] = [1, 2, 3, 4, 5];
const CARBODY: usize = Body::CarBody.index();
const BOGIES: [usize; 2] = [Body::Bogie1.index(), Body::Bogie2.index()];
/// The wheelsets of each bogie frame.
const WHEELSETS_OF: [[usize; 2]; 2] =
    [[Body::Wheelset1.index(), Body::Wheelset2.index()], [Body::Wheelset3.index(), Body::Wheelset4.index()]];

/// A group's sources: `N` slots (body, slot) of the bodies that feed it.
type Sources<const N: usize> = [(usize, usize); N];

/// The slots `slots` of each body `bodies`, in that order, as one list of `N` = S·C sources.
const fn sources<const N: usize, const S: usize, const C: usize>(bodies: [usize; S], slots: [usize; C]) -> Sources<N> {
    assert!(N == S * C);
    let mut out = [(0, 0); N];
    let mut i = 0;
    while i < N {
        out[i] = (bodies[i / C], slots[i % C]);
        i += 1;
    }
    out
}

/// `a` followed by `b`.
const fn join<const A: usize, const B: usize, const N: usize>(a: Sources<A>, b: Sources<B>) -> Sources<N> {
    assert!(N == A + B);
    let mut out = [(0, 0); N];
    let mut i = 0;
    while i < N {
        out[i] = if i < A { a[i] } else { b[i - A] };
        i += 1;
    }
    out
}

/// The sources as places (register, lane) in the step's layout ([`crate::lane_state`]).
const fn places<const N: usize>(sources: Sources<N>) -> [(usize, usize); N] {
    let mut out = [(0, 0); N];
    let mut i = 0;
    while i < N {
        out[i] = lane_state::place(sources[i].0, sources[i].1);
        i += 1;
    }
    out
}

/// The register of the rows of half `h` (0 in-plane, 1 out-of-plane) of the car body or bogie frame `body`, or of
/// wheelset `body`.
const fn register(body: usize, h: usize) -> usize {
    lane_state::place(body, if body < 3 { h } else { 1 }).0
}

/// The sources of the car body's halves: the same half of the car body and both bogie frames.
const fn carbody_sources(h: usize) -> Sources<9> {
    sources([CARBODY, BOGIES[0], BOGIES[1]], if h == 0 { IN_PLANE } else { OUT_OF_PLANE })
}

/// The sources of the in-plane half of bogie frame `b`: the car body's and its own in-plane slots, x and z of its
/// wheelsets.
const fn bogie_in_plane_sources(b: usize) -> Sources<10> {
    join::<6, 4, 10>(sources([CARBODY, BOGIES[b]], IN_PLANE), sources(WHEELSETS_OF[b], WHEELSET_IN_PLANE))
}

/// The sources of the out-of-plane half of bogie frame `b`: that half of the car body, itself and its wheelsets.
const fn bogie_out_of_plane_sources(b: usize) -> Sources<12> {
    sources([CARBODY, BOGIES[b], WHEELSETS_OF[b][0], WHEELSETS_OF[b][1]], OUT_OF_PLANE)
}

/// The sources of wheelset `k` (0 … 3): its own y, z, roll, yaw and its bogie frame's slots but x.
const fn wheelset_sources(k: usize) -> Sources<9> {
    join::<4, 5, 9>(sources([WHEELSETS_OF[k / 2][k % 2]], WHEELSET_OWN), sources([BOGIES[k / 2]], BOGIE_TO_WHEELSET))
}

/// One group: its constant (M⁻¹·f_static) and the coefficients by which its `N` source slots feed its four lanes,
/// from their poses (`q`) and from their rates (`v`); the same numbers in pairs for the eight-lane form
/// ([`paired`]).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Group<const N: usize> {
    constant: Lanes,
    q: [Lanes; N],
    v: [Lanes; N],
    pairs: paired::PairColumns<N>,
}

/// How a group's accelerations are evaluated: in four lanes ([`FourLanes`]) or in pairs ([`paired::PairLanes`]).
trait Evaluate {
    /// Write the accelerations of group `g`, whose sources are at `places`, into register `target` of `a`.
    fn group<const N: usize>(&self, g: &Group<N>, places: [(usize, usize); N], a: &mut LaneState, target: usize);
}

/// The four-lane evaluation at poses `q` and rates `v` with the lane operations `o`.
struct FourLanes<'a, O> {
    o: O,
    q: &'a LaneState,
    v: &'a LaneState,
}

impl<O: LaneOps> Evaluate for FourLanes<'_, O> {
    #[inline(always)]
    fn group<const N: usize>(&self, g: &Group<N>, places: [(usize, usize); N], a: &mut LaneState, target: usize) {
        g.write_to(self.o, places, self.q, self.v, a, target)
    }
}

impl<const N: usize> Group<N> {
    /// Write the group's accelerations into its register `target` of `a`, for the sources at `places` (in the order
    /// of the coefficients).
    #[inline(always)]
    fn write_to<O: LaneOps>(
        &self,
        o: O,
        places: [(usize, usize); N],
        q: &LaneState,
        v: &LaneState,
        a: &mut LaneState,
        target: usize,
    ) {
        // Two partial sums (pose columns, rate columns), so that the multiply–adds do not all wait on each other.
        let (mut from_q, mut from_v) = (o.load(&self.constant), o.splat(0.0));
        for c in 0..N {
            let (r, l) = places[c];
            from_q = o.mul_add(o.load(&self.q[c]), o.splat(q[r][l]), from_q);
            from_v = o.mul_add(o.load(&self.v[c]), o.splat(v[r][l]), from_v);
        }
        a[target] = o.store(o.add(from_q, from_v));
    }

    /// Fill the group of register `target` from `sources`, marking what it covers.
    fn build(m: &Matrices, target: usize, sources: Sources<N>, covered: &mut Coverage) -> Self {
        let rows: [Option<(usize, usize)>; 4] = std::array::from_fn(|l| lane_state::slot_of(target, l));
        let constant = rows.map(|r| r.map_or(0.0, |(body, r)| m.constant[body][r]));
        for (body, r) in rows.into_iter().flatten() {
            covered.constant[body][r] = true;
            for (s, c) in sources {
                covered.column[s][c][body][r] = true;
            }
        }
        let q = sources.map(|(s, c)| rows.map(|r| r.map_or(0.0, |(body, r)| m.q[s][c][body][r])));
        let v = sources.map(|(s, c)| rows.map(|r| r.map_or(0.0, |(body, r)| m.v[s][c][body][r])));
        Self { constant, q, v, pairs: paired::PairColumns::new(&constant, &q, &v) }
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
    /// In-plane and out-of-plane half.
    carbody: [Group<9>; 2],
    /// Per bogie frame, the in-plane half.
    bogies_in_plane: [Group<10>; 2],
    /// Per bogie frame, the out-of-plane half.
    bogies_out_of_plane: [Group<12>; 2],
    /// Per wheelset.
    wheelsets: [Group<9>; 4],
}

impl Layout {
    /// The layout of `m`, or None if a non-zero coefficient has no place in it.
    fn new(m: &Matrices) -> Option<Self> {
        let mut covered = Coverage {
            constant: [[false; 6]; NUM_BODIES],
            column: Box::new([[[[false; 6]; NUM_BODIES]; 6]; NUM_BODIES]),
        };
        let c = &mut covered;
        let layout = Self {
            carbody: std::array::from_fn(|h| Group::build(m, register(CARBODY, h), carbody_sources(h), c)),
            bogies_in_plane: std::array::from_fn(|b| {
                Group::build(m, register(BOGIES[b], 0), bogie_in_plane_sources(b), c)
            }),
            bogies_out_of_plane: std::array::from_fn(|b| {
                Group::build(m, register(BOGIES[b], 1), bogie_out_of_plane_sources(b), c)
            }),
            wheelsets: std::array::from_fn(|k| {
                Group::build(m, register(WHEELSETS_OF[k / 2][k % 2], 0), wheelset_sources(k), c)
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

    /// Write the ten groups' accelerations by the evaluation `e`, each with constant places, and zero into the
    /// registers of the wheelsets' x and spin slots (no linear term reaches them: [`Layout::new`] checks it).
    #[inline(always)]
    fn write_accelerations<E: Evaluate>(&self, e: &E, a: &mut LaneState) {
        a[lane_state::WHEELSET_X] = [0.0; 4];
        a[lane_state::WHEELSET_SPIN] = [0.0; 4];
        macro_rules! group {
            ($group:expr, $sources:expr, $register:expr) => {
                e.group(&$group, const { places($sources) }, a, const { $register })
            };
        }
        const W: [[usize; 2]; 2] = WHEELSETS_OF;
        group!(self.carbody[0], carbody_sources(0), register(CARBODY, 0));
        group!(self.carbody[1], carbody_sources(1), register(CARBODY, 1));
        group!(self.bogies_in_plane[0], bogie_in_plane_sources(0), register(BOGIES[0], 0));
        group!(self.bogies_out_of_plane[0], bogie_out_of_plane_sources(0), register(BOGIES[0], 1));
        group!(self.bogies_in_plane[1], bogie_in_plane_sources(1), register(BOGIES[1], 0));
        group!(self.bogies_out_of_plane[1], bogie_out_of_plane_sources(1), register(BOGIES[1], 1));
        group!(self.wheelsets[0], wheelset_sources(0), register(W[0][0], 0));
        group!(self.wheelsets[1], wheelset_sources(1), register(W[0][1], 0));
        group!(self.wheelsets[2], wheelset_sources(2), register(W[1][0], 0));
        group!(self.wheelsets[3], wheelset_sources(3), register(W[1][1], 0));
    }
}

impl Matrices {
    /// Write a_lin(q, v) as the dense product.
    fn write_accelerations(&self, q: &LaneState, v: &LaneState, a: &mut LaneState) {
        let (q, v) = (lane_state::to_pose(q), lane_state::to_pose(v));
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
        *a = lane_state::from_pose(&sum);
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

    /// Write a_lin(q, v) (module documentation) into `a`, every register. Inlined into its caller, so that it is
    /// compiled for the caller's instruction set ([`crate::vehicle::Vehicle::advance`] chooses AVX2 at run time),
    /// with the lane operations `o` ([`crate::lanes`]).
    #[inline(always)]
    pub fn write_accelerations<O: LaneOps>(&self, o: O, q: &LaneState, v: &LaneState, a: &mut LaneState) {
        match &self.0 {
            Form::Empty => *a = [[0.0; 4]; lane_state::REGISTERS],
            Form::Layout(layout) => layout.write_accelerations(&FourLanes { o, q, v }, a),
            Form::Dense(dense) => dense.write_accelerations(q, v, a),
        }
    }

    /// [`Self::write_accelerations`] with the vehicle's layout evaluated in pairs, a pose column and a rate column
    /// side by side in eight lanes ([`crate::pair_lanes`]) with the pair operations `w`: the same bits, half the
    /// loads. Any other form is evaluated as [`Self::write_accelerations`] does, with `o`.
    #[inline(always)]
    pub fn write_accelerations_in_pairs<O: LaneOps, W: PairOps>(
        &self,
        o: O,
        w: W,
        q: &LaneState,
        v: &LaneState,
        a: &mut LaneState,
    ) {
        match &self.0 {
            Form::Layout(layout) => layout.write_accelerations(&paired::PairLanes::new(w, q, v), a),
            _ => self.write_accelerations(o, q, v, a),
        }
    }

    /// Whether the vehicle's layout is used (a vehicle symmetric about its centre plane), not the dense product.
    pub fn is_split(&self) -> bool {
        matches!(self.0, Form::Layout(_))
    }
}
