//! Fits to measured points (`airspring fit`).

use airspring::analysis::fit::{self, FitOptions, FitParameter, FitProblem};
use airspring::io::fit_data::FitData;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::errors::{library_error, value_error, InputError, InternalError};
use crate::interrupt::interruptible;
use crate::parameters::NativeParameters;

/// Refuses a count outside its library limits, named as the keyword gives it.
fn within(what: &str, value: u64, min: u64, max: u64) -> PyResult<()> {
    if (min..=max).contains(&value) {
        Ok(())
    } else {
        Err(InputError::new_err(format!(
            "{what} = {value}: must lie in {min} … {max}"
        )))
    }
}

/// A fit of `parameters` to measured points (`data`: the text of a fit-data CSV).
/// Returns the result's fields as a dict (`fitted_parameters` a NativeParameters,
/// `residuals` a list of dicts).
#[pyfunction]
#[pyo3(signature = (params, data, parameters, bounds=None, max_iterations=None, restarts=None, global_samples=None, progress=None))]
#[allow(clippy::too_many_arguments)]
pub(crate) fn fit_data<'py>(
    py: Python<'py>,
    params: &NativeParameters,
    data: &str,
    parameters: Vec<String>,
    bounds: Option<Vec<(String, f64, f64)>>,
    max_iterations: Option<u64>,
    restarts: Option<u32>,
    global_samples: Option<usize>,
    progress: Option<Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let data = FitData::parse(data).map_err(value_error)?;
    let fitted: Vec<FitParameter> =
        fit::parse_parameter_list(&parameters.join(",")).map_err(value_error)?;
    let mut b = Vec::new();
    for (name, lo, hi) in bounds.unwrap_or_default() {
        b.push(fit::parse_bounds(&format!("{name}={lo:e}:{hi:e}")).map_err(value_error)?);
    }
    let mut options = FitOptions::default();
    if let Some(m) = max_iterations {
        within("max_iterations", m, 1, airspring::limits::MAX_ITERATIONS)?;
        options.max_iterations = m;
    }
    if let Some(r) = restarts {
        within(
            "restarts",
            r.into(),
            0,
            airspring::limits::MAX_FIT_RESTARTS.into(),
        )?;
        options.restarts = r;
    }
    if let Some(n) = global_samples {
        let max = airspring::limits::MAX_SEARCH_SAMPLES as u64;
        within("global_samples", n as u64, 0, max)?;
        options.global_samples = n;
    }
    let problem = FitProblem::new(params.p, data, fitted, &b, options).map_err(library_error)?;
    let result = interruptible(py, None, progress.as_ref(), |c| {
        fit::fit_until(
            &problem,
            &mut |p| c.evaluations(p.evaluations as usize),
            &|| c.stopped(),
        )
    })?
    .map_err(library_error)?
    .ok_or_else(|| InternalError::new_err("the fit was stopped"))?;
    let d = PyDict::new(py);
    let names: Vec<&str> = result.parameters.iter().map(|p| p.name()).collect();
    let keys: Vec<&str> = result.parameters.iter().map(|p| p.key()).collect();
    let units: Vec<&str> = result.parameters.iter().map(|p| p.si_unit()).collect();
    d.set_item("parameters", names)?;
    d.set_item("keys", keys)?;
    d.set_item("units", units)?;
    d.set_item("bounds", result.bounds.clone())?;
    d.set_item("start", result.start.clone())?;
    d.set_item("fitted", result.fitted.clone())?;
    d.set_item("std_error", result.std_error.clone())?;
    d.set_item("correlation", result.correlation.clone())?;
    d.set_item("start_residual_rms", result.start_residual_rms)?;
    d.set_item("residual_rms", result.residual_rms)?;
    d.set_item("iterations", result.iterations)?;
    d.set_item("evaluations", result.evaluations)?;
    d.set_item("termination", result.termination.clone())?;
    d.set_item("at_bound", result.at_bound.clone())?;
    let residuals = PyList::empty(py);
    for r in &result.residuals {
        let row = PyDict::new(py);
        row.set_item("row", r.row)?;
        row.set_item("quantity", r.quantity)?;
        row.set_item("measured", r.measured)?;
        row.set_item("simulated", r.simulated)?;
        row.set_item("relative", r.relative)?;
        residuals.append(row)?;
    }
    d.set_item("residuals", residuals)?;
    d.set_item(
        "fitted_parameters",
        NativeParameters {
            p: result.fitted_parameters,
        },
    )?;
    Ok(d)
}
