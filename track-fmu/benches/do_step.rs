//! The track FMU's step cost on its default coarse track (124.74 m, the parameters' defaults, two threads): one
//! `fmi2DoStep` at 1e-4 s with the four CRH3 wheelsets rolling at 300 km/h, against the facade's own advance over the
//! same interval with the same contact evaluation ([`TrackModel::advance`] with [`IntervalContact`]): what the FMU
//! adds. Also measured in interleaved pairs (one FMU step, then one facade step, alternating which goes first), so both
//! see the machine in the same state; `pairs.txt` beside criterion's results holds the pairs for
//! `cargo xtask bench-report`. Once per run also: the preload cache's cold and warm initialisation on the paper-class
//! mesh and the serialised state's size per degree of freedom (`cache.txt`).

use criterion::{Criterion, criterion_group, criterion_main};
use fmi2_export::testing::{Driver, Value};
use slab_track::fmu::SlabTrackFmu;
use slab_track::params::TrackFmuParams;
use slab_track::variables::{default_inputs, value_reference};
use std::path::PathBuf;
use std::time::Instant;
use track_solver::track::TrackModel;
use track_solver::track::run::{RunControls, Workspace};
use track_solver::wheels::{IntervalContact, RailSurface, WheelRail, WheelsetKinematics};

const H: f64 = 1e-4;
const SPEED: f64 = 83.33;
const THREADS: usize = 2;
/// Steps of one lap: after 0.8 s (wheelset 1 at 91.7 m of 124.74 m) both sides go back to their start state, so that
/// however many iterations criterion asks for, the wheelsets stay on the track.
const LAP: u32 = 8000;

/// The facade's side: the same track, contact and pool as the FMU builds, and a step that moves the wheelsets.
struct Facade {
    model: TrackModel,
    coupling: WheelRail<wheel_rail::geometry::EitherGeometry>,
    pool: rayon::ThreadPool,
    state: track_solver::track::TrackState,
    start: (track_solver::track::TrackState, [WheelsetKinematics; 4]),
    steps: u32,
    work: Workspace,
    inputs: [WheelsetKinematics; 4],
}

impl Facade {
    fn new() -> Self {
        let p = TrackFmuParams::default();
        let pool = rayon::ThreadPoolBuilder::new().num_threads(THREADS).build().unwrap();
        let heave = p.heave().unwrap();
        let (model, state) = pool
            .install(|| TrackModel::build(&p.track(), p.variant(), Some(&heave), 0.0, RunControls::default()))
            .unwrap();
        let model = model.with_parallel(true);
        let coupling = WheelRail::new(p.contact().unwrap(), RailSurface::flat());
        let mut inputs = default_inputs();
        inputs.iter_mut().for_each(|k| k.z = -1e-4);
        let start = (state.clone(), inputs);
        Self { model, coupling, pool, state, start, steps: 0, work: Workspace::default(), inputs }
    }

    fn step(&mut self) {
        if self.steps == LAP {
            (self.state, self.inputs) = self.start.clone();
            self.steps = 0;
        }
        self.steps += 1;
        let t = self.state.time();
        let track = self.model.track();
        let mut contact = IntervalContact::new(&self.coupling, track, &self.inputs, t, H).unwrap();
        let (state, work, model) = (&mut self.state, &mut self.work, &self.model);
        self.pool.install(|| model.advance(state, work, H, |m, f| contact.add_loads(track, m, f))).unwrap();
        contact.finish().unwrap();
        self.inputs.iter_mut().for_each(|k| k.x += SPEED * H);
    }
}

/// The FMU's side: an initialised instance and a step that sets the wheelsets' positions as a master would.
struct Fmu {
    driver: Driver<SlabTrackFmu>,
    start: fmi2_export::testing::SavedState,
    x: Vec<(u32, f64)>,
    steps: u32,
}

impl Fmu {
    fn new() -> Self {
        let driver = Driver::<SlabTrackFmu>::instantiate("bench").unwrap();
        let vr = |n: &str| value_reference(n).unwrap();
        driver.set(vr("threads"), &Value::Integer(THREADS as i32)).unwrap();
        driver.initialise(0.0).unwrap();
        let x = (1..=4)
            .map(|k| {
                driver.set(vr(&format!("wheelset{k}.z")), &Value::Real(-1e-4)).unwrap();
                (vr(&format!("wheelset{k}.x")), default_inputs()[k - 1].x)
            })
            .collect();
        let start = driver.get_state().unwrap();
        Self { driver, start, x, steps: 0 }
    }

    fn step(&mut self) {
        if self.steps == LAP {
            self.driver.set_state(&self.start).unwrap();
            self.steps = 0;
        }
        let t = self.steps as f64 * H;
        for (vr, x) in &self.x {
            self.driver.set(*vr, &Value::Real(*x + SPEED * t)).unwrap();
        }
        self.driver.step(t, H).unwrap();
        self.steps += 1;
    }
}

/// Seconds of `fmi2ExitInitializationMode` for `params` with a preload cache in `dir`.
fn initialisation_seconds(variant: i32, mesh: i32, dir: &std::path::Path) -> f64 {
    let d = Driver::<SlabTrackFmu>::instantiate("cache bench").unwrap();
    let vr = |n: &str| value_reference(n).unwrap();
    d.set(vr("variant"), &Value::Integer(variant)).unwrap();
    d.set(vr("mesh"), &Value::Integer(mesh)).unwrap();
    d.set(vr("threads"), &Value::Integer(THREADS as i32)).unwrap();
    d.set_string(vr("preload.cache"), dir.to_str().unwrap()).unwrap();
    let start = Instant::now();
    d.initialise(0.0).unwrap();
    start.elapsed().as_secs_f64()
}

/// The preload cache on the paper-class mesh (Model-C, the default 5 m / 10 mm heave): a cold start that preloads and
/// writes the cache, then a start that reads it; and the serialised FMU state's size per degree of freedom on both
/// meshes. Written to `cache.txt` beside criterion's results.
fn cache_and_state_size() {
    let dir = std::env::temp_dir().join(format!("slabtrack-bench-cache-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let cold = initialisation_seconds(3, 1, &dir);
    let warm = initialisation_seconds(3, 1, &dir);
    let _ = std::fs::remove_dir_all(&dir);
    let mut sizes = Vec::new();
    for mesh in [0, 1] {
        let d = Driver::<SlabTrackFmu>::instantiate("size").unwrap();
        d.set(value_reference("mesh").unwrap(), &Value::Integer(mesh)).unwrap();
        d.initialise(0.0).unwrap();
        let bytes = d.serialize_state(&d.get_state().unwrap()).unwrap().len();
        let p = TrackFmuParams { mesh, ..Default::default() };
        let dofs = track_solver::track::SlabTrack::new(&p.track()).unwrap().masses_len();
        sizes.push(format!("{mesh} {bytes} {dofs}"));
    }
    let out = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/criterion/track_fmu/cache");
    let _ = std::fs::create_dir_all(&out);
    let _ = std::fs::write(out.join("cache.txt"), format!("{cold} {warm}\n{}\n", sizes.join("\n")));
}

fn bench(c: &mut Criterion) {
    cache_and_state_size();
    let mut fmu = Fmu::new();
    let mut facade = Facade::new();
    let mut g = c.benchmark_group("track_fmu");
    g.sample_size(20).measurement_time(std::time::Duration::from_secs(15));
    g.bench_function("fmi2DoStep_1e-4s_coarse", |b| b.iter(|| fmu.step()));
    g.bench_function("facade_advance_1e-4s_coarse", |b| b.iter(|| facade.step()));
    g.finish();
    // Interleaved pairs: (FMU seconds, facade seconds) per line.
    let mut lines = String::new();
    for pair in 0..200 {
        let time = |f: &mut dyn FnMut()| {
            let start = Instant::now();
            f();
            start.elapsed().as_secs_f64()
        };
        let (a, b) = if pair % 2 == 0 {
            let a = time(&mut || fmu.step());
            (a, time(&mut || facade.step()))
        } else {
            let b = time(&mut || facade.step());
            (time(&mut || fmu.step()), b)
        };
        lines.push_str(&format!("{a:e} {b:e}\n"));
    }
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/criterion/track_fmu/pairs");
    let _ = std::fs::create_dir_all(&dir);
    let _ = std::fs::write(dir.join("pairs.txt"), lines);
}

criterion_group!(benches, bench);
criterion_main!(benches);
