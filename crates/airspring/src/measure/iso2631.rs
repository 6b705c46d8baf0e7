//! ISO 2631-1:1997 frequency weighting Wk (vertical whole-body vibration, seated),
//! as the product of the standard's band-limiting, acceleration–velocity
//! transition and upward-step filters (`docs/STANDARDS.md`):
//!
//! ```text
//! Wk = H_h · H_l · H_t · H_s,  s = j2πf,
//! H_h = s² / (s² + √2 ω1 s + ω1²),          H_l = ω2² / (s² + √2 ω2 s + ω2²),
//! H_t = (1 + s/ω3) / (1 + s/(Q4 ω4) + s²/ω4²),
//! H_s = (1 + s/(Q5 ω5) + s²/ω5²) / (1 + s/(Q6 ω6) + s²/ω6²) · (ω5/ω6)²,
//! ```
//!
//! with f1 = 0.4, f2 = 100, f3 = f4 = 12.5 Hz, Q4 = 0.63, f5 = 2.37 Hz, Q5 = 0.91,
//! f6 = 3.35 Hz, Q6 = 0.91. [`wk_gain`] is its magnitude; [`WkFilter`] applies it
//! in the time domain: each factor a second-order section turned digital by the
//! bilinear transform, prewarped at its own characteristic frequency (Oppenheim &
//! Schafer, *Discrete-Time Signal Processing*, §7.1.2; the design of Rimell &
//! Mansfield 2007, Ind. Health 45).

use std::f64::consts::{PI, SQRT_2, TAU};

use rustfft::num_complex::Complex64;

/// The ISO 2631-1 Wk constants (Annex A; docs/STANDARDS.md): f1 … f6 (Hz), Q4 … Q6.
pub mod wk {
    /// High-pass corner of the band limiting (Hz).
    pub const F1_HZ: f64 = 0.4;
    /// Low-pass corner of the band limiting (Hz).
    pub const F2_HZ: f64 = 100.0;
    /// Acceleration–velocity transition (Hz).
    pub const F3_HZ: f64 = 12.5;
    /// Acceleration–velocity transition (Hz).
    pub const F4_HZ: f64 = 12.5;
    /// Its Q.
    pub const Q4: f64 = 0.63;
    /// Upward step (Hz).
    pub const F5_HZ: f64 = 2.37;
    /// Its Q.
    pub const Q5: f64 = 0.91;
    /// Upward step (Hz).
    pub const F6_HZ: f64 = 3.35;
    /// Its Q.
    pub const Q6: f64 = 0.91;
}

/// One analog second-order section `(b0 + b1 s + b2 s²) / (a0 + a1 s + a2 s²)` with
/// the frequency (Hz) it is prewarped at.
#[derive(Debug, Clone, Copy)]
struct AnalogSection {
    b: [f64; 3],
    a: [f64; 3],
    prewarp_hz: f64,
}

/// Where the a–v transition's section is made exact by prewarping: not at its
/// 12.5 Hz corner but in the band above it, where its 1/f slope meets the 100 Hz
/// band limit and the bilinear warping does its harm. At a 1 kHz sample rate (what
/// rides use) this keeps the digital Wk within 0.65% of the standard's table from
/// 0.5 to 80 Hz (1.1% at 80 Hz when prewarped at 12.5 Hz); the corner itself moves
/// by < 0.1%. Chosen by scanning 12.5–80 Hz for the least worst-case error over the
/// table at 1 kHz; 2 kHz gives 0.24% ([`table_departure`]).
const TRANSITION_PREWARP_HZ: f64 = 50.0;

/// The four factors of Wk (docs/STANDARDS.md), in s.
fn wk_sections() -> [AnalogSection; 4] {
    use wk::*;
    let w = |f: f64| TAU * f;
    let (w1, w2, w3, w4, w5, w6) = (w(F1_HZ), w(F2_HZ), w(F3_HZ), w(F4_HZ), w(F5_HZ), w(F6_HZ));
    let g = (w5 / w6) * (w5 / w6);
    [
        // H_h = s² / (s² + √2 ω1 s + ω1²)
        AnalogSection {
            b: [0.0, 0.0, 1.0],
            a: [w1 * w1, SQRT_2 * w1, 1.0],
            prewarp_hz: F1_HZ,
        },
        // H_l = ω2² / (s² + √2 ω2 s + ω2²)
        AnalogSection {
            b: [w2 * w2, 0.0, 0.0],
            a: [w2 * w2, SQRT_2 * w2, 1.0],
            prewarp_hz: F2_HZ,
        },
        // H_t = (1 + s/ω3) / (1 + s/(Q4 ω4) + s²/ω4²), prewarped at
        // TRANSITION_PREWARP_HZ (below).
        AnalogSection {
            b: [1.0, 1.0 / w3, 0.0],
            a: [1.0, 1.0 / (Q4 * w4), 1.0 / (w4 * w4)],
            prewarp_hz: TRANSITION_PREWARP_HZ,
        },
        // H_s = (1 + s/(Q5 ω5) + s²/ω5²) / (1 + s/(Q6 ω6) + s²/ω6²) · (ω5/ω6)²
        AnalogSection {
            b: [g, g / (Q5 * w5), g / (w5 * w5)],
            a: [1.0, 1.0 / (Q6 * w6), 1.0 / (w6 * w6)],
            prewarp_hz: (F5_HZ * F6_HZ).sqrt(),
        },
    ]
}

/// |Wk(f)| of the standard's analog transfer functions.
pub fn wk_gain(frequency_hz: f64) -> f64 {
    let s = rustfft::num_complex::Complex64::new(0.0, TAU * frequency_hz);
    wk_sections()
        .iter()
        .map(|sec| {
            let num = sec.b[0] + s * sec.b[1] + s * s * sec.b[2];
            let den = sec.a[0] + s * sec.a[1] + s * s * sec.a[2];
            num / den
        })
        .fold(rustfft::num_complex::Complex64::new(1.0, 0.0), |h, x| h * x)
        .norm()
}

/// The standard's table of |Wk| at the third-octave centres (ISO 2631-1:1997;
/// docs/STANDARDS.md): `(frequency (Hz), weight)`.
pub const WK_TABLE: [(f64, f64); 23] = [
    (0.5, 0.418),
    (0.63, 0.459),
    (0.8, 0.477),
    (1.0, 0.482),
    (1.25, 0.484),
    (1.6, 0.494),
    (2.0, 0.531),
    (2.5, 0.631),
    (3.15, 0.804),
    (4.0, 0.967),
    (5.0, 1.039),
    (6.3, 1.054),
    (8.0, 1.036),
    (10.0, 0.988),
    (12.5, 0.902),
    (16.0, 0.768),
    (20.0, 0.636),
    (25.0, 0.513),
    (31.5, 0.405),
    (40.0, 0.314),
    (50.0, 0.246),
    (63.0, 0.186),
    (80.0, 0.132),
];

/// A digital biquad `(b0 + b1 z⁻¹ + b2 z⁻²) / (1 + a1 z⁻¹ + a2 z⁻²)`, transposed
/// direct form II.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Biquad {
    b: [f64; 3],
    a: [f64; 2],
    s: [f64; 2],
}

impl Biquad {
    /// The bilinear transform `s = K (1 − z⁻¹)/(1 + z⁻¹)` of an analog section, with
    /// `K = ω_p / tan(ω_p T/2)` so that it is exact at the prewarp frequency.
    fn bilinear(sec: &AnalogSection, sample_rate_hz: f64) -> Self {
        let wp = TAU * sec.prewarp_hz;
        let k = wp / (PI * sec.prewarp_hz / sample_rate_hz).tan();
        let (k2, [b0, b1, b2], [a0, a1, a2]) = (k * k, sec.b, sec.a);
        // Numerator and denominator in z⁻¹ after multiplying through by (1 + z⁻¹)².
        let nb = [
            b0 + b1 * k + b2 * k2,
            2.0 * b0 - 2.0 * b2 * k2,
            b0 - b1 * k + b2 * k2,
        ];
        let na = [
            a0 + a1 * k + a2 * k2,
            2.0 * a0 - 2.0 * a2 * k2,
            a0 - a1 * k + a2 * k2,
        ];
        Self {
            b: [nb[0] / na[0], nb[1] / na[0], nb[2] / na[0]],
            a: [na[1] / na[0], na[2] / na[0]],
            s: [0.0; 2],
        }
    }

    /// The complex gain at `frequency_hz` for the sample rate it was made for.
    fn response(&self, frequency_hz: f64, sample_rate_hz: f64) -> Complex64 {
        let z1 = Complex64::from_polar(1.0, -TAU * frequency_hz / sample_rate_hz);
        let num = self.b[0] + z1 * (self.b[1] + z1 * self.b[2]);
        let den = 1.0 + z1 * (self.a[0] + z1 * self.a[1]);
        num / den
    }

    #[inline]
    fn step(&mut self, x: f64) -> f64 {
        let y = self.b[0] * x + self.s[0];
        self.s[0] = self.b[1] * x - self.a[0] * y + self.s[1];
        self.s[1] = self.b[2] * x - self.a[1] * y;
        y
    }
}

/// The Wk weighting as a causal digital filter at one sample rate.
///
/// Accuracy (from the bilinear transform's frequency warping, `tan(π f/f_s)`
/// against `π f/f_s`): [`table_departure`] from the standard's table, 0.5 to
/// 80 Hz: 0.24% at `f_s` = 2 kHz, 0.65% at 1 kHz, 2.6% at 500 Hz.
#[derive(Debug, Clone, PartialEq)]
pub struct WkFilter {
    sections: [Biquad; 4],
}

impl WkFilter {
    /// The filter at `sample_rate_hz` (should exceed 2 × 100 Hz, the band's top).
    pub fn new(sample_rate_hz: f64) -> Self {
        let s = wk_sections();
        Self {
            sections: s.map(|sec| Biquad::bilinear(&sec, sample_rate_hz)),
        }
    }

    /// |Wk| of the digital filter at `frequency_hz`, for the `sample_rate_hz` it
    /// was made at.
    pub fn gain(&self, frequency_hz: f64, sample_rate_hz: f64) -> f64 {
        self.sections
            .iter()
            .fold(Complex64::new(1.0, 0.0), |h, b| {
                h * b.response(frequency_hz, sample_rate_hz)
            })
            .norm()
    }

    /// Filters one sample.
    #[inline]
    pub fn step(&mut self, x: f64) -> f64 {
        self.sections.iter_mut().fold(x, |v, b| b.step(v))
    }

    /// The weighted signal of `x` sampled at `sample_rate_hz`, from rest.
    pub fn apply(x: &[f64], sample_rate_hz: f64) -> Vec<f64> {
        let mut f = Self::new(sample_rate_hz);
        x.iter().map(|&v| f.step(v)).collect()
    }
}

/// The largest relative departure of the digital Wk at `sample_rate_hz` from the
/// standard's table ([`WK_TABLE`], 0.5 to 80 Hz): what a comfort figure measured
/// at that rate can be off by, from the weighting alone.
pub fn table_departure(sample_rate_hz: f64) -> f64 {
    let f = WkFilter::new(sample_rate_hz);
    WK_TABLE
        .iter()
        .map(|&(hz, w)| (f.gain(hz, sample_rate_hz) / w - 1.0).abs())
        .fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_digital_filters_departure_is_what_the_readme_says() {
        // README.md and MODEL.md: 0.65% at 1 kHz (the rate rides sample at) and
        // 2.6% at 500 Hz; at 2 kHz 0.237% (they round it to 0.25%).
        for (rate_hz, percent) in [(1000.0, "0.65"), (2000.0, "0.24"), (500.0, "2.6")] {
            let d = 100.0 * table_departure(rate_hz);
            let shown = if d < 1.0 {
                format!("{d:.2}")
            } else {
                format!("{d:.1}")
            };
            assert_eq!(shown, percent, "{rate_hz} Hz: {d}%");
        }
    }

    #[test]
    fn the_transfer_functions_give_the_standards_table() {
        // The table is the weighting at the nominal third-octave frequencies rounded
        // to 3 decimals, and the nominal centres (0.63, 1.25, 3.15 Hz …) are themselves
        // rounded from 10^(n/10), which moves the weight by up to ~0.5% where it is
        // steep (2–5 Hz). Observed: 0.28% at most.
        let mut worst = 0.0f64;
        for (f, w) in WK_TABLE {
            let got = wk_gain(f);
            let rel = (got / w - 1.0).abs();
            worst = worst.max(rel);
            assert!(rel < 5e-3, "{f} Hz: {got:.4} vs the table's {w}");
        }
        eprintln!("largest relative difference from the table: {worst:.2e}");
    }
}
