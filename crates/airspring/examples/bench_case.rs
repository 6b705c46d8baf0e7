//! One benchmark case of `benches/integrators.rs`, run 20 times: for counting
//! instructions under callgrind, which a loaded machine does not disturb as it does
//! criterion's times (docs/PERFORMANCE.md). Built with symbols by the profiling
//! profile:
//!
//! `cargo build --profile profiling -p airspring --example bench_case`
//! `valgrind --tool=callgrind --callgrind-out-file=/dev/null target/profiling/examples/bench_case thesis-closed`
//!
//! Cases: thesis-closed, thesis-law2, rk4-law2, adaptive-closed, adaptive-law2,
//! adaptive-law1, compressible-law2.

use airspring::params::{FlowModelKind, IntegratorKind, LawKind};
use airspring::run::{simulate, NoRecording};
use airspring::units::M_PER_IN;
use airspring::Parameters;
fn main() {
    let which = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "thesis-closed".into());
    let mut p = Parameters::thesis();
    let (law, d, w, kind, steady, flow) = match which.as_str() {
        "thesis-closed" => (
            LawKind::Passive,
            0.0,
            4.0,
            IntegratorKind::Thesis,
            false,
            FlowModelKind::Thesis,
        ),
        "thesis-law2" => (
            LawKind::Approach,
            0.5,
            6.0,
            IntegratorKind::Thesis,
            false,
            FlowModelKind::Thesis,
        ),
        "rk4-law2" => (
            LawKind::Approach,
            0.5,
            6.0,
            IntegratorKind::Rk4,
            false,
            FlowModelKind::Thesis,
        ),
        "adaptive-closed" => (
            LawKind::Passive,
            0.0,
            4.0,
            IntegratorKind::Adaptive,
            false,
            FlowModelKind::Thesis,
        ),
        "adaptive-law2" => (
            LawKind::Approach,
            0.5,
            6.0,
            IntegratorKind::Adaptive,
            true,
            FlowModelKind::Thesis,
        ),
        "adaptive-law1" => (
            LawKind::Position,
            0.5,
            6.0,
            IntegratorKind::Adaptive,
            true,
            FlowModelKind::Thesis,
        ),
        "compressible-law2" => (
            LawKind::Approach,
            0.5,
            6.0,
            IntegratorKind::Adaptive,
            true,
            FlowModelKind::Compressible,
        ),
        other => {
            eprintln!("unknown case {other}");
            std::process::exit(2);
        }
    };
    p.control.law = law;
    p.orifice.open_diameter_m = d * M_PER_IN;
    p.terrain.omega_rad_s = w;
    p.solver.integrator = kind;
    p.solver.flow_model = flow;
    if !steady {
        p.solver.steady_state_tolerance = 0.0;
    }
    let mut t = 0.0;
    for _ in 0..20 {
        t += simulate(&p, &mut NoRecording)
            .unwrap()
            .transmissibility()
            .unwrap();
    }
    println!("{t}");
}
