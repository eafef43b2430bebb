//! Explicit-solver speed (issue 4): ns per hex8 element-cycle including the node update, on a plain block and on the
//! paper-class slab track with one and two threads, and the machine's memory bandwidth with one and two threads
//! (what bounds the two-thread speed-up of a step that streams its vectors).
//!
//! Each benchmark writes `units.txt` (element-cycles per iteration), `memory.txt` (bytes per element of the
//! model's and state's vectors) and `step.txt` (simulated seconds per iteration at 0.9 × the stable step) beside
//! criterion's results, for `cargo xtask bench-report`.

use criterion::{Criterion, criterion_group, criterion_main};
use std::path::PathBuf;
use track_solver::element::hex8::Stabilisation;
use track_solver::integrator::{Checks, ExplicitState, Setup, Structure, Workspace, stable_step};
use track_solver::material::Elastic;
use track_solver::mesh::Mesh;
use track_solver::solid::{Kernel, Solid};
use track_solver::track::{SlabTrack, TrackParameters};

const STEPS: u64 = 10;

fn sidecar(id: &str, units: f64, bytes_per_element: f64, dt: f64) {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/criterion").join(id);
    let _ = std::fs::create_dir_all(&dir);
    let _ = std::fs::write(dir.join("units.txt"), format!("{units}\n"));
    let _ = std::fs::write(dir.join("memory.txt"), format!("{bytes_per_element}\n"));
    let _ = std::fs::write(dir.join("step.txt"), format!("{}\n", dt * STEPS as f64));
}

/// Bytes per degree of freedom besides the solid's nodes: the state's displacement, velocity and acceleration, the
/// integrator's internal-force, external-force and inverse-mass vectors, and the structure's own mass vector.
const STATE_BYTES_PER_DOF: f64 = 7.0 * 8.0;

/// The checks of every benchmarked run: every 1000 steps (once in 100 iterations of [`STEPS`] steps).
const CHECKS: Checks = Checks { check_interval: 1000, blow_up_factor: 1e12 };

/// A state at rest for `structure` at 0.9 × its stable step, and that step.
fn rest_state<S: Structure>(structure: &S) -> (ExplicitState, f64) {
    let n = structure.dofs();
    let dt = 0.9 * stable_step(structure);
    (ExplicitState::new(vec![0.0; n], vec![0.0; n], 0.0, dt).unwrap(), dt)
}

/// The degrees of freedom a benchmark's external loads may act on, the one it loads (1 N down), and the steady
/// load its set-up carries (empty: none).
struct Loads {
    loaded: std::ops::Range<usize>,
    dof: usize,
    steady: Vec<f64>,
}

impl Loads {
    /// Every degree of freedom of `structure` may be loaded; degree of freedom 2 (node 0, vertical) is.
    fn anywhere<S: Structure>(structure: &S) -> Self {
        Self { loaded: 0..structure.dofs(), dof: 2, steady: Vec::new() }
    }

    /// The track's rails may be loaded, as the track model's runs load them (`TrackModel::advance`); the first
    /// rail's first node is; gravity is the set-up's steady load, as in the track model.
    fn rails(track: &SlabTrack) -> Self {
        Self { loaded: track.rail_dofs(), dof: track.rail_offset(0) + 2, steady: track.gravity_loads() }
    }

    /// The step's set-up of `structure` with these loaded degrees of freedom and steady load.
    fn setup<S: Structure>(&self, structure: &S) -> Setup {
        let setup = Setup::of(structure).unwrap().with_loaded_dofs(self.loaded.clone()).unwrap();
        if self.steady.is_empty() { setup } else { setup.with_steady_load(self.steady.clone()).unwrap() }
    }
}

/// [`STEPS`] steps of `structure` in one call with the set-up `setup`, 1 N down on degree of freedom `dof`.
fn steps<S: Structure + Sync>(
    structure: &S,
    setup: &Setup,
    state: &mut ExplicitState,
    work: &mut Workspace,
    dof: usize,
) {
    let (start, dt) = (state.time(), state.dt);
    let interval = (start, start + STEPS as f64 * dt, dt);
    state
        .advance_interval(structure, setup, &[], work, interval, STEPS, CHECKS, |_, f| {
            f[dof] = -1.0; // f arrives zeroed
        })
        .unwrap()
}

fn run<S: Structure + Sync>(
    c: &mut Criterion,
    id: &str,
    structure: &S,
    (elements, model_bytes): (usize, f64),
    threads: usize,
    loads: &Loads,
) {
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
    let n = structure.dofs();
    let (mut state, dt) = rest_state(structure);
    let setup = loads.setup(structure);
    let mut work = Workspace::default();
    let bytes = (model_bytes + STATE_BYTES_PER_DOF * n as f64) / elements as f64;
    sidecar(id, (elements as u64 * STEPS) as f64, bytes, dt);
    let (group, name) = id.split_once('/').unwrap_or(("track", id));
    let mut g = c.benchmark_group(group);
    g.sample_size(10).measurement_time(std::time::Duration::from_secs(10));
    g.bench_function(name, |b| b.iter(|| pool.install(|| steps(structure, &setup, &mut state, &mut work, loads.dof))));
    g.finish();
}

fn solid_bytes(s: &Solid) -> f64 {
    (s.element_data_bytes() + s.nodes() * (24 + 8)) as f64
}

fn block(c: &mut Criterion) {
    let concrete = Elastic::new(3.65e10, 0.2, 2500.0).unwrap();
    let mesh = Mesh::block([0.0; 3], [10.0, 5.0, 2.0], [100, 50, 20]).unwrap();
    let mut solid = Solid::new(&mesh, &concrete, Stabilisation::AssumedStrain).unwrap();
    let bytes = solid_bytes(&solid);
    let elements = solid.connectivity().len();
    run(c, "track/hex8_element_cycle_block_1e5", &solid, (elements, bytes), 1, &Loads::anywhere(&solid));
    // The element loop alone (no node update), under a displacement field that strains every element.
    let u: Vec<[f64; 3]> =
        (0..solid.nodes()).map(|i| std::array::from_fn(|k| 1e-7 * ((i * 7919 + k * 131) % 1000) as f64)).collect();
    let mut f = vec![[0.0; 3]; solid.nodes()];
    sidecar("track/hex8_forces_block_1e5", (elements as u64 * STEPS) as f64, bytes / elements as f64, 0.0);
    c.benchmark_group("track")
        .sample_size(10)
        .bench_function("hex8_forces_block_1e5", |b| b.iter(|| (0..STEPS).for_each(|_| solid.forces(&u, &mut f))));
    solid.kernel = Kernel::Avx2;
    run(c, "track/hex8_element_cycle_block_1e5_avx2", &solid, (elements, bytes), 1, &Loads::anywhere(&solid));
    solid.kernel = Kernel::Scalar;
    run(c, "track/hex8_element_cycle_block_1e5_scalar", &solid, (elements, bytes), 1, &Loads::anywhere(&solid));
}

fn track(c: &mut Criterion) {
    let mut track = SlabTrack::new(&TrackParameters::paper_class()).unwrap();
    let elements = track.solid.connectivity().len();
    println!("paper-class track: {elements} hex8, {} dofs, {} shapes", track.dofs(), track.solid.shapes().len());
    // Besides the solid and the contacts: the set-up's steady load (gravity, per degree of freedom) and its node
    // table (inverse mass and gravity per concrete node).
    let bytes = solid_bytes(&track.solid)
        + (track.isolation.len() + track.support.len()) as f64 * (24.0 + 32.0)
        + 8.0 * track.dofs() as f64
        + 16.0 * track.solid.nodes() as f64;
    let loads = Loads::rails(&track);
    for threads in [1, 2] {
        track.solid.parallel = threads > 1;
        run(c, &format!("track/paper_class_step_{threads}_threads"), &track, (elements, bytes), threads, &loads);
    }
    interleaved_pairs(&mut track);
}

/// Pairs of interleaved runs on the paper-class track.
const PAIRS: usize = 24;

/// The two-thread speed-up measured in interleaved pairs: [`STEPS`] steps on 1 thread and [`STEPS`] on 2, back to
/// back, [`PAIRS`] times, alternating which goes first. Criterion measures the two thread counts a minute apart, and
/// on a machine shared with other tenants the speed of the machine can change more than that in between; each
/// pair's ratio is taken under the same conditions. Writes `pairs.txt` (seconds on 1 and on 2 threads per line)
/// under `target/criterion/track/paper_class_step_pairs` for `cargo xtask bench-report`.
fn interleaved_pairs(track: &mut SlabTrack) {
    let pools = [1, 2].map(|t| rayon::ThreadPoolBuilder::new().num_threads(t).build().unwrap());
    let mut states = [0, 1].map(|_| rest_state(&*track).0);
    let loads = Loads::rails(track);
    let setup = loads.setup(&*track);
    let mut works = [0, 1].map(|_| Workspace::default());
    let mut time = |track: &mut SlabTrack, k: usize| {
        track.solid.parallel = k == 1;
        let start = std::time::Instant::now();
        pools[k].install(|| steps(&*track, &setup, &mut states[k], &mut works[k], loads.dof));
        start.elapsed().as_secs_f64()
    };
    time(track, 0);
    time(track, 1);
    let mut lines = String::new();
    for p in 0..PAIRS {
        let order = if p % 2 == 0 { [0, 1] } else { [1, 0] };
        let mut t = [0.0; 2];
        for k in order {
            t[k] = time(track, k);
        }
        lines.push_str(&format!("{} {}\n", t[0], t[1]));
    }
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/criterion/track/paper_class_step_pairs");
    let _ = std::fs::create_dir_all(&dir);
    let _ = std::fs::write(dir.join("pairs.txt"), lines);
    println!("track/paper_class_step_pairs: {PAIRS} interleaved pairs written");
}

/// What the machine's second core gives: the memory bandwidth with one and two threads — b ← b + 1.5·a over two
/// 64 MB vectors (24 B moved per entry: a read, b read and written), far beyond the caches, as the explicit step's
/// vectors are — and the throughput of pure arithmetic with one and two threads. A step cannot speed up on two
/// cores by more than these do. Writes `bytes.txt` (bytes moved per iteration) for `cargo xtask bench-report`.
fn stream(c: &mut Criterion) {
    use rayon::prelude::*;
    const ENTRIES: usize = 8_000_000;
    let a = vec![1.0f64; ENTRIES];
    let mut b = vec![2.0f64; ENTRIES];
    let mut g = c.benchmark_group("machine");
    g.sample_size(10).measurement_time(std::time::Duration::from_secs(5));
    for threads in [1, 2] {
        let id = format!("stream_{threads}_threads");
        let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/criterion/machine").join(&id);
        let _ = std::fs::create_dir_all(&dir);
        let _ = std::fs::write(dir.join("bytes.txt"), format!("{}\n", 24 * ENTRIES));
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        g.bench_function(&id, |bench| {
            bench.iter(|| {
                pool.install(|| {
                    b.par_chunks_mut(1 << 16).zip(a.par_chunks(1 << 16)).for_each(|(b, a)| {
                        for (x, y) in b.iter_mut().zip(a) {
                            *x += 1.5 * *y;
                        }
                    })
                })
            })
        });
    }
    // The same for arithmetic alone: each thread runs its own copy of a register-resident recurrence (eight
    // independent multiply–add chains), so two threads do twice the work; their time against one thread's tells what
    // the second core gives to work that needs no memory at all.
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        g.bench_function(format!("compute_{threads}_threads"), |bench| {
            bench.iter(|| {
                pool.install(|| {
                    (0..threads)
                        .into_par_iter()
                        .map(|k| {
                            let mut x = [1.0 + k as f64; 8];
                            for _ in 0..COMPUTE_ROUNDS {
                                for v in x.iter_mut() {
                                    *v = *v * 0.999_999 + 1e-9;
                                }
                            }
                            std::hint::black_box(x).iter().sum::<f64>()
                        })
                        .sum::<f64>()
                })
            })
        });
    }
    // What waking an idle worker costs: a two-way join of two 500 µs pieces of arithmetic, right after the other
    // worker has idled 1 ms (long enough for a rayon worker to go to sleep). Back to back, the join takes ≈ 500 µs;
    // the excess is the wake-up, which every short parallel region of a step pays after a serial stretch.
    let pool = rayon::ThreadPoolBuilder::new().num_threads(2).build().unwrap();
    g.bench_function("join_after_idle", |bench| {
        bench.iter_custom(|iterations| {
            pool.install(|| {
                let mut total = std::time::Duration::ZERO;
                for _ in 0..iterations {
                    busy_for(std::time::Duration::from_millis(1));
                    let t = std::time::Instant::now();
                    rayon::join(|| busy_for(HALF_JOIN), || busy_for(HALF_JOIN));
                    total += t.elapsed();
                }
                total
            })
        })
    });
    g.finish();
}

/// Each half of the join benchmark.
const HALF_JOIN: std::time::Duration = std::time::Duration::from_micros(500);

/// Arithmetic on this thread for `d`.
fn busy_for(d: std::time::Duration) -> f64 {
    let start = std::time::Instant::now();
    let mut x = 1.0f64;
    while start.elapsed() < d {
        for _ in 0..100 {
            x = std::hint::black_box(x * 0.999_9 + 1e-9);
        }
    }
    x
}

/// Rounds of the compute benchmark's recurrence per thread (≈ 0.1 s on one core).
const COMPUTE_ROUNDS: u64 = 50_000_000;

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10).measurement_time(std::time::Duration::from_secs(10));
    targets = stream, block, track
}
criterion_main!(benches);
