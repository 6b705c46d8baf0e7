//! The thesis's `input.dat` (MODEL.md "The thesis input"; listing `input`).
//!
//! One value a line, in the listing's fixed order, read `f10.0` (text after the
//! value is a comment); lines of asterisks separate the groups (`read(4,*)`).
//! Units are the thesis's: ft, slug, lbf, s; diameters and the design height in
//! inches. The reader converts to SI at once.

use std::sync::LazyLock;

use crate::error::{ThesisInputError, ThesisInputProblem};
use crate::params::registry::{self, KeySpec};
use crate::params::IntegratorKind;
use crate::params::Parameters;

/// One item of the layout: a field or a separator.
#[derive(Debug, Clone, Copy)]
enum Item {
    /// A field that sets a config key: its name, what it is, the key. Its unit and
    /// the factor to SI are the key's thesis unit in the registry.
    Key(&'static str, &'static str, &'static str),
    /// A field no key takes one to one: its name and meaning (with its unit).
    Other(&'static str, &'static str),
    Separator,
}
use Item::{Key as K, Other as O, Separator as SEP};

/// The listing's `read` order, the file's format.
const LAYOUT: [Item; 38] = [
    O("n", "number of equations, must be 5"),
    O("endno", "number of steps (0 = use h and endva)"),
    K("h", "step size", "run.step_s"),
    K("endva", "end time", "run.duration_s"),
    K("x", "start time", "run.start_time_s"),
    K("xout", "output interval", "run.output_interval_s"),
    SEP,
    K("ms", "sprung mass", "vehicle.sprung_mass_kg"),
    K("mt", "tire mass", "vehicle.tire_mass_kg"),
    SEP,
    K(
        "xs",
        "initial sprung displacement",
        "run.initial_sprung_displacement_m",
    ),
    K(
        "vs",
        "initial sprung velocity",
        "run.initial_sprung_velocity_m_s",
    ),
    K(
        "xt",
        "initial tire displacement",
        "run.initial_tire_displacement_m",
    ),
    K(
        "vt",
        "initial tire velocity",
        "run.initial_tire_velocity_m_s",
    ),
    SEP,
    K("tw", "terrain frequency", "terrain.omega_rad_s"),
    K("ta", "terrain amplitude", "terrain.amplitude_m"),
    SEP,
    K(
        "wt",
        "tire natural frequency",
        "vehicle.tire_frequency_rad_s",
    ),
    K("zt", "tire damping ratio", "vehicle.tire_damping_ratio"),
    K("cs", "air spring damping", "vehicle.spring_damping_n_s_m"),
    K("slope", "volume law slope", "air_spring.volume_slope_m2"),
    K(
        "yint",
        "volume law intercept",
        "air_spring.volume_intercept_m3",
    ),
    SEP,
    K("bo", "big orifice diameter", "orifice.open_diameter_m"),
    O("lo", "little orifice diameter (in, unused)"),
    SEP,
    K("pd", "piston diameter", "air_spring.piston_diameter_m"),
    K("ud", "upstream diameter", "orifice.upstream_diameter_m"),
    SEP,
    O("sd", "spring diameter (in, unused)"),
    K("dh", "design height", "air_spring.design_height_m"),
    K(
        "av",
        "accumulator volume",
        "air_spring.accumulator_volume_m3",
    ),
    K(
        "dc",
        "discharge coefficient",
        "orifice.discharge_coefficient",
    ),
    O("temp", "temperature (°R, unused)"),
    K(
        "gamma",
        "specific heat ratio",
        "air_spring.heat_capacity_ratio",
    ),
    O("sac", "specific air constant (unused)"),
    K("g", "gravity", "vehicle.gravity_m_s2"),
];

/// The fields that set the time span (`endno` with them): not one to one.
const TIME_SPAN: [&str; 3] = ["h", "x", "endva"];

/// The registry's entry of a field's key.
fn spec_of(key: &str) -> &'static KeySpec {
    registry::spec(key).expect("a thesis field's key is in the registry (checked by a test)")
}

/// The fields that map one-to-one onto an SI parameter, with the key's entry.
/// (`h`, `endva`, `x`, `endno` set the time span; `n`, `lo`, `sd`, `temp`, `sac`
/// are read but unused, as in the listing.)
fn converted() -> impl Iterator<Item = (&'static str, &'static KeySpec)> {
    LAYOUT.iter().filter_map(|it| match *it {
        Item::Key(name, _, key) if !TIME_SPAN.contains(&name) => Some((name, spec_of(key))),
        _ => None,
    })
}

/// Each field's meaning as the file's comments and messages give it: a keyed
/// field's with the key's thesis unit (`sprung mass (slug)`; none for a ratio).
static MEANINGS: LazyLock<Vec<(&'static str, String)>> = LazyLock::new(|| {
    LAYOUT
        .iter()
        .filter_map(|it| match *it {
            Item::Key(name, what, key) => Some((
                name,
                match spec_of(key).thesis_unit {
                    "1" | "" => what.to_string(),
                    unit => format!("{what} ({unit})"),
                },
            )),
            Item::Other(name, meaning) => Some((name, meaning.to_string())),
            Item::Separator => None,
        })
        .collect()
});

/// What a field means ([`MEANINGS`]).
fn meaning(name: &str) -> &'static str {
    MEANINGS
        .iter()
        .find(|(n, _)| *n == name)
        .map_or("", |(_, m)| m.as_str())
}

/// The raw values of a thesis input file, in thesis units, by name, with the
/// line each came from.
#[derive(Debug, Clone, PartialEq)]
pub struct ThesisInput {
    values: Vec<(&'static str, f64)>,
    lines: Vec<(&'static str, usize)>,
}

impl ThesisInput {
    /// Where a config key came from in this file: the thesis field's name, its
    /// meaning and its 1-based line (`("ta", "terrain amplitude (ft)", 17)` for
    /// `terrain.amplitude_m`), if a field sets that key.
    pub fn source_of(&self, key: &str) -> Option<(&'static str, &'static str, usize)> {
        let name = LAYOUT.iter().find_map(|it| match *it {
            Item::Key(name, _, k) if k == key => Some(name),
            _ => None,
        })?;
        let line = self.lines.iter().find(|(n, _)| *n == name)?.1;
        Some((name, meaning(name), line))
    }

    /// The value of a field by its thesis name (`ms`, `tw`, …).
    pub fn get(&self, name: &str) -> Option<f64> {
        self.values
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, v)| *v)
    }

    fn req(&self, name: &str) -> f64 {
        self.get(name).expect("every layout field is read")
    }

    /// Converts to an SI parameter set for the thesis program: thesis integrator,
    /// pressure lag, thesis flow, passive law (the file does not name a law).
    pub fn to_parameters(&self) -> Parameters {
        let mut p = Parameters::thesis();
        let v = |n| self.req(n);
        let (x0, endva, endno) = (v("x"), v("endva"), v("endno"));
        p.run.step_s = if endno > 0.0 {
            (endva - x0) / endno
        } else {
            v("h")
        };
        p.run.start_time_s = x0;
        p.run.duration_s = endva - x0;
        for (name, spec) in converted() {
            spec.set(&mut p, v(name) * spec.si_per_thesis);
        }
        p.solver.integrator = IntegratorKind::Thesis;
        p.solver.pressure_lag = Some(true);
        p
    }
}

/// The UTF-8 byte-order mark some editors put first; not part of the content.
const BOM: char = '\u{feff}';

/// Whether a text looks like a thesis input file rather than a TOML config: its
/// first non-blank line (after a byte-order mark) starts with something written as
/// a number (`NaN`, `inf` and `1e400` too: they are the file's errors to report, not
/// TOML) and has no `=` or `[`.
pub fn looks_like_thesis_input(text: &str) -> bool {
    let text = text.strip_prefix(BOM).unwrap_or(text);
    text.lines()
        .map(str::trim)
        .find(|l| !l.is_empty())
        .is_some_and(|l| {
            !l.contains('=')
                && !l.starts_with('[')
                && l.split_whitespace().next().is_some_and(written_as_number)
        })
}

/// A token in Fortran's notation with `D` exponents written as `e`.
fn fortran_to_rust(tok: &str) -> String {
    tok.replace(['d', 'D'], "e")
}

/// Whether a token is written as a number of any value (finite or not).
fn written_as_number(tok: &str) -> bool {
    fortran_to_rust(tok).parse::<f64>().is_ok()
}

/// Reads a Fortran real as `f10.0` would take it (`1.5`, `-0.015`, `.055`, `1e-3`,
/// `1.0D-3`), refusing what is no finite value: NaN, infinity, overflow (`1e400`),
/// and a non-zero value that underflows to 0 (`1e-400`).
fn parse_fortran_real(tok: &str) -> Result<f64, ThesisInputProblem> {
    let t = fortran_to_rust(tok);
    let v = t
        .parse::<f64>()
        .map_err(|_| ThesisInputProblem::NotANumber)?;
    if v.is_nan() {
        return Err(ThesisInputProblem::NaN);
    }
    let mantissa = t.split(['e', 'E']).next().unwrap_or("");
    let digits = mantissa.chars().any(|c| c.is_ascii_digit());
    if v.is_infinite() {
        // `inf`/`infinity` are written infinite; digits that do not fit overflowed.
        return Err(if digits {
            ThesisInputProblem::Overflow
        } else {
            ThesisInputProblem::Infinite
        });
    }
    if v == 0.0 && mantissa.chars().any(|c| ('1'..='9').contains(&c)) {
        return Err(ThesisInputProblem::Underflow);
    }
    Ok(v)
}

/// Parses a thesis input file: the layout's lines in order, each value line one
/// value followed by optional text (a second number on the line is an error), and
/// after the last field only blank, text or separator lines (a value line there is
/// an error: a duplicated line would have shifted every value). A leading
/// byte-order mark is skipped.
pub fn parse(text: &str) -> Result<ThesisInput, ThesisInputError> {
    let text = text.strip_prefix(BOM).unwrap_or(text);
    let mut lines = text.lines().enumerate();
    let mut values = Vec::with_capacity(31);
    let mut value_lines = Vec::with_capacity(31);
    for item in LAYOUT {
        let (field, meaning) = match item {
            Item::Key(f, ..) | Item::Other(f, _) => (f, meaning(f)),
            Item::Separator => ("********", "separator line"),
        };
        let Some((i, line)) = lines.next() else {
            return Err(ThesisInputError {
                line: text.lines().count() + 1,
                field,
                meaning,
                text: String::new(),
                reason: ThesisInputProblem::MissingLine,
            });
        };
        let bad = |reason| ThesisInputError {
            line: i + 1,
            field,
            meaning,
            text: line.to_string(),
            reason,
        };
        match item {
            Item::Separator => {
                if !line.trim_start().starts_with('*') {
                    return Err(bad(ThesisInputProblem::NotASeparator));
                }
            }
            Item::Key(..) | Item::Other(..) => {
                let mut tokens = line.split_whitespace();
                let tok = tokens
                    .next()
                    .ok_or_else(|| bad(ThesisInputProblem::EmptyLine))?;
                let v = parse_fortran_real(tok).map_err(bad)?;
                if let Some(second) = tokens.next().filter(|t| written_as_number(t)) {
                    return Err(bad(ThesisInputProblem::SecondNumber {
                        second: second.to_string(),
                    }));
                }
                if field == "n" && v != 5.0 {
                    return Err(bad(ThesisInputProblem::WrongEquationCount));
                }
                values.push((field, v));
                value_lines.push((field, i + 1));
            }
        }
    }
    for (i, line) in lines {
        if line
            .split_whitespace()
            .next()
            .is_some_and(written_as_number)
        {
            return Err(ThesisInputError {
                line: i + 1,
                field: ThesisInputError::AFTER_LAST_FIELD,
                meaning: "the layout ends with g, gravity",
                text: line.to_string(),
                reason: ThesisInputProblem::ExtraValue,
            });
        }
    }
    Ok(ThesisInput {
        values,
        lines: value_lines,
    })
}

/// Writes a parameter set back in the thesis input format (thesis units), with
/// the listing's comments, so the thesis program can read it.
pub fn write(p: &Parameters) -> String {
    let mut out = String::new();
    let r = &p.run;
    let value = |name: &str| -> f64 {
        match name {
            "n" => 5.0,
            "endno" | "lo" => 0.0,
            "h" => r.step_s,
            "x" => r.start_time_s,
            "endva" => r.start_time_s + r.duration_s,
            "sd" => 3.9,
            "temp" => 520.0,
            "sac" => 1716.0,
            _ => {
                let (_, spec) = converted()
                    .find(|(n, _)| *n == name)
                    .expect("a converted field");
                spec.to_thesis(spec.get(p))
            }
        }
    };
    for item in LAYOUT {
        match item {
            Item::Separator => out.push_str("**********\n"),
            Item::Key(name, ..) | Item::Other(name, _) => {
                let meaning = meaning(name);
                let num = if name == "n" {
                    "5".to_string()
                } else {
                    format!("{}", round_sig(value(name)))
                };
                out.push_str(&format!("{num:<10}{name} - {meaning}\n"));
            }
        }
    }
    out
}

/// Rounds away conversion noise (15 significant digits) for a readable file.
fn round_sig(v: f64) -> f64 {
    if v == 0.0 {
        return 0.0;
    }
    format!("{v:.14e}").parse().unwrap_or(v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_field_names_the_key_it_sets() {
        // Every keyed field's key is a number of the registry, each key once.
        let mut keys: Vec<&str> = LAYOUT
            .iter()
            .filter_map(|it| match *it {
                Item::Key(_, _, key) => Some(key),
                _ => None,
            })
            .collect();
        for key in &keys {
            assert!(
                spec_of(key).number(&Parameters::thesis()).is_some(),
                "{key}"
            );
        }
        let n = keys.len();
        keys.sort_unstable();
        keys.dedup();
        assert_eq!(keys.len(), n, "a key set by two fields");
        // The units come from the registry's thesis units.
        for (name, want) in [
            ("h", "step size (s)"),
            ("ms", "sprung mass (slug)"),
            ("vs", "initial sprung velocity (ft/s)"),
            ("zt", "tire damping ratio"),
            ("cs", "air spring damping (lbf·s/ft)"),
            ("slope", "volume law slope (ft³/ft)"),
            ("bo", "big orifice diameter (in)"),
            ("g", "gravity (ft/s²)"),
            ("sd", "spring diameter (in, unused)"),
        ] {
            assert_eq!(meaning(name), want);
        }
        let input = parse(crate::io::THESIS_INPUT).unwrap();
        let (name, meaning, line) = input.source_of("terrain.amplitude_m").unwrap();
        assert_eq!((name, meaning), ("ta", "terrain amplitude (ft)"));
        let text_line = crate::io::THESIS_INPUT.lines().nth(line - 1).unwrap();
        assert!(text_line.contains("0.0416667"), "{text_line}");
    }

    const THESIS: &str = include_str!("thesis-input.dat");

    #[test]
    fn the_thesis_input_gives_the_embedded_default() {
        let p = parse(THESIS).unwrap().to_parameters();
        let d = Parameters::thesis();
        for ((k, a), (_, b)) in p.named_values().iter().zip(d.named_values().iter()) {
            assert!((a - b).abs() <= 1e-15 * b.abs(), "{k}: {a} vs {b}");
        }
    }

    #[test]
    fn errors_name_line_field_and_text() {
        let bad = THESIS.replacen("4.6       ms", "4,6       ms", 1);
        let e = parse(&bad).unwrap_err();
        assert_eq!((e.line, e.field), (8, "ms"));
        assert!(e.to_string().contains("4,6"), "{e}");
        let short: String = THESIS.lines().take(12).map(|l| format!("{l}\n")).collect();
        let e = parse(&short).unwrap_err();
        assert_eq!(e.field, "xt");
    }

    #[test]
    fn written_files_read_back() {
        let p = Parameters::thesis();
        let back = parse(&write(&p)).unwrap().to_parameters();
        for ((k, a), (_, b)) in back.named_values().iter().zip(p.named_values().iter()) {
            assert!(
                (a - b).abs() <= 1e-13 * b.abs().max(1e-300),
                "{k}: {a} vs {b}"
            );
        }
    }

    #[test]
    fn tells_thesis_files_from_toml() {
        assert!(looks_like_thesis_input(THESIS));
        assert!(!looks_like_thesis_input("[vehicle]\nsprung_mass_kg = 60\n"));
        assert!(!looks_like_thesis_input("# comment\n[run]\n"));
        // A first value that is no value is still a thesis file, to be reported as one.
        for first in ["NaN", "nan", "inf", "-Infinity", "1e400", "1D400"] {
            let text = THESIS.replacen("5         n", &format!("{first} n"), 1);
            assert!(looks_like_thesis_input(&text), "{first}");
        }
        let bom = format!("\u{feff}{THESIS}");
        assert!(looks_like_thesis_input(&bom));
        assert!(!looks_like_thesis_input(
            "\u{feff}[run]\nduration_s = 1.0\n"
        ));
    }

    /// The line and field of the error `parse` gives for the thesis file with
    /// `from` replaced by `to` (once).
    fn error_for(from: &str, to: &str) -> ThesisInputError {
        assert!(THESIS.contains(from), "{from}");
        parse(&THESIS.replacen(from, to, 1)).unwrap_err()
    }

    #[test]
    fn values_that_are_no_finite_number_are_named() {
        let cases = [
            ("4.6       ms", "NaN ms", ThesisInputProblem::NaN),
            ("4.6       ms", "1e400 ms", ThesisInputProblem::Overflow),
            ("4.6       ms", "-1D400 ms", ThesisInputProblem::Overflow),
            ("4.6       ms", "inf ms", ThesisInputProblem::Infinite),
            ("4.6       ms", "1e-400 ms", ThesisInputProblem::Underflow),
            ("4.6       ms", "4,6 ms", ThesisInputProblem::NotANumber),
        ];
        for (from, to, want) in cases {
            let e = error_for(from, to);
            assert_eq!((e.line, e.field, &e.reason), (8, "ms", &want), "{to}: {e}");
        }
        let e = error_for("4.6       ms", "1e400 ms");
        assert!(e.to_string().contains("overflows"), "{e}");
        // 0 written as 0 is a value, not an underflow.
        assert!(parse(&THESIS.replacen("0.0       xs", "0e-400 xs", 1)).is_ok());
    }

    #[test]
    fn one_value_a_line_and_nothing_after_the_last() {
        // `1 2  wt - …` read 1 before: a second number is an error.
        let e = error_for("70.0      wt", "1 2  wt");
        assert_eq!((e.line, e.field), (19, "wt"));
        assert_eq!(
            e.reason,
            ThesisInputProblem::SecondNumber { second: "2".into() }
        );
        // Text after the value, with numbers later in it, stays a comment.
        assert!(parse(&THESIS.replacen("70.0      wt -", "70.0 wt 2 -", 1)).is_ok());
        // A duplicated line shifts every later value: the surplus is found at the end.
        let dup = THESIS.replacen("1.4       gamma", "520.0     temp\n1.4       gamma", 1);
        let e = parse(&dup).unwrap_err();
        assert_eq!(
            (e.line, &e.reason),
            (39, &ThesisInputProblem::ExtraValue),
            "{e}"
        );
        let extra = format!("{THESIS}9.81 g again\n");
        let e = parse(&extra).unwrap_err();
        assert_eq!(
            (e.line, e.field, &e.reason),
            (
                39,
                ThesisInputError::AFTER_LAST_FIELD,
                &ThesisInputProblem::ExtraValue
            )
        );
        // Blank lines, notes and separators after the last field are fine.
        assert!(parse(&format!(
            "{THESIS}\n**********\nnotes: the thesis vehicle\n\n"
        ))
        .is_ok());
        // A byte-order mark is not part of the first value.
        let p = parse(&format!("\u{feff}{THESIS}")).unwrap();
        assert_eq!(p, parse(THESIS).unwrap());
    }
}
