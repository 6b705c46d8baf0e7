//! An orifice in series with a pipe (MODEL.md "Pipe"): the orifice is one more
//! loss in the column's momentum balance.

use std::f64::consts::PI;

use super::{ColumnLoss, Pipe};
use crate::params::Parameters;

/// The orifice the control law opens, at the pipe's end.
///
/// ```text
/// Δp_orifice = (1 − β⁴) q|q| / (2 ρ (C_d A_o)²),   A_o = π d²/4,  β = d/d_pipe
/// ```
///
/// the incompressible orifice equation with its approach-velocity factor (ISO 5167-2's
/// form; the thesis's formula without its Y factor and with the factor 2): it holds
/// while |Δp| ≪ p, far from choking, which a suspension's pressure ratios keep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrificePipe {
    /// The pipe.
    pub pipe: Pipe,
    /// C_d.
    pub discharge_coefficient: f64,
}

impl OrificePipe {
    /// The orifice and pipe of a parameter set.
    pub fn new(p: &Parameters) -> Self {
        Self {
            pipe: Pipe::new(p),
            discharge_coefficient: p.orifice.discharge_coefficient,
        }
    }
}

impl ColumnLoss for OrificePipe {
    #[inline]
    fn pressure_drop_pa(&self, q: f64, rho: f64, d: f64) -> f64 {
        let beta = d / self.pipe.diameter_m;
        let b2 = beta * beta;
        let ca = self.discharge_coefficient * PI * d * d / 4.0;
        let orifice = (1.0 - b2 * b2) * q * q.abs() / (2.0 * rho * ca * ca);
        self.pipe.pressure_drop_pa(q, rho, d) + orifice
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_orifice_adds_its_quadratic_drop_to_the_pipes() {
        let mut p = Parameters::thesis();
        p.orifice.open_diameter_m = 0.005;
        let op = OrificePipe::new(&p);
        let (q, rho, d) = (2e-3, 2.0, 0.005);
        let ca = 0.6 * PI * d * d / 4.0;
        let beta4 = (d / op.pipe.diameter_m).powi(4);
        let expected =
            op.pipe.pressure_drop_pa(q, rho, d) + (1.0 - beta4) * q * q / (2.0 * rho * ca * ca);
        assert!((op.pressure_drop_pa(q, rho, d) / expected - 1.0).abs() < 1e-14);
    }
}
