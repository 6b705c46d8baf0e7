//! The laws side by side on the thesis vehicle with the 0.5 in orifice (adaptive
//! runs, 100 log-spaced driving frequencies over 2–50 rad/s): the band metrics of
//! `airspring optimize` and T at a few frequencies, with and without hysteresis.
//!
//! `cargo run --release --example laws_compare`

use airspring::analysis::optimize::BandMetrics;
use airspring::analysis::sweep::{sweep, FrequencyGrid, Spacing, SweepCurve, SweepSpec};
use airspring::params::{IntegratorKind, LawKind};
use airspring::units::M_PER_IN;
use airspring::Parameters;

fn main() {
    let omegas = FrequencyGrid::new(2.0, 50.0, 100, Spacing::Log)
        .expect("a valid grid")
        .omegas_rad_s();
    println!(
        "| law | hysteresis (m/s) | mean T | max T | Wk-weighted T | T at 4 / 6 / 10 / 20 rad/s |"
    );
    println!("|---|---|---|---|---|---|");
    for (law, band) in [
        (LawKind::Passive, 0.0),
        (LawKind::Approach, 0.0),
        (LawKind::ApproachCutoff, 0.0),
        (LawKind::ApproachRelative, 0.0),
        (LawKind::ApproachRelative, 0.02),
        (LawKind::Skyhook, 0.0),
        (LawKind::Skyhook, 0.02),
        (LawKind::Groundhook, 0.0),
        (LawKind::HybridHook, 0.0),
    ] {
        let mut p = Parameters::thesis();
        p.control.law = law;
        p.control.hysteresis_m_s = band;
        p.orifice.open_diameter_m = 0.5 * M_PER_IN;
        p.solver.integrator = IntegratorKind::Adaptive;
        let curves = sweep(
            &SweepSpec {
                base: &p,
                open_diameter_m: p.orifice.open_diameter_m,
                configurations: &[SweepCurve::Scenario],
                omegas_rad_s: &omegas,
            },
            &|| {},
        )
        .expect("the sweep runs");
        let t: Vec<f64> = curves[0]
            .points
            .iter()
            .map(|q| q.transmissibility)
            .collect();
        let m = BandMetrics::of(&omegas, &t);
        let at = |w: f64| {
            let mut q = p;
            q.terrain.omega_rad_s = w;
            airspring::run::simulate(&q, &mut airspring::run::NoRecording)
                .expect("runs")
                .transmissibility()
                .unwrap_or(f64::NAN)
        };
        println!(
            "| {} | {band} | {:.4} | {:.3} | {:.4} | {:.3} / {:.3} / {:.3} / {:.3} |",
            law.name(),
            m.mean_transmissibility,
            m.max_transmissibility,
            m.wk_transmissibility,
            at(4.0),
            at(6.0),
            at(10.0),
            at(20.0)
        );
    }
}
