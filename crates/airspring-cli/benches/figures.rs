//! The full `airspring figures` run (6 curves × 100 driving frequencies, 5 of
//! them simulated, two time histories, 16 plots, CSVs, summary) on the real
//! binary, and the sweep behind it through the library alone.
//!
//! `cargo bench -p airspring-cli --bench figures`

use std::process::Command;
use std::time::Duration;

use airspring::analysis::sweep::{
    sweep, Configuration, FrequencyGrid, Spacing, SweepSpec, DEFAULT_OPEN_DIAMETER_M,
};
use airspring::Parameters;
use criterion::{criterion_group, criterion_main, Criterion};

fn figures_command(c: &mut Criterion) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("figures");
    let mut g = c.benchmark_group("figures");
    g.sample_size(10).measurement_time(Duration::from_secs(60));
    g.bench_function("airspring figures (100 points)", |b| {
        b.iter(|| {
            let status = Command::new(env!("CARGO_BIN_EXE_airspring"))
                .arg("figures")
                .arg("--out")
                .arg(&out)
                .stdout(std::process::Stdio::null())
                .status()
                .unwrap();
            assert!(status.success());
        })
    });
    g.bench_function("library sweep, 6 configurations x 100", |b| {
        let base = Parameters::thesis();
        let omegas = FrequencyGrid::new(2.0, 50.0, 100, Spacing::Log)
            .unwrap()
            .omegas_rad_s();
        let configurations = [
            Configuration::Closed,
            Configuration::Accumulated,
            Configuration::Law1,
            Configuration::Law2,
            Configuration::Law2Cutoff,
            Configuration::Mechanical,
        ];
        b.iter(|| {
            sweep(
                &SweepSpec {
                    base: &base,
                    open_diameter_m: DEFAULT_OPEN_DIAMETER_M,
                    configurations: &configurations,
                    omegas_rad_s: &omegas,
                },
                &|| {},
            )
            .unwrap()
        })
    });
    g.finish();
}

criterion_group!(benches, figures_command);
criterion_main!(benches);
