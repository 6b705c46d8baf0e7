//! `airspring sweep --continuation up|down|both` on the real binary: the curves of
//! each direction, the hysteresis bands in the summary, bad input.

use predicates::prelude::*;

mod common;
use common::airspring;

#[test]
fn both_directions_name_their_curves_and_report_law_1s_hysteresis_band() {
    let dir = tempfile::tempdir().unwrap();
    let (csv, plot) = (dir.path().join("b.csv"), dir.path().join("b.svg"));
    airspring()
        .args(["sweep", "--config", "law1", "--config", "closed"])
        .args([
            "--from",
            "12",
            "--to",
            "15",
            "--points",
            "7",
            "--continuation",
            "both",
        ])
        .arg("--out")
        .arg(&csv)
        .arg("--plot")
        .arg(&plot)
        .assert()
        .success()
        // Law 1's period-1 and half-frequency responses coexist below 14 rad/s
        // (tests/orbits.rs: its period doubling at 13.46 rad/s); the closed
        // spring's response is unique.
        .stdout(
            predicate::str::contains("law1: hysteresis band 12.0000–")
                .and(predicate::str::contains("closed: up- and down-sweep agree")),
        );
    let text = std::fs::read_to_string(&csv).unwrap();
    for label in ["law1-up,", "law1-down,", "closed-up,", "closed-down,"] {
        assert_eq!(text.matches(label).count(), 7, "{label}: {text}");
    }
    let svg = std::fs::read_to_string(&plot).unwrap();
    assert!(svg.contains("up and down differ (hysteresis)"));
}

#[test]
fn continuation_needs_the_adaptive_integrator_and_a_known_direction() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("b.csv");
    for (extra, named) in [
        (
            ["--continuation", "up", "--integrator", "thesis"],
            "--continuation up",
        ),
        (
            ["--continuation", "sideways", "--integrator", "adaptive"],
            "sideways",
        ),
    ] {
        airspring()
            .args(["sweep", "--from", "4", "--to", "8", "--points", "3"])
            .args(extra)
            .arg("--out")
            .arg(&csv)
            .assert()
            .code(2)
            .stderr(predicate::str::contains(named));
        assert!(!csv.exists());
    }
}

#[test]
fn continuation_refuses_levelling_and_a_load_step_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("sweep.csv");
    for (config, named) in [
        ("[levelling]\nenabled = true\n", "levelling.enabled = true"),
        (
            "[vehicle]\nload_step_kg = 10\n",
            "vehicle.load_step_kg = 10",
        ),
    ] {
        let path = dir.path().join("changing.toml");
        std::fs::write(&path, config).unwrap();
        airspring()
            .arg("sweep")
            .arg(&path)
            .args(["--from", "4", "--to", "8", "--points", "3"])
            .args(["--continuation", "up", "--out"])
            .arg(&out)
            .assert()
            .code(2)
            .stderr(
                predicates::str::contains(named).and(predicates::str::contains("--continuation")),
            );
        assert!(!out.exists(), "{config} wrote a sweep");
    }
}
