//! The flatness stage: along each parameter's axis through the best point, the
//! range within the flat tolerance of the best objective.

use super::{Evaluator, Score, SearchOptions, Stage};

pub(super) fn flatness<P: Send + Clone>(
    ev: &Evaluator<'_, P>,
    bounds: &[(f64, f64)],
    options: &SearchOptions,
) -> Vec<(f64, f64)> {
    let log = ev.snapshot();
    let (x_best, best) = log[ev.best_index()].clone();
    let threshold = best.objective + options.flat_tolerance_rel * best.objective.abs();
    let inside = |s: &Score| s.violation <= best.violation && s.objective <= threshold;
    let mut ranges = Vec::with_capacity(bounds.len());
    for (j, &(lo, hi)) in bounds.iter().enumerate() {
        let mut ends = [x_best[j]; 2];
        for (side, bound) in [lo, hi].into_iter().enumerate() {
            let dir = if side == 0 { -1.0 } else { 1.0 };
            if x_best[j] == bound {
                ends[side] = bound;
                continue;
            }
            // The evaluated points on this axis, this side, nearest first.
            let snapshot = ev.snapshot();
            let mut axis: Vec<(f64, Score)> = snapshot
                .iter()
                .filter(|(x, _)| {
                    (x[j] - x_best[j]) * dir > 0.0
                        && x.iter().enumerate().all(|(k, v)| k == j || *v == x_best[k])
                })
                .map(|(x, s)| (x[j], *s))
                .collect();
            axis.sort_by(|a, b| ((a.0 - x_best[j]) * dir).total_cmp(&((b.0 - x_best[j]) * dir)));
            let mut inner = x_best[j];
            let mut outer = None;
            for (v, s) in &axis {
                if inside(s) {
                    inner = *v;
                } else {
                    outer = Some(*v);
                    break;
                }
            }
            if outer.is_none() {
                // Probe outward: 1/64, 1/16, 1/4 of the way to the bound, then the bound.
                for frac in [1.0 / 64.0, 1.0 / 16.0, 0.25, 1.0] {
                    let v = x_best[j] + frac * (bound - x_best[j]);
                    if (v - inner) * dir <= 0.0 {
                        continue;
                    }
                    let mut x = x_best.clone();
                    x[j] = v;
                    if inside(&ev.eval(&x, Stage::Flatness)) {
                        inner = v;
                    } else {
                        outer = Some(v);
                        break;
                    }
                }
            }
            if let Some(mut out) = outer {
                for _ in 0..options.flat_bisections {
                    let mid = 0.5 * (inner + out);
                    if mid == inner || mid == out {
                        break;
                    }
                    let mut x = x_best.clone();
                    x[j] = mid;
                    if inside(&ev.eval(&x, Stage::Flatness)) {
                        inner = mid;
                    } else {
                        out = mid;
                    }
                }
            }
            ends[side] = inner;
        }
        ranges.push((ends[0], ends[1]));
    }
    ranges
}
