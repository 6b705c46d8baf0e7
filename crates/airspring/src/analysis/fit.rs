//! Fitting the model to bench data (the thesis, "Testing models": the model was
//! tuned by adjusting the damping coefficient, the accumulator volume and the
//! flow dead band until its transmissibility curves matched the rig's).
//!
//! - The data ([`FitData`]) are settled transmissibilities at driving
//!   frequencies for one or more configurations, and optionally impulse results.
//! - Each value gives a relative residual `(simulated − measured) / measured`;
//!   the misfit is their sum of squares, over all configurations at once. The
//!   simulated transmissibility is the settled max/min amplitude ratio of the
//!   thesis measurement ([`crate::measure::Measurement::transmissibility_maxmin`]),
//!   the quantity a bench recording gives.
//! - The misfit is minimised over the chosen [`FitParameter`]s with argmin's
//!   Nelder–Mead, each parameter kept within its bounds by the transformation
//!   `x = lo + (hi − lo)(1 + sin u)/2` (as MINUIT does), from the starting values
//!   of the base parameter set.
//! - At the optimum, the Jacobian of the residuals by central differences gives
//!   the approximate covariance `s² (JᵀJ)⁻¹`, `s² = Σr²/(m − p)`, hence standard
//!   errors and correlations.
//!
//! The data points of one evaluation are simulated in parallel (rayon) and
//! gathered in input order; the optimiser is deterministic, so a fit is
//! deterministic for a given input.
//!
//! ```no_run
//! use airspring::analysis::fit::{fit, parse_parameter_list, FitOptions, FitProblem};
//! use airspring::io::fit_data::FitData;
//! use airspring::Parameters;
//!
//! let data = FitData::parse(&std::fs::read_to_string("bench.csv").unwrap())?;
//! let params = parse_parameter_list("cs,accumulator_volume,dead_band")?;
//! let problem = FitProblem::new(Parameters::thesis(), data, params, &[], FitOptions::default())?;
//! let result = fit(&problem, &mut |p| eprintln!("{} evaluations", p.evaluations))?;
//! for (p, v) in result.parameters.iter().zip(&result.fitted) {
//!     println!("{} = {v} {}", p.name(), p.si_unit());
//! }
//! # Ok::<(), airspring::Error>(())
//! ```

use std::cell::RefCell;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

use argmin::core::observers::{Observe, ObserverMode};
use argmin::core::{CostFunction, Executor, State, KV};
use argmin::solver::neldermead::NelderMead;
use rayon::prelude::*;
use serde::Serialize;

use crate::analysis::fit_points::{Configuration, DataPoint, FitData, Observation};
use crate::analysis::impulse::{simulate_impulse, Excitation, ImpulseOptions};
use crate::error::FitError;
use crate::params::Parameters;
use crate::run::{simulate, NoRecording};
use crate::units::{M3_PER_FT3, NS_M_PER_LBFS_FT};

/// A parameter the fit can adjust.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FitParameter {
    /// `vehicle.spring_damping_n_s_m`, the spring's viscous loss c_s.
    Cs,
    /// `air_spring.accumulator_volume_m3`.
    AccumulatorVolume,
    /// `orifice.dead_band`.
    DeadBand,
    /// `orifice.discharge_coefficient`.
    DischargeCoefficient,
    /// `vehicle.tire_frequency_rad_s`.
    TireFrequency,
    /// `vehicle.tire_damping_ratio`.
    TireDampingRatio,
    /// `pipe.inner_diameter_m`.
    PipeDiameter,
    /// `gas.heat_time_constant_s`.
    HeatTimeConstant,
    /// `gas.polytropic_exponent`.
    PolytropicExponent,
}

impl FitParameter {
    /// All of them, in the order `--params` lists them.
    pub const ALL: [FitParameter; 9] = [
        FitParameter::Cs,
        FitParameter::AccumulatorVolume,
        FitParameter::DeadBand,
        FitParameter::DischargeCoefficient,
        FitParameter::TireFrequency,
        FitParameter::TireDampingRatio,
        FitParameter::PipeDiameter,
        FitParameter::HeatTimeConstant,
        FitParameter::PolytropicExponent,
    ];

    /// The name `--params` uses.
    pub fn name(self) -> &'static str {
        match self {
            FitParameter::Cs => "cs",
            FitParameter::AccumulatorVolume => "accumulator_volume",
            FitParameter::DeadBand => "dead_band",
            FitParameter::DischargeCoefficient => "discharge_coefficient",
            FitParameter::TireFrequency => "tire_frequency",
            FitParameter::TireDampingRatio => "tire_damping_ratio",
            FitParameter::PipeDiameter => "pipe_diameter",
            FitParameter::HeatTimeConstant => "heat_time_constant",
            FitParameter::PolytropicExponent => "polytropic_exponent",
        }
    }

    /// Parses a name as [`Self::name`] gives it.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|p| p.name() == name)
    }

    /// All names, for messages.
    pub fn known_names() -> String {
        Self::ALL.map(Self::name).join(", ")
    }

    /// The config key it sets.
    pub fn key(self) -> &'static str {
        match self {
            FitParameter::Cs => "vehicle.spring_damping_n_s_m",
            FitParameter::AccumulatorVolume => "air_spring.accumulator_volume_m3",
            FitParameter::DeadBand => "orifice.dead_band",
            FitParameter::DischargeCoefficient => "orifice.discharge_coefficient",
            FitParameter::TireFrequency => "vehicle.tire_frequency_rad_s",
            FitParameter::TireDampingRatio => "vehicle.tire_damping_ratio",
            FitParameter::PipeDiameter => "pipe.inner_diameter_m",
            FitParameter::HeatTimeConstant => "gas.heat_time_constant_s",
            FitParameter::PolytropicExponent => "gas.polytropic_exponent",
        }
    }

    /// The SI unit (`1` for a ratio).
    pub fn si_unit(self) -> &'static str {
        match self {
            FitParameter::Cs => "N·s/m",
            FitParameter::AccumulatorVolume => "m³",
            FitParameter::TireFrequency => "rad/s",
            FitParameter::PipeDiameter => "m",
            FitParameter::HeatTimeConstant => "s",
            _ => "1",
        }
    }

    /// The thesis's unit.
    pub fn thesis_unit(self) -> &'static str {
        match self {
            FitParameter::Cs => "lbf·s/ft",
            FitParameter::AccumulatorVolume => "ft³",
            FitParameter::TireFrequency => "rad/s",
            FitParameter::PipeDiameter => "in",
            FitParameter::HeatTimeConstant => "s",
            _ => "1",
        }
    }

    /// A value in SI converted to the thesis's unit.
    pub fn to_thesis(self, si: f64) -> f64 {
        match self {
            FitParameter::Cs => si / NS_M_PER_LBFS_FT,
            FitParameter::AccumulatorVolume => si / M3_PER_FT3,
            FitParameter::PipeDiameter => si / crate::units::M_PER_IN,
            _ => si,
        }
    }

    /// Its value in a parameter set (SI).
    pub fn get(self, p: &Parameters) -> f64 {
        match self {
            FitParameter::Cs => p.vehicle.spring_damping_n_s_m,
            FitParameter::AccumulatorVolume => p.air_spring.accumulator_volume_m3,
            FitParameter::DeadBand => p.orifice.dead_band,
            FitParameter::DischargeCoefficient => p.orifice.discharge_coefficient,
            FitParameter::TireFrequency => p.vehicle.tire_frequency_rad_s,
            FitParameter::TireDampingRatio => p.vehicle.tire_damping_ratio,
            FitParameter::PipeDiameter => p.pipe.inner_diameter_m,
            FitParameter::HeatTimeConstant => p.gas.heat_time_constant_s,
            FitParameter::PolytropicExponent => p.polytropic_exponent(),
        }
    }

    /// Sets its value in a parameter set (SI).
    pub fn set(self, p: &mut Parameters, v: f64) {
        match self {
            FitParameter::Cs => p.vehicle.spring_damping_n_s_m = v,
            FitParameter::AccumulatorVolume => p.air_spring.accumulator_volume_m3 = v,
            FitParameter::DeadBand => p.orifice.dead_band = v,
            FitParameter::DischargeCoefficient => p.orifice.discharge_coefficient = v,
            FitParameter::TireFrequency => p.vehicle.tire_frequency_rad_s = v,
            FitParameter::TireDampingRatio => p.vehicle.tire_damping_ratio = v,
            FitParameter::PipeDiameter => p.pipe.inner_diameter_m = v,
            FitParameter::HeatTimeConstant => p.gas.heat_time_constant_s = v,
            FitParameter::PolytropicExponent => p.gas.polytropic_exponent = Some(v),
        }
    }

    /// Default bounds (SI): wide, physical ranges around the thesis's values.
    pub fn default_bounds(self) -> (f64, f64) {
        match self {
            // Thesis: 9–16 lbf·s/ft.
            FitParameter::Cs => (1.0 * NS_M_PER_LBFS_FT, 60.0 * NS_M_PER_LBFS_FT),
            // Thesis: 0.08 ft³ measured, tuned lower (.055).
            FitParameter::AccumulatorVolume => (0.005 * M3_PER_FT3, 0.5 * M3_PER_FT3),
            // Below about 3e-4 the adaptive run's sliding treatment needs many events per
            // cycle (issue 5 note); a band of 0 is the thesis formula's 0/0.
            FitParameter::DeadBand => (1e-3, 0.1),
            FitParameter::DischargeCoefficient => (0.05, 1.0),
            FitParameter::TireFrequency => (10.0, 300.0),
            FitParameter::TireDampingRatio => (0.0, 1.0),
            // 1 mm (a capillary) to 2 in (a duct).
            FitParameter::PipeDiameter => (1e-3, 0.05),
            // 0.05 s (nearly isothermal at a suspension's frequencies) to 100 s (adiabatic).
            FitParameter::HeatTimeConstant => (0.05, 100.0),
            // Isothermal to isentropic (for γ = 1.4, the thesis's).
            FitParameter::PolytropicExponent => (1.0, 1.4),
        }
    }
}

/// Parses `cs,accumulator_volume,dead_band`.
pub fn parse_parameter_list(list: &str) -> Result<Vec<FitParameter>, FitError> {
    let mut out = Vec::new();
    for name in list.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let p = FitParameter::from_name(name).ok_or_else(|| FitError::UnknownParameter {
            name: name.to_string(),
            known: FitParameter::known_names(),
        })?;
        if out.contains(&p) {
            return Err(FitError::DuplicateParameter {
                name: name.to_string(),
            });
        }
        out.push(p);
    }
    if out.is_empty() {
        return Err(FitError::NoParameters);
    }
    Ok(out)
}

/// Parses one `NAME=LO:HI` (SI) and checks `LO < HI`.
pub fn parse_bounds(spec: &str) -> Result<(FitParameter, f64, f64), FitError> {
    let malformed = |reason: &str| FitError::BadBounds {
        name: spec.to_string(),
        lo: f64::NAN,
        hi: f64::NAN,
        reason: reason.to_string(),
    };
    let (name, range) = spec
        .split_once('=')
        .ok_or_else(|| malformed("expected NAME=LO:HI"))?;
    let name = name.trim();
    let p = FitParameter::from_name(name).ok_or_else(|| FitError::UnknownParameter {
        name: name.to_string(),
        known: FitParameter::known_names(),
    })?;
    let (lo, hi) = range
        .split_once(':')
        .ok_or_else(|| malformed("expected NAME=LO:HI"))?;
    let num = |s: &str| {
        s.trim()
            .parse::<f64>()
            .map_err(|_| malformed(&format!("`{}` is not a number", s.trim())))
    };
    let (lo, hi) = (num(lo)?, num(hi)?);
    check_bounds(p, lo, hi)?;
    Ok((p, lo, hi))
}

fn check_bounds(p: FitParameter, lo: f64, hi: f64) -> Result<(), FitError> {
    let bad = |reason: &str| FitError::BadBounds {
        name: p.name().to_string(),
        lo,
        hi,
        reason: reason.to_string(),
    };
    if !(lo.is_finite() && hi.is_finite()) {
        return Err(bad("bounds must be finite numbers"));
    }
    if lo >= hi {
        return Err(bad("the lower bound must be below the upper (LO < HI)"));
    }
    let (dlo, _) = p.default_bounds();
    if lo < 0.0 || (dlo > 0.0 && lo <= 0.0) {
        return Err(bad(if dlo > 0.0 {
            "this parameter must stay > 0"
        } else {
            "this parameter must stay ≥ 0"
        }));
    }
    match p {
        FitParameter::DeadBand if hi >= 1.0 => Err(bad("the dead band must stay < 1")),
        FitParameter::DischargeCoefficient if hi > 1.0 => {
            Err(bad("the discharge coefficient must stay ≤ 1"))
        }
        FitParameter::PolytropicExponent if lo < 1.0 => {
            Err(bad("the polytropic exponent must stay ≥ 1 (isothermal)"))
        }
        _ => Ok(()),
    }
}

/// Settings of the optimiser.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FitOptions {
    /// Nelder–Mead iterations at most.
    pub max_iterations: u64,
    /// Stop when the standard deviation of the misfit over the simplex falls below
    /// this fraction of the starting misfit.
    pub tolerance_rel: f64,
    /// Relative size of the starting simplex (fraction of each starting value).
    pub simplex_step_rel: f64,
    /// Restarts of Nelder–Mead from its best point (each with half the simplex).
    pub restarts: u32,
    /// Relative step of the finite differences for the Jacobian.
    pub jacobian_step_rel: f64,
    /// How impulse rows are simulated (their velocity comes from the row).
    pub impulse: ImpulseOptions,
}

impl Default for FitOptions {
    fn default() -> Self {
        Self {
            max_iterations: 300,
            tolerance_rel: 1e-5,
            simplex_step_rel: 0.2,
            restarts: 3,
            jacobian_step_rel: 1e-2,
            impulse: ImpulseOptions::default(),
        }
    }
}

/// A fit ready to run: base parameters, data, what to fit within which bounds.
#[derive(Debug, Clone)]
pub struct FitProblem {
    /// The parameters everything else comes from (run, vehicle, …).
    pub base: Parameters,
    /// The measured points.
    pub data: FitData,
    /// Fitted parameters, in order.
    pub parameters: Vec<FitParameter>,
    /// Their bounds (SI), in the same order.
    pub bounds: Vec<(f64, f64)>,
    /// Optimiser settings.
    pub options: FitOptions,
}

impl FitProblem {
    /// Checks a fit: bounds for fitted parameters only, enough data values, every
    /// configuration a valid parameter set. `bounds` override the defaults.
    pub fn new(
        base: Parameters,
        data: FitData,
        parameters: Vec<FitParameter>,
        bounds: &[(FitParameter, f64, f64)],
        options: FitOptions,
    ) -> crate::Result<Self> {
        if parameters.is_empty() {
            return Err(FitError::NoParameters.into());
        }
        // The counts before anything runs (their product sizes the progress report).
        let max_it = crate::limits::MAX_ITERATIONS;
        if !(1..=max_it).contains(&options.max_iterations) {
            return Err(FitError::Count {
                what: "--max-iterations",
                value: options.max_iterations,
                min: 1,
                max: max_it,
            }
            .into());
        }
        let max_restarts = crate::limits::MAX_FIT_RESTARTS;
        if options.restarts > max_restarts {
            return Err(FitError::Count {
                what: "restarts",
                value: u64::from(options.restarts),
                min: 0,
                max: u64::from(max_restarts),
            }
            .into());
        }
        base.validate()?;
        let fitted = || {
            parameters
                .iter()
                .map(|p| p.name())
                .collect::<Vec<_>>()
                .join(", ")
        };
        for (p, lo, hi) in bounds {
            if !parameters.contains(p) {
                return Err(FitError::BoundsForUnfitted {
                    name: p.name().to_string(),
                    fitted: fitted(),
                }
                .into());
            }
            check_bounds(*p, *lo, *hi)?;
        }
        let bounds: Vec<(f64, f64)> = parameters
            .iter()
            .map(|p| {
                bounds
                    .iter()
                    .rev()
                    .find(|(q, _, _)| q == p)
                    .map_or(p.default_bounds(), |(_, lo, hi)| (*lo, *hi))
            })
            .collect();
        let values = data.values();
        if values < parameters.len() {
            return Err(FitError::TooFewPoints {
                points: values,
                params: parameters.len(),
            }
            .into());
        }
        for point in &data.points {
            let p = point_parameters(&base, point);
            if let Err(e) = p.validate() {
                return Err(FitError::BadPoint {
                    row: point.row,
                    line: point.line,
                    label: point.config.label(),
                    reason: e
                        .problems
                        .iter()
                        .map(|q| q.to_string())
                        .collect::<Vec<_>>()
                        .join("; "),
                }
                .into());
            }
        }
        Ok(Self {
            base,
            data,
            parameters,
            bounds,
            options,
        })
    }

    /// The starting values (SI): the base's, moved into the bounds if outside.
    pub fn start(&self) -> Vec<f64> {
        self.parameters
            .iter()
            .zip(&self.bounds)
            .map(|(p, &(lo, hi))| {
                let v = p.get(&self.base);
                if v < lo || v > hi {
                    0.5 * (lo + hi)
                } else {
                    v
                }
            })
            .collect()
    }

    /// The base parameters with fitted values `x` (SI) set.
    pub fn with_values(&self, x: &[f64]) -> Parameters {
        let mut p = self.base;
        for (q, v) in self.parameters.iter().zip(x) {
            q.set(&mut p, *v);
        }
        p
    }

    /// The residuals at `x` (SI), one a measured value, in data order.
    pub fn residuals(&self, x: &[f64]) -> Result<Vec<Residual>, (usize, crate::Error)> {
        let params = self.with_values(x);
        let per_point: Vec<crate::Result<Vec<Residual>>> = self
            .data
            .points
            .par_iter()
            .map(|pt| point_residuals(&params, pt, &self.options.impulse))
            .collect();
        let mut out = Vec::with_capacity(self.data.values());
        for (i, r) in per_point.into_iter().enumerate() {
            out.extend(r.map_err(|e| (i, e))?);
        }
        Ok(out)
    }
}

/// The parameters of one data point's configuration.
fn point_parameters(base: &Parameters, point: &DataPoint) -> Parameters {
    let mut p = *base;
    p.control.law = point.config.law;
    let d = point.config.orifice_diameter_m;
    if !d.is_nan() {
        p.orifice.open_diameter_m = d;
    }
    match point.observation {
        Observation::Transmissibility { omega_rad_s, .. } => p.terrain.omega_rad_s = omega_rad_s,
        Observation::Stiffness { .. } => {
            // As `airspring stiffness`: the rig integrates adaptively, and opens a
            // closed scenario to 0.5 in unless the row names the orifice.
            p.solver.integrator = crate::params::IntegratorKind::Adaptive;
            p.solver.pressure_lag = None;
            if d.is_nan() && p.orifice.open_diameter_m == 0.0 {
                p.orifice.open_diameter_m = 0.5 * crate::units::M_PER_IN;
            }
        }
        Observation::Impulse { .. } => {}
    }
    p
}

/// What the model says for one data point, and how far that is from the data.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Residual {
    /// 1-based data row.
    pub row: usize,
    /// `transmissibility`, `damped_frequency_rad_s` or `damping_ratio`.
    pub quantity: &'static str,
    /// The measured value.
    pub measured: f64,
    /// The simulated value.
    pub simulated: f64,
    /// `(simulated − measured) / measured`.
    pub relative: f64,
}

fn residual(row: usize, quantity: &'static str, measured: f64, simulated: f64) -> Residual {
    Residual {
        row,
        quantity,
        measured,
        simulated,
        relative: (simulated - measured) / measured,
    }
}

fn point_residuals(
    params: &Parameters,
    point: &DataPoint,
    impulse: &ImpulseOptions,
) -> crate::Result<Vec<Residual>> {
    let p = point_parameters(params, point);
    match point.observation {
        Observation::Transmissibility { value, .. } => {
            let report = simulate(&p, &mut NoRecording)?;
            Ok(vec![residual(
                point.row,
                "transmissibility",
                value,
                report
                    .measurement
                    .unwrap_or_default()
                    .transmissibility_maxmin,
            )])
        }
        Observation::Impulse {
            velocity_m_s,
            damped_frequency_rad_s,
            damping_ratio,
        } => {
            let opts = ImpulseOptions {
                excitation: Excitation::Velocity(velocity_m_s),
                ..*impulse
            };
            let r = simulate_impulse(&p, &opts)?.response;
            let mut out = Vec::new();
            if let Some(wd) = damped_frequency_rad_s {
                out.push(residual(
                    point.row,
                    "damped_frequency_rad_s",
                    wd,
                    r.damped_frequency_rad_s,
                ));
            }
            if let Some(z) = damping_ratio {
                out.push(residual(point.row, "damping_ratio", z, r.damping_ratio));
            }
            Ok(out)
        }
        Observation::Stiffness {
            frequency_hz,
            amplitude_m,
            stiffness_n_m,
            loss_angle_deg,
        } => {
            let settings = crate::analysis::stiffness::StiffnessSettings::new(amplitude_m);
            let k = crate::analysis::stiffness::stiffness_at(&p, &settings, frequency_hz)?;
            let mut out = vec![residual(
                point.row,
                "stiffness_n_m",
                stiffness_n_m,
                k.stiffness_n_m,
            )];
            if let Some(phi) = loss_angle_deg {
                // An angle near 0 has no scale of its own: its residual is relative to
                // max(|φ|, 1°).
                let mut r = residual(point.row, "loss_angle_deg", phi, k.loss_angle_deg);
                r.relative = (k.loss_angle_deg - phi) / phi.abs().max(1.0);
                out.push(r);
            }
            Ok(out)
        }
    }
}

/// Where a fit is, for a progress bar.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FitProgress {
    /// Nelder–Mead iterations done.
    pub iteration: u64,
    /// Iterations at most, over all restarts (the fit usually stops well before).
    pub max_iterations: u64,
    /// Misfit evaluations so far (each simulates every data point).
    pub evaluations: u64,
    /// RMS of the relative residuals at the best point so far.
    pub best_residual_rms: f64,
}

/// A finished fit.
#[derive(Debug, Clone, PartialEq)]
pub struct FitResult {
    /// Fitted parameters, in order.
    pub parameters: Vec<FitParameter>,
    /// Their bounds (SI).
    pub bounds: Vec<(f64, f64)>,
    /// Starting values (SI).
    pub start: Vec<f64>,
    /// Fitted values (SI).
    pub fitted: Vec<f64>,
    /// Approximate standard errors (SI), `None` where the data do not determine the
    /// parameter (singular `JᵀJ`) or there are no degrees of freedom left.
    pub std_error: Vec<Option<f64>>,
    /// Correlation matrix of the fitted parameters, if the covariance exists.
    pub correlation: Option<Vec<Vec<f64>>>,
    /// RMS of the relative residuals at the start.
    pub start_residual_rms: f64,
    /// RMS of the relative residuals at the optimum.
    pub residual_rms: f64,
    /// The residuals at the optimum.
    pub residuals: Vec<Residual>,
    /// Nelder–Mead iterations.
    pub iterations: u64,
    /// Misfit evaluations (not counting the Jacobian's).
    pub evaluations: u64,
    /// Why the optimiser stopped.
    pub termination: String,
    /// Whether a fitted value lies within 0.1% of the bound range from a bound.
    pub at_bound: Vec<bool>,
    /// The base parameters with the fitted values.
    pub fitted_parameters: Parameters,
}

/// Bounded transformation `x = lo + (hi − lo)(1 + sin u)/2`.
fn to_x(u: f64, (lo, hi): (f64, f64)) -> f64 {
    lo + (hi - lo) * 0.5 * (1.0 + u.sin())
}

fn to_u(x: f64, (lo, hi): (f64, f64)) -> f64 {
    let s = (2.0 * (x - lo) / (hi - lo) - 1.0).clamp(-1.0 + 1e-9, 1.0 - 1e-9);
    s.asin()
}

fn rms(r: &[Residual]) -> f64 {
    (r.iter().map(|r| r.relative * r.relative).sum::<f64>() / r.len() as f64).sqrt()
}

/// The misfit as argmin sees it: `u` (transformed) → Σ r².
struct Misfit<'a, 'p> {
    problem: &'a FitProblem,
    iteration: Arc<AtomicU64>,
    state: &'a RefCell<(u64, f64)>,
    progress: &'a RefCell<&'p mut dyn FnMut(&FitProgress)>,
    stop: &'a dyn Fn() -> bool,
}

/// Misfit of a point where a run fails: far above any real misfit, finite.
const FAILED_RUN_MISFIT: f64 = 1e12;

impl CostFunction for Misfit<'_, '_> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, u: &Vec<f64>) -> Result<f64, argmin::core::Error> {
        if (self.stop)() {
            return Err(argmin::core::Error::msg("the fit was stopped"));
        }
        let x: Vec<f64> = u
            .iter()
            .zip(&self.problem.bounds)
            .map(|(u, b)| to_x(*u, *b))
            .collect();
        let (cost, rms_now) = match self.problem.residuals(&x) {
            Ok(r) => {
                let c = r.iter().map(|r| r.relative * r.relative).sum::<f64>();
                (c, rms(&r))
            }
            Err(_) => (FAILED_RUN_MISFIT, f64::INFINITY),
        };
        let mut st = self.state.borrow_mut();
        st.0 += 1;
        if rms_now < st.1 {
            st.1 = rms_now;
        }
        let info = FitProgress {
            iteration: self.iteration.load(Ordering::Relaxed),
            max_iterations: self.problem.options.max_iterations
                * (u64::from(self.problem.options.restarts) + 1),
            evaluations: st.0,
            best_residual_rms: st.1,
        };
        drop(st);
        (self.progress.borrow_mut())(&info);
        Ok(cost)
    }
}

/// Counts iterations over all restarts for the progress report: `offset` is the
/// iterations of the earlier rounds.
struct IterationCounter(Arc<AtomicU64>, u64);

impl<I: State> Observe<I> for IterationCounter {
    fn observe_iter(&mut self, state: &I, _kv: &KV) -> Result<(), argmin::core::Error> {
        self.0
            .store(self.1 + state.get_iter() + 1, Ordering::Relaxed);
        Ok(())
    }
}

/// Runs a fit; `progress` hears of every misfit evaluation.
pub fn fit(
    problem: &FitProblem,
    progress: &mut dyn FnMut(&FitProgress),
) -> crate::Result<FitResult> {
    let result = fit_until(problem, progress, &|| false)?;
    Ok(result.expect("a fit that is never stopped finishes"))
}

/// [`fit`], asking `stop` before every misfit evaluation: once it says yes, the
/// fit ends there and returns `None` (for a front end that lets a person
/// interrupt a long fit).
pub fn fit_until(
    problem: &FitProblem,
    progress: &mut dyn FnMut(&FitProgress),
    stop: &dyn Fn() -> bool,
) -> crate::Result<Option<FitResult>> {
    let start = problem.start();
    let start_residuals = problem
        .residuals(&start)
        .map_err(|(i, e)| FitError::StartFailed {
            point: describe(&problem.data.points[i]),
            message: e.to_string(),
        })?;
    let start_cost: f64 = start_residuals
        .iter()
        .map(|r| r.relative * r.relative)
        .sum();
    let start_rms = rms(&start_residuals);

    let iteration = Arc::new(AtomicU64::new(0));
    let counters = RefCell::new((0u64, start_rms));
    let progress = RefCell::new(progress);
    let mut best_u: Vec<f64> = start
        .iter()
        .zip(&problem.bounds)
        .map(|(x, b)| to_u(*x, *b))
        .collect();
    let mut best_cost = start_cost;
    let mut iterations = 0;
    let mut termination = String::new();
    // Nelder–Mead, restarted from its best point with a fresh simplex (half the
    // size each time) while a restart still lowers the misfit by more than
    // 0.1%: the dead band's sliding mode makes the misfit slightly rough, and a
    // simplex can shrink onto a small pit of it.
    for round in 0..=problem.options.restarts {
        let step = problem.options.simplex_step_rel * 0.5f64.powi(round as i32);
        let simplex = simplex_around(&best_u, &problem.bounds, step);
        let misfit = Misfit {
            problem,
            iteration: iteration.clone(),
            state: &counters,
            progress: &progress,
            stop,
        };
        let solver = NelderMead::new(simplex)
            .with_sd_tolerance(problem.options.tolerance_rel * start_cost.max(f64::MIN_POSITIVE))
            .map_err(|e| FitError::Optimiser(e.to_string()))?;
        let result = Executor::new(misfit, solver)
            .configure(|s| s.max_iters(problem.options.max_iterations))
            .add_observer(
                IterationCounter(iteration.clone(), iterations),
                ObserverMode::Always,
            )
            .run();
        if stop() {
            return Ok(None);
        }
        let result = result.map_err(|e| FitError::Optimiser(e.to_string()))?;
        let state = result.state();
        iterations += state.get_iter();
        termination = state
            .get_termination_reason()
            .map_or("not stopped".to_string(), |r| r.text().to_string());
        let round_cost = state.get_best_cost();
        let improved = best_cost - round_cost;
        if round_cost < best_cost {
            if let Some(u) = state.get_best_param() {
                best_u = u.clone();
            }
            best_cost = round_cost;
        }
        if round > 0 && improved < 1e-3 * best_cost {
            break;
        }
    }
    let evaluations = counters.borrow().0;
    let fitted: Vec<f64> = best_u
        .iter()
        .zip(&problem.bounds)
        .map(|(u, b)| to_x(*u, *b))
        .collect();
    let residuals = problem
        .residuals(&fitted)
        .map_err(|(i, e)| FitError::StartFailed {
            point: describe(&problem.data.points[i]),
            message: e.to_string(),
        })?;
    let (std_error, correlation) = uncertainty(problem, &fitted, &residuals);
    let at_bound = fitted
        .iter()
        .zip(&problem.bounds)
        .map(|(x, (lo, hi))| (x - lo).min(hi - x) < 1e-3 * (hi - lo))
        .collect();
    Ok(Some(FitResult {
        parameters: problem.parameters.clone(),
        bounds: problem.bounds.clone(),
        start,
        fitted_parameters: problem.with_values(&fitted),
        fitted,
        std_error,
        correlation,
        start_residual_rms: start_rms,
        residual_rms: rms(&residuals),
        residuals,
        iterations,
        evaluations,
        termination,
        at_bound,
    }))
}

/// A simplex in transformed coordinates: `u` and, for each parameter, a step of
/// `step_rel` of its value (of its bound range if the value is 0), turned back if
/// it would leave the bounds.
fn simplex_around(u0: &[f64], bounds: &[(f64, f64)], step_rel: f64) -> Vec<Vec<f64>> {
    let mut simplex = vec![u0.to_vec()];
    for i in 0..u0.len() {
        let (lo, hi) = bounds[i];
        let x = to_x(u0[i], bounds[i]);
        let step = step_rel * if x != 0.0 { x.abs() } else { hi - lo };
        let mut xi = x + step;
        if xi >= hi - 1e-6 * (hi - lo) {
            xi = x - step;
        }
        let xi = xi.clamp(lo + 1e-6 * (hi - lo), hi - 1e-6 * (hi - lo));
        let mut v = u0.to_vec();
        v[i] = to_u(xi, bounds[i]);
        if v[i] == u0[i] {
            v[i] += 0.1;
        }
        simplex.push(v);
    }
    simplex
}

fn describe(p: &DataPoint) -> String {
    match p.observation {
        Observation::Transmissibility { omega_rad_s, .. } => format!(
            "data row {} ({}, ω = {omega_rad_s} rad/s)",
            p.row,
            p.config.label()
        ),
        Observation::Impulse { velocity_m_s, .. } => format!(
            "data row {} ({}, impulse {velocity_m_s} m/s)",
            p.row,
            p.config.label()
        ),
        Observation::Stiffness {
            frequency_hz,
            amplitude_m,
            ..
        } => format!(
            "data row {} ({}, rig {frequency_hz} Hz, X = {amplitude_m} m)",
            p.row,
            p.config.label()
        ),
    }
}

type Uncertainty = (Vec<Option<f64>>, Option<Vec<Vec<f64>>>);

/// Standard errors and correlations from the Jacobian at `x` (central differences,
/// one-sided at a bound).
fn uncertainty(problem: &FitProblem, x: &[f64], r0: &[Residual]) -> Uncertainty {
    let (m, n) = (r0.len(), x.len());
    let none = (vec![None; n], None);
    if m <= n {
        return none;
    }
    let mut jac = vec![vec![0.0; n]; m];
    for j in 0..n {
        let (lo, hi) = problem.bounds[j];
        let h = problem.options.jacobian_step_rel * if x[j] != 0.0 { x[j].abs() } else { hi - lo };
        let (mut xp, mut xm) = (x.to_vec(), x.to_vec());
        xp[j] = (x[j] + h).min(hi);
        xm[j] = (x[j] - h).max(lo);
        let (Ok(rp), Ok(rm)) = (problem.residuals(&xp), problem.residuals(&xm)) else {
            return none;
        };
        let dx = xp[j] - xm[j];
        for i in 0..m {
            jac[i][j] = (rp[i].relative - rm[i].relative) / dx;
        }
    }
    let mut jtj = vec![vec![0.0; n]; n];
    for row in &jac {
        for a in 0..n {
            for b in 0..n {
                jtj[a][b] += row[a] * row[b];
            }
        }
    }
    let Some(inv) = invert(&jtj) else {
        return none;
    };
    let s2 = r0.iter().map(|r| r.relative * r.relative).sum::<f64>() / (m - n) as f64;
    let se: Vec<Option<f64>> = (0..n)
        .map(|i| {
            let v = s2 * inv[i][i];
            (v.is_finite() && v >= 0.0).then(|| v.sqrt())
        })
        .collect();
    if se.iter().any(Option::is_none) {
        return (se, None);
    }
    let corr = (0..n)
        .map(|a| {
            (0..n)
                .map(|b| inv[a][b] / (inv[a][a] * inv[b][b]).sqrt())
                .collect()
        })
        .collect();
    (se, Some(corr))
}

/// Inverse of a small symmetric matrix by Gauss–Jordan with partial pivoting;
/// `None` if it is singular (a pivot below 1e-12 of the largest diagonal).
fn invert(a: &[Vec<f64>]) -> Option<Vec<Vec<f64>>> {
    let n = a.len();
    let scale = (0..n).map(|i| a[i][i].abs()).fold(0.0, f64::max);
    if scale.is_nan() || scale <= 0.0 || !scale.is_finite() {
        return None;
    }
    let mut m: Vec<Vec<f64>> = a
        .iter()
        .enumerate()
        .map(|(i, row)| {
            let mut r = row.clone();
            r.extend((0..n).map(|j| if i == j { 1.0 } else { 0.0 }));
            r
        })
        .collect();
    for col in 0..n {
        let piv = (col..n).max_by(|&i, &j| m[i][col].abs().total_cmp(&m[j][col].abs()))?;
        if m[piv][col].abs() < 1e-12 * scale {
            return None;
        }
        m.swap(col, piv);
        let p = m[col][col];
        for v in m[col].iter_mut() {
            *v /= p;
        }
        for i in 0..n {
            if i != col {
                let f = m[i][col];
                if f != 0.0 {
                    let pivot_row = m[col].clone();
                    for (v, p) in m[i].iter_mut().zip(&pivot_row) {
                        *v -= f * p;
                    }
                }
            }
        }
    }
    Some(m.into_iter().map(|r| r[n..].to_vec()).collect())
}

/// The simulated settled transmissibility of one configuration at each driving
/// frequency (for curves); runs in parallel, results in input order.
pub fn transmissibility_curve(
    params: &Parameters,
    config: &Configuration,
    omegas_rad_s: &[f64],
) -> Vec<crate::Result<f64>> {
    omegas_rad_s
        .par_iter()
        .map(|&w| {
            let mut p = *params;
            p.control.law = config.law;
            p.orifice.open_diameter_m = config.orifice_diameter_m;
            p.terrain.omega_rad_s = w;
            simulate(&p, &mut NoRecording)
                .map(|r| r.measurement.unwrap_or_default().transmissibility_maxmin)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_unknown_names_are_listed() {
        for p in FitParameter::ALL {
            assert_eq!(FitParameter::from_name(p.name()), Some(p));
        }
        let e = parse_parameter_list("cs,volume").unwrap_err().to_string();
        assert!(
            e.contains("`volume`") && e.contains("accumulator_volume"),
            "{e}"
        );
        let e = parse_parameter_list("cs,cs").unwrap_err().to_string();
        assert!(e.contains("twice"), "{e}");
        assert!(parse_parameter_list(" , ").is_err());
    }

    #[test]
    fn bounds_are_checked() {
        assert_eq!(
            parse_bounds("dead_band=0.01:0.05").unwrap(),
            (FitParameter::DeadBand, 0.01, 0.05)
        );
        for (spec, want) in [
            ("dead_band=0.05:0.01", "LO < HI"),
            ("dead_band=0.05:0.05", "LO < HI"),
            ("cs=0:100", "must stay > 0"),
            ("dead_band=0.01:1.5", "< 1"),
            ("dead_band=0:0.05", "must stay > 0"),
            ("nope=1:2", "unknown fit parameter `nope`"),
            ("cs=1", "NAME=LO:HI"),
            ("cs=a:2", "`a` is not a number"),
        ] {
            let e = parse_bounds(spec).unwrap_err().to_string();
            assert!(e.contains(want), "{spec}: {e}");
        }
    }

    #[test]
    fn the_transformation_keeps_within_bounds_and_inverts() {
        let b = (2.0, 5.0);
        for x in [2.1, 3.0, 4.9] {
            assert!((to_x(to_u(x, b), b) - x).abs() < 1e-12);
        }
        for u in [-10.0, 0.0, 10.0] {
            let x = to_x(u, b);
            assert!((2.0..=5.0).contains(&x));
        }
    }

    #[test]
    fn a_stopped_fit_ends_at_once() {
        let data = FitData::parse(
            "law,orifice_in,omega_rad_s,transmissibility\npassive,0,4,1.2\npassive,0,8,2.0\n",
        )
        .unwrap();
        let mut base = Parameters::thesis();
        base.solver.integrator = crate::params::IntegratorKind::Adaptive;
        let problem = FitProblem::new(
            base,
            data,
            vec![FitParameter::Cs],
            &[],
            FitOptions::default(),
        )
        .unwrap();
        let evaluations = std::cell::Cell::new(0u64);
        let out = fit_until(&problem, &mut |p| evaluations.set(p.evaluations), &|| {
            evaluations.get() >= 3
        })
        .unwrap();
        assert!(out.is_none());
        assert_eq!(evaluations.get(), 3, "no evaluation after the stop");
    }

    #[test]
    fn inverse_of_a_small_matrix() {
        let a = vec![vec![4.0, 1.0], vec![1.0, 3.0]];
        let inv = invert(&a).unwrap();
        assert!((inv[0][0] - 3.0 / 11.0).abs() < 1e-15);
        assert!((inv[0][1] + 1.0 / 11.0).abs() < 1e-15);
        assert!(invert(&[vec![1.0, 1.0], vec![1.0, 1.0]]).is_none());
    }
}
