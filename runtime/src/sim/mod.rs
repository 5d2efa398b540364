//! The simulation engine: a run configuration, a driver choosing the torques, the sampled
//! loop on the full plant and its outputs.

pub mod closed_loop;
pub mod conservation;
pub mod engine;
pub mod events;
pub mod open_loop;
pub mod output;
pub mod sensors;
pub mod vibration;
