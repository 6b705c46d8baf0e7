//! The real binary: defaults, JSON, files, and every class of bad input
//! (a clear message, exit code 2, nothing written).

use std::path::{Path, PathBuf};

use predicates::prelude::*;

mod common;
use common::{airspring, write};

const GOLDEN: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../airspring/tests/data/golden"
);

fn golden(name: &str) -> PathBuf {
    Path::new(GOLDEN).join(name)
}

fn json_of(args: &[&str]) -> serde_json::Value {
    let out = airspring()
        .args(args)
        .arg("--json")
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    serde_json::from_slice(&out).expect("one JSON object")
}

#[test]
fn default_run_prints_the_thesis_result() {
    airspring()
        .arg("simulate")
        .assert()
        .success()
        .stdout(predicate::str::contains("transmissibility"))
        .stdout(predicate::str::contains("1.18"));
}

#[test]
fn json_has_the_promised_keys_and_the_golden_value() {
    let input = golden("law2-orifice0.5in-omega6.input.dat");
    let v = json_of(&["simulate", input.to_str().unwrap(), "--law", "approach"]);
    for key in [
        "transmissibility",
        "transmissibility_maxmin",
        "sprung_response_hz",
        "tire_response_hz",
        "air_mass_drift_rel",
        "stroke_exceeded",
        "parameters",
    ] {
        assert!(v.get(key).is_some(), "missing {key}: {v}");
    }
    // shared/data/golden/law2-orifice0.5in-omega6.stdout.txt: TRANS_FINAL = 1.288637523722677
    let t = v["transmissibility"].as_f64().unwrap();
    assert!((t / 1.288637523722677 - 1.0).abs() < 1e-9, "{t}");
    assert!(v["air_mass_drift_rel"].as_f64().unwrap().abs() < 1e-13);
    assert_eq!(v["stroke_exceeded"], false);
}

#[test]
fn flags_change_the_thesis_input() {
    // The golden law-2 run is the thesis input with bo = 0.5 in and 6 rad/s.
    let input = golden("thesis-closed-omega4.input.dat");
    let v = json_of(&[
        "simulate",
        input.to_str().unwrap(),
        "--law",
        "approach",
        "--orifice-in",
        "0.5",
        "--omega",
        "6",
    ]);
    let t = v["transmissibility"].as_f64().unwrap();
    assert!((t / 1.288637523722677 - 1.0).abs() < 1e-9, "{t}");
}

#[test]
fn writes_csv_and_thesis_output() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("run.csv");
    let dat = dir.path().join("output.dat");
    airspring()
        .args([
            "simulate",
            "--out",
            csv.to_str().unwrap(),
            "--thesis-out",
            dat.to_str().unwrap(),
        ])
        .assert()
        .success();
    let text = std::fs::read_to_string(&csv).unwrap();
    let header = text.lines().next().unwrap();
    assert!(header.starts_with("t_s,sprung_displacement_m,"), "{header}");
    assert!(!text.contains("NaN"));
    assert_eq!(
        std::fs::read_to_string(&dat).unwrap(),
        std::fs::read_to_string(golden("thesis-closed-omega4.output.dat")).unwrap(),
        "the embedded default's output.dat is the golden closed run"
    );
}

#[test]
fn init_writes_a_config_that_simulate_reads() {
    let dir = tempfile::tempdir().unwrap();
    let cfg = dir.path().join("airspring.toml");
    airspring()
        .args(["init", cfg.to_str().unwrap()])
        .assert()
        .success();
    let text = std::fs::read_to_string(&cfg).unwrap();
    assert!(text.contains("sprung_mass_kg") && text.contains("# "));
    let v = json_of(&["simulate", cfg.to_str().unwrap()]);
    // The config is the thesis vehicle with the adaptive integrator (the TOML default):
    // same physics as the golden closed run (TRANS_FINAL 1.181785883513974) without the
    // thesis's step and lag, so within the 0.5% the two integrators agree to.
    assert_eq!(v["integrator"], "adaptive");
    assert!(
        (v["transmissibility"].as_f64().unwrap() / 1.181785883513974 - 1.0).abs() < 5e-3,
        "{v}"
    );
    // It does not overwrite without --force.
    airspring()
        .args(["init", cfg.to_str().unwrap()])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("--force"));
}

/// Runs a bad command and checks: exit 2, the message names `needles`, no output file.
fn rejects(args: &[&str], needles: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out.csv");
    let mut cmd = airspring();
    cmd.current_dir(dir.path())
        .args(args)
        .args(["--out", out.to_str().unwrap()]);
    let mut assert = cmd.assert().code(2);
    for n in needles {
        assert = assert.stderr(predicate::str::contains(*n));
    }
    assert!(!out.exists(), "{args:?} left an output file");
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        0,
        "{args:?} left files behind"
    );
}

#[test]
fn bad_input_is_named_and_exits_2() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    // An unknown key, named with its line.
    let f = write(d, "unknown.toml", "[vehicle]\nsprung_mass = 60.0\n");
    rejects(
        &["simulate", &f],
        &["sprung_mass", "line 2", "unknown.toml"],
    );
    // A bad value: a mass ≤ 0, named by key and value.
    let f = write(d, "mass.toml", "[vehicle]\nsprung_mass_kg = -3.0\n");
    rejects(&["simulate", &f], &["vehicle.sprung_mass_kg = -3", "> 0"]);
    // A volume ≤ 0, a step ≤ 0, γ ≤ 1, C outside (0, 1]: all named at once.
    let f = write(
        d,
        "many.toml",
        "[air_spring]\naccumulator_volume_m3 = 0.0\nheat_capacity_ratio = 0.9\n[run]\nstep_s = 0.0\n[orifice]\ndischarge_coefficient = 1.2\n",
    );
    rejects(
        &["simulate", &f],
        &[
            "air_spring.accumulator_volume_m3",
            "air_spring.heat_capacity_ratio",
            "run.step_s",
            "orifice.discharge_coefficient",
        ],
    );
    // Design height outside the stroke.
    let f = write(d, "height.toml", "[air_spring]\ndesign_height_m = 0.5\n");
    rejects(&["simulate", &f], &["air_spring.design_height_m", "stroke"]);
    // A wrong type.
    let f = write(d, "type.toml", "[terrain]\nomega_rad_s = \"fast\"\n");
    rejects(&["simulate", &f], &["omega_rad_s"]);
    // A thesis input with a bad number: line, field and text.
    let thesis = std::fs::read_to_string(golden("thesis-closed-omega4.input.dat")).unwrap();
    let f = write(
        d,
        "input.dat",
        &thesis.replacen("4.6       ms", "4.6x      ms", 1),
    );
    rejects(&["simulate", &f], &["line 8", "ms", "4.6x"]);
    // A truncated thesis input.
    let short: String = thesis.lines().take(20).map(|l| format!("{l}\n")).collect();
    let f = write(d, "short.dat", &short);
    rejects(&["simulate", &f], &["ends before"]);
    // Orifice ≥ upstream duct (β ≥ 1), from the flag.
    rejects(
        &["simulate", "--orifice-in", "1.0"],
        &["--orifice-in 1", "orifice.open_diameter_m", "β"],
    );
    // A negative frequency or diameter.
    rejects(&["simulate", "--omega", "-4"], &["--omega -4"]);
    rejects(
        &["simulate", "--orifice-in", "-0.5"],
        &["--orifice-in -0.5"],
    );
    // A volume law that shrinks with height, named by its own key.
    let f = write(d, "slope.toml", "[air_spring]\nvolume_slope_m2 = -0.005\n");
    rejects(&["simulate", &f], &["air_spring.volume_slope_m2"]);
    // An empty file.
    let f = write(d, "empty.dat", "");
    rejects(&["simulate", &f], &["empty"]);
    // One file for two outputs.
    rejects(&["simulate", "--thesis-out", "out.csv"], &["--thesis-out"]);
    // A missing file.
    rejects(&["simulate", "no-such-file.toml"], &["no-such-file.toml"]);
    // An unknown law (clap's own usage error, also exit 2).
    rejects(&["simulate", "--law", "sideways"], &["sideways"]);
}

#[test]
fn output_into_a_missing_folder_is_refused_before_running() {
    airspring()
        .args(["simulate", "--out", "/no/such/dir/run.csv"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("/no/such/dir"));
}

#[test]
fn a_step_too_coarse_for_the_tire_is_refused_before_running() {
    let dir = tempfile::tempdir().unwrap();
    // 0.1 s is far beyond what the 70 rad/s tire allows a fixed step (2π/(12·70) = 7.5 ms).
    let f = write(
        dir.path(),
        "coarse.toml",
        "[run]\nstep_s = 0.1\n[solver]\nintegrator = \"rk4\"\n",
    );
    rejects(&["simulate", &f], &["run.step_s = 0.1", "tire"]);
    rejects(
        &["simulate", "--omega", "1e300"],
        &["terrain.omega_rad_s", "20 steps a period"],
    );
}

#[test]
fn a_run_that_fails_names_time_and_quantity_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    // A 1 kg body barely loads the spring; 5 cm of terrain at 40 rad/s stretches it below
    // atmospheric pressure, where the thesis flow formula (gauge ratio r < 0) has no value.
    let f = write(
        dir.path(),
        "light.toml",
        "[vehicle]\nsprung_mass_kg = 1.0\n[orifice]\nopen_diameter_m = 0.0127\n\
         [terrain]\nomega_rad_s = 40.0\namplitude_m = 0.05\n[solver]\nintegrator = \"thesis\"\n",
    );
    let out = dir.path().join("run.csv");
    airspring()
        .args(["simulate", &f, "--out", out.to_str().unwrap()])
        .assert()
        .code(1)
        .stderr(predicate::str::contains("at t = "))
        .stderr(predicate::str::contains("below atmospheric"));
    assert!(!out.exists());
}

#[test]
fn leaving_the_stroke_is_reported() {
    let dir = tempfile::tempdir().unwrap();
    // 3 in of terrain at the closed spring's resonance throws the body past its stroke.
    let f = write(
        dir.path(),
        "big.toml",
        "[terrain]\nomega_rad_s = 10.0\namplitude_m = 0.0762\n",
    );
    let out = airspring()
        .args(["simulate", &f, "--json"])
        .assert()
        .success();
    let o = out.get_output();
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["stroke_exceeded"], true, "{v}");
    assert!(String::from_utf8_lossy(&o.stderr).contains("stroke"));
}

#[test]
fn help_explains_the_subcommands() {
    airspring()
        .arg("--help")
        .assert()
        .success()
        .stdout(predicate::str::contains("simulate"))
        .stdout(predicate::str::contains("init"));
    airspring()
        .args(["simulate", "--help"])
        .assert()
        .success()
        .stdout(predicate::str::contains("--orifice-in"))
        .stdout(predicate::str::contains("inches"));
}

#[test]
fn choosing_another_integrator_drops_the_thesis_lag() {
    // MODEL.md: the lag is thesis mode's; "every other mode uses the current pressure".
    let input = golden("thesis-closed-omega4.input.dat");
    let v = json_of(&["simulate", input.to_str().unwrap()]);
    assert_eq!(
        (v["integrator"].as_str(), v["pressure_lag"].as_bool()),
        (Some("thesis"), Some(true))
    );
    let v = json_of(&["simulate", input.to_str().unwrap(), "--integrator", "rk4"]);
    assert_eq!(
        (v["integrator"].as_str(), v["pressure_lag"].as_bool()),
        (Some("rk4"), Some(false))
    );
}

#[test]
fn a_run_shorter_than_the_settle_time_warns_that_the_thesis_measurement_sees_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let f = write(
        dir.path(),
        "short.toml",
        "[run]\nduration_s = 5.0\n[solver]\nintegrator = \"thesis\"\n",
    );
    airspring()
        .args(["simulate", &f])
        .assert()
        .success()
        .stderr(predicate::str::contains("settle"))
        .stderr(predicate::str::contains("sees no whole cycle"))
        .stderr(predicate::str::contains("T = 0"));
}
