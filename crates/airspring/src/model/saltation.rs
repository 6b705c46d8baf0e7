//! The saltation matrix: how a perturbation of the state crosses a located event
//! of the hybrid model (MODEL.md "Periodic orbits: variational equations and
//! saltation matrices").
//!
//! A trajectory that meets the switching function `g(t, x) = 0` at `t_e` leaves it
//! in another mode (right-hand side `f⁺` instead of `f⁻`). A neighbouring
//! trajectory, displaced by `δx⁻` just before the event, meets the surface at
//! `t_e + δt` with `δt = −∇g·δx⁻ / (∇g·f⁻ + ∂g/∂t)`, and for that time runs in the
//! other mode; to first order its displacement after the event is
//!
//! ```text
//! δx⁺ = S δx⁻,      S = I + (f⁺ − f⁻) ∇gᵀ / (∇g·f⁻ + ∂g/∂t)
//! ```
//!
//! (Aizerman & Gantmacher 1958; di Bernardo, Budd, Champneys & Kowalczyk,
//! *Piecewise-smooth Dynamical Systems*, Springer 2008, §2.5, Eq. 2.50 with the
//! identity reset map). One formula serves every event of [`super::HybridCar`]:
//! control switches, dead-band edges, sliding entries (`f⁺` the Filippov field,
//! tangent to the edge, so `S` maps onto the edge's tangent space) and exits
//! (`f⁺ = f⁻` at the exit point, so `S = I`); MODEL.md derives each.

use nalgebra::DMatrix;

/// An event the saltation matrix cannot carry a perturbation through.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error(
    "the trajectory grazes switching function {index} at t = {time_s} s (its rate of change \
     there, ∇g·f + ∂g/∂t = {rate:e}, is nearly 0): the flow map is not differentiable there"
)]
pub struct Grazing {
    /// Which switching function.
    pub index: usize,
    /// When (s).
    pub time_s: f64,
    /// `∇g·f⁻ + ∂g/∂t` at the event.
    pub rate: f64,
}

/// `S = I + (f⁺ − f⁻) ∇gᵀ / (∇g·f⁻ + ∂g/∂t)` for an event of function `index` at
/// `time_s`. A rate `∇g·f⁻ + ∂g/∂t` below `1e-9 · |∇g| |f⁻|` (a tangency) is
/// [`Grazing`].
pub fn saltation_matrix(
    f_minus: &[f64],
    f_plus: &[f64],
    grad_g: &[f64],
    dg_dt: f64,
    index: usize,
    time_s: f64,
) -> Result<DMatrix<f64>, Grazing> {
    let n = f_minus.len();
    let dot: f64 = grad_g.iter().zip(f_minus).map(|(g, f)| g * f).sum();
    let rate = dot + dg_dt;
    let norm_g = grad_g.iter().map(|g| g * g).sum::<f64>().sqrt();
    let norm_f = f_minus.iter().map(|f| f * f).sum::<f64>().sqrt();
    if rate.abs() <= 1e-9 * (norm_g * norm_f + dg_dt.abs()) || !rate.is_finite() {
        return Err(Grazing {
            index,
            time_s,
            rate,
        });
    }
    Ok(DMatrix::from_fn(n, n, |i, j| {
        let identity = if i == j { 1.0 } else { 0.0 };
        identity + (f_plus[i] - f_minus[i]) * grad_g[j] / rate
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bouncing_free_fall_through_a_plane() {
        // (x, v) with f⁻ = (v, −1) above the plane x = 0 and f⁺ = (v, +1) below it,
        // crossing down at v₀ = −1. A start higher by δx crosses δt = δx/|v₀| later
        // and for that time accelerates at −1 instead of +1: δv⁺ = δv⁻ − 2 δx, δx⁺ = δx⁻.
        let s = saltation_matrix(&[-1.0, -1.0], &[-1.0, 1.0], &[1.0, 0.0], 0.0, 0, 0.0).unwrap();
        assert_eq!(s[(0, 0)], 1.0);
        assert_eq!(s[(0, 1)], 0.0);
        assert_eq!(s[(1, 0)], -2.0);
        assert_eq!(s[(1, 1)], 1.0);
        // A continuous field gives the identity (a sliding exit).
        let s = saltation_matrix(&[1.0, 2.0], &[1.0, 2.0], &[1.0, 0.0], 0.0, 0, 0.0).unwrap();
        assert_eq!(s, DMatrix::identity(2, 2));
        // A tangency is refused.
        assert!(saltation_matrix(&[0.0, 1.0], &[1.0, 1.0], &[1.0, 0.0], 0.0, 3, 1.5).is_err());
    }
}
