//! A swept sine, from f1 to f2 over a duration T (MODEL.md "Road inputs"): the
//! fast bench alternative to one run per frequency.
//!
//! `z = a sin φ(t)`, `ż = a 2π f(t) cos φ(t)`, with the instantaneous frequency
//! and phase
//!
//! ```text
//! linear: f(t) = f1 + (f2 − f1) t/T,   φ(t) = 2π (f1 t + (f2 − f1) t²/(2T))
//! log:    f(t) = f1 k^(t/T),           φ(t) = 2π f1 T (k^(t/T) − 1)/ln k,   k = f2/f1
//! ```
//!
//! (e.g. Brandt 2011, *Noise and Vibration Analysis*, §10.6). After T the sine
//! goes on at f2; T is a breakpoint (the sweep rate stops there).

use std::f64::consts::TAU;

use super::{RoadInput, Terrain};
use crate::params::SweepKind;

/// A chirp of amplitude a from f1 to f2 over T.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChirpTerrain {
    /// Amplitude a (m).
    pub amplitude_m: f64,
    /// Start frequency f1 (Hz).
    pub start_hz: f64,
    /// End frequency f2 (Hz).
    pub end_hz: f64,
    /// Sweep time T (s).
    pub duration_s: f64,
    /// Linear or logarithmic.
    pub sweep: SweepKind,
}

impl ChirpTerrain {
    /// Instantaneous frequency f(t) (Hz) and phase φ(t) (rad).
    pub fn frequency_and_phase(&self, t: f64) -> (f64, f64) {
        let (f1, f2, big_t) = (self.start_hz, self.end_hz, self.duration_s);
        if t <= 0.0 {
            return (f1, TAU * f1 * t);
        }
        if t > big_t {
            let (_, phi_end) = self.frequency_and_phase(big_t);
            return (f2, phi_end + TAU * f2 * (t - big_t));
        }
        match self.sweep {
            SweepKind::Linear => (
                f1 + (f2 - f1) * t / big_t,
                TAU * (f1 * t + (f2 - f1) * t * t / (2.0 * big_t)),
            ),
            SweepKind::Log => {
                let k = f2 / f1;
                let g = k.powf(t / big_t);
                (f1 * g, TAU * f1 * big_t * (g - 1.0) / k.ln())
            }
        }
    }
}

impl Terrain for ChirpTerrain {
    #[inline]
    fn road(&self, t_s: f64) -> RoadInput {
        let (f, phi) = self.frequency_and_phase(t_s);
        let (s, c) = phi.sin_cos();
        RoadInput {
            z_m: self.amplitude_m * s,
            zdot_m_s: self.amplitude_m * TAU * f * c,
        }
    }

    fn next_breakpoint_s(&self, t_s: f64) -> Option<f64> {
        (self.duration_s > t_s).then_some(self.duration_s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn phase_rate_is_the_instantaneous_frequency() {
        for sweep in [SweepKind::Linear, SweepKind::Log] {
            let c = ChirpTerrain {
                amplitude_m: 0.01,
                start_hz: 0.5,
                end_hz: 20.0,
                duration_s: 60.0,
                sweep,
            };
            for t in [0.1, 10.0, 33.3, 59.9, 70.0] {
                let dt = 1e-6;
                let (f, _) = c.frequency_and_phase(t);
                let rate = (c.frequency_and_phase(t + dt).1 - c.frequency_and_phase(t - dt).1)
                    / (2.0 * dt * TAU);
                assert!(
                    (rate - f).abs() < 1e-5 * f,
                    "{sweep:?} t = {t}: {rate} vs {f}"
                );
            }
            assert!((c.frequency_and_phase(60.0).0 - 20.0).abs() < 1e-9);
        }
    }
}
