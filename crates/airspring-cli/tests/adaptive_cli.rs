//! The adaptive integrator through the real binary: the TOML default, the JSON
//! report's event and steady-state fields, and `converge`.

mod common;
use common::airspring;

#[test]
fn a_toml_config_runs_adaptive_and_reports_events_and_steady_state() {
    let dir = tempfile::tempdir().unwrap();
    let cfg = dir.path().join("open.toml");
    std::fs::write(
        &cfg,
        "[orifice]\nopen_diameter_m = 0.0127\n[control]\nlaw = \"approach\"\n[terrain]\nomega_rad_s = 6.0\n",
    )
    .unwrap();
    let out = airspring()
        .args(["simulate", cfg.to_str().unwrap(), "--json"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["integrator"], "adaptive");
    assert!(v["rhs_evaluations"].as_u64().unwrap() < 12_000);
    assert!(v["events"].as_u64().unwrap() > 0);
    assert!(v["cycles"].as_u64().unwrap() >= 4);
    assert_eq!(v["steady_state"], true);
    // The golden thesis run of the same case (shared/data/golden/
    // law2-orifice0.5in-omega6.stdout.txt: TRANS_FINAL = 1.288637523722677), within the
    // 0.5% the adaptive and thesis integrators agree to.
    let t = v["transmissibility"].as_f64().unwrap();
    assert!((t / 1.288637523722677 - 1.0).abs() < 5e-3, "{t}");
}

#[test]
fn the_embedded_vehicle_stays_in_thesis_mode() {
    let out = airspring().args(["simulate", "--json"]).output().unwrap();
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["integrator"], "thesis");
    assert_eq!(v["rhs_evaluations"], 120_009);
    assert!(v["steady_state"].is_null());
    assert!(v["cycles"].as_u64().unwrap() == 7);
}

#[test]
fn converge_prints_the_table_for_a_law() {
    let out = airspring()
        .args(["converge", "--law", "position", "--omega", "6"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    for row in [
        "reference T",
        "adaptive rtol 1e-6",
        "thesis h 0.0002 s",
        "rk4 h 0.0001 s",
        "thesis mode",
    ] {
        assert!(text.contains(row), "{row} missing in\n{text}");
    }
}

#[test]
fn converge_refuses_an_input_without_a_transmissibility() {
    // On a flat road every run's T is 0/0: the table printed NaN.
    let dir = tempfile::tempdir().unwrap();
    let cfg = dir.path().join("flat.toml");
    std::fs::write(&cfg, "[terrain]\nkind = \"flat\"\n").unwrap();
    airspring()
        .arg("converge")
        .arg(&cfg)
        .assert()
        .code(2)
        .stdout(predicates::prelude::PredicateBooleanExt::not(
            predicates::str::contains("NaN"),
        ))
        .stderr(predicates::str::contains("terrain.kind = flat"));
}
