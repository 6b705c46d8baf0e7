//! Dormand–Prince 5(4): an embedded explicit Runge–Kutta pair with step-size
//! control and a fourth-order dense output.
//!
//! One engine ([`Dopri5`]) runs a [`ButcherTableau`] given as data. The step is
//! accepted when the scaled error norm (Hairer, Nørsett & Wanner, *Solving ODEs I*,
//! §II.4, Eq. 4.11)
//!
//! ```text
//! err = sqrt( 1/N Σ ( eᵢ / (atol + rtol · max(|y₀ᵢ|, |y₁ᵢ|)) )² ),   e = h Σ (bⱼ − b̂ⱼ) kⱼ
//! ```
//!
//! is ≤ 1; the next step follows the PI controller of Hairer's `dopri5.f`
//! (`h_new = h · err^(−α) · err_old^β / safety`, α = 0.2 − 0.75 β, β = 0.04,
//! bounded to [0.2, 10]).
//!
//! Written by hand rather than taken from a crate: the event locator needs the
//! stage derivatives and the dense output of the *last accepted step* between steps
//! (to root-find on it and to cut a step back), and the quarter car fixes its
//! discrete mode for a whole step; the ODE crates we know (`ode_solvers`,
//! `diffsol`) either hide the dense output behind their own event loop or solve on
//! heap vectors, and the RHS here is five equations, so stack arrays keep the inner
//! loop free of allocation.

use super::{Integrator, OdeSystem};
use crate::error::SimError;

/// An explicit Runge–Kutta pair as data: `a`, `b`, `c`, the embedded weights, and
/// the dense-output weights.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ButcherTableau<const S: usize> {
    /// Name of the method.
    pub name: &'static str,
    /// Where the coefficients come from.
    pub reference: &'static str,
    /// Stage coefficients `a[i][j]`, `j < i`.
    pub a: [[f64; S]; S],
    /// Weights of the propagated solution.
    pub b: [f64; S],
    /// Error weights `b − b̂` (the propagated minus the embedded solution).
    pub e: [f64; S],
    /// Nodes.
    pub c: [f64; S],
    /// Order of the propagated solution (the exponent of the step control is 1/(order)).
    pub order: u32,
    /// Whether the last stage is the derivative at the step's end (FSAL).
    pub fsal: bool,
    /// Dense-output weights `d` of Hairer's `contd5` (Shampine 1986), for the
    /// fifth coefficient of the interpolant.
    pub dense: [f64; S],
}

/// Dormand & Prince (1980), "A family of embedded Runge–Kutta formulae",
/// J. Comput. Appl. Math. 6, 19–26; as tabulated in Hairer, Nørsett & Wanner,
/// *Solving ODEs I* (2nd ed.), Table II.5.2; dense output from Hairer's `dopri5.f`
/// (coefficients `d1…d7`, after Shampine 1986).
pub const DORMAND_PRINCE_54: ButcherTableau<7> = ButcherTableau {
    name: "Dormand–Prince 5(4)",
    reference:
        "Dormand & Prince 1980; Hairer–Nørsett–Wanner I, Table II.5.2; dopri5.f dense output",
    a: [
        [0.0; 7],
        [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0, 0.0],
        [
            19372.0 / 6561.0,
            -25360.0 / 2187.0,
            64448.0 / 6561.0,
            -212.0 / 729.0,
            0.0,
            0.0,
            0.0,
        ],
        [
            9017.0 / 3168.0,
            -355.0 / 33.0,
            46732.0 / 5247.0,
            49.0 / 176.0,
            -5103.0 / 18656.0,
            0.0,
            0.0,
        ],
        [
            35.0 / 384.0,
            0.0,
            500.0 / 1113.0,
            125.0 / 192.0,
            -2187.0 / 6784.0,
            11.0 / 84.0,
            0.0,
        ],
    ],
    b: [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
        0.0,
    ],
    e: [
        71.0 / 57600.0,
        0.0,
        -71.0 / 16695.0,
        71.0 / 1920.0,
        -17253.0 / 339200.0,
        22.0 / 525.0,
        -1.0 / 40.0,
    ],
    c: [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0],
    order: 5,
    fsal: true,
    dense: [
        -12715105075.0 / 11282082432.0,
        0.0,
        87487479700.0 / 32700410799.0,
        -10690763975.0 / 1880347072.0,
        701980252875.0 / 199316789632.0,
        -1453857185.0 / 822651844.0,
        69997945.0 / 29380423.0,
    ],
};

/// Counters of an adaptive run (pinned in tests so that a silent change in the
/// step control shows).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct SolverStats {
    /// Accepted steps.
    pub accepted_steps: u64,
    /// Rejected steps (error too large).
    pub rejected_steps: u64,
    /// Right-hand-side evaluations.
    pub rhs_evaluations: u64,
}

/// Tolerances and step bounds of [`Dopri5`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepControl {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance (in the state's own units).
    pub atol: f64,
    /// Largest step (s).
    pub max_step_s: f64,
    /// Below this step the run fails with [`SimError::StepSizeTooSmall`] (s).
    pub min_step_s: f64,
    /// First trial step (s).
    pub initial_step_s: f64,
}

impl Default for StepControl {
    fn default() -> Self {
        Self {
            rtol: 1e-5,
            atol: 1e-8,
            max_step_s: 0.05,
            min_step_s: 1e-14,
            initial_step_s: 1e-4,
        }
    }
}

// PI step control of dopri5.f.
const SAFETY: f64 = 0.9;
const BETA: f64 = 0.04;
const FAC_MIN: f64 = 0.2;
const FAC_MAX: f64 = 10.0;

/// The Dormand–Prince engine: one accepted step at a time, keeping the dense
/// output of the last one.
#[derive(Debug, Clone)]
pub struct Dopri5<const N: usize> {
    /// The method.
    pub tableau: &'static ButcherTableau<7>,
    /// Tolerances and step bounds.
    pub control: StepControl,
    /// Counters.
    pub stats: SolverStats,
    h: f64,
    err_old: f64,
    k: [[f64; N]; 7],
    fsal_valid: bool,
    /// Dense output of the last accepted step: `t₀`, `h`, and its five coefficients.
    t0: f64,
    h_last: f64,
    cont: [[f64; N]; 5],
    /// Slots the system uses ([`OdeSystem::dimension`]), set at each step.
    dim: usize,
}

impl<const N: usize> Dopri5<N> {
    /// Dormand–Prince 5(4) with these tolerances.
    pub fn new(control: StepControl) -> Self {
        Self {
            tableau: &DORMAND_PRINCE_54,
            control,
            stats: SolverStats::default(),
            h: control.initial_step_s,
            err_old: 1e-4,
            k: [[0.0; N]; 7],
            fsal_valid: false,
            t0: 0.0,
            h_last: 0.0,
            cont: [[0.0; N]; 5],
            dim: N,
        }
    }

    /// Forgets the derivative carried over from the last step (after the system's
    /// mode changed, or the state was set from outside). The step size is kept.
    pub fn restart(&mut self) {
        self.fsal_valid = false;
    }

    /// The step the controller proposes next (s).
    pub fn proposed_step_s(&self) -> f64 {
        self.h
    }

    /// Start and length of the last accepted step.
    pub fn last_step(&self) -> (f64, f64) {
        (self.t0, self.h_last)
    }

    /// The derivative at the end of the last accepted step (FSAL stage).
    pub fn last_derivative(&self) -> &[f64; N] {
        &self.k[6]
    }

    /// Takes one accepted step from `(t, y)`, no longer than `h_limit`, writing the
    /// new state to `y_new`; returns the step taken. Rejected trials are retried with
    /// a smaller step. The dense output then covers `[t, t + h]`.
    #[inline]
    pub fn step_from<S: OdeSystem<N>>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &[f64; N],
        h_limit: f64,
        y_new: &mut [f64; N],
    ) -> Result<f64, SimError> {
        let tab = self.tableau;
        let n = sys.dimension().min(N);
        self.dim = n;
        if !self.fsal_valid {
            sys.rhs(t, y, &mut self.k[0])?;
            self.stats.rhs_evaluations += 1;
            self.fsal_valid = true;
        }
        let mut reject = false;
        loop {
            let h = self.h.min(h_limit).min(self.control.max_step_s);
            if h < self.control.min_step_s || !h.is_finite() {
                return Err(SimError::StepSizeTooSmall {
                    time_s: t,
                    step_s: h,
                });
            }
            let mut tmp = [0.0; N];
            let mut failed = None;
            for s in 1..7 {
                for i in 0..n {
                    let mut acc = 0.0;
                    for j in 0..s {
                        acc += tab.a[s][j] * self.k[j][i];
                    }
                    tmp[i] = y[i] + h * acc;
                }
                self.stats.rhs_evaluations += 1;
                if let Err(e) = sys.rhs(t + tab.c[s] * h, &tmp, &mut self.k[s]) {
                    failed = Some(e);
                    break;
                }
            }
            if let Some(e) = failed {
                // A trial stage left the model's domain (an air mass ≤ 0, say): reject
                // and retry smaller; the error stands only if no step is small enough.
                if h / 4.0 < self.control.min_step_s {
                    return Err(e);
                }
                self.stats.rejected_steps += 1;
                reject = true;
                self.h = h / 4.0;
                continue;
            }
            // FSAL: stage 7 is evaluated at y₁ = tmp of the last stage (a[6] = b).
            *y_new = tmp;
            let mut sum = 0.0;
            // Summed over the used slots only, in order: the same bits as a system of
            // exactly that size.
            for i in 0..n {
                let mut e = 0.0;
                for j in 0..7 {
                    e += tab.e[j] * self.k[j][i];
                }
                let sk = self.control.atol + self.control.rtol * y[i].abs().max(y_new[i].abs());
                let r = h * e / sk;
                sum += r * r;
            }
            let err = (sum / n as f64).sqrt();
            let expo = 1.0 / tab.order as f64 - 0.75 * BETA;
            if err <= 1.0 && err.is_finite() {
                let fac = (err.powf(expo) / self.err_old.powf(BETA) / SAFETY)
                    .clamp(1.0 / FAC_MAX, 1.0 / FAC_MIN);
                let mut h_new = h / fac;
                if reject {
                    h_new = h_new.min(h);
                }
                self.err_old = err.max(1e-4);
                self.store_dense(t, h, y, y_new);
                self.k[0] = self.k[6];
                self.h = h_new;
                self.stats.accepted_steps += 1;
                return Ok(h);
            }
            self.stats.rejected_steps += 1;
            reject = true;
            let fac = if err.is_finite() {
                (err.powf(expo) / SAFETY).min(1.0 / FAC_MIN)
            } else {
                1.0 / FAC_MIN
            };
            self.h = h / fac;
        }
    }

    /// Hairer's `dopri5.f` continuous output: with θ = (t − t₀)/h,
    /// `y(θ) = r₁ + θ (r₂ + (1−θ)(r₃ + θ (r₄ + (1−θ) r₅)))`.
    fn store_dense(&mut self, t: f64, h: f64, y0: &[f64; N], y1: &[f64; N]) {
        let d = self.tableau.dense;
        for i in 0..self.dim.min(N) {
            let dy = y1[i] - y0[i];
            let bspl = h * self.k[0][i] - dy;
            self.cont[0][i] = y0[i];
            self.cont[1][i] = dy;
            self.cont[2][i] = bspl;
            self.cont[3][i] = dy - h * self.k[6][i] - bspl;
            let acc: f64 = d.iter().zip(&self.k).map(|(dj, kj)| dj * kj[i]).sum();
            self.cont[4][i] = h * acc;
        }
        self.t0 = t;
        self.h_last = h;
    }

    /// The dense output of the last accepted step at `t` (fourth order inside it).
    #[inline]
    pub fn interpolate(&self, t: f64, out: &mut [f64; N]) {
        let th = (t - self.t0) / self.h_last;
        let th1 = 1.0 - th;
        let c = &self.cont;
        for i in 0..self.dim.min(N) {
            out[i] = c[0][i] + th * (c[1][i] + th1 * (c[2][i] + th * (c[3][i] + th1 * c[4][i])));
        }
    }

    /// One component of the dense output at `t`.
    #[inline]
    pub fn interpolate_component(&self, t: f64, i: usize) -> f64 {
        let th = (t - self.t0) / self.h_last;
        let th1 = 1.0 - th;
        let c = &self.cont;
        c[0][i] + th * (c[1][i] + th1 * (c[2][i] + th * (c[3][i] + th1 * c[4][i])))
    }
}

impl<const N: usize> Integrator<N> for Dopri5<N> {
    fn start<S: OdeSystem<N>>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &[f64; N],
        dydt: &mut [f64; N],
    ) -> Result<(), SimError> {
        self.reset();
        sys.rhs(t, y, &mut self.k[0])?;
        self.stats.rhs_evaluations += 1;
        self.fsal_valid = true;
        *dydt = self.k[0];
        Ok(())
    }

    fn reset(&mut self) {
        self.fsal_valid = false;
        self.h = self.control.initial_step_s;
        self.err_old = 1e-4;
    }

    fn step<S: OdeSystem<N>>(
        &mut self,
        sys: &mut S,
        t: &mut f64,
        y: &mut [f64; N],
        dydt: &mut [f64; N],
    ) -> Result<(), SimError> {
        let mut y_new = [0.0; N];
        let h = self.step_from(sys, *t, y, f64::INFINITY, &mut y_new)?;
        *t += h;
        *y = y_new;
        *dydt = self.k[6];
        Ok(())
    }

    fn evaluations_per_step(&self) -> usize {
        6
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// y'' = −y as a first-order system: y = (cos t, −sin t).
    struct Oscillator;
    impl OdeSystem<2> for Oscillator {
        fn rhs(&mut self, _t: f64, y: &[f64; 2], d: &mut [f64; 2]) -> Result<(), SimError> {
            d[0] = y[1];
            d[1] = -y[0];
            Ok(())
        }
    }

    #[test]
    fn tableau_is_consistent() {
        let t = DORMAND_PRINCE_54;
        for s in 0..7 {
            let row: f64 = t.a[s].iter().sum();
            assert!((row - t.c[s]).abs() < 1e-15, "row {s}");
        }
        assert!((t.b.iter().sum::<f64>() - 1.0).abs() < 1e-15);
        assert!(t.e.iter().sum::<f64>().abs() < 1e-15);
        // Fifth-order condition Σ bᵢ cᵢ⁴ = 1/5.
        let q: f64 = (0..7).map(|i| t.b[i] * t.c[i].powi(4)).sum();
        assert!((q - 0.2).abs() < 1e-15);
    }

    #[test]
    fn meets_its_tolerance_and_the_dense_output_is_accurate() {
        for rtol in [1e-6, 1e-9] {
            let mut s = Dopri5::<2>::new(StepControl {
                rtol,
                atol: rtol,
                max_step_s: 1.0,
                ..StepControl::default()
            });
            let (mut t, mut y) = (0.0, [1.0, 0.0]);
            let mut worst_dense = 0.0f64;
            while t < 10.0 {
                let mut y1 = [0.0; 2];
                let h = s
                    .step_from(&mut Oscillator, t, &y, 10.0 - t, &mut y1)
                    .unwrap();
                let mid = t + 0.37 * h;
                let mut ym = [0.0; 2];
                s.interpolate(mid, &mut ym);
                worst_dense = worst_dense.max((ym[0] - mid.cos()).abs());
                t += h;
                y = y1;
            }
            let err = (y[0] - 10f64.cos()).abs();
            assert!(err < 50.0 * rtol, "rtol {rtol}: error {err}");
            assert!(
                worst_dense < 50.0 * rtol,
                "rtol {rtol}: dense {worst_dense}"
            );
        }
    }
}
