//! A Python dict with an input file's tables as that file's TOML text, so the file's own
//! parser judges it: the same validation and the same error texts as a file.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};

/// What a dict's values may be.
const ALLOWED: &str = "allowed: bool, int, float, str, a list or tuple of those, a dict (a table), a NumPy array or scalar";

/// `dict` as TOML text; `what` names the input in errors ("scenario", "campaign").
pub fn toml_text(dict: &Bound<'_, PyDict>, what: &str) -> PyResult<String> {
    let table = table(dict, what)?;
    toml::to_string(&table)
        .map_err(|e| PyValueError::new_err(format!("{what}: has no TOML form: {e}")))
}

fn table(dict: &Bound<'_, PyDict>, at: &str) -> PyResult<toml::Table> {
    let mut table = toml::Table::new();
    for (key, value) in dict.iter() {
        let key: String = key.extract().map_err(|_| {
            PyValueError::new_err(format!(
                "{at}: the key {} is not a str; keys are field names",
                key.repr().map_or_else(|_| "?".into(), |r| r.to_string())
            ))
        })?;
        let field = format!("{at}.{key}");
        table.insert(key, toml_value(&value, &field)?);
    }
    Ok(table)
}

fn toml_value(obj: &Bound<'_, PyAny>, field: &str) -> PyResult<toml::Value> {
    // bool before int: Python's bool is an int.
    if let Ok(b) = obj.cast::<PyBool>() {
        return Ok(toml::Value::Boolean(b.is_true()));
    }
    if obj.is_instance_of::<PyInt>() {
        return obj.extract::<i64>().map(toml::Value::Integer).map_err(|_| {
            PyValueError::new_err(format!("{field}: {obj} does not fit a 64-bit integer"))
        });
    }
    if let Ok(f) = obj.cast::<PyFloat>() {
        return Ok(toml::Value::Float(f.value()));
    }
    if let Ok(s) = obj.cast::<PyString>() {
        return Ok(toml::Value::String(s.extract()?));
    }
    if let Ok(d) = obj.cast::<PyDict>() {
        return Ok(toml::Value::Table(table(d, field)?));
    }
    if obj.is_instance_of::<PyList>() || obj.is_instance_of::<PyTuple>() {
        let items = obj
            .try_iter()?
            .enumerate()
            .map(|(i, item)| toml_value(&item?, &format!("{field}[{i}]")))
            .collect::<PyResult<Vec<_>>>()?;
        return Ok(toml::Value::Array(items));
    }
    // NumPy arrays and scalars (numpy.int64 is no int): their Python values.
    if obj.hasattr("tolist")? && obj.hasattr("dtype")? {
        return toml_value(&obj.call_method0("tolist")?, field);
    }
    let kind = obj
        .get_type()
        .name()
        .map_or_else(|_| "?".to_string(), |n| n.to_string());
    let hint = if obj.is_none() {
        "; leave the key out for its default"
    } else {
        ""
    };
    Err(PyValueError::new_err(format!(
        "{field}: a {kind} has no TOML form{hint}; {ALLOWED}"
    )))
}
