//! Time integrators behind one trait.
//!
//! An [`OdeSystem`] gives `dy/dt`; an [`Integrator`] advances `(t, y)` by one
//! step. Driving (runs, sweeps, fits) is built on `step` elsewhere.
//!
//! - [`thesis`]: the thesis program's fixed-step predictor–corrector (thesis mode);
//! - [`rk4`]: classic RK4 at a fixed step;
//! - [`dopri`]: Dormand–Prince 5(4) with step-size control and dense output, which
//!   the adaptive driver ([`crate::run`]) runs with located events;
//! - [`events`]: root-finding of a switching function on a step's dense output.

use crate::error::SimError;

/// The loop width for systems of at most this many slots: fixed at compile time,
/// so the loop over a small system's slots is unrolled and vectorised like one
/// over a plain array of its size (the slots past its dimension are 0 and stay 0).
pub(crate) const SMALL: usize = 8;

/// `for $i in` the used slots of a `$dim`-slot system in `[f64; $n]` arrays: over
/// [`SMALL`] lanes when it fits, else over all `$n`.
macro_rules! for_slots {
    ($dim:expr, $n:expr, $i:ident => $body:block) => {
        if $dim <= $crate::integrators::SMALL {
            for $i in 0..$crate::integrators::SMALL.min($n) $body
        } else {
            for $i in 0..$n $body
        }
    };
}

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

    /// How many of the `N` slots the system uses (its first ones): integrators
    /// advance only those and count only them in their error norms, so a model
    /// with room for optional states pays only for the ones it has.
    #[inline]
    fn dimension(&self) -> usize {
        N
    }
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
