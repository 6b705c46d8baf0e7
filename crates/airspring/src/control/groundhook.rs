//! On–off groundhook (Valášek et al. 1997; Koo, Goncalves & Ahmadian 2004;
//! MODEL.md "Skyhook, groundhook and their hybrid"): the skyhook's mirror for the
//! wheel. A damper to the ground would push on the wheel against `v_t`; a passive
//! element between body and wheel can do so when `v_t (v_s − v_t) < 0`. On this
//! suspension that is the closed (stiff) orifice: closed when
//! `v_t (v_s − v_t) < 0`, open otherwise.

use super::{ControlInput, ProductLaw, SwitchingQuantity};

/// On–off groundhook: closed when `v_t (v_s − v_t) < 0`, open otherwise.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Groundhook {
    /// Diameter when open (m).
    pub open_diameter_m: f64,
}

impl ProductLaw for Groundhook {
    const QUANTITIES: [SwitchingQuantity; 2] = [SwitchingQuantity::Velocity; 2];
    const CLOSED_ON_POSITIVE: bool = false;

    /// `g₁ = v_t`, `g₂ = v_s − v_t`.
    #[inline]
    fn factors(&self, s: &ControlInput) -> (f64, f64) {
        (
            s.tire_velocity_m_s,
            s.sprung_velocity_m_s - s.tire_velocity_m_s,
        )
    }

    fn open_diameter_m(&self) -> f64 {
        self.open_diameter_m
    }
}

product_law!(Groundhook);

impl Groundhook {
    /// The keys the law reads: the open diameter and its comparators' memory.
    pub const KEYS_READ: &'static [&'static str] = &[
        "orifice.open_diameter_m",
        "control.hysteresis_m",
        "control.hysteresis_m_s",
        "control.min_dwell_s",
    ];
}
