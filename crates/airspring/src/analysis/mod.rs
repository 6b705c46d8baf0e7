//! Analysis of runs: the thesis's measurement of transmissibility and response
//! frequency, the dominant response frequency from a spectrum, transmissibility
//! sweeps over the driving frequency, their summaries, and the mechanical
//! reference of the thesis's appendix.

pub mod measurement;
pub mod reference;
pub mod spectrum;
pub mod summary;
pub mod sweep;

pub use measurement::{Measurement, ThesisMeasurement};
