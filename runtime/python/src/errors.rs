//! Rust errors as Python exceptions: bad input is a `ValueError` with the CLI's text (file,
//! field, what is allowed); a run that fails is a `flexarm.SimulationError`.

use flexarm::input::InputError;
use flexarm::sim::engine::SimError;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::PyErr;

pyo3::create_exception!(
    flexarm,
    SimulationError,
    PyRuntimeError,
    "A run that started and failed: it diverged, or an output could not be written."
);

/// Where an input came from: a file, or a Python object whose TOML text has no lines to name.
#[derive(Copy, Clone, Debug, PartialEq)]
pub enum Origin {
    /// A file the user wrote: its line numbers mean something.
    File,
    /// A dict made into TOML here: its line numbers would not.
    Dict,
}

/// A bad input as a `ValueError`.
pub fn input(mut e: InputError, origin: Origin) -> PyErr {
    if origin == Origin::Dict {
        e.line = None;
    }
    PyValueError::new_err(e.to_string())
}

/// A run's error: bad input (as the CLI's exit code 2) is a `ValueError`, a failed run (exit
/// code 1) a `SimulationError`.
pub fn run(e: SimError, origin: Origin, file: &str) -> PyErr {
    match e {
        SimError::Input(i) => input(i, origin),
        e @ SimError::Mismatch { .. } => PyValueError::new_err(e.to_string()),
        e => SimulationError::new_err(format!("{file}: {e}")),
    }
}
