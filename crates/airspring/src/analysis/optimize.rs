//! Design optimisation over simulations (issue 11 §3; MODEL.md "Design
//! optimisation"): choose the law's and the suspension's parameters that give the
//! best ride, as the thesis's conclusion proposes ("the tuned model then provides a
//! convenient mechanism to optimize control laws").
//!
//! - **Variables** ([`Variable`]): any numeric parameter by its TOML key without the
//!   section (`cutoff_rad_s`, `accumulator_volume_m3`, `hysteresis_m_s`, …), or
//!   `orifice_in` (the open diameter in inches, as the thesis gives it), each with
//!   bounds checked against the parameter's valid range.
//! - **Objectives** ([`Metric`]) over a frequency band (the sine terrain run at
//!   each driving frequency of a grid): the mean or the largest transmissibility,
//!   or the transmissibility weighted by ISO 2631-1's Wk at each driving frequency
//!   (`Σ |Wk(f_i)| T_i / Σ |Wk(f_i)|`: a weighted mean, equal to T where T is
//!   flat). Over the scenario's road (a `[terrain]` other than the sine, e.g.
//!   `--road iso8608:class=C`): `wk-rms` (the Wk-weighted rms body acceleration)
//!   and `vdv`, and the constraints `travel_rms_m`, `travel_max_m`,
//!   `tire_load_ratio_rms` — one ride run per design ([`crate::analysis::road_ride`],
//!   its metrics those of `airspring ride`). A road metric on the sine is refused.
//! - **Constraints** ([`Constraint`]) `METRIC<=VALUE` on any band metric; a point's
//!   violation is the sum of the relative excesses, and feasible points rank first.
//! - **Method** ([`search`]): a global stage in parallel, a bounded local refinement
//!   with argmin, and the flat range of each parameter (within 0.1% of the best).
//!   [`pareto`] samples the global stage and keeps the non-dominated points.
//! - **Trust** ([`metrics`], [`robust`]): each band frequency's response is checked
//!   unique (a second run warm-started from the lower neighbour); after the search,
//!   the design whose worst case over its neighbourhood is least (`robust_best`)
//!   and the jumps of the objective near the best (`discontinuities`).
//!
//! Every run of one evaluation is independent (rayon, collected in order), so a
//! study's numbers do not depend on the number of threads. Runs are remembered by
//! the exact parameters they simulate: a law 2 cut-off only decides, at each
//! frequency, whether law 2 or the open orifice runs there, so a cut-off study runs
//! each frequency at most twice however many cut-offs it tries.
//!
//! The library never prints; `progress` hears of every evaluation.
//!
//! ```no_run
//! use airspring::analysis::optimize::{optimize, Goal, OptimizeProblem, Variable};
//! use airspring::params::{LawKind, Metric, Parameters};
//!
//! let mut base = Parameters::thesis();
//! base.control.law = LawKind::ApproachCutoff;
//! base.orifice.open_diameter_m = 0.0127;
//! base.solver.integrator = airspring::params::IntegratorKind::Adaptive;
//! let omegas: Vec<f64> = (0..100).map(|i| 2.0 * 25f64.powf(i as f64 / 99.0)).collect();
//! let problem = OptimizeProblem::new(
//!     base,
//!     vec![Variable::parse("cutoff_rad_s=2:50")?],
//!     Goal::Minimize(Metric::MeanTransmissibility),
//!     omegas,
//!     vec![],
//!     Default::default(),
//! )?;
//! let result = optimize(&problem, &|_| {})?;
//! println!("cut-off {} rad/s, mean T {}", result.best[0], result.objective);
//! # Ok::<(), airspring::Error>(())
//! ```

pub mod metrics;
pub mod problem;
pub mod robust;
pub mod search;
pub mod variables;

use std::sync::atomic::Ordering;

use rayon::prelude::*;

pub use metrics::{
    responses_differ, run_parameters, BandMetrics, DesignError, RoadMetrics, AMBIGUITY_TOLERANCE,
};
pub use problem::{
    global_samples, Goal, OptimizeOptions, OptimizeProblem, DEFAULT_ROBUST_RADIUS,
    MAX_ROBUST_RADIUS,
};
pub use robust::{Discontinuity, Judged, RobustOptions, RobustOutcome};
pub use search::{Score, SearchOptions, SearchProgress, Stage};
pub use variables::{parse_metric, variable_names, Bound, Constraint, Variable};

use crate::error::OptimizeError;
use crate::params::{Metric, Parameters};
use metrics::{design_metrics, RunCache};

/// One evaluated design.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluated {
    /// The variables' values (each in its unit).
    pub x: Vec<f64>,
    /// Its metrics, or why a run failed.
    pub outcome: Result<BandMetrics, DesignError>,
    /// Whether it meets the constraints.
    pub feasible: bool,
    /// Which stage of the search evaluated it.
    pub stage: Stage,
}

/// A finished single-objective study.
#[derive(Debug, Clone)]
pub struct OptimizeResult {
    /// The varied parameters.
    pub variables: Vec<Variable>,
    /// The objective.
    pub metric: Metric,
    /// The best values (each in its variable's unit).
    pub best: Vec<f64>,
    /// The objective there.
    pub objective: f64,
    /// All band metrics there (with the band's ambiguous frequencies).
    pub metrics: BandMetrics,
    /// Whether the best point meets the constraints (if none does, the least violating).
    pub feasible: bool,
    /// The base with the best values: a config for `simulate` and `sweep`.
    pub best_parameters: Parameters,
    /// For each variable, the range along its axis through the best point within
    /// 0.1% of the best objective (its unit); where that is narrower than the
    /// sampling around it, the designs nearest the best known to lie outside it
    /// ([`Self::flat_resolved`]).
    pub flat_range: Vec<(f64, f64)>,
    /// For each variable, whether its flat range is wider than the spacing of the
    /// designs that bound it (false: the flat set is narrower than the sampling,
    /// and `flat_range` only brackets it).
    pub flat_resolved: Vec<bool>,
    /// The neighbourhood `robust` judged over, as a fraction of each range.
    pub robust_radius: f64,
    /// The robust best, the best's worst case and the discontinuities ([`robust`]).
    pub robust: RobustOutcome,
    /// The band frequencies (rad/s, ascending) ambiguous at any design evaluated
    /// within the robust radius of the best, the best included: where responses
    /// coexist, the design a little off may land on the other one even where the
    /// best itself found one response from both starts.
    pub ambiguous_near_best: Vec<f64>,
    /// Designs evaluated.
    pub evaluations: usize,
    /// Simulations run from rest (fewer than designs × frequencies where runs repeat).
    pub runs: usize,
    /// Warm-started runs of the uniqueness check.
    pub check_runs: usize,
    /// Every evaluated design, in order.
    pub samples: Vec<Evaluated>,
}

impl OptimizeResult {
    /// The discontinuities on the best's axes within the robust radius of it: the
    /// best sits next to a jump.
    pub fn jumps_near_best(&self) -> Vec<&Discontinuity> {
        self.robust
            .discontinuities
            .iter()
            .filter(|d| {
                let v = &self.variables[d.variable];
                d.on_best_axis
                    && (d.at - self.best[d.variable]).abs() <= self.robust_radius * (v.hi - v.lo)
            })
            .collect()
    }
}

/// A finished Pareto study.
#[derive(Debug, Clone)]
pub struct ParetoResult {
    /// The varied parameters.
    pub variables: Vec<Variable>,
    /// The two metrics, both minimised.
    pub metrics: (Metric, Metric),
    /// The non-dominated feasible designs' indices in `samples`, by the first metric.
    pub front: Vec<usize>,
    /// Every evaluated design.
    pub samples: Vec<Evaluated>,
    /// Designs evaluated.
    pub evaluations: usize,
    /// Simulations run from rest.
    pub runs: usize,
}

type Payload = Result<BandMetrics, DesignError>;

/// The search's objective: a design's band metrics and its score on `metric`.
fn objective<'a>(
    problem: &'a OptimizeProblem,
    metric: Metric,
    cache: &'a RunCache,
    stop: &'a (dyn Fn() -> bool + Sync),
) -> impl Fn(&[f64]) -> (Score, Payload) + Sync + 'a {
    move |x: &[f64]| {
        if stop() {
            // Asked to stop: the rest of the search runs nothing and is dropped.
            return (Score::FAILED, Err(DesignError::Stopped));
        }
        let outcome = design_metrics(
            problem.needs(),
            &problem.omegas_rad_s,
            problem.profile.as_ref(),
            &problem.parameters_at(x),
            cache,
        );
        let score = match &outcome {
            Ok(m) => problem.score(metric, m),
            Err(_) => Score::FAILED,
        };
        (score, outcome)
    }
}

fn evaluated(samples: Vec<search::Sample<Payload>>) -> Vec<Evaluated> {
    samples
        .into_iter()
        .map(|s| Evaluated {
            feasible: s.score.is_feasible(),
            x: s.x,
            outcome: s.payload,
            stage: s.stage,
        })
        .collect()
}

fn all_failed(samples: &[Evaluated]) -> Option<OptimizeError> {
    if samples.iter().all(|s| s.outcome.is_err()) {
        let message = samples
            .iter()
            .find_map(|s| s.outcome.as_ref().err().map(|e| e.to_string()))
            .unwrap_or_default();
        Some(OptimizeError::AllFailed { message })
    } else {
        None
    }
}

/// Runs a single-objective study ([`Goal::Minimize`]).
pub fn optimize(
    problem: &OptimizeProblem,
    progress: &(dyn Fn(&SearchProgress) + Sync),
) -> crate::Result<OptimizeResult> {
    let r = optimize_until(problem, progress, &|| false)?;
    Ok(r.expect("a study that is never stopped finishes"))
}

/// [`optimize`], asking `stop` before every design's runs: once it says yes, no
/// further design runs and the study returns `None` (for a front end that lets a
/// person interrupt a long study).
pub fn optimize_until(
    problem: &OptimizeProblem,
    progress: &(dyn Fn(&SearchProgress) + Sync),
    stop: &(dyn Fn() -> bool + Sync),
) -> crate::Result<Option<OptimizeResult>> {
    let metric = match problem.goal {
        Goal::Minimize(m) => m,
        Goal::Pareto(a, _) => a,
    };
    let cache = RunCache::new(problem.options.cache_runs);
    let f = objective(problem, metric, &cache, stop);
    let bounds = problem.bounds();
    let outcome = search::minimize(&f, &bounds, &problem.options.search, progress)
        .map_err(|e| OptimizeError::Search(e.to_string()))?;
    if stop() {
        return Ok(None);
    }
    let best_index = outcome.best;
    let flat_range = outcome.flat_range.clone();
    let mut all = outcome.samples;
    if all.iter().all(|s| s.payload.is_err()) {
        return Err(all_failed(&evaluated(all)).expect("all failed").into());
    }
    // The robust analysis's extra designs, logged after the search's.
    let known: Vec<(Vec<f64>, Score)> = all.iter().map(|s| (s.x.clone(), s.score)).collect();
    let global_samples = problem.options.search.samples;
    let mut extra = |xs: &[Vec<f64>], stage: Stage| -> Vec<Score> {
        let done = all.len();
        let results: Vec<(Score, Payload)> = xs.par_iter().map(|x| f(x)).collect();
        let scores = results.iter().map(|r| r.0).collect();
        for (x, (score, payload)) in xs.iter().zip(results) {
            all.push(search::Sample {
                x: x.clone(),
                score,
                payload,
                stage,
            });
        }
        progress(&SearchProgress {
            stage,
            evaluations: done + xs.len(),
            global_samples,
        });
        scores
    };
    let options = RobustOptions::with_radius(problem.robust_radius);
    let robust = robust::analyse(&known, best_index, &bounds, &options, &mut extra);
    if stop() {
        return Ok(None);
    }
    let best = all[best_index].clone();
    let ambiguous_near_best = ambiguous_near(&all, &best.x, &bounds, problem.robust_radius);
    let (flat_range, flat_resolved) =
        resolve_flat(&all, best_index, &problem.options.search, flat_range);
    let samples = evaluated(all);
    let metrics = best.payload.clone().map_err(|e| OptimizeError::AllFailed {
        message: e.to_string(),
    })?;
    Ok(Some(OptimizeResult {
        variables: problem.variables.clone(),
        metric,
        objective: best.score.objective,
        feasible: best.score.is_feasible(),
        best_parameters: problem.parameters_at(&best.x),
        best: best.x,
        metrics,
        flat_range,
        flat_resolved,
        robust_radius: problem.robust_radius,
        robust,
        ambiguous_near_best,
        evaluations: samples.len(),
        runs: cache.runs.load(Ordering::Relaxed),
        check_runs: cache.check_runs.load(Ordering::Relaxed),
        samples,
    }))
}

/// The ambiguous frequencies of every design within ±`radius` of each range around `x`.
fn ambiguous_near(
    samples: &[search::Sample<Payload>],
    x: &[f64],
    bounds: &[(f64, f64)],
    radius: f64,
) -> Vec<f64> {
    let near = |y: &[f64]| {
        y.iter()
            .zip(x)
            .zip(bounds)
            .all(|((y, x), (lo, hi))| (y - x).abs() <= radius * (hi - lo))
    };
    let mut omegas: Vec<f64> = samples
        .iter()
        .filter(|s| near(&s.x))
        .filter_map(|s| s.payload.as_ref().ok())
        .flat_map(|m| m.ambiguous_omegas_rad_s.iter().copied())
        .collect();
    omegas.sort_by(f64::total_cmp);
    omegas.dedup();
    omegas
}

/// The flat ranges as a designer may read them: a range is resolved where it is at
/// least as wide as the gap between each of its ends and the nearest design on the
/// axis known to lie outside it; otherwise (a flat set one sample wide, or a sliver
/// narrower than the designs around it) the range reported is that bracket, the
/// nearest designs outside on either side, marked unresolved.
fn resolve_flat<P>(
    samples: &[search::Sample<P>],
    best: usize,
    options: &SearchOptions,
    ranges: Vec<(f64, f64)>,
) -> (Vec<(f64, f64)>, Vec<bool>) {
    let b = &samples[best];
    let threshold = b.score.objective + options.flat_tolerance_rel * b.score.objective.abs();
    let outside = |s: &Score| !(s.violation <= b.score.violation && s.objective <= threshold);
    let mut resolved = Vec::with_capacity(ranges.len());
    let mut out = Vec::with_capacity(ranges.len());
    for (j, (lo, hi)) in ranges.into_iter().enumerate() {
        let axis = samples.iter().filter(|s| {
            outside(&s.score) && s.x.iter().enumerate().all(|(k, v)| k == j || *v == b.x[k])
        });
        let (mut below, mut above) = (None::<f64>, None::<f64>);
        for s in axis {
            let x = s.x[j];
            if x < lo && below.map_or(true, |v| x > v) {
                below = Some(x);
            }
            if x > hi && above.map_or(true, |v| x < v) {
                above = Some(x);
            }
        }
        let gap = below
            .map_or(0.0, |v| lo - v)
            .max(above.map_or(0.0, |v| v - hi));
        if hi - lo >= gap {
            resolved.push(true);
            out.push((lo, hi));
        } else {
            resolved.push(false);
            out.push((below.unwrap_or(lo), above.unwrap_or(hi)));
        }
    }
    (out, resolved)
}

/// Runs a two-metric study ([`Goal::Pareto`]): the global stage's designs, and
/// those among the feasible ones that no other beats in both metrics.
pub fn pareto(
    problem: &OptimizeProblem,
    progress: &(dyn Fn(&SearchProgress) + Sync),
) -> crate::Result<ParetoResult> {
    let r = pareto_until(problem, progress, &|| false)?;
    Ok(r.expect("a study that is never stopped finishes"))
}

/// [`pareto`], stopped as [`optimize_until`] is.
pub fn pareto_until(
    problem: &OptimizeProblem,
    progress: &(dyn Fn(&SearchProgress) + Sync),
    stop: &(dyn Fn() -> bool + Sync),
) -> crate::Result<Option<ParetoResult>> {
    let (a, b) = match problem.goal {
        Goal::Pareto(a, b) => (a, b),
        Goal::Minimize(m) => (m, m),
    };
    let cache = RunCache::new(problem.options.cache_runs);
    let f = objective(problem, a, &cache, stop);
    let samples = search::sample(&f, &problem.bounds(), &problem.options.search, progress)
        .map_err(|e| OptimizeError::Search(e.to_string()))?;
    if stop() {
        return Ok(None);
    }
    let samples = evaluated(samples);
    if let Some(e) = all_failed(&samples) {
        return Err(e.into());
    }
    let points: Vec<(f64, f64)> = samples
        .iter()
        .map(|s| match (&s.outcome, s.feasible) {
            (Ok(m), true) => (
                m.get(a).unwrap_or(f64::INFINITY),
                m.get(b).unwrap_or(f64::INFINITY),
            ),
            _ => (f64::INFINITY, f64::INFINITY),
        })
        .collect();
    Ok(Some(ParetoResult {
        variables: problem.variables.clone(),
        metrics: (a, b),
        front: search::non_dominated(&points),
        evaluations: samples.len(),
        runs: cache.runs.load(Ordering::Relaxed),
        samples,
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(x: f64, objective: f64) -> search::Sample<()> {
        search::Sample {
            x: vec![x],
            score: Score {
                objective,
                violation: 0.0,
            },
            payload: (),
            stage: Stage::Global,
        }
    }

    /// A flat set one sample wide (the best at 0.5, its neighbours 0.1 away 10%
    /// higher) is not resolved: the range reported is the bracket of the nearest
    /// designs outside, 0.4–0.6, never the zero-width [0.5, 0.5]. A wide flat set
    /// bounded by close probes is resolved and kept.
    #[test]
    fn a_flat_range_is_never_narrower_than_its_sampling() {
        let options = SearchOptions::default();
        let samples = vec![at(0.4, 1.1), at(0.5, 1.0), at(0.6, 1.1)];
        let (r, ok) = resolve_flat(&samples, 1, &options, vec![(0.5, 0.5)]);
        assert_eq!((r, ok), (vec![(0.4, 0.6)], vec![false]));
        let samples = vec![at(0.29, 1.1), at(0.3, 1.0), at(0.5, 1.0), at(0.71, 1.1)];
        let (r, ok) = resolve_flat(&samples, 2, &options, vec![(0.3, 0.7)]);
        assert_eq!((r, ok), (vec![(0.3, 0.7)], vec![true]));
    }
}
