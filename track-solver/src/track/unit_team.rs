//! The concrete's parallel region shared out by the pool's threads, which never sleep in it.
//!
//! The region has two phases: every plate unit's contacts ([`SlabTrack::unit_contacts`]), then every block's element
//! loop with its fused node update — a block's nodes take contact forces, so no block may start before every unit's
//! contacts are in. The tasks of both phases are numbered, contacts first and then the blocks largest first (so the
//! last tasks are small), and each thread claims the next number from one counter until none is left. A thread that
//! claims a block before the contacts are all done, or that runs out of tasks while the other is still busy, waits
//! by spinning on a counter of finished tasks; neither wait is longer than one task.
//!
//! Why not rayon's own scheduling (a parallel iterator over units with one over their blocks inside): a rayon
//! thread that waits for a stolen task sleeps after a few tens of microseconds, and being woken costs ≈ 0.15–0.2 ms
//! on the benchmark machine (`machine/join_after_idle` in `docs/benchmarks.md`); at the ragged end of the region
//! that lands on the step's critical path once a step — several per cent of the paper-class track's ≈ 2.1 ms
//! two-thread step (`docs/paper-run/paper-5m-10mm.md`).
//!
//! The calling thread is one member; every other worker of the pool gets a member job (spawned in a scope): a
//! worker that is busy elsewhere or asleep joins late or not at all, and the calling thread then runs the tasks
//! left itself. Results are stored per unit and per block and added in unit and block order by the caller, so they
//! are bitwise those of the one-thread loop. A task that panics raises a flag that ends every wait, and the panic
//! reaches the caller through the scope. The tasks start no rayon work of their own: a thread waiting inside one
//! could otherwise pick up a member job of this team and spin on top of its own unfinished task.

use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use super::contact_step::ContactStep;
use super::model::SlabTrack;
use super::relaxation::Relaxation;
use super::step_plan::PlateUnit;
use crate::element::hex8::InternalEnergy;
use crate::integrator::{NodeUpdate, UpdateSlices, UpdateSums};

/// A unit's work: the unit, its slab nodes' and plate nodes' update slices, its contacts' friction histories.
pub(super) type UnitWork<'s, 'a> = (&'s PlateUnit, UpdateSlices<'a>, UpdateSlices<'a>, (&'a mut [f64], &'a mut [f64]));

/// A block's result: its stored energies and its update's sums.
pub(super) type BlockResult = (InternalEnergy, UpdateSums);

/// A block's update slices, with its index.
pub(super) type BlockWork<'a> = (usize, UpdateSlices<'a>);

/// What a unit's slot holds as the region goes on.
#[allow(clippy::large_enum_variant)] // one slot per unit and step; boxing the work would allocate each
enum Slot<'s, 'a> {
    /// Its work, before its contacts.
    Unit(UnitWork<'s, 'a>),
    /// Its blocks' slices after its contacts, each taken by the task that runs it.
    Blocks(Vec<Option<BlockWork<'a>>>),
}

/// The tasks of one region and what they have produced.
pub(super) struct UnitTeam<'t, 's, 'a> {
    track: &'t SlabTrack,
    relaxation: &'t Relaxation,
    slots: Vec<Mutex<Slot<'s, 'a>>>,
    /// Each unit's contact results.
    contacts: Vec<Mutex<ContactStep>>,
    /// Each block's results.
    blocks: Vec<Mutex<BlockResult>>,
    /// The block tasks in claiming order ([`block_order`]).
    order: &'t [(usize, usize)],
    /// The next task number to claim (contacts 0..units, then blocks).
    next: AtomicUsize,
    /// Units whose contacts are done.
    contacts_done: AtomicUsize,
    /// Tasks done.
    finished: AtomicUsize,
    /// Set when a task panicked.
    failed: AtomicBool,
}

/// A result's value (a task that panicked has already failed the region, so a poisoned lock is not read twice).
fn inner<T>(m: Mutex<T>) -> T {
    m.into_inner().unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// Raises the team's flag if dropped during a panic (the task did not finish).
struct PanicFlag<'f>(&'f AtomicBool);

impl Drop for PanicFlag<'_> {
    fn drop(&mut self) {
        if std::thread::panicking() {
            self.0.store(true, Ordering::Release);
        }
    }
}

impl<'t, 's, 'a> UnitTeam<'t, 's, 'a> {
    /// The team for the units' `work` (in unit order).
    pub(super) fn new(track: &'t SlabTrack, relaxation: &'t Relaxation, work: Vec<UnitWork<'s, 'a>>) -> Self {
        Self {
            track,
            relaxation,
            contacts: work.iter().map(|_| Mutex::new(ContactStep::default())).collect(),
            slots: work.into_iter().map(|w| Mutex::new(Slot::Unit(w))).collect(),
            blocks: (0..track.solid.blocks().len()).map(|_| Mutex::new(BlockResult::default())).collect(),
            order: &track.plan.block_order,
            next: AtomicUsize::new(0),
            contacts_done: AtomicUsize::new(0),
            finished: AtomicUsize::new(0),
            failed: AtomicBool::new(false),
        }
    }

    /// Runs every task on this thread and on those of the pool's other workers that join in; returns each unit's
    /// contact results and each block's results.
    pub(super) fn run<const ENERGY: bool>(self, update: &NodeUpdate) -> (Vec<ContactStep>, Vec<BlockResult>) {
        let team = &self;
        rayon::in_place_scope(|scope| {
            for _ in 1..rayon::current_num_threads() {
                scope.spawn(move |_| team.member::<ENERGY>(update));
            }
            team.member::<ENERGY>(update);
        });
        (self.contacts.into_iter().map(inner).collect(), self.blocks.into_iter().map(inner).collect())
    }

    fn tasks(&self) -> usize {
        self.slots.len() + self.order.len()
    }

    /// Spins until `counter` reaches `target` (or a task panicked).
    fn wait_for(&self, counter: &AtomicUsize, target: usize) {
        while counter.load(Ordering::Acquire) < target && !self.failed.load(Ordering::Acquire) {
            std::hint::spin_loop();
        }
    }

    /// One thread's share: claim tasks until none is left, then wait until every claimed task is done.
    fn member<const ENERGY: bool>(&self, update: &NodeUpdate) {
        let _flag = PanicFlag(&self.failed);
        let units = self.slots.len();
        loop {
            let task = self.next.fetch_add(1, Ordering::AcqRel);
            if task >= self.tasks() || self.failed.load(Ordering::Acquire) {
                break;
            }
            if task < units {
                self.unit_task(task);
                self.contacts_done.fetch_add(1, Ordering::AcqRel);
            } else {
                self.wait_for(&self.contacts_done, units);
                let (k, j) = self.order[task - units];
                self.block_task::<ENERGY>(k, j, update);
            }
            self.finished.fetch_add(1, Ordering::AcqRel);
        }
        self.wait_for(&self.finished, self.tasks());
    }

    /// Unit `k`'s contacts; leaves its blocks' slices in its slot.
    fn unit_task(&self, k: usize) {
        let taken = std::mem::replace(&mut *self.slots[k].lock().expect("unit slot"), Slot::Blocks(Vec::new()));
        let Slot::Unit(work) = taken else { unreachable!("unit {k}'s contacts claimed twice") };
        let (contacts, blocks) = self.track.unit_contacts(self.relaxation, work);
        *self.contacts[k].lock().expect("contact results") = contacts;
        *self.slots[k].lock().expect("unit slot") = Slot::Blocks(blocks.into_iter().map(Some).collect());
    }

    /// Unit `k`'s `j`-th block's element loop and update.
    fn block_task<const ENERGY: bool>(&self, k: usize, j: usize, update: &NodeUpdate) {
        let taken = match &mut *self.slots[k].lock().expect("unit slot") {
            Slot::Blocks(blocks) => blocks[j].take(),
            Slot::Unit(_) => None,
        };
        let (b, s) = taken.unwrap_or_else(|| unreachable!("unit {k}'s block {j} claimed before its contacts or twice"));
        *self.blocks[b].lock().expect("block results") =
            self.track.solid.add_block_forces_and_update::<ENERGY>(b, s, update);
    }
}
