//! Issue 20 §2 on the real binary: each key's own rules (finite, sign, range with
//! open or closed bounds) come from the one key registry, and `init` documents
//! every key from it. Each refusal exits 2, names the key and its value, and
//! writes nothing.

use tempfile::TempDir;

mod common;
use common::{airspring, write};

/// `simulate CONFIG --out run.csv` exits 2, names every needle, and writes no CSV.
fn refuses(dir: &TempDir, name: &str, config: &str, needles: &[&str]) {
    let path = write(dir.path(), name, config);
    let out = dir.path().join(format!("{name}.csv"));
    let got = airspring()
        .args(["simulate", &path, "--out"])
        .arg(&out)
        .assert()
        .code(2);
    let err = String::from_utf8_lossy(&got.get_output().stderr).to_string();
    for n in needles {
        assert!(err.contains(n), "{name}: `{n}` not in {err}");
    }
    assert!(!out.exists(), "{name} wrote its CSV");
}

#[test]
fn a_key_is_refused_by_its_registry_rules_with_the_bound_shown_open_or_closed() {
    let dir = TempDir::new().unwrap();
    let cases: &[(&str, &str, &[&str])] = &[
        // Open bounds: the ratio's ends are refused themselves.
        (
            "critical",
            "[iso6358]\ncritical_pressure_ratio = 1.0\n",
            &["iso6358.critical_pressure_ratio = 1", "must lie in (0, 1)"],
        ),
        (
            "gamma",
            "[air_spring]\nheat_capacity_ratio = 1.0\n",
            &["air_spring.heat_capacity_ratio = 1", "must lie in (1, "],
        ),
        (
            "dead-band",
            "[orifice]\ndead_band = 1.0\n",
            &["orifice.dead_band = 1", "must lie in [0, 1)"],
        ),
        // Closed bounds: the ends are accepted, beyond is refused.
        (
            "hybrid",
            "[control]\nhybrid_weight = 1.5\n",
            &["control.hybrid_weight = 1.5", "must lie in [0, 1]"],
        ),
        // The sign before the range, with the key's note.
        (
            "delay",
            "[valve]\ndelay_s = -1.0\n",
            &["valve.delay_s = -1", "must be ≥ 0 (a delay)"],
        ),
        (
            "viscosity",
            "[gas]\nair_viscosity_pa_s = nan\n",
            &["gas.air_viscosity_pa_s = NaN", "must be a finite number"],
        ),
        (
            "road-speed",
            "[terrain]\nspeed_m_s = 0.0\n",
            &["terrain.speed_m_s = 0", "must be > 0"],
        ),
    ];
    for (name, config, needles) in cases {
        refuses(&dir, name, config, needles);
    }
    // A closed bound's end runs.
    let ok = write(
        dir.path(),
        "ends",
        "[control]\nhybrid_weight = 1.0\n[run]\nduration_s = 2.0\n",
    );
    airspring().args(["simulate", &ok]).assert().success();
}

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
