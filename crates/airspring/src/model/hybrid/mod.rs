//! The quarter car as a hybrid (switched) system: its discrete modes, their
//! switching functions and the sliding motion on the dead band's edges. What
//! the car *is* as a switched system; the driving loop that locates the events
//! and switches is [`crate::run::adaptive`].
//!
//! Here the modes and the car's constructors; in `sliding` the algebra on the
//! dead band's edges, in `events` the switching functions and their typed events
//! ([`HybridEvent`]), in `rhs` the right-hand side in a mode.
//!
//! The discrete **mode** — the orifice diameter the control law chose and the flow
//! regime of the dead band — is fixed for a whole step: every stage of the
//! Runge–Kutta step sees the same mode, so the right-hand side is smooth inside it.
//! The mode changes only at located **events**, the sign changes of
//!
//! - the control law's switching functions ([`ControlLaw::switching_functions`]:
//!   law 1 `x_s`, law 2 `x_s` and `v_s`, skyhook `v_s` and `v_s − v_t`, …) — with
//!   hysteresis or a dwell time, the law's memory's shifted functions `g ± band`
//!   and the lock's end `t − t_lock` ([`LawMemory::event_functions`]);
//! - with the orifice open, the dead band's edges `u ∓ band`, `u = 1 − p_s/p_a`
//!   (MODEL.md "Orifice flow");
//! - while sliding, the sliding conditions below;
//! - with a unilateral tire, its contact force `F_t` (MODEL.md "Tire contact"):
//!   the tire lifts off where `F_t` falls through 0 and touches down where it
//!   rises through it again;
//! - with a valve between the law and the orifice ([`ValveState`], MODEL.md "The
//!   valve"), `t − t_next` of its next change of motion (a delayed command's
//!   arrival, a rate-limited area reaching its target). The law's events then set
//!   the valve's command, and the flow sees the valve's opening at each time.
//!
//! A law on the accelerometer ([`AccelFilter`]) carries the filter's three states
//! after the core five; the law's switching functions are functions of them, met on
//! the dense output like any other.
//!
//! At a breakpoint of the terrain (a kink, an edge, a step) the driver ends the
//! step; evaluations at its end see the road's left limit
//! ([`Terrain::road_left`]), and the contact is decided anew on the far side.
//!
//! A step that crosses one is cut back to it (root-finding on the dense output to
//! [`EVENT_TOLERANCE_S`]), the mode is re-chosen on the far side, and integration
//! restarts.
//!
//! ## Sliding on the dead band (MODEL.md "The dead band makes a sliding mode")
//!
//! With the orifice open, the flow drives `u` onto an edge `u = σ·band` (σ = +1:
//! accumulator above the spring, inflow; σ = −1: outflow) and, while the spring's
//! motion pushes outward, holds it there. On the edge spring and accumulator are
//! one isentropic volume at the fixed pressure ratio `p_s/p_a = 1 − σ·band`, so
//! with `q = (p_s/p_a)^(1/n) = ρ_s/ρ_a` (n = γ unless `gas.polytropic_exponent` is set) the spring's air is algebraic in the volumes,
//!
//! ```text
//! m = q m_tot V / (V_a + q V),      ṁ_eq = dm/dV · dV/dt = q m_tot V_a / (V_a + q V)² · dV/dt
//! ```
//!
//! (the Filippov equivalent flow). The motion slides while `0 < σ ṁ_eq < |ṁ_edge|`,
//! with `ṁ_edge` the flow the orifice passes at the edge: it leaves, at a located
//! event, into the band when `σ ṁ_eq` falls through 0 and into free flow when it
//! exceeds `|ṁ_edge|`. The accumulator holds `m_tot − m`, so air is conserved
//! exactly, in sliding as everywhere.
//!
//! ## Example
//!
//! Law 2 with a 0.5 in orifice at 6 rad/s, to steady state:
//!
//! ```
//! use airspring::params::{IntegratorKind, LawKind, Parameters};
//! use airspring::run::{simulate, NoRecording};
//!
//! let mut p = Parameters::thesis();
//! p.control.law = LawKind::Approach;
//! p.orifice.open_diameter_m = 0.0127;
//! p.terrain.omega_rad_s = 6.0;
//! p.solver.integrator = IntegratorKind::Adaptive;
//! let r = simulate(&p, &mut NoRecording)?;
//! let (events, steady) = (r.events.unwrap(), r.steady_state.unwrap());
//! assert!(steady.converged && r.end_time_s < 12.0);
//! assert!(events.sliding_entries > 0 && r.rhs_evaluations < 12_000);
//! # Ok::<(), airspring::Error>(())
//! ```

use std::borrow::Cow;

use crate::control::memory::MAX_MEMORY_FUNCTIONS;
use crate::control::{AccelFilter, AnyLaw, ControlInput, ControlLaw, LawMemory, SwitchingOptions};
use crate::error::SimError;
use crate::error::TerrainError;
use crate::excitation::{AnyTerrain, RoadInput, Terrain};
use crate::integrators::{OdeSystem, StepControl};
use crate::model::corner::{
    quarter_car_input, quarter_car_rates, CarParts, CornerElements, TwoVolumeCorner,
};
use crate::model::HybridSystem;
use crate::params::{Parameters, TireContact};
use crate::physics::levelling::{LevellingEvent, MAX_LEVELLING_FUNCTIONS};
use crate::physics::quarter_car::{Contact, EvalError};
use crate::physics::{
    AirLedger, AnyFlow, BandSide, DeadBand, Evaluation, FlowError, FlowModel, ForcePressure,
    Levelling, LevellingReading, LevellingState, OrificeState, QuarterCar, State, StateLayout,
    StateVector, Valve, ValveState, STATE_CAPACITY,
};

mod events;
mod rhs;
mod sliding;

pub use events::HybridEvent;

/// Events are located to this width in time (s).
pub const EVENT_TOLERANCE_S: f64 = 1e-12;

/// The share of the integration tolerance by which a dead-band function must cross
/// zero to count (see [`HybridSystem::margin`]).
const MARGIN_FRACTION: f64 = 1.0;

/// The most switching functions the system has at once (the law and its memory,
/// contact, flow, the levelling loop).
pub const MAX_EVENTS: usize = MAX_MEMORY_FUNCTIONS + 3 + MAX_LEVELLING_FUNCTIONS;

/// The flow regime of the dead band (MODEL.md "Orifice flow"), with `u = 1 − p_s/p_a`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FlowMode {
    /// The orifice is closed: no flow whatever the pressures.
    Closed,
    /// Open, `|u| < band`: no flow.
    Band,
    /// Open, `u > band`: flow from the accumulator into the spring.
    Inflow,
    /// Open, `u < −band`: flow out of the spring.
    Outflow,
    /// Sliding on the edge `u = +band` (inflow side).
    SlideUpper,
    /// Sliding on the edge `u = −band` (outflow side).
    SlideLower,
    /// Open with no dead band (band = 0): the flow law's own ṁ(Δp), continuous
    /// through Δp = 0, with no switching.
    Free,
}

impl FlowMode {
    /// σ of a sliding mode.
    fn sigma(self) -> Option<f64> {
        match self {
            FlowMode::SlideUpper => Some(1.0),
            FlowMode::SlideLower => Some(-1.0),
            _ => None,
        }
    }
}

/// The discrete state, fixed over a step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mode {
    /// Orifice diameter the law chose at the step start (m); with a valve, its
    /// command (the opening is the valve's).
    pub diameter_m: f64,
    /// Flow regime.
    pub flow: FlowMode,
}

/// What a switch at an event was, for the driver's tally.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Switched {
    /// A control law's switching function changed sign.
    pub control: bool,
    /// What happened to the flow regime, if it changed.
    pub band: Option<BandEvent>,
    /// What happened to a unilateral tire's contact, if it changed.
    pub contact: Option<ContactEvent>,
    /// A bump or rebound stop touched or let go (the air network's car).
    pub stop: bool,
    /// Another discrete element changed (the valve).
    pub other: Option<DiscreteEvent>,
}

/// A change of a discrete element other than the law, the dead band, the tire's
/// contact and the stops.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DiscreteEvent {
    /// The valve's motion changed: a delayed command arrived, or a rate-limited area
    /// reached its target.
    Valve,
    /// The levelling loop's height error left or re-entered its dead band (the delay
    /// starts or resets).
    LevellingBand,
    /// The levelling valve opened or closed.
    LevellingValve,
    /// The load step.
    LoadStep,
}

/// A change of a unilateral tire's contact.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ContactEvent {
    /// The contact force fell through 0: the tire left the road.
    LiftOff,
    /// The contact force rose through 0 again: the tire is back on the road.
    TouchDown,
}

/// A change of the dead band's flow regime at an event.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BandEvent {
    /// Into or out of the band, not sliding.
    Crossing,
    /// Onto an edge, sliding.
    SlidingEntry,
    /// Off an edge.
    SlidingExit,
}

/// No flow (closed orifice, or inside the band).
struct NoFlow;

impl FlowModel for NoFlow {
    fn mass_flow_kg_s(&self, _s: &OrificeState) -> Result<f64, FlowError> {
        Ok(0.0)
    }
}

/// A flow law through its cheapest exact-to-round-off form
/// ([`FlowModel::mass_flow_fast_kg_s`]): the adaptive driver is not bound to the
/// thesis program's bits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FastFlow<F>(pub F);

impl<F: FlowModel> FlowModel for FastFlow<F> {
    #[inline]
    fn mass_flow_kg_s(&self, s: &OrificeState) -> Result<f64, FlowError> {
        self.0.mass_flow_fast_kg_s(s)
    }
}

/// The quarter car with its mode: corner + body + wheel, control law, terrain, flow law.
#[derive(Debug, Clone)]
pub struct HybridCar<C, T, F> {
    /// The masses' constants (and the air the corner was built from).
    pub car: QuarterCar,
    /// Spring and accumulator; the mode passes the flow law between them.
    pub corner: TwoVolumeCorner<()>,
    /// The control law.
    pub control: C,
    /// The road.
    pub terrain: T,
    /// The flow law through an open orifice (the band is handled by the modes).
    pub flow: FastFlow<F>,
    /// The dead band on `|u|`.
    pub dead_band: DeadBand,
    /// The state's slots.
    pub layout: StateLayout,
    /// The current mode.
    pub mode: Mode,
    /// Whether the tire touches the road (always, for a bilateral tire).
    pub touching: bool,
    /// The end of the current step when it is a breakpoint of the terrain:
    /// evaluations at or after it see the road's left limit. Infinite otherwise.
    pub breakpoint_s: f64,
    /// `q = (1 ∓ band)^(1/γ)` on the upper and lower edges.
    q_edge: [f64; 2],
    /// Right-hand-side evaluations so far.
    pub evaluations: u64,
    /// The accelerometer's filter, for a law on its estimates.
    pub sensor: Option<AccelFilter>,
    /// The law's memory, the valve, the levelling loop (started at
    /// [`HybridSystem::choose_initial_mode`]).
    elements: CornerElements,
}

impl HybridCar<AnyLaw, AnyTerrain, AnyFlow> {
    /// The system a parameter set describes: its terrain, law, flow law and dead band.
    pub fn of(params: &Parameters) -> Result<Self, TerrainError> {
        let q = CarParts::of(params)?;
        Ok(Self::new(q.car, q.law, q.terrain, q.flow, q.dead_band).with_elements(params))
    }
}

impl<C: ControlLaw, T: Terrain, F: FlowModel> HybridCar<C, T, F> {
    /// The system; its mode is chosen at the first [`HybridSystem::choose_initial_mode`].
    pub fn new(car: QuarterCar, control: C, terrain: T, flow: F, dead_band: DeadBand) -> Self {
        // ρ_s/ρ_a at a pressure ratio, through the gas law p ∝ ρ^n.
        let g = car.spring.exponent;
        let mut layout = StateLayout::core();
        let sensor = control
            .accelerometer_filter_rad_s()
            .map(|w| AccelFilter::after_core(w, &mut layout));
        Self {
            corner: TwoVolumeCorner::of_car(&car, ()),
            car,
            control,
            terrain,
            flow: FastFlow(flow),
            layout,
            mode: Mode {
                diameter_m: 0.0,
                flow: FlowMode::Closed,
            },
            q_edge: [
                dead_band.edge_ratio(1.0).powf(1.0 / g),
                dead_band.edge_ratio(-1.0).powf(1.0 / g),
            ],
            dead_band,
            touching: true,
            breakpoint_s: f64::INFINITY,
            evaluations: 0,
            sensor,
            elements: CornerElements::default(),
        }
    }

    /// The system with the law's switching, the valve and the levelling loop
    /// `params` names ([`CornerElements::of`]; none: the thesis's car bit for bit).
    pub fn with_elements(mut self, params: &Parameters) -> Self {
        self.elements = CornerElements::of(params, &mut self.layout);
        self
    }

    /// The system with a valve between the law and the orifice (`None`: the orifice
    /// follows the law, as in the thesis).
    pub fn with_valve(mut self, valve: Option<Valve>) -> Self {
        self.elements.valve_spec = valve;
        self
    }

    /// The system with the levelling loop and load step `params` names (neither:
    /// the thesis's car bit for bit); the levelling slots follow the others.
    pub fn with_levelling(mut self, params: &Parameters) -> Self {
        self.elements.set_levelling(params, &mut self.layout);
        self
    }

    /// The valve, if there is one.
    pub fn valve(&self) -> Option<&ValveState> {
        self.elements.valve()
    }

    /// The levelling loop's discrete state.
    pub fn levelling_state(&self) -> &LevellingState {
        self.elements.levelling_state()
    }

    /// The car as it is at `y`: with levelling or a load step, the body's mass and the
    /// total air of the moment ([`QuarterCar::adjusted`]); else the car itself,
    /// borrowed (no copy on the thesis's path).
    #[inline(always)]
    pub fn car_at(&self, y: &State) -> Cow<'_, QuarterCar> {
        match &self.elements.levelling {
            None => Cow::Borrowed(&self.car),
            Some(l) => Cow::Owned(
                self.car
                    .levelled(l, self.elements.levelling_state.loaded, y),
            ),
        }
    }

    /// The corner as it is at `y`: with levelling, its total air of the moment; else
    /// the corner itself, borrowed.
    #[inline(always)]
    pub fn corner_at(&self, y: &State) -> Cow<'_, TwoVolumeCorner<()>> {
        match &self.elements.levelling {
            None => Cow::Borrowed(&self.corner),
            Some(l) => {
                let (_, extra_air_kg) = l.adjustments(self.elements.levelling_state.loaded, y);
                Cow::Owned(self.corner.with_extra_air(extra_air_kg))
            }
        }
    }

    /// What the law sees of `(t, y)`: the state and, with an accelerometer, its estimates.
    #[inline]
    pub fn input(&self, t: f64, y: &State) -> ControlInput {
        ControlInput::sensed(t, y, self.sensor.as_ref())
    }

    /// The orifice's opening at `t` (m): the mode's diameter, or the valve's.
    #[inline]
    pub fn opening_m(&self, t: f64) -> f64 {
        match &self.elements.valve {
            Some(v) => v.diameter_m(t),
            None => self.mode.diameter_m,
        }
    }

    /// The road at `t` as the current step sees it (its left limit at a breakpoint
    /// that ends the step).
    #[inline]
    pub fn road_at(&self, t: f64) -> RoadInput {
        if t >= self.breakpoint_s {
            self.terrain.road_left(t)
        } else {
            self.terrain.road(t)
        }
    }

    /// The contact the current mode imposes on an evaluation.
    #[inline]
    fn contact(&self) -> Contact {
        match (self.unilateral(), self.touching) {
            (false, _) => Contact::Road,
            (true, true) => Contact::Touching,
            (true, false) => Contact::Airborne,
        }
    }

    /// The system with the law run under hysteresis bands and a dwell time (none:
    /// the law as it is).
    pub fn with_switching(mut self, options: SwitchingOptions) -> Self {
        self.elements.switching_options = options;
        self
    }

    /// The law's memory, if it runs with one.
    pub fn law_memory(&self) -> Option<&LawMemory> {
        self.elements.law_memory()
    }
}
