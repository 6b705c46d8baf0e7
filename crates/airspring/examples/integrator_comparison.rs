//! Thesis integrator against RK4 and against itself at half the step, closed and
//! open: `cargo run --release --example integrator_comparison`.
//!
//! On the closed spring the right-hand side is smooth and all agree closely; with
//! the orifice open the dead band switches the flow on and off at the step rate
//! (MODEL.md "The dead band makes a sliding mode"), so fixed-step results move
//! with the step by about a percent.

use airspring::params::IntegratorKind;
use airspring::params::LawKind;
use airspring::run::{simulate, NoRecording};
use airspring::units::M_PER_IN;
use airspring::Parameters;

fn t(p: &Parameters) -> f64 {
    simulate(p, &mut NoRecording)
        .expect("run")
        .measurement
        .unwrap_or_default()
        .transmissibility
}

fn main() {
    println!(
        "{:<10} {:>6} {:>7} {:>12} {:>12} {:>12} {:>10} {:>10}",
        "law", "d_in", "ω_rad_s", "T thesis", "T thesis h/2", "T rk4", "h/2 Δ%", "rk4 Δ%"
    );
    for (law, d) in [
        (LawKind::Passive, 0.0),
        (LawKind::Passive, 0.5),
        (LawKind::Position, 0.5),
        (LawKind::Approach, 0.5),
    ] {
        for omega in [4.0, 6.0, 8.0, 10.0, 14.0, 20.0] {
            let mut p = Parameters::thesis();
            p.control.law = law;
            p.orifice.open_diameter_m = d * M_PER_IN;
            p.terrain.omega_rad_s = omega;
            let base = t(&p);
            let mut half = p;
            half.run.step_s /= 2.0;
            let halved = t(&half);
            let mut rk = p;
            rk.solver.integrator = IntegratorKind::Rk4;
            rk.solver.pressure_lag = None;
            let rk4 = t(&rk);
            println!(
                "{:<10} {:>6.2} {:>7.1} {:>12.6} {:>12.6} {:>12.6} {:>+10.3} {:>+10.3}",
                law.name(),
                d,
                omega,
                base,
                halved,
                rk4,
                100.0 * (halved / base - 1.0),
                100.0 * (rk4 / base - 1.0)
            );
        }
    }
}
