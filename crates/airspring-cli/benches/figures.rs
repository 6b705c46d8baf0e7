//! The full `airspring figures` run on the real binary (6 curves, 5 of them
//! simulated, two time histories, 16 plots, CSVs, summary) at 100 and 200
//! points, adaptive (the default) and in thesis mode; and the sweeps behind it
//! through the library alone.
//!
//! `cargo bench -p airspring-cli --bench figures`

use std::process::Command;
use std::time::Duration;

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
    g.finish();
}

criterion_group!(benches, figures_command);
criterion_main!(benches);
