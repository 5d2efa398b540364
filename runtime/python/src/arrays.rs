//! NumPy arguments in, NumPy arrays out: a state argument is one N-vector or a (K, N) batch of
//! float64 (anything `numpy.asarray(x, float64, "C")` makes one of; a float64 array in another order or misaligned is copied), checked for shape and finite
//! values with errors naming the argument; results move into NumPy without a copy.

use numpy::ndarray::{ArrayD, IxDyn};
use numpy::{
    IntoPyArray, PyArrayDescrMethods, PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn,
    PyUntypedArray, PyUntypedArrayMethods,
};
use pyo3::exceptions::{PyMemoryError, PyValueError};
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;

/// A checked vector argument: one vector, or K of them.
pub struct Vectors<'py> {
    array: PyReadonlyArrayDyn<'py, f64>,
    /// K for a (K, n) batch, None for one n-vector.
    pub batch: Option<usize>,
}

impl Vectors<'_> {
    /// The values, row-major (K·n of them).
    pub fn values(&self) -> &[f64] {
        self.array
            .as_slice()
            .expect("made C-contiguous when it was read")
    }

    /// The number of vectors (1 for one).
    pub fn count(&self) -> usize {
        self.batch.unwrap_or(1)
    }
}

/// What a vector argument holds: its length and the names of its entries.
#[derive(Copy, Clone)]
pub struct Expected<'a> {
    /// The argument's name.
    pub arg: &'static str,
    /// Entries per vector.
    pub len: usize,
    /// What they are, for messages (the coordinate names, or the joints).
    pub names: &'a [&'a str],
    /// The model, for messages.
    pub model: &'a str,
}

/// The `numpy` module, imported once.
pub fn numpy(py: Python<'_>) -> PyResult<&Bound<'_, PyModule>> {
    static NUMPY: PyOnceLock<Py<PyModule>> = PyOnceLock::new();
    NUMPY
        .get_or_try_init(py, || py.import("numpy").map(Bound::unbind))
        .map(|m| m.bind(py))
}

fn shape_text(shape: &[usize]) -> String {
    match shape {
        [n] => format!("({n},)"),
        _ => format!(
            "({})",
            shape
                .iter()
                .map(usize::to_string)
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// Reads `obj` as one vector or a batch of `expected.len` values, every one finite.
pub fn vectors<'py>(obj: &Bound<'py, PyAny>, expected: Expected<'_>) -> PyResult<Vectors<'py>> {
    let py = obj.py();
    let n = expected.len;
    let wanted = || {
        format!(
            "{}: model {} needs shape ({n},) or (K, {n}) of numbers ({})",
            expected.arg,
            expected.model,
            expected.names.join(", ")
        )
    };
    if obj.is_none() {
        return Err(PyValueError::new_err(format!("{}, got None", wanted())));
    }
    // Arrays of another dtype convert only from numbers (not bool, complex, text, times).
    if let Ok(other) = obj.cast::<PyUntypedArray>() {
        let dtype = other.dtype();
        if !matches!(dtype.kind(), b'f' | b'i' | b'u' | b'O') {
            return Err(PyValueError::new_err(format!(
                "{}, got an array of dtype {}",
                wanted(),
                dtype.str()?
            )));
        }
    }
    let converted = match obj.cast::<PyArrayDyn<f64>>() {
        Ok(a) if a.is_c_contiguous() && a.data().is_aligned() => Ok(a.clone().into_any()),
        // A float64 array in another order or misaligned (asarray would keep the latter).
        Ok(_) => numpy(py)?.call_method1("require", (obj, "float64", "CA")),
        // Anything else: a new array, which NumPy allocates aligned.
        Err(_) => numpy(py)?.call_method1("asarray", (obj, "float64", "C")),
    };
    let array = converted
        .and_then(|a| Ok(a.cast_into::<PyArrayDyn<f64>>()?))
        .map_err(|e| {
            let kind = obj
                .get_type()
                .name()
                .map_or_else(|_| "?".to_string(), |n| n.to_string());
            PyValueError::new_err(format!("{}, got a {kind} that is not: {e}", wanted()))
        })?;
    let batch = match *array.shape() {
        [m] if m == n => None,
        [k, m] if m == n => Some(k),
        ref other => {
            return Err(PyValueError::new_err(format!(
                "{}, got shape {}",
                wanted(),
                shape_text(other)
            )))
        }
    };
    let array = array
        .try_readonly()
        .map_err(|e| PyValueError::new_err(format!("{}: cannot be read: {e}", expected.arg)))?;
    let v = Vectors { array, batch };
    if let Some(i) = v.values().iter().position(|x| !x.is_finite()) {
        let (state, entry) = (i / n, i % n);
        let at = match batch {
            Some(_) => format!("[{state}, {entry}]"),
            None => format!("[{entry}]"),
        };
        return Err(PyValueError::new_err(format!(
            "{}{at} ({}) must be finite, got {}",
            expected.arg,
            expected.names[entry],
            v.values()[i]
        )));
    }
    Ok(v)
}

/// Checks that `other` has as many vectors, and one or a batch alike, as `first`.
pub fn same_count(first: &Vectors<'_>, other: &Vectors<'_>, arg: &str, like: &str) -> PyResult<()> {
    if first.batch == other.batch {
        return Ok(());
    }
    let text = |b: Option<usize>| b.map_or("one vector".to_string(), |k| format!("{k} vectors"));
    Err(PyValueError::new_err(format!(
        "{arg}: give one per {like} ({}), got {}",
        text(first.batch),
        text(other.batch)
    )))
}

/// A payload mass argument: None, or a finite number ≥ 0 (kg).
pub fn payload(obj: Option<&Bound<'_, PyAny>>) -> PyResult<Option<f64>> {
    let Some(obj) = obj.filter(|o| !o.is_none()) else {
        return Ok(None);
    };
    match obj.extract::<f64>() {
        Ok(m) if m.is_finite() && m >= 0.0 => Ok(Some(m)),
        Ok(m) => Err(PyValueError::new_err(format!(
            "payload: must be a finite mass >= 0 kg, got {m}"
        ))),
        Err(_) => Err(PyValueError::new_err(format!(
            "payload: must be a finite mass >= 0 kg (a number), got {}",
            obj.repr().map_or_else(|_| "?".into(), |r| r.to_string())
        ))),
    }
}

/// A payload mass argument that must be given: a finite number ≥ 0 (kg).
pub fn required_payload(obj: &Bound<'_, PyAny>) -> PyResult<f64> {
    payload(Some(obj))?
        .ok_or_else(|| PyValueError::new_err("payload: must be a finite mass >= 0 kg, got None"))
}

/// `len` zeros, or a `MemoryError` when they do not fit (where `vec!` would abort the process).
pub fn zeros(len: usize) -> PyResult<Vec<f64>> {
    if len == 0 {
        return Ok(Vec::new());
    }
    let too_big = || {
        PyMemoryError::new_err(format!(
            "the result needs {len} numbers ({:.3} GB), more than can be allocated",
            len as f64 * 8e-9
        ))
    };
    let layout = std::alloc::Layout::array::<f64>(len).map_err(|_| too_big())?;
    // SAFETY: a non-zero size; zeroed memory is a valid f64 array; a Vec may own an allocation
    // of the global allocator made with its element's layout and capacity.
    unsafe {
        let ptr = std::alloc::alloc_zeroed(layout).cast::<f64>();
        if ptr.is_null() {
            return Err(too_big());
        }
        Ok(Vec::from_raw_parts(ptr, len, len))
    }
}

/// `data` as an array of shape (K, per…) for a batch, (per…) for one.
pub fn array<'py>(
    py: Python<'py>,
    batch: Option<usize>,
    per: &[usize],
    data: Vec<f64>,
) -> Bound<'py, PyAny> {
    let mut shape = Vec::with_capacity(per.len() + 1);
    shape.extend(batch);
    shape.extend_from_slice(per);
    ArrayD::from_shape_vec(IxDyn(&shape), data)
        .expect("the buffer was sized from the shape")
        .into_pyarray(py)
        .into_any()
}
