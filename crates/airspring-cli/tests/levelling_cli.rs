//! `[vehicle] load_step_kg` and `[levelling]` through the real binary (issue 11 §2):
//! `simulate --json` prints the air added and vented and the balance, the CSV and
//! the plot carry the levelling valve, and every bad-input class exits 2, names the
//! key and its source, and writes nothing.

use std::path::Path;

use predicates::prelude::*;

mod common;
use common::{airspring, json_of, write};

/// A 20% load step (4.6 slug = 67.13 kg) on a flat road with the levelling valve on.
const LEVELLED: &str = "[vehicle]\nload_step_kg = 13.43\nload_step_time_s = 1.0\n\
     [terrain]\nkind = \"flat\"\n[run]\nduration_s = 10.0\n\
     [levelling]\nenabled = true\ndelay_s = 6.0\ndead_band_m = 0.01\n\
     supply_pressure_pa = 1e6\nsupply_diameter_m = 0.0003\nexhaust_diameter_m = 0.0005\n";

#[test]
fn simulate_json_csv_and_plot_show_the_levelling() {
    let dir = tempfile::tempdir().unwrap();
    let cfg = write(dir.path(), "level.toml", LEVELLED);
    let (csv, png) = (dir.path().join("run.csv"), dir.path().join("run.png"));
    let v = json_of(
        airspring()
            .args(["simulate", &cfg, "--json", "--out"])
            .arg(&csv)
            .arg("--plot")
            .arg(&png),
    );
    let added = v["air_added_kg"].as_f64().expect("air_added_kg");
    assert!(added > 0.0, "{v}");
    assert_eq!(v["air_vented_kg"].as_f64(), Some(0.0));
    assert!(v["air_balance_relative"].as_f64().unwrap() <= 1e-9);
    assert_eq!(v["levelling"], serde_json::Value::Bool(true));
    assert_eq!(v["event_counts"]["load_steps"].as_u64(), Some(1));
    assert!(v["event_counts"]["levelling"].as_u64().unwrap() >= 2);
    let text = std::fs::read_to_string(&csv).unwrap();
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    for column in [
        "spring_height_m",
        "levelling_valve_state",
        "levelling_flow_kg_s",
        "air_added_kg",
        "air_vented_kg",
    ] {
        assert!(header.contains(&column), "{column} not in {header:?}");
    }
    // The last row's air added is the report's.
    let last: Vec<f64> = text
        .lines()
        .last()
        .unwrap()
        .split(',')
        .map(|c| c.parse().unwrap())
        .collect();
    let i = header.iter().position(|c| *c == "air_added_kg").unwrap();
    assert!(
        (last[i] / added - 1.0).abs() < 1e-12,
        "{} vs {added}",
        last[i]
    );
    assert!(std::fs::metadata(&png).unwrap().len() > 1000);
}

#[test]
fn levelling_off_keeps_the_csv_of_today() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("run.csv");
    airspring()
        .args(["simulate", "--out"])
        .arg(&csv)
        .assert()
        .success();
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(!text.lines().next().unwrap().contains("levelling"));
}

/// Runs a bad config and checks: exit 2, the message names `needles` and the file,
/// no output file.
fn rejects(dir: &Path, name: &str, text: &str, needles: &[&str]) {
    let cfg = write(dir, name, text);
    let out = dir.join("out.csv");
    let plot = dir.join("out.png");
    let mut assert = airspring()
        .args(["simulate", &cfg, "--out"])
        .arg(&out)
        .arg("--plot")
        .arg(&plot)
        .assert()
        .code(2)
        .stderr(predicate::str::contains(name));
    for n in needles {
        assert = assert.stderr(predicate::str::contains(*n));
    }
    assert!(
        !out.exists() && !plot.exists(),
        "{name} left an output file"
    );
}

#[test]
fn bad_levelling_input_is_named_and_exits_2() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let with = |key: &str, value: &str| {
        LEVELLED.replace(&format!("{key} = "), &format!("{key} = {value} # was "))
    };
    rejects(
        d,
        "delay.toml",
        &with("delay_s", "-1.0"),
        &["levelling.delay_s", "-1"],
    );
    rejects(
        d,
        "band.toml",
        &with("dead_band_m", "-0.001"),
        &["levelling.dead_band_m", "-0.001"],
    );
    // No band: supply and exhaust would take turns for ever.
    rejects(
        d,
        "noband.toml",
        &with("dead_band_m", "0.0"),
        &["levelling.dead_band_m", "> 0"],
    );
    // A filter faster than 1 ms (and the run's step) is the deflection itself and
    // makes the run stiff (RK4 went non-finite at 1e-5 s).
    rejects(
        d,
        "filter.toml",
        &format!("{LEVELLED}height_filter_s = 1e-5\n"),
        &["levelling.height_filter_s", "stiff"],
    );
    // 2 bar absolute: below the loaded spring's static pressure (about 4 bar).
    rejects(
        d,
        "supply.toml",
        &with("supply_pressure_pa", "2e5"),
        &["levelling.supply_pressure_pa", "static pressure"],
    );
    rejects(
        d,
        "diameter.toml",
        &with("supply_diameter_m", "-0.001"),
        &["levelling.supply_diameter_m"],
    );
    rejects(
        d,
        "exhaust.toml",
        &with("exhaust_diameter_m", "-0.001"),
        &["levelling.exhaust_diameter_m"],
    );
    rejects(
        d,
        "mass.toml",
        &with("load_step_kg", "-70.0"),
        &["vehicle.load_step_kg", "> 0"],
    );
    rejects(
        d,
        "time.toml",
        &with("load_step_time_s", "-1.0"),
        &["vehicle.load_step_time_s"],
    );
    // The air network has no levelling valve: refused, named.
    rejects(
        d,
        "network.toml",
        &format!("{LEVELLED}[solver]\nflow_model = \"pipe\"\n[orifice]\ndead_band = 0.0\n"),
        &["levelling.enabled", "air network"],
    );
}

#[test]
fn impulse_refuses_a_load_step_and_levelling() {
    // A free decay with a load step in it gave a damping ratio of -0.011.
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("decay.csv");
    for (name, text, named) in [
        (
            "step.toml",
            "[vehicle]\nload_step_kg = 10\n",
            "vehicle.load_step_kg = 10",
        ),
        (
            "level.toml",
            "[levelling]\nenabled = true\n",
            "levelling.enabled = true",
        ),
    ] {
        let cfg = write(dir.path(), name, text);
        airspring()
            .args(["impulse", &cfg, "--out"])
            .arg(&out)
            .assert()
            .code(2)
            .stderr(predicate::str::contains(named).and(predicate::str::contains("free decay")));
        assert!(!out.exists(), "{name} wrote a decay");
    }
}
