//! Structured hexahedral block meshes: the building block of the slab, SCC and foundation-plate layers.

use crate::error::TrackError;

/// Nodes and hex8 connectivity.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Mesh {
    /// Node coordinates [m].
    pub nodes: Vec<[f64; 3]>,
    /// Elements (node indices, in the order of [`crate::element::hex8`]).
    pub elements: Vec<[usize; 8]>,
}

impl Mesh {
    /// A box from `origin` with edge lengths `size` [m], divided into `divisions` elements per direction.
    pub fn block(origin: [f64; 3], size: [f64; 3], divisions: [usize; 3]) -> Result<Self, TrackError> {
        for k in 0..3 {
            if !(size[k].is_finite() && size[k] > 0.0) {
                return Err(TrackError::InvalidParameter {
                    name: "block edge length [m]",
                    value: size[k],
                    range: "finite and > 0",
                });
            }
            if divisions[k] == 0 {
                return Err(TrackError::InvalidParameter {
                    name: "block divisions",
                    value: 0.0,
                    range: "≥ 1 per direction",
                });
            }
        }
        let [nx, ny, nz] = divisions;
        let id = |i: usize, j: usize, k: usize| (k * (ny + 1) + j) * (nx + 1) + i;
        let mut nodes = Vec::with_capacity((nx + 1) * (ny + 1) * (nz + 1));
        for k in 0..=nz {
            for j in 0..=ny {
                for i in 0..=nx {
                    nodes.push([
                        origin[0] + size[0] * i as f64 / nx as f64,
                        origin[1] + size[1] * j as f64 / ny as f64,
                        origin[2] + size[2] * k as f64 / nz as f64,
                    ]);
                }
            }
        }
        let mut elements = Vec::with_capacity(nx * ny * nz);
        for k in 0..nz {
            for j in 0..ny {
                for i in 0..nx {
                    elements.push([
                        id(i, j, k),
                        id(i + 1, j, k),
                        id(i + 1, j + 1, k),
                        id(i, j + 1, k),
                        id(i, j, k + 1),
                        id(i + 1, j, k + 1),
                        id(i + 1, j + 1, k + 1),
                        id(i, j + 1, k + 1),
                    ]);
                }
            }
        }
        Ok(Self { nodes, elements })
    }
}
