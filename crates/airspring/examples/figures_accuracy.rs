//! How close the `figures` sweeps (adaptive defaults, 5 simulated configurations ×
//! N points, 2–50 rad/s) come to tight-tolerance references (rtol 1e-10): the same
//! computation (steady-state stop and its measurement), and full 12 s runs measured
//! after 7 s; and how close thesis mode comes. `figures' runs` are the sweeps as
//! `figures` makes them (the unique-branch curves down in frequency as a
//! continuation, law 1 from rest):
//! `cargo run --release --example figures_accuracy [N] [name prefix]`
//! (`RTOL=…` sets the adaptive runs' rtol).
//!
//! Where law 1 is not periodic within 12 s (bands near 12–14, 20–29 and 47 rad/s)
//! the 12 s reference is itself unsettled: e.g. law 1 at 28.85 rad/s gives
//! T = 0.275 over 7–12 s but 0.518 over 30–40 s, the steady-state value.

use airspring::analysis::continuation::{sweep_continued, Direction};
use airspring::analysis::sweep::{
    sweep, Curve, FrequencyGrid, Spacing, SweepSpec, DEFAULT_OPEN_DIAMETER_M,
};
use airspring::analysis::thesis_figures::{
    CONTINUED, MAX_PERIOD_MULTIPLE as FIGURES_MAX_PERIOD_MULTIPLE,
};
use airspring::params::{Configuration, IntegratorKind};
use airspring::Parameters;

fn curves(base: &Parameters, omegas: &[f64]) -> Vec<Curve> {
    curves_as(base, omegas, false)
}

/// The simulated curves (all named configurations but the analytic mechanical
/// reference), every point from rest, or (`as_figures`) as `figures` runs them.
fn curves_as(base: &Parameters, omegas: &[f64], as_figures: bool) -> Vec<Curve> {
    // The thesis's curves, as figures draws them (the sensing variants of law 2 have
    // their own figure).
    Configuration::ALL
        .iter()
        .filter(|c| {
            !matches!(
                c,
                Configuration::Mechanical | Configuration::Law2Relative | Configuration::Law2Accel
            )
        })
        .map(|&c| {
            let spec = SweepSpec {
                base,
                open_diameter_m: DEFAULT_OPEN_DIAMETER_M,
                configurations: &[c.into()],
                omegas_rad_s: omegas,
            };
            let mut one = if as_figures && CONTINUED.contains(&c) {
                sweep_continued(&spec, Direction::Down, &|| {})
            } else {
                sweep(&spec, &|| {})
            }
            .expect("sweep");
            one.remove(0)
        })
        .collect()
}

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(200);
    let omegas = FrequencyGrid::new(2.0, 50.0, n, Spacing::Log)
        .unwrap()
        .omegas_rad_s();
    let mut fast = Parameters::thesis();
    fast.solver.integrator = IntegratorKind::Adaptive;
    fast.solver.pressure_lag = None;
    if let Some(rtol) = std::env::var("RTOL").ok().and_then(|v| v.parse().ok()) {
        fast.solver.rtol = rtol;
    }
    let mut tight = fast;
    tight.solver.rtol = 1e-10;
    tight.solver.atol = 1e-13;
    tight.solver.steady_state_tolerance = 0.0;
    let thesis = Parameters::thesis();
    let mut full = fast;
    full.solver.steady_state_tolerance = 0.0;
    let mut sst4 = fast;
    sst4.solver.steady_state_tolerance = 1e-4;
    let mut figs = fast;
    figs.solver.max_period_multiple = FIGURES_MAX_PERIOD_MULTIPLE;
    let only: Option<String> = std::env::args().nth(2);
    let full_reference = curves(&tight, &omegas);
    // "The same computation": each row's own steady-state test (the figures' looks
    // for longer cycles) at rtol 1e-10; computed for the multiples the rows use.
    let mut same_references: Vec<(u8, Vec<Curve>)> = Vec::new();
    for (name, base, as_figures) in [
        (
            "figures' runs (adaptive defaults, the unique-branch curves continued, cycles of up to 12 periods)",
            figs,
            true,
        ),
        ("adaptive defaults", fast, false),
        ("adaptive, full 12 s runs", full, false),
        ("adaptive, steady-state tolerance 1e-4", sst4, false),
        ("thesis mode", thesis, false),
    ] {
        if only.as_deref().is_some_and(|o| !name.starts_with(o)) {
            continue;
        }
        let got = curves_as(&base, &omegas, as_figures);
        let m = base.solver.max_period_multiple;
        if !same_references.iter().any(|(k, _)| *k == m) {
            let mut tight_same = fast;
            tight_same.solver.max_period_multiple = m;
            tight_same.solver.rtol = 1e-10;
            tight_same.solver.atol = 1e-13;
            same_references.push((m, curves(&tight_same, &omegas)));
        }
        let same = &same_references.iter().find(|(k, _)| *k == m).unwrap().1;
        let references = [
            ("the same computation at rtol 1e-10", same),
            ("full 12 s runs at rtol 1e-10", &full_reference),
        ];
        for (ref_name, reference) in references {
            println!("{name}: T against {ref_name}, {n} points per curve");
            for (g, r) in got.iter().zip(reference) {
                let errs: Vec<(f64, f64)> = g
                    .points
                    .iter()
                    .zip(&r.points)
                    .map(|(a, b)| {
                        (
                            a.omega_rad_s,
                            (a.transmissibility_maxmin / b.transmissibility_maxmin - 1.0).abs(),
                        )
                    })
                    .collect();
                let worst = errs
                    .iter()
                    .cloned()
                    .fold((0.0, 0.0), |w, e| if e.1 > w.1 { e } else { w });
                let over = errs.iter().filter(|e| e.1 > 5e-3).count();
                let over_at: Vec<String> = errs
                    .iter()
                    .filter(|e| e.1 > 5e-3)
                    .map(|e| format!("{:.1}", e.0))
                    .collect();
                println!(
                    "  {:<12} worst {:.2e} at {:.2} rad/s; {over} of {n} over 0.5% {}",
                    g.label,
                    worst.1,
                    worst.0,
                    if over_at.is_empty() {
                        String::new()
                    } else {
                        format!("(at {} rad/s)", over_at.join(", "))
                    }
                );
            }
        }
    }
}
