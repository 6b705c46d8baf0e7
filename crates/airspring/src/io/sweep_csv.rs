//! A sweep's curves as CSV: one row per point, a `configuration` column naming
//! the curve, units in every other column's name (transmissibilities and the
//! ratio are dimensionless). A value that does not exist (no qualifying zero
//! crossing, no spectrum) is an empty cell, never NaN.

use std::io::Write;

use crate::analysis::sweep::{Curve, SweepPoint};

/// The columns, in order.
pub const COLUMNS: [&str; 11] = [
    "configuration",
    "omega_rad_s",
    "frequency_hz",
    "transmissibility",
    "transmissibility_maxmin",
    "transmissibility_body_road",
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

/// A point's numbers, the columns between `configuration` and `stroke_exceeded`
/// in [`COLUMNS`] order (`None`: an empty cell).
pub fn numbers(p: &SweepPoint) -> [Option<f64>; COLUMNS.len() - 2] {
    [
        Some(p.omega_rad_s),
        Some(p.frequency_hz),
        Some(p.transmissibility),
        Some(p.transmissibility_maxmin),
        p.transmissibility_body_road,
        p.sprung_response_hz,
        p.tire_response_hz,
        p.dominant_hz,
        p.dominant_ratio,
    ]
}

/// Writes the curves, one after the other, as CSV.
pub fn write(curves: &[Curve], out: &mut dyn Write) -> std::io::Result<()> {
    let mut w = csv::Writer::from_writer(out);
    w.write_record(COLUMNS)?;
    for c in curves {
        for p in &c.points {
            let mut record = vec![c.label.clone()];
            record.extend(numbers(p).map(cell));
            record.push(p.stroke_exceeded.to_string());
            w.write_record(record)?;
        }
    }
    w.flush()?;
    Ok(())
}
