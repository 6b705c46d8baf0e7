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
