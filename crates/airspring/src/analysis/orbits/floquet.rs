//! Floquet multipliers of an orbit's monodromy matrix ([`super`]).

use nalgebra::DMatrix;
use serde::Serialize;

use crate::physics::state::slot::SPRING_AIR;

/// A Floquet multiplier.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Multiplier {
    /// Real part.
    pub re: f64,
    /// Imaginary part.
    pub im: f64,
    /// Modulus.
    pub modulus: f64,
}

/// Whether `M`'s air row is `e_airᵀ`: no air passed along the orbit.
pub(super) fn air_conserved(m: &DMatrix<f64>) -> bool {
    let n = m.nrows();
    n > SPRING_AIR
        && (0..n).all(|j| {
            let e = if j == SPRING_AIR { 1.0 } else { 0.0 };
            (m[(SPRING_AIR, j)] - e).abs() < 1e-9
        })
}

/// The indices Newton solves for.
pub(super) fn unknowns(n: usize, conserved: bool) -> Vec<usize> {
    (0..n)
        .filter(|&j| !(conserved && j == SPRING_AIR))
        .collect()
}

pub(super) fn reduced(m: &DMatrix<f64>, idx: &[usize]) -> DMatrix<f64> {
    DMatrix::from_fn(idx.len(), idx.len(), |i, j| m[(idx[i], idx[j])])
}

/// The Floquet multipliers of `M` (without a conserved air charge's), largest first.
pub fn multipliers(m: &DMatrix<f64>) -> (Vec<Multiplier>, bool) {
    let conserved = air_conserved(m);
    let r = reduced(m, &unknowns(m.nrows(), conserved));
    let mut out: Vec<Multiplier> = r
        .complex_eigenvalues()
        .iter()
        .map(|c| Multiplier {
            re: c.re,
            im: c.im,
            modulus: c.norm(),
        })
        .collect();
    out.sort_by(|a, b| b.modulus.total_cmp(&a.modulus));
    (out, conserved)
}
