//! `airspring._native`: the Rust library as the Python package sees it.
//!
//! Thin on purpose: parameters by their dotted config keys
//! (`airspring::params::dotted`), runs, sweeps, case studies and fits, each
//! handing plain values (numbers, names, little-endian `f64` buffers that numpy
//! reads without copying) to the Python layer (`python/airspring`), which
//! builds the objects a notebook sees. Long calls run on a worker thread with the
//! GIL released and in parallel inside (rayon); the calling thread checks for
//! Ctrl-C ([`Python::check_signals`]) ten times a second and stops the work at the
//! next run.

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Condvar, Mutex};
use std::time::Duration;

use airspring::analysis::fit::{self, FitOptions, FitParameter, FitProblem};
use airspring::analysis::optimize::{
    self as analysis_optimize, parse_metric, BandMetrics, Constraint, Evaluated, Goal,
    OptimizeOptions, OptimizeProblem, SearchOptions, SearchProgress, Variable,
};
use airspring::analysis::road_ride::{self, RideError, RideSpec};
use airspring::analysis::stiffness::{
    check_frequencies, check_setup, stiffness_at_until, StiffnessPoint, StiffnessSettings,
};
use airspring::analysis::study::{MetricKind, RunMetric, Study};
use airspring::analysis::sweep::{
    FrequencyGrid, Spacing, SweepCurve, SweepError, SweepPlan, SweepSpec, DEFAULT_OPEN_DIAMETER_M,
};
use airspring::control::AnyLaw;
use airspring::excitation::{AnyTerrain, Profile, Terrain};
use airspring::io::fit_data::FitData;
use airspring::io::road;
use airspring::io::{config, csv as run_csv, ride_csv, stiffness_csv, sweep_csv, thesis_input};
use airspring::params::{
    dotted, Configuration, IntegratorKind, KeyError, KeyValue, LawKind, Metric, Named, Parameters,
    TerrainKind,
};
use airspring::physics::AnyFlow;
use airspring::run::{simulate as run_simulate, simulate_with, Recorder, Sample};
use pyo3::create_exception;
use pyo3::exceptions::{PyFileNotFoundError, PyRuntimeError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyByteArray, PyDict, PyFloat, PyInt, PyList, PyString};
use pyo3::IntoPyObjectExt;
use rayon::prelude::*;

create_exception!(
    airspring,
    SimulationError,
    PyRuntimeError,
    "A run that could not go on (it went non-finite, its step collapsed, …): the message names the time and the quantity."
);

// ---------------------------------------------------------------- errors

fn value_error(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}

fn key_error(e: KeyError) -> PyErr {
    match e {
        KeyError::WrongType { .. } => PyTypeError::new_err(e.to_string()),
        _ => PyValueError::new_err(e.to_string()),
    }
}

/// A library error as Python sees it: bad input is a `ValueError`, a failed run a
/// `SimulationError`.
fn library_error(e: airspring::Error) -> PyErr {
    match e {
        airspring::Error::Simulation(_) => SimulationError::new_err(e.to_string()),
        _ => PyValueError::new_err(e.to_string()),
    }
}

// ---------------------------------------------------------------- values

/// A Python value as a key's value: `bool`, a number, `str`, or `None` (unset).
fn key_value(key: &str, v: &Bound<'_, PyAny>) -> PyResult<KeyValue> {
    if v.is_none() {
        Ok(KeyValue::Unset)
    } else if v.is_instance_of::<PyBool>() {
        Ok(KeyValue::Bool(v.extract()?))
    } else if v.is_instance_of::<PyString>() {
        Ok(KeyValue::Text(v.extract()?))
    } else if v.is_instance_of::<PyFloat>() || v.is_instance_of::<PyInt>() {
        // An int too large for a float is refused here, not rounded.
        v.extract::<f64>().map(KeyValue::Number).map_err(|_| {
            PyValueError::new_err(format!("{key} = {v}: not representable as a number"))
        })
    } else {
        let kind = v.get_type().name()?;
        Err(PyTypeError::new_err(format!(
            "{key}: a value must be a number, True/False, a name (str) or None, not {kind} ({})",
            v.repr()?
        )))
    }
}

fn to_python(py: Python<'_>, v: KeyValue) -> PyResult<Py<PyAny>> {
    match v {
        KeyValue::Number(x) => x.into_py_any(py),
        KeyValue::Bool(b) => b.into_py_any(py),
        KeyValue::Text(s) => s.into_py_any(py),
        KeyValue::Unset => Ok(py.None()),
    }
}

/// A serde JSON value as the Python object `json.loads` would give.
fn json_to_python(py: Python<'_>, v: &serde_json::Value) -> PyResult<Py<PyAny>> {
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
fn f64_bytes<'py>(py: Python<'py>, values: &[f64]) -> PyResult<Bound<'py, PyByteArray>> {
    PyByteArray::new_with(py, values.len() * 8, |buf| {
        for (chunk, v) in buf.chunks_exact_mut(8).zip(values) {
            chunk.copy_from_slice(&v.to_le_bytes());
        }
        Ok(())
    })
}

fn named<T: Named>(name: &str, what: &str) -> PyResult<T> {
    T::from_name(name).ok_or_else(|| {
        PyValueError::new_err(format!(
            "{what} = {name:?}: unknown {} (known: {})",
            T::WHAT,
            T::names()
        ))
    })
}

// ---------------------------------------------------------------- long calls

/// What a long call's worker shares with the thread that waits for it.
#[derive(Default)]
struct Control {
    /// Set when the caller was interrupted: the work skips what it has not begun.
    stop: AtomicBool,
    /// Units of work done (runs, cases, evaluations), for progress.
    done: AtomicUsize,
}

impl Control {
    fn stopped(&self) -> bool {
        self.stop.load(Ordering::Relaxed)
    }

    fn tick(&self) {
        self.done.fetch_add(1, Ordering::Relaxed);
    }
}

/// Runs `work` on a worker thread with the GIL released (in a rayon pool of
/// `threads`, or the global one), checking for signals every 100 ms and calling
/// `progress(done)` as it goes. On Ctrl-C the work is told to stop, waited for (it
/// stops at its next run), and the `KeyboardInterrupt` raised.
fn interruptible<T: Send>(
    py: Python<'_>,
    threads: Option<usize>,
    progress: Option<&Bound<'_, PyAny>>,
    work: impl FnOnce(&Control) -> T + Send,
) -> PyResult<T> {
    let pool = match threads {
        Some(0) => {
            return Err(PyValueError::new_err(
                "threads = 0: give at least 1 (or None for every core)",
            ))
        }
        Some(n) => Some(
            rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .map_err(|e| PyRuntimeError::new_err(format!("cannot start {n} threads: {e}")))?,
        ),
        None => None,
    };
    let control = Control::default();
    let slot: (Mutex<Option<T>>, Condvar) = (Mutex::new(None), Condvar::new());
    std::thread::scope(|s| {
        let worker = s.spawn(|| {
            let v = match &pool {
                Some(pool) => pool.install(|| work(&control)),
                None => work(&control),
            };
            *slot.0.lock().unwrap_or_else(|e| e.into_inner()) = Some(v);
            slot.1.notify_all();
        });
        let mut reported = usize::MAX;
        let outcome: PyResult<()> = loop {
            py.detach(|| {
                let guard = slot.0.lock().unwrap_or_else(|e| e.into_inner());
                let _ = slot
                    .1
                    .wait_timeout_while(guard, Duration::from_millis(100), |v| v.is_none());
            });
            let finished = worker.is_finished();
            if let Some(cb) = progress {
                let done = control.done.load(Ordering::Relaxed);
                if done != reported {
                    reported = done;
                    if let Err(e) = cb.call1((done,)) {
                        break Err(e);
                    }
                }
            }
            if finished {
                break Ok(());
            }
            if let Err(e) = py.check_signals() {
                break Err(e);
            }
        };
        if outcome.is_err() {
            control.stop.store(true, Ordering::Relaxed);
        }
        let joined = py.detach(|| worker.join());
        outcome?;
        joined.map_err(|_| {
            PyRuntimeError::new_err(
                "airspring: the computation panicked (a bug: please report it with its parameters)",
            )
        })?;
        slot.0
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .take()
            .ok_or_else(|| PyRuntimeError::new_err("airspring: the computation returned nothing"))
    })
}

// ---------------------------------------------------------------- parameters

/// A parameter set (SI), always valid: the Python `airspring.Parameters` wraps it.
#[pyclass(
    module = "airspring._native",
    name = "NativeParameters",
    skip_from_py_object
)]
#[derive(Clone)]
struct NativeParameters {
    p: Parameters,
}

fn validated(p: Parameters) -> PyResult<NativeParameters> {
    p.validate().map_err(value_error)?;
    Ok(NativeParameters { p })
}

#[pymethods]
impl NativeParameters {
    /// The thesis vehicle and run, thesis integrator (the embedded default).
    #[staticmethod]
    fn thesis() -> Self {
        Self {
            p: Parameters::thesis(),
        }
    }

    /// A TOML config (missing keys: the thesis's; no integrator: adaptive), validated.
    #[staticmethod]
    fn from_toml(text: &str) -> PyResult<Self> {
        validated(config::parse(text).map_err(value_error)?)
    }

    /// A thesis input file's text (thesis units), validated; thesis integrator.
    #[staticmethod]
    fn from_thesis_input(text: &str) -> PyResult<Self> {
        let input = thesis_input::parse(text).map_err(value_error)?;
        let p = input.to_parameters();
        p.validate().map_err(|e| {
            let mut msg = String::from("invalid parameters:");
            for q in &e.problems {
                let origin = input
                    .source_of(&q.key)
                    .map(|(name, meaning, line)| {
                        format!(" (thesis field `{name}`, {meaning}, line {line})")
                    })
                    .unwrap_or_default();
                msg.push_str(&format!(
                    "\n  {} = {}{origin}: {}",
                    q.key,
                    q.shown_value(),
                    q.requirement
                ));
            }
            PyValueError::new_err(msg)
        })?;
        Ok(Self { p })
    }

    /// Whether a text is a thesis input file rather than a TOML config.
    #[staticmethod]
    fn looks_like_thesis_input(text: &str) -> bool {
        thesis_input::looks_like_thesis_input(text)
    }

    /// Every dotted key, in config order.
    #[staticmethod]
    fn keys() -> Vec<String> {
        dotted::keys()
    }

    /// The sections and their keys.
    #[staticmethod]
    fn sections() -> Vec<(String, Vec<String>)> {
        dotted::sections()
            .iter()
            .map(|(s, f)| (s.to_string(), f.iter().map(|f| f.to_string()).collect()))
            .collect()
    }

    /// `{dotted key: documentation}`, as `airspring init` writes above each key.
    #[staticmethod]
    fn key_docs() -> Vec<(String, String)> {
        config::KEY_DOCS
            .iter()
            .map(|(s, k, d)| (format!("{s}.{k}"), d.to_string()))
            .collect()
    }

    /// The value of a dotted key.
    fn get(&self, py: Python<'_>, key: &str) -> PyResult<Py<PyAny>> {
        to_python(py, self.p.get_key(key).map_err(key_error)?)
    }

    /// Sets keys `[(key, value), …]` together and validates the result; nothing
    /// changes if a key or the result is refused.
    fn set(&mut self, items: Vec<(String, Bound<'_, PyAny>)>) -> PyResult<()> {
        let values = items
            .iter()
            .map(|(k, v)| Ok((k.as_str(), key_value(k, v)?)))
            .collect::<PyResult<Vec<_>>>()?;
        let p = self.p.with_keys(&values).map_err(key_error)?;
        *self = validated(p)?;
        Ok(())
    }

    /// The commented TOML config `airspring init` writes.
    fn to_toml(&self) -> String {
        config::to_commented_toml(&self.p)
    }

    /// The exact state, for pickling (TOML, every number in its shortest exact form).
    fn state(&self) -> PyResult<String> {
        toml::to_string(&self.p).map_err(value_error)
    }

    /// A parameter set from [`NativeParameters::state`].
    #[staticmethod]
    fn from_state(state: &str) -> PyResult<Self> {
        let p: Parameters = toml::from_str(state).map_err(value_error)?;
        validated(p)
    }

    fn __eq__(&self, other: &Self) -> bool {
        self.p == other.p
    }

    fn copy(&self) -> Self {
        self.clone()
    }

    /// The validation warnings of a measurement (`[]` when none).
    fn measurement_warnings(&self) -> Vec<String> {
        self.p.measurement_warnings()
    }
}

// ---------------------------------------------------------------- names

/// `[(name, description), …]` of a list of names.
fn list<T: Named>() -> Vec<(&'static str, &'static str)> {
    T::ALL.iter().map(|v| (v.name(), v.description())).collect()
}

/// The control laws, integrators, sweep configurations and run metrics:
/// `{list: [(name, description), …]}`.
#[pyfunction]
fn names(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("laws", list::<LawKind>())?;
    d.set_item("integrators", list::<IntegratorKind>())?;
    d.set_item("configurations", list::<Configuration>())?;
    d.set_item("metrics", list::<RunMetric>())?;
    d.set_item("objectives", list::<Metric>())?;
    let kinds: Vec<(&str, &str)> = RunMetric::ALL
        .iter()
        .map(|m| {
            let k = match m.kind() {
                MetricKind::Real => "real",
                MetricKind::Count => "count",
                MetricKind::Flag => "flag",
            };
            (m.name(), k)
        })
        .collect();
    d.set_item("metric_kinds", kinds)?;
    let fit: Vec<(&str, &str)> = FitParameter::ALL
        .iter()
        .map(|p| (p.name(), p.key()))
        .collect();
    d.set_item("fit_parameters", fit)?;
    d.set_item("run_columns", run_csv::COLUMNS.to_vec())?;
    d.set_item("levelling_columns", run_csv::LEVELLING_COLUMNS.to_vec())?;
    d.set_item("sweep_columns", sweep_csv::COLUMNS.to_vec())?;
    d.set_item("ride_columns", ride_csv::COLUMNS.to_vec())?;
    d.set_item("stiffness_columns", stiffness_csv::COLUMNS.to_vec())?;
    Ok(d)
}

// ---------------------------------------------------------------- simulate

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
    p.validate().map_err(value_error)?;
    if p.terrain.kind == TerrainKind::Sine {
        p.check_measurable().map_err(value_error)?;
    }
    Ok(p)
}

/// The measured profile a parameter set names (`terrain.kind = "profile"`), read.
fn profile_of(p: &Parameters) -> PyResult<Option<Profile>> {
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
                PyFileNotFoundError::new_err(format!("terrain.profile_file: no such file: {path}"))
            }
            e => PyValueError::new_err(format!("terrain.profile_file {path}: {e}")),
        })
}

/// One run: `(fields, columns, parameters)` with the report's fields named as
/// `simulate --json` names them, the time history as `{column: f64 bytes}` (or
/// `None`), and the parameters run.
#[pyfunction]
#[pyo3(signature = (params, law=None, integrator=None, record=true))]
fn simulate<'py>(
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

// ---------------------------------------------------------------- sweep

/// A sweep: `{column: values}` in the columns of `sweep --out` (f64 bytes for the
/// numbers, NaN for an empty cell; names; flags).
#[pyfunction]
#[pyo3(signature = (params, omegas_rad_s, configurations=None, open_diameter_m=None, progress=None))]
fn sweep<'py>(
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
        return Err(PyValueError::new_err(format!(
            "omegas_rad_s: {} driving frequencies; at most {} a curve",
            omegas_rad_s.len(),
            airspring::limits::MAX_GRID_POINTS
        )));
    }
    if omegas_rad_s.is_empty() {
        return Err(PyValueError::new_err(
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
        } => PyValueError::new_err(format!("omegas_rad_s: {value}: {requirement}")),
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
    let d = PyDict::new(py);
    let labels: Vec<&str> = curves
        .iter()
        .flat_map(|c| c.points.iter().map(|_| c.label.as_str()))
        .collect();
    d.set_item(sweep_csv::COLUMNS[0], labels)?;
    let rows: Vec<_> = curves
        .iter()
        .flat_map(|c| c.points.iter().map(sweep_csv::numbers))
        .collect();
    for (j, name) in sweep_csv::COLUMNS[1..sweep_csv::COLUMNS.len() - 1]
        .iter()
        .enumerate()
    {
        let column: Vec<f64> = rows
            .iter()
            .map(|r| r[j].filter(|v| v.is_finite()).unwrap_or(f64::NAN))
            .collect();
        d.set_item(name, f64_bytes(py, &column)?)?;
    }
    let flags: Vec<bool> = curves
        .iter()
        .flat_map(|c| c.points.iter().map(|p| p.stroke_exceeded))
        .collect();
    d.set_item(sweep_csv::COLUMNS[sweep_csv::COLUMNS.len() - 1], flags)?;
    Ok(d)
}

// ---------------------------------------------------------------- rides

fn curves(configurations: Option<Vec<String>>) -> PyResult<Vec<SweepCurve>> {
    match configurations {
        None => Ok(vec![SweepCurve::Scenario]),
        Some(names) => {
            let mut out = Vec::new();
            for n in &names {
                let c: SweepCurve = named::<Configuration>(n, "configurations")?.into();
                if out.contains(&c) {
                    return Err(PyValueError::new_err(format!(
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
fn open_diameter(p: &Parameters, given: Option<f64>) -> PyResult<f64> {
    match given {
        Some(d) if !(d.is_finite() && d >= 0.0) => Err(PyValueError::new_err(format!(
            "open_diameter_m = {d}: the orifice diameter must be a number ≥ 0 (m)"
        ))),
        Some(d) => Ok(d),
        None if p.orifice.open_diameter_m > 0.0 => Ok(p.orifice.open_diameter_m),
        None => Ok(DEFAULT_OPEN_DIAMETER_M),
    }
}

/// Configurations driven over the road of `params` (`airspring ride`): a row per
/// speed and configuration, `{column: values}` in the columns of `ride --out`.
#[pyfunction]
#[pyo3(signature = (params, configurations=None, speeds_m_s=None, distance_m=None, open_diameter_m=None, settle_s=None, integrator=None, progress=None))]
#[allow(clippy::too_many_arguments)]
fn ride<'py>(
    py: Python<'py>,
    params: &NativeParameters,
    configurations: Option<Vec<String>>,
    speeds_m_s: Option<Vec<f64>>,
    distance_m: Option<f64>,
    open_diameter_m: Option<f64>,
    settle_s: Option<f64>,
    integrator: Option<&str>,
    progress: Option<Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let mut p = params.p;
    // A ride runs adaptive unless told otherwise (`ride --integrator`).
    p.solver.integrator = match integrator {
        Some(i) => named::<IntegratorKind>(i, "integrator")?,
        None => IntegratorKind::Adaptive,
    };
    p.solver.pressure_lag = None;
    for (what, v) in [("distance_m", distance_m), ("settle_s", settle_s)] {
        if let Some(x) = v {
            let ok = x.is_finite()
                && if what == "distance_m" {
                    x > 0.0
                } else {
                    x >= 0.0
                };
            if !ok {
                return Err(PyValueError::new_err(format!(
                    "{what} = {x}: must be a number {} ({})",
                    if what == "distance_m" { "> 0" } else { "≥ 0" },
                    if what == "distance_m" { "m" } else { "s" }
                )));
            }
        }
    }
    if let Some(d) = distance_m {
        p.terrain.length_m = d;
    }
    let speeds = match speeds_m_s {
        Some(v) => {
            if v.is_empty() {
                return Err(PyValueError::new_err("speeds_m_s is empty"));
            }
            if let Some(s) = v.iter().find(|s| !(s.is_finite() && **s > 0.0)) {
                return Err(PyValueError::new_err(format!(
                    "speeds_m_s: {s}: every speed must be a number > 0 (m/s)"
                )));
            }
            p.terrain.speed_m_s = v[0];
            v
        }
        None => vec![p.terrain.speed_m_s],
    };
    if distance_m.is_none()
        && matches!(
            p.terrain.kind,
            TerrainKind::Profile | TerrainKind::Bump | TerrainKind::Step
        )
    {
        return Err(PyValueError::new_err(format!(
            "terrain.kind = {:?}: give distance_m (m): how far to drive",
            p.terrain.kind.name()
        )));
    }
    p.validate().map_err(value_error)?;
    let configurations = curves(configurations)?;
    if configurations.contains(&SweepCurve::Named(Configuration::Mechanical)) {
        return Err(PyValueError::new_err(
            "configurations: \"mechanical\" is an analytic frequency response, not a vehicle to ride",
        ));
    }
    let open = open_diameter(&p, open_diameter_m)?;
    let profile = profile_of(&p)?;
    // All speeds' samples together within the library's limit, before any ride.
    road_ride::check_study(
        &RideSpec {
            base: &p,
            profile: profile.as_ref(),
            distance_m,
            open_diameter_m: open,
            settle_s,
        },
        &configurations,
        &speeds,
    )
    .map_err(|e| PyValueError::new_err(format!("speeds_m_s: {e}")))?;
    let rides = interruptible(py, None, progress.as_ref(), |c| {
        let mut out = Vec::new();
        for &v in &speeds {
            if c.stopped() {
                break;
            }
            let mut base = p;
            base.terrain.speed_m_s = v;
            let spec = RideSpec {
                base: &base,
                profile: profile.as_ref(),
                distance_m,
                open_diameter_m: open,
                settle_s,
            };
            let r = road_ride::ride(&spec, &configurations);
            let failed = r.is_err();
            out.push(r);
            c.tick();
            if failed {
                break;
            }
        }
        out
    })?;
    let mut rows = Vec::new();
    for r in rides {
        rows.extend(r.map_err(|e| match e {
            RideError::Run { .. } => SimulationError::new_err(e.to_string()),
            e => PyValueError::new_err(e.to_string()),
        })?);
    }
    let d = PyDict::new(py);
    let labels: Vec<&str> = rows.iter().map(|r| r.label.as_str()).collect();
    d.set_item(ride_csv::COLUMNS[0], labels)?;
    let number = |f: &dyn Fn(&road_ride::Ride) -> f64| rows.iter().map(f).collect::<Vec<f64>>();
    let start = p.run.start_time_s;
    let reals: [(&str, Vec<f64>); 12] = [
        ("speed_m_s", number(&|r| r.speed_m_s)),
        (
            "body_accel_rms_m_s2",
            number(&|r| r.metrics.comfort.body_accel_rms_m_s2),
        ),
        (
            "body_accel_wk_rms_m_s2",
            number(&|r| r.metrics.comfort.body_accel_wk_rms_m_s2),
        ),
        (
            "vdv_wk_m_s1_75",
            number(&|r| r.metrics.comfort.vdv_wk_m_s1_75),
        ),
        ("crest_factor", number(&|r| r.metrics.comfort.crest_factor)),
        ("mtvv_wk_m_s2", number(&|r| r.metrics.comfort.mtvv_wk_m_s2)),
        ("travel_rms_m", number(&|r| r.metrics.travel_rms_m)),
        ("travel_min_m", number(&|r| r.metrics.travel_min_m)),
        ("travel_max_m", number(&|r| r.metrics.travel_max_m)),
        (
            "tire_force_dynamic_rms_n",
            number(&|r| r.metrics.tire_force_dynamic_rms_n),
        ),
        (
            "tire_load_ratio_rms",
            number(&|r| r.metrics.tire_load_ratio_rms),
        ),
        ("liftoff_fraction", number(&|r| r.metrics.liftoff_fraction)),
    ];
    for (name, v) in &reals {
        d.set_item(*name, f64_bytes(py, v)?)?;
    }
    d.set_item(
        "duration_s",
        f64_bytes(py, &number(&|r| r.report.end_time_s - start))?,
    )?;
    let counts = |f: &dyn Fn(&road_ride::Ride) -> u64| rows.iter().map(f).collect::<Vec<u64>>();
    d.set_item(
        "stroke_limit_contacts",
        counts(&|r| r.metrics.stroke_limit_contacts),
    )?;
    d.set_item("rhs_evaluations", counts(&|r| r.rhs_evaluations))?;
    d.set_item("events", counts(&|r| r.events))?;
    Ok(d)
}

// ---------------------------------------------------------------- stiffness

/// The dynamic stiffness on a displacement-driven rig (`airspring stiffness`):
/// `{column: values}`, the columns of `stiffness --out` then the other fields of
/// each point.
#[pyfunction]
#[pyo3(signature = (params, frequencies_hz, amplitude_m, static_height_m=None, law=None, open_diameter_m=None, progress=None))]
#[allow(clippy::too_many_arguments)]
fn stiffness<'py>(
    py: Python<'py>,
    params: &NativeParameters,
    frequencies_hz: Vec<f64>,
    amplitude_m: f64,
    static_height_m: Option<f64>,
    law: Option<&str>,
    open_diameter_m: Option<f64>,
    progress: Option<Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let mut p = params.p;
    // The rig integrates adaptively whatever the parameters' integrator (as the CLI).
    p.solver.integrator = IntegratorKind::Adaptive;
    p.solver.pressure_lag = None;
    if let Some(l) = law {
        p.control.law = named::<LawKind>(l, "law")?;
    }
    match open_diameter_m {
        Some(d) => p.orifice.open_diameter_m = open_diameter(&p, Some(d))?,
        // A closed path has no accumulator to measure: the 0.5 in orifice (`stiffness`).
        None if p.orifice.open_diameter_m == 0.0 => {
            p.orifice.open_diameter_m = DEFAULT_OPEN_DIAMETER_M
        }
        None => {}
    }
    p.validate().map_err(value_error)?;
    let mut settings = StiffnessSettings::new(amplitude_m);
    settings.static_height_m = static_height_m;
    check_setup(&p, &settings).map_err(value_error)?;
    // The count and every frequency against the rig's caps, before any runs.
    check_frequencies(&p, &settings, &frequencies_hz)
        .map_err(|e| PyValueError::new_err(format!("frequencies_hz: {e}")))?;
    let points = interruptible(py, None, progress.as_ref(), |c| {
        frequencies_hz
            .par_iter()
            .map(|&f| {
                if c.stopped() {
                    return None;
                }
                // The rig polls the stop inside a long point, too.
                let r = stiffness_at_until(&p, &settings, f, &|| c.stopped()).transpose();
                c.tick();
                r
            })
            .collect::<Vec<_>>()
    })?
    .into_iter()
    .map(|r| r.expect("not stopped"))
    .collect::<Result<Vec<_>, _>>()
    .map_err(|e| match e {
        airspring::Error::Stiffness(e) => value_error(e),
        e => SimulationError::new_err(e.to_string()),
    })?;
    let d = PyDict::new(py);
    let col = |f: fn(&StiffnessPoint) -> f64| points.iter().map(f).collect::<Vec<f64>>();
    type Field = fn(&StiffnessPoint) -> f64;
    let reals: [(&str, Field); 8] = [
        ("frequency_hz", |p| p.frequency_hz),
        ("amplitude_m", |p| p.amplitude_m),
        ("stiffness_n_m", |p| p.stiffness_n_m),
        ("loss_angle_deg", |p| p.loss_angle_deg),
        ("energy_per_cycle_j", |p| p.energy_per_cycle_j),
        ("gas_work_per_cycle_j", |p| p.gas_work_per_cycle_j),
        ("stored_energy_change_j", |p| p.stored_energy_change_j),
        ("mean_force_n", |p| p.mean_force_n),
    ];
    for (name, f) in reals {
        d.set_item(name, f64_bytes(py, &col(f))?)?;
    }
    d.set_item(
        "cycles",
        points.iter().map(|p| p.cycles).collect::<Vec<_>>(),
    )?;
    d.set_item(
        "steady",
        points.iter().map(|p| p.steady).collect::<Vec<_>>(),
    )?;
    Ok(d)
}

// ---------------------------------------------------------------- optimize

/// A study stopped without the interrupt being raised (cannot happen: the stop is
/// only ever asked for by Ctrl-C, which raises).
fn stopped() -> PyErr {
    PyRuntimeError::new_err("airspring: the study was stopped")
}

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
    let stages: Vec<&str> = samples.iter().map(|s| s.stage.name()).collect();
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
    let errors: Vec<Option<String>> = samples
        .iter()
        .map(|s| s.outcome.as_ref().err().map(|e| e.to_string()))
        .collect();
    d.set_item("error", errors)?;
    Ok(d)
}

/// A design study (`airspring optimize`): the variables `[(name, lo, hi)]` (each in
/// its name's unit), one objective or a Pareto pair, over the band `omegas_rad_s`.
#[pyfunction]
#[pyo3(signature = (params, variables, objective=None, pareto=None, omegas_rad_s=None, constraints=None, samples=None, integrator=None, robust_radius=None, progress=None))]
#[allow(clippy::too_many_arguments)]
fn optimize<'py>(
    py: Python<'py>,
    params: &NativeParameters,
    variables: Vec<(String, f64, f64)>,
    objective: Option<&str>,
    pareto: Option<(String, String)>,
    omegas_rad_s: Option<Vec<f64>>,
    constraints: Option<Vec<String>>,
    samples: Option<usize>,
    integrator: Option<&str>,
    robust_radius: Option<f64>,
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
            return Err(PyValueError::new_err("give objective or pareto, not both"))
        }
        (None, None) => {
            return Err(PyValueError::new_err(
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
        return Err(PyValueError::new_err(format!(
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
        .map_err(|e| PyValueError::new_err(format!("samples = {e}")))?;
    let options = OptimizeOptions {
        search: SearchOptions {
            samples,
            ..SearchOptions::default()
        },
        ..OptimizeOptions::default()
    };
    let radius = robust_radius.unwrap_or(analysis_optimize::DEFAULT_ROBUST_RADIUS);
    let problem = OptimizeProblem::new(base, vars, goal, omegas, constraints, options)
        .map_err(library_error)?
        .with_robust_radius(radius)
        .map_err(|e| value_error(format!("robust_radius = {radius}: {e}")))?;
    let d = PyDict::new(py);
    if pareto_study {
        let r = interruptible(py, None, progress.as_ref(), |c| {
            analysis_optimize::pareto_until(
                &problem,
                &|p: &SearchProgress| c.done.store(p.evaluations, Ordering::Relaxed),
                &|| c.stopped(),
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
                &|p: &SearchProgress| c.done.store(p.evaluations, Ordering::Relaxed),
                &|| c.stopped(),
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
        robust_items(py, &d, &r)?;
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

/// What `optimize --json` says of the best's trust: the robust best, the jumps,
/// the ambiguous frequencies, whether the flat ranges are resolved.
fn robust_items<'py>(
    py: Python<'py>,
    d: &Bound<'py, PyDict>,
    r: &analysis_optimize::OptimizeResult,
) -> PyResult<()> {
    let rb = &r.robust.robust_best;
    let at = PyDict::new(py);
    let resolved = PyDict::new(py);
    for (i, v) in r.variables.iter().enumerate() {
        at.set_item(v.name.as_str(), rb.x[i])?;
        resolved.set_item(v.name.as_str(), r.flat_resolved[i])?;
    }
    let robust = PyDict::new(py);
    robust.set_item("at", at)?;
    robust.set_item("objective", rb.score.objective)?;
    robust.set_item("worst_objective", rb.worst.objective)?;
    d.set_item("robust_best", robust)?;
    d.set_item("worst_objective", r.robust.best.worst.objective)?;
    d.set_item("robust_radius", r.robust_radius)?;
    let jumps = r
        .robust
        .discontinuities
        .iter()
        .map(|j| {
            let e = PyDict::new(py);
            e.set_item("variable", r.variables[j.variable].name.as_str())?;
            e.set_item("at", j.at)?;
            e.set_item("jump", j.jump)?;
            Ok(e)
        })
        .collect::<PyResult<Vec<_>>>()?;
    d.set_item("discontinuities", jumps)?;
    d.set_item("flat_range_resolved", resolved)?;
    d.set_item("ambiguous_frequencies", r.metrics.ambiguous_frequencies())?;
    d.set_item(
        "ambiguous_omegas_rad_s",
        r.metrics.ambiguous_omegas_rad_s.clone(),
    )?;
    let near = PyDict::new(py);
    near.set_item("frequencies", r.ambiguous_near_best.len())?;
    near.set_item("omegas_rad_s", r.ambiguous_near_best.clone())?;
    d.set_item("ambiguous_near_best", near)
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

// ---------------------------------------------------------------- studies

/// Evaluates cases: `base` with `keys` set to each case's values (`columns[k][i]` is
/// key k of case i), each run once, recording `metrics`. Returns the metrics as f64
/// bytes (case-major; NaN where a case failed or the report has no value) and, per
/// case, `None` or its error message. Raises only for what no case could run with
/// (an unknown key or metric, ragged columns).
#[pyfunction]
#[pyo3(signature = (params, keys, columns, metrics, threads=None, progress=None))]
fn evaluate_cases<'py>(
    py: Python<'py>,
    params: &NativeParameters,
    keys: Vec<String>,
    columns: Vec<Bound<'py, PyList>>,
    metrics: Vec<String>,
    threads: Option<usize>,
    progress: Option<Bound<'py, PyAny>>,
) -> PyResult<(Bound<'py, PyByteArray>, Vec<Option<String>>)> {
    if keys.len() != columns.len() {
        return Err(PyValueError::new_err(format!(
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
        return Err(PyValueError::new_err(format!(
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

// ---------------------------------------------------------------- fit

/// A fit of `parameters` to measured points (`data`: the text of a fit-data CSV).
/// Returns the result's fields as a dict (`fitted_parameters` a NativeParameters,
/// `residuals` a list of dicts).
#[pyfunction]
#[pyo3(signature = (params, data, parameters, bounds=None, max_iterations=None, restarts=None, progress=None))]
#[allow(clippy::too_many_arguments)]
fn fit_data<'py>(
    py: Python<'py>,
    params: &NativeParameters,
    data: &str,
    parameters: Vec<String>,
    bounds: Option<Vec<(String, f64, f64)>>,
    max_iterations: Option<u64>,
    restarts: Option<u32>,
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
        if m == 0 || m > airspring::limits::MAX_ITERATIONS {
            return Err(PyValueError::new_err(format!(
                "max_iterations = {m}: must lie in 1 … {}",
                airspring::limits::MAX_ITERATIONS
            )));
        }
        options.max_iterations = m;
    }
    if let Some(r) = restarts {
        if r > airspring::limits::MAX_FIT_RESTARTS {
            return Err(PyValueError::new_err(format!(
                "restarts = {r}: at most {}",
                airspring::limits::MAX_FIT_RESTARTS
            )));
        }
        options.restarts = r;
    }
    let problem = FitProblem::new(params.p, data, fitted, &b, options).map_err(library_error)?;
    let result = interruptible(py, None, progress.as_ref(), |c| {
        fit::fit_until(
            &problem,
            &mut |p| c.done.store(p.evaluations as usize, Ordering::Relaxed),
            &|| c.stopped(),
        )
    })?
    .map_err(library_error)?
    .ok_or_else(|| PyRuntimeError::new_err("the fit was stopped"))?;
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

/// The driving frequencies of `sweep --from --to --points [--log]` (rad/s).
#[pyfunction]
#[pyo3(signature = (from_rad_s, to_rad_s, points, log=false))]
fn frequency_grid(from_rad_s: f64, to_rad_s: f64, points: usize, log: bool) -> PyResult<Vec<f64>> {
    let spacing = if log { Spacing::Log } else { Spacing::Linear };
    Ok(FrequencyGrid::new(from_rad_s, to_rad_s, points, spacing)
        .map_err(value_error)?
        .omegas_rad_s())
}

/// The median wall time (s) of `n` runs of `params` timed one by one inside Rust,
/// without the Python layer (recording the time history into columns if
/// `record`): what `bench/speed.py` compares `simulate()` against.
#[pyfunction]
#[pyo3(signature = (params, n, record=false))]
fn bench_simulate(
    py: Python<'_>,
    params: &NativeParameters,
    n: usize,
    record: bool,
) -> PyResult<f64> {
    if n == 0 || n > 1_000_000 {
        return Err(PyValueError::new_err(format!(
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
        return Err(PyValueError::new_err("the run fails: nothing to time"));
    }
    let mut t: Vec<f64> = times.into_iter().map(|(t, _)| t).collect();
    t.sort_by(f64::total_cmp);
    Ok(t[t.len() / 2])
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<NativeParameters>()?;
    m.add_function(wrap_pyfunction!(names, m)?)?;
    m.add_function(wrap_pyfunction!(simulate, m)?)?;
    m.add_function(wrap_pyfunction!(sweep, m)?)?;
    m.add_function(wrap_pyfunction!(evaluate_cases, m)?)?;
    m.add_function(wrap_pyfunction!(fit_data, m)?)?;
    m.add_function(wrap_pyfunction!(bench_simulate, m)?)?;
    m.add_function(wrap_pyfunction!(ride, m)?)?;
    m.add_function(wrap_pyfunction!(optimize, m)?)?;
    m.add_function(wrap_pyfunction!(frequency_grid, m)?)?;
    m.add_function(wrap_pyfunction!(stiffness, m)?)?;
    m.add("SimulationError", m.py().get_type::<SimulationError>())?;
    Ok(())
}
