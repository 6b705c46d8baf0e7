//! No inf, NaN or null in any output (issue 18, items 7, 13 and 14): the issue's
//! reproducers through the real binary. A road, a ride or a recording beyond its
//! physical bounds is refused (exit 2) naming the SPEC setting as typed or the CSV
//! column and line, before anything is written.

use predicates::prelude::*;

mod common;
use common::{airspring, json_of, write};

/// Runs `args` in `dir`: exit 2, stderr holding every one of `says`, nothing on
/// stdout and no `out.csv` written.
fn refused(dir: &std::path::Path, args: &[&str], says: &[&str]) {
    let out = airspring()
        .current_dir(dir)
        .args(args)
        .args(["--out", "out.csv"])
        .assert()
        .code(2)
        .stdout("")
        .get_output()
        .clone();
    let err = String::from_utf8_lossy(&out.stderr);
    for s in says {
        assert!(err.contains(s), "{args:?}: {s:?} not in {err}");
    }
    assert!(!dir.join("out.csv").exists(), "{args:?} wrote out.csv");
}

#[test]
fn roads_beyond_their_physical_range_are_refused_naming_the_setting() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    for (args, says) in [
        (
            &["road", "chirp:amplitude=1e308,duration=10"][..],
            &["amplitude=1e308 of the SPEC", "±10 m"][..],
        ),
        (
            &["road", "chirp:amplitude=1,f1=0.5,f2=1e308,duration=10"],
            &["f2=1e308 of the SPEC", "1000] Hz"],
        ),
        (
            &[
                "road",
                "sine:amplitude=1e306,omega=1000",
                "--distance",
                "10",
            ],
            &["amplitude=1e306 of the SPEC"],
        ),
        (
            &["road", "bump:height=1e307,length=0.001"],
            &["height=1e307 of the SPEC"],
        ),
        // Within the height bound, a flank of slope π·1/0.001 = 3142.
        (
            &["road", "bump:height=1,length=0.001"],
            &["terrain.bump_length_m", "3.142e3"],
        ),
        (
            &["road", "iso8608:gd=1e300", "--distance", "10"],
            &["gd=1e300 of the SPEC", "class H"],
        ),
        (
            &["road", "iso8608:C,w=4,band=1e-6:2", "--distance", "10"],
            &["w=4 of the SPEC", "rms height"],
        ),
        (
            &["road", "iso8608:C", "--speed", "1e300", "--distance", "10"],
            &["--speed 1e300", "terrain.speed_m_s"],
        ),
    ] {
        refused(d, args, says);
    }
}

#[test]
fn a_profile_beyond_a_roads_height_or_slope_is_refused_at_its_line() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    write(
        d,
        "high.csv",
        "distance_m,height_m\n0,0\n1,1e308\n2,-1e308\n",
    );
    refused(
        d,
        &["road", "profile:high.csv", "--distance", "2"],
        &["high.csv", "row 2 (line 3)", "height_m", "±10 m"],
    );
    // 5 mm over a micrometre: a slope of 5000.
    write(
        d,
        "steep.csv",
        "distance_m,height_mm\n0,0\n0.000001,5\n1,0\n",
    );
    refused(
        d,
        &["ride", "--road", "profile:steep.csv", "--distance", "1"],
        &["steep.csv", "row 2 (line 3)", "height_mm", "5.000e3"],
    );
}

#[test]
fn a_ride_on_an_explicit_gd_beyond_class_h_is_refused_before_it_runs() {
    let dir = tempfile::tempdir().unwrap();
    refused(
        dir.path(),
        &[
            "ride",
            "--road",
            "iso8608:gd=1e300",
            "--distance",
            "100",
            "--json",
        ],
        &["gd=1e300 of --road", "terrain.gd_n0_m3"],
    );
}

#[test]
fn a_long_chirp_names_its_duration_not_an_interval_never_given() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    for (spec, says) in [
        (
            "chirp:f1=0.5,f2=20,duration=1e12",
            "duration=1e12 of the SPEC",
        ),
        (
            "chirp:f1=0.5,f2=20,duration=1e5",
            "duration=1e5 of the SPEC",
        ),
    ] {
        let err = airspring()
            .current_dir(d)
            .args(["road", spec])
            .assert()
            .code(2)
            .stdout("")
            .get_output()
            .stderr
            .clone();
        let err = String::from_utf8_lossy(&err);
        assert!(err.contains(says), "{spec}: {err}");
        assert!(!err.contains("--interval 0.001"), "{spec}: {err}");
    }
    // An interval that was given is the one named.
    airspring()
        .current_dir(d)
        .args(["road", "chirp:duration=1e5", "--interval", "1e-4"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("--interval 0.0001"));
    // An end frequency above the interval's Nyquist frequency would alias.
    airspring()
        .current_dir(d)
        .args(["road", "chirp:f1=0.5,f2=800,duration=1"])
        .assert()
        .code(2)
        .stderr(
            predicate::str::contains("f2=800 of the SPEC").and(predicate::str::contains("Nyquist")),
        );
}

/// A recording of `rows` samples every `dt_s`, `amplitude · sin(0.03 k)`.
fn recording(dir: &std::path::Path, name: &str, dt_s: f64, amplitude: f64) -> String {
    let mut text = String::from("time_s,a_m_s2\n");
    for k in 0..5000 {
        text.push_str(&format!(
            "{},{}\n",
            k as f64 * dt_s,
            amplitude * (0.03 * k as f64).sin()
        ));
    }
    write(dir, name, &text)
}

#[test]
fn comfort_refuses_accelerations_and_intervals_beyond_a_sensors() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    recording(d, "big.csv", 1e-3, 1e160);
    airspring()
        .current_dir(d)
        .args(["comfort", "big.csv", "--json"])
        .assert()
        .code(2)
        .stdout("")
        .stderr(
            predicate::str::contains("big.csv: row 2 (line 3), column `a_m_s2`")
                .and(predicate::str::contains("1e4 m/s²")),
        );
    recording(d, "fast.csv", 1e-300, 1.0);
    airspring()
        .current_dir(d)
        .args(["comfort", "fast.csv"])
        .assert()
        .code(2)
        .stdout("")
        .stderr(
            predicate::str::contains("fast.csv: row 2 (line 3), column `time_s`")
                .and(predicate::str::contains("1e-7 s")),
        );
}

#[test]
fn comfort_at_the_acceleration_bound_is_finite_with_a_true_crest_factor() {
    // 9000 m/s²: a⁴ ~ 7e15 a sample, far from overflow, and the crest factor of a
    // weighted sine is about √2 whatever its amplitude.
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    recording(d, "one.csv", 1e-3, 1.0);
    recording(d, "hard.csv", 1e-3, 9000.0);
    let one = json_of(
        airspring()
            .current_dir(d)
            .args(["comfort", "one.csv", "--json"]),
    );
    let hard = json_of(
        airspring()
            .current_dir(d)
            .args(["comfort", "hard.csv", "--json"]),
    );
    for key in [
        "body_accel_rms_m_s2",
        "body_accel_wk_rms_m_s2",
        "vdv_wk_m_s1_75",
        "mtvv_wk_m_s2",
    ] {
        let ratio = hard[key].as_f64().unwrap() / one[key].as_f64().unwrap();
        assert!((ratio / 9000.0 - 1.0).abs() < 1e-9, "{key}: {ratio}");
    }
    let crest = hard["crest_factor"].as_f64().unwrap();
    assert!((crest - one["crest_factor"].as_f64().unwrap()).abs() < 1e-9 && crest > 1.0);
}

#[test]
fn the_comfort_note_gives_the_filters_departure_the_readme_gives() {
    // README: the digital Wk is within 0.65% of the standard's table at 1 kHz.
    let dir = tempfile::tempdir().unwrap();
    recording(dir.path(), "rec.csv", 1e-3, 1.0);
    airspring()
        .current_dir(dir.path())
        .args(["comfort", "rec.csv"])
        .assert()
        .success()
        .stderr(
            predicate::str::contains("by up to 0.65% from 0.5 to 80 Hz")
                .and(predicate::str::contains("6%").not())
                .and(predicate::str::contains("1.4%").not()),
        );
}
