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
    /// The control law's part of [`HybridSystem::switching`]: its switching functions (or,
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

    /// When the valve's motion next changes on its own, if there is a valve.
    #[inline]
    pub(super) fn valve_change_s(&self) -> Option<f64> {
        self.elements.valve.as_ref().and_then(|v| v.next_change_s())
    }

    /// Which event function `index` of [`HybridSystem::switching`] is at `(t, y)` (the first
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
    pub(super) fn mode_event(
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
