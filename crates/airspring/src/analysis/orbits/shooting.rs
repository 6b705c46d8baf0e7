//! Shooting: the periodic orbit at one driving frequency by Newton on the flow
//! map over k driving periods ([`super`]).

use std::f64::consts::TAU;

use nalgebra::{DMatrix, DVector};
use serde::Serialize;

use crate::error::{InvalidParameters, TerrainError};
use crate::excitation::Terrain;
use crate::model::HybridCar;
use crate::params::{IntegratorKind, Parameters};
use crate::physics::State;
use crate::run::variational::{flow_map, FlowMap, FlowMapError, FlowMapOptions};
use crate::run::{simulate, NoRecording};

use super::floquet::{air_conserved, multipliers, reduced, unknowns, Multiplier};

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
pub(super) fn at_frequency(
    params: &Parameters,
    omega_rad_s: f64,
) -> Result<Parameters, OrbitError> {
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
pub(super) fn scales(p: &Parameters, n: usize) -> Vec<f64> {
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

pub(super) fn residual(f: &DVector<f64>, x: &State, s: &[f64]) -> f64 {
    f.iter()
        .enumerate()
        .map(|(j, fj)| fj.abs() / (x.0[j].abs() + s[j]))
        .fold(0.0, f64::max)
}

/// The flow map over `duration_s` from `x0`.
pub(super) fn map(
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
pub(super) fn orbit(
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
