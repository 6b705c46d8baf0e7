//! An on–off hybrid of skyhook and groundhook, after Ahmadian's hybrid control
//! (Goncalves & Ahmadian 2003; MODEL.md "Skyhook, groundhook and their hybrid").
//!
//! The orifice closes when the weighted sum of the two laws' switching products
//! is positive, `α v_s (v_s − v_t) − (1 − α) v_t (v_s − v_t) > 0`, that is
//! `(α v_s − (1 − α) v_t)(v_s − v_t) > 0`: the force `−c (α v_s − (1 − α) v_t)`
//! (α of a damper to the sky on the body, 1 − α of one to the ground on the wheel,
//! whose reaction on the body is `+c v_t`) then opposes the relative velocity, so
//! an element between body and wheel can give it. `α = 1` is [`super::Skyhook`],
//! `α = 0` is [`super::Groundhook`]; `α = ½` asks for exactly a passive damper's
//! force, which the closed orifice gives at all times (the orifice stays closed).

use super::{ControlInput, ProductLaw, SwitchingQuantity};

/// Hybrid: closed when `(α v_s − (1 − α) v_t)(v_s − v_t) > 0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HybridHook {
    /// Diameter when open (m).
    pub open_diameter_m: f64,
    /// α: the skyhook's weight, in [0, 1] (`control.hybrid_weight`).
    pub skyhook_weight: f64,
}

impl HybridHook {
    /// The default weight ([`crate::params::DEFAULT_HYBRID_WEIGHT`]).
    pub const DEFAULT_SKYHOOK_WEIGHT: f64 = crate::params::DEFAULT_HYBRID_WEIGHT;
}

impl ProductLaw for HybridHook {
    const QUANTITIES: [SwitchingQuantity; 2] = [SwitchingQuantity::Velocity; 2];
    const CLOSED_ON_POSITIVE: bool = true;

    /// `g₁ = α v_s − (1 − α) v_t`, `g₂ = v_s − v_t`.
    #[inline]
    fn factors(&self, s: &ControlInput) -> (f64, f64) {
        let a = self.skyhook_weight;
        (
            a * s.sprung_velocity_m_s - (1.0 - a) * s.tire_velocity_m_s,
            s.sprung_velocity_m_s - s.tire_velocity_m_s,
        )
    }

    fn open_diameter_m(&self) -> f64 {
        self.open_diameter_m
    }
}

product_law!(HybridHook);

impl HybridHook {
    /// The keys the law reads: the open diameter, the skyhook's weight and its comparators' memory.
    pub const KEYS_READ: &'static [&'static str] = &[
        "orifice.open_diameter_m",
        "control.hybrid_weight",
        "control.hysteresis_m",
        "control.hysteresis_m_s",
        "control.min_dwell_s",
    ];
}
