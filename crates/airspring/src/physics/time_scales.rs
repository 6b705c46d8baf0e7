//! The model's fastest rates, from its linearisation at static equilibrium, with
//! the parameter behind each: what makes a parameter set stiff for an explicit
//! integrator, said in the user's own keys.
//!
//! For the quarter car with the closed spring's linear stiffness `k`
//! (MODEL.md "Air spring"), the tire's `k_t = m_t ω_t²`, `c_t = 2 ζ_t ω_t m_t` and
//! the spring loss `c_s`, the eigenvalues are bounded in size by these rates
//! (each the exact eigenvalue scale of one sub-motion):
//!
//! ```text
//! tire on its spring        ω_t                        (vehicle.tire_frequency_rad_s)
//! tire on its damper        2 ζ_t ω_t                  (vehicle.tire_damping_ratio)
//! spring loss, relative     c_s (1/m_s + 1/m_t)        (vehicle.spring_damping_n_s_m)
//! air spring, relative      sqrt(k (1/m_s + 1/m_t))    (the lighter mass's key)
//! ```
//!
//! and the air path's and the controller's own states, where the parameter set has
//! them (each at the static state: pressure p, density ρ, c² = γ p/ρ, air masses m):
//!
//! ```text
//! heat, time constant       1/τ                        (gas.heat_time_constant_s)
//! heat, film                h A / (m c_v)              (gas.film_coefficient_w_m2_k)
//! pipe column (Helmholtz)   sqrt((A/L) c² (1/V_s + 1/V_a))  (pipe.length_m)
//! pipe column, laminar loss 32 μ / (ρ d²)              (pipe.inner_diameter_m)
//! accelerometer filter      ω_f                        (control.accel_filter_rad_s)
//! valve area lags           1/τ_open, 1/τ_close        (valve.*_time_constant_s)
//! levelling height filter   1/τ_f                      (levelling.height_filter_s)
//! levelling valve fill      γ C_d A_v G*(p) / m_spring (levelling.*_diameter_m)
//! ```
//!
//! with `G*` the choked mass flux of the valve's upstream pressure.

use std::f64::consts::PI;

use super::air_spring::{AirSpring, LinearSpring};
use crate::params::{FlowModelKind, HeatTransferKind, LawKind, Parameters};

/// One rate and the parameter that sets it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rate {
    /// The rate (1/s).
    pub per_s: f64,
    /// The config key of the parameter behind it.
    pub key: &'static str,
    /// What moves that fast.
    pub what: &'static str,
}

/// The largest of the model's rates (see the module documentation): what the
/// adaptive step must resolve.
pub fn fastest_rate(p: &Parameters) -> Rate {
    fastest(p, true)
}

/// The largest rate of the integrated states: [`fastest_rate`] without the valve's
/// area lags, which the valve solves exactly (MODEL.md "The valve") and a fixed
/// step samples once per step, so they set no stability limit of the step.
pub fn fastest_state_rate(p: &Parameters) -> Rate {
    fastest(p, false)
}

fn fastest(p: &Parameters, with_valve_lags: bool) -> Rate {
    let v = &p.vehicle;
    let k = LinearSpring::of(p).closed_stiffness_n_m;
    let inv_mass = 1.0 / v.sprung_mass_kg + 1.0 / v.tire_mass_kg;
    let lighter = if v.tire_mass_kg < v.sprung_mass_kg {
        "vehicle.tire_mass_kg"
    } else {
        "vehicle.sprung_mass_kg"
    };
    [
        Rate {
            per_s: v.tire_frequency_rad_s,
            key: "vehicle.tire_frequency_rad_s",
            what: "the tire mass on the tire spring",
        },
        Rate {
            per_s: 2.0 * v.tire_damping_ratio * v.tire_frequency_rad_s,
            key: "vehicle.tire_damping_ratio",
            what: "the tire mass on the tire damper",
        },
        Rate {
            per_s: v.spring_damping_n_s_m * inv_mass,
            key: "vehicle.spring_damping_n_s_m",
            what: "the masses against each other on the spring's viscous loss",
        },
        Rate {
            per_s: (k * inv_mass).sqrt(),
            key: lighter,
            what: "the masses against each other on the air spring",
        },
    ]
    .into_iter()
    .chain(air_path_and_controller_rates(p, with_valve_lags))
    .filter(|r| r.per_s.is_finite())
    .fold(
        Rate {
            per_s: 0.0,
            key: "vehicle.tire_frequency_rad_s",
            what: "nothing",
        },
        |a, b| if b.per_s > a.per_s { b } else { a },
    )
}

/// The rates of the states beyond the two masses that this parameter set has.
fn air_path_and_controller_rates(p: &Parameters, with_valve_lags: bool) -> Vec<Rate> {
    let mut out = Vec::new();
    let mut rate =
        |per_s: f64, key: &'static str, what: &'static str| out.push(Rate { per_s, key, what });
    let spring = AirSpring::new(p);
    let st = spring.static_state(p.vehicle.sprung_mass_kg * p.vehicle.gravity_m_s2);
    let (pressure, density) = (st.pressure_pa, spring.density_kg_m3(st.pressure_pa));
    let v_spring = spring.volume_m3(spring.design_height_m);
    let v_acc = p.air_spring.accumulator_volume_m3;
    let gamma = p.air_spring.heat_capacity_ratio;
    let g = &p.gas;
    match g.heat_transfer {
        HeatTransferKind::None => {}
        HeatTransferKind::TimeConstant => rate(
            1.0 / g.heat_time_constant_s,
            "gas.heat_time_constant_s",
            "the gas temperatures relaxing to the wall",
        ),
        HeatTransferKind::Film => {
            let cv = g.gas_constant_j_kg_k / (gamma - 1.0);
            for (area, volume) in [
                (g.spring_wall_area_m2, v_spring),
                (g.accumulator_wall_area_m2, v_acc),
            ] {
                rate(
                    g.film_coefficient_w_m2_k * area / (density * volume * cv),
                    "gas.film_coefficient_w_m2_k",
                    "the gas temperatures relaxing to the wall through the film",
                );
            }
        }
    }
    if matches!(
        p.solver.flow_model,
        FlowModelKind::Pipe | FlowModelKind::OrificePipe
    ) {
        let d = p.pipe.inner_diameter_m;
        let area = PI * d * d / 4.0;
        let c2 = gamma * pressure / density;
        rate(
            (area / p.pipe.length_m * c2 * (1.0 / v_spring + 1.0 / v_acc)).sqrt(),
            "pipe.length_m",
            "the pipe's air column between the spring and the accumulator",
        );
        rate(
            32.0 * g.air_viscosity_pa_s / (density * d * d),
            "pipe.inner_diameter_m",
            "the pipe's air column on its laminar friction",
        );
    }
    if p.control.law == LawKind::ApproachAccel {
        rate(
            p.control.accel_filter_rad_s,
            "control.accel_filter_rad_s",
            "the accelerometer's band-pass filter",
        );
    }
    let va = &p.valve;
    for (tau, key) in [
        (va.opening_time_constant_s, "valve.opening_time_constant_s"),
        (va.closing_time_constant_s, "valve.closing_time_constant_s"),
    ] {
        if with_valve_lags && tau > 0.0 {
            rate(1.0 / tau, key, "the orifice area following its command");
        }
    }
    let l = &p.levelling;
    if l.enabled {
        if l.height_filter_s > 0.0 {
            rate(
                1.0 / l.height_filter_s,
                "levelling.height_filter_s",
                "the levelling valve's height filter",
            );
        }
        // Choked mass flux G* = p sqrt(γ/(R T)) (2/(γ+1))^((γ+1)/(2(γ−1))).
        let choked = |upstream_pa: f64| {
            upstream_pa
                * (gamma / (g.gas_constant_j_kg_k * g.wall_temperature_k)).sqrt()
                * (2.0 / (gamma + 1.0)).powf((gamma + 1.0) / (2.0 * (gamma - 1.0)))
        };
        let spring_air_kg = density * v_spring;
        for (d, upstream, key) in [
            (
                l.supply_diameter_m,
                l.supply_pressure_pa,
                "levelling.supply_diameter_m",
            ),
            (
                l.exhaust_diameter_m,
                pressure,
                "levelling.exhaust_diameter_m",
            ),
        ] {
            let flow = p.orifice.discharge_coefficient * PI * d * d / 4.0 * choked(upstream);
            rate(
                gamma * flow / spring_air_kg,
                key,
                "the spring's pressure under the levelling valve's flow",
            );
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_thesis_vehicle_is_fastest_on_its_tire() {
        // ω_t = 70 rad/s against 2 ζ_t ω_t = 21/s, c_s(1/m_s + 1/m_t) ≈ 13/s and the
        // relative air-spring mode sqrt(k (1/m_s + 1/m_t)) ≈ 24 rad/s.
        let r = fastest_rate(&Parameters::thesis());
        assert_eq!((r.per_s, r.key), (70.0, "vehicle.tire_frequency_rad_s"));
    }

    #[test]
    fn every_fast_state_of_the_air_path_and_controller_is_named() {
        use crate::params::{FlowModelKind, HeatTransferKind, LawKind};
        let base = Parameters::thesis();
        type Case = (fn(&mut Parameters), &'static str);
        let cases: [Case; 9] = [
            (
                |p| {
                    p.gas.heat_transfer = HeatTransferKind::TimeConstant;
                    p.gas.heat_time_constant_s = 1e-6;
                },
                "gas.heat_time_constant_s",
            ),
            (
                |p| {
                    p.gas.heat_transfer = HeatTransferKind::Film;
                    p.gas.film_coefficient_w_m2_k = 1e9;
                },
                "gas.film_coefficient_w_m2_k",
            ),
            (
                |p| {
                    p.solver.flow_model = FlowModelKind::Pipe;
                    p.pipe.length_m = 1e-9;
                },
                "pipe.length_m",
            ),
            (
                |p| {
                    p.solver.flow_model = FlowModelKind::OrificePipe;
                    p.pipe.length_m = 1e3;
                    p.pipe.inner_diameter_m = 1e-5;
                },
                "pipe.inner_diameter_m",
            ),
            (
                |p| {
                    p.control.law = LawKind::ApproachAccel;
                    p.control.accel_filter_rad_s = 1e9;
                },
                "control.accel_filter_rad_s",
            ),
            (
                |p| p.valve.opening_time_constant_s = 1e-7,
                "valve.opening_time_constant_s",
            ),
            (
                |p| p.valve.closing_time_constant_s = 1e-7,
                "valve.closing_time_constant_s",
            ),
            (
                |p| {
                    p.levelling.enabled = true;
                    p.levelling.supply_diameter_m = 0.5;
                },
                "levelling.supply_diameter_m",
            ),
            (
                |p| {
                    p.levelling.enabled = true;
                    p.levelling.height_filter_s = 1e-6;
                },
                "levelling.height_filter_s",
            ),
        ];
        for (set, key) in cases {
            let mut p = base;
            set(&mut p);
            let r = fastest_rate(&p);
            assert_eq!(r.key, key, "{r:?}");
            assert!(r.per_s > 1e4, "{r:?}");
            // The valve's lags are solved exactly: no limit of a fixed step.
            let states = fastest_state_rate(&p);
            assert_eq!(states.key == key, !key.starts_with("valve."), "{states:?}");
        }
        // The default film and levelling valve are slower than the thesis's tire; the
        // default 1 m pipe's column rings at about 170 rad/s (27 Hz) between the
        // 1.06 L spring and the 2.27 L accumulator, faster than the tire's 70 rad/s.
        let mut p = base;
        p.gas.heat_transfer = HeatTransferKind::Film;
        p.levelling.enabled = true;
        assert_eq!(fastest_rate(&p).key, "vehicle.tire_frequency_rad_s");
        p.solver.flow_model = FlowModelKind::Pipe;
        let r = fastest_rate(&p);
        assert_eq!(r.key, "pipe.length_m");
        assert!(r.per_s > 150.0 && r.per_s < 190.0, "{r:?}");
    }

    #[test]
    fn a_huge_damper_is_named() {
        let mut p = Parameters::thesis();
        p.vehicle.tire_damping_ratio = 1e6;
        let r = fastest_rate(&p);
        assert_eq!(r.key, "vehicle.tire_damping_ratio");
        assert!((r.per_s - 1.4e8).abs() < 1.0);
        p.vehicle.spring_damping_n_s_m = 1e12;
        assert_eq!(fastest_rate(&p).key, "vehicle.spring_damping_n_s_m");
    }
}
