//! Where `figures --points N`'s adaptive runs spend their steps: per configuration,
//! the runs as figures makes them (the unique-branch curves down in frequency as a
//! continuation from the secant predictor, law 1 from rest), with steps, evaluations, simulated time and how
//! many hit the 12 s cap; `-v` lists every run. Cycles of up to 12 driving periods
//! are looked for, as figures does (`MAX_PERIOD_MULTIPLE=3`: the default's 3).
//!
//! `cargo run --release -p airspring --example figures_runs [N] [-v]`

use airspring::analysis::continuation::Predictor;
use airspring::analysis::sweep::{FrequencyGrid, SettledSprung, Spacing, DEFAULT_OPEN_DIAMETER_M};
use airspring::params::{Configuration, IntegratorKind};
use airspring::run::{simulate_from, RunOptions};
use airspring::Parameters;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n: usize = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(200);
    let verbose = args.iter().any(|a| a == "-v");
    let omegas = FrequencyGrid::new(2.0, 50.0, n, Spacing::Log)
        .unwrap()
        .omegas_rad_s();
    let mut base = Parameters::thesis();
    base.solver.integrator = IntegratorKind::Adaptive;
    base.solver.pressure_lag = None;
    if let Some(rtol) = std::env::var("RTOL").ok().and_then(|v| v.parse().ok()) {
        base.solver.rtol = rtol;
    }
    // As figures looks (its MAX_PERIOD_MULTIPLE); `MAX_PERIOD_MULTIPLE=3` for the
    // default test.
    base.solver.max_period_multiple = std::env::var("MAX_PERIOD_MULTIPLE")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(12);
    let warm = [
        Configuration::Closed,
        Configuration::Accumulated,
        Configuration::Law2,
        Configuration::Law2Cutoff,
    ];
    println!("configuration  runs  steps  evaluations  simulated_s  at_cap  cycles");
    for c in Configuration::ALL
        .iter()
        .filter(|c| **c != Configuration::Mechanical)
    {
        let (law, d) = c.law_and_diameter(DEFAULT_OPEN_DIAMETER_M).unwrap();
        let mut p = base;
        p.control.law = law;
        p.orifice.open_diameter_m = d;
        let continued = warm.contains(c);
        let order: Vec<f64> = if continued {
            omegas.iter().rev().copied().collect()
        } else {
            omegas.clone()
        };
        let mut predictor = Predictor::default();
        let (mut steps, mut evals, mut sim, mut cap, mut cycles) = (0, 0, 0.0, 0, 0);
        for w in order {
            let mut q = p;
            q.terrain.omega_rad_s = w;
            let mut rec = SettledSprung {
                settle_time_s: q.run.settle_time_s,
                ..Default::default()
            };
            let o = RunOptions {
                warm_start: if continued {
                    predictor.predict(w)
                } else {
                    None
                },
                air_check_at_rows: false,
            };
            let r = simulate_from(&q, &o, &mut rec).unwrap();
            predictor.took(w, r.period_state, r.steady_state);
            let s = r.steady_state.unwrap();
            steps += r.steps;
            evals += r.rhs_evaluations;
            sim += r.end_time_s;
            cycles += s.cycles;
            if !s.converged {
                cap += 1;
            }
            if verbose {
                println!(
                    "  {:<12} ω {w:7.3}  steps {:5}  evals {:6}  end {:6.2} s  cycles {:3}  converged {}  m {}",
                    c.name(), r.steps, r.rhs_evaluations, r.end_time_s, s.cycles, s.converged, s.period_multiple
                );
            }
        }
        println!(
            "{:<13} {:5} {:6} {:12} {:12.1} {:7} {:7}",
            c.name(),
            omegas.len(),
            steps,
            evals,
            sim,
            cap,
            cycles
        );
    }
}
