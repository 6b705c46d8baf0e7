//! The dynamic stiffness on a displacement-driven rig (`airspring stiffness`).

use airspring::analysis::stiffness::{
    check_frequencies, check_setup, stiffness_at_until, StiffnessSettings,
};
use airspring::analysis::sweep::DEFAULT_OPEN_DIAMETER_M;
use airspring::io::stiffness_csv;
use airspring::params::{IntegratorKind, LawKind};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;

use crate::convert::{named, table_dict};
use crate::errors::{invalid_parameters, value_error, InputError, SimulationError};
use crate::interrupt::interruptible;
use crate::parameters::NativeParameters;
use crate::sweep::open_diameter;

/// The dynamic stiffness on a displacement-driven rig (`airspring stiffness`):
/// `{column: values}`, the columns of `stiffness --out` then the other fields of
/// each point.
#[pyfunction]
#[pyo3(signature = (params, frequencies_hz, amplitude_m, static_height_m=None, law=None, open_diameter_m=None, progress=None))]
#[allow(clippy::too_many_arguments)]
pub(crate) fn stiffness<'py>(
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
    p.validate().map_err(invalid_parameters)?;
    let mut settings = StiffnessSettings::new(amplitude_m);
    settings.static_height_m = static_height_m;
    check_setup(&p, &settings).map_err(value_error)?;
    // The count and every frequency against the rig's caps, before any runs.
    check_frequencies(&p, &settings, &frequencies_hz)
        .map_err(|e| InputError::new_err(format!("frequencies_hz: {e}")))?;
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
    // The library's stiffness table, the CSV's columns then the others.
    table_dict(py, &stiffness_csv::stiffness_table_detailed(&points))
}
