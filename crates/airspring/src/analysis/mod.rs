//! Analysis of runs and recordings: the thesis's measurement of
//! transmissibility and response frequency, bench recordings measured the same
//! way, impulse tests (logarithmic decrement), and fitting the model to bench
//! data.

pub mod bench;
pub mod fit;
pub mod impulse;
pub mod measurement;

pub use measurement::{Measurement, ThesisMeasurement};
