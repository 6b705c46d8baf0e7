//! Measurements of a run, fed its samples as it goes: leaves that observe and
//! import nothing above them.
//!
//! - [`transmissibility`]: the thesis program's own measurement (listing `compt`);
//! - [`steady_state`]: the steady cycle of a periodic response, on exact extremes;
//! - [`crossings`]: response frequencies from located upward zero crossings;
//! - [`spectrum`]: the dominant frequency of a sampled signal;
//! - [`settled`]: a sweep point's settled sprung response and its dominant frequency;
//! - [`welch`]: Welch spectra, H1 frequency responses and coherence (rustfft).
//! - [`iso2631`]: the ISO 2631-1 weightings (Wk, Wd, Wc, We), analog and digital,
//!   the comfort axes' factors and the point vibration total value;
//! - [`seat`]: a seat point on a rigid body (heave, pitch, roll) and its weighting.

pub mod crossings;
pub mod iso2631;
pub mod seat;
pub mod settled;
pub mod spectrum;
pub mod steady_state;
pub mod transmissibility;
pub mod welch;

pub use crossings::Crossings;
pub use iso2631::{
    AxisVibration, ComfortAxis, PointVibration, Weighting, WeightingFilter, WeightingParameters,
};
pub use seat::{BodyAcceleration, SeatPoint, SeatRms, SeatWeighted, SeatWeighting};
pub use steady_state::{CycleDetector, SpanExtremes, SteadyState};
pub use transmissibility::{Measurement, ThesisMeasurement, Window};
