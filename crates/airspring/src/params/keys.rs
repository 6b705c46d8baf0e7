//! Every numeric model parameter by its TOML key, with its SI unit and the
//! thesis's unit: what a study that varies parameters by name (`airspring
//! optimize --vary NAME=LO:HI`) reads and writes, and how it reports them.
//!
//! The solver's tolerances are settings of the numerics, not of the car, and are
//! not listed.

use super::Parameters;
use crate::units::{
    KG_M3_PER_SLUG_FT3, KG_PER_SLUG, M2_PER_FT2, M3_PER_FT3, M_PER_FT, M_PER_IN, NS_M_PER_LBFS_FT,
    PA_PER_PSF,
};

/// One numeric parameter: where it lives and its units.
#[derive(Debug, Clone, Copy)]
pub struct NumericKey {
    /// The TOML table (`vehicle`, `orifice`, …).
    pub section: &'static str,
    /// The key in it (`open_diameter_m`).
    pub key: &'static str,
    /// Its SI unit (`1` for a ratio).
    pub si_unit: &'static str,
    /// The unit the thesis gives it in.
    pub thesis_unit: &'static str,
    /// SI units per thesis unit.
    pub si_per_thesis: f64,
    get: fn(&Parameters) -> f64,
    set: fn(&mut Parameters, f64),
}

impl NumericKey {
    /// Its value in a parameter set (SI).
    pub fn get(&self, p: &Parameters) -> f64 {
        (self.get)(p)
    }

    /// Sets its value (SI).
    pub fn set(&self, p: &mut Parameters, si: f64) {
        (self.set)(p, si)
    }

    /// `section.key`, as validation names it.
    pub fn dotted(&self) -> String {
        format!("{}.{}", self.section, self.key)
    }

    /// A value in SI in the thesis's unit.
    pub fn to_thesis(&self, si: f64) -> f64 {
        si / self.si_per_thesis
    }
}

macro_rules! keys {
    ($( $sec:ident . $key:ident : $si:literal, $thesis:literal, $factor:expr; )+) => {
        &[$(NumericKey {
            section: stringify!($sec),
            key: stringify!($key),
            si_unit: $si,
            thesis_unit: $thesis,
            si_per_thesis: $factor,
            get: |p| p.$sec.$key,
            set: |p, v| p.$sec.$key = v,
        },)+]
    };
}

/// Every numeric parameter, in config order (units as `io::thesis_input` converts them).
pub const NUMERIC_KEYS: &[NumericKey] = keys! {
    vehicle.sprung_mass_kg: "kg", "slug", KG_PER_SLUG;
    vehicle.tire_mass_kg: "kg", "slug", KG_PER_SLUG;
    vehicle.tire_frequency_rad_s: "rad/s", "rad/s", 1.0;
    vehicle.tire_damping_ratio: "1", "1", 1.0;
    vehicle.spring_damping_n_s_m: "N·s/m", "lbf·s/ft", NS_M_PER_LBFS_FT;
    vehicle.gravity_m_s2: "m/s²", "ft/s²", M_PER_FT;
    air_spring.piston_diameter_m: "m", "in", M_PER_IN;
    air_spring.volume_slope_m2: "m²", "ft³/ft", M2_PER_FT2;
    air_spring.volume_intercept_m3: "m³", "ft³", M3_PER_FT3;
    air_spring.stroke_min_m: "m", "ft", M_PER_FT;
    air_spring.stroke_max_m: "m", "ft", M_PER_FT;
    air_spring.design_height_m: "m", "in", M_PER_IN;
    air_spring.accumulator_volume_m3: "m³", "ft³", M3_PER_FT3;
    air_spring.heat_capacity_ratio: "1", "1", 1.0;
    air_spring.ambient_pressure_pa: "Pa", "psf", PA_PER_PSF;
    air_spring.ambient_density_kg_m3: "kg/m³", "slug/ft³", KG_M3_PER_SLUG_FT3;
    orifice.open_diameter_m: "m", "in", M_PER_IN;
    orifice.upstream_diameter_m: "m", "in", M_PER_IN;
    orifice.discharge_coefficient: "1", "1", 1.0;
    orifice.dead_band: "1", "1", 1.0;
    terrain.omega_rad_s: "rad/s", "rad/s", 1.0;
    terrain.amplitude_m: "m", "ft", M_PER_FT;
    run.step_s: "s", "s", 1.0;
    run.start_time_s: "s", "s", 1.0;
    run.duration_s: "s", "s", 1.0;
    run.output_interval_s: "s", "s", 1.0;
    run.settle_time_s: "s", "s", 1.0;
    run.min_crossing_interval_s: "s", "s", 1.0;
    run.initial_sprung_displacement_m: "m", "ft", M_PER_FT;
    run.initial_sprung_velocity_m_s: "m/s", "ft/s", M_PER_FT;
    run.initial_tire_displacement_m: "m", "ft", M_PER_FT;
    run.initial_tire_velocity_m_s: "m/s", "ft/s", M_PER_FT;
    control.cutoff_rad_s: "rad/s", "rad/s", 1.0;
    control.hybrid_weight: "1", "1", 1.0;
    control.hysteresis_m: "m", "in", M_PER_IN;
    control.hysteresis_m_s: "m/s", "in/s", M_PER_IN;
    control.min_dwell_s: "s", "s", 1.0;
    control.accel_filter_rad_s: "rad/s", "rad/s", 1.0;
    valve.delay_s: "s", "s", 1.0;
    valve.opening_time_constant_s: "s", "s", 1.0;
    valve.closing_time_constant_s: "s", "s", 1.0;
    valve.area_rate_limit_m2_s: "m²/s", "ft²/s", M2_PER_FT2;
};

/// The parameter with this key, given without its section (`cutoff_rad_s`) or with
/// it (`control.cutoff_rad_s`).
pub fn numeric_key(name: &str) -> Option<&'static NumericKey> {
    NUMERIC_KEYS.iter().find(|k| {
        k.key == name
            || (name.strip_prefix(k.section)).and_then(|r| r.strip_prefix('.')) == Some(k.key)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_key_reads_and_writes_its_own_field_and_is_unique() {
        let base = Parameters::thesis();
        for (i, k) in NUMERIC_KEYS.iter().enumerate() {
            let mut p = base;
            let v = k.get(&p) + 1.25;
            k.set(&mut p, v);
            assert_eq!(k.get(&p), v, "{}", k.dotted());
            // Exactly one field changed: every other key reads the base's value.
            for other in NUMERIC_KEYS.iter().filter(|o| o.key != k.key) {
                assert_eq!(
                    other.get(&p),
                    other.get(&base),
                    "{} moved {}",
                    k.key,
                    other.key
                );
            }
            assert!(
                NUMERIC_KEYS[..i].iter().all(|o| o.key != k.key),
                "{} twice",
                k.key
            );
            assert_eq!(numeric_key(k.key).map(|f| f.dotted()), Some(k.dotted()));
            assert!(numeric_key(&k.dotted()).is_some());
        }
        assert!(numeric_key("no_such_key").is_none());
    }

    #[test]
    fn every_validated_value_is_a_key() {
        for (dotted, _) in Parameters::thesis().named_values() {
            assert!(
                NUMERIC_KEYS.iter().any(|k| k.dotted() == dotted),
                "{dotted} is validated but not in NUMERIC_KEYS"
            );
        }
    }

    #[test]
    fn thesis_units_match_the_thesis_input() {
        // Thesis input: ms = 4.6 slug, cs = 11 lbf·s/ft, av = 0.08 ft³, dh = 10.5 in.
        let p = Parameters::thesis();
        for (key, thesis) in [
            ("sprung_mass_kg", 4.6),
            ("spring_damping_n_s_m", 11.0),
            ("accumulator_volume_m3", 0.08),
            ("design_height_m", 10.5),
            ("piston_diameter_m", 2.35),
        ] {
            let k = numeric_key(key).unwrap();
            assert!(
                (k.to_thesis(k.get(&p)) / thesis - 1.0).abs() < 1e-12,
                "{key}"
            );
        }
    }
}
