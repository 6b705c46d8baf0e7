//! Two-track roads through the real binary (issue 21): `airspring road` writes both
//! tracks, the SPEC's `tracks=`, `side=`, `twist:` and two-column profiles, their
//! refusals (exit 2, naming what was typed, no file written), and a quarter car on
//! the left track.

mod common;

use common::{airspring, write};
use predicates::prelude::*;

/// The header and the columns of a CSV, as text.
fn table(path: &std::path::Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header: Vec<String> = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_string)
        .collect();
    let mut columns = vec![Vec::new(); header.len()];
    for line in lines {
        for (c, cell) in columns.iter_mut().zip(line.split(',')) {
            c.push(cell.to_string());
        }
    }
    (header, columns)
}

fn column<'a>(t: &'a (Vec<String>, Vec<Vec<String>>), name: &str) -> &'a [String] {
    let i = t.0.iter().position(|h| h == name).expect(name);
    &t.1[i]
}

fn numbers(cells: &[String]) -> Vec<f64> {
    cells.iter().map(|c| c.parse().unwrap()).collect()
}

#[test]
fn a_random_road_is_written_as_two_tracks_whose_left_is_the_single_track_road() {
    let dir = tempfile::tempdir().unwrap();
    let road = |spec: &str, out: &str| {
        airspring()
            .current_dir(dir.path())
            .args([
                "road",
                spec,
                "--distance",
                "50",
                "--seed",
                "3",
                "--out",
                out,
            ])
            .assert()
            .success();
        table(&dir.path().join(out))
    };
    let two = road("iso8608:C", "two.csv");
    assert_eq!(
        two.0,
        [
            "time_s",
            "distance_m",
            "left_height_m",
            "right_height_m",
            "left_velocity_m_s",
            "right_velocity_m_s"
        ]
    );
    let one = road("iso8608:C,tracks=identical", "one.csv");
    assert_eq!(one.0, ["time_s", "distance_m", "height_m", "velocity_m_s"]);
    // The left track is the single-track road, digit for digit; the right is not.
    assert_eq!(column(&two, "left_height_m"), column(&one, "height_m"));
    assert_eq!(
        column(&two, "left_velocity_m_s"),
        column(&one, "velocity_m_s")
    );
    assert_ne!(column(&two, "right_height_m"), column(&one, "height_m"));
    // The right track depends on --track; at 0 m the tracks are one.
    airspring()
        .current_dir(dir.path())
        .args(["road", "iso8608:C", "--distance", "50", "--seed", "3"])
        .args(["--track", "0", "--out", "zero.csv"])
        .assert()
        .success();
    let zero = table(&dir.path().join("zero.csv"));
    assert_eq!(
        column(&zero, "right_height_m"),
        column(&zero, "left_height_m")
    );
}

#[test]
fn one_sided_bumps_twists_and_two_column_profiles_give_each_track_its_own() {
    let dir = tempfile::tempdir().unwrap();
    let road = |args: &[&str], out: &str| {
        airspring()
            .current_dir(dir.path())
            .arg("road")
            .args(args)
            .args(["--out", out])
            .assert()
            .success();
        table(&dir.path().join(out))
    };
    let bump = road(&["bump:height=0.05,side=left", "--speed", "10"], "bump.csv");
    let left = numbers(column(&bump, "left_height_m"));
    let right = numbers(column(&bump, "right_height_m"));
    assert!((left.iter().cloned().fold(0.0, f64::max) - 0.05).abs() < 1e-6);
    assert!(right.iter().all(|z| *z == 0.0));
    // side=both (the default) is one road across: one height column.
    let both = road(&["bump:height=0.05", "--speed", "10"], "both.csv");
    assert_eq!(column(&both, "height_m"), column(&bump, "left_height_m"));
    // A twist: opposite sines, no "-0" at the start.
    let twist = road(
        &["twist:amplitude=0.01,omega=6", "--distance", "20"],
        "twist.csv",
    );
    let (l, r) = (
        numbers(column(&twist, "left_height_m")),
        numbers(column(&twist, "right_height_m")),
    );
    assert!(l.iter().zip(&r).all(|(a, b)| *a == -*b));
    assert!((l.iter().cloned().fold(0.0, f64::max) - 0.01).abs() < 1e-6);
    assert!(!std::fs::read_to_string(dir.path().join("twist.csv"))
        .unwrap()
        .contains(",-0,"));
    // A profile of two tracks (the right in millimetres).
    write(
        dir.path(),
        "p.csv",
        "distance_m,left_height_m,right_height_mm\n0,0,0\n10,0.01,-20\n",
    );
    let p = road(
        &["profile:p.csv", "--distance", "10", "--speed", "10"],
        "p_out.csv",
    );
    let (l, r) = (
        numbers(column(&p, "left_height_m")),
        numbers(column(&p, "right_height_m")),
    );
    assert!((l[l.len() - 1] - 0.01).abs() < 1e-12 && (r[r.len() - 1] + 0.02).abs() < 1e-12);
}

#[test]
fn bad_two_track_settings_are_refused_naming_what_was_typed_and_nothing_is_written() {
    let dir = tempfile::tempdir().unwrap();
    write(
        dir.path(),
        "left_only.csv",
        "distance_m,left_height_m\n0,0\n1,0\n",
    );
    write(
        dir.path(),
        "both.csv",
        "distance_m,height_m,left_height_m,right_height_m\n0,0,0,0\n1,0,0,0\n",
    );
    let cases: &[(&[&str], &str)] = &[
        (
            &["iso8608:C,tracks=twin"],
            "tracks=twin: the tracks are correlated, identical",
        ),
        (
            &["bump:side=middle"],
            "side=middle: the side is both, left, right",
        ),
        (&["sine:side=left"], "`side` is not a setting of sine"),
        (
            &["step:tracks=identical"],
            "`tracks` is not a setting of step",
        ),
        (&["twist:f1=2"], "`f1` is not a setting of twist"),
        (&["iso8608:C", "--track", "-1"], "--track -1"),
        (&["iso8608:C", "--track", "nan"], "--track NaN"),
        (&["iso8608:C", "--track", "20"], "at most 10 m"),
        (&["profile:left_only.csv"], "right_height_m|right_height_mm"),
        (&["profile:both.csv"], "not both"),
    ];
    for (args, says) in cases {
        airspring()
            .current_dir(dir.path())
            .arg("road")
            .args(*args)
            .args(["--distance", "10", "--out", "r.csv"])
            .assert()
            .code(2)
            .stderr(predicate::str::contains(*says));
        assert!(!dir.path().join("r.csv").exists(), "{args:?}");
    }
}

#[test]
fn a_quarter_car_runs_on_the_left_track() {
    // On iso8608:C the quarter car's run is the one on tracks=identical (its left
    // track is the single-track road), and on a twist the one on the sine.
    let dir = tempfile::tempdir().unwrap();
    let simulate = |road: &str, out: &str| {
        airspring()
            .current_dir(dir.path())
            .args(["simulate", "--road", road, "--distance", "20", "--out", out])
            .assert()
            .success();
        std::fs::read_to_string(dir.path().join(out)).unwrap()
    };
    let (a, b) = (
        simulate("iso8608:C", "a.csv"),
        simulate("iso8608:C,tracks=identical", "b.csv"),
    );
    assert!(
        a == b,
        "iso8608:C and tracks=identical differ for a quarter car"
    );
    let (c, d) = (
        simulate("twist:amplitude=0.01,omega=6", "c.csv"),
        simulate("sine:amplitude=0.01,omega=6", "d.csv"),
    );
    assert!(c == d, "a twist and its sine differ for a quarter car");
    // The help says so, and lists the new settings from the name lists.
    let help = airspring().args(["road", "--help"]).assert().success();
    let text = String::from_utf8(help.get_output().stdout.clone()).unwrap();
    for says in [
        "twist:",
        "tracks=correlated|identical",
        "side=both|left|right",
        "A quarter car runs on the left track",
        "left_height_m,right_height_m",
    ] {
        assert!(text.contains(says), "road --help lacks {says}");
    }
}
