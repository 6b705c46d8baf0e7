//! A dynamic-stiffness curve as a table, units in every column's name: the
//! columns of the CSV (`stiffness --out`, its JSON) in [`STIFFNESS_COLUMNS`], what
//! Python's DataFrame adds in [`STIFFNESS_DETAIL_COLUMNS`].

use std::io::Write;

use crate::analysis::stiffness::StiffnessPoint;
use crate::table::{col, Cell, ColumnOf, ResultTable};

/// The columns of `stiffness --out`, in order.
pub const STIFFNESS_COLUMNS: [ColumnOf<StiffnessPoint>; 5] = [
    (col("frequency_hz", "Hz", "driving frequency f"), |p| {
        Cell::Real(p.frequency_hz)
    }),
    (col("amplitude_m", "m", "compression amplitude X"), |p| {
        Cell::Real(p.amplitude_m)
    }),
    (col("stiffness_n_m", "N/m", "dynamic stiffness |K|"), |p| {
        Cell::Real(p.stiffness_n_m)
    }),
    (
        col(
            "loss_angle_deg",
            "°",
            "the force's lead over the displacement",
        ),
        |p| Cell::Real(p.loss_angle_deg),
    ),
    (
        col(
            "energy_per_cycle_j",
            "J",
            "what the rig puts in per cycle, π X² |K| sin φ",
        ),
        |p| Cell::Real(p.energy_per_cycle_j),
    ),
];

/// The columns Python's table has after [`STIFFNESS_COLUMNS`].
pub const STIFFNESS_DETAIL_COLUMNS: [ColumnOf<StiffnessPoint>; 5] = [
    (
        col(
            "gas_work_per_cycle_j",
            "J",
            "work done on the gas over the last cycle",
        ),
        |p| Cell::Real(p.gas_work_per_cycle_j),
    ),
    (
        col(
            "stored_energy_change_j",
            "J",
            "the gas's stored energy at the cycle's end less at its start",
        ),
        |p| Cell::Real(p.stored_energy_change_j),
    ),
    (col("mean_force_n", "N", "the mean force F̄"), |p| {
        Cell::Real(p.mean_force_n)
    }),
    (col("cycles", "", "cycles run"), |p| {
        Cell::Count(u64::from(p.cycles))
    }),
    (
        col(
            "steady",
            "",
            "whether the response became steady within the cycle cap",
        ),
        |p| Cell::Flag(p.steady),
    ),
];

/// The table of the CSV ([`STIFFNESS_COLUMNS`]).
pub fn stiffness_table(points: &[StiffnessPoint]) -> ResultTable {
    ResultTable::of(&STIFFNESS_COLUMNS, points)
}

/// The whole table: [`STIFFNESS_COLUMNS`] then [`STIFFNESS_DETAIL_COLUMNS`].
pub fn stiffness_table_detailed(points: &[StiffnessPoint]) -> ResultTable {
    let all: Vec<ColumnOf<StiffnessPoint>> = STIFFNESS_COLUMNS
        .iter()
        .chain(&STIFFNESS_DETAIL_COLUMNS)
        .copied()
        .collect();
    ResultTable::of(&all, points)
}

/// Writes the points as CSV.
pub fn write(points: &[StiffnessPoint], out: &mut dyn Write) -> std::io::Result<()> {
    stiffness_table(points).write_csv(out)
}
