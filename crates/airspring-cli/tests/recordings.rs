//! A run's own CSV reads as a recording (issue 8, item 13) and the impulse CSV's
//! first row is a real evaluation with absolute pressures named so (item 16),
//! through the real binary.

use std::path::Path;

use assert_cmd::Command;
use serde_json::Value;

fn airspring(dir: &Path) -> Command {
    let mut c = Command::cargo_bin("airspring").unwrap();
    c.current_dir(dir);
    c
}

fn json(dir: &Path, args: &[&str]) -> Value {
    let out = airspring(dir).args(args).arg("--json").output().unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

fn num(v: &Value, key: &str) -> f64 {
    v[key].as_f64().unwrap_or_else(|| panic!("{key} in {v}"))
}

#[test]
fn simulate_then_measure_gives_the_runs_transmissibility() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();

    // Every step recorded (an output interval of half the 0.0002 s step): `measure`
    // sees exactly the samples the run's own measurement saw, written with the
    // shortest round-trip decimal form, so the two agree to rounding (observed 0).
    std::fs::write(
        d.join("every-step.toml"),
        "[run]\noutput_interval_s = 0.0001\n[solver]\nintegrator = \"thesis\"\n",
    )
    .unwrap();
    let run = json(d, &["simulate", "every-step.toml", "--out", "every.csv"]);
    let rec = json(d, &["measure", "every.csv"]);
    for key in ["transmissibility", "transmissibility_maxmin"] {
        let (a, b) = (num(&run, key), num(&rec, key));
        assert!((a / b - 1.0).abs() < 1e-12, "{key}: run {a}, recording {b}");
    }
    // The closed spring at 4 rad/s: the golden run's T (thesis-closed-omega4).
    assert!((num(&rec, "transmissibility") - 1.18).abs() < 0.01, "{rec}");

    // The default output interval, 0.01 s: the recording samples each sine every
    // ω·Δt = 0.04 rad, so its extremes are low by at most 1 − cos(0.02) = 2e-4 each
    // and the amplitude ratio is off by at most twice that (4e-4; observed 1.3e-5).
    let run = json(d, &["simulate", "--out", "run.csv"]);
    let rec = json(d, &["measure", "run.csv"]);
    let (a, b) = (
        num(&run, "transmissibility_maxmin"),
        num(&rec, "transmissibility_maxmin"),
    );
    assert!(
        (a / b - 1.0).abs() < 4e-4,
        "max/min: run {a}, recording {b}"
    );
    let (a, b) = (num(&run, "transmissibility"), num(&rec, "transmissibility"));
    assert!(
        (a / b - 1.0).abs() < 4e-4,
        "thesis T: run {a}, recording {b}"
    );
}

#[test]
fn impulse_then_impulse_recording_gives_the_same_free_response() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let sim = json(d, &["impulse", "--out", "free.csv"]);
    let rec = json(d, &["impulse", "--recording", "free.csv"]);
    // The CSV has every step (the simulated analysis's own samples), at full precision.
    for key in ["damped_frequency_rad_s", "damping_ratio"] {
        let (a, b) = (num(&sim["measured"], key), num(&rec["measured"], key));
        assert!((a / b - 1.0).abs() < 1e-12, "{key}: {a} vs {b}");
    }
}

#[test]
fn the_impulse_csv_starts_with_the_evaluated_initial_instant() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    airspring(d)
        .args(["impulse", "--out", "free.csv"])
        .assert()
        .success();
    let text = std::fs::read_to_string(d.join("free.csv")).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| {
        header
            .iter()
            .position(|h| *h == name)
            .unwrap_or_else(|| panic!("no {name} in {header:?}"))
    };
    let row = |l: &str| -> Vec<f64> { l.split(',').map(|c| c.parse().unwrap()).collect() };
    let (r0, r1) = (row(lines.next().unwrap()), row(lines.next().unwrap()));
    assert_eq!(r0[col("t_s")], 0.0);
    // Absolute pressures, named so; no `_pa` column without `_abs`.
    assert!(!header.contains(&"spring_pressure_pa"), "{header:?}");
    for name in [
        "spring_pressure_abs_pa",
        "accumulator_pressure_abs_pa",
        "spring_height_m",
    ] {
        let (a, b) = (r0[col(name)], r1[col(name)]);
        // One 0.0002 s step later the state has barely moved: the first row is the
        // evaluation at t = 0, not a placeholder 0.
        assert!(
            a > 0.0 && (a / b - 1.0).abs() < 1e-3,
            "{name}: {a} then {b}"
        );
    }
    // Above the 101 kPa atmosphere: absolute, not gauge.
    assert!(r0[col("spring_pressure_abs_pa")] > 1.5e5);
    // The design height of the thesis input, dh = 10.5 in, at equilibrium.
    assert!((r0[col("spring_height_m")] - 10.5 * 0.0254).abs() < 1e-12);
    // At equilibrium with v_s = 0.1 m/s only the spring's damping acts on the body:
    // a_s = −c_s v_s / m_s = −0.1 × 11 / 4.6 (thesis cs = 11 lbf·s/ft, ms = 4.6 slug;
    // lbf·s/ft per slug is 1/s).
    let a_s = r0[col("sprung_acceleration_m_s2")];
    assert!(
        (a_s / (-0.1 * 11.0 / 4.6) - 1.0).abs() < 1e-9,
        "a_s = {a_s}"
    );
}
