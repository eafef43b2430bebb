//! Where the components sit, and the grids the mesh is built on.
//!
//! x runs along the track from 0 to the model length, y laterally (0 on the track centre line), z up from the
//! undeformed subgrade surface. The pattern repeats every slab period P = slab length + gap: slab k spans
//! [k·P + g/2, (k+1)·P − g/2], foundation plate j spans the slabs j·n … (j+1)·n − 1 (n slabs per plate) and ends at
//! their outer ends, so plate joints lie under slab gaps. Fasteners sit at the slab ends' offset
//! e = (slab length − (m−1)·spacing)/2 and then every spacing (m = P/spacing per slab), which keeps the spacing uniform
//! across the slab gaps (paper geometry: e = 0.28 m, m = 9).
//!
//! Grids: every segment between breakpoints (slab ends, fasteners) is divided into the fewest equal elements no
//! longer than the target (spacing / elements per bay along x, the lateral size along y); the rail's grid has its own,
//! finer, target and shares the fastener positions with the slab grid.

use super::params::TrackParameters;

/// The longitudinal and lateral layout of the components.
#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    /// Model length [m].
    pub length: f64,
    /// Slab extents along x [m].
    pub slabs: Vec<(f64, f64)>,
    /// Foundation-plate extents along x [m].
    pub plates: Vec<(f64, f64)>,
    /// Fastener positions along x [m].
    pub fasteners: Vec<f64>,
    /// Groove centres along x [m] (two per slab, at its quarter points).
    pub grooves: Vec<f64>,
    /// Concrete grid along x [m] (covering the model; each slab and plate uses the nodes in its extent).
    pub x: Vec<f64>,
    /// Lateral grid of the slab and SCC [m].
    pub slab_y: Vec<f64>,
    /// Lateral grid of the foundation plate [m] (the slab grid plus the plate's outer strips).
    pub plate_y: Vec<f64>,
    /// Vertical grid: subgrade surface, plate top (= SCC bottom), SCC top, slab top, with the layer divisions [m].
    pub plate_z: Vec<f64>,
    /// Vertical grid of the slab unit (SCC bottom to slab top) [m].
    pub slab_z: Vec<f64>,
    /// Number of SCC element layers (the lower ones of `slab_z`).
    pub scc_layers: usize,
    /// Rail grid along x [m].
    pub rail_x: Vec<f64>,
}

/// Divide [a, b] into the fewest equal parts no longer than `target`, pushing the points after a.
fn divide(points: &mut Vec<f64>, a: f64, b: f64, target: f64) {
    let parts = (((b - a) / target) - 1e-9).ceil().max(1.0) as usize;
    for i in 1..=parts {
        points.push(if i == parts { b } else { a + (b - a) * i as f64 / parts as f64 });
    }
}

/// A grid through the sorted breakpoints (duplicates within 1e-9 m merged).
fn grid(breakpoints: &[f64], target: f64) -> Vec<f64> {
    let mut b: Vec<f64> = breakpoints.to_vec();
    b.sort_by(f64::total_cmp);
    b.dedup_by(|a, c| (*a - *c).abs() < 1e-9);
    let mut points = vec![b[0]];
    for w in b.windows(2) {
        divide(&mut points, w[0], w[1], target);
    }
    points
}

impl Layout {
    /// The layout of validated parameters.
    pub fn new(p: &TrackParameters) -> Self {
        let period = p.slab_period();
        let per_plate = p.slabs_per_plate;
        let slab_count = p.plates() * per_plate;
        let length = p.model_length();
        let half_gap = 0.5 * p.slab_gap;
        let slabs: Vec<(f64, f64)> = (0..slab_count)
            .map(|k| (k as f64 * period + half_gap, k as f64 * period + half_gap + p.slab.length))
            .collect();
        let plates: Vec<(f64, f64)> =
            (0..p.plates()).map(|j| (slabs[j * per_plate].0, slabs[(j + 1) * per_plate - 1].1)).collect();
        let per_slab = (period / p.fastener.spacing).round() as usize;
        let offset = 0.5 * (p.slab.length - (per_slab - 1) as f64 * p.fastener.spacing);
        let fasteners: Vec<f64> = slabs
            .iter()
            .flat_map(|s| (0..per_slab).map(move |i| s.0 + offset + i as f64 * p.fastener.spacing))
            .collect();
        let grooves: Vec<f64> =
            slabs.iter().flat_map(|s| [s.0 + 0.25 * p.slab.length, s.0 + 0.75 * p.slab.length]).collect();
        let mut breaks = vec![0.0, length];
        breaks.extend(slabs.iter().flat_map(|s| [s.0, s.1]));
        breaks.extend(&fasteners);
        let x = grid(&breaks, p.fastener.spacing / p.mesh.elements_per_bay as f64);
        let mut rail_breaks = vec![0.0, length];
        rail_breaks.extend(&fasteners);
        let rail_x = grid(&rail_breaks, p.fastener.spacing / p.mesh.rail_elements_per_bay as f64);
        let (ws, wp, b) = (0.5 * p.slab.width, 0.5 * p.plate.width, p.rail_half_spacing);
        let slab_y = grid(&[-ws, -b, 0.0, b, ws], p.mesh.lateral_size);
        let plate_y = grid(&[-wp, -ws, -b, 0.0, b, ws, wp], p.mesh.lateral_size);
        let [ls, lc, lp] = p.mesh.layers;
        let layers =
            |a: f64, depth: f64, n: usize| -> Vec<f64> { (0..=n).map(|i| a + depth * i as f64 / n as f64).collect() };
        let plate_z = layers(0.0, p.plate.depth, lp);
        let mut slab_z = layers(p.plate.depth, p.scc.depth, lc);
        slab_z.extend(layers(p.plate.depth + p.scc.depth, p.slab.depth, ls).into_iter().skip(1));
        Self { length, slabs, plates, fasteners, grooves, x, slab_y, plate_y, plate_z, slab_z, scc_layers: lc, rail_x }
    }

    /// Height of the slab top above the undeformed subgrade surface [m].
    pub fn slab_top(&self) -> f64 {
        *self.slab_z.last().unwrap_or(&0.0)
    }

    /// Indices of the concrete grid's x in [a, b].
    pub fn x_range(&self, a: f64, b: f64) -> std::ops::RangeInclusive<usize> {
        let first = self.x.partition_point(|&x| x < a - 1e-9);
        let last = self.x.partition_point(|&x| x <= b + 1e-9) - 1;
        first..=last
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The paper geometry: 22 slabs on 11 plates over 124.74 m, nine fasteners per slab at 0.63 m including across
    /// the slab gaps, fastener and slab-end positions on the grid, grids no coarser than their targets.
    #[test]
    fn paper_layout_repeats_with_uniform_fastener_spacing() {
        let p = TrackParameters::default();
        let l = Layout::new(&p);
        assert_eq!((l.slabs.len(), l.plates.len(), l.fasteners.len()), (22, 11, 198));
        assert!((l.length - 124.74).abs() < 1e-9);
        assert!(l.fasteners.windows(2).all(|w| (w[1] - w[0] - 0.63).abs() < 1e-9));
        assert!((l.fasteners[0] - (0.035 + 0.28)).abs() < 1e-12);
        for x in l.fasteners.iter().chain(l.slabs.iter().flat_map(|s| [&s.0, &s.1])) {
            assert!(l.x.iter().any(|g| (g - x).abs() < 1e-9), "{x} on the grid");
        }
        for f in &l.fasteners {
            assert!(l.rail_x.iter().any(|g| (g - f).abs() < 1e-9));
        }
        assert!(l.x.windows(2).all(|w| w[1] - w[0] <= 0.315 + 1e-9 && w[1] > w[0]));
        assert!(l.rail_x.windows(2).all(|w| w[1] - w[0] <= 0.1575 + 1e-9));
        assert!((l.plates[0].1 - l.plates[0].0 - 11.27).abs() < 1e-9);
        assert!((l.slab_top() - 0.41).abs() < 1e-12);
        assert!(l.plate_y.len() > l.slab_y.len() && l.slab_y.contains(&0.7465));
    }
}
