//! The TOML config: the [`Parameters`] in SI, one table per group, units in
//! every key. Missing keys take the thesis defaults; an unknown key is an error
//! that names it.

use std::path::Path;

use crate::error::ConfigError;
use crate::io::spring_table;
use crate::params::spring_table::SpringTableRows;
use crate::params::IntegratorKind;
use crate::params::Parameters;
use crate::params::{KeyError, KeyValue};

/// Every key with the one-line documentation that `airspring init` writes above it.
pub const KEY_DOCS: &[(&str, &str, &str)] = &[
    ("vehicle", "sprung_mass_kg", "Sprung (body) mass. Thesis ms = 4.6 slug."),
    ("vehicle", "tire_mass_kg", "Tire/axle mass. Thesis mt = 1.0 slug."),
    ("vehicle", "tire_frequency_rad_s", "Natural frequency of the tire mass on the tire, k_t = m_t w_t^2. Thesis wt = 70."),
    ("vehicle", "tire_damping_ratio", "Tire damping ratio, c_t = 2 zeta_t w_t m_t. Thesis zt = 0.15."),
    ("vehicle", "spring_damping_n_s_m", "Viscous loss of the air spring c_s (friction, bag wall). Thesis cs = 11 lbf s/ft (tuned 9-16)."),
    ("vehicle", "gravity_m_s2", "Acceleration of gravity. Thesis g = 32.17 ft/s^2."),
    ("vehicle", "tire_contact", "\"bilateral\" (the thesis: the tire spring and damper pull as well as push) or \"unilateral\" (the tire leaves the road when its contact force would turn negative)."),
    ("vehicle", "load_step_kg", "Load put on the sprung mass at load_step_time_s (kg; negative: taken off; the sprung mass must stay > 0). 0 = no step (the thesis's)."),
    ("vehicle", "load_step_time_s", "When the load step happens (s, >= 0). Default 1 s."),
    ("air_spring", "piston_diameter_m", "Effective piston diameter; force = gauge pressure x pi d^2/4. Thesis pd = 2.35 in."),
    ("air_spring", "volume_slope_m2", "Slope of the volume law V(h) = slope h + intercept. Thesis 0.06 ft^3/ft."),
    ("air_spring", "volume_intercept_m3", "Intercept of the volume law. Thesis -0.015 ft^3."),
    ("air_spring", "stroke_min_m", "Lower end of the stroke; the volume law clamps below it. Listing bagvol: 0.625 ft."),
    ("air_spring", "stroke_max_m", "Upper end of the stroke; the volume law clamps above it. Listing bagvol: 1.08333 ft."),
    ("air_spring", "design_height_m", "Design (static) height of the spring. Thesis dh = 10.5 in."),
    ("air_spring", "accumulator_volume_m3", "Accumulator volume. Thesis av = 0.08 ft^3."),
    ("air_spring", "heat_capacity_ratio", "Isentropic exponent gamma. Thesis 1.4."),
    ("air_spring", "ambient_pressure_pa", "Reference (atmospheric) pressure of the gas law p = p0 (rho/rho0)^gamma. Listing po = 2116.2 psf."),
    ("air_spring", "ambient_density_kg_m3", "Reference density of the gas law. Listing deno = 0.0023769 slug/ft^3."),
    ("orifice", "open_diameter_m", "Orifice diameter when open (the passive law keeps it there; 0 = non-accumulated spring). Thesis bo = 0 in."),
    ("orifice", "upstream_diameter_m", "Duct diameter upstream of the orifice, D in beta = d/D. Thesis ud = 1.0 in."),
    ("orifice", "discharge_coefficient", "Discharge coefficient C, in (0, 1]. Thesis dc = 0.6."),
    ("orifice", "dead_band", "No flow while |1 - p_s/p_a| is below this (the thesis's modified simulation). Listing 0.015."),
    ("terrain", "kind", "Road input: \"sine\" (the thesis's cam, z = a sin(w t)), \"iso8608\" (random road of a class), \"profile\" (measured, from profile_file), \"bump\" (half-cosine bump or pothole), \"step\", \"chirp\" (swept sine), \"flat\" (level ground for run.duration_s)."),
    ("terrain", "omega_rad_s", "Driving frequency of the sine terrain z = a sin(w t). Thesis tw = 4 rad/s."),
    ("terrain", "amplitude_m", "Amplitude a of the sine and of the chirp. Thesis ta = 0.0416667 ft (0.5 in)."),
    ("terrain", "speed_m_s", "Vehicle speed over iso8608, profile, bump and step roads (> 0)."),
    ("terrain", "length_m", "Length of the generated iso8608 road (harmonic spacing 1/length; it repeats after it)."),
    ("terrain", "road_class", "ISO 8608 class \"A\" ... \"H\": Gd(n0) = 16e-6 m^3 (A) times 4 per class (C = 256e-6)."),
    ("terrain", "gd_n0_m3", "An explicit Gd(n0) at n0 = 0.1 cycles/m in m^3 instead of the class's; 0 = the class's."),
    ("terrain", "waviness", "Waviness w of Gd(n) = Gd(n0) (n/n0)^-w. ISO 8608: 2."),
    ("terrain", "min_frequency_cycles_m", "Lower end of the generated band (cycles/m). ISO 8608: 0.011."),
    ("terrain", "max_frequency_cycles_m", "Upper end of the generated band (cycles/m), above the lower. ISO 8608: 2.83."),
    ("terrain", "seed", "Seed of the random phases (ChaCha8): one seed, one road, on every machine."),
    ("terrain", "profile_file", "Profile CSV with distance_m and height_m (or height_mm) columns, distance increasing; for kind = \"profile\"."),
    ("terrain", "interpolation", "Between profile points: \"linear\" (kinks met exactly) or \"monotone-cubic\" (Fritsch-Carlson, C1)."),
    ("terrain", "height_m", "Height of the bump (negative: a pothole) or of the step."),
    ("terrain", "bump_length_m", "Length of the bump along the road (> 0)."),
    ("terrain", "start_distance_m", "Where the bump or step starts along the road."),
    ("terrain", "start_frequency_hz", "Chirp start frequency f1 (Hz, > 0)."),
    ("terrain", "end_frequency_hz", "Chirp end frequency f2 (Hz, above f1)."),
    ("terrain", "sweep_duration_s", "Time over which the chirp sweeps from f1 to f2; a ride on a chirp lasts this long."),
    ("terrain", "sweep", "Chirp sweep: \"linear\" or \"log\" (equal time per octave)."),
    ("run", "step_s", "Fixed step of the fixed-step integrators. Thesis h = 0.0002 s."),
    ("run", "start_time_s", "Start time. Thesis x = 0."),
    ("run", "duration_s", "Length of the run (for the adaptive integrator a cap: it stops earlier at steady state). Thesis endva = 12 s."),
    ("run", "output_interval_s", "Interval of output rows (a row when t >= t_next, then t_next = t + interval). Thesis xout = 0.01 s."),
    ("run", "settle_time_s", "Amplitudes are measured after this time. Listing compt: 7 s."),
    ("run", "min_crossing_interval_s", "Zero crossings closer than this to the previous one do not count. Listing compt: 0.05 s."),
    ("run", "initial_sprung_displacement_m", "Initial sprung-mass displacement from equilibrium (up +)."),
    ("run", "initial_sprung_velocity_m_s", "Initial sprung-mass velocity."),
    ("run", "initial_tire_displacement_m", "Initial tire-mass displacement."),
    ("run", "initial_tire_velocity_m_s", "Initial tire-mass velocity."),
    ("control", "law", "Orifice control: \"passive\", \"position\" (law 1), \"approach\" (law 2), \"approach-cutoff\", \"approach-relative\" (law 2 on the height sensor x_s - x_t), \"skyhook\", \"groundhook\", \"hybrid-hook\", \"approach-accel\" (law 2 on the band-pass-integrated body acceleration)."),
    ("control", "cutoff_rad_s", "Above this driving frequency approach-cutoff stays open. Thesis: 1.5 Hz, about 9.5 rad/s."),
    ("control", "hybrid_weight", "Weight a of the skyhook in hybrid-hook, in [0, 1]: closed when (a v_s - (1 - a) v_t)(v_s - v_t) > 0; 1 = skyhook, 0 = groundhook; 0.5 asks for a passive damper's force and keeps the orifice closed. Default 0.75."),
    ("control", "hysteresis_m", "Hysteresis band (m) on every law's displacement switching functions (x_s, x_s - x_t): a side flips only past +-band. 0 = none (the thesis's laws)."),
    ("control", "hysteresis_m_s", "Hysteresis band (m/s) on the velocity switching functions (v_s, v_t, v_s - v_t). 0 = none."),
    ("control", "min_dwell_s", "Least time (s) the orifice stays open or closed after a switch; the law's comparators keep tracking, and at the end the orifice follows them. 0 = none."),
    ("control", "cutoff_source", "What decides approach-cutoff against control.cutoff_rad_s: \"fixed\" (the default: a periodic input's fixed driving frequency, once per run, the thesis's proposal; on a road, which has none, the online estimate) or \"online\" (the body's frequency estimated from its upward zero crossings, on every input)."),
    ("control", "accel_filter_rad_s", "Corner w_f (rad/s) of approach-accel's band-pass integration of the body acceleration: velocity s/(s + w_f)^2, displacement s/(s + w_f)^3 of it. Default 0.5."),
    ("solver", "integrator", "\"adaptive\" (Dormand-Prince 5(4), located switching events, exact sliding on the dead band, stop at steady state; the default when a TOML config omits this key), \"thesis\" (Runge-Kutta-Gill start, the listing's predictor-corrector; the default for thesis input files and the embedded vehicle) or \"rk4\"."),
    ("solver", "pressure_lag", "Force from the previous evaluation's pressure, as the thesis program. Unset: on with the thesis integrator only."),
    ("solver", "flow_model", "\"thesis\" (the listing's formula), \"compressible\" (isentropic nozzle, absolute pressures, choked), \"iso6358\" ([iso6358] C, b, m), \"pipe\" ([pipe]: friction, minor losses, the air column's inertance as a state) or \"orifice+pipe\" (the orifice in series with the pipe). pipe and orifice+pipe need the adaptive integrator and orifice.dead_band = 0; the control law opens and closes every one."),
    ("solver", "rtol", "Relative tolerance of the adaptive integrator."),
    ("solver", "atol", "Absolute tolerance of the adaptive integrator (m, m/s, kg alike)."),
    ("solver", "steady_state_tolerance", "Adaptive: stop once the max and min of both masses in each of the last driving periods repeat those 1 (or 2, or 3: subharmonic responses) periods before to this fraction of their range; run.duration_s is then the cap. 0 runs the full duration."),
    ("solver", "max_period_multiple", "Adaptive: the longest cycle the steady-state test looks for, in driving periods, 1 to 12. 3 (default): responses at the driving period, half and a third of it; a longer subharmonic (law 1 shows 4, 5 and 7) then runs to run.duration_s and is measured after run.settle_time_s."),
    ("gas", "air_viscosity_pa_s", "Dynamic viscosity of air, for the pipe's Reynolds number. 1.81e-5 Pa s (15 C)."),
    ("gas", "polytropic_exponent", "Exponent n of p = p0 (rho/rho0)^n in spring and accumulator, 1 (isothermal) ... gamma (isentropic). Unset: gamma, the thesis's gas."),
    ("gas", "gas_constant_j_kg_k", "Specific gas constant of air, p = rho R T. 287.05 J/(kg K). The air is an ideal gas: real-gas effects are out of scope."),
    ("gas", "heat_transfer", "\"none\" (the polytropic law), \"time-constant\" or \"film\": gas temperatures of spring and accumulator as states, Newton cooling to the wall (needs the adaptive integrator and orifice.dead_band = 0)."),
    ("gas", "heat_time_constant_s", "Thermal time constant tau of time-constant cooling: dT/dt gains (T_wall - T)/tau. 3 s (illustrative)."),
    ("gas", "film_coefficient_w_m2_k", "Film coefficient h of film cooling, Q = h A (T_wall - T). 10 W/(m^2 K) (illustrative)."),
    ("gas", "spring_wall_area_m2", "Wetted wall area of the spring for film cooling. 0.068 m^2 (illustrative)."),
    ("gas", "accumulator_wall_area_m2", "Wetted wall area of the accumulator for film cooling. 0.096 m^2 (illustrative)."),
    ("gas", "wall_temperature_k", "Wall temperature, and the gas's at rest. 288.15 K, the gas law's reference state."),
    ("pipe", "length_m", "Pipe length L (flow_model = pipe or orifice+pipe). 1 m (illustrative)."),
    ("pipe", "inner_diameter_m", "Pipe inner diameter d. 0.5 in (illustrative)."),
    ("pipe", "roughness_m", "Wall roughness for the turbulent (Haaland) friction factor. 1.5e-6 m, drawn tubing."),
    ("pipe", "minor_loss_coefficient", "Entry + exit + fitting loss coefficient K, dp = K rho u^2/2. Default 0."),
    ("iso6358", "sonic_conductance_m3_s_pa", "ISO 6358-3 sonic conductance C (flow_model = iso6358). 1.5e-7 m^3/(s Pa): a 0.5 in orifice with C_d = 0.6."),
    ("iso6358", "critical_pressure_ratio", "ISO 6358-3 critical pressure ratio b, in (0, 1): the flow chokes below p2/p1 = b. 0.528."),
    ("iso6358", "subsonic_index", "ISO 6358-3 subsonic index m. 0.5."),
    ("stops", "bump_height_m", "The bump stop touches below this spring height. Default: the stroke's bottom, 0.625 ft."),
    ("stops", "bump_linear_n_m", "Bump stop F = k1 d + k3 d^3 beyond contact: k1. Default 0 (no stop; stops need the adaptive integrator and orifice.dead_band = 0)."),
    ("stops", "bump_cubic_n_m3", "Bump stop k3. Default 0."),
    ("stops", "rebound_height_m", "The rebound stop touches above this spring height. Default: the stroke's top, 1.08333 ft."),
    ("stops", "rebound_linear_n_m", "Rebound stop k1. Default 0 (none)."),
    ("stops", "rebound_cubic_n_m3", "Rebound stop k3. Default 0."),
    ("valve", "delay_s", "Pure delay (s) between the law's command and the valve's response. 0 = none."),
    ("valve", "opening_time_constant_s", "Time constant (s) of the orifice area's first-order opening, A -> A_cmd with exp(-t/tau). 0 = opens at once."),
    ("valve", "closing_time_constant_s", "Time constant (s) of the area's first-order closing. 0 = closes at once."),
    ("valve", "area_rate_limit_m2_s", "Largest rate of change of the orifice area (m^2/s), instead of the time constants. 0 = no limit."),
    ("levelling", "enabled", "Levelling valve (MODEL.md \"Levelling\"): after the height error x_s - x_t has stayed outside +-dead_band_m for delay_s, supply air (body low) or vent it (body high) until it is back inside. false = off (the thesis's runs; the air is conserved). Two-volume model only."),
    ("levelling", "delay_s", "How long (s) the error must stay outside the band before the valve opens. 6 s: the thesis rig's height-control valve."),
    ("levelling", "height_filter_s", "Time constant (s) of the first-order low-pass through which the valve sees the height error x_s - x_t (its mean on a rough road). 1 s; 0 = the deflection itself."),
    ("levelling", "dead_band_m", "Half-width (m) of the height band in which the valve rests. 0.01 m (illustrative)."),
    ("levelling", "supply_pressure_pa", "Absolute pressure (Pa) of the supply reservoir; above the spring's static pressure at the largest load. 1e6 Pa (10 bar)."),
    ("levelling", "supply_diameter_m", "Diameter (m) of the supply restriction (compressible nozzle, orifice.discharge_coefficient; no backflow). 0.0003 m (a 20% load on the closed thesis spring made up in 3 s); 0 = no supply."),
    ("levelling", "exhaust_diameter_m", "Diameter (m) of the exhaust restriction to the atmosphere. 0.0005 m; 0 = no exhaust."),
    ("spring_table", "csv", "Spring characteristics from a CSV (height_m,volume_m3,effective_area_m2; path relative to this file), monotone cubic; force = gauge pressure x A_eff(h). Or the three columns inline below. Unset: the linear volume law and the piston area."),
    ("spring_table", "height_m", "Heights of the spring table (m, increasing; the table's range is the stroke)."),
    ("spring_table", "volume_m3", "Volume at each height (m^3, increasing)."),
    ("spring_table", "effective_area_m2", "Effective area at each height (m^2, > 0)."),
];

/// Parses a TOML config; missing keys take the thesis defaults, except
/// `[solver] integrator`, which is `adaptive` when absent (the thesis integrator
/// stays the default of thesis input files and of [`Parameters::thesis`]). Does not
/// validate. A leading UTF-8 byte-order mark is skipped.
pub fn parse(text: &str) -> Result<Parameters, ConfigError> {
    parse_at(text, None)
}

/// [`parse`] for a config in folder `base` (where `[spring_table] csv` is found;
/// the working folder if `None`).
pub fn parse_at(text: &str, base: Option<&Path>) -> Result<Parameters, ConfigError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let err = |e: toml::de::Error| ConfigError {
        message: e.to_string().trim_end().to_string(),
    };
    let mut table: toml::Table = toml::from_str(text).map_err(err)?;
    let names_integrator = table
        .get("solver")
        .and_then(|s| s.as_table())
        .is_some_and(|s| s.contains_key("integrator"));
    // From the text (its errors name the line), unless a spring table's CSV was read in.
    let raw = table.clone();
    let typed = |e: toml::de::Error| wrong_type(text, &raw, &e).unwrap_or_else(|| err(e));
    let mut p: Parameters = if inline_spring_table(&mut table, base)? {
        table.try_into().map_err(typed)?
    } else {
        toml::from_str(text).map_err(typed)?
    };
    if !names_integrator {
        p.solver.integrator = IntegratorKind::Adaptive;
    }
    Ok(p)
}

/// A value of the wrong kind (`enabled = 1` for a flag), named by its dotted key
/// with the value as written and the kind the key takes (serde's own message names
/// neither the section nor a person's word for the type), at the parser's line.
fn wrong_type(text: &str, table: &toml::Table, e: &toml::de::Error) -> Option<ConfigError> {
    if !e.message().starts_with("invalid type:") {
        return None;
    }
    let line = e
        .span()
        .map(|s| text[..s.start.min(text.len())].lines().count().max(1));
    for (section, fields) in table {
        let Some(fields) = fields.as_table() else {
            continue;
        };
        for (field, value) in fields {
            let Some(v) = KeyValue::from_toml(value) else {
                continue;
            };
            let key = format!("{section}.{field}");
            if let Err(k @ KeyError::WrongType { .. }) = Parameters::default().set_key(&key, v) {
                let at = line.map_or(String::new(), |l| format!("line {l}: "));
                return Some(ConfigError {
                    message: format!("{at}{k}"),
                });
            }
        }
    }
    None
}

/// Replaces `[spring_table] csv = "file"` by the file's three columns; says
/// whether it did.
fn inline_spring_table(table: &mut toml::Table, base: Option<&Path>) -> Result<bool, ConfigError> {
    let Some(st) = table.get_mut("spring_table").and_then(|v| v.as_table_mut()) else {
        return Ok(false);
    };
    let Some(csv) = st.remove("csv") else {
        return Ok(false);
    };
    let name = csv.as_str().ok_or_else(|| ConfigError {
        message: format!("spring_table.csv = {csv}: must be a file name (a string)"),
    })?;
    if !st.is_empty() {
        return Err(ConfigError {
            message: "spring_table: give either csv or the columns inline, not both".into(),
        });
    }
    let path = base.map_or_else(|| Path::new(name).to_path_buf(), |b| b.join(name));
    let text = std::fs::read_to_string(&path).map_err(|e| ConfigError {
        message: format!(
            "spring_table.csv = \"{name}\": cannot read {}: {e}",
            path.display()
        ),
    })?;
    let rows: SpringTableRows = spring_table::parse(&text)
        .map_err(|e| ConfigError {
            message: format!("spring_table.csv = \"{name}\" ({}): {e}", path.display()),
        })?
        .into();
    let value = toml::Value::try_from(rows).map_err(|e| ConfigError {
        message: format!("spring_table.csv = \"{name}\": {e}"),
    })?;
    table.insert("spring_table".into(), value);
    Ok(true)
}

/// The parameters a TOML config without any key gives: the thesis vehicle with the
/// adaptive integrator (what `airspring init` writes).
pub fn default_config() -> Parameters {
    let mut p = Parameters::thesis();
    p.solver.integrator = IntegratorKind::Adaptive;
    p
}

/// Serialises a parameter set as TOML with a comment above every key.
pub fn to_commented_toml(p: &Parameters) -> String {
    let value = toml::Table::try_from(p).expect("parameters serialise to a TOML table");
    let mut out = String::from(
        "# airspring configuration: SI units, the unit in every key.\n\
         # Every key is optional; a missing key takes the thesis default shown here.\n",
    );
    let mut section = "";
    for (sec, key, doc) in KEY_DOCS {
        if *sec != section {
            section = sec;
            // A section with no value set (the spring table) is shown commented out.
            let mark = if value.contains_key(*sec) { "" } else { "# " };
            out.push_str(&format!("\n{mark}[{sec}]\n"));
        }
        out.push_str(&format!("# {doc}\n"));
        match value.get(*sec).and_then(|t| t.get(*key)) {
            Some(v) => out.push_str(&format!("{key} = {v}\n")),
            None => {
                let example = match *key {
                    "polytropic_exponent" => "1.4",
                    "csv" => "\"spring.csv\"",
                    "height_m" => "[0.19, 0.27, 0.33]",
                    "volume_m3" => "[0.0006, 0.0011, 0.0014]",
                    "effective_area_m2" => "[0.0029, 0.0028, 0.0026]",
                    _ => "true",
                };
                out.push_str(&format!("# {key} = {example}\n"))
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_commented_default_parses_back_to_the_default() {
        let text = to_commented_toml(&Parameters::thesis());
        assert_eq!(parse(&text).unwrap(), Parameters::thesis());
        let text = to_commented_toml(&default_config());
        assert_eq!(parse(&text).unwrap(), default_config());
    }

    #[test]
    fn a_config_without_an_integrator_is_adaptive() {
        assert_eq!(
            parse("").unwrap().solver.integrator,
            IntegratorKind::Adaptive
        );
        let p = parse("[solver]\nintegrator = \"thesis\"\n").unwrap();
        assert_eq!(p.solver.integrator, IntegratorKind::Thesis);
        assert_eq!(
            Parameters::thesis().solver.integrator,
            IntegratorKind::Thesis
        );
    }

    #[test]
    fn every_serialised_key_is_documented() {
        let value = toml::Table::try_from(Parameters::thesis()).unwrap();
        for (sec, table) in &value {
            for key in table.as_table().unwrap().keys() {
                assert!(
                    KEY_DOCS.iter().any(|(s, k, _)| s == sec && k == key),
                    "{sec}.{key} has no documentation"
                );
            }
        }
    }

    #[test]
    fn a_road_table_parses() {
        let p = parse(
            "[terrain]\nkind = \"iso8608\"\nroad_class = \"E\"\nspeed_m_s = 25.0\nseed = 9\n\n[vehicle]\ntire_contact = \"unilateral\"\n",
        )
        .unwrap();
        assert_eq!(p.terrain.kind, crate::params::TerrainKind::Iso8608);
        assert_eq!(p.terrain.road_class, crate::params::RoadClass::E);
        assert_eq!(p.terrain.seed, 9);
        assert_eq!(
            p.vehicle.tire_contact,
            crate::params::TireContact::Unilateral
        );
        let e = parse("[terrain]\nkind = \"gravel\"\n").unwrap_err();
        assert!(e.message.contains("gravel"), "{e}");
    }

    #[test]
    fn a_byte_order_mark_is_skipped() {
        let p = parse("\u{feff}[terrain]\nomega_rad_s = 6.0\n").unwrap();
        assert_eq!(p.terrain.omega_rad_s, 6.0);
    }

    #[test]
    fn a_value_of_the_wrong_kind_is_named_by_its_key_and_shown_as_written() {
        let e = parse("[levelling]\nenabled = 1\n").unwrap_err();
        assert_eq!(
            e.message,
            "line 2: levelling.enabled = 1: expected true or false, not a number"
        );
        let e = parse("# a car\n[vehicle]\nsprung_mass_kg = \"heavy\"\n").unwrap_err();
        assert!(
            e.message
                .starts_with("line 3: vehicle.sprung_mass_kg = \"heavy\": expected a number"),
            "{e}"
        );
    }

    #[test]
    fn unknown_keys_are_named() {
        let e = parse("[vehicle]\nsprung_mass = 60.0\n").unwrap_err();
        assert!(e.message.contains("sprung_mass"), "{e}");
        let e = parse("[vehicles]\n").unwrap_err();
        assert!(e.message.contains("vehicles"), "{e}");
    }

    #[test]
    fn missing_keys_take_defaults() {
        let p = parse("[terrain]\nomega_rad_s = 6.0\n").unwrap();
        assert_eq!(p.terrain.omega_rad_s, 6.0);
        assert_eq!(p.vehicle, Parameters::thesis().vehicle);
        assert_eq!(p.solver.integrator, IntegratorKind::Adaptive);
    }
}
