//! The element loop's four instruction choices ([`Kernel`]) give the same forces: `Batched`, `Avx2` (AVX2 registers
//! when the CPU has them) and `Native` (with AVX-512VL's registers, and rows of eight elements in 512-bit registers, when the CPU has them) bitwise, `Scalar` to the
//! rounding of the sums at nodes that two elements of a row batch share.

use track_solver::element::hex8::Stabilisation;
use track_solver::material::Elastic;
use track_solver::mesh::Mesh;
use track_solver::solid::{Kernel, Solid};

/// A block of `rows` × 3 × 2 elements of 0.3 m with its last layer of elements distorted (no boxes: the general
/// kernel), under a pseudo-random displacement field. Rows of seven: a row batch, then a batch across the row end that
/// takes the general gather, a part batch at the end of the undistorted layer and the distorted layer's single
/// elements; rows of 21 (on AVX-512): two wide row batches of eight, then a batch of four, then a part batch of one.
fn case(rows: usize) -> (Solid, Vec<[f64; 3]>) {
    let mut mesh = Mesh::block([0.0; 3], [0.3 * rows as f64, 0.9, 0.6], [rows, 3, 2]).unwrap();
    for (i, p) in mesh.nodes.iter_mut().enumerate() {
        if p[2] > 0.59 {
            p[0] += 0.01 * ((i * 37) % 7) as f64 / 7.0;
            p[1] -= 0.01 * ((i * 11) % 5) as f64 / 5.0;
        }
    }
    let solid = Solid::new(&mesh, &Elastic::new(3.65e10, 0.2, 2500.0).unwrap(), Stabilisation::AssumedStrain).unwrap();
    let u = (0..solid.nodes())
        .map(|i| std::array::from_fn(|c| 1e-4 * (((i * 7919 + c * 104_729) % 1000) as f64 / 500.0 - 1.0)))
        .collect();
    (solid, u)
}

fn forces(solid: &mut Solid, kernel: Kernel, u: &[[f64; 3]]) -> (Vec<[f64; 3]>, track_solver::solid::InternalEnergy) {
    solid.kernel = kernel;
    let mut f = vec![[0.0; 3]; solid.nodes()];
    let e = solid.internal_forces(u, &mut f);
    let mut lean = vec![[1.0; 3]; solid.nodes()];
    solid.forces(u, &mut lean);
    assert_eq!(f, lean, "the lean loop gives the energy loop's forces ({kernel:?})");
    (f, e)
}

#[test]
fn batched_avx2_and_native_kernels_are_bitwise_identical() {
    for rows in [7, 21] {
        let (mut solid, u) = case(rows);
        let (a, ea) = forces(&mut solid, Kernel::Batched, &u);
        let bits = |f: &[[f64; 3]]| f.iter().flatten().map(|x| x.to_bits()).collect::<Vec<_>>();
        for kernel in [Kernel::Avx2, Kernel::Native] {
            let (b, eb) = forces(&mut solid, kernel, &u);
            assert_eq!(bits(&a), bits(&b), "{kernel:?}, rows of {rows}");
            assert_eq!(
                (ea.strain.to_bits(), ea.hourglass.to_bits()),
                (eb.strain.to_bits(), eb.hourglass.to_bits()),
                "{kernel:?}, rows of {rows}"
            );
        }
    }
}

/// Tolerance: 1e-13 of the largest nodal force (a few roundings of sums of eight element contributions) and 1e-12
/// of the energies.
#[test]
fn scalar_kernel_agrees_with_the_batched_one_to_rounding() {
    let (mut solid, u) = case(21);
    let (a, ea) = forces(&mut solid, Kernel::Scalar, &u);
    let (b, eb) = forces(&mut solid, Kernel::Native, &u);
    let largest = a.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
    let worst = a.iter().flatten().zip(b.iter().flatten()).fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    println!("largest nodal force {largest:e} N, largest difference {worst:e} N");
    assert!(largest > 1e3, "the field loads the elements: {largest}");
    assert!(worst <= 1e-13 * largest, "{worst} of {largest}");
    assert!((ea.strain - eb.strain).abs() <= 1e-12 * ea.strain, "{ea:?} {eb:?}");
    assert!((ea.hourglass - eb.hourglass).abs() <= 1e-12 * ea.hourglass, "{ea:?} {eb:?}");
    assert!(ea.hourglass > 0.0 && ea.strain > 0.0);
}

/// One to three box elements stacked along z (no row, fewer than a batch): the batched kernels take them as one part
/// batch, whose forces and energies are bitwise those of the one-element kernel taking them one by one.
#[test]
fn a_part_batch_gives_bitwise_what_single_elements_give() {
    for count in 1..=3 {
        let mesh = Mesh::block([0.0; 3], [0.3, 0.3, 0.3 * count as f64], [1, 1, count]).unwrap();
        let mut solid =
            Solid::new(&mesh, &Elastic::new(3.65e10, 0.2, 2500.0).unwrap(), Stabilisation::AssumedStrain).unwrap();
        let u: Vec<[f64; 3]> = (0..solid.nodes())
            .map(|i| std::array::from_fn(|c| 1e-4 * (((i * 7919 + c * 104_729) % 1000) as f64 / 500.0 - 1.0)))
            .collect();
        let (a, ea) = forces(&mut solid, Kernel::Scalar, &u);
        let bits = |f: &[[f64; 3]]| f.iter().flatten().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert!(ea.strain > 0.0 && ea.hourglass > 0.0, "the field strains the elements");
        for kernel in [Kernel::Batched, Kernel::Avx2, Kernel::Native] {
            let (b, eb) = forces(&mut solid, kernel, &u);
            assert_eq!(bits(&a), bits(&b), "{kernel:?}, {count} elements");
            assert_eq!(
                (ea.strain.to_bits(), ea.hourglass.to_bits()),
                (eb.strain.to_bits(), eb.hourglass.to_bits()),
                "{kernel:?}, {count} elements"
            );
        }
    }
}
