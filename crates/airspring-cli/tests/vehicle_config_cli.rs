//! Issue 21 §1 on the real binary: the vehicle's configuration (`[vehicle] kind`,
//! `[body]`, `[anti_roll_bar]`, `[corner.*]` overrides) is documented by `init`,
//! and every bad value, vehicle table under a corner or corner the kind lacks is
//! refused at load with exit code 2, naming the key, writing nothing.

use tempfile::TempDir;

mod common;
use common::{airspring, write};

/// `simulate CONFIG --out run.csv` exits 2, names every needle, and writes no CSV.
fn refuses(config: &str, needles: &[&str]) {
    let dir = TempDir::new().unwrap();
    let path = write(dir.path(), "car.toml", config);
    let out = dir.path().join("run.csv");
    let o = airspring()
        .args(["simulate", &path, "--out"])
        .arg(&out)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{config}: {stderr}");
    for n in needles {
        assert!(stderr.contains(n), "{config}: `{n}` not in {stderr}");
    }
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(!out.exists(), "{config}: wrote its CSV");
}

#[test]
fn init_documents_the_vehicle_tables_and_its_config_reads_back_with_overrides() {
    let out = airspring().arg("init").assert().success();
    let text = String::from_utf8_lossy(&out.get_output().stdout).to_string();
    for needle in [
        "[body]",
        "[anti_roll_bar]",
        "kind = \"quarter\"",
        "[corner.front.<table>]",
        "[corner.front_left.<table>]",
        "# [corner.rear.air_spring]",
        "air_spring, orifice, control, pipe, gas, iso6358, stops, valve, levelling, spring_table",
    ] {
        assert!(text.contains(needle), "init lacks {needle}");
    }
    // The written config, made a full car with a per-axle override (and without the
    // thesis's dead band, which the vehicle refuses), loads and runs as the vehicle.
    let dir = TempDir::new().unwrap();
    let car = text
        .replace("kind = \"quarter\"", "kind = \"full\"")
        .replace("dead_band = 0.015", "dead_band = 0.0")
        + "\n[corner.rear.air_spring]\naccumulator_volume_m3 = 0.003\n";
    let path = write(dir.path(), "car.toml", &car);
    let o = airspring()
        .args(["simulate", &path, "--json"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["vehicle"], "full");
}

#[test]
fn a_bad_corner_value_is_named_by_the_corners_full_key() {
    refuses(
        "[vehicle]\nkind = \"full\"\n[corner.rear.air_spring]\naccumulator_volume_m3 = -0.003\n",
        &[
            "corner.rear.air_spring.accumulator_volume_m3 = -0.003",
            "must be > 0",
        ],
    );
    refuses(
        "[vehicle]\nkind = \"full\"\n[corner.front_left.control]\nlaw = \"law9\"\n",
        &["corner.front_left.control.law = \"law9\"", "approach"],
    );
    refuses(
        "[vehicle]\nkind = \"half-pitch\"\n[corner.rear.orifice]\nopen_diameter_m = \"wide\"\n",
        &["corner.rear.orifice.open_diameter_m = \"wide\": expected a number"],
    );
}

#[test]
fn a_corner_the_kind_lacks_is_refused_naming_it() {
    refuses(
        "[vehicle]\nkind = \"half-pitch\"\n[corner.front_left.air_spring]\naccumulator_volume_m3 = 0.003\n",
        &["corner.front_left", "a half-pitch car has no front_left", "front, rear"],
    );
    refuses(
        "[corner.rear.air_spring]\naccumulator_volume_m3 = 0.003\n",
        &["corner.rear", "a quarter car has one corner"],
    );
    refuses(
        "[vehicle]\nkind = \"full\"\n[corner.middle.air_spring]\naccumulator_volume_m3 = 0.003\n",
        &["corner.middle: no such axle or corner"],
    );
    refuses("[vehicle]\nkind = \"lorry\"\n", &["lorry", "half-pitch"]);
}

#[test]
fn the_vehicles_own_tables_are_refused_under_a_corner() {
    for (table, named) in [
        ("[corner.rear.run]\nduration_s = 1.0\n", "corner.rear.run"),
        ("[corner.rear.solver]\nrtol = 1e-6\n", "corner.rear.solver"),
        (
            "[corner.rear.terrain]\nspeed_m_s = 5.0\n",
            "corner.rear.terrain",
        ),
        (
            "[corner.front.vehicle]\nsprung_mass_kg = 100.0\n",
            "corner.front.vehicle.sprung_mass_kg",
        ),
    ] {
        refuses(
            &format!("[vehicle]\nkind = \"full\"\n{table}"),
            &[named, "the vehicle's"],
        );
    }
}

#[test]
fn the_body_and_bars_are_checked() {
    for (key, value) in [
        ("mass_kg", "0.0"),
        ("pitch_inertia_kg_m2", "-1.0"),
        ("cg_to_front_axle_m", "0.0"),
        ("track_rear_m", "-1.5"),
    ] {
        refuses(
            &format!("[vehicle]\nkind = \"full\"\n[body]\n{key} = {value}\n"),
            &[&format!("body.{key} = "), "must be > 0"],
        );
    }
    refuses(
        "[vehicle]\nkind = \"full\"\n[anti_roll_bar]\nrear_n_m_rad = 1e12\n",
        &["anti_roll_bar.rear_n_m_rad = 1e12", "must lie in"],
    );
}
