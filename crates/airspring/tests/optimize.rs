//! Design optimisation on the real model (issue 11 §3): the thesis's own question,
//! the law 2 cut-off that minimises the mean transmissibility over 2–50 rad/s with
//! the 0.5 in orifice, checked against an independent answer from two sweeps.
//! (The optimiser on analytic objectives: `analysis::optimize::search`'s tests.)

use airspring::analysis::optimize::{
    optimize, pareto, run_parameters, Constraint, Goal, OptimizeOptions, OptimizeProblem, Variable,
};
use airspring::analysis::sweep::{sweep, FrequencyGrid, Spacing, SweepSpec};
use airspring::params::{Configuration, IntegratorKind, LawKind, Metric};
use airspring::units::M_PER_IN;
use airspring::Parameters;

fn cutoff_base() -> Parameters {
    let mut p = Parameters::thesis();
    p.control.law = LawKind::ApproachCutoff;
    p.orifice.open_diameter_m = 0.5 * M_PER_IN;
    p.solver.integrator = IntegratorKind::Adaptive;
    p
}

fn band(points: usize) -> Vec<f64> {
    FrequencyGrid::new(2.0, 50.0, points, Spacing::Log)
        .unwrap()
        .omegas_rad_s()
}

/// With the cut-off c, law 2 runs at the band's frequencies ω ≤ c and the open
/// orifice above: the mean T is that of law 2's curve up to c and the accumulated
/// (passive, open) curve beyond. Its minimum over c is therefore where the running
/// sum of (T_accumulated − T_law2) over the frequencies below c is largest — at the
/// crossing of the two curves after which law 2 stays worse. Both curves come from
/// `sweep` here, independently of the optimiser; its cut-off must lie in the grid
/// interval `[ω_k, ω_k+1)` that maximises that sum, and its objective must equal the
/// mean of the combined curve there.
#[test]
fn the_cutoff_optimum_is_where_law_2_crosses_the_accumulated_curve() {
    let base = cutoff_base();
    let omegas = band(100);
    let configurations = [
        Configuration::Law2.into(),
        Configuration::Accumulated.into(),
    ];
    let curves = sweep(
        &SweepSpec {
            base: &base,
            open_diameter_m: base.orifice.open_diameter_m,
            configurations: &configurations,
            omegas_rad_s: &omegas,
        },
        &|| {},
    )
    .unwrap();
    let law2: Vec<f64> = curves[0]
        .points
        .iter()
        .map(|p| p.transmissibility)
        .collect();
    let open: Vec<f64> = curves[1]
        .points
        .iter()
        .map(|p| p.transmissibility)
        .collect();
    // k: law 2 runs at ω_0..=ω_k (none: k = -1, as a cut-off below 2 rad/s).
    let (mut sum, mut best_sum, mut best_k) = (0.0, 0.0, -1i64);
    for k in 0..omegas.len() {
        sum += open[k] - law2[k];
        if sum > best_sum {
            (best_sum, best_k) = (sum, k as i64);
        }
    }
    let k = best_k as usize;
    let (lo, hi) = (omegas[k], omegas[k + 1]);
    let expected_mean =
        (law2[..=k].iter().sum::<f64>() + open[k + 1..].iter().sum::<f64>()) / omegas.len() as f64;
    eprintln!(
        "from the sweeps: law 2 up to ω_{k} = {lo:.4}, passive from {hi:.4} rad/s; mean T {expected_mean:.6} \
         (law 2 {:.4}→{:.4}, accumulated {:.4}→{:.4} there)",
        law2[k], law2[k + 1], open[k], open[k + 1]
    );
    assert!(
        law2[k] < open[k] && law2[k + 1] > open[k + 1],
        "the curves cross in the interval"
    );

    let problem = OptimizeProblem::new(
        base,
        vec![Variable::parse("cutoff_rad_s=2:50").unwrap()],
        Goal::Minimize(Metric::MeanTransmissibility),
        omegas.clone(),
        vec![],
        OptimizeOptions::default(),
    )
    .unwrap();
    let r = optimize(&problem, &|_| {}).unwrap();
    let c = r.best[0];
    eprintln!(
        "optimiser: cut-off {c:.4} rad/s, mean T {:.6}, flat range {:?}; {} evaluations, {} runs",
        r.objective, r.flat_range[0], r.evaluations, r.runs
    );
    assert!(lo <= c && c < hi, "cut-off {c} outside [{lo}, {hi})");
    assert!((r.objective / expected_mean - 1.0).abs() < 1e-12);
    // Every evaluation reuses the two curves' runs: at most 2 runs a frequency.
    assert!(r.runs <= 2 * omegas.len(), "{} runs", r.runs);
    // The flat range holds the optimum's interval and stays within 0.1% of it.
    let (a, b) = r.flat_range[0];
    assert!(
        a <= lo && b >= hi - 1e-3 * (hi - lo) && a >= 2.0 && b <= 50.0,
        "{a}..{b}"
    );
}

/// A run remembered by its parameters is the run: the optimiser's objective at a
/// point equals a direct computation through `simulate` at each frequency.
#[test]
fn a_cached_evaluation_is_the_direct_one() {
    let mut base = cutoff_base();
    base.control.law = LawKind::Skyhook;
    let omegas = band(6);
    let problem = OptimizeProblem::new(
        base,
        vec![Variable::parse("orifice_in=0.2:0.8").unwrap()],
        Goal::Minimize(Metric::MaxTransmissibility),
        omegas.clone(),
        vec![],
        OptimizeOptions {
            search: airspring::analysis::optimize::SearchOptions {
                samples: 4,
                local_iterations: 3,
                flat_bisections: 1,
                ..Default::default()
            },
            cache_runs: true,
        },
    )
    .unwrap();
    let r = optimize(&problem, &|_| {}).unwrap();
    let direct = omegas
        .iter()
        .map(|&w| {
            let q = run_parameters(&r.best_parameters, w);
            airspring::run::simulate(&q, &mut airspring::run::NoRecording)
                .unwrap()
                .transmissibility()
                .unwrap()
        })
        .fold(f64::NEG_INFINITY, f64::max);
    assert_eq!(r.objective, direct);
    assert!((r.best_parameters.orifice.open_diameter_m / M_PER_IN - r.best[0]).abs() < 1e-12);
}

/// A constraint the unconstrained optimum breaks moves the optimum to a feasible
/// design, no better than the free one; and a Pareto study's front is ordered and
/// non-dominated. Law 2's largest T over the band falls slowly as the orifice opens
/// (1.2609 at 0.26 in, 1.2579 at 0.9 in), while its mean T rises past 0.6 in (0.699
/// at 0.58 in, 0.764 at 0.9 in): minimising the largest T opens the orifice fully,
/// and capping the mean at 0.75 holds it back.
#[test]
fn constraints_and_the_front() {
    let omegas = band(8);
    let options = OptimizeOptions {
        search: airspring::analysis::optimize::SearchOptions {
            samples: 9,
            ..Default::default()
        },
        cache_runs: true,
    };
    let var = || vec![Variable::parse("orifice_in=0.05:0.9").unwrap()];
    let mut base = cutoff_base();
    base.control.law = LawKind::Approach;
    let study = |constraints: Vec<Constraint>| {
        optimize(
            &OptimizeProblem::new(
                base,
                var(),
                Goal::Minimize(Metric::MaxTransmissibility),
                omegas.clone(),
                constraints,
                options,
            )
            .unwrap(),
            &|_| {},
        )
        .unwrap()
    };
    let free = study(vec![]);
    let limited = study(vec![
        Constraint::parse("mean-transmissibility<=0.75").unwrap()
    ]);
    eprintln!(
        "free: {:.4} in, max {:.5}, mean {:.5}; mean ≤ 0.75: {:.4} in, max {:.5}, mean {:.5}",
        free.best[0],
        free.objective,
        free.metrics.mean_transmissibility,
        limited.best[0],
        limited.objective,
        limited.metrics.mean_transmissibility,
    );
    assert!(free.feasible && free.best[0] == 0.9 && free.metrics.mean_transmissibility > 0.75);
    assert!(limited.feasible && limited.metrics.mean_transmissibility <= 0.75);
    assert!(limited.best[0] < 0.9 && limited.objective >= free.objective);
    let front = pareto(
        &OptimizeProblem::new(
            base,
            var(),
            Goal::Pareto(Metric::MeanTransmissibility, Metric::MaxTransmissibility),
            omegas,
            vec![],
            options,
        )
        .unwrap(),
        &|_| {},
    )
    .unwrap();
    let pts: Vec<(f64, f64)> = front
        .front
        .iter()
        .map(|&i| {
            let m = front.samples[i].outcome.as_ref().unwrap();
            (m.mean_transmissibility, m.max_transmissibility)
        })
        .collect();
    assert!(!pts.is_empty() && front.evaluations == 9);
    for w in pts.windows(2) {
        assert!(w[0].0 <= w[1].0 && w[0].1 > w[1].1, "{pts:?}");
    }
    // No design dominates a front point; every other design is dominated by one.
    let dominates = |a: (f64, f64), b: (f64, f64)| a.0 <= b.0 && a.1 <= b.1 && a != b;
    for (i, s) in front.samples.iter().enumerate() {
        let m = s.outcome.as_ref().unwrap();
        let q = (m.mean_transmissibility, m.max_transmissibility);
        assert!(
            !pts.iter().any(|p| dominates(q, *p)),
            "{q:?} dominates the front"
        );
        if !front.front.contains(&i) {
            assert!(
                pts.iter().any(|p| dominates(*p, q) || *p == q),
                "{q:?} left off"
            );
        }
    }
}
