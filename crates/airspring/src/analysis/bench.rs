//! Measuring a bench recording with the thesis's own measurement.
//!
//! The recording's two signals give `x_s` and `x_t = x_s − relative`
//! ([`Recording`]); each sample goes, in order, through the same
//! [`ThesisMeasurement`] that measures simulated runs, so a recording and a run
//! of the same motion report the same transmissibility and frequencies.
//!
//! The thesis measurement needs signals centred on 0 (its ranges contain 0 and
//! it counts zero crossings). A potentiometer has an offset and may drift:
//! [`MeasureOptions::detrend`] subtracts from each signal a straight line
//! through the centres of its range over the two halves of the settled part
//! (`t > settle time`; the whole record if fewer than two samples lie there):
//! an offset exactly, a slow drift to first order.

use crate::measure::{Measurement, ThesisMeasurement};

/// A bench recording in SI.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Recording {
    /// Sample times (s), strictly increasing.
    pub time_s: Vec<f64>,
    /// Sprung-mass absolute displacement `x_s` (m).
    pub sprung_abs_m: Vec<f64>,
    /// Sprung-to-tire relative displacement `x_s − x_t` (m).
    pub relative_m: Vec<f64>,
}

impl Recording {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.time_s.len()
    }

    /// Whether there are no samples.
    pub fn is_empty(&self) -> bool {
        self.time_s.is_empty()
    }

    /// The tire's absolute displacement `x_t = x_s − relative` (m).
    pub fn tire_abs_m(&self) -> Vec<f64> {
        self.sprung_abs_m
            .iter()
            .zip(&self.relative_m)
            .map(|(s, r)| s - r)
            .collect()
    }
}

/// How to measure a recording.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeasureOptions {
    /// Amplitudes are measured after this time (the thesis: 7 s).
    pub settle_time_s: f64,
    /// Zero crossings closer than this to the previous one do not count (the thesis: 0.05 s).
    pub min_crossing_interval_s: f64,
    /// Subtract each signal's offset and drift over the settled part first.
    pub detrend: bool,
}

impl Default for MeasureOptions {
    fn default() -> Self {
        Self {
            settle_time_s: 7.0,
            min_crossing_interval_s: 0.05,
            detrend: false,
        }
    }
}

/// What a recording measures.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordingMeasurement {
    /// The thesis measurement of the (detrended) signals.
    pub measurement: Measurement,
    /// Sprung-mass absolute displacement as measured (m), detrended if asked.
    pub sprung_abs_m: Vec<f64>,
    /// Tire absolute displacement `x_s − relative` (m), detrended if asked.
    pub tire_abs_m: Vec<f64>,
    /// Samples after the settle time.
    pub settled_samples: usize,
}

/// Measures a recording with [`ThesisMeasurement`].
pub fn measure_recording(rec: &Recording, opts: &MeasureOptions) -> RecordingMeasurement {
    let mut xs = rec.sprung_abs_m.clone();
    let mut xt = rec.tire_abs_m();
    let settled_samples = rec
        .time_s
        .iter()
        .filter(|&&t| t > opts.settle_time_s)
        .count();
    if opts.detrend {
        let from = if settled_samples >= 2 {
            opts.settle_time_s
        } else {
            f64::NEG_INFINITY
        };
        detrend(&rec.time_s, &mut xs, from);
        detrend(&rec.time_s, &mut xt, from);
    }
    let mut m = ThesisMeasurement::new(opts.settle_time_s, opts.min_crossing_interval_s);
    for ((&t, &s), &u) in rec.time_s.iter().zip(&xs).zip(&xt) {
        m.observe(t, s, u);
    }
    RecordingMeasurement {
        measurement: m.result(),
        sprung_abs_m: xs,
        tire_abs_m: xt,
        settled_samples,
    }
}

/// Subtracts from `x` the straight line through the centres of its range
/// (`(max + min)/2`) over the two halves of `t > from_s`, each placed at its
/// half's mid time. For a sine with an offset this is exact whatever the number
/// of cycles (a least-squares line over a part cycle is not); a slow drift is
/// followed to first order.
fn detrend(t: &[f64], x: &mut [f64], from_s: f64) {
    let idx: Vec<usize> = (0..t.len()).filter(|&i| t[i] > from_s).collect();
    if idx.is_empty() {
        return;
    }
    let centre = |part: &[usize]| -> (f64, f64) {
        let (lo, hi) = part
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &i| {
                (a.min(x[i]), b.max(x[i]))
            });
        (
            0.5 * (t[part[0]] + t[part[part.len() - 1]]),
            0.5 * (lo + hi),
        )
    };
    let line = if idx.len() >= 4 {
        let (first, second) = idx.split_at(idx.len() / 2);
        let (t1, c1) = centre(first);
        let (t2, c2) = centre(second);
        let b = if t2 > t1 { (c2 - c1) / (t2 - t1) } else { 0.0 };
        (c1 - b * t1, b)
    } else {
        (centre(&idx).1, 0.0)
    };
    for (&ti, xi) in t.iter().zip(x.iter_mut()) {
        *xi -= line.0 + line.1 * ti;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn detrend_removes_offset_and_drift() {
        let t: Vec<f64> = (0..1000).map(|i| i as f64 * 0.01).collect();
        let mut x: Vec<f64> = t.iter().map(|t| 0.3 + 0.01 * t + (7.0 * t).sin()).collect();
        detrend(&t, &mut x, 2.0);
        for (t, x) in t.iter().zip(&x) {
            assert!((x - (7.0 * t).sin()).abs() < 1e-2, "{t}: {x}");
        }
    }
}
