//! The thesis program's integrator (`dnode`: `INITA`, `PREDI`, `CORRT`; MODEL.md
//! "Integration (thesis code)").
//!
//! Three Runge–Kutta–Gill steps start it (Gill 1951, with the listing's
//! round-off-compensating accumulator `q`, which carries over between the three
//! steps); then each step predicts with the listing's four-value formula,
//! evaluates, corrects with Adams–Moulton 4 and evaluates again:
//!
//! ```text
//! y⁽ᵖ⁾ₙ₊₁ = Σ aᵢ yₙ₋ᵢ + h Σ bᵢ fₙ₋ᵢ          (PREDI)
//! yₙ₊₁   = yₙ + h (c₀ f⁽ᵖ⁾ₙ₊₁ + Σ cᵢ₊₁ fₙ₋ᵢ)    (CORRT)
//! ```
//!
//! Time advances as the listing's does (`x = x + h`, and `x = x + h/2` twice in
//! a Gill step), so the measurement sees the same step times.

use super::{Integrator, OdeSystem, SMALL};
use crate::error::SimError;

/// The coefficients of the thesis integrator, as data.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PcCoefficients {
    /// Gill's `A(k)` (listing `INITA`).
    pub gill_a: [f64; 4],
    /// Gill's `B(k)`.
    pub gill_b: [f64; 4],
    /// Gill's `C(k)`.
    pub gill_c: [f64; 4],
    /// Predictor weights of `yₙ, yₙ₋₁, yₙ₋₂, yₙ₋₃` (listing `PREDI`).
    pub predictor_y: [f64; 4],
    /// Predictor weights of `fₙ … fₙ₋₃`.
    pub predictor_f: [f64; 4],
    /// Corrector weights of `f⁽ᵖ⁾ₙ₊₁, fₙ, fₙ₋₁, fₙ₋₂` (listing `CORRT`).
    pub corrector_f: [f64; 4],
}

const SQRT_HALF: f64 = std::f64::consts::FRAC_1_SQRT_2;

/// The thesis integrator's coefficients: the predictor and corrector exactly as
/// the listing's `PREDI`/`CORRT` write their double-precision literals; Gill's
/// constants exact (`1 ∓ 1/√2`, 1/6, 1/3; MODEL.md).
///
/// Note the corrector's `.20833330d0`: MODEL.md quotes 0.20833333 (closer to 5/24),
/// but the golden runs match the listing's literal to 8e-13 and MODEL.md's to only
/// 1e-8 (`cargo run --example coef_variants`), so thesis mode keeps the listing's.
pub const THESIS_COEFFICIENTS: PcCoefficients = PcCoefficients {
    gill_a: [0.5, 1.0 - SQRT_HALF, 1.0 + SQRT_HALF, 1.0 / 6.0],
    gill_b: [1.0, 1.0 - SQRT_HALF, 1.0 + SQRT_HALF, 1.0 / 3.0],
    gill_c: [0.5, 1.0 - SQRT_HALF, 1.0 + SQRT_HALF, 0.5],
    predictor_y: [1.5476511, -1.8675052, 2.0172069, -0.6973528],
    predictor_f: [2.0022473, -2.0316877, 1.8186108, -0.71432005],
    corrector_f: [0.375, 0.79166667, -0.2083333, 0.041666667],
};

/// The thesis's fixed-step predictor–corrector with its Runge–Kutta–Gill start.
#[derive(Debug, Clone, PartialEq)]
pub struct ThesisIntegrator<const N: usize> {
    /// Step (s).
    pub step_s: f64,
    /// Coefficients (the listing's by default).
    pub coefficients: PcCoefficients,
    /// `yₙ, yₙ₋₁, yₙ₋₂, yₙ₋₃` (listing `VAR(2..5, ·)`), a ring: `yₙ₋ₖ` at `(newest + 4 − k) % 4`.
    y_hist: [[f64; N]; 4],
    /// `fₙ … fₙ₋₃` (listing `VAR(9..12, ·)`), the same ring.
    f_hist: [[f64; N]; 4],
    /// Where `yₙ` and `fₙ` are in the rings.
    newest: usize,
    /// Gill's accumulator (listing `VAR(6, ·)`).
    gill_q: [f64; N],
    /// Steps taken since the start (the first three are Gill steps).
    steps: usize,
    /// Slots the system uses ([`OdeSystem::dimension`]).
    dim: usize,
}

impl<const N: usize> ThesisIntegrator<N> {
    /// The thesis integrator at step `h` with the listing's coefficients.
    pub fn new(step_s: f64) -> Self {
        Self::with_coefficients(step_s, THESIS_COEFFICIENTS)
    }

    /// The same scheme with other coefficients (for studying the listing's literals).
    pub fn with_coefficients(step_s: f64, coefficients: PcCoefficients) -> Self {
        Self {
            step_s,
            coefficients,
            y_hist: [[0.0; N]; 4],
            f_hist: [[0.0; N]; 4],
            newest: 0,
            gill_q: [0.0; N],
            steps: 0,
            dim: N,
        }
    }

    fn push_history(&mut self, y: &[f64; N], f: &[f64; N]) {
        // A ring, so that a step copies one state in, not the whole history along.
        self.newest = (self.newest + 1) % 4;
        let w = if self.dim <= SMALL { SMALL.min(N) } else { N };
        self.y_hist[self.newest][..w].copy_from_slice(&y[..w]);
        self.f_hist[self.newest][..w].copy_from_slice(&f[..w]);
    }

    /// The slots of `yₙ₋ₖ`, `k = 0..3`, in the rings.
    #[inline]
    fn back(&self) -> [usize; 4] {
        let n = self.newest;
        [n, (n + 3) % 4, (n + 2) % 4, (n + 1) % 4]
    }

    /// One Runge–Kutta–Gill step (listing `INITA`, loop 403–407).
    fn gill_step<S: OdeSystem<N>>(
        &mut self,
        sys: &mut S,
        t: &mut f64,
        y: &mut [f64; N],
        f: &mut [f64; N],
    ) -> Result<(), SimError> {
        let h = self.step_s;
        let c = self.coefficients;
        for k in 0..4 {
            for_slots!(self.dim, N, i => {
                let ck = h * f[i];
                let r = c.gill_a[k] * ck - c.gill_b[k] * self.gill_q[i];
                y[i] += r;
                self.gill_q[i] += 3.0 * r - c.gill_c[k] * ck;
            });
            if k == 0 || k == 2 {
                *t += h / 2.0;
            }
            sys.rhs(*t, y, f)?;
        }
        Ok(())
    }

    /// One predictor–corrector step (listing `DODE` loop 510: PREDI, COMPD, CORRT, COMPD).
    fn pc_step<S: OdeSystem<N>>(
        &mut self,
        sys: &mut S,
        t: &mut f64,
        y: &mut [f64; N],
        f: &mut [f64; N],
    ) -> Result<(), SimError> {
        let h = self.step_s;
        let c = &self.coefficients;
        let [b0, b1, b2, b3] = self.back();
        let (yh, fh) = (&self.y_hist, &self.f_hist);
        *t += h;
        for_slots!(self.dim, N, i => {
            // Summed in the listing's order.
            y[i] = c.predictor_y[0] * yh[b0][i]
                + c.predictor_y[1] * yh[b1][i]
                + c.predictor_y[2] * yh[b2][i]
                + c.predictor_y[3] * yh[b3][i]
                + h * (c.predictor_f[0] * fh[b0][i]
                    + c.predictor_f[1] * fh[b1][i]
                    + c.predictor_f[2] * fh[b2][i]
                    + c.predictor_f[3] * fh[b3][i]);
        });
        sys.rhs(*t, y, f)?;
        for_slots!(self.dim, N, i => {
            y[i] = yh[b0][i]
                + h * (c.corrector_f[0] * f[i]
                    + c.corrector_f[1] * fh[b0][i]
                    + c.corrector_f[2] * fh[b1][i]
                    + c.corrector_f[3] * fh[b2][i]);
        });
        sys.rhs(*t, y, f)
    }
}

impl<const N: usize> Integrator<N> for ThesisIntegrator<N> {
    fn start<S: OdeSystem<N>>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &[f64; N],
        dydt: &mut [f64; N],
    ) -> Result<(), SimError> {
        self.reset();
        self.dim = sys.dimension().min(N);
        sys.rhs(t, y, dydt)?;
        self.push_history(y, dydt);
        Ok(())
    }

    fn reset(&mut self) {
        self.steps = 0;
        self.newest = 0;
        self.gill_q = [0.0; N];
        self.y_hist = [[0.0; N]; 4];
        self.f_hist = [[0.0; N]; 4];
    }

    fn step<S: OdeSystem<N>>(
        &mut self,
        sys: &mut S,
        t: &mut f64,
        y: &mut [f64; N],
        dydt: &mut [f64; N],
    ) -> Result<(), SimError> {
        if self.steps < 3 {
            self.gill_step(sys, t, y, dydt)?;
        } else {
            self.pc_step(sys, t, y, dydt)?;
        }
        self.steps += 1;
        self.push_history(y, dydt);
        Ok(())
    }

    fn evaluations_per_step(&self) -> usize {
        if self.steps <= 3 {
            4
        } else {
            2
        }
    }
}
