//! A sweep's curves as a table ([`SWEEP_COLUMNS`]): one row per point, a
//! `configuration` column naming the curve, units in every other column's name
//! (transmissibilities and the ratio are dimensionless). A value that does not
//! exist (no qualifying zero crossing, no spectrum) is an empty cell, never NaN.
//! The CSV (`sweep --out`, `figures`) and Python's DataFrame are written from it.

use std::io::Write;

use crate::analysis::sweep::{Curve, SweepPoint};
use crate::table::{col, Cell, Column, ResultTable};

/// A column of the sweep table and its value at a curve's point.
pub type SweepColumn = (Column, fn(&Curve, &SweepPoint) -> Cell);

/// The sweep table's columns: the one place a sweep's output is declared.
pub const SWEEP_COLUMNS: [SweepColumn; 11] = [
    (col("configuration", "", "the curve's label"), |c, _| {
        Cell::Text(c.label.clone())
    }),
    (col("omega_rad_s", "rad/s", "driving frequency"), |_, p| {
        Cell::real_or_empty(Some(p.omega_rad_s))
    }),
    (col("frequency_hz", "Hz", "driving frequency"), |_, p| {
        Cell::real_or_empty(Some(p.frequency_hz))
    }),
    (
        col(
            "transmissibility",
            "",
            "the thesis's reported transmissibility (tran1 + tran2)/2",
        ),
        |_, p| Cell::real_or_empty(Some(p.transmissibility)),
    ),
    (
        col(
            "transmissibility_maxmin",
            "",
            "max/min amplitude ratio after the settle time",
        ),
        |_, p| Cell::real_or_empty(Some(p.transmissibility_maxmin)),
    ),
    (
        col(
            "transmissibility_body_road",
            "",
            "sprung-mass over road amplitude",
        ),
        |_, p| Cell::real_or_empty(p.transmissibility_body_road),
    ),
    (
        col(
            "sprung_response_hz",
            "Hz",
            "sprung-mass response frequency (zero crossings)",
        ),
        |_, p| Cell::real_or_empty(p.sprung_response_hz),
    ),
    (
        col(
            "tire_response_hz",
            "Hz",
            "tire-mass response frequency (zero crossings)",
        ),
        |_, p| Cell::real_or_empty(p.tire_response_hz),
    ),
    (
        col(
            "dominant_response_hz",
            "Hz",
            "peak of the sprung mass's spectrum",
        ),
        |_, p| Cell::real_or_empty(p.dominant_hz),
    ),
    (
        col(
            "dominant_ratio",
            "",
            "dominant response over driving frequency (0.5: half-frequency subharmonic)",
        ),
        |_, p| Cell::real_or_empty(p.dominant_ratio),
    ),
    (
        col(
            "stroke_exceeded",
            "",
            "whether the spring left the volume law's stroke",
        ),
        |_, p| Cell::Flag(p.stroke_exceeded),
    ),
];

/// The sweep table of `curves`, one after the other ([`SWEEP_COLUMNS`]).
pub fn sweep_table(curves: &[Curve]) -> ResultTable {
    ResultTable {
        columns: SWEEP_COLUMNS.iter().map(|(c, _)| *c).collect(),
        rows: curves
            .iter()
            .flat_map(|c| c.points.iter().map(move |p| (c, p)))
            .map(|(c, p)| SWEEP_COLUMNS.iter().map(|(_, f)| f(c, p)).collect())
            .collect(),
    }
}

/// Writes the curves, one after the other, as CSV.
pub fn write(curves: &[Curve], out: &mut dyn Write) -> std::io::Result<()> {
    sweep_table(curves).write_csv(out)
}
