//! Sweeps as continuation: each frequency starts from the previous frequency's
//! steady state, as a shaker rig swept slowly carries its state from one frequency
//! to the next, instead of from rest (the thesis's procedure, [`super::sweep::sweep`]).
//!
//! The warm start is the state at the previous run's last driving-period end
//! ([`crate::run::RunReport::period_state`]): there the drive `z = a sin(ωt)` is at
//! phase 0, as at the next run's start, so the state is "shifted to the new phase".
//! Once two consecutive runs have settled at the driving period, the start is their
//! two period-end states extrapolated to the new frequency (a secant predictor,
//! [`Predictor`]). The transient is then only what the change of frequency leaves
//! (less than the predictor misses by), and the steady test needs only the periods
//! its own comparison takes ([`crate::run::WARM_START_MIN_CYCLES`]).
//!
//! On a branch that is unique the steady state does not depend on where the run
//! started, so the up, the down and the independent sweep agree (to the steady-state
//! tolerance). Where responses coexist (a jump, law 1's half-frequency branch) the
//! up-sweep stays on its branch until the branch ends and the down-sweep on its own:
//! [`hysteresis_bands`] says where they differ.
//!
//! Each configuration's chain of points runs in order; the chains (configurations,
//! directions) run in parallel, so the numbers are the same for any number of threads.

use rayon::prelude::*;
use serde::Serialize;

use super::changing::changing_setting;
use super::sweep::{
    reference_point, run_point_warm, Curve, Plan, PointRun, SweepError, SweepPlan, SweepPoint,
    SweepSpec,
};
use crate::error::WarmStartError;
use crate::measure::SteadyState;
use crate::params::{IntegratorKind, Parameters};
use crate::physics::State;

/// Which way a continuation sweep runs through the frequencies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Direction {
    /// Increasing frequency.
    Up,
    /// Decreasing frequency.
    Down,
}

impl Direction {
    /// `up` or `down`.
    pub fn name(self) -> &'static str {
        match self {
            Direction::Up => "up",
            Direction::Down => "down",
        }
    }
}

/// Whether `p` can be swept as a continuation: adaptive (the fixed-step
/// integrators start from rest) and with a car that does not change during a run
/// (a state that has taken on levelling air or a load step's sag is not where a
/// run starts).
pub fn check_warm_start(p: &Parameters) -> Result<(), WarmStartError> {
    check_integrator(p.solver.integrator)?;
    match changing_setting(p) {
        Some(s) => Err(WarmStartError::Changing(s)),
        None => Ok(()),
    }
}

/// Whether `integrator` can warm-start a run: the adaptive one only.
pub fn check_integrator(integrator: IntegratorKind) -> Result<(), WarmStartError> {
    if integrator == IntegratorKind::Adaptive {
        Ok(())
    } else {
        Err(WarmStartError::NotAdaptive {
            integrator: integrator.name(),
        })
    }
}

/// Runs a sweep as a continuation in `direction` for each configuration: the points
/// come back in `spec.omegas_rad_s` order, each computed from the steady state of the
/// one before it in the direction (the first from rest). `progress` is called once
/// per finished point. Labels are the configurations' own.
pub fn sweep_continued(
    spec: &SweepSpec<'_>,
    direction: Direction,
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<Curve>, SweepError> {
    sweep_continued_until(spec, direction, progress, &|| false)
}

/// [`sweep_continued`] that checks `stopped` before each run ([`sweep_directions_until`]).
pub fn sweep_continued_until(
    spec: &SweepSpec<'_>,
    direction: Direction,
    progress: &(dyn Fn() + Sync),
    stopped: &(dyn Fn() -> bool + Sync),
) -> Result<Vec<Curve>, SweepError> {
    let mut curves = sweep_directions_until(spec, &[direction], progress, stopped)?;
    Ok(curves.pop().unwrap_or_default())
}

/// [`sweep_continued`] in several directions at once (every chain in parallel):
/// one list of curves per direction, in the order given. Refused unless
/// [`check_warm_start`] passes.
pub fn sweep_directions(
    spec: &SweepSpec<'_>,
    directions: &[Direction],
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<Vec<Curve>>, SweepError> {
    sweep_directions_until(spec, directions, progress, &|| false)
}

/// [`sweep_directions`] that checks `stopped` before each run: once it says stop,
/// every chain ends before its next run ([`SweepError::Stopped`]).
pub fn sweep_directions_until(
    spec: &SweepSpec<'_>,
    directions: &[Direction],
    progress: &(dyn Fn() + Sync),
    stopped: &(dyn Fn() -> bool + Sync),
) -> Result<Vec<Vec<Curve>>, SweepError> {
    check_warm_start(spec.base)?;
    let plans = SweepPlan::new(spec)?.plans;
    let w = spec.omegas_rad_s;
    let mut up: Vec<usize> = (0..w.len()).collect();
    up.sort_by(|&a, &b| w[a].total_cmp(&w[b]));
    let jobs: Vec<(usize, Direction)> = directions
        .iter()
        .flat_map(|&d| (0..plans.len()).map(move |ci| (ci, d)))
        .collect();
    let chains: Vec<Result<Vec<SweepPoint>, SweepError>> = jobs
        .par_iter()
        .map(|&(ci, d)| {
            let (_, label, plan) = &plans[ci];
            let order: Vec<usize> = match d {
                Direction::Up => up.clone(),
                Direction::Down => up.iter().rev().copied().collect(),
            };
            let mut points: Vec<Option<SweepPoint>> = vec![None; w.len()];
            let mut predictor = Predictor::default();
            for i in order {
                if stopped() {
                    return Err(SweepError::Stopped);
                }
                let point = match plan {
                    Plan::Run(p) => {
                        let run = predictor.run(p, w[i]).map_err(|error| SweepError::Run {
                            configuration: label.clone(),
                            omega_rad_s: w[i],
                            error: Box::new(error),
                        })?;
                        predictor.took(w[i], run.period_state, run.steady_state);
                        run.point
                    }
                    Plan::Reference(r) => reference_point(r, w[i]),
                };
                points[i] = Some(point);
                progress();
            }
            Ok(points.into_iter().flatten().collect())
        })
        .collect();
    let mut out: Vec<Vec<Curve>> = directions.iter().map(|_| Vec::new()).collect();
    for ((ci, d), chain) in jobs.into_iter().zip(chains) {
        let (c, label, _) = &plans[ci];
        let k = directions.iter().position(|x| *x == d).unwrap_or(0);
        out[k].push(Curve {
            configuration: *c,
            label: label.clone(),
            description: c.describe(spec.base, spec.open_diameter_m),
            points: chain?,
        });
    }
    Ok(out)
}

/// The warm start of the next frequency: the secant predictor of natural-parameter
/// continuation (Allgower & Georg, *Introduction to Numerical Continuation Methods*,
/// 2003, §2.2). After two consecutive runs whose responses became periodic at the
/// driving period, the next start is their period-end states extrapolated linearly
/// in ω, `y(ω) ≈ y₁ + (y₁ − y₀)(ω − ω₁)/(ω₁ − ω₀)`: the start then misses the new
/// orbit by O(Δω²) instead of the O(Δω) of the previous state alone, so the transient
/// the change of frequency leaves, which a lightly damped spring takes seconds to
/// shed, is much smaller (MODEL.md "Sweeps as continuation"). After a subharmonic, an
/// unsettled run or a failed one it falls back to the last period-end state.
#[derive(Debug, Clone, Default)]
pub struct Predictor {
    /// The last period-end state, whatever the run found.
    last: Option<State>,
    /// `(ω, period-end state)` of the last consecutive period-1 steady runs, oldest first.
    periodic: Vec<(f64, State)>,
}

impl Predictor {
    /// The start for `omega_rad_s` (`None`: from rest).
    pub fn predict(&self, omega_rad_s: f64) -> Option<State> {
        match self.periodic.as_slice() {
            [(w0, y0), (w1, y1)] if w1 != w0 => {
                let s = (omega_rad_s - w1) / (w1 - w0);
                let mut y = *y1;
                for (yi, (a, b)) in y.0.iter_mut().zip(y0.0.iter().zip(y1.0.iter())) {
                    *yi = b + (b - a) * s;
                }
                Some(y)
            }
            _ => self.last,
        }
    }

    /// Runs `params` at `omega_rad_s` from the prediction; should the predicted start
    /// fail (a state the model refuses), from the last period-end state instead.
    pub fn run(&self, params: &Parameters, omega_rad_s: f64) -> crate::Result<PointRun> {
        let predicted = self.predict(omega_rad_s);
        match run_point_warm(params, omega_rad_s, predicted.as_ref()) {
            Err(_) if predicted != self.last => {
                run_point_warm(params, omega_rad_s, self.last.as_ref())
            }
            r => r,
        }
    }

    /// Takes what the run just made at `omega_rad_s` ended with: its state at its last
    /// driving-period end and its steady-state report.
    pub fn took(
        &mut self,
        omega_rad_s: f64,
        period_state: Option<State>,
        steady_state: Option<SteadyState>,
    ) {
        self.last = period_state;
        let period_1 = steady_state.is_some_and(|s| s.converged && s.period_multiple == 1);
        match period_state {
            Some(y) if period_1 => {
                if self.periodic.len() == 2 {
                    self.periodic.remove(0);
                }
                self.periodic.push((omega_rad_s, y));
            }
            _ => self.periodic.clear(),
        }
    }
}

/// Where an up- and a down-sweep of one configuration differ by more than
/// [`HYSTERESIS_TOLERANCE`] in T, or one responds at a subharmonic and the other
/// not: a range of coexisting responses, its ends the grid points where the two
/// first and last differ.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HysteresisBand {
    /// The lowest grid frequency where the branches differ (rad/s): the down-sweep
    /// jumps just below it.
    pub from_rad_s: f64,
    /// The highest grid frequency where they differ (rad/s): the up-sweep jumps just
    /// above it.
    pub to_rad_s: f64,
    /// The largest relative difference of T in the band.
    pub largest_difference: f64,
}

/// Relative difference of T above which two sweeps' points are on different
/// responses: ten times the default steady-state tolerance (1e-3 of the range), so
/// two runs of one steady response never differ by it.
pub const HYSTERESIS_TOLERANCE: f64 = 0.01;

/// The hysteresis bands of an up- and a down-sweep of one configuration over the
/// same frequencies (points matched by frequency).
pub fn hysteresis_bands(up: &Curve, down: &Curve) -> Vec<HysteresisBand> {
    let mut pairs: Vec<(f64, f64, bool)> = up
        .points
        .iter()
        .filter_map(|a| {
            let b = down
                .points
                .iter()
                .find(|b| b.omega_rad_s == a.omega_rad_s)?;
            let rel = (a.transmissibility - b.transmissibility).abs()
                / a.transmissibility
                    .abs()
                    .max(b.transmissibility.abs())
                    .max(f64::MIN_POSITIVE);
            let sub = |p: &SweepPoint| p.dominant_ratio.is_some_and(|r| r < 0.75);
            let differ = rel > HYSTERESIS_TOLERANCE || sub(a) != sub(b);
            Some((
                a.omega_rad_s,
                if rel.is_finite() { rel } else { 0.0 },
                differ,
            ))
        })
        .collect();
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut bands: Vec<HysteresisBand> = Vec::new();
    let mut open: Option<HysteresisBand> = None;
    for (w, rel, differ) in pairs {
        match (&mut open, differ) {
            (Some(b), true) => {
                b.to_rad_s = w;
                b.largest_difference = b.largest_difference.max(rel);
            }
            (None, true) => {
                open = Some(HysteresisBand {
                    from_rad_s: w,
                    to_rad_s: w,
                    largest_difference: rel,
                })
            }
            (Some(_), false) => bands.extend(open.take()),
            (None, false) => {}
        }
    }
    bands.extend(open);
    bands
}
