//! The node update fused into the force loop ([`Structure::forces_and_update`] of the solid and of the slab track)
//! gives the run of the plain sequence — all forces, then the update in chunks (the trait's default): bitwise for a
//! solid, whose forces per node are summed in the same order either way; to the rounding of the force sums for the
//! slab track, whose links and contacts are now added before the concrete's element forces instead of after.

use track_solver::element::hex8::Stabilisation;
use track_solver::integrator::{Checks, ExplicitState, HistoryEnergy, StoredEnergy, Structure};
use track_solver::material::Elastic;
use track_solver::mesh::Mesh;
use track_solver::solid::{CHECKPOINT_ELEMENTS, Solid};
use track_solver::track::forces::Relaxed;
use track_solver::track::relaxation::Relaxation;
use track_solver::track::{SlabTrack, TrackParameters};

/// A structure seen without its own `forces_and_update`: the trait's default sequence runs.
struct Unfused<'a, S>(&'a S);

impl<S: Structure> Structure for Unfused<'_, S> {
    fn dofs(&self) -> usize {
        self.0.dofs()
    }
    fn masses(&self) -> Vec<f64> {
        self.0.masses()
    }
    fn fixed_dofs(&self) -> Vec<usize> {
        self.0.fixed_dofs()
    }
    fn internal_forces(&self, u: &[f64], f: &mut [f64]) -> StoredEnergy {
        self.0.internal_forces(u, f)
    }
    fn forces(&self, u: &[f64], f: &mut [f64]) {
        self.0.forces(u, f)
    }
    fn add_damping_forces(&self, u: &[f64], v: &[f64], f: &mut [f64]) -> f64 {
        self.0.add_damping_forces(u, v, f)
    }
    fn grounded_dashpots(&self) -> Vec<(usize, f64)> {
        self.0.grounded_dashpots()
    }
    fn history_len(&self) -> usize {
        self.0.history_len()
    }
    fn add_history_forces(&self, u: &[f64], history: &mut [f64], f: &mut [f64]) -> HistoryEnergy {
        self.0.add_history_forces(u, history, f)
    }
    fn parallel(&self) -> bool {
        self.0.parallel()
    }
    fn mass_damping(&self) -> f64 {
        self.0.mass_damping()
    }
}

fn run<S: Structure>(structure: &S, steps: u64, calls: u64, dt: f64, load: &[f64]) -> ExplicitState {
    let n = structure.dofs();
    let mut state = ExplicitState::new(vec![0.0; n], vec![0.0; n], 0.0, dt).unwrap();
    for _ in 0..calls {
        state
            .advance(structure, steps, Checks { check_interval: 7, blow_up_factor: 1e12 }, |_, f| {
                f.copy_from_slice(load)
            })
            .unwrap();
    }
    state
}

fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(b.abs()).max(f64::MIN_POSITIVE)
}

#[test]
fn the_fused_solid_update_is_bitwise_the_plain_one() {
    let mesh = Mesh::block([0.0; 3], [2.0, 1.0, 0.4], [20, 10, 4]).unwrap();
    let mut solid =
        Solid::new(&mesh, &Elastic::new(3.65e10, 0.2, 2500.0).unwrap(), Stabilisation::AssumedStrain).unwrap();
    solid.fixed =
        (0..solid.nodes()).filter(|&i| solid.coordinates[i][0] < 1e-9).flat_map(|i| [(i, 0), (i, 1), (i, 2)]).collect();
    assert_eq!(solid.blocks().len(), 1);
    assert!(
        solid.blocks()[0].complete.len() >= 3,
        "the block has {} checkpoints ({} elements each)",
        solid.blocks()[0].complete.len(),
        CHECKPOINT_ELEMENTS
    );
    let n = solid.dofs();
    // A tip load down and sideways, on the far face.
    let load: Vec<f64> =
        (0..n).map(|d| if solid.coordinates[d / 3][0] > 1.999 { [0.0, 1e3, -2e3][d % 3] } else { 0.0 }).collect();
    let dt = 0.9 * solid.stable_step();
    // Several calls of a few steps each: the work vectors are reused from call to call.
    let fused = run(&solid, 25, 4, dt, &load);
    let plain = run(&Unfused(&solid), 25, 4, dt, &load);
    assert!(fused.displacement.iter().any(|u| u.abs() > 1e-9));
    assert!(
        fused.displacement.iter().zip(&plain.displacement).all(|(a, b)| a.to_bits() == b.to_bits()),
        "displacements"
    );
    assert!(fused.velocity.iter().zip(&plain.velocity).all(|(a, b)| a.to_bits() == b.to_bits()), "velocities");
    assert!(
        fused.acceleration.iter().zip(&plain.acceleration).all(|(a, b)| a.to_bits() == b.to_bits()),
        "accelerations"
    );
    let (a, b) = (fused.energy, plain.energy);
    for (what, x, y) in [
        ("kinetic", a.kinetic, b.kinetic),
        ("strain", a.strain, b.strain),
        ("external work", a.external_work, b.external_work),
    ] {
        assert!(relative(x, y) <= 1e-12, "{what}: {x} fused, {y} plain");
    }
}

/// The track's fused step — links, then the contacts' normal, friction and dashpot forces in one pass, then the
/// concrete with its update — against the plain sequence (links and normal forces, friction, dampers in separate
/// passes), undamped and with the relaxation dampers (contact and mass damping) on.
#[test]
fn the_fused_track_update_is_the_plain_one_to_rounding() {
    // Two plates: two slab-unit blocks and two plate blocks, their contacts, rails and fasteners.
    let track = SlabTrack::new(&TrackParameters { length: 2.0 * 11.34, ..Default::default() }).unwrap();
    let undamped = Relaxation::default();
    let damped = Relaxation { contact_damping: 0.2, mass_damping: 5.0, ..Relaxation::default() };
    let gravity = track.gravity_loads();
    let dt = 0.9 * track_solver::integrator::stable_step(&track);
    let alone = run(&track, 50, 4, dt, &gravity);
    for relaxation in [&undamped, &damped] {
        let relaxed = Relaxed { track: &track, relaxation };
        let fused = run(&relaxed, 50, 4, dt, &gravity);
        let plain = run(&Unfused(&relaxed), 50, 4, dt, &gravity);
        if relaxation == &undamped {
            assert_eq!(fused.displacement, alone.displacement, "no relaxation is the track alone");
        }
        let scale = plain.displacement.iter().fold(0.0f64, |m, u| m.max(u.abs()));
        let worst = fused.displacement.iter().zip(&plain.displacement).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        assert!(scale > 1e-7, "the track moved ({scale} m)");
        assert!(worst <= 1e-9 * scale, "fused and plain displacements differ by {worst} m of {scale} m");
        let (a, b) = (fused.energy, plain.energy);
        assert!(a.contact > 0.0 && a.dissipated > 0.0, "contacts closed and dampers working: {a:?}");
        for (what, x, y) in [
            ("kinetic", a.kinetic, b.kinetic),
            ("strain", a.strain, b.strain),
            ("contact", a.contact, b.contact),
            ("external work", a.external_work, b.external_work),
            ("dissipated", a.dissipated, b.dissipated),
        ] {
            assert!(relative(x, y) <= 1e-9, "{what}: {x} fused, {y} plain ({relaxation:?})");
        }
    }
}
