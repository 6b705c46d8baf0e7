//! Case studies: many cases of one base set, each run once.

use airspring::analysis::study::{RunMetric, Study};
use airspring::params::{dotted, KeyValue, Parameters};
use pyo3::prelude::*;
use pyo3::types::{PyByteArray, PyList};

use crate::convert::{f64_bytes, key_value, named};
use crate::errors::{key_error, InputError};
use crate::interrupt::interruptible;
use crate::parameters::NativeParameters;

/// Evaluates cases: `base` with `keys` set to each case's values (`columns[k][i]` is
/// key k of case i), each run once, recording `metrics`. Returns the metrics as f64
/// bytes (case-major; NaN where a case failed or the report has no value) and, per
/// case, `None` or its error message. Raises only for what no case could run with
/// (an unknown key or metric, ragged columns).
#[pyfunction]
#[pyo3(signature = (params, keys, columns, metrics, threads=None, progress=None))]
pub(crate) fn evaluate_cases<'py>(
    py: Python<'py>,
    params: &NativeParameters,
    keys: Vec<String>,
    columns: Vec<Bound<'py, PyList>>,
    metrics: Vec<String>,
    threads: Option<usize>,
    progress: Option<Bound<'py, PyAny>>,
) -> PyResult<(Bound<'py, PyByteArray>, Vec<Option<String>>)> {
    if keys.len() != columns.len() {
        return Err(InputError::new_err(format!(
            "{} keys but {} columns",
            keys.len(),
            columns.len()
        )));
    }
    let known = dotted::keys();
    for k in &keys {
        if !known.contains(k) {
            // The library's message, with its suggestion.
            return Err(key_error(
                Parameters::thesis().get_key(k).expect_err("not a key"),
            ));
        }
    }
    let metrics: Vec<RunMetric> = metrics
        .iter()
        .map(|m| named::<RunMetric>(m, "metrics"))
        .collect::<PyResult<_>>()?;
    let n = columns.first().map_or(0, |c| c.len());
    if let Some((k, c)) = keys.iter().zip(&columns).find(|(_, c)| c.len() != n) {
        return Err(InputError::new_err(format!(
            "column {k} has {} values, the first {n}",
            c.len()
        )));
    }
    let mut cases: Vec<Vec<KeyValue>> = vec![Vec::with_capacity(keys.len()); n];
    for (k, c) in keys.iter().zip(&columns) {
        for (case, v) in cases.iter_mut().zip(c.iter()) {
            case.push(key_value(k, &v)?);
        }
    }
    let study = Study {
        base: &params.p,
        keys: &keys,
        metrics: &metrics,
    };
    let out = interruptible(py, threads, progress.as_ref(), |c| {
        study.run(&cases, &c.stop, &|| c.tick())
    })?;
    let mut values = Vec::with_capacity(n * metrics.len());
    let mut errors = Vec::with_capacity(n);
    for r in out {
        match r.expect("not stopped") {
            Ok(v) => {
                values.extend(v);
                errors.push(None);
            }
            Err(e) => {
                values.extend(std::iter::repeat_n(f64::NAN, metrics.len()));
                errors.push(Some(e.to_string()));
            }
        }
    }
    Ok((f64_bytes(py, &values)?, errors))
}
