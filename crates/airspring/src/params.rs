//! The parameter set: plain SI structs with units in the field names.
//!
//! Every default is the thesis input (`input.dat`, MODEL.md "The thesis
//! input") converted exactly with [`crate::units`]; the doc comment of each
//! field names the input line or listing constant it comes from.
//! [`Parameters::validate`] checks a whole set at once and names every bad
//! value.

use serde::{Deserialize, Serialize};

use crate::control::{LawKind, THESIS_CUTOFF_RAD_S};
use crate::error::{InvalidParameters, Problem};
use crate::integrators::IntegratorKind;
use crate::units::{
    ft_to_m, in_to_m, KG_M3_PER_SLUG_FT3, KG_PER_SLUG, M2_PER_FT2, M3_PER_FT3, M_PER_FT,
    NS_M_PER_LBFS_FT, PA_PER_PSF,
};

/// The quarter vehicle: masses, tire, the spring's viscous loss, gravity.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct VehicleParams {
    /// Sprung (body) mass. Thesis `ms` = 4.6 slug.
    pub sprung_mass_kg: f64,
    /// Tire/axle (unsprung) mass. Thesis `mt` = 1.0 slug.
    pub tire_mass_kg: f64,
    /// Natural frequency of the tire mass on the tire spring, `k_t = m_t ω_t²`. Thesis `wt` = 70 rad/s.
    pub tire_frequency_rad_s: f64,
    /// Damping ratio of the tire, `c_t = 2 ζ_t ω_t m_t`. Thesis `zt` = 0.15.
    pub tire_damping_ratio: f64,
    /// Viscous loss of the air spring (friction, bag wall), `c_s` of Eqs. 18–19.
    /// Thesis `cs` = 11 lbf·s/ft (tuned, 9–16).
    pub spring_damping_n_s_m: f64,
    /// Acceleration of gravity. Thesis `g` = 32.17 ft/s².
    pub gravity_m_s2: f64,
}

impl Default for VehicleParams {
    fn default() -> Self {
        Self {
            sprung_mass_kg: 4.6 * KG_PER_SLUG,
            tire_mass_kg: 1.0 * KG_PER_SLUG,
            tire_frequency_rad_s: 70.0,
            tire_damping_ratio: 0.15,
            spring_damping_n_s_m: 11.0 * NS_M_PER_LBFS_FT,
            gravity_m_s2: ft_to_m(32.17),
        }
    }
}

/// The air spring and its accumulator (MODEL.md "Air spring").
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct AirSpringParams {
    /// Effective piston diameter; the force is gauge pressure × `π d²/4`. Thesis `pd` = 2.35 in.
    pub piston_diameter_m: f64,
    /// Slope of the volume law `V(h) = slope·h + intercept`. Thesis `slope` = 0.06 ft³/ft.
    pub volume_slope_m2: f64,
    /// Intercept of the volume law. Thesis `yint` = −0.015 ft³.
    pub volume_intercept_m3: f64,
    /// Lower end of the stroke; the volume is clamped below it. Listing `bagvol`: 0.625 ft.
    pub stroke_min_m: f64,
    /// Upper end of the stroke; the volume is clamped above it. Listing `bagvol`: 1.08333 ft.
    pub stroke_max_m: f64,
    /// Design (static) height of the spring. Thesis `dh` = 10.5 in.
    pub design_height_m: f64,
    /// Accumulator volume. Thesis `av` = 0.08 ft³.
    pub accumulator_volume_m3: f64,
    /// Isentropic exponent γ. Thesis `gamma` = 1.4.
    pub heat_capacity_ratio: f64,
    /// Atmospheric reference pressure of the gas law. Listing `po` = 2116.2 psf.
    pub ambient_pressure_pa: f64,
    /// Atmospheric reference density of the gas law. Listing `deno` = 0.0023769 slug/ft³.
    pub ambient_density_kg_m3: f64,
}

impl Default for AirSpringParams {
    fn default() -> Self {
        Self {
            piston_diameter_m: in_to_m(2.35),
            volume_slope_m2: 0.06 * M2_PER_FT2,
            volume_intercept_m3: -0.015 * M3_PER_FT3,
            stroke_min_m: 0.625 * M_PER_FT,
            stroke_max_m: 1.08333 * M_PER_FT,
            design_height_m: in_to_m(10.5),
            accumulator_volume_m3: 0.08 * M3_PER_FT3,
            heat_capacity_ratio: 1.4,
            ambient_pressure_pa: 2116.2 * PA_PER_PSF,
            ambient_density_kg_m3: 0.0023769 * KG_M3_PER_SLUG_FT3,
        }
    }
}

/// The orifice between spring and accumulator (MODEL.md "Orifice flow").
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct OrificeParams {
    /// Diameter of the orifice when a control law opens it (the passive law keeps it there;
    /// 0 = the non-accumulated spring). Thesis `bo` = 0 in.
    pub open_diameter_m: f64,
    /// Diameter of the duct upstream of the orifice, `D` in `β = d/D`. Thesis `ud` = 1.0 in.
    pub upstream_diameter_m: f64,
    /// Discharge coefficient `C`. Thesis `dc` = 0.6.
    pub discharge_coefficient: f64,
    /// No flow while `|1 − p_s/p_a|` is below this (the thesis's "modified simulation";
    /// a tuning parameter). Listing: 0.015.
    pub dead_band: f64,
}

impl Default for OrificeParams {
    fn default() -> Self {
        Self {
            open_diameter_m: 0.0,
            upstream_diameter_m: in_to_m(1.0),
            discharge_coefficient: 0.6,
            dead_band: 0.015,
        }
    }
}

/// The sine terrain of the bench's offset cam, `z = a sin(ωt)`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TerrainParams {
    /// Driving frequency ω. Thesis `tw` = 4 rad/s.
    pub omega_rad_s: f64,
    /// Terrain amplitude a. Thesis `ta` = 0.0416667 ft (0.5 in).
    pub amplitude_m: f64,
}

impl Default for TerrainParams {
    fn default() -> Self {
        Self {
            omega_rad_s: 4.0,
            amplitude_m: ft_to_m(0.0416667),
        }
    }
}

/// The run: time span, step, output, measurement and initial state.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RunParams {
    /// Fixed step of the fixed-step integrators. Thesis `h` = 0.0002 s.
    pub step_s: f64,
    /// Start time. Thesis `x` = 0 s.
    pub start_time_s: f64,
    /// Length of the run; it ends at the first step with `t ≥ start + duration`. Thesis `endva` = 12 s.
    pub duration_s: f64,
    /// Interval of the output rows (thesis rule: a row when `t ≥ t_next`, then `t_next = t + interval`).
    /// Thesis `xout` = 0.01 s.
    pub output_interval_s: f64,
    /// Amplitudes are measured after this time (listing `compt`: 7 s).
    pub settle_time_s: f64,
    /// A zero crossing counts for the response frequency only this long after the previous one
    /// (listing `compt`: 0.05 s).
    pub min_crossing_interval_s: f64,
    /// Initial sprung-mass displacement from equilibrium (up +). Thesis `var(1,1)` = 0.
    pub initial_sprung_displacement_m: f64,
    /// Initial sprung-mass velocity. Thesis `var(1,2)` = 0.
    pub initial_sprung_velocity_m_s: f64,
    /// Initial tire-mass displacement. Thesis `var(1,3)` = 0.
    pub initial_tire_displacement_m: f64,
    /// Initial tire-mass velocity. Thesis `var(1,4)` = 0.
    pub initial_tire_velocity_m_s: f64,
}

impl Default for RunParams {
    fn default() -> Self {
        Self {
            step_s: 0.0002,
            start_time_s: 0.0,
            duration_s: 12.0,
            output_interval_s: 0.01,
            settle_time_s: 7.0,
            min_crossing_interval_s: 0.05,
            initial_sprung_displacement_m: 0.0,
            initial_sprung_velocity_m_s: 0.0,
            initial_tire_displacement_m: 0.0,
            initial_tire_velocity_m_s: 0.0,
        }
    }
}

/// Which control law runs the orifice.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ControlParams {
    /// `passive`, `position` (law 1), `approach` (law 2) or `approach-cutoff`.
    pub law: LawKind,
    /// Above this driving frequency `approach-cutoff` stops controlling and stays open.
    /// Thesis conclusions: 1.5 Hz, "about 9.5 rad/s".
    pub cutoff_rad_s: f64,
}

impl Default for ControlParams {
    fn default() -> Self {
        Self {
            law: LawKind::Passive,
            cutoff_rad_s: THESIS_CUTOFF_RAD_S,
        }
    }
}

/// Which orifice flow law.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum FlowModelKind {
    /// The thesis formula with its dead band (MODEL.md Eqs. 20–25).
    #[default]
    Thesis,
    /// Compressible isentropic nozzle flow on absolute pressures, `sqrt(2ρΔp)` form,
    /// choked below the critical pressure ratio; keeps the dead band.
    Compressible,
}

/// How the equations are integrated.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SolverParams {
    /// `thesis` (the listing's Runge–Kutta–Gill start and predictor–corrector) or `rk4`.
    pub integrator: IntegratorKind,
    /// Whether the force uses the pressure of the previous evaluation, as the thesis
    /// program does. Unset: on with the thesis integrator, off with the others.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pressure_lag: Option<bool>,
    /// `thesis` or `compressible`.
    pub flow_model: FlowModelKind,
    /// Relative tolerance of the adaptive integrator.
    pub rtol: f64,
    /// Absolute tolerance of the adaptive integrator (m, m/s, kg alike).
    pub atol: f64,
    /// The adaptive run stops once the max and min of both masses in each of the last
    /// driving periods repeat those 1 (or 2, or 3: subharmonic responses) periods
    /// before to this fraction of their range (`analysis::steady_state`);
    /// `run.duration_s` is then the cap. 0: run the full duration.
    pub steady_state_tolerance: f64,
}

impl Default for SolverParams {
    fn default() -> Self {
        Self {
            integrator: IntegratorKind::Thesis,
            pressure_lag: None,
            flow_model: FlowModelKind::Thesis,
            rtol: 1e-5,
            atol: 1e-8,
            steady_state_tolerance: 1e-3,
        }
    }
}

impl SolverParams {
    /// Whether the thesis's pressure lag is on for this solver.
    pub fn uses_pressure_lag(&self) -> bool {
        self.pressure_lag
            .unwrap_or(self.integrator == IntegratorKind::Thesis)
    }
}

/// The physical and run parameters of one simulation, all SI.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Parameters {
    /// Masses, tire, spring loss, gravity.
    pub vehicle: VehicleParams,
    /// Air spring and accumulator.
    pub air_spring: AirSpringParams,
    /// Orifice and its flow model.
    pub orifice: OrificeParams,
    /// Sine terrain.
    pub terrain: TerrainParams,
    /// Time span, step, output, initial state.
    pub run: RunParams,
    /// The control law.
    pub control: ControlParams,
    /// The integrator and model options.
    pub solver: SolverParams,
}

impl Parameters {
    /// The thesis vehicle and run (the embedded default).
    pub fn thesis() -> Self {
        Self::default()
    }

    /// Every named value, for validation and reports: `(key, value)`.
    pub fn named_values(&self) -> [(&'static str, f64); 31] {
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
        ];
        for (key, value) in non_negative {
            if value.is_finite() && value < 0.0 {
                bad(key, value, "must be ≥ 0");
            }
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

    /// Piston area `A_p = π d_p²/4`.
    pub fn piston_area_m2(&self) -> f64 {
        let d = self.air_spring.piston_diameter_m;
        std::f64::consts::PI * d * d / 4.0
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
    fn zero_orifice_and_zero_terrain_are_allowed() {
        let mut p = Parameters::thesis();
        p.terrain.amplitude_m = 0.0;
        p.orifice.open_diameter_m = 0.0;
        p.validate().unwrap();
    }
}
