//! Law 2 on the accelerometer (issue 11; MODEL.md "Law 2 on the accelerometer"):
//! the thesis's law 2 with the body's absolute position and velocity replaced by
//! their estimates from the body acceleration, integrated through a band-pass filter
//! ([`super::accel_filter`]) whose states are part of the model. Closed (stiff) when
//! `x̂ · v̂ > 0`, open otherwise.

use super::{ControlInput, ProductLaw, SwitchingQuantity};

/// Law 2 on the filtered accelerometer: closed when `x̂ v̂ > 0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ApproachAccel {
    /// Diameter when open (m).
    pub open_diameter_m: f64,
    /// The corner ω_f of the band-pass integration (rad/s).
    pub filter_corner_rad_s: f64,
}

impl ProductLaw for ApproachAccel {
    const QUANTITIES: [SwitchingQuantity; 2] =
        [SwitchingQuantity::Displacement, SwitchingQuantity::Velocity];
    const CLOSED_ON_POSITIVE: bool = true;

    /// `g₁ = x̂`, `g₂ = v̂`.
    #[inline]
    fn factors(&self, s: &ControlInput) -> (f64, f64) {
        (s.estimated_displacement_m, s.estimated_velocity_m_s)
    }

    fn open_diameter_m(&self) -> f64 {
        self.open_diameter_m
    }

    fn accelerometer_filter_rad_s(&self) -> Option<f64> {
        Some(self.filter_corner_rad_s)
    }
}

product_law!(ApproachAccel);

impl ApproachAccel {
    /// The keys the law reads: the open diameter, the accelerometer filter's corner and its comparators' memory.
    pub const KEYS_READ: &'static [&'static str] = &[
        "orifice.open_diameter_m",
        "control.accel_filter_rad_s",
        "control.hysteresis_m",
        "control.hysteresis_m_s",
        "control.min_dwell_s",
    ];
}
