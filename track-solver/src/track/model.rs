//! The assembled slab-track model: the concrete solid, two rails and the links between them.
//!
//! Degrees of freedom: the concrete nodes' (u_x, u_y, u_z) first, then rail 0 (y = +b) and rail 1 (y = −b), six per
//! node. Links: fasteners (rail node ↔ slab-top node under it), groove cushions (SCC-bottom ↔ plate-top nodes inside
//! the groove plan, stiffness shared by area), the isolation layer (every SCC-bottom node paired with the plate-top
//! node at the same (x, y), with its tributary area) and the subgrade (every plate-bottom node with its area and the
//! surface elevation under it).

use super::layout::Layout;
pub use super::links::{Component, CushionLink, FastenerLink, NodePair, SupportNode};
use super::params::TrackParameters;
use super::step_plan::StepPlan;
use crate::element::hex8::Stabilisation;
use crate::error::TrackError;
use crate::mesh::Mesh;
use crate::rail::{RAIL_DOFS, Rail};
use crate::solid::Solid;

/// The slab track.
#[derive(Debug, Clone)]
pub struct SlabTrack {
    /// Parameters it was built from.
    pub parameters: TrackParameters,
    /// Layout and grids.
    pub layout: Layout,
    /// The concrete (slabs, SCC, plates).
    pub solid: Solid,
    /// Component of each concrete node.
    pub component: Vec<Component>,
    /// The two rails.
    pub rails: [Rail; 2],
    /// Fasteners.
    pub fasteners: Vec<FastenerLink>,
    /// Groove cushions.
    pub cushions: Vec<CushionLink>,
    /// Isolation-layer pairs.
    pub isolation: Vec<NodePair>,
    /// Subgrade support nodes.
    pub support: Vec<SupportNode>,
    /// Subgrade surface elevation under each support node [m] (the heave; zero: flat).
    pub surface: Vec<f64>,
    /// Initial gap of each isolation pair [m] (zero: in contact; Model-B style imports may set it).
    pub isolation_gap: Vec<f64>,
    pub(crate) masses: Vec<f64>,
    /// How the explicit step and the interface passes share the work out ([`StepPlan`]), formed once from the links.
    pub(crate) plan: StepPlan,
}

/// Bytes the model needs per element and per node (measured layout: connectivity and shape index per element;
/// displacement, velocity, force, mass and scratch per degree of freedom; and the assembly of the static solve every
/// start state begins with, the lower triangle of each element's 24×24 matrix, 300 entries of 24 B), used to refuse
/// a model before building it.
const BYTES_PER_ELEMENT: f64 = 36.0 + 80.0 + 300.0 * 24.0;
const BYTES_PER_NODE: f64 = 3.0 * 8.0 * 10.0 + 24.0;

impl SlabTrack {
    /// Build the model (validating the parameters first).
    pub fn new(parameters: &TrackParameters) -> Result<Self, TrackError> {
        parameters.validate()?;
        let layout = Layout::new(parameters);
        let p = parameters;
        let nx_slab = layout.x_range(layout.slabs[0].0, layout.slabs[0].1).count();
        let nx_plate = layout.x_range(layout.plates[0].0, layout.plates[0].1).count();
        let nodes = layout.slabs.len() * nx_slab * layout.slab_y.len() * layout.slab_z.len()
            + layout.plates.len() * nx_plate * layout.plate_y.len() * layout.plate_z.len();
        let elements = layout.slabs.len() * (nx_slab - 1) * (layout.slab_y.len() - 1) * (layout.slab_z.len() - 1)
            + layout.plates.len() * (nx_plate - 1) * (layout.plate_y.len() - 1) * (layout.plate_z.len() - 1);
        let needed = elements as f64 * BYTES_PER_ELEMENT + nodes as f64 * BYTES_PER_NODE;
        let limit = p.memory_limit.unwrap_or_else(available_memory);
        if needed > limit {
            return Err(TrackError::InvalidParameter {
                name: "estimated model memory [B] (mesh too fine)",
                value: needed,
                range: "≤ the memory limit (the available memory unless `memory_limit` is set); coarsen the mesh",
            });
        }
        let mut mesh = Mesh::default();
        let mut material_of = Vec::new();
        let mut component = Vec::new();
        // Slab units: SCC layers (material 1) under the slab layers (material 0).
        let mut slab_top_nodes = Vec::new(); // (slab, ix, iy) → node, flattened per slab
        let mut scc_bottom = Vec::new(); // (x index, y, node, area)
        for (k, &(a, b)) in layout.slabs.iter().enumerate() {
            let xs: Vec<usize> = layout.x_range(a, b).collect();
            let (ny, nz) = (layout.slab_y.len(), layout.slab_z.len());
            let base = mesh.nodes.len();
            let id = |i: usize, j: usize, l: usize| base + (l * ny + j) * xs.len() + i;
            for z in &layout.slab_z {
                for y in &layout.slab_y {
                    for &ix in &xs {
                        mesh.nodes.push([layout.x[ix], *y, *z]);
                        component.push(Component::Slab(k));
                    }
                }
            }
            for l in 0..nz - 1 {
                for j in 0..ny - 1 {
                    for i in 0..xs.len() - 1 {
                        mesh.elements.push(hex(id, i, j, l));
                        material_of.push(if l < layout.scc_layers { 1 } else { 0 });
                    }
                }
            }
            let mut top = Vec::with_capacity(xs.len() * ny);
            for j in 0..ny {
                for i in 0..xs.len() {
                    top.push(id(i, j, nz - 1));
                    scc_bottom.push((
                        xs[i],
                        j,
                        id(i, j, 0),
                        face_area(&layout.x, &layout.slab_y, xs[i], xs[0], *xs.last().unwrap_or(&0), j),
                    ));
                }
            }
            slab_top_nodes.push((xs, top));
        }
        // Foundation plates (material 2).
        let mut plate_top = std::collections::HashMap::new(); // (x index, y index in plate grid) → node
        let mut support = Vec::new();
        for (jp, &(a, b)) in layout.plates.iter().enumerate() {
            let xs: Vec<usize> = layout.x_range(a, b).collect();
            let (ny, nz) = (layout.plate_y.len(), layout.plate_z.len());
            let base = mesh.nodes.len();
            let id = |i: usize, j: usize, l: usize| base + (l * ny + j) * xs.len() + i;
            for z in &layout.plate_z {
                for y in &layout.plate_y {
                    for &ix in &xs {
                        mesh.nodes.push([layout.x[ix], *y, *z]);
                        component.push(Component::Plate(jp));
                    }
                }
            }
            for l in 0..nz - 1 {
                for j in 0..ny - 1 {
                    for i in 0..xs.len() - 1 {
                        mesh.elements.push(hex(id, i, j, l));
                        material_of.push(2);
                    }
                }
            }
            for j in 0..ny {
                for i in 0..xs.len() {
                    plate_top.insert((xs[i], j), id(i, j, nz - 1));
                    let area = face_area(&layout.x, &layout.plate_y, xs[i], xs[0], *xs.last().unwrap_or(&0), j);
                    support.push(SupportNode { node: id(i, j, 0), area });
                }
            }
        }
        let materials = [p.slab.material, p.scc.material, p.plate.material];
        let solid = Solid::with_materials(&mesh, &materials, &material_of, Stabilisation::AssumedStrain)?;
        // The slab's lateral grid is part of the plate's: find each slab y in the plate grid.
        let plate_j: Vec<usize> = layout
            .slab_y
            .iter()
            .map(|y| layout.plate_y.iter().position(|v| (v - y).abs() < 1e-9).unwrap_or(usize::MAX))
            .collect();
        let mut isolation = Vec::with_capacity(scc_bottom.len());
        for &(ix, j, node, area) in &scc_bottom {
            let lower = *plate_top.get(&(ix, plate_j[j])).ok_or(TrackError::InvalidParameter {
                name: "slab position [m]",
                value: layout.x[ix],
                range: "over a foundation plate",
            })?;
            isolation.push(NodePair { upper: node, lower, area });
        }
        // Groove cushions: the pairs inside each groove's plan share its stiffness by area (the nearest pair if the
        // mesh has none inside).
        let mut cushions = Vec::new();
        for &xg in &layout.grooves {
            let inside: Vec<&NodePair> = isolation
                .iter()
                .filter(|q| {
                    let c = solid.coordinates[q.upper];
                    (c[0] - xg).abs() <= 0.5 * p.groove.length + 1e-9 && c[1].abs() <= 0.5 * p.groove.width + 1e-9
                })
                .collect();
            let chosen: Vec<&NodePair> = if inside.is_empty() {
                let nearest = isolation
                    .iter()
                    .min_by(|a, b| {
                        let d = |q: &NodePair| {
                            let c = solid.coordinates[q.upper];
                            (c[0] - xg).powi(2) + c[1].powi(2)
                        };
                        d(a).total_cmp(&d(b))
                    })
                    .ok_or(TrackError::InvalidParameter {
                        name: "groove position [m]",
                        value: xg,
                        range: "under a slab",
                    })?;
                vec![nearest]
            } else {
                inside
            };
            let total: f64 = chosen.iter().map(|q| q.area).sum();
            for q in chosen {
                cushions.push(CushionLink {
                    upper: q.upper,
                    lower: q.lower,
                    stiffness: p.groove.stiffness * q.area / total,
                });
            }
        }
        // Rails and fasteners.
        let rail_z = layout.slab_top() + p.rail_height;
        let rails = [
            Rail::new(layout.rail_x.clone(), p.rail_half_spacing, rail_z, p.rail)?,
            Rail::new(layout.rail_x.clone(), -p.rail_half_spacing, rail_z, p.rail)?,
        ];
        let mut fasteners = Vec::with_capacity(2 * layout.fasteners.len());
        for &xf in &layout.fasteners {
            let rail_node =
                layout.rail_x.iter().position(|x| (x - xf).abs() < 1e-9).ok_or(TrackError::InvalidParameter {
                    name: "fastener position [m]",
                    value: xf,
                    range: "on the rail grid",
                })?;
            let (xs, top) =
                slab_top_nodes.iter().find(|(xs, _)| xs.iter().any(|&i| (layout.x[i] - xf).abs() < 1e-9)).ok_or(
                    TrackError::InvalidParameter { name: "fastener position [m]", value: xf, range: "on a slab" },
                )?;
            let i = xs.iter().position(|&i| (layout.x[i] - xf).abs() < 1e-9).unwrap_or(0);
            for (r, y) in [(0, p.rail_half_spacing), (1, -p.rail_half_spacing)] {
                let j =
                    layout.slab_y.iter().position(|v| (v - y).abs() < 1e-9).ok_or(TrackError::InvalidParameter {
                        name: "rail half-spacing [m]",
                        value: p.rail_half_spacing,
                        range: "on the slab's lateral grid",
                    })?;
                fasteners.push(FastenerLink { rail: r, rail_node, slab_node: top[j * xs.len() + i] });
            }
        }
        let mut masses = solid.mass.iter().flat_map(|m| [*m; 3]).collect::<Vec<f64>>();
        for rail in &rails {
            masses.extend(rail.masses());
        }
        let (nisolation, nsupport) = (isolation.len(), support.len());
        let plan = StepPlan::new(&isolation, &support, &component, solid.blocks())?;
        Ok(Self {
            parameters: p.clone(),
            layout,
            solid,
            component,
            rails,
            fasteners,
            cushions,
            isolation,
            support,
            surface: vec![0.0; nsupport],
            isolation_gap: vec![0.0; nisolation],
            masses,
            plan,
        })
    }

    /// Number of degrees of freedom.
    pub fn masses_len(&self) -> usize {
        self.masses.len()
    }

    /// First degree of freedom of rail `r`.
    pub fn rail_offset(&self, r: usize) -> usize {
        3 * self.solid.nodes() + r * RAIL_DOFS * self.rails[0].nodes()
    }

    /// The rails' degrees of freedom (both rails, after the concrete's).
    pub fn rail_dofs(&self) -> std::ops::Range<usize> {
        self.rail_offset(0)..self.masses.len()
    }

    /// Number of elements (hex8 and rail).
    pub fn element_count(&self) -> (usize, usize) {
        (self.solid.connectivity().len(), 2 * (self.rails[0].nodes() - 1))
    }

    /// Set the subgrade surface to `elevation(x)` [m] (the heave).
    pub fn set_surface(&mut self, elevation: impl Fn(f64) -> f64) {
        for (s, n) in self.surface.iter_mut().zip(&self.support) {
            *s = elevation(self.solid.coordinates[n.node][0]);
        }
    }

    /// Position along the track of every degree of freedom's node [m].
    pub fn dof_positions(&self) -> Vec<f64> {
        let mut x: Vec<f64> = self.solid.coordinates.iter().flat_map(|c| [c[0]; 3]).collect();
        for rail in &self.rails {
            x.extend(rail.x.iter().flat_map(|p| [*p; RAIL_DOFS]));
        }
        x
    }

    /// Whether degree of freedom `k` is a vertical translation.
    pub fn is_vertical(&self, k: usize) -> bool {
        let ns = 3 * self.solid.nodes();
        if k < ns { k % 3 == 2 } else { (k - ns) % RAIL_DOFS == 2 }
    }

    /// Gravity loads (−m·g on every vertical translation) [N].
    pub fn gravity_loads(&self) -> Vec<f64> {
        let g = self.parameters.gravity;
        let mut f = vec![0.0; self.masses.len()];
        for n in 0..self.solid.nodes() {
            f[3 * n + 2] = -self.solid.mass[n] * g;
        }
        for r in 0..2 {
            let off = self.rail_offset(r);
            for n in 0..self.rails[r].nodes() {
                f[off + RAIL_DOFS * n + 2] = -self.masses[off + RAIL_DOFS * n + 2] * g;
            }
        }
        f
    }
}

/// The hex8 of grid cell (i, j, l) with node numbering `id`.
fn hex(id: impl Fn(usize, usize, usize) -> usize, i: usize, j: usize, l: usize) -> [usize; 8] {
    [
        id(i, j, l),
        id(i + 1, j, l),
        id(i + 1, j + 1, l),
        id(i, j + 1, l),
        id(i, j, l + 1),
        id(i + 1, j, l + 1),
        id(i + 1, j + 1, l + 1),
        id(i, j + 1, l + 1),
    ]
}

/// Tributary area of grid node (ix, j) of a face spanning x indices [first, last] and the lateral grid `y`.
fn face_area(x: &[f64], y: &[f64], ix: usize, first: usize, last: usize, j: usize) -> f64 {
    let dx = if ix > first { 0.5 * (x[ix] - x[ix - 1]) } else { 0.0 }
        + if ix < last { 0.5 * (x[ix + 1] - x[ix]) } else { 0.0 };
    let dy =
        if j > 0 { 0.5 * (y[j] - y[j - 1]) } else { 0.0 } + if j + 1 < y.len() { 0.5 * (y[j + 1] - y[j]) } else { 0.0 };
    dx * dy
}

/// MemAvailable from /proc/meminfo [B], or 4 GiB where it cannot be read.
pub(crate) fn available_memory() -> f64 {
    std::fs::read_to_string("/proc/meminfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("MemAvailable:"))
                .and_then(|l| l.split_whitespace().nth(1).and_then(|v| v.parse::<f64>().ok()))
        })
        .map(|kb| kb * 1024.0)
        .unwrap_or(4.0 * 1024.0 * 1024.0 * 1024.0)
}
