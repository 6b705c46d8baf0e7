//! The full car (issue 21): four switched corners (law 2) on a 1 km class C road at
//! 20 m/s, both tracks the single-track road until the two-track road lands. The
//! target is a median under 250 ms; the counts are printed once before the timings.
//!
//! `cargo bench -p airspring --bench vehicle`

use airspring::params::{
    BodyParams, IntegratorKind, LawKind, RoadClass, TerrainKind, VehicleKind, VehicleLayout,
};
use airspring::run::vehicle::{simulate_vehicle, NoVehicleRecording};
use airspring::Parameters;
use criterion::{black_box, criterion_group, criterion_main, Criterion};

fn full_car() -> VehicleLayout {
    let mut p = Parameters::thesis();
    p.solver.integrator = IntegratorKind::Adaptive;
    p.orifice.dead_band = 0.0;
    p.control.law = LawKind::Approach;
    p.terrain.kind = TerrainKind::Iso8608;
    p.terrain.road_class = RoadClass::C;
    p.terrain.speed_m_s = 20.0;
    p.terrain.length_m = 1000.0;
    p.run.duration_s = 1000.0 / 20.0;
    VehicleLayout::uniform(VehicleKind::Full, BodyParams::default(), &p)
}

fn benches(c: &mut Criterion) {
    let layout = full_car();
    let r = simulate_vehicle(&layout, &mut NoVehicleRecording).unwrap();
    let switches: u64 = r.corners.iter().map(|c| c.law_switches).sum();
    println!(
        "full car, law 2, 1 km class C at 20 m/s: {} steps, {} rhs evaluations, {switches} law switches",
        r.steps, r.rhs_evaluations
    );
    let mut g = c.benchmark_group("vehicle 1 km class C at 20 m/s");
    g.sample_size(10);
    g.bench_function("full car, four corners on law 2", |b| {
        b.iter(|| black_box(simulate_vehicle(&layout, &mut NoVehicleRecording).unwrap()))
    });
    g.finish();
}

criterion_group!(vehicle, benches);
criterion_main!(vehicle);
