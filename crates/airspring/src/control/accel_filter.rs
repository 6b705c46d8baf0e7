//! The body accelerometer's band-pass integration (MODEL.md "Law 2 on the
//! accelerometer"): what a car can measure of the body's absolute motion is its
//! acceleration; law 2 needs its displacement and velocity, so the signal is
//! integrated twice, through integrators that forget slowly (a high-pass at the
//! corner ω_f) so that a sensor offset or drift does not wind them up:
//!
//! ```text
//! u̇₁ = a_s − ω_f u₁                 u₁ = a_s/(s + ω_f)
//! u̇₂ = u₁ − ω_f u₂                  u₂ = a_s/(s + ω_f)²
//! v̂  = u₁ − ω_f u₂                  v̂ = a_s · s/(s + ω_f)²   = v_s · s²/(s + ω_f)²
//! u̇₃ = v̂ − ω_f u₃,   x̂ = u₃          x̂ = a_s · s/(s + ω_f)³   = x_s · s³/(s + ω_f)³
//! ```
//!
//! Both estimates are band-passes of the acceleration (a zero at DC, falling as 1/s
//! and 1/s² above ω_f), and high-passes of the true velocity and displacement: above
//! the corner they are v_s and x_s with a phase lead of `2 atan(ω_f/ω)` and
//! `3 atan(ω_f/ω)` and a gain `(1 + ω_f²/ω²)^(−1)` and `^(−3/2)`. The three filter
//! states are states of the model (slots from [`StateLayout::allocate`]), integrated
//! with the car, so the adaptive driver sees them on its dense output and locates the
//! law's switches on them exactly. At the static state the acceleration is 0 and the
//! filter is at rest (a constant offset of the sensor — its reading of g — would give
//! the same estimates once its own transient has gone, by the zero at DC).

use crate::physics::state::LayoutFull;
use crate::physics::{State, StateLayout, CORE_DIM};

/// The names (with units) of the filter's three states.
pub const FILTER_STATES: [&str; 3] = [
    "accelerometer filter u1 (m/s)",
    "accelerometer filter u2 (m)",
    "estimated body displacement (m)",
];

/// The band-pass integration of the body acceleration, and where its states live.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AccelFilter {
    /// The corner ω_f (rad/s).
    pub corner_rad_s: f64,
    slot: usize,
}

impl AccelFilter {
    /// The filter with corner `corner_rad_s`, its states in the next three slots of
    /// `layout`.
    pub fn allocate(corner_rad_s: f64, layout: &mut StateLayout) -> Result<Self, LayoutFull> {
        Ok(Self {
            corner_rad_s,
            slot: layout.allocate(&FILTER_STATES)?,
        })
    }

    /// The filter on the thesis's two volumes: its states right after the core five.
    pub fn after_core(corner_rad_s: f64, layout: &mut StateLayout) -> Self {
        debug_assert_eq!(layout.dimension(), CORE_DIM);
        match Self::allocate(corner_rad_s, layout) {
            Ok(f) => f,
            // The core five and three more always fit the state's 16 slots.
            Err(_) => Self {
                corner_rad_s,
                slot: CORE_DIM,
            },
        }
    }

    /// The first of its slots.
    pub fn slot(&self) -> usize {
        self.slot
    }

    /// Writes the filter's rates into `out` for the state `y` and the body
    /// acceleration `accel_m_s2` (the derivative's a_s). Pure; allocates nothing.
    #[inline]
    pub fn rates(&self, y: &State, accel_m_s2: f64, out: &mut State) {
        let w = self.corner_rad_s;
        let i = self.slot;
        let (u1, u2, u3) = (y.0[i], y.0[i + 1], y.0[i + 2]);
        let v = u1 - w * u2;
        out.0[i] = accel_m_s2 - w * u1;
        out.0[i + 1] = u1 - w * u2;
        out.0[i + 2] = v - w * u3;
    }

    /// The estimates `(x̂, v̂)` (m, m/s) a state holds.
    #[inline]
    pub fn estimates(&self, y: &State) -> (f64, f64) {
        let i = self.slot;
        (y.0[i + 2], y.0[i] - self.corner_rad_s * y.0[i + 1])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// On a steady sine of the body, the estimates are the filter's frequency response
    /// times the true motion (the RK4 integration of the three states, after their
    /// transient, against `s²/(s + ω_f)²` and `s³/(s + ω_f)³` at s = iω).
    #[test]
    fn the_estimates_are_the_band_pass_responses() {
        let (w, wf) = (6.0, 0.5);
        let mut layout = StateLayout::core();
        let f = AccelFilter::after_core(wf, &mut layout);
        let rhs = |t: f64, y: &State| {
            let mut out = State::default();
            f.rates(y, -w * w * (w * t).sin(), &mut out);
            out
        };
        let h = 1e-3;
        let mut y = State::default();
        let mut t = 0.0;
        let mut worst = (0.0f64, 0.0f64);
        while t < 60.0 {
            let k1 = rhs(t, &y);
            let add = |a: &State, b: &State, c: f64| {
                let mut r = *a;
                for i in 0..16 {
                    r.0[i] += c * b.0[i];
                }
                r
            };
            let k2 = rhs(t + h / 2.0, &add(&y, &k1, h / 2.0));
            let k3 = rhs(t + h / 2.0, &add(&y, &k2, h / 2.0));
            let k4 = rhs(t + h, &add(&y, &k3, h));
            for i in 0..16 {
                y.0[i] += h / 6.0 * (k1.0[i] + 2.0 * k2.0[i] + 2.0 * k3.0[i] + k4.0[i]);
            }
            t += h;
            if t > 50.0 {
                // x = sin ωt: x̂ = |H| sin(ωt + φ), H = (iω)³/(iω + ω_f)³ (v likewise).
                let phase = (wf / w).atan();
                let gain = 1.0 / (1.0 + (wf / w).powi(2)).sqrt();
                let x_hat = gain.powi(3) * (w * t + 3.0 * phase).sin();
                let v_hat = w * gain.powi(2) * (w * t + 2.0 * phase).cos();
                let (x, v) = f.estimates(&y);
                worst = (
                    worst.0.max((x - x_hat).abs()),
                    worst.1.max((v - v_hat).abs()),
                );
            }
        }
        // The filter's slowest transient, e^{−ω_f t} t², is ~1e-8 by t = 50 s; RK4 at
        // ω h = 0.006 adds ~1e-12.
        assert!(worst.0 < 1e-7 && worst.1 < 1e-6, "{worst:?}");
    }
}
