//! The settled part of the sprung mass's response and its dominant frequency, as a
//! sweep point measures them ([`crate::analysis::sweep`] records them).

use std::f64::consts::TAU;

use crate::measure::spectrum::dominant_frequency_in_band_hz;

/// Records the sprung mass's displacement, for the spectrum of its settled part.
#[derive(Debug, Clone, Default)]
pub struct SettledSprung {
    /// The settled part starts here, if the run goes on at least [`MIN_SETTLED_S`] past it.
    pub settle_time_s: f64,
    /// Their times (s).
    pub times_s: Vec<f64>,
    /// Sprung-mass displacements (m).
    pub sprung_displacement_m: Vec<f64>,
}

/// The shortest settled window the settle time may leave for the spectrum (s).
pub const MIN_SETTLED_S: f64 = 2.0;

impl SettledSprung {
    /// Times and displacements of the settled part: after the settle time, or — when
    /// a run stopped early because it was already periodic (adaptive steady-state
    /// stop) — its second half.
    pub fn settled(&self) -> (&[f64], &[f64]) {
        let end = self.times_s.last().copied().unwrap_or(0.0);
        let start = if end >= self.settle_time_s + MIN_SETTLED_S {
            self.settle_time_s
        } else {
            end / 2.0
        };
        let i = self.times_s.partition_point(|&t| t <= start);
        (&self.times_s[i..], &self.sprung_displacement_m[i..])
    }
}

impl SettledSprung {
    /// Times and displacements in `[from_s, to_s)`.
    pub fn between(&self, from_s: f64, to_s: f64) -> (&[f64], &[f64]) {
        let i = self.times_s.partition_point(|&t| t < from_s - 1e-9);
        let j = self.times_s.partition_point(|&t| t < to_s - 1e-9);
        (&self.times_s[i..j], &self.sprung_displacement_m[i..j])
    }
}

/// Subharmonic orders looked for: the dominant frequency is searched from
/// `f/MAX_SUBHARMONIC_ORDER` up to `MAX_HARMONIC · f` of the driving frequency f.
pub const MAX_SUBHARMONIC_ORDER: f64 = 8.0;

/// See [`MAX_SUBHARMONIC_ORDER`].
pub const MAX_HARMONIC: f64 = 3.0;

/// The dominant frequency of the settled sprung-mass response. The spectrum is
/// searched between `f/8` and `3f` (slow drift of a barely moving body at high driving
/// frequency is not a subharmonic), and only when the window holds at least four
/// driving periods; a shorter window (slow driving) cannot resolve its own peak, and
/// the zero-crossing frequency stands in.
pub fn dominant_response_hz(
    times_s: &[f64],
    sprung_m: &[f64],
    omega_rad_s: f64,
    zero_crossing_hz: Option<f64>,
) -> Option<f64> {
    let f = omega_rad_s / TAU;
    let span_s = match (times_s.first(), times_s.last()) {
        (Some(a), Some(b)) => b - a,
        _ => 0.0,
    };
    if span_s * f < 4.0 {
        return zero_crossing_hz;
    }
    dominant_frequency_in_band_hz(
        times_s,
        sprung_m,
        f / MAX_SUBHARMONIC_ORDER,
        MAX_HARMONIC * f,
    )
}
