//! `airspring simulate`: one run, its measurement, optionally its time history.

use airspring::control::AnyLaw;
use airspring::excitation::Terrain;
use airspring::io::{csv::RunCsv, thesis_output::ThesisOutput, Stream};
use airspring::measure::Window;
use airspring::params::IntegratorKind;
use airspring::params::TerrainKind;
use airspring::params::VehicleKind;
use airspring::physics::AnyFlow;
use airspring::run::{simulate_with, RunReport, Sample};
use airspring::units::M_PER_IN;
use serde_json::json;
use std::io::{self, Write};

use crate::cli::SimulateArgs;
use crate::input::{self, Scenario};
use crate::output::{self, note, Files, Output};
use crate::plot::{self, Role, Series, TimePlot};
use crate::progress::RunProgress;
use crate::road_args;

pub fn run(a: &SimulateArgs) -> anyhow::Result<()> {
    let mut scenario = input::load(&a.scenario)?;
    let changes = road_args::apply(&mut scenario.params, &a.road)?;
    road_args::set_duration(&mut scenario.params, a.road.settings.distance);
    road_args::validate(&scenario.params, &scenario.source.to_string(), &changes)?;
    if scenario.params.terrain.kind == TerrainKind::Sine {
        scenario.require_measurable()?;
    }
    if scenario.params.vehicle.kind != VehicleKind::Quarter {
        return super::simulate_vehicle::run(a, &scenario);
    }
    let mut files = Files::new();
    files.input_opt("PATH", a.scenario.path.as_ref())?;
    road_args::register_profile(&mut files, &scenario.params)?;
    let csv = files.output_opt("--out", a.out.as_ref())?;
    let dat = files.output_opt("--thesis-out", a.thesis_out.as_ref())?;
    if let Some(path) = &a.plot {
        plot::format_of("--plot", path)?;
    }
    let plot_out = files.output_opt("--plot", a.plot.as_ref())?;
    // The time histories stream to their files as the run goes (nothing held in
    // memory); a failed run leaves no file.
    let mut csv_file = csv.as_ref().map(|o| o.begin()).transpose()?;
    let mut dat_file = dat.as_ref().map(|o| o.begin()).transpose()?;
    let cannot = |flag: &str, e: io::Error| anyhow::anyhow!("{flag}: cannot write it: {e}");
    let csv_stream = csv_file
        .as_mut()
        .map(|f| Stream::new(RunCsv::of(&scenario.params), f.writer()))
        .transpose()
        .map_err(|e| cannot("--out", e))?;
    let dat_stream = dat_file
        .as_mut()
        .map(|f| Stream::new(ThesisOutput, f.writer()))
        .transpose()
        .map_err(|e| cannot("--thesis-out", e))?;
    // The plot needs the samples at the end: only then are they kept.
    let kept: Option<Vec<Sample>> = plot_out.as_ref().map(|_| Vec::new());
    let mut streams = ((csv_stream, dat_stream), kept);
    let p = &scenario.params;
    let terrain = road_args::terrain(p)?;
    let law = AnyLaw::of(p, terrain.driving_frequency_rad_s());
    let report = simulate_with(
        p,
        law,
        terrain,
        AnyFlow::new(p),
        &mut RunProgress::new(&mut streams, p.run.start_time_s, p.run.duration_s),
    )?;
    let ((csv_stream, dat_stream), kept) = streams;
    let csv_rows = csv_stream
        .map(|s| s.finish().map(|(_, n)| n))
        .transpose()
        .map_err(|e| cannot("--out", e))?;
    let dat_rows = dat_stream
        .map(|s| s.finish().map(|(_, n)| n))
        .transpose()
        .map_err(|e| cannot("--thesis-out", e))?;
    if let (Some(f), Some(n)) = (csv_file, csv_rows) {
        f.commit(&format!("CSV, {n} rows"))?;
    }
    if let (Some(f), Some(n)) = (dat_file, dat_rows) {
        f.commit(&format!("the thesis program's output.dat, {n} rows"))?;
    }
    if let (Some(out), Some(samples)) = (&plot_out, &kept) {
        history_plot(out, &scenario, &samples[..])?;
    }
    if let Some(m) = &report.measurement {
        let p = &scenario.params;
        match m.window {
            Window::SettleToEnd => note!(
                "warning: the response did not become periodic within the run (steady_state: false): T is the range ratio over run.settle_time_s = {} s to the end, and depends on that window",
                p.run.settle_time_s
            ),
            Window::LastPeriods => note!(
                "warning: the response did not become periodic and the run ends before its settle time run.settle_time_s = {} s: T is taken over its last driving periods, and depends on that window",
                p.run.settle_time_s
            ),
            Window::ThesisAfterSettle | Window::SteadyCycle => {}
        }
    }
    if let Some(t) = report.stroke_exceeded_at_s {
        note!(
            "warning: the spring left the volume law's stroke at t = {t:.4} s; the thesis clamps the volume there, so the results past it are the clamped model's"
        );
    }
    let json = to_json(&scenario, &report);
    output::print_report(&json, OPTIONAL_FIELDS, a.json, |w| {
        print_table(w, &scenario, &report)
    })
}

/// The time history as a person looks at it: the displacements (mm) and, with
/// levelling or a load step, the dead band around the design deflection and a panel of
/// the levelling flow (g/s) and the air added and vented (g).
fn history_plot(out: &Output, s: &Scenario, samples: &[Sample]) -> anyhow::Result<()> {
    let p = &s.params;
    // Thousandths: m → mm, kg → g.
    let milli = |f: &dyn Fn(&Sample) -> f64| -> Vec<(f64, f64)> {
        samples.iter().map(|x| (x.t_s, 1e3 * f(x))).collect()
    };
    let series = |label: &str, points: Vec<(f64, f64)>, role: Role| Series {
        label: label.into(),
        points,
        color: None,
        role,
    };
    let mut motion = vec![
        series(
            "x_s - x_t, suspension deflection (height error)",
            milli(&|x| x.state.deflection_m()),
            Role::Subject,
        ),
        series(
            "x_s, body",
            milli(&|x| x.state.sprung_displacement_m()),
            Role::Compared,
        ),
        series(
            "x_t, tire",
            milli(&|x| x.state.tire_displacement_m()),
            Role::Compared,
        ),
        series("z, road", milli(&|x| x.evaluation.z_m), Role::Reference),
    ];
    if p.levelling.enabled {
        if p.levelling.height_filter_s > 0.0 {
            motion.insert(
                1,
                series(
                    "height error the valve sees (filtered)",
                    milli(&|x| x.levelling.error_m),
                    Role::Compared,
                ),
            );
        }
        let b = p.levelling.dead_band_m;
        // One legend entry for both edges.
        for (label, edge) in [("dead band ±b", b), ("", -b)] {
            let mut s = series(label, milli(&|_| edge), Role::Reference);
            s.color = Some(motion.len() - usize::from(label.is_empty()));
            motion.push(s);
        }
    }
    let title = format!(
        "{}: law {}, {}",
        s.source,
        p.control.law.name(),
        road_args::describe_input(p)
    );
    let subtitle = p.vehicle.has_load_step().then(|| {
        format!(
            "load step {:+} kg at {} s{}",
            p.vehicle.load_step_kg,
            p.vehicle.load_step_time_s,
            if p.levelling.enabled {
                format!(
                    "; levelling: delay {} s, dead band {} mm",
                    p.levelling.delay_s,
                    1e3 * p.levelling.dead_band_m
                )
            } else {
                "; no levelling".to_string()
            }
        )
    });
    let top = TimePlot {
        title: &title,
        subtitle: subtitle.as_deref(),
        y_desc: "displacement (mm)",
        series: &motion,
    };
    if !p.levelling.enabled {
        return plot::time_plot(out, "the time history", &top);
    }
    let air = vec![
        series(
            "levelling flow into the spring (g/s)",
            milli(&|x| x.levelling.flow_kg_s),
            Role::Subject,
        ),
        series(
            "air added (g)",
            milli(&|x| x.levelling.air_added_kg),
            Role::Compared,
        ),
        series(
            "air vented (g)",
            milli(&|x| x.levelling.air_vented_kg),
            Role::Compared,
        ),
    ];
    let bottom = TimePlot {
        title: "the levelling valve",
        subtitle: None,
        y_desc: "flow (g/s), air (g)",
        series: &air,
    };
    plot::stacked_time_plot(out, "the time history with levelling", &[top, bottom])
}

/// The fields of `simulate --json` that are `null` on purpose: no driving frequency
/// (a road), no qualifying crossing, no event count (fixed step), no steady-state
/// test, never out of the stroke, no levelling.
const OPTIONAL_FIELDS: &[&str] = &[
    "transmissibility",
    "transmissibility_body_road",
    "sprung_response_hz",
    "tire_response_hz",
    "stroke_exceeded_at_s",
    "events",
    "event_counts",
    "steady_state",
    "subharmonic",
    "air_added_kg",
    "air_vented_kg",
    "air_balance_relative",
];

fn to_json(s: &Scenario, r: &RunReport) -> serde_json::Value {
    // A sine is always measured; a road has no driving frequency (null).
    let measured = r.measurement.is_some();
    let m = &r.measurement.unwrap_or_default();
    json!({
        "terrain": s.params.terrain.kind.name(),
        "transmissibility": measured.then_some(m.transmissibility),
        "transmissibility_maxmin": m.transmissibility_maxmin,
        "transmissibility_body_road": measured
            .then(|| m.body_over_road(s.params.terrain.amplitude_m))
            .flatten(),
        "sprung_response_hz": m.sprung_response_hz,
        "tire_response_hz": m.tire_response_hz,
        "sprung_amplitude_m": m.sprung_amplitude_m,
        "tire_amplitude_m": m.tire_amplitude_m,
        "measurement_window": m.window,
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
        "levelling": s.params.levelling.enabled,
        "air_added_kg": r.air_ledger.map(|l| l.air_added_kg),
        "air_vented_kg": r.air_ledger.map(|l| l.air_vented_kg),
        "air_balance_relative": r.air_ledger.map(|l| l.air_balance_relative),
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

fn print_table(w: &mut dyn Write, s: &Scenario, r: &RunReport) -> io::Result<()> {
    let p = &s.params;
    // The embedded and configured inputs are sines, always measured.
    let m = &r.measurement.unwrap_or_default();
    let hz = |f: Option<f64>| f.map_or("—".to_string(), |f| format!("{f:.4} Hz"));
    let stepping = match p.solver.integrator {
        IntegratorKind::Adaptive => format!("rtol {:e}, atol {:e}", p.solver.rtol, p.solver.atol),
        _ => format!("h = {} s", p.run.step_s),
    };
    writeln!(
        w,
        "{}: law {}, orifice {:.3} in, {}, {} integrator, {stepping}",
        s.source,
        p.control.law.name(),
        p.orifice.open_diameter_m / M_PER_IN,
        road_args::describe_input(p),
        p.solver.integrator.name(),
    )?;
    if r.measurement.is_none() {
        writeln!(
            w,
            "  {} road: no driving frequency, no transmissibility (see `airspring ride` for ride metrics)",
            p.terrain.kind.name()
        )?;
    } else if r.steady_state.is_some() {
        // The adaptive measurement: exact extremes over its window.
        let over = match m.window {
            Window::SteadyCycle => "steady cycle".to_string(),
            Window::SettleToEnd => format!("{} s to end", p.run.settle_time_s),
            _ => "last periods".to_string(),
        };
        let label = format!("  transmissibility (max/min, {over})");
        writeln!(w, "{label:<46}{:.6}", m.transmissibility)?;
    } else {
        writeln!(
            w,
            "  transmissibility (thesis, (tran1+tran2)/2)  {:.6}",
            m.transmissibility
        )?;
        writeln!(
            w,
            "  transmissibility (max/min after {} s)        {:.6}",
            p.run.settle_time_s, m.transmissibility_maxmin
        )?;
    }
    writeln!(
        w,
        "  sprung-mass response                        {}",
        hz(m.sprung_response_hz)
    )?;
    writeln!(
        w,
        "  tire-mass response                          {}",
        hz(m.tire_response_hz)
    )?;
    writeln!(
        w,
        "  air mass drift (relative)                   {:.2e}",
        r.air_mass_drift_rel
    )?;
    writeln!(
        w,
        "  steps / rhs evaluations                     {} / {}",
        r.steps, r.rhs_evaluations
    )?;
    if let Some(l) = &r.air_ledger {
        writeln!(
            w,
            "  air added / vented (levelling)              {:.4e} / {:.4e} kg (balance {:.1e})",
            l.air_added_kg, l.air_vented_kg, l.air_balance_relative
        )?;
    }
    if let Some(e) = r.events {
        writeln!(
            w,
            "  events (control / band / slide in / out)    {} ({} / {} / {} / {})",
            e.total(),
            e.control,
            e.dead_band,
            e.sliding_entries,
            e.sliding_exits
        )?;
    }
    if let Some(st) = r.steady_state {
        writeln!(
            w,
            "  steady state                                {} after {} cycles{}",
            if st.converged {
                "reached"
            } else {
                "not reached"
            },
            st.cycles,
            if st.subharmonic { " (subharmonic)" } else { "" }
        )?;
    }
    Ok(())
}
