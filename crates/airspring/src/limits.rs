//! The upper limits of every count a run or a study makes, checked before
//! anything is allocated or run, so that no input can exhaust memory or hang.
//!
//! Each limit is far above what a study of this model needs (the thesis's runs
//! take 60 000 steps and 1 200 output rows; the figures 100–200 points a curve)
//! and far below what would take hours or gigabytes.

/// Steps of a fixed-step run (the thesis integrator, RK4): about 12 s of
/// computation at 120 ns a step.
pub const MAX_FIXED_STEPS: f64 = 1e8;

/// Accepted steps of an adaptive run: about 10 s of computation at ~1 µs a step.
/// The driver stops a run that reaches it, naming the likely cause.
pub const MAX_ADAPTIVE_STEPS: u64 = 10_000_000;

/// Output rows of one run (`run.duration_s / run.output_interval_s`): a CSV of
/// some 2 GB.
pub const MAX_OUTPUT_ROWS: f64 = 1e7;

/// Points of one sweep curve or frequency grid.
pub const MAX_GRID_POINTS: usize = 100_000;

/// Nodes of an ISO 8608 road's synthesis grid (16 a wavelength of the band's top,
/// rounded up to a power of two): about 400 MB and 3 s to synthesise, a 185 km
/// road in the standard band (0.011–2.83 cycles/m).
pub const MAX_ROAD_GRID_NODES: f64 = 8_388_608.0;

/// The longest cycle a steady-state test looks for, in driving periods
/// (`solver.max_period_multiple`): 24 periods' extremes kept.
pub const MAX_STEADY_PERIOD_MULTIPLE: usize = 12;

/// Located events of one adaptive run.
pub const MAX_EVENTS: u64 = 10_000_000;

/// Iterations of one local optimisation (a fit's Nelder–Mead, per restart).
pub const MAX_ITERATIONS: u64 = 1_000_000;

/// The latest time a run may reach (s): beyond it the time's round-off
/// (2⁻⁵² t, 1.2e-10 s at 1e6 s) eats into the integrators' steps and the events'
/// location.
pub const MAX_TIME_S: f64 = 1e6;

/// Fewest steps the adaptive integrator takes per driving period (its dense
/// output and the steady-state detector need about this many): for predicting a
/// run's step count from its driving frequency.
pub const ADAPTIVE_STEPS_PER_PERIOD: f64 = 10.0;

/// The step of an explicit method on the fastest eigenvalue λ of the linearised
/// model: Dormand–Prince 5(4) is stable for |hλ| up to about 3.3 on the negative
/// real axis (Hairer–Wanner II, Fig. IV.2.1); the thesis's predictor–corrector and
/// RK4 are held to `hλ ≤ FIXED_STEP_STABILITY`.
pub const ADAPTIVE_STABILITY: f64 = 3.3;

/// See [`ADAPTIVE_STABILITY`]: the fixed-step integrators' bound on `hλ` (RK4's
/// real-axis limit is 2.79; the thesis's predictor–corrector's is smaller, and 0.5
/// keeps both accurate as well as stable).
pub const FIXED_STEP_STABILITY: f64 = 0.5;

/// Fewest points of an optimisation's global stage (`optimize --samples`,
/// Python's `samples`): a grid needs both ends.
pub const MIN_SEARCH_SAMPLES: usize = 2;

/// Most points of an optimisation's global stage: each a run per band frequency,
/// so far beyond any useful study already.
pub const MAX_SEARCH_SAMPLES: usize = 1_000_000;

/// Frequencies of one dynamic-stiffness curve (`stiffness --points`, Python's
/// `frequencies_hz`): each takes up to thousands of cycles.
pub const MAX_STIFFNESS_POINTS: usize = 10_000;

/// Speeds of one ride sweep (`ride --speeds FROM:TO:N`, Python's `speeds_m_s`).
pub const MAX_RIDE_SPEEDS: usize = MAX_GRID_POINTS;

/// The 1 kHz samples all rides of one ride study keep together (speeds ×
/// configurations × the rows of each): one run's limit, some 560 MB of samples.
pub const MAX_RIDE_STUDY_ROWS: f64 = MAX_OUTPUT_ROWS;

/// Cycles the dynamic-stiffness rig runs at most at one frequency.
pub const MAX_RIG_CYCLES: u32 = 20_000;

/// Fewest cycles the rig's steady test needs (three cycles' harmonics compared):
/// with [`MAX_TIME_S`], the lowest frequency it can measure.
pub const MIN_RIG_CYCLES: u32 = 3;

/// Restarts of a fit's Nelder–Mead after its first run (Python's `restarts`).
pub const MAX_FIT_RESTARTS: u32 = 100;
