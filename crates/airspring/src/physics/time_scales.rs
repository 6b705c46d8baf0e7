//! The model's fastest rates, from its linearisation at static equilibrium, with
//! the parameter behind each: what makes a parameter set stiff for an explicit
//! integrator, said in the user's own keys.
//!
//! For the quarter car with the closed spring's linear stiffness `k`
//! (MODEL.md "Air spring"), the tire's `k_t = m_t ω_t²`, `c_t = 2 ζ_t ω_t m_t` and
//! the spring loss `c_s`, the eigenvalues are bounded in size by these rates
//! (each the exact eigenvalue scale of one sub-motion):
//!
//! ```text
//! tire on its spring        ω_t                        (vehicle.tire_frequency_rad_s)
//! tire on its damper        2 ζ_t ω_t                  (vehicle.tire_damping_ratio)
//! spring loss, relative     c_s (1/m_s + 1/m_t)        (vehicle.spring_damping_n_s_m)
//! air spring, relative      sqrt(k (1/m_s + 1/m_t))    (the lighter mass's key)
//! ```

use super::air_spring::LinearSpring;
use crate::params::Parameters;

/// One rate and the parameter that sets it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rate {
    /// The rate (1/s).
    pub per_s: f64,
    /// The config key of the parameter behind it.
    pub key: &'static str,
    /// What moves that fast.
    pub what: &'static str,
}

/// The largest of the model's rates (see the module documentation).
pub fn fastest_rate(p: &Parameters) -> Rate {
    let v = &p.vehicle;
    let k = LinearSpring::of(p).closed_stiffness_n_m;
    let inv_mass = 1.0 / v.sprung_mass_kg + 1.0 / v.tire_mass_kg;
    let lighter = if v.tire_mass_kg < v.sprung_mass_kg {
        "vehicle.tire_mass_kg"
    } else {
        "vehicle.sprung_mass_kg"
    };
    [
        Rate {
            per_s: v.tire_frequency_rad_s,
            key: "vehicle.tire_frequency_rad_s",
            what: "the tire mass on the tire spring",
        },
        Rate {
            per_s: 2.0 * v.tire_damping_ratio * v.tire_frequency_rad_s,
            key: "vehicle.tire_damping_ratio",
            what: "the tire mass on the tire damper",
        },
        Rate {
            per_s: v.spring_damping_n_s_m * inv_mass,
            key: "vehicle.spring_damping_n_s_m",
            what: "the masses against each other on the spring's viscous loss",
        },
        Rate {
            per_s: (k * inv_mass).sqrt(),
            key: lighter,
            what: "the masses against each other on the air spring",
        },
    ]
    .into_iter()
    .filter(|r| r.per_s.is_finite())
    .fold(
        Rate {
            per_s: 0.0,
            key: "vehicle.tire_frequency_rad_s",
            what: "nothing",
        },
        |a, b| if b.per_s > a.per_s { b } else { a },
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_thesis_vehicle_is_fastest_on_its_tire() {
        // ω_t = 70 rad/s against 2 ζ_t ω_t = 21/s, c_s(1/m_s + 1/m_t) ≈ 13/s and the
        // relative air-spring mode sqrt(k (1/m_s + 1/m_t)) ≈ 24 rad/s.
        let r = fastest_rate(&Parameters::thesis());
        assert_eq!((r.per_s, r.key), (70.0, "vehicle.tire_frequency_rad_s"));
    }

    #[test]
    fn a_huge_damper_is_named() {
        let mut p = Parameters::thesis();
        p.vehicle.tire_damping_ratio = 1e6;
        let r = fastest_rate(&p);
        assert_eq!(r.key, "vehicle.tire_damping_ratio");
        assert!((r.per_s - 1.4e8).abs() < 1.0);
        p.vehicle.spring_damping_n_s_m = 1e12;
        assert_eq!(fastest_rate(&p).key, "vehicle.spring_damping_n_s_m");
    }
}
