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
//!
//! One module per function group, as polars-python is laid out: `errors` (how
//! library errors become Python exceptions), `convert` (values across the
//! boundary), `interrupt` (long calls off the GIL, Ctrl-C), then the functions.

mod convert;
mod errors;
mod figures;
mod fit;
mod interrupt;
mod names;
mod optimize;
mod parameters;
mod ride;
mod run;
mod stiffness;
mod study;
mod sweep;

use pyo3::prelude::*;

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<parameters::NativeParameters>()?;
    m.add_function(wrap_pyfunction!(names::names, m)?)?;
    m.add_function(wrap_pyfunction!(run::simulate, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep, m)?)?;
    m.add_function(wrap_pyfunction!(study::evaluate_cases, m)?)?;
    m.add_function(wrap_pyfunction!(fit::fit_data, m)?)?;
    m.add_function(wrap_pyfunction!(run::bench_simulate, m)?)?;
    m.add_function(wrap_pyfunction!(ride::ride, m)?)?;
    m.add_function(wrap_pyfunction!(optimize::optimize, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::frequency_grid, m)?)?;
    m.add_function(wrap_pyfunction!(stiffness::stiffness, m)?)?;
    m.add_function(wrap_pyfunction!(figures::figures, m)?)?;
    m.add_function(wrap_pyfunction!(figures::figure_curves, m)?)?;
    m.add(
        "SimulationError",
        m.py().get_type::<errors::SimulationError>(),
    )?;
    Ok(())
}
