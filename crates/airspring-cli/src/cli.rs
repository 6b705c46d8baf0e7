//! The command line, as clap builds it.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};

/// Quarter-vehicle active air-spring suspension simulator.
///
/// The embedded default is the thesis vehicle (a 4.6 slug body on an air spring
/// with a 0.08 ft³ accumulator, the thesis input file), run in thesis mode: the
/// thesis program's flow formula, dead band, integrator, pressure lag and
/// measurement, reproduced exactly.
#[derive(Debug, Parser)]
#[command(name = "airspring", version, about, long_about)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Simulate one run and report its transmissibility and response frequencies.
    ///
    /// PATH is a TOML config (see `airspring init`) or a thesis input file
    /// (input.dat: one value a line, thesis units), told apart by content.
    /// Without PATH the embedded thesis vehicle runs.
    Simulate(SimulateArgs),
    /// Write a commented default configuration (the thesis vehicle, SI units).
    Init(InitArgs),
    /// Show convergence: transmissibility against tolerance (adaptive) and step
    /// (thesis, RK4) for each law, against a tight-tolerance reference.
    Converge(ConvergeArgs),
}

/// `airspring converge`.
#[derive(Debug, Args)]
pub struct ConvergeArgs {
    /// A TOML config or a thesis input file; the embedded thesis vehicle if absent.
    pub path: Option<PathBuf>,
    /// Laws to study (repeatable); all four if absent.
    #[arg(long, value_enum)]
    pub law: Vec<Law>,
    /// Big-orifice (open) diameter in inches (default: the scenario's, or 0.5 if it is closed).
    #[arg(long, value_name = "D", allow_negative_numbers = true)]
    pub orifice_in: Option<f64>,
    /// Driving frequency of the sine terrain (rad/s).
    #[arg(long, value_name = "RAD_S", allow_negative_numbers = true)]
    pub omega: Option<f64>,
}

/// Where the vehicle comes from, and what to change on it.
#[derive(Debug, Clone, Args)]
pub struct ScenarioArgs {
    /// A TOML config or a thesis input file; the embedded thesis vehicle if absent.
    pub path: Option<PathBuf>,
    /// Orifice control law.
    #[arg(long, value_enum)]
    pub law: Option<Law>,
    /// Big-orifice (open) diameter in inches, as the thesis gives it (0 = closed).
    #[arg(long, value_name = "D", allow_negative_numbers = true)]
    pub orifice_in: Option<f64>,
    /// Driving frequency of the sine terrain (rad/s).
    #[arg(long, value_name = "RAD_S", allow_negative_numbers = true)]
    pub omega: Option<f64>,
    /// Integrator (default: the config's; thesis input files use the thesis integrator).
    #[arg(long, value_enum)]
    pub integrator: Option<IntegratorArg>,
}

/// `airspring simulate`.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// Print one JSON object to stdout instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Write the time history as CSV (SI, units in the header).
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
    /// Write the time history as the thesis program's output.dat (thesis units).
    #[arg(long, value_name = "FILE.dat")]
    pub thesis_out: Option<PathBuf>,
}

/// `airspring init`.
#[derive(Debug, Args)]
pub struct InitArgs {
    /// Where to write the config; stdout if absent.
    pub file: Option<PathBuf>,
    /// Overwrite an existing file.
    #[arg(long)]
    pub force: bool,
}

/// The control laws by their command-line names.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Law {
    /// Orifice fixed at its open diameter (0 = the non-accumulated spring).
    Passive,
    /// Law 1: closed above equilibrium (x_s > 0), open below.
    Position,
    /// Law 2: closed moving away from equilibrium (x_s v_s > 0), open coming back.
    Approach,
    /// Law 2 below the cut-off frequency (9.5 rad/s by default), passive-open above.
    ApproachCutoff,
}

/// The integrators by their command-line names.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum IntegratorArg {
    /// The thesis program's: Runge–Kutta–Gill start, then its predictor–corrector.
    Thesis,
    /// Classic fourth-order Runge–Kutta at the fixed step.
    Rk4,
    /// Dormand–Prince 5(4) with located switching events and exact sliding; stops at steady state.
    Adaptive,
}
