//! Validation of a whole parameter set: every bad value named at once, with
//! what it must satisfy.

use super::names::IntegratorKind;
use super::Parameters;
use crate::error::{InvalidParameters, Problem};

impl Parameters {
    /// Every named value, for validation and reports: `(key, value)`.
    pub fn named_values(&self) -> [(&'static str, f64); 35] {
        let (v, a, o, t, r) = (
            &self.vehicle,
            &self.air_spring,
            &self.orifice,
            &self.terrain,
            &self.run,
        );
        [
            ("vehicle.sprung_mass_kg", v.sprung_mass_kg),
            ("vehicle.tire_mass_kg", v.tire_mass_kg),
            ("vehicle.tire_frequency_rad_s", v.tire_frequency_rad_s),
            ("vehicle.tire_damping_ratio", v.tire_damping_ratio),
            ("vehicle.spring_damping_n_s_m", v.spring_damping_n_s_m),
            ("vehicle.gravity_m_s2", v.gravity_m_s2),
            ("air_spring.piston_diameter_m", a.piston_diameter_m),
            ("air_spring.volume_slope_m2", a.volume_slope_m2),
            ("air_spring.volume_intercept_m3", a.volume_intercept_m3),
            ("air_spring.stroke_min_m", a.stroke_min_m),
            ("air_spring.stroke_max_m", a.stroke_max_m),
            ("air_spring.design_height_m", a.design_height_m),
            ("air_spring.accumulator_volume_m3", a.accumulator_volume_m3),
            ("air_spring.heat_capacity_ratio", a.heat_capacity_ratio),
            ("air_spring.ambient_pressure_pa", a.ambient_pressure_pa),
            ("air_spring.ambient_density_kg_m3", a.ambient_density_kg_m3),
            ("orifice.open_diameter_m", o.open_diameter_m),
            ("orifice.upstream_diameter_m", o.upstream_diameter_m),
            ("orifice.discharge_coefficient", o.discharge_coefficient),
            ("orifice.dead_band", o.dead_band),
            ("terrain.omega_rad_s", t.omega_rad_s),
            ("terrain.amplitude_m", t.amplitude_m),
            ("run.step_s", r.step_s),
            ("run.start_time_s", r.start_time_s),
            ("run.duration_s", r.duration_s),
            ("run.output_interval_s", r.output_interval_s),
            ("run.settle_time_s", r.settle_time_s),
            ("run.min_crossing_interval_s", r.min_crossing_interval_s),
            (
                "run.initial_sprung_displacement_m",
                r.initial_sprung_displacement_m,
            ),
            (
                "run.initial_tire_displacement_m",
                r.initial_tire_displacement_m,
            ),
            ("control.cutoff_rad_s", self.control.cutoff_rad_s),
            ("control.hybrid_weight", self.control.hybrid_weight),
            ("control.hysteresis_m", self.control.hysteresis_m),
            ("control.hysteresis_m_s", self.control.hysteresis_m_s),
            ("control.min_dwell_s", self.control.min_dwell_s),
        ]
    }

    /// Checks the whole set and names every bad value (not just the first).
    pub fn validate(&self) -> Result<(), InvalidParameters> {
        let mut problems = Vec::new();
        let mut bad = |key: &'static str, value: f64, requirement: &str| {
            problems.push(Problem {
                key: key.to_string(),
                value,
                requirement: requirement.to_string(),
            });
        };
        for (key, value) in self.named_values() {
            if !value.is_finite() {
                bad(key, value, "must be a finite number");
            }
        }
        let r = &self.run;
        for (key, value) in [
            (
                "run.initial_sprung_velocity_m_s",
                r.initial_sprung_velocity_m_s,
            ),
            ("run.initial_tire_velocity_m_s", r.initial_tire_velocity_m_s),
        ] {
            if !value.is_finite() {
                bad(key, value, "must be a finite number");
            }
        }
        let v = &self.vehicle;
        let a = &self.air_spring;
        let o = &self.orifice;
        let positive = [
            ("vehicle.sprung_mass_kg", v.sprung_mass_kg),
            ("vehicle.tire_mass_kg", v.tire_mass_kg),
            ("vehicle.tire_frequency_rad_s", v.tire_frequency_rad_s),
            ("vehicle.gravity_m_s2", v.gravity_m_s2),
            ("air_spring.piston_diameter_m", a.piston_diameter_m),
            ("air_spring.accumulator_volume_m3", a.accumulator_volume_m3),
            ("air_spring.ambient_pressure_pa", a.ambient_pressure_pa),
            ("air_spring.ambient_density_kg_m3", a.ambient_density_kg_m3),
            ("air_spring.design_height_m", a.design_height_m),
            ("air_spring.stroke_min_m", a.stroke_min_m),
            ("air_spring.stroke_max_m", a.stroke_max_m),
            ("orifice.upstream_diameter_m", o.upstream_diameter_m),
            ("run.step_s", r.step_s),
            ("run.duration_s", r.duration_s),
            ("run.output_interval_s", r.output_interval_s),
            ("control.cutoff_rad_s", self.control.cutoff_rad_s),
        ];
        for (key, value) in positive {
            if value.is_finite() && value <= 0.0 {
                bad(key, value, "must be > 0");
            }
        }
        let non_negative = [
            ("vehicle.tire_damping_ratio", v.tire_damping_ratio),
            ("vehicle.spring_damping_n_s_m", v.spring_damping_n_s_m),
            ("orifice.open_diameter_m", o.open_diameter_m),
            ("orifice.dead_band", o.dead_band),
            ("terrain.omega_rad_s", self.terrain.omega_rad_s),
            ("terrain.amplitude_m", self.terrain.amplitude_m),
            ("run.settle_time_s", r.settle_time_s),
            ("run.min_crossing_interval_s", r.min_crossing_interval_s),
            ("control.hysteresis_m", self.control.hysteresis_m),
            ("control.hysteresis_m_s", self.control.hysteresis_m_s),
            ("control.min_dwell_s", self.control.min_dwell_s),
        ];
        for (key, value) in non_negative {
            if value.is_finite() && value < 0.0 {
                bad(key, value, "must be ≥ 0");
            }
        }
        let w = self.control.hybrid_weight;
        if w.is_finite() && !(0.0..=1.0).contains(&w) {
            bad(
                "control.hybrid_weight",
                w,
                "must lie in [0, 1] (1 = skyhook, 0 = groundhook)",
            );
        }
        let sv = &self.solver;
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
        if o.dead_band.is_finite() && o.dead_band >= 1.0 {
            bad(
                "orifice.dead_band",
                o.dead_band,
                "must be < 1 (a pressure-ratio band)",
            );
        }
        if a.volume_slope_m2.is_finite() && a.volume_slope_m2 <= 0.0 {
            bad(
                "air_spring.volume_slope_m2",
                a.volume_slope_m2,
                "must be > 0 (the bag's volume grows with its height)",
            );
        }
        self.check_run_resolution(&mut bad);
        if a.heat_capacity_ratio.is_finite() && a.heat_capacity_ratio <= 1.0 {
            bad(
                "air_spring.heat_capacity_ratio",
                a.heat_capacity_ratio,
                "must be > 1",
            );
        }
        let c = o.discharge_coefficient;
        if c.is_finite() && !(c > 0.0 && c <= 1.0) {
            bad("orifice.discharge_coefficient", c, "must lie in (0, 1]");
        }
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
        if problems.is_empty() {
            Ok(())
        } else {
            Err(InvalidParameters { problems })
        }
    }

    /// The run's step must be fine enough to follow the tire and the road (else fixed-step integration goes unstable or aliases, and
    /// reports numbers that mean nothing).
    fn check_run_resolution(&self, bad: &mut impl FnMut(&'static str, f64, &str)) {
        let r = &self.run;
        let finite = [
            r.step_s,
            r.duration_s,
            r.settle_time_s,
            self.terrain.omega_rad_s,
        ]
        .iter()
        .all(|v| v.is_finite());
        if !finite || r.step_s <= 0.0 || r.duration_s <= 0.0 {
            return;
        }
        if r.step_s >= r.duration_s {
            bad(
                "run.step_s",
                r.step_s,
                &format!("must be shorter than run.duration_s = {} s", r.duration_s),
            );
        }
        // At least 20 steps per driving period: the thesis measurement samples every step.
        let omega_max = std::f64::consts::TAU / (20.0 * r.step_s);
        if self.terrain.omega_rad_s > omega_max {
            bad(
                "terrain.omega_rad_s",
                self.terrain.omega_rad_s,
                &format!("must be ≤ 2π/(20 h) = {omega_max:.1} rad/s with run.step_s = h = {} s (20 steps a period)", r.step_s),
            );
        }
        if self.solver.integrator != IntegratorKind::Adaptive {
            // At least 12 steps per tire period: well inside the stability limits of RK4
            // (ωh < 2.8) and of the thesis predictor–corrector.
            let w_t = self.vehicle.tire_frequency_rad_s;
            let h_max = std::f64::consts::TAU / (12.0 * w_t);
            if w_t.is_finite() && w_t > 0.0 && r.step_s > h_max {
                bad(
                    "run.step_s",
                    r.step_s,
                    &format!(
                        "must be ≤ 2π/(12 ω_t) = {h_max:.3e} s for the fixed-step {} integrator to follow the {w_t} rad/s tire",
                        self.solver.integrator.name()
                    ),
                );
            }
            let steps = r.duration_s / r.step_s;
            if steps > 1e8 {
                bad(
                    "run.step_s",
                    r.step_s,
                    &format!("makes {steps:.1e} steps over run.duration_s; at most 1e8"),
                );
            }
        }
    }

    /// Whether the run ends before its settle time, so that the thesis measurement sees
    /// nothing (T = 0, as the thesis program would report).
    pub fn ends_before_settling(&self) -> bool {
        self.run.duration_s <= self.run.settle_time_s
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
        p.solver.pressure_lag = Some(true);
        let err = p.validate().unwrap_err();
        let keys: Vec<_> = err.problems.iter().map(|q| q.key.as_str()).collect();
        for key in [
            "solver.rtol",
            "solver.atol",
            "solver.steady_state_tolerance",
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
