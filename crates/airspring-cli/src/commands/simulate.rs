//! `airspring simulate`: one run, its measurement, optionally its time history.

use airspring::control::AnyLaw;
use airspring::excitation::Terrain;
use airspring::io::{csv::CsvOutput, thesis_output::ThesisOutput, Exporter};
use airspring::params::IntegratorKind;
use airspring::physics::AnyFlow;
use airspring::run::{simulate_with, RunReport, Sample};
use airspring::units::M_PER_IN;
use serde_json::json;

use crate::cli::SimulateArgs;
use crate::input::{self, Scenario};
use crate::output::write_atomic;
use crate::road_args;

pub fn run(a: &SimulateArgs) -> anyhow::Result<()> {
    let mut scenario = input::load(&a.scenario)?;
    let changes = road_args::apply(&mut scenario.params, &a.road)?;
    road_args::set_duration(&mut scenario.params, a.road.settings.distance);
    road_args::validate(&scenario.params, &scenario.source.to_string(), &changes)?;
    if let (Some(csv), Some(dat)) = (&a.out, &a.thesis_out) {
        if super::same_target(csv, dat) {
            return Err(input::bad(format!(
                "--out and --thesis-out both name {}: one file cannot hold both",
                csv.display()
            )));
        }
    }
    for (flag, path) in [("--out", &a.out), ("--thesis-out", &a.thesis_out)] {
        if let Some(p) = path {
            super::check_output_path(flag, p)?;
        }
    }
    let mut samples: Vec<Sample> = Vec::new();
    let p = &scenario.params;
    let terrain = road_args::terrain(p)?;
    let law = AnyLaw::of(p, terrain.driving_frequency_rad_s());
    let report = simulate_with(p, law, terrain, AnyFlow::new(p), &mut samples)?;
    if let Some(path) = &a.out {
        write_atomic(path, |w| CsvOutput.write(&samples, w))?;
    }
    if let Some(path) = &a.thesis_out {
        write_atomic(path, |w| ThesisOutput.write(&samples, w))?;
    }
    if let Some(t) = report.stroke_exceeded_at_s {
        eprintln!(
            "warning: the spring left the volume law's stroke at t = {t:.4} s; the thesis clamps the volume there, so the results past it are the clamped model's"
        );
    }
    if a.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&to_json(&scenario, &report))?
        );
    } else {
        print_table(&scenario, &report);
    }
    Ok(())
}

fn to_json(s: &Scenario, r: &RunReport) -> serde_json::Value {
    // A sine is always measured; a road has no driving frequency (null).
    let measured = r.measurement.is_some();
    let m = &r.measurement.unwrap_or_default();
    json!({
        "terrain": s.params.terrain.kind.name(),
        "transmissibility": measured.then_some(m.transmissibility),
        "transmissibility_maxmin": m.transmissibility_maxmin,
        "sprung_response_hz": m.sprung_response_hz,
        "tire_response_hz": m.tire_response_hz,
        "sprung_amplitude_m": m.sprung_amplitude_m,
        "tire_amplitude_m": m.tire_amplitude_m,
        "air_mass_drift_rel": r.air_mass_drift_rel,
        "stroke_exceeded": r.stroke_exceeded_at_s.is_some(),
        "stroke_exceeded_at_s": r.stroke_exceeded_at_s,
        "steps": r.steps,
        "rhs_evaluations": r.rhs_evaluations,
        "events": r.events.map(|e| e.total()),
        "event_counts": r.events,
        "cycles": cycles(s, r),
        "steady_state": r.steady_state.map(|s| s.converged),
        "subharmonic": r.steady_state.map(|s| s.subharmonic),
        "end_time_s": r.end_time_s,
        "source": s.source.to_string(),
        "law": s.params.control.law.name(),
        "integrator": s.params.solver.integrator.name(),
        "pressure_lag": s.params.solver.uses_pressure_lag(),
        "parameters": s.params,
    })
}

/// Driving periods simulated: the detector's count, or the run's length over the period.
fn cycles(s: &Scenario, r: &RunReport) -> u64 {
    match r.steady_state {
        Some(st) => st.cycles,
        None => {
            let p = &s.params;
            let run_s = r.end_time_s - p.run.start_time_s;
            (run_s * p.terrain.omega_rad_s / std::f64::consts::TAU).floor() as u64
        }
    }
}

fn print_table(s: &Scenario, r: &RunReport) {
    let p = &s.params;
    // The embedded and configured inputs are sines, always measured.
    let m = &r.measurement.unwrap_or_default();
    let hz = |f: Option<f64>| f.map_or("—".to_string(), |f| format!("{f:.4} Hz"));
    let stepping = match p.solver.integrator {
        IntegratorKind::Adaptive => format!("rtol {:e}, atol {:e}", p.solver.rtol, p.solver.atol),
        _ => format!("h = {} s", p.run.step_s),
    };
    println!(
        "{}: law {}, orifice {:.3} in, driving {:.3} rad/s ({:.3} Hz), {} integrator, {stepping}",
        s.source,
        p.control.law.name(),
        p.orifice.open_diameter_m / M_PER_IN,
        p.terrain.omega_rad_s,
        p.terrain.omega_rad_s / std::f64::consts::TAU,
        p.solver.integrator.name(),
    );
    if r.measurement.is_none() {
        println!(
            "  {} road: no driving frequency, no transmissibility (see `airspring ride` for ride metrics)",
            p.terrain.kind.name()
        );
    } else if r.steady_state.is_some() {
        // The adaptive measurement: exact extremes over the last (steady) cycle.
        println!(
            "  transmissibility (max/min, last cycle)      {:.6}",
            m.transmissibility
        );
    } else {
        println!(
            "  transmissibility (thesis, (tran1+tran2)/2)  {:.6}",
            m.transmissibility
        );
        println!(
            "  transmissibility (max/min after {} s)        {:.6}",
            p.run.settle_time_s, m.transmissibility_maxmin
        );
    }
    println!(
        "  sprung-mass response                        {}",
        hz(m.sprung_response_hz)
    );
    println!(
        "  tire-mass response                          {}",
        hz(m.tire_response_hz)
    );
    println!(
        "  air mass drift (relative)                   {:.2e}",
        r.air_mass_drift_rel
    );
    println!(
        "  steps / rhs evaluations                     {} / {}",
        r.steps, r.rhs_evaluations
    );
    if let Some(e) = r.events {
        println!(
            "  events (control / band / slide in / out)    {} ({} / {} / {} / {})",
            e.total(),
            e.control,
            e.dead_band,
            e.sliding_entries,
            e.sliding_exits
        );
    }
    if let Some(st) = r.steady_state {
        println!(
            "  steady state                                {} after {} cycles{}",
            if st.converged {
                "reached"
            } else {
                "not reached"
            },
            st.cycles,
            if st.subharmonic { " (subharmonic)" } else { "" }
        );
    }
}
