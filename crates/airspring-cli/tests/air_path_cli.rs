//! `airspring stiffness` and the air-path keys through the real binary: the
//! promised CSV columns and JSON keys, the closed spring's linearised stiffness,
//! and every bad-input class of issue 10 (exit 2, named, nothing written).

use std::path::Path;

use airspring::physics::AirSpring;
use airspring::Parameters;
use predicates::prelude::*;

mod common;
use common::{airspring, json_of, write};

#[test]
fn stiffness_csv_has_the_promised_columns_and_the_closed_spring_its_linearisation() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("k.csv");
    airspring()
        .args([
            "stiffness",
            "--amplitude",
            "0.0001",
            "--from",
            "1",
            "--to",
            "4",
            "--points",
            "3",
        ])
        .args(["--orifice-in", "0", "--out", out.to_str().unwrap()])
        .assert()
        .success();
    let text = std::fs::read_to_string(&out).unwrap();
    let mut lines = text.lines();
    let header = "frequency_hz,amplitude_m,stiffness_n_m,loss_angle_deg,energy_per_cycle_j";
    assert_eq!(lines.next().unwrap(), header);
    // The library's stiffness table, whose columns Python's DataFrame starts with.
    assert_eq!(
        airspring::table::names_of(&airspring::io::stiffness_csv::STIFFNESS_COLUMNS).join(","),
        header
    );
    // MODEL.md "Air spring": k = γ p̄ A_p A_v / V(h_d), the thesis's linearisation.
    let p = Parameters::thesis();
    let s = AirSpring::new(&p);
    let st = s.static_state(p.vehicle.sprung_mass_kg * p.vehicle.gravity_m_s2);
    let k = s.linear_stiffness_n_m(st.pressure_pa, s.volume_m3(s.design_height_m));
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 3);
    for r in rows {
        assert!((r[2] / k - 1.0).abs() < 1e-4, "{r:?} vs {k}");
        assert!(r[3].abs() < 1e-6 && r[4].abs() < 1e-9, "{r:?}");
    }
}

#[test]
fn stiffness_json_has_the_promised_arrays() {
    let dir = tempfile::tempdir().unwrap();
    let cfg = write(
        dir.path(),
        "pipe.toml",
        "[solver]\nflow_model = \"pipe\"\n[orifice]\ndead_band = 0.0\n[pipe]\ninner_diameter_m = 0.004\n",
    );
    let v = json_of(
        airspring()
            .args([
                "stiffness",
                &cfg,
                "--amplitude",
                "0.001",
                "--from",
                "0.1",
                "--to",
                "10",
            ])
            .args(["--points", "4", "--json"]),
    );
    for key in ["frequency_hz", "stiffness_n_m", "loss_angle_deg"] {
        assert_eq!(v[key].as_array().map(|a| a.len()), Some(4), "{key}: {v}");
    }
    // The pipe stiffens the spring with frequency: from near the combined volume's
    // stiffness toward the spring's alone (MODEL.md "Dynamic stiffness").
    let k: Vec<f64> = v["stiffness_n_m"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert!(k[3] > 1.5 * k[0], "{k:?}");
    assert!(v["viscous_damping"].as_str().unwrap().contains("excluded"));
}

/// Runs a bad command and checks: exit 2, the message names `needles`, no output file.
fn rejects(dir: &Path, args: &[&str], needles: &[&str]) {
    let out = dir.join("out.csv");
    let mut assert = airspring()
        .current_dir(dir)
        .args(args)
        .args(["--out", out.to_str().unwrap()])
        .assert()
        .code(2);
    for n in needles {
        assert = assert.stderr(predicate::str::contains(*n));
    }
    assert!(!out.exists(), "{args:?} left an output file");
}

#[test]
fn bad_air_path_input_is_named_and_exits_2() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let stiffness = [
        "--amplitude",
        "0.001",
        "--from",
        "1",
        "--to",
        "2",
        "--points",
        "2",
    ];
    // A stiffness amplitude beyond the stroke.
    rejects(
        d,
        &[
            "stiffness",
            "--amplitude",
            "0.1",
            "--from",
            "1",
            "--to",
            "2",
            "--points",
            "2",
        ],
        &["--amplitude 0.1", "beyond the stroke"],
    );
    rejects(
        d,
        &[
            "stiffness",
            "--amplitude",
            "0.001",
            "--from",
            "0",
            "--to",
            "2",
            "--points",
            "2",
        ],
        &["--from 0"],
    );
    for (name, toml, needles) in [
        (
            "b.toml",
            "[iso6358]\ncritical_pressure_ratio = 1.2\n",
            &["iso6358.critical_pressure_ratio", "1.2", "(0, 1)"][..],
        ),
        (
            "b0.toml",
            "[iso6358]\ncritical_pressure_ratio = 0.0\n",
            &["iso6358.critical_pressure_ratio"][..],
        ),
        (
            "c.toml",
            "[iso6358]\nsonic_conductance_m3_s_pa = 0.0\n",
            &["iso6358.sonic_conductance_m3_s_pa", "> 0"][..],
        ),
        (
            "l.toml",
            "[pipe]\nlength_m = -1.0\n",
            &["pipe.length_m", "-1"][..],
        ),
        (
            "d.toml",
            "[pipe]\ninner_diameter_m = 0.0\n",
            &["pipe.inner_diameter_m"][..],
        ),
        (
            "n.toml",
            "[gas]\npolytropic_exponent = 1.6\n",
            &["gas.polytropic_exponent", "1.6", "[1, γ]"][..],
        ),
        (
            "n0.toml",
            "[gas]\npolytropic_exponent = 0.9\n",
            &["gas.polytropic_exponent", "0.9"][..],
        ),
        (
            "band.toml",
            "[solver]\nflow_model = \"pipe\"\n",
            &["orifice.dead_band", "pipe"][..],
        ),
    ] {
        let cfg = write(d, name, toml);
        rejects(d, &["simulate", &cfg], needles);
        let mut args = vec!["stiffness", cfg.as_str()];
        args.extend(stiffness);
        rejects(d, &args, needles);
    }
    // Spring tables: non-monotone, too short, negative area, and a CSV with a bad cell.
    let base = "[orifice]\ndead_band = 0.0\n";
    for (name, csv, needles) in [
        (
            "nonmono.csv",
            "height_m,volume_m3,effective_area_m2\n0.19,0.0006,0.0028\n0.27,0.0011,0.0028\n0.30,0.0010,0.0028\n0.33,0.0014,0.0028\n",
            &["spring_table.volume_m3", "monotone"][..],
        ),
        (
            "short.csv",
            "height_m,volume_m3,effective_area_m2\n0.19,0.0006,0.0028\n0.33,0.0014,0.0028\n",
            &["spring_table.height_m", "at least 3"][..],
        ),
        (
            "negative.csv",
            "height_m,volume_m3,effective_area_m2\n0.19,0.0006,0.0028\n0.27,0.0011,-0.0028\n0.33,0.0014,0.0028\n",
            &["spring_table.effective_area_m2", "-0.0028", "negative"][..],
        ),
        (
            "cell.csv",
            "height_m,volume_m3,effective_area_m2\n0.19,0.0006,0.0028\n0.27,lots,0.0028\n0.33,0.0014,0.0028\n",
            &["cell.csv", "volume_m3", "lots"][..],
        ),
    ] {
        write(d, name, csv);
        let cfg = write(d, &format!("{name}.toml"), &format!("{base}[spring_table]\ncsv = \"{name}\"\n"));
        rejects(d, &["simulate", &cfg], needles);
        let mut args = vec!["stiffness", cfg.as_str()];
        args.extend(stiffness);
        rejects(d, &args, needles);
    }
    // A thesis integrator cannot run a pipe.
    let cfg = write(
        d,
        "thesis.toml",
        "[solver]\nflow_model = \"pipe\"\nintegrator = \"thesis\"\n[orifice]\ndead_band = 0.0\n",
    );
    rejects(d, &["simulate", &cfg], &["solver.integrator", "adaptive"]);
}

#[test]
fn a_spring_table_from_csv_runs() {
    // The thesis's own linear law as a table: the closed stiffness is the linear law's.
    let dir = tempfile::tempdir().unwrap();
    let p = Parameters::thesis();
    let s = AirSpring::new(&p);
    let mut csv = String::from("height_m,volume_m3,effective_area_m2\n");
    for i in 0..6 {
        let h = s.stroke_min_m + (s.stroke_max_m - s.stroke_min_m) * i as f64 / 5.0;
        csv.push_str(&format!("{h},{},{}\n", s.volume_m3(h), s.piston_area_m2));
    }
    write(dir.path(), "bag.csv", &csv);
    let cfg = write(
        dir.path(),
        "bag.toml",
        "[orifice]\ndead_band = 0.0\n[spring_table]\ncsv = \"bag.csv\"\n",
    );
    let v = json_of(
        airspring()
            .args([
                "stiffness",
                &cfg,
                "--amplitude",
                "0.0001",
                "--from",
                "2",
                "--to",
                "2",
                "--points",
                "1",
            ])
            .args(["--orifice-in", "0", "--json"]),
    );
    let st = s.static_state(p.vehicle.sprung_mass_kg * p.vehicle.gravity_m_s2);
    let k = s.linear_stiffness_n_m(st.pressure_pa, s.volume_m3(s.design_height_m));
    let got = v["stiffness_n_m"][0].as_f64().unwrap();
    assert!((got / k - 1.0).abs() < 1e-4, "{got} vs {k}");
    airspring().args(["simulate", &cfg]).assert().success();
}
