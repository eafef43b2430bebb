//! Criterion benchmark of `fmi2DoStep` at a 1e-4 s communication step, called through the FMU's C API in-process.
//! Results go to docs/benchmarks.md through `cargo xtask bench-report`.

use crh3_vehicle::fmu::{VehicleFmu, variables};
use criterion::{Criterion, criterion_group, criterion_main};
use fmi2_export::{testing, types::*};
use std::ffi::CString;
use std::hint::black_box;

/// A vehicle instance in step mode under its static wheel loads.
fn instance(book: &testing::LogBook) -> fmi2Component {
    let name = CString::new("bench").unwrap();
    let guid = CString::new(fmi2_export::api::guid::<VehicleFmu>()).unwrap();
    let callbacks = testing::callbacks(book);
    // SAFETY: valid strings and callbacks that outlive the instance (the book lives for the whole benchmark).
    unsafe {
        let c = crh3_vehicle::fmi2Instantiate(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            std::ptr::null(),
            &callbacks,
            FMI2_FALSE,
            FMI2_FALSE,
        );
        assert!(!c.is_null());
        assert_eq!(crh3_vehicle::fmi2SetupExperiment(c, FMI2_FALSE, 0.0, 0.0, FMI2_FALSE, 0.0), FMI2_OK);
        assert_eq!(crh3_vehicle::fmi2EnterInitializationMode(c), FMI2_OK);
        assert_eq!(crh3_vehicle::fmi2ExitInitializationMode(c), FMI2_OK);
        for k in 1..=4 {
            let vr = variables::value_reference(&format!("wheelset{k}.Fz")).unwrap();
            assert_eq!(crh3_vehicle::fmi2SetReal(c, &vr, 1, &156_960.0), FMI2_OK);
        }
        c
    }
}

fn bench(c: &mut Criterion) {
    let book = testing::LogBook::default();
    let h = 1e-4;
    let mut group = c.benchmark_group("vehicle");
    {
        let inst = instance(&book);
        let mut t = 0.0;
        group.bench_function("fmi2DoStep_1e-4s", |b| {
            b.iter(|| {
                // SAFETY: live instance in step mode.
                let s = unsafe { crh3_vehicle::fmi2DoStep(inst, t, h, FMI2_TRUE) };
                assert_eq!(s, FMI2_OK);
                t += h;
                black_box(t)
            })
        });
        // SAFETY: freed once, after its last use.
        unsafe { crh3_vehicle::fmi2FreeInstance(inst) };
    }
    {
        let inst = instance(&book);
        let table = variables::interface();
        let inputs: Vec<u32> = table
            .variables
            .iter()
            .filter(|v| v.causality == fmi2_export::Causality::Input)
            .map(|v| v.value_reference)
            .collect();
        let outputs: Vec<u32> =
            table.variables.iter().filter(|v| variables::is_output(v)).map(|v| v.value_reference).collect();
        let mut u = vec![0.0; inputs.len()];
        for (i, vr) in inputs.iter().enumerate() {
            if table.variables[*vr as usize].name.ends_with(".Fz") {
                u[i] = 156_960.0;
            }
        }
        let mut y = vec![0.0; outputs.len()];
        let mut t = 0.0;
        group.bench_function("fmi2DoStep_1e-4s_with_outputs", |b| {
            b.iter(|| {
                // SAFETY: live instance in step mode; arrays sized to their value-reference lists.
                unsafe {
                    assert_eq!(crh3_vehicle::fmi2SetReal(inst, inputs.as_ptr(), inputs.len(), u.as_ptr()), FMI2_OK);
                    assert_eq!(crh3_vehicle::fmi2DoStep(inst, t, h, FMI2_TRUE), FMI2_OK);
                    assert_eq!(
                        crh3_vehicle::fmi2GetReal(inst, outputs.as_ptr(), outputs.len(), y.as_mut_ptr()),
                        FMI2_OK
                    );
                }
                t += h;
                black_box(y[0])
            })
        });
        // SAFETY: freed once, after its last use.
        unsafe { crh3_vehicle::fmi2FreeInstance(inst) };
    }
    {
        // The physics alone: one evaluation of the internal accelerations (what each substep costs).
        let vehicle = crh3_vehicle::Vehicle::new(crh3_vehicle::VehicleParams::default()).unwrap();
        let (q, _) = crh3_vehicle::equilibrium::static_equilibrium(&vehicle).unwrap();
        let v = [[1e-3; 6]; 7];
        let mut a = [[0.0; 6]; 7];
        group.bench_function("internal_accelerations", |b| {
            b.iter(|| {
                vehicle.internal_accelerations(black_box(&q), black_box(&v), &mut a);
                black_box(a[0][2])
            })
        });
        // The element form the block form replaced (the reference of tests/linear_part.rs), for the before/after.
        let inverse_mass = vehicle.mass.map(|m| m.map(|x| 1.0 / x));
        group.bench_function("internal_accelerations_element_form", |b| {
            b.iter(|| {
                vehicle.generalized_forces(black_box(&q), black_box(&v), &[[0.0; 6]; 4], &mut a);
                for (row, inv) in a.iter_mut().zip(&inverse_mass) {
                    for (x, i) in row.iter_mut().zip(inv) {
                        *x *= i;
                    }
                }
                black_box(a[0][2])
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
