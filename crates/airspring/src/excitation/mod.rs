//! Road inputs to the tire, behind the [`Terrain`] trait.

use serde::{Deserialize, Serialize};

/// Terrain height and its rate at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct RoadInput {
    /// Terrain height z (m).
    pub z_m: f64,
    /// Terrain rate ż (m/s).
    pub zdot_m_s: f64,
}

/// A terrain profile under the tire. One required method.
pub trait Terrain {
    /// Height and rate at time `t_s`.
    fn road(&self, t_s: f64) -> RoadInput;

    /// The driving frequency of a periodic input, for laws that depend on it
    /// (the cut-off) and for the measurement; `None` for non-periodic inputs.
    fn driving_frequency_rad_s(&self) -> Option<f64> {
        None
    }
}

/// The bench's offset cam: `z = a sin(ωt)`, `ż = a ω cos(ωt)` (MODEL.md "Terrain").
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

/// Level ground: no input at all.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FlatTerrain;

impl Terrain for FlatTerrain {
    fn road(&self, _t_s: f64) -> RoadInput {
        RoadInput::default()
    }
}
