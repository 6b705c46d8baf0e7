//! One thesis-mode 12 s simulation at h = 0.0002 s (60 000 steps, 120 000
//! right-hand-side evaluations): closed spring and law 2 with the 0.5 in orifice.
//!
//! `cargo bench -p airspring --bench simulate`

use airspring::params::LawKind;
use airspring::run::{simulate, NoRecording};
use airspring::units::M_PER_IN;
use airspring::Parameters;
use criterion::{black_box, criterion_group, criterion_main, Criterion};

fn thesis_runs(c: &mut Criterion) {
    let closed = Parameters::thesis();
    let mut law2 = Parameters::thesis();
    law2.control.law = LawKind::Approach;
    law2.orifice.open_diameter_m = 0.5 * M_PER_IN;
    law2.terrain.omega_rad_s = 6.0;
    let mut g = c.benchmark_group("thesis_mode_12s");
    g.sample_size(30);
    g.bench_function("closed_4rad_s", |b| {
        b.iter(|| simulate(black_box(&closed), &mut NoRecording).unwrap())
    });
    g.bench_function("law2_0.5in_6rad_s", |b| {
        b.iter(|| simulate(black_box(&law2), &mut NoRecording).unwrap())
    });
    g.finish();
}

criterion_group!(benches, thesis_runs);
criterion_main!(benches);
