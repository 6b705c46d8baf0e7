//! Spectra of evenly sampled signals by Welch's method (Welch 1967, "The use of
//! fast Fourier transform for the estimation of power spectra", IEEE Trans.
//! Audio Electroacoust. 15(2); Bendat & Piersol 2010, *Random Data*, §11):
//! segments of `L` samples overlapping by half, each detrended by its mean and
//! weighted by a Hann window `w`, transformed by rustfft, and averaged:
//!
//! ```text
//! G_xy(f_k) = 2 / (f_s Σ w²) · mean over segments of conj(X_k) Y_k     (one-sided; DC and Nyquist not doubled)
//! ```
//!
//! so that `Σ_k G_xx(f_k) Δf` is the signal's variance. From them the H1 estimate
//! of a frequency response and the coherence (Bendat & Piersol §9.1):
//!
//! ```text
//! H1(f) = G_xy / G_xx,      γ²(f) = |G_xy|² / (G_xx G_yy)
//! ```

use std::f64::consts::TAU;

use rustfft::num_complex::Complex64;
use rustfft::FftPlanner;

/// Auto- and cross-spectra of two signals on one frequency grid.
#[derive(Debug, Clone, PartialEq)]
pub struct CrossSpectra {
    /// Frequencies `k f_s / L` (Hz), k = 0…L/2.
    pub frequency_hz: Vec<f64>,
    /// One-sided PSD of x (unit² / Hz).
    pub gxx: Vec<f64>,
    /// One-sided PSD of y.
    pub gyy: Vec<f64>,
    /// One-sided cross-spectrum `conj(X) Y`.
    pub gxy: Vec<Complex64>,
    /// Segments averaged.
    pub segments: usize,
}

/// A frequency response estimated from one run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ResponsePoint {
    /// Frequency (Hz).
    pub frequency_hz: f64,
    /// H1 = G_xy / G_xx.
    pub h1: Complex64,
    /// Coherence γ² in [0, 1].
    pub coherence: f64,
}

fn hann(len: usize) -> Vec<f64> {
    (0..len)
        .map(|i| 0.5 * (1.0 - (TAU * i as f64 / len as f64).cos()))
        .collect()
}

/// Welch auto- and cross-spectra of `x` and `y` (same length, sampled at
/// `sample_rate_hz`) with segments of `segment_len` samples (clipped to the
/// signal; at least 8). `None` if fewer than 8 samples.
pub fn cross_spectra(
    x: &[f64],
    y: &[f64],
    sample_rate_hz: f64,
    segment_len: usize,
) -> Option<CrossSpectra> {
    let n = x.len().min(y.len());
    let len = segment_len.min(n);
    if len < 8 {
        return None;
    }
    let hop = (len / 2).max(1);
    let w = hann(len);
    let w2: f64 = w.iter().map(|v| v * v).sum();
    let fft = FftPlanner::<f64>::new().plan_fft_forward(len);
    let bins = len / 2 + 1;
    let mut gxx = vec![0.0; bins];
    let mut gyy = vec![0.0; bins];
    let mut gxy = vec![Complex64::new(0.0, 0.0); bins];
    let mut bx = vec![Complex64::new(0.0, 0.0); len];
    let mut by = vec![Complex64::new(0.0, 0.0); len];
    let mut segments = 0;
    let mut start = 0;
    while start + len <= n {
        let (sx, sy) = (&x[start..start + len], &y[start..start + len]);
        let (mx, my) = (
            sx.iter().sum::<f64>() / len as f64,
            sy.iter().sum::<f64>() / len as f64,
        );
        for i in 0..len {
            bx[i] = Complex64::new((sx[i] - mx) * w[i], 0.0);
            by[i] = Complex64::new((sy[i] - my) * w[i], 0.0);
        }
        fft.process(&mut bx);
        fft.process(&mut by);
        for k in 0..bins {
            gxx[k] += bx[k].norm_sqr();
            gyy[k] += by[k].norm_sqr();
            gxy[k] += bx[k].conj() * by[k];
        }
        segments += 1;
        start += hop;
    }
    for k in 0..bins {
        let one_sided = if k == 0 || (len % 2 == 0 && k == len / 2) {
            1.0
        } else {
            2.0
        };
        let scale = one_sided / (sample_rate_hz * w2 * segments as f64);
        gxx[k] *= scale;
        gyy[k] *= scale;
        gxy[k] *= scale;
    }
    Some(CrossSpectra {
        frequency_hz: (0..bins)
            .map(|k| k as f64 * sample_rate_hz / len as f64)
            .collect(),
        gxx,
        gyy,
        gxy,
        segments,
    })
}

/// Welch PSD of one signal: `(frequencies (Hz), one-sided PSD (unit²/Hz))`.
pub fn psd(x: &[f64], sample_rate_hz: f64, segment_len: usize) -> Option<(Vec<f64>, Vec<f64>)> {
    cross_spectra(x, x, sample_rate_hz, segment_len).map(|s| (s.frequency_hz, s.gxx))
}

/// The H1 frequency response from input `x` to output `y` and its coherence.
pub fn frequency_response(
    x: &[f64],
    y: &[f64],
    sample_rate_hz: f64,
    segment_len: usize,
) -> Option<Vec<ResponsePoint>> {
    let s = cross_spectra(x, y, sample_rate_hz, segment_len)?;
    Some(
        (0..s.frequency_hz.len())
            .map(|k| {
                let (gxx, gyy, gxy) = (s.gxx[k], s.gyy[k], s.gxy[k]);
                let ok = gxx > 0.0 && gyy > 0.0;
                ResponsePoint {
                    frequency_hz: s.frequency_hz[k],
                    h1: if gxx > 0.0 {
                        gxy / gxx
                    } else {
                        Complex64::new(f64::NAN, f64::NAN)
                    },
                    coherence: if ok {
                        (gxy.norm_sqr() / (gxx * gyy)).min(1.0)
                    } else {
                        0.0
                    },
                }
            })
            .collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_psd_of_a_sine_integrates_to_its_variance_and_h1_finds_a_gain() {
        let fs = 200.0;
        let n = 20_000;
        let x: Vec<f64> = (0..n)
            .map(|i| 0.3 * (TAU * 12.5 * i as f64 / fs).sin())
            .collect();
        let (f, p) = psd(&x, fs, 1024).unwrap();
        let df = f[1] - f[0];
        let var: f64 = p.iter().sum::<f64>() * df;
        // Parseval with a Hann window: the variance a²/2 = 0.045 to the window's leakage.
        assert!((var - 0.045).abs() < 0.045 * 0.01, "{var}");
        let y: Vec<f64> = x.iter().map(|v| -2.5 * v).collect();
        let h = frequency_response(&x, &y, fs, 1024).unwrap();
        let k = (12.5 / df).round() as usize;
        assert!((h[k].h1.re + 2.5).abs() < 1e-9 && h[k].coherence > 0.999999);
    }
}
