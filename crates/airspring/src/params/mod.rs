//! The parameter set: plain SI structs with units in the field names.
//!
//! Every default is the thesis input (`input.dat`, MODEL.md "The thesis
//! input") converted exactly with [`crate::units`]; the doc comment of each
//! field names the input line or listing constant it comes from.
//! [`Parameters::validate`] checks a whole set at once and names every bad
//! value.

use serde::{Deserialize, Serialize};

pub mod body;
pub mod corner;
pub mod dotted;
pub mod names;
#[cfg(test)]
mod probe;
pub mod registry;
pub mod spring_table;
pub mod terrain;
mod validate;

use crate::units::{
    ft_to_m, in_to_m, KG_M3_PER_SLUG_FT3, KG_PER_SLUG, M2_PER_FT2, M3_PER_FT3, M_PER_FT,
    NS_M_PER_LBFS_FT, PA_PER_PSF,
};
pub use body::{
    AntiRollBarParams, Axle, BodyParams, Coordinate, CornerPosition, Side, VehicleKind,
    VehicleLayout,
};
pub use corner::CornerOverrides;
pub use dotted::{KeyError, KeyValue};
pub use names::{
    Configuration, CutoffSource, FlowModelKind, HeatTransferKind, IntegratorKind, Interpolation,
    LawKind, Metric, Named, RoadClass, SweepKind, TerrainKind, TireContact,
};
pub use registry::{numeric_key, KeySpec, NumericKey, NUMERIC_KEYS};
pub use spring_table::SpringTable;
pub use terrain::{FilePath, TerrainParams};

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
    /// `bilateral`: the tire spring and damper pull as well as push (the thesis's
    /// Eq. 19); `unilateral`: the tire leaves the road when its contact force would
    /// turn negative (MODEL.md "Tire contact").
    pub tire_contact: TireContact,
    /// A load put on (or, negative, taken off) the sprung mass at
    /// `load_step_time_s` (MODEL.md "Levelling"): from then the body's mass is
    /// `sprung_mass_kg + load_step_kg` (> 0). 0 (the default, the thesis's): no step.
    pub load_step_kg: f64,
    /// When the load step happens (s, ≥ 0). 1 s: after the start, before the
    /// levelling valve's six-second delay would end.
    pub load_step_time_s: f64,
    /// Which vehicle the corners make (MODEL.md "Vehicle"): `quarter` (the
    /// thesis's, the default), `half-pitch`, `half-roll` or `full`.
    pub kind: VehicleKind,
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
            tire_contact: TireContact::Bilateral,
            load_step_kg: 0.0,
            load_step_time_s: DEFAULT_LOAD_STEP_TIME_S,
            kind: VehicleKind::Quarter,
        }
    }
}

/// When a load step happens unless set (s).
pub const DEFAULT_LOAD_STEP_TIME_S: f64 = 1.0;

impl VehicleParams {
    /// Whether the sprung mass changes during the run.
    pub fn has_load_step(&self) -> bool {
        self.load_step_kg != 0.0
    }

    /// The sprung mass after the load step (kg).
    pub fn loaded_mass_kg(&self) -> f64 {
        self.sprung_mass_kg + self.load_step_kg
    }

    /// The static load on the road at time `t_s` (N): `(m_s + m_t) g`, with the load
    /// step's mass from its time on.
    pub fn static_load_n(&self, t_s: f64) -> f64 {
        let body = if self.has_load_step() && t_s >= self.load_step_time_s {
            self.loaded_mass_kg()
        } else {
            self.sprung_mass_kg
        };
        (body + self.tire_mass_kg) * self.gravity_m_s2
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

/// The gas: its transport property, its gas law and its heat exchange with the
/// walls (MODEL.md "Gas and heat"). Real-gas effects (compressibility factor,
/// humidity) are out of scope: the air is an ideal gas.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GasParams {
    /// Dynamic viscosity μ of air, for the pipe's Reynolds number and friction.
    /// 1.81e-5 Pa·s: air at 15 °C (issue 10; e.g. White, *Fluid Mechanics*, Table A.2).
    pub air_viscosity_pa_s: f64,
    /// Polytropic exponent n of `p = p0 (ρ/ρ0)^n` in spring and accumulator, from
    /// isothermal (1) to isentropic (γ). Unset: γ, the thesis's isentropic gas.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub polytropic_exponent: Option<f64>,
    /// Specific gas constant R of dry air, `p = ρ R T`. 287.05 J/(kg·K).
    pub gas_constant_j_kg_k: f64,
    /// `none` (the polytropic law), `time-constant` or `film` (gas temperatures as
    /// states, Newton cooling to the wall).
    pub heat_transfer: HeatTransferKind,
    /// Thermal time constant τ of `time-constant` cooling. 3 s: about what the
    /// default film coefficient and wall areas give the thesis's volumes
    /// (m c_v / (h A) = 2.3 s spring, 3.5 s accumulator); illustrative, no thesis value.
    pub heat_time_constant_s: f64,
    /// Film coefficient h of `film` cooling, Q = h A (T_wall − T). 10 W/(m²·K):
    /// natural convection inside a closed vessel (illustrative).
    pub film_coefficient_w_m2_k: f64,
    /// Wetted wall area of the spring for `film`. 0.068 m²: a cylinder of the thesis
    /// bag's design volume and height (illustrative).
    pub spring_wall_area_m2: f64,
    /// Wetted wall area of the accumulator for `film`. 0.096 m²: a cylinder of
    /// 0.08 ft³ as tall as wide (illustrative).
    pub accumulator_wall_area_m2: f64,
    /// Wall (and static gas) temperature. 288.15 K: the gas law's reference state,
    /// p0/(ρ0 R) of the listing's `po`, `deno`.
    pub wall_temperature_k: f64,
}

impl Default for GasParams {
    fn default() -> Self {
        Self {
            air_viscosity_pa_s: 1.81e-5,
            polytropic_exponent: None,
            gas_constant_j_kg_k: 287.05,
            heat_transfer: HeatTransferKind::None,
            heat_time_constant_s: 3.0,
            film_coefficient_w_m2_k: 10.0,
            spring_wall_area_m2: 0.068,
            accumulator_wall_area_m2: 0.096,
            wall_temperature_k: 288.15,
        }
    }
}

impl GasParams {
    /// The polytropic exponent in use: the set one, else γ.
    pub fn exponent(&self, heat_capacity_ratio: f64) -> f64 {
        self.polytropic_exponent.unwrap_or(heat_capacity_ratio)
    }
}

/// The pipe between spring and accumulator (`solver.flow_model = "pipe"` or
/// `"orifice+pipe"`; MODEL.md "Pipe").
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PipeParams {
    /// Length L. 1 m (illustrative: no pipe in the thesis rig).
    pub length_m: f64,
    /// Inner diameter d. 0.5 in: the bore of the law-2 golden run's orifice (illustrative).
    pub inner_diameter_m: f64,
    /// Wall roughness ε for the turbulent friction factor. 1.5e-6 m: drawn tubing (Moody chart).
    pub roughness_m: f64,
    /// Sum of entry, exit and fitting loss coefficients K (Δp = K ρ u²/2). Default 0 (issue 10).
    pub minor_loss_coefficient: f64,
}

impl Default for PipeParams {
    fn default() -> Self {
        Self {
            length_m: 1.0,
            inner_diameter_m: in_to_m(0.5),
            roughness_m: 1.5e-6,
            minor_loss_coefficient: 0.0,
        }
    }
}

/// The ISO 6358-3:2014 flow characteristics (`solver.flow_model = "iso6358"`;
/// docs/STANDARDS.md). The control law opens the restriction to its full
/// conductance; a partly open diameter d scales C by (d/d_open)².
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Iso6358Params {
    /// Sonic conductance C. 1.5e-7 m³/(s·Pa): the ideal nozzle's choked flow through the
    /// 0.5 in orifice with C_d = 0.6, C = C_d A sqrt(γ/R) (2/(γ+1))^((γ+1)/(2(γ−1))) / (ρ0 sqrt(T0)).
    pub sonic_conductance_m3_s_pa: f64,
    /// Critical pressure ratio b, in (0, 1). 0.528: the ideal nozzle's (γ = 1.4).
    pub critical_pressure_ratio: f64,
    /// Subsonic index m. 0.5: ISO 6358-3's default.
    pub subsonic_index: f64,
}

impl Default for Iso6358Params {
    fn default() -> Self {
        Self {
            sonic_conductance_m3_s_pa: 1.5e-7,
            critical_pressure_ratio: 0.528,
            subsonic_index: 0.5,
        }
    }
}

/// Bump and rebound stops (MODEL.md "Stops"): polynomial elastic elements,
/// `F = k₁ δ + k₃ δ³` beyond the contact height. All coefficients 0 (the
/// default, the thesis's): no stops.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct StopParams {
    /// The bump stop touches below this spring height. Default: the stroke's bottom, listing `bagvol` 0.625 ft.
    pub bump_height_m: f64,
    /// Linear coefficient k₁ of the bump stop. Default 0 (none).
    pub bump_linear_n_m: f64,
    /// Cubic coefficient k₃ of the bump stop. Default 0.
    pub bump_cubic_n_m3: f64,
    /// The rebound stop touches above this height. Default: the stroke's top, 1.08333 ft.
    pub rebound_height_m: f64,
    /// Linear coefficient k₁ of the rebound stop. Default 0 (none).
    pub rebound_linear_n_m: f64,
    /// Cubic coefficient k₃ of the rebound stop. Default 0.
    pub rebound_cubic_n_m3: f64,
}

impl Default for StopParams {
    fn default() -> Self {
        Self {
            bump_height_m: 0.625 * M_PER_FT,
            bump_linear_n_m: 0.0,
            bump_cubic_n_m3: 0.0,
            rebound_height_m: 1.08333 * M_PER_FT,
            rebound_linear_n_m: 0.0,
            rebound_cubic_n_m3: 0.0,
        }
    }
}

impl StopParams {
    /// Whether any stop has a force.
    pub fn active(&self) -> bool {
        [
            self.bump_linear_n_m,
            self.bump_cubic_n_m3,
            self.rebound_linear_n_m,
            self.rebound_cubic_n_m3,
        ]
        .iter()
        .any(|k| *k != 0.0)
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

/// The cut-off of law 2 proposed in the thesis's conclusions: 1.5 Hz, "about 9.5 rad/s".
pub const THESIS_CUTOFF_RAD_S: f64 = 9.5;

/// The skyhook's default weight α in `hybrid-hook`: the middle of the skyhook side
/// ½ < α ≤ 1 (α = ½ degenerates to always closed; MODEL.md "Skyhook, groundhook and
/// their hybrid").
pub const DEFAULT_HYBRID_WEIGHT: f64 = 0.75;

/// Which control law runs the orifice, and its options.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ControlParams {
    /// `passive`, `position` (law 1), `approach` (law 2), `approach-cutoff`,
    /// `approach-relative`, `skyhook`, `groundhook` or `hybrid-hook` ([`LawKind`]).
    pub law: LawKind,
    /// Above this driving frequency `approach-cutoff` stops controlling and stays open.
    /// Thesis conclusions: 1.5 Hz, "about 9.5 rad/s".
    pub cutoff_rad_s: f64,
    /// α, the skyhook's weight in `hybrid-hook` (1 = skyhook, 0 = groundhook), in [0, 1].
    /// Default [`DEFAULT_HYBRID_WEIGHT`].
    pub hybrid_weight: f64,
    /// Hysteresis band on the laws' displacement switching functions (x_s, x_s − x_t):
    /// a side flips only past ±this (MODEL.md "Hysteresis and dwell"). 0: none (the thesis's laws).
    pub hysteresis_m: f64,
    /// Hysteresis band on the velocity switching functions (v_s, v_t, v_s − v_t). 0: none.
    pub hysteresis_m_s: f64,
    /// Least time the orifice stays in a state after a switch. 0: none.
    pub min_dwell_s: f64,
    /// What decides `approach-cutoff`: `fixed` (the driving frequency of a periodic
    /// input, once; the thesis's proposal) or `online` (the body's frequency estimated
    /// from its zero crossings, on every input).
    pub cutoff_source: CutoffSource,
    /// Corner ω_f of the band-pass integration of `approach-accel` (MODEL.md "Law 2 on
    /// the accelerometer"): estimated velocity `s/(s + ω_f)²` and displacement
    /// `s/(s + ω_f)³` of the body acceleration. 0.5 rad/s (0.08 Hz), a decade below
    /// the body's resonance (illustrative: the thesis rig's filter is not given).
    pub accel_filter_rad_s: f64,
}

impl Default for ControlParams {
    fn default() -> Self {
        Self {
            law: LawKind::Passive,
            cutoff_rad_s: THESIS_CUTOFF_RAD_S,
            hybrid_weight: DEFAULT_HYBRID_WEIGHT,
            hysteresis_m: 0.0,
            hysteresis_m_s: 0.0,
            min_dwell_s: 0.0,
            cutoff_source: CutoffSource::Fixed,
            accel_filter_rad_s: DEFAULT_ACCEL_FILTER_RAD_S,
        }
    }
}

/// The corner of `approach-accel`'s band-pass integration (rad/s): a decade below
/// the closed spring's ~10 rad/s (illustrative).
pub const DEFAULT_ACCEL_FILTER_RAD_S: f64 = 0.5;

/// The valve between the law's command and the orifice (MODEL.md "The valve"): a
/// pure delay, then first-order opening and closing of the area or a rate limit on
/// it. All 0 (the default): the orifice follows the command at once, as in the thesis.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ValveParams {
    /// Pure delay between the command and the valve's response (s). 0: none.
    pub delay_s: f64,
    /// Time constant of the area's first-order opening (s). 0: it opens at once.
    pub opening_time_constant_s: f64,
    /// Time constant of the area's first-order closing (s). 0: it closes at once.
    pub closing_time_constant_s: f64,
    /// Largest rate of change of the area (m²/s), instead of the time constants.
    /// 0: no limit.
    pub area_rate_limit_m2_s: f64,
}

impl Default for ValveParams {
    fn default() -> Self {
        Self {
            delay_s: 0.0,
            opening_time_constant_s: 0.0,
            closing_time_constant_s: 0.0,
            area_rate_limit_m2_s: 0.0,
        }
    }
}

impl ValveParams {
    /// Whether the valve does anything (else the orifice is the command, bit for bit).
    pub fn active(&self) -> bool {
        self.delay_s != 0.0
            || self.opening_time_constant_s != 0.0
            || self.closing_time_constant_s != 0.0
            || self.area_rate_limit_m2_s != 0.0
    }
}

/// The levelling valve (MODEL.md "Levelling"): a slow outer loop that adds air
/// from a supply or vents it to the atmosphere, through restrictions of its own, to
/// bring the suspension back to its design height after the load changes. Off by
/// default (the thesis's runs are at one load; its rig had such a valve).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct LevellingParams {
    /// Whether the levelling valve acts. Off: the spring's air is conserved, as in the thesis.
    pub enabled: bool,
    /// How long the height error must stay outside the dead band before the valve
    /// opens (s). 6 s: the thesis rig's height-control valve "contains a six second
    /// delay to prevent it from impacting system dynamics" (the thesis, rig
    /// description before "COMPUTER MODEL"; seed 000_161a4d960db829a1.txt line 110).
    pub delay_s: f64,
    /// Time constant of the first-order low-pass through which the valve sees the
    /// height error (s; 0: the deflection itself). 1 s: it passes the load's sag
    /// (seconds) and holds back ride motion above the body's 1.6 Hz by a factor of
    /// ten or more, so the error on a rough road is its mean, as a levelling valve's
    /// damped linkage gives it (illustrative).
    pub height_filter_s: f64,
    /// Half-width of the band around the design deflection inside which the valve
    /// rests (m). 10 mm: outside the thesis cam's ride deflection at its 4 rad/s
    /// (a few mm), inside the closed spring's sag under a 20% load (17 mm), and the
    /// order of a commercial levelling valve's dead zone (illustrative).
    pub dead_band_m: f64,
    /// Absolute pressure of the supply reservoir (Pa). 10 bar absolute: a truck's or a
    /// rig's compressed-air reservoir (illustrative); it must exceed the spring's
    /// static pressure at the largest load.
    pub supply_pressure_pa: f64,
    /// Diameter of the supply restriction (m; 0: no supply). 0.3 mm (illustrative):
    /// from the 10 bar supply it makes up a 20% load on the thesis's closed spring in
    /// about 1.2 s, slow beside the body's 0.6 s period, as a levelling valve is.
    pub supply_diameter_m: f64,
    /// Diameter of the exhaust restriction to the atmosphere (m; 0: no exhaust).
    /// 0.5 mm (illustrative): it vents a 20% unloading in about as long (1.3 s).
    pub exhaust_diameter_m: f64,
}

impl Default for LevellingParams {
    fn default() -> Self {
        Self {
            enabled: false,
            delay_s: THESIS_LEVELLING_DELAY_S,
            height_filter_s: 1.0,
            dead_band_m: 0.01,
            supply_pressure_pa: 1.0e6,
            supply_diameter_m: 0.0003,
            exhaust_diameter_m: 0.0005,
        }
    }
}

/// The thesis rig's height-control valve delay (s).
pub const THESIS_LEVELLING_DELAY_S: f64 = 6.0;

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
    /// `thesis`, `compressible`, `iso6358`, `pipe` or `orifice+pipe`.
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
    /// The longest cycle the steady-state test looks for, in driving periods (1 …
    /// [`crate::limits::MAX_STEADY_PERIOD_MULTIPLE`]). 3: the thesis vehicle's
    /// responses at the driving period, half and a third of it; `figures` looks up to
    /// 12 for law 1's cycles of 4, 5 and 7 periods (MODEL.md "Cycles of several
    /// driving periods").
    pub max_period_multiple: u8,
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
            max_period_multiple: 3,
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
    /// The road input (the thesis's sine by default).
    pub terrain: TerrainParams,
    /// Time span, step, output, initial state.
    pub run: RunParams,
    /// The control law.
    pub control: ControlParams,
    /// The integrator and model options.
    pub solver: SolverParams,
    /// The gas: viscosity, gas law, heat exchange.
    pub gas: GasParams,
    /// The pipe of the `pipe` and `orifice+pipe` flow models.
    pub pipe: PipeParams,
    /// The ISO 6358 characteristics of the `iso6358` flow model.
    pub iso6358: Iso6358Params,
    /// Bump and rebound stops.
    pub stops: StopParams,
    /// The valve between the law's command and the orifice.
    pub valve: ValveParams,
    /// The levelling valve (off by default).
    pub levelling: LevellingParams,
    /// Spring characteristics V(h), A_eff(h) from data (empty: the linear volume law
    /// and the piston area). In TOML, `[spring_table] csv = "file.csv"` (relative to
    /// the config) or the three columns inline.
    #[serde(skip_serializing_if = "SpringTable::is_empty")]
    pub spring_table: SpringTable,
    /// The rigid body of a half or full car (`vehicle.kind`; unused by the quarter car).
    pub body: BodyParams,
    /// The anti-roll bars of a half-roll or full car.
    pub anti_roll_bar: AntiRollBarParams,
    /// The corners' own tables, `[corner.<axle or corner>.<table>]`, over the
    /// top-level ones (see [`corner`]).
    #[serde(skip_serializing_if = "CornerOverrides::is_empty")]
    pub corner: CornerOverrides,
}

impl Parameters {
    /// The thesis vehicle and run (the embedded default).
    pub fn thesis() -> Self {
        Self::default()
    }

    /// Whether the air system needs the network of elements with states of their own
    /// (a pipe's flow, gas temperatures) instead of the thesis's two volumes
    /// (MODEL.md "The air network").
    pub fn uses_air_network(&self) -> bool {
        matches!(
            self.solver.flow_model,
            FlowModelKind::Pipe | FlowModelKind::OrificePipe
        ) || self.gas.heat_transfer != HeatTransferKind::None
            || !self.spring_table.is_empty()
            || self.stops.active()
    }

    /// The polytropic exponent of spring and accumulator (γ unless set).
    pub fn polytropic_exponent(&self) -> f64 {
        self.gas.exponent(self.air_spring.heat_capacity_ratio)
    }

    /// Piston area `A_p = π d_p²/4`.
    pub fn piston_area_m2(&self) -> f64 {
        let d = self.air_spring.piston_diameter_m;
        std::f64::consts::PI * d * d / 4.0
    }
}
