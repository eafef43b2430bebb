//! The per-structure set-up of a step, computed once: inverse masses (zero on fixed degrees of freedom), the fixed
//! degrees of freedom, the grounded dashpots, the degrees of freedom the external loads may act on, and the steady
//! load the set-up carries.
//!
//! Node table: a structure whose leading degrees of freedom come in nodes of three translations with one mass (a
//! hex8 solid, the slab track's concrete) has each node's inverse mass stored once more, per node, and — where the
//! set-up carries a steady load that acts on those nodes' vertical alone (gravity) — its vertical component per node.
//! The node update reads these instead of the per-degree-of-freedom vectors, 2 numbers per node instead of 6: the
//! same values, so the same bits, and on the paper-class track about a sixth less memory traffic per step (the
//! update streams the velocities, inverse masses and steady loads of every node from memory). The table covers the
//! leading nodes whose three inverse masses are equal to the bit and whose steady load has +0.0 in x and y; it ends
//! at the first node that is not so (on the slab track, inside the first rail node, whose rotations have other
//! inertias).

use crate::error::TrackError;

use super::Structure;

/// The per-structure set-up of a step, computed once ([`Setup::of`]): inverse masses with zeros on the fixed degrees
/// of freedom, the fixed degrees of freedom and the grounded dashpots, each checked; the degrees of freedom the
/// external loads may act on ([`Setup::with_loaded_dofs`]); the steady load ([`Setup::with_steady_load`]); and the
/// node table (module documentation).
#[derive(Debug, Clone)]
pub struct Setup {
    pub(super) inverse: Vec<f64>,
    pub(super) fixed: Vec<usize>,
    pub(super) dashpots: Vec<(usize, f64)>,
    pub(super) loaded: std::ops::Range<usize>,
    /// The steady load [N or N·m], one per degree of freedom (empty: none).
    pub(super) steady: Vec<f64>,
    pub(super) nodes: NodeTable,
}

/// Per node of the leading three-translation nodes: the inverse mass [1/kg], and the steady load's vertical
/// component [N] (empty when the set-up carries no steady load).
#[derive(Debug, Clone, Default)]
pub(super) struct NodeTable {
    pub(super) inverse: Vec<f64>,
    pub(super) steady_z: Vec<f64>,
}

impl NodeTable {
    /// The table of the leading nodes whose three `inverse` masses are equal to the bit and, with a `steady` load
    /// (empty: none), whose steady x and y are +0.0.
    fn of(inverse: &[f64], steady: &[f64]) -> Self {
        let node = |n: usize| {
            let w = &inverse[3 * n..3 * n + 3];
            let masses = w[0].to_bits() == w[1].to_bits() && w[1].to_bits() == w[2].to_bits();
            masses && (steady.is_empty() || (steady[3 * n].to_bits() == 0 && steady[3 * n + 1].to_bits() == 0))
        };
        let count = (0..inverse.len() / 3).take_while(|&n| node(n)).count();
        Self {
            inverse: (0..count).map(|n| inverse[3 * n]).collect(),
            steady_z: if steady.is_empty() { Vec::new() } else { (0..count).map(|n| steady[3 * n + 2]).collect() },
        }
    }
}

impl Setup {
    /// The set-up of `structure`.
    pub fn of<S: Structure>(structure: &S) -> Result<Self, TrackError> {
        let n = structure.dofs();
        let mut inverse = Vec::new();
        structure.inverse_masses(&mut inverse);
        if inverse.len() != n {
            return Err(TrackError::InvalidParameter {
                name: "number of masses",
                value: inverse.len() as f64,
                range: "the structure's number of degrees of freedom",
            });
        }
        let fixed = structure.fixed_dofs();
        if let Some(&d) = fixed.iter().find(|&&d| d >= n) {
            return Err(TrackError::InvalidParameter {
                name: "fixed degree of freedom",
                value: d as f64,
                range: "a degree of freedom of the structure",
            });
        }
        for &d in &fixed {
            inverse[d] = 0.0;
        }
        let dashpots = structure.grounded_dashpots();
        if let Some(&(d, c)) = dashpots.iter().find(|&&(d, c)| d >= n || !(c.is_finite() && c >= 0.0)) {
            return Err(TrackError::InvalidParameter {
                name: "grounded dashpot (degree of freedom, coefficient)",
                value: if d >= n { d as f64 } else { c },
                range: "a degree of freedom of the structure and a finite coefficient ≥ 0",
            });
        }
        let nodes = NodeTable::of(&inverse, &[]);
        Ok(Self { inverse, fixed, dashpots, loaded: 0..n, steady: Vec::new(), nodes })
    }

    /// The set-up with the external-load closure of [`super::ExplicitState::advance_interval`] loading only the
    /// degrees of freedom `loaded` (all of them by default): the node update then neither reads nor clears the
    /// external forces of the others, which are zero — on a track loaded through its rails, the whole concrete's
    /// (the update reads, writes and keeps in cache one vector less; the results are bit for bit the same). A load
    /// outside them is an error ([`TrackError::UnloadedDof`]), found at the next check step (in debug builds also at
    /// the end of the call).
    pub fn with_loaded_dofs(mut self, loaded: std::ops::Range<usize>) -> Result<Self, TrackError> {
        if loaded.start > loaded.end || loaded.end > self.dofs() {
            return Err(TrackError::InvalidParameter {
                name: "end of the loaded degrees of freedom",
                value: loaded.end as f64,
                range: "at least their start and at most the structure's number of degrees of freedom",
            });
        }
        self.loaded = loaded;
        Ok(self)
    }

    /// The set-up carrying the constant external forces `steady` [N or N·m] (one per degree of freedom; gravity,
    /// say), which act at every step besides the load closure's — as the `steady` argument of
    /// [`super::ExplicitState::advance_interval`] does (the same bits), with the node table holding their vertical
    /// components per node (module documentation). An advance with a set-up that carries a steady load takes no
    /// steady argument.
    pub fn with_steady_load(mut self, steady: Vec<f64>) -> Result<Self, TrackError> {
        if steady.len() != self.dofs() {
            return Err(TrackError::InvalidParameter {
                name: "steady load length",
                value: steady.len() as f64,
                range: "the structure's number of degrees of freedom",
            });
        }
        if let Some(d) = steady.iter().position(|x| !x.is_finite()) {
            return Err(TrackError::InvalidParameter {
                name: "steady load: the degree of freedom of its first non-finite entry",
                value: d as f64,
                range: "none: finite forces on every degree of freedom",
            });
        }
        self.nodes = NodeTable::of(&self.inverse, &steady);
        self.steady = steady;
        Ok(self)
    }

    /// Number of degrees of freedom.
    pub fn dofs(&self) -> usize {
        self.inverse.len()
    }

    /// Number of leading nodes in the node table (module documentation).
    pub fn table_nodes(&self) -> usize {
        self.nodes.inverse.len()
    }

    /// The first external load outside the loaded degrees of freedom ([`Self::with_loaded_dofs`]) in `f` (the
    /// external forces after a step's update, which has cleared the loaded ones): its degree of freedom and value.
    pub(super) fn load_outside(&self, f: &[f64]) -> Option<(usize, f64)> {
        let outside = (0..self.loaded.start).chain(self.loaded.end..f.len());
        outside.map(|d| (d, f[d])).find(|&(_, x)| x != 0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::element::hex8::Stabilisation;
    use crate::integrator::{Checks, ExplicitState, StoredEnergy, Workspace};
    use crate::material::Elastic;
    use crate::mesh::Mesh;
    use crate::solid::Solid;

    /// Independent springs to the ground, three degrees of freedom per node with one mass per node, run by the
    /// trait's default step (all forces, then the update in chunks of 8192 degrees of freedom, which cut nodes).
    struct Springs {
        masses: Vec<f64>,
    }

    impl Structure for Springs {
        fn dofs(&self) -> usize {
            self.masses.len()
        }
        fn masses(&self) -> Vec<f64> {
            self.masses.clone()
        }
        fn fixed_dofs(&self) -> Vec<usize> {
            Vec::new()
        }
        fn internal_forces(&self, u: &[f64], f: &mut [f64]) -> StoredEnergy {
            let mut strain = 0.0;
            for (f, u) in f.iter_mut().zip(u) {
                *f = 1e6 * u;
                strain += 0.5e6 * u * u;
            }
            StoredEnergy { strain, hourglass: 0.0, contact: 0.0 }
        }
    }

    /// Gravity on every third degree of freedom (the vertical), by its mass.
    fn gravity(masses: &[f64]) -> Vec<f64> {
        masses.iter().enumerate().map(|(d, m)| if d % 3 == 2 { -9.81 * m } else { 0.0 }).collect()
    }

    /// `calls` calls of 13 steps of `structure` under `setup`, a load on degree of freedom 5; the state's bits.
    fn bits<S: Structure + Sync>(structure: &S, setup: &Setup, dt: f64) -> Vec<u64> {
        let n = structure.dofs();
        let mut state = ExplicitState::new(vec![0.0; n], vec![0.0; n], 0.0, dt).unwrap();
        let mut work = Workspace::default();
        let checks = Checks { check_interval: 5, blow_up_factor: 1e12 };
        for call in 0..4 {
            let t = state.time();
            let interval = (t, t + 13.0 * dt, dt);
            state
                .advance_interval(structure, setup, &[], &mut work, interval, 13, checks, |m, f| {
                    f[5] = -1e3 * (1.0 + m.time * 1e3 + call as f64);
                })
                .unwrap();
        }
        let e = state.energy;
        let energies = [e.kinetic, e.strain, e.hourglass, e.contact, e.external_work, e.dissipated];
        state
            .displacement
            .iter()
            .chain(&state.velocity)
            .chain(&state.acceleration)
            .chain(&energies)
            .map(|x| x.to_bits())
            .collect()
    }

    /// The same set-up without its node table: the update reads the per-degree-of-freedom vectors everywhere.
    fn without_table(setup: &Setup) -> Setup {
        Setup { nodes: NodeTable::default(), ..setup.clone() }
    }

    #[test]
    fn the_node_table_gives_the_bits_of_the_per_dof_vectors_in_a_fused_solid() {
        // 7 × 5 × 3 elements: 192 nodes, not a multiple of four, so the table ends in a part group.
        let mesh = Mesh::block([0.0; 3], [1.4, 1.0, 0.6], [7, 5, 3]).unwrap();
        let solid = Solid::new(&mesh, &Elastic::new(3e10, 0.2, 2500.0).unwrap(), Stabilisation::AssumedStrain).unwrap();
        let setup = Setup::of(&solid).unwrap().with_steady_load(gravity(&solid.masses())).unwrap();
        assert_eq!(setup.table_nodes(), solid.nodes());
        let dt = 0.5 * crate::integrator::stable_step(&solid);
        assert_eq!(bits(&solid, &setup, dt), bits(&solid, &without_table(&setup), dt));
        let unloaded = Setup::of(&solid).unwrap();
        assert_eq!(bits(&solid, &unloaded, dt), bits(&solid, &without_table(&unloaded), dt));
    }

    #[test]
    fn the_node_table_gives_the_bits_of_the_per_dof_vectors_where_chunks_cut_nodes() {
        // 3001 nodes (9003 degrees of freedom): the default update's chunks of 8192 end inside a node.
        let masses: Vec<f64> = (0..3 * 3001).map(|d| 10.0 + (d / 3 % 17) as f64).collect();
        let springs = Springs { masses };
        let setup = Setup::of(&springs).unwrap().with_steady_load(gravity(&springs.masses)).unwrap();
        assert_eq!(setup.table_nodes(), 3001);
        assert_eq!(bits(&springs, &setup, 1e-4), bits(&springs, &without_table(&setup), 1e-4));
    }

    #[test]
    fn the_node_table_ends_at_the_first_node_that_is_not_three_translations_of_one_mass() {
        let mut masses: Vec<f64> = vec![5.0; 3 * 10];
        masses[3 * 6 + 1] = 6.0;
        let springs = Springs { masses };
        assert_eq!(Setup::of(&springs).unwrap().table_nodes(), 6);
        // A steady load with a horizontal component on node 2 ends it there.
        let mut load = gravity(&springs.masses);
        load[3 * 2] = 1.0;
        assert_eq!(Setup::of(&springs).unwrap().with_steady_load(load).unwrap().table_nodes(), 2);
        // The slab track's table covers its concrete; the first rail node's three translations (one mass) join it,
        // and that node's rotations end it.
        let track = crate::track::SlabTrack::new(&crate::track::TrackParameters::default()).unwrap();
        let setup = Setup::of(&track).unwrap().with_steady_load(track.gravity_loads()).unwrap();
        assert_eq!(setup.table_nodes(), track.solid.nodes() + 1);
    }

    #[test]
    fn a_steady_load_of_the_wrong_size_twice_or_not_finite_is_refused() {
        let springs = Springs { masses: vec![5.0; 9] };
        let setup = Setup::of(&springs).unwrap();
        assert!(setup.clone().with_steady_load(vec![0.0; 8]).is_err());
        let mut load = vec![0.0; 9];
        load[4] = f64::NAN;
        let message = setup.clone().with_steady_load(load).unwrap_err().to_string();
        assert!(message.contains("non-finite") && message.contains('4'), "{message}");
        let carried = setup.with_steady_load(vec![1.0; 9]).unwrap();
        let mut state = ExplicitState::new(vec![0.0; 9], vec![0.0; 9], 0.0, 1e-4).unwrap();
        let twice = state.advance_interval(
            &springs,
            &carried,
            &[1.0; 9],
            &mut Workspace::default(),
            (0.0, 1e-4, 1e-4),
            1,
            Checks::default(),
            |_, _| {},
        );
        assert!(twice.unwrap_err().to_string().contains("carries one already"));
    }
}
