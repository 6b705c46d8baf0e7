//! The parameters a fit can adjust: their names, units and default bounds, and
//! the parsing of `--params` and `--bounds`.
//!
//! A parameter is named as `airspring optimize --vary` names it: by its config
//! key without the section (`spring_damping_n_s_m`), or with it
//! (`vehicle.spring_damping_n_s_m`); the short names the fit used first (`cs`,
//! `accumulator_volume`, …) are accepted as aliases. The names live in one table
//! (`TABLE`), to be replaced by the key registry's entries.

use serde::Serialize;

use crate::error::FitError;
use crate::params::Parameters;
use crate::units::{M3_PER_FT3, M_PER_IN, NS_M_PER_LBFS_FT};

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

/// One fittable parameter: its config key, its short alias, units, default
/// bounds and how it is read and written.
struct Entry {
    param: FitParameter,
    /// `section.key`.
    key: &'static str,
    alias: &'static str,
    si_unit: &'static str,
    thesis_unit: &'static str,
    si_per_thesis: f64,
    /// Wide, physical ranges around the thesis's values (SI).
    bounds: (f64, f64),
    get: fn(&Parameters) -> f64,
    set: fn(&mut Parameters, f64),
}

/// Every fittable parameter, in the order `--params` lists them.
const TABLE: [Entry; 9] = [
    Entry {
        param: FitParameter::Cs,
        key: "vehicle.spring_damping_n_s_m",
        alias: "cs",
        si_unit: "N·s/m",
        thesis_unit: "lbf·s/ft",
        si_per_thesis: NS_M_PER_LBFS_FT,
        // Thesis: 9–16 lbf·s/ft.
        bounds: (1.0 * NS_M_PER_LBFS_FT, 60.0 * NS_M_PER_LBFS_FT),
        get: |p| p.vehicle.spring_damping_n_s_m,
        set: |p, v| p.vehicle.spring_damping_n_s_m = v,
    },
    Entry {
        param: FitParameter::AccumulatorVolume,
        key: "air_spring.accumulator_volume_m3",
        alias: "accumulator_volume",
        si_unit: "m³",
        thesis_unit: "ft³",
        si_per_thesis: M3_PER_FT3,
        // Thesis: 0.08 ft³ measured, tuned lower (.055).
        bounds: (0.005 * M3_PER_FT3, 0.5 * M3_PER_FT3),
        get: |p| p.air_spring.accumulator_volume_m3,
        set: |p, v| p.air_spring.accumulator_volume_m3 = v,
    },
    Entry {
        param: FitParameter::DeadBand,
        key: "orifice.dead_band",
        alias: "dead_band",
        si_unit: "1",
        thesis_unit: "1",
        si_per_thesis: 1.0,
        // Below about 3e-4 the adaptive run's sliding treatment needs many events per
        // cycle (issue 5 note); a band of 0 is the thesis formula's 0/0.
        bounds: (1e-3, 0.1),
        get: |p| p.orifice.dead_band,
        set: |p, v| p.orifice.dead_band = v,
    },
    Entry {
        param: FitParameter::DischargeCoefficient,
        key: "orifice.discharge_coefficient",
        alias: "discharge_coefficient",
        si_unit: "1",
        thesis_unit: "1",
        si_per_thesis: 1.0,
        bounds: (0.05, 1.0),
        get: |p| p.orifice.discharge_coefficient,
        set: |p, v| p.orifice.discharge_coefficient = v,
    },
    Entry {
        param: FitParameter::TireFrequency,
        key: "vehicle.tire_frequency_rad_s",
        alias: "tire_frequency",
        si_unit: "rad/s",
        thesis_unit: "rad/s",
        si_per_thesis: 1.0,
        bounds: (10.0, 300.0),
        get: |p| p.vehicle.tire_frequency_rad_s,
        set: |p, v| p.vehicle.tire_frequency_rad_s = v,
    },
    Entry {
        param: FitParameter::TireDampingRatio,
        key: "vehicle.tire_damping_ratio",
        alias: "tire_damping_ratio",
        si_unit: "1",
        thesis_unit: "1",
        si_per_thesis: 1.0,
        bounds: (0.0, 1.0),
        get: |p| p.vehicle.tire_damping_ratio,
        set: |p, v| p.vehicle.tire_damping_ratio = v,
    },
    Entry {
        param: FitParameter::PipeDiameter,
        key: "pipe.inner_diameter_m",
        alias: "pipe_diameter",
        si_unit: "m",
        thesis_unit: "in",
        si_per_thesis: M_PER_IN,
        // 1 mm (a capillary) to 2 in (a duct).
        bounds: (1e-3, 0.05),
        get: |p| p.pipe.inner_diameter_m,
        set: |p, v| p.pipe.inner_diameter_m = v,
    },
    Entry {
        param: FitParameter::HeatTimeConstant,
        key: "gas.heat_time_constant_s",
        alias: "heat_time_constant",
        si_unit: "s",
        thesis_unit: "s",
        si_per_thesis: 1.0,
        // 0.05 s (nearly isothermal at a suspension's frequencies) to 100 s (adiabatic).
        bounds: (0.05, 100.0),
        get: |p| p.gas.heat_time_constant_s,
        set: |p, v| p.gas.heat_time_constant_s = v,
    },
    Entry {
        param: FitParameter::PolytropicExponent,
        key: "gas.polytropic_exponent",
        alias: "polytropic_exponent",
        si_unit: "1",
        thesis_unit: "1",
        si_per_thesis: 1.0,
        // Isothermal to isentropic (for γ = 1.4, the thesis's).
        bounds: (1.0, 1.4),
        get: Parameters::polytropic_exponent,
        set: |p, v| p.gas.polytropic_exponent = Some(v),
    },
];

// Each variant's entry is the one at its index, checked when compiling.
const _: () = {
    let mut i = 0;
    while i < TABLE.len() {
        assert!(
            TABLE[i].param as usize == i,
            "TABLE is in declaration order"
        );
        i += 1;
    }
};

impl FitParameter {
    /// All of them, in the order `--params` lists them.
    pub const ALL: [FitParameter; 9] = {
        let mut all = [FitParameter::Cs; 9];
        let mut i = 0;
        while i < TABLE.len() {
            all[i] = TABLE[i].param;
            i += 1;
        }
        all
    };

    fn entry(self) -> &'static Entry {
        &TABLE[self as usize]
    }

    /// The name reports use: the config key without its section, as `optimize
    /// --vary` names it (`spring_damping_n_s_m`).
    pub fn name(self) -> &'static str {
        let key = self.entry().key;
        key.split_once('.').map_or(key, |(_, name)| name)
    }

    /// The short name accepted besides [`Self::name`] (`cs`).
    pub fn alias(self) -> &'static str {
        self.entry().alias
    }

    /// The parameter a name gives: [`Self::name`], [`Self::key`] or [`Self::alias`].
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL
            .into_iter()
            .find(|p| name == p.name() || name == p.key() || name == p.alias())
    }

    /// All names with their aliases, for messages and help.
    pub fn known_names() -> String {
        Self::ALL
            .map(|p| match p.alias() {
                a if a == p.name() => a.to_string(),
                a => format!("{} ({a})", p.name()),
            })
            .join(", ")
    }

    /// The config key it sets (`vehicle.spring_damping_n_s_m`).
    pub fn key(self) -> &'static str {
        self.entry().key
    }

    /// The SI unit (`1` for a ratio).
    pub fn si_unit(self) -> &'static str {
        self.entry().si_unit
    }

    /// The thesis's unit.
    pub fn thesis_unit(self) -> &'static str {
        self.entry().thesis_unit
    }

    /// A value in SI converted to the thesis's unit.
    pub fn to_thesis(self, si: f64) -> f64 {
        let factor = self.entry().si_per_thesis;
        if factor == 1.0 {
            si
        } else {
            si / factor
        }
    }

    /// Its value in a parameter set (SI).
    pub fn get(self, p: &Parameters) -> f64 {
        (self.entry().get)(p)
    }

    /// Sets its value in a parameter set (SI).
    pub fn set(self, p: &mut Parameters, v: f64) {
        (self.entry().set)(p, v)
    }

    /// Default bounds (SI): wide, physical ranges around the thesis's values.
    pub fn default_bounds(self) -> (f64, f64) {
        self.entry().bounds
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

/// Checks bounds against what the parameter can physically be.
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::numeric_key;

    #[test]
    fn names_keys_and_aliases_round_trip_and_unknown_names_are_listed() {
        for (i, p) in FitParameter::ALL.into_iter().enumerate() {
            assert_eq!(p as usize, i);
            for name in [p.name(), p.key(), p.alias()] {
                assert_eq!(FitParameter::from_name(name), Some(p), "{name}");
            }
            // The name optimise uses, where optimise can vary the parameter.
            if let Some(k) = numeric_key(p.name()) {
                assert_eq!(k.dotted(), p.key());
                assert_eq!((k.si_unit, k.thesis_unit), (p.si_unit(), p.thesis_unit()));
            }
            // Every key writes its own field.
            let mut params = Parameters::thesis();
            let v = 0.5 * (p.default_bounds().0 + p.default_bounds().1);
            p.set(&mut params, v);
            assert_eq!(p.get(&params), v, "{}", p.key());
        }
        assert_eq!(
            parse_parameter_list("cs, accumulator_volume_m3,orifice.dead_band").unwrap(),
            [
                FitParameter::Cs,
                FitParameter::AccumulatorVolume,
                FitParameter::DeadBand
            ]
        );
        let e = parse_parameter_list("cs,volume").unwrap_err().to_string();
        assert!(
            e.contains("`volume`") && e.contains("accumulator_volume_m3 (accumulator_volume)"),
            "{e}"
        );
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
                (FitParameter::DeadBand, 0.01, 0.05)
            );
        }
        for (spec, want) in [
            ("dead_band=0.05:0.01", "LO < HI"),
            ("dead_band=0.05:0.05", "LO < HI"),
            ("cs=0:100", "must stay > 0"),
            ("spring_damping_n_s_m=0:100", "must stay > 0"),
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
}
