//! A random road of ISO 8608 (docs/STANDARDS.md; MODEL.md "Road inputs").
//!
//! Displacement PSD, one-sided, in spatial frequency n (cycles/m):
//!
//! ```text
//! Gd(n) = Gd(n0) (n/n0)^−w,      n0 = 0.1 cycles/m, w = 2 for the classification
//! ```
//!
//! Made by harmonic superposition (ISO 8608 Annex; Cebon 1999, *Handbook of
//! Vehicle–Road Interaction*, §4): on a road of length L the harmonics sit at
//! `n_k = k/L`, `Δn = 1/L`, for every k with `n1 ≤ n_k ≤ n2`, and
//!
//! ```text
//! z(x) = Σ_k A_k sin(2π n_k x + φ_k),     A_k = sqrt(2 Gd(n_k) Δn),     φ_k uniform on [0, 2π)
//! ```
//!
//! so that `Σ A_k²/2 = Σ Gd(n_k) Δn ≈ ∫ Gd dn`, the road's variance. The phases come
//! from rand_chacha's ChaCha8 generator seeded with `seed` (one draw per harmonic,
//! in increasing k), so one seed gives one road on every machine.
//!
//! **Precomputed, not summed per evaluation.** Summing 5 600 harmonics (2 km,
//! the standard band) at every right-hand-side evaluation costs ~200 µs each
//! instead the road and its exact slope are synthesised once on a fine periodic
//! grid by one inverse FFT (with harmonics at `k/L` the sum *is* a discrete Fourier
//! series over the grid, exact at its nodes), and evaluated between nodes by cubic
//! Hermite interpolation on the exact node values and slopes: O(1) per evaluation,
//! C¹ (the slope, hence `ż`, has no jumps for the integrator), with a relative
//! error `≈ (2π Δx n)⁴/384` — below 1e-4 at the band's top with `Δx ≤ 1/(16 n2)`.
//! The grid is synthesised with rustfft's scalar planner, whose arithmetic does not
//! depend on the processor's vector instructions. The road repeats after L.
//!
//! **Two tracks** (MODEL.md "Two-track roads"): the left track is the road above;
//! the right, `track_m` away on the same isotropic surface, has the same
//! amplitudes and the phases `φ_k ± arccos ρ(n_k)` (signs from the seed's second
//! ChaCha8 stream), [`isotropic_correlation`] being the surface's real
//! cross-spectrum over its PSD: each track's PSD is Gd(n), and their
//! cross-spectrum's real part is ρ Gd(n) harmonic by harmonic.

use std::f64::consts::TAU;
use std::sync::Arc;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rustfft::num_complex::Complex64;
use rustfft::FftPlannerScalar;

use super::{hermite, RoadInput, Terrain};
use crate::params::terrain::ISO8608_N0_CYCLES_M;

/// Grid nodes per wavelength of the band's top frequency, at least.
const NODES_PER_WAVELENGTH: f64 = 16.0;

/// What an ISO 8608 road is made of.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Iso8608Spec {
    /// Gd(n0) (m³).
    pub gd_n0_m3: f64,
    /// Waviness w.
    pub waviness: f64,
    /// Band (cycles/m), `0 < n1 < n2`.
    pub band_cycles_m: (f64, f64),
    /// Length L of the road (m): harmonic spacing 1/L; the road repeats after it.
    pub length_m: f64,
    /// Seed of the phases.
    pub seed: u64,
}

impl Iso8608Spec {
    /// `Gd(n) = Gd(n0) (n/n0)^−w` (m³).
    pub fn gd_m3(&self, n_cycles_m: f64) -> f64 {
        self.gd_n0_m3 * (n_cycles_m / ISO8608_N0_CYCLES_M).powf(-self.waviness)
    }

    /// `∫_{a}^{b} Gd(n) dn` (m²), in closed form.
    pub fn band_variance_m2(&self, a: f64, b: f64) -> f64 {
        let (g0, n0, w) = (self.gd_n0_m3, ISO8608_N0_CYCLES_M, self.waviness);
        if (w - 1.0).abs() < 1e-12 {
            g0 * n0 * (b / a).ln()
        } else {
            g0 * n0.powf(w) * (b.powf(1.0 - w) - a.powf(1.0 - w)) / (1.0 - w)
        }
    }

    /// The harmonics of the right track, `track_m` to the right of the left one
    /// ([`Self::harmonics`]): the same `n_k` and `A_k`, the phases `φ_k + s_k
    /// arccos ρ(n_k)` with `s_k = ±1` drawn from the seed's second stream, so
    /// that the cross-spectrum's real part is `ρ(n_k) A_k²/2` and the imaginary
    /// part, `±sqrt(1 − ρ²) A_k²/2`, averages out over a band.
    pub fn right_harmonics(&self, track_m: f64) -> Vec<(f64, f64, f64)> {
        let mut signs = ChaCha8Rng::seed_from_u64(self.seed);
        signs.set_stream(1);
        self.harmonics()
            .into_iter()
            .map(|(n, a, phase)| {
                let shift = isotropic_correlation(self.waviness, n, track_m)
                    .clamp(-1.0, 1.0)
                    .acos();
                let sign = if signs.gen::<bool>() { 1.0 } else { -1.0 };
                (n, a, phase + sign * shift)
            })
            .collect()
    }

    /// The harmonics `(n_k, A_k, φ_k)` of the road, in increasing n.
    pub fn harmonics(&self) -> Vec<(f64, f64, f64)> {
        let l = self.length_m;
        let (n1, n2) = self.band_cycles_m;
        let dn = 1.0 / l;
        let k1 = ((n1 * l).ceil() as u64).max(1);
        let k2 = (n2 * l).floor() as u64;
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        (k1..=k2)
            .map(|k| {
                let n = k as f64 / l;
                let phase = rng.gen::<f64>() * TAU;
                (n, (2.0 * self.gd_m3(n) * dn).sqrt(), phase)
            })
            .collect()
    }
}

/// The coherence function of two parallel tracks `track_m` apart on a
/// homogeneous isotropic surface whose tracks have the PSD `Gd(n) ∝ n^−w`
/// (Dodds & Robson 1973, J. Sound Vib. 31(2)): the real cross-spectrum over the
/// PSD,
///
/// ```text
/// ρ(n) = 2/Γ(ν) (x/2)^ν K_ν(x),     x = 2π n track_m,   ν = w/2
/// ```
///
/// (`2π n B K₁(2π n B)` for w = 2, `exp(−2π n B)` for w = 1), from the surface's
/// 2-D spectrum `∝ |κ|^−(w+1)` and Basset's integral (DLMF 10.32.11). 1 at long
/// wavelengths, → 0 at short; the squared coherence is `ρ²`. w = 0 is the limit
/// ν → 0: independent tracks.
pub fn isotropic_correlation(waviness: f64, n_cycles_m: f64, track_m: f64) -> f64 {
    let nu = 0.5 * waviness;
    let x = TAU * n_cycles_m * track_m.abs();
    if x == 0.0 {
        return 1.0;
    }
    if nu <= 0.0 || x > 700.0 {
        return 0.0;
    }
    2.0 * scaled_bessel_k(nu, x) / gamma(nu)
}

/// `(x/2)^ν K_ν(x)` for `ν > 0, x > 0`, from `K_ν(x) = ∫₀^∞ e^(−x cosh t) cosh(νt) dt`
/// by the trapezoid rule: the integrand is analytic in the strip |Im t| < π/2 and
/// falls off doubly exponentially, so a step of 0.1 leaves an error far below
/// round-off (the tests check K₁, K₂, K_½ to 1e-13). In log space (no overflow
/// for small x), with `e^t` and `e^(−2νt)` by recurrence: one `exp` a node, so the
/// thousands of harmonics of a road cost milliseconds.
fn scaled_bessel_k(nu: f64, x: f64) -> f64 {
    const H: f64 = 0.1;
    let log_scale = nu * (0.5 * x).ln();
    let (step_up, step_down) = (H.exp(), (-2.0 * nu * H).exp());
    // e^t and e^(−2νt) at t = 0.
    let (mut e_t, mut e_2nu) = (1.0_f64, 1.0_f64);
    // e^(−x cosh t) cosh(νt) (x/2)^ν = e^E (1 + e^(−2νt))/2, E = −x cosh t + νt + ln (x/2)^ν.
    let exponent = |t: f64, e_t: f64| -> f64 { -0.5 * x * (e_t + 1.0 / e_t) + nu * t + log_scale };
    let first = exponent(0.0, 1.0);
    let (mut sum, mut peak) = (0.5 * first.exp(), first);
    for k in 1..100_000 {
        let t = k as f64 * H;
        e_t *= step_up;
        e_2nu *= step_down;
        let e = exponent(t, e_t);
        peak = peak.max(e);
        sum += e.exp() * 0.5 * (1.0 + e_2nu);
        // Past the peak (x sinh t > ν) and 40 e-folds below it: the rest adds < 1e-17.
        if 0.5 * x * (e_t - 1.0 / e_t) > nu && e < peak - 40.0 {
            break;
        }
    }
    sum * H
}

/// Γ(z) for z > 0 (Lanczos, g = 7, 9 terms: relative error ~1e-15).
fn gamma(z: f64) -> f64 {
    const G: f64 = 7.0;
    const C: [f64; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    if z < 0.5 {
        // Reflection: Γ(z) Γ(1 − z) = π / sin(πz).
        return std::f64::consts::PI / ((std::f64::consts::PI * z).sin() * gamma(1.0 - z));
    }
    let z = z - 1.0;
    let mut a = C[0];
    let t = z + G + 0.5;
    for (i, c) in C.iter().enumerate().skip(1) {
        a += c / (z + i as f64);
    }
    (TAU).sqrt() * t.powf(z + 0.5) * (-t).exp() * a
}

/// A road known on a periodic grid by its heights and slopes, interpolated by
/// cubic Hermite polynomials.
#[derive(Debug, Clone, PartialEq)]
pub struct HermiteGrid {
    /// Node spacing (m).
    pub dx_m: f64,
    /// `(z, dz/dx)` at the nodes `j Δx`, j = 0…M−1; node M is node 0.
    pub nodes: Vec<[f64; 2]>,
}

impl HermiteGrid {
    /// Period `M Δx` (m).
    pub fn period_m(&self) -> f64 {
        self.dx_m * self.nodes.len() as f64
    }

    /// Height and slope at `x` (m, any value: the grid repeats).
    #[inline]
    pub fn at(&self, x_m: f64) -> (f64, f64) {
        let m = self.nodes.len();
        let u = x_m / self.dx_m;
        let cell = u.floor();
        let s = u - cell;
        let i = (cell as i64).rem_euclid(m as i64) as usize;
        let j = if i + 1 == m { 0 } else { i + 1 };
        hermite(s, self.dx_m, self.nodes[i], self.nodes[j])
    }
}

/// The inverse FFT of length `m` from one planner for the process: the planner
/// keeps each length's plan (its twiddle factors, ~6% of a 2 km ride to compute),
/// so the rides of a study plan once. Scalar on purpose: no SIMD path, so the same
/// seed gives the same road, bit for bit, on every machine.
fn inverse_fft(m: usize) -> std::sync::Arc<dyn rustfft::Fft<f64>> {
    use std::sync::{Mutex, OnceLock};
    static PLANNER: OnceLock<Mutex<FftPlannerScalar<f64>>> = OnceLock::new();
    PLANNER
        .get_or_init(|| Mutex::new(FftPlannerScalar::new()))
        .lock()
        // A panic elsewhere while planning leaves a planner that is still whole.
        .unwrap_or_else(|e| e.into_inner())
        .plan_fft_inverse(m)
}

/// The grid nodes a road of `length_m` with the band's top at `n2_cycles_m` needs
/// before rounding up to a power of two (what [`crate::limits::MAX_ROAD_GRID_NODES`]
/// bounds).
pub fn grid_nodes(length_m: f64, n2_cycles_m: f64) -> f64 {
    NODES_PER_WAVELENGTH * n2_cycles_m * length_m
}

/// The grid of a road: heights and slopes at `M` nodes over one length, by one
/// inverse FFT of the harmonics (see the module documentation).
pub fn synthesise(spec: &Iso8608Spec) -> HermiteGrid {
    synthesise_harmonics(spec, &spec.harmonics())
}

/// The grid of `harmonics` on the road of `spec` (its length and band).
fn synthesise_harmonics(spec: &Iso8608Spec, harmonics: &[(f64, f64, f64)]) -> HermiteGrid {
    let l = spec.length_m;
    let n2 = spec.band_cycles_m.1;
    let m = (grid_nodes(l, n2).ceil() as usize)
        .max(64)
        .next_power_of_two();
    // z_j = Σ A sin(2π k j/M + φ) is real, with spectrum Z[k] = A e^{iφ}/(2i) and
    // Z[M−k] = conj(Z[k]); its slope Σ 2π n A cos(…) has D[k] = 2π n A e^{iφ}/2,
    // D[M−k] = conj(D[k]). Both signals are real, so one inverse transform of
    // Z + i D gives z in its real part and dz/dx in its imaginary part.
    let mut spectrum = vec![Complex64::new(0.0, 0.0); m];
    let i = Complex64::new(0.0, 1.0);
    for &(n, a, phi) in harmonics {
        let k = (n * l).round() as usize;
        if k == 0 || 2 * k >= m {
            continue;
        }
        let e = Complex64::from_polar(1.0, phi);
        let z = e * (a / 2.0) / i;
        let d = e * (TAU * n * a / 2.0);
        spectrum[k] += z + i * d;
        spectrum[m - k] += z.conj() + i * d.conj();
    }
    inverse_fft(m).process(&mut spectrum);
    HermiteGrid {
        dx_m: l / m as f64,
        nodes: spectrum.iter().map(|c| [c.re, c.im]).collect(),
    }
}

/// An ISO 8608 road driven at a constant speed.
#[derive(Debug, Clone, PartialEq)]
pub struct RandomRoad {
    /// How it was made.
    pub spec: Iso8608Spec,
    /// The synthesised road, shared between runs on it.
    pub grid: Arc<HermiteGrid>,
    /// Vehicle speed (m/s).
    pub speed_m_s: f64,
}

impl RandomRoad {
    /// Synthesises the road of `spec`, to be driven at `speed_m_s`.
    pub fn new(spec: Iso8608Spec, speed_m_s: f64) -> Self {
        Self {
            grid: Arc::new(synthesise(&spec)),
            spec,
            speed_m_s,
        }
    }

    /// The right track of the road of `spec`, `track_m` to the right of its left
    /// track ([`Self::new`]), to be driven at `speed_m_s`.
    pub fn right_track(spec: Iso8608Spec, track_m: f64, speed_m_s: f64) -> Self {
        Self {
            grid: Arc::new(synthesise_harmonics(&spec, &spec.right_harmonics(track_m))),
            spec,
            speed_m_s,
        }
    }

    /// The height and slope at distance `x_m`.
    pub fn at_distance(&self, x_m: f64) -> (f64, f64) {
        self.grid.at(x_m)
    }
}

impl Terrain for RandomRoad {
    #[inline]
    fn road(&self, t_s: f64) -> RoadInput {
        let (z, dz) = self.grid.at(self.speed_m_s * t_s);
        RoadInput {
            z_m: z,
            zdot_m_s: self.speed_m_s * dz,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec() -> Iso8608Spec {
        Iso8608Spec {
            gd_n0_m3: 256e-6,
            waviness: 2.0,
            band_cycles_m: (0.011, 2.83),
            length_m: 200.0,
            seed: 7,
        }
    }

    #[test]
    fn the_grid_is_the_harmonic_sum_between_its_nodes_too() {
        // The reference is the defining sum itself, evaluated directly.
        let s = spec();
        let h = s.harmonics();
        let grid = synthesise(&s);
        let sum = |x: f64| -> (f64, f64) {
            h.iter().fold((0.0, 0.0), |(z, d), &(n, a, p)| {
                let (sn, cs) = (TAU * n * x + p).sin_cos();
                (z + a * sn, d + a * TAU * n * cs)
            })
        };
        let rms = s.band_variance_m2(0.011, 2.83).sqrt();
        let mut worst: f64 = 0.0;
        for k in 0..400 {
            let x = 0.37 * k as f64 + 0.0123;
            let ((z, d), (ze, de)) = (grid.at(x), sum(x));
            worst = worst.max((z - ze).abs() / rms);
            assert!(
                (d - de).abs() < 2e-3 * (de.abs() + 1e-3),
                "slope at {x}: {d} vs {de}"
            );
        }
        // Hermite error bound (2π Δx n2)⁴/384 ≈ 6e-5 of the top harmonic's amplitude.
        assert!(worst < 1e-4, "height error {worst} of the rms");
    }

    #[test]
    fn the_coherence_is_the_closed_forms_of_k_nu() {
        // K₁(1) = 0.601907230197235, K₂(1) = 1.624838898635177 (Abramowitz &
        // Stegun Table 9.8); K_½(x) = sqrt(π/2x) e^(−x) makes w = 1 exp(−x).
        let b = 1.0 / TAU; // x = n
        assert!((isotropic_correlation(2.0, 1.0, b) - 0.601_907_230_197_235).abs() < 1e-13);
        let k2 = 1.624_838_898_635_177;
        assert!((isotropic_correlation(4.0, 1.0, b) - 0.5 * k2).abs() < 1e-13);
        for x in [1e-4, 0.01, 0.3, 2.0, 10.0, 40.0] {
            let r = isotropic_correlation(1.0, x, b);
            assert!((r - (-x).exp()).abs() < 1e-13, "w = 1, x = {x}: {r}");
        }
        // 1 at long wavelengths, 0 at short, and monotone between.
        let mut last = 1.0;
        for k in 0..200 {
            let n = 1e-4 * 1.07f64.powi(k);
            let r = isotropic_correlation(2.0, n, 1.5);
            assert!(r <= last + 1e-15 && r >= 0.0, "{n}: {r}");
            last = r;
        }
        assert!(isotropic_correlation(2.0, 1e-4, 1.5) > 0.999);
        assert!(isotropic_correlation(2.0, 2.83, 1.5) < 1e-9);
        assert_eq!(isotropic_correlation(2.0, 1.0, 0.0), 1.0);
        assert_eq!(isotropic_correlation(0.0, 1.0, 1.5), 0.0);
    }

    #[test]
    fn the_right_track_keeps_the_amplitudes_and_shifts_the_phases_by_arccos_rho() {
        let s = spec();
        let (left, right) = (s.harmonics(), s.right_harmonics(1.5));
        assert_eq!(left.len(), right.len());
        let mut signs = [0, 0];
        for (&(n, a, p), &(nr, ar, pr)) in left.iter().zip(&right) {
            assert_eq!((n, a), (nr, ar));
            let rho = isotropic_correlation(2.0, n, 1.5);
            assert!(((pr - p).cos() - rho).abs() < 1e-12);
            signs[usize::from(pr > p)] += 1;
        }
        assert!(signs[0] > 100 && signs[1] > 100, "{signs:?}");
    }

    #[test]
    fn one_seed_one_road_and_another_seed_another() {
        let a = synthesise(&spec());
        let b = synthesise(&spec());
        assert_eq!(a, b);
        let c = synthesise(&Iso8608Spec { seed: 8, ..spec() });
        assert_ne!(a.nodes[100], c.nodes[100]);
    }
}
