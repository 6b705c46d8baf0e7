//! Input and output at the edges: the TOML config, the thesis's input and
//! output files, CSV, bench recordings and fit data, road profiles, road SPECs
//! and acceleration recordings. Units are converted here and nowhere else.

use std::io::Write;

use crate::run::Sample;

pub mod acceleration;
pub mod config;
pub mod csv;
pub mod fit_data;
pub mod recording;
pub mod road;
pub mod road_spec;
pub mod sweep_csv;
pub(crate) mod table;
pub mod thesis_input;
pub mod thesis_output;

/// Writes a run's samples in one format. One required method.
pub trait Exporter {
    /// Writes all samples to `out`.
    fn write(&self, samples: &[Sample], out: &mut dyn Write) -> std::io::Result<()>;
}

/// The thesis input file, embedded (`shared/data/thesis-input.dat`).
pub const THESIS_INPUT: &str = include_str!("thesis-input.dat");
