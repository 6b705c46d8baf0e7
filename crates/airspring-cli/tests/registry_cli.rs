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
        let doc: String = k
            .documentation()
            .lines()
            .map(|l| format!("# {l}\n"))
            .collect();
        assert!(text.contains(&doc), "{} undocumented", k.dotted_key);
        assert!(
            text.contains(&format!("\n{} = ", k.key))
                || text.contains(&format!("\n# {} = ", k.key)),
            "{} not written",
            k.dotted_key
        );
    }
}

#[test]
fn init_lists_every_name_a_name_key_takes() {
    use airspring::params::{
        CutoffSource, FlowModelKind, HeatTransferKind, IntegratorKind, Interpolation, LawKind,
        Named, RoadClass, SweepKind, TerrainKind, TireContact,
    };
    let dir = TempDir::new().unwrap();
    let path = dir.path().join("init.toml");
    airspring().arg("init").arg(&path).assert().success();
    let text = std::fs::read_to_string(&path).unwrap();
    /// Every name of the list, with its description, in the comment above the key.
    fn listed<T: Named>(text: &str, key: &str) {
        let (section, field) = key.split_once('.').unwrap();
        let before = text
            .split(&format!("\n[{section}]\n"))
            .nth(1)
            .and_then(|rest| rest.split(&format!("\n{field} = ")).next())
            .unwrap_or_else(|| panic!("no [{section}] {field} in {text}"));
        // The comment lines right above the key.
        let mut lines: Vec<&str> = before
            .lines()
            .rev()
            .take_while(|l| l.starts_with('#'))
            .collect();
        lines.reverse();
        let comment = lines.join("\n") + "\n";
        for v in T::ALL {
            let line = format!("#   \"{}\": {}\n", v.name(), v.description());
            assert!(comment.contains(&line), "{key}: init lacks {line}");
        }
    }
    // Generated from the lists: a choice added to one is documented at once.
    listed::<LawKind>(&text, "control.law");
    listed::<CutoffSource>(&text, "control.cutoff_source");
    listed::<TerrainKind>(&text, "terrain.kind");
    listed::<RoadClass>(&text, "terrain.road_class");
    listed::<Interpolation>(&text, "terrain.interpolation");
    listed::<SweepKind>(&text, "terrain.sweep");
    listed::<IntegratorKind>(&text, "solver.integrator");
    listed::<FlowModelKind>(&text, "solver.flow_model");
    listed::<HeatTransferKind>(&text, "gas.heat_transfer");
    listed::<TireContact>(&text, "vehicle.tire_contact");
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

#[test]
fn fit_help_lists_every_fit_name_and_alias_from_the_registry() {
    let text = help("fit");
    for p in airspring::analysis::fit::FitParameter::all() {
        assert!(text.contains(p.name()), "fit --help lacks {}", p.name());
        for a in p.spec().aliases {
            assert!(text.contains(a.name), "fit --help lacks {}", a.name);
        }
    }
}
