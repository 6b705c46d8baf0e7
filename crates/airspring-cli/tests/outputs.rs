//! Outputs never destroy anything (issue 8, items 1–4 and 14), through the real
//! binary: special files are refused, symbolic links followed, permissions kept,
//! read-only files and folders refused, no output is the same file as an input or
//! another output, stdout errors are reported, a closed pipe costs no file, and
//! every file written is reported on stderr in one `wrote PATH (WHAT)` line.

use std::fs;
use std::os::unix::fs::{FileTypeExt, PermissionsExt};
use std::path::{Path, PathBuf};
use std::process::Stdio;

use assert_cmd::Command;

fn airspring(dir: &Path) -> Command {
    let mut c = Command::cargo_bin("airspring").unwrap();
    c.current_dir(dir);
    c
}

fn mkfifo(path: &Path) {
    let ok = std::process::Command::new("mkfifo")
        .arg(path)
        .status()
        .unwrap()
        .success();
    assert!(ok, "mkfifo {}", path.display());
}

/// A short thesis-mode config (2 s, so the tests stay fast; nothing is measured,
/// which these tests do not need).
const SHORT_TOML: &str =
    "[run]\nduration_s = 2.0\nsettle_time_s = 1.0\n[solver]\nintegrator = \"thesis\"\n";

fn short_config(dir: &Path) -> PathBuf {
    let p = dir.join("c.toml");
    fs::write(&p, SHORT_TOML).unwrap();
    p
}

/// Runs, expects exit 2 and every needle in stderr; returns stderr.
fn refused(dir: &Path, args: &[&str], needles: &[&str]) -> String {
    let out = airspring(dir).args(args).output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
    for n in needles {
        assert!(stderr.contains(n), "{args:?}: `{n}` missing in: {stderr}");
    }
    assert!(
        !stderr.contains(".airspring-"),
        "{args:?} names a temporary file: {stderr}"
    );
    stderr
}

#[test]
fn a_fifo_is_refused_and_left_a_fifo() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    mkfifo(&d.join("pipe"));
    for args in [
        &["simulate", "--out", "pipe"][..],
        &["simulate", "--thesis-out", "pipe"],
        &["init", "--force", "pipe"],
        &[
            "sweep", "--from", "4", "--to", "5", "--points", "2", "--out", "pipe",
        ],
    ] {
        let flag = if args[0] == "init" {
            "FILE"
        } else {
            args[args.len() - 2]
        };
        refused(d, args, &[&format!("{flag} pipe"), "FIFO"]);
        let t = fs::symlink_metadata(d.join("pipe")).unwrap().file_type();
        assert!(t.is_fifo(), "{args:?} replaced the FIFO");
    }
    // A plot path too (the extension makes it a plot).
    mkfifo(&d.join("t.png"));
    refused(
        d,
        &[
            "sweep", "--from", "4", "--to", "5", "--points", "2", "--plot", "t.png",
        ],
        &["--plot t.png", "FIFO"],
    );
    assert!(fs::symlink_metadata(d.join("t.png"))
        .unwrap()
        .file_type()
        .is_fifo());
}

#[test]
fn a_character_device_is_refused_and_left_a_device() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    // The null device's numbers (1, 3), made in the temporary folder; needs CAP_MKNOD.
    let made = std::process::Command::new("mknod")
        .arg(d.join("dev"))
        .args(["c", "1", "3"])
        .stderr(Stdio::null())
        .status()
        .unwrap()
        .success();
    if !made {
        eprintln!("mknod is not permitted here: the character-device case is not run (the FIFO test covers the same check)");
        return;
    }
    refused(
        d,
        &["simulate", "--out", "dev"],
        &["--out dev", "character device"],
    );
    let t = fs::symlink_metadata(d.join("dev")).unwrap().file_type();
    assert!(t.is_char_device(), "the device was replaced");
}

/// A symbolic link at an output path is refused (issue 18, item 4): its target may
/// be anything, an input among them, and replacing the link would lose it.
#[test]
fn a_symbolic_link_is_refused_and_kept() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    fs::create_dir(d.join("real")).unwrap();
    fs::write(d.join("real/run.csv"), "old\n").unwrap();
    std::os::unix::fs::symlink("real/run.csv", d.join("link.csv")).unwrap();
    // A dangling link: its target is not created either.
    std::os::unix::fs::symlink("real/new.dat", d.join("dangling.dat")).unwrap();
    refused(
        d,
        &["simulate", "--out", "link.csv"],
        &["--out link.csv", "is a symbolic link to real/run.csv"],
    );
    refused(
        d,
        &[
            "simulate",
            "--out",
            "run.csv",
            "--thesis-out",
            "dangling.dat",
        ],
        &[
            "--thesis-out dangling.dat",
            "is a symbolic link to real/new.dat",
        ],
    );
    refused(
        d,
        &["init", "--force", "link.csv"],
        &["FILE link.csv", "symbolic link"],
    );
    for link in ["link.csv", "dangling.dat"] {
        let m = fs::symlink_metadata(d.join(link)).unwrap();
        assert!(m.file_type().is_symlink(), "{link} is no longer a link");
    }
    assert_eq!(fs::read_to_string(d.join("real/run.csv")).unwrap(), "old\n");
    assert!(!d.join("run.csv").exists());
    let names: Vec<_> = fs::read_dir(d.join("real")).unwrap().collect();
    assert_eq!(names.len(), 1, "{names:?}");
}

#[test]
fn an_existing_file_keeps_its_permissions_and_a_new_one_is_rw_r_r() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    for (name, mode) in [("private.csv", 0o600), ("group.csv", 0o664)] {
        fs::write(d.join(name), "old\n").unwrap();
        fs::set_permissions(d.join(name), fs::Permissions::from_mode(mode)).unwrap();
        airspring(d)
            .args(["simulate", "--out", name])
            .assert()
            .success();
        let m = fs::metadata(d.join(name)).unwrap();
        assert_eq!(m.permissions().mode() & 0o777, mode, "{name}");
        assert!(fs::read_to_string(d.join(name))
            .unwrap()
            .starts_with("t_s,"));
    }
    airspring(d)
        .args(["simulate", "--out", "new.csv"])
        .assert()
        .success();
    let m = fs::metadata(d.join("new.csv")).unwrap();
    assert_eq!(m.permissions().mode() & 0o777, 0o644);
}

#[test]
fn a_missing_folder_is_named() {
    let dir = tempfile::tempdir().unwrap();
    refused(
        dir.path(),
        &["simulate", "--out", "nope/run.csv"],
        &["--out nope/run.csv: the folder nope does not exist"],
    );
    // A dangling link into a missing folder is a link, refused as every link is.
    std::os::unix::fs::symlink("nope/run.csv", dir.path().join("link.csv")).unwrap();
    refused(
        dir.path(),
        &["simulate", "--out", "link.csv"],
        &["--out link.csv", "symbolic link"],
    );
    // A plot folder inside a missing folder.
    refused(
        dir.path(),
        &[
            "ride",
            "--road",
            "bump:height=0.05,length=0.5",
            "--distance",
            "20",
            "--plot",
            "nope/plots",
        ],
        &["--plot nope/plots: the folder nope does not exist"],
    );
}

#[test]
fn a_read_only_file_or_folder_is_refused_before_running() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    fs::write(d.join("ro.csv"), "keep me\n").unwrap();
    fs::set_permissions(d.join("ro.csv"), fs::Permissions::from_mode(0o444)).unwrap();
    refused(
        d,
        &["simulate", "--out", "ro.csv"],
        &["--out ro.csv", "read-only"],
    );
    refused(
        d,
        &["init", "--force", "ro.csv"],
        &["FILE ro.csv", "read-only"],
    );
    assert_eq!(fs::read_to_string(d.join("ro.csv")).unwrap(), "keep me\n");

    // A folder without write permission (the mode is checked, so this holds for root
    // too, who could write there).
    fs::create_dir(d.join("locked")).unwrap();
    fs::set_permissions(d.join("locked"), fs::Permissions::from_mode(0o555)).unwrap();
    refused(
        d,
        &["simulate", "--out", "locked/run.csv"],
        &["--out locked/run.csv", "the folder locked is read-only"],
    );
    refused(
        d,
        &[
            "fit",
            "data.csv",
            "--params",
            "cs",
            "--plot",
            "locked/fit.png",
        ],
        &["--plot locked/fit.png", "read-only"],
    );
    // figures creates its folder: refused before the sweep when the parent is locked.
    refused(
        d,
        &["figures", "--points", "3", "--out", "locked/figs"],
        &["--out locked/figs", "read-only"],
    );
    let left: Vec<_> = fs::read_dir(d.join("locked")).unwrap().collect();
    assert!(left.is_empty(), "{left:?}");
    fs::set_permissions(d.join("locked"), fs::Permissions::from_mode(0o755)).unwrap();
}

#[test]
fn an_output_that_is_an_input_or_another_output_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    short_config(d);
    let thesis = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../airspring/tests/data/golden/thesis-closed-omega4.input.dat"
    );
    fs::copy(thesis, d.join("in.dat")).unwrap();
    fs::write(
        d.join("r.csv"),
        "time_s,sprung_abs_m,relative_m\n0,0,0\n0.5,0.01,0.002\n1,0,0\n",
    )
    .unwrap();
    fs::write(
        d.join("d.csv"),
        "law,orifice_in,omega_rad_s,transmissibility\npassive,0,4,1.2\npassive,0,6,1.5\n",
    )
    .unwrap();
    std::os::unix::fs::symlink("c.toml", d.join("link.toml")).unwrap();
    fs::hard_link(d.join("c.toml"), d.join("hard.toml")).unwrap();
    let grid = ["--from", "4", "--to", "5", "--points", "2"];
    let cases: Vec<(Vec<&str>, [&str; 2])> = vec![
        (
            vec!["simulate", "c.toml", "--out", "c.toml"],
            ["PATH c.toml", "--out c.toml"],
        ),
        (
            vec!["simulate", "c.toml", "--out", "./c.toml"],
            ["PATH c.toml", "--out ./c.toml"],
        ),
        (
            vec!["simulate", "c.toml", "--out", "link.toml"],
            ["PATH c.toml", "--out link.toml"],
        ),
        (
            vec!["simulate", "c.toml", "--thesis-out", "hard.toml"],
            ["PATH c.toml", "--thesis-out hard.toml"],
        ),
        (
            vec!["simulate", "in.dat", "--thesis-out", "in.dat"],
            ["PATH in.dat", "--thesis-out in.dat"],
        ),
        (
            vec!["simulate", "--out", "x.csv", "--thesis-out", "x.csv"],
            ["--out x.csv", "--thesis-out x.csv"],
        ),
        (
            [&["sweep", "c.toml", "--out", "c.toml"][..], &grid].concat(),
            ["PATH c.toml", "--out c.toml"],
        ),
        (
            [&["sweep", "--out", "x.png", "--plot", "x.png"][..], &grid].concat(),
            ["--out x.png", "--plot x.png"],
        ),
        (
            vec!["measure", "r.csv", "--out", "r.csv"],
            ["RECORDING r.csv", "--out r.csv"],
        ),
        (
            vec![
                "fit", "d.csv", "c.toml", "--params", "cs", "--out", "c.toml",
            ],
            ["PATH c.toml", "--out c.toml"],
        ),
        (
            vec!["fit", "d.csv", "--params", "cs", "--out", "d.csv"],
            ["DATA d.csv", "--out d.csv"],
        ),
        (
            vec![
                "fit", "d.csv", "--params", "cs", "--out", "f.png", "--plot", "f.png",
            ],
            ["--out f.png", "--plot f.png"],
        ),
        (
            vec!["impulse", "c.toml", "--out", "c.toml"],
            ["PATH c.toml", "--out c.toml"],
        ),
    ];
    for (args, [a, b]) in &cases {
        refused(d, args, &[a, b, "are the same file"]);
    }
    assert_eq!(fs::read_to_string(d.join("c.toml")).unwrap(), SHORT_TOML);
    assert!(fs::read_to_string(d.join("r.csv"))
        .unwrap()
        .starts_with("time_s,"));
    assert!(fs::read_to_string(d.join("d.csv"))
        .unwrap()
        .starts_with("law,"));
    assert_eq!(
        fs::read_to_string(d.join("in.dat")).unwrap(),
        fs::read_to_string(thesis).unwrap()
    );
    assert!(!d.join("x.csv").exists() && !d.join("x.png").exists() && !d.join("f.png").exists());

    // figures: two of its files made one by a link inside its folder.
    fs::create_dir(d.join("figs")).unwrap();
    std::os::unix::fs::symlink("transmissibility.csv", d.join("figs/summary.md")).unwrap();
    refused(
        d,
        &["figures", "--points", "3", "--out", "figs"],
        &[
            "--out figs/transmissibility.csv",
            "--out figs/summary.md",
            "are the same file",
        ],
    );
    assert!(!d.join("figs/transmissibility.csv").exists());
}

/// The child's stdout is /dev/full: writing to it fails with ENOSPC (the device is
/// opened, never replaced).
fn with_full_stdout(dir: &Path, args: &[&str]) -> std::process::Output {
    let full = fs::File::create("/dev/full").unwrap();
    std::process::Command::new(assert_cmd::cargo::cargo_bin("airspring"))
        .current_dir(dir)
        .args(args)
        .stdout(full)
        .output()
        .unwrap()
}

#[test]
fn a_full_stdout_is_an_error_naming_stdout() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    for args in [
        &["simulate", "--json"][..],
        &["simulate"],
        &["init"],
        &["sweep", "--from", "4", "--to", "5", "--points", "2"],
        &["impulse"],
    ] {
        let out = with_full_stdout(d, args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {stderr}");
        assert!(
            stderr.contains("cannot write to stdout") && !stderr.contains("panicked"),
            "{args:?}: {stderr}"
        );
    }
    // Files asked for are written before stdout fails.
    let out = with_full_stdout(d, &["simulate", "--out", "run.csv"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(fs::read_to_string(d.join("run.csv"))
        .unwrap()
        .starts_with("t_s,"));
}

#[test]
fn a_full_stderr_does_not_stop_the_run() {
    let dir = tempfile::tempdir().unwrap();
    let full = fs::File::create("/dev/full").unwrap();
    let out = std::process::Command::new(assert_cmd::cargo::cargo_bin("airspring"))
        .current_dir(dir.path())
        .args(["simulate", "--out", "run.csv"])
        .stderr(full)
        .output()
        .unwrap();
    assert!(out.status.success(), "{out:?}");
    assert!(dir.path().join("run.csv").exists());
}

#[test]
fn a_closed_pipe_ends_quietly_after_the_files_are_written() {
    use std::os::unix::process::ExitStatusExt;
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    for (args, file) in [
        (
            &[
                "sweep", "--from", "4", "--to", "5", "--points", "2", "--plot", "t.png",
            ][..],
            "t.png",
        ),
        (&["simulate", "--out", "run.csv"], "run.csv"),
        (
            &["figures", "--points", "3", "--out", "figs"],
            "figs/summary.md",
        ),
    ] {
        let mut child = std::process::Command::new(assert_cmd::cargo::cargo_bin("airspring"))
            .current_dir(d)
            .args(args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        // Close the only read end before the child prints: its first write gets EPIPE.
        drop(child.stdout.take());
        let out = child.wait_with_output().unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        // The default SIGPIPE action (13) ends it, as `cat` or `head` would end.
        assert_eq!(
            out.status.signal(),
            Some(13),
            "{args:?}: {:?} {stderr}",
            out.status
        );
        assert!(
            !stderr.contains("Error") && !stderr.contains("panicked"),
            "{stderr}"
        );
        assert!(
            fs::metadata(d.join(file)).unwrap().len() > 100,
            "{args:?}: {file} not written"
        );
    }
}

/// The `wrote PATH (…)` lines of a run's stderr.
fn wrote_lines(stderr: &[u8]) -> Vec<String> {
    String::from_utf8_lossy(stderr)
        .lines()
        .filter(|l| l.starts_with("wrote "))
        .map(str::to_string)
        .collect()
}

#[test]
fn every_file_written_is_reported_once_with_its_rows() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let rows = |name: &str| fs::read_to_string(d.join(name)).unwrap().lines().count() - 1;

    let out = airspring(d)
        .args(["simulate", "--out", "run.csv", "--thesis-out", "output.dat"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let n = rows("run.csv");
    assert_eq!(
        wrote_lines(&out.stderr),
        [
            format!("wrote run.csv (CSV, {n} rows)"),
            format!("wrote output.dat (the thesis program's output.dat, {n} rows)"),
        ]
    );

    let out = airspring(d)
        .args(["measure", "run.csv", "--out", "measured.csv"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(
        wrote_lines(&out.stderr),
        [format!(
            "wrote measured.csv (CSV, {} rows)",
            rows("measured.csv")
        )]
    );

    let out = airspring(d)
        .args(["impulse", "--out", "free.csv"])
        .output()
        .unwrap();
    assert!(out.status.success());
    assert_eq!(
        wrote_lines(&out.stderr),
        [format!("wrote free.csv (CSV, {} rows)", rows("free.csv"))]
    );

    let out = airspring(d)
        .args([
            "sweep", "--from", "4", "--to", "5", "--points", "3", "--out", "s.csv", "--plot",
            "s.svg",
        ])
        .output()
        .unwrap();
    assert!(out.status.success());
    assert_eq!(
        wrote_lines(&out.stderr),
        [
            "wrote s.csv (CSV, 3 rows)".to_string(),
            "wrote s.svg (plot of transmissibility against frequency, SVG)".to_string(),
        ]
    );

    let out = airspring(d).args(["init", "a.toml"]).output().unwrap();
    assert!(out.status.success());
    assert_eq!(wrote_lines(&out.stderr), ["wrote a.toml (TOML config)"]);
}

#[test]
fn help_documents_the_refusals() {
    let dir = tempfile::tempdir().unwrap();
    let out = airspring(dir.path()).arg("--help").output().unwrap();
    // As one line: clap wraps the text at the terminal's width.
    let help = String::from_utf8_lossy(&out.stdout)
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ");
    for needle in [
        "a FIFO, a device",
        "read-only",
        "same file as an input",
        "symbolic link is refused",
        "every file of an output folder",
        "exits with 130",
    ] {
        assert!(
            help.contains(needle),
            "`{needle}` missing in --help: {help}"
        );
    }
}

/// A short bump ride (the thesis vehicle, 20 m at 10 m/s).
const RIDE: [&str; 7] = [
    "ride",
    "--road",
    "bump:height=0.05,length=0.5",
    "--speed",
    "10",
    "--distance",
    "20",
];

/// A short optimisation of the cut-off (two frequencies, three samples).
const OPTIMIZE: [&str; 11] = [
    "optimize",
    "--law",
    "approach-cutoff",
    "--vary",
    "cutoff_rad_s=2:50",
    "--objective",
    "mean-transmissibility",
    "--points",
    "2",
    "--samples",
    "3",
];

/// The names in a folder, sorted.
fn names_in(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
        .collect();
    names.sort();
    names
}

/// Issue 18, item 4: a file inside a `--plot` (or `study --out`) folder is planned
/// with the command's inputs, so a link there to the config or to a `profile:` CSV
/// is refused (exit 2, naming both) instead of overwriting the input.
#[test]
fn a_link_in_an_output_folder_to_an_input_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let config = airspring(d).arg("init").output().unwrap().stdout;
    fs::write(d.join("cfg.toml"), &config).unwrap();
    let profile = "distance_m,height_m\n0,0\n10,0.01\n20,0\n30,0.02\n40,0\n";
    fs::write(d.join("p.csv"), profile).unwrap();
    fs::create_dir(d.join("d")).unwrap();
    let on_profile = |args: &[&'static str]| {
        let mut v = args.to_vec();
        v.extend(["--road", "profile:p.csv", "--distance", "30"]);
        v
    };
    let ride_profile = on_profile(&["ride", "--speed", "10"]);
    let optimize_profile = on_profile(&[&OPTIMIZE[..6], &["wk-rms"]].concat());
    let cases: Vec<(Vec<&str>, &str, &str, &str)> = vec![
        (
            [
                &RIDE[..1],
                &["cfg.toml"],
                &RIDE[1..],
                &["--plot", "d", "--out", "x.csv"],
            ]
            .concat(),
            "time_history.png",
            "../cfg.toml",
            "PATH cfg.toml",
        ),
        (
            [&ride_profile[..], &["--plot", "d", "--out", "x.csv"]].concat(),
            "accel_psd.png",
            "../p.csv",
            "terrain.profile_file p.csv",
        ),
        (
            [
                &OPTIMIZE[..1],
                &["cfg.toml"],
                &OPTIMIZE[1..],
                &["--plot", "d", "--out", "x.toml"],
            ]
            .concat(),
            "evaluations.csv",
            "../cfg.toml",
            "PATH cfg.toml",
        ),
        (
            [&OPTIMIZE[..], &["--plot", "d"]].concat(),
            "objective_vs_cutoff_rad_s.png",
            "../cfg.toml",
            // Not an input of this run: refused as a link.
            "symbolic link to ../cfg.toml",
        ),
        (
            [&optimize_profile[..], &["--plot", "d", "--out", "x.toml"]].concat(),
            "evaluations.csv",
            "../p.csv",
            "terrain.profile_file p.csv",
        ),
        (
            vec![
                "study",
                "accumulator",
                "cfg.toml",
                "--volumes",
                "2",
                "--points",
                "8",
                "--out",
                "d",
            ],
            "accumulator.svg",
            "../cfg.toml",
            "PATH cfg.toml",
        ),
    ];
    for (args, name, target, names_input) in &cases {
        let link = d.join("d").join(name);
        std::os::unix::fs::symlink(target, &link).unwrap();
        let flag = if args[0] == "study" {
            "--out"
        } else {
            "--plot"
        };
        refused(d, args, &[&format!("{flag} d/{name}"), names_input]);
        assert_eq!(names_in(&d.join("d")), [name.to_string()], "{args:?}");
        assert!(fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink());
        fs::remove_file(&link).unwrap();
    }
    assert_eq!(fs::read(d.join("cfg.toml")).unwrap(), config);
    assert_eq!(fs::read_to_string(d.join("p.csv")).unwrap(), profile);
    assert!(!d.join("x.csv").exists() && !d.join("x.toml").exists());
}

/// Issue 18, item 5: every file of a plot folder is checked before the run, so a
/// FIFO there, or a read-only folder, stops the command before it writes anything
/// (its `--out` and `--samples` included).
#[test]
fn a_bad_file_in_a_plot_folder_stops_the_command_before_it_writes() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    fs::create_dir(d.join("d")).unwrap();
    let outs = ["--out", "x.csv", "--samples", "s.csv", "--plot", "d"];
    let ride = [&RIDE[..], &outs].concat();
    // The last plot the ride draws, and one it draws only with --response.
    for (name, extra) in [
        ("time_history.png", &[][..]),
        ("response.png", &["--response", "r.csv"][..]),
    ] {
        mkfifo(&d.join("d").join(name));
        let args = [&ride[..], extra].concat();
        refused(d, &args, &[&format!("--plot d/{name}"), "FIFO"]);
        assert_eq!(names_in(d), ["d"], "{args:?}");
        assert_eq!(names_in(&d.join("d")), [name], "{args:?}");
        fs::remove_file(d.join("d").join(name)).unwrap();
    }
    // optimize: the plot of its objective, written last.
    mkfifo(&d.join("d/objective_vs_cutoff_rad_s.png"));
    refused(
        d,
        &[&OPTIMIZE[..], &["--out", "best.toml", "--plot", "d"]].concat(),
        &["--plot d/objective_vs_cutoff_rad_s.png", "FIFO"],
    );
    assert_eq!(names_in(d), ["d"]);
    fs::remove_file(d.join("d/objective_vs_cutoff_rad_s.png")).unwrap();

    // A read-only plot folder (the mode is checked, so this holds for root too).
    fs::set_permissions(d.join("d"), fs::Permissions::from_mode(0o555)).unwrap();
    refused(d, &ride, &["--plot d/", "the folder d is read-only"]);
    refused(
        d,
        &[&OPTIMIZE[..], &["--out", "best.toml", "--plot", "d"]].concat(),
        &["--plot d/", "the folder d is read-only"],
    );
    fs::set_permissions(d.join("d"), fs::Permissions::from_mode(0o755)).unwrap();
    assert_eq!(names_in(d), ["d"]);
    assert!(names_in(&d.join("d")).is_empty());

    // Another output of the command at a plot's path.
    refused(
        d,
        &[
            &RIDE[..],
            &["--samples", "d/time_history.png", "--plot", "d"],
        ]
        .concat(),
        &["--samples d/time_history.png and --plot d/time_history.png are the same file"],
    );
    assert!(names_in(&d.join("d")).is_empty());
}

/// Starts `args`, waits until its hidden temporary file holds data (it is writing),
/// sends `signal` and returns the exit code; the folder must then hold only `keep`.
fn interrupt(signal: i32, args: &[&str], keep: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    for k in keep {
        fs::write(d.join(k), "input\n").unwrap();
    }
    let mut child = std::process::Command::new(assert_cmd::cargo::cargo_bin("airspring"))
        .current_dir(d)
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let writing = |d: &Path| {
        fs::read_dir(d).unwrap().any(|e| {
            let e = e.unwrap();
            let name = e.file_name().to_string_lossy().to_string();
            name.starts_with(".airspring-")
                && !name.starts_with(".airspring-probe")
                && e.metadata().is_ok_and(|m| m.len() > 0)
        })
    };
    while !writing(d) {
        assert!(
            child.try_wait().unwrap().is_none(),
            "{args:?} ended before it was interrupted"
        );
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
    // SAFETY: a signal to the child this test started and has not reaped.
    assert_eq!(unsafe { libc::kill(child.id() as i32, signal) }, 0);
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(130), "{args:?}: {stderr}");
    assert!(!stderr.contains("wrote"), "{stderr}");
    let mut keep: Vec<String> = keep.iter().map(|k| k.to_string()).collect();
    keep.sort();
    assert_eq!(names_in(d), keep, "{args:?} left a file");
    for k in &keep {
        assert_eq!(fs::read_to_string(d.join(k)).unwrap(), "input\n", "{k}");
    }
}

/// Issue 18, item 6: SIGINT or SIGTERM while a large file is written removes its
/// temporary file (nothing half-written is left) and exits with 130.
#[test]
fn an_interrupted_write_leaves_nothing_and_exits_130() {
    // 10⁷ rows (635 MB) written in one go.
    let road = [
        "road",
        "iso8608:C",
        "--speed",
        "20",
        "--distance",
        "100000",
        "--out",
        "big.csv",
    ];
    interrupt(libc::SIGINT, &road, &[]);
    interrupt(libc::SIGTERM, &road, &[]);
    // A time history streamed to its file as the run goes (10⁶ rows), beside an
    // existing output that must stay as it was.
    let simulate = [
        "simulate",
        "--road",
        "iso8608:C",
        "--speed",
        "20",
        "--distance",
        "20000",
        "--out",
        "run.csv",
    ];
    interrupt(libc::SIGTERM, &simulate, &[]);
    interrupt(
        libc::SIGINT,
        &[&simulate[..], &["--thesis-out", "old.dat"]].concat(),
        &["old.dat"],
    );
}
