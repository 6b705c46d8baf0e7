//! Issue 18 items 10, 11 and 13 on the real binary: a config value out of its
//! physical range, a loaded car the spring cannot carry, a pipe rougher than its
//! bore, and refused names and flags shown as the config writes them; each exit 2,
//! the key and the value named, nothing written.

use tempfile::TempDir;

mod common;
use common::{airspring, write};

/// `simulate CONFIG --out run.csv` exits 2, names every needle, and writes no CSV.
fn refuses(dir: &TempDir, name: &str, config: &str, needles: &[&str]) {
    let path = write(dir.path(), name, config);
    let out = dir.path().join(format!("{name}.csv"));
    let got = airspring()
        .args(["simulate", &path, "--out"])
        .arg(&out)
        .assert()
        .code(2);
    let err = String::from_utf8_lossy(&got.get_output().stderr).to_string();
    for n in needles {
        assert!(err.contains(n), "{name}: `{n}` not in {err}");
    }
    assert!(!err.contains("NaN"), "{name}: {err}");
    assert!(!out.exists(), "{name} wrote its CSV");
}

/// The air network's settings (adaptive, no dead band, an open orifice).
const NETWORK: &str = "[orifice]\ndead_band = 0.0\nopen_diameter_m = 0.0127\n";

#[test]
fn values_beyond_their_physical_range_are_refused_naming_the_key() {
    let dir = TempDir::new().unwrap();
    let cases: &[(&str, String, &[&str])] = &[
        (
            "accumulator",
            "[air_spring]\naccumulator_volume_m3 = 1e300\n".to_string(),
            &["air_spring.accumulator_volume_m3 = 1e300", "must lie in [1e-6, 10] m³"],
        ),
        (
            "filter",
            "[control]\nlaw = \"approach-accel\"\naccel_filter_rad_s = 1e9\n".to_string(),
            &["control.accel_filter_rad_s = 1e9"],
        ),
        (
            "minor-loss",
            format!("{NETWORK}[solver]\nflow_model = \"pipe\"\n[pipe]\nminor_loss_coefficient = 1e300\n"),
            &["pipe.minor_loss_coefficient = 1e300", "must lie in [0, 1000]"],
        ),
        (
            "heat",
            format!("{NETWORK}[gas]\nheat_transfer = \"time-constant\"\nheat_time_constant_s = 1e-9\n"),
            &["gas.heat_time_constant_s = 1e-9"],
        ),
        (
            "film",
            format!("{NETWORK}[gas]\nheat_transfer = \"film\"\nfilm_coefficient_w_m2_k = 1e12\n"),
            &["gas.film_coefficient_w_m2_k = 1e12"],
        ),
        (
            "pipe-length",
            format!("{NETWORK}[solver]\nflow_model = \"pipe\"\n[pipe]\nlength_m = 1e-9\n"),
            &["pipe.length_m = 1e-9"],
        ),
        (
            "levelling-valves",
            "[levelling]\nenabled = true\nsupply_diameter_m = 0.5\nexhaust_diameter_m = 0.5\n"
                .to_string(),
            &["levelling.supply_diameter_m = 0.5", "levelling.exhaust_diameter_m = 0.5"],
        ),
        (
            "velocity",
            "[run]\ninitial_sprung_velocity_m_s = 1e300\n".to_string(),
            &["run.initial_sprung_velocity_m_s = 1e300", "must lie in [-100, 100] m/s"],
        ),
    ];
    for (name, config, needles) in cases {
        refuses(&dir, name, config, needles);
    }
}

/// Within its range but the fastest motion of the model: the diagnosis names the
/// air path's key, not the tire's.
#[test]
fn the_stiff_parameter_named_is_the_fastest_of_every_time_scale() {
    let dir = TempDir::new().unwrap();
    refuses(
        &dir,
        "fast-film",
        &format!("{NETWORK}[gas]\nheat_transfer = \"film\"\nfilm_coefficient_w_m2_k = 1e5\nspring_wall_area_m2 = 100.0\n"),
        &[
            "gas.film_coefficient_w_m2_k = 100000",
            "the gas temperatures relaxing to the wall through the film",
            "the equations are stiff",
        ],
    );
}

#[test]
fn the_loaded_car_meets_the_static_pressure_limit() {
    let dir = TempDir::new().unwrap();
    refuses(
        &dir,
        "load",
        "[vehicle]\nload_step_kg = 1e9\n[terrain]\nkind = \"flat\"\n",
        &[
            "vehicle.load_step_kg = 1e9",
            "static gauge pressure",
            "at most 1e8 Pa",
        ],
    );
    // The unloaded car of the same weight is refused by the same limit.
    refuses(
        &dir,
        "mass",
        "[vehicle]\nsprung_mass_kg = 1e9\n",
        &["vehicle.sprung_mass_kg", "at most 1e8 Pa"],
    );
}

#[test]
fn a_pipe_rougher_than_half_its_bore_is_refused() {
    let dir = TempDir::new().unwrap();
    refuses(
        &dir,
        "rough",
        "[pipe]\nroughness_m = 0.02\n",
        &["pipe.roughness_m = 0.02", "half the bore", "0.00635 m"],
    );
}

#[test]
fn refused_names_and_flags_are_shown_as_the_config_writes_them() {
    let dir = TempDir::new().unwrap();
    let pipe = "[solver]\nflow_model = \"pipe\"\n";
    refuses(
        &dir,
        "law",
        &format!("{NETWORK}{pipe}[control]\nlaw = \"approach-accel\"\n"),
        &["control.law = \"approach-accel\": cannot run"],
    );
    refuses(
        &dir,
        "integrator",
        "[solver]\nflow_model = \"pipe\"\nintegrator = \"rk4\"\n[orifice]\ndead_band = 0.0\n",
        &["solver.integrator = \"rk4\": cannot run"],
    );
    refuses(
        &dir,
        "levelling",
        &format!("{NETWORK}{pipe}[levelling]\nenabled = true\n"),
        &["levelling.enabled = true:"],
    );
    // A value of the wrong kind: the key, the value as written, the kind it takes.
    refuses(
        &dir,
        "wrong-kind",
        "[levelling]\nenabled = 1\n",
        &["line 2: levelling.enabled = 1: expected true or false"],
    );
}

/// Issue 20: each key's own rules (finite, sign, range with open or closed bounds)
/// come from the one key registry.
#[test]
fn a_key_is_refused_by_its_registry_rules_with_the_bound_shown_open_or_closed() {
    let dir = TempDir::new().unwrap();
    let cases: &[(&str, &str, &[&str])] = &[
        // Open bounds: the ratio's ends are refused themselves.
        (
            "critical",
            "[iso6358]\ncritical_pressure_ratio = 1.0\n",
            &["iso6358.critical_pressure_ratio = 1", "must lie in (0, 1)"],
        ),
        (
            "gamma",
            "[air_spring]\nheat_capacity_ratio = 1.0\n",
            &["air_spring.heat_capacity_ratio = 1", "must lie in (1, "],
        ),
        (
            "dead-band",
            "[orifice]\ndead_band = 1.0\n",
            &["orifice.dead_band = 1", "must lie in [0, 1)"],
        ),
        // Closed bounds: the ends are accepted, beyond is refused.
        (
            "hybrid",
            "[control]\nhybrid_weight = 1.5\n",
            &["control.hybrid_weight = 1.5", "must lie in [0, 1]"],
        ),
        // The sign before the range, with the key's note.
        (
            "delay",
            "[valve]\ndelay_s = -1.0\n",
            &["valve.delay_s = -1", "must be ≥ 0 (a delay)"],
        ),
        (
            "viscosity",
            "[gas]\nair_viscosity_pa_s = inf\n",
            &["gas.air_viscosity_pa_s = inf", "must be a finite number"],
        ),
        (
            "road-speed",
            "[terrain]\nspeed_m_s = 0.0\n",
            &["terrain.speed_m_s = 0", "must be > 0"],
        ),
    ];
    for (name, config, needles) in cases {
        refuses(&dir, name, config, needles);
    }
    // A closed bound's end runs.
    let ok = write(
        dir.path(),
        "ends",
        "[control]\nhybrid_weight = 1.0\n[run]\nduration_s = 2.0\n",
    );
    airspring().args(["simulate", &ok]).assert().success();
}
