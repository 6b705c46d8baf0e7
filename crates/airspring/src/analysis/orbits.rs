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

use std::f64::consts::TAU;

use nalgebra::{DMatrix, DVector};
use serde::Serialize;

use crate::error::{InvalidParameters, TerrainError};
use crate::excitation::Terrain;
use crate::model::HybridCar;
use crate::params::{IntegratorKind, Parameters};
use crate::physics::state::slot::SPRING_AIR;
use crate::physics::State;
use crate::run::variational::{flow_map, FlowMap, FlowMapError, FlowMapOptions};
use crate::run::{simulate, NoRecording};

/// The highest subharmonic order shot (and doubled up to).
pub const MAX_PERIOD_MULTIPLE: u32 = 8;

/// Halvings of a Newton step that does not lower the residual.
pub const LINE_SEARCH_HALVINGS: u32 = 6;

/// How orbits are shot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShootingOptions {
    /// The flow map's integration.
    pub flow: FlowMapOptions,
    /// Newton stops once `max_j |Φ_j − x_j| / (|x_j| + s_j)` is below this (`s_j` the
    /// drive's amplitude for displacements, amplitude × ω for velocities, 1e-3 of the
    /// unit otherwise).
    pub tolerance: f64,
    /// Newton iterations at most.
    pub max_iterations: u32,
}

impl Default for ShootingOptions {
    fn default() -> Self {
        Self {
            flow: FlowMapOptions::default(),
            tolerance: 1e-8,
            max_iterations: 30,
        }
    }
}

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

/// A periodic orbit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Orbit {
    /// Driving frequency (rad/s).
    pub omega_rad_s: f64,
    /// Driving frequency (Hz).
    pub frequency_hz: f64,
    /// The orbit's period over the driving period (k).
    pub period_multiple: u32,
    /// The orbit's period k·2π/ω (s).
    pub period_s: f64,
    /// The state at phase 0 of the drive, in the layout's order (SI).
    pub initial_state: Vec<f64>,
    /// Floquet multipliers, largest modulus first (the trivial one of a conserved air
    /// charge left out).
    pub multipliers: Vec<Multiplier>,
    /// Whether the spring's air is constant along the orbit (no flow).
    pub air_conserved: bool,
    /// All multipliers inside the unit circle.
    pub stable: bool,
    /// Half the range of `x_s` over the orbit (m).
    pub sprung_amplitude_m: f64,
    /// Half the range of `x_t` over the orbit (m).
    pub tire_amplitude_m: f64,
    /// Range of `x_s` over range of `x_t` (the thesis's transmissibility, of the orbit).
    pub transmissibility: f64,
    /// Newton iterations taken.
    pub newton_iterations: u32,
    /// The last residual (see [`ShootingOptions::tolerance`]).
    pub residual: f64,
    /// The monodromy matrix `∂Φ_{kT}/∂x₀`.
    #[serde(skip)]
    pub monodromy: DMatrix<f64>,
    /// The state at phase 0.
    #[serde(skip)]
    pub state: State,
}

/// Why no orbit.
#[derive(Debug, thiserror::Error)]
pub enum OrbitError {
    /// The input has no period.
    #[error(
        "periodic orbits need a periodic input: terrain.kind = {kind} has no driving period (use the sine)"
    )]
    NotPeriodic {
        /// The terrain's name.
        kind: &'static str,
    },
    /// A subharmonic order out of range.
    #[error("subharmonic order {order}: it must be 1 … {MAX_PERIOD_MULTIPLE}")]
    Order {
        /// The order asked for.
        order: u32,
    },
    /// The parameters run on the air network (pipe, heat exchange).
    #[error(
        "periodic orbits run the two-volume model: a pipe or heat exchange (solver.flow_model, gas.heat_transfer) is not supported"
    )]
    AirNetwork,
    /// Levelling or a load step: the air is not conserved and the system is not
    /// time-periodic, so no orbit repeats.
    #[error(
        "periodic orbits need a time-periodic system: {key} = {value} (levelling's delay and supply, or a load step, make it non-periodic); turn it off"
    )]
    NotTimePeriodic {
        /// The key that makes it so.
        key: &'static str,
        /// Its value.
        value: String,
    },
    /// Invalid parameters.
    #[error(transparent)]
    Parameters(#[from] InvalidParameters),
    /// A terrain that cannot be built.
    #[error(transparent)]
    Terrain(#[from] TerrainError),
    /// Newton did not converge.
    #[error(
        "the shooting Newton for the period-{period_multiple} orbit at ω = {omega_rad_s} rad/s did not \
         converge in {iterations} iterations (residual {residual:e})"
    )]
    NotConverged {
        /// Driving frequency (rad/s).
        omega_rad_s: f64,
        /// Subharmonic order.
        period_multiple: u32,
        /// Iterations taken.
        iterations: u32,
        /// The smallest residual reached.
        residual: f64,
    },
    /// The flow map failed.
    #[error("the flow map at ω = {omega_rad_s} rad/s: {error}")]
    FlowMap {
        /// Driving frequency (rad/s).
        omega_rad_s: f64,
        /// What failed.
        error: FlowMapError,
    },
    /// The run from rest that gives the first guess failed.
    #[error("the run from rest at ω = {omega_rad_s} rad/s: {error}")]
    Settle {
        /// Driving frequency (rad/s).
        omega_rad_s: f64,
        /// What failed.
        error: Box<crate::Error>,
    },
}

impl OrbitError {
    /// Whether the error is the input's (a value the user can fix), not the run's.
    pub fn is_bad_input(&self) -> bool {
        match self {
            OrbitError::NotPeriodic { .. }
            | OrbitError::Order { .. }
            | OrbitError::AirNetwork
            | OrbitError::NotTimePeriodic { .. }
            | OrbitError::Parameters(_)
            | OrbitError::Terrain(_) => true,
            OrbitError::Settle { error, .. } => error.is_bad_input(),
            OrbitError::NotConverged { .. } | OrbitError::FlowMap { .. } => false,
        }
    }
}

/// The parameters at `omega_rad_s`, adaptive, checked for a periodic two-volume model.
fn at_frequency(params: &Parameters, omega_rad_s: f64) -> Result<Parameters, OrbitError> {
    let mut p = *params;
    p.terrain.omega_rad_s = omega_rad_s;
    p.solver.integrator = IntegratorKind::Adaptive;
    if p.uses_air_network() {
        return Err(OrbitError::AirNetwork);
    }
    if p.levelling.enabled {
        return Err(OrbitError::NotTimePeriodic {
            key: "levelling.enabled",
            value: "true".into(),
        });
    }
    if p.vehicle.has_load_step() {
        return Err(OrbitError::NotTimePeriodic {
            key: "vehicle.load_step_kg",
            value: p.vehicle.load_step_kg.to_string(),
        });
    }
    p.validate()?;
    let car = HybridCar::of(&p)?;
    if car.terrain.driving_frequency_rad_s().is_none() {
        return Err(OrbitError::NotPeriodic {
            kind: p.terrain.kind.name(),
        });
    }
    Ok(p)
}

/// The residual scale of each component (see [`ShootingOptions::tolerance`]).
fn scales(p: &Parameters, n: usize) -> Vec<f64> {
    let a = p.terrain.amplitude_m.abs().max(1e-9);
    let w = p.terrain.omega_rad_s;
    (0..n)
        .map(|j| match j {
            0 | 2 => a,
            1 | 3 => a * w,
            _ => 1e-3,
        })
        .collect()
}

fn residual(f: &DVector<f64>, x: &State, s: &[f64]) -> f64 {
    f.iter()
        .enumerate()
        .map(|(j, fj)| fj.abs() / (x.0[j].abs() + s[j]))
        .fold(0.0, f64::max)
}

/// Whether `M`'s air row is `e_airᵀ`: no air passed along the orbit.
fn air_conserved(m: &DMatrix<f64>) -> bool {
    let n = m.nrows();
    n > SPRING_AIR
        && (0..n).all(|j| {
            let e = if j == SPRING_AIR { 1.0 } else { 0.0 };
            (m[(SPRING_AIR, j)] - e).abs() < 1e-9
        })
}

/// The indices Newton solves for.
fn unknowns(n: usize, conserved: bool) -> Vec<usize> {
    (0..n)
        .filter(|&j| !(conserved && j == SPRING_AIR))
        .collect()
}

fn reduced(m: &DMatrix<f64>, idx: &[usize]) -> DMatrix<f64> {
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

/// The flow map over `duration_s` from `x0`.
fn map(
    p: &Parameters,
    x0: &State,
    duration_s: f64,
    options: &ShootingOptions,
    jacobian: bool,
) -> Result<FlowMap, OrbitError> {
    let car = HybridCar::of(p)?;
    let flow = FlowMapOptions {
        jacobian,
        ..options.flow
    };
    flow_map(p, car, x0, duration_s, &flow).map_err(|error| OrbitError::FlowMap {
        omega_rad_s: p.terrain.omega_rad_s,
        error,
    })
}

/// Shoots the period-`k` orbit at `omega_rad_s` from the guess `x0`.
pub fn shoot(
    params: &Parameters,
    omega_rad_s: f64,
    k: u32,
    guess: &State,
    options: &ShootingOptions,
) -> Result<Orbit, OrbitError> {
    if !(1..=MAX_PERIOD_MULTIPLE).contains(&k) {
        return Err(OrbitError::Order { order: k });
    }
    let p = at_frequency(params, omega_rad_s)?;
    let tau = f64::from(k) * TAU / omega_rad_s;
    let mut x = *guess;
    let mut best = f64::INFINITY;
    for it in 0..=options.max_iterations {
        let fm = map(&p, &x, tau, options, true)?;
        let m = fm
            .jacobian
            .clone()
            .unwrap_or_else(|| DMatrix::identity(1, 1));
        let n = m.nrows();
        let s = scales(&p, n);
        let f = DVector::from_fn(n, |j, _| fm.state.0[j] - x.0[j]);
        let res = residual(&f, &x, &s);
        best = best.min(res);
        if res <= options.tolerance {
            return Ok(orbit(&p, k, tau, x, &fm, m, it, res));
        }
        if it == options.max_iterations {
            break;
        }
        let conserved = air_conserved(&m);
        let idx = unknowns(n, conserved);
        let j = reduced(&m, &idx) - DMatrix::identity(idx.len(), idx.len());
        let rhs = DVector::from_fn(idx.len(), |i, _| -f[idx[i]]);
        let step = match j.clone().lu().solve(&rhs) {
            Some(d) if d.iter().all(|v| v.is_finite()) => d,
            _ => match j.svd(true, true).solve(&rhs, 1e-12) {
                Ok(d) => d,
                Err(_) => break,
            },
        };
        // Halve a step that does not lower the residual.
        let mut lambda = 1.0;
        let mut next = None;
        for _ in 0..=LINE_SEARCH_HALVINGS {
            let mut xt = x;
            for (i, &jj) in idx.iter().enumerate() {
                xt.0[jj] += lambda * step[i];
            }
            if let Ok(ft) = map(&p, &xt, tau, options, false) {
                let f = DVector::from_fn(n, |j, _| ft.state.0[j] - xt.0[j]);
                if residual(&f, &xt, &s) < res {
                    next = Some(xt);
                    break;
                }
            }
            lambda *= 0.5;
        }
        match next {
            Some(xt) => x = xt,
            None => break,
        }
    }
    Err(OrbitError::NotConverged {
        omega_rad_s,
        period_multiple: k,
        iterations: options.max_iterations,
        residual: best,
    })
}

#[allow(clippy::too_many_arguments)]
fn orbit(
    p: &Parameters,
    k: u32,
    tau: f64,
    x: State,
    fm: &FlowMap,
    m: DMatrix<f64>,
    iterations: u32,
    residual: f64,
) -> Orbit {
    let (mults, conserved) = multipliers(&m);
    let rs = fm.sprung_range_m.1 - fm.sprung_range_m.0;
    let rt = fm.tire_range_m.1 - fm.tire_range_m.0;
    let w = p.terrain.omega_rad_s;
    Orbit {
        omega_rad_s: w,
        frequency_hz: w / TAU,
        period_multiple: k,
        period_s: tau,
        initial_state: x.0[..m.nrows()].to_vec(),
        stable: mults.iter().all(|m| m.modulus < 1.0),
        multipliers: mults,
        air_conserved: conserved,
        sprung_amplitude_m: rs / 2.0,
        tire_amplitude_m: rt / 2.0,
        transmissibility: if rt > 0.0 { rs / rt } else { 0.0 },
        newton_iterations: iterations,
        residual,
        monodromy: m,
        state: x,
    }
}

/// The state at a driving-period end of a run from rest at `omega_rad_s` that
/// settled (to its steady-state test), and the period multiple it settled on.
pub fn settle(params: &Parameters, omega_rad_s: f64) -> Result<(State, u32), OrbitError> {
    let p = at_frequency(params, omega_rad_s)?;
    let r = simulate(&p, &mut NoRecording).map_err(|error| OrbitError::Settle {
        omega_rad_s,
        error: Box::new(error),
    })?;
    let k = r
        .steady_state
        .filter(|s| s.converged && s.period_multiple > 0)
        .map_or(1, |s| u32::from(s.period_multiple));
    Ok((r.period_state.unwrap_or(r.final_state), k))
}

/// The real multipliers of `o`.
fn reals(o: &Orbit) -> impl Iterator<Item = f64> + '_ {
    o.multipliers
        .iter()
        .filter(|m| m.im.abs() <= 1e-9 * m.modulus.max(1e-300))
        .map(|m| m.re)
}

/// The real multiplier nearest `target`, if any is real.
fn nearest_real(o: &Orbit, target: f64) -> Option<f64> {
    reals(o).min_by(|a, b| (a - target).abs().total_cmp(&(b - target).abs()))
}

/// Whether a real multiplier lies past `target` (±1) outwards: below −1 or above +1.
fn beyond(mu: f64, target: f64) -> bool {
    (mu - target) * target.signum() > 0.0
}

/// The real multiplier past `target` outwards nearest it: the one that has crossed.
/// (Nearest `target` alone can pick the wrong one: a complex pair that meets on the
/// negative axis splits into two reals, one through −1 and one staying inside.)
fn nearest_beyond(o: &Orbit, target: f64) -> Option<f64> {
    reals(o)
        .filter(|&m| beyond(m, target))
        .min_by(|a, b| (a - target).abs().total_cmp(&(b - target).abs()))
}

/// `Π (μ_i − target)`, real for a real monodromy matrix: `det(M − target·I)`.
fn test_function(o: &Orbit, target: f64) -> f64 {
    o.multipliers
        .iter()
        .map(|m| num_complex::Complex64::new(m.re - target, m.im))
        .fold(num_complex::Complex64::new(1.0, 0.0), |a, b| a * b)
        .re
}

/// The unit vector (in the residual's scales) along which `M` multiplies by `mu`.
fn eigenvector(o: &Orbit, mu: f64, s: &[f64]) -> Vec<f64> {
    let n = o.monodromy.nrows();
    let idx = unknowns(n, o.air_conserved);
    let a = reduced(&o.monodromy, &idx) - DMatrix::identity(idx.len(), idx.len()) * mu;
    let svd = a.svd(false, true);
    let mut v = vec![0.0; n];
    if let Some(vt) = svd.v_t {
        let (imin, _) =
            svd.singular_values
                .iter()
                .enumerate()
                .fold(
                    (0, f64::INFINITY),
                    |b, (i, &x)| if x < b.1 { (i, x) } else { b },
                );
        let big = idx
            .iter()
            .enumerate()
            .map(|(i, &j)| vt[(imin, i)].abs() / s[j])
            .fold(0.0, f64::max)
            .max(1e-300);
        for (i, &j) in idx.iter().enumerate() {
            v[j] = vt[(imin, i)] / big;
        }
    }
    v
}

/// What a bifurcation is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum BifurcationKind {
    /// A real multiplier through −1: a period-2k orbit branches off.
    PeriodDoubling,
    /// A real multiplier through +1 (or the branch turns back).
    Fold,
}

/// A bifurcation found along a branch.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Bifurcation {
    /// Which.
    pub kind: BifurcationKind,
    /// Where (rad/s): the crossing interpolated linearly in the multiplier between the
    /// two frequencies that bracket it; a fold found by Newton's failure, the last
    /// frequency reached.
    pub omega_rad_s: f64,
    /// The real multiplier past the crossing (at the bracket's far end) or, at a
    /// failed fold, the last one reached.
    pub multiplier: f64,
}

/// A branch of orbits of one period.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Branch {
    /// The orbits' period over the driving period.
    pub period_multiple: u32,
    /// The orbits, in the order followed (increasing frequency).
    pub points: Vec<Orbit>,
}

/// A bifurcation diagram.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct Diagram {
    /// The branches followed: the period-1 branch(es) first, then those switched to.
    pub branches: Vec<Branch>,
    /// Bifurcations, in the order found.
    pub bifurcations: Vec<Bifurcation>,
}

/// A period doubling to switch at: the grid index past it and its orbit.
struct Switch {
    index: usize,
    orbit: Orbit,
    multiplier: f64,
}

/// What every branch is followed over.
struct Follow<'a> {
    p: &'a Parameters,
    omegas: &'a [f64],
    options: &'a ShootingOptions,
    progress: &'a dyn Fn(usize),
}

/// Follows one branch from its first orbit `first`, at grid index `start`, up the
/// grid (or, `backward`, down it: its points then come back in decreasing ω).
fn follow_branch(
    f: &Follow<'_>,
    start: usize,
    first: Orbit,
    backward: bool,
    bifurcations: &mut Vec<Bifurcation>,
) -> (Branch, Vec<Switch>, usize) {
    let (p, omegas, options, progress) = (f.p, f.omegas, f.options, f.progress);
    let k = first.period_multiple;
    let mut points = vec![first];
    let mut switches = Vec::new();
    if !backward {
        progress(start);
    }
    let mut end = start + 1;
    let mut last_i = start;
    let order: Vec<usize> = if backward {
        (0..start).rev().collect()
    } else {
        (start + 1..omegas.len()).collect()
    };
    for i in order {
        let w = omegas[i];
        let last = &points[points.len() - 1];
        let mut guess = last.state;
        if points.len() >= 2 {
            let before = &points[points.len() - 2];
            let r = (w - last.omega_rad_s) / (last.omega_rad_s - before.omega_rad_s);
            for j in 0..last.initial_state.len() {
                guess.0[j] += r * (last.state.0[j] - before.state.0[j]);
            }
        }
        let o = shoot(p, w, k, &guess, options).or_else(|_| shoot(p, w, k, &last.state, options));
        // A period-k branch (k > 1) that has merged into the period-k/2 orbit ends.
        let o = match o {
            Ok(o) if k > 1 && !distinct_from_half(p, &o, options) => break,
            Ok(o) => o,
            Err(_) => {
                // The branch ends: a fold when the real multiplier nearest +1 was
                // moving to it (or, from a branch's first point, lies above 1/2).
                let b = nearest_real(last, 1.0);
                let a = (points.len() >= 2)
                    .then(|| nearest_real(&points[points.len() - 2], 1.0))
                    .flatten();
                let turning = match (a, b) {
                    (Some(a), Some(b)) => b > 0.0 && (b - 1.0).abs() < (a - 1.0).abs(),
                    (None, Some(b)) => points.len() == 1 && b > 0.5,
                    _ => false,
                };
                if let (true, Some(b)) = (turning, b) {
                    bifurcations.push(Bifurcation {
                        kind: BifurcationKind::Fold,
                        omega_rad_s: last.omega_rad_s,
                        multiplier: b,
                    });
                }
                break;
            }
        };
        // The test functions det(M + I) and det(M − I): a real multiplier through
        // −1 or +1 changes their sign (a complex pair contributes |μ ∓ 1|² > 0).
        for (kind, target) in [
            (BifurcationKind::PeriodDoubling, -1.0),
            (BifurcationKind::Fold, 1.0),
        ] {
            let (a, b) = (test_function(last, target), test_function(&o, target));
            if a * b < 0.0 {
                let s = a / (a - b);
                let count = |x: &Orbit| reals(x).filter(|&m| beyond(m, target)).count();
                let outward = count(&o) > count(last);
                let mu = if outward {
                    nearest_beyond(&o, target)
                } else {
                    nearest_real(&o, target)
                }
                .unwrap_or(target);
                bifurcations.push(Bifurcation {
                    kind,
                    omega_rad_s: last.omega_rad_s + s * (w - last.omega_rad_s),
                    multiplier: mu,
                });
                if kind == BifurcationKind::PeriodDoubling && outward {
                    switches.push(Switch {
                        index: i,
                        orbit: o.clone(),
                        multiplier: mu,
                    });
                } else if kind == BifurcationKind::PeriodDoubling && !points.is_empty() {
                    // Crossing back inside: the doubled branch is on the near side.
                    if let Some(m) = nearest_beyond(last, target) {
                        switches.push(Switch {
                            index: last_i,
                            orbit: last.clone(),
                            multiplier: m,
                        });
                    }
                }
            }
        }
        points.push(o);
        if !backward {
            progress(i);
        }
        end = i + 1;
        last_i = i;
    }
    (
        Branch {
            period_multiple: k,
            points,
        },
        switches,
        end,
    )
}

/// Whether a period-k orbit (k even) is not the period-k/2 orbit run twice:
/// `Φ_{kT/2}(x₀) ≠ x₀` by more than a thousand Newton tolerances.
fn distinct_from_half(p: &Parameters, o: &Orbit, options: &ShootingOptions) -> bool {
    if o.period_multiple % 2 != 0 {
        return true;
    }
    let Ok(pw) = at_frequency(p, o.omega_rad_s) else {
        return false;
    };
    let n = o.initial_state.len();
    let s = scales(&pw, n);
    let half = o.period_s / 2.0;
    map(&pw, &o.state, half, options, false).is_ok_and(|f| {
        let d = DVector::from_fn(n, |j, _| f.state.0[j] - o.state.0[j]);
        residual(&d, &o.state, &s) > 1e3 * options.tolerance
    })
}

/// The doubled orbit at a period doubling: shot with `2kT` from the orbit displaced
/// along the −1 eigenvector, else from a run from rest that settles on period `2k`.
fn doubled(p: &Parameters, sw: &Switch, options: &ShootingOptions) -> Option<Orbit> {
    let k2 = 2 * sw.orbit.period_multiple;
    if k2 > MAX_PERIOD_MULTIPLE {
        return None;
    }
    let w = sw.orbit.omega_rad_s;
    let pw = at_frequency(p, w).ok()?;
    let n = sw.orbit.initial_state.len();
    let s = scales(&pw, n);
    let v = eigenvector(&sw.orbit, sw.multiplier, &s);
    let distinct = |o: &Orbit| distinct_from_half(&pw, o, options);
    for delta in [0.05, 0.2, 0.5] {
        for sign in [1.0, -1.0] {
            let mut x = sw.orbit.state;
            for j in 0..n {
                x.0[j] += sign * delta * v[j] * s[j];
            }
            if let Ok(o) = shoot(&pw, w, k2, &x, options) {
                if distinct(&o) {
                    return Some(o);
                }
            }
        }
    }
    let (x, _) = settle(&pw, w).ok()?;
    shoot(&pw, w, k2, &x, options).ok().filter(distinct)
}

/// Follows the periodic orbit of `params` over `omegas_rad_s` (increasing), from a
/// run from rest at the first frequency; switches at each period doubling to the
/// doubled branch and follows it on. `progress` gets the grid index of each orbit found.
pub fn follow_orbits(
    params: &Parameters,
    omegas_rad_s: &[f64],
    options: &ShootingOptions,
    progress: &dyn Fn(usize),
) -> Result<Diagram, OrbitError> {
    let mut diagram = Diagram::default();
    let follow = Follow {
        p: params,
        omegas: omegas_rad_s,
        options,
        progress,
    };
    let Some(&w0) = omegas_rad_s.first() else {
        return Ok(diagram);
    };
    // An orbit's transmissibility is measured as a sweep's: a moving terrain, a
    // whole period in the settling run.
    let at_w0 = at_frequency(params, w0)?;
    crate::analysis::sweep::check_band(&at_w0, omegas_rad_s).map_err(|(_, e)| e)?;
    let (x0, _) = settle(params, w0)?;
    let mut start = 0;
    let mut first = shoot(params, w0, 1, &x0, options)?;
    let mut pending: Vec<Switch> = Vec::new();
    loop {
        // A branch picked up after a break is followed down the grid too, to the
        // fold where it turns back (the jump of a sweep coming down).
        let mut below = if start > 0 {
            let (b, s, _) = follow_branch(
                &follow,
                start,
                first.clone(),
                true,
                &mut diagram.bifurcations,
            );
            pending.extend(s);
            b.points
        } else {
            Vec::new()
        };
        let (mut branch, switches, end) =
            follow_branch(&follow, start, first, false, &mut diagram.bifurcations);
        if below.len() > 1 {
            below.reverse();
            below.pop();
            below.append(&mut branch.points);
            branch.points = below;
        }
        diagram.branches.push(branch);
        pending.extend(switches);
        // The period-1 branch broke off: pick it up again from a run from rest.
        let next = (end..omegas_rad_s.len()).find_map(|i| {
            let w = omegas_rad_s[i];
            let (x, _) = settle(params, w).ok()?;
            shoot(params, w, 1, &x, options).ok().map(|o| (i, o))
        });
        match next {
            Some((i, o)) => {
                start = i;
                first = o;
            }
            None => break,
        }
    }
    while let Some(sw) = pending.pop() {
        if let Some(o) = doubled(params, &sw, options) {
            let (branch, more, _) =
                follow_branch(&follow, sw.index, o, false, &mut diagram.bifurcations);
            diagram.branches.push(branch);
            pending.extend(more);
        }
    }
    Ok(diagram)
}
