//! Heat exchange between the gas and the walls (MODEL.md "Gas and heat"):
//! Newton cooling, as a time constant or as a film coefficient times a wall area.

use crate::params::{HeatTransferKind, Parameters};

/// Which volume a heat flow is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Volume {
    /// The air spring.
    Spring,
    /// The accumulator.
    Accumulator,
}

/// Newton cooling to a wall at a fixed temperature.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum HeatExchange {
    /// `Q = m c_v (T_wall − T)/τ`: the gas relaxes to the wall with time constant τ.
    TimeConstant {
        /// τ (s).
        time_constant_s: f64,
    },
    /// `Q = h A (T_wall − T)`, with the volume's wetted area.
    Film {
        /// h (W/(m²·K)).
        film_coefficient_w_m2_k: f64,
        /// The spring's wall area (m²).
        spring_area_m2: f64,
        /// The accumulator's wall area (m²).
        accumulator_area_m2: f64,
    },
}

impl HeatExchange {
    /// The heat exchange a parameter set names (`None` for `gas.heat_transfer = "none"`).
    pub fn of(p: &Parameters) -> Option<Self> {
        let g = &p.gas;
        match g.heat_transfer {
            HeatTransferKind::None => None,
            HeatTransferKind::TimeConstant => Some(HeatExchange::TimeConstant {
                time_constant_s: g.heat_time_constant_s,
            }),
            HeatTransferKind::Film => Some(HeatExchange::Film {
                film_coefficient_w_m2_k: g.film_coefficient_w_m2_k,
                spring_area_m2: g.spring_wall_area_m2,
                accumulator_area_m2: g.accumulator_wall_area_m2,
            }),
        }
    }

    /// Heat into the gas of `volume` (W): `mass_kg` of heat capacity `cv` at `t_k`,
    /// against the wall at `wall_k`.
    #[inline]
    pub fn heat_in_w(&self, volume: Volume, mass_kg: f64, cv: f64, t_k: f64, wall_k: f64) -> f64 {
        match *self {
            HeatExchange::TimeConstant { time_constant_s } => {
                mass_kg * cv * (wall_k - t_k) / time_constant_s
            }
            HeatExchange::Film {
                film_coefficient_w_m2_k,
                spring_area_m2,
                accumulator_area_m2,
            } => {
                let area = match volume {
                    Volume::Spring => spring_area_m2,
                    Volume::Accumulator => accumulator_area_m2,
                };
                film_coefficient_w_m2_k * area * (wall_k - t_k)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn heat_flows_from_warm_to_cold_in_both_forms() {
        let tc = HeatExchange::TimeConstant {
            time_constant_s: 2.0,
        };
        // m c_v ΔT / τ = 0.01 · 718 · 10 / 2 = 35.9 W into the colder gas.
        assert!((tc.heat_in_w(Volume::Spring, 0.01, 718.0, 290.0, 300.0) - 35.9).abs() < 1e-12);
        let film = HeatExchange::Film {
            film_coefficient_w_m2_k: 10.0,
            spring_area_m2: 0.1,
            accumulator_area_m2: 0.3,
        };
        assert_eq!(
            film.heat_in_w(Volume::Accumulator, 1.0, 718.0, 310.0, 300.0),
            -30.0
        );
        assert_eq!(
            film.heat_in_w(Volume::Spring, 1.0, 718.0, 300.0, 300.0),
            0.0
        );
    }
}
