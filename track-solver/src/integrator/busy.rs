//! The pool's other workers kept busy for the length of an [`super::ExplicitState::advance`] call.
//!
//! A parallel structure's step is a few parallel regions with short serial stretches between them (the rails and
//! fasteners of the slab track, the integrator's own bookkeeping) and a ragged end where one thread finishes its
//! last task before the other. An idle rayon worker looks for work for a few tens of microseconds and then sleeps;
//! waking it costs ≈ 0.15–0.2 ms on the benchmark machine (`machine/join_after_idle` in `docs/benchmarks.md`), and
//! until it is awake the next region runs on one thread. On the paper-class track (≈ 2.1 ms per step on two
//! threads, `docs/paper-run/paper-5m-10mm.md`) each worker slept about twice per step (its voluntary context
//! switches, counted over 400 steps).
//!
//! [`with_workers_busy`] therefore gives every other worker of the current pool a job that looks for rayon work
//! ([`rayon::yield_now`]) until the call is over, spinning when there is none, as an OpenMP runtime's threads spin
//! between parallel regions. The work itself is scheduled as before, so the results are unchanged (bitwise: every
//! sum's order is fixed by the structure, not by the thread that runs it).
//!
//! Why no deadlock: the keepers are spawned on this thread's deque before any of the call's own jobs, and thieves
//! take the oldest job first, so none of this thread's jobs can be stolen — and this thread cannot end up waiting
//! while a keeper is still in its deque — before every keeper has been taken by another worker. The keepers stop
//! when the work returns or unwinds (a drop guard sets the flag), and the scope then waits for them. Calls that
//! run concurrently on one pool (cases stepped side by side) could still trap each other — a keeper of one call
//! stacked on the thread that runs the other — so a keeper also gives up after [`IDLE_LIMIT`] without finding any
//! job, and its worker then sleeps as it would have without it.

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// How long a keeper looks for work without finding any before it gives up: longer than the serial stretches and
/// ragged ends of a step (≈ 0.1–0.2 ms on the paper-class track), shorter than anything a user would notice.
pub(super) const IDLE_LIMIT: Duration = Duration::from_millis(2);

/// `run()` on this thread, with every other worker of the current rayon pool looking for work (and spinning when
/// there is none) instead of sleeping until it returns. On a pool of one thread, `run()` alone.
pub(super) fn with_workers_busy<R>(run: impl FnOnce() -> R) -> R {
    let others = rayon::current_num_threads().saturating_sub(1);
    if others == 0 {
        return run();
    }
    /// Sets the flag when dropped, on return or unwinding alike.
    struct Done<'a>(&'a AtomicBool);
    impl Drop for Done<'_> {
        fn drop(&mut self) {
            self.0.store(true, Ordering::Release);
        }
    }
    let done = AtomicBool::new(false);
    rayon::in_place_scope(|scope| {
        for _ in 0..others {
            scope.spawn(|_| keep_busy(&done));
        }
        let _done = Done(&done);
        run()
    })
}

/// Runs other rayon jobs until `done` is set, spinning between them; gives up after [`IDLE_LIMIT`] without a job.
fn keep_busy(done: &AtomicBool) {
    let mut last_job = Instant::now();
    while !done.load(Ordering::Acquire) {
        if rayon::yield_now() == Some(rayon::Yield::Executed) {
            last_job = Instant::now();
        } else if last_job.elapsed() > IDLE_LIMIT {
            return;
        } else {
            std::hint::spin_loop();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::with_workers_busy;
    use rayon::prelude::*;

    /// The work's result comes back on pools of one to three threads, nested parallel work inside it runs, and a
    /// panic inside it reaches the caller instead of leaving the keepers spinning.
    #[test]
    fn returns_the_result_and_the_panic_on_any_pool() {
        for threads in [1, 2, 3] {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
            let sum = pool.install(|| with_workers_busy(|| (0..10_000u64).into_par_iter().map(|k| k * k).sum::<u64>()));
            assert_eq!(sum, (0..10_000u64).map(|k| k * k).sum::<u64>(), "{threads} threads");
            let caught = pool.install(|| std::panic::catch_unwind(|| with_workers_busy(|| panic!("inside"))));
            assert!(caught.is_err(), "{threads} threads: the panic is passed on");
        }
        // Outside any pool (the global one).
        assert_eq!(with_workers_busy(|| 7), 7);
    }

    /// Sixteen calls side by side on one two-thread pool, each with serial stretches between parallel regions,
    /// finish with their results. (A liveness check: in 20 runs with the idle limit set to an hour it did not hang
    /// either — the trap needs a rare interleaving — so the limit rests on the argument in the module doc.)
    #[test]
    fn concurrent_calls_on_one_pool_finish() {
        let (send, receive) = std::sync::mpsc::channel();
        std::thread::spawn(move || {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(2).build().unwrap();
            let sums: Vec<u64> = pool.install(|| {
                (0..16u64)
                    .into_par_iter()
                    .map(|case| {
                        with_workers_busy(|| {
                            let mut total = 0;
                            for round in 0..20 {
                                total += (0..20_000u64).into_par_iter().map(|k| k ^ (case + round)).sum::<u64>();
                                let start = std::time::Instant::now();
                                while start.elapsed() < std::time::Duration::from_micros(300) {
                                    std::hint::spin_loop();
                                }
                            }
                            total
                        })
                    })
                    .collect()
            });
            let _ = send.send(sums);
        });
        let sums =
            receive.recv_timeout(std::time::Duration::from_secs(60)).expect("the concurrent calls finish within 60 s");
        for (case, s) in sums.iter().enumerate() {
            let expected: u64 =
                (0..20u64).map(|round| (0..20_000u64).map(|k| k ^ (case as u64 + round)).sum::<u64>()).sum();
            assert_eq!(*s, expected, "case {case}");
        }
    }
}
