//! How the library's errors reach Python. The exception classes are the package's
//! (`python/airspring/_errors.py`: each an `AirspringError` and the builtin it has
//! always been), imported here, so both layers raise the same classes: bad input an
//! `InputError` (a `ValueError`; refused parameters an `InvalidParametersError`
//! carrying every problem as data), a value of the wrong kind an
//! `ArgumentTypeError` (a `TypeError`), a failed run a `SimulationError`.

use airspring::error::InvalidParameters;
use airspring::params::{KeyError, KeyValue};
use pyo3::import_exception;
use pyo3::prelude::*;

import_exception!(airspring._errors, InputError);
import_exception!(airspring._errors, ArgumentTypeError);
import_exception!(airspring._errors, InvalidParametersError);
import_exception!(airspring._errors, UnknownParameterError);
import_exception!(airspring._errors, MissingFileError);
import_exception!(airspring._errors, SimulationError);
import_exception!(airspring._errors, InternalError);

/// Bad input: an `InputError` with the message.
pub(crate) fn value_error(e: impl std::fmt::Display) -> PyErr {
    InputError::new_err(e.to_string())
}

/// One problem's value as Python holds it: a number, a flag, a name, or unset.
#[derive(IntoPyObject)]
enum ProblemValue {
    Number(f64),
    Flag(bool),
    Text(String),
    Unset(Option<()>),
}

impl ProblemValue {
    fn of(v: &KeyValue) -> Self {
        match v {
            KeyValue::Number(x) => Self::Number(*x),
            KeyValue::Bool(b) => Self::Flag(*b),
            KeyValue::Text(s) => Self::Text(s.clone()),
            KeyValue::Unset => Self::Unset(None),
        }
    }

    /// A problem's value: the number, or the config's text of a name (`"rk4"`) or a
    /// flag (`true`) as the Python value.
    fn of_problem(p: &airspring::error::Problem) -> Self {
        match p.shown.as_deref() {
            None => Self::Number(p.value),
            Some("true") => Self::Flag(true),
            Some("false") => Self::Flag(false),
            Some(s) => Self::Text(
                s.strip_prefix('"')
                    .and_then(|s| s.strip_suffix('"'))
                    .unwrap_or(s)
                    .to_string(),
            ),
        }
    }
}

/// Refused parameters: an `InvalidParametersError` with `message` and, as data,
/// one `(key, value, message)` per problem.
pub(crate) fn invalid_parameters_with(message: String, e: &InvalidParameters) -> PyErr {
    let problems: Vec<(String, ProblemValue, String)> = e
        .problems
        .iter()
        .map(|p| {
            (
                p.key.clone(),
                ProblemValue::of_problem(p),
                p.requirement.clone(),
            )
        })
        .collect();
    InvalidParametersError::new_err((message, problems))
}

/// Refused parameters, with the library's message.
pub(crate) fn invalid_parameters(e: InvalidParameters) -> PyErr {
    invalid_parameters_with(e.to_string(), &e)
}

pub(crate) fn key_error(e: KeyError) -> PyErr {
    match e {
        KeyError::WrongType { .. } => ArgumentTypeError::new_err(e.to_string()),
        KeyError::Unknown { .. } => UnknownParameterError::new_err(e.to_string()),
        KeyError::BadValue {
            ref key,
            ref value,
            ref message,
        } => {
            let problem = (key.clone(), ProblemValue::of(value), message.clone());
            InvalidParametersError::new_err((e.to_string(), vec![problem]))
        }
    }
}

/// A library error as Python sees it: refused parameters an
/// `InvalidParametersError`, a failed run a `SimulationError`, the rest an
/// `InputError` (a `ValueError`, as always).
pub(crate) fn library_error(e: airspring::Error) -> PyErr {
    match e {
        airspring::Error::Simulation(_) => SimulationError::new_err(e.to_string()),
        airspring::Error::InvalidParameters(e) => invalid_parameters(e),
        _ => InputError::new_err(e.to_string()),
    }
}
