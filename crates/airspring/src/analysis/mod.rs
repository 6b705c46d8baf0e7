//! Studies built on runs, and recordings: transmissibility sweeps over the
//! driving frequency, their summaries, the
//! mechanical reference of the thesis's appendix; bench recordings measured the
//! same way, impulse tests (logarithmic decrement), fitting the model to
//! bench data, and design optimisation; ride and road-holding metrics on roads
//! (ISO 2631-1), and the linear random-vibration theory they are checked against;
//! parameter studies over case tables.

pub mod accumulator;
pub mod bench;
pub mod changing;
pub mod continuation;
pub mod fit;
pub mod fit_points;
pub mod impulse;
pub mod linear_ride;
pub mod modes;
pub mod optimize;
pub mod orbits;
pub mod reference;
pub mod ride;
pub mod road_ride;
pub mod stiffness;
pub mod study;
pub mod summary;
pub mod sweep;
pub mod sweep_grid;
pub mod thesis_figures;
