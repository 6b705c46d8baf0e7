//! `airspring converge`: transmissibility against tolerance and step, per law.
//!
//! The reference is the adaptive integrator at rtol 1e-10 over the full run
//! (no steady-state stop). The thesis integrator and RK4 run the same model (the
//! thesis's pressure lag off), so their differences from the reference are their
//! integration error; thesis mode itself (lag on) is shown on its own line.

use std::f64::consts::TAU;

use airspring::analysis::sweep::check_sine_drive;
use airspring::params::IntegratorKind;
use airspring::params::LawKind;
use airspring::run::{simulate, NoRecording, RunReport};
use airspring::units::M_PER_IN;
use airspring::Parameters;

use crate::cli::{ConvergeArgs, ScenarioArgs};
use crate::input::{self, bad};
use crate::output::Stdout;

const ADAPTIVE_RTOL: [f64; 5] = [1e-4, 1e-5, 1e-6, 1e-7, 1e-8];
const FIXED_STEPS_S: [f64; 4] = [0.0008, 0.0004, 0.0002, 0.0001];
const REFERENCE_RTOL: f64 = 1e-10;

pub fn run(a: &ConvergeArgs) -> anyhow::Result<()> {
    let scenario = input::load_with(
        &ScenarioArgs {
            path: a.path.clone(),
            law: None,
            orifice: a.orifice,
            omega: a.omega,
            integrator: None,
        },
        |p| {
            if let Some(f) = a.flow_model {
                p.solver.flow_model = f;
            }
            if let Some(h) = a.heat_transfer {
                p.gas.heat_transfer = h;
            }
            if p.uses_air_network() {
                // The network's elements run adaptively, without the thesis's dead band.
                p.solver.integrator = IntegratorKind::Adaptive;
                p.solver.pressure_lag = None;
                p.orifice.dead_band = 0.0;
            }
        },
    )?;
    let mut base = scenario.params;
    // Transmissibility is a steady response to a sine; any other input has none
    // (its "relative difference" would be 0/0).
    if check_sine_drive(&base).is_err() {
        return Err(bad(format!(
            "{}: terrain.kind = {}: converge compares transmissibility, which needs the sine drive",
            scenario.source,
            base.terrain.kind.name()
        )));
    }
    if !a.orifice.given() && base.orifice.open_diameter_m == 0.0 {
        base.orifice.open_diameter_m = 0.5 * M_PER_IN;
    }
    let laws: Vec<LawKind> = if a.law.is_empty() {
        LawKind::ALL.to_vec()
    } else {
        a.law.clone()
    };
    // Each line as soon as it is known: the reference runs take seconds.
    let mut w = Stdout::lock();
    let network = base.uses_air_network();
    writeln!(
        w,
        "{}: flow model {}, heat transfer {}, dead band {}, orifice {:.3} in, driving {} rad/s, {} s; reference: adaptive rtol {REFERENCE_RTOL:e}, atol {:e}, full run{}",
        scenario.source,
        base.solver.flow_model.name(),
        base.gas.heat_transfer.name(),
        base.orifice.dead_band,
        base.orifice.open_diameter_m / M_PER_IN,
        base.terrain.omega_rad_s,
        base.run.duration_s,
        REFERENCE_RTOL * 1e-3,
        if network {
            " (the air network's elements run adaptively only: no fixed-step rows)"
        } else {
            ""
        },
    )?;
    for law in laws {
        let mut p = base;
        p.control.law = law;
        let reference = adaptive(&p, REFERENCE_RTOL, false)?;
        let t_ref = reference.measurement.unwrap_or_default().transmissibility;
        writeln!(
            w,
            "\nlaw {}: reference T = {t_ref:.8} ({} evaluations, {} events)",
            law.name(),
            reference.rhs_evaluations,
            reference.events.map_or(0, |e| e.total())
        )?;
        writeln!(
            w,
            "  {:<38} {:>12} {:>10} {:>9} {:>7} {:>8}",
            "integrator", "T", "rel. diff", "rhs evals", "events", "ev/cycle"
        )?;
        let row = |w: &mut Stdout, name: String, r: &RunReport| {
            let t = r.measurement.unwrap_or_default().transmissibility;
            let cycles = (r.end_time_s - p.run.start_time_s) * p.terrain.omega_rad_s / TAU;
            writeln!(
                w,
                "  {name:<38} {t:>12.8} {:>10.2e} {:>9} {:>7} {:>8}",
                t / t_ref - 1.0,
                r.rhs_evaluations,
                r.events.map_or("—".to_string(), |e| e.total().to_string()),
                r.events.map_or("—".to_string(), |e| format!(
                    "{:.2}",
                    e.total() as f64 / cycles
                ))
            )
        };
        for rtol in ADAPTIVE_RTOL {
            row(
                &mut w,
                format!("adaptive rtol {rtol:e}"),
                &adaptive(&p, rtol, false)?,
            )?;
        }
        row(
            &mut w,
            "adaptive rtol 1e-5, steady-state stop".into(),
            &adaptive(&p, 1e-5, true)?,
        )?;
        if network {
            continue;
        }
        for kind in [IntegratorKind::Thesis, IntegratorKind::Rk4] {
            for h in FIXED_STEPS_S {
                let mut q = p;
                q.solver.integrator = kind;
                q.solver.pressure_lag = Some(false);
                q.run.step_s = h;
                row(
                    &mut w,
                    format!("{} h {h} s", kind.name()),
                    &simulate(&q, &mut NoRecording)?,
                )?;
            }
        }
        let mut q = p;
        q.solver.integrator = IntegratorKind::Thesis;
        q.solver.pressure_lag = Some(true);
        q.run.step_s = 0.0002;
        row(
            &mut w,
            "thesis mode (with lag) h 0.0002 s".into(),
            &simulate(&q, &mut NoRecording)?,
        )?;
    }
    Ok(())
}

fn adaptive(p: &Parameters, rtol: f64, steady: bool) -> anyhow::Result<RunReport> {
    let mut q = *p;
    q.solver.integrator = IntegratorKind::Adaptive;
    q.solver.pressure_lag = Some(false);
    q.solver.rtol = rtol;
    q.solver.atol = rtol * 1e-3;
    if !steady {
        q.solver.steady_state_tolerance = 0.0;
    }
    Ok(simulate(&q, &mut NoRecording)?)
}
