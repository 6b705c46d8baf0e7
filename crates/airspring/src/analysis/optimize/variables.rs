//! What a study varies and what it keeps within limits: [`Variable`] (an
//! optimisable key of the registry by its TOML key or one of its aliases, `cs`,
//! `orifice_in` in inches, with bounds) and [`Constraint`] (`METRIC<=VALUE`).

use serde::Serialize;

use crate::error::OptimizeError;
use crate::params::registry::{self, KeySpec};
use crate::params::{Metric, Named, NumericKey, Parameters};

/// The key the band objectives sweep, which no study varies by name.
const SWEPT: &str = "terrain.omega_rad_s";

/// Whether a study may vary a key by name.
fn variable(k: &KeySpec) -> bool {
    k.optimisable
}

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
    registry::names_with_aliases(registry::optimisable().filter(|k| k.dotted_key != SWEPT))
}

impl Variable {
    /// The variable a name gives, with bounds `[lo, hi]` in its unit. Checks the name
    /// and that the bounds are finite with `lo < hi` (not yet the parameter's valid
    /// range: see [`super::OptimizeProblem::new`]).
    pub fn new(name: &str, lo: f64, hi: f64) -> Result<Self, OptimizeError> {
        let resolved =
            registry::resolve_in(name, variable).map_err(|_| OptimizeError::UnknownParameter {
                name: name.to_string(),
                known: variable_names(),
            })?;
        let (key, si_per_unit, unit) = (resolved.spec, resolved.si_per_unit, resolved.unit);
        if key.dotted_key == SWEPT {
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn variables_are_named_and_ranged() {
        // The registry's aliases name the same key as its field.
        let cs = Variable::parse("cs=100:900").unwrap();
        assert_eq!(
            (cs.key().dotted_key, cs.unit),
            ("vehicle.spring_damping_n_s_m", "N·s/m")
        );
        let delay = Variable::parse("delay_s=0:0.1").unwrap();
        assert_eq!(delay.key().dotted_key, "valve.delay_s");
        let e = Variable::parse("nope=1:2").unwrap_err().to_string();
        assert!(
            e.contains("spring_damping_n_s_m (cs)") && e.contains("open_diameter_m (orifice_in)"),
            "{e}"
        );
        assert!(!e.contains("omega_rad_s"), "{e}");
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
}
