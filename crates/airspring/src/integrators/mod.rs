//! Time integrators behind one trait.
//!
//! An [`OdeSystem`] gives `dy/dt`; an [`Integrator`] advances `(t, y)` by one
//! step. Driving (runs, sweeps, fits) is built on `step` elsewhere.
//!
//! - [`thesis`]: the thesis program's fixed-step predictor–corrector (thesis mode);
//! - [`rk4`]: classic RK4 at a fixed step;
//! - [`dopri`]: Dormand–Prince 5(4) with step-size control and dense output, which
//!   [`crate::hybrid`] drives with located events;
//! - [`events`]: root-finding of a switching function on a step's dense output.

use serde::{Deserialize, Serialize};

use crate::error::SimError;

pub mod dopri;
pub mod events;
pub mod rk4;
pub mod thesis;

pub use dopri::{ButcherTableau, Dopri5, SolverStats, StepControl, DORMAND_PRINCE_54};
pub use rk4::Rk4;
pub use thesis::{PcCoefficients, ThesisIntegrator, THESIS_COEFFICIENTS};

/// A first-order system `dy/dt = f(t, y)` of `N` equations.
///
/// `rhs` takes `&mut self` because the thesis program's right-hand side keeps
/// one piece of memory (the lagged spring pressure); a physical system ignores it.
pub trait OdeSystem<const N: usize> {
    /// Writes `f(t, y)` into `dydt`.
    fn rhs(&mut self, t: f64, y: &[f64; N], dydt: &mut [f64; N]) -> Result<(), SimError>;
}

/// A one-step-at-a-time integrator.
pub trait Integrator<const N: usize> {
    /// Prepares for a run starting at `(t, y)`; `dydt` receives `f(t, y)`.
    fn start<S: OdeSystem<N>>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &[f64; N],
        dydt: &mut [f64; N],
    ) -> Result<(), SimError> {
        self.reset();
        sys.rhs(t, y, dydt)
    }

    /// Forgets all history (a multistep method starts again).
    fn reset(&mut self) {}

    /// Advances `t` and `y` by one step. On return `dydt` holds the derivative of the
    /// *last evaluation* made, and [`Self::last_evaluation_at_end`] says whether that
    /// was at the new `(t, y)`.
    fn step<S: OdeSystem<N>>(
        &mut self,
        sys: &mut S,
        t: &mut f64,
        y: &mut [f64; N],
        dydt: &mut [f64; N],
    ) -> Result<(), SimError>;

    /// Whether the last evaluation of a step is at the step's end point.
    fn last_evaluation_at_end(&self) -> bool {
        true
    }

    /// Right-hand-side evaluations per step (for statistics).
    fn evaluations_per_step(&self) -> usize;
}

/// The integrators by name, for configs and the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum IntegratorKind {
    /// The thesis program's: three Runge–Kutta–Gill steps, then its predictor and
    /// the Adams–Moulton corrector at a fixed step (`dnode`).
    #[default]
    Thesis,
    /// Classic fourth-order Runge–Kutta at a fixed step.
    Rk4,
    /// Dormand–Prince 5(4) with step-size control (`rtol`, `atol`), the orifice and
    /// flow modes switched at located events, the dead band's sliding motion
    /// integrated exactly, and a stop at steady state.
    Adaptive,
}

impl IntegratorKind {
    /// The name used on the command line and in configs.
    pub fn name(self) -> &'static str {
        match self {
            IntegratorKind::Thesis => "thesis",
            IntegratorKind::Rk4 => "rk4",
            IntegratorKind::Adaptive => "adaptive",
        }
    }
}
