//! Law 2, the thesis's own (MODEL.md "Terrain and control"): closed when
//! `x_s · v_s > 0` (moving away from equilibrium: stiff), open otherwise (coming
//! back: soft).

use super::{
    closed_on_equal_sides, ControlInput, ControlLaw, SwitchingQuantity, MAX_SWITCHING_FUNCTIONS,
};

/// Law 2 (the thesis's own): closed when `x_s · v_s > 0`, open otherwise.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Approach {
    /// Diameter when open (m).
    pub open_diameter_m: f64,
}

impl ControlLaw for Approach {
    #[inline]
    fn orifice_diameter_m(&self, s: &ControlInput) -> f64 {
        if s.sprung_displacement_m * s.sprung_velocity_m_s > 0.0 {
            0.0
        } else {
            self.open_diameter_m
        }
    }

    /// `g₁ = x_s`, `g₂ = v_s` (the law switches on the sign of their product).
    fn switching_functions(
        &self,
        s: &ControlInput,
        g: &mut [f64; MAX_SWITCHING_FUNCTIONS],
    ) -> usize {
        g[0] = s.sprung_displacement_m;
        g[1] = s.sprung_velocity_m_s;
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
