//! The equations of motion of the 38-DOF vehicle (paper Eq. 2, M·ẍ + C(ẋ)·ẋ + K·x = F):
//!
//! M·q̈ = F_susp(q, q̇) + F_grav + F_wr + F_gyro, with M diagonal (masses and principal inertias about each centre of
//! gravity), F_susp from [`crate::suspension`], F_grav = −m·g along z, F_wr the wheel–rail wrench input on each wheelset
//! (track frame, about the wheelset centre) and F_gyro the gyroscopic moments of the spinning wheelsets,
//! H = I_y·Ω0 about the axle: I_x·φ̈ = M_x + H·ψ̇ and I_z·ψ̈ = M_z − H·φ̇ (from I·ω̇ + ω × H = M, small angles).
//!
//! Levelling ([`VehicleParams::levelling`]): with q_s the static equilibrium of the unlevelled vehicle, every spring's
//! reference length is shifted by its elongation there, so F_susp,lev(q, q̇) = F_susp(q + q_s, q̇) for the spring
//! parts. For the linear elements this is F_susp,lin(q, q̇) + F_susp,lin(q_s, 0), a constant added to the gravity
//! load once ([`Vehicle::static_load`]); the nonlinear ones carry the shift inside ([`CompiledSuspension::shift_references`]).
//! The design pose q = 0 is then the static equilibrium, and the dynamics about it are those of the unlevelled vehicle
//! about q_s.
//!
//! Wheelset x is prescribed (x = x0 − offset + V·t), so its longitudinal force is reacted by that constraint; the spin
//! slot obeys I_y·β̈ = M_y.

use crate::dof::{Axis, Body, NUM_BODIES, Pose};
use crate::error::VehicleError;
use crate::integrator::{all_finite, verlet_substep_lanes};
use crate::lane_state::{self, LaneState};
use crate::lanes::{LaneOps, Portable};
use crate::linear_part::LinearPart;
use crate::nonlinear_part::NonlinearPart;
use crate::pair_lanes::PairOps;
use crate::params::VehicleParams;
use crate::suspension::{CompiledSuspension, Suspension, nominal_positions};

/// Wheel–rail wrench on each wheelset: (Fx, Fy, Fz, Mx, My, Mz) [N, N·m], track frame, about the wheelset centre.
pub type Wrenches = [[f64; 6]; 4];

/// The vehicle model: parameters and everything derived from them once. It is saved as its parameters and rebuilt
/// from them when restored (the build is deterministic).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(into = "VehicleParams", try_from = "VehicleParams")]
pub struct Vehicle {
    /// The parameters it was built from.
    pub params: VehicleParams,
    /// The suspension.
    pub suspension: Suspension,
    /// Its flattened form used in the force evaluation.
    compiled: CompiledSuspension,
    /// Mass or inertia of every slot [kg or kg·m²].
    pub mass: Pose,
    /// 1 / mass, 0 for prescribed slots.
    inverse_mass: Pose,
    /// Nominal centre-of-gravity positions, vehicle frame [m].
    pub nominal: [[f64; 3]; NUM_BODIES],
    /// Spin angular momentum of a wheelset, I_y·V/r0 [kg·m²/s].
    spin_momentum: f64,
    /// Generalized forces that do not depend on the state: gravity and, with levelling, the springs' preload [N, N·m].
    static_load: Pose,
    /// The linear part of the internal accelerations in the step's layout, evaluated once per substep.
    linear: LinearPart,
    /// The nonlinear elements in the step's layout.
    nonlinear: NonlinearPart,
    /// The build [`Self::advance`] runs: the widest the CPU has, unless a narrower one was chosen.
    isa: InstructionSet,
}

impl From<Vehicle> for VehicleParams {
    fn from(v: Vehicle) -> Self {
        v.params
    }
}

impl TryFrom<VehicleParams> for Vehicle {
    type Error = VehicleError;
    fn try_from(p: VehicleParams) -> Result<Self, VehicleError> {
        Vehicle::new(p)
    }
}

impl Vehicle {
    /// Build from validated parameters.
    pub fn new(params: VehicleParams) -> Result<Self, VehicleError> {
        params.validate()?;
        let p = &params;
        let rigid = |m: f64, ixx: f64, iyy: f64, izz: f64| [m, m, m, ixx, iyy, izz];
        let mut mass = [[0.0; 6]; NUM_BODIES];
        mass[0] = rigid(p.carbody_mass, p.carbody_ixx, p.carbody_iyy, p.carbody_izz);
        for b in Body::BOGIES {
            mass[b.index()] = rigid(p.bogie_mass, p.bogie_ixx, p.bogie_iyy, p.bogie_izz);
        }
        for w in Body::WHEELSETS {
            mass[w.index()] = rigid(p.wheelset_mass, p.wheelset_ixx, p.wheelset_iyy, p.wheelset_izz);
        }
        let mut inverse_mass = [[0.0; 6]; NUM_BODIES];
        for b in Body::ALL {
            for a in Axis::ALL {
                if crate::dof::Dof::is_free(b, a) {
                    inverse_mass[b.index()][a as usize] = 1.0 / mass[b.index()][a as usize];
                }
            }
        }
        let mut static_load = [[0.0; 6]; NUM_BODIES];
        for b in 0..NUM_BODIES {
            static_load[b][2] = -mass[b][0] * p.gravity;
        }
        let mut vehicle = Self {
            compiled: Suspension::new(p).compile(),
            suspension: Suspension::new(p),
            nominal: nominal_positions(p),
            spin_momentum: p.wheelset_iyy * p.nominal_spin_rate(),
            mass,
            inverse_mass,
            static_load,
            linear: LinearPart::default(),
            nonlinear: NonlinearPart::default(),
            isa: InstructionSet::detect(),
            params,
        };
        vehicle.rebuild_parts();
        if vehicle.params.levelling {
            let (sag, _) = crate::equilibrium::static_equilibrium(&vehicle)?;
            vehicle.level(&sag);
            vehicle.rebuild_parts();
        }
        Ok(vehicle)
    }

    /// Lay out the linear part and the nonlinear elements for the step from the compiled suspension and the
    /// static load.
    fn rebuild_parts(&mut self) {
        let wheelsets = Body::WHEELSETS.map(Body::index);
        self.linear =
            LinearPart::new(&self.compiled, &self.static_load, &self.inverse_mass, self.spin_momentum, &wheelsets);
        self.nonlinear = NonlinearPart::new(&self.compiled, &self.inverse_mass);
    }

    /// Shift the springs' reference lengths so that pose `q_s` of the unlevelled vehicle becomes pose 0 (module doc).
    fn level(&mut self, q_s: &Pose) {
        let zero = [[0.0; 6]; NUM_BODIES];
        let mut at_sag = zero;
        self.compiled.add_forces(q_s, &zero, &mut at_sag);
        self.compiled.shift_references(q_s);
        let mut shifted = zero;
        self.compiled.add_forces(&zero, &zero, &mut shifted);
        for b in 0..NUM_BODIES {
            for k in 0..6 {
                self.static_load[b][k] += at_sag[b][k] - shifted[b][k];
            }
        }
    }

    /// The linear part of the internal accelerations in block form.
    pub fn linear_part(&self) -> &LinearPart {
        &self.linear
    }

    /// The generalized forces that do not depend on the state: gravity and the levelling preload [N, N·m].
    pub fn static_load(&self) -> &Pose {
        &self.static_load
    }

    /// Generalized forces (forces and moments about each centre of gravity) for poses `q`, rates `v` and wheel–rail
    /// wrenches `wr`, written into `f`.
    #[inline]
    pub fn generalized_forces(&self, q: &Pose, v: &Pose, wr: &Wrenches, f: &mut Pose) {
        *f = self.static_load;
        self.compiled.add_forces(q, v, f);
        for (k, w) in Body::WHEELSETS.iter().enumerate() {
            let i = w.index();
            let h = self.spin_momentum;
            f[i][1] += wr[k][1];
            f[i][2] += wr[k][2];
            f[i][3] += wr[k][3] + h * v[i][5];
            f[i][4] += wr[k][4];
            f[i][5] += wr[k][5] - h * v[i][3];
        }
    }

    /// Accelerations q̈ = M⁻¹·F (zero in prescribed slots), written into `a`.
    #[inline]
    pub fn accelerations(&self, q: &Pose, v: &Pose, wr: &Wrenches, a: &mut Pose) {
        self.generalized_forces(q, v, wr, a);
        self.scale_by_inverse_mass(a);
    }

    /// The internal part of the accelerations (suspension, gravity, gyroscopic moments), without the wheel–rail input:
    /// the nonlinear elements and the linear part in the step's layout ([`crate::nonlinear_part`],
    /// [`crate::linear_part`]); equal to M⁻¹·[`Self::generalized_forces`] without inputs to rounding.
    pub fn internal_accelerations(&self, q: &Pose, v: &Pose, a: &mut Pose) {
        let mut lanes = [[0.0; 4]; lane_state::REGISTERS];
        self.internal_accelerations_with(Portable, &lane_state::from_pose(q), &lane_state::from_pose(v), &mut lanes);
        *a = lane_state::to_pose(&lanes);
    }

    /// [`Self::internal_accelerations`] in the step's layout with the lane operations `o` ([`crate::lanes`]).
    #[inline(always)]
    fn internal_accelerations_with<O: LaneOps>(&self, o: O, q: &LaneState, v: &LaneState, a: &mut LaneState) {
        self.internal_accelerations_by(
            o,
            q,
            v,
            a,
            // A closure is compiled without its caller's target features unless inlined into it, and its vector
            // intrinsics would then be calls (`tests/integration/simd_inlined.rs` checks they are not).
            #[inline(always)]
            |a| self.linear.write_accelerations(o, q, v, a),
        );
    }

    /// [`Self::internal_accelerations_with`] with the linear part written into `a` by `linear`: the nonlinear forces
    /// evaluated before it and applied after it.
    #[inline(always)]
    fn internal_accelerations_by<O: LaneOps>(
        &self,
        o: O,
        q: &LaneState,
        v: &LaneState,
        a: &mut LaneState,
        linear: impl FnOnce(&mut LaneState),
    ) {
        let mut forces = [0.0; crate::nonlinear_part::MAX_ELEMENTS];
        self.nonlinear.forces(o, q, v, &mut forces);
        linear(a);
        self.nonlinear.add_accelerations(o, &forces, a);
    }

    /// The motion at poses `q` and rates `v`, ready to step: both in the step's layout, with a_int(q, v).
    pub fn motion(&self, q: &Pose, v: &Pose) -> Motion {
        let (q, v) = (lane_state::from_pose(q), lane_state::from_pose(v));
        let mut a_internal = [[0.0; 4]; lane_state::REGISTERS];
        self.internal_accelerations_with(Portable, &q, &v, &mut a_internal);
        Motion { q, v, a_internal }
    }

    /// The accelerations q̈ = a_int(q, v) + a_ext at the poses and rates of `motion` with the input accelerations
    /// `a_ext` ([`Self::input_accelerations`]), in the step's layout: what the FMU's acceleration outputs read. The
    /// internal part as in the step (AVX2 build where the CPU has it); equal to [`Self::accelerations`] to rounding.
    pub fn accelerations_of(&self, motion: &Motion, a_ext: &LaneState) -> LaneState {
        let mut a = [[0.0; 4]; lane_state::REGISTERS];
        #[cfg(target_arch = "x86_64")]
        if self.isa >= InstructionSet::Avx2
            && let Some(o) = crate::lanes::Avx2::detect()
        {
            // SAFETY: the licence `o` exists only where the CPU has AVX2 and FMA.
            #[allow(unsafe_code)]
            unsafe {
                self.accelerations_avx2(o, motion, a_ext, &mut a);
            }
            return a;
        }
        self.accelerations_with(Portable, motion, a_ext, &mut a);
        a
    }

    /// [`Self::accelerations_of`] with the lane operations `o`.
    #[inline(always)]
    fn accelerations_with<O: LaneOps>(&self, o: O, m: &Motion, a_ext: &LaneState, a: &mut LaneState) {
        self.internal_accelerations_with(o, &m.q, &m.v, a);
        for (ar, er) in a.iter_mut().zip(a_ext) {
            *ar = o.store(o.add(o.load(ar), o.load(er)));
        }
    }

    /// [`Self::accelerations_of`] compiled for AVX2 and FMA.
    ///
    /// # Safety
    /// The CPU must have AVX2 and FMA (as the licence `o` proves).
    #[cfg(target_arch = "x86_64")]
    #[allow(unsafe_code)]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn accelerations_avx2(&self, o: crate::lanes::Avx2, m: &Motion, a_ext: &LaneState, a: &mut LaneState) {
        self.accelerations_with(o, m, a_ext, a)
    }

    /// Advance `motion` by `n` substeps of `dt` with the modified velocity Verlet method ([`crate::integrator::advance_verlet`]), the
    /// input accelerations `a_ext` held; returns whether every pose and rate is still finite. The whole step is
    /// compiled for the x86-64 baseline, for AVX2 with FMA and for AVX-512 (the linear part in pairs,
    /// [`crate::pair_lanes`]) and runs the widest build the CPU has: the same operations in the same order, each
    /// multiply–add rounded once in all, so the same bits.
    pub fn advance(&self, motion: &mut Motion, a_ext: &LaneState, dt: f64, n: u64) -> bool {
        let mut finite = true;
        for k in 0..n {
            finite = self.substep(motion, a_ext, dt, k + 1 == n);
        }
        finite
    }

    /// One substep of [`Self::advance`], with the finiteness test if `check`, else returning true. Not inlined into
    /// the loop over the substeps: for the usual single substep, a body that holds the state across substeps in
    /// registers only adds copies.
    #[inline(never)]
    fn substep(&self, motion: &mut Motion, a_ext: &LaneState, dt: f64, check: bool) -> bool {
        #[cfg(target_arch = "x86_64")]
        {
            if self.isa == InstructionSet::Avx512
                && let Some(w) = crate::pair_lanes::Avx512::detect()
            {
                // SAFETY: the licence `w` exists only where the CPU has AVX2, FMA and AVX-512F.
                #[allow(unsafe_code)]
                unsafe {
                    return self.substep_avx512(w, motion, a_ext, dt, check);
                }
            }
            if self.isa >= InstructionSet::Avx2
                && let Some(o) = crate::lanes::Avx2::detect()
            {
                // SAFETY: the licence `o` exists only where the CPU has AVX2 and FMA.
                #[allow(unsafe_code)]
                unsafe {
                    return self.substep_avx2(o, motion, a_ext, dt, check);
                }
            }
        }
        self.substep_with(Portable, motion, a_ext, dt, check)
    }

    /// [`Self::substep`] with the lane operations `o`.
    #[inline(always)]
    fn substep_with<O: LaneOps>(&self, o: O, m: &mut Motion, a_ext: &LaneState, dt: f64, check: bool) -> bool {
        self.substep_by(
            o,
            m,
            a_ext,
            dt,
            check,
            #[inline(always)]
            |q, v, a| self.internal_accelerations_with(o, q, v, a),
        )
    }

    /// [`Self::substep`] with the lane operations `o` and the internal accelerations evaluated by `internal`.
    #[inline(always)]
    fn substep_by<O: LaneOps>(
        &self,
        o: O,
        m: &mut Motion,
        a_ext: &LaneState,
        dt: f64,
        check: bool,
        internal: impl FnOnce(&LaneState, &LaneState, &mut LaneState),
    ) -> bool {
        verlet_substep_lanes(o, &mut m.q, &mut m.v, &mut m.a_internal, a_ext, dt, internal);
        !check || all_finite(o, &m.q, &m.v)
    }

    /// [`Self::substep`] compiled for AVX2 and FMA, on AVX2 registers.
    ///
    /// # Safety
    /// The CPU must have AVX2 and FMA (as the licence `o` proves).
    #[cfg(target_arch = "x86_64")]
    #[allow(unsafe_code)]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn substep_avx2(
        &self,
        o: crate::lanes::Avx2,
        m: &mut Motion,
        a_ext: &LaneState,
        dt: f64,
        check: bool,
    ) -> bool {
        self.substep_with(o, m, a_ext, dt, check)
    }

    /// [`Self::substep`] compiled for AVX-512, the linear part in pairs ([`crate::pair_lanes`]), the rest on AVX2
    /// registers.
    ///
    /// # Safety
    /// The CPU must have AVX2, FMA and AVX-512F (as the licence `w` proves).
    #[cfg(target_arch = "x86_64")]
    #[allow(unsafe_code)]
    #[target_feature(enable = "avx2,fma,avx512f")]
    unsafe fn substep_avx512(
        &self,
        w: crate::pair_lanes::Avx512,
        m: &mut Motion,
        a_ext: &LaneState,
        dt: f64,
        check: bool,
    ) -> bool {
        self.substep_in_pairs(w.avx2(), w, m, a_ext, dt, check)
    }

    /// [`Self::substep_with`] with the linear part in pairs, by the pair operations `w`.
    #[inline(always)]
    fn substep_in_pairs<O: LaneOps, W: PairOps>(
        &self,
        o: O,
        w: W,
        m: &mut Motion,
        a_ext: &LaneState,
        dt: f64,
        check: bool,
    ) -> bool {
        self.substep_by(
            o,
            m,
            a_ext,
            dt,
            check,
            #[inline(always)]
            |q, v, a| {
                self.internal_accelerations_by(
                    o,
                    q,
                    v,
                    a,
                    // Inlined for the caller's target features, as in `internal_accelerations_with`.
                    #[inline(always)]
                    |a| self.linear.write_accelerations_in_pairs(o, w, q, v, a),
                )
            },
        )
    }

    /// The same vehicle with [`Self::advance`] on the build `isa` even where the CPU has a wider one (for the tests
    /// that every build gives the same bits); a build the CPU lacks falls back to the next narrower one it has.
    pub fn with_instruction_set(&self, isa: InstructionSet) -> Self {
        Self { isa, ..self.clone() }
    }

    /// The accelerations the wheel–rail wrenches alone cause (they enter linearly), in the step's layout.
    pub fn input_accelerations(&self, wr: &Wrenches) -> LaneState {
        let mut a_ext = [[0.0; 4]; lane_state::REGISTERS];
        for (k, wrench) in wr.iter().enumerate() {
            for (c, &value) in wrench.iter().enumerate() {
                self.set_input_acceleration(&mut a_ext, k, c, value);
            }
        }
        a_ext
    }

    /// Update `a_ext` ([`Self::input_accelerations`]) for component `c` (Fx, Fy, Fz, Mx, My, Mz) of wheelset `k`'s
    /// wrench set to `value` [N, N·m]: the one slot it drives, so that a master setting the inputs does not make the
    /// step rebuild all of them. The longitudinal force drives nothing (the wheelset's x is prescribed).
    pub fn set_input_acceleration(&self, a_ext: &mut LaneState, k: usize, c: usize, value: f64) {
        let body = 3 + k;
        if c > 0 {
            let (r, l) = lane_state::place(body, c);
            a_ext[r][l] = value * self.inverse_mass[body][c];
        }
    }

    #[inline(always)]
    fn scale_by_inverse_mass(&self, a: &mut Pose) {
        for b in 0..NUM_BODIES {
            for k in 0..6 {
                a[b][k] *= self.inverse_mass[b][k];
            }
        }
    }

    /// Acceleration [m/s²] of the car-body point at `x` [m] forward of the car-body centre of gravity (same height),
    /// vertical and lateral: a(p) = a_cg + α × p.
    pub fn carbody_point_acceleration(a: &LaneState, x: f64) -> (f64, f64) {
        let c = |axis: Axis| lane_state::get(a, Body::CarBody.index(), axis as usize);
        (c(Axis::Z) - c(Axis::Pitch) * x, c(Axis::Y) + c(Axis::Yaw) * x)
    }

    /// The same vehicle with a different suspension (e.g. [`Suspension::stiffest`]), for linearisation: the static load
    /// is kept as it is and nonlinear elements lose their levelling shift, so only its derivatives are meaningful.
    pub fn with_suspension(&self, suspension: Suspension) -> Self {
        let mut v = self.clone();
        v.compiled = suspension.compile();
        v.suspension = suspension;
        v.rebuild_parts();
        v
    }

    /// Longitudinal offset of each wheelset behind wheelset 1 [m]: 0, a, l, l + a.
    pub fn wheelset_offsets(&self) -> [f64; 4] {
        let x1 = self.nominal[Body::Wheelset1.index()][0];
        let mut out = [0.0; 4];
        for (k, w) in Body::WHEELSETS.iter().enumerate() {
            out[k] = x1 - self.nominal[w.index()][0];
        }
        out
    }
}

/// The state the step carries, in the step's layout ([`crate::lane_state`]): poses, rates and the internal
/// accelerations a_int(q, ṽ) of the last substep ([`crate::integrator::advance_verlet`]).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Motion {
    /// Poses [m, rad].
    pub q: LaneState,
    /// Rates [m/s, rad/s].
    pub v: LaneState,
    /// Internal accelerations carried by the integrator [m/s², rad/s²].
    pub a_internal: LaneState,
}

impl Motion {
    /// The poses as a [`Pose`].
    pub fn pose(&self) -> Pose {
        lane_state::to_pose(&self.q)
    }

    /// The rates as a [`Pose`].
    pub fn rate(&self) -> Pose {
        lane_state::to_pose(&self.v)
    }

    /// The internal accelerations as a [`Pose`].
    pub fn internal_accelerations(&self) -> Pose {
        lane_state::to_pose(&self.a_internal)
    }
}

/// The builds of the vehicle's step ([`crate::vehicle::Vehicle::advance`]), every one giving the same bits.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum InstructionSet {
    /// The x86-64 baseline (or any other target): [`crate::lanes::Portable`].
    Baseline,
    /// AVX2 with FMA: [`crate::lanes::Avx2`].
    Avx2,
    /// AVX-512F besides them: the linear part in pairs ([`crate::pair_lanes::Avx512`]).
    Avx512,
}

impl InstructionSet {
    /// The widest build this CPU runs.
    pub fn detect() -> Self {
        #[cfg(target_arch = "x86_64")]
        {
            if crate::pair_lanes::Avx512::detect().is_some() {
                return Self::Avx512;
            }
            if crate::lanes::Avx2::detect().is_some() {
                return Self::Avx2;
            }
        }
        Self::Baseline
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linearise::linearise;

    #[test]
    fn linear_suspension_stiffness_is_symmetric() {
        let v = Vehicle::new(VehicleParams::default()).unwrap();
        let lin = linearise(&v, &[[0.0; 6]; 7]);
        let n = lin.stiffness.nrows();
        let scale = lin.stiffness.amax();
        for i in 0..n {
            for j in 0..n {
                let d = (lin.stiffness[(i, j)] - lin.stiffness[(j, i)]).abs();
                assert!(d <= 1e-9 * scale, "K[{i},{j}] asymmetric by {d}");
            }
        }
    }

    #[test]
    fn gravity_alone_pulls_every_body_down_at_g() {
        let v = Vehicle::new(VehicleParams { levelling: false, ..Default::default() }).unwrap();
        let mut a = [[0.0; 6]; 7];
        v.accelerations(&[[0.0; 6]; 7], &[[0.0; 6]; 7], &[[0.0; 6]; 4], &mut a);
        for b in Body::ALL {
            assert!((a[b.index()][2] + 9.81).abs() < 1e-12, "{b:?}");
        }
    }

    /// The portable form of the AVX-512 build (the linear part in pairs on plain arrays) gives the bits of the
    /// four-lane step, on any CPU: a pose and rate off equilibrium in every slot, the nonlinear yaw dampers on.
    #[test]
    fn the_step_in_pairs_gives_the_bits_of_the_four_lane_step() {
        let v = Vehicle::new(VehicleParams { yaw_damper_curve: 1, ..Default::default() }).unwrap();
        let mut q = [[0.0; 6]; NUM_BODIES];
        let mut rate = [[0.0; 6]; NUM_BODIES];
        for (i, (x, y)) in q.as_flattened_mut().iter_mut().zip(rate.as_flattened_mut()).enumerate() {
            *x = 1e-3 * (i as f64 * 0.7).sin();
            *y = 1e-2 * (i as f64 * 1.3).cos();
        }
        let external = v.input_accelerations(&[[0.0, 1.5e4, 156_960.0, 1e3, 0.0, -2e3]; 4]);
        let (mut four, mut pairs) = (v.motion(&q, &rate), v.motion(&q, &rate));
        for _ in 0..500 {
            assert!(v.substep_with(Portable, &mut four, &external, 1e-4, true));
            assert!(v.substep_in_pairs(Portable, crate::pair_lanes::Portable, &mut pairs, &external, 1e-4, true));
        }
        let bits = |s: &LaneState| s.as_flattened().iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&four.q), bits(&pairs.q));
        assert_eq!(bits(&four.v), bits(&pairs.v));
        assert_eq!(bits(&four.a_internal), bits(&pairs.a_internal));
        assert_ne!(four.q, v.motion(&q, &rate).q, "the run moved");
    }
}
