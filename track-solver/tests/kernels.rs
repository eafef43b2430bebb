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
    let u = field(solid.nodes());
    (solid, u)
}

/// A pseudo-random displacement field over `nodes` nodes, within ±0.1 mm [m].
fn field(nodes: usize) -> Vec<[f64; 3]> {
    (0..nodes)
        .map(|i| std::array::from_fn(|c| 1e-4 * (((i * 7919 + c * 104_729) % 1000) as f64 / 500.0 - 1.0)))
        .collect()
}

/// The forces and energies of `solid` under `u` with each of `kernels` bitwise those with `reference` (`case` names
/// the solid in a failure); returns the reference's energies.
fn assert_bitwise(
    solid: &mut Solid,
    reference: Kernel,
    kernels: &[Kernel],
    u: &[[f64; 3]],
    case: &str,
) -> track_solver::solid::InternalEnergy {
    let (a, ea) = forces(solid, reference, u);
    let bits = |f: &[[f64; 3]]| f.iter().flatten().map(|x| x.to_bits()).collect::<Vec<_>>();
    for &kernel in kernels {
        let (b, eb) = forces(solid, kernel, u);
        assert_eq!(bits(&a), bits(&b), "{kernel:?}, {case}");
        let energy_bits = |e: track_solver::solid::InternalEnergy| (e.strain.to_bits(), e.hourglass.to_bits());
        assert_eq!(energy_bits(ea), energy_bits(eb), "{kernel:?}, {case}");
    }
    ea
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
        assert_bitwise(&mut solid, Kernel::Batched, &[Kernel::Avx2, Kernel::Native], &u, &format!("rows of {rows}"));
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
        let u = field(solid.nodes());
        let kernels = [Kernel::Batched, Kernel::Avx2, Kernel::Native];
        let e = assert_bitwise(&mut solid, Kernel::Scalar, &kernels, &u, &format!("{count} elements"));
        assert!(e.strain > 0.0 && e.hourglass > 0.0, "the field strains the elements");
    }
}
