//! `airspring optimize` on the real binary (issue 11 §3): the command line as the
//! issue writes it, the JSON object it names, a config that `simulate` and `sweep`
//! take, the plots and the CSV, the Pareto front; and every class of bad input
//! exits 2, names the value, and writes nothing.

use std::fs;

use predicates::prelude::*;
use serde_json::Value;
use tempfile::TempDir;

mod common;
use common::airspring;

fn json_of(out: &[u8]) -> Value {
    serde_json::from_slice(out).unwrap_or_else(|e| panic!("{e}: {}", String::from_utf8_lossy(out)))
}

/// The cut-off study on a 24-point band (the README's study uses 100).
const CUTOFF: [&str; 12] = [
    "optimize",
    "--law",
    "approach-cutoff",
    "--orifice-in",
    "0.5",
    "--vary",
    "cutoff_rad_s=2:50",
    "--objective",
    "mean-transmissibility",
    "--points",
    "24",
    "--json",
];

#[test]
fn the_json_is_the_issues_object_and_the_best_lies_in_its_flat_range() {
    let out = airspring().args(CUTOFF).assert().success();
    let v = json_of(&out.get_output().stdout);
    let keys: Vec<&str> = v.as_object().unwrap().keys().map(|k| k.as_str()).collect();
    assert_eq!(
        keys,
        [
            "best",
            "objective",
            "feasible",
            "evaluations",
            "flat_range",
            "flat_range_resolved",
            "ambiguous_frequencies",
            "ambiguous_omegas_rad_s",
            "ambiguous_near_best",
            "worst_objective",
            "robust_radius",
            "robust_best",
            "discontinuities"
        ]
    );
    assert_eq!(v["feasible"], true, "{v}");
    let best = v["best"]["cutoff_rad_s"].as_f64().unwrap();
    let range = v["flat_range"]["cutoff_rad_s"].as_array().unwrap();
    let (lo, hi) = (range[0].as_f64().unwrap(), range[1].as_f64().unwrap());
    assert!(lo <= best && best <= hi && lo >= 2.0 && hi <= 50.0, "{v}");
    let t = v["objective"].as_f64().unwrap();
    // Mean T of the 0.5 in law-2 car over 2–50 rad/s: below the thesis's 9.5 rad/s
    // choice's and within the range the curves allow (all T between 0.05 and 1.3).
    assert!(t > 0.3 && t < 1.0, "{t}");
    assert!(v["evaluations"].as_u64().unwrap() >= 21);
}

#[test]
fn the_best_design_is_a_config_that_simulate_and_sweep_take() {
    let dir = TempDir::new().unwrap();
    let best = dir.path().join("best.toml");
    let plots = dir.path().join("plots");
    airspring()
        .args(&CUTOFF[..11])
        .arg("--out")
        .arg(&best)
        .arg("--plot")
        .arg(&plots)
        .assert()
        .success()
        .stdout(predicate::str::contains("cutoff_rad_s"))
        .stdout(predicate::str::contains("flat within 0.1%"));
    let text = fs::read_to_string(&best).unwrap();
    assert!(text.contains("law = \"approach-cutoff\"") && text.contains("cutoff_rad_s = "));
    airspring()
        .arg("simulate")
        .arg(&best)
        .args(["--omega", "6", "--json"])
        .assert()
        .success();
    airspring()
        .arg("sweep")
        .arg(&best)
        .args(["--from", "5", "--to", "6", "--points", "2"])
        .assert()
        .success()
        .stdout(predicate::str::contains("approach-cutoff"));
    assert!(
        fs::metadata(plots.join("objective_vs_cutoff_rad_s.png"))
            .unwrap()
            .len()
            > 1000
    );
    let csv = fs::read_to_string(plots.join("evaluations.csv")).unwrap();
    assert!(csv.starts_with(
        "cutoff_rad_s,mean_transmissibility,max_transmissibility,wk_transmissibility,ambiguous_frequencies,feasible,stage,error\n"
    ));
    assert!(csv.lines().count() > 22, "{csv}");
}

#[test]
fn a_pareto_front_is_printed_and_plotted() {
    let dir = TempDir::new().unwrap();
    let plots = dir.path().join("front");
    let out = airspring()
        .args([
            "optimize",
            "--law",
            "approach",
            "--vary",
            "orifice_in=0.1:0.9",
            "--pareto",
            "mean-transmissibility,max-transmissibility",
            "--points",
            "6",
            "--samples",
            "9",
            "--json",
            "--plot",
        ])
        .arg(&plots)
        .assert()
        .success();
    let v = json_of(&out.get_output().stdout);
    assert_eq!(v["evaluations"], 9);
    let front = v["front"].as_array().unwrap();
    assert!(!front.is_empty());
    let mut last = f64::NEG_INFINITY;
    for p in front {
        let (a, b) = (
            p["mean-transmissibility"].as_f64().unwrap(),
            p["max-transmissibility"].as_f64().unwrap(),
        );
        assert!(
            a >= last && b.is_finite() && p["orifice_in"].is_number(),
            "{p}"
        );
        last = a;
    }
    assert!(plots.join("pareto.png").exists());
}

/// Each class of bad input: exit 2, the value named, no file written.
#[test]
fn bad_input_exits_2_names_the_value_and_writes_nothing() {
    let cases: &[(&[&str], &str)] = &[
        (&["--vary", "cutoff=2:50"], "unknown parameter `cutoff`"),
        // The registry's aliases name a key here as in fit (`cs`), and list themselves.
        (
            &["--vary", "cs=-1:900"],
            "vehicle.spring_damping_n_s_m = -1: must be ≥ 0",
        ),
        (&["--vary", "cutoff=2:50"], "spring_damping_n_s_m (cs)"),
        (&["--vary", "cutoff_rad_s=50:2"], "--vary cutoff_rad_s=50:2"),
        (&["--vary", "cutoff_rad_s=9:9"], "LO < HI"),
        (
            &["--vary", "cutoff_rad_s=-2:50"],
            "control.cutoff_rad_s = -2: must be > 0",
        ),
        (&["--vary", "orifice_in=0.1:1.5"], "orifice.open_diameter_m"),
        (&["--vary", "hybrid_weight=0:1.5"], "control.hybrid_weight"),
        (
            &["--vary", "omega_rad_s=2:9"],
            "what the band objectives sweep",
        ),
        (
            &["--vary", "cutoff_rad_s=2:50", "--objective", "wk-rms"],
            "--objective wk-rms",
        ),
        (
            &[
                "--vary",
                "cutoff_rad_s=2:50",
                "--pareto",
                "vdv,mean-transmissibility",
            ],
            "measured over a road",
        ),
        (
            &["--vary", "cutoff_rad_s=2:50", "--constraint", "comfort<=1"],
            "--constraint comfort<=1: unknown metric `comfort`",
        ),
        (
            &[
                "--vary",
                "cutoff_rad_s=2:50",
                "--constraint",
                "travel_max_m<=0.05",
            ],
            "--constraint travel_max_m<=0.05",
        ),
        (
            &["--vary", "cutoff_rad_s=2:50", "--from", "0"],
            "the lowest driving frequency must be a number > 0",
        ),
        (
            &["--vary", "cutoff_rad_s=2:50", "--robust-radius", "0"],
            "--robust-radius 0: 0: the robust radius is a fraction",
        ),
        (
            &["--vary", "cutoff_rad_s=2:50", "--robust-radius", "0.7"],
            "--robust-radius 0.7: 0.7: the robust radius is a fraction",
        ),
        (
            &["--vary", "cutoff_rad_s=2:50", "--robust-radius", "NaN"],
            "--robust-radius NaN",
        ),
    ];
    for (args, want) in cases {
        let dir = TempDir::new().unwrap();
        let best = dir.path().join("best.toml");
        let plots = dir.path().join("plots");
        let mut cmd = airspring();
        cmd.args([
            "optimize",
            "--law",
            "approach-cutoff",
            "--orifice-in",
            "0.5",
        ]);
        cmd.args(*args);
        if !args.contains(&"--objective") && !args.contains(&"--pareto") {
            cmd.args(["--objective", "mean-transmissibility"]);
        }
        if !args.contains(&"--pareto") {
            cmd.arg("--out").arg(&best);
        }
        cmd.arg("--plot").arg(&plots);
        cmd.assert().code(2).stderr(predicate::str::contains(*want));
        assert!(!best.exists() && !plots.exists(), "{args:?} wrote a file");
    }
}

#[test]
fn an_unknown_objective_is_refused_by_its_list() {
    airspring()
        .args([
            "optimize",
            "--vary",
            "cutoff_rad_s=2:50",
            "--objective",
            "comfort",
        ])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("comfort"))
        .stderr(predicate::str::contains("mean-transmissibility"));
}

/// Road objectives: `wk-rms` over `--road`, under a travel constraint; the
/// objective is the Wk-weighted rms that `ride` reports for the written best config
/// (the same road, distance and settle time), and a 2-parameter `--pareto` on the
/// road returns a front sorted by its first metric.
#[test]
fn road_objectives_are_the_rides_metrics() {
    let dir = TempDir::new().unwrap();
    let best = dir.path().join("best.toml");
    let out = airspring()
        .args([
            "optimize",
            "--law",
            "skyhook",
            "--road",
            "iso8608:C",
            "--distance",
            "100",
            "--vary",
            "orifice_in=0.2:0.9",
            "--objective",
            "wk-rms",
            "--constraint",
            "travel_max_m<=0.1",
            "--samples",
            "5",
            "--json",
            "--out",
            best.to_str().unwrap(),
        ])
        .assert()
        .success();
    let v = json_of(&out.get_output().stdout);
    let objective = v["objective"].as_f64().unwrap();
    let ride = airspring()
        .args([
            "ride",
            best.to_str().unwrap(),
            "--distance",
            "100",
            "--json",
        ])
        .assert()
        .success();
    let r = json_of(&ride.get_output().stdout);
    let r = if r.is_array() { r[0].clone() } else { r };
    assert_eq!(
        r["body_accel_wk_rms_m_s2"].as_f64().unwrap(),
        objective,
        "{r}"
    );

    let out = airspring()
        .args([
            "optimize",
            "--law",
            "hybrid-hook",
            "--road",
            "iso8608:C",
            "--distance",
            "100",
            "--vary",
            "hybrid_weight=0:1",
            "--vary",
            "orifice_in=0.2:0.9",
            "--pareto",
            "wk-rms,tire_load_ratio_rms",
            "--samples",
            "8",
            "--json",
        ])
        .assert()
        .success();
    let v = json_of(&out.get_output().stdout);
    let front = v["front"].as_array().unwrap();
    assert!(!front.is_empty());
    let mut last = (f64::NEG_INFINITY, f64::INFINITY);
    for p in front {
        let (a, b) = (
            p["wk-rms"].as_f64().unwrap(),
            p["tire_load_ratio_rms"].as_f64().unwrap(),
        );
        // Non-dominated, sorted by the first metric: the second falls.
        assert!(a >= last.0 && b <= last.1, "{p}");
        last = (a, b);
    }
}

/// Issue 18 items 9 and 12: a band the optimiser cannot measure over, and a road too
/// short for the ride's metrics, are refused before any run (exit 2, the flag and the
/// value named), as `sweep` and `ride` refuse them; nothing is written.
#[test]
fn an_unmeasurable_band_or_a_too_short_road_is_refused_up_front() {
    let cases: &[(&[&str], &[&str])] = &[
        (
            &["--vary", "cutoff_rad_s=2:50", "--omega", "0.001"],
            &[
                "--omega 0.001",
                "terrain.omega_rad_s = 0.001",
                "at least one period",
            ],
        ),
        (
            &["--vary", "cutoff_rad_s=2:50", "--from", "1e-9"],
            &[
                "--from ",
                "terrain.omega_rad_s = 1e-9",
                "at least one period",
            ],
        ),
        (
            &["--vary", "orifice_in=0.1:0.9", "--to", "2000"],
            &[
                "--to 2000",
                "terrain.omega_rad_s = 2000",
                "20 steps a period",
            ],
        ),
        (
            &[
                "--vary",
                "orifice_in=0.1:0.9",
                "--road",
                "iso8608:C",
                "--distance",
                "1",
                "--objective",
                "wk-rms",
            ],
            &[
                "--road iso8608:C --distance 1",
                "0 sample(s) after the settle time",
            ],
        ),
    ];
    for (args, want) in cases {
        let dir = TempDir::new().unwrap();
        let best = dir.path().join("best.toml");
        let plots = dir.path().join("plots");
        let mut cmd = airspring();
        cmd.args(["optimize", "--law", "approach-cutoff", "--samples", "2"]);
        cmd.args(*args);
        if !args.contains(&"--objective") {
            cmd.args(["--objective", "mean-transmissibility"]);
        }
        cmd.arg("--out").arg(&best).arg("--plot").arg(&plots);
        let out = cmd.assert().code(2);
        let err = String::from_utf8_lossy(&out.get_output().stderr).to_string();
        for w in *want {
            assert!(err.contains(w), "{args:?}: `{w}` not in {err}");
        }
        assert!(!best.exists() && !plots.exists(), "{args:?} wrote a file");
    }
    // The same frequency, refused by `sweep` with the same rule.
    airspring()
        .args(["sweep", "--from", "0.001", "--to", "0.002", "--points", "2"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("at least one period"));
}

/// Issue 18 item 14: with constraints no design meets, the JSON says the best is not
/// feasible (the text says it violates them least).
#[test]
fn an_infeasible_best_is_flagged_in_the_json() {
    let args = [
        "optimize",
        "--law",
        "approach",
        "--vary",
        "orifice_in=0.1:0.9",
        "--objective",
        "mean-transmissibility",
        "--constraint",
        "max-transmissibility<=0.01",
        "--points",
        "3",
        "--samples",
        "3",
    ];
    let out = airspring().args(args).arg("--json").assert().success();
    let v = json_of(&out.get_output().stdout);
    assert_eq!(v["feasible"], false, "{v}");
    airspring()
        .args(args)
        .assert()
        .success()
        .stdout(predicate::str::contains("no design met the constraints"));
}

/// Issue 18 item 14: the help says how road metrics run, not that they do not exist.
#[test]
fn the_help_says_road_metrics_take_a_road() {
    airspring()
        .args(["optimize", "--help"])
        .assert()
        .success()
        .stdout(predicate::str::contains("does not have yet").not())
        .stdout(predicate::str::contains("--road SPEC"));
}
