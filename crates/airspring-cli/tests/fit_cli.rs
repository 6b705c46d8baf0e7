//! The `measure`, `impulse` and `fit` subcommands on the real binary (issue 4):
//! results on known inputs, and every class of bad data gives a clear error,
//! exit code 2 and no output file.

use std::fs;
use std::path::Path;

use predicates::prelude::*;
use serde_json::Value;
use tempfile::TempDir;

mod common;
use common::airspring;

fn json_of(out: &[u8]) -> Value {
    serde_json::from_slice(out).unwrap_or_else(|e| panic!("{e}: {}", String::from_utf8_lossy(out)))
}

/// A recording of x_s = 0.03 sin(ωt − 0.6), x_t = 0.0127 sin(ωt), 12 s at 500 Hz.
fn sine_recording(dir: &Path) -> std::path::PathBuf {
    let mut text = String::from("time_s,sprung_abs_m,relative_m\n");
    let w = 7.5;
    for i in 0..=6000 {
        let t = i as f64 * 0.002;
        let xs = 0.03 * (w * t - 0.6).sin();
        let xt = 0.0127 * (w * t).sin();
        text.push_str(&format!("{t:.3},{xs:.9},{:.9}\n", xs - xt));
    }
    let path = dir.join("rec.csv");
    fs::write(&path, text).unwrap();
    path
}

#[test]
fn measure_a_recording_of_known_sines() {
    let dir = TempDir::new().unwrap();
    let rec = sine_recording(dir.path());
    let out = airspring()
        .arg("measure")
        .arg(&rec)
        .arg("--json")
        .assert()
        .success();
    let v = json_of(&out.get_output().stdout);
    let want = 0.03 / 0.0127;
    for key in ["transmissibility", "transmissibility_maxmin"] {
        let t = v[key].as_f64().unwrap();
        assert!((t - want).abs() < 0.005 * want, "{key} = {t}, sines {want}");
    }
    let hz = v["sprung_response_hz"].as_f64().unwrap();
    assert!((hz - 7.5 / std::f64::consts::TAU).abs() < 0.01, "{hz}");
    let tire = v["tire_amplitude_m"].as_f64().unwrap();
    assert!((tire - 0.0127).abs() < 0.005 * 0.0127, "{tire}");
    // The table and the derived-signal CSV.
    let derived = dir.path().join("derived.csv");
    airspring()
        .args(["measure", "--detrend", "--settle", "5", "--out"])
        .arg(&derived)
        .arg(&rec)
        .assert()
        .success()
        .stdout(predicate::str::contains(
            "transmissibility (max/min after 5 s)",
        ));
    let text = fs::read_to_string(&derived).unwrap();
    assert!(
        text.starts_with("time_s,sprung_abs_m,relative_m,tire_abs_m\n"),
        "{}",
        &text[..80]
    );
}

#[test]
fn impulse_reports_measured_and_linear_values() {
    let out = airspring()
        .args(["impulse", "--velocity", "0.05", "--json"])
        .assert()
        .success();
    let v = json_of(&out.get_output().stdout);
    let wn = v["measured"]["natural_frequency_rad_s"].as_f64().unwrap();
    let series = v["prediction"]["closed_series_natural_frequency_rad_s"]
        .as_f64()
        .unwrap();
    let closed = v["prediction"]["closed_natural_frequency_rad_s"]
        .as_f64()
        .unwrap();
    let lin = airspring::physics::LinearSpring::of(&airspring::Parameters::thesis());
    assert!(
        (closed / lin.closed_natural_frequency_rad_s - 1.0).abs() < 1e-9,
        "{v}"
    );
    assert!((wn - series).abs() < 0.01 * series, "{v}");
    // The quarter car rings with the tire spring in series, which takes 12% off the
    // rigid-base linear damping ratio (0.104 against 0.118); allow 15%.
    let z = v["measured"]["damping_ratio"].as_f64().unwrap();
    assert!((z / lin.closed_damping_ratio - 1.0).abs() < 0.15, "{v}");
    airspring()
        .args(["impulse", "--displacement", "0.005", "--orifice-in", "0.5"])
        .assert()
        .success()
        .stdout(predicate::str::contains("damping ratio"));
}

#[test]
fn impulse_of_a_recording() {
    let dir = TempDir::new().unwrap();
    let mut text = String::from("time_s,sprung_abs_in,relative_in\n");
    let (zeta, wn) = (0.08f64, 9.0f64);
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    for i in 0..3000 {
        let t = i as f64 * 0.001;
        let x = 0.4 * (-zeta * wn * t).exp() * (wd * t).sin();
        text.push_str(&format!("{t:.3},{x:.8},{x:.8}\n"));
    }
    let rec = dir.path().join("free.csv");
    fs::write(&rec, text).unwrap();
    let out = airspring()
        .args(["impulse", "--json", "--recording"])
        .arg(&rec)
        .assert()
        .success();
    let v = json_of(&out.get_output().stdout);
    let z = v["measured"]["damping_ratio"].as_f64().unwrap();
    assert!((z - zeta).abs() < 0.02 * zeta, "{v}");
    let w = v["measured"]["damped_frequency_rad_s"].as_f64().unwrap();
    assert!((w - wd).abs() < 0.01 * wd, "{v}");
}

#[test]
fn impulse_excitations_conflict() {
    airspring()
        .args(["impulse", "--velocity", "0.1", "--displacement", "0.01"])
        .assert()
        .code(2);
    airspring()
        .args(["impulse", "--displacement", "nan"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("--displacement NaN"));
}

/// A short-run config (the same for the data and the fit) at a given c_s.
fn config(dir: &Path, name: &str, cs_lbf_s_ft: f64) -> std::path::PathBuf {
    let path = dir.join(name);
    let cs = cs_lbf_s_ft * 4.4482216152605 / 0.3048;
    fs::write(
        &path,
        format!("[vehicle]\nspring_damping_n_s_m = {cs}\n\n[run]\nduration_s = 6.0\nsettle_time_s = 3.5\n"),
    )
    .unwrap();
    path
}

#[test]
fn fit_recovers_the_damping_writes_a_config_and_plots() {
    let dir = TempDir::new().unwrap();
    let truth = config(dir.path(), "truth.toml", 14.0);
    let mut data = String::from("law,orifice_in,omega_rad_s,transmissibility\n");
    for w in [6.0, 9.0, 10.0, 11.0, 14.0] {
        let out = airspring()
            .arg("simulate")
            .arg(&truth)
            .args(["--omega", &w.to_string(), "--json"])
            .assert()
            .success();
        let t = json_of(&out.get_output().stdout)["transmissibility_maxmin"]
            .as_f64()
            .unwrap();
        data.push_str(&format!("passive,0,{w},{t}\n"));
    }
    let data_path = dir.path().join("data.csv");
    fs::write(&data_path, data).unwrap();
    let start = config(dir.path(), "start.toml", 11.0);
    let fitted = dir.path().join("fitted.toml");
    let png = dir.path().join("fit.png");
    let out = airspring()
        .arg("fit")
        .arg(&data_path)
        .arg(&start)
        .args(["--params", "cs", "--json", "--out"])
        .arg(&fitted)
        .arg("--plot")
        .arg(&png)
        .assert()
        .success();
    let stderr = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    for (path, what) in [
        (&fitted, "TOML config of the fitted parameters"),
        (&png, "plot, PNG"),
    ] {
        let line = format!("wrote {} ({what})", path.display());
        assert_eq!(stderr.lines().filter(|l| *l == line).count(), 1, "{stderr}");
    }
    let v = json_of(&out.get_output().stdout);
    // Reported by the key optimise uses, the alias beside it.
    let cs = v["fitted"]["spring_damping_n_s_m"].as_f64().unwrap() * 0.3048 / 4.4482216152605;
    assert_eq!(v["alias"]["spring_damping_n_s_m"], "cs", "{v}");
    assert_eq!(
        v["config_key"]["spring_damping_n_s_m"],
        "vehicle.spring_damping_n_s_m"
    );
    // Exact data: the error is the optimiser's tolerance on a flat misfit, not
    // noise a standard error could measure; a fixed 1%.
    assert!((cs - 14.0).abs() < 0.01 * 14.0, "{v}");
    assert!(v["residual_rms"].as_f64().unwrap() < 1e-3, "{v}");
    assert!(v["std_error"]["spring_damping_n_s_m"].is_number(), "{v}");
    assert!(v["std_error_unavailable"].is_null(), "{v}");
    assert!(fs::metadata(&png).unwrap().len() > 1000);
    // The fitted config runs.
    airspring().arg("simulate").arg(&fitted).assert().success();
    // SVG too, and the table; stderr is a pipe, not a terminal, so progress comes as
    // lines (every evaluation here: the interval is set to 0 s instead of 5 s).
    let svg = dir.path().join("fit.svg");
    let out = airspring()
        .env("AIRSPRING_PROGRESS_INTERVAL_S", "0")
        .arg("fit")
        .arg(&data_path)
        .arg(&start)
        .args(["--params", "cs", "--bounds", "cs=100:300", "--plot"])
        .arg(&svg)
        .assert()
        .success()
        .stdout(predicate::str::contains("lbf·s/ft"));
    assert!(fs::read_to_string(&svg).unwrap().contains("<svg"));
    let stderr = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    // `fit: evaluation E (at most M), best residual RMS R, T s`
    let progress: Vec<(u64, u64, f64)> = stderr
        .lines()
        .filter_map(|l| l.strip_prefix("fit: evaluation "))
        .map(|l| {
            let words: Vec<&str> = l
                .split([' ', ',', '(', ')'])
                .filter(|w| !w.is_empty())
                .collect();
            (
                words[0].parse().unwrap(),
                words[3].parse().unwrap(),
                words[7].parse().unwrap(),
            )
        })
        .collect();
    assert!(progress.len() >= 10, "{stderr}");
    for w in progress.windows(2) {
        let ((e0, m0, r0), (e1, m1, r1)) = (w[0], w[1]);
        assert!(e1 == e0 + 1 && e1 <= m1 && m1 == m0 && r1 <= r0, "{w:?}");
    }
    let best = progress.last().unwrap().2;
    assert!(
        best < 1e-3,
        "the best misfit reported, {best}, is the fit's"
    );
}

/// The names optimise uses (the key without or with its section) and the short
/// aliases give the same fit, reported by the key; a parameter named twice under
/// two names is refused; a parameter the data do not determine is named instead
/// of a standard error.
#[test]
fn fit_takes_the_keys_optimise_uses_and_the_short_aliases() {
    let dir = TempDir::new().unwrap();
    let data_path = dir.path().join("data.csv");
    fs::write(
        &data_path,
        format!("{HEADER}passive,0,4,1.2\npassive,0,6,1.5\npassive,0,8,2.0\n"),
    )
    .unwrap();
    let start = config(dir.path(), "start.toml", 11.0);
    let fitted = |params: &str| {
        let out = airspring()
            .arg("fit")
            .arg(&data_path)
            .arg(&start)
            .args(["--params", params, "--max-iterations", "3", "--json"])
            .assert()
            .success();
        json_of(&out.get_output().stdout)
    };
    let by_key = fitted("spring_damping_n_s_m,accumulator_volume_m3");
    for names in [
        "cs,accumulator_volume",
        "vehicle.spring_damping_n_s_m,air_spring.accumulator_volume_m3",
    ] {
        assert_eq!(fitted(names)["fitted"], by_key["fitted"], "{names}");
    }
    let keys: Vec<&String> = by_key["fitted"].as_object().unwrap().keys().collect();
    assert_eq!(keys, ["spring_damping_n_s_m", "accumulator_volume_m3"]);
    fit_fails(
        &format!("{HEADER}passive,0,4,1.2\npassive,0,6,1.5\n"),
        &["--params", "cs,spring_damping_n_s_m"],
        "fit parameter `spring_damping_n_s_m` is given twice",
    );
    fit_fails(
        &format!("{HEADER}passive,0,4,1.2\npassive,0,6,1.5\n"),
        &["--params", "cs,damping"],
        "known: tire_frequency_rad_s (tire_frequency), tire_damping_ratio, spring_damping_n_s_m (cs), accumulator_volume_m3 (accumulator_volume), discharge_coefficient, dead_band,",
    );
    // A key optimise varies that no fit adjusts is no fit name.
    fit_fails(
        &format!("{HEADER}passive,0,4,1.2\npassive,0,6,1.5\n"),
        &["--params", "cs,sprung_mass_kg"],
        "unknown fit parameter `sprung_mass_kg`",
    );
    // Bounds meet the registry's range and, for a rule kept in code, validation.
    fit_fails(
        &format!("{HEADER}passive,0,4,1.2\npassive,0,6,1.5\n"),
        &["--bounds", "dead_band=0.01:1.5"],
        "orifice.dead_band must lie in [0, 1)",
    );
    fit_fails(
        &format!("{HEADER}passive,0,4,1.2\npassive,0,6,1.5\n"),
        &[
            "--params",
            "cs,polytropic_exponent",
            "--bounds",
            "polytropic_exponent=0.5:1.4",
        ],
        "gas.polytropic_exponent = 0.5",
    );
    // The default flow model has no pipe: its diameter moves no residual.
    airspring()
        .arg("fit")
        .arg(&data_path)
        .arg(&start)
        .args(["--params", "cs,inner_diameter_m", "--max-iterations", "3"])
        .assert()
        .success()
        .stdout(predicate::str::contains(
            "(no standard errors: the data do not determine inner_diameter_m (",
        ));
}

/// Runs `fit` on `data` with extra arguments; it must fail with exit code 2, say
/// `want` on stderr and write neither the config nor the plot.
fn fit_fails(data: &str, extra: &[&str], want: &str) {
    let dir = TempDir::new().unwrap();
    let data_path = dir.path().join("data.csv");
    fs::write(&data_path, data).unwrap();
    let out = dir.path().join("fitted.toml");
    let plot = dir.path().join("fit.png");
    let mut cmd = airspring();
    cmd.arg("fit").arg(&data_path);
    if !extra.contains(&"--params") {
        cmd.args(["--params", "cs,dead_band"]);
    }
    cmd.args(extra)
        .arg("--out")
        .arg(&out)
        .arg("--plot")
        .arg(&plot);
    cmd.assert()
        .code(2)
        .stderr(predicate::str::contains(want))
        .stderr(predicate::str::contains("Error:"));
    assert!(
        !out.exists() && !plot.exists(),
        "{want}: an output was written"
    );
    let leftovers: Vec<_> = fs::read_dir(dir.path()).unwrap().collect();
    assert_eq!(
        leftovers.len(),
        1,
        "{want}: only the data file may be there"
    );
}

const HEADER: &str = "law,orifice_in,omega_rad_s,transmissibility\n";

#[test]
fn bad_fit_data_and_arguments_exit_2_and_write_nothing() {
    let good = format!("{HEADER}passive,0,4,1.2\npassive,0.5,6,1.5\npassive,0,9,3.0\n");
    fit_fails(
        "law,orifice_in,transmissibility\npassive,0,1.2\n",
        &[],
        "missing column `omega_rad_s`",
    );
    fit_fails(
        &format!("{HEADER}passive,0,4,1.2\npassive,0,six,1.5\n"),
        &[],
        "row 2 (line 3), column `omega_rad_s`: not a number: \"six\"",
    );
    fit_fails(
        &format!("{HEADER}passive,0,4,1.2\npassive,0,6,1.5x\n"),
        &[],
        "row 2 (line 3), column `transmissibility`: not a number",
    );
    fit_fails(
        &format!("{HEADER}passive,0,-4,1.2\n"),
        &[],
        "row 1 (line 2), column `omega_rad_s`: the driving frequency must be > 0: \"-4\"",
    );
    fit_fails(
        &format!("{HEADER}passive,0,0,1.2\n"),
        &[],
        "the driving frequency must be > 0: \"0\"",
    );
    fit_fails("", &[], "the file is empty");
    fit_fails(HEADER, &[], "no data rows");
    fit_fails(
        &good,
        &["--params", "cs,volume"],
        "unknown fit parameter `volume`",
    );
    fit_fails(&good, &["--bounds", "cs=300:100"], "LO < HI");
    fit_fails(&good, &["--bounds", "dead_band=0.02:0.02"], "LO < HI");
    fit_fails(
        &good,
        &["--bounds", "damping=1:2"],
        "unknown fit parameter `damping`",
    );
    fit_fails(
        &good,
        &["--bounds", "tire_frequency=50:90"],
        "not among the fitted parameters",
    );
    fit_fails(
        &format!("{HEADER}passive,1.2,4,1.2\npassive,0,4,1\n"),
        &[],
        "row 1 (line 2)",
    );
}

#[test]
fn bad_recordings_exit_2_and_write_nothing() {
    let cases = [
        ("", "the file is empty"),
        (
            "time_s,sprung_abs_m\n0,1\n",
            "missing column `relative_m|relative_in (or tire_displacement_m|tire_abs_m)`",
        ),
        (
            "time_s,sprung_abs_m,relative_m\n0,0.1,0.2\n0.1,0.1,oops\n",
            "row 2 (line 3), column `relative_m`: not a number: \"oops\"",
        ),
    ];
    for (text, want) in cases {
        let dir = TempDir::new().unwrap();
        let rec = dir.path().join("rec.csv");
        fs::write(&rec, text).unwrap();
        let out = dir.path().join("out.csv");
        airspring()
            .arg("measure")
            .arg(&rec)
            .arg("--out")
            .arg(&out)
            .assert()
            .code(2)
            .stderr(predicate::str::contains(want));
        assert!(!out.exists());
        airspring()
            .args(["impulse", "--recording"])
            .arg(&rec)
            .assert()
            .code(2)
            .stderr(predicate::str::contains(want));
    }
}
