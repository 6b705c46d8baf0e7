//! The thesis's own question (issue 11 §3): the law 2 cut-off that minimises the
//! mean transmissibility over 2–50 rad/s (100 log-spaced points) for the thesis
//! vehicle with the 0.5 in orifice, by `analysis::optimize`, beside the crossing of
//! law 2's curve with the accumulated (passive, open) curve from two sweeps.
//!
//! `cargo run --release --example cutoff_study`

use airspring::analysis::optimize::{optimize, Goal, OptimizeProblem, Variable};
use airspring::analysis::sweep::{sweep, FrequencyGrid, Spacing, SweepSpec};
use airspring::params::{Configuration, IntegratorKind, LawKind, Metric};
use airspring::Parameters;

fn main() -> Result<(), airspring::Error> {
    let mut base = Parameters::thesis();
    base.control.law = LawKind::ApproachCutoff;
    base.orifice.open_diameter_m = 0.5 * airspring::units::M_PER_IN;
    base.solver.integrator = IntegratorKind::Adaptive;
    let omegas = FrequencyGrid::new(2.0, 50.0, 100, Spacing::Log)
        .expect("a valid grid")
        .omegas_rad_s();
    let t0 = std::time::Instant::now();
    let problem = OptimizeProblem::new(
        base,
        vec![Variable::parse("cutoff_rad_s=2:50")?],
        Goal::Minimize(Metric::MeanTransmissibility),
        omegas.clone(),
        vec![],
        Default::default(),
    )?;
    let r = optimize(&problem, &|_| {})?;
    println!(
        "optimum cut-off {:.4} rad/s ({:.4} Hz), mean T {:.5}; flat range [{:.4}, {:.4}] rad/s; {} evaluations, {} runs, {:.2} s",
        r.best[0],
        r.best[0] / std::f64::consts::TAU,
        r.objective,
        r.flat_range[0].0,
        r.flat_range[0].1,
        r.evaluations,
        r.runs,
        t0.elapsed().as_secs_f64()
    );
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
    .expect("the sweeps run");
    for (i, w) in omegas.iter().enumerate() {
        let (a, b) = (
            curves[0].points[i].transmissibility,
            curves[1].points[i].transmissibility,
        );
        if i > 0 {
            let (pa, pb) = (
                curves[0].points[i - 1].transmissibility,
                curves[1].points[i - 1].transmissibility,
            );
            if (pa < pb) != (a < b) {
                println!("law 2 and the accumulated curve cross between {:.4} and {w:.4} rad/s (law 2 {pa:.4}→{a:.4}, accumulated {pb:.4}→{b:.4})", omegas[i - 1]);
            }
        }
    }
    let mean9_5 = {
        let mut p = base;
        p.control.cutoff_rad_s = 9.5;
        let pr = OptimizeProblem::new(
            p,
            vec![Variable::parse("cutoff_rad_s=9.4:9.6")?],
            Goal::Minimize(Metric::MeanTransmissibility),
            omegas.clone(),
            vec![],
            Default::default(),
        )?;
        let s = optimize(&pr, &|_| {})?;
        s.objective
    };
    println!("the thesis's 9.5 rad/s: mean T ≈ {mean9_5:.5} (within its own flat step)");
    Ok(())
}
