//! Bump and rebound stops (MODEL.md "Stops"): nonlinear elastic elements that
//! touch at a height, their force a polynomial of the penetration,
//!
//! ```text
//! bump (h < h_b):     F = k₁ δ + k₃ δ³,   δ = h_b − h   (pushes the spring open)
//! rebound (h > h_r):  F = −(k₁ δ + k₃ δ³), δ = h − h_r
//! ```
//!
//! StopContact is a mode the adaptive driver switches at located events
//! (`h − h_b`, `h_r − h`), so the force is smooth within every step.

use crate::params::Parameters;

/// One stop's polynomial.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stop {
    /// StopContact height (m).
    pub contact_height_m: f64,
    /// k₁ (N/m).
    pub linear_n_m: f64,
    /// k₃ (N/m³).
    pub cubic_n_m3: f64,
}

impl Stop {
    /// The force magnitude at penetration δ (continued smoothly for δ < 0: the mode
    /// decides contact, not the sign).
    #[inline]
    pub fn force_n(&self, penetration_m: f64) -> f64 {
        let d = penetration_m;
        self.linear_n_m * d + self.cubic_n_m3 * d * d * d
    }

    fn active(&self) -> bool {
        self.linear_n_m > 0.0 || self.cubic_n_m3 > 0.0
    }
}

/// Both stops (either may be absent: zero coefficients).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stops {
    /// The bump (compression) stop.
    pub bump: Option<Stop>,
    /// The rebound (extension) stop.
    pub rebound: Option<Stop>,
}

/// Which stops touch.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct StopContact {
    /// The bump stop touches.
    pub bump: bool,
    /// The rebound stop touches.
    pub rebound: bool,
}

impl Stops {
    /// The stops a parameter set names.
    pub fn of(p: &Parameters) -> Self {
        let s = &p.stops;
        let bump = Stop {
            contact_height_m: s.bump_height_m,
            linear_n_m: s.bump_linear_n_m,
            cubic_n_m3: s.bump_cubic_n_m3,
        };
        let rebound = Stop {
            contact_height_m: s.rebound_height_m,
            linear_n_m: s.rebound_linear_n_m,
            cubic_n_m3: s.rebound_cubic_n_m3,
        };
        Self {
            bump: bump.active().then_some(bump),
            rebound: rebound.active().then_some(rebound),
        }
    }

    /// Whether there is any stop.
    pub fn any(&self) -> bool {
        self.bump.is_some() || self.rebound.is_some()
    }

    /// Which stops touch at height `h` (from the sign of the penetration).
    pub fn contact_at(&self, h: f64) -> StopContact {
        StopContact {
            bump: self.bump.is_some_and(|b| h < b.contact_height_m),
            rebound: self.rebound.is_some_and(|r| h > r.contact_height_m),
        }
    }

    /// The stops' force on the spring's top (N, + opening) at height `h` in contact `c`.
    #[inline]
    pub fn force_n(&self, h: f64, c: StopContact) -> f64 {
        let mut f = 0.0;
        if let (Some(b), true) = (self.bump, c.bump) {
            f += b.force_n(b.contact_height_m - h);
        }
        if let (Some(r), true) = (self.rebound, c.rebound) {
            f -= r.force_n(h - r.contact_height_m);
        }
        f
    }

    /// The switching functions `h − h_b` and `h_r − h` of the stops that exist
    /// (> 0 out of contact); returns how many.
    pub fn switching(&self, h: f64, g: &mut [f64]) -> usize {
        let mut n = 0;
        if let Some(b) = self.bump {
            g[n] = h - b.contact_height_m;
            n += 1;
        }
        if let Some(r) = self.rebound {
            g[n] = r.contact_height_m - h;
            n += 1;
        }
        n
    }
}
