//! After the search: the design that stays good when it is built a little off
//! (`robust_best`), and where the objective jumps (`discontinuities`).
//!
//! A switched suspension's objective can be discontinuous: where two responses
//! coexist at a band frequency, which one a run lands on can flip with a change of
//! design of 1e-5 of the range, and the mean T jumps with it. The search's best can
//! then be a sliver on the low side of such a jump, useless to build.
//!
//! - **Robust best.** Each design's *worst case* is the worst score (constraint
//!   violation first, then objective) of every evaluated design inside its box of
//!   ±radius × range in each variable (bounds clipped; designs that failed to run
//!   left out). The candidates are the
//!   search's best designs, greedily taken best first and skipping any inside the box
//!   of one already taken (so the flatness probes around the best count once), up to
//!   [`RobustOptions::candidates`]; each gets a stencil along every axis at ±radius
//!   and ±radius/2 (4 designs per variable), evaluated in one parallel batch. The
//!   robust best is the candidate whose worst case is least. Its resolution is the
//!   search's: it is one of the evaluated designs, not a minimiser of its own. In
//!   more than one dimension the stencil does not visit the box's corners; designs
//!   evaluated there by the search count.
//! - **Discontinuities.** Along each variable's axis through the best and through
//!   the robust best (in 1-D: among all designs), neighbouring evaluated designs whose
//!   objectives differ by more than [`RobustOptions::jump_rel`] (relative to the
//!   larger) bracket a possible jump. A bracket wider than
//!   [`RobustOptions::jump_width`] of the range is bisected, keeping the half whose
//!   objectives differ more, while that half still differs by more than `jump_rel`:
//!   a steep but continuous slope halves its difference with each bisection and drops
//!   out, a step keeps it in one half down to any width. A bracket narrower than
//!   `jump_width` is a discontinuity: `at` its middle, `jump` the objective's change
//!   across it going up in the variable. (A slope steeper than `jump_rel /
//!   jump_width`, 1% of the objective over 1e-3 of the range, is one by this
//!   definition: at that resolution it cannot be told from a step.) All brackets bisect together, one parallel
//!   batch a round, within [`RobustOptions::max_probes`] designs; a bracket still
//!   open when they run out is not reported (the nearest the best are bisected
//!   first). The same step found on two axes is reported once.
//!
//! The knife edge shows itself in both: the best's worst case counts the jump's
//! high side, so the robust best moves to where the objective is smooth.

use serde::Serialize;

use super::search::{Score, Stage};

/// Settings of the robust analysis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RobustOptions {
    /// The neighbourhood's half-width, as a fraction of each variable's range.
    pub radius: f64,
    /// A relative difference of the objective above which two designs may lie
    /// across a jump: 1%.
    pub jump_rel: f64,
    /// A jump is localised when its bracket is narrower than this fraction of the
    /// range: 1e-3.
    pub jump_width: f64,
    /// Candidates for the robust best.
    pub candidates: usize,
    /// Designs the bisection of jumps may evaluate.
    pub max_probes: usize,
}

impl RobustOptions {
    /// The defaults with this radius.
    pub fn with_radius(radius: f64) -> Self {
        Self {
            radius,
            jump_rel: 0.01,
            jump_width: 1e-3,
            candidates: 5,
            max_probes: 100,
        }
    }
}

/// A jump of the objective along one variable.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Discontinuity {
    /// The variable's index.
    pub variable: usize,
    /// Where (the middle of a bracket narrower than the jump width; its unit).
    pub at: f64,
    /// The objective's change across it, going up in the variable.
    pub jump: f64,
    /// Whether it was found on the axis through the best design.
    pub on_best_axis: bool,
}

/// A design with its worst case over its neighbourhood.
#[derive(Debug, Clone, PartialEq)]
pub struct Judged {
    /// The design.
    pub x: Vec<f64>,
    /// Its own score.
    pub score: Score,
    /// The worst score inside its neighbourhood (itself included).
    pub worst: Score,
}

/// What the analysis found.
#[derive(Debug, Clone, PartialEq)]
pub struct RobustOutcome {
    /// The candidate with the least worst case.
    pub robust_best: Judged,
    /// The search's best, judged the same way.
    pub best: Judged,
    /// The jumps found, by variable, then position.
    pub discontinuities: Vec<Discontinuity>,
}

/// Evaluates designs (in parallel, results in order); the stage says why.
pub type Evaluate<'a> = dyn FnMut(&[Vec<f64>], Stage) -> Vec<Score> + 'a;

/// Runs the analysis over the designs `known` (with their scores) the search
/// evaluated, `best` the index of its best; `evaluate` runs the extra designs.
pub fn analyse(
    known: &[(Vec<f64>, Score)],
    best: usize,
    bounds: &[(f64, f64)],
    options: &RobustOptions,
    evaluate: &mut Evaluate<'_>,
) -> RobustOutcome {
    let mut known = known.to_vec();
    let half: Vec<f64> = bounds
        .iter()
        .map(|(lo, hi)| options.radius * (hi - lo))
        .collect();
    let inside = |c: &[f64], x: &[f64]| {
        c.iter()
            .zip(x)
            .zip(&half)
            .all(|((c, x), h)| (x - c).abs() <= h * (1.0 + 1e-12))
    };
    // Candidates: best first, none inside another's box.
    let mut order: Vec<usize> = (0..known.len())
        .filter(|&i| known[i].1.objective.is_finite())
        .collect();
    order.sort_by(|&i, &j| rank(&known[i].1, &known[j].1).then(i.cmp(&j)));
    order.retain(|&i| i != best);
    order.insert(0, best);
    let mut candidates: Vec<Vec<f64>> = Vec::new();
    for i in order {
        if candidates.len() >= options.candidates.max(1) {
            break;
        }
        if !candidates.iter().any(|c| inside(c, &known[i].0)) {
            candidates.push(known[i].0.clone());
        }
    }
    // Each candidate's stencil along its axes.
    let mut stencil: Vec<Vec<f64>> = Vec::new();
    for c in &candidates {
        for (j, &(lo, hi)) in bounds.iter().enumerate() {
            for f in [-1.0, -0.5, 0.5, 1.0] {
                let mut x = c.clone();
                x[j] = (c[j] + f * half[j]).clamp(lo, hi);
                if !known.iter().any(|(k, _)| *k == x) && !stencil.contains(&x) {
                    stencil.push(x);
                }
            }
        }
    }
    let scores = evaluate(&stencil, Stage::Robust);
    known.extend(stencil.into_iter().zip(scores));
    let judge = |known: &[(Vec<f64>, Score)], c: &[f64]| -> Judged {
        let mut own = Score::FAILED;
        let mut worst: Option<Score> = None;
        for (x, s) in known {
            if x == c {
                own = *s;
            }
            // A design that failed to run says nothing of the objective there.
            let counts = s.objective.is_finite() && inside(c, x);
            if counts && worst.map_or(true, |w| w.is_better_than(s)) {
                worst = Some(*s);
            }
        }
        Judged {
            x: c.to_vec(),
            score: own,
            worst: worst.unwrap_or(own),
        }
    };
    let pick = |known: &[(Vec<f64>, Score)]| -> Judged {
        let mut judged = candidates.iter().map(|c| judge(known, c));
        let first = judged.next().expect("the best is a candidate");
        judged.fold(first, |a, b| {
            if b.worst.is_better_than(&a.worst) {
                b
            } else {
                a
            }
        })
    };
    let robust = pick(&known);
    let best_x = candidates[0].clone();
    let mut axes = vec![(best_x.clone(), true)];
    if robust.x != best_x {
        axes.push((robust.x.clone(), false));
    }
    let discontinuities = jumps(&mut known, &axes, bounds, options, evaluate);
    RobustOutcome {
        robust_best: pick(&known),
        best: judge(&known, &best_x),
        discontinuities,
    }
}

/// The search's order as an [`std::cmp::Ordering`]: better first.
fn rank(a: &Score, b: &Score) -> std::cmp::Ordering {
    if a.is_better_than(b) {
        std::cmp::Ordering::Less
    } else if b.is_better_than(a) {
        std::cmp::Ordering::Greater
    } else {
        std::cmp::Ordering::Equal
    }
}

/// Whether two objectives differ by more than `rel` of the larger.
fn differ(a: f64, b: f64, rel: f64) -> bool {
    a.is_finite() && b.is_finite() && (a - b).abs() > rel * a.abs().max(b.abs())
}

/// An open bracket of a possible jump: along `variable` of the axis `axis`,
/// between `(x, objective)` pairs `a` below and `b` above.
struct Bracket {
    axis: usize,
    variable: usize,
    a: (f64, f64),
    b: (f64, f64),
}

fn jumps(
    known: &mut Vec<(Vec<f64>, Score)>,
    axes: &[(Vec<f64>, bool)],
    bounds: &[(f64, f64)],
    options: &RobustOptions,
    evaluate: &mut Evaluate<'_>,
) -> Vec<Discontinuity> {
    let width: Vec<f64> = bounds
        .iter()
        .map(|(lo, hi)| options.jump_width * (hi - lo))
        .collect();
    let mut open: Vec<Bracket> = Vec::new();
    for (k, (through, _)) in axes.iter().enumerate() {
        for j in 0..bounds.len() {
            // One line once: in 1-D every axis is the same line.
            let same =
                |other: &Vec<f64>| (0..bounds.len()).all(|i| i == j || other[i] == through[i]);
            if axes[..k].iter().any(|(o, _)| same(o)) {
                continue;
            }
            let mut line: Vec<(f64, f64)> = known
                .iter()
                .filter(|(x, _)| {
                    x.iter()
                        .enumerate()
                        .all(|(i, v)| i == j || *v == through[i])
                })
                .map(|(x, s)| (x[j], s.objective))
                .collect();
            line.sort_by(|p, q| p.0.total_cmp(&q.0));
            line.dedup_by(|p, q| p.0 == q.0);
            for w in line.windows(2) {
                if differ(w[0].1, w[1].1, options.jump_rel) {
                    open.push(Bracket {
                        axis: k,
                        variable: j,
                        a: w[0],
                        b: w[1],
                    });
                }
            }
        }
    }
    let mut found: Vec<Discontinuity> = Vec::new();
    let mut probes = 0;
    loop {
        let (done, rest): (Vec<Bracket>, Vec<Bracket>) = open
            .into_iter()
            .partition(|b| b.b.0 - b.a.0 <= width[b.variable]);
        found.extend(done.iter().map(|b| Discontinuity {
            variable: b.variable,
            at: 0.5 * (b.a.0 + b.b.0),
            jump: b.b.1 - b.a.1,
            on_best_axis: axes[b.axis].1,
        }));
        let room = options.max_probes.saturating_sub(probes);
        if rest.is_empty() || room == 0 {
            break;
        }
        // The nearest brackets to the best first, should the probes run short.
        let mut rest = rest;
        rest.sort_by(|p, q| {
            let d = |b: &Bracket| {
                let c = axes[b.axis].0[b.variable];
                (0.5 * (b.a.0 + b.b.0) - c).abs() / width[b.variable]
            };
            (p.axis, d(p))
                .partial_cmp(&(q.axis, d(q)))
                .unwrap_or(std::cmp::Ordering::Equal)
        });
        rest.truncate(room);
        let mids: Vec<Vec<f64>> = rest
            .iter()
            .map(|b| {
                let mut x = axes[b.axis].0.clone();
                x[b.variable] = 0.5 * (b.a.0 + b.b.0);
                x
            })
            .collect();
        probes += mids.len();
        let scores = evaluate(&mids, Stage::Jumps);
        open = Vec::new();
        for ((mut b, x), s) in rest.into_iter().zip(mids).zip(scores) {
            let m = (x[b.variable], s.objective);
            known.push((x, s));
            // The half whose ends differ more; a slope's halves both fall below.
            let (left, right) = ((m.1 - b.a.1).abs(), (b.b.1 - m.1).abs());
            if right >= left {
                b.a = m;
            } else {
                b.b = m;
            }
            if differ(b.a.1, b.b.1, options.jump_rel) {
                open.push(b);
            }
        }
    }
    found.sort_by(|p, q| {
        (p.variable, p.at)
            .partial_cmp(&(q.variable, q.at))
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    let mut merged: Vec<Discontinuity> = Vec::new();
    for d in found {
        match merged.last_mut() {
            // One step bracketed twice (two axes in n-D), not two steps side by side.
            Some(m)
                if m.variable == d.variable
                    && d.at - m.at <= width[d.variable]
                    && (m.jump > 0.0) == (d.jump > 0.0) =>
            {
                m.on_best_axis |= d.on_best_axis;
                if d.jump.abs() > m.jump.abs() {
                    (m.at, m.jump) = (d.at, d.jump);
                }
            }
            _ => merged.push(d),
        }
    }
    merged
}

#[cfg(test)]
mod tests {
    use super::super::search::{minimize, SearchOptions};
    use super::*;

    fn score(objective: f64) -> Score {
        Score {
            objective,
            violation: 0.0,
        }
    }

    /// A knife edge in closed form on [0, 1]: a smooth bowl `0.5 + (x − 0.3)²` with a
    /// sliver `[0.45, 0.452)` 0.2 lower. The 21-point grid lands on 0.45, in the
    /// sliver, so the search's best is there (0.3225 against the bowl's 0.5); its
    /// neighbourhood (±0.02) holds the sliver's edges, where the objective jumps by
    /// ±0.2 (±38%), and the robust best is the bowl's bottom, whose worst case within
    /// ±0.02 is 0.5004. Both edges are localised below 1e-3 of the range.
    #[test]
    fn a_knife_edge_moves_the_robust_best_and_shows_its_jumps() {
        let f = |x: f64| {
            let sliver = if (0.45..0.452).contains(&x) {
                -0.2
            } else {
                0.0
            };
            0.5 + (x - 0.3).powi(2) + sliver
        };
        let g = |x: &[f64]| (score(f(x[0])), ());
        let bounds = [(0.0, 1.0)];
        let r = minimize(&g, &bounds, &SearchOptions::default(), &|_| {}).unwrap();
        let known: Vec<(Vec<f64>, Score)> =
            r.samples.iter().map(|s| (s.x.clone(), s.score)).collect();
        let best = r.best().x[0];
        assert!((0.45..0.452).contains(&best), "the search's best {best}");
        let mut extra = 0;
        let mut eval = |xs: &[Vec<f64>], _: Stage| {
            extra += xs.len();
            xs.iter().map(|x| score(f(x[0]))).collect()
        };
        let options = RobustOptions::with_radius(0.02);
        let out = analyse(&known, r.best, &bounds, &options, &mut eval);
        let rb = out.robust_best.x[0];
        assert!((rb - 0.3).abs() <= 0.05, "robust best {rb}");
        assert!(
            (out.robust_best.worst.objective - 0.5004).abs() < 1e-9,
            "{:?}",
            out.robust_best
        );
        // The best's worst case is the bowl beside the sliver: 0.5 + 0.13² or more.
        assert!(out.best.worst.objective >= 0.5 + 0.13f64.powi(2));
        let near: Vec<_> = out
            .discontinuities
            .iter()
            .filter(|d| (d.at - 0.45).abs() < 1e-3 || (d.at - 0.452).abs() < 1e-3)
            .collect();
        assert_eq!(near.len(), 2, "{:?}", out.discontinuities);
        assert!(near[0].jump < -0.19 && near[1].jump > 0.19, "{near:?}");
        assert!(near.iter().all(|d| d.on_best_axis));
        // A smooth bowl has no jump anywhere else.
        assert_eq!(out.discontinuities.len(), 2, "{:?}", out.discontinuities);
        assert!(extra <= 20 + options.max_probes, "{extra} extra designs");
    }

    /// A steep smooth slope is no jump: `f = e^{5x}` differs by 22% between grid
    /// points, and bisection halves that until it drops out (a slope above
    /// `jump_rel / jump_width`, 10 per range, would not: at this resolution it is one).
    #[test]
    fn a_steep_slope_is_not_a_jump() {
        let f = |x: f64| (5.0 * x).exp();
        let known: Vec<(Vec<f64>, Score)> = (0..=20)
            .map(|k| {
                let x = k as f64 / 20.0;
                (vec![x], score(f(x)))
            })
            .collect();
        let mut eval = |xs: &[Vec<f64>], _: Stage| xs.iter().map(|x| score(f(x[0]))).collect();
        let out = analyse(
            &known,
            0,
            &[(0.0, 1.0)],
            &RobustOptions::with_radius(0.02),
            &mut eval,
        );
        assert!(out.discontinuities.is_empty(), "{:?}", out.discontinuities);
        assert_eq!(out.robust_best.x, vec![0.0]);
    }
}
