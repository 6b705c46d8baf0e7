//! Loading a scenario: the embedded default, a TOML config or a thesis input
//! file, plus the command line's changes, validated. Every failure here is a
//! [`BadInput`]: exit code 2.

use std::fmt;
use std::path::{Path, PathBuf};

use airspring::io::{config, thesis_input};
use airspring::units::M_PER_IN;
use airspring::Parameters;

use crate::cli::ScenarioArgs;

/// Marks an error as the user's input (exit code 2).
#[derive(Debug)]
pub struct BadInput(pub String);

impl fmt::Display for BadInput {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for BadInput {}

/// Builds a bad-input error.
pub fn bad(msg: impl Into<String>) -> anyhow::Error {
    anyhow::Error::new(BadInput(msg.into()))
}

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
}

/// Reads parameters from a path (TOML or thesis input, told apart by content).
pub fn load_path(path: &Path) -> anyhow::Result<(Parameters, Source)> {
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
        ))
    } else {
        let p = config::parse(&text).map_err(|e| bad(format!("config {}: {e}", path.display())))?;
        Ok((p, Source::Toml(path.to_path_buf())))
    }
}

/// Loads the scenario the arguments name, applies their changes and validates it.
pub fn load(args: &ScenarioArgs) -> anyhow::Result<Scenario> {
    let (mut params, source) = match &args.path {
        None => (Parameters::thesis(), Source::Embedded),
        Some(p) => load_path(p)?,
    };
    let mut changes = Vec::new();
    if let Some(law) = args.law {
        params.control.law = law;
        changes.push(format!("--law {}", params.control.law.name()));
    }
    if let Some(d) = args.orifice_in {
        if !d.is_finite() || d < 0.0 {
            return Err(bad(format!(
                "--orifice-in {d}: the orifice diameter must be a number ≥ 0 (inches)"
            )));
        }
        params.orifice.open_diameter_m = d * M_PER_IN;
        changes.push(format!("--orifice-in {d}"));
    }
    if let Some(w) = args.omega {
        if !w.is_finite() || w <= 0.0 {
            return Err(bad(format!(
                "--omega {w}: the driving frequency must be a number > 0 (rad/s)"
            )));
        }
        params.terrain.omega_rad_s = w;
        changes.push(format!("--omega {w}"));
    }
    if let Some(i) = args.integrator {
        params.solver.integrator = i;
        // The pressure lag belongs to the thesis integrator (MODEL.md: "every other mode
        // uses the current pressure"); choosing an integrator chooses it too.
        params.solver.pressure_lag = None;
        changes.push(format!("--integrator {}", params.solver.integrator.name()));
    }
    params.validate().map_err(|e| {
        let with = if changes.is_empty() {
            String::new()
        } else {
            format!(" with {}", changes.join(" "))
        };
        bad(format!("{source}{with}: {e}"))
    })?;
    Ok(Scenario { params, source })
}

impl Scenario {
    /// For a command that reports a transmissibility: refuses what cannot be
    /// measured (a still terrain, less than one driving period in the run), naming
    /// the key and where it came from, and warns where the thesis program itself
    /// would print a meaningless number.
    pub fn require_measurable(&self) -> anyhow::Result<()> {
        self.params
            .check_measurable()
            .map_err(|e| bad(format!("{}: {e}", self.source)))?;
        for w in self.params.measurement_warnings() {
            crate::output::note!("warning: {}: {w}", self.source);
        }
        Ok(())
    }
}
