//! Input and output at the edges: the TOML config, the thesis's input and
//! output files, CSV, bench recordings and fit data, road profiles, road SPECs
//! and acceleration recordings. Units are converted here and nowhere else.

use std::io::{self, Write};

use crate::run::{Recorder, Sample};

pub mod acceleration;
pub mod accumulator_csv;
pub mod config;
pub mod csv;
pub mod fit_data;
pub mod recording;
pub mod ride_csv;
pub mod road;
pub mod road_spec;
pub mod spring_table;
pub mod stiffness_csv;
pub mod sweep_csv;
pub(crate) mod table;
pub mod thesis_input;
pub mod thesis_output;

/// A format for a run's samples, written a row at a time. One required method.
pub trait Exporter {
    /// Writes one sample's row.
    fn row(&self, sample: &Sample, out: &mut dyn Write) -> io::Result<()>;

    /// Writes what comes before the rows (a header line), if the format has it.
    fn header(&self, _out: &mut dyn Write) -> io::Result<()> {
        Ok(())
    }

    /// Writes all samples: the header, then a row each.
    fn write(&self, samples: &[Sample], out: &mut dyn Write) -> io::Result<()> {
        self.header(out)?;
        samples.iter().try_for_each(|s| self.row(s, out))
    }
}

/// A [`Recorder`] that writes each sample to `out` in format `E` as it comes, so a
/// run's time history is never held in memory. The first write error stops the
/// writing; [`Stream::finish`] returns it.
pub struct Stream<E, W> {
    format: E,
    out: W,
    rows: u64,
    error: Option<io::Error>,
}

impl<E: Exporter, W: Write> Stream<E, W> {
    /// Writes the header and waits for rows.
    pub fn new(format: E, mut out: W) -> io::Result<Self> {
        format.header(&mut out)?;
        Ok(Self {
            format,
            out,
            rows: 0,
            error: None,
        })
    }

    /// Rows written so far.
    pub fn rows(&self) -> u64 {
        self.rows
    }

    /// Flushes and hands back the writer and the row count, or the first error.
    pub fn finish(mut self) -> io::Result<(W, u64)> {
        match self.error.take() {
            Some(e) => Err(e),
            None => {
                self.out.flush()?;
                Ok((self.out, self.rows))
            }
        }
    }
}

impl<E: Exporter, W: Write> Recorder for Stream<E, W> {
    fn record(&mut self, sample: &Sample) {
        if self.error.is_none() {
            match self.format.row(sample, &mut self.out) {
                Ok(()) => self.rows += 1,
                Err(e) => self.error = Some(e),
            }
        }
    }
}

/// The thesis input file, embedded (`shared/data/thesis-input.dat`).
pub const THESIS_INPUT: &str = include_str!("thesis-input.dat");
