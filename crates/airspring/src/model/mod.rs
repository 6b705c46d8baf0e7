//! What the car *is* as a dynamical system, with no driving loop in it:
//!
//! - [`stagewise`]: law and dead band decided at every evaluation, with the
//!   thesis's pressure lag (what the fixed-step integrators run);
//! - [`hybrid`]: a switched system of discrete modes, their switching functions
//!   and the sliding motion on the dead band (what the adaptive driver runs).

pub mod hybrid;
pub mod stagewise;

pub use hybrid::HybridCar;
pub use stagewise::StagewiseCar;
