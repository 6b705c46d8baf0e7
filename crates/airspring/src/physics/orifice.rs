//! Orifice flow between spring and accumulator (MODEL.md "Orifice flow",
//! thesis Eqs. 20–25), behind the [`FlowModel`] trait.
//!
//! Sign convention: positive mass flow goes *into the spring*.

use std::f64::consts::PI;

use crate::params::{FlowModelKind, Parameters};

/// The two sides of the orifice at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrificeState {
    /// Absolute spring pressure `p_s` (Pa).
    pub spring_pressure_pa: f64,
    /// Absolute accumulator pressure `p_a` (Pa).
    pub accumulator_pressure_pa: f64,
    /// Spring air density `ρ_s` (kg/m³).
    pub spring_density_kg_m3: f64,
    /// Accumulator air density `ρ_a` (kg/m³).
    pub accumulator_density_kg_m3: f64,
    /// Orifice diameter set by the control law (m); 0 = closed.
    pub diameter_m: f64,
}

/// Why a flow model could not give a flow.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FlowError {
    /// The thesis formula's gauge-pressure ratio `r` left its domain (`r < 0`).
    RatioOutOfDomain(f64),
}

/// A mass-flow law for the orifice. One required method.
pub trait FlowModel {
    /// Mass flow into the spring (kg/s), negative out of it.
    fn mass_flow_kg_s(&self, s: &OrificeState) -> Result<f64, FlowError>;
}

/// The thesis program's flow formula, kept with all its choices: the upstream
/// pressure `p₁` is a *gauge* pressure, no factor 2 under the root, no choking,
/// and a dead band on the pressure ratio with no flow inside it.
///
/// ```text
/// no flow if |1 − p_s/p_a| < band                      ("modified simulation")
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
    /// Dead band on `|1 − p_s/p_a|`.
    pub dead_band: f64,
}

impl ThesisFlow {
    /// The thesis flow law for a parameter set.
    pub fn new(p: &Parameters) -> Self {
        Self {
            ambient_pressure_pa: p.air_spring.ambient_pressure_pa,
            gamma: p.air_spring.heat_capacity_ratio,
            upstream_diameter_m: p.orifice.upstream_diameter_m,
            discharge_coefficient: p.orifice.discharge_coefficient,
            dead_band: p.orifice.dead_band,
        }
    }

    /// Whether the pressure ratio lies inside the dead band (no flow).
    #[inline]
    pub fn in_dead_band(&self, spring_pressure_pa: f64, accumulator_pressure_pa: f64) -> bool {
        (1.0 - spring_pressure_pa / accumulator_pressure_pa).abs() < self.dead_band
    }
}

impl FlowModel for ThesisFlow {
    #[inline]
    fn mass_flow_kg_s(&self, s: &OrificeState) -> Result<f64, FlowError> {
        self.flow(s, false)
    }
}

impl ThesisFlow {
    /// The same flow with one `powf` instead of two where γ allows:
    /// `r^(2/γ) = (r^((γ−1)/γ))^(2/(γ−1))`, an integer power (5) for γ = 1.4.
    /// Equal to [`FlowModel::mass_flow_kg_s`] to round-off (≈1e-16), not bit for bit,
    /// so thesis mode keeps the listing's two powers and the adaptive modes use this.
    #[inline]
    pub fn mass_flow_one_powf_kg_s(&self, s: &OrificeState) -> Result<f64, FlowError> {
        self.flow(s, true)
    }

    #[inline(always)]
    fn flow(&self, s: &OrificeState, one_powf: bool) -> Result<f64, FlowError> {
        let (ps, pa) = (s.spring_pressure_pa, s.accumulator_pressure_pa);
        if self.in_dead_band(ps, pa) {
            return Ok(0.0);
        }
        let dp = pa - ps;
        let dp_abs = dp.abs();
        if dp_abs == 0.0 {
            // Equal pressures (only reachable with a zero dead band): no flow. The formula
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

/// Compressible isentropic nozzle flow on *absolute* pressures (a physical option
/// beside the thesis formula; MODEL.md "What the thesis simplifies"):
///
/// ```text
/// r = max(p₂/p₁, r*),   r* = (2/(γ+1))^(γ/(γ−1))           (choked below r*)
/// ṁ = C (π d²/4) sqrt( 2 ρ₁ p₁ · γ/(γ−1) · (r^(2/γ) − r^((γ+1)/γ)) )
/// ```
///
/// (Saint-Venant–Wantzel; e.g. ISO 6358-3 Annex, or Beater, *Pneumatic Drives*, §5.2.)
/// The dead band is kept so that it stays a tuning parameter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CompressibleFlow {
    /// γ.
    pub gamma: f64,
    /// Discharge coefficient `C`.
    pub discharge_coefficient: f64,
    /// Dead band on `|1 − p_s/p_a|`.
    pub dead_band: f64,
}

impl CompressibleFlow {
    /// The compressible flow law for a parameter set.
    pub fn new(p: &Parameters) -> Self {
        Self {
            gamma: p.air_spring.heat_capacity_ratio,
            discharge_coefficient: p.orifice.discharge_coefficient,
            dead_band: p.orifice.dead_band,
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
        if (1.0 - ps / pa).abs() < self.dead_band || s.diameter_m == 0.0 {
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

/// Either flow law, chosen at run time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AnyFlow {
    /// See [`ThesisFlow`].
    Thesis(ThesisFlow),
    /// See [`CompressibleFlow`].
    Compressible(CompressibleFlow),
}

impl AnyFlow {
    /// The flow law a parameter set names.
    pub fn new(p: &Parameters) -> Self {
        match p.solver.flow_model {
            FlowModelKind::Thesis => AnyFlow::Thesis(ThesisFlow::new(p)),
            FlowModelKind::Compressible => AnyFlow::Compressible(CompressibleFlow::new(p)),
        }
    }

    /// The dead band on `|1 − p_s/p_a|`.
    pub fn dead_band(&self) -> f64 {
        match self {
            AnyFlow::Thesis(f) => f.dead_band,
            AnyFlow::Compressible(f) => f.dead_band,
        }
    }

    /// The same law with no dead band: the smooth flow on either side of it, which
    /// the adaptive integrator uses while its located events say the ratio is outside.
    pub fn without_dead_band(&self) -> Self {
        let mut f = *self;
        match &mut f {
            AnyFlow::Thesis(f) => f.dead_band = 0.0,
            AnyFlow::Compressible(f) => f.dead_band = 0.0,
        }
        f
    }
}

impl FlowModel for AnyFlow {
    #[inline]
    fn mass_flow_kg_s(&self, s: &OrificeState) -> Result<f64, FlowError> {
        match self {
            AnyFlow::Thesis(f) => f.mass_flow_kg_s(s),
            AnyFlow::Compressible(f) => f.mass_flow_kg_s(s),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
    fn no_flow_inside_the_dead_band_and_when_closed() {
        let f = ThesisFlow::new(&Parameters::thesis());
        assert_eq!(
            f.mass_flow_kg_s(&state(2.0e5, 2.02e5, 0.0127)).unwrap(),
            0.0
        );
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
        let mut f = ThesisFlow::new(&Parameters::thesis());
        f.dead_band = 0.0;
        let (pa, dp, d) = (3.0e5, 1.0, 0.0127);
        let m = f.mass_flow_kg_s(&state(pa - dp, pa, d)).unwrap();
        let beta4 = (d / f.upstream_diameter_m).powi(4);
        let expected = 0.6 / (1.0 - beta4).sqrt() * PI * d * d / 4.0 * (2.0 * dp).sqrt();
        assert!((m / expected - 1.0).abs() < 1e-4, "{m} vs {expected}");
    }
}

#[cfg(test)]
mod compressible_tests {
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
