//! Issue 20 §2 on the real binary: `init` documents every key of the one key
//! registry, and the help texts list every name of the one lists of names (the
//! registry's refusals are in `refusals_cli.rs`).

use tempfile::TempDir;

mod common;
use common::airspring;

#[test]
fn init_documents_every_key_of_the_registry() {
    let dir = TempDir::new().unwrap();
    let path = dir.path().join("init.toml");
    airspring().arg("init").arg(&path).assert().success();
    let text = std::fs::read_to_string(&path).unwrap();
    for k in airspring::params::registry::KEYS {
        assert!(
            text.contains(&format!("# {}\n", k.doc)),
            "{} undocumented",
            k.dotted_key
        );
        assert!(
            text.contains(&format!("\n{} = ", k.key))
                || text.contains(&format!("\n# {} = ", k.key)),
            "{} not written",
            k.dotted_key
        );
    }
}

/// `--help` of a command, as text.
fn help(command: &str) -> String {
    let out = airspring().args([command, "--help"]).assert().success();
    String::from_utf8_lossy(&out.get_output().stdout).to_string()
}

#[test]
fn help_texts_list_every_name_from_the_one_list() {
    use airspring::params::{Configuration, LawKind, TerrainKind};
    // The configurations (law2-relative and law2-accel were missing from the prose).
    for command in ["sweep", "ride"] {
        let text = help(command);
        for c in Configuration::ALL {
            assert!(text.contains(c.name()), "{command} --help lacks {c}");
        }
        assert!(
            !text.contains("law1, law2,\n"),
            "{command}: a hand-written list"
        );
    }
    let text = help("simulate");
    for l in LawKind::ALL {
        assert!(text.contains(l.name()), "simulate --help lacks {l}");
    }
    let text = help("road");
    for k in TerrainKind::ALL.iter().filter(|k| **k != TerrainKind::Flat) {
        assert!(text.contains(k.name()), "road --help lacks {k}");
    }
}
