//! Parameters by their dotted config keys (`orifice.open_diameter_m`): the
//! list of keys, reading one, and setting one or several with their types
//! checked, for front ends that name parameters as the TOML config does (the
//! Python package, studies over case tables, a command line's `--set`).
//!
//! The keys are not listed by hand: they are the sections and fields the
//! [`Parameters`] serde derive declares (read off its `deserialize_struct`
//! calls by a field probe), so a section or field added to the parameter set
//! is a key at once. Setting goes through serde as a config file does (the
//! value is put into the parameter set's TOML table, which is read back), so a
//! name is checked against the one list of names (`LawKind`, …) and a type
//! against the field's. Setting does not validate the set
//! ([`Parameters::validate`] checks the whole set, once every key is set).

use std::fmt;

use serde::de::{self, DeserializeSeed, Deserializer, MapAccess, Visitor};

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

/// The sections and their fields, as the serde derive of [`Parameters`] declares them.
pub fn sections() -> &'static [(&'static str, Vec<&'static str>)] {
    use std::sync::OnceLock;
    static SECTIONS: OnceLock<Vec<(&'static str, Vec<&'static str>)>> = OnceLock::new();
    SECTIONS.get_or_init(|| {
        let mut probe = FieldProbe::default();
        // The probe visits every section with an empty table; the parameters it
        // builds are the defaults, and only the field lists are kept. A section
        // that an empty table does not make (one without defaults) stops a pass
        // after its fields are read; the next pass leaves it out (the parameter
        // set's own default fills it) and goes on with the others.
        loop {
            let failed = probe.failed.len();
            let done = <Parameters as serde::Deserialize>::deserialize(&mut probe).is_ok();
            if done || probe.failed.len() == failed {
                break;
            }
        }
        probe.sections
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

/// A deserializer that records the field lists the serde derive passes to
/// `deserialize_struct`: the top level's are the sections, each section's its
/// keys. Every section is visited with an empty table, so it takes its defaults.
#[derive(Default)]
struct FieldProbe {
    sections: Vec<(&'static str, Vec<&'static str>)>,
    /// The section being visited.
    current: Option<&'static str>,
    /// Sections read whose empty table made no value: left out of later passes.
    failed: Vec<&'static str>,
}

#[derive(Debug)]
struct ProbeError(String);

impl fmt::Display for ProbeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ProbeError {}

impl de::Error for ProbeError {
    fn custom<T: fmt::Display>(msg: T) -> Self {
        ProbeError(msg.to_string())
    }
}

impl<'de> Deserializer<'de> for &mut FieldProbe {
    type Error = ProbeError;

    fn deserialize_any<V: Visitor<'de>>(self, _: V) -> Result<V::Value, ProbeError> {
        Err(de::Error::custom("the parameter set is a table of tables"))
    }

    fn deserialize_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        fields: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, ProbeError> {
        match self.current {
            None => {
                if self.sections.is_empty() {
                    self.sections = fields.iter().map(|f| (*f, Vec::new())).collect();
                }
                visitor.visit_map(Sections {
                    probe: self,
                    fields,
                    next: 0,
                })
            }
            Some(section) => {
                if let Some((_, f)) = self.sections.iter_mut().find(|(s, _)| *s == section) {
                    *f = fields.to_vec();
                }
                visitor.visit_map(Empty)
            }
        }
    }

    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string
        bytes byte_buf option unit unit_struct newtype_struct seq tuple
        tuple_struct map enum identifier ignored_any
    }
}

/// The top level as a map of every section to an empty table.
struct Sections<'a> {
    probe: &'a mut FieldProbe,
    fields: &'static [&'static str],
    next: usize,
}

impl<'de> MapAccess<'de> for Sections<'_> {
    type Error = ProbeError;

    fn next_key_seed<K: DeserializeSeed<'de>>(
        &mut self,
        seed: K,
    ) -> Result<Option<K::Value>, ProbeError> {
        while self
            .fields
            .get(self.next)
            .is_some_and(|f| self.probe.failed.contains(f))
        {
            self.next += 1;
        }
        match self.fields.get(self.next) {
            Some(f) => seed
                .deserialize(de::value::BorrowedStrDeserializer::new(f))
                .map(Some),
            None => Ok(None),
        }
    }

    fn next_value_seed<V: DeserializeSeed<'de>>(
        &mut self,
        seed: V,
    ) -> Result<V::Value, ProbeError> {
        let section = self.fields[self.next];
        self.next += 1;
        self.probe.current = Some(section);
        let v = seed.deserialize(&mut *self.probe);
        self.probe.current = None;
        if v.is_err() {
            self.probe.failed.push(section);
        }
        v
    }
}

/// An empty table: a section with every field at its default.
struct Empty;

impl<'de> MapAccess<'de> for Empty {
    type Error = ProbeError;

    fn next_key_seed<K: DeserializeSeed<'de>>(
        &mut self,
        _: K,
    ) -> Result<Option<K::Value>, ProbeError> {
        Ok(None)
    }

    fn next_value_seed<V: DeserializeSeed<'de>>(&mut self, _: V) -> Result<V::Value, ProbeError> {
        Err(de::Error::custom("an empty table has no values"))
    }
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
