//! A modern CSV of a run's samples: SI, one header row with units in every name.
//! The pressures are absolute (`_abs_pa`), not gauge. It reads back as a bench recording
//! ([`crate::io::recording`]: `t_s`, `sprung_displacement_m`, `tire_displacement_m`).

use std::io::Write;

use super::Exporter;
use crate::run::Sample;

/// The CSV columns, units in the names.
pub const COLUMNS: [&str; 16] = [
    "t_s",
    "sprung_displacement_m",
    "sprung_velocity_m_s",
    "tire_displacement_m",
    "tire_velocity_m_s",
    "sprung_acceleration_m_s2",
    "tire_acceleration_m_s2",
    "terrain_m",
    "spring_air_kg",
    "spring_pressure_abs_pa",
    "accumulator_pressure_abs_pa",
    "mass_flow_kg_s",
    "orifice_diameter_m",
    "orifice_command_diameter_m",
    "spring_height_m",
    "transmissibility_so_far",
];

/// The columns a run with levelling or a load step adds after [`COLUMNS`]: the
/// height error the levelling valve sees (the filtered deflection), the valve (+1 supplying, −1 exhausting, 0 closed), its net flow into the
/// spring, and the air added and vented so far.
pub const LEVELLING_COLUMNS: [&str; 5] = [
    "levelling_height_error_m",
    "levelling_valve_state",
    "levelling_flow_kg_s",
    "air_added_kg",
    "air_vented_kg",
];

/// The run CSV of a parameter set: [`COLUMNS`], and [`LEVELLING_COLUMNS`] after
/// them when the run levels or steps its load.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RunCsv {
    /// [`CsvOutput`].
    Plain,
    /// [`COLUMNS`] then [`LEVELLING_COLUMNS`].
    Levelling,
}

impl RunCsv {
    /// The CSV for a run of `p`.
    pub fn of(p: &crate::Parameters) -> Self {
        if p.levelling.enabled || p.vehicle.has_load_step() {
            RunCsv::Levelling
        } else {
            RunCsv::Plain
        }
    }
}

impl Exporter for RunCsv {
    fn header(&self, out: &mut dyn Write) -> std::io::Result<()> {
        match self {
            RunCsv::Plain => CsvOutput.header(out),
            RunCsv::Levelling => {
                writeln!(out, "{},{}", COLUMNS.join(","), LEVELLING_COLUMNS.join(","))
            }
        }
    }

    fn row(&self, s: &Sample, out: &mut dyn Write) -> std::io::Result<()> {
        match self {
            RunCsv::Plain => CsvOutput.row(s, out),
            RunCsv::Levelling => {
                let extra = levelling_values(s);
                for (i, v) in row_values(s).iter().chain(&extra).enumerate() {
                    if i > 0 {
                        out.write_all(b",")?;
                    }
                    write!(out, "{v}")?;
                }
                out.write_all(b"\n")
            }
        }
    }
}

/// Writes samples as CSV. Every cell is a number (Rust's shortest round-trip
/// form), so no cell needs quoting: the rows are written directly, a row at a
/// time, rather than through the `csv` crate's buffered writer.
#[derive(Debug, Clone, Copy, Default)]
pub struct CsvOutput;

impl Exporter for CsvOutput {
    fn header(&self, out: &mut dyn Write) -> std::io::Result<()> {
        writeln!(out, "{}", COLUMNS.join(","))
    }

    fn row(&self, s: &Sample, out: &mut dyn Write) -> std::io::Result<()> {
        let row = row_values(s);
        for (i, v) in row.iter().enumerate() {
            if i > 0 {
                out.write_all(b",")?;
            }
            write!(out, "{v}")?;
        }
        out.write_all(b"\n")
    }
}

/// A sample's values in [`LEVELLING_COLUMNS`] order (for a front end that keeps
/// them as numbers).
pub fn levelling_values(s: &Sample) -> [f64; LEVELLING_COLUMNS.len()] {
    let l = &s.levelling;
    [
        l.error_m,
        l.valve.signum(),
        l.flow_kg_s + 0.0,
        l.air_added_kg,
        l.air_vented_kg,
    ]
}

/// A sample's values in [`COLUMNS`] order (for a front end that keeps them as
/// numbers).
pub fn row_values(s: &Sample) -> [f64; COLUMNS.len()] {
    let e = &s.evaluation;
    // +0.0 turns the thesis formula's −0 flow into a plain 0 for spreadsheets.
    [
        s.t_s,
        s.state.sprung_displacement_m(),
        s.state.sprung_velocity_m_s(),
        s.state.tire_displacement_m(),
        s.state.tire_velocity_m_s(),
        s.derivative.sprung_velocity_m_s(),
        s.derivative.tire_velocity_m_s(),
        e.z_m,
        s.state.spring_air_kg(),
        e.spring_pressure_pa,
        e.accumulator_pressure_pa,
        e.mass_flow_kg_s + 0.0,
        e.orifice_diameter_m,
        e.orifice_command_diameter_m,
        e.height_m,
        s.transmissibility_so_far,
    ]
}
