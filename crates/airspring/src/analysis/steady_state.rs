//! Steady-state detection for periodic inputs, on exact extremes.
//!
//! The run is cut into driving periods `P = 2π/ω` from its start. In each period
//! the max and min of `x_s` and `x_t` are taken on the integrator's dense output
//! (extremes located at the roots of `v`, plus the step and period ends), so
//! nothing depends on where the steps fall.
//!
//! The response is steady when, for both masses, the max and the min over the last
//! *two* periods differ from those of the two-period windows one and two periods
//! earlier by less than `tolerance × range`. A two-period window holds a whole cycle
//! of a period-1 or a period-2 (half-frequency, subharmonic) response, so both are
//! recognised with the right amplitude; a one-period window would see only half a
//! subharmonic cycle. The response is *subharmonic* if the one-period windows do
//! not repeat from one period to the next.
//!
//! The transmissibility is the range ratio `(max x_s − min x_s) / (max x_t − min x_t)`
//! over the last two periods (the thesis's max/min ratio, on one steady cycle).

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
    /// Whether the steady response repeats only every second period.
    pub subharmonic: bool,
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
    history: [Extremes; 4],
    completed: u64,
    converged: bool,
    subharmonic: bool,
}

impl CycleDetector {
    /// A detector for a drive of period `period_s` starting at `start_s`.
    pub fn new(period_s: f64, start_s: f64, tolerance: f64) -> Self {
        Self {
            period_s,
            tolerance,
            min_cycles: 4,
            start_s,
            current: EMPTY,
            history: [EMPTY; 4],
            completed: 0,
            converged: false,
            subharmonic: false,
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
        self.history.copy_within(0..3, 1);
        self.history[0] = self.current;
        self.current = EMPTY;
        self.observe(xs, xt);
        self.completed += 1;
        if self.completed >= self.min_cycles.max(4) {
            let h = &self.history;
            let w0 = merge(&h[0], &h[1]);
            let w1 = merge(&h[1], &h[2]);
            let w2 = merge(&h[2], &h[3]);
            let steady = self.repeats(&w0, &w1) && self.repeats(&w0, &w2);
            if steady {
                self.converged = true;
                self.subharmonic = !self.repeats(&h[0], &h[1]);
            }
        }
        self.converged
    }

    fn repeats(&self, a: &Extremes, b: &Extremes) -> bool {
        let tol_s = self.tolerance * (a[0] - a[1]);
        let tol_t = self.tolerance * (a[2] - a[3]);
        (a[0] - b[0]).abs() <= tol_s
            && (a[1] - b[1]).abs() <= tol_s
            && (a[2] - b[2]).abs() <= tol_t
            && (a[3] - b[3]).abs() <= tol_t
    }

    /// Whether the response has been found steady.
    pub fn converged(&self) -> bool {
        self.converged
    }

    /// The ranges `(x_s range, x_t range)` over the last two completed periods (or
    /// what there is of them, with the current period if fewer completed).
    pub fn ranges_m(&self) -> (f64, f64) {
        let w = match self.completed {
            0 => self.current,
            1 => merge(&self.history[0], &self.current),
            _ => merge(&self.history[0], &self.history[1]),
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
            subharmonic: self.converged && self.subharmonic,
        }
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
