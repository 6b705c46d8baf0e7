//! Bench recordings: the rig's two potentiometers against time.
//!
//! A CSV with a header naming each column with its unit:
//!
//! ```text
//! time_s,sprung_abs_m,relative_m
//! 0.000,0.0000,0.0000
//! 0.001,0.0001,0.0003
//! ```
//!
//! - `time_s` (or `t_s`): time (s);
//! - `sprung_abs_m` or `sprung_abs_in` (or `sprung_displacement_m`): the sprung
//!   mass's absolute displacement;
//! - `relative_m` or `relative_in`: the sprung-to-tire relative displacement,
//!   `x_s − x_t` (the spring's compression taken negative); or, without it,
//!   `tire_displacement_m` (or `tire_abs_m`): the tire mass's absolute
//!   displacement, from which the relative one is derived as `x_s − x_t`.
//!
//! The tire's absolute displacement follows as `x_t = x_s − relative` (the
//! thesis, "Testing models": "the tire mass absolute displacement could be
//! extracted from the two signals"). Values are converted to SI on reading.
//! Other columns are ignored, so a run's own CSV (`simulate --out`, `impulse
//! --out`: `t_s`, `sprung_displacement_m`, `tire_displacement_m`, …, see
//! [`crate::io::csv`]) and the CSV `measure --out` writes read as recordings.

use crate::error::DataError;
use crate::io::table::{number, ColumnSpec, Table};
use crate::units::M_PER_IN;

const TIME: ColumnSpec = ColumnSpec {
    quantity: "time",
    names: &[("time_s", 1.0), ("t_s", 1.0)],
};
const SPRUNG: ColumnSpec = ColumnSpec {
    quantity: "sprung absolute displacement",
    names: &[
        ("sprung_abs_m", 1.0),
        ("sprung_abs_in", M_PER_IN),
        ("sprung_displacement_m", 1.0),
    ],
};
const RELATIVE: ColumnSpec = ColumnSpec {
    quantity: "sprung-to-tire relative displacement",
    names: &[("relative_m", 1.0), ("relative_in", M_PER_IN)],
};
const TIRE: ColumnSpec = ColumnSpec {
    quantity: "tire absolute displacement",
    names: &[("tire_displacement_m", 1.0), ("tire_abs_m", 1.0)],
};

/// The columns a recording needs, for messages.
pub const RECORDING_COLUMNS: &str =
    "time_s|t_s, sprung_abs_m|sprung_abs_in|sprung_displacement_m, \
     relative_m|relative_in (or tire_displacement_m|tire_abs_m)";

/// The largest displacement a recording may hold (m): no suspension moves a
/// kilometre, and the simulation stops a run that does ([`crate::run::checks::DIVERGENCE_LIMIT_M`]).
pub const MAX_DISPLACEMENT_M: f64 = crate::run::checks::DIVERGENCE_LIMIT_M;

pub use crate::analysis::bench::Recording;

impl Recording {
    /// Parses a recording CSV (see the module documentation).
    pub fn parse(text: &str) -> Result<Self, DataError> {
        let table = Table::parse(text, RECORDING_COLUMNS)?;
        let t_col = table.column(&TIME)?;
        let s_col = table.column(&SPRUNG)?;
        // The relative signal as recorded, else derived from the tire's.
        let (r_col, from_tire) = match table.find(&RELATIVE)? {
            Some(c) => (c, false),
            None => match table.find(&TIRE)? {
                Some(c) => (c, true),
                None => {
                    return Err(DataError::MissingColumn {
                        column: format!("{} (or {})", RELATIVE.spelled(), TIRE.spelled()),
                        found: table.header_text(),
                    })
                }
            },
        };
        let mut rec = Recording::default();
        for (i, (line, cells)) in table.rows.iter().enumerate() {
            let row = i + 1;
            let t = number(row, *line, cells, &t_col)?;
            if let Some(&prev) = rec.time_s.last() {
                if t <= prev {
                    return Err(crate::io::table::bad_cell(
                        row,
                        *line,
                        &t_col,
                        cells[t_col.index].as_str(),
                        &format!("time must increase (the row before has {prev} s)"),
                    ));
                }
            }
            let xs = number(row, *line, cells, &s_col)?;
            let r = number(row, *line, cells, &r_col)?;
            for (v, col) in [(xs, &s_col), (r, &r_col)] {
                if v.abs() > MAX_DISPLACEMENT_M {
                    return Err(crate::io::table::bad_cell(
                        row,
                        *line,
                        col,
                        cells[col.index].as_str(),
                        &format!("a displacement beyond ±{MAX_DISPLACEMENT_M} m is no quarter car's (wrong unit or a corrupt sample)"),
                    ));
                }
            }
            rec.time_s.push(t);
            rec.sprung_abs_m.push(xs);
            rec.relative_m.push(if from_tire { xs - r } else { r });
        }
        Ok(rec)
    }

    /// Writes the recording as CSV in SI, with the derived tire displacement:
    /// `time_s,sprung_abs_m,relative_m,tire_abs_m`.
    pub fn write_csv(&self, out: &mut dyn std::io::Write) -> std::io::Result<()> {
        let mut w = csv::Writer::from_writer(out);
        w.write_record(["time_s", "sprung_abs_m", "relative_m", "tire_abs_m"])?;
        for (i, xt) in self.tire_abs_m().into_iter().enumerate() {
            w.write_record([
                self.time_s[i].to_string(),
                self.sprung_abs_m[i].to_string(),
                self.relative_m[i].to_string(),
                xt.to_string(),
            ])?;
        }
        w.flush()?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inches_are_converted_and_the_tire_is_derived() {
        let r = Recording::parse("time_s,sprung_abs_in,relative_in\n0,1,0.5\n0.1,2,-1\n").unwrap();
        assert_eq!(r.len(), 2);
        assert!((r.sprung_abs_m[1] - 0.0508).abs() < 1e-15);
        assert!((r.tire_abs_m()[1] - 3.0 * 0.0254).abs() < 1e-15);
    }

    #[test]
    fn a_runs_own_csv_reads_with_the_relative_displacement_derived() {
        let text = "t_s,sprung_displacement_m,sprung_velocity_m_s,tire_displacement_m\n\
                    0,0.25,9,0.5\n0.01,0.5,9,0.125\n";
        let r = Recording::parse(text).unwrap();
        assert_eq!(r.time_s, vec![0.0, 0.01]);
        assert_eq!(r.sprung_abs_m, vec![0.25, 0.5]);
        // Exact in binary: x_s − x_t.
        assert_eq!(r.relative_m, vec![-0.25, 0.375]);
        assert_eq!(r.tire_abs_m(), vec![0.5, 0.125]);
        // What `measure --out` writes: the recorded relative signal wins over the tire's.
        let r = Recording::parse("time_s,sprung_abs_m,relative_m,tire_abs_m\n0,1,0.5,7\n").unwrap();
        assert_eq!(r.relative_m, vec![0.5]);
    }

    #[test]
    fn columns_may_come_in_any_order() {
        let r = Recording::parse("relative_m,time_s,sprung_abs_m\n0.1,0,0.2\n").unwrap();
        assert_eq!(r.time_s, vec![0.0]);
        assert_eq!(r.relative_m, vec![0.1]);
    }

    #[test]
    fn bad_data_is_named() {
        let e = Recording::parse("").unwrap_err();
        assert!(matches!(e, DataError::Empty { .. }), "{e}");
        let e = Recording::parse("time_s,sprung_abs_m\n0,1\n").unwrap_err();
        assert!(
            e.to_string()
                .contains("relative_m|relative_in (or tire_displacement_m|tire_abs_m)"),
            "{e}"
        );
        let e = Recording::parse("time_s,t_s,sprung_abs_m,relative_m\n0,0,1,2\n").unwrap_err();
        assert!(matches!(e, DataError::DuplicateColumn { .. }), "{e}");
        let e = Recording::parse("time_s,sprung_abs_m,relative_m\n0,1,2\n0.1,x,2\n").unwrap_err();
        let text = e.to_string();
        assert!(
            text.contains("row 2") && text.contains("line 3") && text.contains("sprung_abs_m"),
            "{text}"
        );
        let e = Recording::parse("time_s,sprung_abs_m,relative_m\n0,1,2\n0,1,2\n").unwrap_err();
        assert!(e.to_string().contains("time must increase"), "{e}");
        let e =
            Recording::parse("time_s,sprung_abs_m,relative_m,relative_in\n0,1,2,3\n").unwrap_err();
        assert!(matches!(e, DataError::DuplicateColumn { .. }), "{e}");
    }
}
