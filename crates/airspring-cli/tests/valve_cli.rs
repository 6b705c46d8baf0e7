//! The valve on the real binary (issue 11 §2): a negative time constant exits 2
//! naming its key and writes nothing; an all-zero `[valve]` is the run without one
//! (the same numbers, thesis and adaptive integrators); a run with a valve records
//! the command and the opening in their own columns.

use std::fs;

use predicates::prelude::*;
use serde_json::Value;
use tempfile::TempDir;

mod common;
use common::airspring;

fn config(dir: &TempDir, name: &str, text: &str) -> String {
    let path = dir.path().join(name);
    fs::write(&path, text).unwrap();
    path.to_str().unwrap().to_string()
}

#[test]
fn a_negative_valve_time_constant_exits_2_naming_it() {
    let dir = TempDir::new().unwrap();
    for key in [
        "opening_time_constant_s",
        "closing_time_constant_s",
        "delay_s",
    ] {
        let cfg = config(&dir, "bad.toml", &format!("[valve]\n{key} = -0.01\n"));
        let out = dir.path().join("run.csv");
        airspring()
            .args(["simulate", &cfg, "--out", out.to_str().unwrap()])
            .assert()
            .code(2)
            .stderr(
                predicate::str::contains(format!("valve.{key}"))
                    .and(predicate::str::contains("-0.01")),
            );
        assert!(!out.exists(), "nothing written for {key}");
    }
}

#[test]
fn an_all_zero_valve_is_no_valve_and_a_valve_is_recorded() {
    let dir = TempDir::new().unwrap();
    let zero = config(
        &dir,
        "zero.toml",
        "[control]\nlaw = \"approach\"\n[orifice]\nopen_diameter_m = 0.0127\n[valve]\ndelay_s = 0\nopening_time_constant_s = 0\nclosing_time_constant_s = 0\narea_rate_limit_m2_s = 0\n",
    );
    let none = config(
        &dir,
        "none.toml",
        "[control]\nlaw = \"approach\"\n[orifice]\nopen_diameter_m = 0.0127\n",
    );
    for integrator in ["thesis", "adaptive"] {
        let t = |cfg: &str| -> Value {
            let out = airspring()
                .args(["simulate", cfg, "--integrator", integrator, "--json"])
                .output()
                .unwrap();
            assert!(out.status.success());
            let v: Value = serde_json::from_slice(&out.stdout).unwrap();
            v["transmissibility"].clone()
        };
        assert_eq!(t(&zero), t(&none), "{integrator}");
    }
    let slow = config(
        &dir,
        "slow.toml",
        "[control]\nlaw = \"approach\"\n[orifice]\nopen_diameter_m = 0.0127\n[valve]\ndelay_s = 0.02\nopening_time_constant_s = 0.05\nclosing_time_constant_s = 0.05\n",
    );
    let csv = dir.path().join("run.csv");
    airspring()
        .args(["simulate", &slow, "--out", csv.to_str().unwrap()])
        .assert()
        .success();
    let text = fs::read_to_string(&csv).unwrap();
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    let col = |n: &str| header.iter().position(|h| *h == n).unwrap();
    let (open, cmd) = (col("orifice_diameter_m"), col("orifice_command_diameter_m"));
    let rows: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
        .collect();
    // The valve lags the command: some rows have the command at 0 with the valve
    // still open, and the opening takes values between 0 and open (first order).
    assert!(rows.iter().any(|r| r[cmd] == 0.0 && r[open] > 1e-4));
    assert!(rows
        .iter()
        .any(|r| r[open] > 1e-4 && r[open] < 0.0127 * 0.99));
    assert!(rows.iter().all(|r| r[cmd] == 0.0 || r[cmd] == 0.0127));
}
