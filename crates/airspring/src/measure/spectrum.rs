//! The dominant response frequency of a signal: the peak of its amplitude
//! spectrum, found by a direct discrete Fourier transform on the samples' own
//! times.
//!
//! For samples `x_k` at times `t_k` (k = 0…N−1) over a window of length `T`,
//! after removing the mean `x̄` and applying a Hann window
//! `w_k = ½ (1 − cos(2π (t_k − t_0)/T))` (Harris 1978, "On the use of windows
//! for harmonic analysis with the discrete Fourier transform", Proc. IEEE 66),
//!
//! ```text
//! X(f) = Σ_k w_k (x_k − x̄) e^{−i 2π f t_k}
//! ```
//!
//! is scanned on a grid of `Δf = 1/(4T)` from `1/(2T)` to the Nyquist frequency
//! of the mean sampling interval, and the largest `|X(f)|` is refined by a
//! second scan at `Δf/25` around it. The result's error is a small fraction of
//! `1/T` (0.2 Hz for the thesis's 5 s after settling) for a clean tone.
//!
//! Why by hand and not with an FFT crate: the thesis's output rows drift by one
//! integration step per row (`t_next = t + 0.01` after a row at `t ≥ t_next`),
//! so the samples are not evenly spaced (0.0100 s and 0.0102 s), and an FFT
//! assumes they are. A direct transform on the true times needs no resampling;
//! on a few hundred samples it costs about a millisecond. Over the frequency grid
//! each sample's phasor is advanced by one complex multiplication per bin, so no
//! trigonometric function is called inside the double loop.

use std::f64::consts::TAU;

/// Fewest samples for which a spectrum is attempted.
pub const MIN_SAMPLES: usize = 16;

/// The frequency (Hz) at which the amplitude spectrum of `values`, sampled at
/// `times_s` (increasing), is largest; `None` with too few samples
/// ([`MIN_SAMPLES`]), a window of zero length, non-finite input, or a signal
/// that does not move (all samples equal to their mean).
pub fn dominant_frequency_hz(times_s: &[f64], values: &[f64]) -> Option<f64> {
    dominant_frequency_in_band_hz(times_s, values, 0.0, f64::INFINITY)
}

/// As [`dominant_frequency_hz`], with the scan limited to `[lo_hz, hi_hz]` (clipped to
/// what the window resolves: `1/(2T)` up to the Nyquist frequency).
pub fn dominant_frequency_in_band_hz(
    times_s: &[f64],
    values: &[f64],
    lo_hz: f64,
    hi_hz: f64,
) -> Option<f64> {
    let n = times_s.len().min(values.len());
    if n < MIN_SAMPLES {
        return None;
    }
    let (t, x) = (&times_s[..n], &values[..n]);
    if t.iter().chain(x).any(|v| !v.is_finite()) {
        return None;
    }
    let t0 = t[0];
    let span_s = t[n - 1] - t0;
    if span_s <= 0.0 {
        return None;
    }
    let mean = x.iter().sum::<f64>() / n as f64;
    // "Does not move": every deviation from the mean is at round-off of the mean.
    let spread = x.iter().map(|v| (v - mean).abs()).fold(0.0, f64::max);
    if spread <= 1e-12 * mean.abs() {
        return None;
    }
    let weighted: Vec<f64> = t
        .iter()
        .zip(x)
        .map(|(&tk, &xk)| 0.5 * (1.0 - (TAU * (tk - t0) / span_s).cos()) * (xk - mean))
        .collect();
    let rel: Vec<f64> = t.iter().map(|&tk| tk - t0).collect();
    let nyquist_hz = (0.5 * (n - 1) as f64 / span_s).min(hi_hz);
    let df = 0.25 / span_s;
    let lo = (0.5 / span_s).max(lo_hz);
    if lo > nyquist_hz {
        return None;
    }
    let bins = (((nyquist_hz - lo) / df).floor() as usize + 1).max(1);
    let coarse = scan(&rel, &weighted, lo, df, bins);
    let best = argmax(&coarse);
    let f_best = lo + best as f64 * df;
    // Refine around the best coarse bin, one coarse bin either side.
    let fine_df = df / 25.0;
    let fine_lo = (f_best - df).max(lo.min(f_best));
    let fine = scan(&rel, &weighted, fine_lo, fine_df, 51);
    let f = fine_lo + argmax(&fine) as f64 * fine_df;
    Some(f)
}

/// The dominant frequency of a response known to repeat with period `1/fundamental_hz`
/// over a window of whole periods: the harmonic `j · fundamental_hz` in
/// `[lo_hz, hi_hz]` with the largest Fourier amplitude
/// `|Σ_k (x_k − x̄) e^{−i 2π f_j t_k}|` over the samples. On whole periods of a
/// periodic signal the harmonics are the only frequencies present and need no window
/// (no leakage between them), so this takes `N · J` operations for `J` harmonics
/// where the scan of [`dominant_frequency_in_band_hz`] takes `N` per bin over a fine
/// grid. `None` for fewer than 4 samples, non-finite input or a signal that does not move.
pub fn dominant_harmonic_hz(
    times_s: &[f64],
    values: &[f64],
    fundamental_hz: f64,
    lo_hz: f64,
    hi_hz: f64,
) -> Option<f64> {
    let n = times_s.len().min(values.len());
    if n < 4 || fundamental_hz <= 0.0 || !fundamental_hz.is_finite() {
        return None;
    }
    let (t, x) = (&times_s[..n], &values[..n]);
    if t.iter().chain(x).any(|v| !v.is_finite()) {
        return None;
    }
    let mean = x.iter().sum::<f64>() / n as f64;
    let spread = x.iter().map(|v| (v - mean).abs()).fold(0.0, f64::max);
    if spread <= 1e-12 * mean.abs() {
        return None;
    }
    let first = (lo_hz / fundamental_hz).ceil().max(1.0) as usize;
    let last = (hi_hz / fundamental_hz).floor() as usize;
    if last < first {
        return None;
    }
    let t0 = t[0];
    let w: Vec<f64> = x.iter().map(|v| v - mean).collect();
    let rel: Vec<f64> = t.iter().map(|&tk| tk - t0).collect();
    let power = scan(
        &rel,
        &w,
        first as f64 * fundamental_hz,
        fundamental_hz,
        last - first + 1,
    );
    Some((first + argmax(&power)) as f64 * fundamental_hz)
}

/// `|X(f)|²` at `bins` frequencies `lo + j·df`, phasors advanced by recurrence.
///
/// The samples are taken [`LANES`] at a time: their phasors are advanced side by
/// side, so the recurrences (each a multiply and an add long per bin) overlap
/// instead of waiting on one another, and each bin's sums are loaded and stored once
/// per group. The sums take the samples in their order, so the result is the
/// one-sample-at-a-time loop's to the bit.
fn scan(t: &[f64], w: &[f64], lo_hz: f64, df_hz: f64, bins: usize) -> Vec<f64> {
    let mut re = vec![0.0; bins];
    let mut im = vec![0.0; bins];
    // A zero weight adds nothing (the window's ends).
    let moving: Vec<(f64, f64)> = t
        .iter()
        .zip(w)
        .filter(|(_, &wk)| wk != 0.0)
        .map(|(&tk, &wk)| (tk, wk))
        .collect();
    let mut groups = moving.chunks_exact(LANES);
    for g in &mut groups {
        let mut wk = [0.0; LANES];
        let (mut c, mut s) = ([0.0; LANES], [0.0; LANES]);
        let (mut dc, mut ds) = ([0.0; LANES], [0.0; LANES]);
        for (q, &(tk, w)) in g.iter().enumerate() {
            wk[q] = w;
            (s[q], c[q]) = (TAU * lo_hz * tk).sin_cos();
            (ds[q], dc[q]) = (TAU * df_hz * tk).sin_cos();
        }
        for j in 0..bins {
            let (mut r, mut i) = (re[j], im[j]);
            for q in 0..LANES {
                r += wk[q] * c[q];
                i -= wk[q] * s[q];
            }
            re[j] = r;
            im[j] = i;
            for q in 0..LANES {
                let c_next = c[q] * dc[q] - s[q] * ds[q];
                s[q] = s[q] * dc[q] + c[q] * ds[q];
                c[q] = c_next;
            }
        }
    }
    for &(tk, wk) in groups.remainder() {
        add_sample(&mut re, &mut im, tk, wk, lo_hz, df_hz);
    }
    re.iter().zip(&im).map(|(r, i)| r * r + i * i).collect()
}

/// Adds one sample's `w e^{−i 2π f t}` to the sums at every bin `lo + j·df`.
fn add_sample(re: &mut [f64], im: &mut [f64], tk: f64, wk: f64, lo_hz: f64, df_hz: f64) {
    let (s0, c0) = (TAU * lo_hz * tk).sin_cos();
    let (ds, dc) = (TAU * df_hz * tk).sin_cos();
    let (mut c, mut s) = (c0, s0);
    for (r, i) in re.iter_mut().zip(im.iter_mut()) {
        *r += wk * c;
        *i -= wk * s;
        let c_next = c * dc - s * ds;
        s = s * dc + c * ds;
        c = c_next;
    }
}

/// Samples [`scan`] advances side by side.
const LANES: usize = 4;

fn argmax(v: &[f64]) -> usize {
    let mut best = 0;
    for (i, &x) in v.iter().enumerate() {
        if x > v[best] {
            best = i;
        }
    }
    best
}

/// The dominant response frequency over the driving frequency,
/// `f_dominant / (ω / 2π)`: 1 for a response at the driving frequency, 0.5 for
/// one at half of it (a subharmonic, as law 1 shows at high driving frequency,
/// thesis Figs. 19/20). `None` if either is not a positive finite number.
pub fn dominant_ratio(dominant_hz: f64, driving_omega_rad_s: f64) -> Option<f64> {
    let driving_hz = driving_omega_rad_s / TAU;
    let r = dominant_hz / driving_hz;
    (dominant_hz > 0.0 && driving_hz > 0.0 && r.is_finite()).then_some(r)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Samples at the thesis's drifting output times (0.0100/0.0102 s) from 7 to 12 s.
    fn thesis_times() -> Vec<f64> {
        let mut t = Vec::new();
        let mut x = 7.0;
        let mut k = 0;
        while x < 12.0 {
            t.push(x);
            x += if k % 3 == 0 { 0.0100 } else { 0.0102 };
            k += 1;
        }
        t
    }

    #[test]
    fn finds_a_tone_between_bins() {
        let t = thesis_times();
        for f in [0.37, 1.234, 2.5, 7.77] {
            let x: Vec<f64> = t
                .iter()
                .map(|&t| 0.01 * (TAU * f * t + 0.3).sin())
                .collect();
            let got = dominant_frequency_hz(&t, &x).unwrap();
            assert!((got - f).abs() < 0.01, "{f} Hz: got {got}");
        }
    }

    #[test]
    fn the_stronger_of_two_tones_wins_and_a_subharmonic_gives_half() {
        let t = thesis_times();
        let f = 2.4;
        let x: Vec<f64> = t
            .iter()
            .map(|&t| 0.3 * (TAU * f * t).sin() + 1.0 * (TAU * f / 2.0 * t).cos() + 5.0)
            .collect();
        let got = dominant_frequency_hz(&t, &x).unwrap();
        let r = dominant_ratio(got, TAU * f).unwrap();
        assert!((r - 0.5).abs() < 0.01, "ratio {r}");
    }

    #[test]
    fn the_strongest_harmonic_of_a_periodic_signal_is_found() {
        // A period-2 response of a 2.4 Hz drive: 1.2 Hz (0.5×) and 2.4 Hz content,
        // sampled at 0.01 s over two whole driving periods' worth of its cycle.
        let f = 2.4;
        let t: Vec<f64> = (0..84).map(|k| 3.0 + 0.01 * k as f64).collect();
        let x = |a: f64, b: f64| -> Vec<f64> {
            t.iter()
                .map(|&t| a * (TAU * f / 2.0 * t).sin() + b * (TAU * f * t + 0.4).cos() + 3.0)
                .collect()
        };
        let sub = dominant_harmonic_hz(&t, &x(1.0, 0.3), f / 2.0, f / 8.0, 3.0 * f).unwrap();
        assert!((sub - f / 2.0).abs() < 1e-12, "{sub}");
        let drive = dominant_harmonic_hz(&t, &x(0.3, 1.0), f / 2.0, f / 8.0, 3.0 * f).unwrap();
        assert!((drive - f).abs() < 1e-12, "{drive}");
        assert_eq!(
            dominant_harmonic_hz(&t, &vec![1.0; t.len()], f, 0.0, 10.0),
            None
        );
    }

    /// The one-sample-at-a-time transform [`scan`] reorganises.
    fn scan_one_at_a_time(t: &[f64], w: &[f64], lo_hz: f64, df_hz: f64, bins: usize) -> Vec<f64> {
        let mut re = vec![0.0; bins];
        let mut im = vec![0.0; bins];
        for (&tk, &wk) in t.iter().zip(w) {
            if wk != 0.0 {
                add_sample(&mut re, &mut im, tk, wk, lo_hz, df_hz);
            }
        }
        re.iter().zip(&im).map(|(r, i)| r * r + i * i).collect()
    }

    #[test]
    fn the_grouped_scan_is_the_plain_one_to_the_bit() {
        // Zero weights among the samples (skipped by both) and a count that leaves a
        // remainder after the groups.
        let t = thesis_times();
        for n in [t.len(), t.len() - 1, 7, 3] {
            let w: Vec<f64> = t[..n]
                .iter()
                .enumerate()
                .map(|(k, &t)| {
                    if k % 5 == 0 {
                        0.0
                    } else {
                        (3.1 * t).sin() + 0.2
                    }
                })
                .collect();
            let got = scan(&t[..n], &w, 0.1, 0.05, 300);
            let want = scan_one_at_a_time(&t[..n], &w, 0.1, 0.05, 300);
            assert!(
                got.iter()
                    .zip(&want)
                    .all(|(a, b)| a.to_bits() == b.to_bits()),
                "n = {n}"
            );
        }
    }

    #[test]
    fn no_answer_without_motion_or_samples() {
        let t = thesis_times();
        let still = vec![0.2; t.len()];
        assert_eq!(dominant_frequency_hz(&t, &still), None);
        assert_eq!(dominant_frequency_hz(&t[..3], &still[..3]), None);
        assert_eq!(dominant_ratio(0.0, 10.0), None);
        assert_eq!(dominant_ratio(1.0, 0.0), None);
    }
}
