//! Fitting the model to bench data (the thesis, "Testing models": the model was
//! tuned by adjusting the damping coefficient, the accumulator volume and the
//! flow dead band until its transmissibility curves matched the rig's).
//!
//! - The data ([`FitData`]) are settled transmissibilities at driving
//!   frequencies for one or more configurations, and optionally impulse results
//!   and dynamic stiffnesses ([`residuals`]).
//! - Each value gives a relative residual `(simulated − measured) / measured`;
//!   the misfit is their sum of squares, over all configurations at once. The
//!   simulated transmissibility is the settled max/min amplitude ratio of the
//!   thesis measurement ([`crate::measure::Measurement::transmissibility_maxmin`]),
//!   the quantity a bench recording gives.
//! - The misfit is minimised over the chosen [`FitParameter`]s (named as
//!   `optimize --vary` names them, short aliases accepted: [`parameters`]) within
//!   their bounds by the design search's local stage
//!   ([`crate::analysis::optimize::search::minimize_from`]): Nelder–Mead from the
//!   starting values of the base parameter set, in coordinates scaled to the box
//!   (the logarithm of a positive scale such as a volume or a bore), restarted
//!   from its best point while that lowers the misfit.
//! - At the optimum, the Jacobian of the residuals gives the approximate
//!   covariance `s² (JᵀJ)⁻¹`, hence standard errors and correlations, or the
//!   reason there are none ([`uncertainty`]).
//!
//! The data points of one evaluation are simulated in parallel (rayon) and
//! gathered in input order; the optimiser is deterministic, so a fit is
//! deterministic for a given input.
//!
//! ```no_run
//! use airspring::analysis::fit::{fit, parse_parameter_list, FitOptions, FitProblem};
//! use airspring::io::fit_data::FitData;
//! use airspring::Parameters;
//!
//! let data = FitData::parse(&std::fs::read_to_string("bench.csv").unwrap())?;
//! let params = parse_parameter_list("spring_damping_n_s_m,accumulator_volume_m3,dead_band")?;
//! let problem = FitProblem::new(Parameters::thesis(), data, params, &[], FitOptions::default())?;
//! let result = fit(&problem, &mut |p| eprintln!("{} evaluations", p.evaluations))?;
//! for (p, v) in result.parameters.iter().zip(&result.fitted) {
//!     println!("{} = {v} {}", p.name(), p.si_unit());
//! }
//! # Ok::<(), airspring::Error>(())
//! ```

pub mod parameters;
pub mod residuals;
pub mod uncertainty;

use std::sync::Mutex;

use rayon::prelude::*;

use crate::analysis::fit_points::{Configuration, FitData};
use crate::analysis::impulse::ImpulseOptions;
use crate::analysis::optimize::search::{
    global_points, minimize_from, LocalRuns, Score, SearchOptions,
};
use crate::error::FitError;
use crate::params::Parameters;
use crate::run::{simulate, NoRecording};

pub use parameters::{parse_bounds, parse_parameter_list, FitParameter};
pub use residuals::Residual;
pub use uncertainty::UncertaintyError;

use parameters::check_bounds;
use residuals::{describe, point_parameters, point_residuals, rms, sum_of_squares};

/// Settings of the optimiser.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FitOptions {
    /// Nelder–Mead iterations at most, per run (the first and each restart).
    pub max_iterations: u64,
    /// A restart must lower the misfit by more than this fraction of it; each run
    /// stops when the misfit's spread over its simplex is below 1% of that
    /// ([`SearchOptions::flat_tolerance_rel`]).
    pub tolerance_rel: f64,
    /// Restarts of Nelder–Mead from its best point (each with half the simplex).
    pub restarts: u32,
    /// Latin-hypercube points over the bounds (in the search's coordinates)
    /// evaluated beside the start, Nelder–Mead then running from the best two:
    /// for a misfit with more than one basin over wide bounds. 0: from the start
    /// alone.
    pub global_samples: usize,
    /// Relative step of the finite differences for the Jacobian.
    pub jacobian_step_rel: f64,
    /// How impulse rows are simulated (their velocity comes from the row).
    pub impulse: ImpulseOptions,
}

impl Default for FitOptions {
    fn default() -> Self {
        Self {
            max_iterations: 300,
            tolerance_rel: 1e-3,
            restarts: 3,
            global_samples: 0,
            jacobian_step_rel: 1e-2,
            impulse: ImpulseOptions::default(),
        }
    }
}

/// A fit ready to run: base parameters, data, what to fit within which bounds.
#[derive(Debug, Clone)]
pub struct FitProblem {
    /// The parameters everything else comes from (run, vehicle, …).
    pub base: Parameters,
    /// The measured points.
    pub data: FitData,
    /// Fitted parameters, in order.
    pub parameters: Vec<FitParameter>,
    /// Their bounds (SI), in the same order.
    pub bounds: Vec<(f64, f64)>,
    /// Optimiser settings.
    pub options: FitOptions,
}

impl FitProblem {
    /// Checks a fit: bounds for fitted parameters only, enough data values, every
    /// configuration a valid parameter set. `bounds` override the defaults.
    pub fn new(
        base: Parameters,
        data: FitData,
        parameters: Vec<FitParameter>,
        bounds: &[(FitParameter, f64, f64)],
        options: FitOptions,
    ) -> crate::Result<Self> {
        if parameters.is_empty() {
            return Err(FitError::NoParameters.into());
        }
        // The counts before anything runs (their product sizes the progress report).
        let max_it = crate::limits::MAX_ITERATIONS;
        if !(1..=max_it).contains(&options.max_iterations) {
            return Err(FitError::Count {
                what: "--max-iterations",
                value: options.max_iterations,
                min: 1,
                max: max_it,
            }
            .into());
        }
        let max_global = crate::limits::MAX_SEARCH_SAMPLES;
        if options.global_samples > max_global {
            return Err(FitError::Count {
                what: "--global-samples",
                value: options.global_samples as u64,
                min: 0,
                max: max_global as u64,
            }
            .into());
        }
        let max_restarts = crate::limits::MAX_FIT_RESTARTS;
        if options.restarts > max_restarts {
            return Err(FitError::Count {
                what: "restarts",
                value: u64::from(options.restarts),
                min: 0,
                max: u64::from(max_restarts),
            }
            .into());
        }
        base.validate()?;
        let fitted = || {
            parameters
                .iter()
                .map(|p| p.name())
                .collect::<Vec<_>>()
                .join(", ")
        };
        for (p, lo, hi) in bounds {
            if !parameters.contains(p) {
                return Err(FitError::BoundsForUnfitted {
                    name: p.name().to_string(),
                    fitted: fitted(),
                }
                .into());
            }
            check_bounds(*p, *lo, *hi)?;
            // The rules kept in code (a polytropic exponent within [1, γ]), with the base.
            for v in [*lo, *hi] {
                let mut q = base;
                p.set(&mut q, v);
                let Err(e) = q.validate() else { continue };
                if let Some(problem) = e.problems.iter().find(|q| q.key == p.key()) {
                    return Err(FitError::BadBounds {
                        name: p.name().to_string(),
                        lo: *lo,
                        hi: *hi,
                        reason: problem.to_string(),
                    }
                    .into());
                }
            }
        }
        let bounds: Vec<(f64, f64)> = parameters
            .iter()
            .map(|p| {
                bounds
                    .iter()
                    .rev()
                    .find(|(q, _, _)| q == p)
                    .map_or(p.default_bounds(), |(_, lo, hi)| (*lo, *hi))
            })
            .collect();
        let values = data.values();
        if values < parameters.len() {
            return Err(FitError::TooFewPoints {
                points: values,
                params: parameters.len(),
            }
            .into());
        }
        for point in &data.points {
            let p = point_parameters(&base, point);
            if let Err(e) = p.validate() {
                return Err(FitError::BadPoint {
                    row: point.row,
                    line: point.line,
                    label: point.config.label(),
                    reason: e
                        .problems
                        .iter()
                        .map(|q| q.to_string())
                        .collect::<Vec<_>>()
                        .join("; "),
                }
                .into());
            }
        }
        Ok(Self {
            base,
            data,
            parameters,
            bounds,
            options,
        })
    }

    /// The starting values (SI): the base's, moved into the bounds if outside.
    pub fn start(&self) -> Vec<f64> {
        self.parameters
            .iter()
            .zip(&self.bounds)
            .map(|(p, &(lo, hi))| {
                let v = p.get(&self.base);
                if v < lo || v > hi {
                    0.5 * (lo + hi)
                } else {
                    v
                }
            })
            .collect()
    }

    /// The base parameters with fitted values `x` (SI) set.
    pub fn with_values(&self, x: &[f64]) -> Parameters {
        let mut p = self.base;
        for (q, v) in self.parameters.iter().zip(x) {
            q.set(&mut p, *v);
        }
        p
    }

    /// Evaluations at most of a fit of `n` parameters: the start, then for each
    /// Nelder–Mead run its simplex and at most `n + 2` per iteration.
    fn max_evaluations(&self) -> u64 {
        let n = self.parameters.len() as u64;
        let global = self.options.global_samples as u64;
        let runs = (u64::from(self.options.restarts) + 1) * if global > 0 { 2 } else { 1 };
        1 + global + runs * (n + 1 + self.options.max_iterations * (n + 2))
    }

    /// The residuals at `x` (SI), one a measured value, in data order.
    pub fn residuals(&self, x: &[f64]) -> Result<Vec<Residual>, (usize, crate::Error)> {
        let params = self.with_values(x);
        let per_point: Vec<crate::Result<Vec<Residual>>> = self
            .data
            .points
            .par_iter()
            .map(|pt| point_residuals(&params, pt, &self.options.impulse))
            .collect();
        let mut out = Vec::with_capacity(self.data.values());
        for (i, r) in per_point.into_iter().enumerate() {
            out.extend(r.map_err(|e| (i, e))?);
        }
        Ok(out)
    }
}

/// Where a fit is, for a progress bar.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FitProgress {
    /// Misfit evaluations so far (each simulates every data point).
    pub evaluations: u64,
    /// Evaluations at most (every Nelder–Mead step a shrink, every run to its
    /// iteration limit): the fit usually stops well before.
    pub max_evaluations: u64,
    /// RMS of the relative residuals at the best point so far.
    pub best_residual_rms: f64,
}

/// A finished fit.
#[derive(Debug, Clone, PartialEq)]
pub struct FitResult {
    /// Fitted parameters, in order.
    pub parameters: Vec<FitParameter>,
    /// Their bounds (SI).
    pub bounds: Vec<(f64, f64)>,
    /// Starting values (SI).
    pub start: Vec<f64>,
    /// Fitted values (SI).
    pub fitted: Vec<f64>,
    /// Approximate standard errors (SI), `None` when there is no covariance (see
    /// [`Self::std_error_unavailable`]).
    pub std_error: Vec<Option<f64>>,
    /// Correlation matrix of the fitted parameters, if the covariance exists.
    pub correlation: Option<Vec<Vec<f64>>>,
    /// Why there are no standard errors (the data do not determine a parameter,
    /// no degrees of freedom are left, a run of the Jacobian failed), if so.
    pub std_error_unavailable: Option<UncertaintyError>,
    /// RMS of the relative residuals at the start.
    pub start_residual_rms: f64,
    /// RMS of the relative residuals at the optimum.
    pub residual_rms: f64,
    /// The residuals at the optimum.
    pub residuals: Vec<Residual>,
    /// Nelder–Mead iterations, over all runs.
    pub iterations: u64,
    /// Misfit evaluations (not counting the Jacobian's).
    pub evaluations: u64,
    /// How the optimiser's runs ended.
    pub termination: String,
    /// Whether a fitted value lies within 0.1% of the bound range from a bound.
    pub at_bound: Vec<bool>,
    /// The base parameters with the fitted values.
    pub fitted_parameters: Parameters,
}

/// The objective's side of a fit: evaluations, the best misfit so far, the
/// progress report, whether it was stopped.
struct Tracker<'p> {
    evaluations: u64,
    best_rms: f64,
    progress: &'p mut (dyn FnMut(&FitProgress) + Send),
    stopped: bool,
}

/// Runs a fit; `progress` hears of every misfit evaluation.
pub fn fit(
    problem: &FitProblem,
    progress: &mut (dyn FnMut(&FitProgress) + Send),
) -> crate::Result<FitResult> {
    let result = fit_until(problem, progress, &|| false)?;
    Ok(result.expect("a fit that is never stopped finishes"))
}

/// [`fit`], asking `stop` before every misfit evaluation: once it says yes, the
/// fit ends there and returns `None` (for a front end that lets a person
/// interrupt a long fit).
pub fn fit_until(
    problem: &FitProblem,
    progress: &mut (dyn FnMut(&FitProgress) + Send),
    stop: &(dyn Fn() -> bool + Sync),
) -> crate::Result<Option<FitResult>> {
    let failed = |(i, e): (usize, crate::Error)| FitError::StartFailed {
        point: describe(&problem.data.points[i]),
        message: e.to_string(),
    };
    let start = problem.start();
    let start_residuals = problem.residuals(&start).map_err(failed)?;
    let start_rms = rms(&start_residuals);
    let max_evaluations = problem.max_evaluations();
    let scales: Vec<Scale> = problem.parameters.iter().map(|p| Scale::of(*p)).collect();
    let search_bounds: Vec<(f64, f64)> = problem
        .bounds
        .iter()
        .zip(&scales)
        .map(|(&(lo, hi), s)| (s.to_search(lo), s.to_search(hi)))
        .collect();
    let search_start: Vec<f64> = start
        .iter()
        .zip(&scales)
        .map(|(x, s)| s.to_search(*x))
        .collect();
    let to_si = |y: &[f64]| -> Vec<f64> {
        y.iter()
            .zip(&scales)
            .zip(&problem.bounds)
            .map(|((y, s), &(lo, hi))| s.to_si(*y).clamp(lo, hi))
            .collect()
    };
    let tracker = Mutex::new(Tracker {
        evaluations: 0,
        best_rms: start_rms,
        progress,
        stopped: false,
    });
    // A failed run scores as failed (worse than any misfit); once stopped, every
    // point does, without a run, so the search winds down at once.
    let objective = |y: &[f64]| -> (Score, Option<Vec<Residual>>) {
        {
            let mut t = tracker.lock().expect("the tracker is never poisoned");
            if t.stopped || stop() {
                t.stopped = true;
                return (Score::FAILED, None);
            }
        }
        let score = |r: &[Residual]| Score {
            objective: sum_of_squares(r),
            violation: 0.0,
        };
        // The search evaluates the start itself (and again in its first simplex).
        if y == search_start.as_slice() {
            return (score(&start_residuals), Some(start_residuals.clone()));
        }
        let Ok(residuals) = problem.residuals(&to_si(y)) else {
            return (Score::FAILED, None);
        };
        let mut t = tracker.lock().expect("the tracker is never poisoned");
        t.evaluations += 1;
        t.best_rms = t.best_rms.min(rms(&residuals));
        let info = FitProgress {
            evaluations: t.evaluations,
            max_evaluations,
            best_residual_rms: t.best_rms,
        };
        (t.progress)(&info);
        (score(&residuals), Some(residuals))
    };
    let mut points = vec![search_start.clone()];
    let global = problem.options.global_samples;
    if global > 0 {
        points.extend(global_points(
            &search_bounds,
            global,
            SearchOptions::default().seed,
        ));
    }
    let options = SearchOptions {
        local_iterations: problem.options.max_iterations,
        starts: if global > 0 { 2 } else { 1 },
        restarts: problem.options.restarts,
        flat_tolerance_rel: problem.options.tolerance_rel,
        ..SearchOptions::default()
    };
    let (outcome, runs) = minimize_from(&objective, &search_bounds, &points, &options, &|_| {})
        .map_err(|e| FitError::Optimiser(e.to_string()))?;
    let tracker = tracker.into_inner().expect("the tracker is never poisoned");
    if tracker.stopped {
        return Ok(None);
    }
    let best = outcome.best();
    let fitted = to_si(&best.x);
    let residuals = match &best.payload {
        Some(r) => r.clone(),
        None => problem.residuals(&fitted).map_err(failed)?,
    };
    let u = uncertainty::uncertainty(problem, &fitted, &residuals);
    let at_bound = fitted
        .iter()
        .zip(&problem.bounds)
        .map(|(x, (lo, hi))| (x - lo).min(hi - x) < 1e-3 * (hi - lo))
        .collect();
    Ok(Some(FitResult {
        parameters: problem.parameters.clone(),
        bounds: problem.bounds.clone(),
        start,
        fitted_parameters: problem.with_values(&fitted),
        fitted,
        std_error: u.std_error,
        correlation: u.correlation,
        std_error_unavailable: u.unavailable,
        start_residual_rms: start_rms,
        residual_rms: rms(&residuals),
        residuals,
        iterations: runs.iterations,
        evaluations: tracker.evaluations,
        termination: termination(&runs),
        at_bound,
    }))
}

/// The coordinate the search moves a parameter in: the logarithm of a
/// parameter that is a positive scale (its default lower bound above 0), so that
/// a simplex step is a factor and a range of decades is searched evenly (a pipe
/// bore from 1 mm to 50 mm); the value itself otherwise (a ratio from 0).
#[derive(Clone, Copy)]
enum Scale {
    Log,
    Linear,
}

impl Scale {
    fn of(p: FitParameter) -> Self {
        // `check_bounds` keeps a positive parameter's bounds above 0.
        if p.default_bounds().0 > 0.0 {
            Scale::Log
        } else {
            Scale::Linear
        }
    }

    fn to_search(self, x: f64) -> f64 {
        match self {
            Scale::Log => x.ln(),
            Scale::Linear => x,
        }
    }

    fn to_si(self, y: f64) -> f64 {
        match self {
            Scale::Log => y.exp(),
            Scale::Linear => y,
        }
    }
}

/// How the Nelder–Mead runs ended, for the report.
fn termination(runs: &LocalRuns) -> String {
    let limited = match runs.at_iteration_limit {
        0 => "each to its tolerance".to_string(),
        k => format!("{k} at the iteration limit"),
    };
    format!("{} run(s), {limited}", runs.runs)
}

/// The simulated settled transmissibility of one configuration at each driving
/// frequency (for curves); runs in parallel, results in input order.
pub fn transmissibility_curve(
    params: &Parameters,
    config: &Configuration,
    omegas_rad_s: &[f64],
) -> Vec<crate::Result<f64>> {
    omegas_rad_s
        .par_iter()
        .map(|&w| {
            let mut p = *params;
            p.control.law = config.law;
            p.orifice.open_diameter_m = config.orifice_diameter_m;
            p.terrain.omega_rad_s = w;
            simulate(&p, &mut NoRecording)
                .map(|r| r.measurement.unwrap_or_default().transmissibility_maxmin)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::{AtomicU64, Ordering};

    fn problem(data: &str, parameters: Vec<FitParameter>) -> FitProblem {
        let mut base = Parameters::thesis();
        base.solver.integrator = crate::params::IntegratorKind::Adaptive;
        let data = FitData::parse(data).unwrap();
        FitProblem::new(base, data, parameters, &[], FitOptions::default()).unwrap()
    }

    #[test]
    fn a_stopped_fit_ends_at_once() {
        let problem = problem(
            "law,orifice_in,omega_rad_s,transmissibility\npassive,0,4,1.2\npassive,0,8,2.0\n",
            vec![FitParameter::from_name("cs").unwrap()],
        );
        let evaluations = AtomicU64::new(0);
        let out = fit_until(
            &problem,
            &mut |p| evaluations.store(p.evaluations, Ordering::Relaxed),
            &|| evaluations.load(Ordering::Relaxed) >= 3,
        )
        .unwrap();
        assert!(out.is_none());
        assert_eq!(
            evaluations.load(Ordering::Relaxed),
            3,
            "no evaluation after the stop"
        );
    }

    /// A parameter the data cannot see (the tire's damping in closed-spring rows
    /// far below the wheel hop, with no impulse or rig rows, moves the settled
    /// max/min ratio not at all) gets no standard error but a reason naming it.
    #[test]
    fn a_parameter_the_data_do_not_see_is_named_instead_of_a_standard_error() {
        let problem = problem(
            "law,orifice_in,omega_rad_s,transmissibility\npassive,0,4,1.2\npassive,0,6,1.5\npassive,0,8,2.0\n",
            vec![
                FitParameter::from_name("cs").unwrap(),
                FitParameter::from_name("pipe_diameter").unwrap(),
            ],
        );
        let r = fit(&problem, &mut |_| {}).unwrap();
        assert_eq!(r.std_error, [None, None]);
        assert!(r.correlation.is_none());
        let why = r.std_error_unavailable.expect("a reason").to_string();
        assert!(
            why.contains("do not determine inner_diameter_m")
                && !why.contains("spring_damping_n_s_m"),
            "{why}"
        );
    }
}
