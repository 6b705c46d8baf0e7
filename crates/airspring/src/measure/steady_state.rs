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
//! of a subharmonic cycle. By default `m` goes up to 3; a detector may look further
//! ([`CycleDetector::max_multiple`], up to [`MAX_MULTIPLE`]): law 1 from rest also
//! settles onto cycles of 4, 5 and 7 driving periods (near 12.4–13.5, 23 and
//! 35–50 rad/s), which a test up to 3 takes for non-periodic and runs to the cap.
//!
//! The transmissibility is the range ratio `(max x_s − min x_s) / (max x_t − min x_t)`
//! over that window (the thesis's max/min ratio, on one steady cycle).
//!
//! A run that starts near its cycle (a continuation's warm start) can also be found
//! steady by the state itself ([`CycleDetector::with_state_test`]): the drive has
//! the same phase at every period end, so a state that repeats there repeats for
//! ever — the cycle is a fixed point of the period map (the Poincaré map of the
//! forced system; Guckenheimer & Holmes 1983, §1.5). When `x_s, v_s, x_t, v_t` and
//! the spring's air at a period end equal those at the period end before (or at the
//! start) to the tolerance — positions to `tolerance × range` over the period,
//! velocities to `tolerance × ω × range`, the air to `tolerance ×` its range over the
//! period — the period just ended is the steady cycle: one period instead of the
//! three the extremes' comparison takes.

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
    /// After how many driving periods the steady response repeats (1, 2, 3, … up to
    /// the detector's [`CycleDetector::max_multiple`]; 0 if not converged).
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
    /// The longest cycle looked for, in driving periods (1 ≤ m ≤ [`MAX_MULTIPLE`];
    /// [`CycleDetector::DEFAULT_MAX_MULTIPLE`] unless set).
    pub max_multiple: usize,
    start_s: f64,
    current: Extremes,
    /// Extremes of the last completed periods, newest first.
    history: [Extremes; HISTORY],
    completed: u64,
    converged: bool,
    window_periods: usize,
    repeat: Option<StateRepeat>,
}

/// The state at the last period end and the air's extremes over the current period,
/// for [`CycleDetector::with_state_test`].
#[derive(Debug, Clone, Copy, PartialEq)]
struct StateRepeat {
    /// Driving frequency (rad/s): the velocities' scale is ω × range.
    omega_rad_s: f64,
    /// `x_s, v_s, x_t, v_t`, spring air at the last period end (or the start).
    last: [f64; STATE_TESTED],
    /// The spring air's (max, min) over the current period.
    air: (f64, f64),
}

/// How many state slots the state test compares: `x_s, v_s, x_t, v_t` and the
/// spring's air (the thesis's five; an element's own fast states follow them).
pub const STATE_TESTED: usize = 5;

/// The longest cycle a detector can look for, in driving periods.
pub const MAX_MULTIPLE: usize = crate::limits::MAX_STEADY_PERIOD_MULTIPLE;

/// Completed periods kept: a cycle of `m` periods is compared with the `m` before.
const HISTORY: usize = 2 * MAX_MULTIPLE;

impl CycleDetector {
    /// Fewest periods before convergence may be declared, from rest: the start-up's
    /// first periods can repeat by accident while the transient still grows.
    pub const DEFAULT_MIN_CYCLES: u64 = 4;

    /// The longest cycle looked for unless set: the response at the driving period,
    /// at half and at a third of it.
    pub const DEFAULT_MAX_MULTIPLE: usize = 3;

    /// A detector for a drive of period `period_s` starting at `start_s`.
    pub fn new(period_s: f64, start_s: f64, tolerance: f64) -> Self {
        Self {
            period_s,
            tolerance,
            min_cycles: Self::DEFAULT_MIN_CYCLES,
            max_multiple: Self::DEFAULT_MAX_MULTIPLE,
            start_s,
            current: EMPTY,
            history: [EMPTY; HISTORY],
            completed: 0,
            converged: false,
            window_periods: 1,
            repeat: None,
        }
    }

    /// The detector with the state test as well (see the module documentation),
    /// starting from `start` (`x_s, v_s, x_t, v_t`, spring air) under a drive of
    /// `omega_rad_s`.
    pub fn with_state_test(mut self, start: [f64; STATE_TESTED], omega_rad_s: f64) -> Self {
        self.repeat = Some(StateRepeat {
            omega_rad_s,
            last: start,
            air: (start[4], start[4]),
        });
        self
    }

    /// Whether the state test is on.
    pub fn tests_state(&self) -> bool {
        self.repeat.is_some()
    }

    /// Takes the spring's air at a point of the current period (state test only).
    #[inline]
    pub fn observe_air(&mut self, air_kg: f64) {
        if let Some(r) = &mut self.repeat {
            r.air = (r.air.0.max(air_kg), r.air.1.min(air_kg));
        }
    }

    /// [`Self::close_period`] with the state at the period end, for the state test.
    pub fn close_period_state(&mut self, state: [f64; STATE_TESTED]) -> bool {
        let (xs, xt) = (state[0], state[2]);
        self.observe(xs, xt);
        self.observe_air(state[4]);
        let repeats = self.repeat.as_ref().is_some_and(|r| {
            let c = &self.current;
            let tol = self.tolerance;
            let (rs, rt, ra) = (c[0] - c[1], c[2] - c[3], r.air.0 - r.air.1);
            let scale = [rs, r.omega_rad_s * rs, rt, r.omega_rad_s * rt, ra];
            (0..STATE_TESTED).all(|i| (state[i] - r.last[i]).abs() <= tol * scale[i])
        });
        if let Some(r) = &mut self.repeat {
            r.last = state;
            r.air = (state[4], state[4]);
        }
        let converged_before = self.converged;
        let by_extremes = self.close_period(xs, xt);
        if repeats && !converged_before && !by_extremes {
            self.converged = true;
            self.window_periods = 1;
        }
        self.converged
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
        for m in 1..=self.max_multiple.clamp(1, MAX_MULTIPLE) {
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

    /// `x_s, v_s, x_t, v_t, air` of a response at the drive `w` with a transient of
    /// size `e` at 9 rad/s decaying at 1/s.
    fn state(w: f64, e: f64, t: f64) -> [f64; STATE_TESTED] {
        let d = e * (-t).exp();
        [
            (w * t).sin() + d * (9.0 * t).sin(),
            w * (w * t).cos() + d * (9.0 * (9.0 * t).cos() - (9.0 * t).sin()),
            0.5 * (w * t).sin(),
            0.5 * w * (w * t).cos(),
            1.0 + 0.01 * (w * t).cos(),
        ]
    }

    /// Feeds whole periods of [`state`] through the state test; the period it
    /// converged in.
    fn feed_states(w: f64, e: f64, periods: u64) -> (Option<u64>, CycleDetector) {
        let p = std::f64::consts::TAU / w;
        let mut d = CycleDetector::new(p, 0.0, 1e-3).with_state_test(state(w, e, 0.0), w);
        d.min_cycles = 1;
        for k in 0..periods {
            for j in 0..200 {
                let y = state(w, e, (k as f64 + j as f64 / 200.0) * p);
                d.observe(y[0], y[2]);
                d.observe_air(y[4]);
            }
            if d.close_period_state(state(w, e, (k + 1) as f64 * p)) {
                return (Some(k + 1), d);
            }
        }
        (None, d)
    }

    #[test]
    fn a_state_that_repeats_at_the_period_end_is_steady_after_one_period() {
        let (n, d) = feed_states(4.0, 0.0, 10);
        assert_eq!(n, Some(1));
        assert_eq!(d.result().period_multiple, 1);
        let (rs, rt) = d.ranges_m();
        assert!(
            (rs - 2.0).abs() < 1e-3 && (rt - 1.0).abs() < 1e-3,
            "{rs} {rt}"
        );
        // A transient of 0.2 (a tenth of the range), decaying by e^{-π/2} = 0.21 a
        // period: the state changes by ~0.8 of its size over a period, so the test
        // (1e-3 of the range 2 in x_s) passes once it is below ~2.5e-3 at the
        // period's start, and not before it is below ~1e-2.
        let (n, _) = feed_states(4.0, 0.2, 40);
        let n = n.expect("converges once the transient is gone");
        let p = std::f64::consts::TAU / 4.0;
        let at_start = 0.2 * (-((n - 1) as f64) * p).exp();
        let one_before = at_start / (-p).exp();
        assert!(
            at_start < 1e-2 && one_before > 2.5e-3,
            "converged after {n} periods, the transient {at_start:.2e} at the last one's start"
        );
    }

    #[test]
    fn a_cycle_of_five_periods_is_found_only_when_looked_for() {
        // A response repeating every 5 driving periods (a fifth-frequency component,
        // as law 1 shows near 47–50 rad/s), with a transient decaying at 1/s.
        let w = 40.0;
        let p = std::f64::consts::TAU / w;
        let f = |t: f64| {
            (
                (0.2 * w * t + 0.3).sin() + 0.5 * (w * t).sin() + (-t).exp() * (7.0 * t).sin(),
                (w * t).sin(),
            )
        };
        let mut d = CycleDetector::new(p, 0.0, 1e-3);
        assert_eq!(feed(&mut d, f, 100), None, "up to 3 periods: never steady");
        let mut d = CycleDetector::new(p, 0.0, 1e-3);
        d.max_multiple = MAX_MULTIPLE;
        let n = feed(&mut d, f, 100).expect("a five-period cycle");
        assert_eq!(d.result().period_multiple, 5);
        // The ten periods compared (1.57 s) must change by less than 1e-3 of the
        // range ~3: the transient e^{-t} below 3e-3 at their start, t_end ≥ 5.8 +
        // 1.57 s; and they do once it is ten times smaller (t_end ≤ 8.1 + 1.57 s).
        // Not before it is within ten times the tolerance (t_end > 3.5 + 1.57 s).
        let t = n as f64 * p;
        assert!(
            (5.0..9.7).contains(&t),
            "steady after {n} periods ({t:.2} s)"
        );
        let (rs, _) = d.ranges_m();
        // The window is the whole five-period cycle: the full range of the
        // fifth-frequency component and the drive's on it.
        assert!(rs > 2.5, "{rs}");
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
