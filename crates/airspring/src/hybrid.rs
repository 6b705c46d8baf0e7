//! The quarter car as a hybrid system, run by the adaptive integrator with
//! located events (issue 5).
//!
//! The discrete **mode** — the orifice diameter the control law chose and the flow
//! regime of the dead band — is fixed for a whole step: every stage of the
//! Runge–Kutta step sees the same mode, so the right-hand side is smooth inside it.
//! The mode changes only at located **events**, the sign changes of
//!
//! - the control law's switching functions ([`ControlLaw::switching_functions`]:
//!   law 1 `x_s`, law 2 `x_s` and `v_s`);
//! - with the orifice open, the dead band's edges `u ∓ band`, `u = 1 − p_s/p_a`
//!   (MODEL.md "Orifice flow");
//! - while sliding, the sliding conditions below.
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
//! with `q = (p_s/p_a)^(1/γ) = ρ_s/ρ_a` the spring's air is algebraic in the volumes,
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
//! use airspring::{control::LawKind, integrators::IntegratorKind, Parameters};
//! use airspring::simulation::{simulate, NoRecording};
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

use crate::analysis::measurement::Measurement;
use crate::analysis::steady_state::{CycleDetector, SteadyState};
use crate::control::{ControlInput, ControlLaw, MAX_SWITCHING_FUNCTIONS};
use crate::error::SimError;
use crate::excitation::Terrain;
use crate::integrators::events::locate_sign_change;
use crate::integrators::{Dopri5, OdeSystem, StepControl};
use crate::params::Parameters;
use crate::physics::orifice::{AnyFlow, FlowError, FlowModel, OrificeState};
use crate::physics::quarter_car::{
    AccumulatorMemo, EvalError, Evaluation, ForcePressure, QuarterCar, State, AIR, VS, VT, XS, XT,
};
use crate::simulation::{Recorder, RunReport, Sample};

/// Events are located to this width in time (s).
pub const EVENT_TOLERANCE_S: f64 = 1e-12;

/// The share of the integration tolerance by which a dead-band function must cross
/// zero to count (see [`HybridQuarterCar::margin`]).
const MARGIN_FRACTION: f64 = 1.0;

/// The most switching functions the system has at once (law + flow).
pub const MAX_EVENTS: usize = MAX_SWITCHING_FUNCTIONS + 2;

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
    /// Orifice diameter the law chose at the step start (m).
    pub diameter_m: f64,
    /// Flow regime.
    pub flow: FlowMode,
}

/// Events of a run, by kind.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub struct EventCounts {
    /// Sign changes of the control law's switching functions.
    pub control: u64,
    /// Crossings of a dead-band edge (into or out of the band, not sliding).
    pub dead_band: u64,
    /// Entries into sliding on an edge.
    pub sliding_entries: u64,
    /// Exits from sliding.
    pub sliding_exits: u64,
}

impl EventCounts {
    /// All located events. (An event that is both a band crossing and a sliding
    /// entry counts once, as the entry.)
    pub fn total(&self) -> u64 {
        self.control + self.dead_band + self.sliding_entries + self.sliding_exits
    }
}

/// No flow (closed orifice, or inside the band).
struct NoFlow;

impl FlowModel for NoFlow {
    fn mass_flow_kg_s(&self, _s: &OrificeState) -> Result<f64, FlowError> {
        Ok(0.0)
    }
}

/// The flow law with the cheap powers of [`crate::physics::ThesisFlow::mass_flow_one_powf_kg_s`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FastFlow(pub AnyFlow);

impl FlowModel for FastFlow {
    #[inline]
    fn mass_flow_kg_s(&self, s: &OrificeState) -> Result<f64, FlowError> {
        match &self.0 {
            AnyFlow::Thesis(f) => f.mass_flow_one_powf_kg_s(s),
            f => f.mass_flow_kg_s(s),
        }
    }
}

/// The quarter car with its mode: model, control law, terrain, flow law.
#[derive(Debug, Clone)]
pub struct HybridQuarterCar<C, T> {
    /// The model's constants.
    pub car: QuarterCar,
    /// The control law.
    pub control: C,
    /// The road.
    pub terrain: T,
    /// The flow law without its dead band (the band is handled by the modes).
    pub flow: FastFlow,
    /// The dead band on `|u|`.
    pub dead_band: f64,
    /// The current mode.
    pub mode: Mode,
    /// `q = (1 ∓ band)^(1/γ)` on the upper and lower edges.
    q_edge: [f64; 2],
    /// Right-hand-side evaluations so far.
    pub evaluations: u64,
    memo: AccumulatorMemo,
}

impl<C: ControlLaw, T: Terrain> HybridQuarterCar<C, T> {
    /// The system; its mode is chosen at the first [`Self::choose_initial_mode`].
    pub fn new(car: QuarterCar, control: C, terrain: T, flow: AnyFlow) -> Self {
        let band = flow.dead_band();
        let g = car.spring.gamma;
        Self {
            car,
            control,
            terrain,
            flow: FastFlow(flow.without_dead_band()),
            dead_band: band,
            mode: Mode {
                diameter_m: 0.0,
                flow: FlowMode::Closed,
            },
            q_edge: [(1.0 - band).powf(1.0 / g), (1.0 + band).powf(1.0 / g)],
            evaluations: 0,
            memo: AccumulatorMemo::new(),
        }
    }

    /// `u = 1 − p_s/p_a` of a state.
    #[inline]
    pub fn pressure_offset(&self, y: &State) -> f64 {
        let (ps, pa, ..) = self.car.pressures(y);
        1.0 - ps / pa
    }

    /// The spring's air on the edge σ at this state's volume, and `dm/dt` there.
    #[inline]
    fn edge_air(&self, sigma: f64, y: &State) -> (f64, f64) {
        let s = &self.car.spring;
        let q = if sigma > 0.0 {
            self.q_edge[0]
        } else {
            self.q_edge[1]
        };
        let h = s.height_m(y[XS], y[XT]);
        let v = s.volume_m3(h);
        let va = s.accumulator_volume_m3;
        let den = va + q * v;
        let m = q * self.car.total_air_kg * v / den;
        let dv_dt = if s.outside_stroke(h) {
            0.0
        } else {
            s.slope_m2 * (y[VS] - y[VT])
        };
        (m, q * self.car.total_air_kg * va / (den * den) * dv_dt)
    }

    /// The flow the open orifice passes at the edge σ (kg/s, signed).
    fn edge_flow(&self, sigma: f64, y: &State) -> Result<f64, EvalError> {
        let (m, _) = self.edge_air(sigma, y);
        let mut ye = *y;
        ye[AIR] = m;
        let (ps, pa, rho_s, rho_a, _) = self.car.pressures(&ye);
        self.flow
            .mass_flow_kg_s(&OrificeState {
                spring_pressure_pa: ps,
                accumulator_pressure_pa: pa,
                spring_density_kg_m3: rho_s,
                accumulator_density_kg_m3: rho_a,
                diameter_m: self.mode.diameter_m,
            })
            .map_err(EvalError::Flow)
    }

    /// The right-hand side in the current mode, without counting it.
    pub fn evaluate(&self, t: f64, y: &State, out: &mut State) -> Result<Evaluation, SimError> {
        let road = self.terrain.road(t);
        let d = self.mode.diameter_m;
        let f = ForcePressure::Current;
        let r = match self.mode.flow {
            FlowMode::Closed | FlowMode::Band => self
                .car
                .derivatives_memo(&NoFlow, y, road, d, f, out, &self.memo),
            FlowMode::Inflow | FlowMode::Outflow | FlowMode::Free => self
                .car
                .derivatives_memo(&self.flow, y, road, d, f, out, &self.memo),
            FlowMode::SlideUpper | FlowMode::SlideLower => {
                let sigma = self.mode.flow.sigma().unwrap_or(1.0);
                let (m, mdot) = self.edge_air(sigma, y);
                let mut ye = *y;
                ye[AIR] = m;
                self.car
                    .derivatives(&NoFlow, &ye, road, d, f, out)
                    .map(|mut ev| {
                        out[AIR] = mdot;
                        ev.mass_flow_kg_s = mdot;
                        ev
                    })
            }
        };
        r.map_err(|e| e.at(t))
    }

    /// The switching functions of the current mode at `(t, y)`, and the side
    /// (`g > 0`) each is on while the mode holds (`None`: the side at the step start).
    pub fn switching(
        &self,
        t: f64,
        y: &State,
        g: &mut [f64; MAX_EVENTS],
        side: &mut [Option<bool>; MAX_EVENTS],
    ) -> Result<(usize, usize), SimError> {
        let mut gl = [0.0; MAX_SWITCHING_FUNCTIONS];
        let n_law = self
            .control
            .switching_functions(&ControlInput::of_state(t, y), &mut gl);
        g[..n_law].copy_from_slice(&gl[..n_law]);
        side[..n_law].fill(None);
        let band = self.dead_band;
        let mut n = n_law;
        let mut push = |v: f64, s: bool, n: &mut usize| {
            g[*n] = v;
            side[*n] = Some(s);
            *n += 1;
        };
        match self.mode.flow {
            FlowMode::Closed | FlowMode::Free => {}
            FlowMode::Band => {
                let u = self.pressure_offset(y);
                push(u - band, false, &mut n);
                push(u + band, true, &mut n);
            }
            FlowMode::Inflow => push(self.pressure_offset(y) - band, true, &mut n),
            FlowMode::Outflow => push(self.pressure_offset(y) + band, false, &mut n),
            FlowMode::SlideUpper | FlowMode::SlideLower => {
                let sigma = self.mode.flow.sigma().unwrap_or(1.0);
                let (_, mdot) = self.edge_air(sigma, y);
                let edge = self.edge_flow(sigma, y).map_err(|e| e.at(t))?;
                push(sigma * mdot, true, &mut n);
                push(edge.abs() - sigma * mdot, true, &mut n);
            }
        }
        Ok((n_law, n))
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
            let m = y[AIR];
            let m_a = self.car.total_air_kg - m;
            let tol_kg = control.atol + control.rtol * m;
            MARGIN_FRACTION * tol_kg * self.car.spring.gamma * (1.0 / m + 1.0 / m_a)
        }
    }

    /// Whether the motion at `y` slides on the edge σ: both sides' flows point at it.
    fn slides(&self, sigma: f64, t: f64, y: &State) -> Result<bool, SimError> {
        let (_, mdot) = self.edge_air(sigma, y);
        let edge = self.edge_flow(sigma, y).map_err(|e| e.at(t))?;
        Ok(sigma * mdot > 0.0 && sigma * mdot < edge.abs())
    }

    /// The regime an open orifice starts in at `y`, from `u` alone.
    fn open_regime(&self, y: &State) -> FlowMode {
        let u = self.pressure_offset(y);
        if self.dead_band <= 0.0 {
            FlowMode::Free
        } else if u.abs() < self.dead_band {
            FlowMode::Band
        } else if u > 0.0 {
            FlowMode::Inflow
        } else {
            FlowMode::Outflow
        }
    }

    /// Chooses the mode at the start of a run.
    pub fn choose_initial_mode(&mut self, t: f64, y: &State) {
        let d = self
            .control
            .orifice_diameter_m(&ControlInput::of_state(t, y));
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
    /// function `index` (`n_law` of them belong to the law); counts it. Puts a state
    /// entering or leaving sliding exactly on the edge.
    pub fn switch_at_event(
        &mut self,
        t: f64,
        y: &mut State,
        index: usize,
        n_law: usize,
        counts: &mut EventCounts,
    ) -> Result<(), SimError> {
        let prev = self.mode;
        let d = self
            .control
            .orifice_diameter_m(&ControlInput::of_state(t, y));
        let flow = if index < n_law {
            counts.control += 1;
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
        if index >= n_law {
            match (was_sliding, sliding) {
                (false, true) => counts.sliding_entries += 1,
                (true, false) => counts.sliding_exits += 1,
                _ => counts.dead_band += 1,
            }
        } else if was_sliding && !sliding {
            counts.sliding_exits += 1;
        }
        // On the edge the air is algebraic: entering, put the state on it; leaving,
        // start from exactly where the sliding motion ended.
        if let Some(sigma) = flow.sigma().or(prev.flow.sigma()) {
            if sliding || was_sliding {
                y[AIR] = self.edge_air(sigma, y).0;
            }
        }
        self.mode = Mode {
            diameter_m: if flow == FlowMode::Closed { 0.0 } else { d },
            flow,
        };
        Ok(())
    }

    /// After an accepted step in sliding, the state's air back on the edge (it
    /// already is, to the step's error: the derivative is the edge's own).
    pub fn project(&self, y: &mut State) {
        if let Some(sigma) = self.mode.flow.sigma() {
            y[AIR] = self.edge_air(sigma, y).0;
        }
    }
}

impl<C: ControlLaw, T: Terrain> OdeSystem<5> for HybridQuarterCar<C, T> {
    #[inline]
    fn rhs(&mut self, t: f64, y: &State, dydt: &mut State) -> Result<(), SimError> {
        self.evaluations += 1;
        self.evaluate(t, y, dydt).map(|_| ())
    }
}

/// The settings of an adaptive run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AdaptiveSettings {
    /// Tolerances and step bounds.
    pub control: StepControl,
    /// Relative tolerance of the steady-state test; 0 runs to the time cap.
    pub steady_state_tolerance: f64,
}

impl AdaptiveSettings {
    /// The settings a parameter set names.
    pub fn of(p: &Parameters) -> Self {
        Self {
            control: StepControl {
                rtol: p.solver.rtol,
                atol: p.solver.atol,
                ..StepControl::default()
            },
            steady_state_tolerance: p.solver.steady_state_tolerance,
        }
    }
}

/// Why [`AdaptiveRun::step`] returned.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AdaptiveOutcome {
    /// One step was taken; the run goes on.
    Stepped,
    /// The step was cut back to an event and the mode switched there.
    Event,
    /// The response is periodic: the run is over.
    SteadyState,
    /// The time cap was reached: the run is over.
    ReachedEnd,
}

/// Upward zero crossings of one mass, for its response frequency.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct Crossings {
    last_s: Option<f64>,
    hz: Option<f64>,
}

impl Crossings {
    fn at(&mut self, t: f64, min_interval_s: f64) {
        if let Some(t0) = self.last_s {
            if t - t0 > min_interval_s {
                self.hz = Some(1.0 / (t - t0));
            }
        }
        self.last_s = Some(t);
    }
}

/// An adaptive run in progress.
#[derive(Debug, Clone)]
pub struct AdaptiveRun<C, T> {
    /// The system being integrated.
    pub system: HybridQuarterCar<C, T>,
    /// The integrator.
    pub integrator: Dopri5<5>,
    /// Events so far.
    pub events: EventCounts,
    t: f64,
    y: State,
    end_s: f64,
    sides: [Option<bool>; MAX_EVENTS],
    detector: Option<CycleDetector>,
    steady_tolerance: f64,
    crossings: [Crossings; 2],
    min_crossing_interval_s: f64,
    output_interval_s: f64,
    next_output: u64,
    start_s: f64,
    stroke_exceeded_at_s: Option<f64>,
    air_drift: f64,
    /// Consecutive events without a step longer than the event tolerance.
    stalled: u32,
    /// The switching functions at the current point, from the last step's end.
    g_cache: Option<(usize, usize, [f64; MAX_EVENTS])>,
}

impl<C: ControlLaw, T: Terrain> AdaptiveRun<C, T> {
    /// Starts a run of `params` (its initial state, cap and output interval).
    pub fn start(
        params: &Parameters,
        mut system: HybridQuarterCar<C, T>,
        settings: AdaptiveSettings,
    ) -> Result<Self, SimError> {
        let r = &params.run;
        let y = system.car.initial_state(params);
        system.choose_initial_mode(r.start_time_s, &y);
        let detector = system
            .terrain
            .driving_frequency_rad_s()
            .filter(|w| *w > 0.0)
            .map(|w| {
                CycleDetector::new(
                    std::f64::consts::TAU / w,
                    r.start_time_s,
                    settings.steady_state_tolerance,
                )
            });
        let mut run = Self {
            system,
            integrator: Dopri5::new(settings.control),
            events: EventCounts::default(),
            t: r.start_time_s,
            y,
            end_s: r.start_time_s + r.duration_s,
            sides: [None; MAX_EVENTS],
            detector,
            steady_tolerance: settings.steady_state_tolerance,
            crossings: [Crossings::default(); 2],
            min_crossing_interval_s: r.min_crossing_interval_s,
            output_interval_s: r.output_interval_s,
            next_output: 1,
            start_s: r.start_time_s,
            stroke_exceeded_at_s: None,
            air_drift: 0.0,
            stalled: 0,
            g_cache: None,
        };
        if let Some(d) = &mut run.detector {
            d.observe(y[XS], y[XT]);
        }
        run.refresh_sides()?;
        Ok(run)
    }

    /// Time (s).
    pub fn time_s(&self) -> f64 {
        self.t
    }

    /// State.
    pub fn state(&self) -> &State {
        &self.y
    }

    fn refresh_sides(&mut self) -> Result<(), SimError> {
        let mut g = [0.0; MAX_EVENTS];
        let mut side = [None; MAX_EVENTS];
        let (_, n) = self.system.switching(self.t, &self.y, &mut g, &mut side)?;
        for i in 0..n {
            self.sides[i] = Some(side[i].unwrap_or(g[i] > 0.0));
        }
        Ok(())
    }

    /// Switching function `i` on the dense output at `t`.
    fn g_at(&self, t: f64, i: usize) -> f64 {
        let mut y = [0.0; 5];
        self.integrator.interpolate(t, &mut y);
        let mut g = [0.0; MAX_EVENTS];
        let mut side = [None; MAX_EVENTS];
        // A failed evaluation inside a bracket keeps the bracket's far side.
        match self.system.switching(t, &y, &mut g, &mut side) {
            Ok(_) => g[i],
            Err(_) => f64::NAN,
        }
    }

    /// Takes one step (cut back to the first event in it), measures it, and says
    /// why it returned.
    pub fn step(&mut self, recorder: &mut dyn Recorder) -> Result<AdaptiveOutcome, SimError> {
        let t0 = self.t;
        let y0 = self.y;
        let mut y1 = [0.0; 5];
        let h = self
            .integrator
            .step_from(&mut self.system, t0, &y0, self.end_s - t0, &mut y1)?;
        let t1 = if self.end_s - (t0 + h) < 1e-12 {
            self.end_s
        } else {
            t0 + h
        };
        // Sign changes at the step's end or its middle; the earliest root wins.
        let mut scratch = [None; MAX_EVENTS];
        let (n_law, n, g_start) = match self.g_cache {
            Some(c) => c,
            None => {
                let mut g = [0.0; MAX_EVENTS];
                let (nl, n) = self.system.switching(t0, &y0, &mut g, &mut scratch)?;
                (nl, n, g)
            }
        };
        let mut g_end = [0.0; MAX_EVENTS];
        let mut best: Option<(f64, usize)> = None;
        let tm = 0.5 * (t0 + t1);
        let mut ym = [0.0; 5];
        self.integrator.interpolate(tm, &mut ym);
        for (tc, yc) in [(tm, ym), (t1, y1)] {
            let mut gc = [0.0; MAX_EVENTS];
            self.system.switching(tc, &yc, &mut gc, &mut scratch)?;
            g_end = gc;
            for i in 0..n {
                let side = self.sides[i].unwrap_or(g_start[i] > 0.0);
                if (gc[i] > 0.0) == side
                    || gc[i].abs()
                        <= self
                            .system
                            .margin(i, n_law, &gc, &yc, &self.integrator.control)
                {
                    continue;
                }
                // Keep the bracket's start on the expected side (round-off at a restart).
                let g_lo = if (g_start[i] > 0.0) == side {
                    g_start[i]
                } else if side {
                    f64::MIN_POSITIVE
                } else {
                    0.0
                };
                let b =
                    locate_sign_change(|t| self.g_at(t, i), t0, g_lo, tc, gc[i], EVENT_TOLERANCE_S);
                match best {
                    Some((tb, _)) if tb <= b.after_s => {}
                    _ => best = Some((b.after_s, i)),
                }
            }
            if best.is_some() {
                break;
            }
        }
        let (t_end, event) = match best {
            Some((te, i)) => {
                let mut ye = [0.0; 5];
                self.integrator.interpolate(te, &mut ye);
                y1 = ye;
                (te, Some(i))
            }
            None => (t1, None),
        };
        self.measure(t0, t_end, &y1, recorder)?;
        self.t = t_end;
        self.y = y1;
        if self.stroke_exceeded_at_s.is_none() {
            let s = &self.system.car.spring;
            if s.outside_stroke(s.height_m(y1[XS], y1[XT])) {
                self.stroke_exceeded_at_s = Some(t_end);
            }
        }
        for (i, v) in self.y.iter().enumerate() {
            if !v.is_finite() {
                return Err(SimError::NonFinite {
                    time_s: self.t,
                    quantity: STATE_NAMES[i],
                    value: *v,
                });
            }
        }
        let outcome = if let Some(i) = event {
            self.system
                .switch_at_event(self.t, &mut self.y, i, n_law, &mut self.events)?;
            self.integrator.restart();
            self.g_cache = None;
            self.refresh_sides()?;
            self.stalled = if t_end - t0 <= 10.0 * EVENT_TOLERANCE_S {
                self.stalled + 1
            } else {
                0
            };
            if self.stalled > 100 {
                // Events with no time between them: a Zeno point the modes do not resolve.
                return Err(SimError::StepSizeTooSmall {
                    time_s: self.t,
                    step_s: t_end - t0,
                });
            }
            AdaptiveOutcome::Event
        } else {
            // The switching functions do not depend on the projected air (sliding's use
            // the volumes), so the end values open the next step.
            self.system.project(&mut self.y);
            self.g_cache = Some((n_law, n, g_end));
            self.stalled = 0;
            AdaptiveOutcome::Stepped
        };
        if self.steady_tolerance > 0.0 && self.detector.as_ref().is_some_and(|d| d.converged()) {
            return Ok(AdaptiveOutcome::SteadyState);
        }
        if self.t >= self.end_s {
            return Ok(AdaptiveOutcome::ReachedEnd);
        }
        Ok(outcome)
    }

    /// Feeds `[t0, t1]` of the last step's dense output to the measurement and the
    /// recorder: extremes at the roots of the velocities, upward zero crossings,
    /// period ends, output times.
    fn measure(
        &mut self,
        t0: f64,
        t1: f64,
        y1: &State,
        recorder: &mut dyn Recorder,
    ) -> Result<(), SimError> {
        const SUB: usize = 4;
        let dt = (t1 - t0) / SUB as f64;
        for k in 0..SUB {
            let mut a = t0 + k as f64 * dt;
            let b = if k + 1 == SUB { t1 } else { a + dt };
            // A period end inside [a, b] closes the detector's window there.
            while let Some(tp) = self
                .detector
                .as_ref()
                .map(|d| d.period_end_s())
                .filter(|tp| *tp > a && *tp <= b)
            {
                self.segment(a, tp);
                let (xs, xt) = (
                    self.integrator.interpolate_component(tp, XS),
                    self.integrator.interpolate_component(tp, XT),
                );
                if let Some(d) = &mut self.detector {
                    d.close_period(xs, xt);
                }
                a = tp;
            }
            self.segment(a, b);
        }
        if let Some(d) = &mut self.detector {
            d.observe(y1[XS], y1[XT]);
        }
        // Output rows at start + k · interval.
        loop {
            let to = self.start_s + self.next_output as f64 * self.output_interval_s;
            if to > t1 + 1e-12 {
                break;
            }
            let mut y = [0.0; 5];
            self.integrator.interpolate(to.min(t1), &mut y);
            if let Some(sigma) = self.system.mode.flow.sigma() {
                y[AIR] = self.system.edge_air(sigma, &y).0;
            }
            let mut d = [0.0; 5];
            let evaluation = self.system.evaluate(to, &y, &mut d)?;
            let total = self.system.car.total_air_kg;
            let drift = (self.system.car.air_mass_from_pressures(&y) - total) / total;
            if drift.abs() > self.air_drift.abs() {
                self.air_drift = drift;
            }
            recorder.record(&Sample {
                t_s: to,
                state: y,
                derivative: d,
                evaluation,
                transmissibility_so_far: self.transmissibility(),
            });
            self.next_output += 1;
        }
        Ok(())
    }

    /// Extremes (at the roots of the velocities) and upward zero crossings in `[a, b]`.
    fn segment(&mut self, a: f64, b: f64) {
        let dense = &self.integrator;
        let at = |t: f64, i: usize| dense.interpolate_component(t, i);
        for (mass, (x, v)) in [(XS, VS), (XT, VT)].into_iter().enumerate() {
            let (va, vb) = (at(a, v), at(b, v));
            if (va > 0.0) != (vb > 0.0) {
                let br = locate_sign_change(|t| at(t, v), a, va, b, vb, 1e-10);
                if let Some(d) = &mut self.detector {
                    d.observe(at(br.after_s, XS), at(br.after_s, XT));
                }
            }
            let (xa, xb) = (at(a, x), at(b, x));
            if xa < 0.0 && xb >= 0.0 {
                let br = locate_sign_change(|t| at(t, x), a, xa, b, xb, 1e-10);
                self.crossings[mass].at(br.after_s, self.min_crossing_interval_s);
            }
        }
        if let Some(d) = &mut self.detector {
            d.observe(at(b, XS), at(b, XT));
        }
    }

    fn transmissibility(&self) -> f64 {
        match &self.detector {
            Some(d) => {
                let (rs, rt) = d.ranges_m();
                if rt > 0.0 {
                    rs / rt
                } else {
                    0.0
                }
            }
            None => 0.0,
        }
    }

    /// The measurement so far: the range ratio over the steady cycle the detector
    /// found (see [`crate::analysis::steady_state`]), from extremes located on the
    /// dense output — not the thesis's step-sampled max/min after 7 s and its
    /// zero-crossing snapshots; `tran1`, `tran2` and the max/min ratio all equal it.
    /// Response frequencies come from located upward zero crossings.
    pub fn measurement(&self) -> Measurement {
        let t = self.transmissibility();
        let (rs, rt) = self.detector.as_ref().map_or((0.0, 0.0), |d| d.ranges_m());
        Measurement {
            transmissibility: t,
            transmissibility_maxmin: t,
            tran1: t,
            tran2: t,
            sprung_response_hz: self.crossings[0].hz,
            tire_response_hz: self.crossings[1].hz,
            sprung_amplitude_m: rs / 2.0,
            tire_amplitude_m: rt / 2.0,
        }
    }

    /// The steady-state detector's report, for a periodic input.
    pub fn steady_state(&self) -> Option<SteadyState> {
        self.detector.as_ref().map(|d| d.result())
    }

    /// Runs to steady state or the time cap.
    pub fn run(mut self, recorder: &mut dyn Recorder) -> Result<RunReport, SimError> {
        while let AdaptiveOutcome::Stepped | AdaptiveOutcome::Event = self.step(recorder)? {}
        let total = self.system.car.total_air_kg;
        let drift = (self.system.car.air_mass_from_pressures(&self.y) - total) / total;
        if drift.abs() > self.air_drift.abs() {
            self.air_drift = drift;
        }
        Ok(RunReport {
            measurement: self.measurement(),
            air_mass_drift_rel: self.air_drift,
            stroke_exceeded_at_s: self.stroke_exceeded_at_s,
            steps: self.integrator.stats.accepted_steps,
            rhs_evaluations: self.system.evaluations,
            end_time_s: self.t,
            final_state: self.y,
            events: Some(self.events),
            steady_state: self.steady_state(),
        })
    }
}

const STATE_NAMES: [&str; 5] = [
    "sprung displacement (m)",
    "sprung velocity (m/s)",
    "tire displacement (m)",
    "tire velocity (m/s)",
    "spring air mass (kg)",
];
