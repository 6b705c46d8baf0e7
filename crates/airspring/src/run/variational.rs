//! The flow map `Φ_τ(x₀)` of the adaptive hybrid model and its Jacobian
//! `∂Φ_τ/∂x₀`, for the shooting method ([`crate::analysis::orbits`]; MODEL.md
//! "Periodic orbits: variational equations and saltation matrices").
//!
//! The trajectory is the adaptive driver's own ([`AdaptiveRun`], events located).
//! Along each accepted step, in the mode the step ran in, the sensitivity matrix
//! obeys the variational equation `Ẏ = A(t) Y`, `A = ∂f/∂x` at the trajectory's
//! dense output; at each located event it is multiplied by the event's saltation
//! matrix ([`crate::model::saltation`]). `A` is the right-hand side's Jacobian by
//! central differences in the fixed mode (the mode's right-hand side is smooth;
//! differencing the right-hand side, not the flow map, keeps the events out of
//! it), and `Ẏ = AY` is integrated by classical RK4 on substeps no longer than
//! [`VARIATIONAL_STEP_RATE`] over the model's fastest rate. Written by hand: no
//! crate integrates a matrix ODE on another integrator's dense output.

use nalgebra::DMatrix;

use super::adaptive::{AdaptiveRun, AdaptiveSettings};
use super::record::NoRecording;
use crate::error::SimError;
use crate::integrators::events::locate_sign_change;
use crate::integrators::{Dopri5, StepControl};
use crate::model::hybrid::MAX_EVENTS;
use crate::model::saltation::{saltation_matrix, Grazing};
use crate::model::HybridSystem;
use crate::params::Parameters;
use crate::physics::state::slot;
use crate::physics::time_scales::fastest_rate;
use crate::physics::{State, STATE_CAPACITY};

/// `h ρ` of the variational equation's RK4 substeps, ρ the model's fastest rate:
/// RK4's local error `(hρ)⁵/120` is then below 1e-7 of the fastest mode's share.
pub const VARIATIONAL_STEP_RATE: f64 = 0.1;

/// How the flow map is integrated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlowMapOptions {
    /// Relative tolerance of the trajectory.
    pub rtol: f64,
    /// Absolute tolerance of the trajectory.
    pub atol: f64,
    /// Whether to integrate the Jacobian too.
    pub jacobian: bool,
}

impl Default for FlowMapOptions {
    /// rtol 1e-10, atol 1e-13 (the shooting method's Newton converges to about the
    /// trajectory's accuracy), with the Jacobian.
    fn default() -> Self {
        Self {
            rtol: 1e-10,
            atol: 1e-13,
            jacobian: true,
        }
    }
}

/// What the flow map gives.
#[derive(Debug, Clone, PartialEq)]
pub struct FlowMap {
    /// `Φ_τ(x₀)`.
    pub state: State,
    /// `∂Φ_τ/∂x₀` (`dimension × dimension`), if asked for.
    pub jacobian: Option<DMatrix<f64>>,
    /// Located events along the way.
    pub events: u64,
    /// Smallest and largest `x_s` along the way (m), at located extremes.
    pub sprung_range_m: (f64, f64),
    /// Smallest and largest `x_t` along the way (m).
    pub tire_range_m: (f64, f64),
}

/// Why the flow map failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FlowMapError {
    /// The run itself failed.
    #[error(transparent)]
    Run(#[from] SimError),
    /// An event the Jacobian cannot cross.
    #[error(transparent)]
    Grazing(#[from] Grazing),
}

/// Integrates `system` from `x0` at `t = 0` for `duration_s`, starting in the mode
/// it chooses for `x0` ([`HybridSystem::choose_initial_mode`]), and with
/// `options.jacobian` its Jacobian. `params` gives the run's other settings (its
/// model's fastest rate, the stroke).
pub fn flow_map<S: HybridSystem + Clone>(
    params: &Parameters,
    system: S,
    x0: &State,
    duration_s: f64,
    options: &FlowMapOptions,
) -> Result<FlowMap, FlowMapError> {
    let mut p = *params;
    p.run.start_time_s = 0.0;
    p.run.duration_s = duration_s;
    p.run.output_interval_s = duration_s;
    let settings = AdaptiveSettings {
        control: StepControl {
            rtol: options.rtol,
            atol: options.atol,
            ..StepControl::default()
        },
        steady_state_tolerance: 0.0,
        air_check_at_rows: false,
        ..AdaptiveSettings::of(&p)
    };
    let mut run = AdaptiveRun::start_from(&p, system, settings, *x0)?;
    let n = run.system.dimension();
    let rate = fastest_rate(&p).per_s;
    let mut y = options.jacobian.then(|| DMatrix::<f64>::identity(n, n));
    let mut ranges = Ranges::new(run.state());
    let mut events = 0;
    loop {
        let before = run.system.clone();
        let t0 = run.time_s();
        let outcome = run.step(&mut NoRecording)?;
        let t1 = run.time_s();
        ranges.observe_step(&run.integrator, t0, t1);
        if let Some(y) = &mut y {
            propagate(&before, &run.integrator, t0, t1, rate, y)?;
            if let Some(i) = run.last_event() {
                let mut before_event = State::default();
                run.integrator.interpolate(t1, &mut before_event.0);
                let s = event_saltation(&before, &run.system, t1, &before_event, run.state(), i)?;
                *y = s * &*y;
            }
        }
        if run.last_event().is_some() {
            events += 1;
        }
        if outcome.is_final() {
            break;
        }
    }
    Ok(FlowMap {
        state: *run.state(),
        jacobian: y,
        events,
        sprung_range_m: ranges.sprung,
        tire_range_m: ranges.tire,
    })
}

/// The saltation matrix of the event of function `index` at `t`: `f⁻` in the old
/// mode at the state before it, `f⁺` in the new mode at the state after it (put on a
/// sliding edge if it entered one), `∇g` and `∂g/∂t` by central differences.
fn event_saltation<S: HybridSystem>(
    before: &S,
    after: &S,
    t: f64,
    y_minus: &State,
    y_plus: &State,
    index: usize,
) -> Result<DMatrix<f64>, FlowMapError> {
    let n = before.dimension();
    let mut f_minus = State::default();
    before.evaluate(t, y_minus, &mut f_minus)?;
    let mut f_plus = State::default();
    after.evaluate(t, y_plus, &mut f_plus)?;
    let g_at = |t: f64, y: &State| -> Result<f64, SimError> {
        let mut g = [0.0; MAX_EVENTS];
        let mut side = [None; MAX_EVENTS];
        before.switching(t, y, &mut g, &mut side)?;
        Ok(g[index])
    };
    let mut grad = vec![0.0; n];
    for (j, gj) in grad.iter_mut().enumerate() {
        let e = difference_step(y_minus.0[j]);
        let (mut yp, mut ym) = (*y_minus, *y_minus);
        yp.0[j] += e;
        ym.0[j] -= e;
        *gj = (g_at(t, &yp)? - g_at(t, &ym)?) / (2.0 * e);
    }
    let et = 1e-7 * t.abs().max(1.0);
    let dg_dt = (g_at(t + et, y_minus)? - g_at(t - et, y_minus)?) / (2.0 * et);
    Ok(saltation_matrix(
        &f_minus.0[..n],
        &f_plus.0[..n],
        &grad,
        dg_dt,
        index,
        t,
    )?)
}

/// The central-difference step for a component of value `v`: `∛ε` of its size
/// (at least 1e-3 of its unit), the step that balances truncation and round-off.
fn difference_step(v: f64) -> f64 {
    6e-6 * v.abs().max(1e-3)
}

/// `A = ∂f/∂x` at `(t, x)` in `system`'s current mode, by central differences.
fn rhs_jacobian<S: HybridSystem>(
    system: &S,
    t: f64,
    x: &State,
    a: &mut DMatrix<f64>,
) -> Result<(), SimError> {
    let n = a.nrows();
    let (mut fp, mut fm) = (State::default(), State::default());
    for j in 0..n {
        let e = difference_step(x.0[j]);
        let (mut xp, mut xm) = (*x, *x);
        xp.0[j] += e;
        xm.0[j] -= e;
        system.evaluate(t, &xp, &mut fp)?;
        system.evaluate(t, &xm, &mut fm)?;
        for i in 0..n {
            a[(i, j)] = (fp.0[i] - fm.0[i]) / (2.0 * e);
        }
    }
    Ok(())
}

/// Advances `y` by `Ẏ = A(t) Y` over `[t0, t1]` of the last step's dense output.
fn propagate<S: HybridSystem>(
    system: &S,
    dense: &Dopri5<STATE_CAPACITY>,
    t0: f64,
    t1: f64,
    rate_per_s: f64,
    y: &mut DMatrix<f64>,
) -> Result<(), SimError> {
    let h_all = t1 - t0;
    if h_all <= 0.0 {
        return Ok(());
    }
    let n = y.nrows();
    let subs = ((h_all * rate_per_s / VARIATIONAL_STEP_RATE).ceil() as usize).max(1);
    let h = h_all / subs as f64;
    let mut a_start = DMatrix::zeros(n, n);
    let mut a_mid = DMatrix::zeros(n, n);
    let mut a_end = DMatrix::zeros(n, n);
    let at = |t: f64, a: &mut DMatrix<f64>| -> Result<(), SimError> {
        let mut x = State::default();
        dense.interpolate(t, &mut x.0);
        system.project(&mut x);
        rhs_jacobian(system, t, &x, a)
    };
    at(t0, &mut a_start)?;
    for k in 0..subs {
        let ta = t0 + k as f64 * h;
        let tb = if k + 1 == subs { t1 } else { ta + h };
        at(0.5 * (ta + tb), &mut a_mid)?;
        at(tb, &mut a_end)?;
        let k1 = &a_start * &*y;
        let k2 = &a_mid * (&*y + &k1 * (0.5 * h));
        let k3 = &a_mid * (&*y + &k2 * (0.5 * h));
        let k4 = &a_end * (&*y + &k3 * h);
        *y += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
        std::mem::swap(&mut a_start, &mut a_end);
    }
    Ok(())
}

/// Located extremes of `x_s` and `x_t`.
struct Ranges {
    sprung: (f64, f64),
    tire: (f64, f64),
}

impl Ranges {
    fn new(y: &State) -> Self {
        let (xs, xt) = (y.sprung_displacement_m(), y.tire_displacement_m());
        Self {
            sprung: (xs, xs),
            tire: (xt, xt),
        }
    }

    fn observe_step(&mut self, dense: &Dopri5<STATE_CAPACITY>, t0: f64, t1: f64) {
        use slot::{
            SPRUNG_DISPLACEMENT as XS, SPRUNG_VELOCITY as VS, TIRE_DISPLACEMENT as XT,
            TIRE_VELOCITY as VT,
        };
        if t1 <= t0 {
            return;
        }
        let at = |t: f64, i: usize| dense.interpolate_component(t, i);
        for (range, (x, v)) in [(&mut self.sprung, (XS, VS)), (&mut self.tire, (XT, VT))] {
            let mut widen = |value: f64| {
                range.0 = range.0.min(value);
                range.1 = range.1.max(value);
            };
            widen(at(t1, x));
            let (va, vb) = (at(t0, v), at(t1, v));
            if (va > 0.0) != (vb > 0.0) {
                let b = locate_sign_change(|t| at(t, v), t0, va, t1, vb, 1e-12);
                widen(at(b.after_s, x));
            }
        }
    }
}
