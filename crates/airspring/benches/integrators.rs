//! One 12 s run per integrator: thesis mode (60 000 fixed steps), RK4 and the
//! adaptive integrator (with and without its steady-state stop); the compressible
//! orifice, and the air network's pipe and heat exchange (issue 10). The evaluation
//! counts are printed once before the timings.
//!
//! `cargo bench -p airspring --bench integrators`

use airspring::params::LawKind;
use airspring::params::{FlowModelKind, HeatTransferKind, IntegratorKind};
use airspring::run::{simulate, NoRecording};
use airspring::units::M_PER_IN;
use airspring::Parameters;
use criterion::{black_box, criterion_group, criterion_main, Criterion};

fn case(
    law: LawKind,
    orifice_in: f64,
    omega: f64,
    kind: IntegratorKind,
    steady: bool,
) -> Parameters {
    let mut p = Parameters::thesis();
    p.control.law = law;
    p.orifice.open_diameter_m = orifice_in * M_PER_IN;
    p.terrain.omega_rad_s = omega;
    p.solver.integrator = kind;
    if !steady {
        p.solver.steady_state_tolerance = 0.0;
    }
    p
}

fn with_flow(mut p: Parameters, f: FlowModelKind) -> Parameters {
    p.solver.flow_model = f;
    p
}

/// An air-network case (issue 10): its elements run without the dead band.
fn network(mut p: Parameters, f: FlowModelKind, h: HeatTransferKind) -> Parameters {
    p.solver.flow_model = f;
    p.gas.heat_transfer = h;
    p.orifice.dead_band = 0.0;
    p
}

fn benches(c: &mut Criterion) {
    use IntegratorKind::*;
    let cases = [
        (
            "thesis-mode closed 4 rad/s",
            case(LawKind::Passive, 0.0, 4.0, Thesis, false),
        ),
        (
            "thesis-mode law2 0.5in 6 rad/s",
            case(LawKind::Approach, 0.5, 6.0, Thesis, false),
        ),
        (
            "rk4 law2 0.5in 6 rad/s",
            case(LawKind::Approach, 0.5, 6.0, Rk4, false),
        ),
        (
            "adaptive closed 4 rad/s 12 s",
            case(LawKind::Passive, 0.0, 4.0, Adaptive, false),
        ),
        (
            "adaptive law2 0.5in 6 rad/s 12 s",
            case(LawKind::Approach, 0.5, 6.0, Adaptive, false),
        ),
        (
            "adaptive law2 0.5in 6 rad/s steady stop",
            case(LawKind::Approach, 0.5, 6.0, Adaptive, true),
        ),
        (
            "adaptive law1 0.5in 6 rad/s steady stop",
            case(LawKind::Position, 0.5, 6.0, Adaptive, true),
        ),
        (
            "adaptive compressible law2 0.5in 6 rad/s steady stop",
            with_flow(
                case(LawKind::Approach, 0.5, 6.0, Adaptive, true),
                FlowModelKind::Compressible,
            ),
        ),
        (
            "network pipe law2 0.5in 6 rad/s steady stop",
            network(
                case(LawKind::Approach, 0.5, 6.0, Adaptive, true),
                FlowModelKind::Pipe,
                HeatTransferKind::None,
            ),
        ),
        (
            "network thesis orifice + heat law2 0.5in 6 rad/s steady stop",
            network(
                case(LawKind::Approach, 0.5, 6.0, Adaptive, true),
                FlowModelKind::Thesis,
                HeatTransferKind::TimeConstant,
            ),
        ),
    ];
    for (name, p) in &cases {
        let r = simulate(p, &mut NoRecording).unwrap();
        eprintln!(
            "{name}: {} rhs evaluations, {} steps, T = {:.6}, end {:.2} s",
            r.rhs_evaluations,
            r.steps,
            r.measurement.unwrap_or_default().transmissibility,
            r.end_time_s
        );
    }
    let mut g = c.benchmark_group("one run");
    g.sample_size(30);
    for (name, p) in &cases {
        g.bench_function(*name, |b| {
            b.iter(|| simulate(black_box(p), &mut NoRecording).unwrap())
        });
    }
    g.finish();
}

criterion_group!(integrators, benches);
criterion_main!(integrators);
