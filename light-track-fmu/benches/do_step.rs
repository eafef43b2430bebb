//! One `fmi2DoStep` of the light track FMU at 1e-4 s (Winkler and rigid rails), four wheelsets at 300 km/h pressed
//! 0.1 mm into the rails, the positions set as a master would (in-process C API calls).

use criterion::{Criterion, criterion_group, criterion_main};
use fmi2_export::testing::{Driver, Value};
use light_track::fmu::LightTrackFmu;
use light_track::variables::value_reference;

const H: f64 = 1e-4;
const SPEED: f64 = 83.33;

struct Fmu {
    driver: Driver<LightTrackFmu>,
    x: Vec<(u32, f64)>,
    n: u64,
}

impl Fmu {
    fn new(rails: i32) -> Self {
        let driver = Driver::<LightTrackFmu>::instantiate("bench").unwrap();
        let vr = |n: &str| value_reference(n).unwrap();
        driver.set(vr("rails"), &Value::Integer(rails)).unwrap();
        driver.initialise(0.0).unwrap();
        let x = (1..=4)
            .map(|k| {
                driver.set(vr(&format!("wheelset{k}.z")), &Value::Real(-1e-4)).unwrap();
                let x = vr(&format!("wheelset{k}.x"));
                match driver.get(x).unwrap() {
                    Value::Real(x0) => (x, x0),
                    other => panic!("x is {other}"),
                }
            })
            .collect();
        Self { driver, x, n: 0 }
    }

    fn step(&mut self) {
        // Run over the first 400 m again and again (the rails are 1000 m long).
        let along = (self.n % 48_000) as f64 * H;
        for (vr, x) in &self.x {
            self.driver.set(*vr, &Value::Real(*x + SPEED * along)).unwrap();
        }
        self.driver.step(self.n as f64 * H, H).unwrap();
        self.n += 1;
    }
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("light_track");
    for (name, rails) in [("fmi2DoStep_1e-4s_winkler", 1), ("fmi2DoStep_1e-4s_rigid", 0)] {
        let mut fmu = Fmu::new(rails);
        group.bench_function(name, |b| b.iter(|| fmu.step()));
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
