//! The CRH3 vehicle FMU over the light track FMU (Winkler rails, the default 5 m / 10 mm heave as rail geometry),
//! both loaded from `dist/` through the `fmi` crate as the master loads any FMU, coupled by plain Jacobi at a
//! 1e-4 s macro step over the vehicle slot (44 kinematics one way, 24 wrench components the other, names resolved
//! once). One iteration is 1 s of running after a 0.4 s settling done in the set-up. Build the FMUs first:
//! `cargo xtask dist`.

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use master::slave::{FmiSlave, Slave};
use std::path::PathBuf;

const H: f64 = 1e-4;
const KINEMATICS: [&str; 11] = ["x", "vx", "y", "z", "roll", "yaw", "vy", "vz", "vroll", "vyaw", "omega"];
const WRENCH: [&str; 6] = ["Fx", "Fy", "Fz", "Mx", "My", "Mz"];

struct Coupled {
    vehicle: FmiSlave,
    track: FmiSlave,
    kinematics: (Vec<u32>, Vec<u32>),
    wrench: (Vec<u32>, Vec<u32>),
    buffer: (Vec<f64>, Vec<f64>),
    n: u64,
}

fn dist(name: &str) -> PathBuf {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..").join("dist").join(name);
    assert!(p.exists(), "{} is missing: run `cargo xtask dist` first", p.display());
    // The test command packages its dev-profile build into dist/ too; timing those FMUs would mean nothing.
    let marker = p.parent().unwrap().join("BUILD_PROFILE");
    let profile = std::fs::read_to_string(&marker).unwrap_or_default();
    assert!(
        matches!(profile.trim(), "release" | "bench"),
        "{} holds FMUs built in profile {:?} ({}), not release: run `cargo xtask dist` first",
        p.parent().unwrap().display(),
        profile.trim(),
        marker.display()
    );
    p
}

impl Coupled {
    fn new() -> Self {
        let mut vehicle = FmiSlave::load(&dist("CRH3Vehicle.fmu"), "vehicle").unwrap();
        let mut track = FmiSlave::load(&dist("LightTrack.fmu"), "track").unwrap();
        let vr =
            |s: &FmiSlave, n: &str| s.description().variable(n).unwrap_or_else(|| panic!("no {n}")).value_reference;
        let names = |fields: &[&str]| -> Vec<String> {
            (1..=4).flat_map(|k| fields.iter().map(move |f| format!("wheelset{k}.{f}"))).collect()
        };
        let k = names(&KINEMATICS);
        let w = names(&WRENCH);
        let kinematics = (k.iter().map(|n| vr(&vehicle, n)).collect(), k.iter().map(|n| vr(&track, n)).collect());
        let wrench = (w.iter().map(|n| vr(&track, n)).collect(), w.iter().map(|n| vr(&vehicle, n)).collect());
        for s in [&mut vehicle, &mut track] {
            s.enter_initialization(0.0, None).unwrap();
            s.exit_initialization().unwrap();
        }
        let mut c = Self { vehicle, track, kinematics, wrench, buffer: (vec![0.0; 44], vec![0.0; 24]), n: 0 };
        for _ in 0..4000 {
            c.step();
        }
        c
    }

    /// One Jacobi macro step: both FMUs' outputs at t to the other's inputs, then both step.
    fn step(&mut self) {
        let t = self.n as f64 * H;
        self.vehicle.get_reals(&self.kinematics.0, &mut self.buffer.0).unwrap();
        self.track.get_reals(&self.wrench.0, &mut self.buffer.1).unwrap();
        self.track.set_reals(&self.kinematics.1, &self.buffer.0).unwrap();
        self.vehicle.set_reals(&self.wrench.1, &self.buffer.1).unwrap();
        self.vehicle.do_step(t, H).unwrap();
        self.track.do_step(t, H).unwrap();
        self.n += 1;
    }
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("coupled");
    group.sample_size(10);
    group.bench_function("vehicle_light_track_1s_running", |b| {
        b.iter_batched(
            Coupled::new,
            |mut c| {
                for _ in 0..10_000 {
                    c.step();
                }
                let fz = {
                    let mut f = [0.0];
                    c.track.get_reals(&c.wrench.0[2..3], &mut f).unwrap();
                    f[0]
                };
                assert!(fz > 1e5 && fz < 3e5, "wheelset 1 carries its load: {fz} N");
                c
            },
            BatchSize::PerIteration,
        )
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
