//! One run (`simulate`) and its benchmark.

use airspring::analysis::study::{MetricKind, RunMetric};
use airspring::control::AnyLaw;
use airspring::excitation::{AnyTerrain, Profile, Terrain};
use airspring::io::csv as run_csv;
use airspring::io::road;
use airspring::params::{IntegratorKind, LawKind, Named, Parameters, TerrainKind};
use airspring::physics::AnyFlow;
use airspring::run::{simulate as run_simulate, simulate_with, Recorder, Sample};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use pyo3::IntoPyObjectExt;

use crate::convert::{f64_bytes, json_to_python, named};
use crate::errors::{invalid_parameters, library_error, value_error, InputError, MissingFileError};
use crate::parameters::NativeParameters;

/// A run's time history as it goes, a column per `simulate --out` column: the
/// run columns, and the levelling ones (kept only for a run that levels or steps
/// its load, as the CSV does).
struct Columns(
    [Vec<f64>; run_csv::COLUMNS.len()],
    [Vec<f64>; run_csv::LEVELLING_COLUMNS.len()],
);

impl Default for Columns {
    fn default() -> Self {
        Self(
            std::array::from_fn(|_| Vec::new()),
            std::array::from_fn(|_| Vec::new()),
        )
    }
}

impl Recorder for Columns {
    fn record(&mut self, sample: &Sample) {
        for (column, v) in self.0.iter_mut().zip(run_csv::row_values(sample)) {
            column.push(v);
        }
        for (column, v) in self.1.iter_mut().zip(run_csv::levelling_values(sample)) {
            column.push(v);
        }
    }
}

/// The parameters of a run with the law and integrator changed as
/// `airspring simulate --law/--integrator` change them.
fn with_choices(
    p: &Parameters,
    law: Option<&str>,
    integrator: Option<&str>,
) -> PyResult<Parameters> {
    let mut p = *p;
    if let Some(l) = law {
        p.control.law = named::<LawKind>(l, "law")?;
    }
    if let Some(i) = integrator {
        p.solver.integrator = named::<IntegratorKind>(i, "integrator")?;
        // Choosing an integrator chooses its pressure lag (the CLI's rule).
        p.solver.pressure_lag = None;
    }
    p.validate().map_err(invalid_parameters)?;
    if p.terrain.kind == TerrainKind::Sine {
        p.check_measurable().map_err(invalid_parameters)?;
    }
    Ok(p)
}

/// The measured profile a parameter set names (`terrain.kind = "profile"`), read.
pub(crate) fn profile_of(p: &Parameters) -> PyResult<Option<Profile>> {
    if p.terrain.kind != TerrainKind::Profile {
        return Ok(None);
    }
    let path = p.terrain.profile_file.as_str();
    road::read_profile(std::path::Path::new(path))
        .map(Some)
        .map_err(|e| match e {
            airspring::Error::Io { source, .. }
                if source.kind() == std::io::ErrorKind::NotFound =>
            {
                MissingFileError::new_err(format!("terrain.profile_file: no such file: {path}"))
            }
            e => InputError::new_err(format!("terrain.profile_file {path}: {e}")),
        })
}

/// One run: `(fields, columns, parameters)` with the report's fields named as
/// `simulate --json` names them, the time history as `{column: f64 bytes}` (or
/// `None`), and the parameters run.
#[pyfunction]
#[pyo3(signature = (params, law=None, integrator=None, record=true))]
pub(crate) fn simulate<'py>(
    py: Python<'py>,
    params: &NativeParameters,
    law: Option<&str>,
    integrator: Option<&str>,
    record: bool,
) -> PyResult<(
    Bound<'py, PyDict>,
    Option<Bound<'py, PyDict>>,
    NativeParameters,
)> {
    let p = with_choices(&params.p, law, integrator)?;
    let profile = profile_of(&p)?;
    let terrain = AnyTerrain::with_profile(&p, profile.as_ref()).map_err(value_error)?;
    let (report, history) = py.detach(|| {
        let mut history = Columns::default();
        let law = AnyLaw::of(&p, terrain.driving_frequency_rad_s());
        let flow = AnyFlow::new(&p);
        let report = if record {
            simulate_with(&p, law, terrain, flow, &mut history)
        } else {
            simulate_with(&p, law, terrain, flow, &mut airspring::run::NoRecording)
        };
        (report, history)
    });
    let report = report.map_err(library_error)?;
    let d = PyDict::new(py);
    d.set_item("terrain", p.terrain.kind.name())?;
    let m = report.measurement.unwrap_or_default();
    for metric in RunMetric::ALL {
        let v = metric.value(&p, &report);
        // Fields that are always numbers in `simulate --json` stay numbers; the
        // optional ones are None where the report has none.
        let obj = match (metric.kind(), v) {
            (_, None) => py.None(),
            (MetricKind::Flag, Some(x)) => (x != 0.0).into_py_any(py)?,
            (MetricKind::Count, Some(x)) => (x as u64).into_py_any(py)?,
            (MetricKind::Real, Some(x)) => x.into_py_any(py)?,
        };
        d.set_item(metric.name(), obj)?;
    }
    let window = serde_json::to_value(m.window)
        .ok()
        .and_then(|v| v.as_str().map(str::to_string));
    d.set_item("measurement_window", window)?;
    // As serde names it, so the dict follows the library's struct.
    let counts = serde_json::to_value(report.events).map_err(value_error)?;
    d.set_item("event_counts", json_to_python(py, &counts)?)?;
    d.set_item("law", p.control.law.name())?;
    d.set_item("integrator", p.solver.integrator.name())?;
    d.set_item("pressure_lag", p.solver.uses_pressure_lag())?;
    // The levelling valve's air (None without levelling), as `simulate --json`.
    d.set_item("levelling", p.levelling.enabled)?;
    let ledger = report.air_ledger;
    d.set_item("air_added_kg", ledger.map(|l| l.air_added_kg))?;
    d.set_item("air_vented_kg", ledger.map(|l| l.air_vented_kg))?;
    d.set_item(
        "air_balance_relative",
        ledger.map(|l| l.air_balance_relative),
    )?;
    let columns = if record {
        let c = PyDict::new(py);
        for (name, column) in run_csv::COLUMNS.iter().zip(&history.0) {
            c.set_item(name, f64_bytes(py, column)?)?;
        }
        if run_csv::RunCsv::of(&p) == run_csv::RunCsv::Levelling {
            for (name, column) in run_csv::LEVELLING_COLUMNS.iter().zip(&history.1) {
                c.set_item(name, f64_bytes(py, column)?)?;
            }
        }
        Some(c)
    } else {
        None
    };
    Ok((d, columns, NativeParameters { p }))
}

/// The median wall time (s) of `n` runs of `params` timed one by one inside Rust,
/// without the Python layer (recording the time history into columns if
/// `record`): what `bench/speed.py` compares `simulate()` against.
#[pyfunction]
#[pyo3(signature = (params, n, record=false))]
pub(crate) fn bench_simulate(
    py: Python<'_>,
    params: &NativeParameters,
    n: usize,
    record: bool,
) -> PyResult<f64> {
    if n == 0 || n > 1_000_000 {
        return Err(InputError::new_err(format!(
            "n = {n}: must lie in 1 … 1000000"
        )));
    }
    let p = params.p;
    let times = py.detach(|| {
        (0..n)
            .map(|_| {
                let t = std::time::Instant::now();
                let r = if record {
                    let mut history = Columns::default();
                    run_simulate(&p, &mut history)
                } else {
                    run_simulate(&p, &mut airspring::run::NoRecording)
                };
                (t.elapsed().as_secs_f64(), r.is_ok())
            })
            .collect::<Vec<_>>()
    });
    if times.iter().any(|(_, ok)| !ok) {
        return Err(InputError::new_err("the run fails: nothing to time"));
    }
    let mut t: Vec<f64> = times.into_iter().map(|(t, _)| t).collect();
    t.sort_by(f64::total_cmp);
    Ok(t[t.len() / 2])
}
