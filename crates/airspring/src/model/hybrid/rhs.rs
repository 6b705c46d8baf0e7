//! The right-hand side of the switched car in its current mode, and what the
//! adaptive driver sees of it ([`OdeSystem`], [`HybridSystem`]).

use super::*;

impl<C: ControlLaw, T: Terrain, F: FlowModel> HybridCar<C, T, F> {
    /// The right-hand side in the current mode, without counting it.
    pub fn evaluate(&self, t: f64, y: &State, out: &mut State) -> Result<Evaluation, SimError> {
        let road = self.road_at(t);
        let c = self.contact();
        let car = self.car_at(y);
        let car = car.as_ref();
        let corner = self.corner_at(y);
        let corner = corner.as_ref();
        let input = quarter_car_input(car, y, self.opening_m(t));
        // The spring's air the evaluation sees: the state's, or on an edge the edge's.
        let mut spring_air_kg = y.spring_air_kg();
        let r = match self.mode.flow {
            FlowMode::Closed | FlowMode::Band => {
                Self::rates_through(car, corner, &NoFlow, y, road, &input, c, out)
            }
            FlowMode::Inflow | FlowMode::Outflow | FlowMode::Free => {
                Self::rates_through(car, corner, &self.flow, y, road, &input, c, out)
            }
            FlowMode::SlideUpper | FlowMode::SlideLower => {
                let sigma = self.mode.flow.sigma().unwrap_or(1.0);
                let (m, _, orifice) = self.edge_rates(sigma, y);
                spring_air_kg = m;
                let mut ye = *y;
                ye.set_spring_air_kg(m);
                Self::rates_through(car, corner, &NoFlow, &ye, road, &input, c, out).map(
                    |mut ev| {
                        out.set_spring_air_kg(orifice);
                        ev.mass_flow_kg_s = orifice;
                        ev
                    },
                )
            }
        };
        let mut ev = r.map_err(|e| e.at(t))?;
        if let Some(l) = &self.elements.levelling {
            self.add_levelling(l, &corner.air.spring, spring_air_kg, y, &ev, out);
        }
        if self.elements.valve.is_some() {
            ev.orifice_command_diameter_m = self.mode.diameter_m;
        }
        if let Some(s) = &self.sensor {
            let a = out.sprung_velocity_m_s();
            s.rates(y, a, out);
        }
        Ok(ev)
    }

    /// Corner + body + wheel at `y`: the corner's air through the mode's `flow`, the
    /// masses under its force.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)] // the car, its corner, the flow and an evaluation's
    fn rates_through<G: FlowModel>(
        car: &QuarterCar,
        corner: &TwoVolumeCorner<()>,
        flow: &G,
        y: &State,
        road: RoadInput,
        input: &crate::model::corner::CornerInput,
        contact: Contact,
        out: &mut State,
    ) -> Result<Evaluation, EvalError> {
        let k = corner.evaluate_through(flow, y, input, ForcePressure::Current, out)?;
        quarter_car_rates(car, y, road, input, &k, contact, out)
    }

    /// The levelling valve's flows on top of the orifice's in an evaluation of the
    /// spring holding `spring_air_kg` (on an edge the edge's air, and the spring's
    /// rate is then the edge's own, `dm/dt`). Out of the thesis's path.
    #[inline(never)]
    pub(super) fn add_levelling(
        &self,
        l: &Levelling,
        spring: &crate::physics::AirSpring,
        spring_air_kg: f64,
        y: &State,
        ev: &Evaluation,
        out: &mut State,
    ) {
        let rho_s = spring_air_kg / spring.volume_m3(ev.height_m);
        l.add_flows(
            self.elements.levelling_state.valve,
            ev.spring_pressure_pa,
            rho_s,
            y,
            out,
        );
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
        if let Some(l) = &self.elements.levelling {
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
        self.corner_at(y)
            .air
            .air_mass_drift_rel(y, self.car.height_m(y))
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
