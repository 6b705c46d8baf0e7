//! The TOML config: the [`Parameters`] in SI, one table per group, units in
//! every key. Missing keys take the thesis defaults; an unknown key is an error
//! that names it.

use std::path::Path;

use crate::error::ConfigError;
use crate::io::spring_table;
use crate::params::spring_table::SpringTableRows;
use crate::params::IntegratorKind;
use crate::params::Parameters;
use crate::params::{KeyError, KeyValue};

/// Every key with the documentation that `airspring init` writes above it:
/// `(section, key, doc)`, from the key registry ([`crate::params::registry`]); a
/// name key's lists its choices from the lists of names, a line each.
pub static KEY_DOCS: std::sync::LazyLock<Vec<(&str, &str, String)>> =
    std::sync::LazyLock::new(|| {
        crate::params::registry::KEYS
            .iter()
            .map(|k| (k.section, k.key, k.documentation()))
            .collect()
    });

/// Parses a TOML config; missing keys take the thesis defaults, except
/// `[solver] integrator`, which is `adaptive` when absent (the thesis integrator
/// stays the default of thesis input files and of [`Parameters::thesis`]). Does not
/// validate. A leading UTF-8 byte-order mark is skipped.
pub fn parse(text: &str) -> Result<Parameters, ConfigError> {
    parse_at(text, None)
}

/// [`parse`] for a config in folder `base` (where `[spring_table] csv` is found;
/// the working folder if `None`).
pub fn parse_at(text: &str, base: Option<&Path>) -> Result<Parameters, ConfigError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let err = |e: toml::de::Error| ConfigError {
        message: e.to_string().trim_end().to_string(),
    };
    let mut table: toml::Table = toml::from_str(text).map_err(err)?;
    let names_integrator = table
        .get("solver")
        .and_then(|s| s.as_table())
        .is_some_and(|s| s.contains_key("integrator"));
    // From the text (its errors name the line), unless a spring table's CSV was read in.
    let raw = table.clone();
    let typed = |e: toml::de::Error| wrong_type(text, &raw, &e).unwrap_or_else(|| err(e));
    let top = inline_spring_table(&mut table, base, "spring_table")?;
    let corners = inline_corner_spring_tables(&mut table, base)?;
    let mut p: Parameters = if top || corners {
        table.try_into().map_err(typed)?
    } else {
        toml::from_str(text).map_err(typed)?
    };
    if !names_integrator {
        p.solver.integrator = IntegratorKind::Adaptive;
    }
    Ok(p)
}

/// A value of the wrong kind (`enabled = 1` for a flag), named by its dotted key
/// with the value as written and the kind the key takes (serde's own message names
/// neither the section nor a person's word for the type), at the parser's line.
fn wrong_type(text: &str, table: &toml::Table, e: &toml::de::Error) -> Option<ConfigError> {
    if !e.message().starts_with("invalid type:") {
        return None;
    }
    let line = e
        .span()
        .map(|s| text[..s.start.min(text.len())].lines().count().max(1));
    for (section, fields) in table {
        let Some(fields) = fields.as_table() else {
            continue;
        };
        for (field, value) in fields {
            let Some(v) = KeyValue::from_toml(value) else {
                continue;
            };
            let key = format!("{section}.{field}");
            if let Err(k @ KeyError::WrongType { .. }) = Parameters::default().set_key(&key, v) {
                let at = line.map_or(String::new(), |l| format!("line {l}: "));
                return Some(ConfigError {
                    message: format!("{at}{k}"),
                });
            }
        }
    }
    None
}

/// Replaces `[spring_table] csv = "file"` by the file's three columns; says
/// whether it did.
fn inline_spring_table(
    table: &mut toml::Table,
    base: Option<&Path>,
    at: &str,
) -> Result<bool, ConfigError> {
    let Some(st) = table.get_mut("spring_table").and_then(|v| v.as_table_mut()) else {
        return Ok(false);
    };
    let Some(csv) = st.remove("csv") else {
        return Ok(false);
    };
    let name = csv.as_str().ok_or_else(|| ConfigError {
        message: format!("{at}.csv = {csv}: must be a file name (a string)"),
    })?;
    if !st.is_empty() {
        return Err(ConfigError {
            message: format!("{at}: give either csv or the columns inline, not both"),
        });
    }
    let path = base.map_or_else(|| Path::new(name).to_path_buf(), |b| b.join(name));
    let text = std::fs::read_to_string(&path).map_err(|e| ConfigError {
        message: format!("{at}.csv = \"{name}\": cannot read {}: {e}", path.display()),
    })?;
    let rows: SpringTableRows = spring_table::parse(&text)
        .map_err(|e| ConfigError {
            message: format!("{at}.csv = \"{name}\" ({}): {e}", path.display()),
        })?
        .into();
    let value = toml::Value::try_from(rows).map_err(|e| ConfigError {
        message: format!("{at}.csv = \"{name}\": {e}"),
    })?;
    table.insert("spring_table".into(), value);
    Ok(true)
}

/// [`inline_spring_table`] for each `[corner.<scope>.spring_table] csv = "file"`.
fn inline_corner_spring_tables(
    table: &mut toml::Table,
    base: Option<&Path>,
) -> Result<bool, ConfigError> {
    let Some(corner) = table.get_mut("corner").and_then(|v| v.as_table_mut()) else {
        return Ok(false);
    };
    let mut any = false;
    for (scope, tables) in corner.iter_mut() {
        if let Some(tables) = tables.as_table_mut() {
            let at = format!("corner.{scope}.spring_table");
            any |= inline_spring_table(tables, base, &at)?;
        }
    }
    Ok(any)
}

/// The parameters a TOML config without any key gives: the thesis vehicle with the
/// adaptive integrator (what `airspring init` writes).
pub fn default_config() -> Parameters {
    let mut p = Parameters::thesis();
    p.solver.integrator = IntegratorKind::Adaptive;
    p
}

/// Serialises a parameter set as TOML with a comment above every key.
pub fn to_commented_toml(p: &Parameters) -> String {
    let value = toml::Table::try_from(p).expect("parameters serialise to a TOML table");
    let mut out = String::from(
        "# airspring configuration: SI units, the unit in every key.\n\
         # Every key is optional; a missing key takes the thesis default shown here.\n",
    );
    let mut section = "";
    for (sec, key, doc) in KEY_DOCS.iter() {
        if *sec != section {
            section = sec;
            // A section with no value set (the spring table) is shown commented out.
            let mark = if value.contains_key(*sec) { "" } else { "# " };
            out.push_str(&format!("\n{mark}[{sec}]\n"));
        }
        for line in doc.lines() {
            out.push_str(&format!("# {line}\n"));
        }
        match value.get(*sec).and_then(|t| t.get(*key)) {
            Some(v) => out.push_str(&format!("{key} = {v}\n")),
            None => {
                let example = match *key {
                    "polytropic_exponent" => "1.4",
                    "csv" => "\"spring.csv\"",
                    "height_m" => "[0.19, 0.27, 0.33]",
                    "volume_m3" => "[0.0006, 0.0011, 0.0014]",
                    "effective_area_m2" => "[0.0029, 0.0028, 0.0026]",
                    _ => "true",
                };
                out.push_str(&format!("# {key} = {example}\n"))
            }
        }
    }
    if !p.corner.is_empty() {
        let mut corner = toml::Table::new();
        corner.insert("corner".into(), toml::Value::Table(p.corner.table()));
        out.push_str(
            "\n# The corners' own tables, over the top-level ones (MODEL.md \"Vehicle\").\n",
        );
        out.push_str(&toml::to_string(&corner).expect("overrides serialise"));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_commented_default_parses_back_to_the_default() {
        let text = to_commented_toml(&Parameters::thesis());
        assert_eq!(parse(&text).unwrap(), Parameters::thesis());
        let text = to_commented_toml(&default_config());
        assert_eq!(parse(&text).unwrap(), default_config());
    }

    #[test]
    fn a_config_without_an_integrator_is_adaptive() {
        assert_eq!(
            parse("").unwrap().solver.integrator,
            IntegratorKind::Adaptive
        );
        let p = parse("[solver]\nintegrator = \"thesis\"\n").unwrap();
        assert_eq!(p.solver.integrator, IntegratorKind::Thesis);
        assert_eq!(
            Parameters::thesis().solver.integrator,
            IntegratorKind::Thesis
        );
    }

    #[test]
    fn every_serialised_key_is_documented() {
        let value = toml::Table::try_from(Parameters::thesis()).unwrap();
        for (sec, table) in &value {
            for key in table.as_table().unwrap().keys() {
                assert!(
                    KEY_DOCS.iter().any(|(s, k, _)| s == sec && k == key),
                    "{sec}.{key} has no documentation"
                );
            }
        }
    }

    #[test]
    fn a_road_table_parses() {
        let p = parse(
            "[terrain]\nkind = \"iso8608\"\nroad_class = \"E\"\nspeed_m_s = 25.0\nseed = 9\n\n[vehicle]\ntire_contact = \"unilateral\"\n",
        )
        .unwrap();
        assert_eq!(p.terrain.kind, crate::params::TerrainKind::Iso8608);
        assert_eq!(p.terrain.road_class, crate::params::RoadClass::E);
        assert_eq!(p.terrain.seed, 9);
        assert_eq!(
            p.vehicle.tire_contact,
            crate::params::TireContact::Unilateral
        );
        let e = parse("[terrain]\nkind = \"gravel\"\n").unwrap_err();
        assert!(e.message.contains("gravel"), "{e}");
    }

    #[test]
    fn a_byte_order_mark_is_skipped() {
        let p = parse("\u{feff}[terrain]\nomega_rad_s = 6.0\n").unwrap();
        assert_eq!(p.terrain.omega_rad_s, 6.0);
    }

    #[test]
    fn a_value_of_the_wrong_kind_is_named_by_its_key_and_shown_as_written() {
        let e = parse("[levelling]\nenabled = 1\n").unwrap_err();
        assert_eq!(
            e.message,
            "line 2: levelling.enabled = 1: expected true or false, not a number"
        );
        let e = parse("# a car\n[vehicle]\nsprung_mass_kg = \"heavy\"\n").unwrap_err();
        assert!(
            e.message
                .starts_with("line 3: vehicle.sprung_mass_kg = \"heavy\": expected a number"),
            "{e}"
        );
    }

    #[test]
    fn unknown_keys_are_named() {
        let e = parse("[vehicle]\nsprung_mass = 60.0\n").unwrap_err();
        assert!(e.message.contains("sprung_mass"), "{e}");
        let e = parse("[vehicles]\n").unwrap_err();
        assert!(e.message.contains("vehicles"), "{e}");
    }

    #[test]
    fn missing_keys_take_defaults() {
        let p = parse("[terrain]\nomega_rad_s = 6.0\n").unwrap();
        assert_eq!(p.terrain.omega_rad_s, 6.0);
        assert_eq!(p.vehicle, Parameters::thesis().vehicle);
        assert_eq!(p.solver.integrator, IntegratorKind::Adaptive);
    }
}
