//! The local stage: golden section in 1-D, Nelder–Mead with restarts above
//! (argmin), both logging every evaluation through the search's evaluator.

use argmin::core::{CostFunction, Executor, State};
use argmin::solver::goldensectionsearch::GoldenSectionSearch;
use argmin::solver::neldermead::NelderMead;

use super::{best_of, Evaluator, LocalRuns, SearchError, SearchOptions, Stage, INFEASIBLE_COST};

/// A 1-D cost for argmin, on `t ∈ [1, 2]` mapped onto the bracket `[a, b]` (so that
/// the golden section's tolerance, relative to `|t|`, is one on the bracket).
struct Golden<'e, 'a, P> {
    ev: &'e Evaluator<'a, P>,
    a: f64,
    b: f64,
    pull_to: f64,
    pull: f64,
}

impl<P: Send + Clone> CostFunction for Golden<'_, '_, P> {
    type Param = f64;
    type Output = f64;

    fn cost(&self, t: &f64) -> Result<f64, argmin::core::Error> {
        let x = self.a + (self.b - self.a) * (t - 1.0);
        let score = self.ev.eval(&[x], Stage::Local);
        Ok(score.cost() + self.pull * (x - self.pull_to).abs() / (self.b - self.a))
    }
}

pub(super) fn golden<P: Send + Clone>(
    ev: &Evaluator<'_, P>,
    (lo, hi): (f64, f64),
    options: &SearchOptions,
) -> Result<(), SearchError> {
    let grid = ev.snapshot();
    let n = grid.len();
    let ib = best_of(grid.iter().map(|(_, s)| *s));
    let best = grid[ib].1;
    // The run of grid points tied with the best, and one neighbour each side.
    let first = (0..=ib)
        .rev()
        .take_while(|&k| grid[k].1 == best)
        .last()
        .unwrap_or(ib);
    let last = (ib..n)
        .take_while(|&k| grid[k].1 == best)
        .last()
        .unwrap_or(ib);
    let a = grid[first.saturating_sub(1)].0[0];
    let b = grid[(last + 1).min(n - 1)].0[0];
    let xc = grid[ib].0[0];
    let width = (b - a).max(f64::MIN_POSITIVE);
    let tol = (options.x_tolerance * (hi - lo) / width / 3.0).clamp(1e-12, 0.1);
    let init = (1.0 + (xc - a) / width).clamp(1.0, 2.0);
    let problem = Golden {
        ev,
        a,
        b,
        pull_to: xc,
        pull: 1e-12 * best.cost().abs().clamp(1.0, INFEASIBLE_COST),
    };
    let solver = GoldenSectionSearch::new(1.0, 2.0)
        .and_then(|s| s.with_tolerance(tol))
        .map_err(|e| SearchError::Optimiser(e.to_string()))?;
    Executor::new(problem, solver)
        .configure(|s| s.param(init).max_iters(options.local_iterations))
        .run()
        .map_err(|e| SearchError::Optimiser(e.to_string()))?;
    Ok(())
}

/// An n-D cost for argmin in unit-box coordinates.
struct Simplex<'e, 'a, P> {
    ev: &'e Evaluator<'a, P>,
    bounds: &'e [(f64, f64)],
}

impl<P: Send + Clone> CostFunction for Simplex<'_, '_, P> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, u: &Vec<f64>) -> Result<f64, argmin::core::Error> {
        let mut outside = 0.0;
        let x: Vec<f64> = u
            .iter()
            .zip(self.bounds)
            .map(|(&u, &(lo, hi))| {
                let c = u.clamp(0.0, 1.0);
                outside += (u - c).abs();
                lo + (hi - lo) * c
            })
            .collect();
        let c = self.ev.eval(&x, Stage::Local).cost();
        Ok(c + outside * (1.0 + c.abs()))
    }
}

fn to_unit(x: &[f64], bounds: &[(f64, f64)]) -> Vec<f64> {
    x.iter()
        .zip(bounds)
        .map(|(x, (lo, hi))| (x - lo) / (hi - lo))
        .collect()
}

fn simplex_around(u0: &[f64], step: f64) -> Vec<Vec<f64>> {
    let mut simplex = vec![u0.to_vec()];
    for j in 0..u0.len() {
        let mut v = u0.to_vec();
        v[j] = if u0[j] + step <= 1.0 {
            u0[j] + step
        } else {
            u0[j] - step
        };
        simplex.push(v);
    }
    simplex
}

pub(super) fn nelder_mead<P: Send + Clone>(
    ev: &Evaluator<'_, P>,
    bounds: &[(f64, f64)],
    options: &SearchOptions,
) -> Result<LocalRuns, SearchError> {
    let global = ev.snapshot();
    let mut order: Vec<usize> = (0..global.len()).collect();
    order.sort_by(|&i, &j| {
        let (a, b) = (global[i].1, global[j].1);
        if a.is_better_than(&b) {
            std::cmp::Ordering::Less
        } else if b.is_better_than(&a) {
            std::cmp::Ordering::Greater
        } else {
            i.cmp(&j)
        }
    });
    let mut starts: Vec<Vec<f64>> = Vec::new();
    for i in order {
        if starts.len() >= options.starts.max(1) {
            break;
        }
        let u = to_unit(&global[i].0, bounds);
        if !starts.iter().any(|s| s == &u) {
            starts.push(u);
        }
    }
    let mut runs = LocalRuns::default();
    let mut run = |u0: &[f64], step: f64| -> Result<(Vec<f64>, f64), SearchError> {
        let problem = Simplex { ev, bounds };
        let scale = ev.snapshot()[ev.best_index()].1.cost().abs().max(1e-12);
        let solver = NelderMead::new(simplex_around(u0, step))
            .with_sd_tolerance(options.flat_tolerance_rel * 1e-2 * scale)
            .map_err(|e| SearchError::Optimiser(e.to_string()))?;
        let result = Executor::new(problem, solver)
            .configure(|s| s.max_iters(options.local_iterations))
            .run()
            .map_err(|e| SearchError::Optimiser(e.to_string()))?;
        let state = result.state();
        runs.count(state.get_iter(), options.local_iterations);
        let u = state
            .get_best_param()
            .cloned()
            .unwrap_or_else(|| u0.to_vec());
        Ok((u, state.get_best_cost()))
    };
    for u0 in starts {
        let (mut u, mut cost) = run(&u0, 0.1)?;
        let mut step = 0.05;
        for _ in 0..options.restarts {
            let (u2, cost2) = run(
                &u.iter().map(|v| v.clamp(0.0, 1.0)).collect::<Vec<_>>(),
                step,
            )?;
            let improved = cost - cost2;
            if cost2 < cost {
                (u, cost) = (u2, cost2);
            }
            if improved <= options.flat_tolerance_rel * cost.abs() {
                break;
            }
            step *= 0.5;
        }
    }
    Ok(runs)
}
