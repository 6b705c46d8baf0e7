//! Rides (issue 9): a 2 km class-C ride at 20 m/s (100 s) on the thesis vehicle,
//! adaptive, per configuration, with 1 kHz recording and the ride metrics; the
//! road's synthesis alone; and six configurations side by side (rayon: the five
//! simulated configurations and the closed spring with a unilateral tire).
//!
//! `cargo bench -p airspring --bench ride`

use airspring::analysis::road_ride::{ride, RideSpec};
use airspring::analysis::sweep::{SweepCurve, DEFAULT_OPEN_DIAMETER_M};
use airspring::control::AnyLaw;
use airspring::excitation::AnyTerrain;
use airspring::params::{Configuration, IntegratorKind, RoadClass, TerrainKind, TireContact};
use airspring::physics::AnyFlow;
use airspring::run::{simulate_with, NoRecording};
use airspring::Parameters;
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use rayon::prelude::*;

fn class_c() -> Parameters {
    let mut p = Parameters::thesis();
    p.solver.integrator = IntegratorKind::Adaptive;
    p.terrain.kind = TerrainKind::Iso8608;
    p.terrain.road_class = RoadClass::C;
    p.terrain.speed_m_s = 20.0;
    p.terrain.length_m = 2000.0;
    p.run.duration_s = 100.0;
    p
}

fn spec(p: &Parameters) -> RideSpec<'_> {
    RideSpec {
        base: p,
        profile: None,
        distance_m: Some(2000.0),
        open_diameter_m: DEFAULT_OPEN_DIAMETER_M,
        settle_s: None,
    }
}

const SIMULATED: [Configuration; 5] = [
    Configuration::Closed,
    Configuration::Accumulated,
    Configuration::Law1,
    Configuration::Law2,
    Configuration::Law2Cutoff,
];

fn benches(c: &mut Criterion) {
    let p = class_c();
    for conf in SIMULATED {
        let r = &ride(&spec(&p), &[SweepCurve::Named(conf)]).unwrap()[0];
        println!(
            "{}: {} rhs evaluations, {} events, Wk rms {:.4} m/s²",
            conf.name(),
            r.rhs_evaluations,
            r.events,
            r.metrics.comfort.body_accel_wk_rms_m_s2
        );
    }
    let mut g = c.benchmark_group("ride 2 km class C at 20 m/s");
    g.sample_size(20);
    g.bench_function("road synthesis (FFT, 131072 nodes)", |b| {
        b.iter(|| black_box(AnyTerrain::of(&p).unwrap()))
    });
    let terrain = AnyTerrain::of(&p).unwrap();
    // The choice the issue asks to measure: one evaluation of the road by its
    // defining sum over the harmonics against one lookup on the synthesised grid.
    if let AnyTerrain::Iso8608(road) = &terrain {
        let harmonics = road.spec.harmonics();
        println!("{} harmonics over 2 km", harmonics.len());
        let mut x = 0.0;
        g.bench_function("road by its harmonic sum, one evaluation", |b| {
            b.iter(|| {
                x += 0.37;
                black_box(harmonics.iter().fold(0.0, |z, &(n, a, phi)| {
                    z + a * (std::f64::consts::TAU * n * x + phi).sin()
                }))
            })
        });
        g.bench_function("road on the Hermite grid, one evaluation", |b| {
            b.iter(|| {
                x += 0.37;
                black_box(road.at_distance(x))
            })
        });
    }
    for conf in SIMULATED {
        let (law, d) = conf.law_and_diameter(DEFAULT_OPEN_DIAMETER_M).unwrap();
        let mut q = p;
        q.control.law = law;
        q.orifice.open_diameter_m = d;
        g.bench_function(format!("{} run alone", conf.name()), |b| {
            b.iter(|| {
                let law = AnyLaw::of(&q, None);
                simulate_with(&q, law, terrain.clone(), AnyFlow::new(&q), &mut NoRecording).unwrap()
            })
        });
        g.bench_function(
            format!("{} ride (road, 1 kHz samples, metrics)", conf.name()),
            |b| b.iter(|| ride(&spec(&p), &[SweepCurve::Named(conf)]).unwrap()),
        );
    }
    let mut unilateral = p;
    unilateral.vehicle.tire_contact = TireContact::Unilateral;
    g.bench_function("six configurations side by side", |b| {
        b.iter(|| {
            let (mut five, one) = rayon::join(
                || ride(&spec(&p), &SIMULATED.map(SweepCurve::Named)).unwrap(),
                || {
                    ride(
                        &spec(&unilateral),
                        &[SweepCurve::Named(Configuration::Closed)],
                    )
                    .unwrap()
                },
            );
            five.extend(one);
            black_box(five.par_iter().map(|r| r.rhs_evaluations).sum::<u64>())
        })
    });
    g.finish();
}

criterion_group!(ride_benches, benches);
criterion_main!(ride_benches);
