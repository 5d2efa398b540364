//! flexarm's dynamics generator: model file → symbolic Lagrangian → flat Rust.
//!
//! [`model`] reads the file, [`dynamics`] derives the matrices on the hash-consed
//! [`expr`] store, [`cse`] lowers them to shared binary operations and [`emit`] writes
//! the crate; [`listing`] renders the expressions for snapshot review; [`registry`] names
//! the checked-in models and writes the registry crate that lists them.

pub mod cse;
pub mod dynamics;
pub mod emit;
pub mod expr;
pub mod listing;
pub mod mode_convergence;
pub mod model;
pub mod modes;
pub mod quadrature;
pub mod registry;

pub use dynamics::Dynamics;
pub use emit::GeneratedCrate;
pub use model::{Model, ModelError};

/// The mode-count check of a model and its generated `src/mode_convergence.rs`.
pub fn mode_convergence(model: &Model, source: &str) -> (mode_convergence::Convergence, String) {
    let c = mode_convergence::Convergence::of(model);
    let file = emit::mode_convergence_file(&c, source);
    (c, file)
}

/// Derives and emits the crate of a model; `source` is the model path written in headers.
pub fn generate(model: &Model, source: &str) -> (Dynamics, GeneratedCrate) {
    let dynamics = Dynamics::derive(model);
    let krate = emit::generate_crate(model, &dynamics, source);
    (dynamics, krate)
}
