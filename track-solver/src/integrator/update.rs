//! The node update of a central-difference step, u̇_{n+½} = u̇_{n−½} + h·(M⁻¹(F − F_int) − α·u̇_{n−½}),
//! u_{n+1} = u_n + Δt·u̇_{n+½} (α the structure's mass damping, [`super::Structure::mass_damping`], mostly zero),
//! over any range of degrees of freedom ([`UpdateSlices`]), with the sums the energy account needs.
//!
//! A structure may run it itself inside its force loop ([`super::Structure::forces_and_update`]): a node whose forces
//! are complete is updated while its displacement and force are still in cache, instead of in a separate pass over
//! every vector after the force loop. The update of a degree of freedom does not depend on where the ranges are cut,
//! so the state is the same either way; the sums are added range by range in a fixed order, so they do not depend on
//! the number of threads.

/// Degrees of freedom per chunk of the default (unfused) update.
pub(super) const CHUNK: usize = 8192;

/// The vectors of one step's node update over a range of degrees of freedom: displacement, velocity, acceleration
/// (written on the last step of a call only), external forces (zeroed once read, ready for the next step; a range
/// outside the step's loaded degrees of freedom, [`super::Setup::with_loaded_dofs`], neither reads nor writes them,
/// which are zero), internal forces (the elastic, friction and damping forces: zeroed once read, so a structure may
/// accumulate into them), inverse masses and the steady load (empty if there is none) — and the set-up's node table
/// for the range's leading nodes (`super::setup`), which the update reads instead of the last two where it covers a
/// whole group of four nodes.
pub struct UpdateSlices<'a> {
    pub(super) u: &'a mut [f64],
    pub(super) v: &'a mut [f64],
    pub(super) acc: &'a mut [f64],
    pub(super) fe: &'a mut [f64],
    pub(super) fi: &'a mut [f64],
    pub(super) w: &'a [f64],
    pub(super) steady: &'a [f64],
    /// The inverse mass of each of the range's first `node_w.len()` nodes (degrees of freedom 3k, 3k+1, 3k+2): the
    /// entries of `w` there, once per node.
    pub(super) node_w: &'a [f64],
    /// Their steady load's vertical component (the entries 3k+2 of `steady`, whose 3k and 3k+1 are +0.0); as long
    /// as `node_w` when `steady` is not empty, empty otherwise.
    pub(super) node_steady: &'a [f64],
    /// The degrees of freedom (of this range, from 0) that external forces may load.
    pub(super) loaded: std::ops::Range<usize>,
}

impl<'a> UpdateSlices<'a> {
    /// No degrees of freedom.
    pub fn empty() -> Self {
        Self {
            u: &mut [],
            v: &mut [],
            acc: &mut [],
            fe: &mut [],
            fi: &mut [],
            w: &[],
            steady: &[],
            node_w: &[],
            node_steady: &[],
            loaded: 0..0,
        }
    }

    /// Number of degrees of freedom.
    pub fn len(&self) -> usize {
        self.u.len()
    }

    /// Whether the range is empty.
    pub fn is_empty(&self) -> bool {
        self.u.is_empty()
    }

    /// The first `k` degrees of freedom and the rest.
    pub fn split_at(self, k: usize) -> (Self, Self) {
        let (u0, u1) = self.u.split_at_mut(k);
        let (v0, v1) = self.v.split_at_mut(k);
        let (a0, a1) = self.acc.split_at_mut(k);
        let (e0, e1) = self.fe.split_at_mut(k);
        let (i0, i1) = self.fi.split_at_mut(k);
        let (w0, w1) = self.w.split_at(k);
        let (s0, s1) = if self.steady.is_empty() { (self.steady, self.steady) } else { self.steady.split_at(k) };
        let l = &self.loaded;
        let (l0, l1) = (l.start.min(k)..l.end.min(k), l.start.max(k) - k..l.end.max(k) - k);
        // The node table's nodes below k go first; the rest only if k is a node boundary (a part that begins inside
        // a node reads the per-degree-of-freedom vectors, which hold the same values).
        let nodes = (k / 3).min(self.node_w.len());
        let (nw0, nw1) = self.node_w.split_at(nodes);
        let (ns0, ns1) = self.node_steady.split_at(nodes.min(self.node_steady.len()));
        let (nw1, ns1) = if k.is_multiple_of(3) { (nw1, ns1) } else { (&[][..], &[][..]) };
        (
            Self {
                u: u0,
                v: v0,
                acc: a0,
                fe: e0,
                fi: i0,
                w: w0,
                steady: s0,
                node_w: nw0,
                node_steady: ns0,
                loaded: l0,
            },
            Self {
                u: u1,
                v: v1,
                acc: a1,
                fe: e1,
                fi: i1,
                w: w1,
                steady: s1,
                node_w: nw1,
                node_steady: ns1,
                loaded: l1,
            },
        )
    }

    /// The range (3 degrees of freedom per node, from node 0) cut at the node ranges `parts` (increasing and
    /// disjoint): the pieces between them — before the first, between each two, after the last: one more than the
    /// parts — and the parts.
    pub fn cut_at_nodes<'r>(
        self,
        parts: impl IntoIterator<Item = &'r std::ops::Range<usize>>,
    ) -> (Vec<Self>, Vec<Self>) {
        let (mut gaps, mut pieces) = (Vec::new(), Vec::new());
        let mut rest = self;
        let mut at = 0;
        for nodes in parts {
            let (gap, tail) = rest.split_at(3 * (nodes.start - at));
            let (mine, tail) = tail.split_at(3 * (nodes.end - nodes.start));
            gaps.push(gap);
            pieces.push(mine);
            rest = tail;
            at = nodes.end;
        }
        gaps.push(rest);
        (gaps, pieces)
    }

    /// The range cut into consecutive pieces of `size` (the last may be shorter).
    pub fn chunks(self, size: usize) -> Vec<Self> {
        let mut out = Vec::with_capacity(self.len().div_ceil(size.max(1)));
        let mut rest = self;
        while rest.len() > size {
            let (head, tail) = rest.split_at(size);
            out.push(head);
            rest = tail;
        }
        if !rest.is_empty() {
            out.push(rest);
        }
        out
    }

    /// The displacements u_n (read; the update has not yet run on this range) and the internal forces (to add to)
    /// together [m, rad; N, N·m].
    pub fn displacements_and_forces(&mut self) -> (&[f64], &mut [f64]) {
        (self.u, self.fi)
    }

    /// The displacements u_n and velocities u̇_{n−½} (read) and the internal forces (to add to) together.
    pub fn state_and_forces(&mut self) -> (&[f64], &[f64], &mut [f64]) {
        (self.u, self.v, self.fi)
    }
}

/// The sums of an update over a range: F·Δu_n (work behind), F·Δu_{n+1} (work ahead), the kinetic energy
/// ½m·u̇_{n−½}·u̇_{n+½} [J], F the external forces plus the steady load, and the mass damping's power α·m·u̇²_{n−½} [W].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct UpdateSums {
    pub(super) behind: f64,
    pub(super) ahead: f64,
    pub(super) kinetic: f64,
    pub(super) damping: f64,
}

impl UpdateSums {
    /// The sums of two ranges (`self` first).
    pub fn then(self, other: Self) -> Self {
        Self {
            behind: self.behind + other.behind,
            ahead: self.ahead + other.ahead,
            kinetic: self.kinetic + other.kinetic,
            damping: self.damping + other.damping,
        }
    }

    /// Sums of consecutive ranges, added in their order.
    pub fn total(parts: impl IntoIterator<Item = Self>) -> Self {
        parts.into_iter().fold(Self::default(), Self::then)
    }
}

/// One step's node update, handed to [`super::Structure::forces_and_update`]: [`Self::apply`] it once to every
/// degree of freedom after all of its forces have been added.
#[derive(Clone, Copy)]
pub struct NodeUpdate {
    pub(super) pass: Pass,
}

impl NodeUpdate {
    /// Update the range `s` and return its sums; its external and internal forces are left zero.
    pub fn apply(&self, mut s: UpdateSlices<'_>) -> UpdateSums {
        #[cfg(target_arch = "x86_64")]
        let sums = if std::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2, the only feature `update_avx2` is compiled for.
            unsafe { self.pass.update_avx2(&mut s) }
        } else {
            self.pass.update_any(&mut s)
        };
        #[cfg(not(target_arch = "x86_64"))]
        let sums = self.pass.update_any(&mut s);
        let total = |l: &[f64; LANES]| (l[0] + l[1]) + (l[2] + l[3]);
        UpdateSums {
            behind: total(&sums[0]) * self.pass.shift,
            ahead: total(&sums[1]) * self.pass.dt,
            kinetic: total(&sums[2]),
            damping: total(&sums[3]) * self.pass.alpha,
        }
    }
}

/// One chunk of the state the update writes: displacement, velocity, acceleration.
type StateChunk<'a> = ((&'a mut [f64], &'a mut [f64]), &'a mut [f64]);

/// One chunk of what the update reads: external and internal forces, inverse masses.
type ForceChunk<'a> = ((&'a mut [f64], &'a mut [f64]), &'a [f64]);

/// The node table of a chunk's leading nodes: inverse masses, steady vertical loads (empty without a steady load).
type NodeChunk<'a> = (&'a [f64], &'a [f64]);

/// What one step's node update needs besides the vectors.
#[derive(Clone, Copy)]
pub(super) struct Pass {
    /// Velocity step: Δt, or ½Δt on the first step.
    pub(super) half: f64,
    pub(super) dt: f64,
    /// Δu_n/u̇_{n−½}: Δt, zero before the first step.
    pub(super) shift: f64,
    /// Whether the kinetic energy is evaluated.
    pub(super) account: bool,
    pub(super) first: bool,
    /// Whether the accelerations are written.
    pub(super) last: bool,
    /// Mass-proportional damping α [1/s]: ü −= α·u̇_{n−½} ([`super::Structure::mass_damping`]).
    pub(super) alpha: f64,
}

/// Lanes of the update's partial sums: element i of a chunk adds to lane i mod 4, the lanes are summed in a fixed
/// order, so the sums do not depend on the thread count and the loop vectorises (one running sum would chain every
/// addition on the one before).
const LANES: usize = 4;

/// The update's sums over a chunk, per lane: F_n·Δu_n/Δt, F_n·u̇_{n+½}, kinetic energy, m·u̇²_{n−½} (with mass
/// damping).
type LaneSums = [[f64; LANES]; 4];

impl Pass {
    /// [`Self::update_any`] compiled for AVX2 (four lanes in one register).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn update_avx2(&self, s: &mut UpdateSlices<'_>) -> LaneSums {
        self.update_any(s)
    }

    /// The update with the step's options as constants, so each variant is a branch-free loop.
    #[inline(always)]
    fn update_any(&self, s: &mut UpdateSlices<'_>) -> LaneSums {
        if self.alpha != 0.0 { self.update_with_damping::<true>(s) } else { self.update_with_damping::<false>(s) }
    }

    /// [`Self::update_any`] with the mass damping's choice made.
    #[inline(always)]
    fn update_with_damping<const DAMPED: bool>(&self, s: &mut UpdateSlices<'_>) -> LaneSums {
        // A range without loaded degrees of freedom leaves its external forces (all zero) alone.
        if s.loaded.is_empty() {
            self.update_with_loads::<false, DAMPED>(s)
        } else {
            self.update_with_loads::<true, DAMPED>(s)
        }
    }

    /// [`Self::update_with_damping`] with the external forces' choice made (`EXTERNAL`: read them; otherwise they
    /// are all zero and neither read nor written).
    #[inline(always)]
    fn update_with_loads<const EXTERNAL: bool, const DAMPED: bool>(&self, s: &mut UpdateSlices<'_>) -> LaneSums {
        let (state, forces) = (((&mut *s.u, &mut *s.v), &mut *s.acc), ((&mut *s.fe, &mut *s.fi), s.w));
        let steady = (s.steady, (s.node_w, s.node_steady));
        match (!s.steady.is_empty(), self.account, self.last) {
            (false, false, false) => self.update::<false, false, false, EXTERNAL, DAMPED>(state, forces, steady),
            (false, false, true) => self.update::<false, false, true, EXTERNAL, DAMPED>(state, forces, steady),
            (false, true, false) => self.update::<false, true, false, EXTERNAL, DAMPED>(state, forces, steady),
            (false, true, true) => self.update::<false, true, true, EXTERNAL, DAMPED>(state, forces, steady),
            (true, false, false) => self.update::<true, false, false, EXTERNAL, DAMPED>(state, forces, steady),
            (true, false, true) => self.update::<true, false, true, EXTERNAL, DAMPED>(state, forces, steady),
            (true, true, false) => self.update::<true, true, false, EXTERNAL, DAMPED>(state, forces, steady),
            (true, true, true) => self.update::<true, true, true, EXTERNAL, DAMPED>(state, forces, steady),
        }
    }

    /// u̇_{n+½} = u̇_{n−½} + h·(M⁻¹(F − F_int) − α·u̇_{n−½}) (α with `DAMPED` only), u_{n+1} = u_n + Δt·u̇_{n+½},
    /// the external and internal forces zeroed once read (in the same pass, so the internal forces are not streamed
    /// a second time) —
    /// four degrees of freedom at a time as fixed-size arrays (which the compiler keeps in vector registers), the
    /// remainder as a shorter group. `steady` is the steady load per degree of freedom and the node table (inverse
    /// masses, steady vertical loads) of the leading nodes: every four nodes of it are three groups whose inverse
    /// masses and steady loads come from the table, the same values in the same lanes.
    #[inline(always)]
    fn update<const STEADY: bool, const ACCOUNT: bool, const LAST: bool, const EXTERNAL: bool, const DAMPED: bool>(
        &self,
        ((u, v), acc): StateChunk<'_>,
        ((fe, fi), w): ForceChunk<'_>,
        (steady, (node_w, node_steady)): (&[f64], NodeChunk<'_>),
    ) -> LaneSums {
        let len = u.len();
        let whole = len / LANES * LANES;
        let mut sums: LaneSums = [[0.0; LANES]; 4];
        let (u4, u_rest) = u.split_at_mut(whole);
        let (v4, v_rest) = v[..len].split_at_mut(whole);
        let (fe4, fe_rest) = if EXTERNAL { fe[..len].split_at_mut(whole) } else { (&mut [][..], &mut [][..]) };
        let (fi4, fi_rest) = fi[..len].split_at_mut(whole);
        let (w4, w_rest) = w[..len].split_at(whole);
        let none: &[f64] = &[];
        let (s4, s_rest) = if STEADY { steady[..len].split_at(whole) } else { (none, none) };
        let (a4, a_rest) = if LAST { acc[..len].split_at_mut(whole) } else { (&mut [][..], &mut [][..]) };
        let (u4, v4, fe4) =
            (u4.as_chunks_mut::<LANES>().0, v4.as_chunks_mut::<LANES>().0, fe4.as_chunks_mut::<LANES>().0);
        let (fi4, w4, s4) = (fi4.as_chunks_mut::<LANES>().0, w4.as_chunks::<LANES>().0, s4.as_chunks::<LANES>().0);
        let a4 = a4.as_chunks_mut::<LANES>().0;
        let mut no_loads = [0.0; LANES];
        // Groups of four nodes from the node table: twelve degrees of freedom, three groups.
        debug_assert!(!STEADY || node_steady.len() == node_w.len(), "node table without the steady load");
        let quads = (node_w.len() / 4).min(u4.len() / 3);
        let nw = node_w[..4 * quads].as_chunks::<4>().0;
        let ns = if STEADY { node_steady[..4 * quads].as_chunks::<4>().0 } else { &[] };
        let u12 = u4[..3 * quads].as_chunks_mut::<3>().0;
        let v12 = v4[..3 * quads].as_chunks_mut::<3>().0;
        let fi12 = fi4[..3 * quads].as_chunks_mut::<3>().0;
        for (q, (((u3, v3), fi3), n)) in u12.iter_mut().zip(v12.iter_mut()).zip(fi12.iter_mut()).zip(nw).enumerate() {
            let lanes_w = [[n[0], n[0], n[0], n[1]], [n[1], n[1], n[2], n[2]], [n[2], n[3], n[3], n[3]]];
            let lanes_s = if STEADY {
                let g = &ns[q];
                [[0.0, 0.0, g[0], 0.0], [0.0, g[1], 0.0, 0.0], [g[2], 0.0, 0.0, g[3]]]
            } else {
                [[0.0; LANES]; 3]
            };
            for i in 0..3 {
                let acc = if LAST { Some(&mut a4[3 * q + i]) } else { None };
                let fe = if EXTERNAL { &mut fe4[3 * q + i] } else { &mut no_loads };
                self.group::<STEADY, ACCOUNT, LAST, EXTERNAL, DAMPED>(
                    &mut u3[i],
                    &mut v3[i],
                    fe,
                    &mut fi3[i],
                    &lanes_w[i],
                    &lanes_s[i],
                    acc,
                    &mut sums,
                );
            }
        }
        for k in 3 * quads..u4.len() {
            let steady = if STEADY { &s4[k] } else { &[0.0; LANES] };
            let acc = if LAST { Some(&mut a4[k]) } else { None };
            let fe = if EXTERNAL { &mut fe4[k] } else { &mut no_loads };
            self.group::<STEADY, ACCOUNT, LAST, EXTERNAL, DAMPED>(
                &mut u4[k],
                &mut v4[k],
                fe,
                &mut fi4[k],
                &w4[k],
                steady,
                acc,
                &mut sums,
            );
        }
        // The remainder (fewer than four) padded to a group: the padding has no mass (w = 0) and no force.
        let rest = len - whole;
        if rest > 0 {
            let pad = |x: &[f64]| -> [f64; LANES] { std::array::from_fn(|l| if l < rest { x[l] } else { 0.0 }) };
            let (mut u, mut v) = (pad(u_rest), pad(v_rest));
            let mut fe = if EXTERNAL { pad(fe_rest) } else { [0.0; LANES] };
            let (mut fi, w) = (pad(fi_rest), pad(w_rest));
            let steady = if STEADY { pad(s_rest) } else { [0.0; LANES] };
            let mut a = [0.0; LANES];
            self.group::<STEADY, ACCOUNT, LAST, EXTERNAL, DAMPED>(
                &mut u,
                &mut v,
                &mut fe,
                &mut fi,
                &w,
                &steady,
                LAST.then_some(&mut a),
                &mut sums,
            );
            for l in 0..rest {
                u_rest[l] = u[l];
                v_rest[l] = v[l];
                if EXTERNAL {
                    fe_rest[l] = fe[l];
                }
                fi_rest[l] = fi[l];
                if LAST {
                    a_rest[l] = a[l];
                }
            }
        }
        sums
    }

    /// One group of [`LANES`] degrees of freedom, lane l adding to the sums' lane l. Without `EXTERNAL` the
    /// external forces `fe` are zero and neither read nor written: F = 0 + steady load, the same bits as with the
    /// zeros read (0 + x is not x when x is −0, so the addition stays).
    #[inline(always)]
    #[allow(clippy::too_many_arguments)] // the state and force lanes of one group, as the update splits them
    fn group<const STEADY: bool, const ACCOUNT: bool, const LAST: bool, const EXTERNAL: bool, const DAMPED: bool>(
        &self,
        u: &mut [f64; LANES],
        v: &mut [f64; LANES],
        fe: &mut [f64; LANES],
        fi: &mut [f64; LANES],
        w: &[f64; LANES],
        steady: &[f64; LANES],
        acc: Option<&mut [f64; LANES]>,
        sums: &mut LaneSums,
    ) {
        let fe_l = |l: usize| if EXTERNAL { fe[l] } else { 0.0 };
        let f: [f64; LANES] = std::array::from_fn(|l| if STEADY { fe_l(l) + steady[l] } else { fe_l(l) });
        let old = *v;
        let a: [f64; LANES] = std::array::from_fn(|l| {
            if DAMPED { (f[l] - fi[l]) * w[l] - self.alpha * old[l] } else { (f[l] - fi[l]) * w[l] }
        });
        let new: [f64; LANES] = std::array::from_fn(|l| old[l] + self.half * a[l]);
        for l in 0..LANES {
            sums[0][l] += f[l] * old[l];
            sums[1][l] += f[l] * new[l];
            if ACCOUNT || DAMPED {
                let m = if w[l] > 0.0 { 1.0 / w[l] } else { 0.0 };
                if ACCOUNT {
                    sums[2][l] += 0.5 * m * if self.first { old[l] * old[l] } else { old[l] * new[l] };
                }
                if DAMPED {
                    sums[3][l] += m * old[l] * old[l];
                }
            }
            if EXTERNAL {
                fe[l] = 0.0;
            }
            fi[l] = 0.0;
            v[l] = new[l];
            u[l] += self.dt * new[l];
        }
        if let Some(acc) = acc {
            *acc = a;
        }
    }
}
