//! The corner of the thesis's two-volume cars: the spring and accumulator of
//! [`TwoVolume`] behind the corner's ports, with the thesis program's pressure lag
//! as a choice of the force's pressure, and the quarter car assembled from it
//! (corner + body + wheel).

use super::{AirCorner, CornerAir, CornerInput, CornerOutput};
use crate::excitation::RoadInput;
use crate::physics::quarter_car::EvalError;
use crate::physics::{
    Contact, Evaluation, FlowModel, ForcePressure, QuarterCar, State, Stops, TwoVolume,
};

/// The corner on the thesis's two volumes (the stage-wise and the switched car).
pub type TwoVolumeCorner<F> = AirCorner<TwoVolume<F>>;

impl<F: FlowModel> CornerAir for TwoVolume<F> {
    #[inline(always)]
    fn evaluate_air(
        &self,
        y: &State,
        input: &CornerInput,
        out: &mut State,
    ) -> Result<CornerOutput, EvalError> {
        two_volume_output(self, &self.flow, y, input, ForcePressure::Current, out)
    }
}

/// The two volumes' rates through `flow` and the gas's force at `force`'s pressure.
#[inline(always)]
fn two_volume_output<F, G: FlowModel>(
    air: &TwoVolume<F>,
    flow: &G,
    y: &State,
    input: &CornerInput,
    force: ForcePressure,
    out: &mut State,
) -> Result<CornerOutput, EvalError> {
    let rates = air.rates_through(flow, y, input.height_m, input.diameter_m, out)?;
    let p = match force {
        ForcePressure::Current => rates.spring_pressure_pa,
        ForcePressure::Given(p) => p,
    };
    Ok(CornerOutput {
        force_n: (p - air.spring.ambient_pressure_pa) * rates.area_m2,
        air: rates,
    })
}

impl<F> TwoVolumeCorner<F> {
    /// The corner of `car`'s two volumes with `flow` between them (no stops: a car
    /// with stops runs on the air network; `()`: a car whose modes pass the flow law).
    pub fn of_car(car: &QuarterCar, flow: F) -> Self {
        Self {
            air: TwoVolume::of_car(car, flow),
            stops: Stops {
                bump: None,
                rebound: None,
            },
        }
    }

    /// [`Self::evaluate`] through `flow` (a mode's: none while closed or in the band)
    /// with the force from `force`'s pressure (the thesis program's lag passes the
    /// pressure its previous evaluation left).
    #[inline(always)]
    pub fn evaluate_through<G: FlowModel>(
        &self,
        flow: &G,
        y: &State,
        input: &CornerInput,
        force: ForcePressure,
        out: &mut State,
    ) -> Result<CornerOutput, EvalError> {
        let gas = two_volume_output(&self.air, flow, y, input, force, out)?;
        Ok(self.with_stops(input, gas))
    }

    /// This corner with `extra_air_kg` more air in total (levelling's added less
    /// vented), without its flow law.
    pub fn with_extra_air(&self, extra_air_kg: f64) -> TwoVolumeCorner<()> {
        AirCorner {
            air: self.air.with_extra_air(extra_air_kg),
            stops: self.stops,
        }
    }
}

/// The ports the quarter car gives its corner at `y`: the spring's height and rate,
/// the opening, no stops.
#[inline(always)]
pub(crate) fn quarter_car_input(car: &QuarterCar, y: &State, diameter_m: f64) -> CornerInput {
    CornerInput {
        height_m: car.height_m(y),
        height_rate_m_s: y.sprung_velocity_m_s() - y.tire_velocity_m_s(),
        diameter_m,
        stops: Default::default(),
    }
}

/// The quarter car = corner + body + wheel: the masses' rates under the corner's
/// force (into `out`'s first four slots) and what the evaluation found.
#[inline(always)]
pub(crate) fn quarter_car_rates(
    car: &QuarterCar,
    y: &State,
    road: RoadInput,
    input: &CornerInput,
    corner: &CornerOutput,
    contact: Contact,
    out: &mut State,
) -> Result<Evaluation, EvalError> {
    let tire_force_n = car.body_and_wheel(&y.0, road, corner.force_n, contact, &mut out.0);
    for (quantity, value) in [
        ("sprung-mass acceleration (m/s²)", out.sprung_velocity_m_s()),
        ("tire-mass acceleration (m/s²)", out.tire_velocity_m_s()),
    ] {
        if !value.is_finite() {
            return Err(EvalError::NonFinite { quantity, value });
        }
    }
    let air = &corner.air;
    Ok(Evaluation {
        spring_pressure_pa: air.spring_pressure_pa,
        accumulator_pressure_pa: air.accumulator_pressure_pa,
        mass_flow_kg_s: air.mass_flow_kg_s,
        height_m: input.height_m,
        orifice_diameter_m: input.diameter_m,
        orifice_command_diameter_m: input.diameter_m,
        z_m: road.z_m,
        tire_force_n,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::{Parameters, TireContact};
    use crate::physics::flow::ThesisFlow;

    fn rates(
        p: &Parameters,
        y: &State,
        road: RoadInput,
        contact: Contact,
        out: &mut State,
    ) -> Evaluation {
        let car = QuarterCar::new(p);
        let corner = TwoVolumeCorner::of_car(&car, ThesisFlow::new(p));
        let input = quarter_car_input(&car, y, 0.0);
        let c = corner.evaluate(y, &input, out).unwrap();
        quarter_car_rates(&car, y, road, &input, &c, contact, out).unwrap()
    }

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
        let ev = rates(&p, &y, road, Contact::Road, &mut f);
        let v = &p.vehicle;
        let expected = -(v.sprung_mass_kg + v.tire_mass_kg) * v.gravity_m_s2 / v.tire_mass_kg;
        assert!((f.tire_velocity_m_s() - expected).abs() < 1e-9 * expected.abs());
        assert_eq!(ev.tire_force_n, 0.0);
        // In contact at rest the road carries the whole static load.
        let y0 = car.initial_state(&p);
        let ev = rates(&p, &y0, RoadInput::default(), Contact::Road, &mut f);
        assert!((ev.tire_force_n - car.static_tire_load_n()).abs() < 1e-9);
    }

    #[test]
    fn static_state_has_no_acceleration() {
        let p = Parameters::thesis();
        let car = QuarterCar::new(&p);
        let y = car.initial_state(&p);
        let mut f = State::default();
        rates(&p, &y, RoadInput::default(), Contact::Road, &mut f);
        for (i, v) in f.0.iter().enumerate() {
            assert!(v.abs() < 1e-12, "component {i}: {v}");
        }
    }

    #[test]
    fn the_lagged_force_uses_the_given_pressure() {
        let p = Parameters::thesis();
        let car = QuarterCar::new(&p);
        let corner = TwoVolumeCorner::of_car(&car, ThesisFlow::new(&p));
        let mut y = car.initial_state(&p);
        y.set_sprung_displacement_m(-0.01);
        let input = quarter_car_input(&car, &y, 0.0);
        let mut out = State::default();
        let given = corner.air.spring.ambient_pressure_pa + 1.0e5;
        let c = corner
            .evaluate_through(
                &corner.air.flow,
                &y,
                &input,
                ForcePressure::Given(given),
                &mut out,
            )
            .unwrap();
        assert_eq!(c.force_n, 1.0e5 * corner.air.spring.piston_area_m2);
        let now = corner.evaluate(&y, &input, &mut out).unwrap();
        assert_eq!(c.air, now.air, "the lag moves the force only");
    }
}
