//! The thesis program's orifice flow (MODEL.md "Orifice flow", Eqs. 20–25).

use std::f64::consts::PI;

use super::{FlowError, FlowModel, OrificeState};
use crate::params::Parameters;

/// The thesis program's flow formula, kept with all its choices: the upstream
/// pressure `p₁` is a *gauge* pressure, no factor 2 under the root and no choking.
/// Its dead band ("modified simulation") is the separate [`crate::physics::DeadBand`].
///
/// ```text
/// Δp = p_a − p_s;  upstream = accumulator if Δp ≥ 0 (flow +), spring otherwise (flow −)
/// β = d/D,  K = C / sqrt(1 − β⁴),  r = 1 − |Δp| / p₁      (p₁ gauge)
/// Y² = γ r^(2/γ)/(γ−1) · (1 − β⁴)/(1 − β⁴ r^(2/γ)) · (1 − r^((γ−1)/γ))/(1 − r)
/// ṁ = K Y (π d²/4) sqrt(ρ₁ |Δp|)
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ThesisFlow {
    /// Atmospheric pressure p0 that makes `p₁` gauge (Pa).
    pub ambient_pressure_pa: f64,
    /// γ.
    pub gamma: f64,
    /// Upstream duct diameter `D` (m).
    pub upstream_diameter_m: f64,
    /// Discharge coefficient `C`.
    pub discharge_coefficient: f64,
}

impl ThesisFlow {
    /// The thesis flow law for a parameter set.
    pub fn new(p: &Parameters) -> Self {
        Self {
            ambient_pressure_pa: p.air_spring.ambient_pressure_pa,
            gamma: p.air_spring.heat_capacity_ratio,
            upstream_diameter_m: p.orifice.upstream_diameter_m,
            discharge_coefficient: p.orifice.discharge_coefficient,
        }
    }
}

impl FlowModel for ThesisFlow {
    #[inline]
    fn mass_flow_kg_s(&self, s: &OrificeState) -> Result<f64, FlowError> {
        self.flow(s, false)
    }

    /// The same flow with one `powf` instead of two where γ allows:
    /// `r^(2/γ) = (r^((γ−1)/γ))^(2/(γ−1))`, an integer power (5) for γ = 1.4.
    /// Equal to [`FlowModel::mass_flow_kg_s`] to round-off (≈1e-16), not bit for bit,
    /// so thesis mode keeps the listing's two powers and the adaptive modes use this.
    #[inline]
    fn mass_flow_fast_kg_s(&self, s: &OrificeState) -> Result<f64, FlowError> {
        self.flow(s, true)
    }
}

impl ThesisFlow {
    #[inline(always)]
    fn flow(&self, s: &OrificeState, one_powf: bool) -> Result<f64, FlowError> {
        let (ps, pa) = (s.spring_pressure_pa, s.accumulator_pressure_pa);
        let dp = pa - ps;
        let dp_abs = dp.abs();
        if dp_abs == 0.0 {
            // Equal pressures (reachable only without a dead band): no flow. The formula
            // itself is 0/0 in Y² at r = 1, though its limit times sqrt(ρ·0) is 0.
            return Ok(0.0);
        }
        let (rho_up, p_up_gauge, direction) = if dp >= 0.0 {
            (
                s.accumulator_density_kg_m3,
                pa - self.ambient_pressure_pa,
                1.0,
            )
        } else {
            (s.spring_density_kg_m3, ps - self.ambient_pressure_pa, -1.0)
        };
        let d = s.diameter_m;
        if d == 0.0 {
            // A closed orifice passes nothing; the listing's formula gives ±0 here too
            // (its sign shows in output.dat as -0.0000000E+00).
            return Ok(direction * 0.0);
        }
        let g = self.gamma;
        let beta = d / self.upstream_diameter_m;
        let beta4 = beta * beta * beta * beta;
        let k = self.discharge_coefficient / (1.0 - beta4).sqrt();
        let r = 1.0 - dp_abs / p_up_gauge;
        if r.is_nan() || r < 0.0 {
            return Err(FlowError::RatioOutOfDomain(r));
        }
        let n = 2.0 / (g - 1.0);
        let (r_2g, r_g1g) = if one_powf && (n - n.round()).abs() < 1e-9 && n.round() <= 16.0 {
            let a = r.powf((g - 1.0) / g);
            (a.powi(n.round() as i32), a)
        } else {
            (r.powf(2.0 / g), r.powf((g - 1.0) / g))
        };
        let term1 = g * r_2g / (g - 1.0);
        let term2 = (1.0 - beta4) / (1.0 - beta4 * r_2g);
        let term3 = (1.0 - r_g1g) / (1.0 - r);
        let y = (term1 * term2 * term3).sqrt();
        let area = (d / 2.0) * (d / 2.0) * PI;
        Ok(direction * k * y * area * (rho_up * dp_abs).sqrt())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn state(ps: f64, pa: f64, d: f64) -> OrificeState {
        OrificeState {
            spring_pressure_pa: ps,
            accumulator_pressure_pa: pa,
            spring_density_kg_m3: 2.0,
            accumulator_density_kg_m3: 2.0,
            diameter_m: d,
        }
    }

    #[test]
    fn no_flow_when_closed() {
        let f = ThesisFlow::new(&Parameters::thesis());
        assert_eq!(f.mass_flow_kg_s(&state(2.0e5, 3.0e5, 0.0)).unwrap(), 0.0);
    }

    #[test]
    fn flow_runs_from_high_to_low_pressure() {
        let f = ThesisFlow::new(&Parameters::thesis());
        assert!(f.mass_flow_kg_s(&state(2.0e5, 2.5e5, 0.0127)).unwrap() > 0.0);
        assert!(f.mass_flow_kg_s(&state(2.5e5, 2.0e5, 0.0127)).unwrap() < 0.0);
    }

    #[test]
    fn small_pressure_drop_is_the_incompressible_orifice() {
        // As r → 1, Y → 1 (Y² → γ/(γ−1) · 1 · (γ−1)/γ), so ṁ → K A sqrt(ρ Δp): the
        // thesis's incompressible limit (no factor 2, by its own choice).
        let f = ThesisFlow::new(&Parameters::thesis());
        let (pa, dp, d) = (3.0e5, 1.0, 0.0127);
        let m = f.mass_flow_kg_s(&state(pa - dp, pa, d)).unwrap();
        let beta4 = (d / f.upstream_diameter_m).powi(4);
        let expected = 0.6 / (1.0 - beta4).sqrt() * PI * d * d / 4.0 * (2.0 * dp).sqrt();
        assert!((m / expected - 1.0).abs() < 1e-4, "{m} vs {expected}");
    }
}
