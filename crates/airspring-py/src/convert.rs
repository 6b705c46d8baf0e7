//! Values across the boundary: Python values as keys' values and back, JSON as
//! Python objects, f64 columns as bytes numpy reads without a copy, names.

use airspring::params::{KeyValue, Named};
use airspring::table::{Cell, ResultTable};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyByteArray, PyDict, PyFloat, PyInt, PyList, PyString};
use pyo3::IntoPyObjectExt;

use crate::errors::{ArgumentTypeError, InputError};

/// A Python value as a key's value: `bool`, a number, `str`, or `None` (unset).
pub(crate) fn key_value(key: &str, v: &Bound<'_, PyAny>) -> PyResult<KeyValue> {
    if v.is_none() {
        Ok(KeyValue::Unset)
    } else if v.is_instance_of::<PyBool>() {
        Ok(KeyValue::Bool(v.extract()?))
    } else if v.is_instance_of::<PyString>() {
        Ok(KeyValue::Text(v.extract()?))
    } else if v.is_instance_of::<PyFloat>() || v.is_instance_of::<PyInt>() {
        // An int too large for a float is refused here, not rounded.
        v.extract::<f64>()
            .map(KeyValue::Number)
            .map_err(|_| InputError::new_err(format!("{key} = {v}: not representable as a number")))
    } else {
        let kind = v.get_type().name()?;
        Err(ArgumentTypeError::new_err(format!(
            "{key}: a value must be a number, True/False, a name (str) or None, not {kind} ({})",
            v.repr()?
        )))
    }
}

pub(crate) fn to_python(py: Python<'_>, v: KeyValue) -> PyResult<Py<PyAny>> {
    match v {
        KeyValue::Number(x) => x.into_py_any(py),
        KeyValue::Bool(b) => b.into_py_any(py),
        KeyValue::Text(s) => s.into_py_any(py),
        KeyValue::Unset => Ok(py.None()),
    }
}

/// A serde JSON value as the Python object `json.loads` would give.
pub(crate) fn json_to_python(py: Python<'_>, v: &serde_json::Value) -> PyResult<Py<PyAny>> {
    use serde_json::Value;
    match v {
        Value::Null => Ok(py.None()),
        Value::Bool(b) => b.into_py_any(py),
        Value::Number(n) => match n.as_u64() {
            Some(u) => u.into_py_any(py),
            None => match n.as_i64() {
                Some(i) => i.into_py_any(py),
                None => n.as_f64().unwrap_or(f64::NAN).into_py_any(py),
            },
        },
        Value::String(s) => s.into_py_any(py),
        Value::Array(a) => {
            let l = PyList::empty(py);
            for x in a {
                l.append(json_to_python(py, x)?)?;
            }
            Ok(l.into_any().unbind())
        }
        Value::Object(o) => {
            let d = PyDict::new(py);
            for (k, x) in o {
                d.set_item(k, json_to_python(py, x)?)?;
            }
            Ok(d.into_any().unbind())
        }
    }
}

/// Little-endian f64s in a `bytearray`: `numpy.frombuffer` reads it without a copy,
/// and the array is writable.
pub(crate) fn f64_bytes<'py>(py: Python<'py>, values: &[f64]) -> PyResult<Bound<'py, PyByteArray>> {
    PyByteArray::new_with(py, values.len() * 8, |buf| {
        for (chunk, v) in buf.chunks_exact_mut(8).zip(values) {
            chunk.copy_from_slice(&v.to_le_bytes());
        }
        Ok(())
    })
}

/// A library result table as `{column: values}` in its column order: numbers as
/// f64 bytes (NaN for an empty cell), counts as ints, flags as bools, names as
/// str. A column's kind is its first filled cell's (a column of none: numbers).
pub(crate) fn table_dict<'py>(
    py: Python<'py>,
    table: &ResultTable,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (j, column) in table.columns.iter().enumerate() {
        let cells = || table.rows.iter().map(move |r| &r[j]);
        match cells().find(|c| !matches!(c, Cell::Empty)) {
            Some(Cell::Text(_)) => {
                d.set_item(column.name, cells().map(Cell::csv).collect::<Vec<_>>())?
            }
            Some(Cell::Count(_)) => d.set_item(
                column.name,
                cells()
                    .map(|c| match c {
                        Cell::Count(n) => *n,
                        _ => 0,
                    })
                    .collect::<Vec<u64>>(),
            )?,
            Some(Cell::Flag(_)) => d.set_item(
                column.name,
                cells()
                    .map(|c| matches!(c, Cell::Flag(true)))
                    .collect::<Vec<bool>>(),
            )?,
            _ => d.set_item(
                column.name,
                f64_bytes(
                    py,
                    &cells()
                        .map(|c| c.number().unwrap_or(f64::NAN))
                        .collect::<Vec<f64>>(),
                )?,
            )?,
        }
    }
    Ok(d)
}

pub(crate) fn named<T: Named>(name: &str, what: &str) -> PyResult<T> {
    T::from_name(name).ok_or_else(|| {
        InputError::new_err(format!(
            "{what} = {name:?}: unknown {} (known: {})",
            T::WHAT,
            T::names()
        ))
    })
}
