//! The models checked in under `models/`, by name: written by `cargo xtask regenerate`, so a
//! new model file is registered by regenerating alone.

mod generated;

pub use generated::*;

use flexarm::catalog::AnyModel;
use flexarm::scenario::Scenario;
use flexarm::sim::engine::{Outcome, Progress, SimError};

/// The registered model called `name` (a model file's stem).
pub fn find(name: &str) -> Option<&'static dyn AnyModel> {
    MODELS.iter().copied().find(|m| m.name() == name)
}

/// Why `name` is not a registered model, with the list of those that are.
pub fn unknown(name: &str) -> String {
    format!(
        "unknown model {name:?}; allowed (models/*.toml, registered by cargo xtask regenerate): {}",
        NAMES.join(", ")
    )
}

/// Runs a scenario on the registered model it names.
pub fn run_scenario(sc: &Scenario, progress: Progress) -> Result<Outcome, SimError> {
    let model = find(&sc.model).ok_or_else(|| sc.error("model", unknown(&sc.model)))?;
    let config = sc.run_config(&model.shape(), model.coordinates(), model)?;
    model.run(&config, progress)
}
