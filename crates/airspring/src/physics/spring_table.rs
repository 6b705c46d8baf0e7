//! Spring characteristics from data (MODEL.md "Spring characteristics"):
//! the table's V(h) and A_eff(h) interpolated by a monotone cubic.
//!
//! The interpolant is hand-written (no crate in the dependency set offers a
//! shape-preserving cubic): Fritsch–Carlson's piecewise-cubic Hermite with the
//! Fritsch–Butland harmonic-mean slopes (the PCHIP of SciPy and MATLAB),
//! which never overshoots the data, so a monotone V(h) stays monotone and
//! positive areas stay positive. Outside the table the values are held (the
//! table's ends are the stroke, as the thesis's `bagvol` clamps).

pub use crate::params::spring_table::{SpringTable, SpringTableRows, MAX_ROWS};

/// A monotone piecewise-cubic Hermite interpolant (PCHIP) of one column.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pchip {
    len: usize,
    x: [f64; MAX_ROWS],
    y: [f64; MAX_ROWS],
    slope: [f64; MAX_ROWS],
}

impl Pchip {
    /// The interpolant through `(x, y)` (x increasing, at least 2 points).
    pub fn new(x: &[f64], y: &[f64]) -> Self {
        let n = x.len().min(y.len()).min(MAX_ROWS);
        let mut p = Self {
            len: n,
            x: [0.0; MAX_ROWS],
            y: [0.0; MAX_ROWS],
            slope: [0.0; MAX_ROWS],
        };
        p.x[..n].copy_from_slice(&x[..n]);
        p.y[..n].copy_from_slice(&y[..n]);
        if n < 2 {
            return p;
        }
        let h = |k: usize| x[k + 1] - x[k];
        let d = |k: usize| (y[k + 1] - y[k]) / h(k);
        // Interior: the weighted harmonic mean of the neighbouring secants, 0 at an
        // extremum (Fritsch & Butland 1984), which keeps each piece monotone.
        for k in 1..n - 1 {
            let (d0, d1) = (d(k - 1), d(k));
            p.slope[k] = if d0 * d1 <= 0.0 {
                0.0
            } else {
                let (w1, w2) = (2.0 * h(k) + h(k - 1), h(k) + 2.0 * h(k - 1));
                (w1 + w2) / (w1 / d0 + w2 / d1)
            };
        }
        // Ends: the one-sided secant.
        p.slope[0] = d(0);
        p.slope[n - 1] = d(n - 2);
        p
    }

    /// The value and the derivative at `x` (held flat outside the data).
    #[inline]
    pub fn at(&self, x: f64) -> (f64, f64) {
        let n = self.len;
        if x <= self.x[0] || n < 2 {
            return (self.y[0], 0.0);
        }
        if x >= self.x[n - 1] {
            return (self.y[n - 1], 0.0);
        }
        // Few rows: a linear scan is as fast as bisection and branch-predictable.
        let mut k = 0;
        while k + 2 < n && x >= self.x[k + 1] {
            k += 1;
        }
        let h = self.x[k + 1] - self.x[k];
        let t = (x - self.x[k]) / h;
        let (t2, t3) = (t * t, t * t * t);
        let (y0, y1, m0, m1) = (
            self.y[k],
            self.y[k + 1],
            self.slope[k] * h,
            self.slope[k + 1] * h,
        );
        let value = (2.0 * t3 - 3.0 * t2 + 1.0) * y0
            + (t3 - 2.0 * t2 + t) * m0
            + (-2.0 * t3 + 3.0 * t2) * y1
            + (t3 - t2) * m1;
        let deriv = ((6.0 * t2 - 6.0 * t) * y0
            + (3.0 * t2 - 4.0 * t + 1.0) * m0
            + (-6.0 * t2 + 6.0 * t) * y1
            + (3.0 * t2 - 2.0 * t) * m1)
            / h;
        (value, deriv)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pchip_reproduces_the_data_and_a_line_and_does_not_overshoot() {
        let x = [0.0, 1.0, 2.0, 3.0, 4.0];
        let line: Vec<f64> = x.iter().map(|v| 2.0 * v + 1.0).collect();
        let p = Pchip::new(&x, &line);
        for v in [0.3, 1.7, 3.99] {
            let (y, dy) = p.at(v);
            assert!((y - (2.0 * v + 1.0)).abs() < 1e-12 && (dy - 2.0).abs() < 1e-12);
        }
        // A step-like monotone data set: the interpolant stays within it and monotone.
        let y = [0.0, 0.0, 1.0, 1.0, 1.0];
        let q = Pchip::new(&x, &y);
        let mut last = -1.0;
        for i in 0..=400 {
            let (v, _) = q.at(i as f64 * 0.01);
            assert!(
                (0.0..=1.0).contains(&v) && v >= last - 1e-15,
                "{v} at {}",
                i as f64 * 0.01
            );
            last = v;
        }
        for (k, xv) in x.iter().enumerate() {
            assert_eq!(q.at(*xv).0, y[k]);
        }
    }
}
