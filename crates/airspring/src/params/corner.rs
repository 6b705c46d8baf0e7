//! The corners' own tables (issue 21; MODEL.md "Vehicle"): `[corner.<scope>.<table>]`
//! over the top-level tables, which are every corner's default. A scope is an axle
//! (`front`, `rear`: both corners of a full car's axle) or a corner (`front_left`, …
//! of a full car, `front`/`rear` of a half-pitch car, `left`/`right` of a half-roll
//! car); a corner's own table beats its axle's, which beats the top level.
//!
//! A table is any corner table ([`CORNER_TABLES`] and the wheel keys of `[vehicle]`,
//! [`CORNER_VEHICLE_KEYS`]); the run, the solver, the road, the body and the bars
//! are the vehicle's and are refused under `[corner.*]`, naming the key. A
//! `spring_table` override replaces the whole table (its columns go together).

use serde::{Deserialize, Deserializer, Serialize, Serializer};

pub use super::body::{is_corner_key, CORNER_TABLES, CORNER_VEHICLE_KEYS, SCOPES};
use super::body::{Axle, CornerPosition, VehicleKind, VehicleLayout};
use super::dotted::KeyValue;
use super::spring_table::SpringTable;
use super::Parameters;
use crate::error::{InvalidParameters, Problem};

/// The scopes that apply to a corner of a vehicle, least specific first (the later
/// one wins): a full car's axle then its corner; a half car's corner; none for the
/// quarter car, whose one corner is the top level.
pub fn scopes_of(kind: VehicleKind, position: CornerPosition) -> Vec<&'static str> {
    match kind {
        VehicleKind::Quarter => Vec::new(),
        VehicleKind::HalfPitch | VehicleKind::HalfRoll => vec![position.name()],
        VehicleKind::Full => {
            let axle = match position.axle() {
                Axle::Front => "front",
                Axle::Rear => "rear",
            };
            vec![axle, position.name()]
        }
    }
}

/// The overrides: `scope → table → key → value`, as the config writes them.
///
/// [`Parameters`] is `Copy` and copied freely, so the table (owned text, rarely
/// made: once per config read or key set) is interned: each distinct set of
/// overrides is kept once for the life of the process and shared by reference.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CornerOverrides(Option<&'static toml::Table>);

impl CornerOverrides {
    /// No override: every corner is the top level.
    pub fn is_empty(&self) -> bool {
        self.0.map_or(true, |t| t.is_empty())
    }

    /// The overrides as the config writes them (empty if none).
    pub fn table(&self) -> toml::Table {
        self.0.cloned().unwrap_or_default()
    }

    /// The scopes that have an override, in the config's order.
    pub fn scopes(&self) -> Vec<&'static str> {
        self.0
            .map(|t| {
                t.keys()
                    .filter_map(|s| SCOPES.iter().find(|n| **n == s.as_str()).copied())
                    .collect()
            })
            .unwrap_or_default()
    }

    /// Whether `scope` overrides `section.field`.
    pub fn overrides(&self, scope: &str, section: &str, field: &str) -> bool {
        self.value(scope, section, field).is_some()
    }

    /// The value `scope` gives `section.field`, if it overrides it (a spring table
    /// override holds every column).
    pub fn value(&self, scope: &str, section: &str, field: &str) -> Option<&'static toml::Value> {
        self.0?.get(scope)?.get(section)?.get(field)
    }

    /// Checked overrides from the config's table (see [`check`]).
    pub fn from_table(table: toml::Table) -> Result<Self, String> {
        check(&table)?;
        Ok(if table.is_empty() {
            Self(None)
        } else {
            Self(Some(intern(table)))
        })
    }
}

/// Keeps each distinct table once (see [`CornerOverrides`]).
fn intern(table: toml::Table) -> &'static toml::Table {
    use std::sync::Mutex;
    static INTERNED: Mutex<Vec<&'static toml::Table>> = Mutex::new(Vec::new());
    let mut kept = INTERNED.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(t) = kept.iter().find(|t| ***t == table) {
        return t;
    }
    let t: &'static toml::Table = Box::leak(Box::new(table));
    kept.push(t);
    t
}

/// Refuses what no corner can take, naming the key: an unknown scope, a table or
/// key that is the vehicle's, an unknown key, a value of the wrong kind or not on
/// its list. (Which scopes the vehicle has is checked with the kind, in
/// [`Parameters::vehicle_layout`].)
pub fn check(table: &toml::Table) -> Result<(), String> {
    let tables = || {
        format!(
            "{} and vehicle.{{{}}}",
            CORNER_TABLES.join(", "),
            CORNER_VEHICLE_KEYS.join(", ")
        )
    };
    for (scope, tables_of_scope) in table {
        if !SCOPES.contains(&scope.as_str()) {
            return Err(format!(
                "corner.{scope}: no such axle or corner (the scopes are {})",
                SCOPES.join(", ")
            ));
        }
        let Some(tables_of_scope) = tables_of_scope.as_table() else {
            return Err(format!(
                "corner.{scope}: must be a table of corner tables ([corner.{scope}.air_spring], …)"
            ));
        };
        for (section, fields) in tables_of_scope {
            let at = format!("corner.{scope}.{section}");
            let known = super::dotted::sections()
                .iter()
                .any(|(s, _)| *s == section.as_str());
            if !known {
                return Err(format!("{at}: no such table (a corner takes {})", tables()));
            }
            if section != "vehicle" && !CORNER_TABLES.contains(&section.as_str()) {
                return Err(format!(
                    "{at}: [{section}] is the vehicle's, not a corner's (a corner takes {})",
                    tables()
                ));
            }
            let Some(fields) = fields.as_table() else {
                return Err(format!("{at}: must be a table of keys"));
            };
            if section == "spring_table" {
                SpringTable::deserialize(toml::Value::Table(fields.clone()))
                    .map_err(|e| format!("{at}: {}", e.message().trim()))?;
                continue;
            }
            for (field, value) in fields {
                let key = format!("{section}.{field}");
                if super::registry::spec(&key).is_none() {
                    let fields_of = super::dotted::sections()
                        .iter()
                        .find(|(s, _)| *s == section.as_str())
                        .map(|(_, f)| f.join(", "))
                        .unwrap_or_default();
                    return Err(format!(
                        "unknown parameter `{at}.{field}` (section `{section}` has {fields_of})"
                    ));
                }
                if !is_corner_key(section, field) {
                    return Err(format!(
                        "{at}.{field}: {key} is the vehicle's, not a corner's (a corner's [vehicle] keys are {})",
                        CORNER_VEHICLE_KEYS.join(", ")
                    ));
                }
                let Some(v) = KeyValue::from_toml(value) else {
                    return Err(format!("{at}.{field} = {value}: expected a single value"));
                };
                // The kind and the list of names are the top-level key's.
                Parameters::default()
                    .set_key(&key, v)
                    .map_err(|e| format!("corner.{scope}.{e}"))?;
            }
        }
    }
    Ok(())
}

impl Serialize for CornerOverrides {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.table().serialize(s)
    }
}

impl<'de> Deserialize<'de> for CornerOverrides {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let table = toml::Table::deserialize(d)?;
        Self::from_table(table).map_err(serde::de::Error::custom)
    }
}

impl Parameters {
    /// Whether this set is more than the thesis's quarter car: another kind, or
    /// corner overrides (which the quarter car refuses).
    pub fn is_vehicle(&self) -> bool {
        self.vehicle.kind != VehicleKind::Quarter || !self.corner.is_empty()
    }

    /// The parameters of one corner of the vehicle: the top-level tables with its
    /// scopes' overrides (axle, then corner), no overrides left, not validated.
    pub fn corner_parameters(&self, position: CornerPosition) -> Parameters {
        let mut p = *self;
        p.corner = CornerOverrides::default();
        let scopes = scopes_of(self.vehicle.kind, position);
        if scopes
            .iter()
            .all(|s| self.corner.0.and_then(|t| t.get(*s)).is_none())
        {
            return p;
        }
        let mut table = toml::Table::try_from(p).expect("parameters serialise to a TOML table");
        for scope in scopes {
            let Some(tables) = self
                .corner
                .0
                .and_then(|t| t.get(scope))
                .and_then(|t| t.as_table())
            else {
                continue;
            };
            for (section, fields) in tables {
                if section == "spring_table" {
                    table.insert(section.clone(), fields.clone());
                    continue;
                }
                let (Some(target), Some(fields)) = (
                    table
                        .entry(section.clone())
                        .or_insert_with(|| toml::Value::Table(toml::Table::new()))
                        .as_table_mut(),
                    fields.as_table(),
                ) else {
                    continue;
                };
                for (field, value) in fields {
                    target.insert(field.clone(), value.clone());
                }
            }
        }
        // Each override was checked against its key when it was read.
        table
            .try_into()
            .expect("checked overrides give a parameter set")
    }

    /// The vehicle as its parts (MODEL.md "Vehicle"): the kind, the body, the bars and
    /// each corner's parameters with its overrides applied, every one validated. A
    /// problem of a corner names the corner's key (`corner.rear.air_spring.…`: the
    /// most specific scope that set the key, else the one whose override made the
    /// set invalid); an override for a corner the kind does not have is refused.
    pub fn vehicle_layout(&self) -> Result<VehicleLayout, InvalidParameters> {
        self.validate()?;
        Ok(self.layout_unchecked())
    }

    fn layout_unchecked(&self) -> VehicleLayout {
        let kind = self.vehicle.kind;
        VehicleLayout {
            kind,
            body: self.body,
            anti_roll_bar: self.anti_roll_bar,
            corners: kind
                .corners()
                .iter()
                .map(|&c| (c, self.corner_parameters(c)))
                .collect(),
        }
    }

    /// The vehicle's own problems, for [`Parameters::validate`]: overrides for scopes
    /// the kind does not have, and each corner's problems that the top level does not
    /// have already (`own`).
    pub(crate) fn vehicle_problems(&self, own: &[Problem]) -> Vec<Problem> {
        let kind = self.vehicle.kind;
        let mut out: Vec<Problem> = Vec::new();
        let has: Vec<&str> = kind
            .corners()
            .iter()
            .flat_map(|&c| scopes_of(kind, c))
            .collect();
        for scope in self.corner.scopes() {
            if !has.contains(&scope) {
                let requirement = if kind == VehicleKind::Quarter {
                    "a quarter car has one corner, the top-level tables (set vehicle.kind = \"half-pitch\", \"half-roll\" or \"full\" for corners of their own)".to_string()
                } else {
                    format!(
                        "a {} car has no {scope} axle or corner (its scopes: {})",
                        kind.name(),
                        dedup(&has).join(", ")
                    )
                };
                out.push(Problem::text(
                    format!("corner.{scope}"),
                    "[table]",
                    requirement,
                ));
            }
        }
        if kind == VehicleKind::Quarter {
            return out;
        }
        for &position in kind.corners() {
            let scopes: Vec<&str> = scopes_of(kind, position)
                .into_iter()
                .filter(|s| self.corner.scopes().contains(s))
                .collect();
            let Some(&last) = scopes.last() else {
                continue;
            };
            let p = self.corner_parameters(position);
            let Err(e) = p.validate_set(false) else {
                continue;
            };
            for q in e.problems {
                if own
                    .iter()
                    .any(|o| o.key == q.key && o.requirement == q.requirement)
                {
                    continue;
                }
                let (section, field) = q.key.split_once('.').unwrap_or((q.key.as_str(), ""));
                let scope = scopes
                    .iter()
                    .rev()
                    .find(|s| self.corner.overrides(s, section, field))
                    .copied()
                    .unwrap_or(last);
                let renamed = Problem {
                    key: format!("corner.{scope}.{}", q.key),
                    ..q
                };
                if !out
                    .iter()
                    .any(|o| o.key == renamed.key && o.requirement == renamed.requirement)
                {
                    out.push(renamed);
                }
            }
        }
        out
    }
}

fn dedup<'a>(names: &[&'a str]) -> Vec<&'a str> {
    let mut out: Vec<&str> = Vec::new();
    for n in names {
        if !out.contains(n) {
            out.push(n);
        }
    }
    out
}

#[cfg(test)]
mod tests;
