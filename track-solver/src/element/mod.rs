//! Finite elements of the track model.

pub(crate) mod batch_plan;
pub mod box_batch;
pub mod box_kernel;
pub mod hex8;
pub mod reference;
pub(crate) mod row_avx2;
pub(crate) mod row_avx512;
