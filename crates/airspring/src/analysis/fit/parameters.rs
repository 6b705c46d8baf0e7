//! The parameters a fit can adjust: the key registry's fittable keys
//! ([`crate::params::registry::fittable`]), their default bounds, and the parsing
//! of `--params` and `--bounds`.
//!
//! A parameter is named as `airspring optimize --vary` names it: by its config
//! key without the section (`spring_damping_n_s_m`), or with it
//! (`vehicle.spring_damping_n_s_m`), or by one of the registry's aliases (`cs`,
//! `accumulator_volume`, …: the short names the fit used first).

use crate::error::FitError;
use crate::params::registry::{self, KeySpec};
use crate::params::Parameters;
use crate::units::{M3_PER_FT3, NS_M_PER_LBFS_FT};

/// A parameter the fit can adjust: a fittable key of the registry.
#[derive(Debug, Clone, Copy)]
pub struct FitParameter {
    spec: &'static KeySpec,
}

impl PartialEq for FitParameter {
    fn eq(&self, other: &Self) -> bool {
        self.spec.dotted_key == other.spec.dotted_key
    }
}

impl Eq for FitParameter {}

impl std::hash::Hash for FitParameter {
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        self.spec.dotted_key.hash(state);
    }
}

/// The default search box of a fittable key (SI): wide, physical ranges around
/// the thesis's values. A fit's own choice, not the key's valid range.
fn default_bounds_of(dotted_key: &str) -> Option<(f64, f64)> {
    Some(match dotted_key {
        // Thesis: 9–16 lbf·s/ft.
        "vehicle.spring_damping_n_s_m" => (1.0 * NS_M_PER_LBFS_FT, 60.0 * NS_M_PER_LBFS_FT),
        // Thesis: 0.08 ft³ measured, tuned lower (.055).
        "air_spring.accumulator_volume_m3" => (0.005 * M3_PER_FT3, 0.5 * M3_PER_FT3),
        // Below about 3e-4 the adaptive run's sliding treatment needs many events per
        // cycle (issue 5 note); a band of 0 is the thesis formula's 0/0.
        "orifice.dead_band" => (1e-3, 0.1),
        "orifice.discharge_coefficient" => (0.05, 1.0),
        "vehicle.tire_frequency_rad_s" => (10.0, 300.0),
        "vehicle.tire_damping_ratio" => (0.0, 1.0),
        // 1 mm (a capillary) to 2 in (a duct).
        "pipe.inner_diameter_m" => (1e-3, 0.05),
        // 0.05 s (nearly isothermal at a suspension's frequencies) to 100 s (adiabatic).
        "gas.heat_time_constant_s" => (0.05, 100.0),
        // Isothermal to isentropic (for γ = 1.4, the thesis's).
        "gas.polytropic_exponent" => (1.0, 1.4),
        _ => return None,
    })
}

impl FitParameter {
    /// All of them, in config order (the registry's).
    pub fn all() -> impl Iterator<Item = FitParameter> {
        registry::fittable().map(|spec| FitParameter { spec })
    }

    /// The registry's entry.
    pub fn spec(self) -> &'static KeySpec {
        self.spec
    }

    /// The name reports use: the config key without its section, as `optimize
    /// --vary` names it (`spring_damping_n_s_m`).
    pub fn name(self) -> &'static str {
        self.spec.key
    }

    /// The short name accepted besides [`Self::name`] (`cs`; the name itself
    /// when the registry gives the key no alias).
    pub fn alias(self) -> &'static str {
        self.spec.short_name()
    }

    /// The parameter a name gives: [`Self::name`], [`Self::key`] or an alias in
    /// the key's SI unit.
    pub fn from_name(name: &str) -> Option<Self> {
        registry::resolve_in(name, |k| k.fittable)
            .ok()
            .filter(|r| r.si_per_unit == 1.0)
            .map(|r| FitParameter { spec: r.spec })
    }

    /// All names with their aliases, for messages and help.
    pub fn known_names() -> String {
        registry::names_with_aliases(registry::fittable())
    }

    /// The config key it sets (`vehicle.spring_damping_n_s_m`).
    // The dotted key, which configs and reports call the key; the field is `name`.
    #[allow(clippy::misnamed_getters)]
    pub fn key(self) -> &'static str {
        self.spec.dotted_key
    }

    /// The SI unit (`1` for a ratio).
    pub fn si_unit(self) -> &'static str {
        self.spec.si_unit
    }

    /// The thesis's unit.
    pub fn thesis_unit(self) -> &'static str {
        self.spec.thesis_unit
    }

    /// A value in SI converted to the thesis's unit.
    pub fn to_thesis(self, si: f64) -> f64 {
        self.spec.to_thesis(si)
    }

    /// Its value in a parameter set (SI; an unset polytropic exponent is γ).
    pub fn get(self, p: &Parameters) -> f64 {
        self.spec.get(p)
    }

    /// Sets its value in a parameter set (SI).
    pub fn set(self, p: &mut Parameters, v: f64) {
        self.spec.set(p, v)
    }

    /// Default bounds (SI): wide, physical ranges around the thesis's values.
    pub fn default_bounds(self) -> (f64, f64) {
        default_bounds_of(self.spec.dotted_key)
            .expect("every fittable key has default bounds (checked by a test)")
    }
}

fn unknown(name: &str) -> FitError {
    FitError::UnknownParameter {
        name: name.to_string(),
        known: FitParameter::known_names(),
    }
}

/// Parses `spring_damping_n_s_m,accumulator_volume_m3` (or `cs,accumulator_volume`).
pub fn parse_parameter_list(list: &str) -> Result<Vec<FitParameter>, FitError> {
    let mut out = Vec::new();
    for name in list.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let p = FitParameter::from_name(name).ok_or_else(|| unknown(name))?;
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
    let p = FitParameter::from_name(name).ok_or_else(|| unknown(name))?;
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

/// Checks bounds against what the parameter can physically be: finite, ordered,
/// above 0 for a scale searched in its logarithm, and within the key's sign and
/// range in the registry (rules kept in code are checked with the base
/// parameters by [`super::FitProblem::new`]).
pub(super) fn check_bounds(p: FitParameter, lo: f64, hi: f64) -> Result<(), FitError> {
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
    let spec = p.spec;
    if p.default_bounds().0 > 0.0 && lo <= 0.0 {
        return Err(bad("this parameter must stay > 0"));
    }
    if !(spec.sign_admits(lo) && spec.sign_admits(hi)) {
        let need = spec.sign_requirement().unwrap_or_default();
        return Err(bad(&format!("{} {need}", spec.dotted_key)));
    }
    if spec.range.is_some_and(|r| !(r.admits(lo) && r.admits(hi))) {
        let need = spec.range_requirement().unwrap_or_default();
        return Err(bad(&format!("{} {need}", spec.dotted_key)));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::numeric_key;

    fn named(name: &str) -> FitParameter {
        FitParameter::from_name(name).unwrap()
    }

    #[test]
    fn names_keys_and_aliases_round_trip_and_unknown_names_are_listed() {
        assert_eq!(FitParameter::all().count(), 9);
        for p in FitParameter::all() {
            for name in [p.name(), p.key(), p.alias()] {
                assert_eq!(FitParameter::from_name(name), Some(p), "{name}");
            }
            // The name optimise uses, where optimise can vary the parameter.
            if let Some(k) = numeric_key(p.name()) {
                assert_eq!(k.dotted(), p.key());
                assert_eq!((k.si_unit, k.thesis_unit), (p.si_unit(), p.thesis_unit()));
            }
            // Every key writes its own field, and its default bounds are admitted.
            let (lo, hi) = p.default_bounds();
            check_bounds(p, lo, hi).unwrap();
            let mut params = Parameters::thesis();
            let v = 0.5 * (lo + hi);
            p.set(&mut params, v);
            assert_eq!(p.get(&params), v, "{}", p.key());
        }
        // An unset polytropic exponent reads as γ, the value the run uses.
        let n = named("polytropic_exponent");
        let p = Parameters::thesis();
        assert_eq!(p.gas.polytropic_exponent, None);
        assert_eq!(n.get(&p), p.air_spring.heat_capacity_ratio);
        assert_eq!(
            parse_parameter_list("cs, accumulator_volume_m3,orifice.dead_band").unwrap(),
            [named("cs"), named("accumulator_volume"), named("dead_band")]
        );
        // Optimise's keys that no fit adjusts, and its aliases in other units, are no fit names.
        for name in ["sprung_mass_kg", "orifice_in", "volume"] {
            let e = parse_parameter_list(&format!("cs,{name}"))
                .unwrap_err()
                .to_string();
            assert!(
                e.contains(&format!("`{name}`"))
                    && e.contains("accumulator_volume_m3 (accumulator_volume)")
                    && e.contains("spring_damping_n_s_m (cs)"),
                "{e}"
            );
        }
        for twice in ["cs,cs", "cs,spring_damping_n_s_m"] {
            let e = parse_parameter_list(twice).unwrap_err().to_string();
            assert!(e.contains("twice"), "{e}");
        }
        assert!(parse_parameter_list(" , ").is_err());
    }

    #[test]
    fn bounds_are_checked() {
        for spec in ["dead_band=0.01:0.05", "orifice.dead_band=0.01:0.05"] {
            assert_eq!(
                parse_bounds(spec).unwrap(),
                (named("dead_band"), 0.01, 0.05)
            );
        }
        for (spec, want) in [
            ("dead_band=0.05:0.01", "LO < HI"),
            ("dead_band=0.05:0.05", "LO < HI"),
            ("cs=0:100", "must stay > 0"),
            ("spring_damping_n_s_m=0:100", "must stay > 0"),
            ("dead_band=0.01:1.5", "orifice.dead_band must lie in [0, 1)"),
            ("discharge_coefficient=0.5:1.5", "must lie in (0, 1]"),
            (
                "tire_damping_ratio=-1:0.5",
                "vehicle.tire_damping_ratio must be ≥ 0",
            ),
            ("dead_band=0:0.05", "must stay > 0"),
            ("nope=1:2", "unknown fit parameter `nope`"),
            ("cs=1", "NAME=LO:HI"),
            ("cs=a:2", "`a` is not a number"),
        ] {
            let e = parse_bounds(spec).unwrap_err().to_string();
            assert!(e.contains(want), "{spec}: {e}");
        }
    }
}
