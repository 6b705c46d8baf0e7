//! The passive orifice: fixed at one diameter (MODEL.md "Terrain and control";
//! `bo = 0` is the non-accumulated spring, a large `bo` the fully accumulated one).

use super::{ControlInput, ControlLaw};

/// Passive: the orifice stays at one diameter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Passive {
    /// The fixed diameter (m).
    pub diameter_m: f64,
}

impl ControlLaw for Passive {
    #[inline]
    fn orifice_diameter_m(&self, _s: &ControlInput) -> f64 {
        self.diameter_m
    }
}

impl Passive {
    /// The keys the law reads: the open diameter only: no switching function, so no comparator memory.
    pub const KEYS_READ: &'static [&'static str] = &["orifice.open_diameter_m"];
}
