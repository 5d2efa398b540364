//! The models checked in under `models/`, by name: written by `cargo xtask regenerate`, so a
//! new model file is registered by regenerating alone.

mod generated;

pub use generated::*;
