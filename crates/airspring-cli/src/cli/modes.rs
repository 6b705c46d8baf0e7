//! `airspring modes`'s arguments.

use std::path::PathBuf;

use clap::{Args, ValueEnum};

/// The orifices' state the vehicle is linearised in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, ValueEnum)]
pub enum OrificeState {
    /// Every orifice closed: each spring on its own volume.
    #[default]
    Closed,
    /// Every orifice open at its open diameter (0.5 in where the config's is 0); only on a
    /// pipe flow model: a restriction's √Δp flow has no finite slope at rest, so no
    /// linearisation.
    Open,
}

#[derive(Debug, Args)]
pub struct ModesArgs {
    /// A TOML config (its [vehicle] kind, [body], bars and corners); the embedded
    /// thesis vehicle if absent.
    pub path: Option<PathBuf>,
    /// The orifices' state the vehicle is linearised in.
    #[arg(long, value_enum, default_value_t = OrificeState::Closed)]
    pub orifice: OrificeState,
    /// Print `{"modes": [{"name", "frequency_hz", "damping_ratio", "shape"}]}` to
    /// stdout instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Write the modes as CSV (name, frequency_hz, damping_ratio).
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
}
