//! flexarm's runtime: links generated model crates to evaluation, simulation and control.

pub mod eval;
pub mod model;
pub mod models;

pub use model::GeneratedModel;
