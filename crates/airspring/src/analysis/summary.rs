//! The numbers that describe a transmissibility curve `T(f)`: its resonance
//! (frequency and peak), its value at 1, 2 and 4 Hz, and the bands where it
//! isolates (`T < 1`).
//!
//! - **Resonance**: the largest `T` on the grid; if it is an interior point, the
//!   vertex of the parabola through it and its two neighbours in `(ln f, T)`
//!   refines both the frequency and the peak (on a log grid the three points are
//!   evenly spaced in `ln f`, and a resonance peak is close to symmetric there).
//! - **T at a frequency**: linear interpolation between the two grid points that
//!   bracket it; `None` outside the grid.
//! - **Isolation bands**: maximal runs of the curve with `T < 1`; each end lies
//!   where the straight line between the grid points on either side crosses
//!   `T = 1`, or at the grid's end (flagged, since the band may go on).
//!
//! - **Driving-frequency response and subharmonic bands**: the resonance is looked
//!   for only among points whose response is at the driving frequency (dominant
//!   ratio ≥ [`SUBHARMONIC_RATIO_BELOW`], or unknown). Runs of points with a lower
//!   ratio (a 1/2 or 1/3 subharmonic, or a body drifting slowly) are reported apart
//!   as [`SubharmonicBand`]s: their T is not a resonance of the driven response.
//!
//! Points with a non-finite frequency or transmissibility are skipped.

use serde::Serialize;

/// A frequency band where the transmissibility is below 1.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Band {
    /// Lower end (Hz).
    pub from_hz: f64,
    /// Upper end (Hz).
    pub to_hz: f64,
    /// The band starts at the first grid point (it may extend below the sweep).
    pub from_is_grid_start: bool,
    /// The band ends at the last grid point (it may extend above the sweep).
    pub to_is_grid_end: bool,
}

/// Dominant-frequency ratios below this mark a response that is not at the
/// driving frequency (1/2 and 1/3 subharmonics are 0.5 and 0.333; a ratio between
/// 0.9 and 1 is the driving frequency read off a finite window's spectrum).
pub const SUBHARMONIC_RATIO_BELOW: f64 = 0.9;

/// A run of neighbouring points whose response is below the driving frequency.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SubharmonicBand {
    /// Lowest driving frequency of the run (Hz).
    pub from_hz: f64,
    /// Highest driving frequency of the run (Hz).
    pub to_hz: f64,
    /// Points in the run.
    pub points: usize,
    /// Smallest and largest dominant ratio in the run.
    pub ratio_min: f64,
    /// See `ratio_min`.
    pub ratio_max: f64,
    /// The largest T in the run.
    pub peak_transmissibility: f64,
}

/// The summary of one curve.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CurveSummary {
    /// Frequency of the largest transmissibility (Hz).
    pub resonance_hz: Option<f64>,
    /// The largest transmissibility.
    pub peak_transmissibility: Option<f64>,
    /// T at 1 Hz, interpolated.
    pub transmissibility_at_1hz: Option<f64>,
    /// T at 2 Hz, interpolated.
    pub transmissibility_at_2hz: Option<f64>,
    /// T at 4 Hz, interpolated.
    pub transmissibility_at_4hz: Option<f64>,
    /// Where T < 1, lowest first.
    pub below_one: Vec<Band>,
    /// Where the response is below the driving frequency, lowest first (not part
    /// of the resonance).
    pub subharmonic: Vec<SubharmonicBand>,
}

/// Summarises a curve given as frequencies (Hz, increasing) and transmissibilities,
/// every point a response at the driving frequency.
pub fn summarize(frequency_hz: &[f64], transmissibility: &[f64]) -> CurveSummary {
    summarize_response(frequency_hz, transmissibility, &[])
}

/// [`summarize`], with each point's dominant-frequency ratio (`None`, or a
/// missing entry: unknown, taken as the driving frequency's response).
pub fn summarize_response(
    frequency_hz: &[f64],
    transmissibility: &[f64],
    dominant_ratio: &[Option<f64>],
) -> CurveSummary {
    let mut pts: Vec<(f64, f64)> = Vec::with_capacity(frequency_hz.len());
    let mut ratios: Vec<Option<f64>> = Vec::with_capacity(frequency_hz.len());
    for (i, (&f, &t)) in frequency_hz.iter().zip(transmissibility).enumerate() {
        if f.is_finite() && f > 0.0 && t.is_finite() {
            pts.push((f, t));
            ratios.push(dominant_ratio.get(i).copied().flatten());
        }
    }
    let is_sub = |r: &Option<f64>| r.is_some_and(|r| r < SUBHARMONIC_RATIO_BELOW);
    let driven: Vec<(f64, f64)> = pts
        .iter()
        .zip(&ratios)
        .filter(|(_, r)| !is_sub(r))
        .map(|(p, _)| *p)
        .collect();
    let mut subharmonic: Vec<SubharmonicBand> = Vec::new();
    let mut open = false;
    for (&(f, t), r) in pts.iter().zip(&ratios) {
        match (
            r.filter(|r| *r < SUBHARMONIC_RATIO_BELOW),
            subharmonic.last_mut(),
        ) {
            (Some(r), Some(b)) if open => {
                b.to_hz = f;
                b.points += 1;
                b.ratio_min = b.ratio_min.min(r);
                b.ratio_max = b.ratio_max.max(r);
                b.peak_transmissibility = b.peak_transmissibility.max(t);
            }
            (Some(r), _) => {
                subharmonic.push(SubharmonicBand {
                    from_hz: f,
                    to_hz: f,
                    points: 1,
                    ratio_min: r,
                    ratio_max: r,
                    peak_transmissibility: t,
                });
                open = true;
            }
            (None, _) => open = false,
        }
    }
    let (resonance_hz, peak_transmissibility) = match resonance(&driven) {
        Some((f, t)) => (Some(f), Some(t)),
        None => (None, None),
    };
    CurveSummary {
        resonance_hz,
        peak_transmissibility,
        transmissibility_at_1hz: interpolate(&pts, 1.0),
        transmissibility_at_2hz: interpolate(&pts, 2.0),
        transmissibility_at_4hz: interpolate(&pts, 4.0),
        below_one: bands_below_one(&pts),
        subharmonic,
    }
}

/// The peak `(frequency_hz, T)`, refined by a parabola in `ln f` when interior.
pub fn resonance(pts: &[(f64, f64)]) -> Option<(f64, f64)> {
    let mut best: Option<usize> = None;
    for (i, p) in pts.iter().enumerate() {
        match best {
            Some(b) if p.1 <= pts[b].1 => {}
            _ => best = Some(i),
        }
    }
    let i = best?;
    if i == 0 || i + 1 == pts.len() {
        return Some(pts[i]);
    }
    let (x0, y0) = (pts[i - 1].0.ln(), pts[i - 1].1);
    let (x1, y1) = (pts[i].0.ln(), pts[i].1);
    let (x2, y2) = (pts[i + 1].0.ln(), pts[i + 1].1);
    // Vertex of the parabola through three points (Lagrange form).
    let d0 = (x0 - x1) * (x0 - x2);
    let d1 = (x1 - x0) * (x1 - x2);
    let d2 = (x2 - x0) * (x2 - x1);
    let a = y0 / d0 + y1 / d1 + y2 / d2;
    let b = -(y0 * (x1 + x2) / d0 + y1 * (x0 + x2) / d1 + y2 * (x0 + x1) / d2);
    let c = y0 * x1 * x2 / d0 + y1 * x0 * x2 / d1 + y2 * x0 * x1 / d2;
    if a.is_nan() || a >= 0.0 {
        return Some(pts[i]);
    }
    let xv = (-b / (2.0 * a)).clamp(x0, x2);
    let yv = a * xv * xv + b * xv + c;
    if !(xv.is_finite() && yv.is_finite()) {
        return Some(pts[i]);
    }
    Some((xv.exp(), yv.max(y1)))
}

/// T at `at_hz` by linear interpolation between the bracketing grid points.
pub fn interpolate(pts: &[(f64, f64)], at_hz: f64) -> Option<f64> {
    pts.windows(2).find_map(|w| {
        let ((f0, t0), (f1, t1)) = (w[0], w[1]);
        if at_hz >= f0 && at_hz <= f1 && f1 > f0 {
            Some(t0 + (t1 - t0) * (at_hz - f0) / (f1 - f0))
        } else if at_hz == f0 {
            Some(t0)
        } else {
            None
        }
    })
}

/// Where the straight line from `(f0, t0)` to `(f1, t1)` crosses `T = 1`.
fn crossing(f0: f64, t0: f64, f1: f64, t1: f64) -> f64 {
    f0 + (f1 - f0) * (1.0 - t0) / (t1 - t0)
}

/// The maximal runs with `T < 1`.
pub fn bands_below_one(pts: &[(f64, f64)]) -> Vec<Band> {
    let mut bands = Vec::new();
    let mut start: Option<(f64, bool)> = None;
    for (i, &(f, t)) in pts.iter().enumerate() {
        let below = t < 1.0;
        match (below, start) {
            (true, None) => {
                start = Some(if i == 0 {
                    (f, true)
                } else {
                    let (fp, tp) = pts[i - 1];
                    (crossing(fp, tp, f, t), false)
                });
            }
            (false, Some((from_hz, from_is_grid_start))) => {
                let (fp, tp) = pts[i - 1];
                bands.push(Band {
                    from_hz,
                    to_hz: crossing(fp, tp, f, t),
                    from_is_grid_start,
                    to_is_grid_end: false,
                });
                start = None;
            }
            _ => {}
        }
    }
    if let (Some((from_hz, from_is_grid_start)), Some(&(f_end, _))) = (start, pts.last()) {
        bands.push(Band {
            from_hz,
            to_hz: f_end,
            from_is_grid_start,
            to_is_grid_end: true,
        });
    }
    bands
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolation_and_bands_on_a_hand_curve() {
        let f = [0.5, 1.0, 1.5, 2.0, 3.0, 4.0];
        let t = [1.1, 1.5, 3.0, 0.9, 1.1, 0.5];
        let s = summarize(&f, &t);
        assert_eq!(s.transmissibility_at_1hz, Some(1.5));
        assert!((s.transmissibility_at_2hz.unwrap() - 0.9).abs() < 1e-15);
        assert_eq!(s.transmissibility_at_4hz, Some(0.5));
        assert_eq!(s.below_one.len(), 2);
        let b = s.below_one[0];
        // 3.0 → 0.9 between 1.5 and 2.0 Hz crosses 1 at 1.5 + 0.5·2/2.1.
        assert!((b.from_hz - (1.5 + 0.5 * 2.0 / 2.1)).abs() < 1e-12);
        assert!((b.to_hz - 2.5).abs() < 1e-12);
        assert!(!b.from_is_grid_start && !b.to_is_grid_end);
        assert!(s.below_one[1].to_is_grid_end);
        assert_eq!(s.below_one[1].to_hz, 4.0);
        assert_eq!(interpolate(&[(1.0, 2.0), (2.0, 3.0)], 5.0), None);
    }

    #[test]
    fn a_subharmonic_peak_is_not_the_resonance() {
        // A driven peak of 3.0 at 1.5 Hz, and a higher T (4.0) at 3 Hz where the
        // response is a 1/3 subharmonic (as the heavy car's law-2 sweep found).
        let f = [0.5, 1.0, 1.5, 2.0, 3.0, 3.5, 4.0];
        let t = [1.1, 1.5, 3.0, 0.9, 4.0, 3.5, 0.5];
        let r = [
            Some(1.0),
            Some(1.0),
            Some(1.0),
            Some(1.0),
            Some(0.333),
            Some(0.5),
            None,
        ];
        let s = summarize_response(&f, &t, &r);
        let all = summarize(&f, &t);
        // Without the ratios, the subharmonic point (refined by its neighbours) is the peak.
        assert!(all.peak_transmissibility.unwrap() >= 4.0);
        // The driven curve's interior maximum at 1.5 Hz, refined by its neighbours.
        assert!(s.peak_transmissibility.unwrap() >= 3.0);
        assert!(s.peak_transmissibility.unwrap() < 4.0);
        assert!((1.0..2.0).contains(&s.resonance_hz.unwrap()));
        assert_eq!(s.subharmonic.len(), 1);
        let b = s.subharmonic[0];
        assert_eq!((b.from_hz, b.to_hz, b.points), (3.0, 3.5, 2));
        assert_eq!((b.ratio_min, b.ratio_max), (0.333, 0.5));
        assert_eq!(b.peak_transmissibility, 4.0);
        assert!(all.subharmonic.is_empty());
    }
}
