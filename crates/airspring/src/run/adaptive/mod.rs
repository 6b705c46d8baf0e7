//! The adaptive driver: Dormand–Prince 5(4) over a [`HybridSystem`] (the
//! [`crate::model::HybridCar`] or the [`crate::model::NetworkCar`]), with every
//! switch of its mode located as an event (issue 5), the terrain's breakpoints
//! met exactly, the measurement taken on the dense output, and a stop once a
//! periodic input's response repeats.
//!
//! A step that crosses a switching function is cut back to its first sign change
//! (root-finding on the dense output to [`EVENT_TOLERANCE_S`]); the mode is
//! re-chosen on the far side and integration restarts there.

mod measure;

use super::checks::{check_finite, AirDrift, StrokeWatch};
use super::record::{EventCounts, Recorder, RunReport, StepOutcome};
use crate::error::SimError;
use crate::excitation::Terrain;
use crate::integrators::events::locate_sign_change;
use crate::integrators::{Dopri5, StepControl};
use crate::limits::{MAX_ADAPTIVE_STEPS, MAX_EVENTS as MAX_EVENT_COUNT};
use crate::measure::steady_state::STATE_TESTED;
use crate::measure::{Crossings, CycleDetector, SpanExtremes};
use crate::model::hybrid::{Switched, MAX_EVENTS};
use crate::model::HybridSystem;
use crate::params::Parameters;
use crate::physics::time_scales::{fastest_rate, Rate};
use crate::physics::{State, STATE_CAPACITY};

/// Events are located to this width in time (s).
pub const EVENT_TOLERANCE_S: f64 = 1e-12;

/// The air balance is checked at output rows at least this far apart (s): the
/// thesis's output interval, so a run at the default interval checks every row.
pub const AIR_CHECK_INTERVAL_S: f64 = 0.01;

/// Points at which the switching functions are looked at through a step when a
/// unilateral tire's contact force is among them.
const CONTACT_SCAN: usize = 8;

/// The settings of an adaptive run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AdaptiveSettings {
    /// Tolerances and step bounds.
    pub control: StepControl,
    /// Relative tolerance of the steady-state test; 0 runs to the time cap.
    pub steady_state_tolerance: f64,
    /// Accepted steps at most ([`MAX_ADAPTIVE_STEPS`] by default): the run stops
    /// with [`SimError::TooManySteps`] when it would take more.
    pub max_steps: u64,
    /// Fewest driving periods before the response may be found steady
    /// ([`CycleDetector::DEFAULT_MIN_CYCLES`] from rest; a warm start, already near
    /// its cycle, needs only the periods the comparison itself takes).
    pub min_cycles: u64,
    /// Whether the air balance is checked along the run (at output rows
    /// [`AIR_CHECK_INTERVAL_S`] apart) or only at its end: a study that reports no
    /// air balance (a sweep point) spares the check's four powers a row.
    pub air_check_at_rows: bool,
    /// Whether the response may also be found steady by its state repeating at a
    /// period end ([`CycleDetector::with_state_test`]): one period for a run started
    /// on its cycle (a continuation's warm start), where the extremes' comparison
    /// takes three. Off by default.
    pub state_test: bool,
    /// The longest cycle the steady-state test looks for, in driving periods
    /// ([`CycleDetector::max_multiple`]; `solver.max_period_multiple`).
    pub max_period_multiple: usize,
}

impl AdaptiveSettings {
    /// The settings a parameter set names.
    pub fn of(p: &Parameters) -> Self {
        Self {
            control: StepControl {
                rtol: p.solver.rtol,
                atol: p.solver.atol,
                ..StepControl::default()
            },
            // A load step or the levelling valve changes the response after it may
            // look periodic (the delay holds the valve for seconds): such a run goes
            // to its full duration, measured from the settle time on.
            steady_state_tolerance: if p.levelling.enabled || p.vehicle.has_load_step() {
                0.0
            } else {
                p.solver.steady_state_tolerance
            },
            max_steps: MAX_ADAPTIVE_STEPS,
            min_cycles: CycleDetector::DEFAULT_MIN_CYCLES,
            air_check_at_rows: true,
            state_test: false,
            max_period_multiple: usize::from(p.solver.max_period_multiple),
        }
    }
}

/// A collapsed step ([`SimError::StepSizeTooSmall`]) said with the model's fastest
/// motion and its parameter; any other error as it is. Every adaptive run (the
/// car's, the rig's) names the cause this way.
pub(crate) fn name_the_cause(e: SimError, fastest: &Rate) -> SimError {
    match e {
        SimError::StepSizeTooSmall { time_s, step_s } => SimError::StepCollapsed {
            time_s,
            step_s,
            rate_per_s: fastest.per_s,
            cause_key: fastest.key,
        },
        e => e,
    }
}

/// Stops a run at `t_s` after `steps` accepted steps that has reached its cap
/// `limit`, or that would need more than twice it (projected from its present step
/// `step_s` to `end_s`, once it has taken a thousand).
pub(crate) fn check_step_budget(
    steps: u64,
    t_s: f64,
    end_s: f64,
    step_s: f64,
    limit: u64,
    fastest: &Rate,
) -> Result<(), SimError> {
    let projected = steps as f64 + (end_s - t_s) / step_s.max(f64::MIN_POSITIVE);
    if steps >= limit || (steps >= 1024 && projected > 2.0 * limit as f64) {
        return Err(SimError::TooManySteps {
            time_s: t_s,
            steps,
            step_s,
            projected,
            limit,
            rate_per_s: fastest.per_s,
            cause_key: fastest.key,
        });
    }
    Ok(())
}

/// The first time found strictly past the sign change of `g` between `t_lo` (where
/// it is on `side`; its value there `g_lo`) and `t_hi` (`g_hi`, on the other side),
/// located to [`EVENT_TOLERANCE_S`]: where a driver switches the mode.
pub(crate) fn far_side_of_sign_change(
    mut g: impl FnMut(f64) -> f64,
    t_lo: f64,
    g_lo: f64,
    side: bool,
    t_hi: f64,
    g_hi: f64,
) -> f64 {
    // Keep the bracket's start on the expected side (round-off at a restart).
    let g_lo = if (g_lo > 0.0) == side {
        g_lo
    } else if side {
        f64::MIN_POSITIVE
    } else {
        0.0
    };
    let b = locate_sign_change(&mut g, t_lo, g_lo, t_hi, g_hi, EVENT_TOLERANCE_S);
    // The far side strictly past the root: `g = 0` counts as non-positive for the
    // function, but a product law's test (x·y > 0) at a factor of exactly 0 still
    // sees the side it came from and would not switch — the event would be lost
    // (skyhook on the pipe, 4 rad/s, atol 1e-10).
    let mut after_s = b.after_s;
    if g(after_s) == 0.0 {
        let mut dt = EVENT_TOLERANCE_S;
        while after_s + dt < t_hi && g(after_s + dt) == 0.0 {
            dt *= 2.0;
        }
        after_s = (after_s + dt).min(t_hi);
    }
    after_s
}

/// The slots the steady state's state test compares ([`STATE_TESTED`]).
fn core_state(y: &State) -> [f64; STATE_TESTED] {
    let mut c = [0.0; STATE_TESTED];
    c.copy_from_slice(&y.0[..STATE_TESTED]);
    c
}

/// An adaptive run in progress.
#[derive(Debug, Clone)]
pub struct AdaptiveRun<S> {
    /// The system being integrated.
    pub system: S,
    /// The integrator.
    pub integrator: Dopri5<STATE_CAPACITY>,
    /// Events so far.
    pub events: EventCounts,
    t: f64,
    y: State,
    end_s: f64,
    sides: [Option<bool>; MAX_EVENTS],
    detector: Option<CycleDetector>,
    steady_tolerance: f64,
    crossings: [Crossings; 2],
    min_crossing_interval_s: f64,
    output_interval_s: f64,
    next_output: u64,
    start_s: f64,
    stroke: StrokeWatch,
    air: AirDrift,
    next_air_check_s: f64,
    /// Consecutive events without a step longer than the event tolerance.
    stalled: u32,
    /// The switching functions at the current point, from the last step's end.
    g_cache: Option<(usize, usize, [f64; MAX_EVENTS])>,
    /// Extremes from the settle time on: the measurement when the response does not
    /// become periodic.
    settled: SpanExtremes,
    /// The model's fastest rate, to name the likely cause when the steps collapse.
    fastest: Rate,
    max_steps: u64,
    /// The state at the last driving-period end the detector closed.
    period_state: Option<(f64, State)>,
    /// The switching function whose crossing ended the last step, if one did.
    last_event: Option<usize>,
}

impl<S: HybridSystem> AdaptiveRun<S> {
    /// Starts a run of `params` (its initial state, cap and output interval).
    pub fn start(
        params: &Parameters,
        system: S,
        settings: AdaptiveSettings,
    ) -> Result<Self, SimError> {
        let y = system.initial_state(params);
        Self::start_from(params, system, settings, y)
    }

    /// Starts a run of `params` from the state `y` instead of its initial state (a
    /// warm start), the mode chosen for `y` as at any start.
    pub fn start_from(
        params: &Parameters,
        mut system: S,
        settings: AdaptiveSettings,
        y: State,
    ) -> Result<Self, SimError> {
        system.choose_initial_mode(params.run.start_time_s, &y);
        Self::resume(params, system, settings, y)
    }

    /// Starts a run of `params` from `y` with the system in the mode it is in (and its
    /// law's memory as it is): the continuation of a run that ended there, as the
    /// shooting method's flow map needs it. The state is put on the mode's
    /// constraint ([`HybridSystem::project`]) first.
    pub fn resume(
        params: &Parameters,
        system: S,
        settings: AdaptiveSettings,
        mut y: State,
    ) -> Result<Self, SimError> {
        let r = &params.run;
        system.project(&mut y);
        let detector = system
            .terrain()
            .driving_frequency_rad_s()
            .filter(|w| *w > 0.0)
            .map(|w| {
                let mut d = CycleDetector::new(
                    std::f64::consts::TAU / w,
                    r.start_time_s,
                    settings.steady_state_tolerance,
                );
                d.min_cycles = settings.min_cycles;
                d.max_multiple = settings.max_period_multiple;
                if settings.state_test {
                    d = d.with_state_test(core_state(&y), w);
                }
                d
            });
        let mut run = Self {
            system,
            integrator: Dopri5::new(settings.control),
            events: EventCounts::default(),
            t: r.start_time_s,
            y,
            end_s: r.start_time_s + r.duration_s,
            sides: [None; MAX_EVENTS],
            detector,
            steady_tolerance: settings.steady_state_tolerance,
            crossings: [Crossings::default(); 2],
            min_crossing_interval_s: r.min_crossing_interval_s,
            output_interval_s: r.output_interval_s,
            next_output: 1,
            start_s: r.start_time_s,
            stroke: StrokeWatch::default(),
            air: AirDrift::default(),
            next_air_check_s: if settings.air_check_at_rows {
                f64::NEG_INFINITY
            } else {
                f64::INFINITY
            },
            stalled: 0,
            g_cache: None,
            settled: SpanExtremes::new(r.start_time_s + r.settle_time_s),
            fastest: fastest_rate(params),
            max_steps: settings.max_steps,
            period_state: None,
            last_event: None,
        };
        if let Some(d) = &mut run.detector {
            d.observe(y.sprung_displacement_m(), y.tire_displacement_m());
        }
        run.refresh_sides()?;
        Ok(run)
    }

    /// Time (s).
    pub fn time_s(&self) -> f64 {
        self.t
    }

    /// State.
    pub fn state(&self) -> &State {
        &self.y
    }

    fn refresh_sides(&mut self) -> Result<(), SimError> {
        let mut g = [0.0; MAX_EVENTS];
        let mut side = [None; MAX_EVENTS];
        let (_, n) = self.system.switching(self.t, &self.y, &mut g, &mut side)?;
        for i in 0..n {
            self.sides[i] = Some(side[i].unwrap_or(g[i] > 0.0));
        }
        Ok(())
    }

    /// Switching function `i` on the dense output at `t`.
    fn g_at(&self, t: f64, i: usize) -> f64 {
        let mut y = State::default();
        self.integrator.interpolate(t, &mut y.0);
        let mut g = [0.0; MAX_EVENTS];
        let mut side = [None; MAX_EVENTS];
        // A failed evaluation inside a bracket keeps the bracket's far side.
        match self.system.switching(t, &y, &mut g, &mut side) {
            Ok(_) => g[i],
            Err(_) => f64::NAN,
        }
    }

    /// Takes one step (cut back to the first event in it), measures it, and says
    /// why it returned.
    pub fn step(&mut self, recorder: &mut dyn Recorder) -> Result<StepOutcome, SimError> {
        let t0 = self.t;
        let y0 = self.y;
        let mut y1 = State::default();
        // A step ends at the terrain's next breakpoint, if it comes before the end;
        // evaluations there see the road's left limit.
        let stop_s = match self.system.terrain().next_breakpoint_s(t0) {
            Some(tb) if tb < self.end_s => tb,
            _ => self.end_s,
        };
        self.system.set_breakpoint(if stop_s < self.end_s {
            stop_s
        } else {
            f64::INFINITY
        });
        let h = self
            .integrator
            .step_from(&mut self.system, t0, &y0.0, stop_s - t0, &mut y1.0)
            .map_err(|e| self.name_the_cause(e))?;
        let t1 = if stop_s - (t0 + h) < 1e-12 {
            stop_s
        } else {
            t0 + h
        };
        // Sign changes at the step's end or its middle (or, with a unilateral tire,
        // at CONTACT_SCAN points through the step: its contact force follows the
        // road's fast content and can dip through 0 and back inside one step);
        // the earliest root wins.
        let mut scratch = [None; MAX_EVENTS];
        let (n_law, n, g_start) = match self.g_cache {
            Some(c) => c,
            None => {
                let mut g = [0.0; MAX_EVENTS];
                let (nl, n) = self.system.switching(t0, &y0, &mut g, &mut scratch)?;
                (nl, n, g)
            }
        };
        let mut g_end = [0.0; MAX_EVENTS];
        let mut best: Option<(f64, usize)> = None;
        let points = if self.system.unilateral() {
            CONTACT_SCAN
        } else {
            2
        };
        let (mut t_lo, mut g_prev) = (t0, g_start);
        for j in 1..=points {
            let (tc, yc) = if j == points {
                (t1, y1)
            } else {
                let tc = t0 + (t1 - t0) * j as f64 / points as f64;
                let mut yc = State::default();
                self.integrator.interpolate(tc, &mut yc.0);
                (tc, yc)
            };
            let mut gc = [0.0; MAX_EVENTS];
            self.system.switching(tc, &yc, &mut gc, &mut scratch)?;
            g_end = gc;
            for i in 0..n {
                let side = self.sides[i].unwrap_or(g_start[i] > 0.0);
                if (gc[i] > 0.0) == side
                    || gc[i].abs()
                        <= self
                            .system
                            .margin(i, n_law, &gc, &yc, &self.integrator.control)
                {
                    continue;
                }
                let after_s =
                    far_side_of_sign_change(|t| self.g_at(t, i), t_lo, g_prev[i], side, tc, gc[i]);
                match best {
                    Some((tb, _)) if tb <= after_s => {}
                    _ => best = Some((after_s, i)),
                }
            }
            if best.is_some() {
                break;
            }
            if points > 2 {
                // The two-point scan brackets from the step's start, as it always has.
                (t_lo, g_prev) = (tc, gc);
            }
        }
        let (t_end, event) = match best {
            Some((te, i)) => {
                self.integrator.interpolate(te, &mut y1.0);
                (te, Some(i))
            }
            None => (t1, None),
        };
        self.measure(t0, t_end, &y1, recorder)?;
        self.t = t_end;
        self.y = y1;
        self.system.accept_step(t_end, &y1);
        self.stroke
            .observe_outside(t_end, self.system.outside_stroke(&y1));
        check_finite(self.system.layout(), self.t, &self.y)?;
        self.last_event = event;
        let outcome = if let Some(i) = event {
            let switched = self.system.switch_at_event(self.t, &mut self.y, i, n_law)?;
            self.events.tally(switched);
            self.integrator.restart();
            self.g_cache = None;
            self.refresh_sides()?;
            self.stalled = if t_end - t0 <= 10.0 * EVENT_TOLERANCE_S {
                self.stalled + 1
            } else {
                0
            };
            if self.stalled > 100 {
                // Events with no time between them: a Zeno point the modes do not resolve.
                return Err(SimError::StepSizeTooSmall {
                    time_s: self.t,
                    step_s: t_end - t0,
                });
            }
            StepOutcome::Event
        } else {
            // The switching functions do not depend on the projected air (sliding's use
            // the volumes), so the end values open the next step.
            self.system.project(&mut self.y);
            self.g_cache = Some((n_law, n, g_end));
            self.stalled = 0;
            if t_end == stop_s && stop_s < self.end_s {
                // A breakpoint of the terrain: the derivative jumps there, and the
                // switching functions that see the road (the contact) may too.
                self.system.set_breakpoint(f64::INFINITY);
                self.integrator.restart();
                if let Some(c) = self.system.recheck_contact(self.t, &self.y) {
                    self.events.tally(Switched {
                        contact: Some(c),
                        ..Switched::default()
                    });
                }
                self.g_cache = None;
                self.refresh_sides()?;
            }
            StepOutcome::Stepped
        };
        self.check_budget()?;
        if self.steady_tolerance > 0.0 && self.detector.as_ref().is_some_and(|d| d.converged()) {
            return Ok(StepOutcome::SteadyState);
        }
        if self.t >= self.end_s {
            return Ok(StepOutcome::ReachedEnd);
        }
        Ok(outcome)
    }

    /// A collapsed step said with the model's fastest motion and its parameter.
    fn name_the_cause(&self, e: SimError) -> SimError {
        name_the_cause(e, &self.fastest)
    }

    /// Stops a run that would take more steps than its cap (projected from its
    /// present step, once it has taken a thousand) or that has located more events
    /// than [`crate::limits::MAX_EVENTS`]. Looked at every 256 steps.
    fn check_budget(&self) -> Result<(), SimError> {
        let steps = self.integrator.stats.accepted_steps;
        if steps % 256 != 0 || steps == 0 {
            return Ok(());
        }
        let events = self.events.total();
        if events > MAX_EVENT_COUNT {
            return Err(SimError::TooManyEvents {
                time_s: self.t,
                events,
                limit: MAX_EVENT_COUNT,
            });
        }
        check_step_budget(
            steps,
            self.t,
            self.end_s,
            self.integrator.proposed_step_s(),
            self.max_steps,
            &self.fastest,
        )
    }
    /// The index (into [`HybridSystem::switching`]'s functions, in the mode before the
    /// switch) of the function whose crossing ended the last step; `None` if none did.
    /// The variational flow map ([`crate::run::variational`]) carries its Jacobian
    /// through that event by the function's saltation matrix.
    pub fn last_event(&self) -> Option<usize> {
        self.last_event
    }

    /// Runs to steady state or the time cap.
    pub fn run(mut self, recorder: &mut dyn Recorder) -> Result<RunReport, SimError> {
        while !self.step(recorder)?.is_final() {}
        self.air
            .observe_drift(self.system.air_mass_drift_rel(&self.y));
        Ok(RunReport {
            measurement: self.measurement(),
            air_mass_drift_rel: self.air.largest_rel,
            stroke_exceeded_at_s: self.stroke.exceeded_at_s,
            steps: self.integrator.stats.accepted_steps,
            rhs_evaluations: self.system.evaluations(),
            end_time_s: self.t,
            final_state: self.y,
            events: Some(self.events),
            steady_state: self.steady_state(),
            period_state: self.period_state().map(|(_, y)| y),
            air_ledger: self.system.air_ledger(&self.y),
        })
    }
}
