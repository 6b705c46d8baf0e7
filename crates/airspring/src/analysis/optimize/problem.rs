//! A checked study: the base design, what varies, what is minimised over which
//! band or road, under which constraints.

use super::metrics::{ride_spec, run_parameters, BandMetrics};
use super::search::{Score, SearchOptions};
use super::variables::{Constraint, Variable};
use crate::analysis::road_ride::check_ride;
use crate::analysis::sweep::{check_band, SweepCurve};
use crate::error::OptimizeError;
use crate::excitation::Profile;
use crate::params::{Metric, Parameters, TerrainKind};

/// `robust_best`'s neighbourhood by default: ±2% of each variable's range.
pub const DEFAULT_ROBUST_RADIUS: f64 = 0.02;
/// The widest neighbourhood: half the range (the whole range about the middle).
pub const MAX_ROBUST_RADIUS: f64 = 0.5;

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
    /// The half-width of the neighbourhood `robust_best` is judged over, as a
    /// fraction of each variable's range ([`Self::with_robust_radius`]).
    pub robust_radius: f64,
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
                .find(|w| w.key().dotted() == v.key().dotted())
            {
                let name = if w.name == v.name {
                    v.name.clone()
                } else {
                    format!("{} (as `{}` and `{}`)", v.key().key, w.name, v.name)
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
            robust_radius: DEFAULT_ROBUST_RADIUS,
        })
    }

    /// The study with `robust_best` judged over ±`fraction` of each variable's range
    /// (0 < fraction ≤ [`MAX_ROBUST_RADIUS`]).
    pub fn with_robust_radius(mut self, fraction: f64) -> Result<Self, OptimizeError> {
        if !(fraction > 0.0 && fraction <= MAX_ROBUST_RADIUS) {
            return Err(OptimizeError::RobustRadius {
                radius: fraction,
                max: MAX_ROBUST_RADIUS,
            });
        }
        self.robust_radius = fraction;
        Ok(self)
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

    pub(super) fn bounds(&self) -> Vec<(f64, f64)> {
        self.variables.iter().map(|v| (v.lo, v.hi)).collect()
    }

    pub(super) fn score(&self, metric: Metric, m: &BandMetrics) -> Score {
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

#[cfg(test)]
mod tests {
    use super::*;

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
}
