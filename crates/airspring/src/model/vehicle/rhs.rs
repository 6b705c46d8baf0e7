//! The vehicle's right-hand side: each corner's air and force, the body's three
//! motions, the wheels, the bars. Allocates nothing: the corners' local states and
//! readings are fixed arrays on the stack ([`MAX_CORNERS`] long).

use super::state::{VehicleVector, HEAVE, HEAVE_RATE, PITCH, PITCH_RATE, ROLL, ROLL_RATE};
use super::{VehicleCar, MAX_CORNERS, VEHICLE_CAPACITY};
use crate::control::ControlLaw;
use crate::error::SimError;
use crate::excitation::{RoadInput, TwoTrackTerrain};
use crate::integrators::OdeSystem;
use crate::model::corner::CornerInput;
use crate::physics::{AirRates, FlowModel, State};

/// What one evaluation found at a corner.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CornerReading {
    /// Pressures, flow, heat, area.
    pub air: AirRates,
    /// The spring's height h (m).
    pub height_m: f64,
    /// The force the corner puts on the body, up (N): air, stops and damper.
    pub force_n: f64,
    /// The road's push on its tire, static load included (N).
    pub tire_force_n: f64,
    /// Its track's input (m, m/s).
    pub road: RoadInput,
    /// The orifice's diameter in the current mode (m).
    pub diameter_m: f64,
}

impl<C: ControlLaw, T: TwoTrackTerrain, F: FlowModel> VehicleCar<C, T, F> {
    /// The road under corner `k`'s tire at `t` (its left limit at the current
    /// step's breakpoint).
    #[inline]
    pub fn road_at(&self, t: f64, k: usize) -> RoadInput {
        let c = &self.corners[k];
        let tau = t - c.delay_s;
        if t >= self.breakpoint_s {
            self.terrain.track_left_limit(c.track, tau)
        } else {
            self.terrain.track(c.track, tau)
        }
    }

    /// The right-hand side in the current mode at `(t, y)`: writes `dy/dt` into
    /// `out` and each corner's reading into `readings`.
    pub fn evaluate(
        &self,
        t: f64,
        y: &VehicleVector,
        out: &mut VehicleVector,
        readings: &mut [CornerReading; MAX_CORNERS],
    ) -> Result<(), SimError> {
        let n = self.corners.len();
        let mut locals = [State::default(); MAX_CORNERS];
        let mut local_rates = [State::default(); MAX_CORNERS];
        // The bars' torques on the body (their reactions go to the wheels below).
        let mut wheel_bar_force = [0.0; MAX_CORNERS];
        let mut bar_torque = 0.0;
        for b in self.bars.iter().flatten() {
            let (zl, zr) = (
                y[self.corners[b.left].wheel_slot],
                y[self.corners[b.right].wheel_slot],
            );
            let torque = b.stiffness_n_m_rad * (y[ROLL] - (zl - zr) / b.track_m);
            bar_torque += torque;
            wheel_bar_force[b.left] += torque / b.track_m;
            wheel_bar_force[b.right] -= torque / b.track_m;
        }
        let (mut force, mut pitch_moment, mut roll_moment) = (0.0, 0.0, 0.0);
        for (k, c) in self.corners.iter().enumerate() {
            locals[k] = c.gather(y);
            let (zw, vw) = c.wheel_motion(y);
            let rel_velocity = c.body_velocity_m_s(y) - vw;
            let h = c.height_m(y);
            let input = CornerInput {
                height_m: h,
                height_rate_m_s: rel_velocity,
                diameter_m: c.diameter_m,
                stops: c.contact,
            };
            let air = c
                .corner
                .evaluate(&locals[k], &input, &mut local_rates[k])
                .map_err(|e| e.at(t))?;
            let f = air.force_n - c.wheel.spring_damping_n_s_m * rel_velocity;
            force += f;
            pitch_moment -= c.x_m * f;
            roll_moment += c.y_m * f;
            let road = self.road_at(t, k);
            let w = &c.wheel;
            let wt = w.tire_frequency_rad_s;
            out[c.wheel_slot] = vw;
            // Eq. 19 with the corner's share of the body as the static load.
            out[c.wheel_slot + 1] = (c.static_load_n - f + wheel_bar_force[k]) / w.mass_kg
                - 2.0 * w.tire_damping_ratio * wt * (vw - road.zdot_m_s)
                - wt * wt * (zw - road.z_m);
            readings[k] = CornerReading {
                air: air.air,
                height_m: h,
                force_n: f,
                tire_force_n: c.tire_force_n(y, road, self.gravity_m_s2),
                road,
                diameter_m: c.diameter_m,
            };
        }
        let b = &self.body;
        let heave_acc = force / b.mass_kg - self.gravity_m_s2;
        let pitch_acc = if self.pitches {
            pitch_moment / b.pitch_inertia_kg_m2
        } else {
            0.0
        };
        let roll_acc = if self.rolls {
            (roll_moment - bar_torque) / b.roll_inertia_kg_m2
        } else {
            0.0
        };
        out[HEAVE] = y[HEAVE_RATE];
        out[PITCH] = y[PITCH_RATE];
        out[ROLL] = y[ROLL_RATE];
        out[HEAVE_RATE] = heave_acc;
        out[PITCH_RATE] = pitch_acc;
        out[ROLL_RATE] = roll_acc;
        for (k, c) in self.corners.iter().enumerate() {
            if let Some(filter) = &c.filter {
                // The accelerometer at this corner reads its body point's acceleration.
                let a = heave_acc - c.x_m * pitch_acc + c.y_m * roll_acc;
                filter.rates(&locals[k], a, &mut local_rates[k]);
            }
            c.scatter(&local_rates[k], out);
        }
        for (quantity, value) in [
            ("body heave acceleration (m/s²)", heave_acc),
            ("body pitch acceleration (rad/s²)", pitch_acc),
            ("body roll acceleration (rad/s²)", roll_acc),
        ] {
            if !value.is_finite() {
                return Err(SimError::NonFinite {
                    time_s: t,
                    quantity,
                    value,
                });
            }
        }
        for c in &self.corners[..n] {
            let value = out[c.wheel_slot + 1];
            if !value.is_finite() {
                return Err(SimError::NonFinite {
                    time_s: t,
                    quantity: "wheel acceleration (m/s²)",
                    value,
                });
            }
        }
        Ok(())
    }
}

impl<C: ControlLaw, T: TwoTrackTerrain, F: FlowModel> OdeSystem<VEHICLE_CAPACITY>
    for VehicleCar<C, T, F>
{
    #[inline]
    fn rhs(&mut self, t: f64, y: &VehicleVector, dydt: &mut VehicleVector) -> Result<(), SimError> {
        self.evaluations += 1;
        let mut readings = [CornerReading::default(); MAX_CORNERS];
        self.evaluate(t, y, dydt, &mut readings)
    }

    #[inline]
    fn dimension(&self) -> usize {
        self.dimension()
    }
}
