//! Studies built on runs, and recordings: transmissibility sweeps over the
//! driving frequency, their summaries, the
//! mechanical reference of the thesis's appendix; bench recordings measured the
//! same way, impulse tests (logarithmic decrement), and fitting the model to
//! bench data; parameter studies over case tables.

pub mod bench;
pub mod fit;
pub mod impulse;
pub mod reference;
pub mod study;
pub mod summary;
pub mod sweep;
