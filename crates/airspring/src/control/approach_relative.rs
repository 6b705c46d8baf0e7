//! Law 2 on the height sensor (issue 11; MODEL.md "Law 2 on the height sensor"):
//! the thesis's law 2 with the body's absolute position and velocity replaced by
//! what a height (ride-level) sensor measures, the spring's deflection
//! `x_s − x_t` from the design height, and its rate `v_s − v_t`. Closed (stiff)
//! while the spring moves away from its design height, open (soft) coming back.
//! Both signals are exact from the state: an ideal sensor and differentiator.

use super::{ControlInput, ProductLaw, SwitchingQuantity};

/// Law 2 on the relative displacement: closed when `(x_s − x_t)(v_s − v_t) > 0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ApproachRelative {
    /// Diameter when open (m).
    pub open_diameter_m: f64,
}

impl ProductLaw for ApproachRelative {
    const QUANTITIES: [SwitchingQuantity; 2] =
        [SwitchingQuantity::Displacement, SwitchingQuantity::Velocity];
    const CLOSED_ON_POSITIVE: bool = true;

    /// `g₁ = x_s − x_t`, `g₂ = v_s − v_t`.
    #[inline]
    fn factors(&self, s: &ControlInput) -> (f64, f64) {
        (
            s.sprung_displacement_m - s.tire_displacement_m,
            s.sprung_velocity_m_s - s.tire_velocity_m_s,
        )
    }

    fn open_diameter_m(&self) -> f64 {
        self.open_diameter_m
    }
}

product_law!(ApproachRelative);

impl ApproachRelative {
    /// The keys the law reads: the open diameter and its comparators' memory.
    pub const KEYS_READ: &'static [&'static str] = &[
        "orifice.open_diameter_m",
        "control.hysteresis_m",
        "control.hysteresis_m_s",
        "control.min_dwell_s",
    ];
}
