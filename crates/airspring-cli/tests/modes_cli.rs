//! `airspring modes` (issue 21) on the real binary: a decoupled full car's body
//! modes at the quarter car's closed-spring frequency, the JSON's keys, the CSV,
//! and what the vehicle refuses.

mod common;

use std::f64::consts::TAU;

use airspring::analysis::linear_ride::LinearQuarterCar;
use airspring::Parameters;
use common::{airspring, json_of, refused_naming, refused_writing_nothing, write};

const FULL_CAR: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../examples/data/full-car.toml"
);

/// The thesis quarter car's damped bounce on its closed spring (Hz): |λ|/2π of the
/// root near the undamped bounce of the characteristic polynomial of MODEL.md's
/// linear quarter car, (m_s λ² + c_s λ + k)(m_t λ² + (c_s + c_t) λ + k + k_t) − (c_s λ + k)²,
/// by Newton's method from the undamped closed form.
fn closed_bounce_hz() -> f64 {
    let car = LinearQuarterCar::closed(&Parameters::thesis());
    let (k, kt) = (car.spring_stiffness_n_m, car.tire_stiffness_n_m);
    let (cs, ct) = (car.spring_damping_n_s_m, car.tire_damping_n_s_m);
    let (ms, mt) = (car.sprung_mass_kg, car.tire_mass_kg);
    let p = k / ms + (k + kt) / mt;
    let d = (p * p - 4.0 * k * kt / (ms * mt)).sqrt();
    // Complex numbers as (re, im).
    let mul = |a: (f64, f64), b: (f64, f64)| (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0);
    let add = |a: (f64, f64), b: (f64, f64)| (a.0 + b.0, a.1 + b.1);
    let div = |a: (f64, f64), b: (f64, f64)| {
        let n = b.0 * b.0 + b.1 * b.1;
        ((a.0 * b.0 + a.1 * b.1) / n, (a.1 * b.0 - a.0 * b.1) / n)
    };
    let quad = |a: f64, b: f64, c: f64, l: (f64, f64)| {
        add(mul((a, 0.0), mul(l, l)), add(mul((b, 0.0), l), (c, 0.0)))
    };
    let f = |l: (f64, f64)| {
        let x = quad(ms, cs, k, l);
        let y = quad(mt, cs + ct, k + kt, l);
        let z = quad(0.0, cs, k, l);
        add(mul(x, y), mul((-1.0, 0.0), mul(z, z)))
    };
    let mut l: (f64, f64) = (0.0, ((p - d) / 2.0).sqrt());
    for _ in 0..50 {
        let h = 1e-7 * (l.0.hypot(l.1));
        let slope = div(
            add(f(add(l, (h, 0.0))), mul((-1.0, 0.0), f(add(l, (-h, 0.0))))),
            (2.0 * h, 0.0),
        );
        l = add(l, mul((-1.0, 0.0), div(f(l), slope)));
    }
    l.0.hypot(l.1) / TAU
}

#[test]
fn a_decoupled_full_car_bounces_pitches_and_rolls_at_the_quarter_cars_frequency() {
    let v = json_of(airspring().args(["modes", FULL_CAR, "--json"]));
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 7, "{v:#}");
    let f = closed_bounce_hz();
    for name in ["bounce", "pitch", "roll"] {
        let m = modes
            .iter()
            .find(|m| m["name"] == name)
            .unwrap_or_else(|| panic!("no {name} in {v:#}"));
        let hz = m["frequency_hz"].as_f64().unwrap();
        assert!((hz - f).abs() <= 1e-3 * f, "{name}: {hz} Hz, not {f} Hz");
        let zeta = m["damping_ratio"].as_f64().unwrap();
        assert!(zeta > 0.0 && zeta < 1.0, "{name}: damping ratio {zeta}");
    }
    // Units-free keys; the shape names every coordinate of the full car.
    let first = modes[0].as_object().unwrap();
    let keys: Vec<&str> = first.keys().map(String::as_str).collect();
    assert_eq!(keys, ["name", "frequency_hz", "damping_ratio", "shape"]);
    let shape = first["shape"].as_object().unwrap();
    for c in [
        "heave",
        "pitch",
        "roll",
        "front_left_wheel",
        "rear_right_wheel",
    ] {
        assert!(shape.contains_key(c), "{c} not in {shape:?}");
    }
}

#[test]
fn the_modes_csv_and_table_carry_units() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("modes.csv");
    let text = String::from_utf8(
        airspring()
            .args(["modes", FULL_CAR, "--out", csv.to_str().unwrap()])
            .assert()
            .success()
            .get_output()
            .stdout
            .clone(),
    )
    .unwrap();
    assert!(text.contains("frequency (Hz)"), "{text}");
    assert!(text.contains("pitch (rad)"), "{text}");
    let written = std::fs::read_to_string(&csv).unwrap();
    let mut lines = written.lines();
    assert!(
        lines
            .next()
            .unwrap()
            .starts_with("name,frequency_hz,damping_ratio"),
        "{written}"
    );
    assert_eq!(lines.count(), 7, "{written}");
}

#[test]
fn a_quarter_car_has_its_bounce_and_wheel_hop() {
    let dir = tempfile::tempdir().unwrap();
    let path = write(
        dir.path(),
        "q.toml",
        "[orifice]\ndead_band = 0.0\n[solver]\nintegrator = \"adaptive\"\n",
    );
    let v = json_of(airspring().args(["modes", &path, "--json"]));
    let names: Vec<&str> = v["modes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["bounce", "single wheel hop"], "{v:#}");
    let hz = v["modes"][0]["frequency_hz"].as_f64().unwrap();
    let f = closed_bounce_hz();
    assert!((hz - f).abs() <= 1e-3 * f, "{hz} Hz, not {f} Hz");
}

#[test]
fn what_the_vehicle_refuses_is_named_and_nothing_is_written() {
    // The embedded thesis vehicle runs the thesis's dead band and integrator.
    refused_writing_nothing(
        airspring().args(["modes", "--out", "m.csv"]),
        &["orifice.dead_band = 0.015", "solver.integrator"],
    );
    refused_naming(
        airspring().args(["modes", FULL_CAR, "--orifice", "half"]),
        &["--orifice", "half"],
    );
    let dir = tempfile::tempdir().unwrap();
    let path = write(
        dir.path(),
        "bad.toml",
        "[vehicle]\nkind = \"full\"\n[body]\nroll_inertia_kg_m2 = 0.0\n[orifice]\ndead_band = 0.0\n[solver]\nintegrator = \"adaptive\"\n",
    );
    refused_naming(
        airspring().args(["modes", &path]),
        &["body.roll_inertia_kg_m2 = 0"],
    );
}

#[test]
fn an_open_orifice_is_linearised_on_a_pipe_and_refused_on_a_square_root_restriction() {
    // The thesis flow goes as √Δp: no finite slope at rest, so no linearisation.
    refused_naming(
        airspring().args(["modes", FULL_CAR, "--orifice", "open"]),
        &[
            "--orifice open",
            "solver.flow_model = \"thesis\"",
            "front_left",
        ],
    );
    // A pipe's laminar friction has one: the open spring sees the accumulator's volume
    // too, so the body's bounce falls below the closed spring's.
    let dir = tempfile::tempdir().unwrap();
    let path = write(
        dir.path(),
        "pipe.toml",
        "[vehicle]\nkind = \"full\"\n[orifice]\ndead_band = 0.0\n[solver]\nintegrator = \"adaptive\"\nflow_model = \"pipe\"\n",
    );
    let bounce = |orifice: &str| {
        let v = json_of(airspring().args(["modes", &path, "--orifice", orifice, "--json"]));
        v["modes"]
            .as_array()
            .unwrap()
            .iter()
            .find(|m| m["name"] == "bounce")
            .unwrap_or_else(|| panic!("no bounce in {v:#}"))["frequency_hz"]
            .as_f64()
            .unwrap()
    };
    let (closed, open) = (bounce("closed"), bounce("open"));
    assert!(
        (closed - closed_bounce_hz()).abs() <= 1e-3 * closed,
        "{closed}"
    );
    assert!(open < 0.8 * closed, "open {open} Hz, closed {closed} Hz");
}
