//! flexarm's runtime: links generated model crates to evaluation, simulation and control.

pub mod cholesky;
pub mod closed_loop;
pub mod control;
pub mod eval;
pub mod input_file;
pub mod integrator;
pub mod joint_space;
pub mod model;
pub mod models;
pub mod plant;
pub mod plots;
pub mod reproduce;
pub mod riccati;
pub mod scenario;
pub mod simulate;
pub mod tracking_differentiator;

pub use model::GeneratedModel;
