//! Analysis of runs: the thesis's measurement of transmissibility and response
//! frequency.

pub mod measurement;
pub mod steady_state;

pub use measurement::{Measurement, ThesisMeasurement};
