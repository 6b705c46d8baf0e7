//! The full `airspring figures` run on the real binary (6 curves, 5 of them
//! simulated, two time histories, 16 plots, CSVs, summary) at 100 and 200
//! points, adaptive (the default) and in thesis mode; and the sweeps behind it
//! through the library alone: every point from rest, and as figures makes them.
//!
//! `cargo bench -p airspring-cli --bench figures`

use std::process::Command;
use std::time::Duration;

use airspring::analysis::continuation::{sweep_continued, Direction};
use airspring::analysis::sweep::{
    sweep, FrequencyGrid, Spacing, SweepCurve, SweepSpec, DEFAULT_OPEN_DIAMETER_M,
};
use airspring::params::Configuration;
use airspring::params::IntegratorKind;
use airspring::Parameters;
use criterion::{criterion_group, criterion_main, Criterion};

fn configurations() -> Vec<SweepCurve> {
    Configuration::ALL.iter().map(|&c| c.into()).collect()
}

fn figures_command(c: &mut Criterion) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("figures");
    let mut g = c.benchmark_group("figures");
    g.sample_size(10).measurement_time(Duration::from_secs(20));
    for (name, args) in [
        (
            "airspring figures (100 points, adaptive)",
            vec!["--points", "100"],
        ),
        (
            "airspring figures --points 200 (adaptive)",
            vec!["--points", "200"],
        ),
        (
            "airspring figures --integrator thesis (100 points)",
            vec!["--points", "100", "--integrator", "thesis"],
        ),
    ] {
        g.bench_function(name, |b| {
            b.iter(|| {
                let status = Command::new(env!("CARGO_BIN_EXE_airspring"))
                    .arg("figures")
                    .arg("--out")
                    .arg(&out)
                    .args(&args)
                    .stdout(std::process::Stdio::null())
                    .stderr(std::process::Stdio::null())
                    .status()
                    .unwrap();
                assert!(status.success());
            })
        });
    }
    for (name, integrator, points) in [
        (
            "library sweep, 6 configurations x 200, adaptive",
            IntegratorKind::Adaptive,
            200,
        ),
        (
            "library sweep, 6 configurations x 100, thesis",
            IntegratorKind::Thesis,
            100,
        ),
    ] {
        let mut base = Parameters::thesis();
        base.solver.integrator = integrator;
        base.solver.pressure_lag = None;
        let omegas = FrequencyGrid::new(2.0, 50.0, points, Spacing::Log)
            .unwrap()
            .omegas_rad_s();
        g.bench_function(name, |b| {
            b.iter(|| {
                sweep(
                    &SweepSpec {
                        base: &base,
                        open_diameter_m: DEFAULT_OPEN_DIAMETER_M,
                        configurations: &configurations(),
                        omegas_rad_s: &omegas,
                    },
                    &|| {},
                )
                .unwrap()
            })
        });
    }
    // The sweeps as figures makes them: the unique-branch curves down in frequency
    // as a continuation (secant warm starts, the state test), law 1 from rest, both
    // at once.
    let mut base = Parameters::thesis();
    base.solver.integrator = IntegratorKind::Adaptive;
    base.solver.pressure_lag = None;
    // Cycles of up to 12 driving periods looked for, as figures does.
    base.solver.max_period_multiple = 12;
    let omegas = FrequencyGrid::new(2.0, 50.0, 200, Spacing::Log)
        .unwrap()
        .omegas_rad_s();
    let continued: Vec<SweepCurve> = [
        Configuration::Closed,
        Configuration::Accumulated,
        Configuration::Law2,
        Configuration::Law2Cutoff,
    ]
    .iter()
    .map(|&c| c.into())
    .collect();
    let law1 = [SweepCurve::from(Configuration::Law1)];
    let spec = |configurations| SweepSpec {
        base: &base,
        open_diameter_m: DEFAULT_OPEN_DIAMETER_M,
        configurations,
        omegas_rad_s: &omegas,
    };
    for (name, continuation, from_rest) in [
        ("library, figures' sweeps (x 200): all of them", true, true),
        (
            "library, figures' sweeps (x 200): the 4 continued curves",
            true,
            false,
        ),
        (
            "library, figures' sweeps (x 200): law 1 from rest",
            false,
            true,
        ),
    ] {
        g.bench_function(name, |b| {
            b.iter(|| {
                rayon::join(
                    || {
                        continuation.then(|| {
                            sweep_continued(&spec(&continued), Direction::Down, &|| {}).unwrap()
                        })
                    },
                    || from_rest.then(|| sweep(&spec(&law1), &|| {}).unwrap()),
                )
            })
        });
    }
    g.finish();
}

criterion_group!(benches, figures_command);
criterion_main!(benches);
