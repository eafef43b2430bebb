//! A solid of hex8 elements with lumped mass: the operator the explicit integrator advances.
//!
//! Elements of the same shape (node coordinates relative to the first node equal to within 1 nm) and material share
//! one precomputed [`Hex8`] record, so a structured layer mesh stores only its connectivity and a shape index per
//! element (36 B) — the precomputed data (about 1.5 kB per shape) stays in cache.
//!
//! The element loop runs block by block ([`Block`]); inside a block, runs of four consecutive box elements of one
//! shape go through the box kernel together ([`crate::element::box_batch`]); other elements one at a time. Each
//! block's walk (which elements go together, and how their values move) is its batch plan, made once when the solid
//! is built ([`crate::element::batch_plan`]): the step reads no connectivity where a row batch goes. Where the
//! CPU has AVX2 (detected at run time, [`Kernel`]) the kernel runs on 256-bit registers, one batch per register
//! (`element::row_avx2::Avx2`), and a row batch's 15 numbers per edge line are moved in and out of them
//! with AVX2 shuffles; where it also has AVX-512VL, the same code is compiled with its 32 vector registers, and runs
//! of eight box elements along a row go through the kernel together in 512-bit registers
//! (`element::row_avx512`; bitwise the forces of two four-element batches). The kernel is written on registers, not on
//! arrays of four, because arrays are compiled into 128-bit halves that the scatter reads back as one 256-bit load (a
//! store-forwarding stall). The benches compare the kernels (`track/hex8_element_cycle_block_1e5` and its `_avx2` and
//! `_scalar` variants, `docs/benchmarks.md`).
//!
//! In an explicit step the node update is fused into the element loop ([`Solid::add_forces_and_update`]): every
//! [`CHECKPOINT_ELEMENTS`] elements, the nodes that no later element of the block touches are updated while their
//! displacements and forces are still in cache, so the update no longer streams the displacement and force
//! vectors a second time; the state is bitwise that of the separate update (`tests/fused_update.rs`).
//!
//! Lumped mass ρV/8 per element node (fem-verification-and-performance.md §1). Internal forces are assembled element
//! by element; prescribed (fixed) degrees of freedom carry no acceleration. The element-by-element stable step is
//! L_e/c_d with L_e = V/A_max (the element volume over its largest face area, LS-DYNA's choice) and c_d the
//! dilatational speed; the exact limit of the assembled model, 2/ω_max, comes from power iteration on M⁻¹K.

use crate::element::batch_plan::{BatchPlan, Run};
pub use crate::element::box_batch::BATCH_LANES;
use crate::element::box_batch::{BatchOps, Lines, gather_any_in, scatter_any_in};
use crate::element::box_kernel::{BoxShape, Portable, box_forces};
pub use crate::element::hex8::InternalEnergy;
use crate::element::hex8::{Hex8, Stabilisation};
#[cfg(target_arch = "x86_64")]
use crate::element::row_avx2::Avx2;
#[cfg(target_arch = "x86_64")]
use crate::element::row_avx512::Avx512;
use crate::error::TrackError;
use crate::integrator::{HistoryEnergy, NodeUpdate, StepForces, StoredEnergy, Structure, UpdateSlices, UpdateSums};
use crate::material::Elastic;
use crate::mesh::Mesh;

/// A hex8 solid. Its element data (shapes, connectivity, blocks and their batch plans) is read-only once built, so
/// the plans are always those of the connectivity.
#[derive(Debug, Clone)]
pub struct Solid {
    /// Node coordinates [m].
    pub coordinates: Vec<[f64; 3]>,
    /// [`Self::shapes`].
    shapes: Vec<Hex8>,
    /// [`Self::connectivity`].
    connectivity: Vec<[u32; 8]>,
    /// [`Self::shape_of`].
    shape_of: Vec<u32>,
    /// Lumped nodal mass [kg].
    pub mass: Vec<f64>,
    /// Fixed degrees of freedom (node, direction).
    pub fixed: Vec<(usize, usize)>,
    /// [`Self::blocks`].
    blocks: Vec<Block>,
    /// Compute the blocks in parallel on the current rayon pool (false: one thread). Each block is summed in the
    /// same order either way, so the forces are bitwise identical for any number of threads.
    pub parallel: bool,
    /// How the element loop runs (default [`Kernel::Native`]); the choices differ in speed and, `Scalar` against the
    /// batched two, in the rounding of sums at shared nodes.
    pub kernel: Kernel,
    element_step: f64,
}

/// The element loop's instruction choice. `Batched`, `Avx2` and `Native` give bitwise the same forces and energies;
/// `Scalar` differs from them in the rounding of the sums at nodes shared by the elements of a row batch (tested), so the
/// choice is about speed only.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Kernel {
    /// One element at a time, baseline instructions.
    Scalar,
    /// Runs of [`BATCH_LANES`] boxes of one shape together, baseline instructions (SSE2 on x86-64).
    Batched,
    /// Batched in AVX2 instructions when the CPU has them (detected at run time), otherwise as `Batched`.
    Avx2,
    /// The fastest the CPU has (detected at run time): with AVX-512F and VL, rows of eight box elements in 512-bit
    /// registers and the rest batched in AVX2 compiled with AVX-512VL's 32 vector registers; else as `Avx2`.
    #[default]
    Native,
}

/// Where a block's element loop puts its forces.
enum BlockTarget<'s, 'a> {
    /// Into the block's forces `f`, from its displacements `u` (both indexed from the block's first node, `node`).
    Forces { u: &'s [[f64; 3]], f: &'s mut [[f64; 3]], node: usize },
    /// Into the internal forces of the not yet updated nodes `s` (from node `node` to the block's end), updating
    /// them with `update` as they are completed.
    Fused { s: UpdateSlices<'a>, node: usize, update: &'s NodeUpdate },
}

impl BlockTarget<'_, '_> {
    /// The displacements and forces the element loop works on, and the node their first entry belongs to.
    #[inline(always)]
    fn views(&mut self) -> (&[[f64; 3]], &mut [[f64; 3]], usize) {
        match self {
            Self::Forces { u, f, node } => (u, f, *node),
            Self::Fused { s, node, .. } => {
                let (u, f) = s.displacements_and_forces();
                (u.as_chunks::<3>().0, f.as_chunks_mut::<3>().0, *node)
            }
        }
    }

    /// Update the nodes below `below` (a fused target; nothing otherwise).
    fn update_below(&mut self, below: usize) -> UpdateSums {
        match self {
            Self::Forces { .. } => UpdateSums::default(),
            Self::Fused { s, node, update } => {
                if below <= *node {
                    return UpdateSums::default();
                }
                let whole = std::mem::replace(s, UpdateSlices::empty());
                let (done, rest) = whole.split_at(3 * (below - *node));
                *s = rest;
                *node = below;
                update.apply(done)
            }
        }
    }
}

/// An independent part of the mesh.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Block {
    /// Node range.
    pub nodes: std::ops::Range<usize>,
    /// Element range.
    pub elements: std::ops::Range<usize>,
    /// Where the fused update may run ([`Solid::add_forces_and_update`]): (element e, node n) — once the elements
    /// before e are done, every node below n has all its element forces (n is the lowest node of the elements from
    /// e on). One every [`CHECKPOINT_ELEMENTS`] elements.
    pub complete: Vec<(usize, usize)>,
    /// The element loop's walk through the block ([`crate::element::batch_plan`]).
    plan: BatchPlan,
}

/// Elements between the fused update's checkpoints: the update then runs on a few hundred nodes at a time, whose
/// displacements and forces the element loop touched shortly before (still in cache).
pub const CHECKPOINT_ELEMENTS: usize = 256;

/// Split elements into blocks: a boundary lies after element e where every node of elements ≤ e is below every node
/// of elements > e.
/// Each block's batch plan is made from `shape_of` and `shapes` ([`crate::element::batch_plan`]).
fn blocks_of(connectivity: &[[u32; 8]], shape_of: &[u32], shapes: &[Hex8]) -> Vec<Block> {
    let n = connectivity.len();
    if n == 0 {
        return Vec::new();
    }
    let low: Vec<usize> = connectivity.iter().map(|e| *e.iter().min().unwrap_or(&0) as usize).collect();
    let high: Vec<usize> = connectivity.iter().map(|e| *e.iter().max().unwrap_or(&0) as usize).collect();
    let mut suffix_min = vec![usize::MAX; n + 1];
    for e in (0..n).rev() {
        suffix_min[e] = suffix_min[e + 1].min(low[e]);
    }
    let mut blocks = Vec::new();
    let (mut start, mut lo, mut hi) = (0, usize::MAX, 0);
    for e in 0..n {
        lo = lo.min(low[e]);
        hi = hi.max(high[e]);
        if hi < suffix_min[e + 1] {
            let complete =
                (start + CHECKPOINT_ELEMENTS..e + 1).step_by(CHECKPOINT_ELEMENTS).map(|c| (c, suffix_min[c])).collect();
            let plan = BatchPlan::new(connectivity, shape_of, shapes, start..e + 1);
            blocks.push(Block { nodes: lo..hi + 1, elements: start..e + 1, complete, plan });
            start = e + 1;
            lo = usize::MAX;
            hi = 0;
        }
    }
    blocks
}

impl Solid {
    /// One material for the whole mesh.
    pub fn new(mesh: &Mesh, material: &Elastic, stabilisation: Stabilisation) -> Result<Self, TrackError> {
        Self::with_materials(mesh, std::slice::from_ref(material), &vec![0; mesh.elements.len()], stabilisation)
    }

    /// Element `e` of `mesh` made of `materials[material_of[e]]`.
    pub fn with_materials(
        mesh: &Mesh,
        materials: &[Elastic],
        material_of: &[usize],
        stabilisation: Stabilisation,
    ) -> Result<Self, TrackError> {
        if material_of.len() != mesh.elements.len() {
            return Err(TrackError::InvalidParameter {
                name: "number of element materials",
                value: material_of.len() as f64,
                range: "equal to the number of elements",
            });
        }
        for (name, count) in [("number of nodes", mesh.nodes.len()), ("number of elements", mesh.elements.len())] {
            if count > u32::MAX as usize {
                return Err(TrackError::InvalidParameter { name, value: count as f64, range: "≤ 2³² − 1" });
            }
        }
        let mut mass = vec![0.0; mesh.nodes.len()];
        let mut shapes = Vec::new();
        let mut index = std::collections::HashMap::<(usize, [i64; 21]), u32>::new();
        let mut connectivity = Vec::with_capacity(mesh.elements.len());
        let mut shape_of = Vec::with_capacity(mesh.elements.len());
        let mut element_step = f64::INFINITY;
        for (e, nodes) in mesh.elements.iter().enumerate() {
            if let Some(bad) = nodes.iter().find(|&&n| n >= mesh.nodes.len()) {
                return Err(TrackError::BadElement { element: e, why: format!("node {bad} does not exist") });
            }
            let m = material_of[e];
            let material = materials
                .get(m)
                .ok_or(TrackError::BadElement { element: e, why: format!("material {m} does not exist") })?;
            let x = nodes.map(|n| mesh.nodes[n]);
            let key: [i64; 21] = std::array::from_fn(|k| ((x[1 + k / 3][k % 3] - x[0][k % 3]) * 1e9).round() as i64);
            let shape = match index.get(&(m, key)) {
                Some(&s) => s,
                None => {
                    let h = Hex8::new(e, &x, material, stabilisation)?;
                    element_step = element_step.min(h.volume / max_face_area(&x) / material.dilatational_speed());
                    shapes.push(h);
                    let s = (shapes.len() - 1) as u32;
                    index.insert((m, key), s);
                    s
                }
            };
            for &n in nodes {
                mass[n] += material.density * shapes[shape as usize].volume / 8.0;
            }
            connectivity.push(nodes.map(|n| n as u32));
            shape_of.push(shape);
        }
        let blocks = blocks_of(&connectivity, &shape_of, &shapes);
        Ok(Self {
            coordinates: mesh.nodes.clone(),
            shapes,
            connectivity,
            shape_of,
            mass,
            fixed: Vec::new(),
            blocks,
            parallel: false,
            kernel: Kernel::default(),
            element_step,
        })
    }

    /// Number of nodes.
    pub fn nodes(&self) -> usize {
        self.coordinates.len()
    }

    /// Number of elements.
    pub fn elements(&self) -> usize {
        self.connectivity.len()
    }

    /// Element connectivity: the eight nodes of each element.
    pub fn connectivity(&self) -> &[[u32; 8]] {
        &self.connectivity
    }

    /// The precomputed element shapes (elements of equal shape and material share one).
    pub fn shapes(&self) -> &[Hex8] {
        &self.shapes
    }

    /// Each element's shape: an index into [`Self::shapes`].
    pub fn shape_of(&self) -> &[u32] {
        &self.shape_of
    }

    /// The element data one pass of the element loop reads [B]: the blocks' batch plans (runs, and the nodes of the
    /// elements outside row batches) and the shapes.
    pub fn element_data_bytes(&self) -> usize {
        self.blocks.iter().map(|b| b.plan.bytes()).sum::<usize>() + self.shapes.len() * size_of::<Hex8>()
    }

    /// Independent blocks: contiguous element ranges whose contiguous node ranges no other block touches (a slab
    /// unit, a foundation plate), found from the mesh order.
    pub fn blocks(&self) -> &[Block] {
        &self.blocks
    }

    /// The conservative element estimate of the stable step, min L_e/c_d [s].
    pub fn element_stable_step(&self) -> f64 {
        self.element_step
    }

    /// Internal forces of displacements `u` into `f` (overwritten), and the stored energies (summed per block, the
    /// blocks in order, so the account too is independent of the number of threads).
    pub fn internal_forces(&self, u: &[[f64; 3]], f: &mut [[f64; 3]]) -> InternalEnergy {
        self.assemble::<true>(u, f)
    }

    /// Internal forces of displacements `u` into `f` (overwritten) without the energy account — the explicit
    /// kernel of the steps between checks.
    pub fn forces(&self, u: &[[f64; 3]], f: &mut [[f64; 3]]) {
        self.assemble::<false>(u, f);
    }

    /// Block by block, in parallel if [`Solid::parallel`]; nodes outside every block get zero force.
    fn assemble<const ENERGY: bool>(&self, u: &[[f64; 3]], f: &mut [[f64; 3]]) -> InternalEnergy {
        use rayon::prelude::*;
        let mut parts: Vec<(&Block, &mut [[f64; 3]])> = Vec::with_capacity(self.blocks.len());
        let mut rest = &mut f[..];
        let mut at = 0;
        for b in &self.blocks {
            let (gap, tail) = rest.split_at_mut(b.nodes.start - at);
            gap.iter_mut().for_each(|x| *x = [0.0; 3]);
            let (mine, tail) = tail.split_at_mut(b.nodes.end - b.nodes.start);
            parts.push((b, mine));
            rest = tail;
            at = b.nodes.end;
        }
        rest.iter_mut().for_each(|x| *x = [0.0; 3]);
        let run = |(b, f): &mut (&Block, &mut [[f64; 3]])| {
            f.iter_mut().for_each(|x| *x = [0.0; 3]);
            self.block_forces::<ENERGY>(b, BlockTarget::Forces { u: &u[b.nodes.clone()], f, node: b.nodes.start }).0
        };
        let energies: Vec<InternalEnergy> =
            if self.parallel { parts.par_iter_mut().map(run).collect() } else { parts.iter_mut().map(run).collect() };
        energies.iter().fold(InternalEnergy::default(), |s, e| s.then(*e))
    }

    /// The element forces added to the internal forces of `s` (the solid's degrees of freedom, 3 per node, which
    /// may already hold other forces), each node updated by `update` as soon as its element forces are complete
    /// ([`Block::complete`]): nodes outside every block first, each block's after its elements (blocks in parallel if
    /// [`Solid::parallel`]). Returns the stored energies (with `ENERGY`; zero otherwise) and the update's sums (the
    /// gaps' first, then the blocks' in order: the same for any number of threads).
    pub fn add_forces_and_update<const ENERGY: bool>(
        &self,
        s: UpdateSlices<'_>,
        update: &NodeUpdate,
    ) -> (InternalEnergy, UpdateSums) {
        use rayon::prelude::*;
        let (gaps, pieces) = s.cut_at_nodes(self.blocks.iter().map(|b| &b.nodes));
        let mut parts: Vec<(&Block, Option<UpdateSlices<'_>>)> =
            self.blocks.iter().zip(pieces.into_iter().map(Some)).collect();
        let gap_sums = UpdateSums::total(gaps.into_iter().map(|g| update.apply(g)));
        let run = |(b, s): &mut (&Block, Option<UpdateSlices<'_>>)| match s.take() {
            Some(s) => self.block_forces::<ENERGY>(b, BlockTarget::Fused { s, node: b.nodes.start, update }),
            None => Default::default(),
        };
        let results: Vec<(InternalEnergy, UpdateSums)> =
            if self.parallel { parts.par_iter_mut().map(run).collect() } else { parts.iter_mut().map(run).collect() };
        results.iter().fold((InternalEnergy::default(), gap_sums), |(e, s), (be, bs)| (e.then(*be), s.then(*bs)))
    }

    /// Block `b`'s element forces added to the internal forces of `s` (exactly its degrees of freedom, 3 per node, not
    /// yet updated; they may already hold other forces), each node updated by `update` as soon as its element forces
    /// are complete ([`Block::complete`]), as [`Self::add_forces_and_update`] runs each block. Returns the block's stored
    /// energies (with `ENERGY`; zero otherwise) and the update's sums.
    pub fn add_block_forces_and_update<const ENERGY: bool>(
        &self,
        b: usize,
        s: UpdateSlices<'_>,
        update: &NodeUpdate,
    ) -> (InternalEnergy, UpdateSums) {
        let block = &self.blocks[b];
        assert_eq!(s.len(), 3 * block.nodes.len(), "block {b}'s update covers its nodes exactly");
        self.block_forces::<ENERGY>(block, BlockTarget::Fused { s, node: block.nodes.start, update })
    }

    fn block_forces<const ENERGY: bool>(&self, b: &Block, target: BlockTarget<'_, '_>) -> (InternalEnergy, UpdateSums) {
        match self.kernel {
            Kernel::Scalar => self.block_body::<ENERGY, false, false, false>(b, target),
            Kernel::Batched => self.block_body::<ENERGY, true, false, false>(b, target),
            Kernel::Native => {
                #[cfg(target_arch = "x86_64")]
                if std::is_x86_feature_detected!("avx512f")
                    && std::is_x86_feature_detected!("avx512vl")
                    && std::is_x86_feature_detected!("avx2")
                {
                    // SAFETY: the CPU has AVX2, AVX-512F and AVX-512VL, the features `block_body_avx512` is compiled for.
                    return unsafe { self.block_body_avx512::<ENERGY>(b, target) };
                }
                self.block_forces_avx2::<ENERGY>(b, target)
            }
            Kernel::Avx2 => self.block_forces_avx2::<ENERGY>(b, target),
        }
    }

    /// The block in AVX2 where the CPU has it, otherwise batched in baseline instructions.
    fn block_forces_avx2<const ENERGY: bool>(
        &self,
        b: &Block,
        target: BlockTarget<'_, '_>,
    ) -> (InternalEnergy, UpdateSums) {
        #[cfg(target_arch = "x86_64")]
        if std::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2, the only feature `block_body_avx2` is compiled for.
            return unsafe { self.block_body_avx2::<ENERGY>(b, target) };
        }
        self.block_body::<ENERGY, true, false, false>(b, target)
    }

    /// [`Self::block_body`] batched, compiled for AVX2 (the lanes of a batch in one 256-bit register).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn block_body_avx2<const ENERGY: bool>(
        &self,
        b: &Block,
        target: BlockTarget<'_, '_>,
    ) -> (InternalEnergy, UpdateSums) {
        self.block_body::<ENERGY, true, true, false>(b, target)
    }

    /// [`Self::block_body_avx2`] compiled with AVX-512VL as well: the same 256-bit operations (bitwise the same
    /// results), but 32 vector registers instead of 16, so the kernel's 24 lane vectors of displacements and then
    /// of forces spill less to the stack; and rows of eight box elements
    /// through the kernel in 512-bit registers (`WIDE`, bitwise the same results again).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    fn block_body_avx512<const ENERGY: bool>(
        &self,
        b: &Block,
        target: BlockTarget<'_, '_>,
    ) -> (InternalEnergy, UpdateSums) {
        self.block_body::<ENERGY, true, true, true>(b, target)
    }

    /// One block's element forces added to `target`, element by element in order (with `BATCH`, run by run of the
    /// block's batch plan, [`crate::element::batch_plan`]); a fused target updates the nodes at each checkpoint the
    /// loop passes and the rest of the block at the end. `AVX2` (set only where the CPU has it) runs the batches in
    /// AVX2 and moves the row batches' values with AVX2 shuffles ([`crate::element::row_avx2`]); `WIDE` (set only
    /// where the CPU has AVX-512F) runs a wide row in AVX-512 ([`crate::element::row_avx512`]), where the others take
    /// its two halves.
    #[inline(always)]
    fn block_body<const ENERGY: bool, const BATCH: bool, const AVX2: bool, const WIDE: bool>(
        &self,
        b: &Block,
        mut target: BlockTarget<'_, '_>,
    ) -> (InternalEnergy, UpdateSums) {
        let mut energy = InternalEnergy::default();
        let mut sums = UpdateSums::default();
        let mut e = b.elements.start;
        let mut next = 0;
        if BATCH {
            let mut general = &b.plan.general[..];
            for &run in &b.plan.runs {
                let (u, f, base) = target.views();
                let nodes;
                (nodes, general) = general.split_at(run.general());
                self.run_forces::<ENERGY, AVX2, WIDE>(run, nodes, (u, f, base), &mut energy);
                e += run.elements();
                sums = sums.then(pass_checkpoints(b, e, &mut next, &mut target));
            }
        } else {
            while e < b.elements.end {
                let (u, f, base) = target.views();
                let shape = &self.shapes[self.shape_of[e] as usize];
                element_forces::<ENERGY>(shape, &self.connectivity[e], (u, f, base), &mut energy);
                e += 1;
                sums = sums.then(pass_checkpoints(b, e, &mut next, &mut target));
            }
        }
        (energy, sums.then(target.update_below(b.nodes.end)))
    }

    /// The forces of the elements of `run` (a general batch's or a single element's nodes in `nodes`) added to `f`
    /// (node n at `f[n − base]`, its displacement at `u[n − base]`), in AVX2 if `AVX2`, a wide row in AVX-512 if
    /// `WIDE` (see [`Self::block_body`]).
    #[inline(always)]
    fn run_forces<const ENERGY: bool, const AVX2: bool, const WIDE: bool>(
        &self,
        run: Run,
        nodes: &[[u32; 8]],
        target: (&[[f64; 3]], &mut [[f64; 3]], usize),
        energy: &mut InternalEnergy,
    ) {
        #[cfg(target_arch = "x86_64")]
        if AVX2 {
            // SAFETY: `AVX2` is set only by `block_body_avx2` and `block_body_avx512`, which run only where the CPU has AVX2.
            let o = unsafe { Avx2::new_unchecked() };
            return self.run_in::<_, ENERGY, WIDE>(o, run, nodes, target, energy);
        }
        self.run_in::<_, ENERGY, false>(Portable::<BATCH_LANES>, run, nodes, target, energy)
    }

    /// [`Self::run_forces`] with the batches in the lane operations `o`.
    #[inline(always)]
    fn run_in<O: BatchOps, const ENERGY: bool, const WIDE: bool>(
        &self,
        o: O,
        run: Run,
        nodes: &[[u32; 8]],
        (u, f, base): (&[[f64; 3]], &mut [[f64; 3]], usize),
        energy: &mut InternalEnergy,
    ) {
        match run {
            Run::Wide { shape, lines } => {
                let shape = self.box_shape(shape);
                let lines = lines.map(|n| n as usize);
                #[cfg(target_arch = "x86_64")]
                if WIDE {
                    // SAFETY: `WIDE` is set only by `block_body_avx512`, which runs only where the CPU has AVX-512F.
                    let wide = unsafe { Avx512::new_unchecked() };
                    wide_row_forces::<ENERGY>(wide, &shape, lines, (u, f, base), energy);
                    return;
                }
                for half in [0, BATCH_LANES] {
                    row_batch_forces::<O, ENERGY>(o, &shape, lines.map(|n| n + half), (u, &mut *f, base), energy);
                }
            }
            Run::Row { shape, lines } => {
                let lines = lines.map(|n| n as usize);
                row_batch_forces::<O, ENERGY>(o, &self.box_shape(shape), lines, (u, f, base), energy);
            }
            Run::Any { shape } => {
                let nodes = nodes.try_into().expect("a batch of elements");
                any_batch_forces::<O, ENERGY>(o, &self.box_shape(shape), nodes, (u, f, base), energy);
            }
            Run::Part { shape, .. } => {
                part_batch_forces::<O, ENERGY>(o, &self.box_shape(shape), nodes, (u, f, base), energy);
            }
            Run::Single { shape } => {
                let shape = &self.shapes[shape as usize];
                element_forces::<ENERGY>(shape, &nodes[0], (u, f, base), energy);
            }
        }
    }

    /// The box shape `shape` of a batch plan's run (the plan holds box shapes only).
    #[inline(always)]
    fn box_shape(&self, shape: u32) -> BoxShape<'_> {
        self.shapes[shape as usize].box_shape().expect("a batch plan's runs are of box shapes")
    }

    /// The exact stable step of the assembled, undamped model, 2/ω_max [s] ([`crate::integrator::stable_step`]).
    pub fn stable_step(&self) -> f64 {
        crate::integrator::stable_step(self)
    }
}

/// The forces of one element of shape `shape` with nodes `nodes` added to `f` (node n at `f[n − base]`, its
/// displacement at `u[n − base]`).
#[inline(always)]
fn element_forces<const ENERGY: bool>(
    shape: &Hex8,
    nodes: &[u32; 8],
    (u, f, base): (&[[f64; 3]], &mut [[f64; 3]], usize),
    energy: &mut InternalEnergy,
) {
    let ue = nodes.map(|n| u[n as usize - base]);
    let r = if ENERGY {
        let (r, w) = shape.forces_and_energy(&ue);
        energy.strain += w.strain;
        energy.hourglass += w.hourglass;
        r
    } else {
        shape.forces(&ue)
    };
    for (i, &n) in nodes.iter().enumerate() {
        let t = &mut f[n as usize - base];
        t[0] += r[i][0];
        t[1] += r[i][1];
        t[2] += r[i][2];
    }
}

/// Once the elements before `e` are done: the fused update of `target` run at block `b`'s checkpoints from `next`
/// on that `e` has passed ([`Block::complete`]), `next` moved past them; the update's sums.
#[inline(always)]
fn pass_checkpoints(b: &Block, e: usize, next: &mut usize, target: &mut BlockTarget<'_, '_>) -> UpdateSums {
    let mut sums = UpdateSums::default();
    while *next < b.complete.len() && e >= b.complete[*next].0 {
        sums = sums.then(target.update_below(b.complete[*next].1));
        *next += 1;
    }
    sums
}

/// The forces of a row batch of [`BATCH_LANES`] box elements of one shape (edge lines `lines`,
/// [`crate::element::box_batch::row_lines`]) in the lane operations `o`, moved line by line, added to `f` (node n
/// at `f[n − base]`, its displacement at `u[n − base]`); with `ENERGY` the batch's energies added to `energy` (the
/// lanes summed pairwise first, so the account adds one number per batch and quantity).
#[inline(always)]
fn row_batch_forces<O: BatchOps, const ENERGY: bool>(
    o: O,
    shape: &BoxShape<'_>,
    lines: Lines,
    (u, f, base): (&[[f64; 3]], &mut [[f64; 3]], usize),
    energy: &mut InternalEnergy,
) {
    let (r, [strain, hourglass]) = box_forces::<O, ENERGY>(o, shape, o.gather_row(u, base, lines));
    if ENERGY {
        add_batch_energies(energy, &o.store_lanes(strain), &o.store_lanes(hourglass));
    }
    o.scatter_row(f, base, lines, &r);
}

/// [`row_batch_forces`] of any [`BATCH_LANES`] box elements of one shape (`nodes`), moved node by node.
#[inline(always)]
fn any_batch_forces<O: BatchOps, const ENERGY: bool>(
    o: O,
    shape: &BoxShape<'_>,
    nodes: &[[u32; 8]; BATCH_LANES],
    (u, f, base): (&[[f64; 3]], &mut [[f64; 3]], usize),
    energy: &mut InternalEnergy,
) {
    let (r, [strain, hourglass]) = box_forces::<O, ENERGY>(o, shape, gather_any_in(o, u, base, nodes));
    if ENERGY {
        add_batch_energies(energy, &o.store_lanes(strain), &o.store_lanes(hourglass));
    }
    scatter_any_in(o, f, base, nodes, &r);
}

/// [`any_batch_forces`] of one to three box elements of one shape (`nodes`): the batch's other lanes repeat the last
/// element and are dropped; the forces are added lane by lane in element order and the energies one lane after the
/// other, so each element adds bitwise what it adds as a single element ([`crate::element::batch_plan`]).
#[inline(always)]
fn part_batch_forces<O: BatchOps, const ENERGY: bool>(
    o: O,
    shape: &BoxShape<'_>,
    nodes: &[[u32; 8]],
    (u, f, base): (&[[f64; 3]], &mut [[f64; 3]], usize),
    energy: &mut InternalEnergy,
) {
    let count = nodes.len();
    let last = *nodes.last().expect("a part batch has an element");
    let mut batch = [last; BATCH_LANES];
    batch[..count].copy_from_slice(nodes);
    let (r, [strain, hourglass]) = box_forces::<O, ENERGY>(o, shape, gather_any_in(o, u, base, &batch));
    if ENERGY {
        let (s, h) = (o.store_lanes(strain), o.store_lanes(hourglass));
        for l in 0..count {
            energy.strain += s[l];
            energy.hourglass += h[l];
        }
    }
    scatter_any_in(o, f, base, nodes, &r);
}

/// A four-element batch's strain and hourglass energies (one per lane) added to `energy`, the lanes summed pairwise
/// first, so the account adds one number per batch and quantity.
#[inline(always)]
fn add_batch_energies(energy: &mut InternalEnergy, s: &[f64; BATCH_LANES], h: &[f64; BATCH_LANES]) {
    energy.strain += (s[0] + s[1]) + (s[2] + s[3]);
    energy.hourglass += (h[0] + h[1]) + (h[2] + h[3]);
}

/// The forces of a wide row batch ([`WIDE_LANES`] consecutive box elements of one shape along x, their edge lines
/// `lines`) in AVX-512, added to `f` (node n at `f[n − base]`, its displacement at `u[n − base]`); with `ENERGY` the
/// batch's energies added to `energy` half by half, as two four-element batches add them.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn wide_row_forces<const ENERGY: bool>(
    o: Avx512,
    shape: &BoxShape<'_>,
    lines: Lines,
    (u, f, base): (&[[f64; 3]], &mut [[f64; 3]], usize),
    energy: &mut InternalEnergy,
) {
    let w = o.gather_row(u, base, lines);
    let (r, [strain, hourglass]) = box_forces::<Avx512, ENERGY>(o, shape, w);
    if ENERGY {
        let (s, h) = (o.store_lanes(strain), o.store_lanes(hourglass));
        for half in [0, BATCH_LANES] {
            add_batch_energies(
                energy,
                s[half..half + BATCH_LANES].try_into().expect("four lanes"),
                h[half..half + BATCH_LANES].try_into().expect("four lanes"),
            );
        }
    }
    o.scatter_row(f, base, lines, &r);
}

impl Structure for Solid {
    fn dofs(&self) -> usize {
        3 * self.nodes()
    }

    fn masses(&self) -> Vec<f64> {
        self.mass.iter().flat_map(|m| [*m; 3]).collect()
    }

    /// In parallel on the current pool where the solid steps in parallel.
    fn inverse_masses(&self, out: &mut Vec<f64>) {
        use rayon::prelude::*;
        out.clear();
        if self.parallel {
            out.resize(3 * self.mass.len(), 0.0);
            out.par_chunks_mut(3).zip(self.mass.par_iter()).for_each(|(w, m)| w.fill(1.0 / m));
        } else {
            out.extend(self.mass.iter().flat_map(|m| [1.0 / m; 3]));
        }
    }

    fn fixed_dofs(&self) -> Vec<usize> {
        self.fixed.iter().map(|(n, c)| 3 * n + c).collect()
    }

    fn internal_forces(&self, u: &[f64], f: &mut [f64]) -> StoredEnergy {
        let (u3, _) = u.as_chunks::<3>();
        let (f3, _) = f.as_chunks_mut::<3>();
        let e = Solid::internal_forces(self, u3, f3);
        StoredEnergy { strain: e.strain, hourglass: e.hourglass, contact: 0.0 }
    }

    fn parallel(&self) -> bool {
        self.parallel
    }

    fn forces(&self, u: &[f64], f: &mut [f64]) {
        let (u3, _) = u.as_chunks::<3>();
        let (f3, _) = f.as_chunks_mut::<3>();
        Solid::forces(self, u3, f3);
    }

    fn forces_and_update(
        &self,
        s: UpdateSlices<'_>,
        _history: &mut [f64],
        update: &NodeUpdate,
        account: bool,
    ) -> StepForces {
        let (elastic, sums) = if account {
            let (e, sums) = self.add_forces_and_update::<true>(s, update);
            (Some(StoredEnergy { strain: e.strain, hourglass: e.hourglass, contact: 0.0 }), sums)
        } else {
            (None, self.add_forces_and_update::<false>(s, update).1)
        };
        StepForces { elastic, friction: HistoryEnergy::default(), damping_power: 0.0, sums }
    }
}

fn max_face_area(x: &[[f64; 3]; 8]) -> f64 {
    const FACES: [[usize; 4]; 6] = [[0, 1, 2, 3], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]];
    FACES
        .iter()
        .map(|f| {
            let d1 = sub(x[f[2]], x[f[0]]);
            let d2 = sub(x[f[3]], x[f[1]]);
            let c = [d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2], d1[0] * d2[1] - d1[1] * d2[0]];
            0.5 * (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt()
        })
        .fold(0.0, f64::max)
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

impl Solid {
    /// Stress (σxx, σyy, σzz, σxy, σyz, σzx) [Pa] of element `e` at natural point `p` ∈ [−1, 1]³ from the trilinear
    /// displacement field of its nodes: at the centre the uniform stress, at a face the stress including the linear
    /// (bending) variation that the one-point stress lacks — e.g. the surface stress of a one-element-thick plate.
    pub fn stress_at(&self, e: usize, p: [f64; 3], u: &[[f64; 3]]) -> [f64; 6] {
        use crate::element::reference::{adjugate, determinant, jacobian, shape_derivatives};
        let nodes = self.connectivity[e];
        let x = nodes.map(|n| self.coordinates[n as usize]);
        let j = jacobian(&x, &p);
        let (det, adj) = (determinant(&j), adjugate(&j));
        let dn = shape_derivatives(&p);
        let mut grad = [[0.0; 3]; 3];
        for (i, &n) in nodes.iter().enumerate() {
            let g: [f64; 3] = std::array::from_fn(|m| (0..3).map(|k| adj[m][k] * dn[i][k]).sum::<f64>() / det);
            for a in 0..3 {
                for b in 0..3 {
                    grad[a][b] += u[n as usize][a] * g[b];
                }
            }
        }
        self.shapes[self.shape_of[e] as usize].stress_of_gradient(&grad)
    }
}
