//! The physical range of every numeric key, as data next to the key: what
//! [`Parameters::validate`] refuses beyond the signs and relations it checks
//! itself. A value outside its range is no quarter car (a 1e300 m³ accumulator,
//! a 1e-9 m pipe) and would only fail later inside a run, naming no key.
//!
//! The road's own fields (`terrain.*`) are bounded with the road
//! (`params/terrain.rs`); the solver's settings where they are checked.

use super::Parameters;
use crate::limits::MAX_TIME_S;

/// The range of one key.
#[derive(Debug, Clone, Copy)]
pub struct Range {
    /// The dotted key.
    pub key: &'static str,
    /// Smallest value accepted (SI).
    pub lo: f64,
    /// Largest value accepted (SI).
    pub hi: f64,
    /// Whether 0 is accepted below `lo` (the key's "off").
    pub zero_is_off: bool,
    /// Its SI unit.
    pub unit: &'static str,
    /// Why the range ends where it does.
    pub why: &'static str,
    get: fn(&Parameters) -> f64,
}

impl Range {
    /// The key's value in a parameter set.
    pub fn value(&self, p: &Parameters) -> f64 {
        (self.get)(p)
    }

    /// Whether a finite value lies in the range.
    pub fn admits(&self, v: f64) -> bool {
        (v >= self.lo && v <= self.hi) || (self.zero_is_off && v == 0.0)
    }

    /// What a value outside it must satisfy.
    pub fn requirement(&self) -> String {
        let (lo, hi) = (crate::error::Shown(self.lo), crate::error::Shown(self.hi));
        let unit = if self.unit == "1" {
            String::new()
        } else {
            format!(" {}", self.unit)
        };
        if self.zero_is_off {
            format!("must be 0 (off) or lie in [{lo}, {hi}]{unit}: {}", self.why)
        } else {
            format!("must lie in [{lo}, {hi}]{unit}: {}", self.why)
        }
    }
}

macro_rules! ranges {
    ($( $sec:ident . $key:ident : $lo:expr, $hi:expr, $zero:expr, $unit:literal, $why:literal; )+) => {
        &[$(Range {
            key: concat!(stringify!($sec), ".", stringify!($key)),
            lo: $lo,
            hi: $hi,
            zero_is_off: $zero,
            unit: $unit,
            why: $why,
            get: |p| p.$sec.$key,
        },)+]
    };
}

const OFF: bool = true;
const ON: bool = false;

/// Every bounded key (config order).
pub const RANGES: &[Range] = ranges! {
    vehicle.sprung_mass_kg: 0.1, 1e5, ON, "kg", "a bench fixture to a heavy truck's corner";
    vehicle.tire_mass_kg: 0.1, 1e6, ON, "kg", "a bench fixture to a rigid base (10⁴ times a truck's axle end, the spring alone on a base that does not move)";
    vehicle.tire_frequency_rad_s: 0.1, 1e4, ON, "rad/s", "a tire's wheel-hop mode lies near 30–150 rad/s; above 1e4 rad/s it is a rigid link that only makes the run stiff";
    vehicle.tire_damping_ratio: 0.0, 10.0, ON, "1", "a tire is lightly damped (about 0.05–0.3); beyond 10 it is a dashpot";
    vehicle.spring_damping_n_s_m: 0.0, 1e6, ON, "N·s/m", "the bag's friction is some 100 N·s/m; 1e6 locks the body to the tire";
    vehicle.gravity_m_s2: 0.1, 100.0, ON, "m/s²", "the Moon's 1.6 m/s² to ten g";
    vehicle.load_step_kg: -1e5, 1e5, ON, "kg", "at most the heaviest sprung mass (the loaded car meets the static-pressure limit too)";
    vehicle.load_step_time_s: 0.0, MAX_TIME_S, ON, "s", "a time within the longest run";
    air_spring.piston_diameter_m: 1e-3, 2.0, ON, "m", "air springs have effective diameters of some 0.05–0.5 m";
    air_spring.volume_slope_m2: 1e-6, 10.0, ON, "m²", "the bag's volume per height, about its effective area (0.0056 m² for the thesis's)";
    air_spring.volume_intercept_m3: -10.0, 10.0, ON, "m³", "the volume law's offset, of the size of the bag's volume (a few litres)";
    air_spring.stroke_min_m: 1e-3, 10.0, ON, "m", "a spring height";
    air_spring.stroke_max_m: 1e-3, 10.0, ON, "m", "a spring height";
    air_spring.design_height_m: 1e-3, 10.0, ON, "m", "a spring height";
    air_spring.accumulator_volume_m3: 1e-6, 10.0, ON, "m³", "1 cm³ to 10 m³ (the thesis's is 2.3 L); beyond, the accumulator is an open line to the air, and its air mass loses the spring's to round-off";
    air_spring.heat_capacity_ratio: 1.0, 5.0 / 3.0, ON, "1", "no ideal gas has a ratio above a monatomic gas's 5/3";
    air_spring.ambient_pressure_pa: 1e3, 1e7, ON, "Pa", "from near vacuum (1 kPa) to 100 bar";
    air_spring.ambient_density_kg_m3: 1e-2, 100.0, ON, "kg/m³", "air at the reference pressure (1.225 kg/m³ at sea level)";
    orifice.open_diameter_m: 0.0, 1.0, ON, "m", "an orifice, below its duct";
    orifice.upstream_diameter_m: 1e-4, 1.0, ON, "m", "a duct of 0.1 mm to 1 m";
    run.start_time_s: -MAX_TIME_S, MAX_TIME_S, ON, "s", "the run ends by the longest run's time";
    run.settle_time_s: 0.0, MAX_TIME_S, ON, "s", "a time within the longest run";
    run.min_crossing_interval_s: 0.0, MAX_TIME_S, ON, "s", "a time within the longest run";
    run.initial_sprung_displacement_m: -10.0, 10.0, ON, "m", "a displacement within any spring's stroke";
    run.initial_sprung_velocity_m_s: -100.0, 100.0, ON, "m/s", "a body moves at some m/s; 100 m/s is an impact, not a ride";
    run.initial_tire_displacement_m: -10.0, 10.0, ON, "m", "a displacement within any tire's travel";
    run.initial_tire_velocity_m_s: -100.0, 100.0, ON, "m/s", "a wheel moves at some m/s; 100 m/s is an impact, not a ride";
    control.cutoff_rad_s: 1e-3, 1e5, ON, "rad/s", "a driving frequency the model can run";
    control.hysteresis_m: 0.0, 1.0, ON, "m", "a band within any stroke";
    control.hysteresis_m_s: 0.0, 100.0, ON, "m/s", "a band within the speeds a body reaches";
    control.min_dwell_s: 0.0, 1e4, ON, "s", "a dwell shorter than the longest ride";
    control.accel_filter_rad_s: 1e-3, 1e3, ON, "rad/s", "the corner lies below the body's mode (0.5 rad/s by default); above 1e3 rad/s the filter integrates nothing and only makes the run stiff";
    valve.delay_s: 0.0, 100.0, ON, "s", "a valve answers within ms; 100 s is no control";
    valve.opening_time_constant_s: 1e-6, 100.0, OFF, "s", "a valve opens in ms; below 1 µs the lag is a switch that only makes the run stiff (0: opens at once)";
    valve.closing_time_constant_s: 1e-6, 100.0, OFF, "s", "a valve closes in ms; below 1 µs the lag is a switch that only makes the run stiff (0: closes at once)";
    valve.area_rate_limit_m2_s: 0.0, 10.0, ON, "m²/s", "10 m²/s opens a 1 m orifice in 0.1 s";
    gas.air_viscosity_pa_s: 1e-7, 1e-3, ON, "Pa·s", "gases have 1e-5–1e-4 Pa·s";
    gas.gas_constant_j_kg_k: 10.0, 1e4, ON, "J/(kg·K)", "from heavy gases to hydrogen's 4124";
    gas.heat_time_constant_s: 1e-3, 1e5, ON, "s", "a spring's gas cools in seconds; below 1 ms the temperature is the wall's (choose the polytropic law, n = 1) and the run is stiff";
    gas.film_coefficient_w_m2_k: 0.0, 1e5, ON, "W/(m²·K)", "a gas's film is 1–1000 W/(m²·K); 1e5 is boiling water";
    gas.spring_wall_area_m2: 1e-6, 100.0, ON, "m²", "a wetted wall of a spring";
    gas.accumulator_wall_area_m2: 1e-6, 100.0, ON, "m²", "a wetted wall of an accumulator";
    gas.wall_temperature_k: 50.0, 1000.0, ON, "K", "air stays a gas and the seals survive";
    pipe.length_m: 1e-3, 1e3, ON, "m", "a line of 1 mm to 1 km; a shorter pipe is an orifice (choose one) and its air column only makes the run stiff";
    pipe.inner_diameter_m: 1e-4, 1.0, ON, "m", "a bore of 0.1 mm to 1 m";
    pipe.roughness_m: 0.0, 0.01, ON, "m", "from smooth tubing (1.5e-6 m) to rough concrete (some mm)";
    pipe.minor_loss_coefficient: 0.0, 1e3, ON, "1", "fittings sum to some units; 1e3 is a closed valve";
    iso6358.sonic_conductance_m3_s_pa: 1e-12, 1e-4, ON, "m³/(s·Pa)", "a pin hole to a 10 cm port (a 0.5 in orifice has 1.5e-7)";
    iso6358.subsonic_index: 1e-3, 2.0, ON, "1", "ISO 6358-3 components have m of about 0.3–1";
    stops.bump_height_m: -10.0, 10.0, ON, "m", "a spring height";
    stops.bump_linear_n_m: 0.0, 1e9, ON, "N/m", "a rubber stop is some 1e5–1e7 N/m";
    stops.bump_cubic_n_m3: 0.0, 1e15, ON, "N/m³", "a rubber stop's progression";
    stops.rebound_height_m: -10.0, 10.0, ON, "m", "a spring height";
    stops.rebound_linear_n_m: 0.0, 1e9, ON, "N/m", "a rubber stop is some 1e5–1e7 N/m";
    stops.rebound_cubic_n_m3: 0.0, 1e15, ON, "N/m³", "a rubber stop's progression";
    levelling.delay_s: 0.0, 1e4, ON, "s", "a levelling valve waits seconds";
    levelling.height_filter_s: 0.0, 1e4, ON, "s", "a filter of seconds (the faster floor is checked with the step)";
    levelling.dead_band_m: 0.0, 1.0, ON, "m", "a band within any stroke";
    levelling.supply_pressure_pa: 1e3, 1e8, ON, "Pa", "a reservoir of at most 1000 bar";
    levelling.supply_diameter_m: 0.0, 0.01, ON, "m", "a levelling valve's restriction is under a mm; a 1 cm one fills the spring in milliseconds and makes the run stiff";
    levelling.exhaust_diameter_m: 0.0, 0.01, ON, "m", "a levelling valve's restriction is under a mm; a 1 cm one empties the spring in milliseconds and makes the run stiff";
};

/// The range of a dotted key, if it has one.
pub fn range_of(key: &str) -> Option<&'static Range> {
    RANGES.iter().find(|r| r.key == key)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::dotted::{keys, KeyValue};

    /// Keys bounded elsewhere, with where.
    const ELSEWHERE: &[&str] = &[
        // limits.rs: the run's length, its steps and rows.
        "run.step_s",
        "run.duration_s",
        "run.output_interval_s",
        // validate.rs: the ratios with their own intervals.
        "orifice.discharge_coefficient",
        "orifice.dead_band",
        "control.hybrid_weight",
        "iso6358.critical_pressure_ratio",
        "gas.polytropic_exponent",
        // validate.rs: the solver's settings.
        "solver.rtol",
        "solver.atol",
        "solver.steady_state_tolerance",
        "solver.max_period_multiple",
    ];

    #[test]
    fn every_numeric_key_has_a_range_or_is_bounded_elsewhere() {
        let p = Parameters::thesis();
        for key in keys() {
            let numeric = matches!(p.get_key(&key), Ok(KeyValue::Number(_)))
                || key == "gas.polytropic_exponent";
            if !numeric || key.starts_with("terrain.") || ELSEWHERE.contains(&key.as_str()) {
                continue;
            }
            assert!(range_of(&key).is_some(), "{key} has no range");
        }
        for r in RANGES {
            assert!(keys().iter().any(|k| k == r.key), "{} is no key", r.key);
            assert!(
                r.lo <= r.hi && r.lo.is_finite() && r.hi.is_finite(),
                "{}",
                r.key
            );
        }
    }

    #[test]
    fn the_defaults_lie_in_their_ranges() {
        let p = Parameters::thesis();
        for r in RANGES {
            assert!(r.admits(r.value(&p)), "{} = {}", r.key, r.value(&p));
        }
    }

    #[test]
    fn a_value_beyond_its_range_is_refused_naming_the_key_and_the_range() {
        for (key, value) in [
            ("air_spring.accumulator_volume_m3", 1e300),
            ("control.accel_filter_rad_s", 1e9),
            ("pipe.minor_loss_coefficient", 1e300),
            ("gas.heat_time_constant_s", 1e-9),
            ("gas.film_coefficient_w_m2_k", 1e12),
            ("pipe.length_m", 1e-9),
            ("levelling.supply_diameter_m", 0.5),
            ("levelling.exhaust_diameter_m", 0.5),
            ("run.initial_sprung_velocity_m_s", 1e300),
        ] {
            let mut p = Parameters::thesis();
            p.set_key(key, KeyValue::Number(value)).unwrap();
            let e = p.validate().unwrap_err();
            let q = e
                .problems
                .iter()
                .find(|q| q.key == key)
                .unwrap_or_else(|| panic!("{key} = {value} not named: {e}"));
            assert!(q.requirement.contains("must lie in"), "{e}");
            assert_eq!(q.value, value);
        }
        // 0 is a valve lag's "off", below its range.
        // (adaptive: the fixed step would name the lag as too fast for its step first)
        let mut p = Parameters::thesis();
        p.solver.integrator = crate::params::IntegratorKind::Adaptive;
        p.valve.opening_time_constant_s = 5e-7;
        let e = p.validate().unwrap_err();
        assert!(e.to_string().contains("must be 0 (off) or lie in"), "{e}");
    }
}
