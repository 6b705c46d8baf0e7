//! Issue 21 on the real binary: `simulate` on a half or full car runs the vehicle
//! (not the quarter car), reports each corner and the body, writes its CSV with
//! units in every column, and refuses what only a quarter car has.

use tempfile::TempDir;

mod common;
use common::{airspring, json_of, refused_writing_nothing, write};

/// What the vehicle's corners need of the thesis tables: no dead band, adaptive.
const NETWORK: &str = "[orifice]\ndead_band = 0.0\n[solver]\nintegrator = \"adaptive\"\n";

/// A full car whose corners are uncoupled (I_pitch = M·a·b, I_roll = M·(t/2)²) with
/// the CG off the middle, so the front and rear corners carry different masses.
fn decoupled_full_car() -> String {
    let (m, a, b, t) = (1200.0_f64, 1.0_f64, 1.5_f64, 1.5_f64);
    format!(
        "[vehicle]\nkind = \"full\"\n{NETWORK}[body]\nmass_kg = {m}\npitch_inertia_kg_m2 = {}\nroll_inertia_kg_m2 = {}\ncg_to_front_axle_m = {a}\ncg_to_rear_axle_m = {b}\ntrack_front_m = {t}\ntrack_rear_m = {t}\n",
        m * a * b,
        m * (t / 2.0) * (t / 2.0),
    )
}

#[test]
fn a_decoupled_full_car_gives_each_corner_the_quarter_cars_transmissibility() {
    let dir = TempDir::new().unwrap();
    let car = write(dir.path(), "car.toml", &decoupled_full_car());
    let v = json_of(airspring().args(["simulate", &car, "--json"]));
    assert_eq!(v["vehicle"], "full");
    let corners = v["corners"].as_array().unwrap();
    let names: Vec<&str> = corners
        .iter()
        .map(|c| c["corner"].as_str().unwrap())
        .collect();
    assert_eq!(
        names,
        ["front_left", "front_right", "rear_left", "rear_right"]
    );
    // Each corner's share of the body: M·b/(2L) in front, M·a/(2L) behind.
    let (m, a, b) = (1200.0, 1.0, 1.5);
    let quarter = |mass_kg: f64| {
        let q = write(
            dir.path(),
            "quarter.toml",
            &format!("[vehicle]\nsprung_mass_kg = {mass_kg}\n{NETWORK}"),
        );
        let j = json_of(airspring().args(["simulate", &q, "--json"]));
        j["transmissibility"].as_f64().unwrap()
    };
    let front = quarter(m * b / (2.0 * (a + b)));
    let rear = quarter(m * a / (2.0 * (a + b)));
    assert!((front - rear).abs() > 1e-3, "the shares should differ");
    for c in corners {
        let t = c["transmissibility"].as_f64().unwrap();
        let name = c["corner"].as_str().unwrap();
        let want = if name.starts_with("front") {
            front
        } else {
            rear
        };
        assert!(
            (t - want).abs() < 1e-4,
            "{name}: {t} against the quarter car's {want}"
        );
        for key in [
            "transmissibility_body_road",
            "travel_min_m",
            "travel_max_m",
            "tire_force_min_n",
            "tire_force_max_n",
            "air_mass_drift_rel",
        ] {
            assert!(c[key].as_f64().unwrap().is_finite(), "{name}.{key}");
        }
        assert_eq!(c["lift_off"], false);
        assert!(c["events"].is_u64());
    }
    for key in [
        "heave_min_m",
        "heave_max_m",
        "pitch_max_rad",
        "roll_max_rad",
        "heave_acceleration_rms_m_s2",
        "pitch_acceleration_rms_rad_s2",
        "roll_acceleration_rms_rad_s2",
    ] {
        assert!(v["body"][key].as_f64().unwrap().is_finite(), "body.{key}");
    }
    assert!(v["body"]["heave_acceleration_rms_m_s2"].as_f64().unwrap() > 0.0);
}

#[test]
fn the_vehicles_csv_has_units_in_every_column_and_no_nan() {
    let dir = TempDir::new().unwrap();
    let car = write(
        dir.path(),
        "car.toml",
        &format!("[vehicle]\nkind = \"half-pitch\"\n{NETWORK}"),
    );
    let csv = dir.path().join("run.csv");
    let out = airspring()
        .args(["simulate", &car, "--out"])
        .arg(&csv)
        .assert()
        .success();
    // The table names the corners.
    let table = String::from_utf8_lossy(&out.get_output().stdout).to_string();
    assert!(table.contains("half-pitch car"), "{table}");
    assert!(table.contains("front") && table.contains("rear"), "{table}");
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(&header[..4], ["time_s", "heave_m", "pitch_rad", "roll_rad"]);
    for col in ["front_travel_m", "rear_travel_m", "rear_tire_force_n"] {
        assert!(header.contains(&col), "{col} not in {header:?}");
    }
    let units = ["_s", "_m", "_rad", "_m_s2", "_rad_s2", "_n", "_pa", "_kg_s"];
    for h in &header {
        assert!(units.iter().any(|u| h.ends_with(u)), "{h}: no unit");
    }
    let mut rows = 0;
    for line in lines {
        let cells: Vec<&str> = line.split(',').collect();
        assert_eq!(cells.len(), header.len(), "{line}");
        for c in cells {
            let v: f64 = c.parse().unwrap();
            assert!(v.is_finite(), "{line}");
        }
        rows += 1;
    }
    assert!(rows > 100, "{rows} rows");
}

#[test]
fn the_quarter_cars_own_outputs_are_refused_on_a_vehicle() {
    let dir = TempDir::new().unwrap();
    let car = write(
        dir.path(),
        "car.toml",
        &format!("[vehicle]\nkind = \"full\"\n{NETWORK}"),
    );
    for (flag, file) in [("--thesis-out", "out.dat"), ("--plot", "run.png")] {
        refused_writing_nothing(
            airspring().args(["simulate", &car, "--out", "run.csv", flag, file]),
            &[flag, "vehicle.kind = \"full\"", "quarter"],
        );
    }
}

#[test]
fn a_config_the_vehicle_refuses_is_named_by_its_key() {
    let dir = TempDir::new().unwrap();
    // The thesis's dead band (the default) and a fixed-step integrator.
    let band = write(dir.path(), "band.toml", "[vehicle]\nkind = \"full\"\n");
    refused_writing_nothing(
        airspring().args(["simulate", &band, "--out", "run.csv"]),
        &["orifice.dead_band", "must be 0 on a vehicle"],
    );
    let rk4 = write(
        dir.path(),
        "rk4.toml",
        "[vehicle]\nkind = \"half-roll\"\n[orifice]\ndead_band = 0.0\n[solver]\nintegrator = \"rk4\"\n",
    );
    refused_writing_nothing(
        airspring().args(["simulate", &rk4, "--json", "--out", "run.csv"]),
        &["solver.integrator = \"rk4\"", "must be \"adaptive\""],
    );
}
