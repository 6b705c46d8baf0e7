//! `airspring comfort`: ISO 2631-1 comfort metrics of a measured acceleration.

use airspring::analysis::ride::comfort;
use airspring::io::acceleration;
use airspring::measure::iso2631::table_departure;
use serde_json::json;

use crate::cli::ComfortArgs;
use crate::finite;
use crate::input::bad;
use crate::output::{self, note, Files};

pub fn run(a: &ComfortArgs) -> anyhow::Result<()> {
    let path = &a.recording;
    Files::new().input("RECORDING.csv", path)?;
    let text = std::fs::read_to_string(path)
        .map_err(|e| bad(format!("cannot read {}: {e}", path.display())))?;
    let rec = acceleration::parse(&text, a.column.as_deref())
        .map_err(|e| bad(format!("{}: {e}", path.display())))?;
    if !a.settle.is_finite() || a.settle < 0.0 {
        return Err(bad(format!(
            "--settle {}: must be a number ≥ 0 (s)",
            a.settle
        )));
    }
    let c = comfort(&rec.time_s, &rec.accel_m_s2, a.settle)
        .map_err(|e| bad(format!("{}: column {}: {e}", path.display(), rec.column)))?;
    finite::all(
        &format!("{}: column {}", path.display(), rec.column),
        [
            ("body_accel_rms_m_s2", c.body_accel_rms_m_s2),
            ("body_accel_wk_rms_m_s2", c.body_accel_wk_rms_m_s2),
            ("vdv_wk_m_s1_75", c.vdv_wk_m_s1_75),
            ("crest_factor", c.crest_factor),
            ("mtvv_wk_m_s2", c.mtvv_wk_m_s2),
            ("duration_s", c.duration_s),
            ("sample_rate_hz", c.sample_rate_hz),
        ],
    )?;
    if c.sample_rate_hz < 2000.0 {
        note!(
            "note: at {:.0} Hz the digital Wk departs from the standard's table by up to {:.2}% from 0.5 to 80 Hz ({:.2}% at 2 kHz)",
            c.sample_rate_hz,
            100.0 * table_departure(c.sample_rate_hz),
            100.0 * table_departure(2000.0)
        );
    }
    if a.json {
        let v = json!({
            "column": rec.column,
            "body_accel_rms_m_s2": c.body_accel_rms_m_s2,
            "body_accel_wk_rms_m_s2": c.body_accel_wk_rms_m_s2,
            "vdv_wk_m_s1_75": c.vdv_wk_m_s1_75,
            "crest_factor": c.crest_factor,
            "mtvv_wk_m_s2": c.mtvv_wk_m_s2,
            "duration_s": c.duration_s,
            "sample_rate_hz": c.sample_rate_hz,
            "settle_time_s": a.settle,
        });
        finite::json(&v, &[])?;
        let text = serde_json::to_string_pretty(&v)?;
        return output::stdout(|w| writeln!(w, "{text}"));
    }
    output::stdout(|w| {
        writeln!(
            w,
            "{}: column {}, {:.1} s at {:.1} Hz (after {} s)",
            path.display(),
            rec.column,
            c.duration_s,
            c.sample_rate_hz,
            a.settle
        )?;
        for (what, value, unit) in [
            ("acceleration rms", c.body_accel_rms_m_s2, "m/s²"),
            ("Wk-weighted rms a_w", c.body_accel_wk_rms_m_s2, "m/s²"),
            ("VDV (Wk)", c.vdv_wk_m_s1_75, "m/s^1.75"),
            ("crest factor (Wk)", c.crest_factor, ""),
            ("MTVV (Wk, 1 s running rms)", c.mtvv_wk_m_s2, "m/s²"),
        ] {
            writeln!(w, "  {what:<32} {value:.5} {unit}")?;
        }
        Ok(())
    })
}
