//! The physics: the named state, the air spring and accumulator, the flow
//! between them and its dead band, the quarter car. Pure functions of
//! (parameters, state, input) that write into buffers and allocate nothing.

pub mod air_spring;
pub mod dead_band;
pub mod flow;
pub mod quarter_car;
pub mod state;
pub mod time_scales;

pub use air_spring::{AirSpring, LinearSpring, StaticState};
pub use dead_band::{BandSide, Banded, DeadBand};
pub use flow::{AnyFlow, CompressibleFlow, FlowError, FlowModel, OrificeState, ThesisFlow};
pub use quarter_car::{Contact, Evaluation, ForcePressure, QuarterCar};
pub use state::{State, StateLayout, StateVector, CORE_DIM, STATE_CAPACITY};
