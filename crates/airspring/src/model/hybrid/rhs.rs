//! The right-hand side of the switched car in its current mode, and what the
//! adaptive driver sees of it ([`OdeSystem`], [`HybridSystem`]).

use super::*;

impl<C: ControlLaw, T: Terrain, F: FlowModel> HybridCar<C, T, F> {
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

    /// Chooses the mode at the start of a run (and starts the law's memory and the
    /// valve, at rest at the law's command).
    fn choose_initial_mode(&mut self, t: f64, y: &State) {
        self.touching = true;
        self.recheck_contact(t, y);
        let input = self.input(t, y);
        let d = self.elements.start(&self.control, &input, t, y);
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

    /// The switching functions of the current mode at `(t, y)`, and the side
    /// (`g > 0`) each is on while the mode holds (`None`: the side at the step start).
    /// Returns `(n_fixed, n)`: the first `n_fixed` are the law's, then with a
    /// unilateral tire its contact force, then with a valve on its way `t − t_next` of
    /// the valve (none needs a margin); the flow's follow up to `n`.
    fn switching(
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
        if let Some(l) = &self.elements.levelling {
            n += l.functions(
                &self.elements.levelling_state,
                t,
                y,
                &mut g[n..],
                &mut side[n..],
            );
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
    fn margin(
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
            let m_a = self.corner_at(y).air.total_air_kg - m;
            let tol_kg = control.atol + control.rtol * m;
            MARGIN_FRACTION * tol_kg * self.car.spring.exponent * (1.0 / m + 1.0 / m_a)
        }
    }

    /// Switches the mode at an event, on the far side `(t, y)` of the crossing of
    /// function `index` (the first `n_fixed` are the fixed block, [`Self::event_of`]),
    /// and says what the switch was. Puts a state entering or leaving sliding exactly on the edge.
    fn switch_at_event(
        &mut self,
        t: f64,
        y: &mut State,
        index: usize,
        n_fixed: usize,
    ) -> Result<Switched, SimError> {
        match self.event_of(t, y, index, n_fixed) {
            HybridEvent::Levelling(k) => Ok(self.levelling_event(t, k)),
            HybridEvent::Valve => Ok(self.valve_event(t, y)),
            HybridEvent::Contact => {
                // The contact force changed sign: the orifice and the flow stay as they are.
                self.touching = !self.touching;
                Ok(Switched {
                    contact: Some(if self.touching {
                        ContactEvent::TouchDown
                    } else {
                        ContactEvent::LiftOff
                    }),
                    ..Switched::default()
                })
            }
            HybridEvent::Law(k) => self.mode_event(t, y, Some(k), false),
            HybridEvent::Flow { second } => self.mode_event(t, y, None, second),
        }
    }

    /// After an accepted step in sliding, the state's air back on the edge (it
    /// already is, to the step's error: the derivative is the edge's own).
    fn project(&self, y: &mut State) {
        if let Some(sigma) = self.mode.flow.sigma() {
            y.set_spring_air_kg(self.edge_air(sigma, y).0);
        }
    }

    /// The right-hand side in the current mode, without counting it.
    fn evaluate(&self, t: f64, y: &State, out: &mut State) -> Result<Evaluation, SimError> {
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

    fn outside_stroke(&self, y: &State) -> bool {
        self.car.outside_stroke(y)
    }

    fn air_mass_drift_rel(&self, y: &State) -> f64 {
        self.corner_at(y)
            .air
            .air_mass_drift_rel(y, self.car.height_m(y))
    }

    /// The air added and vented and the balance at `y` (with levelling).
    fn air_ledger(&self, y: &State) -> Option<AirLedger> {
        self.elements
            .air_ledger(&self.corner.air, self.car.height_m(y), y)
    }

    /// The levelling valve's row at `y` (with levelling; the spring's air on an edge
    /// is the edge's).
    fn levelling_reading(&self, y: &State) -> Option<LevellingReading> {
        self.elements
            .levelling
            .as_ref()
            .filter(|l| l.slots.is_some())?;
        let m = match self.mode.flow.sigma() {
            Some(sigma) => self.edge_rates(sigma, y).0,
            None => y.spring_air_kg(),
        };
        let corner = self.corner_at(y);
        self.elements
            .levelling_reading(&corner.air.spring, self.car.height_m(y), m, y)
    }

    fn set_breakpoint(&mut self, t: f64) {
        self.breakpoint_s = t;
    }

    /// Whether the tire can leave the road.
    #[inline]
    fn unilateral(&self) -> bool {
        self.car.tire_contact == TireContact::Unilateral
    }

    fn accept_step(&mut self, t: f64, y: &State) {
        let input = self.input(t, y);
        self.control.observe(&input);
    }

    /// Decides the contact anew at `(t, y)` (the start of a run, the far side of a
    /// breakpoint); says how it changed.
    fn recheck_contact(&mut self, t: f64, y: &State) -> Option<ContactEvent> {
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
}
