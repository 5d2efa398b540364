//! The parts of the `flexarm` command that are more than argument handling: a model's modes,
//! the paper reproduction (runs, claim metrics, report, figures) and the sweep campaigns.

pub mod metrics;
pub mod modes;
pub mod plots;
pub mod report;
pub mod reproduce;
pub mod sweep;
