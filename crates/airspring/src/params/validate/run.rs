//! The run's own rules: its step against the road and the model's fastest rate,
//! and every count bounded before anything runs.

use std::f64::consts::TAU;

use super::{MAX_STATIC_GAUGE_PRESSURE_PA, STIFF_RATE_PER_S};
use crate::limits::{
    ADAPTIVE_STABILITY, ADAPTIVE_STEPS_PER_PERIOD, FIXED_STEP_STABILITY, MAX_ADAPTIVE_STEPS,
    MAX_FIXED_STEPS, MAX_OUTPUT_ROWS, MAX_TIME_S,
};
use crate::params::{IntegratorKind, KeyValue, Parameters};
use crate::physics::time_scales::{fastest_rate, fastest_state_rate};

impl Parameters {
    /// The run's step must be fine enough to follow the tire and the road (else fixed-step integration goes unstable or aliases, and
    /// reports numbers that mean nothing).
    pub(super) fn check_run_resolution(&self, bad: &mut impl FnMut(&'static str, f64, &str)) {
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
                "run.duration_s",
                r.duration_s,
                &format!("must be longer than the step run.step_s = {} s", r.step_s),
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
    }

    /// Every count bounded before anything runs ([`crate::limits`]), and the step
    /// (or the adaptive integrator's step count) against the model's fastest rate,
    /// naming the parameter that makes the equations stiff.
    pub(super) fn check_limits(&self, bad: &mut impl FnMut(&'static str, f64, &str)) {
        let r = &self.run;
        if !self.named_values().iter().all(|(_, v)| v.is_finite())
            || r.step_s <= 0.0
            || r.duration_s <= 0.0
            || r.output_interval_s <= 0.0
            || self.vehicle.sprung_mass_kg <= 0.0
            || self.vehicle.tire_mass_kg <= 0.0
            || self.air_spring.piston_diameter_m <= 0.0
        {
            return; // named above
        }
        if r.start_time_s.abs() > MAX_TIME_S || r.start_time_s + r.duration_s > MAX_TIME_S {
            let key = if r.start_time_s.abs() > MAX_TIME_S {
                ("run.start_time_s", r.start_time_s)
            } else {
                ("run.duration_s", r.duration_s)
            };
            bad(
                key.0,
                key.1,
                &format!(
                    "the run must end by t = {MAX_TIME_S:e} s (it ends at {:e} s): later, the time's round-off eats into the steps",
                    r.start_time_s + r.duration_s
                ),
            );
            return;
        }
        let rows = r.duration_s / r.output_interval_s;
        if rows > MAX_OUTPUT_ROWS {
            bad(
                "run.output_interval_s",
                r.output_interval_s,
                &format!(
                    "makes {rows:.1e} output rows over run.duration_s = {} s; at most {MAX_OUTPUT_ROWS:e}",
                    r.duration_s
                ),
            );
        }
        let v = &self.vehicle;
        let gauge = v.sprung_mass_kg * v.gravity_m_s2 / self.piston_area_m2();
        if gauge > MAX_STATIC_GAUGE_PRESSURE_PA {
            bad(
                "vehicle.sprung_mass_kg",
                v.sprung_mass_kg,
                &format!(
                    "needs a static gauge pressure m_s g / A_p = {gauge:.3e} Pa; at most {MAX_STATIC_GAUGE_PRESSURE_PA:e} Pa for an air spring"
                ),
            );
            return;
        }
        // The loaded car meets the same limit: its spring carries the load after the step.
        let loaded = v.loaded_mass_kg();
        let loaded_gauge = loaded * v.gravity_m_s2 / self.piston_area_m2();
        if v.load_step_kg.is_finite() && loaded_gauge > MAX_STATIC_GAUGE_PRESSURE_PA {
            bad(
                "vehicle.load_step_kg",
                v.load_step_kg,
                &format!(
                    "makes the loaded car (vehicle.sprung_mass_kg + load_step_kg = {loaded:.6e} kg) need a static gauge pressure (m_s + load) g / A_p = {loaded_gauge:.3e} Pa; at most {MAX_STATIC_GAUGE_PRESSURE_PA:e} Pa for an air spring"
                ),
            );
            return;
        }
        let a = &self.air_spring;
        let h0 =
            a.design_height_m + r.initial_sprung_displacement_m - r.initial_tire_displacement_m;
        let design_inside =
            a.design_height_m >= a.stroke_min_m && a.design_height_m <= a.stroke_max_m;
        if design_inside && !(h0 >= a.stroke_min_m && h0 <= a.stroke_max_m) {
            bad(
                "run.initial_sprung_displacement_m",
                r.initial_sprung_displacement_m,
                &format!(
                    "puts the spring at height {h0:.4} m at the start, outside its stroke [{}, {}] m (with run.initial_tire_displacement_m = {} m)",
                    a.stroke_min_m, a.stroke_max_m, r.initial_tire_displacement_m
                ),
            );
        }
        let rate = if self.solver.integrator == IntegratorKind::Adaptive {
            fastest_rate(self)
        } else {
            fastest_state_rate(self)
        };
        let value_of = |key: &str| match self.get_key(key) {
            Ok(KeyValue::Number(v)) => v,
            _ => f64::NAN,
        };
        let stiff = rate.per_s > STIFF_RATE_PER_S;
        let about = format!(
            "the fastest motion of the model, {} (set by {}), has the rate λ = {:.3e}/s",
            rate.what, rate.key, rate.per_s
        );
        if self.solver.integrator == IntegratorKind::Adaptive {
            let by_rate = r.duration_s * rate.per_s / ADAPTIVE_STABILITY;
            let by_drive =
                r.duration_s * self.terrain.omega_rad_s / TAU * ADAPTIVE_STEPS_PER_PERIOD;
            let limit = MAX_ADAPTIVE_STEPS as f64;
            if by_rate > limit {
                let (key, value) = if stiff {
                    (rate.key, value_of(rate.key))
                } else {
                    ("run.duration_s", r.duration_s)
                };
                bad(
                    key,
                    value,
                    &format!(
                        "{about}: the adaptive integrator would need some {by_rate:.1e} steps over run.duration_s = {} s, at most {limit:e} (the equations are stiff)",
                        r.duration_s
                    ),
                );
            } else if by_drive > limit {
                bad(
                    "terrain.omega_rad_s",
                    self.terrain.omega_rad_s,
                    &format!(
                        "would need some {by_drive:.1e} adaptive steps over run.duration_s = {} s ({ADAPTIVE_STEPS_PER_PERIOD} a driving period), at most {limit:e}",
                        r.duration_s
                    ),
                );
            }
        } else {
            let h_max = FIXED_STEP_STABILITY / rate.per_s;
            if r.step_s > h_max {
                let (key, value) = if stiff {
                    (rate.key, value_of(rate.key))
                } else {
                    ("run.step_s", r.step_s)
                };
                bad(
                    key,
                    value,
                    &format!(
                        "{about}: the fixed-step {} integrator needs run.step_s ≤ {FIXED_STEP_STABILITY}/λ = {h_max:.3e} s to stay stable and accurate (it is {} s)",
                        self.solver.integrator.name(),
                        r.step_s
                    ),
                );
            }
            let steps = r.duration_s / r.step_s;
            if steps > MAX_FIXED_STEPS {
                bad(
                    "run.step_s",
                    r.step_s,
                    &format!(
                        "makes {steps:.1e} steps over run.duration_s = {} s; at most {MAX_FIXED_STEPS:e}",
                        r.duration_s
                    ),
                );
            }
        }
    }
}
