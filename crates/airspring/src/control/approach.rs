//! Law 2, the thesis's own (MODEL.md "Terrain and control"): closed when
//! `x_s · v_s > 0` (moving away from equilibrium: stiff), open otherwise (coming
//! back: soft).

use super::{ControlInput, ProductLaw, SwitchingQuantity};

/// Law 2 (the thesis's own): closed when `x_s · v_s > 0`, open otherwise.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Approach {
    /// Diameter when open (m).
    pub open_diameter_m: f64,
}

impl ProductLaw for Approach {
    const QUANTITIES: [SwitchingQuantity; 2] =
        [SwitchingQuantity::Displacement, SwitchingQuantity::Velocity];
    const CLOSED_ON_POSITIVE: bool = true;

    /// `g₁ = x_s`, `g₂ = v_s`.
    #[inline]
    fn factors(&self, s: &ControlInput) -> (f64, f64) {
        (s.sprung_displacement_m, s.sprung_velocity_m_s)
    }

    fn open_diameter_m(&self) -> f64 {
        self.open_diameter_m
    }
}

product_law!(Approach);

impl Approach {
    /// The keys the law reads: the open diameter and its comparators' memory.
    pub const KEYS_READ: &'static [&'static str] = &[
        "orifice.open_diameter_m",
        "control.hysteresis_m",
        "control.hysteresis_m_s",
        "control.min_dwell_s",
    ];
}
