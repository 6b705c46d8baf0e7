//! Classic fourth-order Runge–Kutta at a fixed step (Kutta 1901; Hairer, Nørsett
//! & Wanner, *Solving ODEs I*, Table 1.2).

use super::{Integrator, OdeSystem};
use crate::error::SimError;

/// Classic RK4 with step `h`. Time advances as `t0 + n h`, so it does not drift.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rk4 {
    /// Step (s).
    pub step_s: f64,
    t0: f64,
    n: u64,
}

impl Rk4 {
    /// RK4 with a fixed step.
    pub fn new(step_s: f64) -> Self {
        Self {
            step_s,
            t0: 0.0,
            n: 0,
        }
    }
}

impl<const N: usize> Integrator<N> for Rk4 {
    fn start<S: OdeSystem<N>>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &[f64; N],
        dydt: &mut [f64; N],
    ) -> Result<(), SimError> {
        self.t0 = t;
        self.n = 0;
        sys.rhs(t, y, dydt)
    }

    fn step<S: OdeSystem<N>>(
        &mut self,
        sys: &mut S,
        t: &mut f64,
        y: &mut [f64; N],
        dydt: &mut [f64; N],
    ) -> Result<(), SimError> {
        let h = self.step_s;
        let n = sys.dimension().min(N);
        let mut k1 = [0.0; N];
        sys.rhs(*t, y, &mut k1)?;
        let mut tmp = [0.0; N];
        let mut k2 = [0.0; N];
        for i in 0..n {
            tmp[i] = y[i] + 0.5 * h * k1[i];
        }
        sys.rhs(*t + 0.5 * h, &tmp, &mut k2)?;
        let mut k3 = [0.0; N];
        for i in 0..n {
            tmp[i] = y[i] + 0.5 * h * k2[i];
        }
        sys.rhs(*t + 0.5 * h, &tmp, &mut k3)?;
        for i in 0..n {
            tmp[i] = y[i] + h * k3[i];
        }
        self.n += 1;
        let t_new = self.t0 + self.n as f64 * h;
        sys.rhs(t_new, &tmp, dydt)?;
        for i in 0..n {
            y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + dydt[i]);
        }
        *t = t_new;
        Ok(())
    }

    fn last_evaluation_at_end(&self) -> bool {
        false
    }

    fn evaluations_per_step(&self) -> usize {
        4
    }
}
