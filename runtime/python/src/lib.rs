//! `flexarm._native`, the Python package's compiled module (PyO3, the stable ABI of CPython ≥
//! 3.9): the registered models' generated dynamics over NumPy arrays, and `simulate`,
//! `reproduce` and `sweep` as the command line runs them. The package `flexarm`
//! (python/flexarm) wraps the runs' results in Python types.
//!
//! Built by maturin with the `python` feature; without it the crate is empty, so
//! `cargo test --workspace` builds no PyO3 and needs no Python.
#![cfg(feature = "python")]

mod arrays;
mod errors;
mod model;
mod runs;
mod scenario_dict;

use pyo3::prelude::*;

/// The compiled module: the `Model` class, the model names and the runs.
#[pymodule]
#[pyo3(name = "_native")]
fn native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add(
        "SimulationError",
        m.py().get_type::<errors::SimulationError>(),
    )?;
    m.add_class::<model::Model>()?;
    m.add_function(wrap_pyfunction!(models, m)?)?;
    m.add_function(wrap_pyfunction!(runs::simulate, m)?)?;
    m.add_function(wrap_pyfunction!(runs::reproduce, m)?)?;
    m.add_function(wrap_pyfunction!(runs::sweep, m)?)?;
    m.add("SOURCE_TREE", concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))?;
    Ok(())
}

/// The names of the registered models (the model files under models/), as `Model` takes them.
#[pyfunction]
fn models() -> Vec<&'static str> {
    flexarm_registry::NAMES.to_vec()
}
