//! # airspring
//!
//! A quarter-vehicle active air-spring suspension: a sprung mass on an air
//! spring whose volume can be switched onto an accumulator through a controlled
//! orifice, a tire mass on a tire spring and damper, a sine terrain, and control
//! laws that open and close the orifice. The default is the thesis vehicle,
//! reproduced exactly ("thesis mode": its flow formula, dead band, integrator,
//! pressure lag and measurement); better physics and numerics are named options.
//!
//! ## A guide to the crate
//!
//! - [`params`]: the parameter set, SI, units in every field name; the default is
//!   the thesis input.
//! - [`physics`]: the air spring ([`physics::air_spring`]), the orifice flow
//!   ([`physics::orifice`]) and the quarter car ([`physics::quarter_car`]) as pure
//!   functions.
//! - [`control`]: the orifice control laws behind [`control::ControlLaw`].
//! - [`excitation`]: the terrain behind [`excitation::Terrain`].
//! - [`integrators`]: the thesis's integrator and RK4 behind [`integrators::Integrator`].
//! - [`hybrid`]: the quarter car as a hybrid system (orifice and dead-band modes,
//!   sliding), run by the adaptive integrator with located events.
//! - [`simulation`]: stepping ([`simulation::Simulation::step`]) and driving
//!   ([`simulation::simulate`]).
//! - [`analysis`]: the thesis's measurement of transmissibility; sweeps over the driving
//!   frequency ([`analysis::sweep`]), the dominant response frequency
//!   ([`analysis::spectrum`]), curve summaries and the mechanical reference; bench
//!   recordings measured the same way ([`analysis::bench`]); impulse tests by
//!   logarithmic decrement ([`analysis::impulse`]); fitting the model to bench data
//!   ([`analysis::fit`]).
//! - [`io`]: TOML config, thesis input and output files, CSV, bench recordings
//!   ([`io::recording`]) and fit data ([`io::fit_data`]).
//!
//! ## Example
//!
//! The thesis vehicle on its closed spring, driven at 4 rad/s:
//!
//! ```
//! use airspring::{params::Parameters, simulation::{simulate, NoRecording}};
//!
//! let report = simulate(&Parameters::thesis(), &mut NoRecording)?;
//! let t = report.measurement.transmissibility;
//! assert!(t > 1.0 && t < 1.5, "below resonance the body moves a little more than the axle: {t}");
//! # Ok::<(), airspring::Error>(())
//! ```
#![warn(missing_docs)]

pub mod analysis;
pub mod control;
pub mod error;
pub mod excitation;
pub mod hybrid;
pub mod integrators;
pub mod io;
pub mod params;
pub mod physics;
pub mod simulation;
pub mod units;

pub use error::{Error, Result};
pub use params::Parameters;
