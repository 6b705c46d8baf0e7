//! What the car is as a dynamical system, with no driving loop in it:
//!
//! - [`stagewise`]: law and dead band decided at every evaluation, with the
//!   thesis's pressure lag (what the fixed-step integrators run);
//! - [`hybrid`]: a switched system of discrete modes, their switching functions
//!   and the sliding motion on the dead band (what the adaptive driver runs);
//! - [`network`]: the car on the air network (pipe, gas temperatures), a switched
//!   system of the law's modes, for the adaptive driver;
//! - [`rig`]: the spring alone, driven in displacement on a test rig;
//! - [`corner`]: the air-spring corner the network car and the rig are built from,
//!   and the discrete elements (memory, valve, levelling) of the two-volume cars;
//! - [`vehicle`]: half and full cars, a rigid body on several corners.
//!
//! [`HybridSystem`] is what the adaptive driver needs of a switched system.

pub mod corner;
pub mod hybrid;
pub mod network;
pub mod rig;
pub mod saltation;
pub mod stagewise;
pub mod vehicle;

pub use hybrid::HybridCar;
pub use network::NetworkCar;
pub use stagewise::StagewiseCar;

use crate::error::SimError;
use crate::excitation::Terrain;
use crate::integrators::{OdeSystem, StepControl};
use crate::params::Parameters;
use crate::physics::{Evaluation, State, StateLayout, STATE_CAPACITY};
use hybrid::{Switched, MAX_EVENTS};

/// A switched system the adaptive driver ([`crate::run::AdaptiveRun`]) integrates:
/// its right-hand side in the current mode (the [`OdeSystem`]), its switching
/// functions, and the switch at a located event.
pub trait HybridSystem: OdeSystem<STATE_CAPACITY> {
    /// The road it runs on.
    type Road: Terrain;

    /// The road.
    fn terrain(&self) -> &Self::Road;

    /// Its state's slots.
    fn layout(&self) -> &StateLayout;

    /// Right-hand-side evaluations so far.
    fn evaluations(&self) -> u64;

    /// The state a run of `p` starts from.
    fn initial_state(&self, p: &Parameters) -> State;

    /// Chooses the mode at the start of a run.
    fn choose_initial_mode(&mut self, t: f64, y: &State);

    /// The switching functions of the current mode at `(t, y)` and the side (`g > 0`)
    /// each is on while the mode holds (`None`: the side at the step start); returns
    /// how many belong to the control law and how many there are.
    fn switching(
        &self,
        t: f64,
        y: &State,
        g: &mut [f64; MAX_EVENTS],
        side: &mut [Option<bool>; MAX_EVENTS],
    ) -> Result<(usize, usize), SimError>;

    /// How far past zero function `index` must be for its sign change to count.
    fn margin(
        &self,
        index: usize,
        n_law: usize,
        g: &[f64; MAX_EVENTS],
        y: &State,
        control: &StepControl,
    ) -> f64;

    /// Switches the mode at an event on the far side `(t, y)` of function `index`.
    fn switch_at_event(
        &mut self,
        t: f64,
        y: &mut State,
        index: usize,
        n_law: usize,
    ) -> Result<Switched, SimError>;

    /// After an accepted step, puts algebraic parts of the state back on their constraint.
    fn project(&self, y: &mut State);

    /// The right-hand side in the current mode, without counting it.
    fn evaluate(&self, t: f64, y: &State, out: &mut State) -> Result<Evaluation, SimError>;

    /// Whether the spring lies outside its stroke.
    fn outside_stroke(&self, y: &State) -> bool;

    /// The relative change of the total air, recomputed from the gas law.
    fn air_mass_drift_rel(&self, y: &State) -> f64;

    /// The terrain's breakpoint the current step ends at (∞: none), for a road whose
    /// evaluations there must see its left limit.
    fn set_breakpoint(&mut self, _t: f64) {}

    /// Whether a unilateral tire's contact is among the switching functions (the
    /// driver then scans a step at more points).
    fn unilateral(&self) -> bool {
        false
    }

    /// After an accepted step (or event) ending at `(t, y)`: what a law with memory learns.
    fn accept_step(&mut self, _t: f64, _y: &State) {}

    /// The air a levelling valve added and vented, and the balance, at `y` (`None`:
    /// no levelling, the air is conserved).
    fn air_ledger(&self, _y: &State) -> Option<crate::physics::AirLedger> {
        None
    }

    /// The levelling valve's row at `y`, for a recorder (`None`: no levelling).
    fn levelling_reading(&self, _y: &State) -> Option<crate::physics::LevellingReading> {
        None
    }

    /// At a terrain breakpoint: whether a unilateral tire's contact changed there.
    fn recheck_contact(&mut self, _t: f64, _y: &State) -> Option<hybrid::ContactEvent> {
        None
    }
}
