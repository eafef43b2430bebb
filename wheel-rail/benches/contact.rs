//! Criterion benchmark of one wheel's full contact evaluation (geometry lookup, Hertz normal force and ellipse, Kalker
//! coefficients and creep forces, saturation), with the linearised geometry and with S1002/UIC60 contact tables;
//! target ≤ 1 µs (issue 3).

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use wheel_rail::contact::ContactModel;
use wheel_rail::contact_table::{ProfilePair, contact_table};
use wheel_rail::creepage::{Side, WheelsetMotion};
use wheel_rail::geometry::{LinearGeometry, TabulatedGeometry};
use wheel_rail::hertz::{Elastic, HertzLaw, Tread};
use wheel_rail::saturation::Friction;

fn bench(c: &mut Criterion) {
    let model = ContactModel::new(
        LinearGeometry::crh3(0.15, 0.025, 0.008, 1.5e7).unwrap(),
        HertzLaw::new(Tread::Worn, 0.46).unwrap(),
        Elastic::STEEL,
        Friction::new(0.3).unwrap(),
    )
    .unwrap();
    let delta = model.hertz.compression_at(78_480.0);
    let motion = WheelsetMotion {
        speed: 83.33,
        spin: 83.33 / 0.46,
        lateral_rate: 0.01,
        yaw: 2e-4,
        yaw_rate: 1e-3,
        ..Default::default()
    };
    let mut group = c.benchmark_group("wheel_rail");
    group.bench_function("one_wheel_contact", |b| {
        b.iter(|| {
            model
                .evaluate(
                    Side::Left,
                    black_box(0.002),
                    black_box(delta),
                    black_box(0.0),
                    black_box(&motion),
                    (0.0, 0.0),
                )
                .map(|r| r.force[2])
        })
    });
    let pair =
        ProfilePair::manchester_benchmark(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("data/profiles"))
            .unwrap();
    let tabulated = ContactModel::new(
        TabulatedGeometry::new(contact_table(&pair, 0.010, 0.0001).unwrap()).unwrap(),
        model.hertz,
        model.material(),
        model.friction,
    )
    .unwrap();
    group.bench_function("one_wheel_contact_s1002_uic60", |b| {
        b.iter(|| {
            tabulated
                .evaluate(
                    Side::Left,
                    black_box(0.002),
                    black_box(delta),
                    black_box(0.0),
                    black_box(&motion),
                    (0.0, 0.0),
                )
                .map(|r| r.force[2])
        })
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
