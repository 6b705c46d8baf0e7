//! One corner of the vehicle: the air-spring [`Corner`] with its law, its wheel and
//! where both sit in the vehicle's state.
//!
//! The corner's air lives in the vehicle's vector at an offset. The corner
//! component reads a quarter-car-shaped [`State`] (its air in the core's slot and
//! the slots after it), so each evaluation gathers the corner's slots into a local
//! `State` on the stack and scatters its rates back: a copy of at most a dozen
//! numbers, against a second, offset-aware copy of the air network's arithmetic.

use crate::control::{AccelFilter, ControlInput, ControlLaw};
use crate::excitation::{RoadInput, Track};
use crate::model::corner::Corner;
use crate::params::CornerPosition;
use crate::physics::state::AIR;
use crate::physics::{FlowModel, State, StopContact};

use super::state::{VehicleVector, HEAVE, HEAVE_RATE, PITCH, PITCH_RATE, ROLL, ROLL_RATE};

/// A corner's wheel and tire, as the quarter car's (thesis Eq. 19).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wheel {
    /// Tire mass m_t (kg).
    pub mass_kg: f64,
    /// Tire natural frequency ω_t (rad/s).
    pub tire_frequency_rad_s: f64,
    /// Tire damping ratio ζ_t.
    pub tire_damping_ratio: f64,
    /// The spring's loss c_s between body and wheel (N·s/m).
    pub spring_damping_n_s_m: f64,
}

/// A corner of the vehicle.
#[derive(Debug, Clone)]
pub struct VehicleCorner<C, F> {
    /// Where it sits.
    pub position: CornerPosition,
    /// Its position relative to the CG: x forward (m).
    pub x_m: f64,
    /// y left (m).
    pub y_m: f64,
    /// The air spring, its path and stops.
    pub corner: Corner<F>,
    /// Its law.
    pub law: C,
    /// The law's accelerometer filter, in the corner's local slots (a law that reads
    /// the body acceleration at this corner).
    pub filter: Option<AccelFilter>,
    /// Its wheel.
    pub wheel: Wheel,
    /// The static load the spring carries (N): its share of the body's weight.
    pub static_load_n: f64,
    /// The track its tire runs on.
    pub track: Track,
    /// How much later than the front its tire meets the road (s): L/v on the rear axle.
    pub delay_s: f64,
    /// The law's open diameter (m), for an analysis with the orifices open.
    pub open_diameter_m: f64,
    /// The vehicle slot of the wheel's displacement (its velocity is the next).
    pub wheel_slot: usize,
    /// The vehicle slot of the corner's local slot `AIR` (its others follow).
    pub air_slot: usize,
    /// How many local slots from `AIR` on are the corner's (air, gas, column, filter).
    pub air_len: usize,
    /// The law's diameter in the current mode (0 = closed).
    pub diameter_m: f64,
    /// Which stops touch in the current mode.
    pub contact: StopContact,
}

impl<C: ControlLaw, F: FlowModel> VehicleCorner<C, F> {
    /// The body point's height above its static place (m): z − x·θ + y·φ.
    #[inline]
    pub fn body_displacement_m(&self, y: &VehicleVector) -> f64 {
        y[HEAVE] - self.x_m * y[PITCH] + self.y_m * y[ROLL]
    }

    /// The body point's vertical velocity (m/s).
    #[inline]
    pub fn body_velocity_m_s(&self, y: &VehicleVector) -> f64 {
        y[HEAVE_RATE] - self.x_m * y[PITCH_RATE] + self.y_m * y[ROLL_RATE]
    }

    /// The wheel's displacement and velocity.
    #[inline]
    pub fn wheel_motion(&self, y: &VehicleVector) -> (f64, f64) {
        (y[self.wheel_slot], y[self.wheel_slot + 1])
    }

    /// The spring's height h = h_d + z_body − z_wheel (m).
    #[inline]
    pub fn height_m(&self, y: &VehicleVector) -> f64 {
        self.corner
            .air
            .spring
            .height_m(self.body_displacement_m(y), y[self.wheel_slot])
    }

    /// The corner's slots of `y` in a quarter-car-shaped local state.
    #[inline]
    pub fn gather(&self, y: &VehicleVector) -> State {
        let mut local = State::default();
        local.0[AIR..AIR + self.air_len]
            .copy_from_slice(&y[self.air_slot..self.air_slot + self.air_len]);
        local
    }

    /// A local state's (or rate's) corner slots back into the vehicle's vector.
    #[inline]
    pub fn scatter(&self, local: &State, out: &mut VehicleVector) {
        out[self.air_slot..self.air_slot + self.air_len]
            .copy_from_slice(&local.0[AIR..AIR + self.air_len]);
    }

    /// What the corner's law senses at `t`: the body's and the wheel's motion at this
    /// corner, and its own filter's estimates (`local`: its gathered slots).
    #[inline]
    pub fn sensed(&self, t: f64, y: &VehicleVector, local: &State) -> ControlInput {
        let (zw, vw) = self.wheel_motion(y);
        let mut s = ControlInput {
            t_s: t,
            sprung_displacement_m: self.body_displacement_m(y),
            sprung_velocity_m_s: self.body_velocity_m_s(y),
            tire_displacement_m: zw,
            tire_velocity_m_s: vw,
            ..ControlInput::default()
        };
        if let Some(f) = &self.filter {
            (s.estimated_displacement_m, s.estimated_velocity_m_s) = f.estimates(local);
        }
        s
    }

    /// The law's diameter at `(t, y)` (0 or more).
    #[inline]
    pub fn law_diameter_m(&self, t: f64, y: &VehicleVector) -> f64 {
        let local = self.gather(y);
        self.law
            .orifice_diameter_m(&self.sensed(t, y, &local))
            .max(0.0)
    }

    /// The road's push on the tire, static load included (N): as the quarter car's
    /// `contact_force_n`, with this corner's share of the body.
    #[inline]
    pub fn tire_force_n(&self, y: &VehicleVector, road: RoadInput, gravity_m_s2: f64) -> f64 {
        let w = &self.wheel;
        let (zw, vw) = self.wheel_motion(y);
        let wt = w.tire_frequency_rad_s;
        self.static_load_n
            + w.mass_kg * gravity_m_s2
            + w.mass_kg
                * (wt * wt * (road.z_m - zw)
                    + 2.0 * w.tire_damping_ratio * wt * (road.zdot_m_s - vw))
    }
}
