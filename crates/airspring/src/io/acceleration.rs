//! A measured acceleration signal for `airspring comfort`: a CSV with `time_s`
//! and one or more acceleration columns in m/s² (names ending in `_m_s2`).
//!
//! ```text
//! time_s,seat_accel_m_s2
//! 0.000,0.012
//! 0.001,0.015
//! ```
//!
//! The column is chosen by name; without one, the only `_m_s2` column.

use crate::error::DataError;
use crate::io::table::{bad_cell, number, Column, ColumnSpec, Table};
use crate::limits::MAX_OUTPUT_ROWS;

/// The largest recorded acceleration (m/s²): about 1000 g. A car's body sees a
/// few m/s², a wheel's hub some 100 m/s² and a crash pulse about 100 g; beyond
/// 1000 g a signal is no vibration a person rides (ISO 2631-1 stops at a few
/// m/s²) but a sensor's overload or a unit slip.
pub const MAX_RECORDED_ACCEL_M_S2: f64 = 1e4;

/// The shortest sample interval (s): 10 MHz, above any accelerometer's rate.
pub const MIN_SAMPLE_INTERVAL_S: f64 = 1e-7;

const TIME: ColumnSpec = ColumnSpec {
    quantity: "time",
    names: &[("time_s", 1.0)],
};

/// An acceleration signal in SI.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct AccelerationRecording {
    /// The column read.
    pub column: String,
    /// Sample times (s), increasing.
    pub time_s: Vec<f64>,
    /// Acceleration (m/s²).
    pub accel_m_s2: Vec<f64>,
}

/// Parses the recording, reading column `column` (or the only `_m_s2` one).
pub fn parse(text: &str, column: Option<&str>) -> Result<AccelerationRecording, DataError> {
    let table = Table::parse(
        text,
        "time_s and an acceleration column in m/s² (e.g. accel_m_s2)",
    )?;
    let t_col = table.column(&TIME)?;
    let found = |name: &str| {
        table
            .header
            .iter()
            .position(|h| h == name)
            .map(|index| Column {
                index,
                name: name.to_string(),
                to_si: 1.0,
            })
    };
    let a_col = match column {
        Some(name) => found(name).ok_or_else(|| DataError::MissingColumn {
            column: name.to_string(),
            found: table.header_text(),
        })?,
        None => {
            let candidates: Vec<&String> = table
                .header
                .iter()
                .filter(|h| h.ends_with("_m_s2"))
                .collect();
            match candidates.as_slice() {
                [one] => found(one).expect("a header name is in the header"),
                [] => {
                    return Err(DataError::MissingColumn {
                        column: "an acceleration column ending in _m_s2 (or name one with --column)"
                            .to_string(),
                        found: table.header_text(),
                    })
                }
                _ => {
                    return Err(DataError::MissingColumn {
                        column: format!(
                            "one acceleration column, but several end in _m_s2 ({}); name one with --column",
                            candidates.iter().map(|s| s.as_str()).collect::<Vec<_>>().join(", ")
                        ),
                        found: table.header_text(),
                    })
                }
            }
        }
    };
    if table.rows.len() as f64 > MAX_OUTPUT_ROWS {
        return Err(DataError::Malformed {
            line: table.rows.last().map_or(0, |(line, _)| *line),
            message: format!(
                "{} samples; at most {MAX_OUTPUT_ROWS:e} (the most rows a run writes)",
                table.rows.len()
            ),
        });
    }
    let mut rec = AccelerationRecording {
        column: a_col.name.clone(),
        ..Default::default()
    };
    for (i, (line, cells)) in table.rows.iter().enumerate() {
        let row = i + 1;
        let t = number(row, *line, cells, &t_col)?;
        if let Some(&prev) = rec.time_s.last() {
            if t <= prev {
                return Err(bad_cell(
                    row,
                    *line,
                    &t_col,
                    cells[t_col.index].as_str(),
                    &format!("time must increase (the row before has {prev} s)"),
                ));
            }
        }
        if let Some(&prev) = rec.time_s.last() {
            if t - prev < MIN_SAMPLE_INTERVAL_S {
                return Err(bad_cell(
                    row,
                    *line,
                    &t_col,
                    cells[t_col.index].as_str(),
                    &format!(
                        "{:e} s after the row before; samples at least {MIN_SAMPLE_INTERVAL_S:e} s apart (10 MHz, above any accelerometer's rate)",
                        t - prev
                    ),
                ));
            }
        }
        let a = number(row, *line, cells, &a_col)?;
        if a.abs() > MAX_RECORDED_ACCEL_M_S2 {
            return Err(bad_cell(
                row,
                *line,
                &a_col,
                cells[a_col.index].as_str(),
                &format!("a recorded acceleration must lie within ±{MAX_RECORDED_ACCEL_M_S2:e} m/s² (about 1000 g: beyond it, a sensor's overload or a unit slip)"),
            ));
        }
        rec.time_s.push(t);
        rec.accel_m_s2.push(a);
    }
    Ok(rec)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_column_is_named_or_the_only_one() {
        let r = parse("time_s,a_m_s2\n0,1\n0.1,2\n", None).unwrap();
        assert_eq!((r.column.as_str(), r.accel_m_s2.len()), ("a_m_s2", 2));
        let e = parse("time_s,a_m_s2\n0,1\n", Some("seat_m_s2")).unwrap_err();
        assert!(e.to_string().contains("seat_m_s2"), "{e}");
        let e = parse("time_s,a_m_s2\n0,1\n0.1,1e160\n", None).unwrap_err();
        assert!(
            e.to_string().contains("a_m_s2") && e.to_string().contains("1e4"),
            "{e}"
        );
        let e = parse("time_s,a_m_s2\n0,1\n1e-300,1\n", None).unwrap_err();
        assert!(
            e.to_string().contains("time_s") && e.to_string().contains("1e-7"),
            "{e}"
        );
        let e = parse("time_s,a_m_s2,b_m_s2\n0,1,2\n", None).unwrap_err();
        assert!(e.to_string().contains("--column"), "{e}");
    }
}
