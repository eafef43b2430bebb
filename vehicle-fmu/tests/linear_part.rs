//! The block form of the linear accelerations ([`crh3_vehicle::linear_part`]) against the element form it replaces in
//! the step: the same accelerations to rounding for any pose and rate, the same motion to rounding over a run, and the
//! AVX2 and baseline builds of the step bit for bit.

use crh3_vehicle::dof::{Axis, Body, Dof, Pose};
use crh3_vehicle::integrator::advance_verlet;
use crh3_vehicle::vehicle::InstructionSet;
use crh3_vehicle::{Vehicle, VehicleParams};

/// A fixed pseudo-random pose and rate of the sizes met in a run (centimetres, milliradians).
fn sample(seed: &mut u64) -> (Pose, Pose) {
    let mut rnd = |scale: f64| {
        *seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((*seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 2.0 * scale
    };
    let (mut q, mut v) = ([[0.0; 6]; 7], [[0.0; 6]; 7]);
    for b in Body::ALL {
        for a in Axis::ALL {
            if Dof::is_free(b, a) {
                let i = a as usize;
                q[b.index()][i] = rnd(if i < 3 { 0.05 } else { 0.01 });
                v[b.index()][i] = rnd(if i < 3 { 0.5 } else { 0.1 });
            }
        }
    }
    (q, v)
}

/// The element form: M⁻¹ times the generalized forces without wheel–rail input.
fn element_form(vehicle: &Vehicle, q: &Pose, v: &Pose) -> Pose {
    let mut f = [[0.0; 6]; 7];
    vehicle.generalized_forces(q, v, &[[0.0; 6]; 4], &mut f);
    for b in Body::ALL {
        for a in Axis::ALL {
            let i = a as usize;
            f[b.index()][i] = if Dof::is_free(b, a) { f[b.index()][i] / vehicle.mass[b.index()][i] } else { 0.0 };
        }
    }
    f
}

fn vehicles() -> Vec<(&'static str, Vehicle)> {
    vec![
        ("default (levelled, linear yaw dampers)", Vehicle::new(VehicleParams::default()).unwrap()),
        ("unlevelled", Vehicle::new(VehicleParams { levelling: false, ..Default::default() }).unwrap()),
        (
            "nonlinear yaw-damper curve",
            Vehicle::new(VehicleParams { yaw_damper_curve: 1, ..Default::default() }).unwrap(),
        ),
    ]
}

/// The internal accelerations equal the element form's to 1e-13 of the largest, for 50 samples from `seed`.
fn assert_element_form_accelerations(name: &str, vehicle: &Vehicle, mut seed: u64) {
    for _ in 0..50 {
        let (q, v) = sample(&mut seed);
        let reference = element_form(vehicle, &q, &v);
        let mut a = [[0.0; 6]; 7];
        vehicle.internal_accelerations(&q, &v, &mut a);
        let scale = reference.as_flattened().iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        for b in 0..7 {
            for k in 0..6 {
                let d = (a[b][k] - reference[b][k]).abs();
                assert!(d <= 1e-13 * scale, "{name}: body {b} slot {k}: {} vs {}", a[b][k], reference[b][k]);
            }
        }
    }
}

#[test]
fn the_block_form_gives_the_element_form_accelerations_to_rounding() {
    for (name, vehicle) in vehicles() {
        assert!(vehicle.linear_part().is_split(), "{name}: the CRH3 is symmetric about its centre plane");
        assert_element_form_accelerations(name, &vehicle, 7);
    }
}

/// A suspension that is not symmetric about the centre plane (one air spring moved 0.2 m outwards) does not fit the
/// vehicle's layout: it is evaluated as the dense product, which gives the element form's accelerations as well.
#[test]
fn an_asymmetric_suspension_takes_the_dense_product_with_the_same_accelerations() {
    let symmetric = Vehicle::new(VehicleParams::default()).unwrap();
    let mut suspension = symmetric.suspension.clone();
    let spring = suspension
        .connectors
        .iter_mut()
        .find(|c| c.upper == Body::CarBody && c.p_upper[1] > 0.0)
        .expect("an air spring on the left");
    spring.p_upper[1] += 0.2;
    spring.p_lower[1] += 0.2;
    let vehicle = symmetric.with_suspension(suspension);
    assert!(!vehicle.linear_part().is_split(), "the moved spring couples the in-plane and out-of-plane slots");
    assert_element_form_accelerations("asymmetric", &vehicle, 5);
}

#[test]
fn a_run_in_block_form_follows_the_element_form_run_to_rounding() {
    let vehicle = Vehicle::new(VehicleParams { yaw_damper_curve: 1, ..Default::default() }).unwrap();
    let (q, v) = sample(&mut 11);
    let (mut q_ref, mut v_ref) = (q, v);
    let mut motion = vehicle.motion(&q, &v);
    let mut a_ref = element_form(&vehicle, &q_ref, &v_ref);
    // Static wheel loads and a lateral kick on wheelset 1, 1 s at 1e-4 s.
    let mut wrenches = [[0.0; 6]; 4];
    for w in &mut wrenches {
        w[2] = 156_960.0;
    }
    wrenches[0][1] = 2e4;
    let external = vehicle.input_accelerations(&wrenches);
    let external_pose = crh3_vehicle::lane_state::to_pose(&external);
    for _ in 0..10_000 {
        assert!(vehicle.advance(&mut motion, &external, 1e-4, 1));
        advance_verlet(&mut q_ref, &mut v_ref, &mut a_ref, &external_pose, 1e-4, 1, |q, v, a| {
            *a = element_form(&vehicle, q, v)
        });
    }
    let (q, v) = (motion.pose(), motion.rate());
    for d in Dof::all() {
        let (b, i) = (d.body.index(), d.axis as usize);
        let scale = 1e-3 + q_ref[b][i].abs();
        assert!((q[b][i] - q_ref[b][i]).abs() <= 1e-10 * scale, "{}: {} vs {}", d.name(), q[b][i], q_ref[b][i]);
        let scale = 1e-3 + v_ref[b][i].abs();
        assert!((v[b][i] - v_ref[b][i]).abs() <= 1e-9 * scale, "{} rate: {} vs {}", d.name(), v[b][i], v_ref[b][i]);
    }
}

/// The step compiled for AVX-512, for AVX2 and for the x86-64 baseline runs the same operations in the same order.
/// On a CPU without AVX-512 or AVX2 the runs take the widest build it has and the test says so.
#[test]
fn the_avx512_avx2_and_baseline_steps_give_the_same_bits() {
    let widest = InstructionSet::detect();
    if widest < InstructionSet::Avx512 {
        eprintln!("this CPU's widest build is {widest:?}: the wider runs use it");
    }
    let vehicle = Vehicle::new(VehicleParams { yaw_damper_curve: 1, ..Default::default() }).unwrap();
    let start = sample(&mut 3);
    let wrenches = [[0.0, 1.5e4, 156_960.0, 1e3, 0.0, -2e3]; 4];
    let external = vehicle.input_accelerations(&wrenches);
    let bits = |p: &Pose| p.as_flattened().iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    let run = |isa: InstructionSet| {
        let vehicle = vehicle.with_instruction_set(isa);
        let mut motion = vehicle.motion(&start.0, &start.1);
        for _ in 0..2000 {
            assert!(vehicle.advance(&mut motion, &external, 1e-4, 1));
        }
        [motion.pose(), motion.rate(), motion.internal_accelerations()].map(|p| bits(&p))
    };
    let baseline = run(InstructionSet::Baseline);
    assert_eq!(run(InstructionSet::Avx2), baseline, "AVX2 against the baseline");
    assert_eq!(run(InstructionSet::Avx512), baseline, "AVX-512 against the baseline");
}
