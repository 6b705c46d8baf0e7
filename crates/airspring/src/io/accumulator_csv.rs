//! The accumulator study's rows as CSV (`airspring study accumulator`): one row
//! per path and volume, units in every column's name.

use std::io::Write;

use crate::analysis::accumulator::{StudyRow, PATHS};

/// Writes the rows: the two linear predictions, then each path.
pub fn write(rows: &[StudyRow], out: &mut dyn Write) -> std::io::Result<()> {
    let mut w = csv::Writer::from_writer(out);
    w.write_record([
        "path",
        "volume_ratio",
        "accumulator_volume_m3",
        "resonance_hz",
        "peak_transmissibility",
        "stroke_exceeded",
    ])?;
    let cell = |v: Option<f64>| {
        v.filter(|v| v.is_finite())
            .map_or(String::new(), |v| v.to_string())
    };
    for r in rows {
        for (label, res, stroke) in [
            (
                "linear, whole accumulator",
                (Some(r.linear_full_volume_hz), None),
                false,
            ),
            (
                "linear, whole accumulator, undamped",
                (Some(r.linear_full_volume_undamped_hz), None),
                false,
            ),
            (
                "linear, closed spring",
                (Some(r.linear_closed_hz), None),
                false,
            ),
        ]
        .into_iter()
        .chain(
            PATHS
                .iter()
                .enumerate()
                .map(|(k, p)| (p.label, r.resonance[k], r.stroke_exceeded[k])),
        ) {
            w.write_record([
                label.to_string(),
                r.volume_ratio.to_string(),
                r.accumulator_volume_m3.to_string(),
                cell(res.0),
                cell(res.1),
                stroke.to_string(),
            ])?;
        }
    }
    w.flush()
}
