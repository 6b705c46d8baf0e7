//! What both drivers check after every step, once: a finite state, no runaway
//! displacement, the stroke, and the air balance.

use crate::error::SimError;
use crate::physics::{QuarterCar, State, StateLayout};

/// A displacement beyond this is no motion of a quarter car but an unstable
/// integration (the stroke is a few tenths of a metre).
pub const DIVERGENCE_LIMIT_M: f64 = 1e3;

/// Fails with the time and the quantity if a used slot of `y` is not finite.
#[inline]
pub fn check_finite(layout: &StateLayout, t: f64, y: &State) -> Result<(), SimError> {
    match layout.first_non_finite(y) {
        Some((quantity, value)) => Err(SimError::NonFinite {
            time_s: t,
            quantity,
            value,
        }),
        None => Ok(()),
    }
}

/// Fails with the time and the quantity if a displacement ran away.
#[inline]
pub fn check_divergence(t: f64, y: &State) -> Result<(), SimError> {
    for (quantity, value) in [
        ("sprung displacement (m)", y.sprung_displacement_m()),
        ("tire displacement (m)", y.tire_displacement_m()),
    ] {
        if value.abs() > DIVERGENCE_LIMIT_M {
            return Err(SimError::Diverged {
                time_s: t,
                quantity,
                value,
                limit: DIVERGENCE_LIMIT_M,
            });
        }
    }
    Ok(())
}

/// The first time the spring was seen outside the volume law's stroke.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StrokeWatch {
    /// When, if it was.
    pub exceeded_at_s: Option<f64>,
}

impl StrokeWatch {
    /// Looks at the state at `t`.
    #[inline]
    pub fn observe(&mut self, car: &QuarterCar, t: f64, y: &State) {
        self.observe_outside(t, car.outside_stroke(y));
    }

    /// Notes whether the spring was outside the stroke at `t`.
    #[inline]
    pub fn observe_outside(&mut self, t: f64, outside: bool) {
        if self.exceeded_at_s.is_none() && outside {
            self.exceeded_at_s = Some(t);
        }
    }
}

/// The largest relative change of the total air mass seen, recomputed from the
/// two pressures through the gas law (an independent check of conservation:
/// the model holds the accumulator's air as the rest of a fixed total).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AirDrift {
    /// Signed relative drift of largest magnitude so far.
    pub largest_rel: f64,
}

impl AirDrift {
    /// Looks at the state.
    pub fn observe(&mut self, car: &QuarterCar, y: &State) {
        let air = crate::physics::TwoVolume::of_car(car, ());
        self.observe_drift(air.air_mass_drift_rel(y, car.height_m(y)));
    }

    /// Notes a relative drift.
    pub fn observe_drift(&mut self, drift: f64) {
        if drift.abs() > self.largest_rel.abs() {
            self.largest_rel = drift;
        }
    }
}
