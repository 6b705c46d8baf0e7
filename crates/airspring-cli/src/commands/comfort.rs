//! `airspring comfort`: ISO 2631-1 comfort metrics of a measured acceleration.

use airspring::analysis::ride::comfort;
use airspring::io::acceleration;
use serde_json::json;

use crate::cli::ComfortArgs;
use crate::input::bad;

pub fn run(a: &ComfortArgs) -> anyhow::Result<()> {
    let path = &a.recording;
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
        println!("{}", serde_json::to_string_pretty(&v)?);
    } else {
        println!(
            "{}: column {}, {:.1} s at {:.1} Hz (after {} s)",
            path.display(),
            rec.column,
            c.duration_s,
            c.sample_rate_hz,
            a.settle
        );
        println!(
            "  acceleration rms                 {:.5} m/s²",
            c.body_accel_rms_m_s2
        );
        println!(
            "  Wk-weighted rms a_w              {:.5} m/s²",
            c.body_accel_wk_rms_m_s2
        );
        println!(
            "  VDV (Wk)                         {:.5} m/s^1.75",
            c.vdv_wk_m_s1_75
        );
        println!("  crest factor (Wk)                {:.3}", c.crest_factor);
        println!(
            "  MTVV (Wk, 1 s running rms)       {:.5} m/s²",
            c.mtvv_wk_m_s2
        );
        if c.sample_rate_hz < 2000.0 {
            eprintln!(
                "note: at {:.0} Hz the digital Wk is within {} of the standard up to 80 Hz (2 kHz: 0.35%)",
                c.sample_rate_hz,
                if c.sample_rate_hz >= 1000.0 { "1.4%" } else { "6%" }
            );
        }
    }
    Ok(())
}
