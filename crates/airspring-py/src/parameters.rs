//! `NativeParameters`: a parameter set by its dotted keys, always valid.

use airspring::io::{config, thesis_input};
use airspring::params::{dotted, Parameters};
use pyo3::prelude::*;

use crate::convert::{key_value, to_python};
use crate::errors::{invalid_parameters, invalid_parameters_with, key_error, value_error};

/// A parameter set (SI), always valid: the Python `airspring.Parameters` wraps it.
#[pyclass(
    module = "airspring._native",
    name = "NativeParameters",
    skip_from_py_object
)]
#[derive(Clone)]
pub(crate) struct NativeParameters {
    pub(crate) p: Parameters,
}

fn validated(p: Parameters) -> PyResult<NativeParameters> {
    p.validate().map_err(invalid_parameters)?;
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
            invalid_parameters_with(msg, &e)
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
