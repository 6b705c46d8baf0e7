//! `airspring impulse`: a free response, its log decrement, the linear prediction.

use airspring::analysis::impulse::{
    analyse_free_response, check_free_decay, simulate_impulse, Excitation, FreeResponse,
    ImpulseOptions, LinearPrediction, DEFAULT_IMPULSE_VELOCITY_M_S,
};
use airspring::error::{
    ImpulseError, DISPLACEMENT_REQUIREMENT, DURATION_REQUIREMENT, NOT_FREE_REQUIREMENT,
    VELOCITY_REQUIREMENT,
};
use airspring::io::{csv::CsvOutput, Exporter};
use airspring::Error;
use serde_json::json;
use std::io::{self, Write};

use crate::cli::{ImpulseArgs, ScenarioArgs};
use crate::input::{self, bad};
use crate::output::{self, note, Files};

pub fn run(a: &ImpulseArgs) -> anyhow::Result<()> {
    let scenario = input::load(&ScenarioArgs {
        path: a.path.clone(),
        law: a.law,
        orifice: a.orifice,
        omega: None,
        integrator: a.integrator,
    })?;
    let excitation = match (a.velocity, a.displacement) {
        (Some(v), _) => Excitation::Velocity(v),
        (None, Some(x)) => Excitation::Displacement(x),
        (None, None) => Excitation::Velocity(DEFAULT_IMPULSE_VELOCITY_M_S),
    };
    let opts = ImpulseOptions {
        excitation,
        duration_s: a.duration,
        cycles: a.cycles,
    };
    // The library's refusals, named by the flags, before any file is touched.
    opts.check()
        .map_err(|e| bad(refusal(&e, &scenario.source, a)))?;
    if a.out.is_some() && a.recording.is_some() {
        return Err(bad(
            "--out writes the simulated response; with --recording nothing is simulated",
        ));
    }
    if a.recording.is_none() {
        // A free decay: a load step forces it, and the levelling valve adds air.
        check_free_decay(&scenario.params).map_err(|e| bad(refusal(&e, &scenario.source, a)))?;
    }
    let mut files = Files::new();
    files.input_opt("PATH", a.path.as_ref())?;
    files.input_opt("--recording", a.recording.as_ref())?;
    let csv = files.output_opt("--out", a.out.as_ref())?;
    let prediction = LinearPrediction::of(&scenario.params);
    let (response, source) = match &a.recording {
        Some(path) => {
            let rec = super::measure::read_recording(path)?;
            let r = analyse_free_response(&rec.time_s, &rec.sprung_abs_m, a.cycles)
                .map_err(|e| bad(format!("recording {}: {e}", path.display())))?;
            (r, format!("recording {}", path.display()))
        }
        None => {
            let report = simulate_impulse(&scenario.params, &opts)
                .map_err(|e| impulse_error(e, &scenario.source, a))?;
            if let Some(t) = report.stroke_exceeded_at_s {
                note!(
                    "warning: the spring left the volume law's stroke at t = {t:.4} s; the thesis clamps the volume there, so the free response past it is the clamped model's"
                );
            }
            if let Some(csv) = &csv {
                csv.write(&format!("CSV, {} rows", report.samples.len()), |w| {
                    CsvOutput.write(&report.samples, w)
                })?;
            }
            let how = match excitation {
                Excitation::Velocity(v) => format!("initial velocity {v} m/s"),
                Excitation::Displacement(x) => format!("initial displacement {x} m"),
            };
            (report.response, format!("{}, {how}", scenario.source))
        }
    };
    if a.json {
        let v = json!({
            "source": source,
            "law": scenario.params.control.law.name(),
            "orifice_diameter_m": scenario.params.orifice.open_diameter_m,
            "measured": response,
            "prediction": prediction,
        });
        crate::finite::json(&v, &[])?;
        let text = serde_json::to_string_pretty(&v)?;
        output::stdout(|w| writeln!(w, "{text}"))
    } else {
        output::stdout(|w| print_table(w, &source, &scenario.params, &response, &prediction))
    }
}

/// An impulse test's error, named by the flag the user typed where it has one
/// (`--duration`, `--velocity`, `--displacement`), else by the scenario's source.
fn impulse_error(e: Error, source: &crate::input::Source, a: &ImpulseArgs) -> anyhow::Error {
    let flag = |key: &str| match key {
        "run.duration_s" => Some(format!("--duration {}", a.duration)),
        "run.initial_sprung_velocity_m_s" => a.velocity.map(|v| format!("--velocity {v}")),
        "run.initial_sprung_displacement_m" => {
            a.displacement.map(|x| format!("--displacement {x}"))
        }
        _ => None,
    };
    match e {
        Error::InvalidParameters(p) => {
            let named: Vec<String> = p
                .problems
                .iter()
                .map(|q| match flag(&q.key) {
                    Some(f) => format!("{f}: {}", q.requirement),
                    None => format!("{source}: {q}"),
                })
                .collect();
            bad(named.join("\n"))
        }
        Error::Impulse(
            e @ (ImpulseError::NoCycles
            | ImpulseError::Velocity(_)
            | ImpulseError::Displacement(_)
            | ImpulseError::Duration(_)
            | ImpulseError::NotFree(_)),
        ) => bad(refusal(&e, source, a)),
        Error::Impulse(e) => {
            let f = a
                .velocity
                .map(|v| format!("--velocity {v}"))
                .or(a.displacement.map(|x| format!("--displacement {x}")))
                .unwrap_or_else(|| source.to_string());
            bad(format!("{f}: {e}"))
        }
        other => anyhow::Error::new(other),
    }
}

/// A refusal of the library's impulse checks as the user typed it: the flag and its
/// value, or the scenario's source and its key.
fn refusal(e: &ImpulseError, source: &crate::input::Source, a: &ImpulseArgs) -> String {
    match e {
        ImpulseError::NoCycles => format!("--cycles {}: at least one cycle is needed", a.cycles),
        ImpulseError::Velocity(v) => format!("--velocity {v}: {VELOCITY_REQUIREMENT}"),
        ImpulseError::Displacement(x) => format!("--displacement {x}: {DISPLACEMENT_REQUIREMENT}"),
        ImpulseError::Duration(d) => format!("--duration {d}: {DURATION_REQUIREMENT}"),
        ImpulseError::NotFree(s) => format!("{source}: {s}: {NOT_FREE_REQUIREMENT}"),
        other => format!("{source}: {other}"),
    }
}

fn print_table(
    w: &mut dyn Write,
    source: &str,
    p: &airspring::Parameters,
    r: &FreeResponse,
    lin: &LinearPrediction,
) -> io::Result<()> {
    writeln!(
        w,
        "impulse test: {source}; law {}, orifice {:.3} in",
        p.control.law.name(),
        p.orifice.open_diameter_m / airspring::units::M_PER_IN
    )?;
    writeln!(
        w,
        "  log decrement over {} cycle(s) from t = {:.4} s (first amplitude {:.4e} m, {} extrema found)",
        r.cycles, r.first_extremum_s, r.first_amplitude_m, r.extrema_found
    )?;
    writeln!(
        w,
        "                               measured    linear, closed    linear, whole accumulator"
    )?;
    writeln!(
        w,
        "  damped frequency (rad/s)   {:>10.4}    {:>14.4}",
        r.damped_frequency_rad_s, lin.closed_damped_frequency_rad_s
    )?;
    writeln!(
        w,
        "  natural frequency (rad/s)  {:>10.4}    {:>14.4}    {:>14.4}",
        r.natural_frequency_rad_s,
        lin.closed_natural_frequency_rad_s,
        lin.accumulated_natural_frequency_rad_s
    )?;
    writeln!(
        w,
        "  natural frequency, tire spring in series (rad/s)  {:>14.4}",
        lin.closed_series_natural_frequency_rad_s
    )?;
    writeln!(
        w,
        "  damped frequency (Hz)      {:>10.4}    {:>14.4}",
        r.damped_frequency_hz,
        lin.closed_damped_frequency_rad_s / std::f64::consts::TAU
    )?;
    writeln!(
        w,
        "  damping ratio              {:>10.5}    {:>14.5}    {:>14.5}",
        r.damping_ratio, lin.closed_damping_ratio, lin.accumulated_damping_ratio
    )?;
    writeln!(w, "  log decrement per cycle    {:>10.5}", r.log_decrement)?;
    writeln!(
        w,
        "  (the linear prediction is MODEL.md's: the sprung mass on the spring with a rigid tire;"
    )?;
    writeln!(
        w,
        "   with the tire spring in series it is a little lower, and the quarter car rings there)"
    )?;
    Ok(())
}
