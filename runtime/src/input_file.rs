//! Scenario files are read with the workspace's located-error TOML reader (`flexarm-input`,
//! shared with the model files of `flexarm-codegen`).

pub use flexarm_input::{number, InputError, Source};
