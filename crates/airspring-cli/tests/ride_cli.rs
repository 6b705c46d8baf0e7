//! The real binary on roads: the issue's examples as written (flags, JSON keys,
//! CSV columns), and every bad-input class of issue 9 (exit 2, the value named,
//! nothing written).

use std::f64::consts::TAU;

use predicates::prelude::*;

mod common;
use common::{airspring, json_of};

/// Runs one command line (words split on whitespace) in `dir`; it must succeed.
fn ok_in(dir: &std::path::Path, line: &str) {
    airspring()
        .current_dir(dir)
        .args(line.split_whitespace())
        .assert()
        .success();
}

#[test]
fn road_writes_the_road_as_the_tire_sees_it_and_one_seed_is_one_road() {
    let dir = tempfile::tempdir().unwrap();
    let write = |name: &str, seed: &str| {
        airspring()
            .current_dir(dir.path())
            .args(["road", "iso8608:C", "--speed", "20", "--distance", "200"])
            .args(["--seed", seed, "--out", name])
            .assert()
            .success();
        std::fs::read_to_string(dir.path().join(name)).unwrap()
    };
    let a = write("a.csv", "1");
    // Both tracks (issue 21): the left is the single-track road of the seed.
    assert!(
        a.starts_with(
            "time_s,distance_m,left_height_m,right_height_m,left_velocity_m_s,right_velocity_m_s\n"
        ),
        "{}",
        &a[..100]
    );
    assert_eq!(a, write("b.csv", "1"));
    assert_ne!(a, write("c.csv", "2"));
    // Distance is speed × time; rows every 0.01 m.
    let row: Vec<f64> = a
        .lines()
        .nth(101)
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    assert!(
        (row[0] - 0.05).abs() < 1e-12 && (row[1] - 1.0).abs() < 1e-9,
        "{row:?}"
    );
}

#[test]
fn ride_json_has_the_issues_keys_and_the_table_one_row_per_configuration() {
    let v = json_of(airspring().args([
        "ride",
        "--road",
        "iso8608:C",
        "--speed",
        "20",
        "--distance",
        "400",
        "--json",
    ]));
    for key in [
        "body_accel_rms_m_s2",
        "body_accel_wk_rms_m_s2",
        "vdv_wk_m_s1_75",
        "crest_factor",
        "travel_rms_m",
        "travel_min_m",
        "travel_max_m",
        "tire_force_dynamic_rms_n",
        "tire_load_ratio_rms",
        "liftoff_fraction",
        "duration_s",
        "rhs_evaluations",
        "events",
    ] {
        assert!(
            v.get(key).is_some_and(|x| !x.is_null()),
            "{key} missing in {v}"
        );
    }
    // 400 m at 20 m/s.
    assert!((v["duration_s"].as_f64().unwrap() - 20.0).abs() < 1e-9);
    airspring()
        .args([
            "ride",
            "--road",
            "iso8608:C",
            "--speed",
            "20",
            "--distance",
            "400",
        ])
        .args(["--config", "closed", "--config", "law2"])
        .assert()
        .success()
        .stdout(predicate::str::contains("closed").and(predicate::str::contains("law2")));
}

#[test]
fn ride_writes_metrics_and_plots_and_sweeps_speed() {
    let dir = tempfile::tempdir().unwrap();
    ok_in(
        dir.path(),
        "ride --road bump:height=0.05,length=0.5 --speed 10 --distance 20 \
         --config closed --config law2 --out m.csv --plot plots",
    );
    let csv = std::fs::read_to_string(dir.path().join("m.csv")).unwrap();
    assert!(csv.starts_with(
        "configuration,speed_m_s,body_accel_rms_m_s2,body_accel_wk_rms_m_s2,vdv_wk_m_s1_75"
    ));
    assert_eq!(csv.lines().count(), 3);
    for f in [
        "accel_psd.png",
        "travel_histogram.png",
        "tire_load_histogram.png",
        "time_history.png",
    ] {
        assert!(dir.path().join("plots").join(f).is_file(), "{f}");
    }
    ok_in(
        dir.path(),
        "ride --road iso8608:D --speeds 5:30:6 --distance 200 \
         --config closed --config law2 --out s.csv --plot sp",
    );
    let s = std::fs::read_to_string(dir.path().join("s.csv")).unwrap();
    assert_eq!(s.lines().count(), 1 + 12);
    assert!(dir.path().join("sp/comfort_vs_speed.png").is_file());
}

#[test]
fn comfort_of_a_measured_sine_is_its_wk_weighted_rms() {
    // 8 Hz at 2 kHz, amplitude 1 m/s²: a_w = |Wk(8 Hz)|/√2 = 1.036/√2 (ISO 2631-1
    // table), within the table's rounding and the filter's 0.35%.
    let dir = tempfile::tempdir().unwrap();
    let mut text = String::from("time_s,seat_m_s2,other_m_s2\n");
    for i in 0..(30 * 2000) {
        let t = i as f64 / 2000.0;
        text.push_str(&format!("{t},{},0\n", (TAU * 8.0 * t).sin()));
    }
    std::fs::write(dir.path().join("rec.csv"), text).unwrap();
    let v = json_of(airspring().current_dir(dir.path()).args([
        "comfort",
        "rec.csv",
        "--column",
        "seat_m_s2",
        "--json",
        "--settle",
        "10",
    ]));
    let aw = v["body_accel_wk_rms_m_s2"].as_f64().unwrap();
    assert!((aw / (1.036 / 2f64.sqrt()) - 1.0).abs() < 0.01, "{aw}");
    // Two _m_s2 columns and no --column: ambiguous, named.
    airspring()
        .current_dir(dir.path())
        .args(["comfort", "rec.csv"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("--column"));
}

#[test]
fn simulate_takes_a_road_and_reports_no_transmissibility_on_it() {
    let v = json_of(
        airspring()
            .args([
                "simulate",
                "--road",
                "bump:height=0.05,length=0.5",
                "--speed",
                "10",
            ])
            .args(["--distance", "20", "--integrator", "adaptive", "--json"]),
    );
    assert!(v["transmissibility"].is_null(), "{v}");
    assert_eq!(v["terrain"], "bump");
}

/// Runs `args` in a fresh folder: exit 2, stderr contains each of `says`, and the
/// folder is still empty but for `keep`.
fn refused(args: &[&str], says: &[&str], keep: &[(&str, &str)]) {
    let dir = tempfile::tempdir().unwrap();
    for (name, text) in keep {
        std::fs::write(dir.path().join(name), text).unwrap();
    }
    let assert = airspring()
        .current_dir(dir.path())
        .args(args)
        .assert()
        .code(2);
    let err = String::from_utf8_lossy(&assert.get_output().stderr).to_string();
    for s in says {
        assert!(err.contains(s), "{args:?}: `{s}` not in {err}");
    }
    let left: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
        .filter(|n| !keep.iter().any(|(k, _)| k == n))
        .collect();
    assert!(left.is_empty(), "{args:?} wrote {left:?}");
}

#[test]
fn every_bad_road_input_is_named_exits_2_and_writes_nothing() {
    let ride = |road: &str| {
        vec![
            "ride".to_string(),
            "--road".to_string(),
            road.to_string(),
            "--speed".to_string(),
            "20".to_string(),
            "--distance".to_string(),
            "100".to_string(),
            "--out".to_string(),
            "m.csv".to_string(),
            "--plot".to_string(),
            "plots".to_string(),
        ]
    };
    let strs = |v: &[String]| {
        v.iter()
            .map(String::as_str)
            .collect::<Vec<_>>()
            .join("\u{1}")
    };
    let run = |v: Vec<String>, says: &[&str], keep: &[(&str, &str)]| {
        let joined = strs(&v);
        let args: Vec<&str> = joined.split('\u{1}').collect();
        refused(&args, says, keep);
    };
    run(
        ride("iso8608:Z"),
        &["iso8608:Z", "unknown road class `Z`"],
        &[],
    );
    let mut neg = ride("iso8608:C");
    neg[4] = "-20".into();
    run(neg, &["--speed -20", "> 0"], &[]);
    let mut len = ride("iso8608:C");
    len[6] = "-100".into();
    run(len, &["--distance -100", "> 0"], &[]);
    let mut band = ride("iso8608:C");
    band.extend(["--band".into(), "2.83:0.011".into()]);
    run(band, &["--band 2.83:0.011", "n1 < n2"], &[]);
    run(
        ride("profile:p.csv"),
        &["p.csv", "row 3", "distance must increase"],
        &[("p.csv", "distance_m,height_m\n0,0\n1,0.01\n0.5,0\n")],
    );
    let mut nan = ride("iso8608:C");
    nan[4] = "nan".into();
    run(nan, &["--speed NaN"], &[]);
    run(
        ride("chirp:f1=20,f2=0.5,duration=60"),
        &[
            "terrain.end_frequency_hz = 0.5",
            "above terrain.start_frequency_hz = 20",
        ],
        &[],
    );
    refused(
        &["comfort", "rec.csv", "--column", "seat_m_s2", "--json"],
        &["rec.csv", "missing column `seat_m_s2`", "time_s,accel_m_s2"],
        &[("rec.csv", "time_s,accel_m_s2\n0,1\n0.001,2\n")],
    );
    refused(
        &[
            "road",
            "iso8608:C",
            "--speed",
            "20",
            "--distance",
            "100",
            "--band",
            "1:1",
            "--out",
            "r.csv",
        ],
        &["--band 1:1"],
        &[],
    );
    refused(
        &["road", "chirp:f1=5,f2=5", "--out", "r.csv"],
        &["terrain.end_frequency_hz = 5"],
        &[],
    );
    // The same through a config: the key and the file named.
    refused(
        &["ride", "c.toml", "--distance", "100", "--out", "m.csv"],
        &["c.toml", "terrain.speed_m_s = -3"],
        &[(
            "c.toml",
            "[terrain]\nkind = \"iso8608\"\nspeed_m_s = -3.0\n",
        )],
    );
}

#[test]
fn ride_response_writes_h1_and_coherence_and_refuses_a_ride_too_short() {
    // A chirp on the closed spring at 1 mm (linear): the CSV's columns as
    // io::ride_csv names them, gain near the static 1 at the lowest excited
    // frequencies (a quasi-static body follows the road), coherence in [0, 1].
    let dir = tempfile::tempdir().unwrap();
    ok_in(
        dir.path(),
        "ride --road chirp:f1=0.5,f2=20,duration=60,log --config closed --response r.csv --plot p",
    );
    let text = std::fs::read_to_string(dir.path().join("r.csv")).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        airspring::io::ride_csv::RESPONSE_COLUMNS.join(",")
    );
    let rows: Vec<Vec<String>> = lines
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect();
    assert!(rows.len() > 100, "{} rows", rows.len());
    let num = |r: &Vec<String>, i: usize| r[i].parse::<f64>().unwrap();
    for r in &rows {
        assert_eq!(r[0], "closed");
        assert!(num(r, 2) > 0.0 && num(r, 2) <= 25.0);
        for i in [5, 8] {
            assert!((0.0..=1.0).contains(&num(r, i)), "coherence {}", r[i]);
        }
    }
    // 0.6–0.7 Hz (inside the chirp, well below the ≈1.6 Hz resonance): the linear
    // theory's |x_s/z| is 1.2–1.3 there (LinearQuarterCar); a loose check that the
    // columns are gains, not dB or phases — the physics is pinned in tests/roads.rs.
    let low = rows
        .iter()
        .find(|r| num(r, 2) >= 0.6 && num(r, 5) > 0.9)
        .expect("a coherent row near 0.6 Hz");
    assert!((0.9..1.6).contains(&num(low, 3)), "{low:?}");
    assert!(dir.path().join("p/response.png").exists());

    // Too short after the settle time: exit 2, the flag named, nothing written.
    airspring()
        .current_dir(dir.path())
        .args([
            "ride",
            "--road",
            "bump:height=0.05,length=0.5",
            "--speed",
            "10",
        ])
        .args(["--distance", "5", "--response", "short.csv"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("--response"));
    assert!(!dir.path().join("short.csv").exists());
}

#[test]
fn a_random_road_from_a_config_lasts_its_length_over_its_speed() {
    // MODEL.md "Road inputs": a road run lasts distance / speed, as `ride` takes it;
    // the summary line names the road, not a driving frequency.
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("road.toml"),
        "[terrain]\nkind = \"iso8608\"\nroad_class = \"C\"\nspeed_m_s = 20.0\nlength_m = 400.0\n",
    )
    .unwrap();
    let v = json_of(
        airspring()
            .current_dir(dir.path())
            .args(["simulate", "road.toml", "--json"]),
    );
    assert_eq!(v["parameters"]["run"]["duration_s"].as_f64(), Some(20.0));
    assert!(
        (v["end_time_s"].as_f64().unwrap() - 20.0).abs() < 1e-9,
        "{v}"
    );
    airspring()
        .current_dir(dir.path())
        .args(["simulate", "road.toml"])
        .assert()
        .success()
        .stdout(predicate::str::contains(
            "iso8608 road at 20 m/s for 20 s (400 m)",
        ));
}

/// On a rough road the thesis's bilateral tire pulls on the road part of the time
/// (a real tire would lift off): the table names it "tire pulls", stderr says
/// what it is and points to the unilateral tire; with that tire the column is the
/// lift-off, and no such warning is given.
#[test]
fn a_bilateral_tire_pulls_where_a_unilateral_one_lifts_and_the_output_says_so() {
    let line = "ride --road iso8608:D --speed 25 --distance 300 --seed 1";
    let o = airspring().args(line.split_whitespace()).assert().success();
    let o = o.get_output();
    let stdout = String::from_utf8_lossy(&o.stdout);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(stdout.contains("tire pulls"), "{stdout}");
    assert!(!stdout.contains("lift-off "), "{stdout}");
    assert!(
        stderr.contains("the bilateral tire pulls on the road")
            && stderr.contains("--tire-contact unilateral"),
        "{stderr}"
    );
    let v = json_of(airspring().args(line.split_whitespace()).arg("--json"));
    assert!(v["liftoff_fraction"].as_f64().unwrap() > 0.0, "{v}");
    let o = airspring()
        .args(line.split_whitespace())
        .args(["--tire-contact", "unilateral"])
        .assert()
        .success();
    let o = o.get_output();
    assert!(String::from_utf8_lossy(&o.stdout).contains("lift-off"));
    assert!(!String::from_utf8_lossy(&o.stderr).contains("pulls on the road"));
}

/// `ride --json` without `--distance` gives the distance it rode (the iso8608
/// road's length at its speed), not null; a chirp, an input in time, has none.
#[test]
fn ride_json_gives_the_distance_ridden_when_none_was_given() {
    let v = json_of(airspring().args(["ride", "--road", "iso8608:C", "--speed", "20", "--json"]));
    let d = v["distance_m"].as_f64().unwrap_or_else(|| panic!("{v}"));
    let t = v["duration_s"].as_f64().unwrap();
    assert!((d - 20.0 * t).abs() < 1e-9 * d, "{v}");
    // The default iso8608 road is 2 km long.
    assert!((d - 2000.0).abs() < 1.0, "{v}");
    let v =
        json_of(airspring().args(["ride", "--road", "chirp:f1=0.5,f2=5,duration=20", "--json"]));
    assert!(v["distance_m"].is_null(), "{v}");
}
