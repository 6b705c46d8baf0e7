//! The one key registry: every parameter declared once, with its dotted key, its
//! SI unit and the thesis's, the one-line documentation `airspring init` writes,
//! its sign and physical range, whether a study may vary it (optimise, fit) and
//! its short aliases. The key list ([`super::dotted::keys`]), the documented
//! config ([`crate::io::config::KEY_DOCS`]), the numeric keys of the studies
//! ([`NUMERIC_KEYS`]), [`Parameters::named_values`] and the per-key checks of
//! [`Parameters::validate`] are all read from [`KEYS`].
//!
//! Each entry names its field as `section.field`: the accessors the macros build
//! from it are checked by the compiler, and a test checks the list against the
//! fields the serde derive of [`Parameters`] declares (each once, in order).
//! Rules between keys (ratios, time scales, the air network's needs) stay as code
//! in `validate/`.

use super::names::Named;
use super::Parameters;

/// How a key's value is held in a parameter set.
#[derive(Clone, Copy)]
pub enum Access {
    /// A plain number (SI).
    Number {
        /// Reads it.
        get: fn(&Parameters) -> f64,
        /// Writes it.
        set: fn(&mut Parameters, f64),
    },
    /// A number that may be left unset (its default is another key's).
    Optional {
        /// Reads it.
        get: fn(&Parameters) -> Option<f64>,
        /// Writes it.
        set: fn(&mut Parameters, Option<f64>),
    },
    /// A name, a flag, a whole number or a list: set through serde
    /// ([`Parameters::set_key`]); the function only names the field, so that the
    /// compiler checks it exists.
    Other(fn(&Parameters)),
    /// A key of the TOML file that is no field (`spring_table.csv`, read into the
    /// table's columns).
    ConfigOnly,
}

impl std::fmt::Debug for Access {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Access::Number { .. } => "Number",
            Access::Optional { .. } => "Optional",
            Access::Other(_) => "Other",
            Access::ConfigOnly => "ConfigOnly",
        })
    }
}

/// The sign a number must have, checked before its range.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Sign {
    /// Any finite number.
    Any,
    /// `> 0`.
    Positive,
    /// `≥ 0`.
    NonNegative,
}

/// The physical range of a key: what validation refuses beyond its sign. A value
/// outside it is no quarter car (a 1e300 m³ accumulator, a 1e-9 m pipe) and would
/// only fail later inside a run, naming no key.
#[derive(Debug, Clone, Copy)]
pub struct Range {
    /// Lower bound (SI).
    pub lo: f64,
    /// Upper bound (SI).
    pub hi: f64,
    /// Whether `lo` itself is refused (`(lo, …`).
    pub lo_open: bool,
    /// Whether `hi` itself is refused (`…, hi)`).
    pub hi_open: bool,
    /// Whether 0 is accepted below `lo` (the key's "off").
    pub zero_is_off: bool,
    /// Why the range ends where it does ("" when the interval says it all).
    pub why: &'static str,
}

impl Range {
    /// Whether a finite value lies in the range.
    pub fn admits(&self, v: f64) -> bool {
        let above = if self.lo_open {
            v > self.lo
        } else {
            v >= self.lo
        };
        let below = if self.hi_open {
            v < self.hi
        } else {
            v <= self.hi
        };
        (above && below) || (self.zero_is_off && v == 0.0)
    }
}

/// A short name for a key (`cs` for `vehicle.spring_damping_n_s_m`), in the
/// key's SI unit or in another (`orifice_in`: the open diameter in inches).
#[derive(Debug, Clone, Copy)]
pub struct Alias {
    /// The name.
    pub name: &'static str,
    /// Its unit.
    pub unit: &'static str,
    /// SI units per unit of the alias (1 when it is the key's SI unit).
    pub si_per_unit: f64,
}

/// One parameter, declared once.
#[derive(Debug, Clone, Copy)]
pub struct KeySpec {
    /// The TOML table (`vehicle`, `orifice`, …).
    pub section: &'static str,
    /// The field in it (`open_diameter_m`).
    pub key: &'static str,
    /// `section.key`, as configs and messages name it.
    pub dotted_key: &'static str,
    /// Its SI unit (`1` for a ratio, "" for a name or flag).
    pub si_unit: &'static str,
    /// The unit the thesis gives it in (its SI unit when the thesis gives it so).
    pub thesis_unit: &'static str,
    /// SI units per thesis unit.
    pub si_per_thesis: f64,
    /// Its one-line documentation; a name key's choices follow it in
    /// [`Self::documentation`], which `airspring init` writes above the key.
    pub doc: &'static str,
    /// Its sign (for a number).
    pub sign: Sign,
    /// Said after the sign's requirement (`a delay`), or "".
    pub sign_note: &'static str,
    /// Its physical range, if it has one of its own.
    pub range: Option<Range>,
    /// Whether it is checked in code (its finiteness too), not by the per-key rules.
    pub in_code: bool,
    /// Whether a design study may vary it by name (`optimize --vary NAME=LO:HI`).
    pub optimisable: bool,
    /// Whether `fit` may estimate it.
    pub fittable: bool,
    /// Its short names.
    pub aliases: &'static [Alias],
    access: Access,
    /// The value an optional number takes when unset (another key's, computed).
    unset: Option<fn(&Parameters) -> f64>,
    /// A name's list ([`super::names`]): `(name, description)` of each choice.
    names: Option<fn() -> Choices>,
}

/// A name key's choices: `(name, description)` of each.
pub type Choices = Vec<(&'static str, &'static str)>;

/// `(name, description)` of every variant of a list of names.
fn name_list<T: Named>() -> Choices {
    T::ALL.iter().map(|v| (v.name(), v.description())).collect()
}

/// The one key that [`NUMERIC_KEYS`] and `optimize` named `NumericKey`.
pub type NumericKey = KeySpec;

impl KeySpec {
    /// A key with no sign, range or study flag (see the macros below).
    pub const fn new(
        section: &'static str,
        key: &'static str,
        dotted_key: &'static str,
        si_unit: &'static str,
        doc: &'static str,
        access: Access,
    ) -> Self {
        Self {
            section,
            key,
            dotted_key,
            si_unit,
            thesis_unit: si_unit,
            si_per_thesis: 1.0,
            doc,
            sign: Sign::Any,
            sign_note: "",
            range: None,
            in_code: false,
            optimisable: false,
            fittable: false,
            aliases: &[],
            access,
            unset: None,
            names: None,
        }
    }

    const fn thesis(mut self, unit: &'static str, si_per_thesis: f64) -> Self {
        self.thesis_unit = unit;
        self.si_per_thesis = si_per_thesis;
        self
    }

    const fn positive(mut self) -> Self {
        self.sign = Sign::Positive;
        self
    }

    const fn non_negative(mut self) -> Self {
        self.sign = Sign::NonNegative;
        self
    }

    const fn note(mut self, note: &'static str) -> Self {
        self.sign_note = note;
        self
    }

    const fn range(mut self, lo: f64, hi: f64, why: &'static str) -> Self {
        self.range = Some(Range {
            lo,
            hi,
            lo_open: false,
            hi_open: false,
            zero_is_off: false,
            why,
        });
        self
    }

    const fn open_lo(mut self) -> Self {
        if let Some(r) = &mut self.range {
            r.lo_open = true;
        }
        self
    }

    const fn open_hi(mut self) -> Self {
        if let Some(r) = &mut self.range {
            r.hi_open = true;
        }
        self
    }

    const fn or_off(mut self) -> Self {
        if let Some(r) = &mut self.range {
            r.zero_is_off = true;
        }
        self
    }

    const fn code(mut self) -> Self {
        self.in_code = true;
        self
    }

    const fn optimisable(mut self) -> Self {
        self.optimisable = true;
        self
    }

    const fn fittable(mut self) -> Self {
        self.fittable = true;
        self
    }

    const fn aliases(mut self, aliases: &'static [Alias]) -> Self {
        self.aliases = aliases;
        self
    }

    /// What an optional number is when left unset, so that studies read and vary
    /// the value a run uses.
    const fn unset_is(mut self, value: fn(&Parameters) -> f64) -> Self {
        self.unset = Some(value);
        self
    }

    /// The list a name key takes its value from, so that its documentation lists
    /// every choice ([`Self::documentation`]).
    const fn names<T: Named>(mut self) -> Self {
        self.names = Some(name_list::<T>);
        self
    }

    /// The choices of a name key, `(name, description)`, from its list of names.
    pub fn choices(&self) -> Option<Choices> {
        self.names.map(|list| list())
    }

    /// What `airspring init` writes above the key: its doc, then for a name key
    /// one line per choice (`  "passive": Orifice fixed at …`), from the list of
    /// names, so that a new choice cannot be left out.
    pub fn documentation(&self) -> String {
        let mut out = self.doc.to_string();
        for (name, description) in self.choices().unwrap_or_default() {
            out.push_str(&format!("\n  \"{name}\": {description}"));
        }
        out
    }

    /// How the value is held.
    pub fn access(&self) -> Access {
        self.access
    }

    /// Its number in a parameter set: `None` for a name, flag or list, or an
    /// optional number left unset.
    pub fn number(&self, p: &Parameters) -> Option<f64> {
        match self.access {
            Access::Number { get, .. } => Some(get(p)),
            Access::Optional { get, .. } => get(p),
            Access::Other(_) | Access::ConfigOnly => None,
        }
    }

    /// Its value in a parameter set (SI), an unset optional number's being the
    /// one it stands for (its `unset_is` accessor); NaN for a key that holds no number.
    pub fn get(&self, p: &Parameters) -> f64 {
        self.number(p)
            .or_else(|| self.unset.map(|value| value(p)))
            .unwrap_or(f64::NAN)
    }

    /// Sets its value (SI); a key that holds no number is left as it is (every
    /// optimisable and fittable key holds one: the registry's tests check it).
    pub fn set(&self, p: &mut Parameters, si: f64) {
        match self.access {
            Access::Number { set, .. } => set(p, si),
            Access::Optional { set, .. } => set(p, Some(si)),
            Access::Other(_) | Access::ConfigOnly => {}
        }
    }

    /// `section.key`, as validation names it.
    pub fn dotted(&self) -> String {
        self.dotted_key.to_string()
    }

    /// A value in SI in the thesis's unit.
    pub fn to_thesis(&self, si: f64) -> f64 {
        si / self.si_per_thesis
    }

    /// The name studies give it: its first alias, else its field.
    pub fn short_name(&self) -> &'static str {
        self.aliases.first().map_or(self.key, |a| a.name)
    }

    /// Whether a finite number has the key's sign.
    pub fn sign_admits(&self, v: f64) -> bool {
        match self.sign {
            Sign::Any => true,
            Sign::Positive => v > 0.0,
            Sign::NonNegative => v >= 0.0,
        }
    }

    /// What a number of the wrong sign must satisfy.
    pub fn sign_requirement(&self) -> Option<String> {
        let base = match self.sign {
            Sign::Any => return None,
            Sign::Positive => "must be > 0",
            Sign::NonNegative => "must be ≥ 0",
        };
        Some(if self.sign_note.is_empty() {
            base.to_string()
        } else {
            format!("{base} ({})", self.sign_note)
        })
    }

    /// What a value outside its range must satisfy.
    pub fn range_requirement(&self) -> Option<String> {
        let r = self.range?;
        let (lo, hi) = (crate::error::Shown(r.lo), crate::error::Shown(r.hi));
        let unit = if self.si_unit == "1" {
            String::new()
        } else {
            format!(" {}", self.si_unit)
        };
        let (open, close) = (
            if r.lo_open { '(' } else { '[' },
            if r.hi_open { ')' } else { ']' },
        );
        let why = if r.why.is_empty() {
            String::new()
        } else {
            format!(": {}", r.why)
        };
        Some(if r.zero_is_off {
            format!("must be 0 (off) or lie in {open}{lo}, {hi}{close}{unit}{why}")
        } else {
            format!("must lie in {open}{lo}, {hi}{close}{unit}{why}")
        })
    }
}

/// One entry: its section, field, dotted key, unit, doc and access.
macro_rules! entry {
    ($sec:ident . $field:ident, $unit:expr, $doc:literal, $access:expr) => {
        KeySpec::new(
            stringify!($sec),
            stringify!($field),
            concat!(stringify!($sec), ".", stringify!($field)),
            $unit,
            $doc,
            $access,
        )
    };
}

/// A key that holds a number.
macro_rules! number {
    ($sec:ident . $field:ident, $unit:literal, $doc:literal) => {
        entry!(
            $sec.$field,
            $unit,
            $doc,
            Access::Number {
                get: |p| p.$sec.$field,
                set: |p, v| p.$sec.$field = v,
            }
        )
    };
}

/// A number that may be left unset.
macro_rules! optional {
    ($sec:ident . $field:ident, $unit:literal, $doc:literal) => {
        entry!(
            $sec.$field,
            $unit,
            $doc,
            Access::Optional {
                get: |p| p.$sec.$field,
                set: |p, v| p.$sec.$field = v,
            }
        )
    };
}

/// A name, flag, whole number or list.
macro_rules! other {
    ($sec:ident . $field:ident, $doc:literal) => {
        entry!(
            $sec.$field,
            "",
            $doc,
            Access::Other(|p| {
                let _ = &p.$sec.$field;
            })
        )
    };
}

/// A column of the spring table, whose serde is written by hand: the registry's
/// test checks it against serde instead of the compiler.
macro_rules! column {
    ($sec:ident . $field:ident, $doc:literal) => {
        entry!($sec.$field, "", $doc, Access::Other(|_| {}))
    };
}

/// A key of the file that is no field.
macro_rules! config_only {
    ($sec:ident . $field:ident, $doc:literal) => {
        entry!($sec.$field, "", $doc, Access::ConfigOnly)
    };
}

/// An alias in the key's SI unit.
pub(crate) const fn alias(name: &'static str) -> Alias {
    Alias {
        name,
        unit: "",
        si_per_unit: 1.0,
    }
}

mod table;
#[cfg(test)]
mod tests;

pub use table::KEYS;

/// The key with this dotted name.
pub fn spec(dotted_key: &str) -> Option<&'static KeySpec> {
    KEYS.iter().find(|k| k.dotted_key == dotted_key)
}

/// The keys a design study may vary by name (`optimize --vary`), in config order.
/// `terrain.omega_rad_s` is among them; a study over the sine band refuses it,
/// since the band sweeps it.
pub fn optimisable() -> impl Iterator<Item = &'static KeySpec> {
    KEYS.iter().filter(|k| k.optimisable)
}

/// The keys `fit` may estimate, in config order.
pub fn fittable() -> impl Iterator<Item = &'static KeySpec> {
    KEYS.iter().filter(|k| k.fittable)
}

/// A key found by [`resolve`]: the key, and the unit of the name it was given by.
#[derive(Debug, Clone, Copy)]
pub struct Resolved {
    /// The key.
    pub spec: &'static KeySpec,
    /// The unit of the name (the key's SI unit, or an alias's own).
    pub unit: &'static str,
    /// SI units per unit of the name.
    pub si_per_unit: f64,
}

impl Resolved {
    /// A value in the name's unit, in SI.
    pub fn to_si(&self, value: f64) -> f64 {
        value * self.si_per_unit
    }
}

/// A name that gives no key.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("unknown parameter `{name}`{hint}")]
pub struct UnknownName {
    /// The name as given.
    pub name: String,
    /// ` (… is in several sections: …)`, or "".
    pub hint: String,
}

/// The key a name gives: its dotted key (`vehicle.spring_damping_n_s_m`), its
/// field alone when no other section has a field of that name
/// (`spring_damping_n_s_m`), or an alias (`cs`, `orifice_in`).
pub fn resolve(name: &str) -> Result<Resolved, UnknownName> {
    resolve_in(name, |_| true)
}

/// [`resolve`] among the keys `admit` lets through (a study's: [`optimisable`],
/// [`fittable`]): a field alone need be unique among those only.
pub fn resolve_in(name: &str, admit: impl Fn(&KeySpec) -> bool) -> Result<Resolved, UnknownName> {
    let plain = |spec: &'static KeySpec| Resolved {
        spec,
        unit: spec.si_unit,
        si_per_unit: 1.0,
    };
    let keys = || KEYS.iter().filter(|k| admit(k));
    if let Some(k) = keys().find(|k| k.dotted_key == name) {
        return Ok(plain(k));
    }
    for k in keys() {
        if let Some(a) = k.aliases.iter().find(|a| a.name == name) {
            let unit = if a.unit.is_empty() { k.si_unit } else { a.unit };
            return Ok(Resolved {
                spec: k,
                unit,
                si_per_unit: a.si_per_unit,
            });
        }
    }
    let same: Vec<&'static KeySpec> = keys().filter(|k| k.key == name).collect();
    match same.as_slice() {
        [k] => Ok(plain(k)),
        [] => Err(UnknownName {
            name: name.to_string(),
            hint: String::new(),
        }),
        many => Err(UnknownName {
            name: name.to_string(),
            hint: format!(
                " (`{name}` is in several sections: name one, `{}`)",
                many.iter()
                    .map(|k| k.dotted_key)
                    .collect::<Vec<_>>()
                    .join("` or `")
            ),
        }),
    }
}

/// The names a study takes for its keys, for messages: each key's field, then
/// its aliases in brackets (`spring_damping_n_s_m (cs)`).
pub fn names_with_aliases<'a>(keys: impl Iterator<Item = &'a KeySpec>) -> String {
    keys.map(|k| match k.aliases {
        [] => k.key.to_string(),
        aliases => format!(
            "{} ({})",
            k.key,
            aliases
                .iter()
                .map(|a| a.name)
                .collect::<Vec<_>>()
                .join(", ")
        ),
    })
    .collect::<Vec<_>>()
    .join(", ")
}

/// The keys with a number of their own in a parameter set: the studies' numeric
/// keys before the registry (every [`optimisable`] key), for the code that still
/// iterates `NUMERIC_KEYS`.
pub static NUMERIC_KEYS: std::sync::LazyLock<Vec<&'static KeySpec>> =
    std::sync::LazyLock::new(|| optimisable().collect());

/// The optimisable parameter with this key, given without its section
/// (`cutoff_rad_s`) or with it (`control.cutoff_rad_s`).
pub fn numeric_key(name: &str) -> Option<&'static KeySpec> {
    optimisable().find(|k| k.key == name || k.dotted_key == name)
}

impl Parameters {
    /// Every key that holds a plain number, with its value (config order), for
    /// validation and reports: `(key, value)`.
    pub fn named_values(&self) -> Vec<(&'static str, f64)> {
        KEYS.iter()
            .filter_map(|k| match k.access {
                Access::Number { get, .. } => Some((k.dotted_key, get(self))),
                _ => None,
            })
            .collect()
    }
}
