//! Design studies (`airspring optimize`): one objective or a Pareto pair.

use airspring::analysis::optimize::{
    self as analysis_optimize, parse_metric, BandMetrics, Constraint, Evaluated, Goal,
    OptimizeOptions, OptimizeProblem, SearchOptions, SearchProgress, Stage, Variable,
};
use airspring::analysis::sweep::{FrequencyGrid, Spacing};
use airspring::params::{IntegratorKind, Metric};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::convert::{f64_bytes, named};
use crate::errors::{library_error, value_error, InputError};
use crate::interrupt::{interruptible, stopped};
use crate::parameters::NativeParameters;

fn band_dict<'py>(py: Python<'py>, m: &BandMetrics) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item(Metric::MeanTransmissibility.name(), m.mean_transmissibility)?;
    d.set_item(Metric::MaxTransmissibility.name(), m.max_transmissibility)?;
    d.set_item(Metric::WkTransmissibility.name(), m.wk_transmissibility)?;
    Ok(d)
}

/// Every evaluated design as columns: each variable, `stage`, `feasible`, the band
/// metrics (NaN where the design failed) and `error`.
fn samples_dict<'py>(
    py: Python<'py>,
    variables: &[Variable],
    samples: &[Evaluated],
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (i, v) in variables.iter().enumerate() {
        let x: Vec<f64> = samples.iter().map(|s| s.x[i]).collect();
        d.set_item(v.name.as_str(), f64_bytes(py, &x)?)?;
    }
    let stages: Vec<&str> = samples
        .iter()
        .map(|s| match s.stage {
            Stage::Global => "global",
            Stage::Local => "local",
            Stage::Flatness => "flatness",
        })
        .collect();
    d.set_item("stage", stages)?;
    d.set_item(
        "feasible",
        samples.iter().map(|s| s.feasible).collect::<Vec<_>>(),
    )?;
    for m in [
        Metric::MeanTransmissibility,
        Metric::MaxTransmissibility,
        Metric::WkTransmissibility,
    ] {
        let v: Vec<f64> = samples
            .iter()
            .map(|s| {
                s.outcome
                    .as_ref()
                    .ok()
                    .and_then(|b| b.get(m))
                    .unwrap_or(f64::NAN)
            })
            .collect();
        d.set_item(m.name(), f64_bytes(py, &v)?)?;
    }
    let errors: Vec<Option<&str>> = samples
        .iter()
        .map(|s| s.outcome.as_ref().err().map(String::as_str))
        .collect();
    d.set_item("error", errors)?;
    Ok(d)
}

/// A design study (`airspring optimize`): the variables `[(name, lo, hi)]` (each in
/// its name's unit), one objective or a Pareto pair, over the band `omegas_rad_s`.
#[pyfunction]
#[pyo3(signature = (params, variables, objective=None, pareto=None, omegas_rad_s=None, constraints=None, samples=None, integrator=None, progress=None))]
#[allow(clippy::too_many_arguments)]
pub(crate) fn optimize<'py>(
    py: Python<'py>,
    params: &NativeParameters,
    variables: Vec<(String, f64, f64)>,
    objective: Option<&str>,
    pareto: Option<(String, String)>,
    omegas_rad_s: Option<Vec<f64>>,
    constraints: Option<Vec<String>>,
    samples: Option<usize>,
    integrator: Option<&str>,
    progress: Option<Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let vars = variables
        .iter()
        .map(|(n, lo, hi)| {
            Variable::new(n, *lo, *hi).map_err(|e| value_error(format!("vary[{n:?}]: {e}")))
        })
        .collect::<PyResult<Vec<_>>>()?;
    let metric =
        |m: &str, what: &str| parse_metric(m).map_err(|e| value_error(format!("{what}: {e}")));
    let goal = match (&pareto, objective) {
        (Some((a, b)), None) => Goal::Pareto(metric(a, "pareto")?, metric(b, "pareto")?),
        (None, Some(m)) => Goal::Minimize(metric(m, "objective")?),
        (Some(_), Some(_)) => {
            return Err(InputError::new_err("give objective or pareto, not both"))
        }
        (None, None) => {
            return Err(InputError::new_err(
                "give objective=METRIC or pareto=(METRIC, METRIC)",
            ))
        }
    };
    let constraints = constraints
        .unwrap_or_default()
        .iter()
        .map(|c| Constraint::parse(c).map_err(|e| value_error(format!("constraints: {c:?}: {e}"))))
        .collect::<PyResult<Vec<_>>>()?;
    let omegas = match omegas_rad_s {
        Some(w) => w,
        // `optimize`'s default band: 2–50 rad/s, 100 log-spaced points.
        None => FrequencyGrid::new(2.0, 50.0, 100, Spacing::Log)
            .map_err(value_error)?
            .omegas_rad_s(),
    };
    if omegas.len() > airspring::limits::MAX_GRID_POINTS {
        return Err(InputError::new_err(format!(
            "omegas_rad_s: {} frequencies; at most {}",
            omegas.len(),
            airspring::limits::MAX_GRID_POINTS
        )));
    }
    let mut base = params.p;
    base.solver.integrator = match integrator {
        Some(i) => named::<IntegratorKind>(i, "integrator")?,
        None => IntegratorKind::Adaptive,
    };
    base.solver.pressure_lag = None;
    let pareto_study = matches!(goal, Goal::Pareto(..));
    let dims = vars.len();
    // `optimize --samples`'s defaults and limits, from the library.
    let samples = analysis_optimize::global_samples(samples, pareto_study, dims)
        .map_err(|e| InputError::new_err(format!("samples = {e}")))?;
    let options = OptimizeOptions {
        search: SearchOptions {
            samples,
            ..SearchOptions::default()
        },
        ..OptimizeOptions::default()
    };
    let problem = OptimizeProblem::new(base, vars, goal, omegas, constraints, options)
        .map_err(library_error)?;
    let d = PyDict::new(py);
    if pareto_study {
        let r = interruptible(py, None, progress.as_ref(), |c| {
            analysis_optimize::pareto_until(
                &problem,
                &|p: &SearchProgress| c.evaluations(p.evaluations),
                &|| c.stop_next(),
            )
        })?
        .map_err(library_error)?
        .ok_or_else(stopped)?;
        d.set_item("metrics", (r.metrics.0.name(), r.metrics.1.name()))?;
        d.set_item("front", r.front.clone())?;
        study_items(&d, &r.variables, &r.samples, r.evaluations, r.runs)?;
    } else {
        let r = interruptible(py, None, progress.as_ref(), |c| {
            analysis_optimize::optimize_until(
                &problem,
                &|p: &SearchProgress| c.evaluations(p.evaluations),
                &|| c.stop_next(),
            )
        })?
        .map_err(library_error)?
        .ok_or_else(stopped)?;
        let best = PyDict::new(py);
        let flat = PyDict::new(py);
        for (i, v) in r.variables.iter().enumerate() {
            best.set_item(v.name.as_str(), r.best[i])?;
            flat.set_item(v.name.as_str(), r.flat_range[i])?;
        }
        d.set_item("best", best)?;
        d.set_item("objective", r.objective)?;
        d.set_item("metric", r.metric.name())?;
        d.set_item("metrics", band_dict(py, &r.metrics)?)?;
        d.set_item("feasible", r.feasible)?;
        d.set_item("flat_range", flat)?;
        study_items(&d, &r.variables, &r.samples, r.evaluations, r.runs)?;
        d.set_item(
            "best_parameters",
            NativeParameters {
                p: r.best_parameters,
            },
        )?;
    }
    Ok(d)
}

/// What both kinds of design study report: the variables and their units, every
/// design evaluated, the counts.
fn study_items(
    d: &Bound<'_, PyDict>,
    variables: &[Variable],
    samples: &[Evaluated],
    evaluations: usize,
    runs: usize,
) -> PyResult<()> {
    let names: Vec<&str> = variables.iter().map(|v| v.name.as_str()).collect();
    let units: Vec<&str> = variables.iter().map(|v| v.unit).collect();
    d.set_item("variables", names)?;
    d.set_item("units", units)?;
    d.set_item("samples", samples_dict(d.py(), variables, samples)?)?;
    d.set_item("evaluations", evaluations)?;
    d.set_item("runs", runs)
}
