//! On–off groundhook (Valášek et al. 1997; Koo, Goncalves & Ahmadian 2004;
//! MODEL.md "Skyhook, groundhook and their hybrid"): the skyhook's mirror for the
//! wheel. A damper to the ground would push on the wheel against `v_t`; a passive
//! element between body and wheel can do so when `v_t (v_s − v_t) < 0`. On this
//! suspension that is the closed (stiff) orifice: closed when
//! `v_t (v_s − v_t) < 0`, open otherwise.

use super::{ControlInput, ControlLaw, SwitchingQuantity, MAX_SWITCHING_FUNCTIONS};

/// On–off groundhook: closed when `v_t (v_s − v_t) < 0`, open otherwise.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Groundhook {
    /// Diameter when open (m).
    pub open_diameter_m: f64,
}

impl ControlLaw for Groundhook {
    #[inline]
    fn orifice_diameter_m(&self, s: &ControlInput) -> f64 {
        let vt = s.tire_velocity_m_s;
        if vt * (s.sprung_velocity_m_s - vt) < 0.0 {
            0.0
        } else {
            self.open_diameter_m
        }
    }

    /// `g₁ = v_t`, `g₂ = v_s − v_t`.
    fn switching_functions(
        &self,
        s: &ControlInput,
        g: &mut [f64; MAX_SWITCHING_FUNCTIONS],
    ) -> usize {
        g[0] = s.tire_velocity_m_s;
        g[1] = s.sprung_velocity_m_s - s.tire_velocity_m_s;
        2
    }

    fn switching_quantities(&self, q: &mut [SwitchingQuantity; MAX_SWITCHING_FUNCTIONS]) {
        q[0] = SwitchingQuantity::Velocity;
        q[1] = SwitchingQuantity::Velocity;
    }

    /// Closed when the two functions are on opposite sides (negative product).
    fn orifice_diameter_on_sides_m(&self, positive: &[bool]) -> Option<f64> {
        match positive {
            [a, b] => Some(if a != b { 0.0 } else { self.open_diameter_m }),
            _ => None,
        }
    }
}
