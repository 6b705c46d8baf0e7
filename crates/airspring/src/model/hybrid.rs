//! The quarter car as a hybrid (switched) system: its discrete modes, their
//! switching functions and the sliding motion on the dead band's edges. What
//! the car *is* as a switched system; the driving loop that locates the events
//! and switches is [`crate::run::adaptive`].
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
use crate::model::HybridSystem;
use crate::params::{Parameters, TireContact};
use crate::physics::levelling::{LevellingEvent, MAX_LEVELLING_FUNCTIONS};
use crate::physics::quarter_car::{AccumulatorMemo, Contact, EvalError};
use crate::physics::{
    AirLedger, AnyFlow, BandSide, DeadBand, Evaluation, FlowError, FlowModel, ForcePressure,
    Levelling, LevellingReading, LevellingState, OrificeState, QuarterCar, State, StateLayout,
    StateVector, Valve, ValveState, STATE_CAPACITY,
};

/// Events are located to this width in time (s).
pub const EVENT_TOLERANCE_S: f64 = 1e-12;

/// The share of the integration tolerance by which a dead-band function must cross
/// zero to count (see [`HybridCar::margin`]).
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

/// The quarter car with its mode: model, control law, terrain, flow law.
#[derive(Debug, Clone)]
pub struct HybridCar<C, T, F> {
    /// The model's constants.
    pub car: QuarterCar,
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
    memo: AccumulatorMemo,
    /// Hysteresis and dwell of the law ([`Self::with_switching`]).
    switching_options: SwitchingOptions,
    /// The law's memory, when it runs with one (set at [`Self::choose_initial_mode`]).
    memory: Option<LawMemory>,
    /// The accelerometer's filter, for a law on its estimates.
    pub sensor: Option<AccelFilter>,
    /// The valve's constants ([`Self::with_valve`]).
    valve_spec: Option<Valve>,
    /// The valve, when there is one (set at [`Self::choose_initial_mode`]).
    valve: Option<ValveState>,
    /// The levelling loop and the load step ([`Self::with_levelling`]).
    levelling: Option<Levelling>,
    /// Their discrete state.
    levelling_state: LevellingState,
}

impl HybridCar<AnyLaw, AnyTerrain, AnyFlow> {
    /// The system a parameter set describes: its terrain, law, flow law and dead band.
    pub fn of(params: &Parameters) -> Result<Self, TerrainError> {
        let terrain = AnyTerrain::of(params)?;
        Ok(Self::new(
            QuarterCar::new(params),
            AnyLaw::of(params, terrain.driving_frequency_rad_s()),
            terrain,
            AnyFlow::new(params),
            DeadBand::new(params.orifice.dead_band),
        )
        .with_switching(SwitchingOptions::of(params))
        .with_valve(Valve::of(&params.valve))
        .with_levelling(params))
    }
}

impl<C: ControlLaw, T: Terrain, F: FlowModel> HybridCar<C, T, F> {
    /// The system; its mode is chosen at the first [`Self::choose_initial_mode`].
    pub fn new(car: QuarterCar, control: C, terrain: T, flow: F, dead_band: DeadBand) -> Self {
        // ρ_s/ρ_a at a pressure ratio, through the gas law p ∝ ρ^n.
        let g = car.spring.exponent;
        let mut layout = StateLayout::core();
        let sensor = control
            .accelerometer_filter_rad_s()
            .map(|w| AccelFilter::after_core(w, &mut layout));
        Self {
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
            memo: AccumulatorMemo::new(),
            switching_options: SwitchingOptions::default(),
            memory: None,
            sensor,
            valve_spec: None,
            valve: None,
            levelling: None,
            levelling_state: LevellingState::default(),
        }
    }

    /// The system with a valve between the law and the orifice (`None`: the orifice
    /// follows the law, as in the thesis).
    pub fn with_valve(mut self, valve: Option<Valve>) -> Self {
        self.valve_spec = valve;
        self
    }

    /// The system with the levelling loop and load step `params` names (neither:
    /// the thesis's car bit for bit); the levelling slots follow the others.
    pub fn with_levelling(mut self, params: &Parameters) -> Self {
        self.levelling = Levelling::of(params, &mut self.layout);
        self
    }

    /// The valve, if there is one.
    pub fn valve(&self) -> Option<&ValveState> {
        self.valve.as_ref()
    }

    /// The levelling loop's discrete state.
    pub fn levelling_state(&self) -> &LevellingState {
        &self.levelling_state
    }

    /// The car as it is at `y`: with levelling or a load step, the body's mass and the
    /// total air of the moment ([`QuarterCar::adjusted`]); else the car itself,
    /// borrowed (no copy on the thesis's path).
    #[inline(always)]
    pub fn car_at(&self, y: &State) -> Cow<'_, QuarterCar> {
        match &self.levelling {
            None => Cow::Borrowed(&self.car),
            Some(l) => Cow::Owned(self.car.levelled(l, self.levelling_state.loaded, y)),
        }
    }

    /// The levelling valve's row at `y` (with levelling; the spring's air on an edge
    /// is the edge's).
    pub fn levelling_reading(&self, y: &State) -> Option<LevellingReading> {
        let l = self.levelling.as_ref().filter(|l| l.slots.is_some())?;
        let m = match self.mode.flow.sigma() {
            Some(sigma) => self.edge_rates(sigma, y).0,
            None => y.spring_air_kg(),
        };
        let car = self.car_at(y);
        let rho_s = m / car.spring.volume_m3(car.height_m(y));
        let ps = car.spring.pressure_pa(rho_s);
        Some(l.reading(&self.levelling_state, y, ps, rho_s))
    }

    /// The air added and vented and the balance at `y` (with levelling).
    pub fn air_ledger(&self, y: &State) -> Option<AirLedger> {
        let l = self.levelling.as_ref().filter(|l| l.slots.is_some())?;
        Some(self.car.air_ledger(l, self.levelling_state.loaded, y))
    }

    /// What the law sees of `(t, y)`: the state and, with an accelerometer, its estimates.
    #[inline]
    pub fn input(&self, t: f64, y: &State) -> ControlInput {
        ControlInput::sensed(t, y, self.sensor.as_ref())
    }

    /// The orifice's opening at `t` (m): the mode's diameter, or the valve's.
    #[inline]
    pub fn opening_m(&self, t: f64) -> f64 {
        match &self.valve {
            Some(v) => v.diameter_m(t),
            None => self.mode.diameter_m,
        }
    }

    /// Whether the tire can leave the road.
    #[inline]
    pub fn unilateral(&self) -> bool {
        self.car.tire_contact == TireContact::Unilateral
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

    /// Decides the contact anew at `(t, y)` (the start of a run, the far side of a
    /// breakpoint); says how it changed.
    pub fn recheck_contact(&mut self, t: f64, y: &State) -> Option<ContactEvent> {
        if !self.unilateral() {
            return None;
        }
        let touching = self.car.contact_force_n(y, self.road_at(t)) > 0.0;
        let changed = touching != self.touching;
        self.touching = touching;
        changed.then_some(if touching {
            ContactEvent::TouchDown
        } else {
            ContactEvent::LiftOff
        })
    }

    /// The system with the law run under hysteresis bands and a dwell time (none:
    /// the law as it is).
    pub fn with_switching(mut self, options: SwitchingOptions) -> Self {
        self.switching_options = options;
        self
    }

    /// The law's memory, if it runs with one.
    pub fn law_memory(&self) -> Option<&LawMemory> {
        self.memory.as_ref()
    }

    /// `u = 1 − p_s/p_a` of a state.
    #[inline]
    pub fn pressure_offset(&self, y: &State) -> f64 {
        let (ps, pa, ..) = self.car_at(y).pressures(y);
        DeadBand::offset(ps, pa)
    }

    /// The spring's air on the edge σ at this state's volume, and `dm/dt` there.
    #[inline]
    pub fn edge_air(&self, sigma: f64, y: &State) -> (f64, f64) {
        let (m, mdot, _) = self.edge_rates(sigma, y);
        (m, mdot)
    }

    /// The spring's air on the edge σ, its rate `dm/dt` and the share of it the
    /// orifice carries (kg, kg/s, kg/s). Without levelling the two rates are one; with
    /// it the total `M` changes at the valve's net flow `Ṁ` and, from
    /// `m = q M V/(V_a + q V)`, the spring takes `q V/(V_a + q V) · Ṁ` of it: the
    /// orifice carries `dm/dt − Ṁ` (MODEL.md "Levelling").
    #[inline]
    pub fn edge_rates(&self, sigma: f64, y: &State) -> (f64, f64, f64) {
        let q = if sigma > 0.0 {
            self.q_edge[0]
        } else {
            self.q_edge[1]
        };
        match self.levelling.as_ref().filter(|l| l.slots.is_some()) {
            None => {
                let (m, mdot) = self.car_at(y).air_at_density_ratio(q, y);
                (m, mdot, mdot)
            }
            Some(l) => self.edge_rates_levelled(l, q, y),
        }
    }

    /// [`Self::edge_rates`] with the levelling valve's flow (out of the thesis's path).
    #[inline(never)]
    fn edge_rates_levelled(&self, l: &Levelling, q: f64, y: &State) -> (f64, f64, f64) {
        let car = self.car_at(y);
        let (m, mdot) = car.air_at_density_ratio(q, y);
        let v = car.spring.volume_m3(car.height_m(y));
        let rho_s = m / v;
        let net = {
            let (sup, exh) = l.flows_kg_s(
                self.levelling_state.valve,
                car.spring.pressure_pa(rho_s),
                rho_s,
            );
            sup - exh
        };
        let va = car.spring.accumulator_volume_m3;
        let den = va + q * v;
        (m, mdot + q * v / den * net, mdot - va / den * net)
    }

    /// The flow the open orifice passes at the edge σ at `t` (kg/s, signed).
    fn edge_flow(&self, sigma: f64, t: f64, y: &State) -> Result<f64, EvalError> {
        let (m, _) = self.edge_air(sigma, y);
        let mut ye = *y;
        ye.set_spring_air_kg(m);
        let (ps, pa, rho_s, rho_a, _) = self.car_at(&ye).pressures(&ye);
        self.flow
            .mass_flow_kg_s(&OrificeState {
                spring_pressure_pa: ps,
                accumulator_pressure_pa: pa,
                spring_density_kg_m3: rho_s,
                accumulator_density_kg_m3: rho_a,
                diameter_m: self.opening_m(t),
            })
            .map_err(EvalError::Flow)
    }

    /// The right-hand side in the current mode, without counting it.
    pub fn evaluate(&self, t: f64, y: &State, out: &mut State) -> Result<Evaluation, SimError> {
        let road = self.road_at(t);
        let d = self.opening_m(t);
        let f = ForcePressure::Current;
        let c = self.contact();
        let car = self.car_at(y);
        let car = car.as_ref();
        // The spring's air the evaluation sees: the state's, or on an edge the edge's.
        let mut spring_air_kg = y.spring_air_kg();
        let r = match self.mode.flow {
            FlowMode::Closed | FlowMode::Band => {
                car.derivatives_in_contact(&NoFlow, y, road, d, f, c, out, &self.memo)
            }
            FlowMode::Inflow | FlowMode::Outflow | FlowMode::Free => {
                car.derivatives_in_contact(&self.flow, y, road, d, f, c, out, &self.memo)
            }
            FlowMode::SlideUpper | FlowMode::SlideLower => {
                let sigma = self.mode.flow.sigma().unwrap_or(1.0);
                let (m, _, orifice) = self.edge_rates(sigma, y);
                spring_air_kg = m;
                let mut ye = *y;
                ye.set_spring_air_kg(m);
                car.derivatives_in_contact(
                    &NoFlow,
                    &ye,
                    road,
                    d,
                    f,
                    c,
                    out,
                    &AccumulatorMemo::new(),
                )
                .map(|mut ev| {
                    out.set_spring_air_kg(orifice);
                    ev.mass_flow_kg_s = orifice;
                    ev
                })
            }
        };
        let mut ev = r.map_err(|e| e.at(t))?;
        if let Some(l) = &self.levelling {
            self.add_levelling(l, car, spring_air_kg, y, &ev, out);
        }
        if self.valve.is_some() {
            ev.orifice_command_diameter_m = self.mode.diameter_m;
        }
        if let Some(s) = &self.sensor {
            let a = out.sprung_velocity_m_s();
            s.rates(y, a, out);
        }
        Ok(ev)
    }

    /// The levelling valve's flows on top of the orifice's in an evaluation of the
    /// spring holding `spring_air_kg` (on an edge the edge's air, and the spring's
    /// rate is then the edge's own, `dm/dt`). Out of the thesis's path.
    #[inline(never)]
    fn add_levelling(
        &self,
        l: &Levelling,
        car: &QuarterCar,
        spring_air_kg: f64,
        y: &State,
        ev: &Evaluation,
        out: &mut State,
    ) {
        let rho_s = spring_air_kg / car.spring.volume_m3(ev.height_m);
        l.add_flows(
            self.levelling_state.valve,
            ev.spring_pressure_pa,
            rho_s,
            y,
            out,
        );
    }

    /// The control law's part of [`Self::switching`]: its switching functions (or,
    /// with memory, its memory's event functions) at `(t, y)` and their sides; returns
    /// how many. Cheap: no pressures, no flow.
    #[inline]
    pub fn law_functions(
        &self,
        t: f64,
        y: &State,
        g: &mut [f64; MAX_EVENTS],
        side: &mut [Option<bool>; MAX_EVENTS],
    ) -> usize {
        let input = self.input(t, y);
        match &self.memory {
            Some(m) => {
                let mut held = [false; MAX_MEMORY_FUNCTIONS];
                let n = m.event_functions(&self.control, &input, &mut g[..], &mut held);
                for (s, h) in side.iter_mut().zip(&held[..n]) {
                    *s = Some(*h);
                }
                n
            }
            None => {
                let mut gl = [0.0; crate::control::MAX_SWITCHING_FUNCTIONS];
                let n = self.control.switching_functions(&input, &mut gl);
                g[..n].copy_from_slice(&gl[..n]);
                side[..n].fill(None);
                n
            }
        }
    }

    /// The switching functions of the current mode at `(t, y)`, and the side
    /// (`g > 0`) each is on while the mode holds (`None`: the side at the step start).
    /// Returns `(n_fixed, n)`: the first `n_fixed` are the law's, then with a
    /// unilateral tire its contact force, then with a valve on its way `t − t_next` of
    /// the valve (none needs a margin); the flow's follow up to `n`.
    pub fn switching(
        &self,
        t: f64,
        y: &State,
        g: &mut [f64; MAX_EVENTS],
        side: &mut [Option<bool>; MAX_EVENTS],
    ) -> Result<(usize, usize), SimError> {
        let n_law = self.law_functions(t, y, g, side);
        let band = self.dead_band;
        let mut n = n_law;
        if self.unilateral() {
            g[n] = self.car.contact_force_n(y, self.road_at(t));
            side[n] = Some(self.touching);
            n += 1;
        }
        if let Some(tn) = self.valve_change_s() {
            g[n] = t - tn;
            side[n] = Some(false);
            n += 1;
        }
        if let Some(l) = &self.levelling {
            n += l.functions(&self.levelling_state, t, y, &mut g[n..], &mut side[n..]);
        }
        let n_fixed = n;
        let mut push = |v: f64, s: bool, n: &mut usize| {
            g[*n] = v;
            side[*n] = Some(s);
            *n += 1;
        };
        match self.mode.flow {
            FlowMode::Closed | FlowMode::Free => {}
            FlowMode::Band => {
                let u = self.pressure_offset(y);
                push(band.edge_function(1.0, u), false, &mut n);
                push(band.edge_function(-1.0, u), true, &mut n);
            }
            FlowMode::Inflow => push(
                band.edge_function(1.0, self.pressure_offset(y)),
                true,
                &mut n,
            ),
            FlowMode::Outflow => push(
                band.edge_function(-1.0, self.pressure_offset(y)),
                false,
                &mut n,
            ),
            FlowMode::SlideUpper | FlowMode::SlideLower => {
                let sigma = self.mode.flow.sigma().unwrap_or(1.0);
                let (_, _, mdot) = self.edge_rates(sigma, y);
                let edge = self.edge_flow(sigma, t, y).map_err(|e| e.at(t))?;
                push(sigma * mdot, true, &mut n);
                push(edge.abs() - sigma * mdot, true, &mut n);
            }
        }
        Ok((n_fixed, n))
    }

    /// How far past zero a flow function must be for its sign change to count, given
    /// the integrator's tolerances. Just outside an edge the free flow is stiff
    /// (`ṁ ∝ sqrt(Δp)` grows fast with `u`), so after leaving sliding into free flow
    /// the motion hugs the edge within the integration error, and without a margin of
    /// that size `u − band` would flicker across zero, an event each time. The margin
    /// is the tolerance on the air mass carried to `u`, `|∂u/∂m| ≈ γ (1/m + 1/m_a)`.
    /// A real crossing passes it a moment later and is then located where `g` is
    /// zero, so it costs no accuracy. The law's functions need none.
    pub fn margin(
        &self,
        index: usize,
        n_law: usize,
        g: &[f64; MAX_EVENTS],
        y: &State,
        control: &StepControl,
    ) -> f64 {
        if index < n_law {
            0.0
        } else if self.mode.flow.sigma().is_some() {
            control.rtol * (g[n_law].abs() + g[n_law + 1].abs())
        } else {
            let m = y.spring_air_kg();
            let m_a = self.car_at(y).total_air_kg - m;
            let tol_kg = control.atol + control.rtol * m;
            MARGIN_FRACTION * tol_kg * self.car.spring.exponent * (1.0 / m + 1.0 / m_a)
        }
    }

    /// Whether the motion at `y` slides on the edge σ: both sides' flows point at it.
    fn slides(&self, sigma: f64, t: f64, y: &State) -> Result<bool, SimError> {
        let (_, _, mdot) = self.edge_rates(sigma, y);
        let edge = self.edge_flow(sigma, t, y).map_err(|e| e.at(t))?;
        Ok(sigma * mdot > 0.0 && sigma * mdot < edge.abs())
    }

    /// The regime an open orifice starts in at `y`, from `u` alone.
    fn open_regime(&self, y: &State) -> FlowMode {
        match self.dead_band.regime(self.pressure_offset(y)) {
            BandSide::NoBand => FlowMode::Free,
            BandSide::Inside => FlowMode::Band,
            BandSide::Inflow => FlowMode::Inflow,
            BandSide::Outflow => FlowMode::Outflow,
        }
    }

    /// When the valve's motion next changes on its own, if there is a valve.
    #[inline]
    fn valve_change_s(&self) -> Option<f64> {
        self.valve.as_ref().and_then(|v| v.next_change_s())
    }

    /// Chooses the mode at the start of a run (and starts the law's memory and the
    /// valve, at rest at the law's command).
    pub fn choose_initial_mode(&mut self, t: f64, y: &State) {
        if let Some(l) = &self.levelling {
            self.levelling_state = l.start(t, y);
        }
        self.touching = true;
        self.recheck_contact(t, y);
        let input = self.input(t, y);
        self.memory = LawMemory::start(&self.control, self.switching_options, &input);
        let d = match &self.memory {
            Some(m) => m.diameter_m(),
            None => self.control.orifice_diameter_m(&input),
        };
        self.valve = self.valve_spec.map(|v| ValveState::start(v, t, d));
        self.mode = if d > 0.0 {
            Mode {
                diameter_m: d,
                flow: self.open_regime(y),
            }
        } else {
            Mode {
                diameter_m: 0.0,
                flow: FlowMode::Closed,
            }
        };
    }

    /// Switches the mode at an event, on the far side `(t, y)` of the crossing of
    /// function `index` (`n_law` of them belong to the law), and says what the
    /// switch was. Puts a state entering or leaving sliding exactly on the edge.
    pub fn switch_at_event(
        &mut self,
        t: f64,
        y: &mut State,
        index: usize,
        n_law: usize,
    ) -> Result<Switched, SimError> {
        // The levelling loop's functions close the fixed block: an event of theirs
        // changes the loop alone; the others' indices are counted without them.
        let n_levelling = self.levelling_function_count(t, y);
        let first = n_law - n_levelling;
        if (first..n_law).contains(&index) {
            return Ok(self.levelling_event(t, index - first));
        }
        let (index, n_law) = if index >= n_law {
            (index - n_levelling, first)
        } else {
            (index, first)
        };
        let valve_function = self.valve_change_s().is_some();
        if valve_function && index + 1 == n_law {
            return Ok(self.valve_event(t, y));
        }
        if self.unilateral() && index + 1 + usize::from(valve_function) == n_law {
            // The contact force changed sign: the orifice and the flow stay as they are.
            self.touching = !self.touching;
            return Ok(Switched {
                contact: Some(if self.touching {
                    ContactEvent::TouchDown
                } else {
                    ContactEvent::LiftOff
                }),
                ..Switched::default()
            });
        }
        let prev = self.mode;
        let input = self.input(t, y);
        let d = match &mut self.memory {
            Some(m) if index < n_law => {
                m.observe_event(&self.control, &input, index);
                m.diameter_m()
            }
            Some(m) => m.diameter_m(),
            // A law function crossed: decide on the sides the event locator counts
            // (`g > 0`; a root landing on `g = 0` exactly is on the far side of a
            // downward crossing), where the law gives its rule on them. The law's own
            // test on the state can disagree exactly there: `x_s v_s > 0` is false at
            // `x_s = 0`, and the orifice would stay open until the next event.
            None if index < n_law => {
                let mut g = [0.0; crate::control::MAX_SWITCHING_FUNCTIONS];
                let n = self.control.switching_functions(&input, &mut g);
                self.control
                    .orifice_diameter_on_sides_m(&g.map(|g| g > 0.0)[..n])
                    .unwrap_or_else(|| self.control.orifice_diameter_m(&input))
            }
            None => self.control.orifice_diameter_m(&input),
        };
        let flow = if let (true, Some(v)) = (index < n_law, &mut self.valve) {
            // The law commands the valve; the flow follows the valve's opening.
            v.command(t, d)?;
            if !v.passes_flow(t) {
                FlowMode::Closed
            } else if prev.flow == FlowMode::Closed {
                self.open_regime(y)
            } else {
                prev.flow
            }
        } else if index < n_law {
            if d <= 0.0 {
                FlowMode::Closed
            } else if prev.flow == FlowMode::Closed {
                self.mode.diameter_m = d;
                self.open_regime(y)
            } else {
                prev.flow
            }
        } else {
            // A flow function: the orifice stays as it is.
            let second = index > n_law;
            use FlowMode::*;
            match prev.flow {
                Closed => Closed,
                Free => Free,
                Inflow | Outflow => {
                    let sigma = if prev.flow == Inflow { 1.0 } else { -1.0 };
                    if self.slides(sigma, t, y)? {
                        if sigma > 0.0 {
                            SlideUpper
                        } else {
                            SlideLower
                        }
                    } else {
                        Band
                    }
                }
                Band => {
                    let sigma = if second { -1.0 } else { 1.0 };
                    if self.slides(sigma, t, y)? {
                        if sigma > 0.0 {
                            SlideUpper
                        } else {
                            SlideLower
                        }
                    } else if sigma > 0.0 {
                        Inflow
                    } else {
                        Outflow
                    }
                }
                SlideUpper => {
                    if second {
                        Inflow
                    } else {
                        Band
                    }
                }
                SlideLower => {
                    if second {
                        Outflow
                    } else {
                        Band
                    }
                }
            }
        };
        let was_sliding = prev.flow.sigma().is_some();
        let sliding = flow.sigma().is_some();
        let switched = if index >= n_law {
            Switched {
                band: Some(match (was_sliding, sliding) {
                    (false, true) => BandEvent::SlidingEntry,
                    (true, false) => BandEvent::SlidingExit,
                    _ => BandEvent::Crossing,
                }),
                ..Switched::default()
            }
        } else {
            Switched {
                control: true,
                band: (was_sliding && !sliding).then_some(BandEvent::SlidingExit),
                ..Switched::default()
            }
        };
        // On the edge the air is algebraic: entering, put the state on it; leaving,
        // start from exactly where the sliding motion ended.
        if let Some(sigma) = flow.sigma().or(prev.flow.sigma()) {
            if sliding || was_sliding {
                y.set_spring_air_kg(self.edge_air(sigma, y).0);
            }
        }
        let diameter_m = if flow == FlowMode::Closed && self.valve.is_none() {
            0.0
        } else {
            d
        };
        self.mode = Mode { diameter_m, flow };
        Ok(switched)
    }

    /// How many switching functions the levelling loop has in its present state.
    fn levelling_function_count(&self, t: f64, y: &State) -> usize {
        let Some(l) = &self.levelling else {
            return 0;
        };
        let mut g = [0.0; MAX_LEVELLING_FUNCTIONS];
        let mut side = [None; MAX_LEVELLING_FUNCTIONS];
        l.functions(&self.levelling_state, t, y, &mut g, &mut side)
    }

    /// The levelling loop's event: function `k` of its own crossed at `t`. The
    /// orifice's mode stays (the valve's flow only adds to the spring's air).
    fn levelling_event(&mut self, t: f64, k: usize) -> Switched {
        let Some(l) = &self.levelling else {
            return Switched::default();
        };
        let what = l.switch(&mut self.levelling_state, t, k);
        Switched {
            other: Some(match what {
                LevellingEvent::Band => DiscreteEvent::LevellingBand,
                LevellingEvent::Valve => DiscreteEvent::LevellingValve,
                LevellingEvent::Load => DiscreteEvent::LoadStep,
            }),
            ..Switched::default()
        }
    }

    /// The valve's own event: its motion changed at `t` (a delayed command arrived, a
    /// rate-limited area reached its target). The flow regime follows its opening;
    /// the law's command stays.
    fn valve_event(&mut self, t: f64, y: &mut State) -> Switched {
        let prev = self.mode.flow;
        let passes = match &mut self.valve {
            Some(v) => {
                let due = v.next_change_s().unwrap_or(t);
                v.advance(due.max(t));
                v.passes_flow(t)
            }
            None => prev != FlowMode::Closed,
        };
        let flow = if !passes {
            FlowMode::Closed
        } else if prev == FlowMode::Closed {
            self.open_regime(y)
        } else {
            prev
        };
        // Closing from sliding: start from exactly where the sliding motion ended.
        let exit = prev.sigma().filter(|_| flow != prev);
        if let Some(sigma) = exit {
            y.set_spring_air_kg(self.edge_air(sigma, y).0);
        }
        self.mode.flow = flow;
        Switched {
            band: exit.map(|_| BandEvent::SlidingExit),
            other: Some(DiscreteEvent::Valve),
            ..Switched::default()
        }
    }

    /// After an accepted step in sliding, the state's air back on the edge (it
    /// already is, to the step's error: the derivative is the edge's own).
    pub fn project(&self, y: &mut State) {
        if let Some(sigma) = self.mode.flow.sigma() {
            y.set_spring_air_kg(self.edge_air(sigma, y).0);
        }
    }
}

impl<C: ControlLaw, T: Terrain, F: FlowModel> OdeSystem<STATE_CAPACITY> for HybridCar<C, T, F> {
    #[inline]
    fn rhs(&mut self, t: f64, y: &StateVector, dydt: &mut StateVector) -> Result<(), SimError> {
        self.evaluations += 1;
        self.evaluate(t, State::view(y), State::view_mut(dydt))
            .map(|_| ())
    }

    #[inline]
    fn dimension(&self) -> usize {
        self.layout.dimension()
    }
}

impl<C: ControlLaw, T: Terrain, F: FlowModel> HybridSystem for HybridCar<C, T, F> {
    type Road = T;

    fn terrain(&self) -> &T {
        &self.terrain
    }

    fn layout(&self) -> &StateLayout {
        &self.layout
    }

    fn evaluations(&self) -> u64 {
        self.evaluations
    }

    fn initial_state(&self, p: &Parameters) -> State {
        let mut y = self.car.initial_state(p);
        if let Some(l) = &self.levelling {
            l.init_filter(&mut y);
        }
        y
    }

    fn choose_initial_mode(&mut self, t: f64, y: &State) {
        HybridCar::choose_initial_mode(self, t, y)
    }

    fn switching(
        &self,
        t: f64,
        y: &State,
        g: &mut [f64; MAX_EVENTS],
        side: &mut [Option<bool>; MAX_EVENTS],
    ) -> Result<(usize, usize), SimError> {
        HybridCar::switching(self, t, y, g, side)
    }

    fn margin(
        &self,
        index: usize,
        n_law: usize,
        g: &[f64; MAX_EVENTS],
        y: &State,
        control: &StepControl,
    ) -> f64 {
        HybridCar::margin(self, index, n_law, g, y, control)
    }

    fn switch_at_event(
        &mut self,
        t: f64,
        y: &mut State,
        index: usize,
        n_law: usize,
    ) -> Result<Switched, SimError> {
        HybridCar::switch_at_event(self, t, y, index, n_law)
    }

    fn project(&self, y: &mut State) {
        HybridCar::project(self, y)
    }

    fn evaluate(&self, t: f64, y: &State, out: &mut State) -> Result<Evaluation, SimError> {
        HybridCar::evaluate(self, t, y, out)
    }

    fn outside_stroke(&self, y: &State) -> bool {
        self.car.outside_stroke(y)
    }

    fn air_mass_drift_rel(&self, y: &State) -> f64 {
        self.car_at(y).air_mass_drift_rel(y)
    }

    fn air_ledger(&self, y: &State) -> Option<AirLedger> {
        HybridCar::air_ledger(self, y)
    }

    fn levelling_reading(&self, y: &State) -> Option<LevellingReading> {
        HybridCar::levelling_reading(self, y)
    }

    fn set_breakpoint(&mut self, t: f64) {
        self.breakpoint_s = t;
    }

    fn unilateral(&self) -> bool {
        HybridCar::unilateral(self)
    }

    fn accept_step(&mut self, t: f64, y: &State) {
        let input = self.input(t, y);
        self.control.observe(&input);
    }

    fn recheck_contact(&mut self, t: f64, y: &State) -> Option<ContactEvent> {
        HybridCar::recheck_contact(self, t, y)
    }
}
