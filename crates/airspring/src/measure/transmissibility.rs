//! The thesis program's measurement (listing `compt`, MODEL.md "Measurement"),
//! called after every step.
//!
//! - After the settle time (7 s), running max and min of `x_s` and `x_t`, all
//!   four starting at 0 (so each range contains 0), give
//!   `T = (max x_s − min x_s) / (max x_t − min x_t)`, updated every step once the
//!   tire range is non-zero.
//! - An upward zero crossing of a mass is a step with `x ≥ 0` after one with
//!   `x ≤ 0`. At each: if an earlier crossing lies more than 0.05 s back, the
//!   response frequency is `1/(t − t_prev)` and the snapshot `tran = T` (the value
//!   before this step's max/min update); then `t_prev = t`.
//! - The reported transmissibility is `(tran1 + tran2)/2`.

use serde::{Deserialize, Serialize};

/// Over which part of a run the amplitudes were taken.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Window {
    /// The thesis program's: running max and min after the settle time, with the
    /// zero-crossing snapshots (`compt`).
    #[default]
    ThesisAfterSettle,
    /// The steady cycle the adaptive run found (one, two or three driving periods).
    SteadyCycle,
    /// From the settle time to the end: the adaptive run did not become periodic,
    /// so the value depends on the window.
    SettleToEnd,
    /// The last driving periods: the adaptive run neither became periodic nor
    /// reached its settle time.
    LastPeriods,
}

/// The measurement's results at the end of a run.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Measurement {
    /// The thesis's reported value `(tran1 + tran2)/2`.
    pub transmissibility: f64,
    /// The max/min amplitude ratio after the settle time (`trans`).
    pub transmissibility_maxmin: f64,
    /// Snapshot of T at the sprung mass's last qualifying upward crossing (`tran1`).
    pub tran1: f64,
    /// Snapshot of T at the tire mass's last qualifying upward crossing (`tran2`).
    pub tran2: f64,
    /// Sprung-mass response frequency from its last two upward crossings (Hz), if any.
    pub sprung_response_hz: Option<f64>,
    /// Tire-mass response frequency (Hz), if any.
    pub tire_response_hz: Option<f64>,
    /// Half the sprung-mass range after the settle time (m).
    pub sprung_amplitude_m: f64,
    /// Half the tire-mass range after the settle time (m).
    pub tire_amplitude_m: f64,
    /// Over which part of the run the amplitudes were taken.
    pub window: Window,
}

impl Measurement {
    /// Body over road, `x̂_s / a`: half the sprung mass's range over the sine road's
    /// amplitude `a`. The thesis's T is body over *tire mass* (seed, "the ratio of
    /// suspended mass amplitude to tire mass amplitude"; MODEL.md "Measurement"); a
    /// designer comparing with a road input wants this one beside it. `None` when
    /// the road does not move (`a ≤ 0`) or the ratio is not finite.
    pub fn body_over_road(&self, road_amplitude_m: f64) -> Option<f64> {
        let r = self.sprung_amplitude_m / road_amplitude_m;
        (road_amplitude_m > 0.0 && r.is_finite()).then_some(r)
    }
}

/// The running state of the thesis measurement.
#[derive(Debug, Clone, PartialEq)]
pub struct ThesisMeasurement {
    settle_time_s: f64,
    min_interval_s: f64,
    prev_xs: f64,
    prev_xt: f64,
    tim1: f64,
    tim2: f64,
    freq1: f64,
    freq2: f64,
    xs_max: f64,
    xs_min: f64,
    xt_max: f64,
    xt_min: f64,
    trans: f64,
    tran1: f64,
    tran2: f64,
}

impl ThesisMeasurement {
    /// A measurement that starts at rest (previous values 0, as the listing's
    /// zero-initialised common blocks).
    pub fn new(settle_time_s: f64, min_interval_s: f64) -> Self {
        Self {
            settle_time_s,
            min_interval_s,
            prev_xs: 0.0,
            prev_xt: 0.0,
            tim1: 0.0,
            tim2: 0.0,
            freq1: 0.0,
            freq2: 0.0,
            xs_max: 0.0,
            xs_min: 0.0,
            xt_max: 0.0,
            xt_min: 0.0,
            trans: 0.0,
            tran1: 0.0,
            tran2: 0.0,
        }
    }

    /// The max/min ratio `trans` so far (what an output row shows).
    pub fn transmissibility_so_far(&self) -> f64 {
        self.trans
    }

    /// Takes the state after one step (listing `compt`, in its order).
    #[inline]
    pub fn observe(&mut self, t: f64, xs: f64, xt: f64) {
        if t == 0.0 {
            let (s, m) = (self.settle_time_s, self.min_interval_s);
            *self = Self::new(s, m);
        }
        if xs >= 0.0 && self.prev_xs <= 0.0 {
            if self.tim1 != 0.0 && t - self.tim1 > self.min_interval_s {
                self.freq1 = 1.0 / (t - self.tim1);
                self.tran1 = self.trans;
            }
            self.tim1 = t;
        }
        if xt >= 0.0 && self.prev_xt <= 0.0 {
            if self.tim2 != 0.0 && t - self.tim2 > self.min_interval_s {
                self.freq2 = 1.0 / (t - self.tim2);
                self.tran2 = self.trans;
            }
            self.tim2 = t;
        }
        if t > self.settle_time_s {
            self.xs_max = self.xs_max.max(xs);
            self.xs_min = self.xs_min.min(xs);
            self.xt_max = self.xt_max.max(xt);
            self.xt_min = self.xt_min.min(xt);
        }
        let axt = (self.xt_max - self.xt_min) / 2.0;
        if axt != 0.0 {
            self.trans = ((self.xs_max - self.xs_min) / 2.0) / axt;
        }
        self.prev_xs = xs;
        self.prev_xt = xt;
    }

    /// The results so far.
    pub fn result(&self) -> Measurement {
        let hz = |f: f64| if f > 0.0 { Some(f) } else { None };
        Measurement {
            transmissibility: (self.tran1 + self.tran2) / 2.0,
            transmissibility_maxmin: self.trans,
            tran1: self.tran1,
            tran2: self.tran2,
            sprung_response_hz: hz(self.freq1),
            tire_response_hz: hz(self.freq2),
            sprung_amplitude_m: (self.xs_max - self.xs_min) / 2.0,
            tire_amplitude_m: (self.xt_max - self.xt_min) / 2.0,
            window: Window::ThesisAfterSettle,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sines_give_their_amplitude_ratio_and_frequency() {
        let mut m = ThesisMeasurement::new(7.0, 0.05);
        let (w, h) = (2.0 * std::f64::consts::PI, 1e-3);
        let mut t = 0.0;
        m.observe(t, 0.0, 0.0);
        for _ in 0..12_000 {
            t += h;
            m.observe(t, 0.5 * (w * t).sin(), 2.0 * (w * t).sin());
        }
        let r = m.result();
        assert!((r.transmissibility_maxmin - 0.25).abs() < 1e-6, "{r:?}");
        assert!((r.transmissibility - 0.25).abs() < 1e-6, "{r:?}");
        assert!((r.sprung_response_hz.unwrap() - 1.0).abs() < 2e-3, "{r:?}");
    }
}
