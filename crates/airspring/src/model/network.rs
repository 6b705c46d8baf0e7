//! The quarter car on the air network ([`crate::physics::AirNetwork`]: a pipe's
//! column, gas temperatures) as a switched system for the adaptive driver.
//!
//! Its modes are the control law's — the path open to the law's diameter or
//! closed — and the stops' contact, switched at located sign changes of the
//! law's switching functions and of `h − h_bump`, `h_rebound − h`.
//! Closing stops a pipe's column (its flow state is set to 0 at the event: the
//! closed valve holds the air still); opening starts it from rest. The thesis's
//! dead band belongs to its two-volume orifice model and is not part of the
//! network (validation asks for `orifice.dead_band = 0`).
//!
//! The car is one [`Corner`] with the body and the wheel: the corner takes the
//! spring's height and rate and gives the force; the masses move under it.

use crate::control::{ControlInput, ControlLaw, MAX_SWITCHING_FUNCTIONS};
use crate::error::SimError;
use crate::excitation::Terrain;
use crate::integrators::{OdeSystem, StepControl};
use crate::model::corner::{quarter_car_rates, Corner, CornerInput};
use crate::model::hybrid::{Switched, MAX_EVENTS};
use crate::model::HybridSystem;
use crate::params::Parameters;
use crate::physics::state::LayoutFull;
use crate::physics::{
    Contact, Evaluation, FlowModel, QuarterCar, State, StateLayout, StateVector, StopContact,
    STATE_CAPACITY,
};

/// Model + control law + terrain on the air network.
#[derive(Debug, Clone)]
pub struct NetworkCar<C, T, F> {
    /// The masses' constants (its two-volume air is not used).
    pub car: QuarterCar,
    /// Spring, accumulator, the path between them, and the stops.
    pub corner: Corner<F>,
    /// The control law.
    pub control: C,
    /// The road.
    pub terrain: T,
    /// The law's diameter in the current mode (0 = closed).
    pub diameter_m: f64,
    /// Which stops touch in the current mode.
    pub contact: StopContact,
    /// Right-hand-side evaluations so far.
    pub evaluations: u64,
}

impl<C: ControlLaw, T: Terrain, F: FlowModel> NetworkCar<C, T, F> {
    /// The car of `p` with this law, road and restriction (used if the path is algebraic).
    pub fn new(p: &Parameters, control: C, terrain: T, flow: F) -> Result<Self, LayoutFull> {
        let car = QuarterCar::new(p);
        let corner = Corner::new(p, flow, car.sprung_mass_kg * car.gravity_m_s2)?;
        Ok(Self {
            car,
            corner,
            control,
            terrain,
            diameter_m: 0.0,
            contact: StopContact::default(),
            evaluations: 0,
        })
    }

    fn law_diameter(&self, t: f64, y: &State) -> f64 {
        self.control
            .orifice_diameter_m(&ControlInput::of_state(t, y))
    }
}

impl<C: ControlLaw, T: Terrain, F: FlowModel> OdeSystem<STATE_CAPACITY> for NetworkCar<C, T, F> {
    #[inline]
    fn rhs(&mut self, t: f64, y: &StateVector, dydt: &mut StateVector) -> Result<(), SimError> {
        self.evaluations += 1;
        HybridSystem::evaluate(self, t, State::view(y), State::view_mut(dydt)).map(|_| ())
    }

    #[inline]
    fn dimension(&self) -> usize {
        self.corner.air.layout.dimension()
    }
}

impl<C: ControlLaw, T: Terrain, F: FlowModel> HybridSystem for NetworkCar<C, T, F> {
    type Road = T;

    fn terrain(&self) -> &T {
        &self.terrain
    }

    fn layout(&self) -> &StateLayout {
        &self.corner.air.layout
    }

    fn evaluations(&self) -> u64 {
        self.evaluations
    }

    fn initial_state(&self, p: &Parameters) -> State {
        let mut y = self.car.initial_state(p);
        self.corner.air.set_static_air(&mut y);
        y
    }

    fn choose_initial_mode(&mut self, t: f64, y: &State) {
        self.diameter_m = self.law_diameter(t, y).max(0.0);
        self.contact = self.corner.stops_at(self.car.height_m(y));
    }

    fn switching(
        &self,
        t: f64,
        y: &State,
        g: &mut [f64; MAX_EVENTS],
        side: &mut [Option<bool>; MAX_EVENTS],
    ) -> Result<(usize, usize), SimError> {
        let mut gl = [0.0; MAX_SWITCHING_FUNCTIONS];
        let n = self
            .control
            .switching_functions(&ControlInput::of_state(t, y), &mut gl);
        g[..n].copy_from_slice(&gl[..n]);
        let m = n + self.corner.switching(self.car.height_m(y), &mut g[n..]);
        side[..m].fill(None);
        Ok((n, m))
    }

    fn margin(&self, _: usize, _: usize, _: &[f64; MAX_EVENTS], _: &State, _: &StepControl) -> f64 {
        0.0
    }

    fn switch_at_event(
        &mut self,
        t: f64,
        y: &mut State,
        index: usize,
        n_law: usize,
    ) -> Result<Switched, SimError> {
        if index >= n_law {
            // The corner's own event: the function that crossed toggles its stop.
            let event = self.corner.event(index - n_law);
            self.corner.switch(&mut self.contact, event);
            return Ok(Switched {
                stop: true,
                ..Switched::default()
            });
        }
        let d = self.law_diameter(t, y).max(0.0);
        if d == 0.0 {
            self.corner.close(y);
        }
        self.diameter_m = d;
        Ok(Switched {
            control: true,
            ..Switched::default()
        })
    }

    fn project(&self, _y: &mut State) {}

    fn evaluate(&self, t: f64, y: &State, out: &mut State) -> Result<Evaluation, SimError> {
        let road = self.terrain.road(t);
        let h = self.car.height_m(y);
        let input = CornerInput {
            height_m: h,
            height_rate_m_s: y.sprung_velocity_m_s() - y.tire_velocity_m_s(),
            diameter_m: self.diameter_m,
            stops: self.contact,
        };
        let corner = self.corner.evaluate(y, &input, out).map_err(|e| e.at(t))?;
        // The network's car keeps the tire on the road (validation asks for bilateral).
        quarter_car_rates(&self.car, y, road, &input, &corner, Contact::Touching, out)
            .map_err(|e| e.at(t))
    }

    fn outside_stroke(&self, y: &State) -> bool {
        self.corner.outside_stroke(self.car.height_m(y))
    }

    fn accept_step(&mut self, t: f64, y: &State) {
        self.control.observe(&ControlInput::of_state(t, y));
    }

    fn air_mass_drift_rel(&self, y: &State) -> f64 {
        self.corner.air_mass_drift_rel(y, self.car.height_m(y))
    }
}
