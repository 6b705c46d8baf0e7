//! How the library's errors reach Python: bad input a `ValueError` (a `TypeError`
//! for a value of the wrong kind), a failed run a `SimulationError`.

use airspring::params::KeyError;
use pyo3::create_exception;
use pyo3::exceptions::{PyRuntimeError, PyTypeError, PyValueError};
use pyo3::prelude::*;

create_exception!(
    airspring,
    SimulationError,
    PyRuntimeError,
    "A run that could not go on (it went non-finite, its step collapsed, …): the message names the time and the quantity."
);

pub(crate) fn value_error(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}

pub(crate) fn key_error(e: KeyError) -> PyErr {
    match e {
        KeyError::WrongType { .. } => PyTypeError::new_err(e.to_string()),
        _ => PyValueError::new_err(e.to_string()),
    }
}

/// A library error as Python sees it: bad input is a `ValueError`, a failed run a
/// `SimulationError`.
pub(crate) fn library_error(e: airspring::Error) -> PyErr {
    match e {
        airspring::Error::Simulation(_) => SimulationError::new_err(e.to_string()),
        _ => PyValueError::new_err(e.to_string()),
    }
}
