//! `airspring measure`: a bench recording through the thesis measurement.

use std::io::{self, Write};
use std::path::Path;

use airspring::analysis::bench::{measure_recording, MeasureOptions, RecordingMeasurement};
use airspring::io::recording::Recording;
use airspring::units::M_PER_IN;
use serde_json::json;

use crate::cli::MeasureArgs;
use crate::input::bad;
use crate::output::{self, note, Files};

/// Reads a data file; a file that cannot be read is bad input.
pub(super) fn read_text(path: &Path) -> anyhow::Result<String> {
    std::fs::read_to_string(path).map_err(|e| bad(format!("cannot read {}: {e}", path.display())))
}

/// Reads and parses a recording; every failure is bad input naming the file.
pub(super) fn read_recording(path: &Path) -> anyhow::Result<Recording> {
    Recording::parse(&read_text(path)?)
        .map_err(|e| bad(format!("recording {}: {e}", path.display())))
}

pub fn run(a: &MeasureArgs) -> anyhow::Result<()> {
    if !(a.settle.is_finite() && a.settle >= 0.0) {
        return Err(bad(format!(
            "--settle {}: the settle time must be a number ≥ 0 (s)",
            a.settle
        )));
    }
    let mut files = Files::new();
    files.input("RECORDING", &a.recording)?;
    let csv = files.output_opt("--out", a.out.as_ref())?;
    let rec = read_recording(&a.recording)?;
    let opts = MeasureOptions {
        settle_time_s: a.settle,
        detrend: a.detrend,
        ..MeasureOptions::default()
    };
    let r = measure_recording(&rec, &opts);
    let end = rec.time_s[rec.len() - 1];
    if r.settled_samples < 2 {
        return Err(bad(format!(
            "recording {}: it ends at {end} s, so no samples lie after the settle time {} s (set --settle)",
            a.recording.display(),
            a.settle
        )));
    }
    if let Some(csv) = &csv {
        let out = Recording {
            time_s: rec.time_s.clone(),
            sprung_abs_m: r.sprung_abs_m.clone(),
            relative_m: r
                .sprung_abs_m
                .iter()
                .zip(&r.tire_abs_m)
                .map(|(s, t)| s - t)
                .collect(),
        };
        csv.write(&format!("CSV, {} rows", out.len()), |w| out.write_csv(w))?;
    }
    let m = &r.measurement;
    if !a.detrend && (m.sprung_response_hz.is_none() || m.tire_response_hz.is_none()) {
        // The thesis measurement assumes signals about zero: ranges that start at 0
        // and upward zero crossings. Potentiometer offsets break both silently.
        note!(
            "warning: {} has a signal with no two upward zero crossings after {} s; if the \
             potentiometers have an offset, the thesis measurement misreads it: try --detrend",
            a.recording.display(),
            a.settle
        );
    }
    if a.json {
        let v = json!({
            "recording": a.recording.display().to_string(),
            "samples": rec.len(),
            "settled_samples": r.settled_samples,
            "settle_time_s": a.settle,
            "detrend": a.detrend,
            "transmissibility": m.transmissibility,
            "transmissibility_maxmin": m.transmissibility_maxmin,
            "sprung_amplitude_m": m.sprung_amplitude_m,
            "tire_amplitude_m": m.tire_amplitude_m,
            "sprung_response_hz": m.sprung_response_hz,
            "tire_response_hz": m.tire_response_hz,
        });
        crate::finite::json(&v, &["sprung_response_hz", "tire_response_hz"])?;
        let text = serde_json::to_string_pretty(&v)?;
        return output::stdout(|w| writeln!(w, "{text}"));
    }
    output::stdout(|w| print_table(w, a, &rec, &r))
}

fn print_table(
    w: &mut dyn Write,
    a: &MeasureArgs,
    rec: &Recording,
    r: &RecordingMeasurement,
) -> io::Result<()> {
    let m = &r.measurement;
    let end = rec.time_s[rec.len() - 1];
    let hz = |f: Option<f64>| {
        f.map_or(
            "— (no two upward zero crossings after the settle time)".to_string(),
            |f| format!("{f:.4} Hz ({:.4} rad/s)", f * std::f64::consts::TAU),
        )
    };
    writeln!(
        w,
        "recording {}: {} samples, {:.4} s to {:.4} s; measured after {} s ({} samples){}",
        a.recording.display(),
        rec.len(),
        rec.time_s[0],
        end,
        a.settle,
        r.settled_samples,
        if a.detrend { ", detrended" } else { "" }
    )?;
    writeln!(
        w,
        "  transmissibility (thesis, (tran1+tran2)/2)  {:.6}",
        m.transmissibility
    )?;
    writeln!(
        w,
        "  transmissibility (max/min after {} s)        {:.6}",
        a.settle, m.transmissibility_maxmin
    )?;
    writeln!(
        w,
        "  sprung-mass amplitude                       {:.6e} m ({:.4} in)",
        m.sprung_amplitude_m,
        m.sprung_amplitude_m / M_PER_IN
    )?;
    writeln!(
        w,
        "  tire-mass amplitude (x_s − relative)        {:.6e} m ({:.4} in)",
        m.tire_amplitude_m,
        m.tire_amplitude_m / M_PER_IN
    )?;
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
    Ok(())
}
