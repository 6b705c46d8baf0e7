//! Ride and road-holding metrics of a run (MODEL.md "Ride metrics"), and the
//! same comfort metrics for a measured acceleration signal.
//!
//! **Comfort** (ISO 2631-1:1997, docs/STANDARDS.md), on the body's vertical
//! acceleration `a(t)` weighted by Wk:
//!
//! - `Wk = H_h H_l H_t H_s` (band limiting 0.4–100 Hz, acceleration–velocity
//!   transition at 12.5 Hz, upward step at 2.37/3.35 Hz; §6.4.1, Annex A),
//!   applied in the time domain by [`WkFilter`]: each factor is a second-order
//!   section turned digital by the bilinear transform, prewarped at its own
//!   characteristic frequency (Oppenheim & Schafer, *Discrete-Time Signal
//!   Processing*, §7.1.2; the design of Rimell & Mansfield 2007, Ind. Health 45);
//! - weighted rms `a_w = sqrt((1/T) ∫ a_w² dt)` (§6.1);
//! - running rms over τ = 1 s and its maximum, the MTVV (§6.3.1);
//! - vibration dose value `VDV = (∫ a_w⁴ dt)^(1/4)` in m/s^1.75 (§6.3.2);
//! - crest factor `max |a_w| / a_w` (§6.2.1).
//!
//! **Suspension travel** `x_s − x_t` about its static value (0): rms, min, max,
//! and the contacts with the volume law's stroke limits (entries beyond either end).
//!
//! **Road holding**: the dynamic tire force `F_t − (m_s + m_t) g` (with a load
//! step's mass from its time on), its rms and its rms over the (mean) static load (the dynamic load coefficient, Cebon 1999, *Handbook of
//! Vehicle–Road Interaction*, §11.2), and the lift-off fraction: the share of the
//! time the contact force is ≤ 0 (a unilateral tire off the road; for the thesis's
//! bilateral tire, the share of the time the road would have to pull it down).
//!
//! All are taken over the samples after a settle time, at the run's output
//! interval; the filter runs over the whole record so that its own transient
//! (the 0.4 Hz high-pass, ~2 s) is over by then.

use std::f64::consts::TAU;

use serde::Serialize;

use crate::physics::LinearSpring;
use crate::run::{Recorder, Sample};
use crate::Parameters;

pub use crate::measure::iso2631::{wk_gain, WkFilter, WK_TABLE};

/// The largest |x| (0 for no samples).
fn peak(x: &[f64]) -> f64 {
    x.iter().fold(0.0f64, |m, v| m.max(v.abs()))
}

/// Whether a sum of powers can be used as it is: finite, and neither lost to
/// underflow nor subnormal. Otherwise the sum is taken again on the samples
/// scaled by their peak (so the plain sum, where it holds, stays bit for bit).
fn plain_sum_holds(sum: f64) -> bool {
    sum.is_finite() && (sum >= f64::MIN_POSITIVE || sum == 0.0)
}

/// Root mean square (0 for no samples); overflow-safe: samples whose squares
/// overflow (beyond 1e154) or underflow are summed scaled by their peak.
pub fn rms(x: &[f64]) -> f64 {
    if x.is_empty() {
        return 0.0;
    }
    let sum = x.iter().map(|v| v * v).sum::<f64>();
    if plain_sum_holds(sum) && sum > 0.0 {
        return (sum / x.len() as f64).sqrt();
    }
    let m = peak(x);
    if m == 0.0 || !m.is_finite() {
        return (sum / x.len() as f64).sqrt();
    }
    m * (x.iter().map(|v| (v / m) * (v / m)).sum::<f64>() / x.len() as f64).sqrt()
}

/// `VDV = (∫ a⁴ dt)^(1/4)` by the rectangle rule at step `dt_s`; overflow-safe
/// like [`rms`] (a⁴ overflows beyond 1e77).
pub fn vdv(x: &[f64], dt_s: f64) -> f64 {
    let sum = x.iter().map(|v| v.powi(4)).sum::<f64>();
    let plain = (sum * dt_s).powf(0.25);
    if plain_sum_holds(sum) && sum > 0.0 && plain_sum_holds(sum * dt_s) {
        return plain;
    }
    let m = peak(x);
    if m == 0.0 || !m.is_finite() {
        return plain;
    }
    m * x.iter().map(|v| (v / m).powi(4)).sum::<f64>().powf(0.25) * dt_s.powf(0.25)
}

/// The maximum of the running rms over windows of `window_s` (the MTVV with τ = 1 s):
/// `sqrt((1/τ) ∫_{t−τ}^{t} a² dt)` for every t a whole window into the record (the
/// rms of the whole record if it is shorter than one window); overflow-safe like
/// [`rms`].
pub fn max_running_rms(x: &[f64], dt_s: f64, window_s: f64) -> f64 {
    let w = ((window_s / dt_s).round() as usize).max(1);
    if x.len() <= w {
        return rms(x);
    }
    let best = largest_window_sum(x, w, 1.0);
    if plain_sum_holds(best) && best > 0.0 {
        return (best.max(0.0) / w as f64).sqrt();
    }
    let m = peak(x);
    if m == 0.0 || !m.is_finite() {
        return (best.max(0.0) / w as f64).sqrt();
    }
    m * (largest_window_sum(x, w, m).max(0.0) / w as f64).sqrt()
}

/// The largest sum of `(x/scale)²` over `w` consecutive samples, by a running sum.
fn largest_window_sum(x: &[f64], w: usize, scale: f64) -> f64 {
    let sq = |v: f64| {
        let u = v / scale;
        u * u
    };
    let mut sum: f64 = x[..w].iter().map(|&v| sq(v)).sum();
    let mut best = sum;
    for i in w..x.len() {
        sum += sq(x[i]) - sq(x[i - w]);
        best = best.max(sum);
    }
    best
}

/// The comfort metrics of an acceleration signal (ISO 2631-1).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Comfort {
    /// Unweighted rms (m/s²).
    pub body_accel_rms_m_s2: f64,
    /// Wk-weighted rms a_w (m/s²).
    pub body_accel_wk_rms_m_s2: f64,
    /// VDV of the weighted signal (m/s^1.75).
    pub vdv_wk_m_s1_75: f64,
    /// Crest factor of the weighted signal.
    pub crest_factor: f64,
    /// Maximum transient vibration value: the largest 1 s running rms of the weighted signal (m/s²).
    pub mtvv_wk_m_s2: f64,
    /// Length of the evaluated window (s).
    pub duration_s: f64,
    /// Sample rate (Hz).
    pub sample_rate_hz: f64,
}

/// Why a signal cannot be evaluated.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ComfortError {
    /// Too few samples after the settle time.
    #[error(
        "{found} sample(s) after the settle time {settle_s} s; the metrics need at least {needed}"
    )]
    TooFewSamples {
        /// Samples found.
        found: usize,
        /// Needed.
        needed: usize,
        /// Settle time (s).
        settle_s: f64,
    },
    /// Times not evenly spaced (the weighting filter needs one sample rate).
    #[error("the samples are not evenly spaced: interval {interval_s} s at t = {time_s} s against the mean {mean_s} s (more than 1% off)")]
    Uneven {
        /// Where.
        time_s: f64,
        /// The interval found.
        interval_s: f64,
        /// The mean interval.
        mean_s: f64,
    },
    /// A sample rate too low for the weighting (Wk reaches 100 Hz).
    #[error("the sample rate {rate_hz} Hz is below 250 Hz: Wk's band reaches 100 Hz")]
    RateTooLow {
        /// The rate (Hz).
        rate_hz: f64,
    },
}

/// The sample rate of evenly spaced times, checked.
pub fn sample_rate_hz(time_s: &[f64]) -> Result<f64, ComfortError> {
    let n = time_s.len();
    if n < 16 {
        return Err(ComfortError::TooFewSamples {
            found: n,
            needed: 16,
            settle_s: 0.0,
        });
    }
    let mean = (time_s[n - 1] - time_s[0]) / (n - 1) as f64;
    for k in 1..n {
        let dt = time_s[k] - time_s[k - 1];
        if (dt - mean).abs() > 0.01 * mean {
            return Err(ComfortError::Uneven {
                time_s: time_s[k],
                interval_s: dt,
                mean_s: mean,
            });
        }
    }
    let rate = 1.0 / mean;
    if rate < 250.0 {
        return Err(ComfortError::RateTooLow { rate_hz: rate });
    }
    Ok(rate)
}

/// The comfort metrics of `accel_m_s2` at `time_s` (evenly spaced), over the
/// samples from `settle_s` on; the weighting filter runs from the first sample.
pub fn comfort(time_s: &[f64], accel_m_s2: &[f64], settle_s: f64) -> Result<Comfort, ComfortError> {
    let fs = sample_rate_hz(time_s)?;
    let weighted = WkFilter::apply(accel_m_s2, fs);
    let first = time_s.partition_point(|&t| t < settle_s);
    let (a, aw) = (&accel_m_s2[first..], &weighted[first..]);
    if a.len() < 16 {
        return Err(ComfortError::TooFewSamples {
            found: a.len(),
            needed: 16,
            settle_s,
        });
    }
    let dt = 1.0 / fs;
    let aw_rms = rms(aw);
    let aw_peak = peak(aw);
    Ok(Comfort {
        body_accel_rms_m_s2: rms(a),
        body_accel_wk_rms_m_s2: aw_rms,
        vdv_wk_m_s1_75: vdv(aw, dt),
        crest_factor: if aw_rms > 0.0 { aw_peak / aw_rms } else { 0.0 },
        mtvv_wk_m_s2: max_running_rms(aw, dt, 1.0),
        duration_s: a.len() as f64 * dt,
        sample_rate_hz: fs,
    })
}

/// What the ride metrics need of each output sample.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct RideSample {
    /// Time (s).
    pub t_s: f64,
    /// Terrain height z (m).
    pub road_m: f64,
    /// Body displacement x_s (m).
    pub body_m: f64,
    /// Tire displacement x_t (m).
    pub tire_m: f64,
    /// Body acceleration a_s (m/s²).
    pub body_accel_m_s2: f64,
    /// Suspension travel x_s − x_t (m).
    pub travel_m: f64,
    /// Contact force of the road on the tire, static load included (N).
    pub tire_force_n: f64,
}

/// A recorder that keeps only what the ride metrics need (a few numbers a sample
/// instead of the full [`Sample`]).
#[derive(Debug, Clone, Default)]
pub struct RideRecorder(pub Vec<RideSample>);

impl Recorder for RideRecorder {
    fn record(&mut self, s: &Sample) {
        self.0.push(RideSample {
            t_s: s.t_s,
            road_m: s.evaluation.z_m,
            body_m: s.state.sprung_displacement_m(),
            tire_m: s.state.tire_displacement_m(),
            body_accel_m_s2: s.derivative.sprung_velocity_m_s(),
            travel_m: s.state.deflection_m(),
            tire_force_n: s.evaluation.tire_force_n,
        });
    }
}

/// The ride and road-holding metrics of a run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RideMetrics {
    /// Body comfort (ISO 2631-1).
    #[serde(flatten)]
    pub comfort: Comfort,
    /// rms of the travel x_s − x_t (m).
    pub travel_rms_m: f64,
    /// Lowest travel (m, compression negative).
    pub travel_min_m: f64,
    /// Highest travel (m).
    pub travel_max_m: f64,
    /// Entries of the spring beyond either end of its stroke.
    pub stroke_limit_contacts: u64,
    /// rms of the dynamic tire force `F_t − (m_s + m_t) g` (N).
    pub tire_force_dynamic_rms_n: f64,
    /// That rms over the static load `(m_s + m_t) g`.
    pub tire_load_ratio_rms: f64,
    /// Share of the samples with a contact force ≤ 0.
    pub liftoff_fraction: f64,
    /// The settle time before the window (s).
    pub settle_time_s: f64,
}

/// The default settle time of a ride: three periods of the body on the closed
/// spring's linearised natural frequency (MODEL.md), long enough for the start
/// transient and the Wk filter's own to fade (ζ ≈ 0.12: e^{−2π·3·0.12} ≈ 0.1) —
/// 1.9 s on the thesis vehicle. Transient inputs (bump, step) start from the
/// static state on level road and need none.
pub fn default_settle_time_s(params: &Parameters) -> f64 {
    use crate::params::TerrainKind;
    match params.terrain.kind {
        TerrainKind::Bump | TerrainKind::Step => 0.0,
        _ => 3.0 * TAU / LinearSpring::of(params).closed_natural_frequency_rad_s,
    }
}

/// The ride metrics of a run's samples after `settle_s`, for the vehicle of `params`.
pub fn ride_metrics(
    samples: &[RideSample],
    params: &Parameters,
    settle_s: f64,
) -> Result<RideMetrics, ComfortError> {
    let t: Vec<f64> = samples.iter().map(|s| s.t_s).collect();
    let a: Vec<f64> = samples.iter().map(|s| s.body_accel_m_s2).collect();
    let comfort = comfort(&t, &a, settle_s)?;
    let first = t.partition_point(|&x| x < settle_s);
    let window = &samples[first..];
    let travel: Vec<f64> = window.iter().map(|s| s.travel_m).collect();
    let v = &params.vehicle;
    // After a load step the static load is the loaded car's.
    let dynamic: Vec<f64> = window
        .iter()
        .map(|s| s.tire_force_n - v.static_load_n(s.t_s))
        .collect();
    let static_loads: Vec<f64> = window.iter().map(|s| v.static_load_n(s.t_s)).collect();
    let static_load = static_loads.iter().sum::<f64>() / static_loads.len().max(1) as f64;
    let a_s = &params.air_spring;
    let (lo, hi) = (
        a_s.stroke_min_m - a_s.design_height_m,
        a_s.stroke_max_m - a_s.design_height_m,
    );
    let mut contacts = 0;
    let mut outside = false;
    for &x in &travel {
        let now = x < lo || x > hi;
        if now && !outside {
            contacts += 1;
        }
        outside = now;
    }
    let off = window.iter().filter(|s| s.tire_force_n <= 0.0).count();
    let dyn_rms = rms(&dynamic);
    Ok(RideMetrics {
        comfort,
        travel_rms_m: rms(&travel),
        travel_min_m: travel.iter().copied().fold(f64::INFINITY, f64::min),
        travel_max_m: travel.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        stroke_limit_contacts: contacts,
        tire_force_dynamic_rms_n: dyn_rms,
        tire_load_ratio_rms: dyn_rms / static_load,
        liftoff_fraction: off as f64 / window.len().max(1) as f64,
        settle_time_s: settle_s,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_load_steps_weight_is_static_load_not_dynamic() {
        // The tire carries exactly the static load before and after a +20% step at
        // 2 s: no dynamic load, whichever side of the step a sample is on.
        let mut p = Parameters::thesis();
        p.vehicle.load_step_kg = 0.2 * p.vehicle.sprung_mass_kg;
        p.vehicle.load_step_time_s = 2.0;
        let samples: Vec<RideSample> = (0..4000)
            .map(|i| {
                let t_s = f64::from(i) * 1e-3;
                RideSample {
                    t_s,
                    road_m: 0.0,
                    body_m: 0.0,
                    tire_m: 0.0,
                    body_accel_m_s2: 0.0,
                    travel_m: 0.0,
                    tire_force_n: p.vehicle.static_load_n(t_s),
                }
            })
            .collect();
        let m = ride_metrics(&samples, &p, 1.0).unwrap();
        assert_eq!(m.tire_force_dynamic_rms_n, 0.0);
        // The two static loads differ by the step's weight.
        let dw = p.vehicle.static_load_n(2.0) - p.vehicle.static_load_n(1.999);
        assert!((dw - p.vehicle.load_step_kg * p.vehicle.gravity_m_s2).abs() < 1e-9);
    }

    #[test]
    fn the_sums_hold_for_huge_and_tiny_samples() {
        // The squares of 1e160 overflow and those of 1e-170 underflow; the scaled
        // sums give the constant back to rounding.
        for c in [1e160, -1e160, 1e-170, 1e300] {
            let x = vec![c; 3000];
            let close =
                |v: f64, to: f64| approx::relative_eq!(v, to, epsilon = 0.0, max_relative = 1e-12);
            assert!(close(rms(&x), c.abs()), "rms {c}: {}", rms(&x));
            assert!(close(max_running_rms(&x, 1e-3, 1.0), c.abs()), "mtvv {c}");
            // ∫ c⁴ dt over 3 s.
            assert!(close(vdv(&x, 1e-3), c.abs() * 3f64.powf(0.25)), "vdv {c}");
        }
        assert_eq!(rms(&[0.0; 4]), 0.0);
        assert_eq!(vdv(&[0.0; 4], 1e-3), 0.0);
    }

    #[test]
    fn running_rms_and_vdv_of_a_constant() {
        let x = vec![2.0; 1000];
        assert!((max_running_rms(&x, 0.01, 1.0) - 2.0).abs() < 1e-12);
        // ∫ 2⁴ dt over 10 s = 160.
        assert!((vdv(&x, 0.01) - 160f64.powf(0.25)).abs() < 1e-12);
    }
}
