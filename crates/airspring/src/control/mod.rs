//! Orifice control laws, behind the [`ControlLaw`] trait (MODEL.md "Terrain and control"),
//! one file per law:
//!
//! - [`Passive`]: the orifice fixed at one diameter;
//! - [`Position`]: law 1, closed above equilibrium;
//! - [`Approach`]: law 2, closed moving away from equilibrium;
//! - [`cutoff`]: law 2 with its cut-off on an input without a driving frequency,
//!   on the body frequency [`frequency_estimate`] follows online.
//! - [`ApproachRelative`]: law 2 on the height sensor (x_s − x_t and its rate);
//! - [`Skyhook`], [`Groundhook`], [`HybridHook`]: Karnopp's on–off laws and
//!   their weighted blend (MODEL.md "Skyhook, groundhook and their hybrid");
//! - [`ApproachAccel`]: law 2 on the body acceleration, integrated through a
//!   band-pass filter whose states are the model's ([`accel_filter`]).
//!
//! A law sets the orifice diameter from the state *at every evaluation of the
//! derivative*, on that evaluation's (stage) state, as the thesis program does;
//! a law that declares its switching functions is switched exactly at their
//! located sign changes by the adaptive driver. A switching law that also gives
//! its rule on the functions' sides can run with memory — hysteresis bands and a
//! minimum dwell time ([`memory`], MODEL.md "Hysteresis and dwell"). [`AnyLaw`] is
//! the registry: the law a parameter set names ([`crate::params::LawKind`]).

/// The [`ControlLaw`] of a [`ProductLaw`]: its two factors are its switching
/// functions, and the product's sign (or the factors' sides) closes the orifice.
macro_rules! product_law {
    ($ty:ty) => {
        impl $crate::control::ControlLaw for $ty {
            #[inline]
            fn orifice_diameter_m(&self, s: &$crate::control::ControlInput) -> f64 {
                let (a, b) = $crate::control::ProductLaw::factors(self, s);
                let closed = if <$ty as $crate::control::ProductLaw>::CLOSED_ON_POSITIVE {
                    a * b > 0.0
                } else {
                    a * b < 0.0
                };
                if closed {
                    0.0
                } else {
                    $crate::control::ProductLaw::open_diameter_m(self)
                }
            }

            fn switching_functions(
                &self,
                s: &$crate::control::ControlInput,
                g: &mut [f64; $crate::control::MAX_SWITCHING_FUNCTIONS],
            ) -> usize {
                (g[0], g[1]) = $crate::control::ProductLaw::factors(self, s);
                2
            }

            fn switching_quantities(
                &self,
                q: &mut [$crate::control::SwitchingQuantity;
                         $crate::control::MAX_SWITCHING_FUNCTIONS],
            ) {
                q[..2].copy_from_slice(&<$ty as $crate::control::ProductLaw>::QUANTITIES);
            }

            fn accelerometer_filter_rad_s(&self) -> Option<f64> {
                $crate::control::ProductLaw::accelerometer_filter_rad_s(self)
            }

            fn orifice_diameter_on_sides_m(&self, positive: &[bool]) -> Option<f64> {
                match positive {
                    [a, b] => {
                        let closed = if <$ty as $crate::control::ProductLaw>::CLOSED_ON_POSITIVE {
                            a == b
                        } else {
                            a != b
                        };
                        Some(if closed {
                            0.0
                        } else {
                            $crate::control::ProductLaw::open_diameter_m(self)
                        })
                    }
                    _ => None,
                }
            }
        }
    };
}

pub mod accel_filter;
mod approach;
mod approach_accel;
mod approach_relative;
pub mod cutoff;
pub mod frequency_estimate;
mod groundhook;
mod hybrid_hook;
pub mod memory;
mod passive;
mod position;
mod skyhook;

pub use accel_filter::AccelFilter;
pub use approach::Approach;
pub use approach_accel::ApproachAccel;
pub use approach_relative::ApproachRelative;
pub use cutoff::ApproachCutoff;
pub use frequency_estimate::ZeroCrossingFrequency;
pub use groundhook::Groundhook;
pub use hybrid_hook::HybridHook;
pub use memory::{LawMemory, SwitchingOptions};
pub use passive::Passive;
pub use position::Position;
pub use skyhook::Skyhook;

use crate::params::{CutoffSource, LawKind, Parameters};
use crate::physics::State;

/// What a control law may look at.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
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
    /// The body displacement x̂ estimated from its acceleration ([`AccelFilter`]; 0
    /// without one) (m).
    pub estimated_displacement_m: f64,
    /// The body velocity v̂ estimated from its acceleration (0 without a filter) (m/s).
    pub estimated_velocity_m_s: f64,
}

/// The most switching functions a law may declare.
pub const MAX_SWITCHING_FUNCTIONS: usize = 4;

/// What a switching function measures, so that a hysteresis band can be given in
/// its unit (`control.hysteresis_m`, `control.hysteresis_m_s`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SwitchingQuantity {
    /// A displacement (m): x_s, x_s − x_t.
    Displacement,
    /// A velocity (m/s): v_s, v_t, v_s − v_t.
    Velocity,
    /// Anything else: no band applies.
    #[default]
    Other,
}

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
            estimated_displacement_m: 0.0,
            estimated_velocity_m_s: 0.0,
        }
    }

    /// [`Self::of_state`] with the estimates of the accelerometer's filter, if the
    /// model has one.
    #[inline]
    pub fn sensed(t_s: f64, y: &State, filter: Option<&AccelFilter>) -> Self {
        let mut s = Self::of_state(t_s, y);
        if let Some(f) = filter {
            (s.estimated_displacement_m, s.estimated_velocity_m_s) = f.estimates(y);
        }
        s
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

    /// The corner (rad/s) of the accelerometer filter the law reads its estimates
    /// from, if it reads any ([`ControlInput::estimated_displacement_m`]); the model
    /// then carries the filter's states. The default reads none.
    fn accelerometer_filter_rad_s(&self) -> Option<f64> {
        None
    }

    /// What each declared switching function measures (for its hysteresis band).
    /// The default: [`SwitchingQuantity::Other`], no band.
    fn switching_quantities(&self, _q: &mut [SwitchingQuantity; MAX_SWITCHING_FUNCTIONS]) {}

    /// The law's rule on its switching functions: the diameter (m) when function `i`
    /// is held on the side `positive[i]` (`g_i > 0`). It must agree with
    /// [`Self::orifice_diameter_m`] wherever no `g_i` is 0. A law that gives it can
    /// run with memory ([`LawMemory`]: hysteresis, dwell); `None` (the default) runs
    /// it without.
    fn orifice_diameter_on_sides_m(&self, _positive: &[bool]) -> Option<f64> {
        None
    }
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
    /// See [`ApproachRelative`].
    ApproachRelative(ApproachRelative),
    /// See [`Skyhook`].
    Skyhook(Skyhook),
    /// See [`Groundhook`].
    Groundhook(Groundhook),
    /// See [`HybridHook`].
    HybridHook(HybridHook),
    /// See [`ApproachAccel`].
    ApproachAccel(ApproachAccel),
}

/// The shape most switching laws share (law 2, its height-sensor form, skyhook,
/// groundhook, their hybrid): two switching functions `g₁`, `g₂`, and the orifice
/// closed on the sign of their product. `product_law!(Type)` gives its
/// [`ControlLaw`]: `g₁ g₂` tested on the state, and on the sides the rule "closed
/// when both are on one side" (for a positive product; on opposite sides for a
/// negative one), which is the product's sign wherever neither is 0.
pub trait ProductLaw {
    /// What `g₁` and `g₂` measure.
    const QUANTITIES: [SwitchingQuantity; 2];
    /// Closed when `g₁ g₂ > 0` (`true`) or when `g₁ g₂ < 0` (`false`).
    const CLOSED_ON_POSITIVE: bool;
    /// `(g₁, g₂)` at `s`.
    fn factors(&self, s: &ControlInput) -> (f64, f64);
    /// The diameter when open (m).
    fn open_diameter_m(&self) -> f64;
    /// The accelerometer filter's corner, for a law on its estimates
    /// ([`ControlLaw::accelerometer_filter_rad_s`]).
    fn accelerometer_filter_rad_s(&self) -> Option<f64> {
        None
    }
}

/// The law a cut-off law runs at `driving_rad_s`: law 2 at or below `cutoff_rad_s`,
/// passive-open above it (the conclusions: "terminate the control above about
/// 1.5 Hz"); without a driving frequency it stays itself, the law that decides on an
/// online estimate ([`ApproachCutoff`]); every other law is itself. [`AnyLaw::new`]
/// resolves through this, once.
pub fn resolve_cutoff(kind: LawKind, cutoff_rad_s: f64, driving_rad_s: Option<f64>) -> LawKind {
    match (kind, driving_rad_s) {
        (LawKind::ApproachCutoff, Some(w)) if w > cutoff_rad_s => LawKind::Passive,
        (LawKind::ApproachCutoff, Some(_)) => LawKind::Approach,
        // Without a driving frequency: law 2 with the cut-off on an online estimate.
        (k, _) => k,
    }
}

impl AnyLaw {
    /// The law a parameter set names, for a run driven at `driving_rad_s` (the
    /// terrain's driving frequency, if it has one).
    ///
    /// With `control.cutoff_source = "online"` the cut-off law decides on the
    /// online estimate whatever the input ([`ApproachCutoff`]).
    pub fn of(params: &Parameters, driving_rad_s: Option<f64>) -> Self {
        let driving = match params.control.cutoff_source {
            CutoffSource::Fixed => driving_rad_s,
            CutoffSource::Online => None,
        };
        let mut law = Self::new(
            params.control.law,
            params.orifice.open_diameter_m,
            params.control.cutoff_rad_s,
            driving,
        );
        match &mut law {
            AnyLaw::HybridHook(h) => h.skyhook_weight = params.control.hybrid_weight,
            AnyLaw::ApproachAccel(a) => a.filter_corner_rad_s = params.control.accel_filter_rad_s,
            _ => {}
        }
        law
    }

    /// The law `kind` with orifice open at `open_diameter_m`, for a run driven at
    /// `driving_rad_s`. The cut-off law is resolved here, once ([`resolve_cutoff`]):
    /// on a periodic input to law 2 or the open orifice; without a driving frequency
    /// it decides on an online estimate of the body's frequency ([`ApproachCutoff`]).
    /// The hybrid law gets the default weight ([`HybridHook::DEFAULT_SKYHOOK_WEIGHT`])
    /// and the accelerometer law the default filter
    /// ([`crate::params::DEFAULT_ACCEL_FILTER_RAD_S`]); [`Self::of`] gives them the
    /// parameter set's.
    pub fn new(
        kind: LawKind,
        open_diameter_m: f64,
        cutoff_rad_s: f64,
        driving_rad_s: Option<f64>,
    ) -> Self {
        match resolve_cutoff(kind, cutoff_rad_s, driving_rad_s) {
            LawKind::Passive => AnyLaw::Passive(Passive {
                diameter_m: open_diameter_m,
            }),
            LawKind::Position => AnyLaw::Position(Position { open_diameter_m }),
            LawKind::Approach => AnyLaw::Approach(Approach { open_diameter_m }),
            LawKind::ApproachCutoff => {
                AnyLaw::ApproachCutoff(ApproachCutoff::new(open_diameter_m, cutoff_rad_s))
            }
            LawKind::ApproachRelative => {
                AnyLaw::ApproachRelative(ApproachRelative { open_diameter_m })
            }
            LawKind::Skyhook => AnyLaw::Skyhook(Skyhook { open_diameter_m }),
            LawKind::Groundhook => AnyLaw::Groundhook(Groundhook { open_diameter_m }),
            LawKind::HybridHook => AnyLaw::HybridHook(HybridHook {
                open_diameter_m,
                skyhook_weight: HybridHook::DEFAULT_SKYHOOK_WEIGHT,
            }),
            LawKind::ApproachAccel => AnyLaw::ApproachAccel(ApproachAccel {
                open_diameter_m,
                filter_corner_rad_s: crate::params::DEFAULT_ACCEL_FILTER_RAD_S,
            }),
        }
    }
}

/// `$l.$call` on whichever law an [`AnyLaw`] holds.
macro_rules! each_law {
    ($self:expr, $l:ident => $call:expr) => {
        match $self {
            AnyLaw::Passive($l) => $call,
            AnyLaw::Position($l) => $call,
            AnyLaw::Approach($l) => $call,
            AnyLaw::ApproachRelative($l) => $call,
            AnyLaw::Skyhook($l) => $call,
            AnyLaw::Groundhook($l) => $call,
            AnyLaw::HybridHook($l) => $call,
            AnyLaw::ApproachCutoff($l) => $call,
            AnyLaw::ApproachAccel($l) => $call,
        }
    };
}

impl ControlLaw for AnyLaw {
    #[inline]
    fn orifice_diameter_m(&self, s: &ControlInput) -> f64 {
        each_law!(self, l => l.orifice_diameter_m(s))
    }

    #[inline]
    fn switching_functions(
        &self,
        s: &ControlInput,
        g: &mut [f64; MAX_SWITCHING_FUNCTIONS],
    ) -> usize {
        each_law!(self, l => l.switching_functions(s, g))
    }

    fn switching_quantities(&self, q: &mut [SwitchingQuantity; MAX_SWITCHING_FUNCTIONS]) {
        each_law!(self, l => l.switching_quantities(q))
    }

    fn accelerometer_filter_rad_s(&self) -> Option<f64> {
        each_law!(self, l => ControlLaw::accelerometer_filter_rad_s(l))
    }

    #[inline]
    fn orifice_diameter_on_sides_m(&self, positive: &[bool]) -> Option<f64> {
        each_law!(self, l => l.orifice_diameter_on_sides_m(positive))
    }

    /// Every law's own (most keep no memory): a new variant must be added to
    /// `each_law!`, so a learning law cannot silently observe nothing.
    #[inline]
    fn observe(&mut self, s: &ControlInput) {
        each_law!(self, l => l.observe(s))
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
            ..ControlInput::default()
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

    #[test]
    fn every_law_observes_through_any_law() {
        // The learning law learns through the registry; the memoryless ones stay as built.
        let s = |t: f64| ControlInput {
            t_s: t,
            sprung_displacement_m: (4.0 * t).sin(),
            ..ControlInput::default()
        };
        for &kind in LawKind::ALL {
            let mut law = AnyLaw::new(kind, 0.0127, 9.5, None);
            let built = law;
            for i in 0..2000 {
                law.observe(&s(i as f64 * 1e-2));
            }
            match law {
                AnyLaw::ApproachCutoff(l) => {
                    let w = l.estimator.estimate_rad_s().expect("an estimate");
                    assert!((w - 4.0).abs() < 0.1, "{w}");
                }
                other => assert_eq!(other, built, "{kind:?}"),
            }
        }
    }
}
