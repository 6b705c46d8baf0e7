//! A dynamic-stiffness curve as CSV, units in every column's name:
//! `frequency_hz,amplitude_m,stiffness_n_m,loss_angle_deg,energy_per_cycle_j`.

use std::io::Write;

use crate::analysis::stiffness::StiffnessPoint;

/// The columns, in order.
pub const COLUMNS: [&str; 5] = [
    "frequency_hz",
    "amplitude_m",
    "stiffness_n_m",
    "loss_angle_deg",
    "energy_per_cycle_j",
];

/// Writes the points as CSV.
pub fn write(points: &[StiffnessPoint], out: &mut dyn Write) -> std::io::Result<()> {
    let mut w = csv::Writer::from_writer(out);
    w.write_record(COLUMNS)?;
    for p in points {
        w.write_record([
            p.frequency_hz.to_string(),
            p.amplitude_m.to_string(),
            p.stiffness_n_m.to_string(),
            p.loss_angle_deg.to_string(),
            p.energy_per_cycle_j.to_string(),
        ])?;
    }
    w.flush()?;
    Ok(())
}
