//! Design optimisation over simulations (issue 11 §3; MODEL.md "Design
//! optimisation"): choose the law's and the suspension's parameters that give the
//! best ride, as the thesis's conclusion proposes ("the tuned model then provides a
//! convenient mechanism to optimize control laws").
//!
//! - **Variables** ([`Variable`]): any numeric parameter by its TOML key without the
//!   section (`cutoff_rad_s`, `accumulator_volume_m3`, `hysteresis_m_s`, …), or
//!   `orifice_in` (the open diameter in inches, as the thesis gives it), each with
//!   bounds checked against the parameter's valid range.
//! - **Objectives** ([`Metric`]) over a frequency band (the sine terrain run at
//!   each driving frequency of a grid): the mean or the largest transmissibility,
//!   or the transmissibility weighted by ISO 2631-1's Wk at each driving frequency
//!   (`Σ |Wk(f_i)| T_i / Σ |Wk(f_i)|`: a weighted mean, equal to T where T is
//!   flat). Over the scenario's road (a `[terrain]` other than the sine, e.g.
//!   `--road iso8608:class=C`): `wk-rms` (the Wk-weighted rms body acceleration)
//!   and `vdv`, and the constraints `travel_rms_m`, `travel_max_m`,
//!   `tire_load_ratio_rms` — one ride run per design ([`crate::analysis::road_ride`],
//!   its metrics those of `airspring ride`). A road metric on the sine is refused.
//! - **Constraints** ([`Constraint`]) `METRIC<=VALUE` on any band metric; a point's
//!   violation is the sum of the relative excesses, and feasible points rank first.
//! - **Method** ([`search`]): a global stage in parallel, a bounded local refinement
//!   with argmin, and the flat range of each parameter (within 0.1% of the best).
//!   [`pareto`] samples the global stage and keeps the non-dominated points.
//!
//! Every run of one evaluation is independent (rayon, collected in order), so a
//! study's numbers do not depend on the number of threads. Runs are remembered by
//! the exact parameters they simulate: a law 2 cut-off only decides, at each
//! frequency, whether law 2 or the open orifice runs there, so a cut-off study runs
//! each frequency at most twice however many cut-offs it tries.
//!
//! The library never prints; `progress` hears of every evaluation.
//!
//! ```no_run
//! use airspring::analysis::optimize::{optimize, Goal, OptimizeProblem, Variable};
//! use airspring::params::{LawKind, Metric, Parameters};
//!
//! let mut base = Parameters::thesis();
//! base.control.law = LawKind::ApproachCutoff;
//! base.orifice.open_diameter_m = 0.0127;
//! base.solver.integrator = airspring::params::IntegratorKind::Adaptive;
//! let omegas: Vec<f64> = (0..100).map(|i| 2.0 * 25f64.powf(i as f64 / 99.0)).collect();
//! let problem = OptimizeProblem::new(
//!     base,
//!     vec![Variable::parse("cutoff_rad_s=2:50")?],
//!     Goal::Minimize(Metric::MeanTransmissibility),
//!     omegas,
//!     vec![],
//!     Default::default(),
//! )?;
//! let result = optimize(&problem, &|_| {})?;
//! println!("cut-off {} rad/s, mean T {}", result.best[0], result.objective);
//! # Ok::<(), airspring::Error>(())
//! ```

pub mod search;

use std::collections::HashMap;
use std::f64::consts::TAU;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, OnceLock};

use rayon::prelude::*;
use serde::Serialize;

pub use search::{Score, SearchOptions, SearchProgress, Stage};

use crate::analysis::road_ride::{check_ride, ride, RideSpec};
use crate::analysis::sweep::{check_band, SweepCurve};
use crate::control::resolve_cutoff;
use crate::error::OptimizeError;
use crate::excitation::Profile;
use crate::measure::iso2631::wk_gain;
use crate::params::{
    numeric_key, LawKind, Metric, Named, NumericKey, Parameters, TerrainKind,
    DEFAULT_HYBRID_WEIGHT, NUMERIC_KEYS, THESIS_CUTOFF_RAD_S,
};
use crate::run::{simulate, NoRecording};
use crate::units::M_PER_IN;

/// Names for a parameter in another unit than its key's: `(name, key, SI per unit, unit)`.
const ALIASES: &[(&str, &str, f64, &str)] = &[("orifice_in", "open_diameter_m", M_PER_IN, "in")];

/// One varied parameter, with its bounds in the unit its name carries.
#[derive(Debug, Clone)]
pub struct Variable {
    /// The name as given (`cutoff_rad_s`, `orifice_in`).
    pub name: String,
    key: &'static NumericKey,
    si_per_unit: f64,
    /// The unit of the name (the key's SI unit, or the alias's).
    pub unit: &'static str,
    /// Lower bound.
    pub lo: f64,
    /// Upper bound.
    pub hi: f64,
}

/// All names a variable may take, for messages.
pub fn variable_names() -> String {
    NUMERIC_KEYS
        .iter()
        .filter(|k| k.key != "omega_rad_s")
        .map(|k| k.key)
        .chain(ALIASES.iter().map(|a| a.0))
        .collect::<Vec<_>>()
        .join(", ")
}

impl Variable {
    /// The variable a name gives, with bounds `[lo, hi]` in its unit. Checks the name
    /// and that the bounds are finite with `lo < hi` (not yet the parameter's valid
    /// range: see [`OptimizeProblem::new`]).
    pub fn new(name: &str, lo: f64, hi: f64) -> Result<Self, OptimizeError> {
        let (key, si_per_unit, unit) = match ALIASES.iter().find(|a| a.0 == name) {
            Some(&(_, key, factor, unit)) => (
                numeric_key(key).expect("an alias names a key"),
                factor,
                unit,
            ),
            None => {
                let key = numeric_key(name).ok_or_else(|| OptimizeError::UnknownParameter {
                    name: name.to_string(),
                    known: variable_names(),
                })?;
                (key, 1.0, key.si_unit)
            }
        };
        if key.key == "omega_rad_s" {
            return Err(OptimizeError::SweptParameter {
                name: name.to_string(),
            });
        }
        let spec = format!("{name}={lo}:{hi}");
        if !(lo.is_finite() && hi.is_finite()) {
            return Err(OptimizeError::BadRange {
                spec,
                reason: "the bounds must be finite numbers".to_string(),
            });
        }
        if lo >= hi {
            return Err(OptimizeError::BadRange {
                spec,
                reason: format!(
                    "the lower bound must be below the upper (LO < HI), got {lo} ≥ {hi}"
                ),
            });
        }
        Ok(Self {
            name: name.to_string(),
            key,
            si_per_unit,
            unit,
            lo,
            hi,
        })
    }

    /// Parses `NAME=LO:HI`.
    pub fn parse(spec: &str) -> Result<Self, OptimizeError> {
        let malformed = |reason: &str| OptimizeError::BadRange {
            spec: spec.to_string(),
            reason: reason.to_string(),
        };
        let (name, range) = spec
            .split_once('=')
            .ok_or_else(|| malformed("expected NAME=LO:HI"))?;
        let (lo, hi) = range
            .split_once(':')
            .ok_or_else(|| malformed("expected NAME=LO:HI"))?;
        let num = |s: &str| {
            s.trim()
                .parse::<f64>()
                .map_err(|_| malformed(&format!("`{}` is not a number", s.trim())))
        };
        Self::new(name.trim(), num(lo)?, num(hi)?)
    }

    /// The parameter it sets.
    pub fn key(&self) -> &'static NumericKey {
        self.key
    }

    /// Sets it in a parameter set to `value` (in its unit).
    pub fn set(&self, p: &mut Parameters, value: f64) {
        self.key.set(p, value * self.si_per_unit);
    }

    /// Its value in a parameter set (in its unit).
    pub fn get(&self, p: &Parameters) -> f64 {
        self.key.get(p) / self.si_per_unit
    }

    /// A value in its unit, in SI.
    pub fn to_si(&self, value: f64) -> f64 {
        value * self.si_per_unit
    }

    /// A value in its unit, in the thesis's unit.
    pub fn to_thesis(&self, value: f64) -> f64 {
        self.key.to_thesis(self.to_si(value))
    }
}

/// Which side of its value a constraint keeps a metric.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Bound {
    /// `METRIC<=VALUE`.
    AtMost,
    /// `METRIC>=VALUE`.
    AtLeast,
}

/// A constraint on a metric.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Constraint {
    /// The metric.
    pub metric: Metric,
    /// Its side.
    pub bound: Bound,
    /// The limit.
    pub value: f64,
}

/// A metric by name: its own (`max-transmissibility`, `travel_rms_m`) or with `_`
/// and `-` exchanged.
pub fn parse_metric(name: &str) -> Result<Metric, OptimizeError> {
    let name = name.trim();
    Metric::from_name(name)
        .or_else(|| Metric::from_name(&name.replace('_', "-")))
        .or_else(|| Metric::from_name(&name.replace('-', "_")))
        .ok_or_else(|| OptimizeError::UnknownMetric {
            name: name.to_string(),
            known: Metric::names(),
        })
}

impl Constraint {
    /// Parses `METRIC<=VALUE` (or `>=`).
    pub fn parse(spec: &str) -> Result<Self, OptimizeError> {
        let bad = |reason: &str| OptimizeError::BadConstraint {
            spec: spec.to_string(),
            reason: reason.to_string(),
        };
        let (name, bound, value) = if let Some((n, v)) = spec.split_once("<=") {
            (n, Bound::AtMost, v)
        } else if let Some((n, v)) = spec.split_once(">=") {
            (n, Bound::AtLeast, v)
        } else {
            return Err(bad("expected METRIC<=VALUE or METRIC>=VALUE"));
        };
        let metric = parse_metric(name)?;
        let value: f64 = value
            .trim()
            .parse()
            .map_err(|_| bad(&format!("`{}` is not a number", value.trim())))?;
        if !value.is_finite() {
            return Err(bad("the limit must be a finite number"));
        }
        Ok(Self {
            metric,
            bound,
            value,
        })
    }

    /// How far `v` is past the limit, relative to it (0 within it).
    pub fn violation(&self, v: f64) -> f64 {
        let excess = match self.bound {
            Bound::AtMost => v - self.value,
            Bound::AtLeast => self.value - v,
        };
        (excess / self.value.abs().max(1e-12)).max(0.0)
    }
}

/// What one design gives over the frequency band and, in a road study, over the
/// road. The band's three are NaN in a study that asks for no band metric (no band
/// runs are made then; [`Self::has_band`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BandMetrics {
    /// Mean transmissibility over the band's points.
    pub mean_transmissibility: f64,
    /// Largest transmissibility over the band.
    pub max_transmissibility: f64,
    /// The Wk-weighted mean transmissibility.
    pub wk_transmissibility: f64,
    /// The road's metrics, in a study that asks for one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub road: Option<RoadMetrics>,
}

/// A design's ride over the scenario's road (the metrics of `airspring ride`, MODEL.md
/// "Ride metrics").
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RoadMetrics {
    /// Wk-weighted rms body acceleration a_w (m/s²): `wk-rms`.
    pub wk_rms_m_s2: f64,
    /// Vibration dose value of the weighted acceleration (m/s^1.75): `vdv`.
    pub vdv_m_s1_75: f64,
    /// rms suspension travel x_s − x_t (m).
    pub travel_rms_m: f64,
    /// Highest suspension travel (m; extension positive), as `ride` reports it.
    pub travel_max_m: f64,
    /// rms of the dynamic tire load over the static one.
    pub tire_load_ratio_rms: f64,
}

impl BandMetrics {
    /// The metrics of a curve `T(ω)`.
    pub fn of(omegas_rad_s: &[f64], transmissibility: &[f64]) -> Self {
        let n = transmissibility.len() as f64;
        let (mut sw, mut swt) = (0.0, 0.0);
        for (w, t) in omegas_rad_s.iter().zip(transmissibility) {
            let wk = wk_gain(w / TAU);
            sw += wk;
            swt += wk * t;
        }
        Self {
            mean_transmissibility: transmissibility.iter().sum::<f64>() / n,
            max_transmissibility: transmissibility
                .iter()
                .copied()
                .fold(f64::NEG_INFINITY, f64::max),
            wk_transmissibility: swt / sw,
            road: None,
        }
    }

    /// Whether the band's metrics were measured (not NaN).
    pub fn has_band(&self) -> bool {
        !self.mean_transmissibility.is_nan()
    }

    /// A metric's value; `None` where it was not measured (a road metric without a
    /// road, a band metric in a road-only study).
    pub fn get(&self, m: Metric) -> Option<f64> {
        let band = |v: f64| self.has_band().then_some(v);
        let road = self.road;
        match m {
            Metric::MeanTransmissibility => band(self.mean_transmissibility),
            Metric::MaxTransmissibility => band(self.max_transmissibility),
            Metric::WkTransmissibility => band(self.wk_transmissibility),
            Metric::WkRms => road.map(|r| r.wk_rms_m_s2),
            Metric::Vdv => road.map(|r| r.vdv_m_s1_75),
            Metric::TravelRms => road.map(|r| r.travel_rms_m),
            Metric::TravelMax => road.map(|r| r.travel_max_m),
            Metric::TireLoadRatioRms => road.map(|r| r.tire_load_ratio_rms),
        }
    }
}

/// What a study looks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Goal {
    /// The design minimising one metric.
    Minimize(Metric),
    /// The designs no other beats in both metrics.
    Pareto(Metric, Metric),
}

/// Settings of a study.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OptimizeOptions {
    /// The search's settings.
    pub search: SearchOptions,
    /// Remember runs by their exact parameters (see the module's documentation).
    pub cache_runs: bool,
}

impl Default for OptimizeOptions {
    fn default() -> Self {
        Self {
            search: SearchOptions::default(),
            cache_runs: true,
        }
    }
}

/// The global stage's size: `given`, else the default (41 points for a Pareto
/// study of one parameter, 30 a parameter for more, else
/// [`SearchOptions::default_samples`]); checked against
/// [`crate::limits::MIN_SEARCH_SAMPLES`] … [`crate::limits::MAX_SEARCH_SAMPLES`]
/// before anything is allocated.
pub fn global_samples(
    given: Option<usize>,
    pareto: bool,
    dims: usize,
) -> Result<usize, OptimizeError> {
    let samples = given.unwrap_or(match (pareto, dims) {
        (true, 1) => 41,
        (true, d) => 30 * d,
        (false, d) => SearchOptions::default_samples(d),
    });
    let (min, max) = (
        crate::limits::MIN_SEARCH_SAMPLES,
        crate::limits::MAX_SEARCH_SAMPLES,
    );
    if !(min..=max).contains(&samples) {
        return Err(OptimizeError::Samples { samples, min, max });
    }
    Ok(samples)
}

/// A checked study.
#[derive(Debug, Clone)]
pub struct OptimizeProblem {
    /// Everything not varied (vehicle, law, integrator).
    pub base: Parameters,
    /// The varied parameters.
    pub variables: Vec<Variable>,
    /// What to look for.
    pub goal: Goal,
    /// The driving frequencies of the band (rad/s).
    pub omegas_rad_s: Vec<f64>,
    /// The constraints.
    pub constraints: Vec<Constraint>,
    /// Settings.
    pub options: OptimizeOptions,
    /// The measured profile of a `terrain.kind = "profile"` road ([`Self::with_profile`]).
    pub profile: Option<Profile>,
}

fn problems_of(p: &Parameters) -> Vec<String> {
    match p.validate() {
        Ok(()) => Vec::new(),
        Err(e) => e.problems.iter().map(|q| q.to_string()).collect(),
    }
}

impl OptimizeProblem {
    /// Checks a study: a valid base; variables distinct, each bound within the
    /// parameter's valid range (the base with the lower, the middle and the upper
    /// value passes validation); band metrics only; a band of frequencies > 0.
    pub fn new(
        base: Parameters,
        variables: Vec<Variable>,
        goal: Goal,
        omegas_rad_s: Vec<f64>,
        constraints: Vec<Constraint>,
        options: OptimizeOptions,
    ) -> crate::Result<Self> {
        if variables.is_empty() {
            return Err(OptimizeError::NoParameters.into());
        }
        // 0 takes the default size; any other count meets the limits up front.
        let samples = options.search.samples;
        let (min, max) = (
            crate::limits::MIN_SEARCH_SAMPLES,
            crate::limits::MAX_SEARCH_SAMPLES,
        );
        if samples != 0 && !(min..=max).contains(&samples) {
            return Err(OptimizeError::Samples { samples, min, max }.into());
        }
        base.validate()?;
        for (i, v) in variables.iter().enumerate() {
            if let Some(w) = variables[..i]
                .iter()
                .find(|w| w.key.dotted() == v.key.dotted())
            {
                let name = if w.name == v.name {
                    v.name.clone()
                } else {
                    format!("{} (as `{}` and `{}`)", v.key.key, w.name, v.name)
                };
                return Err(OptimizeError::DuplicateParameter { name }.into());
            }
            for (which, value) in [
                ("lower", v.lo),
                ("upper", v.hi),
                ("middle", 0.5 * (v.lo + v.hi)),
            ] {
                let mut p = base;
                v.set(&mut p, value);
                let problems = problems_of(&p);
                if !problems.is_empty() {
                    return Err(OptimizeError::OutOfRange {
                        name: v.name.clone(),
                        which,
                        value,
                        unit: v.unit,
                        reason: problems.join("; "),
                    }
                    .into());
                }
            }
        }
        let metrics: Vec<Metric> = match goal {
            Goal::Minimize(m) => vec![m],
            Goal::Pareto(a, b) if a == b => {
                return Err(OptimizeError::SameMetric {
                    metric: a.name().to_string(),
                }
                .into())
            }
            Goal::Pareto(a, b) => vec![a, b],
        };
        let on_road = base.terrain.kind != TerrainKind::Sine;
        for m in metrics {
            if m.needs_road() && !on_road {
                return Err(OptimizeError::NeedsRoad {
                    metric: m.name().to_string(),
                    role: "objective",
                }
                .into());
            }
        }
        for c in &constraints {
            if c.metric.needs_road() && !on_road {
                return Err(OptimizeError::NeedsRoad {
                    metric: c.metric.name().to_string(),
                    role: "constraint",
                }
                .into());
            }
        }
        if omegas_rad_s.is_empty() || omegas_rad_s.iter().any(|w| !(w.is_finite() && *w > 0.0)) {
            return Err(OptimizeError::BadBand.into());
        }
        // What every design runs, checked before any runs, as `sweep` and `ride` check
        // it: a band it can be measured over, a road long enough for the metrics. The
        // base, and each variable at its bounds and middle.
        let goal_metrics = match goal {
            Goal::Minimize(a) => vec![a],
            Goal::Pareto(a, b) => vec![a, b],
        };
        let wanted: Vec<Metric> = goal_metrics
            .into_iter()
            .chain(constraints.iter().map(|c| c.metric))
            .collect();
        let band = wanted.iter().any(|m| !m.needs_road());
        let road = wanted.iter().any(|m| m.needs_road());
        let mut designs = vec![(None, base)];
        for v in &variables {
            for (which, value) in [
                ("lower", v.lo),
                ("upper", v.hi),
                ("middle", 0.5 * (v.lo + v.hi)),
            ] {
                let mut p = base;
                v.set(&mut p, value);
                designs.push((Some((v, which, value)), p));
            }
        }
        for (varied, p) in &designs {
            let why = if band {
                check_band(&run_parameters(p, omegas_rad_s[0]), &omegas_rad_s)
                    .err()
                    .map(|(w, error)| (Some(w), error.to_string()))
            } else {
                None
            };
            let why = why.or_else(|| {
                if !road {
                    return None;
                }
                check_ride(&ride_spec(p, None), &[SweepCurve::Scenario])
                    .err()
                    .map(|e| (None, e.to_string()))
            });
            let Some((omega, reason)) = why else {
                continue;
            };
            return Err(match (varied, omega) {
                (None, Some(omega_rad_s)) => OptimizeError::BandPoint {
                    omega_rad_s,
                    reason,
                },
                (None, None) => OptimizeError::Road(reason),
                (Some((v, which, value)), omega) => OptimizeError::OutOfRange {
                    name: v.name.clone(),
                    which,
                    value: *value,
                    unit: v.unit,
                    reason: match omega {
                        Some(w) => format!("at ω = {w} rad/s: {reason}"),
                        None => format!("the road ride: {reason}"),
                    },
                },
            }
            .into());
        }
        Ok(Self {
            base,
            variables,
            goal,
            omegas_rad_s,
            constraints,
            options,
            profile: None,
        })
    }

    /// The study with the measured profile its `profile` road reads.
    pub fn with_profile(mut self, profile: Option<Profile>) -> Self {
        self.profile = profile;
        self
    }

    /// The metrics the study reads: its goal's and its constraints'.
    fn wanted(&self) -> Vec<Metric> {
        let mut m = match self.goal {
            Goal::Minimize(a) => vec![a],
            Goal::Pareto(a, b) => vec![a, b],
        };
        m.extend(self.constraints.iter().map(|c| c.metric));
        m
    }

    /// Whether it needs the band's runs, and the road's.
    pub fn needs(&self) -> (bool, bool) {
        let w = self.wanted();
        (
            w.iter().any(|m| !m.needs_road()),
            w.iter().any(|m| m.needs_road()),
        )
    }

    /// The base with the variables at `x` (each in its unit).
    pub fn parameters_at(&self, x: &[f64]) -> Parameters {
        let mut p = self.base;
        for (v, x) in self.variables.iter().zip(x) {
            v.set(&mut p, *x);
        }
        p
    }

    fn bounds(&self) -> Vec<(f64, f64)> {
        self.variables.iter().map(|v| (v.lo, v.hi)).collect()
    }

    fn score(&self, metric: Metric, m: &BandMetrics) -> Score {
        Score {
            objective: m.get(metric).unwrap_or(f64::INFINITY),
            violation: self
                .constraints
                .iter()
                .map(|c| c.violation(m.get(c.metric).unwrap_or(f64::INFINITY)))
                .sum(),
        }
    }
}

/// The parameters a run at `omega_rad_s` actually simulates, with what no law reads
/// there set to its default: the cut-off resolved to law 2 or the open orifice
/// ([`resolve_cutoff`], as [`crate::control::AnyLaw::new`] does), the hybrid's weight
/// kept only for the hybrid. Simulating them gives the same run as the original.
pub fn run_parameters(p: &Parameters, omega_rad_s: f64) -> Parameters {
    let mut q = *p;
    // A band run drives the bench's sine, whatever road a road study names.
    q.terrain.kind = TerrainKind::Sine;
    q.terrain.omega_rad_s = omega_rad_s;
    q.control.law = resolve_cutoff(q.control.law, q.control.cutoff_rad_s, Some(omega_rad_s));
    q.control.cutoff_rad_s = THESIS_CUTOFF_RAD_S;
    if q.control.law != LawKind::HybridHook {
        q.control.hybrid_weight = DEFAULT_HYBRID_WEIGHT;
    }
    q
}

/// One remembered run: filled once, by whichever thread asks first (the others wait).
type CachedRun = Arc<OnceLock<Result<f64, String>>>;

/// Transmissibilities by the exact parameters simulated.
struct RunCache {
    enabled: bool,
    map: Mutex<HashMap<String, CachedRun>>,
    runs: AtomicUsize,
}

impl RunCache {
    fn new(enabled: bool) -> Self {
        Self {
            enabled,
            map: Mutex::new(HashMap::new()),
            runs: AtomicUsize::new(0),
        }
    }

    fn run(&self, q: &Parameters) -> Result<f64, String> {
        self.runs.fetch_add(1, Ordering::Relaxed);
        simulate(q, &mut NoRecording)
            .map_err(|e| e.to_string())
            .and_then(|r| {
                // `new` refused a band without a measurable period; never a 0.
                r.transmissibility()
                    .ok_or_else(|| "the run measured no transmissibility".to_string())
            })
    }

    fn transmissibility(&self, q: &Parameters) -> Result<f64, String> {
        if !self.enabled {
            return self.run(q);
        }
        // `{:?}` prints every f64 so that it reads back exactly: a faithful key.
        let cell = self
            .map
            .lock()
            .expect("never poisoned")
            .entry(format!("{q:?}"))
            .or_default()
            .clone();
        cell.get_or_init(|| self.run(q)).clone()
    }
}

/// The band's metrics of the design `p`, or why a run failed.
fn band_metrics(p: &Parameters, omegas: &[f64], cache: &RunCache) -> Result<BandMetrics, String> {
    if let Err(e) = p.validate() {
        return Err(e.to_string());
    }
    let ts: Vec<Result<f64, String>> = omegas
        .par_iter()
        .map(|&w| cache.transmissibility(&run_parameters(p, w)))
        .collect();
    let mut t = Vec::with_capacity(ts.len());
    for (w, r) in omegas.iter().zip(ts) {
        t.push(r.map_err(|e| format!("at ω = {w} rad/s: {e}"))?);
    }
    Ok(BandMetrics::of(omegas, &t))
}

/// The metrics of the design `p` the study asks for: the band's runs (one per
/// frequency, in parallel) and the road's ride (one run), or why one failed.
fn design_metrics(
    problem: &OptimizeProblem,
    p: &Parameters,
    cache: &RunCache,
) -> Result<BandMetrics, String> {
    let (band, road) = problem.needs();
    let mut m = if band {
        band_metrics(p, &problem.omegas_rad_s, cache)?
    } else {
        BandMetrics {
            mean_transmissibility: f64::NAN,
            max_transmissibility: f64::NAN,
            wk_transmissibility: f64::NAN,
            road: None,
        }
    };
    if road {
        m.road = Some(road_metrics(p, problem.profile.as_ref(), cache)?);
    }
    Ok(m)
}

/// The ride of the design `p` over its road, as `airspring ride` runs it.
fn ride_spec<'a>(p: &'a Parameters, profile: Option<&'a Profile>) -> RideSpec<'a> {
    RideSpec {
        base: p,
        profile,
        distance_m: None,
        open_diameter_m: p.orifice.open_diameter_m,
        settle_s: None,
    }
}

/// The ride of the design `p` over its road, as `airspring ride` runs it (the
/// road's distance, samples at 1 kHz, the default settle time).
fn road_metrics(
    p: &Parameters,
    profile: Option<&Profile>,
    cache: &RunCache,
) -> Result<RoadMetrics, String> {
    p.validate().map_err(|e| e.to_string())?;
    cache.runs.fetch_add(1, Ordering::Relaxed);
    let r = ride(&ride_spec(p, profile), &[SweepCurve::Scenario]).map_err(|e| e.to_string())?;
    let m = &r[0].metrics;
    Ok(RoadMetrics {
        wk_rms_m_s2: m.comfort.body_accel_wk_rms_m_s2,
        vdv_m_s1_75: m.comfort.vdv_wk_m_s1_75,
        travel_rms_m: m.travel_rms_m,
        travel_max_m: m.travel_max_m,
        tire_load_ratio_rms: m.tire_load_ratio_rms,
    })
}

/// One evaluated design.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluated {
    /// The variables' values (each in its unit).
    pub x: Vec<f64>,
    /// Its metrics, or why a run failed.
    pub outcome: Result<BandMetrics, String>,
    /// Whether it meets the constraints.
    pub feasible: bool,
    /// Which stage of the search evaluated it.
    pub stage: Stage,
}

/// A finished single-objective study.
#[derive(Debug, Clone)]
pub struct OptimizeResult {
    /// The varied parameters.
    pub variables: Vec<Variable>,
    /// The objective.
    pub metric: Metric,
    /// The best values (each in its variable's unit).
    pub best: Vec<f64>,
    /// The objective there.
    pub objective: f64,
    /// All band metrics there.
    pub metrics: BandMetrics,
    /// Whether the best point meets the constraints (if none does, the least violating).
    pub feasible: bool,
    /// The base with the best values: a config for `simulate` and `sweep`.
    pub best_parameters: Parameters,
    /// For each variable, the range along its axis through the best point within
    /// 0.1% of the best objective (its unit).
    pub flat_range: Vec<(f64, f64)>,
    /// Designs evaluated.
    pub evaluations: usize,
    /// Simulations run (fewer than designs × frequencies where runs repeat).
    pub runs: usize,
    /// Every evaluated design, in order.
    pub samples: Vec<Evaluated>,
}

/// A finished Pareto study.
#[derive(Debug, Clone)]
pub struct ParetoResult {
    /// The varied parameters.
    pub variables: Vec<Variable>,
    /// The two metrics, both minimised.
    pub metrics: (Metric, Metric),
    /// The non-dominated feasible designs' indices in `samples`, by the first metric.
    pub front: Vec<usize>,
    /// Every evaluated design.
    pub samples: Vec<Evaluated>,
    /// Designs evaluated.
    pub evaluations: usize,
    /// Simulations run.
    pub runs: usize,
}

type Payload = Result<BandMetrics, String>;

/// The search's objective: a design's band metrics and its score on `metric`.
fn objective<'a>(
    problem: &'a OptimizeProblem,
    metric: Metric,
    cache: &'a RunCache,
    stop: &'a (dyn Fn() -> bool + Sync),
) -> impl Fn(&[f64]) -> (Score, Payload) + Sync + 'a {
    move |x: &[f64]| {
        if stop() {
            // Asked to stop: the rest of the search runs nothing and is dropped.
            return (Score::FAILED, Err("stopped".to_string()));
        }
        let outcome = design_metrics(problem, &problem.parameters_at(x), cache);
        let score = match &outcome {
            Ok(m) => problem.score(metric, m),
            Err(_) => Score::FAILED,
        };
        (score, outcome)
    }
}

fn evaluated(samples: Vec<search::Sample<Payload>>) -> Vec<Evaluated> {
    samples
        .into_iter()
        .map(|s| Evaluated {
            feasible: s.score.is_feasible(),
            x: s.x,
            outcome: s.payload,
            stage: s.stage,
        })
        .collect()
}

fn all_failed(samples: &[Evaluated]) -> Option<OptimizeError> {
    if samples.iter().all(|s| s.outcome.is_err()) {
        let message = samples
            .iter()
            .find_map(|s| s.outcome.as_ref().err().cloned())
            .unwrap_or_default();
        Some(OptimizeError::AllFailed { message })
    } else {
        None
    }
}

/// Runs a single-objective study ([`Goal::Minimize`]).
pub fn optimize(
    problem: &OptimizeProblem,
    progress: &(dyn Fn(&SearchProgress) + Sync),
) -> crate::Result<OptimizeResult> {
    let r = optimize_until(problem, progress, &|| false)?;
    Ok(r.expect("a study that is never stopped finishes"))
}

/// [`optimize`], asking `stop` before every design's runs: once it says yes, no
/// further design runs and the study returns `None` (for a front end that lets a
/// person interrupt a long study).
pub fn optimize_until(
    problem: &OptimizeProblem,
    progress: &(dyn Fn(&SearchProgress) + Sync),
    stop: &(dyn Fn() -> bool + Sync),
) -> crate::Result<Option<OptimizeResult>> {
    let metric = match problem.goal {
        Goal::Minimize(m) => m,
        Goal::Pareto(a, _) => a,
    };
    let cache = RunCache::new(problem.options.cache_runs);
    let f = objective(problem, metric, &cache, stop);
    let outcome = search::minimize(&f, &problem.bounds(), &problem.options.search, progress)
        .map_err(|e| OptimizeError::Search(e.to_string()))?;
    if stop() {
        return Ok(None);
    }
    let best = outcome.best().clone();
    let flat_range = outcome.flat_range.clone();
    let samples = evaluated(outcome.samples);
    if let Some(e) = all_failed(&samples) {
        return Err(e.into());
    }
    let metrics = best
        .payload
        .clone()
        .map_err(|message| OptimizeError::AllFailed { message })?;
    Ok(Some(OptimizeResult {
        variables: problem.variables.clone(),
        metric,
        objective: best.score.objective,
        feasible: best.score.is_feasible(),
        best_parameters: problem.parameters_at(&best.x),
        best: best.x,
        metrics,
        flat_range,
        evaluations: samples.len(),
        runs: cache.runs.load(Ordering::Relaxed),
        samples,
    }))
}

/// Runs a two-metric study ([`Goal::Pareto`]): the global stage's designs, and
/// those among the feasible ones that no other beats in both metrics.
pub fn pareto(
    problem: &OptimizeProblem,
    progress: &(dyn Fn(&SearchProgress) + Sync),
) -> crate::Result<ParetoResult> {
    let r = pareto_until(problem, progress, &|| false)?;
    Ok(r.expect("a study that is never stopped finishes"))
}

/// [`pareto`], stopped as [`optimize_until`] is.
pub fn pareto_until(
    problem: &OptimizeProblem,
    progress: &(dyn Fn(&SearchProgress) + Sync),
    stop: &(dyn Fn() -> bool + Sync),
) -> crate::Result<Option<ParetoResult>> {
    let (a, b) = match problem.goal {
        Goal::Pareto(a, b) => (a, b),
        Goal::Minimize(m) => (m, m),
    };
    let cache = RunCache::new(problem.options.cache_runs);
    let f = objective(problem, a, &cache, stop);
    let samples = search::sample(&f, &problem.bounds(), &problem.options.search, progress)
        .map_err(|e| OptimizeError::Search(e.to_string()))?;
    if stop() {
        return Ok(None);
    }
    let samples = evaluated(samples);
    if let Some(e) = all_failed(&samples) {
        return Err(e.into());
    }
    let points: Vec<(f64, f64)> = samples
        .iter()
        .map(|s| match (&s.outcome, s.feasible) {
            (Ok(m), true) => (
                m.get(a).unwrap_or(f64::INFINITY),
                m.get(b).unwrap_or(f64::INFINITY),
            ),
            _ => (f64::INFINITY, f64::INFINITY),
        })
        .collect();
    Ok(Some(ParetoResult {
        variables: problem.variables.clone(),
        metrics: (a, b),
        front: search::non_dominated(&points),
        evaluations: samples.len(),
        runs: cache.runs.load(Ordering::Relaxed),
        samples,
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn variables_are_named_and_ranged() {
        let v = Variable::parse("orifice_in=0.1:1").unwrap();
        assert_eq!((v.key().key, v.unit), ("open_diameter_m", "in"));
        let mut p = Parameters::thesis();
        v.set(&mut p, 0.5);
        assert!((p.orifice.open_diameter_m - 0.0127).abs() < 1e-15);
        assert!((v.get(&p) - 0.5).abs() < 1e-12 && (v.to_thesis(0.5) - 0.5).abs() < 1e-12);
        let c = Variable::parse("control.cutoff_rad_s=2:50").unwrap();
        assert_eq!(c.key().dotted(), "control.cutoff_rad_s");
        for (spec, want) in [
            ("nope=1:2", "unknown parameter `nope`"),
            ("cutoff_rad_s=5:5", "LO < HI"),
            ("cutoff_rad_s=6:5", "LO < HI"),
            ("cutoff_rad_s=a:5", "`a` is not a number"),
            ("cutoff_rad_s", "NAME=LO:HI"),
            ("omega_rad_s=1:5", "--from"),
            ("cutoff_rad_s=1:inf", "finite"),
        ] {
            let e = Variable::parse(spec).unwrap_err().to_string();
            assert!(e.contains(want), "{spec}: {e}");
        }
    }

    #[test]
    fn bounds_outside_the_valid_range_are_named() {
        let base = Parameters::thesis();
        let band = vec![6.0];
        let goal = Goal::Minimize(Metric::MeanTransmissibility);
        let check = |spec: &str, want: &str| {
            let e = OptimizeProblem::new(
                base,
                vec![Variable::parse(spec).unwrap()],
                goal,
                band.clone(),
                vec![],
                OptimizeOptions::default(),
            )
            .unwrap_err()
            .to_string();
            assert!(e.contains(want), "{spec}: {e}");
        };
        check(
            "cutoff_rad_s=-1:5",
            "control.cutoff_rad_s = -1: must be > 0",
        );
        check("hybrid_weight=0:2", "upper bound 2");
        check("dead_band=0:1.5", "orifice.dead_band");
        // 1.1 in is past the 1 in upstream duct (β < 1).
        check("orifice_in=0.1:1.1", "orifice.open_diameter_m");
        let twice = OptimizeProblem::new(
            base,
            vec![
                Variable::parse("orifice_in=0.1:0.9").unwrap(),
                Variable::parse("open_diameter_m=0.001:0.02").unwrap(),
            ],
            goal,
            band.clone(),
            vec![],
            OptimizeOptions::default(),
        )
        .unwrap_err()
        .to_string();
        assert!(twice.contains("varied twice"), "{twice}");
    }

    #[test]
    fn road_metrics_are_refused_on_the_sine_terrain() {
        let v = || vec![Variable::parse("cutoff_rad_s=2:50").unwrap()];
        let new = |goal, constraints| {
            OptimizeProblem::new(
                Parameters::thesis(),
                v(),
                goal,
                vec![6.0],
                constraints,
                OptimizeOptions::default(),
            )
        };
        let e = new(Goal::Minimize(Metric::WkRms), vec![])
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("objective `wk-rms`") && e.contains("road"),
            "{e}"
        );
        let c = Constraint::parse("travel_max_m<=0.05").unwrap();
        let e = new(Goal::Minimize(Metric::MeanTransmissibility), vec![c])
            .unwrap_err()
            .to_string();
        assert!(e.contains("constraint `travel_max_m`"), "{e}");
        let e = new(
            Goal::Pareto(Metric::MeanTransmissibility, Metric::MeanTransmissibility),
            vec![],
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("two different"), "{e}");
    }

    #[test]
    fn constraints_parse_and_measure_their_violation() {
        let c = Constraint::parse("max_transmissibility<=2").unwrap();
        assert_eq!(
            (c.metric, c.bound, c.value),
            (Metric::MaxTransmissibility, Bound::AtMost, 2.0)
        );
        assert_eq!(c.violation(1.5), 0.0);
        assert!((c.violation(2.5) - 0.25).abs() < 1e-15);
        let e = Constraint::parse("comfort<=1").unwrap_err().to_string();
        assert!(e.contains("unknown metric `comfort`"), "{e}");
        assert!(Constraint::parse("mean-transmissibility=1").is_err());
        assert!(Constraint::parse("mean-transmissibility<=x").is_err());
    }

    #[test]
    fn the_wk_weighted_mean_of_a_flat_curve_is_the_curve() {
        let w = [2.0, 6.0, 20.0, 50.0];
        let m = BandMetrics::of(&w, &[0.7; 4]);
        assert!((m.wk_transmissibility - 0.7).abs() < 1e-15);
        assert_eq!(
            (m.mean_transmissibility, m.max_transmissibility),
            (0.7, 0.7)
        );
    }

    #[test]
    fn run_parameters_resolve_the_cutoff_and_simulate_the_same_run() {
        let mut p = Parameters::thesis();
        p.control.law = LawKind::ApproachCutoff;
        p.orifice.open_diameter_m = 0.0127;
        p.control.cutoff_rad_s = 8.0;
        let below = run_parameters(&p, 6.0);
        let above = run_parameters(&p, 12.0);
        assert_eq!(
            (below.control.law, above.control.law),
            (LawKind::Approach, LawKind::Passive)
        );
        let mut other = p;
        other.control.cutoff_rad_s = 7.0;
        assert_eq!(
            run_parameters(&other, 6.0),
            below,
            "one run serves both cut-offs"
        );
        let t = |q: &Parameters| simulate(q, &mut NoRecording).unwrap().transmissibility();
        let mut direct = p;
        direct.terrain.omega_rad_s = 6.0;
        assert_eq!(t(&below), t(&direct));
    }
}
