//! ISO 6358-3:2014 flow-rate characteristics (docs/STANDARDS.md "ISO 6358-3"):
//! sonic conductance C, critical pressure ratio b, subsonic index m.

use super::{FlowError, FlowModel, OrificeState};
use crate::params::Parameters;

/// ISO 6358-3's reference density ρ0 (kg/m³), at T0 and 100 kPa.
pub const ISO_REFERENCE_DENSITY_KG_M3: f64 = 1.185;
/// ISO 6358-3's reference temperature T0 (K).
pub const ISO_REFERENCE_TEMPERATURE_K: f64 = 293.15;

/// The ISO 6358-3 restriction, on absolute pressures, upstream side by pressure:
///
/// ```text
/// r = p2/p1,   T1 = p1/(ρ1 R)                      (upstream temperature, ideal gas)
/// q_m = C ρ0 p1 sqrt(T0/T1)                                       r ≤ b (choked)
/// q_m = C ρ0 p1 sqrt(T0/T1) · [1 − ((r − b)/(1 − b))²]^m           b < r ≤ 1
/// ```
///
/// The control law's diameter d opens it: C scales by (d/d_open)², so an open law
/// passes C itself and a closed one nothing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Iso6358Flow {
    /// Sonic conductance C when fully open (m³/(s·Pa)).
    pub sonic_conductance_m3_s_pa: f64,
    /// Critical pressure ratio b.
    pub critical_pressure_ratio: f64,
    /// Subsonic index m.
    pub subsonic_index: f64,
    /// The diameter at which C applies (m): `orifice.open_diameter_m`.
    pub open_diameter_m: f64,
    /// R of the gas (J/(kg·K)), for the upstream temperature.
    pub gas_constant_j_kg_k: f64,
}

impl Iso6358Flow {
    /// The ISO 6358 restriction of a parameter set.
    pub fn new(p: &Parameters) -> Self {
        let i = &p.iso6358;
        Self {
            sonic_conductance_m3_s_pa: i.sonic_conductance_m3_s_pa,
            critical_pressure_ratio: i.critical_pressure_ratio,
            subsonic_index: i.subsonic_index,
            open_diameter_m: p.orifice.open_diameter_m,
            gas_constant_j_kg_k: p.gas.gas_constant_j_kg_k,
        }
    }

    /// Mass flow from upstream `(p1, T1)` to downstream `p2` (kg/s, ≥ 0) at full opening.
    pub fn forward_kg_s(&self, p1_pa: f64, t1_k: f64, p2_pa: f64) -> f64 {
        let b = self.critical_pressure_ratio;
        let choked = self.sonic_conductance_m3_s_pa
            * ISO_REFERENCE_DENSITY_KG_M3
            * p1_pa
            * (ISO_REFERENCE_TEMPERATURE_K / t1_k).sqrt();
        let r = p2_pa / p1_pa;
        if r <= b {
            choked
        } else {
            let x = (r - b) / (1.0 - b);
            choked * (1.0 - x * x).max(0.0).powf(self.subsonic_index)
        }
    }
}

impl FlowModel for Iso6358Flow {
    // Kept out of line: inlined into `AnyFlow`'s dispatch it grows the thesis path's
    // right-hand side enough to change how the fixed-step integrators inline it.
    #[inline(never)]
    fn mass_flow_kg_s(&self, s: &OrificeState) -> Result<f64, FlowError> {
        if s.diameter_m == 0.0 || self.open_diameter_m == 0.0 {
            return Ok(0.0);
        }
        let (ps, pa) = (s.spring_pressure_pa, s.accumulator_pressure_pa);
        let (p1, p2, rho1, direction) = if pa >= ps {
            (pa, ps, s.accumulator_density_kg_m3, 1.0)
        } else {
            (ps, pa, s.spring_density_kg_m3, -1.0)
        };
        let t1 = p1 / (rho1 * self.gas_constant_j_kg_k);
        let opening = s.diameter_m / self.open_diameter_m;
        Ok(direction * opening * opening * self.forward_kg_s(p1, t1, p2))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn flow() -> Iso6358Flow {
        let mut p = Parameters::thesis();
        p.orifice.open_diameter_m = 0.0127;
        Iso6358Flow::new(&p)
    }

    #[test]
    fn choked_below_b_and_the_standards_formula_above() {
        let f = flow();
        let (p1, t1) = (4.0e5, 293.15);
        let choked = 1.5e-7 * 1.185 * p1; // C ρ0 p1 at T1 = T0 (STANDARDS.md)
        assert!((f.forward_kg_s(p1, t1, 0.3 * p1) / choked - 1.0).abs() < 1e-14);
        assert_eq!(
            f.forward_kg_s(p1, t1, 0.2 * p1),
            f.forward_kg_s(p1, t1, 0.5 * p1)
        );
        // r = 0.764: x = (0.764 − 0.528)/0.472 = 0.5, [1 − 0.25]^0.5 = 0.8660.
        let r = 0.528 + 0.5 * 0.472;
        let sub = f.forward_kg_s(p1, t1, r * p1);
        assert!((sub / choked - 0.75f64.sqrt()).abs() < 1e-12, "{sub}");
        assert_eq!(f.forward_kg_s(p1, t1, p1), 0.0);
    }

    #[test]
    fn warmer_upstream_air_passes_less_mass() {
        let f = flow();
        let cold = f.forward_kg_s(4.0e5, 293.15, 2.0e5);
        let warm = f.forward_kg_s(4.0e5, 4.0 * 293.15, 2.0e5);
        assert!((warm / cold - 0.5).abs() < 1e-14, "sqrt(T0/T1) = 1/2");
    }

    #[test]
    fn direction_and_closing() {
        let f = flow();
        let s = |ps: f64, pa: f64, d: f64| OrificeState {
            spring_pressure_pa: ps,
            accumulator_pressure_pa: pa,
            spring_density_kg_m3: 2.0,
            accumulator_density_kg_m3: 2.0,
            diameter_m: d,
        };
        assert!(f.mass_flow_kg_s(&s(2.0e5, 2.5e5, 0.0127)).unwrap() > 0.0);
        assert!(f.mass_flow_kg_s(&s(2.5e5, 2.0e5, 0.0127)).unwrap() < 0.0);
        assert_eq!(f.mass_flow_kg_s(&s(2.0e5, 2.5e5, 0.0)).unwrap(), 0.0);
    }
}
