//! The README's tour runs top to bottom as written (issue 8, item 13): every line
//! of its command block, in order, in a fresh folder holding the repository's
//! `examples/` (the files the tour reads), each exiting 0 — and everything it
//! writes lands in `tour/` (issue 19: run from the repository's root it left
//! files beside the sources).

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
        // The one line that is not airspring's: the folder the outputs land in.
        if words[0] == "mkdir" {
            assert_eq!(words, ["mkdir", "-p", "tour"], "the tour's one mkdir");
            std::fs::create_dir_all(dir.path().join("tour")).unwrap();
            continue;
        }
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
        "airspring.toml",
        "run.csv",
        "free.csv",
        "fitted.toml",
        "fit.png",
        "best.toml",
        "study",
    ] {
        assert!(
            dir.path().join("tour").join(made).exists(),
            "the tour made no tour/{made}"
        );
    }
    // Nothing beside the sources: the folder holds what it was given and tour/.
    let mut left: Vec<String> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    left.sort();
    assert_eq!(left, ["examples", "tour"], "the tour wrote outside tour/");
    let mut examples: Vec<String> = std::fs::read_dir(dir.path().join("examples"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    examples.sort();
    assert_eq!(examples, ["data"], "the tour wrote into examples/");
}

/// `tour/` (and the outputs the README's other commands write: `figures/`,
/// `.venv/`) are ignored by git, so a tour run from the root leaves no untracked
/// files.
#[test]
fn the_tours_folder_is_ignored_by_git() {
    let ignore = std::fs::read_to_string(Path::new(ROOT).join(".gitignore")).unwrap();
    let lines: Vec<&str> = ignore.lines().map(str::trim).collect();
    for pattern in ["/tour/", "/figures/", "/.venv/"] {
        assert!(lines.contains(&pattern), ".gitignore lacks {pattern}");
    }
}
