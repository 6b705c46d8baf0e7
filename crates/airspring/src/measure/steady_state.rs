//! Steady-state detection for periodic inputs, on exact extremes.
//!
//! The run is cut into driving periods `P = 2π/ω` from its start. In each period
//! the max and min of `x_s` and `x_t` are taken on the integrator's dense output
//! (extremes located at the roots of `v`, plus the step and period ends), so
//! nothing depends on where the steps fall.
//!
//! The response is steady with period `m P` when, for both masses, the max and the
//! min of each of the last periods differ from those `m` periods earlier by less
//! than `tolerance × range`, for the last `max(m, 2)` periods: for `m = 1` the
//! cycle-to-cycle change over one period and over two, for `m = 2` a half-frequency
//! (subharmonic) response, for `m = 3` the third-frequency one that law 1 shows
//! near 25–30 rad/s. `m = 1` is tried first. The amplitudes are then taken over the
//! last `m` periods, a whole cycle of the response; one period would see only part
//! of a subharmonic cycle.
//!
//! The transmissibility is the range ratio `(max x_s − min x_s) / (max x_t − min x_t)`
//! over that window (the thesis's max/min ratio, on one steady cycle).

use serde::{Deserialize, Serialize};

/// Max and min of both masses over a window: `[max x_s, min x_s, max x_t, min x_t]`.
type Extremes = [f64; 4];

const EMPTY: Extremes = [
    f64::NEG_INFINITY,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::INFINITY,
];

fn merge(a: &Extremes, b: &Extremes) -> Extremes {
    [
        a[0].max(b[0]),
        a[1].min(b[1]),
        a[2].max(b[2]),
        a[3].min(b[3]),
    ]
}

/// What the detector found by the end of a run.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct SteadyState {
    /// Whether the response became periodic before the time cap.
    pub converged: bool,
    /// Driving periods completed.
    pub cycles: u64,
    /// Whether the steady response repeats only every second or third period.
    pub subharmonic: bool,
    /// After how many driving periods the steady response repeats (1, 2 or 3; 0 if
    /// not converged).
    pub period_multiple: u8,
}

/// The running detector.
#[derive(Debug, Clone, PartialEq)]
pub struct CycleDetector {
    /// Driving period (s).
    pub period_s: f64,
    /// Relative tolerance on the cycle-to-cycle change of max and min.
    pub tolerance: f64,
    /// Fewest periods before convergence may be declared.
    pub min_cycles: u64,
    start_s: f64,
    current: Extremes,
    /// Extremes of the last completed periods, newest first.
    history: [Extremes; HISTORY],
    completed: u64,
    converged: bool,
    window_periods: usize,
}

const HISTORY: usize = 6;

impl CycleDetector {
    /// Fewest periods before convergence may be declared, from rest: the start-up's
    /// first periods can repeat by accident while the transient still grows.
    pub const DEFAULT_MIN_CYCLES: u64 = 4;

    /// A detector for a drive of period `period_s` starting at `start_s`.
    pub fn new(period_s: f64, start_s: f64, tolerance: f64) -> Self {
        Self {
            period_s,
            tolerance,
            min_cycles: Self::DEFAULT_MIN_CYCLES,
            start_s,
            current: EMPTY,
            history: [EMPTY; HISTORY],
            completed: 0,
            converged: false,
            window_periods: 1,
        }
    }

    /// The end of the current period (s).
    pub fn period_end_s(&self) -> f64 {
        self.start_s + (self.completed + 1) as f64 * self.period_s
    }

    /// Takes one point of the response in the current period.
    #[inline]
    pub fn observe(&mut self, xs: f64, xt: f64) {
        let c = &mut self.current;
        c[0] = c[0].max(xs);
        c[1] = c[1].min(xs);
        c[2] = c[2].max(xt);
        c[3] = c[3].min(xt);
    }

    /// Ends the current period with the point at its end (which also opens the
    /// next); returns whether the response is now steady.
    pub fn close_period(&mut self, xs: f64, xt: f64) -> bool {
        self.observe(xs, xt);
        self.history.copy_within(0..HISTORY - 1, 1);
        self.history[0] = self.current;
        self.current = EMPTY;
        self.observe(xs, xt);
        self.completed += 1;
        for m in 1..=3usize {
            let checks = m.max(2);
            if self.converged || self.completed < self.min_cycles.max((m + checks) as u64) {
                continue;
            }
            let scale = self.window(0, m);
            if (0..checks).all(|j| self.repeats(&scale, &self.history[j], &self.history[j + m])) {
                self.converged = true;
                self.window_periods = m;
            }
        }
        self.converged
    }

    /// Extremes over `len` completed periods, the newest `from` periods back.
    fn window(&self, from: usize, len: usize) -> Extremes {
        self.history[from..from + len]
            .iter()
            .fold(EMPTY, |acc, h| merge(&acc, h))
    }

    /// Whether `a` and `b` agree to the tolerance, relative to the ranges of `scale`.
    fn repeats(&self, scale: &Extremes, a: &Extremes, b: &Extremes) -> bool {
        let tol_s = self.tolerance * (scale[0] - scale[1]);
        let tol_t = self.tolerance * (scale[2] - scale[3]);
        (a[0] - b[0]).abs() <= tol_s
            && (a[1] - b[1]).abs() <= tol_s
            && (a[2] - b[2]).abs() <= tol_t
            && (a[3] - b[3]).abs() <= tol_t
    }

    /// Whether the response has been found steady.
    pub fn converged(&self) -> bool {
        self.converged
    }

    /// The ranges `(x_s range, x_t range)` over the `m` periods that converged; before
    /// convergence, over the current period and up to two completed ones before it
    /// (a whole cycle of a period-2 response), never the first (the start-up).
    pub fn ranges_m(&self) -> (f64, f64) {
        let w = if self.converged {
            self.window(0, self.window_periods)
        } else {
            let k = (self.completed as usize).saturating_sub(1).min(2);
            merge(&self.window(0, k), &self.current)
        };
        if w[0].is_finite() {
            (w[0] - w[1], w[2] - w[3])
        } else {
            (0.0, 0.0)
        }
    }

    /// The report so far.
    pub fn result(&self) -> SteadyState {
        SteadyState {
            converged: self.converged,
            cycles: self.completed,
            subharmonic: self.converged && self.window_periods > 1,
            period_multiple: if self.converged {
                self.window_periods as u8
            } else {
                0
            },
        }
    }
}

/// Max and min of both masses over the part of a run from a start time on, from
/// the points it is shown (located extremes, step and window ends).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpanExtremes {
    /// Points before this time are not counted (s).
    pub from_s: f64,
    extremes: Extremes,
}

impl SpanExtremes {
    /// Extremes over `[from_s, …)`.
    pub fn new(from_s: f64) -> Self {
        Self {
            from_s,
            extremes: EMPTY,
        }
    }

    /// Takes a point of the response at `t`, if it lies in the span.
    #[inline]
    pub fn observe(&mut self, t: f64, xs: f64, xt: f64) {
        if t >= self.from_s {
            let c = &mut self.extremes;
            c[0] = c[0].max(xs);
            c[1] = c[1].min(xs);
            c[2] = c[2].max(xt);
            c[3] = c[3].min(xt);
        }
    }

    /// The ranges `(x_s range, x_t range)` (m), if any point was in the span.
    pub fn ranges_m(&self) -> Option<(f64, f64)> {
        let w = &self.extremes;
        w[0].is_finite().then(|| (w[0] - w[1], w[2] - w[3]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn feed(det: &mut CycleDetector, f: impl Fn(f64) -> (f64, f64), periods: u64) -> Option<u64> {
        let n = 200;
        for k in 0..periods {
            for j in 0..n {
                let t = (k as f64 + j as f64 / n as f64) * det.period_s;
                let (a, b) = f(t);
                det.observe(a, b);
            }
            let t = (k + 1) as f64 * det.period_s;
            let (a, b) = f(t);
            if det.close_period(a, b) {
                return Some(k + 1);
            }
        }
        None
    }

    #[test]
    fn a_decaying_transient_converges_and_a_growing_one_does_not() {
        let w = 4.0;
        let p = std::f64::consts::TAU / w;
        let mut d = CycleDetector::new(p, 0.0, 1e-3);
        let n = feed(
            &mut d,
            |t| ((w * t).sin() + (-t).exp() * (9.0 * t).sin(), (w * t).cos()),
            40,
        );
        assert!(n.is_some_and(|n| n > 4 && n < 10), "{n:?}");
        assert!(!d.result().subharmonic);
        let mut d = CycleDetector::new(p, 0.0, 1e-3);
        assert_eq!(
            feed(&mut d, |t| (t * (w * t).sin(), (w * t).cos()), 40),
            None
        );
    }

    #[test]
    fn a_half_frequency_response_is_recognised_with_its_full_range() {
        let w = 25.0;
        let p = std::f64::consts::TAU / w;
        let mut d = CycleDetector::new(p, 0.0, 1e-6);
        let n = feed(
            &mut d,
            |t| {
                (
                    2.0 * (0.5 * w * t + 0.3).sin() + 0.5 * (w * t).sin(),
                    (w * t).sin(),
                )
            },
            40,
        );
        assert!(n.is_some(), "never converged");
        assert!(d.result().subharmonic);
        let (rs, _) = d.ranges_m();
        assert!(
            rs > 4.0,
            "the two-period window spans the whole subharmonic cycle: {rs}"
        );
    }
}
