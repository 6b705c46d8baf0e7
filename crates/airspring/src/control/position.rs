//! Law 1 (earlier research at the thesis's lab; MODEL.md "Terrain and control"):
//! closed when `x_s > 0`, open when `x_s ≤ 0`.

use super::{ControlInput, ControlLaw, SwitchingQuantity, MAX_SWITCHING_FUNCTIONS};

/// Law 1 (earlier research at the same lab): closed when `x_s > 0`, open when `x_s ≤ 0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Position {
    /// Diameter when open (m).
    pub open_diameter_m: f64,
}

impl ControlLaw for Position {
    #[inline]
    fn orifice_diameter_m(&self, s: &ControlInput) -> f64 {
        if s.sprung_displacement_m > 0.0 {
            0.0
        } else {
            self.open_diameter_m
        }
    }

    /// `g = x_s`.
    fn switching_functions(
        &self,
        s: &ControlInput,
        g: &mut [f64; MAX_SWITCHING_FUNCTIONS],
    ) -> usize {
        g[0] = s.sprung_displacement_m;
        1
    }

    fn switching_quantities(&self, q: &mut [SwitchingQuantity; MAX_SWITCHING_FUNCTIONS]) {
        q[0] = SwitchingQuantity::Displacement;
    }

    fn orifice_diameter_on_sides_m(&self, positive: &[bool]) -> Option<f64> {
        match positive {
            [above] => Some(if *above { 0.0 } else { self.open_diameter_m }),
            _ => None,
        }
    }
}

impl Position {
    /// The keys the law reads: the open diameter and its comparators' memory.
    pub const KEYS_READ: &'static [&'static str] = &[
        "orifice.open_diameter_m",
        "control.hysteresis_m",
        "control.hysteresis_m_s",
        "control.min_dwell_s",
    ];
}
