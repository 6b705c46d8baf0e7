//! Validation of a whole parameter set: every bad value named at once, with
//! what it must satisfy.

use std::f64::consts::TAU;

use super::names::{HeatTransferKind, IntegratorKind};
use super::ranges::RANGES;
use super::Parameters;
use crate::error::{InvalidParameters, Problem};
use crate::limits::{
    ADAPTIVE_STABILITY, ADAPTIVE_STEPS_PER_PERIOD, FIXED_STEP_STABILITY, MAX_ADAPTIVE_STEPS,
    MAX_FIXED_STEPS, MAX_OUTPUT_ROWS, MAX_TIME_S,
};
use crate::physics::time_scales::{fastest_rate, fastest_state_rate};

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
    /// Every named value, for validation and reports: `(key, value)`.
    pub fn named_values(&self) -> [(&'static str, f64); 40] {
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
            (
                "control.accel_filter_rad_s",
                self.control.accel_filter_rad_s,
            ),
            ("valve.delay_s", self.valve.delay_s),
            (
                "valve.opening_time_constant_s",
                self.valve.opening_time_constant_s,
            ),
            (
                "valve.closing_time_constant_s",
                self.valve.closing_time_constant_s,
            ),
            (
                "valve.area_rate_limit_m2_s",
                self.valve.area_rate_limit_m2_s,
            ),
        ]
    }

    /// Checks the whole set and names every bad value (not just the first).
    pub fn validate(&self) -> Result<(), InvalidParameters> {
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
            (
                "control.accel_filter_rad_s",
                self.control.accel_filter_rad_s,
            ),
            ("terrain.omega_rad_s", self.terrain.omega_rad_s),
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
        self.check_valve(&mut bad);
        self.check_levelling(&mut bad);
        self.check_air_path(&mut bad);
        self.terrain.check(&mut bad);
        // The physical range of each road kind lives beside the roads.
        crate::excitation::bounds::check(&self.terrain, &mut bad);
        self.check_limits(&mut bad);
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
        // The physical ranges, for the keys no check above has named.
        for r in RANGES {
            let value = r.value(self);
            if value.is_finite() && !r.admits(value) && !problems.iter().any(|q| q.key == r.key) {
                problems.push(Problem::number(r.key, value, r.requirement()));
            }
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
    fn check_limits(&self, bad: &mut impl FnMut(&'static str, f64, &str)) {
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
            Ok(super::KeyValue::Number(v)) => v,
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

    /// The valve (MODEL.md "The valve").
    fn check_valve(&self, bad: &mut impl FnMut(&'static str, f64, &str)) {
        let va = &self.valve;
        for (key, value, what) in [
            ("valve.delay_s", va.delay_s, "a delay"),
            (
                "valve.opening_time_constant_s",
                va.opening_time_constant_s,
                "a time constant",
            ),
            (
                "valve.closing_time_constant_s",
                va.closing_time_constant_s,
                "a time constant",
            ),
            (
                "valve.area_rate_limit_m2_s",
                va.area_rate_limit_m2_s,
                "a rate (0: no limit)",
            ),
        ] {
            if value.is_finite() && value < 0.0 {
                bad(key, value, &format!("must be ≥ 0 ({what})"));
            }
        }
        if va.area_rate_limit_m2_s > 0.0
            && (va.opening_time_constant_s > 0.0 || va.closing_time_constant_s > 0.0)
        {
            bad(
                "valve.area_rate_limit_m2_s",
                va.area_rate_limit_m2_s,
                "give the area's time constants or its rate limit, not both (set the time constants to 0)",
            );
        }
        if va.active() && self.uses_air_network() {
            // The air network (pipe, heat, spring table, stops) switches its path
            // whole; the valve sits in the two-volume orifice model only.
            bad(
                "valve.delay_s",
                va.delay_s,
                "the [valve] runs on the two-volume orifice model only, not on the air network (a pipe flow model, gas.heat_transfer, a [spring_table] or [stops]): leave the [valve] keys at 0 there",
            );
        }
    }

    /// The load step and the levelling valve (MODEL.md "Levelling").
    fn check_levelling(&self, bad: &mut impl FnMut(&'static str, f64, &str)) {
        let (v, l) = (&self.vehicle, &self.levelling);
        for (key, value) in [
            ("vehicle.load_step_kg", v.load_step_kg),
            ("vehicle.load_step_time_s", v.load_step_time_s),
            ("levelling.delay_s", l.delay_s),
            ("levelling.height_filter_s", l.height_filter_s),
            ("levelling.dead_band_m", l.dead_band_m),
            ("levelling.supply_pressure_pa", l.supply_pressure_pa),
            ("levelling.supply_diameter_m", l.supply_diameter_m),
            ("levelling.exhaust_diameter_m", l.exhaust_diameter_m),
        ] {
            if !value.is_finite() {
                bad(key, value, "must be a finite number");
            }
        }
        for (key, value, what) in [
            ("vehicle.load_step_time_s", v.load_step_time_s, "a time"),
            ("levelling.delay_s", l.delay_s, "a delay"),
            (
                "levelling.height_filter_s",
                l.height_filter_s,
                "a time constant; 0: none",
            ),
            ("levelling.dead_band_m", l.dead_band_m, "a half-width"),
            (
                "levelling.supply_diameter_m",
                l.supply_diameter_m,
                "a diameter; 0: no supply",
            ),
            (
                "levelling.exhaust_diameter_m",
                l.exhaust_diameter_m,
                "a diameter; 0: no exhaust",
            ),
        ] {
            if value < 0.0 {
                bad(key, value, &format!("must be ≥ 0 ({what})"));
            }
        }
        let loaded = v.loaded_mass_kg();
        if v.load_step_kg.is_finite() && v.sprung_mass_kg > 0.0 && loaded <= 0.0 {
            bad(
                "vehicle.load_step_kg",
                v.load_step_kg,
                &format!(
                    "leaves a sprung mass vehicle.sprung_mass_kg + load_step_kg = {loaded} kg; it must stay > 0"
                ),
            );
        }
        let p_static = |m: f64| {
            m * v.gravity_m_s2 / self.piston_area_m2() + self.air_spring.ambient_pressure_pa
        };
        if l.enabled && l.dead_band_m == 0.0 {
            // With no band the supply and exhaust take turns for ever (each overshoots
            // the other's threshold): an on-off limit cycle, not levelling.
            bad(
                "levelling.dead_band_m",
                l.dead_band_m,
                "must be > 0 with levelling on: with no band the supply and the exhaust take turns for ever",
            );
        }
        // A filter faster than the run's own step is the deflection itself, and makes
        // the ODE stiff: explicit fixed steps go unstable below ~step/2.8 (RK4), the
        // adaptive one crawls and sees its noise as crossings.
        let floor_s = self.run.step_s.max(1e-3);
        if l.enabled && l.height_filter_s > 0.0 && l.height_filter_s < floor_s {
            bad(
                "levelling.height_filter_s",
                l.height_filter_s,
                &format!(
                    "must be 0 (no filter) or ≥ {floor_s} s (1 ms, and at least run.step_s): a faster filter is the deflection itself and makes the run stiff"
                ),
            );
        }
        let heaviest = v.sprung_mass_kg.max(loaded);
        let needed = p_static(heaviest);
        if l.enabled && l.supply_pressure_pa.is_finite() && l.supply_pressure_pa <= needed {
            bad(
                "levelling.supply_pressure_pa",
                l.supply_pressure_pa,
                &format!(
                    "must exceed the spring's static pressure at the largest load ({heaviest} kg): m g / A_p + p0 = {needed:.6e} Pa absolute, or the supply cannot lift it"
                ),
            );
        }
        if self.uses_air_network() {
            let why = "the levelling valve and the load step run on the two-volume orifice model only, not on the air network (a pipe flow model, gas.heat_transfer, a [spring_table] or [stops])";
            if l.enabled {
                bad(
                    "levelling.enabled",
                    1.0,
                    &format!("{why}: set it false there"),
                );
            }
            if v.has_load_step() {
                bad(
                    "vehicle.load_step_kg",
                    v.load_step_kg,
                    &format!("{why}: leave it 0 there"),
                );
            }
        }
    }

    /// The gas, the pipe and the ISO 6358 characteristics (MODEL.md "Gas and heat",
    /// "Pipe", "ISO 6358"), and what the air network needs of the solver.
    fn check_air_path(&self, bad: &mut impl FnMut(&'static str, f64, &str)) {
        let (g, pipe, iso) = (&self.gas, &self.pipe, &self.iso6358);
        let gamma = self.air_spring.heat_capacity_ratio;
        for (key, value) in [
            ("gas.air_viscosity_pa_s", g.air_viscosity_pa_s),
            ("gas.gas_constant_j_kg_k", g.gas_constant_j_kg_k),
            ("gas.heat_time_constant_s", g.heat_time_constant_s),
            ("gas.wall_temperature_k", g.wall_temperature_k),
            ("gas.spring_wall_area_m2", g.spring_wall_area_m2),
            ("gas.accumulator_wall_area_m2", g.accumulator_wall_area_m2),
            ("pipe.length_m", pipe.length_m),
            ("pipe.inner_diameter_m", pipe.inner_diameter_m),
            (
                "iso6358.sonic_conductance_m3_s_pa",
                iso.sonic_conductance_m3_s_pa,
            ),
            ("iso6358.subsonic_index", iso.subsonic_index),
        ] {
            if !(value.is_finite() && value > 0.0) {
                bad(key, value, "must be a finite number > 0");
            }
        }
        for (key, value) in [
            ("gas.film_coefficient_w_m2_k", g.film_coefficient_w_m2_k),
            ("pipe.roughness_m", pipe.roughness_m),
            ("pipe.minor_loss_coefficient", pipe.minor_loss_coefficient),
        ] {
            if !(value.is_finite() && value >= 0.0) {
                bad(key, value, "must be a finite number ≥ 0");
            }
        }
        // Roughness is the height of the wall's bumps: at half the bore they meet in
        // the middle and there is no pipe left (the friction law's ε/d means nothing).
        if pipe.roughness_m.is_finite()
            && pipe.inner_diameter_m.is_finite()
            && pipe.inner_diameter_m > 0.0
            && pipe.roughness_m >= 0.5 * pipe.inner_diameter_m
        {
            bad(
                "pipe.roughness_m",
                pipe.roughness_m,
                &format!(
                    "must be below half the bore, pipe.inner_diameter_m / 2 = {} m (relative roughness ε/d = {:.3}; drawn tubing is 1.5e-6 m)",
                    0.5 * pipe.inner_diameter_m,
                    pipe.roughness_m / pipe.inner_diameter_m
                ),
            );
        }
        let b = iso.critical_pressure_ratio;
        if !(b > 0.0 && b < 1.0) {
            bad(
                "iso6358.critical_pressure_ratio",
                b,
                "must lie in (0, 1) (ISO 6358-3: the ratio p2/p1 at which the flow chokes)",
            );
        }
        if let Some(n) = g.polytropic_exponent {
            if !(n >= 1.0 && n <= gamma) {
                bad(
                    "gas.polytropic_exponent",
                    n,
                    &format!("must lie in [1, γ] = [1, {gamma}] (isothermal … isentropic)"),
                );
            }
            if g.heat_transfer != HeatTransferKind::None {
                bad(
                    "gas.polytropic_exponent",
                    n,
                    &format!(
                        "is the gas law without heat states; with gas.heat_transfer = \"{}\" the temperatures are states (leave it unset)",
                        g.heat_transfer.name()
                    ),
                );
            }
        }
        if self.solver.flow_model == super::FlowModelKind::OrificePipe
            && self.orifice.open_diameter_m >= pipe.inner_diameter_m
        {
            bad(
                "orifice.open_diameter_m",
                self.orifice.open_diameter_m,
                &format!(
                    "must be smaller than pipe.inner_diameter_m = {} m with flow_model = \"orifice+pipe\" (β = d/d_pipe < 1)",
                    pipe.inner_diameter_m
                ),
            );
        }
        let t = &self.spring_table;
        if !t.is_empty() {
            if let Some((column, row, value, requirement)) = t.problem() {
                let key = match column {
                    "height_m" => "spring_table.height_m",
                    "volume_m3" => "spring_table.volume_m3",
                    _ => "spring_table.effective_area_m2",
                };
                bad(key, value, &format!("row {}: {requirement}", row + 1));
            } else {
                let (lo, hi) = (t.heights()[0], t.heights()[t.len() - 1]);
                let h = self.air_spring.design_height_m;
                if !(h >= lo && h <= hi) {
                    bad(
                        "air_spring.design_height_m",
                        h,
                        &format!("must lie within the spring table's heights [{lo}, {hi}] m"),
                    );
                }
            }
        }
        let st = &self.stops;
        for (key, value) in [
            ("stops.bump_height_m", st.bump_height_m),
            ("stops.rebound_height_m", st.rebound_height_m),
        ] {
            if !value.is_finite() {
                bad(key, value, "must be a finite number");
            }
        }
        for (key, value) in [
            ("stops.bump_linear_n_m", st.bump_linear_n_m),
            ("stops.bump_cubic_n_m3", st.bump_cubic_n_m3),
            ("stops.rebound_linear_n_m", st.rebound_linear_n_m),
            ("stops.rebound_cubic_n_m3", st.rebound_cubic_n_m3),
        ] {
            if !(value.is_finite() && value >= 0.0) {
                bad(
                    key,
                    value,
                    "must be a finite number ≥ 0 (a stop pushes back)",
                );
            }
        }
        if st.active() && st.bump_height_m >= st.rebound_height_m {
            bad(
                "stops.rebound_height_m",
                st.rebound_height_m,
                &format!(
                    "must lie above stops.bump_height_m = {} m",
                    st.bump_height_m
                ),
            );
        }
        if self.uses_air_network() {
            let why = if g.heat_transfer != HeatTransferKind::None {
                format!("gas.heat_transfer = \"{}\"", g.heat_transfer.name())
            } else if !t.is_empty() {
                "a spring_table".to_string()
            } else if st.active() {
                "stops".to_string()
            } else {
                format!("solver.flow_model = \"{}\"", self.solver.flow_model.name())
            };
            if self.solver.integrator != IntegratorKind::Adaptive {
                bad(
                    "solver.integrator",
                    f64::NAN,
                    &format!(
                        "cannot run {why}: its element states need the adaptive integrator (solver.integrator = \"adaptive\")"
                    ),
                );
            }
            if self.vehicle.tire_contact != super::TireContact::Bilateral {
                bad(
                    "vehicle.tire_contact",
                    f64::NAN,
                    &format!("must be \"bilateral\" with {why}: the air network's car keeps the tire on the road"),
                );
            }
            if self.orifice.dead_band != 0.0 {
                bad(
                    "orifice.dead_band",
                    self.orifice.dead_band,
                    &format!("must be 0 with {why}: the thesis's dead band belongs to its two-volume orifice model (MODEL.md \"The air network\")"),
                );
            }
            if self.control.law == super::LawKind::ApproachAccel {
                // The network's layout has no slots for the accelerometer's filter: its
                // estimates would read 0 and the law would never close the orifice.
                bad(
                    "control.law",
                    f64::NAN,
                    &format!("cannot run {why}: its accelerometer filter runs on the two-volume orifice model only (choose another law, or leave the air network)"),
                );
            }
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
