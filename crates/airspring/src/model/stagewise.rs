//! The quarter car as the thesis program evaluates it: the control law and the
//! dead band decided anew at every evaluation of the derivative, on that
//! evaluation's (stage) state, and — in thesis mode — the force from the
//! pressure the previous evaluation left (MODEL.md "A lag in the listing").
//!
//! The fixed-step integrators run this system straight through the law's and
//! the band's switches, as the listing's predictor–corrector does.
//!
//! A law run with memory (hysteresis, dwell: [`LawMemory`]) is the exception: its
//! memory is a discrete state that only accepted states may change, so it is
//! updated once per step, from the step's end state ([`StagewiseCar::accept_step`]),
//! and every stage of the next step sees the diameter it holds — a controller
//! sampled at the step rate. (Updated per evaluation, the predictor's and the
//! Runge–Kutta stages' trial states would move it, in the order they happen to be
//! evaluated.)
//!
//! A valve between the law and the orifice ([`ValveState`], MODEL.md "The valve")
//! is driven the same way: its command is the law's decision at each accepted step's
//! end, and every stage sees the valve's opening at its own time. A law on the
//! accelerometer ([`AccelFilter`]) has the filter's states in the state after the
//! core five; its rates are written from each evaluation's body acceleration.
//!
//! The levelling loop ([`Levelling`], MODEL.md "Levelling") is a valve sampled the
//! same way: its position and delay timer change at accepted step ends, and every
//! stage sees the position they hold; the load step is decided per evaluation by its
//! time (`t ≥ t_step`), the fixed step running through it as through the law's switches.

use crate::control::{AccelFilter, AnyLaw, ControlInput, ControlLaw, LawMemory, SwitchingOptions};
use crate::error::{SimError, TerrainError};
use crate::excitation::{AnyTerrain, RoadInput, Terrain};
use crate::integrators::OdeSystem;
use crate::model::corner::{
    quarter_car_input, quarter_car_rates, CarParts, CornerElements, TwoVolumeCorner,
};
use crate::params::Parameters;
use crate::physics::{
    AirLedger, AnyFlow, Banded, Contact, DeadBand, Evaluation, FlowModel, ForcePressure, Levelling,
    LevellingReading, LevellingState, QuarterCar, State, StateLayout, StateVector, Valve,
    ValveState, STATE_CAPACITY,
};

/// Corner (the two volumes, the flow law behind its dead band) + body + wheel, with
/// control law and terrain, evaluated stage by stage.
#[derive(Debug, Clone)]
pub struct StagewiseCar<C, T, F> {
    /// The masses' constants (and the air the corner was built from).
    pub car: QuarterCar,
    /// Spring and accumulator, the flow law behind the dead band between them.
    pub corner: TwoVolumeCorner<Banded<F>>,
    /// The orifice control law.
    pub control: C,
    /// The road.
    pub terrain: T,
    /// The state's slots.
    pub layout: StateLayout,
    /// In thesis mode, the spring pressure left by the previous evaluation, which
    /// the next evaluation's force uses; `None` uses the current pressure.
    lagged_pressure_pa: Option<f64>,
    /// What the last evaluation found.
    pub last: Evaluation,
    /// Right-hand-side evaluations so far.
    pub evaluations: u64,
    /// The terrain at the last evaluated time: the predictor–corrector evaluates
    /// twice at each step's end, so the second `sin_cos` is saved.
    road_cache: (f64, RoadInput),
    /// The accelerometer's filter, for a law on its estimates.
    pub sensor: Option<AccelFilter>,
    /// The law's memory, the valve, the levelling loop (the load flag is decided
    /// per evaluation here); started at [`Self::start_law`].
    elements: CornerElements,
}

impl StagewiseCar<AnyLaw, AnyTerrain, AnyFlow> {
    /// The system a parameter set describes: its terrain, law, flow law, dead band
    /// and pressure lag.
    pub fn of(params: &Parameters) -> Result<Self, TerrainError> {
        let q = CarParts::of(params)?;
        let lag = params.solver.uses_pressure_lag();
        Ok(Self::new(q.car, q.law, q.terrain, q.flow, q.dead_band, lag).with_elements(params))
    }
}

impl<C: ControlLaw, T: Terrain, F: FlowModel> StagewiseCar<C, T, F> {
    /// A system; `pressure_lag` reproduces the thesis program's lagged force,
    /// starting, as it does, from the static pressure.
    pub fn new(
        car: QuarterCar,
        control: C,
        terrain: T,
        flow: F,
        dead_band: DeadBand,
        pressure_lag: bool,
    ) -> Self {
        let mut layout = StateLayout::core();
        let sensor = control
            .accelerometer_filter_rad_s()
            .map(|w| AccelFilter::after_core(w, &mut layout));
        Self {
            lagged_pressure_pa: pressure_lag.then_some(car.static_pressure_pa),
            corner: TwoVolumeCorner::of_car(&car, dead_band.in_front_of(flow)),
            car,
            control,
            terrain,
            layout,
            last: Evaluation::default(),
            evaluations: 0,
            road_cache: (f64::NAN, RoadInput::default()),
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

    /// The system with the levelling loop and load step `params` names (neither:
    /// the thesis's car bit for bit); the levelling slots follow the others.
    pub fn with_levelling(mut self, params: &Parameters) -> Self {
        self.elements.set_levelling(params, &mut self.layout);
        self
    }

    /// The state a run of `p` starts from: the car's static state, the height filter
    /// at rest on it.
    pub fn initial_state(&self, p: &Parameters) -> State {
        let mut y = self.car.initial_state(p);
        self.elements.init_filter(&mut y);
        y
    }

    /// The levelling loop's discrete state.
    pub fn levelling_state(&self) -> &LevellingState {
        self.elements.levelling_state()
    }

    /// The levelling valve's row at `y` (with levelling).
    pub fn levelling_reading(&self, y: &State) -> Option<LevellingReading> {
        self.elements.levelling_reading(
            &self.corner.air.spring,
            self.car.height_m(y),
            y.spring_air_kg(),
            y,
        )
    }

    /// The air added and vented and the balance at `y` (with levelling).
    pub fn air_ledger(&self, y: &State) -> Option<AirLedger> {
        self.elements
            .air_ledger(&self.corner.air, self.car.height_m(y), y)
    }

    /// The relative change of the total air `m₀ + added − vented`, from the gas law.
    pub fn air_mass_drift_rel(&self, y: &State) -> f64 {
        let h = self.car.height_m(y);
        match &self.elements.levelling {
            None => self.corner.air.air_mass_drift_rel(y, h),
            Some(l) => {
                let (_, extra_air_kg) = l.adjustments(self.elements.levelling_state.loaded, y);
                self.corner
                    .air
                    .with_extra_air(extra_air_kg)
                    .air_mass_drift_rel(y, h)
            }
        }
    }

    /// The system with a valve between the law and the orifice (`None`: the orifice
    /// follows the law, as in the thesis).
    pub fn with_valve(mut self, valve: Option<Valve>) -> Self {
        self.elements.valve_spec = valve;
        self
    }

    /// What the law sees of `(t, y)`: the state and, with an accelerometer, its estimates.
    #[inline]
    fn input(&self, t: f64, y: &State) -> ControlInput {
        ControlInput::sensed(t, y, self.sensor.as_ref())
    }

    /// The diameter the law (or its memory) commands at `(t, y)`.
    #[inline]
    fn command_m(&self, t: f64, y: &State) -> f64 {
        match &self.elements.memory {
            Some(m) => m.diameter_m(),
            None => self.control.orifice_diameter_m(&self.input(t, y)),
        }
    }

    /// The system with the law run under hysteresis bands and a dwell time (none:
    /// the law as it is, decided at every evaluation).
    pub fn with_switching(mut self, options: SwitchingOptions) -> Self {
        self.elements.switching_options = options;
        self
    }

    /// Starts the law's memory (no memory is needed without hysteresis or dwell) and
    /// the valve, at rest at the law's command, at the run's initial state.
    pub fn start_law(&mut self, t: f64, y: &State) {
        let input = self.input(t, y);
        self.elements.start(&self.control, &input, t, y);
    }

    /// After an accepted step ending at `(t, y)`: the law's memory reads the state,
    /// and the valve takes the law's command there.
    #[inline(always)]
    pub fn accept_step(&mut self, t: f64, y: &State) -> Result<(), SimError> {
        let e = &self.elements;
        if e.memory.is_none() && e.valve.is_none() && e.levelling.is_none() {
            return Ok(());
        }
        self.accept_with_memory(t, y)
    }

    /// [`Self::accept_step`] for a law with memory or a valve (out of the thesis's
    /// inner loop).
    #[inline(never)]
    fn accept_with_memory(&mut self, t: f64, y: &State) -> Result<(), SimError> {
        if let Some(m) = &mut self.elements.memory {
            m.observe(
                &self.control,
                &ControlInput::sensed(t, y, self.sensor.as_ref()),
            );
        }
        if self.elements.valve.is_some() {
            let d = self.command_m(t, y);
            if let Some(v) = &mut self.elements.valve {
                v.advance(t);
                v.command(t, d)?;
            }
        }
        let e = &mut self.elements;
        if let Some(l) = &e.levelling {
            l.sample(&mut e.levelling_state, t, y);
        }
        Ok(())
    }

    /// The valve, if there is one.
    pub fn valve(&self) -> Option<&ValveState> {
        self.elements.valve()
    }

    /// The law's memory, if it runs with one.
    pub fn law_memory(&self) -> Option<&LawMemory> {
        self.elements.law_memory()
    }

    /// One evaluation that changes nothing (not the lag, not the counters): for
    /// recording the state between steps.
    pub fn evaluate(&self, t: f64, y: &State, dydt: &mut State) -> Result<Evaluation, SimError> {
        self.evaluate_on(t, self.terrain.road(t), y, dydt)
    }

    #[inline]
    fn evaluate_on(
        &self,
        t: f64,
        road: RoadInput,
        y: &State,
        dydt: &mut State,
    ) -> Result<Evaluation, SimError> {
        let d = match (&self.elements.valve, &self.elements.memory) {
            (Some(v), _) => v.diameter_m(t),
            (None, Some(m)) => m.diameter_m(),
            (None, None) => self.control.orifice_diameter_m(&self.input(t, y)),
        };
        let force = match self.lagged_pressure_pa {
            Some(p) => ForcePressure::Given(p),
            None => ForcePressure::Current,
        };
        if let Some(l) = &self.elements.levelling {
            return self.evaluate_levelled(l, t, road, y, d, force, dydt);
        }
        let flow = &self.corner.air.flow;
        let r = Self::rates(&self.car, &self.corner, flow, road, y, d, force, dydt)
            .map_err(|e| e.at(t));
        if self.elements.valve.is_none() && self.sensor.is_none() {
            // The thesis's path: the evaluation as the two volumes give it.
            return r;
        }
        r.map(|ev| self.with_extras(ev, y, dydt))
    }

    /// [`Self::evaluate_on`] with the levelling loop or load step: the car of the
    /// moment (the body's mass by `t`, the total air), then the valve's flows.
    #[inline(never)]
    #[allow(clippy::too_many_arguments)] // those of `evaluate_on`, the opening and force
    fn evaluate_levelled(
        &self,
        l: &Levelling,
        t: f64,
        road: RoadInput,
        y: &State,
        d: f64,
        force: ForcePressure,
        dydt: &mut State,
    ) -> Result<Evaluation, SimError> {
        let adjustments = l.adjustments(l.loaded_at(t), y);
        let car = self.car.adjusted(adjustments);
        let corner = self.corner.with_extra_air(adjustments.1);
        let flow = &self.corner.air.flow;
        let ev = Self::rates(&car, &corner, flow, road, y, d, force, dydt).map_err(|e| e.at(t))?;
        let ev = self.with_extras(ev, y, dydt);
        let rho_s = y.spring_air_kg() / corner.air.spring.volume_m3(ev.height_m);
        l.add_flows(
            self.elements.levelling_state.valve,
            ev.spring_pressure_pa,
            rho_s,
            y,
            dydt,
        );
        Ok(ev)
    }

    /// Corner + body + wheel at `y`: the corner's air through its flow law opened to
    /// `d`, its force at `force`'s pressure, the masses under it.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)] // the car, its corner and those of an evaluation
    fn rates<A>(
        car: &QuarterCar,
        corner: &TwoVolumeCorner<A>,
        flow: &Banded<F>,
        road: RoadInput,
        y: &State,
        d: f64,
        force: ForcePressure,
        dydt: &mut State,
    ) -> Result<Evaluation, crate::physics::quarter_car::EvalError> {
        let input = quarter_car_input(car, y, d);
        let c = corner.evaluate_through(flow, y, &input, force, dydt)?;
        quarter_car_rates(car, y, road, &input, &c, Contact::Road, dydt)
    }

    /// An evaluation with the valve's command recorded and the filter's rates written.
    #[inline(never)]
    fn with_extras(&self, mut ev: Evaluation, y: &State, dydt: &mut State) -> Evaluation {
        if let Some(v) = &self.elements.valve {
            ev.orifice_command_diameter_m = v.command_diameter_m();
        }
        if let Some(f) = &self.sensor {
            let a = dydt.sprung_velocity_m_s();
            f.rates(y, a, dydt);
        }
        ev
    }
}

impl<C: ControlLaw, T: Terrain, F: FlowModel> OdeSystem<STATE_CAPACITY> for StagewiseCar<C, T, F> {
    #[inline]
    fn rhs(&mut self, t: f64, y: &StateVector, dydt: &mut StateVector) -> Result<(), SimError> {
        if self.road_cache.0 != t {
            self.road_cache = (t, self.terrain.road(t));
        }
        let ev = self.evaluate_on(t, self.road_cache.1, State::view(y), State::view_mut(dydt))?;
        self.evaluations += 1;
        if self.lagged_pressure_pa.is_some() {
            self.lagged_pressure_pa = Some(ev.spring_pressure_pa);
        }
        self.last = ev;
        Ok(())
    }

    #[inline]
    fn dimension(&self) -> usize {
        self.layout.dimension()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn system(p: &Parameters) -> StagewiseCar<AnyLaw, AnyTerrain, AnyFlow> {
        StagewiseCar::of(p).unwrap()
    }

    #[test]
    fn an_empty_spring_is_an_error_that_names_time_and_quantity() {
        let p = Parameters::thesis();
        let mut sys = system(&p);
        let mut y = sys.car.initial_state(&p);
        let mut f = [0.0; STATE_CAPACITY];
        y.set_spring_air_kg(0.0);
        match sys.rhs(1.25, &y.0, &mut f) {
            Err(SimError::NonPositive {
                time_s,
                quantity,
                value,
            }) => {
                assert_eq!((time_s, value), (1.25, 0.0));
                assert!(quantity.contains("spring air"), "{quantity}");
            }
            other => panic!("expected NonPositive, got {other:?}"),
        }
        y.set_spring_air_kg(sys.car.total_air_kg * 1.5);
        let e = sys.rhs(2.0, &y.0, &mut f).unwrap_err();
        assert!(
            e.to_string().contains("accumulator air") && e.to_string().contains("t = 2 s"),
            "{e}"
        );
        y.set_spring_air_kg(f64::NAN);
        assert!(
            matches!(sys.rhs(3.0, &y.0, &mut f), Err(SimError::NonFinite { time_s, .. }) if time_s == 3.0)
        );
    }

    #[test]
    fn the_law_memory_moves_only_at_accepted_steps() {
        // Law 1 with a 1 mm band, starting below equilibrium (open): an evaluation at a
        // trial state far above it leaves the orifice open; only an accepted step does
        // (MODEL.md "Hysteresis and dwell").
        let mut p = Parameters::thesis();
        p.control.law = crate::params::LawKind::Position;
        p.orifice.open_diameter_m = 0.0127;
        p.control.hysteresis_m = 0.001;
        let mut sys = system(&p).with_switching(SwitchingOptions::of(&p));
        let mut y = sys.car.initial_state(&p);
        y.set_sprung_displacement_m(-0.005);
        sys.start_law(0.0, &y);
        let mut f = [0.0; STATE_CAPACITY];
        y.set_sprung_displacement_m(0.005);
        sys.rhs(0.001, &y.0, &mut f).unwrap();
        assert_eq!(sys.last.orifice_diameter_m, 0.0127, "a trial stage");
        sys.accept_step(0.001, &y).unwrap();
        sys.rhs(0.002, &y.0, &mut f).unwrap();
        assert_eq!(sys.last.orifice_diameter_m, 0.0, "after the accepted step");
        // Inside the band on the way back: held closed.
        y.set_sprung_displacement_m(-0.0009);
        sys.accept_step(0.003, &y).unwrap();
        sys.rhs(0.003, &y.0, &mut f).unwrap();
        assert_eq!(sys.last.orifice_diameter_m, 0.0, "within the band");
    }

    #[test]
    fn the_thesis_lag_uses_the_previous_pressure() {
        // Two evaluations at a compressed state: the first still pushes with the static
        // pressure (MODEL.md "A lag in the listing"), the second with the compressed one.
        let p = Parameters::thesis();
        let mut sys = system(&p);
        let mut y = sys.car.initial_state(&p);
        y.set_sprung_displacement_m(-0.01);
        let (mut f1, mut f2) = ([0.0; STATE_CAPACITY], [0.0; STATE_CAPACITY]);
        sys.rhs(0.0, &y.0, &mut f1).unwrap();
        sys.rhs(0.0, &y.0, &mut f2).unwrap();
        let (a1, a2) = (
            State(f1).sprung_velocity_m_s(),
            State(f2).sprung_velocity_m_s(),
        );
        assert!(
            a1.abs() < 1e-9,
            "first evaluation: static force, a_s = {a1}"
        );
        assert!(
            a2 > 1.0,
            "second evaluation: compressed spring pushes up, a_s = {a2}"
        );
    }
}
