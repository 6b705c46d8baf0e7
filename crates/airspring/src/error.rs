//! Typed errors. The library never prints or exits; the binary decides how to
//! tell a person.

use std::fmt;
use std::path::PathBuf;

mod input;
mod run;
mod studies;

pub use input::{ConfigError, DataError, ThesisInputError, ThesisInputProblem};
pub use run::SimError;
pub use studies::{
    ChangingSetting, ImpulseError, StiffnessError, TerrainError, WarmStartError,
    DISPLACEMENT_REQUIREMENT, DURATION_REQUIREMENT, NOT_FREE_REQUIREMENT, VELOCITY_REQUIREMENT,
};

/// One bad parameter value: which key, what it was, what it must be.
#[derive(Debug, Clone, PartialEq)]
pub struct Problem {
    /// Dotted key, as in the TOML config (`vehicle.sprung_mass_kg`).
    pub key: String,
    /// The offending value (SI).
    pub value: f64,
    /// What the value must satisfy.
    pub requirement: String,
    /// The value as the config writes it, for a key that is not a number (a name
    /// `"approach-accel"`, a flag `true`); `None` shows `value`.
    pub shown: Option<String>,
}

impl Problem {
    /// A bad number.
    pub fn number(key: impl Into<String>, value: f64, requirement: impl Into<String>) -> Self {
        Self {
            key: key.into(),
            value,
            requirement: requirement.into(),
            shown: None,
        }
    }

    /// A bad name or flag, shown as the config writes it (`"rk4"`, `true`).
    pub fn text(
        key: impl Into<String>,
        shown: impl Into<String>,
        requirement: impl Into<String>,
    ) -> Self {
        Self {
            key: key.into(),
            value: f64::NAN,
            requirement: requirement.into(),
            shown: Some(shown.into()),
        }
    }

    /// The value as a person reads it: the config's text, or the number.
    pub fn shown_value(&self) -> String {
        match &self.shown {
            Some(s) => s.clone(),
            None => Shown(self.value).to_string(),
        }
    }
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} = {}: {}",
            self.key,
            self.shown_value(),
            self.requirement
        )
    }
}

/// A parameter set that failed validation; lists every problem found.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub struct InvalidParameters {
    /// All problems, in the order the checks ran.
    pub problems: Vec<Problem>,
}

impl fmt::Display for InvalidParameters {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "invalid parameters:")?;
        for p in &self.problems {
            write!(f, "\n  {p}")?;
        }
        Ok(())
    }
}

/// A number as a person reads it: plain in the everyday range, in exponent form
/// when very large or very small (`1e300`, not three hundred digits).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shown(pub f64);

impl fmt::Display for Shown {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let v = self.0;
        let a = v.abs();
        if v.is_finite() && v != 0.0 && !(1e-4..1e9).contains(&a) {
            write!(f, "{v:e}")
        } else {
            write!(f, "{v}")
        }
    }
}

/// A fit that cannot be set up or run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FitError {
    /// `--params` named a parameter that does not exist.
    #[error("unknown fit parameter `{name}` (known: {known})")]
    UnknownParameter {
        /// The name given.
        name: String,
        /// The names that exist.
        known: String,
    },
    /// A parameter named twice.
    #[error("fit parameter `{name}` is given twice (perhaps as its key and its alias)")]
    DuplicateParameter {
        /// The name.
        name: String,
    },
    /// Nothing to fit.
    #[error("no fit parameters given")]
    NoParameters,
    /// Bounds that cannot be used.
    #[error("bounds for `{name}` ({lo} : {hi}): {reason}")]
    BadBounds {
        /// The parameter.
        name: String,
        /// Lower bound (SI).
        lo: f64,
        /// Upper bound (SI).
        hi: f64,
        /// What is wrong.
        reason: String,
    },
    /// Bounds given for a parameter that is not fitted.
    #[error("bounds given for `{name}`, which is not among the fitted parameters ({fitted})")]
    BoundsForUnfitted {
        /// The parameter.
        name: String,
        /// The fitted parameters.
        fitted: String,
    },
    /// Fewer data points than parameters.
    #[error("{points} data value(s) cannot determine {params} parameter(s)")]
    TooFewPoints {
        /// Data values (residuals).
        points: usize,
        /// Fitted parameters.
        params: usize,
    },
    /// A simulation of a data point failed at the starting values.
    #[error("{point}: the simulation failed: {message}")]
    StartFailed {
        /// Which data point, at which values.
        point: String,
        /// Why.
        message: String,
    },
    /// A data row whose configuration is not a valid parameter set with the base.
    #[error("row {row} (line {line}): {label}: {reason}")]
    BadPoint {
        /// 1-based data row.
        row: usize,
        /// 1-based line in the file.
        line: usize,
        /// The row's configuration.
        label: String,
        /// What is wrong.
        reason: String,
    },
    /// The optimiser itself failed.
    #[error("the optimiser failed: {0}")]
    Optimiser(String),
    /// An iteration or restart count outside its limits.
    #[error("{what} {value}: must lie in {min} … {max}")]
    Count {
        /// `--max-iterations` or `restarts`.
        what: &'static str,
        /// The count given.
        value: u64,
        /// Fewest.
        min: u64,
        /// Most ([`crate::limits::MAX_ITERATIONS`], [`crate::limits::MAX_FIT_RESTARTS`]).
        max: u64,
    },
}

/// A design study (`analysis::optimize`) that cannot be set up or run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum OptimizeError {
    /// `--vary` named a parameter that does not exist.
    #[error("unknown parameter `{name}` (known: {known})")]
    UnknownParameter {
        /// The name given.
        name: String,
        /// The names that exist.
        known: String,
    },
    /// A parameter varied twice (perhaps under two names).
    #[error("`{name}` is varied twice")]
    DuplicateParameter {
        /// The name.
        name: String,
    },
    /// The driving frequency is what the band objectives sweep.
    #[error(
        "`{name}` is what the band objectives sweep (give the band with --from, --to, --points)"
    )]
    SweptParameter {
        /// The name.
        name: String,
    },
    /// A `NAME=LO:HI` that is not a range.
    #[error("`{spec}`: {reason}")]
    BadRange {
        /// The text given.
        spec: String,
        /// What is wrong.
        reason: String,
    },
    /// A bound outside the parameter's valid range.
    #[error("`{name}` {which} bound {value} {unit}: {reason}")]
    OutOfRange {
        /// The parameter.
        name: String,
        /// `lower`, `upper` or `middle`.
        which: &'static str,
        /// The bound, in the name's unit.
        value: f64,
        /// That unit.
        unit: &'static str,
        /// What validation said.
        reason: String,
    },
    /// Nothing to vary.
    #[error("nothing to vary")]
    NoParameters,
    /// A metric name that does not exist.
    #[error("unknown metric `{name}` (known: {known})")]
    UnknownMetric {
        /// The name given.
        name: String,
        /// The names that exist.
        known: String,
    },
    /// A constraint that cannot be read.
    #[error("constraint `{spec}`: {reason}")]
    BadConstraint {
        /// The text given.
        spec: String,
        /// What is wrong.
        reason: String,
    },
    /// A metric measured over a road, asked of a study on the sine terrain.
    #[error("{role} `{metric}` is measured over a road, and the scenario's terrain is the sine of the bench: give a road (--road SPEC, e.g. --road iso8608:C, or a [terrain] kind other than \"sine\"), or a band metric (mean-transmissibility, max-transmissibility, wk-transmissibility)")]
    NeedsRoad {
        /// The metric.
        metric: String,
        /// `objective` or `constraint`.
        role: &'static str,
    },
    /// A Pareto study of one metric against itself.
    #[error("--pareto needs two different metrics, got `{metric}` twice")]
    SameMetric {
        /// The metric.
        metric: String,
    },
    /// No frequency to run.
    #[error("the frequency band is empty or not all > 0 rad/s")]
    BadBand,
    /// A global stage of too few or too many points.
    #[error("{samples} points: the global stage needs {min} … {max}")]
    Samples {
        /// The points asked for.
        samples: usize,
        /// [`crate::limits::MIN_SEARCH_SAMPLES`].
        min: usize,
        /// [`crate::limits::MAX_SEARCH_SAMPLES`].
        max: usize,
    },
    /// A driving frequency of the band at which a design cannot be run or its
    /// transmissibility measured (as `sweep` refuses it).
    #[error("at ω = {omega_rad_s} rad/s: {reason}")]
    BandPoint {
        /// The driving frequency (rad/s).
        omega_rad_s: f64,
        /// Why (what validation said).
        reason: String,
    },
    /// The road ride of a design cannot be run or measured (as `ride` refuses it).
    #[error("the road ride: {0}")]
    Road(String),
    /// Every evaluated design failed to run.
    #[error("every evaluated design failed to run; the first: {message}")]
    AllFailed {
        /// The first failure.
        message: String,
    },
    /// The search itself failed.
    #[error("the search failed: {0}")]
    Search(String),
    /// A robust neighbourhood that is not a fraction of the range.
    #[error("{radius}: the robust radius is a fraction of each variable's range, > 0 and ≤ {max}")]
    RobustRadius {
        /// The fraction given.
        radius: f64,
        /// The largest allowed.
        max: f64,
    },
}

/// Everything the library can fail with.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Bad parameter values.
    #[error(transparent)]
    InvalidParameters(#[from] InvalidParameters),
    /// A run that cannot go on.
    #[error(transparent)]
    Simulation(#[from] SimError),
    /// A bad thesis input file.
    #[error(transparent)]
    ThesisInput(#[from] ThesisInputError),
    /// A bad TOML config.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// A road input that cannot be built.
    #[error(transparent)]
    Terrain(#[from] TerrainError),
    /// A bad CSV file or value.
    #[error("{0}")]
    Data(String),
    /// A dynamic-stiffness test that cannot be set up.
    #[error(transparent)]
    Stiffness(#[from] StiffnessError),
    /// A bad data file (recording, fit data).
    #[error(transparent)]
    DataFile(#[from] DataError),
    /// A fit that cannot be set up or run.
    #[error(transparent)]
    Fit(#[from] FitError),
    /// An impulse response that cannot be analysed.
    #[error(transparent)]
    Impulse(#[from] ImpulseError),
    /// A design study that cannot be set up or run.
    #[error(transparent)]
    Optimize(#[from] OptimizeError),
    /// A file that could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// What the OS said.
        source: std::io::Error,
    },
}

impl Error {
    /// Whether the error is the input's (a value, a file, a setting the user can
    /// fix), not the run's: one classification for every front end (the CLI's exit
    /// code 2, against 1 for a run that failed on its own).
    pub fn is_bad_input(&self) -> bool {
        match self {
            Error::InvalidParameters(_)
            | Error::ThesisInput(_)
            | Error::Config(_)
            | Error::Terrain(_)
            | Error::Data(_)
            | Error::Stiffness(_)
            | Error::DataFile(_) => true,
            Error::Fit(e) => !matches!(e, FitError::StartFailed { .. } | FitError::Optimiser(_)),
            Error::Optimize(e) => !matches!(
                e,
                OptimizeError::AllFailed { .. } | OptimizeError::Search(_)
            ),
            Error::Impulse(e) => !matches!(e, ImpulseError::TooFewExtrema { .. }),
            Error::Simulation(_) | Error::Io { .. } => false,
        }
    }
}

/// The library's result type.
pub type Result<T, E = Error> = std::result::Result<T, E>;
