//! The air-spring corner as a component (issue 20): the spring with its air path
//! and accumulator (a restriction or a pipe's column, gas temperatures, the
//! spring's table) and its bump and rebound stops, with its own state slice, its
//! own switching functions and typed events, and ports. It knows nothing of masses
//! or roads: an assembly drives it.
//!
//! - **In:** the spring's height `h` (m) and its rate `dh/dt` (m/s), the opening
//!   the law (or valve) gives the path (m; 0 closed), and which stops touch in the
//!   current mode. Its state slice: the spring's air, then its column's flow and
//!   gas temperatures ([`AirNetwork::allocate`]), at any offset of a [`StateLayout`].
//! - **Out:** the force it puts on the body (up, N; the wheel gets the opposite),
//!   its pressures, flow, heat and area ([`AirRates`]); the rates of its slots.
//!
//! Built from it: the quarter car on the air network ([`crate::model::NetworkCar`]
//! = corner + body + wheel), the stiffness rig ([`crate::model::rig::SpringRig`] =
//! corner driven in displacement), and corners sharing one accumulator
//! ([`Corner::on_shared_accumulator`], [`SharedAccumulator`]); and, with the
//! thesis's two volumes as its air ([`TwoVolumeCorner`]), the stage-wise and the
//! switched car. The air is a [`CornerAir`]. The law's memory, the valve and the
//! levelling loop that the two-volume cars carry are the corner's
//! [`CornerElements`], assembled once for both of them.

mod elements;
mod shared;
mod two_volume;

pub(crate) use elements::CarParts;
pub use elements::CornerElements;
pub use shared::SharedAccumulator;
pub use two_volume::TwoVolumeCorner;
pub(crate) use two_volume::{quarter_car_input, quarter_car_rates};

use crate::params::Parameters;
use crate::physics::quarter_car::EvalError;
use crate::physics::state::LayoutFull;
use crate::physics::{
    AccumulatorGas, AirNetwork, AirRates, FlowModel, State, StateLayout, StopContact, Stops,
};

/// What an assembly gives the corner at one evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CornerInput {
    /// Spring height h (m).
    pub height_m: f64,
    /// dh/dt (m/s).
    pub height_rate_m_s: f64,
    /// The path's opening (m; 0 = closed).
    pub diameter_m: f64,
    /// Which stops touch.
    pub stops: StopContact,
}

/// What the corner gives back.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CornerOutput {
    /// The force on the body, up (N): gauge pressure × area, plus the stops'.
    pub force_n: f64,
    /// Pressures, flow, heat, area.
    pub air: AirRates,
}

/// The corner's events: which of its switching functions changed sign.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CornerEvent {
    /// `h − h_bump`: the bump stop touched or let go.
    BumpStop,
    /// `h_rebound − h`: the rebound stop touched or let go.
    ReboundStop,
}

/// A corner or accumulator that cannot be shared.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SharedAccumulatorError {
    /// Its state did not fit.
    Layout(LayoutFull),
    /// An accumulator shared by no corner.
    NoCorners,
}

/// What a corner's air is: given the ports, the rates of its slots and the force
/// its gas puts on the body (gauge pressure × area; the corner adds the stops').
/// The air network and the thesis's two volumes are its two kinds; a trait, not an
/// enum, so that each car's inner loop is compiled for its own air with no dispatch.
pub trait CornerAir {
    /// The rates of its slots at `y` (into `out`), its pressures and flow, and the
    /// gas's force on the body (N, up).
    fn evaluate_air(
        &self,
        y: &State,
        input: &CornerInput,
        out: &mut State,
    ) -> Result<CornerOutput, EvalError>;
}

impl<F: FlowModel> CornerAir for AirNetwork<F> {
    #[inline]
    fn evaluate_air(
        &self,
        y: &State,
        input: &CornerInput,
        out: &mut State,
    ) -> Result<CornerOutput, EvalError> {
        let air = self.rates(
            y,
            input.height_m,
            input.height_rate_m_s,
            input.diameter_m,
            out,
        )?;
        Ok(network_output(self, air))
    }
}

/// The network's rates with its gas's force on the body.
#[inline(always)]
fn network_output<F>(air: &AirNetwork<F>, rates: AirRates) -> CornerOutput {
    CornerOutput {
        force_n: (rates.spring_pressure_pa - air.spring.ambient_pressure_pa) * rates.area_m2,
        air: rates,
    }
}

/// The air-spring corner: its air (`A`: the air network, or the thesis's two
/// volumes) and the stops.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AirCorner<A> {
    /// Spring, path and accumulator (or the path to a shared one).
    pub air: A,
    /// Bump and rebound stops.
    pub stops: Stops,
}

/// The corner on the air network (the network car, the rig, shared accumulators).
pub type Corner<F> = AirCorner<AirNetwork<F>>;

impl<A: CornerAir> AirCorner<A> {
    /// The rates of its slots at `y` (into `out`) and what it gives the assembly.
    #[inline]
    pub fn evaluate(
        &self,
        y: &State,
        input: &CornerInput,
        out: &mut State,
    ) -> Result<CornerOutput, EvalError> {
        let gas = self.air.evaluate_air(y, input, out)?;
        Ok(self.with_stops(input, gas))
    }
}

impl<A> AirCorner<A> {
    /// The gas's output with the stops' force at `input` added.
    #[inline(always)]
    fn with_stops(&self, input: &CornerInput, gas: CornerOutput) -> CornerOutput {
        CornerOutput {
            force_n: gas.force_n + self.stops.force_n(input.height_m, input.stops),
            air: gas.air,
        }
    }

    /// Which stops touch at height `h` (m).
    #[inline]
    pub fn stops_at(&self, height_m: f64) -> StopContact {
        self.stops.contact_at(height_m)
    }

    /// Its switching functions at height `h` into `g`; returns how many.
    #[inline]
    pub fn switching(&self, height_m: f64, g: &mut [f64]) -> usize {
        self.stops.switching(height_m, g)
    }

    /// Which event function `k` of [`Self::switching`] is.
    #[inline]
    pub fn event(&self, k: usize) -> CornerEvent {
        if k == 0 && self.stops.bump.is_some() {
            CornerEvent::BumpStop
        } else {
            CornerEvent::ReboundStop
        }
    }

    /// Switches the stops' contact at its event (the located point may lie a rounding
    /// error short of the root, so the function's sign does not decide).
    #[inline]
    pub fn switch(&self, contact: &mut StopContact, event: CornerEvent) {
        match event {
            CornerEvent::BumpStop => contact.bump = !contact.bump,
            CornerEvent::ReboundStop => contact.rebound = !contact.rebound,
        }
    }
}

impl<F: FlowModel> Corner<F> {
    /// The corner of `p` on its own accumulator, charged to carry `sprung_weight_n` at
    /// the design height; its slots after the core five.
    pub fn new(p: &Parameters, flow: F, sprung_weight_n: f64) -> Result<Self, LayoutFull> {
        Ok(Self {
            air: AirNetwork::new(p, flow, sprung_weight_n)?,
            stops: Stops::of(p),
        })
    }

    /// A corner of several on one accumulator: its slots (the spring's air first;
    /// with a thermal gas, its spring's temperature) allocated from `layout`, charged
    /// to carry `sprung_weight_n` at the design height. Its own accumulator's
    /// constants are unused; the assembly holds the shared one ([`SharedAccumulator`]).
    pub fn on_shared_accumulator(
        p: &Parameters,
        flow: F,
        sprung_weight_n: f64,
        layout: &mut StateLayout,
    ) -> Result<Self, SharedAccumulatorError> {
        let air = AirNetwork::allocate(p, flow, sprung_weight_n, layout)
            .map_err(SharedAccumulatorError::Layout)?;
        Ok(Self {
            air,
            stops: Stops::of(p),
        })
    }

    /// [`Self::evaluate`] on a shared accumulator holding `air_kg` at `pressure_pa`
    /// and `density_kg_m3` (the assembly's state).
    #[inline]
    pub fn evaluate_on_accumulator(
        &self,
        y: &State,
        input: &CornerInput,
        (air_kg, pressure_pa, density_kg_m3): (f64, f64, f64),
        out: &mut State,
    ) -> Result<CornerOutput, EvalError> {
        let air = self.air.rates_on_accumulator(
            y,
            input.height_m,
            input.height_rate_m_s,
            input.diameter_m,
            (air_kg, pressure_pa, density_kg_m3),
            out,
        )?;
        Ok(self.with_stops(input, network_output(&self.air, air)))
    }

    /// [`Self::evaluate`] on a shared accumulator whose gas the assembly holds
    /// ([`SharedAccumulator::gas`]); with a thermal gas, its output's
    /// `air.accumulator_energy_w` is its term of the accumulator's energy balance.
    #[inline]
    pub fn evaluate_on_shared(
        &self,
        y: &State,
        input: &CornerInput,
        gas: &AccumulatorGas,
        out: &mut State,
    ) -> Result<CornerOutput, EvalError> {
        let air = self.air.rates_on_shared(
            y,
            input.height_m,
            input.height_rate_m_s,
            input.diameter_m,
            gas,
            out,
        )?;
        Ok(self.with_stops(input, network_output(&self.air, air)))
    }

    /// A closed path holds no moving column (at the closing event).
    #[inline]
    pub fn close(&self, y: &mut State) {
        self.air.close(y);
    }

    /// Whether height `h` lies outside the stroke.
    #[inline]
    pub fn outside_stroke(&self, height_m: f64) -> bool {
        self.air.geometry.outside_stroke(height_m)
    }

    /// The relative change of its air from the gas law (on its own accumulator).
    pub fn air_mass_drift_rel(&self, y: &State, height_m: f64) -> f64 {
        let total = self.air.total_air_kg;
        (self.air.air_mass_from_pressures(y, height_m) - total) / total
    }
}
