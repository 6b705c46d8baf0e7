//! The lists of names (laws, integrators, configurations, metrics, columns).

use airspring::analysis::fit::FitParameter;
use airspring::analysis::road_ride::RIDE_COLUMNS;
use airspring::analysis::study::{MetricKind, RunMetric};
use airspring::io::{csv as run_csv, stiffness_csv, sweep_csv};
use airspring::params::{Configuration, IntegratorKind, LawKind, Metric, Named};
use airspring::table::names_of;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// `[(name, description), …]` of a list of names.
fn list<T: Named>() -> Vec<(&'static str, &'static str)> {
    T::ALL.iter().map(|v| (v.name(), v.description())).collect()
}

/// The control laws, integrators, sweep configurations and run metrics:
/// `{list: [(name, description), …]}`.
#[pyfunction]
pub(crate) fn names(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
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
    // The names fit reports, then the short aliases it also takes.
    let fit: Vec<(&str, &str)> = FitParameter::all()
        .map(|p| (p.name(), p.key()))
        .chain(
            FitParameter::all()
                .filter(|p| p.alias() != p.name())
                .map(|p| (p.alias(), p.key())),
        )
        .collect();
    d.set_item("fit_parameters", fit)?;
    d.set_item("run_columns", run_csv::COLUMNS.to_vec())?;
    d.set_item("levelling_columns", run_csv::LEVELLING_COLUMNS.to_vec())?;
    // The library's result tables' columns.
    d.set_item("sweep_columns", names_of(&sweep_csv::SWEEP_COLUMNS))?;
    d.set_item("ride_columns", names_of(&RIDE_COLUMNS))?;
    d.set_item(
        "stiffness_columns",
        names_of(&stiffness_csv::STIFFNESS_COLUMNS),
    )?;
    d.set_item(
        "stiffness_detail_columns",
        names_of(&stiffness_csv::STIFFNESS_DETAIL_COLUMNS),
    )?;
    Ok(d)
}
