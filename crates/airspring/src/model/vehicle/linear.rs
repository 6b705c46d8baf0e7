//! The vehicle linearised about a state: its Jacobian by central differences, for
//! the modal analysis (`analysis::modes`).

use nalgebra::DMatrix;

use super::rhs::CornerReading;
use super::state::{VehicleVector, HEAVE, HEAVE_RATE, PITCH, PITCH_RATE, ROLL, ROLL_RATE};
use super::{VehicleCar, MAX_CORNERS};
use crate::control::ControlLaw;
use crate::error::SimError;
use crate::excitation::TwoTrackTerrain;
use crate::params::Coordinate;
use crate::physics::FlowModel;

/// Relative step of the central differences: near the cube root of the rounding
/// error, where truncation (∝ h²) and rounding (∝ ε/h) balance.
const RELATIVE_STEP: f64 = 1e-6;

/// A slot's scale below which its step does not shrink (its unit's: m, rad, m/s, kg…);
/// a slot at 0 (a displacement at equilibrium, a column at rest) is stepped by
/// `RELATIVE_STEP` of it.
const SCALE_FLOOR: f64 = 1e-2;

/// The Jacobian and each mechanical coordinate's displacement index in it.
pub type StateMatrix = (DMatrix<f64>, Vec<(Coordinate, usize)>);

impl<C: ControlLaw, T: TwoTrackTerrain, F: FlowModel> VehicleCar<C, T, F> {
    /// The Jacobian `∂f/∂y` at `y0` (at `t = 0`, in the current mode: set the orifices
    /// with [`Self::set_orifices`]) by central differences, each slot stepped by
    /// `1e-6 · max(|y0_i|, 1e-2)` in its own unit.
    ///
    /// Its rows and columns are the mechanical displacements first (heave, pitch,
    /// roll as the kind has them, then each wheel), then their velocities in the same
    /// order, then the corners' air slots. The list names each coordinate with its
    /// displacement's index `i`; its velocity's is `i + n`, n the coordinates' count.
    pub fn state_matrix(&self, y0: &VehicleVector) -> Result<StateMatrix, SimError> {
        let mut coordinates = vec![(Coordinate::Heave, HEAVE, HEAVE_RATE)];
        if self.pitches {
            coordinates.push((Coordinate::Pitch, PITCH, PITCH_RATE));
        }
        if self.rolls {
            coordinates.push((Coordinate::Roll, ROLL, ROLL_RATE));
        }
        for c in &self.corners {
            coordinates.push((
                Coordinate::Wheel(c.position),
                c.wheel_slot,
                c.wheel_slot + 1,
            ));
        }
        let mut slots: Vec<usize> = coordinates.iter().map(|c| c.1).collect();
        slots.extend(coordinates.iter().map(|c| c.2));
        for c in &self.corners {
            slots.extend(c.air_slot..c.air_slot + c.air_len);
        }
        let n = slots.len();
        let mut jacobian = DMatrix::zeros(n, n);
        let mut readings = [CornerReading::default(); MAX_CORNERS];
        let (mut plus, mut minus) = (
            [0.0; super::VEHICLE_CAPACITY],
            [0.0; super::VEHICLE_CAPACITY],
        );
        for (col, &j) in slots.iter().enumerate() {
            let h = RELATIVE_STEP * y0[j].abs().max(SCALE_FLOOR);
            let (mut yp, mut ym) = (*y0, *y0);
            yp[j] += h;
            ym[j] -= h;
            self.evaluate(0.0, &yp, &mut plus, &mut readings)?;
            self.evaluate(0.0, &ym, &mut minus, &mut readings)?;
            for (row, &i) in slots.iter().enumerate() {
                jacobian[(row, col)] = (plus[i] - minus[i]) / (yp[j] - ym[j]);
            }
        }
        let named = coordinates
            .iter()
            .enumerate()
            .map(|(i, c)| (c.0, i))
            .collect();
        Ok((jacobian, named))
    }
}
