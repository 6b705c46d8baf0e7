//! The errors of a run that cannot go on.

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
