//! Impulse tests: the free response of the sprung mass and its logarithmic
//! decrement (the thesis, "Testing models": "an impulse applied to the
//! suspended mass to initiate an oscillation. Damped natural frequency and
//! damping coefficient values were extracted from the response").
//!
//! [`analyse_free_response`] finds the alternating extrema of a signal (with a
//! hysteresis of 1% of its range, so noise does not make extrema; each refined
//! by a parabola through its three samples), and over the first
//! [`ImpulseOptions::cycles`] cycles
//! - the damped period `T_d` from the extremum times (a least-squares line
//!   `t_k = t_0 + k T_d/2`),
//! - the decay rate `σ = ζ ω_n` from the peak-to-trough ranges
//!   `r_k = |e_{k+1} − e_k|` (a least-squares line through `ln r_k` against the
//!   range's mid time; ranges, not peaks, so an offset of the rest position does
//!   not bias it),
//! - the logarithmic decrement `δ = σ T_d`, the damping ratio
//!   `ζ = δ / sqrt(4π² + δ²)`, the damped frequency `ω_d = 2π/T_d` and the
//!   natural frequency `ω_n = ω_d / sqrt(1 − ζ²)`.
//!
//! For a linear one-mass oscillator these are exact. [`simulate_impulse`] runs
//! the model from an initial sprung-mass velocity or displacement on a still
//! road and analyses `x_s`; [`LinearPrediction`] is MODEL.md's linearisation
//! beside it (the sprung mass on the spring with a rigid tire, so a compliant
//! tire measures a little lower).
//!
//! ```
//! use airspring::analysis::impulse::{simulate_impulse, ImpulseOptions};
//! use airspring::Parameters;
//!
//! let report = simulate_impulse(&Parameters::thesis(), &ImpulseOptions::default())?;
//! let (measured, linear) = (report.response, report.prediction);
//! // The tire's compliance lowers the ring of the closed spring by about 4%.
//! assert!((measured.natural_frequency_rad_s / linear.closed_natural_frequency_rad_s - 0.955).abs() < 0.01);
//! # Ok::<(), airspring::Error>(())
//! ```

use std::f64::consts::{PI, TAU};

use serde::Serialize;

use crate::analysis::changing::changing_setting;
use crate::error::ImpulseError;
use crate::params::Parameters;
use crate::physics::LinearSpring;
use crate::run::{simulate, Sample};

/// The damped oscillation found in a free response.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FreeResponse {
    /// Damped natural frequency `ω_d = 2π/T_d` (rad/s).
    pub damped_frequency_rad_s: f64,
    /// The same in Hz.
    pub damped_frequency_hz: f64,
    /// Damping ratio ζ from the logarithmic decrement.
    pub damping_ratio: f64,
    /// Undamped natural frequency `ω_d / sqrt(1 − ζ²)` (rad/s).
    pub natural_frequency_rad_s: f64,
    /// Logarithmic decrement per cycle δ.
    pub log_decrement: f64,
    /// Cycles used (half cycles / 2).
    pub cycles: f64,
    /// Time of the first extremum used (s).
    pub first_extremum_s: f64,
    /// Half the first peak-to-trough range (m, or the signal's unit).
    pub first_amplitude_m: f64,
    /// Extrema found above the noise level in the whole signal.
    pub extrema_found: usize,
}

/// How an impulse test starts and is analysed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ImpulseOptions {
    /// The excitation.
    pub excitation: Excitation,
    /// Length of the simulated free response (s).
    pub duration_s: f64,
    /// Cycles analysed (at most; fewer if the response dies out first).
    pub cycles: usize,
}

impl Default for ImpulseOptions {
    fn default() -> Self {
        Self {
            excitation: Excitation::Velocity(DEFAULT_IMPULSE_VELOCITY_M_S),
            duration_s: 4.0,
            cycles: 3,
        }
    }
}

impl ImpulseOptions {
    /// Whether the options can make a test: at least one cycle, a non-zero finite
    /// excitation, a duration > 0.
    pub fn check(&self) -> Result<(), ImpulseError> {
        if self.cycles == 0 {
            return Err(ImpulseError::NoCycles);
        }
        match self.excitation {
            Excitation::Velocity(v) if !v.is_finite() || v == 0.0 => {
                return Err(ImpulseError::Velocity(v))
            }
            Excitation::Displacement(x) if !x.is_finite() || x == 0.0 => {
                return Err(ImpulseError::Displacement(x))
            }
            _ => {}
        }
        if !(self.duration_s.is_finite() && self.duration_s > 0.0) {
            return Err(ImpulseError::Duration(self.duration_s));
        }
        Ok(())
    }
}

/// Whether `p` can ring freely: no load step, no levelling valve (either forces the
/// decay or adds air to it).
pub fn check_free_decay(p: &Parameters) -> Result<(), ImpulseError> {
    match changing_setting(p) {
        Some(s) => Err(ImpulseError::NotFree(s)),
        None => Ok(()),
    }
}

/// Default initial sprung-mass velocity of an impulse test (m/s).
pub const DEFAULT_IMPULSE_VELOCITY_M_S: f64 = 0.1;

/// How the free response is started.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Excitation {
    /// An initial sprung-mass velocity (m/s): an impulse.
    Velocity(f64),
    /// An initial sprung-mass displacement from equilibrium (m): a release.
    Displacement(f64),
}

/// MODEL.md's linearised sprung mass on the spring (rigid tire).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LinearPrediction {
    /// `sqrt(k/m_s)` of the closed spring (rad/s).
    pub closed_natural_frequency_rad_s: f64,
    /// `c_s / (2 sqrt(k m_s))` of the closed spring.
    pub closed_damping_ratio: f64,
    /// `ω_n sqrt(1 − ζ²)` of the closed spring (rad/s).
    pub closed_damped_frequency_rad_s: f64,
    /// `sqrt(k_series/m_s)` with the tire spring in series with the closed spring,
    /// `k_series = k k_t/(k + k_t)`, `k_t = m_t ω_t²` (rad/s): the tire mass
    /// neglected, its compliance not. Closer to what the quarter car rings at.
    pub closed_series_natural_frequency_rad_s: f64,
    /// `sqrt(k/m_s)` with the whole accumulator connected (rad/s).
    pub accumulated_natural_frequency_rad_s: f64,
    /// `c_s / (2 sqrt(k m_s))` with the whole accumulator connected.
    pub accumulated_damping_ratio: f64,
}

impl LinearPrediction {
    /// The prediction for a parameter set.
    pub fn of(p: &Parameters) -> Self {
        let lin = LinearSpring::of(p);
        let m_s = p.vehicle.sprung_mass_kg;
        let z = lin.closed_damping_ratio;
        let k = lin.closed_stiffness_n_m;
        let k_t = p.vehicle.tire_mass_kg * p.vehicle.tire_frequency_rad_s.powi(2);
        Self {
            closed_series_natural_frequency_rad_s: (k * k_t / (k + k_t) / m_s).sqrt(),
            closed_natural_frequency_rad_s: lin.closed_natural_frequency_rad_s,
            closed_damping_ratio: z,
            closed_damped_frequency_rad_s: lin.closed_natural_frequency_rad_s
                * (1.0 - z * z).max(0.0).sqrt(),
            accumulated_natural_frequency_rad_s: lin.accumulated_natural_frequency_rad_s,
            accumulated_damping_ratio: p.vehicle.spring_damping_n_s_m
                / (2.0 * (lin.accumulated_stiffness_n_m * m_s).sqrt()),
        }
    }
}

/// A simulated impulse test.
#[derive(Debug, Clone, PartialEq)]
pub struct ImpulseReport {
    /// What the free response shows.
    pub response: FreeResponse,
    /// The linearised prediction.
    pub prediction: LinearPrediction,
    /// The recorded free response, every step.
    pub samples: Vec<Sample>,
    /// The first time the spring left the volume law's stroke, if it did (the thesis
    /// clamps the volume there: what follows is the clamped model's).
    pub stroke_exceeded_at_s: Option<f64>,
}

/// How far an impulse may swing the body before the test is no test of the spring:
/// the initial velocity's swing `|v|/ω_n` against this many times the stroke
/// margin. Past it the free response is the stroke clamp's, not the spring's, and
/// the run ends in a collapsed step: the velocity is the cause to name.
pub const MAX_SWING_PER_MARGIN: f64 = 10.0;

/// The parameter set of an impulse test: still road, the excitation as the
/// initial state, a row every step.
pub fn impulse_parameters(params: &Parameters, opts: &ImpulseOptions) -> Parameters {
    let mut p = *params;
    p.terrain.amplitude_m = 0.0;
    p.run.start_time_s = 0.0;
    p.run.duration_s = opts.duration_s;
    // Half a step, so that rounding in `t ≥ t_next` never skips a step.
    p.run.output_interval_s = 0.5 * p.run.step_s;
    p.run.settle_time_s = 0.0;
    p.run.initial_tire_displacement_m = 0.0;
    p.run.initial_tire_velocity_m_s = 0.0;
    let (x0, v0) = match opts.excitation {
        Excitation::Velocity(v) => (0.0, v),
        Excitation::Displacement(x) => (x, 0.0),
    };
    p.run.initial_sprung_displacement_m = x0;
    p.run.initial_sprung_velocity_m_s = v0;
    p
}

/// Runs an impulse test on the model and analyses the sprung mass's free response.
pub fn simulate_impulse(
    params: &Parameters,
    opts: &ImpulseOptions,
) -> crate::Result<ImpulseReport> {
    opts.check()?;
    check_free_decay(params)?;
    let v = match opts.excitation {
        Excitation::Velocity(v) => v,
        Excitation::Displacement(_) => 0.0,
    };
    let p = impulse_parameters(params, opts);
    // Before anything is allocated: the counts are bounded by validation.
    p.validate()?;
    let lin = LinearSpring::of(&p);
    let a = &p.air_spring;
    let margin_m = (a.design_height_m - a.stroke_min_m).min(a.stroke_max_m - a.design_height_m);
    let swing_m = v.abs() / lin.closed_natural_frequency_rad_s;
    if swing_m > MAX_SWING_PER_MARGIN * margin_m {
        return Err(ImpulseError::BadExcitation(format!(
            "an initial velocity of {v} m/s would swing the body by about |v|/ω_n = {swing_m:.3e} m, far beyond the spring's stroke ({margin_m:.4} m from the design height): at most about {:.3} m/s tests the spring",
            MAX_SWING_PER_MARGIN * margin_m * lin.closed_natural_frequency_rad_s
        ))
        .into());
    }
    let rows = (opts.duration_s / p.run.output_interval_s).ceil() as usize + 2;
    let mut samples: Vec<Sample> = Vec::with_capacity(rows);
    // The run records from its first step on; the initial instant, with the
    // evaluation the run starts from (pressures, height, accelerations), comes first.
    let system = crate::run::stagewise_system(&p)?;
    let state = system.car.initial_state(&p);
    let mut derivative = crate::physics::State::default();
    let evaluation = system
        .evaluate(p.run.start_time_s, &state, &mut derivative)
        .map_err(crate::Error::Simulation)?;
    samples.push(Sample {
        t_s: p.run.start_time_s,
        state,
        derivative,
        evaluation,
        transmissibility_so_far: 0.0,
        levelling: Default::default(),
    });
    let run = simulate(&p, &mut samples)?;
    let t: Vec<f64> = samples.iter().map(|s| s.t_s).collect();
    let xs: Vec<f64> = samples
        .iter()
        .map(|s| s.state.sprung_displacement_m())
        .collect();
    let response = analyse_free_response(&t, &xs, opts.cycles)?;
    Ok(ImpulseReport {
        response,
        prediction: LinearPrediction::of(params),
        samples,
        stroke_exceeded_at_s: run.stroke_exceeded_at_s,
    })
}

/// Finds the damped oscillation in a free response `x(t)` (see the module
/// documentation), over at most `cycles` cycles.
pub fn analyse_free_response(
    t: &[f64],
    x: &[f64],
    cycles: usize,
) -> Result<FreeResponse, ImpulseError> {
    if t.len() != x.len() || t.len() < 3 {
        return Err(ImpulseError::BadSamples(format!(
            "a free response needs at least 3 samples of time and displacement (got {} and {})",
            t.len(),
            x.len()
        )));
    }
    if let Some(i) = t
        .windows(2)
        .position(|w| w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater))
    {
        return Err(ImpulseError::BadSamples(format!(
            "time must increase: sample {} has {} s after {} s",
            i + 2,
            t[i + 1],
            t[i]
        )));
    }
    if let Some(i) = x.iter().position(|v| !v.is_finite()) {
        return Err(ImpulseError::BadSamples(format!(
            "sample {} is not a finite number: {}",
            i + 1,
            x[i]
        )));
    }
    let extrema = extrema(t, x);
    if extrema.len() < 3 {
        return Err(ImpulseError::TooFewExtrema {
            found: extrema.len(),
        });
    }
    let cycles = cycles.max(1);
    // Half cycles used: ranges r_0 … r_{n−1} need n + 1 extrema.
    // Saturating: `--cycles` of 2⁶³ wrapped to 0 half cycles and panicked.
    let half = cycles.saturating_mul(2).min(extrema.len() - 1);
    let used = &extrema[..=half];
    // Damped period from the extremum times: t_k = t_0 + k T_d/2.
    let ks: Vec<f64> = (0..used.len()).map(|k| k as f64).collect();
    let ts: Vec<f64> = used.iter().map(|e| e.0).collect();
    let half_period = slope(&ks, &ts);
    let period = 2.0 * half_period;
    // Decay rate from the ranges against their mid times.
    let mids: Vec<f64> = used.windows(2).map(|w| 0.5 * (w[0].0 + w[1].0)).collect();
    let log_ranges: Vec<f64> = used
        .windows(2)
        .map(|w| (w[1].1 - w[0].1).abs().ln())
        .collect();
    let sigma = if mids.len() >= 2 {
        -slope(&mids, &log_ranges)
    } else {
        0.0
    };
    let omega_d = TAU / period;
    let delta = sigma * period;
    let zeta = delta / (4.0 * PI * PI + delta * delta).sqrt();
    Ok(FreeResponse {
        damped_frequency_rad_s: omega_d,
        damped_frequency_hz: 1.0 / period,
        damping_ratio: zeta,
        natural_frequency_rad_s: omega_d / (1.0 - zeta * zeta).sqrt(),
        log_decrement: delta,
        cycles: half as f64 / 2.0,
        first_extremum_s: used[0].0,
        first_amplitude_m: 0.5 * (used[1].1 - used[0].1).abs(),
        extrema_found: extrema.len(),
    })
}

/// Alternating extrema `(t, x)` with a hysteresis of 1% of the signal's range,
/// each refined by a parabola through its neighbours.
fn extrema(t: &[f64], x: &[f64]) -> Vec<(f64, f64)> {
    let (lo, hi) = x
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let threshold = 0.01 * (hi - lo);
    let mut found = Vec::new();
    if threshold <= 0.0 {
        return found;
    }
    let mut dir = 0i8;
    let mut cand = 0usize;
    for i in 1..x.len() {
        match dir {
            0 => {
                if x[i] - x[0] > threshold {
                    dir = 1;
                    cand = i;
                } else if x[0] - x[i] > threshold {
                    dir = -1;
                    cand = i;
                }
            }
            1 => {
                if x[i] > x[cand] {
                    cand = i;
                } else if x[cand] - x[i] > threshold {
                    found.push(refine(t, x, cand));
                    dir = -1;
                    cand = i;
                }
            }
            _ => {
                if x[i] < x[cand] {
                    cand = i;
                } else if x[i] - x[cand] > threshold {
                    found.push(refine(t, x, cand));
                    dir = 1;
                    cand = i;
                }
            }
        }
    }
    found
}

/// The vertex of the parabola through samples `i − 1, i, i + 1` (the sample
/// itself at the ends or if the parabola is degenerate).
fn refine(t: &[f64], x: &[f64], i: usize) -> (f64, f64) {
    if i == 0 || i + 1 >= x.len() {
        return (t[i], x[i]);
    }
    let (t0, t1, t2) = (t[i - 1], t[i], t[i + 1]);
    let (x0, x1, x2) = (x[i - 1], x[i], x[i + 1]);
    // Divided differences: x ≈ x1 + b (τ − t1) + c (τ − t1)(τ − …); vertex of the quadratic.
    let d01 = (x1 - x0) / (t1 - t0);
    let d12 = (x2 - x1) / (t2 - t1);
    let c = (d12 - d01) / (t2 - t0);
    if c == 0.0 || !c.is_finite() {
        return (t1, x1);
    }
    // p(τ) = x0 + d01 (τ − t0) + c (τ − t0)(τ − t1); p'(τ) = d01 + c (2τ − t0 − t1) = 0.
    let tv = 0.5 * (t0 + t1) - d01 / (2.0 * c);
    if !(tv > t0 && tv < t2) {
        return (t1, x1);
    }
    let xv = x0 + d01 * (tv - t0) + c * (tv - t0) * (tv - t1);
    (tv, xv)
}

/// Least-squares slope of `y` against `x`.
fn slope(x: &[f64], y: &[f64]) -> f64 {
    let n = x.len() as f64;
    let xm = x.iter().sum::<f64>() / n;
    let ym = y.iter().sum::<f64>() / n;
    let (mut sxx, mut sxy) = (0.0, 0.0);
    for (a, b) in x.iter().zip(y) {
        sxx += (a - xm) * (a - xm);
        sxy += (a - xm) * (b - ym);
    }
    sxy / sxx
}

#[cfg(test)]
mod tests {
    use super::*;

    fn damped(zeta: f64, wn: f64, dt: f64, n: usize, offset: f64) -> (Vec<f64>, Vec<f64>) {
        let wd = wn * (1.0 - zeta * zeta).sqrt();
        let t: Vec<f64> = (0..n).map(|i| i as f64 * dt).collect();
        let x = t
            .iter()
            .map(|&t| offset + 0.01 * (-zeta * wn * t).exp() * (wd * t).sin())
            .collect();
        (t, x)
    }

    #[test]
    fn an_exact_damped_sine_gives_its_frequency_and_damping() {
        let (t, x) = damped(0.1, 10.0, 1e-3, 4000, 0.0);
        let r = analyse_free_response(&t, &x, 3).unwrap();
        assert!(
            (r.natural_frequency_rad_s - 10.0).abs() < 1e-3 * 10.0,
            "{r:?}"
        );
        assert!((r.damping_ratio - 0.1).abs() < 1e-3 * 0.1, "{r:?}");
        assert_eq!(r.cycles, 3.0);
    }

    #[test]
    fn an_offset_rest_position_does_not_bias_the_damping() {
        let (t, x) = damped(0.05, 6.0, 1e-3, 8000, 0.003);
        let r = analyse_free_response(&t, &x, 3).unwrap();
        assert!((r.damping_ratio - 0.05).abs() < 1e-3 * 0.05, "{r:?}");
    }

    #[test]
    fn a_signal_without_oscillation_is_an_error() {
        let t: Vec<f64> = (0..100).map(|i| i as f64).collect();
        let x: Vec<f64> = t.iter().map(|t| (-t).exp()).collect();
        let e = analyse_free_response(&t, &x, 3).unwrap_err();
        assert!(matches!(e, ImpulseError::TooFewExtrema { found: 0 }), "{e}");
    }
}
