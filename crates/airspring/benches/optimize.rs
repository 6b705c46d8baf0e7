//! The cut-off study of issue 11 §3 (1 parameter, 100 frequencies, the thesis
//! vehicle with the 0.5 in orifice, adaptive runs): as `airspring optimize` runs it
//! (runs remembered by their parameters), and with every run simulated afresh.
//! Target: under 5 s on 2 cores.

use airspring::analysis::optimize::{optimize, Goal, OptimizeOptions, OptimizeProblem, Variable};
use airspring::analysis::sweep::{FrequencyGrid, Spacing};
use airspring::params::{IntegratorKind, LawKind, Metric};
use airspring::units::M_PER_IN;
use airspring::Parameters;
use criterion::{criterion_group, criterion_main, Criterion};

fn problem(cache_runs: bool) -> OptimizeProblem {
    let mut base = Parameters::thesis();
    base.control.law = LawKind::ApproachCutoff;
    base.orifice.open_diameter_m = 0.5 * M_PER_IN;
    base.solver.integrator = IntegratorKind::Adaptive;
    OptimizeProblem::new(
        base,
        vec![Variable::parse("cutoff_rad_s=2:50").unwrap()],
        Goal::Minimize(Metric::MeanTransmissibility),
        FrequencyGrid::new(2.0, 50.0, 100, Spacing::Log)
            .unwrap()
            .omegas_rad_s(),
        vec![],
        OptimizeOptions {
            cache_runs,
            ..OptimizeOptions::default()
        },
    )
    .unwrap()
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("cutoff_study");
    g.sample_size(10);
    for (name, cache) in [("as_the_cli_runs_it", true), ("every_run_afresh", false)] {
        let p = problem(cache);
        g.bench_function(name, |b| b.iter(|| optimize(&p, &|_| {}).unwrap()));
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
