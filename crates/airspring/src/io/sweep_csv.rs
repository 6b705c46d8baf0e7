//! A sweep's curves as CSV: one row per point, a `configuration` column naming
//! the curve, units in every other column's name (transmissibilities and the
//! ratio are dimensionless). A value that does not exist (no qualifying zero
//! crossing, no spectrum) is an empty cell, never NaN.

use std::io::Write;

use crate::analysis::sweep::Curve;

/// The columns, in order.
pub const COLUMNS: [&str; 10] = [
    "configuration",
    "omega_rad_s",
    "frequency_hz",
    "transmissibility",
    "transmissibility_maxmin",
    "sprung_response_hz",
    "tire_response_hz",
    "dominant_response_hz",
    "dominant_ratio",
    "stroke_exceeded",
];

fn cell(v: Option<f64>) -> String {
    match v {
        Some(v) if v.is_finite() => v.to_string(),
        _ => String::new(),
    }
}

/// Writes the curves, one after the other, as CSV.
pub fn write(curves: &[Curve], out: &mut dyn Write) -> std::io::Result<()> {
    let mut w = csv::Writer::from_writer(out);
    w.write_record(COLUMNS)?;
    for c in curves {
        for p in &c.points {
            w.write_record([
                c.label.clone(),
                cell(Some(p.omega_rad_s)),
                cell(Some(p.frequency_hz)),
                cell(Some(p.transmissibility)),
                cell(Some(p.transmissibility_maxmin)),
                cell(p.sprung_response_hz),
                cell(p.tire_response_hz),
                cell(p.dominant_hz),
                cell(p.dominant_ratio),
                p.stroke_exceeded.to_string(),
            ])?;
        }
    }
    w.flush()?;
    Ok(())
}
