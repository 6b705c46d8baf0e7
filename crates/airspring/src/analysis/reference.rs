//! The appendix's reference (thesis Fig. 23): a one-mass mechanical spring and
//! viscous dashpot with the same linearised natural frequency and damping as the
//! closed air spring.
//!
//! The sprung mass `m_s` sits on a spring `k` and a dashpot `c` whose far ends
//! move with the tire mass, `x_t = X_t e^{iωt}`. Its steady response, against the
//! tire mass as the thesis defines transmissibility, is the classic base-excitation
//! result (Den Hartog, *Mechanical Vibrations*, §2.7; Thomson, *Theory of
//! Vibration*, Eq. 3.5-1):
//!
//! ```text
//! T(ω) = |(k + icω) / (k − m_s ω² + icω)|
//!      = sqrt( (1 + (2ζr)²) / ((1 − r²)² + (2ζr)²) ),   r = ω/ω_n
//! ```
//!
//! with `k` the closed spring's linearised stiffness (MODEL.md "Air spring":
//! `k = γ p_abs · slope · A_p / V(h_d)`, [`LinearSpring`]), `c = c_s` the spring's
//! viscous loss of Eqs. 18–19, `ω_n = sqrt(k/m_s)`, `ζ = c/(2 sqrt(k m_s))`.
//!
//! The choice: the analytic curve, not a simulation of a linear spring. It is the
//! exact steady state of the linear system, so the comparison with the air
//! spring shows the air spring's nonlinearity (and its measurement) alone, with
//! no integration or settling error on the reference side. It is the same
//! formula the core's test of the small-amplitude closed spring checks against.

use crate::params::Parameters;
use crate::physics::LinearSpring;

/// A one-mass linear spring and dashpot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MechanicalReference {
    /// The mass (kg): the sprung mass.
    pub mass_kg: f64,
    /// Spring stiffness `k` (N/m).
    pub stiffness_n_m: f64,
    /// Dashpot coefficient `c` (N·s/m).
    pub damping_n_s_m: f64,
}

impl MechanicalReference {
    /// The reference for a parameter set: its closed spring's linearisation at the
    /// static equilibrium, and its spring loss `c_s`.
    pub fn of(p: &Parameters) -> Self {
        let lin = LinearSpring::of(p);
        Self {
            mass_kg: p.vehicle.sprung_mass_kg,
            stiffness_n_m: lin.closed_stiffness_n_m,
            damping_n_s_m: p.vehicle.spring_damping_n_s_m,
        }
    }

    /// `ω_n = sqrt(k/m)` (rad/s).
    pub fn natural_frequency_rad_s(&self) -> f64 {
        (self.stiffness_n_m / self.mass_kg).sqrt()
    }

    /// `ζ = c / (2 sqrt(k m))`.
    pub fn damping_ratio(&self) -> f64 {
        self.damping_n_s_m / (2.0 * (self.stiffness_n_m * self.mass_kg).sqrt())
    }

    /// `T(ω) = |(k + icω) / (k − mω² + icω)|`.
    pub fn transmissibility(&self, omega_rad_s: f64) -> f64 {
        let (k, c, m, w) = (
            self.stiffness_n_m,
            self.damping_n_s_m,
            self.mass_kg,
            omega_rad_s,
        );
        let num = k * k + (c * w) * (c * w);
        let re = k - m * w * w;
        let den = re * re + (c * w) * (c * w);
        (num / den).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reference_has_the_closed_springs_linearisation() {
        let p = Parameters::thesis();
        let r = MechanicalReference::of(&p);
        let lin = LinearSpring::of(&p);
        assert!((r.natural_frequency_rad_s() - lin.closed_natural_frequency_rad_s).abs() < 1e-12);
        assert!((r.damping_ratio() - lin.closed_damping_ratio).abs() < 1e-12);
    }

    #[test]
    fn textbook_values() {
        // m = 1, k = 100, c = 2: ω_n = 10, ζ = 0.1.
        let r = MechanicalReference {
            mass_kg: 1.0,
            stiffness_n_m: 100.0,
            damping_n_s_m: 2.0,
        };
        // Static: T(0) = 1; at r = √2, T = 1 for any ζ; at r = 1, T = sqrt(1 + 4ζ²)/(2ζ).
        assert!((r.transmissibility(1e-9) - 1.0).abs() < 1e-12);
        assert!((r.transmissibility(10.0 * 2f64.sqrt()) - 1.0).abs() < 1e-12);
        let at_res = (1.0f64 + 0.04).sqrt() / 0.2;
        assert!((r.transmissibility(10.0) - at_res).abs() < 1e-12);
    }
}
