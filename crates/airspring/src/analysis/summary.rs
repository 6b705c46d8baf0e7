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
}

/// Summarises a curve given as frequencies (Hz, increasing) and transmissibilities.
pub fn summarize(frequency_hz: &[f64], transmissibility: &[f64]) -> CurveSummary {
    let pts: Vec<(f64, f64)> = frequency_hz
        .iter()
        .zip(transmissibility)
        .filter(|(f, t)| f.is_finite() && **f > 0.0 && t.is_finite())
        .map(|(&f, &t)| (f, t))
        .collect();
    let (resonance_hz, peak_transmissibility) = match resonance(&pts) {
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
}
