//! Thesis input files are read strictly (issue 8, item 10), through the real
//! binary: one value a line then optional text; a second number, a value line
//! after the last field, NaN and overflow are bad input naming the line and the
//! field; a file starting with NaN or a byte-order mark is still a thesis file
//! (not a TOML error), and a TOML config with a byte-order mark reads as TOML.

use std::path::Path;

use assert_cmd::Command;

const THESIS: &str =
    include_str!("../../airspring/tests/data/golden/thesis-closed-omega4.input.dat");

fn airspring(dir: &Path) -> Command {
    let mut c = Command::cargo_bin("airspring").unwrap();
    c.current_dir(dir);
    c
}

/// `simulate in.dat` with `from` replaced by `to` must exit 2 naming every needle.
fn refused(from: &str, to: &str, needles: &[&str]) {
    assert!(THESIS.contains(from), "{from}");
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("in.dat"), THESIS.replacen(from, to, 1)).unwrap();
    let out = airspring(dir.path())
        .args(["simulate", "in.dat"])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{to}: {stderr}");
    assert!(
        stderr.contains("thesis input in.dat"),
        "{to}: not read as a thesis file: {stderr}"
    );
    for n in needles {
        assert!(stderr.contains(n), "{to}: `{n}` missing in {stderr}");
    }
}

#[test]
fn bad_values_are_named_with_line_and_field() {
    refused(
        "5         n",
        "NaN       n",
        &["line 1, field `n`", "NaN is not a value"],
    );
    refused(
        "4.6       ms",
        "1e400     ms",
        &["line 8, field `ms`", "overflows"],
    );
    refused(
        "70.0      wt",
        "1 2  wt",
        &["line 19, field `wt`", "a second number, `2`"],
    );
    // A duplicated line: every later value shifts by one, and the surplus line is
    // reported instead of a run with gamma = 520.
    refused(
        "1.4       gamma",
        "520.0     temp\n1.4       gamma",
        &[
            "line 39",
            "after the last field",
            "duplicated or extra line",
        ],
    );
}

#[test]
fn a_byte_order_mark_does_not_change_what_is_read() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("plain.dat"), THESIS).unwrap();
    std::fs::write(d.join("bom.dat"), format!("\u{feff}{THESIS}")).unwrap();
    std::fs::write(d.join("bom.toml"), "\u{feff}[terrain]\nomega_rad_s = 6.0\n").unwrap();
    let json = |path: &str| -> serde_json::Value {
        let out = airspring(d)
            .args(["simulate", path, "--json"])
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{path}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        serde_json::from_slice(&out.stdout).unwrap()
    };
    let (plain, bom) = (json("plain.dat"), json("bom.dat"));
    assert_eq!(bom["source"], "thesis input bom.dat");
    assert_eq!(plain["transmissibility"], bom["transmissibility"]);
    let toml = json("bom.toml");
    assert_eq!(toml["source"], "config bom.toml");
    assert_eq!(toml["parameters"]["terrain"]["omega_rad_s"], 6.0);
    // A file that is only a byte-order mark is empty.
    std::fs::write(d.join("only-bom.toml"), "\u{feff}\n").unwrap();
    let out = airspring(d)
        .args(["simulate", "only-bom.toml"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("is empty"));
}
