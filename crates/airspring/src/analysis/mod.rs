//! Analysis of runs: the thesis's measurement of transmissibility and response
//! frequency.

pub mod measurement;

pub use measurement::{Measurement, ThesisMeasurement};
