//! Typed errors. The library never prints or exits; the binary decides how to
//! tell a person.

use std::fmt;
use std::path::PathBuf;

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

/// A simulation that cannot go on: the time and the quantity that went wrong.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum SimError {
    /// A state or derived quantity is NaN or infinite.
    #[error("the run went non-finite at t = {time_s} s: {quantity} = {value}")]
    NonFinite {
        /// Simulated time of the failed evaluation.
        time_s: f64,
        /// Which quantity.
        quantity: &'static str,
        /// Its value.
        value: f64,
    },
    /// An absolute pressure (or the air mass behind it) fell to zero or below.
    #[error("the {quantity} fell to {value} at t = {time_s} s (it must stay > 0)")]
    NonPositive {
        /// Simulated time of the failed evaluation.
        time_s: f64,
        /// Which quantity (`spring pressure (Pa)`, `accumulator air mass (kg)`, …).
        quantity: &'static str,
        /// Its value.
        value: f64,
    },
    /// The orifice flow formula left its domain: the thesis's ratio of gauge
    /// pressures `r` is negative when the downstream side is below atmosphere.
    #[error("the orifice flow is undefined at t = {time_s} s: gauge-pressure ratio r = {ratio} < 0 (the downstream side fell below atmospheric pressure)")]
    FlowOutOfDomain {
        /// Simulated time of the failed evaluation.
        time_s: f64,
        /// The ratio `r = 1 − |Δp|/p₁` (gauge).
        ratio: f64,
    },
    /// A displacement grew past any physical range: the integration went unstable.
    #[error("the run diverged at t = {time_s} s: {quantity} = {value} (beyond ±{limit} m; the step is too coarse for this model)")]
    Diverged {
        /// Simulated time.
        time_s: f64,
        /// Which displacement.
        quantity: &'static str,
        /// Its value (m).
        value: f64,
        /// The limit (m).
        limit: f64,
    },
    /// An adaptive integrator could not meet its tolerance.
    #[error("the step size fell to {step_s} s at t = {time_s} s")]
    StepSizeTooSmall {
        /// Simulated time.
        time_s: f64,
        /// The rejected step.
        step_s: f64,
    },
    /// The adaptive run's step collapsed: the likely cause named.
    #[error("the step size fell to {step_s:.3e} s at t = {time_s} s and the run cannot go on; the model's fastest motion has the rate {rate_per_s:.3e}/s, set by {cause_key} (a parameter that makes the equations stiff, or a state the model cannot follow)")]
    StepCollapsed {
        /// Simulated time.
        time_s: f64,
        /// The rejected step (s).
        step_s: f64,
        /// The fastest rate of the linearised model (1/s).
        rate_per_s: f64,
        /// The parameter behind it.
        cause_key: &'static str,
    },
    /// The adaptive run would take more steps than its cap.
    #[error("the run was stopped at t = {time_s:.6} s after {steps} steps: at its present step of {step_s:.3e} s it would need about {projected:.1e} steps, more than the cap of {limit}; the model's fastest motion has the rate {rate_per_s:.3e}/s, set by {cause_key} (a parameter that makes the equations stiff, or a motion the step cannot resolve)")]
    TooManySteps {
        /// Simulated time.
        time_s: f64,
        /// Steps taken.
        steps: u64,
        /// The present step (s).
        step_s: f64,
        /// Steps the run would need at that step.
        projected: f64,
        /// The cap ([`crate::limits::MAX_ADAPTIVE_STEPS`]).
        limit: u64,
        /// The fastest rate of the linearised model (1/s).
        rate_per_s: f64,
        /// The parameter behind it.
        cause_key: &'static str,
    },
    /// More commands wait in the valve's delay than it holds.
    #[error("the valve's delay valve.delay_s = {delay_s} s holds more than {capacity} commands at t = {time_s} s: the law switches faster than once per {per_switch_s:.3e} s (shorten the delay, or add hysteresis or a dwell time)")]
    ValveDelayFull {
        /// Simulated time.
        time_s: f64,
        /// The delay (s).
        delay_s: f64,
        /// The commands it holds at most.
        capacity: usize,
        /// The delay over the capacity (s).
        per_switch_s: f64,
    },
    /// The adaptive run located more events than its cap.
    #[error("the run was stopped at t = {time_s:.6} s after {events} located events, more than the cap of {limit} (a switching function that keeps changing sign)")]
    TooManyEvents {
        /// Simulated time.
        time_s: f64,
        /// Events located.
        events: u64,
        /// The cap ([`crate::limits::MAX_EVENTS`]).
        limit: u64,
    },
}

/// A value in a thesis input file that could not be read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("line {line}, field `{field}` ({meaning}): {reason}: {text:?}")]
pub struct ThesisInputError {
    /// 1-based line number in the file.
    pub line: usize,
    /// The thesis's name for the field (`ms`, `tw`, …); for a line after the last
    /// field, [`ThesisInputError::AFTER_LAST_FIELD`].
    pub field: &'static str,
    /// What the field means.
    pub meaning: &'static str,
    /// The text found on the line (or `""` past the end of the file).
    pub text: String,
    /// What is wrong with it.
    pub reason: ThesisInputProblem,
}

impl ThesisInputError {
    /// The `field` of a value line after the layout's last field.
    pub const AFTER_LAST_FIELD: &'static str = "(after the last field)";
}

/// What is wrong with a line of a thesis input file (one value a line, then
/// optional text).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ThesisInputProblem {
    /// The file has fewer lines than the layout.
    #[error("the file ends before this field")]
    MissingLine,
    /// A separator line that is not one.
    #[error("expected a line of asterisks between groups")]
    NotASeparator,
    /// A blank line where a value belongs.
    #[error("expected a number, found an empty line")]
    EmptyLine,
    /// The value is not a number.
    #[error("not a number")]
    NotANumber,
    /// The value is `NaN`.
    #[error("NaN is not a value")]
    NaN,
    /// The value is written as infinite (`inf`).
    #[error("an infinite value is not a value")]
    Infinite,
    /// The value's magnitude is beyond the largest double, about 1.8e308.
    #[error(
        "the number overflows: its magnitude is above the largest representable, about 1.8e308"
    )]
    Overflow,
    /// A non-zero value too small to represent: it would read as 0.
    #[error("the number underflows: a non-zero value below about 4.9e-324 would read as 0")]
    Underflow,
    /// A second number on the value's line.
    #[error("a second number, `{second}`, follows the value: the format is one value a line, then optional text")]
    SecondNumber {
        /// The second number as written.
        second: String,
    },
    /// A value line after the layout's last field: a duplicated or extra line
    /// would shift every later value.
    #[error(
        "a value line after the last field (g, gravity): the file has a duplicated or extra line"
    )]
    ExtraValue,
    /// `n` is not 5.
    #[error("the thesis model has 5 equations; n must be 5")]
    WrongEquationCount,
}

/// A TOML configuration that could not be read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{message}")]
pub struct ConfigError {
    /// The parser's message, with the key and the line where it knows them.
    pub message: String,
}

/// A data file (a bench recording, fit data) that could not be read. Every
/// variant names where the bad value is; the caller adds the file's name.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DataError {
    /// No header line at all.
    #[error("the file is empty: it needs a header line naming the columns {expected}")]
    Empty {
        /// The columns the reader needs.
        expected: String,
    },
    /// A header without rows.
    #[error("no data rows after the header")]
    NoRows,
    /// A required column is not in the header.
    #[error("missing column `{column}` (the header has: {found})")]
    MissingColumn {
        /// The column needed (with its accepted unit spellings).
        column: String,
        /// The header as found.
        found: String,
    },
    /// A column given twice (e.g. in metres and in inches).
    #[error("column `{column}` is given twice (as `{first}` and `{second}`)")]
    DuplicateColumn {
        /// The quantity.
        column: String,
        /// Its first header name.
        first: String,
        /// Its second header name.
        second: String,
    },
    /// A cell that is not a valid value.
    #[error("row {row} (line {line}), column `{column}`: {reason}: {text:?}")]
    BadCell {
        /// 1-based data row (the header is not a row).
        row: usize,
        /// 1-based line in the file.
        line: usize,
        /// The column's header name.
        column: String,
        /// The cell as found.
        text: String,
        /// What is wrong with it.
        reason: String,
    },
    /// A line the CSV reader could not split (wrong number of fields, bad UTF-8).
    #[error("line {line}: {message}")]
    Malformed {
        /// 1-based line in the file.
        line: usize,
        /// The CSV reader's message.
        message: String,
    },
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
    #[error("fit parameter `{name}` is given twice")]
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
}

/// What an impulse test's initial velocity must be.
pub const VELOCITY_REQUIREMENT: &str = "the initial velocity must be a non-zero number (m/s)";
/// What an impulse test's initial displacement must be.
pub const DISPLACEMENT_REQUIREMENT: &str = "the initial displacement must be a non-zero number (m)";
/// What an impulse test's duration must be.
pub const DURATION_REQUIREMENT: &str = "the duration must be a number > 0 (s)";
/// Why an impulse test refuses a changing car.
pub const NOT_FREE_REQUIREMENT: &str = "the impulse test measures a free decay, which a load step or the levelling valve would disturb; turn it off";

/// An impulse (free) response that cannot be analysed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ImpulseError {
    /// Too few oscillation extrema for one cycle.
    #[error("the response has {found} extrema above the noise level; one cycle needs 3 (is it overdamped, too short, or not excited?)")]
    TooFewExtrema {
        /// Extrema found.
        found: usize,
    },
    /// Both or neither of the initial conditions.
    #[error("{0}")]
    BadExcitation(String),
    /// No cycle to analyse.
    #[error("cycles = 0: at least one cycle is needed")]
    NoCycles,
    /// The initial velocity is zero or not a number.
    #[error("initial velocity {0} m/s: {VELOCITY_REQUIREMENT}")]
    Velocity(f64),
    /// The initial displacement is zero or not a number.
    #[error("initial displacement {0} m: {DISPLACEMENT_REQUIREMENT}")]
    Displacement(f64),
    /// The duration is not a number > 0.
    #[error("duration {0} s: {DURATION_REQUIREMENT}")]
    Duration(f64),
    /// The car changes during the run, which a free decay cannot have.
    #[error("{0}: {NOT_FREE_REQUIREMENT}")]
    NotFree(ChangingSetting),
    /// Fewer than three samples, or times not increasing.
    #[error("{0}")]
    BadSamples(String),
}

/// A setting that changes the car during a run (a load step, the levelling valve),
/// named as the config writes it: what a free decay and a warm start cannot have.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ChangingSetting {
    /// Dotted key (`vehicle.load_step_kg`).
    pub key: &'static str,
    /// Its value as the config writes it.
    pub shown: String,
}

impl fmt::Display for ChangingSetting {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} = {}", self.key, self.shown)
    }
}

/// A sweep as a continuation (each frequency warm-started from the last one's
/// state) that cannot be.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum WarmStartError {
    /// The fixed-step integrators start from rest.
    #[error("a warm start needs the adaptive integrator, not {integrator}")]
    NotAdaptive {
        /// The integrator's name.
        integrator: &'static str,
    },
    /// The car changes during a run, so a run's end is not where the next starts.
    #[error("{0}: a warm start carries the state from one frequency to the next, and levelling or a load step changes the car during a run")]
    Changing(ChangingSetting),
}

/// A dynamic-stiffness test that cannot be set up (MODEL.md "Dynamic stiffness").
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StiffnessError {
    /// The amplitude is not a finite number > 0.
    #[error("--amplitude {0} m: must be a finite number > 0")]
    BadAmplitude(f64),
    /// A frequency is not a finite number > 0.
    #[error("frequency {0} Hz: must be a finite number > 0")]
    BadFrequency(f64),
    /// An amplitude too small for its first harmonic to be resolved.
    #[error("--amplitude {amplitude_m:e} m: below {min_m:.3e} m, {relative:.1e} of the static height {height_m} m, the stroke's first harmonic is not resolved against the integration's tolerance and the rounding of the spring's height")]
    AmplitudeTooSmall {
        /// X.
        amplitude_m: f64,
        /// The smallest amplitude resolved.
        min_m: f64,
        /// It over H.
        relative: f64,
        /// H.
        height_m: f64,
    },
    /// A frequency below what the rig can run within its caps.
    #[error("frequency {frequency_hz:e} Hz: {reason}; the lowest the rig runs is {min_hz:.3e} Hz")]
    FrequencyTooLow {
        /// f.
        frequency_hz: f64,
        /// The lowest frequency accepted.
        min_hz: f64,
        /// Which cap it meets.
        reason: String,
    },
    /// More frequencies than [`crate::limits::MAX_STIFFNESS_POINTS`], or none.
    #[error("{points} frequencies: give 1 … {max}")]
    Points {
        /// Frequencies given.
        points: usize,
        /// [`crate::limits::MAX_STIFFNESS_POINTS`].
        max: usize,
    },
    /// The static height lies outside the stroke.
    #[error("--static-height {height_m} m: must lie within the stroke [{min_m}, {max_m}] m")]
    StaticHeightOutsideStroke {
        /// H.
        height_m: f64,
        /// Stroke bottom.
        min_m: f64,
        /// Stroke top.
        max_m: f64,
    },
    /// H ± X leaves the stroke.
    #[error("--amplitude {amplitude_m} m: the spring would travel {low_m} … {high_m} m about its static height {height_m} m, beyond the stroke [{min_m}, {max_m}] m")]
    AmplitudeBeyondStroke {
        /// X.
        amplitude_m: f64,
        /// H.
        height_m: f64,
        /// H − X.
        low_m: f64,
        /// H + X.
        high_m: f64,
        /// Stroke bottom.
        min_m: f64,
        /// Stroke top.
        max_m: f64,
    },
}

/// A road input that cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TerrainError {
    /// A profile road asked for without its points.
    #[error("terrain.kind = \"profile\" needs the profile's points: terrain.profile_file = {file:?} must be read first (io::profile::read; the CLI does)")]
    ProfileNotLoaded {
        /// The file named.
        file: String,
    },
    /// Fewer than two points.
    #[error("the profile has {points} point(s); it needs at least 2")]
    TooFewPoints {
        /// Points given.
        points: usize,
    },
    /// A distance that does not increase.
    #[error("profile point {index}: distance {distance_m} m does not increase (the point before is at {previous_m} m)")]
    NotIncreasing {
        /// 1-based point.
        index: usize,
        /// Its distance (m).
        distance_m: f64,
        /// The previous point's distance (m).
        previous_m: f64,
    },
    /// A height or a slope beyond a road's physical range
    /// ([`crate::excitation::bounds`]).
    #[error("profile point {index}: height {height_m} m with slope {slope:.3e} from the point before: a road height must lie within ±{max_height_m} m and its slope within ±{max_slope:e}")]
    OutOfRange {
        /// 1-based point.
        index: usize,
        /// Its height (m).
        height_m: f64,
        /// The slope dz/dx from the point before (0 at the first).
        slope: f64,
        /// The bound on a height (m).
        max_height_m: f64,
        /// The bound on a slope.
        max_slope: f64,
    },
    /// A value that is not a finite number.
    #[error("profile point {index}: {quantity} = {value} is not a finite number")]
    NonFinite {
        /// 1-based point.
        index: usize,
        /// `distance (m)` or `height (m)`.
        quantity: &'static str,
        /// The value.
        value: f64,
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
