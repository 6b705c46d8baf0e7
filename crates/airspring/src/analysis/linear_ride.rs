//! Linear random-vibration theory of the quarter car on the closed spring
//! (MODEL.md "Linear theory of a ride"): the reference the simulated ride metrics
//! are tested against at small amplitude.
//!
//! Linearised about the static state, with the closed spring's stiffness
//! `k_s = γ p_abs slope A_p / V(h_d)` ([`LinearSpring`]), `c_s`, and the tire's
//! `k_t = m_t ω_t²`, `c_t = 2 ζ_t ω_t m_t`, Eqs. 18–19 are, in s = j2πf,
//!
//! ```text
//! A X_s − C X_t = 0,     −C X_s + B X_t = T Z
//! A = m_s s² + c_s s + k_s,   B = m_t s² + (c_s + c_t) s + k_s + k_t,   C = c_s s + k_s,   T = c_t s + k_t
//! X_s/Z = C T / (A B − C²),    X_t/Z = A T / (A B − C²)
//! ```
//!
//! so the body acceleration `s² X_s/Z`, the travel `(X_s − X_t)/Z` and the dynamic
//! tire force `T (1 − X_t/Z)`. For a road of one-sided temporal PSD `S_z(f)` the
//! variance of each response is `∫ |H(f)|² S_z(f) df` (Newland 1993, *An
//! Introduction to Random Vibrations*, §7.4), with `S_z(f) = Gd(f/v)/v` for an
//! ISO 8608 road at speed v (docs/STANDARDS.md).

use std::f64::consts::TAU;

use rustfft::num_complex::Complex64;

use crate::analysis::ride::wk_gain;
use crate::excitation::Iso8608Spec;
use crate::physics::LinearSpring;
use crate::Parameters;

/// The linearised quarter car.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearQuarterCar {
    /// m_s (kg).
    pub sprung_mass_kg: f64,
    /// m_t (kg).
    pub tire_mass_kg: f64,
    /// k_s (N/m).
    pub spring_stiffness_n_m: f64,
    /// c_s (N s/m).
    pub spring_damping_n_s_m: f64,
    /// k_t (N/m).
    pub tire_stiffness_n_m: f64,
    /// c_t (N s/m).
    pub tire_damping_n_s_m: f64,
}

/// The responses to a unit road displacement at one frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Responses {
    /// Body displacement X_s/Z.
    pub body: Complex64,
    /// Tire displacement X_t/Z.
    pub tire: Complex64,
    /// Body acceleration s² X_s/Z (1/s²).
    pub body_accel: Complex64,
    /// Travel (X_s − X_t)/Z.
    pub travel: Complex64,
    /// Dynamic tire force T (1 − X_t/Z) (N/m).
    pub tire_force: Complex64,
}

/// Standard deviations of the responses to a random road.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PredictedRms {
    /// Body acceleration (m/s²).
    pub body_accel_m_s2: f64,
    /// Wk-weighted body acceleration (m/s²).
    pub body_accel_wk_m_s2: f64,
    /// Travel (m).
    pub travel_m: f64,
    /// Dynamic tire force (N).
    pub tire_force_n: f64,
}

impl LinearQuarterCar {
    /// The car of `params` on its closed spring.
    pub fn closed(params: &Parameters) -> Self {
        let v = &params.vehicle;
        let m_t = v.tire_mass_kg;
        let w_t = v.tire_frequency_rad_s;
        Self {
            sprung_mass_kg: v.sprung_mass_kg,
            tire_mass_kg: m_t,
            spring_stiffness_n_m: LinearSpring::of(params).closed_stiffness_n_m,
            spring_damping_n_s_m: v.spring_damping_n_s_m,
            tire_stiffness_n_m: m_t * w_t * w_t,
            tire_damping_n_s_m: 2.0 * v.tire_damping_ratio * w_t * m_t,
        }
    }

    /// The responses at `frequency_hz`.
    pub fn responses(&self, frequency_hz: f64) -> Responses {
        let s = Complex64::new(0.0, TAU * frequency_hz);
        let a =
            self.sprung_mass_kg * s * s + self.spring_damping_n_s_m * s + self.spring_stiffness_n_m;
        let b = self.tire_mass_kg * s * s
            + (self.spring_damping_n_s_m + self.tire_damping_n_s_m) * s
            + self.spring_stiffness_n_m
            + self.tire_stiffness_n_m;
        let c = self.spring_damping_n_s_m * s + self.spring_stiffness_n_m;
        let t = self.tire_damping_n_s_m * s + self.tire_stiffness_n_m;
        let det = a * b - c * c;
        let body = c * t / det;
        let tire = a * t / det;
        Responses {
            body,
            tire,
            body_accel: s * s * body,
            travel: body - tire,
            tire_force: t * (1.0 - tire),
        }
    }

    /// The rms responses to an ISO 8608 road at `speed_m_s`: `∫ |H|² Gd(f/v)/v df`
    /// over the road's band, by the midpoint rule on `points` log-spaced intervals.
    pub fn random_road_rms(
        &self,
        road: &Iso8608Spec,
        speed_m_s: f64,
        points: usize,
    ) -> PredictedRms {
        let (n1, n2) = road.band_cycles_m;
        let (f1, f2) = (n1 * speed_m_s, n2 * speed_m_s);
        let r = (f2 / f1).powf(1.0 / points as f64);
        let mut sums = [0.0; 4];
        for i in 0..points {
            let (lo, hi) = (f1 * r.powi(i as i32), f1 * r.powi(i as i32 + 1));
            let f = (lo * hi).sqrt();
            let sz = road.gd_m3(f / speed_m_s) / speed_m_s * (hi - lo);
            let h = self.responses(f);
            let wk = wk_gain(f);
            sums[0] += h.body_accel.norm_sqr() * sz;
            sums[1] += (wk * h.body_accel.norm()).powi(2) * sz;
            sums[2] += h.travel.norm_sqr() * sz;
            sums[3] += h.tire_force.norm_sqr() * sz;
        }
        PredictedRms {
            body_accel_m_s2: sums[0].sqrt(),
            body_accel_wk_m_s2: sums[1].sqrt(),
            travel_m: sums[2].sqrt(),
            tire_force_n: sums[3].sqrt(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn static_and_limit_behaviour_of_the_transfer_functions() {
        let car = LinearQuarterCar::closed(&Parameters::thesis());
        // Far below resonance the car follows the road rigidly.
        let low = car.responses(1e-4);
        assert!((low.body - 1.0).norm() < 1e-6 && low.travel.norm() < 1e-6);
        // At the body resonance (~1.6 Hz) it moves more than the road.
        let wn = (car.spring_stiffness_n_m * car.tire_stiffness_n_m
            / (car.spring_stiffness_n_m + car.tire_stiffness_n_m)
            / car.sprung_mass_kg)
            .sqrt();
        assert!(car.responses(wn / TAU).body.norm() > 2.0);
    }
}
