//! flexarm's runtime: links generated model crates to evaluation, simulation and control.

pub mod cholesky;
pub mod eval;
pub mod input_file;
pub mod integrator;
pub mod joint_space;
pub mod model;
pub mod models;
pub mod plant;
pub mod scenario;
pub mod simulate;

pub use model::GeneratedModel;
