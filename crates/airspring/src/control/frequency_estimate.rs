//! An online estimate of a signal's frequency from its upward zero crossings:
//! `ω̂ = 2π / (t_k − t_{k−1})`, the inverse of the last full period (MODEL.md
//! "Laws on a road").
//!
//! For laws that need "the" frequency of a motion that has no single driving
//! frequency (law 2's cut-off on a random road): the body of a quarter car on a
//! road responds narrow-band around its natural frequency, and the time between
//! its upward crossings of equilibrium follows the frequency it moves at. The
//! estimate changes only at an upward crossing, a sign change of `x`, so a law
//! that declares `x` as a switching function has its decision located exactly
//! there by the adaptive driver. A crossing closer than `min_period_s` to the last
//! one is chatter, not a period, and is ignored (the rule of the thesis's
//! `compt`, 0.05 s). Between samples the crossing time is interpolated linearly
//! (exact when the sample is a located event, as in the adaptive driver).
//!
//! Before two crossings there is no estimate.

use std::f64::consts::TAU;

/// The thesis's chatter rule for zero crossings (listing `compt`: 0.05 s).
pub const DEFAULT_MIN_PERIOD_S: f64 = 0.05;

/// Frequency of a signal from the period between its upward zero crossings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ZeroCrossingFrequency {
    /// Crossings closer than this to the last counted one are ignored (s).
    pub min_period_s: f64,
    last: Option<(f64, f64)>,
    last_crossing_s: Option<f64>,
    estimate_rad_s: Option<f64>,
}

impl ZeroCrossingFrequency {
    /// An estimator with no estimate yet.
    pub fn new(min_period_s: f64) -> Self {
        Self {
            min_period_s,
            last: None,
            last_crossing_s: None,
            estimate_rad_s: None,
        }
    }

    /// Takes the signal `x` at time `t` (increasing); returns whether the estimate
    /// changed (at an upward crossing, `x ≤ 0` before and `x > 0` now).
    pub fn observe(&mut self, t: f64, x: f64) -> bool {
        let before = self.last.replace((t, x));
        let Some((t0, x0)) = before else {
            return false;
        };
        if !(x0 <= 0.0 && x > 0.0) || t <= t0 {
            return false;
        }
        let tc = t0 + (t - t0) * (-x0) / (x - x0);
        match self.last_crossing_s {
            Some(prev) if tc - prev <= self.min_period_s => false,
            Some(prev) => {
                self.last_crossing_s = Some(tc);
                self.estimate_rad_s = Some(TAU / (tc - prev));
                true
            }
            None => {
                self.last_crossing_s = Some(tc);
                false
            }
        }
    }

    /// The frequency of the last full period (rad/s), once there is one.
    pub fn estimate_rad_s(&self) -> Option<f64> {
        self.estimate_rad_s
    }
}

impl Default for ZeroCrossingFrequency {
    fn default() -> Self {
        Self::new(DEFAULT_MIN_PERIOD_S)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sine_is_estimated_at_its_frequency_and_chatter_is_ignored() {
        let w = 7.3;
        let mut e = ZeroCrossingFrequency::default();
        let dt = 1e-3;
        for k in 0..5000 {
            let t = k as f64 * dt;
            e.observe(t, (w * t - 0.4).sin());
        }
        let got = e.estimate_rad_s().unwrap();
        // Linear interpolation of the crossing on a 1 ms grid: error ~ (ω dt)²/8 of the period.
        assert!((got - w).abs() < 1e-4 * w, "{got}");
        let mut c = ZeroCrossingFrequency::default();
        for (t, x) in [(0.0, -1.0), (0.02, 1.0), (0.03, -1.0), (0.04, 1.0)] {
            c.observe(t, x);
        }
        assert_eq!(
            c.estimate_rad_s(),
            None,
            "0.025 s between crossings is chatter"
        );
    }
}
