//! On–off skyhook (Karnopp, Crosby & Harwood 1974, "Vibration control using
//! semi-active force generators"; MODEL.md "Skyhook, groundhook and their hybrid").
//!
//! Karnopp's semi-active damper is switched on when `v_s (v_s − v_t) > 0`: then a
//! passive element between body and wheel can push on the body against its
//! absolute velocity, as a damper to the sky would. On this suspension the
//! element is the orifice, and the state that builds a force against the relative
//! motion is the *closed* one (stiff; MODEL.md derives it): closed when
//! `v_s (v_s − v_t) > 0`, open otherwise.

use super::{
    closed_on_equal_sides, ControlInput, ControlLaw, SwitchingQuantity, MAX_SWITCHING_FUNCTIONS,
};

/// On–off skyhook: closed when `v_s (v_s − v_t) > 0`, open otherwise.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Skyhook {
    /// Diameter when open (m).
    pub open_diameter_m: f64,
}

impl ControlLaw for Skyhook {
    #[inline]
    fn orifice_diameter_m(&self, s: &ControlInput) -> f64 {
        let v = s.sprung_velocity_m_s;
        if v * (v - s.tire_velocity_m_s) > 0.0 {
            0.0
        } else {
            self.open_diameter_m
        }
    }

    /// `g₁ = v_s`, `g₂ = v_s − v_t`.
    fn switching_functions(
        &self,
        s: &ControlInput,
        g: &mut [f64; MAX_SWITCHING_FUNCTIONS],
    ) -> usize {
        g[0] = s.sprung_velocity_m_s;
        g[1] = s.sprung_velocity_m_s - s.tire_velocity_m_s;
        2
    }

    fn switching_quantities(&self, q: &mut [SwitchingQuantity; MAX_SWITCHING_FUNCTIONS]) {
        q[0] = SwitchingQuantity::Velocity;
        q[1] = SwitchingQuantity::Velocity;
    }

    fn orifice_diameter_on_sides_m(&self, positive: &[bool]) -> Option<f64> {
        closed_on_equal_sides(positive, self.open_diameter_m)
    }
}
