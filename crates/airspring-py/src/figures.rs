//! The thesis's figures (`airspring figures`): the library's catalogue.

use airspring::analysis::sweep::{
    Curve, SweepCurve, SweepError, SweepPlan, SweepSpec, DEFAULT_OPEN_DIAMETER_M,
};
use airspring::analysis::thesis_figures::{
    self, frequency_figures, Drive, HISTORY_FIGURES, SAMPLE_HZ,
};
use airspring::io::sweep_csv;
use airspring::params::IntegratorKind;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::convert::{named, table_dict};
use crate::errors::{InputError, SimulationError};
use crate::interrupt::{interruptible, stopped, Control};

/// The figures `airspring figures` draws, in its order: `[{stem, kind, title,
/// about, configurations, subject, quantity, drive, files}]` (`kind`:
/// `"frequency"` or `"time-history"`).
#[pyfunction]
#[pyo3(signature = ())]
pub(crate) fn figures(py: Python<'_>) -> PyResult<Vec<Bound<'_, PyDict>>> {
    let base = thesis_figures::base_parameters(IntegratorKind::Adaptive);
    let files = |stem: &str| {
        ["csv", "png", "svg"]
            .map(|e| format!("{stem}.{e}"))
            .to_vec()
    };
    let mut out = Vec::new();
    for f in frequency_figures(&base) {
        let d = PyDict::new(py);
        d.set_item("stem", f.stem)?;
        d.set_item("kind", "frequency")?;
        d.set_item("title", &f.title)?;
        d.set_item("about", f.about)?;
        let names: Vec<&str> = f.configurations.iter().map(|c| c.name()).collect();
        d.set_item("configurations", names)?;
        d.set_item("subject", f.subject.map(|c| c.name()))?;
        d.set_item("quantity", f.quantity.name())?;
        d.set_item("drive", py.None())?;
        d.set_item("files", files(f.stem))?;
        out.push(d);
    }
    for h in HISTORY_FIGURES {
        let d = PyDict::new(py);
        d.set_item("stem", h.stem)?;
        d.set_item("kind", "time-history")?;
        d.set_item("title", h.heading)?;
        d.set_item("about", h.about(None))?;
        d.set_item("configurations", vec![h.configuration.name()])?;
        d.set_item("subject", h.configuration.name())?;
        d.set_item("quantity", py.None())?;
        let drive = match h.drive {
            Drive::SampleHz => format!("{SAMPLE_HZ} Hz"),
            Drive::Law1SecondPeak => "law 1's second peak".to_string(),
        };
        d.set_item("drive", drive)?;
        d.set_item("files", files(h.stem))?;
        out.push(d);
    }
    Ok(out)
}

/// The curves `airspring figures --points --integrator` computes (swept, the warm
/// and cold sides at once, peaks refined), in its order: `{"curves": {column:
/// values} of `transmissibility.csv`, "findings": [sentence]}`.
#[pyfunction]
#[pyo3(signature = (points, integrator=None, progress=None))]
pub(crate) fn figure_curves<'py>(
    py: Python<'py>,
    points: usize,
    integrator: Option<String>,
    progress: Option<Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let grid = thesis_figures::grid(points).map_err(|e| match e {
        SweepError::Grid { requirement, .. } => {
            InputError::new_err(format!("points = {points}: {requirement}"))
        }
        e => InputError::new_err(format!("points = {points}: {e}")),
    })?;
    let integrator = match integrator {
        Some(n) => named::<IntegratorKind>(&n, "integrator")?,
        None => IntegratorKind::Adaptive,
    };
    let base = thesis_figures::base_parameters(integrator);
    let configurations = thesis_figures::configurations();
    let omegas = grid.omegas_rad_s();
    let spec = SweepSpec {
        base: &base,
        open_diameter_m: DEFAULT_OPEN_DIAMETER_M,
        configurations: &configurations,
        omegas_rad_s: &omegas,
    };
    SweepPlan::new(&spec).map_err(|e| InputError::new_err(e.to_string()))?;
    let (near, from_rest) = thesis_figures::partition(&spec);
    let swept = interruptible(py, None, progress.as_ref(), |c| {
        let (a, b) = rayon::join(
            || swept_and_refined(&spec, &near, c),
            || swept_and_refined(&spec, &from_rest, c),
        );
        Ok::<_, SweepError>(a?.into_iter().chain(b?).collect::<Vec<Curve>>())
    })?;
    let curves = match swept {
        Ok(all) => thesis_figures::in_order(all, &configurations),
        // Only Ctrl-C stops the work, and it raises before this.
        Err(SweepError::Stopped) => return Err(stopped()),
        Err(e) => return Err(SimulationError::new_err(e.to_string())),
    };
    let d = PyDict::new(py);
    d.set_item("curves", table_dict(py, &sweep_csv::sweep_table(&curves))?)?;
    let findings: Vec<String> = thesis_figures::findings(&curves)
        .iter()
        .map(|f| f.to_string())
        .collect();
    d.set_item("findings", findings)?;
    Ok(d)
}

/// One side's curves swept and refined, as the CLI's `figures` does; a point of
/// progress a run, stopping on Ctrl-C.
fn swept_and_refined(
    spec: &SweepSpec<'_>,
    configurations: &[SweepCurve],
    c: &Control,
) -> Result<Vec<Curve>, SweepError> {
    if configurations.is_empty() {
        return Ok(Vec::new());
    }
    let spec = SweepSpec {
        configurations,
        ..*spec
    };
    let tick = || c.tick();
    let stop = || c.stopped();
    let curves = thesis_figures::sweep_figures(&spec, &tick, &stop)?;
    thesis_figures::refine_peaks(&spec, curves, &tick, &stop)
}
