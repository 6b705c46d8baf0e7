//! Parameters by their dotted config keys (`orifice.open_diameter_m`): the
//! list of keys, reading one, and setting one or several with their types
//! checked, for front ends that name parameters as the TOML config does (the
//! Python package, studies over case tables, a command line's `--set`).
//!
//! The keys are the key registry's ([`super::registry::KEYS`]), which a test
//! checks against the fields the [`Parameters`] serde derive declares. Setting
//! goes through serde as a config file does (the
//! value is put into the parameter set's TOML table, which is read back), so a
//! name is checked against the one list of names (`LawKind`, …) and a type
//! against the field's. Setting does not validate the set
//! ([`Parameters::validate`] checks the whole set, once every key is set).

use std::fmt;

use super::Parameters;

/// A value for a key: a number, a flag, a name (`"approach"`), or unset (an
/// optional key left to its default, such as `solver.pressure_lag`).
#[derive(Debug, Clone, PartialEq)]
pub enum KeyValue {
    /// A number (SI, as the key's unit says).
    Number(f64),
    /// `true` or `false`.
    Bool(bool),
    /// A name from one of the lists of names, or any other text.
    Text(String),
    /// No value: an optional key's default.
    Unset,
}

impl fmt::Display for KeyValue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            KeyValue::Number(v) => write!(f, "{}", crate::error::Shown(*v)),
            KeyValue::Bool(b) => write!(f, "{b}"),
            KeyValue::Text(s) => write!(f, "{s:?}"),
            KeyValue::Unset => f.write_str("unset"),
        }
    }
}

impl KeyValue {
    /// What kind of value it is, for messages.
    pub fn kind(&self) -> &'static str {
        match self {
            KeyValue::Number(_) => "a number",
            KeyValue::Bool(_) => "true or false",
            KeyValue::Text(_) => "a name",
            KeyValue::Unset => "unset",
        }
    }

    pub(crate) fn from_toml(v: &toml::Value) -> Option<Self> {
        Some(match v {
            toml::Value::Float(x) => KeyValue::Number(*x),
            toml::Value::Integer(i) => KeyValue::Number(*i as f64),
            toml::Value::Boolean(b) => KeyValue::Bool(*b),
            toml::Value::String(s) => KeyValue::Text(s.clone()),
            _ => return None,
        })
    }

    fn to_toml(&self) -> Option<toml::Value> {
        Some(match self {
            KeyValue::Number(x) => toml::Value::Float(*x),
            KeyValue::Bool(b) => toml::Value::Boolean(*b),
            KeyValue::Text(s) => toml::Value::String(s.clone()),
            KeyValue::Unset => return None,
        })
    }
}

/// A key that cannot be read or set.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum KeyError {
    /// No such key.
    #[error("unknown parameter `{key}`{hint}")]
    Unknown {
        /// The key as given.
        key: String,
        /// ` (did you mean …?)` or the section's keys.
        hint: String,
    },
    /// The value is of the wrong kind for the key.
    #[error("{key} = {value}: expected {expected}, not {}", value.kind())]
    WrongType {
        /// The key.
        key: String,
        /// The value given.
        value: KeyValue,
        /// What the key takes.
        expected: String,
    },
    /// The key takes the kind of value, but not this one (a name that is not on its
    /// list).
    #[error("{key} = {value}: {message}")]
    BadValue {
        /// The key.
        key: String,
        /// The value given.
        value: KeyValue,
        /// Why (serde's message: for a name, the names it takes).
        message: String,
    },
}

/// The sections and their fields, in config order ([`super::registry::KEYS`]).
pub fn sections() -> &'static [(&'static str, Vec<&'static str>)] {
    use std::sync::OnceLock;
    static SECTIONS: OnceLock<Vec<(&'static str, Vec<&'static str>)>> = OnceLock::new();
    SECTIONS.get_or_init(|| {
        let mut out: Vec<(&'static str, Vec<&'static str>)> = Vec::new();
        let fields = super::registry::KEYS
            .iter()
            .filter(|k| !matches!(k.access(), super::registry::Access::ConfigOnly));
        for k in fields {
            match out.last_mut() {
                Some((s, f)) if *s == k.section => f.push(k.key),
                _ => out.push((k.section, vec![k.key])),
            }
        }
        out
    })
}

/// Every key, `section.field`, in declaration order.
pub fn keys() -> Vec<String> {
    sections()
        .iter()
        .flat_map(|(s, fields)| fields.iter().map(move |f| format!("{s}.{f}")))
        .collect()
}

fn split(key: &str) -> Result<(&'static str, &'static str), KeyError> {
    let unknown = |hint: String| KeyError::Unknown {
        key: key.to_string(),
        hint,
    };
    let Some((section, field)) = key.split_once('.') else {
        let hint = match sections().iter().find(|(s, _)| *s == key) {
            Some(_) => format!(" (`{key}` is a section: name a key in it, `{key}.…`)"),
            None => suggestion(key),
        };
        return Err(unknown(hint));
    };
    let Some((s, fields)) = sections().iter().find(|(s, _)| *s == section) else {
        return Err(unknown(suggestion(key)));
    };
    match fields.iter().find(|f| **f == field) {
        Some(f) => Ok((s, f)),
        None => Err(unknown(format!(
            " (section `{section}` has {})",
            fields.join(", ")
        ))),
    }
}

/// ` (did you mean `x`?)` for the key that ends in the same field, or the sections.
fn suggestion(key: &str) -> String {
    let field = key.rsplit('.').next().unwrap_or(key);
    let same_field: Vec<String> = keys()
        .into_iter()
        .filter(|k| k.rsplit('.').next() == Some(field))
        .collect();
    if same_field.is_empty() {
        let names: Vec<&str> = sections().iter().map(|(s, _)| *s).collect();
        format!(" (the sections are {})", names.join(", "))
    } else {
        format!(" (did you mean `{}`?)", same_field.join("` or `"))
    }
}

impl Parameters {
    fn table(&self) -> toml::Table {
        toml::Table::try_from(self).expect("parameters serialise to a TOML table")
    }

    /// The value of a dotted key (`orifice.open_diameter_m`); [`KeyValue::Unset`] for an
    /// optional key left to its default.
    pub fn get_key(&self, key: &str) -> Result<KeyValue, KeyError> {
        if let Some((scope, section, field)) = split_corner(key)? {
            // An override's own value; unset when the scope does not override it.
            return Ok(self
                .corner
                .value(scope, section, field)
                .and_then(KeyValue::from_toml)
                .unwrap_or(KeyValue::Unset));
        }
        let (section, field) = split(key)?;
        let table = self.table();
        Ok(table
            .get(section)
            .and_then(|t| t.get(field))
            .and_then(KeyValue::from_toml)
            .unwrap_or(KeyValue::Unset))
    }

    /// Sets one key, checking its type (not validating the set).
    pub fn set_key(&mut self, key: &str, value: KeyValue) -> Result<(), KeyError> {
        self.set_keys(&[(key, value)])
    }

    /// Sets several keys at once, each checked for its kind (a number for a number, a
    /// name from its list for a name); the set is unchanged if any is refused, and
    /// the error names the first refused key. Does not validate the set.
    pub fn set_keys<K: AsRef<str>>(&mut self, values: &[(K, KeyValue)]) -> Result<(), KeyError> {
        let mut table = self.table();
        for (key, value) in values {
            put(&mut table, key.as_ref(), value)?;
        }
        match Parameters::from_table(table) {
            Ok(p) => {
                *self = p;
                Ok(())
            }
            // A value of the right kind that serde refuses (a name not on its list):
            // find which, one at a time.
            Err(whole) => {
                for (key, value) in values {
                    let mut t = self.table();
                    put(&mut t, key.as_ref(), value)?;
                    if let Err(e) = Parameters::from_table(t) {
                        let message = e.message().trim();
                        // serde's `invalid type: …, expected X`: a value of the wrong
                        // kind for a key the table did not show (an optional one).
                        if let Some(expected) = message
                            .strip_prefix("invalid type: ")
                            .and_then(|m| m.split_once(", expected "))
                            .map(|(_, x)| x)
                        {
                            return Err(KeyError::WrongType {
                                key: key.as_ref().to_string(),
                                value: value.clone(),
                                expected: expected.to_string(),
                            });
                        }
                        return Err(KeyError::BadValue {
                            key: key.as_ref().to_string(),
                            value: value.clone(),
                            message: message.to_string(),
                        });
                    }
                }
                Err(KeyError::BadValue {
                    key: values
                        .iter()
                        .map(|(k, _)| k.as_ref())
                        .collect::<Vec<_>>()
                        .join(", "),
                    value: KeyValue::Unset,
                    message: whole.message().trim().to_string(),
                })
            }
        }
    }

    /// A copy with the keys set (see [`Parameters::set_keys`]).
    pub fn with_keys<K: AsRef<str>>(&self, values: &[(K, KeyValue)]) -> Result<Self, KeyError> {
        let mut p = *self;
        p.set_keys(values)?;
        Ok(p)
    }

    fn from_table(table: toml::Table) -> Result<Self, toml::de::Error> {
        table.try_into()
    }
}

/// Puts a value into the table at a key, checking its kind against the value
/// already there (a number, a flag or a name keeps its kind).
fn put(table: &mut toml::Table, key: &str, value: &KeyValue) -> Result<(), KeyError> {
    if let Some((scope, section, field)) = split_corner(key)? {
        return put_corner(table, key, (scope, section, field), value);
    }
    let (section, field) = split(key)?;
    let section_table = table
        .entry(section)
        .or_insert_with(|| toml::Value::Table(toml::Table::new()));
    let Some(section_table) = section_table.as_table_mut() else {
        return Err(KeyError::Unknown {
            key: key.to_string(),
            hint: format!(" (`{section}` is not a table)"),
        });
    };
    let number = |v: &toml::Value| matches!(v, toml::Value::Float(_) | toml::Value::Integer(_));
    let wrong = |expected: &str| {
        Err(KeyError::WrongType {
            key: key.to_string(),
            value: value.clone(),
            expected: expected.to_string(),
        })
    };
    let new = match (section_table.get(field), value) {
        (_, KeyValue::Unset) => None,
        // An integer field (a seed) takes a whole number.
        (Some(toml::Value::Integer(_)), KeyValue::Number(x)) => {
            if x.fract() == 0.0 && x.abs() < 2f64.powi(63) {
                Some(toml::Value::Integer(*x as i64))
            } else {
                return wrong("a whole number");
            }
        }
        (Some(old), KeyValue::Number(x)) if number(old) => Some(toml::Value::Float(*x)),
        (Some(toml::Value::Boolean(_)), KeyValue::Bool(b)) => Some(toml::Value::Boolean(*b)),
        (Some(toml::Value::String(_)), KeyValue::Text(s)) => Some(toml::Value::String(s.clone())),
        (Some(old), _) if number(old) => return wrong("a number"),
        (Some(toml::Value::Boolean(_)), _) => return wrong("true or false"),
        (Some(toml::Value::String(_)), _) => return wrong("a name"),
        // An optional key left unset, or a table: serde decides.
        (_, v) => v.to_toml(),
    };
    match new {
        Some(v) => {
            section_table.insert(field.to_string(), v);
        }
        None => {
            // Only an optional key may be unset: a required one would silently take
            // its default.
            if section_table.contains_key(field) && !is_optional(section, field) {
                return wrong("a value (this key is not optional)");
            }
            section_table.remove(field);
        }
    }
    Ok(())
}

/// `corner.<scope>.<section>.<field>` as its scope and corner key; `None` for a
/// key that does not start with `corner.`.
fn split_corner(key: &str) -> Result<Option<(&'static str, &'static str, &'static str)>, KeyError> {
    let Some(rest) = key.strip_prefix("corner.") else {
        return Ok(None);
    };
    let unknown = |hint: String| KeyError::Unknown {
        key: key.to_string(),
        hint,
    };
    let (scope, inner) = rest.split_once('.').unwrap_or((rest, ""));
    let Some(scope) = super::body::SCOPES.iter().find(|s| **s == scope) else {
        return Err(unknown(format!(
            " (`corner.<scope>.<table>.<key>`: the scopes are {})",
            super::body::SCOPES.join(", ")
        )));
    };
    let (section, field) = split(inner).map_err(|e| match e {
        KeyError::Unknown { hint, .. } => unknown(hint),
        e => e,
    })?;
    if !super::body::is_corner_key(section, field) {
        return Err(unknown(format!(
            " ({section}.{field} is the vehicle's, not a corner's: a corner takes {} and vehicle.{{{}}})",
            super::body::CORNER_TABLES.join(", "),
            super::body::CORNER_VEHICLE_KEYS.join(", ")
        )));
    }
    Ok(Some((scope, section, field)))
}

/// Puts an override into `corner.<scope>`, its kind checked against the top-level
/// key's; unset removes it (the corner then takes its axle's or the top level's).
fn put_corner(
    table: &mut toml::Table,
    key: &str,
    (scope, section, field): (&str, &str, &str),
    value: &KeyValue,
) -> Result<(), KeyError> {
    let inner = format!("{section}.{field}");
    let mut probe = table.clone();
    if *value != KeyValue::Unset {
        put(&mut probe, &inner, value).map_err(|e| match e {
            KeyError::WrongType {
                value, expected, ..
            } => KeyError::WrongType {
                key: key.to_string(),
                value,
                expected,
            },
            e => e,
        })?;
    }
    let new = probe
        .get(section)
        .and_then(|t| t.get(field))
        .filter(|_| *value != KeyValue::Unset)
        .cloned();
    let corner = table
        .entry("corner")
        .or_insert_with(|| toml::Value::Table(toml::Table::new()));
    let Some(corner) = corner.as_table_mut() else {
        return Ok(());
    };
    let tables = corner
        .entry(scope)
        .or_insert_with(|| toml::Value::Table(toml::Table::new()));
    let Some(tables) = tables.as_table_mut() else {
        return Ok(());
    };
    let fields = tables
        .entry(section)
        .or_insert_with(|| toml::Value::Table(toml::Table::new()));
    if let Some(fields) = fields.as_table_mut() {
        match new {
            Some(v) => {
                fields.insert(field.to_string(), v);
            }
            None => {
                fields.remove(field);
            }
        }
    }
    // An emptied table leaves no trace.
    tables.retain(|_, t| t.as_table().map_or(true, |t| !t.is_empty()));
    corner.retain(|_, t| t.as_table().map_or(true, |t| !t.is_empty()));
    if corner.is_empty() {
        table.remove("corner");
    }
    Ok(())
}

/// Whether a field is optional: a parameter set with it removed from its table
/// serialises without it (a required field would come back with its default).
fn is_optional(section: &str, field: &str) -> bool {
    let mut table = Parameters::default().table();
    if let Some(t) = table.get_mut(section).and_then(|t| t.as_table_mut()) {
        t.remove(field);
    }
    Parameters::from_table(table)
        .map(|p| p.table().get(section).and_then(|t| t.get(field)).is_none())
        .unwrap_or(false)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::{IntegratorKind, LawKind};

    #[test]
    fn the_keys_are_the_serialised_ones_and_the_optional_ones() {
        let keys = keys();
        // Every key a parameter set serialises is listed …
        let table = Parameters::thesis().table();
        for (section, t) in &table {
            for field in t.as_table().unwrap().keys() {
                let k = format!("{section}.{field}");
                assert!(keys.contains(&k), "{k} missing from {keys:?}");
            }
        }
        // … and the optional one that the thesis set leaves out, and the section
        // that an empty table does not make (the spring table's three columns).
        assert!(keys.contains(&"solver.pressure_lag".to_string()));
        assert!(
            keys.contains(&"spring_table.height_m".to_string()),
            "{keys:?}"
        );
        assert!(is_optional("solver", "pressure_lag"));
        assert!(!is_optional("orifice", "open_diameter_m"));
        // Each once.
        let mut sorted = keys.clone();
        sorted.sort();
        sorted.dedup();
        assert_eq!(sorted.len(), keys.len());
    }

    #[test]
    fn every_numeric_key_reads_and_writes_its_own_field() {
        let base = Parameters::thesis();
        for key in keys() {
            let KeyValue::Number(v) = base.get_key(&key).unwrap() else {
                continue;
            };
            // An integer key (a seed) takes only whole numbers.
            let (p, w) = match base.with_keys(&[(key.as_str(), KeyValue::Number(v + 1.25))]) {
                Ok(p) => (p, v + 1.25),
                Err(KeyError::WrongType { expected, .. }) if expected == "a whole number" => (
                    base.with_keys(&[(key.as_str(), KeyValue::Number(v + 1.0))])
                        .unwrap(),
                    v + 1.0,
                ),
                Err(e) => panic!("{key}: {e}"),
            };
            assert_eq!(p.get_key(&key).unwrap(), KeyValue::Number(w));
            // Exactly one field changed: every other key reads the base's value.
            for other in keys().iter().filter(|o| **o != key) {
                assert_eq!(p.get_key(other), base.get_key(other), "{key} moved {other}");
            }
        }
        let p = base
            .with_keys(&[("orifice.open_diameter_m", KeyValue::Number(0.0127))])
            .unwrap();
        assert_eq!(p.orifice.open_diameter_m, 0.0127);
        let p = base
            .with_keys(&[("terrain.seed", KeyValue::Number(7.0))])
            .unwrap();
        assert_eq!(p.terrain.seed, 7);
        let e = base
            .with_keys(&[("terrain.seed", KeyValue::Number(2.5))])
            .unwrap_err();
        assert!(
            e.to_string()
                .contains("terrain.seed = 2.5: expected a whole number"),
            "{e}"
        );
    }

    #[test]
    fn names_flags_and_optional_keys_set_through_their_lists() {
        let mut p = Parameters::thesis();
        p.set_keys(&[
            ("control.law", KeyValue::Text("approach".into())),
            ("solver.integrator", KeyValue::Text("adaptive".into())),
            ("solver.pressure_lag", KeyValue::Bool(false)),
        ])
        .unwrap();
        assert_eq!(p.control.law, LawKind::Approach);
        assert_eq!(p.solver.integrator, IntegratorKind::Adaptive);
        assert_eq!(p.solver.pressure_lag, Some(false));
        assert_eq!(
            p.get_key("solver.pressure_lag").unwrap(),
            KeyValue::Bool(false)
        );
        p.set_key("solver.pressure_lag", KeyValue::Unset).unwrap();
        assert_eq!(p.solver.pressure_lag, None);
        assert_eq!(p.get_key("solver.pressure_lag").unwrap(), KeyValue::Unset);
        assert_eq!(
            p.get_key("control.law").unwrap(),
            KeyValue::Text("approach".into())
        );
    }

    #[test]
    fn bad_keys_and_values_are_named_and_change_nothing() {
        let base = Parameters::thesis();
        let mut p = base;
        let e = p
            .set_key("orifice.open_diameter", KeyValue::Number(1.0))
            .unwrap_err();
        assert!(
            matches!(&e, KeyError::Unknown { key, .. } if key == "orifice.open_diameter"),
            "{e}"
        );
        assert!(e.to_string().contains("open_diameter_m"), "{e}");
        let e = p
            .set_key("open_diameter_m", KeyValue::Number(1.0))
            .unwrap_err();
        assert!(e.to_string().contains("orifice.open_diameter_m"), "{e}");
        let e = p.set_key("orifice", KeyValue::Number(1.0)).unwrap_err();
        assert!(e.to_string().contains("is a section"), "{e}");
        let e = p
            .set_key("vehicles.mass", KeyValue::Number(1.0))
            .unwrap_err();
        assert!(e.to_string().contains("the sections are"), "{e}");
        let e = p
            .set_key("vehicles.sprung_mass_kg", KeyValue::Number(1.0))
            .unwrap_err();
        assert!(
            e.to_string()
                .contains("did you mean `vehicle.sprung_mass_kg`"),
            "{e}"
        );
        let e = p
            .set_key("vehicle.mass", KeyValue::Number(1.0))
            .unwrap_err();
        assert!(
            e.to_string()
                .contains("section `vehicle` has sprung_mass_kg"),
            "{e}"
        );
        let e = p
            .set_key("orifice.open_diameter_m", KeyValue::Text("big".into()))
            .unwrap_err();
        assert!(
            matches!(&e, KeyError::WrongType { expected, .. } if expected == "a number"),
            "{e}"
        );
        assert!(e.to_string().contains("orifice.open_diameter_m"), "{e}");
        let e = p.set_key("control.law", KeyValue::Number(2.0)).unwrap_err();
        assert!(matches!(&e, KeyError::WrongType { .. }), "{e}");
        let e = p
            .set_keys(&[
                ("terrain.omega_rad_s", KeyValue::Number(6.0)),
                ("control.law", KeyValue::Text("law2".into())),
            ])
            .unwrap_err();
        // The names the key takes come from the one list.
        assert!(
            matches!(&e, KeyError::BadValue { key, .. } if key == "control.law"),
            "{e}"
        );
        for law in LawKind::ALL {
            assert!(e.to_string().contains(law.name()), "{e}");
        }
        let e = p
            .set_key("solver.pressure_lag", KeyValue::Number(1.0))
            .unwrap_err();
        assert!(
            matches!(&e, KeyError::WrongType { expected, .. } if expected == "a boolean"),
            "{e}"
        );
        let e = p
            .set_key("orifice.open_diameter_m", KeyValue::Unset)
            .unwrap_err();
        assert!(matches!(&e, KeyError::WrongType { .. }), "{e}");
        assert_eq!(p, base, "a refused change leaves the set as it was");
    }

    #[test]
    fn set_keys_does_not_validate_but_keeps_non_finite_values_for_validation() {
        let p = Parameters::thesis()
            .with_keys(&[("vehicle.sprung_mass_kg", KeyValue::Number(f64::NAN))])
            .unwrap();
        let e = p.validate().unwrap_err();
        assert_eq!(e.problems[0].key, "vehicle.sprung_mass_kg");
    }
}
