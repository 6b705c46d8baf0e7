//! The physics: the named state, the air spring and accumulator, the flow
//! between them and its dead band, the quarter car; and, chosen once at
//! construction beside the thesis's two volumes, the air network with the
//! elements that have states of their own (a pipe's column, gas temperatures). Pure functions of
//! (parameters, state, input) that write into buffers and allocate nothing.

pub mod air_path;
pub mod air_spring;
pub mod dead_band;
pub mod flow;
pub mod geometry;
pub mod heat;
pub mod levelling;
pub mod network;
pub mod quarter_car;
pub mod spring_table;
pub mod state;
pub mod stops;
pub mod time_scales;
pub mod two_volume;
pub mod valve;

pub use air_path::{Column, ColumnLoss, OrificePipe, Pipe};
pub use air_spring::{AirSpring, LinearSpring, StaticState};
pub use dead_band::{BandSide, Banded, DeadBand};
pub use flow::{
    AnyFlow, CompressibleFlow, FlowError, FlowModel, Iso6358Flow, OrificeState, ThesisFlow,
};
pub use geometry::{Geometry, Shape, SpringGeometry};
pub use heat::HeatExchange;
pub use levelling::{AirLedger, Levelling, LevellingReading, LevellingState, ValvePosition};
pub use network::{AccumulatorGas, AirNetwork, AirRates, NetworkGas, NetworkPath};
pub use quarter_car::{Contact, Evaluation, ForcePressure, QuarterCar};
pub use spring_table::SpringTable;
pub use state::{State, StateLayout, StateVector, CORE_DIM, STATE_CAPACITY};
pub use stops::{StopContact, Stops};
pub use two_volume::{AccumulatorMemo, TwoVolume};
pub use valve::{Valve, ValveState};
