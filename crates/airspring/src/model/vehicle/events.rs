//! The vehicle's modes and their switching: each corner's law's functions and its
//! stops', every one with a typed event naming its corner, so a switch is applied
//! to the corner it belongs to by its name, not by an offset into one list.

use super::state::VehicleVector;
use super::{VehicleCar, MAX_CORNERS};
use crate::control::{ControlLaw, MAX_SWITCHING_FUNCTIONS};
use crate::excitation::TwoTrackTerrain;
use crate::model::corner::CornerEvent;
use crate::params::CornerPosition;
use crate::physics::FlowModel;

/// The most switching functions a vehicle has: each corner's law's and its two stops'.
pub const VEHICLE_MAX_EVENTS: usize = MAX_CORNERS * (MAX_SWITCHING_FUNCTIONS + 2);

/// Which switching function of which corner changed sign.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VehicleEvent {
    /// One of the corner's law's functions: its orifice is re-decided.
    Law(CornerPosition),
    /// One of the corner's own (its stops).
    Corner(CornerPosition, CornerEvent),
}

impl VehicleEvent {
    /// The corner it belongs to.
    pub fn corner(self) -> CornerPosition {
        match self {
            VehicleEvent::Law(c) | VehicleEvent::Corner(c, _) => c,
        }
    }
}

impl<C: ControlLaw, T: TwoTrackTerrain, F: FlowModel> VehicleCar<C, T, F> {
    /// Chooses every corner's mode at the start of a run.
    pub fn choose_initial_mode(&mut self, t: f64, y: &VehicleVector) {
        for c in &mut self.corners {
            c.diameter_m = c.law_diameter_m(t, y);
            c.contact = c.corner.stops_at(c.height_m(y));
        }
    }

    /// Every corner's orifice open at its law's open diameter (`true`) or closed, and
    /// its stops as `y` has them: the mode an analysis linearises in.
    pub fn set_orifices(&mut self, open: bool, y: &VehicleVector) {
        for c in &mut self.corners {
            c.diameter_m = if open { c.open_diameter_m } else { 0.0 };
            c.contact = c.corner.stops_at(c.height_m(y));
        }
    }

    /// The switching functions at `(t, y)` into `g`, each one's event into `events`;
    /// returns how many.
    pub fn switching(
        &self,
        t: f64,
        y: &VehicleVector,
        g: &mut [f64; VEHICLE_MAX_EVENTS],
        events: &mut [VehicleEvent; VEHICLE_MAX_EVENTS],
    ) -> usize {
        let mut n = 0;
        for c in &self.corners {
            let local = c.gather(y);
            let mut gl = [0.0; MAX_SWITCHING_FUNCTIONS];
            let m = c.law.switching_functions(&c.sensed(t, y, &local), &mut gl);
            g[n..n + m].copy_from_slice(&gl[..m]);
            events[n..n + m].fill(VehicleEvent::Law(c.position));
            n += m;
            let m = c.corner.switching(c.height_m(y), &mut g[n..]);
            for k in 0..m {
                events[n + k] = VehicleEvent::Corner(c.position, c.corner.event(k));
            }
            n += m;
        }
        n
    }

    /// Switches the mode at `event` on its far side `(t, y)`: the corner's law re-decides
    /// its orifice (closing stops a pipe's column), or its stop's contact toggles.
    pub fn switch_at_event(&mut self, t: f64, y: &mut VehicleVector, event: VehicleEvent) {
        let Some(c) = self
            .corners
            .iter_mut()
            .find(|c| c.position == event.corner())
        else {
            return;
        };
        match event {
            VehicleEvent::Corner(_, e) => c.corner.switch(&mut c.contact, e),
            VehicleEvent::Law(_) => {
                let d = c.law_diameter_m(t, y);
                if d == 0.0 {
                    let mut local = c.gather(y);
                    c.corner.close(&mut local);
                    c.scatter(&local, y);
                }
                c.diameter_m = d;
            }
        }
    }
}
