//! The physics: air spring and accumulator, orifice flow, the quarter car.
//! Pure functions of (parameters, state, input) that write into buffers.

pub mod air_spring;
pub mod orifice;
pub mod quarter_car;

pub use air_spring::{AirSpring, LinearSpring, StaticState};
pub use orifice::{AnyFlow, CompressibleFlow, FlowError, FlowModel, OrificeState, ThesisFlow};
pub use quarter_car::{Evaluation, ForcePressure, QuarterCar, State, STATE_DIM};
