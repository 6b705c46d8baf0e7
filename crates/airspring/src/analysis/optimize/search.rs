//! Bounded minimisation over a box, for objectives that are rough or piecewise
//! constant (the switched suspension's are: a law's cut-off moves the objective
//! only when it passes a grid frequency), knowing nothing of the car.
//!
//! 1. **Global stage**, in parallel (rayon): a grid over the range in 1-D, a Latin
//!    hypercube (McKay, Beckman & Conover 1979; seeded ChaCha8) above.
//! 2. **Local stage** (argmin), bounded:
//!    - 1-D: golden-section search on the bracket around the best grid point (its
//!      neighbours; the whole run of tied points if several share the best value).
//!      Golden section keeps the left part on a tie, which can discard a better step
//!      on a piecewise-constant objective, so ties are broken by a pull of 1e-12
//!      (relative) towards the best grid point;
//!    - n-D: Nelder–Mead from the best few Latin-hypercube points in coordinates
//!      scaled to the unit box (a point outside is evaluated at its projection plus
//!      a penalty on the distance), restarted from its best point with a simplex of
//!      half the size while that still improves.
//! 3. **Flatness**: along each parameter's axis through the best point, the range
//!    within which the objective stays within a relative tolerance (0.1%) of the
//!    best: from the evaluated points on the axis, then bisection of the first step
//!    out.
//!
//! Points are ranked by constraint violation first (0: feasible), then objective
//! ([`Score`]). Every evaluation is kept with its payload, in a deterministic order
//! (a parallel batch is logged in input order), so a search is reproducible.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

mod flatness;
mod local;

use flatness::flatness;
use local::{golden, nelder_mead};

/// How good a point is: the constraint violation first (0 = feasible), then the
/// objective (lower is better).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Score {
    /// The objective.
    pub objective: f64,
    /// How far the point violates the constraints (0 if it meets them).
    pub violation: f64,
}

/// The local solvers' cost of an infeasible point: above any objective they meet.
const INFEASIBLE_COST: f64 = 1e12;
/// The local solvers' cost of a point whose evaluation failed.
const FAILED_COST: f64 = 1e300;

impl Score {
    /// A point whose evaluation failed: worse than any other.
    pub const FAILED: Score = Score {
        objective: f64::INFINITY,
        violation: f64::INFINITY,
    };

    /// Whether the point meets the constraints (and did not fail).
    pub fn is_feasible(&self) -> bool {
        self.violation == 0.0 && self.objective.is_finite()
    }

    /// Whether `self` ranks before `other`.
    pub fn is_better_than(&self, other: &Score) -> bool {
        if self.violation != other.violation {
            self.violation < other.violation
        } else {
            self.objective < other.objective
        }
    }

    /// One number in the same order, for the local solvers.
    fn cost(&self) -> f64 {
        if !(self.objective.is_finite() && self.violation.is_finite()) {
            FAILED_COST
        } else if self.violation > 0.0 {
            INFEASIBLE_COST * (1.0 + self.violation)
        } else {
            self.objective
        }
    }
}

/// Which stage made an evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stage {
    /// The grid or Latin hypercube.
    Global,
    /// Golden section or Nelder–Mead.
    Local,
    /// The flatness probes.
    Flatness,
    /// The neighbourhoods of the robust best's candidates (after the search).
    Robust,
    /// The bisections that localise jumps of the objective (after the search).
    Jumps,
}

impl Stage {
    /// Its name in reports: `global`, `local`, `flatness`, `robust`, `jumps`.
    pub fn name(self) -> &'static str {
        match self {
            Stage::Global => "global",
            Stage::Local => "local",
            Stage::Flatness => "flatness",
            Stage::Robust => "robust",
            Stage::Jumps => "jumps",
        }
    }
}

/// One evaluated point.
#[derive(Debug, Clone, PartialEq)]
pub struct Sample<P> {
    /// The point.
    pub x: Vec<f64>,
    /// Its score.
    pub score: Score,
    /// What the objective function returned besides the score.
    pub payload: P,
    /// Which stage evaluated it.
    pub stage: Stage,
}

/// Where a search is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SearchProgress {
    /// The stage running.
    pub stage: Stage,
    /// Evaluations so far.
    pub evaluations: usize,
    /// The global stage's size (the rest is open-ended but short).
    pub global_samples: usize,
}

/// Settings of a search.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SearchOptions {
    /// Points of the global stage; 0 takes [`Self::default_samples`].
    pub samples: usize,
    /// Seed of the Latin hypercube.
    pub seed: u64,
    /// Iterations at most of each local run (golden section, Nelder–Mead).
    pub local_iterations: u64,
    /// Nelder–Mead starts, from the best distinct global points.
    pub starts: usize,
    /// Nelder–Mead restarts after each start, from its best point.
    pub restarts: u32,
    /// The local stage's resolution, as a fraction of each parameter's range.
    pub x_tolerance: f64,
    /// The flat range: points whose objective is within this fraction of the best's.
    pub flat_tolerance_rel: f64,
    /// Bisections of each end of the flat range.
    pub flat_bisections: u32,
}

impl Default for SearchOptions {
    fn default() -> Self {
        Self {
            samples: 0,
            seed: 11,
            local_iterations: 100,
            starts: 2,
            restarts: 2,
            x_tolerance: 1e-4,
            flat_tolerance_rel: 1e-3,
            flat_bisections: 10,
        }
    }
}

impl SearchOptions {
    /// The global stage's default size for `dims` parameters: a 21-point grid in
    /// 1-D (a twentieth of the range between points), 15 Latin-hypercube points per
    /// parameter above.
    pub fn default_samples(dims: usize) -> usize {
        if dims <= 1 {
            21
        } else {
            15 * dims
        }
    }

    fn samples_for(&self, dims: usize) -> usize {
        if self.samples > 0 {
            self.samples
        } else {
            Self::default_samples(dims)
        }
    }
}

/// A search that cannot run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SearchError {
    /// A bound pair that is not a range.
    #[error("parameter {index}: bounds [{lo}, {hi}] are not a finite range with lo < hi")]
    BadBounds {
        /// Which parameter (0-based).
        index: usize,
        /// Lower bound.
        lo: f64,
        /// Upper bound.
        hi: f64,
    },
    /// No parameter to vary.
    #[error("nothing to vary")]
    NoParameters,
    /// The global stage needs points.
    #[error("a search needs at least 2 global points, got {0}")]
    TooFewSamples(usize),
    /// A global stage past [`crate::limits::MAX_SEARCH_SAMPLES`].
    #[error("a search takes at most {max} global points, got {0}", max = crate::limits::MAX_SEARCH_SAMPLES)]
    TooManySamples(usize),
    /// argmin refused.
    #[error("the local optimiser failed: {0}")]
    Optimiser(String),
    /// A start point of [`minimize_from`] with another dimension than the box.
    #[error("a start point of {got} values for {expected} parameters")]
    StartDimension {
        /// The box's dimension.
        expected: usize,
        /// The start's.
        got: usize,
    },
}

/// The result of a search.
#[derive(Debug, Clone, PartialEq)]
pub struct SearchOutcome<P> {
    /// The best point's index in `samples`.
    pub best: usize,
    /// Every evaluation, in order.
    pub samples: Vec<Sample<P>>,
    /// For each parameter, the range along its axis through the best point within
    /// the flat tolerance of the best objective.
    pub flat_range: Vec<(f64, f64)>,
}

impl<P> SearchOutcome<P> {
    /// The best sample.
    pub fn best(&self) -> &Sample<P> {
        &self.samples[self.best]
    }
}

/// The objective function a search calls: a point to its score and a payload.
pub type Objective<'a, P> = dyn Fn(&[f64]) -> (Score, P) + Sync + 'a;

/// Evaluates and logs.
struct Evaluator<'a, P> {
    f: &'a Objective<'a, P>,
    log: Mutex<Vec<Sample<P>>>,
    count: AtomicUsize,
    global_samples: usize,
    progress: &'a (dyn Fn(&SearchProgress) + Sync),
}

impl<'a, P: Send + Clone> Evaluator<'a, P> {
    fn new(
        f: &'a Objective<'a, P>,
        global_samples: usize,
        progress: &'a (dyn Fn(&SearchProgress) + Sync),
    ) -> Self {
        Self {
            f,
            log: Mutex::new(Vec::new()),
            count: AtomicUsize::new(0),
            global_samples,
            progress,
        }
    }

    /// Checks the box and evaluates its global stage.
    fn start(
        f: &'a Objective<'a, P>,
        bounds: &[(f64, f64)],
        options: &SearchOptions,
        progress: &'a (dyn Fn(&SearchProgress) + Sync),
    ) -> Result<Self, SearchError> {
        check_bounds(bounds)?;
        let n = options.samples_for(bounds.len());
        if n < crate::limits::MIN_SEARCH_SAMPLES {
            return Err(SearchError::TooFewSamples(n));
        }
        // Before the points are allocated.
        if n > crate::limits::MAX_SEARCH_SAMPLES {
            return Err(SearchError::TooManySamples(n));
        }
        let ev = Self::new(f, n, progress);
        ev.eval_many(&global_points(bounds, n, options.seed), Stage::Global);
        Ok(ev)
    }

    fn tick(&self, stage: Stage) {
        let n = self.count.fetch_add(1, Ordering::Relaxed) + 1;
        (self.progress)(&SearchProgress {
            stage,
            evaluations: n,
            global_samples: self.global_samples,
        });
    }

    fn eval(&self, x: &[f64], stage: Stage) -> Score {
        let (score, payload) = (self.f)(x);
        self.tick(stage);
        self.log
            .lock()
            .expect("the log is never poisoned")
            .push(Sample {
                x: x.to_vec(),
                score,
                payload,
                stage,
            });
        score
    }

    fn eval_many(&self, xs: &[Vec<f64>], stage: Stage) {
        let results: Vec<(Score, P)> = xs
            .par_iter()
            .map(|x| {
                let r = (self.f)(x);
                self.tick(stage);
                r
            })
            .collect();
        let mut log = self.log.lock().expect("the log is never poisoned");
        for (x, (score, payload)) in xs.iter().zip(results) {
            log.push(Sample {
                x: x.clone(),
                score,
                payload,
                stage,
            });
        }
    }

    fn snapshot(&self) -> Vec<(Vec<f64>, Score)> {
        self.log
            .lock()
            .expect("the log is never poisoned")
            .iter()
            .map(|s| (s.x.clone(), s.score))
            .collect()
    }

    fn best_index(&self) -> usize {
        best_of(
            self.log
                .lock()
                .expect("the log is never poisoned")
                .iter()
                .map(|s| s.score),
        )
    }

    fn into_samples(self) -> Vec<Sample<P>> {
        self.log.into_inner().expect("the log is never poisoned")
    }
}

/// The index of the best score (the first among equals).
fn best_of(scores: impl Iterator<Item = Score>) -> usize {
    let mut best: Option<(usize, Score)> = None;
    for (i, s) in scores.enumerate() {
        if best.map_or(true, |(_, b)| s.is_better_than(&b)) {
            best = Some((i, s));
        }
    }
    best.map_or(0, |(i, _)| i)
}

fn check_bounds(bounds: &[(f64, f64)]) -> Result<(), SearchError> {
    if bounds.is_empty() {
        return Err(SearchError::NoParameters);
    }
    for (index, &(lo, hi)) in bounds.iter().enumerate() {
        if !(lo.is_finite() && hi.is_finite() && lo < hi) {
            return Err(SearchError::BadBounds { index, lo, hi });
        }
    }
    Ok(())
}

/// The global stage's points: a grid in 1-D (ends included), a Latin hypercube above.
pub fn global_points(bounds: &[(f64, f64)], n: usize, seed: u64) -> Vec<Vec<f64>> {
    let d = bounds.len();
    if d == 1 {
        let (lo, hi) = bounds[0];
        return (0..n)
            .map(|k| {
                if k + 1 == n {
                    vec![hi]
                } else {
                    vec![lo + (hi - lo) * k as f64 / (n - 1) as f64]
                }
            })
            .collect();
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut points = vec![vec![0.0; d]; n];
    for (j, &(lo, hi)) in bounds.iter().enumerate() {
        let mut strata: Vec<usize> = (0..n).collect();
        strata.shuffle(&mut rng);
        for (point, stratum) in points.iter_mut().zip(strata) {
            let u = (stratum as f64 + rng.gen::<f64>()) / n as f64;
            point[j] = lo + (hi - lo) * u;
        }
    }
    points
}

/// Evaluates the global stage only (a Pareto study's sampling).
pub fn sample<P: Send + Clone>(
    f: &Objective<'_, P>,
    bounds: &[(f64, f64)],
    options: &SearchOptions,
    progress: &(dyn Fn(&SearchProgress) + Sync),
) -> Result<Vec<Sample<P>>, SearchError> {
    Ok(Evaluator::start(f, bounds, options, progress)?.into_samples())
}

/// Minimises `f` over the box `bounds`: global stage, local refinement, flatness.
pub fn minimize<P: Send + Clone>(
    f: &Objective<'_, P>,
    bounds: &[(f64, f64)],
    options: &SearchOptions,
    progress: &(dyn Fn(&SearchProgress) + Sync),
) -> Result<SearchOutcome<P>, SearchError> {
    let ev = Evaluator::start(f, bounds, options, progress)?;
    if bounds.len() == 1 {
        golden(&ev, bounds[0], options)?;
    } else {
        nelder_mead(&ev, bounds, options)?;
    }
    let flat_range = flatness(&ev, bounds, options);
    let best = ev.best_index();
    Ok(SearchOutcome {
        best,
        samples: ev.into_samples(),
        flat_range,
    })
}

/// What the Nelder–Mead runs of a local stage did.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct LocalRuns {
    /// Runs (each start and each restart).
    pub runs: u32,
    /// Iterations over all runs.
    pub iterations: u64,
    /// Runs that ended at [`SearchOptions::local_iterations`] rather than by
    /// their tolerance.
    pub at_iteration_limit: u32,
}

impl LocalRuns {
    fn count(&mut self, iterations: u64, limit: u64) {
        self.runs += 1;
        self.iterations += iterations;
        self.at_iteration_limit += u32::from(iterations >= limit);
    }
}

/// The local stage from given points (a fit's starting values, which a global
/// stage would ignore, perhaps with [`global_points`] beside them): the points
/// are evaluated, then Nelder–Mead runs from the best [`SearchOptions::starts`]
/// of them with its restarts as in [`minimize`], in 1-D too. No flatness stage:
/// `flat_range` is empty.
pub fn minimize_from<P: Send + Clone>(
    f: &Objective<'_, P>,
    bounds: &[(f64, f64)],
    starts: &[Vec<f64>],
    options: &SearchOptions,
    progress: &(dyn Fn(&SearchProgress) + Sync),
) -> Result<(SearchOutcome<P>, LocalRuns), SearchError> {
    check_bounds(bounds)?;
    if let Some(s) = starts.iter().find(|s| s.len() != bounds.len()) {
        return Err(SearchError::StartDimension {
            expected: bounds.len(),
            got: s.len(),
        });
    }
    let ev = Evaluator::new(f, starts.len(), progress);
    // The given points stand for the global stage.
    ev.eval_many(starts, Stage::Global);
    let runs = nelder_mead(&ev, bounds, options)?;
    let best = ev.best_index();
    let outcome = SearchOutcome {
        best,
        samples: ev.into_samples(),
        flat_range: Vec::new(),
    };
    Ok((outcome, runs))
}

/// The indices of the non-dominated points among `points` (both coordinates
/// minimised), ordered by the first coordinate; equal points keep the first.
pub fn non_dominated(points: &[(f64, f64)]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..points.len())
        .filter(|&i| points[i].0.is_finite() && points[i].1.is_finite())
        .collect();
    order.sort_by(|&i, &j| {
        points[i]
            .0
            .total_cmp(&points[j].0)
            .then(points[i].1.total_cmp(&points[j].1))
            .then(i.cmp(&j))
    });
    let mut front = Vec::new();
    let mut best_second = f64::INFINITY;
    for i in order {
        if points[i].1 < best_second {
            best_second = points[i].1;
            front.push(i);
        }
    }
    front
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quiet(_: &SearchProgress) {}

    fn run(f: &(dyn Fn(&[f64]) -> f64 + Sync), bounds: &[(f64, f64)]) -> SearchOutcome<()> {
        let g = |x: &[f64]| {
            (
                Score {
                    objective: f(x),
                    violation: 0.0,
                },
                (),
            )
        };
        minimize(&g, bounds, &SearchOptions::default(), &quiet).unwrap()
    }

    /// `f = 2 + 3 (x − 0.3137)²` on [−1, 2]: the minimum at 0.3137 to the local
    /// stage's resolution (1e-4 of the range), and the flat range where
    /// `3 (x − x*)² ≤ 0.1% · 2`, `x* ± sqrt(2e-3/3)`.
    #[test]
    fn a_quadratic_in_one_dimension() {
        let x_star = 0.3137;
        let r = run(&|x| 2.0 + 3.0 * (x[0] - x_star).powi(2), &[(-1.0, 2.0)]);
        let best = r.best();
        assert!((best.x[0] - x_star).abs() < 3e-4, "{:?}", best.x);
        let half = (2e-3f64 / 3.0).sqrt();
        let (a, b) = r.flat_range[0];
        assert!(
            (a - (x_star - half)).abs() < 1e-3 && (b - (x_star + half)).abs() < 1e-3,
            "flat range [{a}, {b}], expected ±{half} around {x_star}"
        );
        assert!(r.samples.len() < 80, "{} evaluations", r.samples.len());
    }

    /// A well: 1 outside [0.42, 0.47], 0.5 inside, on [0, 1]: the grid (spacing 0.05)
    /// has exactly one point in it, 0.45; the search stays in the well, and the flat
    /// range is the well to the bisections' resolution.
    #[test]
    fn a_piecewise_constant_well() {
        let r = run(
            &|x| {
                if (0.42..=0.47).contains(&x[0]) {
                    0.5
                } else {
                    1.0
                }
            },
            &[(0.0, 1.0)],
        );
        assert_eq!(r.best().score.objective, 0.5);
        let (a, b) = r.flat_range[0];
        assert!(
            (a - 0.42).abs() < 1e-3 && (b - 0.47).abs() < 1e-3,
            "[{a}, {b}]"
        );
    }

    /// A step: 1 below 0.6183, 0 from there on. The grid points from 0.65 up tie at
    /// the best; the flat range runs from the step's edge (found by bisection between
    /// the grid points 0.60 and 0.65) to the bound.
    #[test]
    fn a_step_and_its_flat_range() {
        let r = run(&|x| if x[0] >= 0.6183 { 0.0 } else { 1.0 }, &[(0.0, 1.0)]);
        assert_eq!(r.best().score.objective, 0.0);
        let (a, b) = r.flat_range[0];
        assert!((a - 0.6183).abs() < 1e-3 && b == 1.0, "[{a}, {b}]");
    }

    /// Rosenbrock-like valley in 2-D, minimum at (0.7, −0.4): Nelder–Mead from the
    /// Latin hypercube finds it to 1e-3.
    #[test]
    fn a_quadratic_valley_in_two_dimensions() {
        let r = run(
            &|x| 1.0 + (x[0] - 0.7).powi(2) + 10.0 * (x[1] + 0.4 - 0.5 * (x[0] - 0.7)).powi(2),
            &[(-2.0, 2.0), (-2.0, 2.0)],
        );
        let b = &r.best().x;
        assert!(
            (b[0] - 0.7).abs() < 1e-3 && (b[1] + 0.4).abs() < 1e-3,
            "{b:?}"
        );
        // Along x₁'s axis through the optimum: 10 (x₁ + 0.4)² ≤ 1e-3.
        let (lo, hi) = r.flat_range[1];
        let half = (1e-4f64).sqrt();
        assert!(
            (lo + 0.4 + half).abs() < 2e-3 && (hi + 0.4 - half).abs() < 2e-3,
            "[{lo}, {hi}]"
        );
    }

    #[test]
    fn constraints_rank_before_the_objective() {
        // Minimise x on [0, 1] subject to x ≥ 0.3: the optimum is the constraint's edge.
        let g = |x: &[f64]| {
            (
                Score {
                    objective: x[0],
                    violation: (0.3 - x[0]).max(0.0),
                },
                (),
            )
        };
        let r = minimize(&g, &[(0.0, 1.0)], &SearchOptions::default(), &quiet).unwrap();
        let best = r.best();
        assert!(
            best.score.is_feasible() && (best.x[0] - 0.3).abs() < 1e-3,
            "{best:?}"
        );
    }

    #[test]
    fn the_latin_hypercube_has_one_point_in_each_stratum() {
        let pts = global_points(&[(0.0, 1.0), (10.0, 20.0)], 8, 3);
        for j in 0..2 {
            let (lo, hi) = [(0.0, 1.0), (10.0, 20.0)][j];
            let mut strata: Vec<usize> = pts
                .iter()
                .map(|p| ((p[j] - lo) / (hi - lo) * 8.0) as usize)
                .collect();
            strata.sort();
            assert_eq!(strata, (0..8).collect::<Vec<_>>());
        }
        assert_eq!(pts, global_points(&[(0.0, 1.0), (10.0, 20.0)], 8, 3));
    }

    #[test]
    fn the_front_keeps_the_non_dominated() {
        let pts = [
            (1.0, 5.0),
            (2.0, 3.0),
            (2.5, 4.0),
            (3.0, 1.0),
            (1.0, 6.0),
            (4.0, 1.0),
        ];
        assert_eq!(non_dominated(&pts), vec![0, 1, 3]);
    }

    #[test]
    fn bad_bounds_are_refused() {
        let g = |_: &[f64]| (Score::FAILED, ());
        for b in [(1.0, 1.0), (2.0, 1.0), (0.0, f64::NAN)] {
            assert!(matches!(
                minimize(&g, &[b], &SearchOptions::default(), &quiet),
                Err(SearchError::BadBounds { .. })
            ));
        }
        assert_eq!(
            minimize(&g, &[], &SearchOptions::default(), &quiet).unwrap_err(),
            SearchError::NoParameters
        );
    }
}
