//! The car's switching functions, their typed events and the switch of the mode
//! at a located event.

use super::*;

/// Which of the car's switching functions changed sign: a typed event per
/// component instead of index arithmetic.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HybridEvent {
    /// The law's function `k` (with memory, its memory's).
    Law(usize),
    /// A unilateral tire's contact force.
    Contact,
    /// The valve's next change of motion.
    Valve,
    /// The levelling loop's function `k`.
    Levelling(usize),
    /// A function of the dead band's regime (the mode's second one if `second`).
    Flow {
        /// Whether it is the second of the regime's two.
        second: bool,
    },
}

impl<C: ControlLaw, T: Terrain, F: FlowModel> HybridCar<C, T, F> {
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
        match &self.elements.memory {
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
            let m_a = self.corner_at(y).air.total_air_kg - m;
            let tol_kg = control.atol + control.rtol * m;
            MARGIN_FRACTION * tol_kg * self.car.spring.exponent * (1.0 / m + 1.0 / m_a)
        }
    }

    /// When the valve's motion next changes on its own, if there is a valve.
    #[inline]
    pub(super) fn valve_change_s(&self) -> Option<f64> {
        self.elements.valve.as_ref().and_then(|v| v.next_change_s())
    }

    /// Chooses the mode at the start of a run (and starts the law's memory and the
    /// valve, at rest at the law's command).
    pub fn choose_initial_mode(&mut self, t: f64, y: &State) {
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

    /// Switches the mode at an event, on the far side `(t, y)` of the crossing of
    /// function `index` (the first `n_fixed` are the fixed block, [`Self::event_of`]),
    /// and says what the switch was. Puts a state entering or leaving sliding exactly on the edge.
    pub fn switch_at_event(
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

    /// Which event function `index` of [`Self::switching`] is at `(t, y)` (the first
    /// `n_fixed` are the law's, the contact's, the valve's and the levelling loop's,
    /// in that order; the flow's follow).
    pub fn event_of(&self, t: f64, y: &State, index: usize, n_fixed: usize) -> HybridEvent {
        let n_levelling = self.levelling_function_count(t, y);
        let n_valve = usize::from(self.valve_change_s().is_some());
        let n_contact = usize::from(self.unilateral());
        let n_law = n_fixed - n_levelling - n_valve - n_contact;
        if index < n_law {
            HybridEvent::Law(index)
        } else if index < n_law + n_contact {
            HybridEvent::Contact
        } else if index < n_law + n_contact + n_valve {
            HybridEvent::Valve
        } else if index < n_fixed {
            HybridEvent::Levelling(index - (n_fixed - n_levelling))
        } else {
            HybridEvent::Flow {
                second: index > n_fixed,
            }
        }
    }

    /// A function of the mode crossed: the law's function `law`, or (`None`) the
    /// flow's (the second of the mode's two if `second`).
    fn mode_event(
        &mut self,
        t: f64,
        y: &mut State,
        law: Option<usize>,
        second: bool,
    ) -> Result<Switched, SimError> {
        let prev = self.mode;
        let input = self.input(t, y);
        let d = match (&mut self.elements.memory, law) {
            (Some(m), Some(k)) => {
                m.observe_event(&self.control, &input, k);
                m.diameter_m()
            }
            (Some(m), None) => m.diameter_m(),
            // A law function crossed: decide on the sides the event locator counts
            // (`g > 0`; a root landing on `g = 0` exactly is on the far side of a
            // downward crossing), where the law gives its rule on them. The law's own
            // test on the state can disagree exactly there: `x_s v_s > 0` is false at
            // `x_s = 0`, and the orifice would stay open until the next event.
            (None, Some(_)) => {
                let mut g = [0.0; crate::control::MAX_SWITCHING_FUNCTIONS];
                let n = self.control.switching_functions(&input, &mut g);
                self.control
                    .orifice_diameter_on_sides_m(&g.map(|g| g > 0.0)[..n])
                    .unwrap_or_else(|| self.control.orifice_diameter_m(&input))
            }
            (None, None) => self.control.orifice_diameter_m(&input),
        };
        let flow = if let (true, Some(v)) = (law.is_some(), &mut self.elements.valve) {
            // The law commands the valve; the flow follows the valve's opening.
            v.command(t, d)?;
            if !v.passes_flow(t) {
                FlowMode::Closed
            } else if prev.flow == FlowMode::Closed {
                self.open_regime(y)
            } else {
                prev.flow
            }
        } else if law.is_some() {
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
        let switched = if law.is_none() {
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
        let diameter_m = if flow == FlowMode::Closed && self.elements.valve.is_none() {
            0.0
        } else {
            d
        };
        self.mode = Mode { diameter_m, flow };
        Ok(switched)
    }

    /// How many switching functions the levelling loop has in its present state.
    pub(super) fn levelling_function_count(&self, t: f64, y: &State) -> usize {
        let Some(l) = &self.elements.levelling else {
            return 0;
        };
        let mut g = [0.0; MAX_LEVELLING_FUNCTIONS];
        let mut side = [None; MAX_LEVELLING_FUNCTIONS];
        l.functions(&self.elements.levelling_state, t, y, &mut g, &mut side)
    }

    /// The levelling loop's event: function `k` of its own crossed at `t`. The
    /// orifice's mode stays (the valve's flow only adds to the spring's air).
    pub(super) fn levelling_event(&mut self, t: f64, k: usize) -> Switched {
        let Some(l) = &self.elements.levelling else {
            return Switched::default();
        };
        let what = l.switch(&mut self.elements.levelling_state, t, k);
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
    pub(super) fn valve_event(&mut self, t: f64, y: &mut State) -> Switched {
        let prev = self.mode.flow;
        let passes = match &mut self.elements.valve {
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
}
