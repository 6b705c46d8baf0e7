//! Loading a scenario: the embedded default, a TOML config or a thesis input
//! file, plus the command line's changes, validated. Every failure here is a
//! [`BadInput`]: exit code 2.

use std::fmt;
use std::path::{Path, PathBuf};

use airspring::error::InvalidParameters;
use airspring::io::{config, thesis_input};
use airspring::params::{IntegratorKind, LawKind};
use airspring::Parameters;

use crate::cli::{OrificeArgs, ScenarioArgs};

pub use crate::bad_input::{bad, BadInput};

/// What kind of file the parameters came from.
#[derive(Debug, Clone, PartialEq)]
pub enum Source {
    /// The embedded thesis vehicle.
    Embedded,
    /// A TOML config.
    Toml(PathBuf),
    /// A thesis input file.
    ThesisInput(PathBuf),
}

impl fmt::Display for Source {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Source::Embedded => write!(f, "the embedded thesis vehicle"),
            Source::Toml(p) => write!(f, "config {}", p.display()),
            Source::ThesisInput(p) => write!(f, "thesis input {}", p.display()),
        }
    }
}

/// A loaded, validated scenario.
#[derive(Debug, Clone)]
pub struct Scenario {
    /// The parameters, with the command line's changes.
    pub params: Parameters,
    /// Where they came from.
    pub source: Source,
    /// The thesis input file's fields and lines, when they came from one.
    pub thesis: Option<thesis_input::ThesisInput>,
    /// The keys the command line set (they came from a flag, not the file).
    pub flagged: Vec<&'static str>,
}

/// Reads parameters from a path (TOML or thesis input, told apart by content),
/// keeping a thesis input's fields and lines for messages.
fn load_file(
    path: &Path,
) -> anyhow::Result<(Parameters, Source, Option<thesis_input::ThesisInput>)> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| bad(format!("cannot read {}: {e}", path.display())))?;
    if text.trim_start_matches('\u{feff}').trim().is_empty() {
        return Err(bad(format!(
            "{} is empty: expected a TOML config (see `airspring init`) or a thesis input file",
            path.display()
        )));
    }
    if thesis_input::looks_like_thesis_input(&text) {
        let input = thesis_input::parse(&text)
            .map_err(|e| bad(format!("thesis input {}: {e}", path.display())))?;
        Ok((
            input.to_parameters(),
            Source::ThesisInput(path.to_path_buf()),
            Some(input),
        ))
    } else {
        let p = config::parse_at(&text, path.parent())
            .map_err(|e| bad(format!("config {}: {e}", path.display())))?;
        Ok((p, Source::Toml(path.to_path_buf()), None))
    }
}

/// Loads the scenario the arguments name, applies their changes and validates it.
pub fn load(args: &ScenarioArgs) -> anyhow::Result<Scenario> {
    load_with(args, |_| {})
}

/// [`load_with`] for a command that integrates adaptively whatever the scenario's
/// integrator (the stiffness rig, periodic orbits): PATH, --law and the orifice.
pub fn load_adaptive(
    path: Option<&PathBuf>,
    law: Option<LawKind>,
    orifice: OrificeArgs,
) -> anyhow::Result<Scenario> {
    load_with(
        &ScenarioArgs {
            path: path.cloned(),
            law,
            orifice,
            omega: None,
            integrator: None,
        },
        |p| {
            p.solver.integrator = IntegratorKind::Adaptive;
            p.solver.pressure_lag = None;
        },
    )
}

/// [`load`] with `adjust` applied before validation (what a command sets for its
/// own purpose, unnamed in messages: the rig's adaptive integration).
pub fn load_with(
    args: &ScenarioArgs,
    adjust: impl FnOnce(&mut Parameters),
) -> anyhow::Result<Scenario> {
    let (mut params, source, thesis) = match &args.path {
        None => (Parameters::thesis(), Source::Embedded, None),
        Some(p) => load_file(p)?,
    };
    let mut changes = Vec::new();
    let mut flagged = Vec::new();
    if let Some(law) = args.law {
        params.control.law = law;
        changes.push(format!("--law {}", params.control.law.name()));
        flagged.push("control.law");
    }
    if let Some(d_m) = args.orifice.open_diameter_m()? {
        params.orifice.open_diameter_m = d_m;
        changes.extend(args.orifice.flag());
        flagged.push("orifice.open_diameter_m");
    }
    if let Some(w) = args.omega {
        if !w.is_finite() || w <= 0.0 {
            return Err(bad(format!(
                "--omega {w}: the driving frequency must be a number > 0 (rad/s)"
            )));
        }
        params.terrain.omega_rad_s = w;
        changes.push(format!("--omega {w}"));
        flagged.push("terrain.omega_rad_s");
    }
    if let Some(i) = args.integrator {
        params.solver.integrator = i;
        // The pressure lag belongs to the thesis integrator (MODEL.md: "every other mode
        // uses the current pressure"); choosing an integrator chooses it too.
        params.solver.pressure_lag = None;
        changes.push(format!("--integrator {}", params.solver.integrator.name()));
    }
    adjust(&mut params);
    let scenario = Scenario {
        params,
        source,
        thesis,
        flagged,
    };
    scenario.params.validate().map_err(|e| {
        let with = if changes.is_empty() {
            String::new()
        } else {
            format!(" with {}", changes.join(" "))
        };
        bad(format!(
            "{}{with}: {}",
            scenario.source,
            scenario.explain(&e)
        ))
    })?;
    Ok(scenario)
}

impl Scenario {
    /// For a command that reports a transmissibility: refuses what cannot be
    /// measured (a still terrain, less than one driving period in the run), naming
    /// the key and where it came from, and warns where the thesis program itself
    /// would print a meaningless number.
    pub fn require_measurable(&self) -> anyhow::Result<()> {
        self.params
            .check_measurable()
            .map_err(|e| bad(format!("{}: {}", self.source, self.explain(&e))))?;
        for w in self.params.measurement_warnings() {
            crate::output::note!("warning: {}: {w}", self.source);
        }
        Ok(())
    }
}

impl Scenario {
    /// Bad values, each named by its key and, from a thesis input file, by the
    /// thesis field and line it was read from (unless a flag set it).
    pub fn explain(&self, e: &InvalidParameters) -> String {
        let mut out = String::from("invalid parameters:");
        for p in &e.problems {
            let origin = match &self.thesis {
                Some(t) if !self.flagged.contains(&p.key.as_str()) => t
                    .source_of(&p.key)
                    .map(|(name, meaning, line)| {
                        format!(" (thesis field `{name}`, {meaning}, line {line})")
                    })
                    .unwrap_or_default(),
                _ => String::new(),
            };
            out.push_str(&format!(
                "\n  {} = {}{origin}: {}",
                p.key,
                p.shown_value(),
                p.requirement
            ));
        }
        out
    }
}
