//! The quarter vehicle: sprung mass on the air spring, tire mass on the tire
//! spring and damper (MODEL.md "Quarter vehicle", thesis Eqs. 18–19).
//!
//! With `P = p_s − p0`, `k_t = m_t ω_t²`, `c_t = 2 ζ_t ω_t m_t` and terrain `z`:
//!
//! ```text
//! a_s = ( P A_p − c_s (v_s − v_t) ) / m_s − g                                    (18)
//! a_t = ( c_s (v_s − v_t) − P A_p + m_s g ) / m_t − 2 ζ_t ω_t (v_t − ż) − ω_t² (x_t − z)   (19)
//! dm/dt = ṁ (orifice flow into the spring)                                       (20–25)
//! ```
//!
//! The tire mass's own weight is carried by the reference, so the equilibrium is
//! `x_s = x_t = z = 0`.
//!
//! **Tire contact** (MODEL.md "Tire contact"). The road pushes on the tire with
//! `F_t = (m_s + m_t) g + k_t (z − x_t) + c_t (ż − v_t)` (the static load plus
//! Eq. 19's spring and damper). Bilateral (the thesis) lets `F_t` go negative, the
//! road pulling the tire down; unilateral contact holds `F_t ≥ 0`: while airborne
//! the tire mass moves under the spring and its own weight alone,
//! `m_t a_t = c_s (v_s − v_t) − P A_p − m_t g`. In contact both are Eq. 19 exactly.

use crate::error::SimError;
use crate::excitation::RoadInput;
use crate::params::{Parameters, TireContact};
use crate::physics::air_spring::AirSpring;
use crate::physics::flow::FlowError;
use crate::physics::levelling::Levelling;
use crate::physics::state::{State, StateVector, VS, VT, XS, XT};

/// Which spring pressure the force uses.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ForcePressure {
    /// The pressure of the state being evaluated (physical).
    Current,
    /// A given absolute pressure: the thesis program's one-evaluation lag passes
    /// the pressure left by the previous evaluation (MODEL.md "A lag in the listing").
    Given(f64),
}

/// What one evaluation of the right-hand side found besides the derivative.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Evaluation {
    /// Absolute spring pressure of the evaluated state (Pa).
    pub spring_pressure_pa: f64,
    /// Absolute accumulator pressure (Pa).
    pub accumulator_pressure_pa: f64,
    /// Orifice mass flow into the spring (kg/s).
    pub mass_flow_kg_s: f64,
    /// Spring height (m).
    pub height_m: f64,
    /// Orifice diameter the flow passed through (m): the law's choice, or with a
    /// valve its opening (the diameter of its area).
    pub orifice_diameter_m: f64,
    /// The diameter the control law commanded (m): `orifice_diameter_m` unless a
    /// valve lies between them.
    pub orifice_command_diameter_m: f64,
    /// Terrain height at the evaluation (m).
    pub z_m: f64,
    /// Contact force of the road on the tire, static load included (N); negative
    /// when a bilateral tire is pulled, 0 while a unilateral one is airborne.
    pub tire_force_n: f64,
}

/// Whether the tire touches the road in an evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Contact {
    /// Decided by the car's [`TireContact`] at this evaluation: always for a
    /// bilateral tire, while the contact force is positive for a unilateral one.
    Road,
    /// In contact whatever the force (a mode of the hybrid model).
    Touching,
    /// Off the road (a mode of the hybrid model).
    Airborne,
}

/// Why an evaluation failed (the caller adds the time).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum EvalError {
    /// An air mass fell to zero or below.
    NonPositiveAir {
        /// `spring air mass (kg)` or `accumulator air mass (kg)`.
        quantity: &'static str,
        /// The mass.
        value: f64,
    },
    /// A quantity went NaN or infinite.
    NonFinite {
        /// Which.
        quantity: &'static str,
        /// Its value.
        value: f64,
    },
    /// The flow law left its domain.
    Flow(FlowError),
}

impl EvalError {
    /// The run error this evaluation error becomes at time `time_s`.
    pub fn at(self, time_s: f64) -> SimError {
        match self {
            EvalError::NonPositiveAir { quantity, value } => SimError::NonPositive {
                time_s,
                quantity,
                value,
            },
            EvalError::NonFinite { quantity, value } => SimError::NonFinite {
                time_s,
                quantity,
                value,
            },
            EvalError::Flow(FlowError::RatioOutOfDomain(ratio)) => {
                SimError::FlowOutOfDomain { time_s, ratio }
            }
        }
    }
}

/// The quarter-car model's constants, derived once from a parameter set.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuarterCar {
    /// Air spring and accumulator.
    pub spring: AirSpring,
    /// Sprung mass m_s (kg): the body's inertia and weight in Eq. 18 (after a load
    /// step, the loaded mass).
    pub sprung_mass_kg: f64,
    /// The sprung mass whose weight the tire's reference carries at `x_t = z`: the
    /// initial load (MODEL.md "Levelling"). Equal to `sprung_mass_kg` but after a
    /// load step, whose extra weight then compresses the tire too.
    pub static_sprung_mass_kg: f64,
    /// Tire mass m_t (kg).
    pub tire_mass_kg: f64,
    /// Spring loss c_s (N·s/m).
    pub spring_damping_n_s_m: f64,
    /// Tire natural frequency ω_t (rad/s).
    pub tire_frequency_rad_s: f64,
    /// Tire damping ratio ζ_t.
    pub tire_damping_ratio: f64,
    /// g (m/s²).
    pub gravity_m_s2: f64,
    /// Total air mass in spring and accumulator, fixed at the static state (kg).
    pub total_air_kg: f64,
    /// Static absolute pressure (Pa).
    pub static_pressure_pa: f64,
    /// Whether the tire can leave the road.
    pub tire_contact: TireContact,
}

impl QuarterCar {
    /// The model of a parameter set, with its air charged to static equilibrium.
    pub fn new(p: &Parameters) -> Self {
        let spring = AirSpring::new(p);
        let v = &p.vehicle;
        let st = spring.static_state(v.sprung_mass_kg * v.gravity_m_s2);
        Self {
            spring,
            sprung_mass_kg: v.sprung_mass_kg,
            static_sprung_mass_kg: v.sprung_mass_kg,
            tire_mass_kg: v.tire_mass_kg,
            spring_damping_n_s_m: v.spring_damping_n_s_m,
            tire_frequency_rad_s: v.tire_frequency_rad_s,
            tire_damping_ratio: v.tire_damping_ratio,
            gravity_m_s2: v.gravity_m_s2,
            total_air_kg: st.total_air_kg,
            static_pressure_pa: st.pressure_pa,
            tire_contact: v.tire_contact,
        }
    }

    /// The static state with the given initial displacements and velocities;
    /// the spring holds its static air mass.
    pub fn initial_state(&self, p: &Parameters) -> State {
        let r = &p.run;
        let st = self
            .spring
            .static_state(self.static_sprung_mass_kg * self.gravity_m_s2);
        State::new(
            r.initial_sprung_displacement_m,
            r.initial_sprung_velocity_m_s,
            r.initial_tire_displacement_m,
            r.initial_tire_velocity_m_s,
            st.spring_air_kg,
        )
    }

    /// The static load on the tire `(m_s + m_t) g` (N).
    #[inline]
    pub fn static_tire_load_n(&self) -> f64 {
        (self.static_sprung_mass_kg + self.tire_mass_kg) * self.gravity_m_s2
    }

    /// The road's push on a tire in contact, `F_t = (m_s + m_t) g + k_t (z − x_t) +
    /// c_t (ż − v_t)` (N): the unilateral tire's switching function.
    #[inline]
    pub fn contact_force_n(&self, y: &State, road: RoadInput) -> f64 {
        let (m_t, w_t) = (self.tire_mass_kg, self.tire_frequency_rad_s);
        self.static_tire_load_n()
            + m_t
                * (w_t * w_t * (road.z_m - y.0[XT])
                    + 2.0 * self.tire_damping_ratio * w_t * (road.zdot_m_s - y.0[VT]))
    }

    /// Spring height `h = h_d + x_s − x_t` of a state (m).
    #[inline]
    pub fn height_m(&self, y: &State) -> f64 {
        self.spring.height_m(y.0[XS], y.0[XT])
    }

    /// Whether a state's spring lies outside the volume law's stroke.
    #[inline]
    pub fn outside_stroke(&self, y: &State) -> bool {
        self.spring.outside_stroke(self.height_m(y))
    }

    /// Eqs. 18–19 given the corner's force on the masses (N, up on the body): writes
    /// slots x_s, v_s, x_t, v_t of `out`; returns the road's push on the tire (0 while
    /// airborne). The body and the wheel of every quarter car, whatever its corner's air.
    #[inline(always)]
    pub fn body_and_wheel(
        &self,
        y: &StateVector,
        road: RoadInput,
        spring_force: f64,
        contact: Contact,
        out: &mut StateVector,
    ) -> f64 {
        let damper_force = self.spring_damping_n_s_m * (y[VS] - y[VT]);
        let (m_s, m_t, w_t) = (
            self.sprung_mass_kg,
            self.tire_mass_kg,
            self.tire_frequency_rad_s,
        );
        out[XS] = y[VS];
        out[VS] = (spring_force - damper_force) / m_s - self.gravity_m_s2;
        out[XT] = y[VT];
        let contact_force = self.contact_force_n(State::view(y), road);
        let touching = match contact {
            Contact::Road => self.tire_contact == TireContact::Bilateral || contact_force > 0.0,
            Contact::Touching => true,
            Contact::Airborne => false,
        };
        out[VT] = if touching {
            // Eq. 19 as the thesis writes it (bit for bit; m_s of the reference load).
            (damper_force - spring_force + self.static_sprung_mass_kg * self.gravity_m_s2) / m_t
                - 2.0 * self.tire_damping_ratio * w_t * (y[VT] - road.zdot_m_s)
                - w_t * w_t * (y[XT] - road.z_m)
        } else {
            (damper_force - spring_force) / m_t - self.gravity_m_s2
        };
        if touching {
            contact_force
        } else {
            0.0
        }
    }

    /// [`Self::body_and_wheel`] with the tire on the road whatever the force.
    #[inline]
    pub fn mechanics(
        &self,
        y: &StateVector,
        road: RoadInput,
        spring_force: f64,
        out: &mut StateVector,
    ) {
        self.body_and_wheel(y, road, spring_force, Contact::Touching, out);
    }

    /// The car of the moment at `y` under the levelling loop `l` (its load step
    /// `loaded` or not): [`Self::adjusted`] by the loop's mass and air.
    #[inline]
    pub fn levelled(&self, l: &Levelling, loaded: bool, y: &State) -> QuarterCar {
        self.adjusted(l.adjustments(loaded, y))
    }

    /// This car with `extra_mass_kg` on the body (a load step: inertia and weight, not
    /// the tire's reference) and `extra_air_kg` more air in total (levelling's added
    /// less vented): the car of the moment (MODEL.md "Levelling").
    #[inline]
    pub fn adjusted(&self, (extra_mass_kg, extra_air_kg): (f64, f64)) -> QuarterCar {
        let mut car = *self;
        car.sprung_mass_kg += extra_mass_kg;
        car.total_air_kg += extra_air_kg;
        car
    }
}
