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

use std::cell::Cell;

use crate::error::SimError;
use crate::excitation::RoadInput;
use crate::params::{Parameters, TireContact};
use crate::physics::air_spring::AirSpring;
use crate::physics::flow::{FlowError, FlowModel, OrificeState};
use crate::physics::levelling::{AirLedger, Levelling};
use crate::physics::state::{State, StateVector, AIR, VS, VT, XS, XT};

/// A one-entry memo of the accumulator pressure `p_a(ρ_a)`: the accumulator's air
/// changes only while air flows, so on a closed orifice (or inside the dead band)
/// `ρ_a^γ` is computed once instead of at every evaluation. Same bits either way.
#[derive(Debug, Clone)]
pub struct AccumulatorMemo(Cell<(f64, f64)>);

impl AccumulatorMemo {
    /// An empty memo.
    pub fn new() -> Self {
        Self(Cell::new((f64::NAN, f64::NAN)))
    }

    #[inline]
    fn pressure_pa(&self, density_kg_m3: f64, f: impl FnOnce(f64) -> f64) -> f64 {
        let (rho, p) = self.0.get();
        if rho == density_kg_m3 {
            p
        } else {
            let p = f(density_kg_m3);
            self.0.set((density_kg_m3, p));
            p
        }
    }
}

impl Default for AccumulatorMemo {
    fn default() -> Self {
        Self::new()
    }
}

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

    /// Spring height and the densities `(ρ_s, ρ_a)` of a state.
    #[inline]
    fn height_and_densities(&self, y: &State) -> (f64, f64, f64) {
        let y = &y.0;
        let h = self.spring.height_m(y[XS], y[XT]);
        let rho_s = y[AIR] / self.spring.volume_m3(h);
        let rho_a = (self.total_air_kg - y[AIR]) / self.spring.accumulator_volume_m3;
        (h, rho_s, rho_a)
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

    /// The spring's air when spring and accumulator hold the density ratio
    /// `q = ρ_s/ρ_a` at this state's volumes, and its rate as the volume changes
    /// (MODEL.md "The dead band makes a sliding mode"; the Filippov equivalent flow):
    ///
    /// ```text
    /// m = q m_tot V / (V_a + q V),      ṁ = q m_tot V_a / (V_a + q V)² · dV/dt,   dV/dt = slope (v_s − v_t)
    /// ```
    ///
    /// (dV/dt = 0 outside the stroke, where the volume law clamps).
    #[inline]
    pub fn air_at_density_ratio(&self, q: f64, y: &State) -> (f64, f64) {
        let s = &self.spring;
        let h = self.height_m(y);
        let v = s.volume_m3(h);
        let va = s.accumulator_volume_m3;
        let den = va + q * v;
        let m = q * self.total_air_kg * v / den;
        let dv_dt = if s.outside_stroke(h) {
            0.0
        } else {
            s.slope_m2 * (y.0[VS] - y.0[VT])
        };
        (m, q * self.total_air_kg * va / (den * den) * dv_dt)
    }

    /// Absolute pressures `(p_s, p_a)` and densities `(ρ_s, ρ_a)` of a state.
    #[inline]
    pub fn pressures(&self, y: &State) -> (f64, f64, f64, f64, f64) {
        let (h, rho_s, rho_a) = self.height_and_densities(y);
        (
            self.spring.pressure_pa(rho_s),
            self.spring.pressure_pa(rho_a),
            rho_s,
            rho_a,
            h,
        )
    }

    /// The right-hand side, Eqs. 18–25: writes `dy/dt` into `out`. Pure; allocates nothing.
    ///
    /// `orifice_diameter_m` is the control law's choice for this state.
    #[inline]
    pub fn derivatives<F: FlowModel>(
        &self,
        flow: &F,
        y: &State,
        road: RoadInput,
        orifice_diameter_m: f64,
        force_pressure: ForcePressure,
        out: &mut State,
    ) -> Result<Evaluation, EvalError> {
        let memo = AccumulatorMemo::new();
        self.derivatives_memo(
            flow,
            y,
            road,
            orifice_diameter_m,
            force_pressure,
            out,
            &memo,
        )
    }

    /// [`Self::derivatives`] with the accumulator's pressure remembered between calls
    /// (bit-identical results).
    #[inline]
    #[allow(clippy::too_many_arguments)] // the arguments of `derivatives` and the memo
    pub fn derivatives_memo<F: FlowModel>(
        &self,
        flow: &F,
        y: &State,
        road: RoadInput,
        orifice_diameter_m: f64,
        force_pressure: ForcePressure,
        out: &mut State,
        memo: &AccumulatorMemo,
    ) -> Result<Evaluation, EvalError> {
        self.derivatives_in_contact(
            flow,
            y,
            road,
            orifice_diameter_m,
            force_pressure,
            Contact::Road,
            out,
            memo,
        )
    }

    /// [`Self::derivatives_memo`] with the tire's contact given (see [`Contact`]).
    #[inline]
    #[allow(clippy::too_many_arguments)] // those of `derivatives_memo` and the contact
    pub fn derivatives_in_contact<F: FlowModel>(
        &self,
        flow: &F,
        y: &State,
        road: RoadInput,
        orifice_diameter_m: f64,
        force_pressure: ForcePressure,
        contact: Contact,
        out: &mut State,
        memo: &AccumulatorMemo,
    ) -> Result<Evaluation, EvalError> {
        let (yv, out) = (&y.0, &mut out.0);
        if yv[AIR].is_nan() || yv[AIR] <= 0.0 {
            return Err(non_positive_or_nan("spring air mass (kg)", yv[AIR]));
        }
        let air_acc = self.total_air_kg - yv[AIR];
        if air_acc.is_nan() || air_acc <= 0.0 {
            return Err(non_positive_or_nan("accumulator air mass (kg)", air_acc));
        }
        let (h, rho_s, rho_a) = self.height_and_densities(y);
        let ps = self.spring.pressure_pa(rho_s);
        let pa = memo.pressure_pa(rho_a, |r| self.spring.pressure_pa(r));
        let p_force = match force_pressure {
            ForcePressure::Current => ps,
            ForcePressure::Given(p) => p,
        };
        let p0 = self.spring.ambient_pressure_pa;
        let spring_force = (p_force - p0) * self.spring.piston_area_m2;
        let y = yv;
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
        let mass_flow = flow
            .mass_flow_kg_s(&OrificeState {
                spring_pressure_pa: ps,
                accumulator_pressure_pa: pa,
                spring_density_kg_m3: rho_s,
                accumulator_density_kg_m3: rho_a,
                diameter_m: orifice_diameter_m,
            })
            .map_err(EvalError::Flow)?;
        out[AIR] = mass_flow;
        for (quantity, value) in [
            ("spring pressure (Pa)", ps),
            ("sprung-mass acceleration (m/s²)", out[VS]),
            ("tire-mass acceleration (m/s²)", out[VT]),
            ("orifice mass flow (kg/s)", mass_flow),
        ] {
            if !value.is_finite() {
                return Err(EvalError::NonFinite { quantity, value });
            }
        }
        Ok(Evaluation {
            spring_pressure_pa: ps,
            accumulator_pressure_pa: pa,
            mass_flow_kg_s: mass_flow,
            height_m: h,
            orifice_diameter_m,
            orifice_command_diameter_m: orifice_diameter_m,
            z_m: road.z_m,
            tire_force_n: if touching { contact_force } else { 0.0 },
        })
    }

    /// Eqs. 18–19 with the tire on the road (bilateral, the thesis's), given the
    /// spring's force on the masses (N, up on the sprung mass): writes slots x_s, v_s,
    /// x_t, v_t of `out`. The arithmetic of [`Self::derivatives_in_contact`] touching
    /// (a test holds them equal bit for bit), for the air network's car; written out
    /// there, not called, because through a helper the fixed-step integrators inlined
    /// the right-hand side differently (5% more instructions under RK4, callgrind).
    #[inline]
    pub fn mechanics(
        &self,
        y: &StateVector,
        road: RoadInput,
        spring_force: f64,
        out: &mut StateVector,
    ) {
        let damper_force = self.spring_damping_n_s_m * (y[VS] - y[VT]);
        let (m_s, m_t, w_t) = (
            self.sprung_mass_kg,
            self.tire_mass_kg,
            self.tire_frequency_rad_s,
        );
        out[XS] = y[VS];
        out[VS] = (spring_force - damper_force) / m_s - self.gravity_m_s2;
        out[XT] = y[VT];
        out[VT] = (damper_force - spring_force + self.static_sprung_mass_kg * self.gravity_m_s2)
            / m_t
            - 2.0 * self.tire_damping_ratio * w_t * (y[VT] - road.zdot_m_s)
            - w_t * w_t * (y[XT] - road.z_m);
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

    /// The air a levelling valve added and vented by `y` and the balance
    /// `|m − m₀ − added + vented| / m₀`, `m` recomputed from the two pressures through
    /// the gas law and `m₀` this car's static air (MODEL.md "Levelling").
    pub fn air_ledger(&self, levelling: &Levelling, loaded: bool, y: &State) -> AirLedger {
        let (added, vented) = levelling.ledger_kg(y);
        let car = self.levelled(levelling, loaded, y);
        let m0 = self.total_air_kg;
        AirLedger {
            air_added_kg: added,
            air_vented_kg: vented,
            air_balance_relative: (car.air_mass_from_pressures(y) - m0 - added + vented).abs() / m0,
        }
    }

    /// The relative change of the total air, recomputed from the pressures
    /// ([`Self::air_mass_from_pressures`]).
    pub fn air_mass_drift_rel(&self, y: &State) -> f64 {
        let total = self.total_air_kg;
        (self.air_mass_from_pressures(y) - total) / total
    }

    /// Total air mass computed back from the two pressures through the gas law,
    /// `ρ(p_s) V(h) + ρ(p_a) V_acc`: an independent check of conservation.
    pub fn air_mass_from_pressures(&self, y: &State) -> f64 {
        let (ps, pa, _, _, h) = self.pressures(y);
        self.spring.density_kg_m3(ps) * self.spring.volume_m3(h)
            + self.spring.density_kg_m3(pa) * self.spring.accumulator_volume_m3
    }
}

fn non_positive_or_nan(quantity: &'static str, value: f64) -> EvalError {
    if value.is_nan() {
        EvalError::NonFinite { quantity, value }
    } else {
        EvalError::NonPositiveAir { quantity, value }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::flow::ThesisFlow;

    #[test]
    fn an_airborne_tire_falls_under_its_weight_and_the_spring() {
        // Off the road the tire feels only the spring (here at its static force m_s g)
        // and its own weight: a_t = (−m_s g − m_t g)/m_t.
        let mut p = Parameters::thesis();
        p.vehicle.tire_contact = TireContact::Unilateral;
        let car = QuarterCar::new(&p);
        let mut y = car.initial_state(&p);
        y.set_tire_displacement_m(0.0);
        // A road 1 m below the tire: the tire spring would pull.
        let road = RoadInput {
            z_m: -1.0,
            zdot_m_s: 0.0,
        };
        let mut f = State::default();
        let memo = AccumulatorMemo::new();
        let ev = car
            .derivatives_in_contact(
                &ThesisFlow::new(&p),
                &y,
                road,
                0.0,
                ForcePressure::Current,
                Contact::Road,
                &mut f,
                &memo,
            )
            .unwrap();
        let v = &p.vehicle;
        let expected = -(v.sprung_mass_kg + v.tire_mass_kg) * v.gravity_m_s2 / v.tire_mass_kg;
        assert!((f.tire_velocity_m_s() - expected).abs() < 1e-9 * expected.abs());
        assert_eq!(ev.tire_force_n, 0.0);
        // In contact at rest the road carries the whole static load.
        let ev = car
            .derivatives(
                &ThesisFlow::new(&p),
                &car.initial_state(&p),
                RoadInput::default(),
                0.0,
                ForcePressure::Current,
                &mut f,
            )
            .unwrap();
        assert!((ev.tire_force_n - car.static_tire_load_n()).abs() < 1e-9);
    }

    #[test]
    fn mechanics_is_the_right_hand_sides_arithmetic_bit_for_bit() {
        let p = Parameters::thesis();
        let car = QuarterCar::new(&p);
        let mut y = car.initial_state(&p);
        y.0[..4].copy_from_slice(&[0.01, -0.2, 0.003, 0.4]);
        let road = RoadInput {
            z_m: 0.002,
            zdot_m_s: -0.05,
        };
        let mut full = State::default();
        let ev = car
            .derivatives(
                &ThesisFlow::new(&p),
                &y,
                road,
                0.0,
                ForcePressure::Current,
                &mut full,
            )
            .unwrap();
        let mut mech = State::default();
        let force =
            (ev.spring_pressure_pa - car.spring.ambient_pressure_pa) * car.spring.piston_area_m2;
        car.mechanics(&y.0, road, force, &mut mech.0);
        assert_eq!(full.0[..4], mech.0[..4]);
    }

    #[test]
    fn static_state_has_no_acceleration() {
        let p = Parameters::thesis();
        let car = QuarterCar::new(&p);
        let y = car.initial_state(&p);
        let mut f = State::default();
        car.derivatives(
            &ThesisFlow::new(&p),
            &y,
            RoadInput::default(),
            0.0,
            ForcePressure::Current,
            &mut f,
        )
        .unwrap();
        for (i, v) in f.0.iter().enumerate() {
            assert!(v.abs() < 1e-12, "component {i}: {v}");
        }
    }
}
