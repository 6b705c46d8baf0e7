//! The thesis's figures (`airspring figures`): the library's catalogue.

use airspring::analysis::thesis_figures::{
    self, frequency_figures, Drive, HISTORY_FIGURES, SAMPLE_HZ,
};
use airspring::params::IntegratorKind;
use pyo3::prelude::*;
use pyo3::types::PyDict;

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
