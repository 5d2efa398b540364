//! The parts of the `flexarm` command that are more than argument handling: the paper
//! reproduction (runs, claim metrics, report, figures) and the sweep campaigns.

pub mod metrics;
pub mod plots;
pub mod report;
pub mod reproduce;
pub mod sweep;
