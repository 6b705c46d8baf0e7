//! Compressible isentropic nozzle flow on absolute pressures, choked below the
//! critical ratio (STANDARDS.md "Ideal-gas nozzle").

use super::{FlowError, FlowModel, OrificeState};
use crate::params::Parameters;

/// Compressible isentropic nozzle flow on *absolute* pressures (a physical option
/// beside the thesis formula; MODEL.md "What the thesis simplifies"):
///
/// ```text
/// r = max(p₂/p₁, r*),   r* = (2/(γ+1))^(γ/(γ−1))           (choked below r*)
/// ṁ = C (π d²/4) sqrt( 2 ρ₁ p₁ · γ/(γ−1) · (r^(2/γ) − r^((γ+1)/γ)) )
/// ```
///
/// (Saint-Venant–Wantzel; e.g. ISO 6358-3 Annex, or Beater, *Pneumatic Drives*, §5.2.)
/// The dead band stays available beside it ([`crate::physics::DeadBand`]), a tuning parameter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CompressibleFlow {
    /// γ.
    pub gamma: f64,
    /// Discharge coefficient `C`.
    pub discharge_coefficient: f64,
}

impl CompressibleFlow {
    /// The compressible flow law for a parameter set.
    pub fn new(p: &Parameters) -> Self {
        Self {
            gamma: p.air_spring.heat_capacity_ratio,
            discharge_coefficient: p.orifice.discharge_coefficient,
        }
    }

    /// The critical pressure ratio `(2/(γ+1))^(γ/(γ−1))` (0.528 for air).
    pub fn critical_ratio(&self) -> f64 {
        let g = self.gamma;
        (2.0 / (g + 1.0)).powf(g / (g - 1.0))
    }
}

impl FlowModel for CompressibleFlow {
    fn mass_flow_kg_s(&self, s: &OrificeState) -> Result<f64, FlowError> {
        let (ps, pa) = (s.spring_pressure_pa, s.accumulator_pressure_pa);
        if s.diameter_m == 0.0 {
            return Ok(0.0);
        }
        let (p1, p2, rho1, direction) = if pa >= ps {
            (pa, ps, s.accumulator_density_kg_m3, 1.0)
        } else {
            (ps, pa, s.spring_density_kg_m3, -1.0)
        };
        let g = self.gamma;
        let r = (p2 / p1).max(self.critical_ratio());
        let psi = g / (g - 1.0) * (r.powf(2.0 / g) - r.powf((g + 1.0) / g));
        let area = std::f64::consts::PI * s.diameter_m * s.diameter_m / 4.0;
        Ok(direction * self.discharge_coefficient * area * (2.0 * rho1 * p1 * psi).sqrt())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn compressible_flow_chokes_below_the_critical_ratio() {
        let f = CompressibleFlow::new(&Parameters::thesis());
        let at = |p2: f64| {
            f.mass_flow_kg_s(&OrificeState {
                spring_pressure_pa: p2,
                accumulator_pressure_pa: 4.0e5,
                spring_density_kg_m3: 3.0,
                accumulator_density_kg_m3: 4.0,
                diameter_m: 0.005,
            })
            .unwrap()
        };
        let r_crit = f.critical_ratio();
        assert!((r_crit - 0.5283).abs() < 1e-3);
        // Below r* the flow no longer grows as the downstream pressure falls.
        assert_eq!(at(0.3 * 4.0e5), at(0.5 * 4.0e5));
        assert!(at(0.9 * 4.0e5) < at(0.6 * 4.0e5));
    }
}
