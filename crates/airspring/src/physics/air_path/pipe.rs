//! A pipe: Reynolds-number friction (laminar 64/Re, turbulent Haaland, a smooth
//! blend through transition), minor losses, and the column's inertance L/A
//! (MODEL.md "Pipe").

use std::f64::consts::PI;

use super::ColumnLoss;
use crate::params::Parameters;

/// Below this Reynolds number the flow is laminar (f = 64/Re).
pub const LAMINAR_RE: f64 = 2300.0;
/// Above this it is turbulent (Haaland).
pub const TURBULENT_RE: f64 = 4000.0;

/// A straight pipe of circular bore.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pipe {
    /// L (m).
    pub length_m: f64,
    /// d (m).
    pub diameter_m: f64,
    /// ε (m).
    pub roughness_m: f64,
    /// K, the sum of minor-loss coefficients.
    pub minor_loss_coefficient: f64,
    /// μ (Pa·s).
    pub viscosity_pa_s: f64,
}

impl Pipe {
    /// The pipe of a parameter set.
    pub fn new(p: &Parameters) -> Self {
        Self {
            length_m: p.pipe.length_m,
            diameter_m: p.pipe.inner_diameter_m,
            roughness_m: p.pipe.roughness_m,
            minor_loss_coefficient: p.pipe.minor_loss_coefficient,
            viscosity_pa_s: p.gas.air_viscosity_pa_s,
        }
    }

    /// Bore area A = π d²/4 (m²).
    #[inline]
    pub fn area_m2(&self) -> f64 {
        PI * self.diameter_m * self.diameter_m / 4.0
    }

    /// Inertance per unit density-free mass flow, L/A (1/m): Δp = (L/A) dq/dt.
    #[inline]
    pub fn inertance_1_m(&self) -> f64 {
        self.length_m / self.area_m2()
    }

    /// Reynolds number of mass flow q: Re = |q| d / (A μ) = 4|q| / (π d μ).
    #[inline]
    pub fn reynolds(&self, q_kg_s: f64) -> f64 {
        4.0 * q_kg_s.abs() / (PI * self.diameter_m * self.viscosity_pa_s)
    }

    /// `f·Re` (Darcy friction factor times Reynolds number): 64 laminar, Haaland's
    /// `1/√f = −1.8 log10((ε/d/3.7)^1.11 + 6.9/Re)` turbulent, and between 2300 and
    /// 4000 a smoothstep blend of the two (C¹). Written as f·Re so the friction
    /// pressure drop is smooth and finite through q = 0.
    #[inline]
    pub fn friction_times_re(&self, re: f64) -> f64 {
        if re <= LAMINAR_RE {
            return 64.0;
        }
        let haaland = |re: f64| {
            let x = (self.roughness_m / self.diameter_m / 3.7).powf(1.11) + 6.9 / re;
            let inv_sqrt_f = -1.8 * x.log10();
            re / (inv_sqrt_f * inv_sqrt_f)
        };
        if re >= TURBULENT_RE {
            return haaland(re);
        }
        let s = (re - LAMINAR_RE) / (TURBULENT_RE - LAMINAR_RE);
        let w = s * s * (3.0 - 2.0 * s);
        (1.0 - w) * 64.0 + w * haaland(re)
    }

    /// The Darcy friction factor f at Reynolds number `re` (> 0).
    pub fn friction_factor(&self, re: f64) -> f64 {
        self.friction_times_re(re) / re
    }

    /// The laminar resistance R = 128 μ L / (π d⁴ ρ): Δp = R q at small flow (Pa·s/kg).
    pub fn laminar_resistance(&self, density_kg_m3: f64) -> f64 {
        128.0 * self.viscosity_pa_s * self.length_m / (PI * self.diameter_m.powi(4) * density_kg_m3)
    }
}

impl ColumnLoss for Pipe {
    /// Friction `f (L/d) ρ u|u|/2` plus minor losses `K ρ u|u|/2`, with `u = q/(ρ A)`:
    /// `f (L/d) q|q|/(2ρA²) = (f·Re) μ L q / (2 ρ A d²)` since `Re = |q| d/(A μ)`.
    #[inline]
    fn pressure_drop_pa(&self, q: f64, rho: f64, _diameter_m: f64) -> f64 {
        let a = self.area_m2();
        let d = self.diameter_m;
        let friction =
            self.friction_times_re(self.reynolds(q)) * self.viscosity_pa_s * self.length_m * q
                / (2.0 * rho * a * d * d);
        let minor = self.minor_loss_coefficient * q * q.abs() / (2.0 * rho * a * a);
        friction + minor
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pipe() -> Pipe {
        Pipe::new(&Parameters::thesis())
    }

    #[test]
    fn laminar_drop_is_hagen_poiseuille() {
        // Δp = 128 μ L Q/(π d⁴) with Q = q/ρ (Hagen–Poiseuille).
        let p = pipe();
        let (q, rho) = (1e-5, 2.0);
        assert!(p.reynolds(q) < LAMINAR_RE);
        let hp = 128.0 * p.viscosity_pa_s * p.length_m * (q / rho) / (PI * p.diameter_m.powi(4));
        assert!((p.pressure_drop_pa(q, rho, 0.0) / hp - 1.0).abs() < 1e-13);
        assert_eq!(
            p.pressure_drop_pa(-q, rho, 0.0),
            -p.pressure_drop_pa(q, rho, 0.0)
        );
    }

    #[test]
    fn turbulent_friction_is_haaland_and_the_blend_is_continuous() {
        let p = pipe();
        // Haaland is an explicit fit of Colebrook's 1/√f = −2 log10(ε/(3.7 d) + 2.51/(Re √f)),
        // within about 1.5% (Haaland 1983): compare with Colebrook solved by iteration.
        for re in [1e4, 1e5, 1e6] {
            let mut f: f64 = 0.02;
            for _ in 0..50 {
                let x = p.roughness_m / (3.7 * p.diameter_m) + 2.51 / (re * f.sqrt());
                f = (-2.0 * x.log10()).powi(-2);
            }
            let h = p.friction_factor(re);
            assert!(
                (h / f - 1.0).abs() < 0.02,
                "Re = {re}: Haaland {h}, Colebrook {f}"
            );
        }
        for re in [LAMINAR_RE, TURBULENT_RE] {
            let (lo, hi) = (
                p.friction_times_re(re * (1.0 - 1e-9)),
                p.friction_times_re(re * (1.0 + 1e-9)),
            );
            assert!(
                (lo - hi).abs() < 1e-5 * hi,
                "jump at Re = {re}: {lo} vs {hi}"
            );
        }
    }
}
