//! The CRTS III slab track of the paper (§2.1, Table 2): rails on fasteners, slabs with their bonded
//! self-compacting-concrete layer, the isolation layer, foundation plates with grooves and cushions, and the subgrade
//! with its heave.
//!
//! - [`params`]: the parameters, defaults with sources, validation;
//! - [`layout`]: where the components sit and the grids;
//! - [`model`]: the assembled model; [`links`]: its links between nodes;
//! - [`contact_law`]: the interfaces' per-contact laws (penalty, friction and its history), apart from any track;
//! - [`step_plan`]: how the explicit step shares out its work (contact groups, plate units, block order);
//! - [`forces`]: the model as a [`crate::integrator::Structure`] (contacts, friction, damping);
//! - [`contacts`]: the interface passes, plate by plate in parallel (`contact_step`: the per-contact laws, and all
//!   three in one pass for the explicit step; `unit_step`: that pass and the concrete in one parallel region);
//! - [`relaxation`]: the relaxation damping of the quasi-static runs, kept apart from the model;
//! - [`preload`]: the frost-heave preload, explicit and implicit ([`statics`]), with [`predictor`] for fine meshes;
//! - [`paper_probes`]: Positions A and B sampled at every substep;
//! - [`variants`]: the paper's no-frost case and Models A, B, C from the preload;
//! - [`run`]: the one public way to run a track — an immutable model, a saved state and a workspace apart, advanced
//!   over communication intervals.

pub mod contact_law;
mod contact_step;
pub mod contacts;
pub mod forces;
pub mod layout;
pub mod links;
mod low_rank;
pub mod model;
pub mod paper_probes;
pub mod params;
pub mod predictor;
pub mod preload;
pub mod probes;
pub mod relaxation;
pub mod run;
pub mod statics;
pub mod step_plan;
mod unit_step;
mod unit_team;
mod units;
pub mod variants;

pub use model::SlabTrack;
pub use params::TrackParameters;
pub use run::{TrackModel, TrackState};
