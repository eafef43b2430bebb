//! Explicit-solver verification against closed forms (fem-verification-and-performance.md §2): bar wave speed,
//! the stable-step limit, energy conservation.

use track_solver::element::hex8::Stabilisation;
use track_solver::integrator::{Checks, ExplicitState};
use track_solver::material::Elastic;
use track_solver::mesh::Mesh;
use track_solver::solid::Solid;

/// A steel bar along x, ν = 0 so that the bar and dilatational speeds coincide: c = √(E/ρ).
fn bar(elements: usize, length: f64) -> (Solid, Elastic) {
    let steel = Elastic::new(2.0e11, 0.0, 7800.0).unwrap();
    let h = length / elements as f64;
    let mesh = Mesh::block([0.0; 3], [length, h, h], [elements, 1, 1]).unwrap();
    (Solid::new(&mesh, &steel, Stabilisation::Stiffness { coefficient: 0.05 }).unwrap(), steel)
}

/// A step force on the x = 0 end sends a stress wave σ = F/A down the bar at c. The front — where the particle
/// velocity reaches half of σ/(ρc) — passes x = 2.5 m and x = 7.5 m; the time between the two passages is 5 m / c
/// within one element transit Δx/c. (Timing between two stations removes the start-up offset of the loaded end.)
#[test]
fn bar_wave_front_arrives_within_one_element_of_l_over_c() {
    let (solid, steel) = bar(100, 10.0);
    let c = (steel.young / steel.density).sqrt();
    let dx = 0.1;
    let dt = 0.9 * solid.stable_step();
    let n = solid.nodes();
    let end: Vec<usize> = (0..n).filter(|&i| solid.coordinates[i][0] == 0.0).collect();
    let station = |x: f64| -> Vec<usize> { (0..n).filter(|&i| (solid.coordinates[i][0] - x).abs() < 1e-9).collect() };
    let (near, far) = (station(2.5), station(7.5));
    let force = 1.0e5;
    let expected_velocity = force / (dx * dx) / (steel.density * c);
    let mut state = ExplicitState::new(vec![0.0; 3 * n], vec![0.0; 3 * n], 0.0, dt).unwrap();
    let (mut t_near, mut t_far) = (None, None);
    let mean =
        |s: &ExplicitState, nodes: &[usize]| nodes.iter().map(|&i| s.velocity[3 * i]).sum::<f64>() / nodes.len() as f64;
    while state.time() < 2.0 * 7.5 / c && t_far.is_none() {
        state
            .advance(&solid, 1, Checks::default(), |_, f| {
                for &i in &end {
                    f[3 * i] = force / end.len() as f64;
                }
            })
            .unwrap();
        if t_near.is_none() && mean(&state, &near) > 0.5 * expected_velocity {
            t_near = Some(state.time());
        }
        if mean(&state, &far) > 0.5 * expected_velocity {
            t_far = Some(state.time());
        }
    }
    let travel = t_far.expect("front reached 7.5 m") - t_near.expect("front reached 2.5 m");
    assert!((travel - 5.0 / c).abs() <= dx / c, "travel time {travel} s vs 5 m / c = {} s (±{} s)", 5.0 / c, dx / c);
}

/// Stable-step check: 0.99× the computed limit 2/ω_max runs, 1.01× is reported as a divergence with time and node.
#[test]
fn a_step_above_the_stable_limit_is_reported_as_unstable() {
    let (solid, _) = bar(20, 2.0);
    let limit = solid.stable_step();
    assert!(limit <= solid.element_stable_step() * 1.05, "the exact limit {limit} is near the element estimate");
    let n = solid.nodes();
    let mut seed = 7u64;
    let noise: Vec<f64> = (0..3 * n)
        .map(|_| {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            1e-9 * ((seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5)
        })
        .collect();
    let run = |factor: f64| {
        let mut s = ExplicitState::new(noise.clone(), vec![0.0; 3 * n], 0.0, factor * limit).unwrap();
        s.advance(&solid, 3000, Checks::default(), |_, _| {})
    };
    run(0.99).expect("stable just below the limit");
    let e = run(1.01).expect_err("unstable just above the limit").to_string();
    assert!(e.contains("diverged at t =") && e.contains("degree of freedom"), "{e}");
}

/// Undamped free vibration of a block held at one end: the energy balance drifts by at most 1% of the internal energy
/// in an axial and in a bending vibration, and in the axial one (ν = 0: no lateral, hence no bilinear field) the
/// hourglass energy stays below 2% of the internal energy — with both stabilisations. In bending the energy in the
/// hourglass modes is the linear strain variation within each element (≈ 1/n² of the total with n elements through
/// the depth): spurious with stiffness control, physical with the assumed-strain stabilisation (which bends exactly,
/// see the element's unit test); the shares are printed.
#[test]
fn undamped_energy_is_conserved_and_hourglass_energy_is_small() {
    for stabilisation in [Stabilisation::Stiffness { coefficient: 0.05 }, Stabilisation::AssumedStrain] {
        energy_case(stabilisation);
    }
}

fn energy_case(stabilisation: Stabilisation) {
    let concrete = Elastic::new(3.65e10, 0.0, 2500.0).unwrap();
    let mesh = Mesh::block([0.0; 3], [2.0, 0.5, 0.2], [20, 4, 4]).unwrap();
    let mut solid = Solid::new(&mesh, &concrete, stabilisation).unwrap();
    let n = solid.nodes();
    // The x = 0 face is held in x and z (a clamped section that may still contract laterally); one node in y.
    for i in 0..n {
        if solid.coordinates[i][0] == 0.0 {
            solid.fixed.push((i, 0));
            solid.fixed.push((i, 2));
            if solid.coordinates[i][1] == 0.0 && solid.coordinates[i][2] == 0.0 {
                solid.fixed.push((i, 1));
            }
        }
    }
    let dt = 0.9 * solid.stable_step();
    for (name, shape) in [("axial", 0usize), ("bending", 2usize)] {
        let u0: Vec<f64> = solid
            .coordinates
            .iter()
            .flat_map(|p| {
                let s = p[0] / 2.0;
                let mut u = [0.0; 3];
                u[shape] = if shape == 0 { 1e-4 * s } else { 1e-3 * s * s };
                if shape == 2 {
                    u[0] = -1e-3 * 2.0 * s / 2.0 * (p[2] - 0.1); // plane sections: rotation of the section
                }
                u
            })
            .collect();
        let mut state = ExplicitState::new(u0, vec![0.0; 3 * n], 0.0, dt).unwrap();
        // The first step starts the scheme with a half step; the conserved energy is defined from the second on.
        state.advance(&solid, 2, Checks::default(), |_, _| {}).unwrap();
        let start = state.energy;
        let reference = start.strain + start.hourglass;
        let mut worst_drift: f64 = 0.0;
        let mut worst_hourglass: f64 = 0.0;
        for _ in 0..40 {
            state.advance(&solid, 50, Checks::default(), |_, _| {}).unwrap();
            let e = state.energy;
            worst_drift = worst_drift.max((e.balance() - start.balance()).abs() / reference);
            if e.strain + e.hourglass > 0.2 * reference {
                worst_hourglass = worst_hourglass.max(e.hourglass / (e.strain + e.hourglass));
            }
        }
        println!("{stabilisation:?} {name}: energy drift {worst_drift:.2e}, hourglass share {worst_hourglass:.3}");
        assert!(worst_drift <= 0.01, "{name}: energy drift {worst_drift}");
        if shape == 0 {
            assert!(worst_hourglass <= 0.02, "{name}: hourglass share {worst_hourglass}");
        }
    }
}
