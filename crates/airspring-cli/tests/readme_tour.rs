//! The README's tour runs top to bottom as written (issue 8, item 13): every line
//! of its command block, in order, in a fresh folder holding the repository's
//! `examples/` (the files the tour reads), each exiting 0.

use std::path::Path;

use assert_cmd::Command;

const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");

/// The command lines of the README's tour block, comments stripped.
fn tour() -> Vec<Vec<String>> {
    let readme = std::fs::read_to_string(Path::new(ROOT).join("README.md")).unwrap();
    let start = readme
        .find("## A tour of the command line")
        .expect("the README has a tour");
    let block = &readme[start..];
    let open = block.find("```sh\n").expect("a sh block") + 6;
    let close = open + block[open..].find("```").expect("the block ends");
    block[open..close]
        .lines()
        .map(|l| l.split(" # ").next().unwrap().trim())
        .filter(|l| !l.is_empty())
        .map(|l| l.split_whitespace().map(str::to_string).collect())
        .collect()
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        let target = to.join(e.file_name());
        if e.file_type().unwrap().is_dir() {
            copy_dir(&e.path(), &target);
        } else {
            std::fs::copy(e.path(), target).unwrap();
        }
    }
}

#[test]
fn the_readme_tour_runs_as_written() {
    let lines = tour();
    assert!(lines.len() >= 10, "the tour has {} lines", lines.len());
    let dir = tempfile::tempdir().unwrap();
    copy_dir(
        &Path::new(ROOT).join("examples/data"),
        &dir.path().join("examples/data"),
    );
    for words in lines {
        assert_eq!(
            words[0], "airspring",
            "a tour line runs airspring: {words:?}"
        );
        let out = Command::cargo_bin("airspring")
            .unwrap()
            .current_dir(dir.path())
            .args(&words[1..])
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "`{}` failed ({}):\n{}",
            words.join(" "),
            out.status,
            String::from_utf8_lossy(&out.stderr)
        );
    }
    for made in [
        "figures/summary.md",
        "t.png",
        "run.csv",
        "free.csv",
        "fitted.toml",
        "fit.png",
    ] {
        assert!(dir.path().join(made).exists(), "the tour made no {made}");
    }
}
