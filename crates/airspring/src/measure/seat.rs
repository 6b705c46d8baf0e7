//! A seat on a rigid vehicle body: the body's heave, pitch and roll at its centre
//! of gravity taken to a seat point, and weighted for comfort (ISO 2631-1:1997,
//! seat surface; MODEL.md "Ride comfort on a vehicle").
//!
//! Axes and signs as the vehicle's (ISO 8855): x forward, y left, z up; pitch θ
//! about y and roll φ about x, right-handed, so pitch is positive nose down and
//! roll positive left side up. With small angles, a point (x, y) of the body
//! rises by `z − x θ + y φ`, and so
//!
//! ```text
//! z̈_seat = z̈ − x θ̈ + y φ̈
//! ```
//!
//! The angular accelerations are the same at every point of a rigid body: the
//! seat's roll and pitch axes are the body's θ̈ and φ̈, weighted by We.

use super::iso2631::{ComfortAxis, PointVibration, Weighting, WeightingFilter};

/// Where the seat is, from the body's centre of gravity (m; x forward, y left).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SeatPoint {
    /// Forward of the CG (m).
    pub x_m: f64,
    /// Left of the CG (m).
    pub y_m: f64,
}

/// The body's accelerations at one instant, at its centre of gravity.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BodyAcceleration {
    /// Heave z̈ (m/s², up).
    pub heave_m_s2: f64,
    /// Pitch θ̈ (rad/s², nose down).
    pub pitch_rad_s2: f64,
    /// Roll φ̈ (rad/s², left side up).
    pub roll_rad_s2: f64,
}

impl SeatPoint {
    /// The vertical acceleration at the seat, `z̈ − x θ̈ + y φ̈` (m/s²).
    pub fn vertical_accel_m_s2(&self, body: BodyAcceleration) -> f64 {
        body.heave_m_s2 - self.x_m * body.pitch_rad_s2 + self.y_m * body.roll_rad_s2
    }
}

/// The seat's weighted axes at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SeatWeighted {
    /// Vertical acceleration at the seat, Wk-weighted (m/s²).
    pub vertical_wk_m_s2: f64,
    /// Roll acceleration, We-weighted (rad/s²).
    pub roll_we_rad_s2: f64,
    /// Pitch acceleration, We-weighted (rad/s²).
    pub pitch_we_rad_s2: f64,
}

/// The rms values of the seat's weighted axes over a record.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SeatRms {
    /// a_w of the vertical acceleration at the seat, Wk (m/s²).
    pub vertical_wk_m_s2: f64,
    /// a_w of roll, We (rad/s²).
    pub roll_we_rad_s2: f64,
    /// a_w of pitch, We (rad/s²).
    pub pitch_we_rad_s2: f64,
}

impl SeatRms {
    /// The seat surface's point vibration: vertical (k = 1), roll (0.63 m/rad) and
    /// pitch (0.40 m/rad). Yaw and the seat's x and y translations are not in a
    /// ride model (heave, pitch and roll only) and are left out.
    pub fn point_vibration(&self) -> PointVibration {
        PointVibration::new()
            .with(ComfortAxis::SeatZ, self.vertical_wk_m_s2)
            .with(ComfortAxis::SeatRoll, self.roll_we_rad_s2)
            .with(ComfortAxis::SeatPitch, self.pitch_we_rad_s2)
    }
}

/// The seat's comfort weightings, fed the body's accelerations sample by sample:
/// Wk on the seat's vertical acceleration, We on roll and on pitch.
#[derive(Debug, Clone, PartialEq)]
pub struct SeatWeighting {
    seat: SeatPoint,
    vertical: WeightingFilter,
    roll: WeightingFilter,
    pitch: WeightingFilter,
}

impl SeatWeighting {
    /// The filters for `seat` at `sample_rate_hz` (should exceed 2 × 100 Hz).
    pub fn new(seat: SeatPoint, sample_rate_hz: f64) -> Self {
        Self {
            seat,
            vertical: WeightingFilter::new(Weighting::Wk, sample_rate_hz),
            roll: WeightingFilter::new(Weighting::We, sample_rate_hz),
            pitch: WeightingFilter::new(Weighting::We, sample_rate_hz),
        }
    }

    /// The seat it weights for.
    pub fn seat(&self) -> SeatPoint {
        self.seat
    }

    /// Weights one sample of the body's motion.
    pub fn step(&mut self, body: BodyAcceleration) -> SeatWeighted {
        SeatWeighted {
            vertical_wk_m_s2: self.vertical.step(self.seat.vertical_accel_m_s2(body)),
            roll_we_rad_s2: self.roll.step(body.roll_rad_s2),
            pitch_we_rad_s2: self.pitch.step(body.pitch_rad_s2),
        }
    }

    /// The weighted axes of a whole record sampled at `sample_rate_hz`, from rest.
    pub fn apply(
        seat: SeatPoint,
        body: &[BodyAcceleration],
        sample_rate_hz: f64,
    ) -> Vec<SeatWeighted> {
        let mut w = Self::new(seat, sample_rate_hz);
        body.iter().map(|&b| w.step(b)).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_seat_point_moves_with_pitch_and_roll_by_hand() {
        // 0.5 m ahead of the CG and 0.4 m to the right (y = −0.4): nose-down pitch
        // drops it, left-side-up roll drops it too (it is on the right).
        let seat = SeatPoint {
            x_m: 0.5,
            y_m: -0.4,
        };
        let body = BodyAcceleration {
            heave_m_s2: 1.0,
            pitch_rad_s2: 2.0,
            roll_rad_s2: 3.0,
        };
        // 1 − 0.5·2 + (−0.4)·3 = −1.2
        assert!((seat.vertical_accel_m_s2(body) - (-1.2)).abs() < 1e-15);
        // At the CG the seat moves with the heave alone.
        assert_eq!(SeatPoint::default().vertical_accel_m_s2(body), 1.0);
    }
}
