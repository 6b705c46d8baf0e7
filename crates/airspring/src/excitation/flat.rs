//! Level ground: no input at all (impulse tests, static equilibrium).

use super::{RoadInput, Terrain};

/// No road input.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FlatTerrain;

impl Terrain for FlatTerrain {
    fn road(&self, _t_s: f64) -> RoadInput {
        RoadInput::default()
    }
}
