//! The errors and refusals of the studies built on runs: impulse tests, warm
//! starts, dynamic stiffness, roads.

use std::fmt;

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
    /// The distance between a two-track road's tracks is not a width.
    #[error("the two tracks' distance {track_m} m (the vehicle's front track) must be a finite number >= 0 and at most {max_m} m")]
    TrackWidth {
        /// The distance asked for (m).
        track_m: f64,
        /// The widest road ([`crate::excitation::two_track::MAX_TRACK_M`], m).
        max_m: f64,
    },
}
