//! Periodic orbits of the hybrid model under a sine input, by shooting, their
//! Floquet multipliers, and their continuation in the driving frequency with
//! period doublings and folds (MODEL.md "Periodic orbits").
//!
//! **Shooting.** For the driving period `T = 2π/ω` and a subharmonic order `k ≥ 1`,
//! the orbit's state `x₀` at phase 0 of the drive solves `Φ_{kT}(x₀) = x₀`. Newton's
//! method solves it, `(M − I) Δ = −(Φ_{kT}(x₀) − x₀)`, with the monodromy matrix
//! `M = ∂Φ_{kT}/∂x₀` from the variational equations carried through every located
//! event by its saltation matrix ([`crate::run::variational`]); a step that does not
//! lower the residual is halved (up to [`LINE_SEARCH_HALVINGS`] times).
//!
//! **Floquet multipliers** are the eigenvalues of `M` (nalgebra's Schur form). The
//! orbit is stable when all lie inside the unit circle. **The air mass:** the total
//! air is a parameter, not a state, so nothing is conserved along an orbit that lets
//! air through; along an orbit on which the orifice never passes air (the closed
//! spring, or an orbit that stays inside the dead band) the spring's air is constant,
//! `M`'s air row is `e_airᵀ`, and its multiplier 1 only says that a neighbouring
//! orbit with another air charge is periodic too. Such an orbit is found at the air
//! charge it starts with (Newton solves for the other states) and its trivial
//! multiplier is left out of the list and of the stability test
//! ([`Orbit::air_conserved`]).
//!
//! **Continuation** is natural-parameter: each frequency's Newton starts from the
//! previous orbits' states (a secant predictor once two are known). Along a branch,
//! a real multiplier crossing −1 between two frequencies is a **period doubling**:
//! the doubled branch is shot with `2kT` from the orbit displaced along the
//! multiplier's eigenvector (or, failing that, from a run from rest that settles on
//! it) and followed on. A real multiplier crossing +1, or a Newton that fails while
//! the multiplier nearest +1 moves towards it (the branch turns back), is a **fold**.

mod branches;
mod floquet;
mod shooting;

pub use branches::{follow_orbits, Bifurcation, BifurcationKind, Branch, Diagram};
pub use floquet::{multipliers, Multiplier};
pub use shooting::{
    settle, shoot, Orbit, OrbitError, ShootingOptions, LINE_SEARCH_HALVINGS, MAX_PERIOD_MULTIPLE,
};
