//! A Python dict with an input file's tables as that file's TOML text, so the file's own
//! parser judges it: the same validation and the same error texts as a file.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};

/// What a dict's values may be.
const ALLOWED: &str = "allowed: bool, int, float, str, a list or tuple of those, a dict (a table), a NumPy array or scalar";

/// How deep tables and arrays may nest (an input file's are 3 or 4 deep); deeper is refused,
/// which also stops a dict or list that contains itself.
const MAX_DEPTH: usize = 32;

/// `dict` as TOML text; `what` names the input in errors ("scenario", "campaign").
pub fn toml_text(dict: &Bound<'_, PyDict>, what: &str) -> PyResult<String> {
    let table = table(dict, what, 0)?;
    toml::to_string(&table)
        .map_err(|e| PyValueError::new_err(format!("{what}: has no TOML form: {e}")))
}

fn table(dict: &Bound<'_, PyDict>, at: &str, depth: usize) -> PyResult<toml::Table> {
    let mut table = toml::Table::new();
    for (key, value) in dict.iter() {
        let shown = key.repr().map_or_else(|_| "?".into(), |r| r.to_string());
        if !key.is_instance_of::<PyString>() {
            return Err(PyValueError::new_err(format!(
                "{at}: the key {shown} is not a str; keys are field names"
            )));
        }
        let key: String = key.extract().map_err(|_| {
            PyValueError::new_err(format!("{at}: the key {shown} is not valid Unicode text"))
        })?;
        if key.is_empty() {
            return Err(PyValueError::new_err(format!(
                "{at}: an empty key; keys are field names"
            )));
        }
        let field = format!("{at}.{key}");
        table.insert(key, toml_value(&value, &field, depth + 1)?);
    }
    Ok(table)
}

/// "a" or "an" before a type's name.
fn article(word: &str) -> &'static str {
    if word.starts_with(['a', 'e', 'i', 'o', 'u']) {
        "an"
    } else {
        "a"
    }
}

fn toml_value(obj: &Bound<'_, PyAny>, field: &str, depth: usize) -> PyResult<toml::Value> {
    if depth > MAX_DEPTH {
        return Err(PyValueError::new_err(format!(
            "{field}: nested more than {MAX_DEPTH} deep (a dict or list that contains itself?)"
        )));
    }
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
        return s.extract().map(toml::Value::String).map_err(|_| {
            PyValueError::new_err(format!("{field}: a str that is not valid Unicode text"))
        });
    }
    if let Ok(d) = obj.cast::<PyDict>() {
        return Ok(toml::Value::Table(table(d, field, depth)?));
    }
    if obj.is_instance_of::<PyList>() || obj.is_instance_of::<PyTuple>() {
        let items = obj
            .try_iter()?
            .enumerate()
            .map(|(i, item)| toml_value(&item?, &format!("{field}[{i}]"), depth + 1))
            .collect::<PyResult<Vec<_>>>()?;
        return Ok(toml::Value::Array(items));
    }
    // NumPy arrays and scalars (numpy.int64 is no int): their Python values.
    if obj.hasattr("tolist")? && obj.hasattr("dtype")? {
        return toml_value(&obj.call_method0("tolist")?, field, depth + 1);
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
        "{field}: {} {kind} has no TOML form{hint}; {ALLOWED}",
        article(&kind)
    )))
}
