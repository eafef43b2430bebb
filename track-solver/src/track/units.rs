//! The track split into plate units for the substructured static solver ([`crate::substructure`]).
//!
//! A plate unit is a foundation plate with the slab units on it (their concrete, the isolation layer, cushions and
//! subgrade contacts between them). Units touch each other nowhere but through the two rails: plates and slabs are
//! separated by their gaps, and every fastener ties a rail node to one slab. So the interface is one rail node per
//! rail between consecutive units — the node nearest the middle between the last fastener of one unit and the first of
//! the next — and the rail nodes between two such cuts belong to the unit whose fasteners they carry.

use super::model::{Component, SlabTrack};
use crate::error::TrackError;
use crate::rail::RAIL_DOFS;

/// The unit of every degree of freedom of `track` (`None`: an interface rail node).
pub(crate) fn plate_units(track: &SlabTrack) -> Result<Vec<Option<usize>>, TrackError> {
    let per_plate = track.parameters.slabs_per_plate;
    let unit_of_node: Vec<usize> = track
        .component
        .iter()
        .map(|c| match *c {
            Component::Plate(j) => j,
            Component::Slab(k) => k / per_plate,
        })
        .collect();
    let units = unit_of_node.iter().max().map_or(0, |m| m + 1);
    let mut part: Vec<Option<usize>> = unit_of_node.iter().flat_map(|&u| [Some(u); 3]).collect();
    for r in 0..2 {
        let nodes = track.rails[r].nodes();
        // The range of rail nodes carried by each unit's fasteners.
        let mut carried = vec![(usize::MAX, 0usize); units];
        for link in track.fasteners.iter().filter(|l| l.rail == r) {
            let c = &mut carried[unit_of_node[link.slab_node]];
            *c = (c.0.min(link.rail_node), c.1.max(link.rail_node));
        }
        let mut unit_of_rail_node = vec![None; nodes];
        let mut start = 0;
        for u in 0..units {
            let end = if u + 1 < units {
                let (last, next) = (carried[u].1, carried[u + 1].0);
                if carried[u].0 == usize::MAX || carried[u + 1].0 == usize::MAX || next < last + 2 {
                    return Err(TrackError::Solver {
                        what: "splitting the track into plate units",
                        why: format!(
                            "rail {r} has no node between the fasteners of unit {u} (up to node {last}) and unit {} (from node {next})",
                            u + 1
                        ),
                    });
                }
                (last + next) / 2
            } else {
                nodes
            };
            unit_of_rail_node[start..end].iter_mut().for_each(|p| *p = Some(u));
            start = end + 1;
        }
        part.extend(unit_of_rail_node.iter().flat_map(|&p| [p; RAIL_DOFS]));
    }
    Ok(part)
}
