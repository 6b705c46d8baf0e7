//! Law 2 on the height sensor (issue 11; MODEL.md "Law 2 on the height sensor"):
//! the thesis's law 2 with the body's absolute position and velocity replaced by
//! what a height (ride-level) sensor measures, the spring's deflection
//! `x_s − x_t` from the design height, and its rate `v_s − v_t`. Closed (stiff)
//! while the spring moves away from its design height, open (soft) coming back.
//! Both signals are exact from the state: an ideal sensor and differentiator.

use super::{
    closed_on_equal_sides, ControlInput, ControlLaw, SwitchingQuantity, MAX_SWITCHING_FUNCTIONS,
};

/// Law 2 on the relative displacement: closed when `(x_s − x_t)(v_s − v_t) > 0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ApproachRelative {
    /// Diameter when open (m).
    pub open_diameter_m: f64,
}

impl ControlLaw for ApproachRelative {
    #[inline]
    fn orifice_diameter_m(&self, s: &ControlInput) -> f64 {
        let deflection = s.sprung_displacement_m - s.tire_displacement_m;
        let rate = s.sprung_velocity_m_s - s.tire_velocity_m_s;
        if deflection * rate > 0.0 {
            0.0
        } else {
            self.open_diameter_m
        }
    }

    /// `g₁ = x_s − x_t`, `g₂ = v_s − v_t`.
    fn switching_functions(
        &self,
        s: &ControlInput,
        g: &mut [f64; MAX_SWITCHING_FUNCTIONS],
    ) -> usize {
        g[0] = s.sprung_displacement_m - s.tire_displacement_m;
        g[1] = s.sprung_velocity_m_s - s.tire_velocity_m_s;
        2
    }

    fn switching_quantities(&self, q: &mut [SwitchingQuantity; MAX_SWITCHING_FUNCTIONS]) {
        q[0] = SwitchingQuantity::Displacement;
        q[1] = SwitchingQuantity::Velocity;
    }

    fn orifice_diameter_on_sides_m(&self, positive: &[bool]) -> Option<f64> {
        closed_on_equal_sides(positive, self.open_diameter_m)
    }
}
