//! Road inputs to the tire, behind the [`Terrain`] trait; one file per input:
//!
//! - [`sine`]: the bench's offset cam (the thesis's only input);
//! - [`flat`]: level ground.
//!
//! [`AnyTerrain`] is the registry: the input a parameter set names.

mod flat;
mod sine;

pub use flat::FlatTerrain;
pub use sine::SineTerrain;

use serde::{Deserialize, Serialize};

use crate::params::Parameters;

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
    /// (the cut-off) and for the transmissibility measurement; `None` for
    /// non-periodic inputs.
    fn driving_frequency_rad_s(&self) -> Option<f64> {
        None
    }

    /// The first time strictly after `t_s` at which the input is not smooth (a
    /// kink of a measured profile, a bump's edge, a step), if any. The adaptive
    /// driver ends a step there and restarts from it, so such a point is met
    /// exactly, as the control law's switches are; the fixed-step drivers step
    /// through it as the thesis program does.
    fn next_breakpoint_s(&self, _t_s: f64) -> Option<f64> {
        None
    }
}

/// The terrain a parameter set names.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AnyTerrain {
    /// See [`SineTerrain`].
    Sine(SineTerrain),
}

impl AnyTerrain {
    /// The terrain of a parameter set.
    pub fn of(params: &Parameters) -> Self {
        AnyTerrain::Sine(SineTerrain {
            amplitude_m: params.terrain.amplitude_m,
            omega_rad_s: params.terrain.omega_rad_s,
        })
    }
}

impl Terrain for AnyTerrain {
    #[inline]
    fn road(&self, t_s: f64) -> RoadInput {
        match self {
            AnyTerrain::Sine(s) => s.road(t_s),
        }
    }

    fn driving_frequency_rad_s(&self) -> Option<f64> {
        match self {
            AnyTerrain::Sine(s) => s.driving_frequency_rad_s(),
        }
    }

    fn next_breakpoint_s(&self, t_s: f64) -> Option<f64> {
        match self {
            AnyTerrain::Sine(s) => s.next_breakpoint_s(t_s),
        }
    }
}
