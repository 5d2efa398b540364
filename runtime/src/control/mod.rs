//! The paper's controllers (§III, with docs/model.md §4–5): payload estimation, the
//! RBF-compensated sliding-mode slow controller and the gain-scheduled LQR fast controller,
//! composed into one sampled closed loop on the desired path.

pub mod composite;
pub mod design;
pub mod path;
pub mod payload_estimator;
pub mod rbf_network;
pub mod settings;
pub mod tracking_differentiator;

pub use composite::{CompositeController, Diagnostics};
pub use settings::ControllerSettings;
