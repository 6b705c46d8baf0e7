//! `airspring orbits` on the real binary: the JSON's shape, law 1's period
//! doubling and its half-frequency branch, the plot, bad input (exit 2, the flag
//! named, nothing written).

use predicates::prelude::*;
use serde_json::Value;

mod common;
use common::airspring;

const LAW1: [&str; 9] = [
    "orbits", "--law", "position", "--from", "12", "--to", "14.4", "--points", "7",
];

#[test]
fn json_has_branches_and_bifurcations_and_law_1_doubles_its_period() {
    let out = airspring().args(LAW1).arg("--json").assert().success();
    let v: Value = serde_json::from_slice(&out.get_output().stdout).unwrap();
    let mut top: Vec<&String> = v.as_object().unwrap().keys().collect();
    top.sort();
    assert_eq!(top, ["bifurcations", "branches"]);
    let branches = v["branches"].as_array().unwrap();
    assert_eq!(branches[0]["period_multiple"], 1);
    let first = &branches[0]["points"][0];
    for key in [
        "omega_rad_s",
        "period_s",
        "transmissibility",
        "sprung_amplitude_m",
        "multipliers",
        "stable",
    ] {
        assert!(first.get(key).is_some(), "{key} missing: {first}");
    }
    // The period-1 orbit at ω: its period is 2π/ω.
    let w = first["omega_rad_s"].as_f64().unwrap();
    let t = first["period_s"].as_f64().unwrap();
    assert!((t - std::f64::consts::TAU / w).abs() < 1e-12);
    let bifs = v["bifurcations"].as_array().unwrap();
    for b in bifs {
        let mut keys: Vec<&String> = b.as_object().unwrap().keys().collect();
        keys.sort();
        assert_eq!(keys, ["kind", "multiplier", "omega_rad_s"]);
        assert!(["period-doubling", "fold"].contains(&b["kind"].as_str().unwrap()));
    }
    // Law 1's period-1 orbit doubles between 13.2 and 13.6 rad/s (tests/orbits.rs
    // checks it against the brute-force sweep), and the doubled branch is there.
    let pd = bifs
        .iter()
        .find(|b| b["kind"] == "period-doubling")
        .expect("a period doubling");
    let w_pd = pd["omega_rad_s"].as_f64().unwrap();
    assert!((13.2..13.6).contains(&w_pd), "{pd}");
    assert!(pd["multiplier"].as_f64().unwrap() < -1.0);
    assert!(branches.iter().any(|b| b["period_multiple"] == 2));
}

#[test]
fn table_and_plot() {
    let dir = tempfile::tempdir().unwrap();
    let plot = dir.path().join("orbits.svg");
    airspring()
        .args(LAW1)
        .arg("--plot")
        .arg(&plot)
        .assert()
        .success()
        .stdout(predicate::str::contains("period-doubling at ω = 13.4"));
    let svg = std::fs::read_to_string(&plot).unwrap();
    assert!(svg.contains("<svg") && svg.contains("unstable"));
}

#[test]
fn bad_input_exits_2_naming_the_flag_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let plot = dir.path().join("p.png");
    let bump = dir.path().join("bump.toml");
    std::fs::write(&bump, "[terrain]\nkind = \"bump\"\n").unwrap();
    let cases: Vec<(Vec<String>, &str)> = vec![
        (vec!["--from", "5", "--to", "5", "--points", "3"], "--to 5"),
        (vec!["--from", "6", "--to", "5", "--points", "3"], "--to 5"),
        (
            vec!["--from", "0", "--to", "5", "--points", "3"],
            "--from 0",
        ),
        (
            vec!["--from", "4", "--to", "5", "--points", "0"],
            "--points 0",
        ),
        (
            vec!["--from", "4", "--to", "5", "--points", "100001"],
            "--points 100001",
        ),
        (
            vec![
                "--from",
                "4",
                "--to",
                "5",
                "--points",
                "3",
                "--road",
                "bump:height=0.05,length=0.5",
            ],
            "--road bump",
        ),
    ]
    .into_iter()
    .map(|(a, m)| (a.into_iter().map(String::from).collect(), m))
    .collect();
    for (args, named) in cases {
        airspring()
            .arg("orbits")
            .args(&args)
            .arg("--plot")
            .arg(&plot)
            .assert()
            .code(2)
            .stderr(predicate::str::contains(named));
        assert!(!plot.exists(), "{args:?} wrote a plot");
    }
    airspring()
        .arg("orbits")
        .arg(&bump)
        .args(["--from", "4", "--to", "5", "--points", "3", "--plot"])
        .arg(&plot)
        .assert()
        .code(2)
        .stderr(
            predicate::str::contains("terrain.kind = bump")
                .and(predicate::str::contains("periodic")),
        );
    assert!(!plot.exists());
    // Levelling and a load step make the system non-periodic in time (the air
    // supplied, the mass changed at one instant): no orbit to shoot.
    for (config, named) in [
        ("[levelling]\nenabled = true\n", "levelling.enabled = true"),
        (
            "[vehicle]\nload_step_kg = 10\n",
            "vehicle.load_step_kg = 10",
        ),
    ] {
        let path = dir.path().join("aperiodic.toml");
        std::fs::write(&path, config).unwrap();
        airspring()
            .arg("orbits")
            .arg(&path)
            .args([
                "--law", "position", "--from", "8", "--to", "9", "--points", "2",
            ])
            .arg("--plot")
            .arg(&plot)
            .assert()
            .code(2)
            .stderr(predicate::str::contains(named).and(predicate::str::contains("time-periodic")));
        assert!(!plot.exists(), "{config} wrote a plot");
    }
}

/// Issue 18 item 12: a still sine has no orbit to measure: refused before any run as
/// `simulate` refuses it (exit 2, the key named), not a Newton that fails.
#[test]
fn a_still_sine_is_refused_as_sweep_refuses_it() {
    let dir = tempfile::tempdir().unwrap();
    let plot = dir.path().join("p.png");
    airspring()
        .args([
            "orbits",
            "--road",
            "sine:amplitude=0",
            "--from",
            "5",
            "--to",
            "10",
        ])
        .args(["--points", "3", "--plot"])
        .arg(&plot)
        .assert()
        .code(2)
        .stderr(predicate::str::contains("terrain.amplitude_m = 0"));
    assert!(!plot.exists());
    airspring()
        .args(["simulate", "--road", "sine:amplitude=0"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("terrain.amplitude_m = 0"));
}
