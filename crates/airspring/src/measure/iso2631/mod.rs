//! ISO 2631-1:1997 frequency weightings for a seated person in a vehicle: Wk
//! (vertical), Wd (horizontal), Wc (seat-back fore-and-aft) and We (rotational),
//! each the product of the standard's band-limiting, acceleration–velocity
//! transition and (Wk only) upward-step filters (Annex A; `docs/STANDARDS.md`):
//!
//! ```text
//! W = H_h · H_l · H_t [· H_s],  s = j2πf,
//! H_h = s² / (s² + √2 ω1 s + ω1²),          H_l = ω2² / (s² + √2 ω2 s + ω2²),
//! H_t = (1 + s/ω3) / (1 + s/(Q4 ω4) + s²/ω4²),
//! H_s = (1 + s/(Q5 ω5) + s²/ω5²) / (1 + s/(Q6 ω6) + s²/ω6²) · (ω5/ω6)²,
//! ```
//!
//! with, for Wk, f1 = 0.4, f2 = 100, f3 = f4 = 12.5 Hz, Q4 = 0.63, f5 = 2.37 Hz,
//! Q5 = 0.91, f6 = 3.35 Hz, Q6 = 0.91; the others in [`Weighting::parameters`].
//! [`wk_gain`] / [`Weighting::gain`] is the magnitude; [`WkFilter`] /
//! [`WeightingFilter`] applies it in the time domain: each factor a second-order
//! section turned digital by the bilinear transform, prewarped at its own
//! characteristic frequency (Oppenheim & Schafer, *Discrete-Time Signal
//! Processing*, §7.1.2; the design of Rimell & Mansfield 2007, Ind. Health 45).
//!
//! [`ComfortAxis`] and [`PointVibration`] combine the weighted axes of one point
//! into the point vibration total value (§6.5, §8.2); [`super::seat`]'s
//! `SeatPoint` and `SeatWeighting` take a rigid body's heave, pitch and roll to a seat.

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

/// The frequency weightings of ISO 2631-1:1997 that a seated person in a vehicle
/// needs (§6.4): which one an axis takes is [`ComfortAxis::weighting`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Weighting {
    /// Vertical (z) on the seat surface and every axis at the feet.
    Wk,
    /// Horizontal (x, y) on the seat surface, y and z at the seat back.
    Wd,
    /// Fore-and-aft (x) at the seat back.
    Wc,
    /// Rotational (roll, pitch, yaw) on the seat surface; its input is an angular
    /// acceleration (rad/s²).
    We,
}

/// The upward step of a weighting (f5, Q5, f6, Q6; Hz).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UpwardStep {
    /// Zero pair (Hz).
    pub f5_hz: f64,
    /// Its Q.
    pub q5: f64,
    /// Pole pair (Hz).
    pub f6_hz: f64,
    /// Its Q.
    pub q6: f64,
}

/// A weighting's parameters, ISO 2631-1:1997 Table A.2 (the same in ISO 8041:2005
/// Table 3, transcribed in the Larson Davis HVM200 Reference Manual, Table 3.1):
///
/// | | f1 | f2 | f3 | f4 | Q4 | f5 | Q5 | f6 | Q6 |
/// |---|---|---|---|---|---|---|---|---|---|
/// | Wk | 0.4 | 100 | 12.5 | 12.5 | 0.63 | 2.37 | 0.91 | 3.35 | 0.91 |
/// | Wd | 0.4 | 100 | 2 | 2 | 0.63 | ∞ | – | ∞ | – |
/// | Wc | 0.4 | 100 | 8 | 8 | 0.63 | ∞ | – | ∞ | – |
/// | We | 0.4 | 100 | 1 | 1 | 0.63 | ∞ | – | ∞ | – |
///
/// (Hz; f5 = f6 = ∞: no upward step.) The band limits' Q is 1/√2 throughout.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WeightingParameters {
    /// High-pass corner of the band limiting (Hz).
    pub f1_hz: f64,
    /// Low-pass corner of the band limiting (Hz).
    pub f2_hz: f64,
    /// Acceleration–velocity transition, zero (Hz).
    pub f3_hz: f64,
    /// Acceleration–velocity transition, pole pair (Hz).
    pub f4_hz: f64,
    /// The pole pair's Q.
    pub q4: f64,
    /// The upward step, Wk's only.
    pub upward_step: Option<UpwardStep>,
}

impl Weighting {
    /// All four.
    pub const ALL: [Weighting; 4] = [Weighting::Wk, Weighting::Wd, Weighting::Wc, Weighting::We];

    /// Its name as the standard writes it.
    pub const fn name(self) -> &'static str {
        match self {
            Weighting::Wk => "Wk",
            Weighting::Wd => "Wd",
            Weighting::Wc => "Wc",
            Weighting::We => "We",
        }
    }

    /// Its parameters (Table A.2; see [`WeightingParameters`]).
    pub const fn parameters(self) -> WeightingParameters {
        let transition_hz = match self {
            Weighting::Wk => wk::F3_HZ,
            Weighting::Wd => 2.0,
            Weighting::Wc => 8.0,
            Weighting::We => 1.0,
        };
        WeightingParameters {
            f1_hz: wk::F1_HZ,
            f2_hz: wk::F2_HZ,
            f3_hz: transition_hz,
            f4_hz: transition_hz,
            q4: wk::Q4,
            upward_step: match self {
                Weighting::Wk => Some(UpwardStep {
                    f5_hz: wk::F5_HZ,
                    q5: wk::Q5,
                    f6_hz: wk::F6_HZ,
                    q6: wk::Q6,
                }),
                _ => None,
            },
        }
    }

    /// Where the a–v transition's section is prewarped: see
    /// [`TRANSITION_PREWARP_HZ`] for Wk; the others by the same scan (f3 to 80 Hz
    /// in 0.5 Hz steps, least worst-case departure from the table at 1 kHz; at
    /// the corner itself it would be 1.6%, 1.4% and 1.2%).
    const fn transition_prewarp_hz(self) -> f64 {
        match self {
            Weighting::Wk => TRANSITION_PREWARP_HZ,
            Weighting::Wd => 45.5,
            Weighting::Wc => 48.0,
            Weighting::We => 35.0,
        }
    }

    /// The standard's table of |W| at the third-octave centres 0.5–80 Hz.
    pub const fn table(self) -> &'static [(f64, f64); 23] {
        match self {
            Weighting::Wk => &WK_TABLE,
            Weighting::Wd => &WD_TABLE,
            Weighting::Wc => &WC_TABLE,
            Weighting::We => &WE_TABLE,
        }
    }

    /// The analog factors, in s.
    fn sections(self) -> Vec<AnalogSection> {
        let p = self.parameters();
        let w = |f: f64| TAU * f;
        let (w1, w2, w3, w4) = (w(p.f1_hz), w(p.f2_hz), w(p.f3_hz), w(p.f4_hz));
        let mut sections = vec![
            // H_h = s² / (s² + √2 ω1 s + ω1²)
            AnalogSection {
                b: [0.0, 0.0, 1.0],
                a: [w1 * w1, SQRT_2 * w1, 1.0],
                prewarp_hz: p.f1_hz,
            },
            // H_l = ω2² / (s² + √2 ω2 s + ω2²)
            AnalogSection {
                b: [w2 * w2, 0.0, 0.0],
                a: [w2 * w2, SQRT_2 * w2, 1.0],
                prewarp_hz: p.f2_hz,
            },
            // H_t = (1 + s/ω3) / (1 + s/(Q4 ω4) + s²/ω4²), prewarped above its
            // corner (TRANSITION_PREWARP_HZ).
            AnalogSection {
                b: [1.0, 1.0 / w3, 0.0],
                a: [1.0, 1.0 / (p.q4 * w4), 1.0 / (w4 * w4)],
                prewarp_hz: self.transition_prewarp_hz(),
            },
        ];
        if let Some(step) = p.upward_step {
            let (w5, w6) = (w(step.f5_hz), w(step.f6_hz));
            let g = (w5 / w6) * (w5 / w6);
            // H_s = (1 + s/(Q5 ω5) + s²/ω5²) / (1 + s/(Q6 ω6) + s²/ω6²) · (ω5/ω6)²
            sections.push(AnalogSection {
                b: [g, g / (step.q5 * w5), g / (w5 * w5)],
                a: [1.0, 1.0 / (step.q6 * w6), 1.0 / (w6 * w6)],
                prewarp_hz: (step.f5_hz * step.f6_hz).sqrt(),
            });
        }
        sections
    }

    /// |W(f)| of the standard's analog transfer functions.
    pub fn gain(self, frequency_hz: f64) -> f64 {
        let s = Complex64::new(0.0, TAU * frequency_hz);
        self.sections()
            .iter()
            .map(|sec| {
                let num = sec.b[0] + s * sec.b[1] + s * s * sec.b[2];
                let den = sec.a[0] + s * sec.a[1] + s * s * sec.a[2];
                num / den
            })
            .fold(Complex64::new(1.0, 0.0), |h, x| h * x)
            .norm()
    }

    /// The largest relative departure of the digital weighting at
    /// `sample_rate_hz` from the standard's table (0.5 to 80 Hz): what a comfort
    /// figure measured at that rate can be off by, from the weighting alone.
    pub fn table_departure(self, sample_rate_hz: f64) -> f64 {
        let f = WeightingFilter::new(self, sample_rate_hz);
        self.table()
            .iter()
            .map(|&(hz, w)| (f.gain(hz, sample_rate_hz) / w - 1.0).abs())
            .fold(0.0, f64::max)
    }
}

/// |Wk(f)| of the standard's analog transfer functions.
pub fn wk_gain(frequency_hz: f64) -> f64 {
    Weighting::Wk.gain(frequency_hz)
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

/// The standard's table of |Wd| (ISO 2631-1:1997 Table 3), 0.5–80 Hz, as
/// [`WK_TABLE`]. At 10 Hz the standard prints 0.212 ([`WD_10_HZ_AS_PRINTED`]),
/// 4.9% above its own transfer function (0.2017) and off the 1/f slope of its
/// neighbours (0.253 at 8 Hz, 0.161 at 12.5 Hz: their geometric mean 0.2018);
/// We's table, whose transition is one octave lower (H_t depends on f/f3 only),
/// gives 0.202 at 5 Hz where the two coincide to 0.01%. So 0.202 here.
pub const WD_TABLE: [(f64, f64); 23] = [
    (0.5, 0.853),
    (0.63, 0.944),
    (0.8, 0.992),
    (1.0, 1.011),
    (1.25, 1.008),
    (1.6, 0.968),
    (2.0, 0.890),
    (2.5, 0.776),
    (3.15, 0.642),
    (4.0, 0.512),
    (5.0, 0.409),
    (6.3, 0.323),
    (8.0, 0.253),
    (10.0, 0.202),
    (12.5, 0.161),
    (16.0, 0.125),
    (20.0, 0.100),
    (25.0, 0.0800),
    (31.5, 0.0632),
    (40.0, 0.0494),
    (50.0, 0.0388),
    (63.0, 0.0295),
    (80.0, 0.0211),
];

/// Wd at 10 Hz as ISO 2631-1:1997 Table 3 prints it (see [`WD_TABLE`]).
pub const WD_10_HZ_AS_PRINTED: f64 = 0.212;

/// The standard's table of |Wc| (ISO 2631-1:1997 Table 4), 0.5–80 Hz.
pub const WC_TABLE: [(f64, f64); 23] = [
    (0.5, 0.843),
    (0.63, 0.929),
    (0.8, 0.972),
    (1.0, 0.991),
    (1.25, 1.000),
    (1.6, 1.007),
    (2.0, 1.012),
    (2.5, 1.017),
    (3.15, 1.022),
    (4.0, 1.024),
    (5.0, 1.013),
    (6.3, 0.974),
    (8.0, 0.891),
    (10.0, 0.776),
    (12.5, 0.647),
    (16.0, 0.512),
    (20.0, 0.409),
    (25.0, 0.325),
    (31.5, 0.256),
    (40.0, 0.199),
    (50.0, 0.156),
    (63.0, 0.118),
    (80.0, 0.0844),
];

/// The standard's table of |We| (ISO 2631-1:1997 Table 4), 0.5–80 Hz; the weight
/// of an angular acceleration (rad/s² in, rad/s² out; [`ComfortAxis::factor`]
/// turns it into m/s²).
pub const WE_TABLE: [(f64, f64); 23] = [
    (0.5, 0.862),
    (0.63, 0.939),
    (0.8, 0.941),
    (1.0, 0.880),
    (1.25, 0.772),
    (1.6, 0.632),
    (2.0, 0.512),
    (2.5, 0.409),
    (3.15, 0.323),
    (4.0, 0.253),
    (5.0, 0.202),
    (6.3, 0.160),
    (8.0, 0.125),
    (10.0, 0.100),
    (12.5, 0.0801),
    (16.0, 0.0625),
    (20.0, 0.0500),
    (25.0, 0.0399),
    (31.5, 0.0316),
    (40.0, 0.0247),
    (50.0, 0.0194),
    (63.0, 0.0148),
    (80.0, 0.0105),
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
pub struct WkFilter(WeightingFilter);

impl WkFilter {
    /// The filter at `sample_rate_hz` (should exceed 2 × 100 Hz, the band's top).
    pub fn new(sample_rate_hz: f64) -> Self {
        Self(WeightingFilter::new(Weighting::Wk, sample_rate_hz))
    }

    /// |Wk| of the digital filter at `frequency_hz`, for the `sample_rate_hz` it
    /// was made at.
    pub fn gain(&self, frequency_hz: f64, sample_rate_hz: f64) -> f64 {
        self.0.gain(frequency_hz, sample_rate_hz)
    }

    /// Filters one sample.
    #[inline]
    pub fn step(&mut self, x: f64) -> f64 {
        self.0.step(x)
    }

    /// The weighted signal of `x` sampled at `sample_rate_hz`, from rest.
    pub fn apply(x: &[f64], sample_rate_hz: f64) -> Vec<f64> {
        WeightingFilter::apply(Weighting::Wk, x, sample_rate_hz)
    }
}

/// Any [`Weighting`] as a causal digital filter at one sample rate, made as
/// [`WkFilter`] is (Wk through either is the same filter, bit for bit).
///
/// Accuracy ([`Weighting::table_departure`], 0.5 to 80 Hz), Wk / Wd / Wc / We:
/// at 1 kHz 0.65 / 0.94 / 0.65 / 0.75%, at 2 kHz 0.24 / 0.48 / 0.39 / 0.45%, at
/// 500 Hz 2.6 / 3.3 / 2.8 / 4.0%.
#[derive(Debug, Clone, PartialEq)]
pub struct WeightingFilter {
    weighting: Weighting,
    sections: Vec<Biquad>,
}

impl WeightingFilter {
    /// The filter at `sample_rate_hz` (should exceed 2 × 100 Hz, the band's top).
    pub fn new(weighting: Weighting, sample_rate_hz: f64) -> Self {
        Self {
            weighting,
            sections: weighting
                .sections()
                .iter()
                .map(|sec| Biquad::bilinear(sec, sample_rate_hz))
                .collect(),
        }
    }

    /// Which weighting it applies.
    pub fn weighting(&self) -> Weighting {
        self.weighting
    }

    /// |W| of the digital filter at `frequency_hz`, for the `sample_rate_hz` it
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
    pub fn apply(weighting: Weighting, x: &[f64], sample_rate_hz: f64) -> Vec<f64> {
        let mut f = Self::new(weighting, sample_rate_hz);
        x.iter().map(|&v| f.step(v)).collect()
    }
}

/// The largest relative departure of the digital Wk at `sample_rate_hz` from the
/// standard's table ([`WK_TABLE`], 0.5 to 80 Hz): what a comfort figure measured
/// at that rate can be off by, from the weighting alone.
pub fn table_departure(sample_rate_hz: f64) -> f64 {
    Weighting::Wk.table_departure(sample_rate_hz)
}

/// A seated person's measuring axes for comfort (ISO 2631-1:1997 §8.2): where,
/// which way, which weighting, and the multiplying factor k of the point
/// vibration total value.
///
/// | axis | weighting | k |
/// |---|---|---|
/// | seat surface x, y | Wd | 1 |
/// | seat surface z | Wk | 1 |
/// | seat surface rx (roll), ry (pitch), rz (yaw) | We | 0.63, 0.40, 0.20 m/rad |
/// | seat back x | Wc | 0.80 |
/// | seat back y, z | Wd | 0.50, 0.40 |
/// | feet x, y, z | Wk | 0.25, 0.25, 0.40 |
///
/// Axes as the body's (ISO 8855 for the vehicle: x forward, y left, z up; rx,
/// ry, rz right-handed about them). For health (§7.2) x and y take k = 1.4; not
/// here.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ComfortAxis {
    /// Seat surface, fore-and-aft.
    SeatX,
    /// Seat surface, lateral.
    SeatY,
    /// Seat surface, vertical.
    SeatZ,
    /// Seat surface, roll (about x).
    SeatRoll,
    /// Seat surface, pitch (about y).
    SeatPitch,
    /// Seat surface, yaw (about z).
    SeatYaw,
    /// Seat back, fore-and-aft.
    BackX,
    /// Seat back, lateral.
    BackY,
    /// Seat back, vertical.
    BackZ,
    /// Feet, fore-and-aft.
    FeetX,
    /// Feet, lateral.
    FeetY,
    /// Feet, vertical.
    FeetZ,
}

impl ComfortAxis {
    /// All twelve.
    pub const ALL: [ComfortAxis; 12] = [
        ComfortAxis::SeatX,
        ComfortAxis::SeatY,
        ComfortAxis::SeatZ,
        ComfortAxis::SeatRoll,
        ComfortAxis::SeatPitch,
        ComfortAxis::SeatYaw,
        ComfortAxis::BackX,
        ComfortAxis::BackY,
        ComfortAxis::BackZ,
        ComfortAxis::FeetX,
        ComfortAxis::FeetY,
        ComfortAxis::FeetZ,
    ];

    /// Its name in results (`seat_z`, `seat_roll`, …).
    pub const fn name(self) -> &'static str {
        match self {
            ComfortAxis::SeatX => "seat_x",
            ComfortAxis::SeatY => "seat_y",
            ComfortAxis::SeatZ => "seat_z",
            ComfortAxis::SeatRoll => "seat_roll",
            ComfortAxis::SeatPitch => "seat_pitch",
            ComfortAxis::SeatYaw => "seat_yaw",
            ComfortAxis::BackX => "back_x",
            ComfortAxis::BackY => "back_y",
            ComfortAxis::BackZ => "back_z",
            ComfortAxis::FeetX => "feet_x",
            ComfortAxis::FeetY => "feet_y",
            ComfortAxis::FeetZ => "feet_z",
        }
    }

    /// The weighting its acceleration takes.
    pub const fn weighting(self) -> Weighting {
        match self {
            ComfortAxis::SeatX | ComfortAxis::SeatY => Weighting::Wd,
            ComfortAxis::SeatZ => Weighting::Wk,
            ComfortAxis::SeatRoll | ComfortAxis::SeatPitch | ComfortAxis::SeatYaw => Weighting::We,
            ComfortAxis::BackX => Weighting::Wc,
            ComfortAxis::BackY | ComfortAxis::BackZ => Weighting::Wd,
            ComfortAxis::FeetX | ComfortAxis::FeetY | ComfortAxis::FeetZ => Weighting::Wk,
        }
    }

    /// Whether its acceleration is angular (rad/s²; k in m/rad).
    pub const fn is_rotational(self) -> bool {
        matches!(
            self,
            ComfortAxis::SeatRoll | ComfortAxis::SeatPitch | ComfortAxis::SeatYaw
        )
    }

    /// The multiplying factor k for comfort (§8.2): 1 for a translation, m/rad
    /// for a rotation (so that k·a_w is in m/s²).
    pub const fn factor(self) -> f64 {
        match self {
            ComfortAxis::SeatX | ComfortAxis::SeatY | ComfortAxis::SeatZ => 1.0,
            ComfortAxis::SeatRoll => 0.63,
            ComfortAxis::SeatPitch => 0.40,
            ComfortAxis::SeatYaw => 0.20,
            ComfortAxis::BackX => 0.80,
            ComfortAxis::BackY => 0.50,
            ComfortAxis::BackZ => 0.40,
            ComfortAxis::FeetX | ComfortAxis::FeetY => 0.25,
            ComfortAxis::FeetZ => 0.40,
        }
    }
}

/// One axis's frequency-weighted rms: `a_w` of [`ComfortAxis::weighting`] applied
/// to the axis's acceleration (m/s², or rad/s² for a rotation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxisVibration {
    /// Which axis.
    pub axis: ComfortAxis,
    /// Its weighted rms a_w (m/s² or rad/s²).
    pub weighted_rms: f64,
}

/// The weighted axes measured at one point (or at several: seat surface, back,
/// feet), combined as ISO 2631-1:1997 §6.5 and §8.2 do:
/// `a_v = sqrt(Σ k_i² a_wi²)`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PointVibration {
    /// The axes measured; an axis not listed contributes nothing.
    pub axes: Vec<AxisVibration>,
}

impl PointVibration {
    /// No axes yet.
    pub fn new() -> Self {
        Self::default()
    }

    /// With one more axis.
    pub fn with(mut self, axis: ComfortAxis, weighted_rms: f64) -> Self {
        self.axes.push(AxisVibration { axis, weighted_rms });
        self
    }

    /// The vibration total value `a_v = sqrt(Σ k_i² a_wi²)` (m/s²); 0 for none.
    pub fn vibration_total_value_m_s2(&self) -> f64 {
        // hypot keeps large values from overflowing the squares.
        self.axes
            .iter()
            .map(|a| a.axis.factor() * a.weighted_rms)
            .fold(0.0, f64::hypot)
    }
}

#[cfg(test)]
mod tests;
