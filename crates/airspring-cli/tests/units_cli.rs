//! Units and consistency through the real binary (issue 19): the SI twin of
//! --orifice-in, one default frequency band, help that points somewhere else, and
//! the tables a person reads (stiffness).

use predicates::prelude::*;

mod common;
use common::{airspring, refused_naming, refused_writing_nothing, stdout_of};

#[test]
fn orifice_mm_is_orifice_in_in_si_to_the_bit() {
    let run = |flag: &str, value: &str| {
        stdout_of(
            airspring()
                .args(["simulate", "--law", "approach", "--omega", "6", "--json"])
                .args([flag, value]),
        )
    };
    assert_eq!(run("--orifice-mm", "12.7"), run("--orifice-in", "0.5"));
}

/// Every command that takes --orifice-in and --orifice-mm, with the arguments it
/// needs to run briefly.
const ORIFICE_COMMANDS: &[&[&str]] = &[
    &["simulate"],
    &["sweep", "--points", "2"],
    &[
        "stiffness",
        "--amplitude",
        "0.001",
        "--from",
        "1",
        "--to",
        "2",
        "--points",
        "1",
    ],
    &["orbits", "--from", "4", "--to", "5", "--points", "2"],
    &["converge"],
    &["impulse"],
    &[
        "optimize",
        "--vary",
        "cutoff_rad_s=2:50",
        "--objective",
        "max-transmissibility",
    ],
    &["study", "accumulator"],
    &["ride", "--road", "sine"],
];

#[test]
fn orifice_mm_is_accepted_wherever_orifice_in_is() {
    let dir = tempfile::tempdir().unwrap();
    let a = dir.path().join("a.csv");
    let b = dir.path().join("b.csv");
    for (flag, value, out) in [("--orifice-mm", "12.7", &a), ("--orifice-in", "0.5", &b)] {
        airspring()
            .args(["sweep", "--law", "approach", "--from", "4", "--to", "8"])
            .args(["--points", "2", flag, value, "--out"])
            .arg(out)
            .assert()
            .success();
    }
    assert_eq!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
    for cmd in ORIFICE_COMMANDS {
        refused_naming(
            airspring().args(*cmd).args(["--orifice-mm", "-1"]),
            &["--orifice-mm -1: the orifice diameter must be a number ≥ 0 (mm)"],
        );
    }
}

/// A refusal names the flag the user gave and its value as given, not the inches
/// it converts to: the parameter check's (the diameter against the upstream bore)
/// in every command, and one whose key is not the orifice at all (the dead band of
/// the orifice+pipe element, listed after the flags the scenario was changed with).
#[test]
fn orifice_refusals_name_the_flag_given() {
    for cmd in ORIFICE_COMMANDS {
        for (flag, value) in [("--orifice-mm", "1000"), ("--orifice-in", "40")] {
            let err = refused_writing_nothing(
                airspring().args(*cmd).args([flag, value]),
                &[&format!("{flag} {value}"), "orifice.upstream_diameter_m"],
            );
            let other = if flag == "--orifice-mm" {
                "--orifice-in"
            } else {
                "--orifice-mm"
            };
            assert!(!err.contains(other), "{cmd:?} {flag} {value}: {err}");
        }
    }
    let dir = tempfile::tempdir().unwrap();
    let config = common::write(
        dir.path(),
        "pipe.toml",
        "[solver]\nflow_model = \"orifice+pipe\"\nintegrator = \"adaptive\"\n",
    );
    airspring()
        .args(["simulate", &config, "--orifice-mm", "0"])
        .assert()
        .code(2)
        .stderr(
            predicate::str::contains("with --orifice-mm 0: invalid parameters")
                .and(predicate::str::contains("orifice.dead_band"))
                .and(predicate::str::contains("--orifice-in").not()),
        );
}

#[test]
fn orifice_mm_and_orifice_in_together_are_refused() {
    for cmd in [&["simulate"][..], &["sweep", "--points", "2"]] {
        refused_naming(
            airspring()
                .args(cmd)
                .args(["--orifice-mm", "12.7", "--orifice-in", "0.5"]),
            &["--orifice-mm", "--orifice-in"],
        );
    }
}

#[test]
fn sweep_without_from_to_runs_the_band_optimize_defaults_to() {
    let text = stdout_of(airspring().args(["sweep", "--points", "2"]));
    let omegas: Vec<f64> = text
        .lines()
        .skip(1)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .filter_map(|l| l.split(',').nth(1)?.parse().ok())
        .collect();
    assert_eq!(omegas, [2.0, 50.0], "{text}");
    for cmd in ["sweep", "optimize"] {
        airspring().args([cmd, "--help"]).assert().success().stdout(
            predicate::str::contains("[default: 2]").and(predicate::str::contains("[default: 50]")),
        );
    }
}

#[test]
fn ride_short_help_does_not_send_the_reader_to_itself() {
    airspring()
        .args(["ride", "-h"])
        .assert()
        .success()
        .stdout(predicate::str::contains("ride --help").not())
        .stdout(predicate::str::contains("iso8608:C"));
}

#[test]
fn stiffness_prints_a_table_with_units_also_with_out() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("k.csv");
    let args = [
        "stiffness",
        "--amplitude",
        "0.001",
        "--from",
        "1",
        "--to",
        "4",
        "--points",
        "3",
    ];
    for with_out in [false, true] {
        let mut cmd = airspring();
        cmd.args(args);
        if with_out {
            cmd.arg("--out").arg(&csv);
        }
        let text = stdout_of(&mut cmd);
        let mut lines = text.lines();
        assert!(
            lines.next().unwrap().starts_with("dynamic stiffness: "),
            "{text}"
        );
        let head = lines.next().unwrap();
        for h in [
            "frequency (Hz)",
            "|K| (N/m)",
            "loss angle (deg)",
            "energy per cycle (J)",
        ] {
            assert!(head.contains(h), "{head}");
        }
        let rows: Vec<&str> = lines.collect();
        assert_eq!(rows.len(), 3, "{text}");
        // Aligned: every row ends where the head does; no 16-digit numbers.
        for r in &rows {
            assert_eq!(r.trim_end().chars().count(), head.chars().count(), "{text}");
            assert!(r.split_whitespace().all(|c| c.len() < 12), "{r}");
            assert!(!r.contains(',') && !r.contains("-0.00"), "{r}");
        }
    }
    let csv_text = std::fs::read_to_string(&csv).unwrap();
    assert!(csv_text.starts_with("frequency_hz,amplitude_m,stiffness_n_m"));
}

#[test]
fn fit_correlation_heads_carry_the_whole_parameter_names() {
    let dir = tempfile::tempdir().unwrap();
    let data = common::passive_fit_data(dir.path(), 4);
    let text = stdout_of(
        airspring()
            .args(["fit", &data, "--params", "cs,accumulator_volume"])
            .args(["--max-iterations", "2"]),
    );
    let head = text
        .lines()
        .skip_while(|l| !l.contains("correlation"))
        .nth(1)
        .unwrap_or_else(|| panic!("{text}"));
    let names: Vec<&str> = head.split_whitespace().collect();
    assert_eq!(
        names,
        ["spring_damping_n_s_m", "accumulator_volume_m3"],
        "{text}"
    );
}

#[test]
fn study_table_is_aligned_and_explains_only_a_printed_star() {
    let dir = tempfile::tempdir().unwrap();
    let text = stdout_of(
        airspring()
            .args([
                "study",
                "accumulator",
                "--volumes",
                "2",
                "--points",
                "8",
                "--out",
            ])
            .arg(dir.path().join("study")),
    );
    let lines: Vec<&str> = text.lines().collect();
    assert!(
        lines[0].starts_with("V_a/V_s") && lines[0].contains("linear (Hz)"),
        "{text}"
    );
    let rows: Vec<&&str> = lines[1..].iter().filter(|l| !l.starts_with('*')).collect();
    assert_eq!(rows.len(), 2, "{text}");
    for r in &rows {
        // Each number ends under its head's end (a star or a space after it).
        assert!(
            r.trim_end().chars().count() <= lines[0].chars().count() + 1,
            "{text}"
        );
    }
    let starred = rows.iter().any(|r| r.contains('*'));
    assert_eq!(text.contains("left the stroke"), starred, "{text}");
}

#[test]
fn fit_plot_is_in_si_and_hz() {
    let dir = tempfile::tempdir().unwrap();
    let data = common::passive_fit_data(dir.path(), 2);
    let svg = dir.path().join("fit.svg");
    airspring()
        .args([
            "fit",
            &data,
            "--params",
            "cs",
            "--max-iterations",
            "2",
            "--plot",
        ])
        .arg(&svg)
        .assert()
        .success();
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.contains("driving frequency f (Hz)"), "axis not in Hz");
    assert!(
        text.contains("N·s/m") && !text.contains("lbf"),
        "footnote not in SI"
    );
}
