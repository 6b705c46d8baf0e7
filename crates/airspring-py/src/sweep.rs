//! Frequency sweeps, and the configuration choices rides and the rig share.

use airspring::analysis::sweep::{
    FrequencyGrid, Spacing, SweepCurve, SweepError, SweepPlan, SweepSpec, DEFAULT_OPEN_DIAMETER_M,
};
use airspring::io::sweep_csv;
use airspring::params::{Configuration, Parameters};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;

use crate::convert::{named, table_dict};
use crate::errors::{invalid_parameters_with, value_error, InputError, SimulationError};
use crate::interrupt::interruptible;
use crate::parameters::NativeParameters;

/// A sweep: `{column: values}` in the columns of `sweep --out` (f64 bytes for the
/// numbers, NaN for an empty cell; names; flags).
#[pyfunction]
#[pyo3(signature = (params, omegas_rad_s, configurations=None, open_diameter_m=None, progress=None))]
pub(crate) fn sweep<'py>(
    py: Python<'py>,
    params: &NativeParameters,
    omegas_rad_s: Vec<f64>,
    configurations: Option<Vec<String>>,
    open_diameter_m: Option<f64>,
    progress: Option<Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let curves = curves(configurations)?;
    let open = open_diameter(&params.p, open_diameter_m)?;
    if omegas_rad_s.len() > airspring::limits::MAX_GRID_POINTS {
        return Err(InputError::new_err(format!(
            "omegas_rad_s: {} driving frequencies; at most {} a curve",
            omegas_rad_s.len(),
            airspring::limits::MAX_GRID_POINTS
        )));
    }
    if omegas_rad_s.is_empty() {
        return Err(InputError::new_err(
            "omegas_rad_s is empty: a sweep needs at least one driving frequency",
        ));
    }
    let spec = SweepSpec {
        base: &params.p,
        open_diameter_m: open,
        configurations: &curves,
        omegas_rad_s: &omegas_rad_s,
    };
    let plan = SweepPlan::new(&spec).map_err(|e| match e {
        SweepError::Grid {
            value, requirement, ..
        } => InputError::new_err(format!("omegas_rad_s: {value}: {requirement}")),
        SweepError::Parameters { ref error, .. } | SweepError::Point { ref error, .. } => {
            invalid_parameters_with(e.to_string(), error)
        }
        e => value_error(e),
    })?;
    let results = interruptible(py, None, progress.as_ref(), |c| {
        (0..plan.len())
            .into_par_iter()
            .map(|i| {
                if c.stopped() {
                    return None;
                }
                let r = plan.run_job(i);
                c.tick();
                Some(r)
            })
            .collect::<Vec<_>>()
    })?;
    let results: Vec<_> = results
        .into_iter()
        .map(|r| r.expect("not stopped"))
        .collect();
    let curves = plan
        .assemble(results)
        .map_err(|e| SimulationError::new_err(e.to_string()))?;
    // The library's sweep table (`sweep --out`'s columns).
    table_dict(py, &sweep_csv::sweep_table(&curves))
}

pub(crate) fn curves(configurations: Option<Vec<String>>) -> PyResult<Vec<SweepCurve>> {
    match configurations {
        None => Ok(vec![SweepCurve::Scenario]),
        Some(names) => {
            let mut out = Vec::new();
            for n in &names {
                let c: SweepCurve = named::<Configuration>(n, "configurations")?.into();
                if out.contains(&c) {
                    return Err(InputError::new_err(format!(
                        "configurations: {n:?} is given twice: each configuration is one curve"
                    )));
                }
                out.push(c);
            }
            Ok(out)
        }
    }
}

/// The open diameter of the orifice-opening configurations: given (checked), else
/// the parameters' if open, else 0.5 in (as `sweep`/`ride --orifice-in` choose).
pub(crate) fn open_diameter(p: &Parameters, given: Option<f64>) -> PyResult<f64> {
    match given {
        Some(d) if !(d.is_finite() && d >= 0.0) => Err(InputError::new_err(format!(
            "open_diameter_m = {d}: the orifice diameter must be a number ≥ 0 (m)"
        ))),
        Some(d) => Ok(d),
        None if p.orifice.open_diameter_m > 0.0 => Ok(p.orifice.open_diameter_m),
        None => Ok(DEFAULT_OPEN_DIAMETER_M),
    }
}

/// The driving frequencies of `sweep --from --to --points [--log]` (rad/s).
#[pyfunction]
#[pyo3(signature = (from_rad_s, to_rad_s, points, log=false))]
pub(crate) fn frequency_grid(
    from_rad_s: f64,
    to_rad_s: f64,
    points: usize,
    log: bool,
) -> PyResult<Vec<f64>> {
    let spacing = if log { Spacing::Log } else { Spacing::Linear };
    Ok(FrequencyGrid::new(from_rad_s, to_rad_s, points, spacing)
        .map_err(value_error)?
        .omegas_rad_s())
}
