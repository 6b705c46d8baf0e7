//! The dynamic stiffness on a displacement-driven rig (`airspring stiffness`).

use airspring::analysis::stiffness::{
    check_frequencies, check_setup, stiffness_at_until, StiffnessPoint, StiffnessSettings,
};
use airspring::analysis::sweep::DEFAULT_OPEN_DIAMETER_M;
use airspring::params::{IntegratorKind, LawKind};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;

use crate::convert::{f64_bytes, named};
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
