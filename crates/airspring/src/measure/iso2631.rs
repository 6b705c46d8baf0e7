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
//! f6 = 3.35 Hz, Q6 = 0.91. (Four complex products: a complex-number crate is not
//! worth it for them.)

use std::f64::consts::{SQRT_2, TAU};

/// ISO 2631-1 Wk: f1 (Hz), band limiting, high pass.
pub const WK_F1_HZ: f64 = 0.4;
/// f2 (Hz), band limiting, low pass.
pub const WK_F2_HZ: f64 = 100.0;
/// f3 = f4 (Hz), acceleration–velocity transition.
pub const WK_F3_HZ: f64 = 12.5;
/// Q4 of the transition.
pub const WK_Q4: f64 = 0.63;
/// f5 (Hz), upward step.
pub const WK_F5_HZ: f64 = 2.37;
/// Q5 of the upward step.
pub const WK_Q5: f64 = 0.91;
/// f6 (Hz), upward step.
pub const WK_F6_HZ: f64 = 3.35;
/// Q6 of the upward step.
pub const WK_Q6: f64 = 0.91;

#[derive(Clone, Copy)]
struct C(f64, f64);

impl C {
    fn mul(self, o: C) -> C {
        C(self.0 * o.0 - self.1 * o.1, self.0 * o.1 + self.1 * o.0)
    }
    fn div(self, o: C) -> C {
        let d = o.0 * o.0 + o.1 * o.1;
        C(
            (self.0 * o.0 + self.1 * o.1) / d,
            (self.1 * o.0 - self.0 * o.1) / d,
        )
    }
    fn abs(self) -> f64 {
        self.0.hypot(self.1)
    }
}

/// `a s² + b s + c` at `s = jω`.
fn quadratic(a: f64, b: f64, c: f64, omega: f64) -> C {
    C(c - a * omega * omega, b * omega)
}

/// |Wk(f)|, the weight of a vertical acceleration at frequency `f_hz` (Hz).
pub fn wk_magnitude(f_hz: f64) -> f64 {
    let w = TAU * f_hz;
    let (w1, w2, w3, w5, w6) = (
        TAU * WK_F1_HZ,
        TAU * WK_F2_HZ,
        TAU * WK_F3_HZ,
        TAU * WK_F5_HZ,
        TAU * WK_F6_HZ,
    );
    let w4 = w3;
    let h_h = quadratic(1.0, 0.0, 0.0, w).div(quadratic(1.0, SQRT_2 * w1, w1 * w1, w));
    let h_l = quadratic(0.0, 0.0, w2 * w2, w).div(quadratic(1.0, SQRT_2 * w2, w2 * w2, w));
    let h_t = quadratic(0.0, 1.0 / w3, 1.0, w).div(quadratic(
        1.0 / (w4 * w4),
        1.0 / (WK_Q4 * w4),
        1.0,
        w,
    ));
    let h_s = quadratic(1.0 / (w5 * w5), 1.0 / (WK_Q5 * w5), 1.0, w).div(quadratic(
        1.0 / (w6 * w6),
        1.0 / (WK_Q6 * w6),
        1.0,
        w,
    ));
    h_h.mul(h_l).mul(h_t).mul(h_s).abs() * (w5 / w6).powi(2)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The standard's table of |Wk| at the third-octave centres (docs/STANDARDS.md).
    const TABLE: [(f64, f64); 23] = [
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

    #[test]
    fn the_transfer_functions_give_the_standards_table() {
        // The table is the weighting at the nominal third-octave frequencies rounded
        // to 3 decimals, and the nominal centres (0.63, 1.25, 3.15 Hz …) are themselves
        // rounded from 10^(n/10), which moves the weight by up to ~0.5% where it is
        // steep (2–5 Hz). Observed: 0.28% at most.
        let mut worst = 0.0f64;
        for (f, w) in TABLE {
            let got = wk_magnitude(f);
            let rel = (got / w - 1.0).abs();
            worst = worst.max(rel);
            assert!(rel < 5e-3, "{f} Hz: {got:.4} vs the table's {w}");
        }
        eprintln!("largest relative difference from the table: {worst:.2e}");
    }
}
