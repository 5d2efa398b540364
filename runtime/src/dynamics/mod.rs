//! The full plant and its joint-space reduction, on a generated model, and the links'
//! deflection from their modal coordinates.

pub mod batch;
pub mod impact;
pub mod joint_space;
pub mod modal_analysis;
pub mod plant;
