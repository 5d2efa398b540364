//! flexarm's runtime library: links generated model crates to the plant, the paper's
//! controllers and the simulation engine. The CLI (`flexarm`), the reproduction and its plots
//! live in `runtime/cli`, so this library carries no clap, plotters or fonts.

pub mod catalog;
pub mod control;
pub mod dynamics;
pub mod model;
pub mod numerics;
pub mod scenario;
pub mod sim;

pub use flexarm_input as input;
pub use model::GeneratedModel;
