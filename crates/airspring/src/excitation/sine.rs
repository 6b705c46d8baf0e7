//! The bench's offset cam: `z = a sin(ωt)`, `ż = a ω cos(ωt)` (MODEL.md "Terrain and control").

use super::{RoadInput, Terrain};

/// A sine of amplitude `a` at driving frequency ω.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SineTerrain {
    /// Amplitude a (m).
    pub amplitude_m: f64,
    /// Driving frequency ω (rad/s).
    pub omega_rad_s: f64,
}

impl Terrain for SineTerrain {
    #[inline]
    fn road(&self, t_s: f64) -> RoadInput {
        let (s, c) = (self.omega_rad_s * t_s).sin_cos();
        RoadInput {
            z_m: self.amplitude_m * s,
            zdot_m_s: self.amplitude_m * self.omega_rad_s * c,
        }
    }

    fn driving_frequency_rad_s(&self) -> Option<f64> {
        Some(self.omega_rad_s)
    }
}
