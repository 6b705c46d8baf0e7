//! Measuring a bench recording with the thesis's own measurement.
//!
//! The recording's two signals give `x_s` and `x_t = x_s − relative`
//! ([`Recording`]); each sample goes, in order, through the same
//! [`ThesisMeasurement`] that measures simulated runs, so a recording and a run
//! of the same motion report the same transmissibility and frequencies.
//!
//! The thesis measurement needs signals centred on 0 (its ranges contain 0 and
//! it counts zero crossings). A potentiometer has an offset and may drift:
//! [`MeasureOptions::detrend`] subtracts from each signal its least-squares
//! straight line over the settled part (`t > settle time`; the whole record if
//! fewer than two samples lie there).

use crate::analysis::measurement::{Measurement, ThesisMeasurement};
use crate::io::recording::Recording;

/// How to measure a recording.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeasureOptions {
    /// Amplitudes are measured after this time (the thesis: 7 s).
    pub settle_time_s: f64,
    /// Zero crossings closer than this to the previous one do not count (the thesis: 0.05 s).
    pub min_crossing_interval_s: f64,
    /// Subtract each signal's straight-line trend over the settled part first.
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

/// Subtracts from `x` its least-squares line `a + b t` fitted over `t > from_s`.
fn detrend(t: &[f64], x: &mut [f64], from_s: f64) {
    let (mut n, mut st, mut sx) = (0.0, 0.0, 0.0);
    for (&ti, &xi) in t.iter().zip(x.iter()) {
        if ti > from_s {
            n += 1.0;
            st += ti;
            sx += xi;
        }
    }
    if n < 1.0 {
        return;
    }
    let (tm, xm) = (st / n, sx / n);
    let (mut stt, mut stx) = (0.0, 0.0);
    for (&ti, &xi) in t.iter().zip(x.iter()) {
        if ti > from_s {
            stt += (ti - tm) * (ti - tm);
            stx += (ti - tm) * (xi - xm);
        }
    }
    let b = if stt > 0.0 { stx / stt } else { 0.0 };
    for (&ti, xi) in t.iter().zip(x.iter_mut()) {
        *xi -= xm + b * (ti - tm);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn detrend_removes_offset_and_drift() {
        let t: Vec<f64> = (0..1000).map(|i| i as f64 * 0.01).collect();
        let mut x: Vec<f64> = t.iter().map(|t| 0.3 + 0.01 * t).collect();
        detrend(&t, &mut x, f64::NEG_INFINITY);
        assert!(x.iter().all(|v| v.abs() < 1e-12));
    }
}
