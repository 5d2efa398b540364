//! The paper's controllers (§III, with MODEL.md §4–5): payload estimation, the RBF-compensated
//! sliding-mode slow controller and the gain-scheduled LQR fast controller, composed into one
//! sampled closed loop.

pub mod composite;
pub mod path;
pub mod payload_estimator;
pub mod rbf_network;
pub mod reference;
pub mod startup;

pub use composite::{CompositeController, ControllerSettings, Diagnostics};
