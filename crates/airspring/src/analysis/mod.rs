//! Analysis of runs and recordings: the thesis's measurement of transmissibility
//! and response frequency, the dominant response frequency from a spectrum,
//! transmissibility sweeps over the driving frequency, their summaries, the
//! mechanical reference of the thesis's appendix; bench recordings measured the
//! same way, impulse tests (logarithmic decrement), and fitting the model to
//! bench data.

pub mod bench;
pub mod fit;
pub mod impulse;
pub mod measurement;
pub mod reference;
pub mod spectrum;
pub mod steady_state;
pub mod summary;
pub mod sweep;

pub use measurement::{Measurement, ThesisMeasurement};
