//! What the CLI test files share: the real binary, and a file written into a test's
//! temporary folder.
// Each test file is its own crate and uses only some of these.
#![allow(dead_code)]

use std::path::Path;

use assert_cmd::Command;

/// The `airspring` binary this workspace builds.
pub fn airspring() -> Command {
    Command::cargo_bin("airspring").unwrap()
}

/// Writes `text` to `dir/name` and returns the path as a string for `args`.
pub fn write(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.to_str().unwrap().to_string()
}

/// Runs `cmd`, asserts that it succeeds, and parses its standard output as JSON.
pub fn json_of(cmd: &mut Command) -> serde_json::Value {
    let out = cmd.assert().success().get_output().stdout.clone();
    serde_json::from_slice(&out).unwrap()
}

/// Runs `cmd`, asserts that it succeeds, and returns its standard output as text.
pub fn stdout_of(cmd: &mut Command) -> String {
    String::from_utf8(cmd.assert().success().get_output().stdout.clone()).unwrap()
}

/// Runs `cmd`, asserts that it is refused as bad input (exit 2) with every
/// `needle` in its standard error, and returns that text for further checks.
pub fn refused_naming(cmd: &mut Command, needles: &[&str]) -> String {
    let err = String::from_utf8(cmd.assert().code(2).get_output().stderr.clone()).unwrap();
    for n in needles {
        assert!(err.contains(n), "{n:?} not in: {err}");
    }
    err
}

/// [`refused_naming`] with `cmd` run in a fresh folder, which it must leave empty.
pub fn refused_writing_nothing(cmd: &mut Command, needles: &[&str]) -> String {
    let dir = tempfile::tempdir().unwrap();
    let err = refused_naming(cmd.current_dir(dir.path()), needles);
    let left: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
    assert!(left.is_empty(), "{cmd:?} wrote {left:?}");
    err
}

/// The embedded vehicle's own passive curve with the 0.5 in orifice, as fit data:
/// its first `rows` points (at most 4), written to `dir/data.csv`.
pub fn passive_fit_data(dir: &Path, rows: usize) -> String {
    const POINTS: [&str; 4] = [
        "passive,0.5,6,1.9419140217234707",
        "passive,0.5,9,0.8850581608730632",
        "passive,0.5,11,0.5741844476517176",
        "passive,0.5,14,0.3564210439042536",
    ];
    let mut text = String::from("law,orifice_in,omega_rad_s,transmissibility\n");
    for p in &POINTS[..rows] {
        text.push_str(p);
        text.push('\n');
    }
    write(dir, "data.csv", &text)
}
