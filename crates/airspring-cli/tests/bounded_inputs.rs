//! Issue 8, "every input is bounded" and "every number is honest": each reproducer
//! of the issue through the real binary. Bad input is refused up front (exit 2,
//! the value named, nothing written) — by the parameter check, before a run
//! exists, not after minutes of running — and what is reported says which window
//! it was measured over.

use std::time::Duration;

use assert_cmd::Command;
use predicates::prelude::*;

mod common;
use common::{refused_naming, refused_writing_nothing};

fn airspring() -> Command {
    let mut c = common::airspring();
    // A watchdog, not a measurement: a refusal that regressed into a long run fails
    // the test instead of holding CI.
    c.timeout(Duration::from_secs(60));
    c
}

/// `simulate CONFIG --out run.csv` is refused with exit 2, naming every `needle`,
/// and writes no file. The work done before the refusal is counted, not timed: the
/// refusal is the parameter check's ("invalid parameters", made before a run is
/// built) and no row reached stdout or the file, so no step was taken.
fn refused(text: &str, needles: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let c = common::write(dir.path(), "c.toml", text);
    let out = dir.path().join("run.csv");
    let mut a = airspring()
        .args(["simulate", &c, "--out", out.to_str().unwrap()])
        .assert()
        .code(2)
        .stdout(predicate::str::is_empty())
        .stderr(predicate::str::contains("invalid parameters:"));
    for n in needles {
        a = a.stderr(predicate::str::contains(*n));
    }
    assert!(!out.exists(), "{text}: an output was written");
}

#[test]
fn counts_past_their_limits_are_refused_before_anything_is_allocated() {
    refused(
        "[run]\noutput_interval_s = 1e-9\n",
        &["run.output_interval_s", "output rows"],
    );
    refused(
        "[run]\nduration_s = 1e9\n[solver]\nsteady_state_tolerance = 0\n",
        &["run.duration_s", "1e6"],
    );
    refused_naming(
        airspring().args(["figures", "--points", "1000000000"]),
        &["--points"],
    );
    refused_naming(
        airspring().args([
            "sweep",
            "--from",
            "2",
            "--to",
            "50",
            "--points",
            "1000000000",
        ]),
        &["points"],
    );
    refused_naming(
        airspring().args(["impulse", "--duration", "1e9"]),
        &["--duration"],
    );
}

#[test]
fn stiff_settings_are_refused_naming_the_parameter_that_makes_them_stiff() {
    // Both used to run for minutes with no output.
    refused(
        "[vehicle]\ntire_damping_ratio = 1e6\n",
        &["vehicle.tire_damping_ratio", "stiff"],
    );
    refused(
        "[vehicle]\nspring_damping_n_s_m = 1e12\n",
        &["vehicle.spring_damping_n_s_m", "stiff"],
    );
    // With the fixed-step thesis integrator the same parameter is named against the step.
    refused(
        "[vehicle]\ntire_damping_ratio = 1e6\n[solver]\nintegrator = \"thesis\"\n",
        &["vehicle.tire_damping_ratio", "run.step_s ≤"],
    );
}

#[test]
fn causes_are_named_instead_of_a_collapsed_step() {
    refused(
        "[vehicle]\ntire_frequency_rad_s = 1e30\n",
        &["vehicle.tire_frequency_rad_s = 1e30"],
    );
    refused(
        "[vehicle]\nsprung_mass_kg = 1e30\n",
        &["vehicle.sprung_mass_kg = 1e30", "static gauge pressure"],
    );
    refused(
        "[solver]\nrtol = 1e-300\natol = 1e-300\n",
        &["solver.rtol = 1e-300"],
    );
    refused(
        "[run]\nstart_time_s = 1e300\n",
        &["run.start_time_s = 1e300"],
    );
    refused_naming(
        airspring().args(["impulse", "--velocity", "1e9"]),
        &["--velocity 1000000000", "must lie in [-100, 100] m/s"],
    );
    airspring()
        .args(["impulse", "--duration", "1e-9"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("--duration"))
        .stderr(predicate::str::contains("run.duration_s").not());
    // Refused before the first run, naming the flag (it used to fail mid-sweep).
    refused_naming(
        airspring().args(["sweep", "--from", "2", "--to", "1e6", "--points", "3"]),
        &["--to 1000000"],
    );
}

#[test]
fn what_cannot_be_measured_is_refused() {
    refused("[terrain]\nomega_rad_s = 0\n", &["terrain.omega_rad_s = 0"]);
    refused(
        "[terrain]\namplitude_m = 0\n",
        &["terrain.amplitude_m = 0", "still terrain"],
    );
    refused("[solver]\natol = 9.0\n", &["solver.atol = 9"]);
    refused_naming(
        airspring().args(["simulate", "--omega", "1e-6"]),
        &["terrain.omega_rad_s", "one period"],
    );
    refused_naming(
        airspring().args(["sweep", "--from", "1e-6", "--to", "1e-5", "--points", "3"]),
        &["--from"],
    );
}

#[test]
fn the_warning_of_a_late_settle_time_matches_what_is_measured() {
    // Adaptive, settle time past the end: the closed spring at 4 rad/s becomes
    // periodic, so its steady cycle is measured — and no warning claims T = 0.
    let dir = tempfile::tempdir().unwrap();
    let c = common::write(dir.path(), "c.toml", "[run]\nsettle_time_s = 20\n");
    let out = airspring()
        .args(["simulate", &c, "--json"])
        .assert()
        .success()
        .stderr(predicate::str::contains("T = 0").not())
        .get_output()
        .clone();
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["steady_state"], true);
    assert_eq!(v["measurement_window"], "steady-cycle");
    assert!(v["transmissibility"].as_f64().unwrap() > 1.0);
}

#[test]
fn an_unsteady_run_says_its_transmissibility_depends_on_the_window() {
    // Law 1, 0.5 in, 12 rad/s is not periodic within 12 s (issue 8, item 7).
    let out = airspring()
        .args([
            "simulate",
            "--law",
            "position",
            "--orifice-in",
            "0.5",
            "--omega",
            "12",
            "--integrator",
            "adaptive",
            "--json",
        ])
        .assert()
        .success()
        .stderr(predicate::str::contains("depends on that window"))
        .get_output()
        .clone();
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["steady_state"], false);
    assert_eq!(v["measurement_window"], "settle-to-end");
}

#[test]
fn impulse_refuses_what_it_would_ignore_and_starts_inside_the_stroke() {
    refused_naming(
        airspring().args(["impulse", "--displacement", "1"]),
        &["--displacement 1", "stroke"],
    );
    let dir = tempfile::tempdir().unwrap();
    let rec = dir.path().join("r.csv");
    std::fs::write(&rec, "time_s,sprung_abs_m,relative_m\n0,0,0\n").unwrap();
    refused_naming(
        airspring()
            .args(["impulse", "--law", "approach", "--recording"])
            .arg(&rec),
        &["--law"],
    );
}

#[test]
fn a_configuration_given_twice_is_refused() {
    refused_naming(
        airspring().args([
            "sweep", "--from", "2", "--to", "10", "--points", "3", "--config", "closed",
            "--config", "closed",
        ]),
        &["--config closed is given twice"],
    );
}

/// A thesis input file with a still terrain (`ta = 0`) or none at all (`tw = 0`):
/// the thesis program prints T = 8.276 from amplitudes of 1e-17 m; refused,
/// naming the thesis field and its line.
#[test]
fn a_thesis_file_that_cannot_be_measured_names_its_field_and_line() {
    let thesis = include_str!("../../airspring/src/io/thesis-input.dat");
    let dir = tempfile::tempdir().unwrap();
    for (field, line, from, to) in [("ta", 17, "0.0416667", "0.0"), ("tw", 16, "4.0 ", "0.0 ")] {
        let text: String = thesis
            .lines()
            .enumerate()
            .map(|(i, l)| {
                if i + 1 == line {
                    l.replacen(from, to, 1)
                } else {
                    l.to_string()
                }
            })
            .collect::<Vec<_>>()
            .join("\n");
        let p = dir.path().join(format!("{field}.dat"));
        std::fs::write(&p, text).unwrap();
        airspring()
            .arg("simulate")
            .arg(&p)
            .assert()
            .code(2)
            .stderr(predicate::str::contains(format!("thesis field `{field}`")))
            .stderr(predicate::str::contains(format!("line {line}")));
    }
}

#[test]
fn a_recording_with_an_impossible_sample_is_refused_naming_it() {
    let dir = tempfile::tempdir().unwrap();
    let rec = dir.path().join("r.csv");
    std::fs::write(
        &rec,
        "time_s,sprung_abs_m,relative_m\n0,0,0\n0.01,1e300,0\n0.02,0,0\n",
    )
    .unwrap();
    airspring()
        .arg("measure")
        .arg(&rec)
        .assert()
        .code(2)
        .stderr(predicate::str::contains("row 2 (line 3)"))
        .stderr(predicate::str::contains("sprung_abs_m"));
}

// Issue 18, "counts and runs are bounded".

/// `airspring ARGS` in a fresh folder: refused with exit 2, the stderr naming every
/// `needle`, and nothing written there.
fn refused_args(args: &[&str], needles: &[&str]) {
    refused_writing_nothing(airspring().args(args), needles);
}

#[test]
fn ride_speeds_and_optimize_samples_meet_the_library_limits_before_allocating() {
    // Were a capacity-overflow panic (exit 101), an 8 GB abort (134), 3 GB and growing.
    for n in ["18446744073709551615", "1000000000"] {
        refused_args(
            &[
                "ride",
                "--road",
                "iso8608:C",
                "--speeds",
                &format!("5:30:{n}"),
                "--distance",
                "200",
                "--out",
                "r.csv",
            ],
            &[&format!("--speeds 5:30:{n}"), "at most 100000"],
        );
    }
    // Within the count, but all the rides' samples together past one run's limit.
    refused_args(
        &[
            "ride",
            "--road",
            "iso8608:C",
            "--speeds",
            "5:30:100000",
            "--distance",
            "200",
            "--out",
            "r.csv",
        ],
        &[
            "--speeds 5:30:100000 --distance 200",
            "samples",
            "at most 1e7",
        ],
    );
    for n in ["18446744073709551615", "1000001", "0", "1"] {
        refused_args(
            &[
                "optimize",
                "--law",
                "approach-cutoff",
                "--vary",
                "cutoff_rad_s=2:50",
                "--objective",
                "mean-transmissibility",
                "--points",
                "2",
                "--samples",
                n,
                "--out",
                "best.toml",
            ],
            &["--samples", &format!("{n} points"), "2 … 1000000"],
        );
    }
}

#[test]
fn stiffness_refuses_a_frequency_whose_cycles_pass_the_time_or_step_cap() {
    // 1e-9 Hz: a period of 1e9 s, past the 1e6 s every run ends by (was minutes at
    // 100% CPU).
    refused_args(
        &[
            "stiffness",
            "--amplitude",
            "0.005",
            "--from",
            "1e-9",
            "--to",
            "1e-8",
            "--points",
            "2",
            "--out",
            "k.csv",
        ],
        &["--from", "1e-9 Hz", "1e6 s", "3.000e-6 Hz"],
    );
    // With the thesis's dead band the rig steps at ≤ 0.2 ms: 1e-5 Hz would take 1.2e10.
    refused_args(
        &[
            "stiffness",
            "--amplitude",
            "0.005",
            "--from",
            "1e-5",
            "--to",
            "1",
            "--points",
            "2",
        ],
        &["--from", "orifice.dead_band", "cap of 1e8", "1.200e-3 Hz"],
    );
    refused_args(
        &[
            "stiffness",
            "--amplitude",
            "0.005",
            "--from",
            "1",
            "--to",
            "2",
            "--points",
            "10001",
        ],
        &["--points 10001", "1 … 10000"],
    );
}

#[test]
fn a_stiff_rig_is_refused_naming_the_fastest_rate() {
    // A 1 nm pipe, or a heat time constant of 1 ns: the rig ran for minutes. The
    // rig's parameters meet the same check as every run's: the time scales of the
    // whole model ranked (params::time_scales), the key behind the fastest named,
    // before anything runs (exit 2); a run that still collapses stops at the shared
    // step cap with the same diagnosis (run::adaptive).
    for (text, key) in [
        (
            "[orifice]\ndead_band = 0\n[solver]\nflow_model = \"pipe\"\n[pipe]\nlength_m = 1e-9\n",
            "pipe.length_m = 1e-9",
        ),
        (
            "[orifice]\ndead_band = 0\n[gas]\nheat_transfer = \"time-constant\"\nheat_time_constant_s = 1e-9\n",
            "gas.heat_time_constant_s = 1e-9",
        ),
    ] {
        let dir = tempfile::tempdir().unwrap();
        let c = common::write(dir.path(), "c.toml", text);
        let out = dir.path().join("k.csv");
        airspring()
            .args(["stiffness", &c, "--amplitude", "0.005", "--from", "1", "--to", "1"])
            .args(["--points", "1", "--out", out.to_str().unwrap()])
            .assert()
            .code(2)
            .stderr(predicate::str::contains(key))
            .stderr(predicate::str::contains("the fastest motion of the model"))
            .stderr(predicate::str::contains("stiff"));
        assert!(!out.exists(), "{text}: a CSV was written");
    }
}

#[test]
fn stiffness_refuses_an_amplitude_its_harmonic_cannot_resolve() {
    // 1e-200 m reported |K| = 1.4e187 N/m and a loss angle of −122°.
    for x in ["1e-200", "1e-9", "2.6e-7"] {
        refused_args(
            &[
                "stiffness",
                "--amplitude",
                x,
                "--from",
                "1",
                "--to",
                "1",
                "--points",
                "1",
                "--out",
                "k.csv",
            ],
            &[
                "--amplitude",
                "2.667e-7 m",
                "1.0e-6 of the static height 0.2667 m",
            ],
        );
    }
    // Just above the bound: measured, and the closed spring's stiffness (inside the
    // thesis's dead band the path stays shut) with no loss to speak of.
    let out = airspring()
        .args([
            "stiffness",
            "--amplitude",
            "3e-7",
            "--from",
            "1",
            "--to",
            "1",
            "--points",
            "1",
            "--json",
        ])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
    let k = v["stiffness_n_m"][0].as_f64().unwrap();
    let phi = v["loss_angle_deg"][0].as_f64().unwrap();
    assert!(k.is_finite() && (1e3..1e5).contains(&k), "|K| = {k}");
    assert!(phi.abs() < 1e-3, "loss angle {phi}°");
    airspring()
        .args(["stiffness", "--help"])
        .assert()
        .success()
        .stdout(predicate::str::contains(
            "at least 1e-6 of the static height",
        ));
}

#[test]
fn a_response_of_a_road_without_height_is_refused_before_the_run() {
    // Hung drawing response.png from an empty response (and left a 0-byte temp file).
    for (road, needle) in [
        ("flat", "a flat road has no height"),
        ("sine:amplitude=0", "terrain.amplitude_m = 0"),
        ("bump:height=0,length=0.5", "terrain.height_m = 0"),
    ] {
        refused_args(
            &[
                "ride",
                "--road",
                road,
                "--distance",
                "400",
                "--response",
                "r.csv",
                "--plot",
                "d",
            ],
            &[
                &format!("--response with --road {road}"),
                needle,
                "no frequency response",
            ],
        );
    }
}

#[test]
fn impulse_takes_any_count_of_cycles_as_at_most_what_the_response_has() {
    // --cycles 2^63 wrapped to 0 half cycles and panicked (exit 101).
    for n in ["9223372036854775808", "18446744073709551615"] {
        let out = airspring()
            .args(["impulse", "--cycles", n, "--json"])
            .assert()
            .success()
            .get_output()
            .stdout
            .clone();
        let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
        let zeta = v["measured"]["damping_ratio"].as_f64();
        assert!(zeta.is_some_and(|z| z.is_finite() && z > 0.0), "{n}: {v}");
    }
}

#[test]
fn fit_iterations_meet_the_library_limit() {
    // --max-iterations had no upper bound on the command line (Python's had).
    let dir = tempfile::tempdir().unwrap();
    let data = dir.path().join("points.csv");
    std::fs::write(
        &data,
        "law,orifice_in,omega_rad_s,transmissibility\npassive,0,4,1.5\npassive,0,8,1.2\n",
    )
    .unwrap();
    let out = dir.path().join("fitted.toml");
    for n in ["0", "1000001", "18446744073709551615"] {
        airspring()
            .args(["fit", data.to_str().unwrap(), "--params", "cs"])
            .args(["--max-iterations", n, "--out", out.to_str().unwrap()])
            .assert()
            .code(2)
            .stderr(predicate::str::contains(format!(
                "--max-iterations {n}: must lie in 1 … 1000000"
            )));
    }
    assert!(!out.exists());
    // The fit's global stage meets the search's limit, as optimize --samples does.
    refused_naming(
        airspring()
            .args(["fit", data.to_str().unwrap(), "--params", "cs"])
            .args([
                "--global-samples",
                "1000001",
                "--out",
                out.to_str().unwrap(),
            ]),
        &["--global-samples 1000001: must lie in 0 … 1000000"],
    );
    assert!(!out.exists());
}

/// A speed sweep whose later speed is beyond the road's bound is refused before the
/// first ride (exit 2, the flag and the speed named, nothing written): the check
/// covers every speed, not only the one the parameters carry.
#[test]
fn every_speed_of_a_sweep_is_checked_before_the_first_ride() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s.csv");
    refused_naming(
        airspring()
            .args([
                "ride",
                "--road",
                "iso8608:C",
                "--speeds",
                "100:200:3",
                "--distance",
                "200",
            ])
            .arg("--out")
            .arg(&out),
        &["--speeds 100:200:3", "150 m/s"],
    );
    assert!(!out.exists());
}
