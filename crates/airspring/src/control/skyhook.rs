//! On–off skyhook (Karnopp, Crosby & Harwood 1974, "Vibration control using
//! semi-active force generators"; MODEL.md "Skyhook, groundhook and their hybrid").
//!
//! Karnopp's semi-active damper is switched on when `v_s (v_s − v_t) > 0`: then a
//! passive element between body and wheel can push on the body against its
//! absolute velocity, as a damper to the sky would. On this suspension the
//! element is the orifice, and the state that builds a force against the relative
//! motion is the *closed* one (stiff; MODEL.md derives it): closed when
//! `v_s (v_s − v_t) > 0`, open otherwise.

use super::{ControlInput, ProductLaw, SwitchingQuantity};

/// On–off skyhook: closed when `v_s (v_s − v_t) > 0`, open otherwise.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Skyhook {
    /// Diameter when open (m).
    pub open_diameter_m: f64,
}

impl ProductLaw for Skyhook {
    const QUANTITIES: [SwitchingQuantity; 2] = [SwitchingQuantity::Velocity; 2];
    const CLOSED_ON_POSITIVE: bool = true;

    /// `g₁ = v_s`, `g₂ = v_s − v_t`.
    #[inline]
    fn factors(&self, s: &ControlInput) -> (f64, f64) {
        (
            s.sprung_velocity_m_s,
            s.sprung_velocity_m_s - s.tire_velocity_m_s,
        )
    }

    fn open_diameter_m(&self) -> f64 {
        self.open_diameter_m
    }
}

product_law!(Skyhook);

impl Skyhook {
    /// The keys the law reads: the open diameter and its comparators' memory.
    pub const KEYS_READ: &'static [&'static str] = &[
        "orifice.open_diameter_m",
        "control.hysteresis_m",
        "control.hysteresis_m_s",
        "control.min_dwell_s",
    ];
}
