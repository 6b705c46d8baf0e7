//! # airspring
//!
//! A quarter-vehicle active air-spring suspension: a sprung mass on an air
//! spring whose volume can be switched onto an accumulator through a controlled
//! orifice, a tire mass on a tire spring and damper, a road input (the thesis
//! bench's sine cam, ISO 8608 random roads, measured profiles, bumps, steps,
//! chirps), and control laws that open and close the orifice. The default is the thesis vehicle,
//! reproduced exactly ("thesis mode": its flow formula, dead band, integrator,
//! pressure lag and measurement); better physics and numerics are named options.
//!
//! ## A guide to the crate
//!
//! The layers, from the bottom up; each imports only those below it.
//!
//! - [`units`], [`error`]: conversion factors for the edges; typed errors.
//! - [`params`]: the parameter set, SI, units in every field name, the thesis
//!   input as its default; its validation; [`params::names`], the one list of law,
//!   integrator, flow and configuration names that configs and the CLI parse.
//! - [`physics`]: the named [`physics::State`], the air spring, the flow laws
//!   ([`physics::flow`]) and their dead band ([`physics::DeadBand`]), the quarter car —
//!   pure functions that write into buffers.
//! - [`control`], [`excitation`]: the orifice control laws behind
//!   [`control::ControlLaw`] (the thesis's, skyhook, groundhook, their hybrid, law 2
//!   on the height sensor; hysteresis and dwell as a law memory); the road behind
//!   [`excitation::Terrain`].
//! - [`integrators`]: the thesis's predictor–corrector, RK4, Dormand–Prince with
//!   dense output, event location — generic, knowing nothing of the car.
//! - [`model`]: what the car is as a dynamical system — evaluated stage by stage
//!   as the thesis program does ([`model::StagewiseCar`]), or as a switched system
//!   of modes with sliding ([`model::HybridCar`]).
//! - [`measure`]: observers of a run: the thesis's `compt`, the steady cycle,
//!   zero crossings, spectra, the ISO 2631-1 Wk weighting.
//! - [`run`]: the fixed-step and adaptive drivers (`step()` says why it returned),
//!   [`run::simulate_with`] for any law, terrain and flow law, and [`run::simulate`].
//! - [`analysis`]: studies built on runs — sweeps, summaries, the mechanical
//!   reference, bench recordings, impulse tests, fitting, design optimisation.
//! - [`io`]: TOML config, thesis input and output files, CSV, recordings, fit data.
//!
//! ## Example
//!
//! The thesis vehicle on its closed spring, driven at 4 rad/s:
//!
//! ```
//! use airspring::{params::Parameters, run::{simulate, NoRecording}};
//!
//! let report = simulate(&Parameters::thesis(), &mut NoRecording)?;
//! let t = report.transmissibility().expect("a sine input is measured");
//! assert!(t > 1.0 && t < 1.5, "below resonance the body moves a little more than the axle: {t}");
//! # Ok::<(), airspring::Error>(())
//! ```
#![warn(missing_docs)]

pub mod analysis;
pub mod control;
pub mod error;
pub mod excitation;
pub mod integrators;
pub mod io;
pub mod limits;
pub mod measure;
pub mod model;
pub mod params;
pub mod physics;
pub mod run;
pub mod table;
pub mod units;

pub use error::{Error, Result};
pub use params::Parameters;
