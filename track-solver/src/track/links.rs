//! The links of the slab-track model between its nodes — fasteners, the interfaces' node pairs and support nodes,
//! groove cushions — and the component each concrete node belongs to: plain data, built by [`super::model`] and
//! read by the step plan ([`super::step_plan`]) and the force passes.

/// A fastener link.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FastenerLink {
    /// Rail (0: y = +b, 1: y = −b).
    pub rail: usize,
    /// Rail node.
    pub rail_node: usize,
    /// Slab-top node.
    pub slab_node: usize,
}

/// Two concrete nodes facing each other across an interface (upper above lower), with the tributary area.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NodePair {
    /// Upper node (SCC bottom).
    pub upper: usize,
    /// Lower node (plate top).
    pub lower: usize,
    /// Tributary area [m²].
    pub area: f64,
}

/// A groove cushion spring between an SCC-bottom and a plate-top node.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CushionLink {
    /// Upper node (SCC bottom).
    pub upper: usize,
    /// Lower node (plate top).
    pub lower: usize,
    /// Stiffness, longitudinal and lateral each [N/m].
    pub stiffness: f64,
}

/// A plate-bottom node on the subgrade.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SupportNode {
    /// Node.
    pub node: usize,
    /// Tributary area [m²].
    pub area: f64,
}

/// Which component a concrete node belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Component {
    /// Slab unit `k` (slab and its SCC layer).
    Slab(usize),
    /// Foundation plate `j`.
    Plate(usize),
}
