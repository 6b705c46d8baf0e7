//! Orifice control laws, behind the [`ControlLaw`] trait (MODEL.md "Terrain and control"),
//! one file per law:
//!
//! - [`passive`]: the orifice fixed at one diameter;
//! - [`position`]: law 1, closed above equilibrium;
//! - [`approach`]: law 2, closed moving away from equilibrium;
//! - [`cutoff`]: law 2 with its cut-off on an input without a driving frequency,
//!   on the body frequency [`frequency_estimate`] follows online.
//!
//! A law sets the orifice diameter from the state *at every evaluation of the
//! derivative*, on that evaluation's (stage) state, as the thesis program does;
//! a law that declares its switching functions is switched exactly at their
//! located sign changes by the adaptive driver. [`AnyLaw`] is the registry: the
//! law a parameter set names ([`crate::params::LawKind`]).

mod approach;
pub mod cutoff;
pub mod frequency_estimate;
mod passive;
mod position;

pub use approach::Approach;
pub use cutoff::ApproachCutoff;
pub use frequency_estimate::ZeroCrossingFrequency;
pub use passive::Passive;
pub use position::Position;

use crate::params::{LawKind, Parameters};
use crate::physics::State;

/// What a control law may look at.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControlInput {
    /// Time (s).
    pub t_s: f64,
    /// Sprung-mass displacement from equilibrium x_s (m, up +).
    pub sprung_displacement_m: f64,
    /// Sprung-mass velocity v_s (m/s).
    pub sprung_velocity_m_s: f64,
    /// Tire-mass displacement x_t (m).
    pub tire_displacement_m: f64,
    /// Tire-mass velocity v_t (m/s).
    pub tire_velocity_m_s: f64,
}

/// The most switching functions a law may declare.
pub const MAX_SWITCHING_FUNCTIONS: usize = 4;

impl ControlInput {
    /// What the law sees of a quarter-car state at time `t_s`.
    #[inline]
    pub fn of_state(t_s: f64, y: &State) -> Self {
        Self {
            t_s,
            sprung_displacement_m: y.sprung_displacement_m(),
            sprung_velocity_m_s: y.sprung_velocity_m_s(),
            tire_displacement_m: y.tire_displacement_m(),
            tire_velocity_m_s: y.tire_velocity_m_s(),
        }
    }
}

/// An orifice control law. One required method.
///
/// A law that also declares its switching functions gets exact switching from the
/// adaptive integrator: the diameter it returns must stay constant while no
/// declared `g` changes side (`g > 0` against `g ≤ 0`); the integrator then locates
/// each sign change on the dense output and switches the orifice there, instead of
/// letting the law flip from stage to stage inside a step.
pub trait ControlLaw {
    /// The orifice diameter (m) for this state; 0 closes it.
    fn orifice_diameter_m(&self, s: &ControlInput) -> f64;

    /// Writes the law's switching functions at this state into `g` and returns how
    /// many there are. The default declares none (a law whose diameter never jumps).
    fn switching_functions(
        &self,
        _s: &ControlInput,
        _g: &mut [f64; MAX_SWITCHING_FUNCTIONS],
    ) -> usize {
        0
    }

    /// Shows a law with memory (an online estimate) the state at each accepted
    /// point of a run: every step's end and every located event, before the mode is
    /// re-chosen there. What it learns may change its diameter only where one of its
    /// declared switching functions changes sign. The default keeps no memory.
    fn observe(&mut self, _s: &ControlInput) {}
}

/// The law a parameter set names, chosen at run time; enum dispatch keeps the inner loop direct.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AnyLaw {
    /// See [`Passive`].
    Passive(Passive),
    /// See [`Position`].
    Position(Position),
    /// See [`Approach`].
    Approach(Approach),
    /// See [`ApproachCutoff`].
    ApproachCutoff(ApproachCutoff),
}

impl AnyLaw {
    /// The law a parameter set names, for a run driven at `driving_rad_s` (the
    /// terrain's driving frequency, if it has one).
    pub fn of(params: &Parameters, driving_rad_s: Option<f64>) -> Self {
        Self::new(
            params.control.law,
            params.orifice.open_diameter_m,
            params.control.cutoff_rad_s,
            driving_rad_s,
        )
    }

    /// The law `kind` with orifice open at `open_diameter_m`, for a run driven at
    /// `driving_rad_s`. On a periodic input the cut-off law is resolved here, once:
    /// law 2 at or below `cutoff_rad_s`, passive-open above it (the conclusions:
    /// "terminate the control above about 1.5 Hz"); without a driving frequency it
    /// decides on an online estimate of the body's frequency ([`ApproachCutoff`]).
    pub fn new(
        kind: LawKind,
        open_diameter_m: f64,
        cutoff_rad_s: f64,
        driving_rad_s: Option<f64>,
    ) -> Self {
        match kind {
            LawKind::Passive => AnyLaw::Passive(Passive {
                diameter_m: open_diameter_m,
            }),
            LawKind::Position => AnyLaw::Position(Position { open_diameter_m }),
            LawKind::Approach => AnyLaw::Approach(Approach { open_diameter_m }),
            LawKind::ApproachCutoff => match driving_rad_s {
                Some(w) if w > cutoff_rad_s => AnyLaw::Passive(Passive {
                    diameter_m: open_diameter_m,
                }),
                Some(_) => AnyLaw::Approach(Approach { open_diameter_m }),
                None => AnyLaw::ApproachCutoff(ApproachCutoff::new(open_diameter_m, cutoff_rad_s)),
            },
        }
    }
}

impl ControlLaw for AnyLaw {
    #[inline]
    fn orifice_diameter_m(&self, s: &ControlInput) -> f64 {
        match self {
            AnyLaw::Passive(l) => l.orifice_diameter_m(s),
            AnyLaw::Position(l) => l.orifice_diameter_m(s),
            AnyLaw::Approach(l) => l.orifice_diameter_m(s),
            AnyLaw::ApproachCutoff(l) => l.orifice_diameter_m(s),
        }
    }

    #[inline]
    fn switching_functions(
        &self,
        s: &ControlInput,
        g: &mut [f64; MAX_SWITCHING_FUNCTIONS],
    ) -> usize {
        match self {
            AnyLaw::Passive(l) => l.switching_functions(s, g),
            AnyLaw::Position(l) => l.switching_functions(s, g),
            AnyLaw::Approach(l) => l.switching_functions(s, g),
            AnyLaw::ApproachCutoff(l) => l.switching_functions(s, g),
        }
    }

    #[inline]
    fn observe(&mut self, s: &ControlInput) {
        if let AnyLaw::ApproachCutoff(l) = self {
            l.observe(s);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(x: f64, v: f64) -> ControlInput {
        ControlInput {
            t_s: 0.0,
            sprung_displacement_m: x,
            sprung_velocity_m_s: v,
            tire_displacement_m: 0.0,
            tire_velocity_m_s: 0.0,
        }
    }

    #[test]
    fn laws_switch_where_the_thesis_says() {
        let d = 0.0127;
        let l1 = Position { open_diameter_m: d };
        assert_eq!(l1.orifice_diameter_m(&at(0.01, 0.0)), 0.0);
        assert_eq!(l1.orifice_diameter_m(&at(0.0, 0.0)), d);
        assert_eq!(l1.orifice_diameter_m(&at(-0.01, 0.0)), d);
        let l2 = Approach { open_diameter_m: d };
        assert_eq!(l2.orifice_diameter_m(&at(0.01, 0.1)), 0.0);
        assert_eq!(l2.orifice_diameter_m(&at(-0.01, -0.1)), 0.0);
        assert_eq!(l2.orifice_diameter_m(&at(0.01, -0.1)), d);
        assert_eq!(l2.orifice_diameter_m(&at(-0.01, 0.1)), d);
    }

    #[test]
    fn cutoff_is_passive_open_above_the_cutoff() {
        let d = 0.0127;
        let above = AnyLaw::new(LawKind::ApproachCutoff, d, 9.5, Some(12.0));
        assert_eq!(above.orifice_diameter_m(&at(0.01, 0.1)), d);
        let below = AnyLaw::new(LawKind::ApproachCutoff, d, 9.5, Some(6.0));
        assert_eq!(below.orifice_diameter_m(&at(0.01, 0.1)), 0.0);
    }
}
