//! Validation of a whole parameter set: every bad value named at once, with
//! what it must satisfy. Each key's own rules (finite, its sign, its range) are
//! data on the key registry ([`super::registry`]); the rules between keys are
//! code: here, the run's resolution and limits (`run.rs`), the valve, levelling
//! and air path (`air.rs`).

use std::f64::consts::TAU;

use super::names::IntegratorKind;
use super::registry::KEYS;
use super::Parameters;
use crate::error::{InvalidParameters, Problem};

mod air;
mod run;

/// A rate above this (1/s, 1.6 kHz) is no motion of a quarter car but a parameter
/// set that makes the equations stiff: validation then names that parameter rather
/// than the step.
pub const STIFF_RATE_PER_S: f64 = 1e4;

/// The largest static gauge pressure accepted (Pa): 100 MPa, some 100 times an
/// air spring's rating; beyond it the ideal gas and the thesis's flow formula mean
/// nothing.
pub const MAX_STATIC_GAUGE_PRESSURE_PA: f64 = 1e8;

/// Tolerances of the adaptive integrator: `rtol` at least this (a hundred times the
/// double-precision round-off, below which the error estimate is noise) …
pub const MIN_RTOL: f64 = 1e-13;
/// … and `atol` at most this (m, m/s, kg alike: the spring holds a few grams of
/// air, and an absolute error of 1e-5 kg is already 0.3% of it).
pub const MAX_ATOL: f64 = 1e-5;

impl Parameters {
    /// Checks the whole set and names every bad value (not just the first); a half
    /// or full car's corners too, each with its overrides (`params::corner`).
    pub fn validate(&self) -> Result<(), InvalidParameters> {
        self.validate_set(true)
    }

    /// [`Parameters::validate`]; without the corners (`vehicle = false`) for one
    /// corner's own set.
    pub(crate) fn validate_set(&self, vehicle: bool) -> Result<(), InvalidParameters> {
        let mut problems = Vec::new();
        let mut bad = |key: &'static str, value: f64, requirement: &str| {
            // A name or a flag is shown as the config writes it, not as a number.
            let shown = match self.get_key(key) {
                Ok(v @ (super::KeyValue::Text(_) | super::KeyValue::Bool(_))) => {
                    Some(v.to_string())
                }
                _ => None,
            };
            problems.push(Problem {
                shown,
                ..Problem::number(key, value, requirement)
            });
        };
        // Each key's own rules, from the registry: a finite number of its sign.
        for k in KEYS.iter().filter(|k| !k.in_code) {
            let Some(value) = k.number(self) else {
                continue;
            };
            if !value.is_finite() {
                bad(k.dotted_key, value, "must be a finite number");
            } else if !k.sign_admits(value) {
                if let Some(requirement) = k.sign_requirement() {
                    bad(k.dotted_key, value, &requirement);
                }
            }
        }
        let (a, o, sv) = (&self.air_spring, &self.orifice, &self.solver);
        for (key, value) in [("solver.rtol", sv.rtol), ("solver.atol", sv.atol)] {
            if !value.is_finite() || value <= 0.0 {
                bad(key, value, "must be a finite number > 0");
            }
        }
        // Beyond 1% the step control accepts errors the size of the answer.
        if sv.rtol.is_finite() && sv.rtol > 0.01 {
            bad(
                "solver.rtol",
                sv.rtol,
                "must be ≤ 0.01 (a relative error per step)",
            );
        }
        if sv.rtol.is_finite() && sv.rtol > 0.0 && sv.rtol < MIN_RTOL {
            bad(
                "solver.rtol",
                sv.rtol,
                &format!("must be ≥ {MIN_RTOL:e}: below it the error estimate is round-off"),
            );
        }
        if sv.atol.is_finite() && sv.atol > MAX_ATOL {
            bad(
                "solver.atol",
                sv.atol,
                &format!("must be ≤ {MAX_ATOL:e} (m, m/s, kg alike: the spring holds a few grams of air)"),
            );
        }
        if sv.integrator == IntegratorKind::Adaptive && sv.pressure_lag == Some(true) {
            bad(
                "solver.pressure_lag",
                1.0,
                "the thesis's one-evaluation pressure lag belongs to fixed-step integration; the adaptive integrator has none (leave it unset or false)",
            );
        }
        let sst = sv.steady_state_tolerance;
        if !sst.is_finite() || sst < 0.0 {
            bad(
                "solver.steady_state_tolerance",
                sst,
                "must be a finite number ≥ 0",
            );
        }
        let mpm = usize::from(sv.max_period_multiple);
        if !(1..=crate::limits::MAX_STEADY_PERIOD_MULTIPLE).contains(&mpm) {
            bad(
                "solver.max_period_multiple",
                mpm as f64,
                &format!(
                    "must be a whole number of driving periods from 1 to {}",
                    crate::limits::MAX_STEADY_PERIOD_MULTIPLE
                ),
            );
        }
        if o.open_diameter_m.is_finite()
            && o.upstream_diameter_m.is_finite()
            && o.upstream_diameter_m > 0.0
            && o.open_diameter_m >= o.upstream_diameter_m
        {
            bad(
                "orifice.open_diameter_m",
                o.open_diameter_m,
                &format!(
                    "must be smaller than orifice.upstream_diameter_m = {} m (β = d/D < 1)",
                    o.upstream_diameter_m
                ),
            );
        }
        self.check_run_resolution(&mut bad);
        self.check_valve(&mut bad);
        self.check_levelling(&mut bad);
        self.check_air_path(&mut bad);
        self.terrain.check(&mut bad);
        // The physical range of each road kind lives beside the roads.
        crate::excitation::bounds::check(&self.terrain, &mut bad);
        self.check_limits(&mut bad);
        if a.stroke_min_m.is_finite() && a.stroke_max_m.is_finite() {
            if a.stroke_min_m >= a.stroke_max_m {
                bad(
                    "air_spring.stroke_max_m",
                    a.stroke_max_m,
                    &format!(
                        "must be above air_spring.stroke_min_m = {} m",
                        a.stroke_min_m
                    ),
                );
            } else if a.design_height_m.is_finite()
                && !(a.design_height_m >= a.stroke_min_m && a.design_height_m <= a.stroke_max_m)
            {
                bad(
                    "air_spring.design_height_m",
                    a.design_height_m,
                    &format!(
                        "must lie within the volume law's stroke [{}, {}] m",
                        a.stroke_min_m, a.stroke_max_m
                    ),
                );
            }
        }
        let v_min = a.volume_slope_m2 * a.stroke_min_m + a.volume_intercept_m3;
        let v_max = a.volume_slope_m2 * a.stroke_max_m + a.volume_intercept_m3;
        if v_min.is_finite() && v_max.is_finite() && (v_min <= 0.0 || v_max <= 0.0) {
            bad(
                "air_spring.volume_intercept_m3",
                a.volume_intercept_m3,
                &format!(
                    "gives a spring volume ≤ 0 within the stroke (V = {v_min:.6e} … {v_max:.6e} m³)"
                ),
            );
        }
        // The physical ranges, for the keys no check above has named.
        for k in KEYS {
            let (Some(value), Some(range)) = (k.number(self), k.range) else {
                continue;
            };
            if value.is_finite()
                && !range.admits(value)
                && !problems.iter().any(|q| q.key == k.dotted_key)
            {
                let requirement = k.range_requirement().unwrap_or_default();
                problems.push(Problem::number(k.dotted_key, value, requirement));
            }
        }
        if vehicle && self.is_vehicle() {
            let corners = self.vehicle_problems(&problems);
            problems.extend(corners);
        }
        if problems.is_empty() {
            Ok(())
        } else {
            Err(InvalidParameters { problems })
        }
    }

    /// Whether the run ends before its settle time, so that the thesis measurement sees
    /// nothing (T = 0, as the thesis program would report).
    pub fn ends_before_settling(&self) -> bool {
        self.run.duration_s <= self.run.settle_time_s
    }

    /// What a transmissibility measurement needs beyond a valid set: a terrain that
    /// moves, and at least one whole driving period in the run. Without them the
    /// thesis program prints numbers that mean nothing (T = 8.3 from amplitudes of
    /// 1e-17 m with a still terrain; T = 0 when no period fits).
    pub fn check_measurable(&self) -> Result<(), InvalidParameters> {
        let mut problems = Vec::new();
        let t = &self.terrain;
        if t.amplitude_m == 0.0 {
            problems.push(Problem::number(
                "terrain.amplitude_m",
                t.amplitude_m,
                "must be > 0 to measure a transmissibility: a still terrain moves nothing (the ratio would be of round-off)",
            ));
        }
        let periods = self.run.duration_s * t.omega_rad_s / TAU;
        if t.omega_rad_s > 0.0 && periods < 1.0 {
            problems.push(Problem::number(
                "terrain.omega_rad_s",
                t.omega_rad_s,
                format!(
                    "gives a driving period 2π/ω = {:.4e} s longer than the run (run.duration_s = {} s): at least one period is needed to measure a transmissibility",
                    TAU / t.omega_rad_s,
                    self.run.duration_s
                ),
            ));
        }
        if problems.is_empty() {
            Ok(())
        } else {
            Err(InvalidParameters { problems })
        }
    }

    /// Why a transmissibility measured from this set may mean little, though it can
    /// be computed (the thesis program runs such cases and prints a number).
    pub fn measurement_warnings(&self) -> Vec<String> {
        let r = &self.run;
        let w = self.terrain.omega_rad_s;
        let after = (r.duration_s - r.settle_time_s).max(0.0);
        let mut out = Vec::new();
        if w > 0.0 && after * w / TAU < 1.0 {
            // The adaptive run measures its steady cycle, or says which window it
            // took when it found none (`measure::Window`), after the run.
            if self.solver.integrator != IntegratorKind::Adaptive {
                out.push(format!(
                    "less than one driving period ({:.4} s) lies after the settle time run.settle_time_s = {} s: the thesis measurement then sees no whole cycle, and the thesis program prints T = 0 (or half of a partial ratio); the value means nothing",
                    TAU / w,
                    r.settle_time_s
                ));
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thesis_default_is_valid() {
        Parameters::thesis().validate().unwrap();
    }

    #[test]
    fn every_bad_value_is_named() {
        let mut p = Parameters::thesis();
        p.vehicle.sprung_mass_kg = -1.0;
        p.air_spring.accumulator_volume_m3 = 0.0;
        p.orifice.open_diameter_m = 0.03; // ≥ 1 in upstream duct
        p.air_spring.heat_capacity_ratio = 1.0;
        p.orifice.discharge_coefficient = 1.5;
        p.run.step_s = f64::NAN;
        p.air_spring.design_height_m = 1.0;
        let err = p.validate().unwrap_err();
        let keys: Vec<_> = err.problems.iter().map(|q| q.key.as_str()).collect();
        for key in [
            "vehicle.sprung_mass_kg",
            "air_spring.accumulator_volume_m3",
            "orifice.open_diameter_m",
            "air_spring.heat_capacity_ratio",
            "orifice.discharge_coefficient",
            "run.step_s",
            "air_spring.design_height_m",
        ] {
            assert!(keys.contains(&key), "{key} not named in {err}");
        }
        let text = err.to_string();
        assert!(text.contains("-1"), "{text}");
        assert!(text.contains("NaN"), "{text}");
    }

    #[test]
    fn bad_solver_settings_are_named() {
        let mut p = Parameters::thesis();
        p.solver.integrator = IntegratorKind::Adaptive;
        p.solver.rtol = 0.0;
        p.solver.atol = f64::NAN;
        p.solver.steady_state_tolerance = -1.0;
        p.solver.max_period_multiple = 13;
        p.solver.pressure_lag = Some(true);
        let err = p.validate().unwrap_err();
        let keys: Vec<_> = err.problems.iter().map(|q| q.key.as_str()).collect();
        for key in [
            "solver.rtol",
            "solver.atol",
            "solver.steady_state_tolerance",
            "solver.max_period_multiple",
            "solver.pressure_lag",
        ] {
            assert!(keys.contains(&key), "{key} not named in {err}");
        }
    }

    #[test]
    fn bad_law_options_are_named() {
        let mut p = Parameters::thesis();
        p.control.hybrid_weight = 1.5;
        p.control.hysteresis_m = -0.001;
        p.control.hysteresis_m_s = f64::NAN;
        p.control.min_dwell_s = -1.0;
        let err = p.validate().unwrap_err();
        let keys: Vec<_> = err.problems.iter().map(|q| q.key.as_str()).collect();
        for key in [
            "control.hybrid_weight",
            "control.hysteresis_m",
            "control.hysteresis_m_s",
            "control.min_dwell_s",
        ] {
            assert!(keys.contains(&key), "{key} not named in {err}");
        }
        for w in [0.0, 1.0] {
            p = Parameters::thesis();
            p.control.hybrid_weight = w;
            p.validate().unwrap();
        }
    }

    #[test]
    fn zero_orifice_and_zero_terrain_are_allowed() {
        let mut p = Parameters::thesis();
        p.terrain.amplitude_m = 0.0;
        p.orifice.open_diameter_m = 0.0;
        p.validate().unwrap();
    }
}
