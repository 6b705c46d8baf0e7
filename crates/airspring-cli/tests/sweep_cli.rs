//! `airspring sweep` and `airspring figures` on the real binary: the CSV's
//! header and units, thread-count independence, plots, bad input (exit 2 and
//! nothing written). Few points, so the file runs in seconds in release.

use std::path::Path;

use predicates::prelude::*;

mod common;
use common::{airspring, write};

const HEADER: &str = "configuration,omega_rad_s,frequency_hz,transmissibility,transmissibility_maxmin,transmissibility_body_road,sprung_response_hz,tire_response_hz,dominant_response_hz,dominant_ratio,stroke_exceeded";

#[test]
fn sweep_csv_has_units_in_its_header_and_a_configuration_column() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("sweep.csv");
    airspring()
        .args([
            "sweep", "--from", "4", "--to", "16", "--points", "3", "--log",
        ])
        .args(["--config", "closed", "--config", "mechanical", "--out"])
        .arg(&out)
        .assert()
        .success()
        .stdout(
            predicate::str::contains("resonance (Hz)").and(predicate::str::contains("mechanical")),
        )
        // stderr is a pipe here, not a terminal: no progress bar.
        .stderr(predicate::str::contains("sweeping").not());
    let text = std::fs::read_to_string(&out).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some(HEADER));
    // The header is the library's sweep table, the one list Python's DataFrame has.
    assert_eq!(
        airspring::table::names_of(&airspring::io::sweep_csv::SWEEP_COLUMNS).join(","),
        HEADER
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 6);
    let configs: Vec<&str> = rows.iter().map(|r| r[0]).collect();
    assert_eq!(
        configs,
        [
            "closed",
            "closed",
            "closed",
            "mechanical",
            "mechanical",
            "mechanical"
        ]
    );
    let omegas: Vec<f64> = rows.iter().take(3).map(|r| r[1].parse().unwrap()).collect();
    assert_eq!(omegas, [4.0, 8.0, 16.0]);
    let hz: f64 = rows[1][2].parse().unwrap();
    assert!((hz - 8.0 / std::f64::consts::TAU).abs() < 1e-12);
    assert!(!text.contains("NaN") && !text.contains("inf"), "{text}");
}

#[test]
fn sweep_without_out_writes_csv_to_stdout_and_numbers_do_not_depend_on_threads() {
    let run = |threads: &str| {
        let out = airspring()
            .env("RAYON_NUM_THREADS", threads)
            .args(["sweep", "--from", "6", "--to", "14", "--points", "3"])
            .args(["--config", "law1", "--config", "law2"])
            .output()
            .unwrap();
        assert!(out.status.success());
        String::from_utf8(out.stdout).unwrap()
    };
    let one = run("1");
    assert!(one.starts_with(HEADER), "{one}");
    assert_eq!(one.lines().count(), 1 + 6);
    assert_eq!(one, run("2"));
}

#[test]
fn a_thesis_input_file_sweeps_like_the_embedded_vehicle() {
    // The embedded default is the thesis input converted exactly.
    let input = Path::new(env!("CARGO_MANIFEST_DIR")).join("../airspring/src/io/thesis-input.dat");
    let args = ["sweep", "--from", "5", "--to", "10", "--points", "2"];
    let from_file = airspring().args(args).arg(&input).output().unwrap();
    let embedded = airspring().args(args).output().unwrap();
    assert!(from_file.status.success());
    let text = String::from_utf8(from_file.stdout).unwrap();
    assert!(
        text.lines().nth(1).unwrap().starts_with("passive,5,"),
        "{text}"
    );
    assert_eq!(text, String::from_utf8(embedded.stdout).unwrap());
}

#[test]
fn sweep_plots_png_and_svg() {
    let dir = tempfile::tempdir().unwrap();
    for name in ["t.png", "t.svg"] {
        let plot = dir.path().join(name);
        airspring()
            .args([
                "sweep", "--from", "4", "--to", "12", "--points", "3", "--log",
            ])
            .args(["--config", "closed", "--config", "accumulated", "--out"])
            .arg(dir.path().join("t.csv"))
            .arg("--plot")
            .arg(&plot)
            .assert()
            .success();
        let bytes = std::fs::read(&plot).unwrap();
        if name.ends_with("png") {
            assert_eq!(&bytes[1..4], b"PNG");
        } else {
            let svg = String::from_utf8(bytes).unwrap();
            assert!(svg.contains("<svg"));
            assert!(svg.contains("driving frequency f (Hz)"), "x axis label");
            assert!(svg.contains("transmissibility T"), "y axis label");
            assert!(svg.contains("accumulated (0.5 in orifice open)"), "legend");
        }
    }
}

fn assert_bad(args: &[&str], needle: &str) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("never.csv");
    airspring()
        .args(args)
        .arg("--out")
        .arg(&out)
        .assert()
        .code(2)
        .stderr(predicate::str::contains(needle));
    assert!(!out.exists(), "{args:?} wrote {}", out.display());
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        0,
        "{args:?} left files"
    );
}

#[test]
fn bad_sweep_input_names_the_flag_and_value_and_writes_nothing() {
    let grid = ["sweep", "--from", "4", "--to", "12", "--points", "3"];
    assert_bad(
        &["sweep", "--from", "4", "--to", "12", "--points", "0"],
        "--points 0",
    );
    assert_bad(
        &["sweep", "--from", "-1", "--to", "12", "--points", "3"],
        "--from -1",
    );
    assert_bad(
        &["sweep", "--from", "4", "--to", "2", "--points", "3"],
        "--to 2",
    );
    assert_bad(
        &["sweep", "--from", "4", "--to", "NaN", "--points", "3"],
        "--to NaN",
    );
    assert_bad(&[&grid[..], &["--config", "bogus"]].concat(), "bogus");
    assert_bad(
        &[&grid[..], &["--law", "position", "--config", "closed"]].concat(),
        "--law",
    );
    assert_bad(
        &[&grid[..], &["--config", "accumulated", "--orifice-in", "2"]].concat(),
        "orifice",
    );
    assert_bad(
        &[&grid[..], &["--config", "law2", "--orifice-in", "-0.5"]].concat(),
        "--orifice-in -0.5",
    );
    assert_bad(&[&grid[..], &["--plot", "x.pdf"]].concat(), ".png or .svg");
    assert_bad(
        &[&grid[..], &["no/such/file.toml"]].concat(),
        "no/such/file.toml",
    );
}

#[test]
fn figures_writes_plots_csv_and_summary_and_reports_each_file() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("figs");
    let assert = airspring()
        .args(["figures", "--points", "4", "--out"])
        .arg(&out)
        .assert()
        .success();
    let stdout = String::from_utf8(assert.get_output().stdout.clone()).unwrap();
    let stderr = String::from_utf8(assert.get_output().stderr.clone()).unwrap();
    for stem in [
        "fig13-16-accumulated-vs-closed",
        "fig18-law1",
        "fig18-law1-dominant-ratio",
        "fig22-law2",
        "law2-cutoff",
        "fig23-air-vs-mechanical",
        "fig11-12-time-history-1.3hz",
        "fig19-20-law1-high-frequency",
    ] {
        for ext in ["png", "svg", "csv"] {
            let p = out.join(format!("{stem}.{ext}"));
            assert!(
                std::fs::metadata(&p).unwrap().len() > 100,
                "{}",
                p.display()
            );
            // One `wrote PATH (WHAT)` line per file on stderr, as every command reports.
            assert_eq!(
                stderr
                    .lines()
                    .filter(|l| l.starts_with(&format!("wrote {} (", p.display())))
                    .count(),
                1,
                "not announced once: {}\n{stderr}",
                p.display()
            );
        }
    }
    let csv = std::fs::read_to_string(out.join("transmissibility.csv")).unwrap();
    assert!(csv.starts_with(HEADER));
    // 4 grid points and 12 more around each curve's peak, for 6 curves.
    assert_eq!(csv.lines().count(), 1 + 6 * (4 + 12));
    let md = std::fs::read_to_string(out.join("summary.md")).unwrap();
    assert!(md.contains("| configuration | resonance (Hz) | peak T | T at 1 Hz | T at 2 Hz | T at 4 Hz | T < 1 (Hz) | subharmonic (Hz) |"), "{md}");
    for name in [
        "closed",
        "accumulated",
        "law1",
        "law2",
        "law2-cutoff",
        "mechanical",
    ] {
        assert!(
            md.contains(&format!("| {name} |")),
            "{name} missing in {md}"
        );
        assert!(
            stdout.lines().any(|l| l.starts_with(name)),
            "{name} missing in the table: {stdout}"
        );
    }
    assert!(!md.contains("NaN") && !csv.contains("NaN") && !csv.contains("inf"));
    assert!(md.contains("and 12 more around each curve's peak"), "{md}");

    // Figs. 19/20: the title and summary.md give the body's frequency by the same two
    // named measurements, with the same ratios.
    let svg = std::fs::read_to_string(out.join("fig19-20-law1-high-frequency.svg")).unwrap();
    let texts = svg_texts(&svg);
    let sub = texts
        .iter()
        .find(|t| t.starts_with("body (x_s): "))
        .unwrap_or_else(|| panic!("no body line in {texts:?}"));
    let line = md
        .lines()
        .find(|l| l.starts_with("- `fig19-20-law1-high-frequency`"))
        .unwrap();
    for how in ["by its spectrum's peak", "by its zero crossings"] {
        let ratio = |text: &str| {
            let before = &text[..text.find(how).unwrap_or_else(|| panic!("{how}: {text}"))];
            let x = before.rfind('×').unwrap();
            before[..x].rsplit(' ').next().unwrap().to_string()
        };
        assert_eq!(ratio(sub), ratio(line), "{how}: {sub} vs {line}");
    }

    // Log axes label both ends (0.318 and 7.96 Hz for 2–50 rad/s); no label is
    // written with a needless `.0`.
    let svg = std::fs::read_to_string(out.join("fig13-16-accumulated-vs-closed.svg")).unwrap();
    let texts = svg_texts(&svg);
    for end in ["0.318", "7.96"] {
        assert!(
            texts.iter().any(|t| t == end),
            "{end} not labelled: {texts:?}"
        );
    }
    for t in &texts {
        assert!(
            !(t.ends_with(".0") && t.parse::<f64>().is_ok()),
            "tick label {t}"
        );
    }
    assert!(
        !svg.contains("stroke-width=\"5\""),
        "no subject in Figs. 13/16"
    );

    // One line width per meaning: the subject (law 2, law 2 with the cut-off) wide
    // wherever it is in the list, the mechanical reference dashed.
    for (stem, subject_colour) in [("fig22-law2", "#9467BD"), ("law2-cutoff", "#FF7F0E")] {
        let svg = std::fs::read_to_string(out.join(format!("{stem}.svg"))).unwrap();
        let wide: Vec<&str> = svg
            .split("<polyline")
            .skip(1)
            .filter(|p| p.contains("stroke-width=\"5\""))
            .collect();
        assert!(!wide.is_empty(), "{stem}: no wide line");
        for p in wide {
            assert!(
                p.contains(&format!("stroke=\"{subject_colour}\"")),
                "{stem}: {}",
                &p[..80]
            );
        }
    }
}

/// The text of every `<text>` element of an SVG, with `&apos;` decoded.
fn svg_texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| {
            let body = &t[t.find('>')? + 1..];
            Some(body[..body.find("</text>")?].trim().replace("&apos;", "'"))
        })
        .collect()
}

#[test]
fn figures_rejects_too_few_points_and_creates_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("figs");
    airspring()
        .args(["figures", "--points", "1", "--out"])
        .arg(&out)
        .assert()
        .code(2)
        .stderr(predicate::str::contains("--points 1"));
    assert!(!out.exists());
}

/// The heavy car of issue 19 (350 kg on the thesis spring): law 2 has a 1/3
/// subharmonic near 2.3 Hz whose T (about 2.0) is larger than the driven
/// response's peak; the summary names the resonance of the driven response and
/// lists the subharmonic apart, and stderr names every point that did not become
/// periodic.
#[test]
fn a_subharmonic_point_is_not_called_the_resonance_and_unsteady_points_are_named() {
    let dir = tempfile::tempdir().unwrap();
    let cfg = write(
        dir.path(),
        "heavy.toml",
        "[vehicle]\nsprung_mass_kg = 350\n",
    );
    let out = dir.path().join("t.csv");
    let o = airspring()
        .args([
            "sweep", &cfg, "--from", "2", "--to", "50", "--points", "40", "--log",
        ])
        .args(["--config", "law2", "--out"])
        .arg(&out)
        .assert()
        .success();
    let o = o.get_output();
    let stdout = String::from_utf8_lossy(&o.stdout);
    let stderr = String::from_utf8_lossy(&o.stderr);
    let csv = std::fs::read_to_string(&out).unwrap();
    let col = |name: &str| HEADER.split(',').position(|c| c == name).unwrap();
    let (t, ratio, f) = (
        col("transmissibility"),
        col("dominant_ratio"),
        col("frequency_hz"),
    );
    let rows: Vec<Vec<&str>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    let num = |r: &Vec<&str>, i: usize| r[i].parse::<f64>().unwrap_or(f64::NAN);
    // The largest T of the whole curve is at a subharmonic point ...
    let top = rows
        .iter()
        .max_by(|a, b| num(a, t).total_cmp(&num(b, t)))
        .unwrap();
    assert!(num(top, ratio) < 0.5, "{top:?}");
    // ... and the driven response's peak, which the summary reports, is lower.
    let driven_peak = rows
        .iter()
        .filter(|r| num(r, ratio).is_nan() || num(r, ratio) >= 0.9)
        .map(|r| num(r, t))
        .fold(f64::MIN, f64::max);
    let line = stdout.lines().find(|l| l.starts_with("law2")).unwrap();
    let cells: Vec<&str> = line.split_whitespace().collect();
    let peak: f64 = cells[2].parse().unwrap();
    assert!(peak < num(top, t), "{line}");
    assert!(
        peak >= driven_peak - 1e-3,
        "{line}: driven points' largest T {driven_peak}"
    );
    assert!(line.contains("1/3"), "{line}");
    assert!(line.contains(&format!("{:.2}", num(top, f))), "{line}");
    // Every unsteady point is named on stderr, by its frequency.
    let warned = stderr
        .lines()
        .find(|l| l.contains("did not become periodic"))
        .unwrap_or_else(|| panic!("{stderr}"));
    assert!(
        warned.contains("law2") && warned.contains("2.0000"),
        "{warned}"
    );
}

/// Points that throw the body past its stroke (3 in of terrain around the
/// closed spring's resonance) are warned about, each by its frequency.
#[test]
fn points_that_leave_the_stroke_are_warned_about() {
    let dir = tempfile::tempdir().unwrap();
    let cfg = write(dir.path(), "big.toml", "[terrain]\namplitude_m = 0.0762\n");
    let o = airspring()
        .args([
            "sweep", &cfg, "--from", "9", "--to", "11", "--points", "3", "--config", "closed",
        ])
        .assert()
        .success();
    let o = o.get_output();
    let stderr = String::from_utf8_lossy(&o.stderr);
    let stdout = String::from_utf8_lossy(&o.stdout);
    let flagged = stdout.lines().filter(|l| l.ends_with(",true")).count();
    assert!(flagged > 0, "{stdout}");
    let warned = stderr
        .lines()
        .find(|l| l.contains("left the spring's stroke"))
        .unwrap_or_else(|| panic!("{stderr}"));
    assert!(warned.contains(&format!("{flagged} point(s)")), "{warned}");
}

/// `simulate --json` gives the body over the road beside the thesis's body over
/// the tire mass: the sprung amplitude over the road's, exactly.
#[test]
fn simulate_reports_body_over_road_beside_body_over_tire() {
    let v = common::json_of(airspring().args(["simulate", "--json", "--omega", "6"]));
    let ratio = v["transmissibility_body_road"].as_f64().unwrap();
    let a = v["parameters"]["terrain"]["amplitude_m"].as_f64().unwrap();
    let xs = v["sprung_amplitude_m"].as_f64().unwrap();
    assert!((ratio - xs / a).abs() <= 1e-12 * ratio, "{v}");
    // On a road there is no driving frequency: no ratio.
    let v = common::json_of(airspring().args([
        "simulate",
        "--road",
        "step:height=0.02",
        "--speed",
        "10",
        "--distance",
        "20",
        "--json",
    ]));
    assert!(v["transmissibility_body_road"].is_null(), "{v}");
}

/// A sweep of a road (a bump, a chirp) gave T = 0 at every point and exit 0: a
/// transmissibility is the steady response to the sine, refused by the library's
/// sweep as `converge` refuses it.
#[test]
fn a_sweep_of_a_road_is_refused_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("sweep.csv");
    for kind in ["bump", "chirp"] {
        let cfg = write(
            dir.path(),
            "road.toml",
            &format!("[terrain]\nkind = \"{kind}\"\n"),
        );
        airspring()
            .args([
                "sweep", &cfg, "--from", "4", "--to", "8", "--points", "2", "--out",
            ])
            .arg(&out)
            .assert()
            .code(2)
            .stderr(
                predicate::str::contains(format!("terrain.kind = {kind}"))
                    .and(predicate::str::contains("sine")),
            );
        assert!(!out.exists(), "{kind} wrote a sweep");
    }
}
