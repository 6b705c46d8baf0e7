//! Law 2 with the thesis's cut-off on an input without a single driving frequency
//! (MODEL.md "Laws on a road"): law 2 while the body's own frequency, estimated
//! online from its zero crossings ([`ZeroCrossingFrequency`]), is at or below the
//! cut-off; passive-open above it. The estimate changes only at an upward
//! crossing of `x_s`, which is one of law 2's switching functions, so the change
//! of regime is located exactly as law 2's own switches are.
//!
//! On a periodic input the cut-off is decided once from the driving frequency
//! instead ([`super::AnyLaw::new`]), as the thesis proposes it.

use super::frequency_estimate::ZeroCrossingFrequency;
use super::{Approach, ControlInput, ControlLaw, MAX_SWITCHING_FUNCTIONS};

/// Law 2 below an online-estimated body frequency, passive-open above.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ApproachCutoff {
    /// Law 2 with its open diameter.
    pub approach: Approach,
    /// The cut-off (rad/s).
    pub cutoff_rad_s: f64,
    /// The body's frequency, from its upward zero crossings.
    pub estimator: ZeroCrossingFrequency,
}

impl ApproachCutoff {
    /// The law with orifice open at `open_diameter_m`, cut off at `cutoff_rad_s`.
    pub fn new(open_diameter_m: f64, cutoff_rad_s: f64) -> Self {
        Self {
            approach: Approach { open_diameter_m },
            cutoff_rad_s,
            estimator: ZeroCrossingFrequency::default(),
        }
    }

    /// Whether the estimate is above the cut-off (the law then stays open).
    pub fn above_cutoff(&self) -> bool {
        self.estimator
            .estimate_rad_s()
            .is_some_and(|w| w > self.cutoff_rad_s)
    }
}

impl ControlLaw for ApproachCutoff {
    #[inline]
    fn orifice_diameter_m(&self, s: &ControlInput) -> f64 {
        if self.above_cutoff() {
            self.approach.open_diameter_m
        } else {
            self.approach.orifice_diameter_m(s)
        }
    }

    /// Law 2's: `x_s` (where the estimate changes, too) and `v_s`.
    fn switching_functions(
        &self,
        s: &ControlInput,
        g: &mut [f64; MAX_SWITCHING_FUNCTIONS],
    ) -> usize {
        self.approach.switching_functions(s, g)
    }

    fn observe(&mut self, s: &ControlInput) {
        self.estimator.observe(s.t_s, s.sprung_displacement_m);
    }
}

impl ApproachCutoff {
    /// The keys the law reads: the open diameter, the cut-off and what decides it, and (as law 2 on a periodic input) its comparators' memory.
    pub const KEYS_READ: &'static [&'static str] = &[
        "orifice.open_diameter_m",
        "control.cutoff_rad_s",
        "control.cutoff_source",
        "control.hysteresis_m",
        "control.hysteresis_m_s",
        "control.min_dwell_s",
    ];
}
