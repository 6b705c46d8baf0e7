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
    #[command(after_long_help = "Examples:\n  \
        airspring simulate                                    # thesis vehicle, closed, 4 rad/s\n  \
        airspring simulate --law approach --orifice-in 0.5 --omega 6\n  \
        airspring simulate input.dat --law position --json    # a thesis input file\n  \
        airspring simulate my.toml --out run.csv --thesis-out output.dat")]
    Simulate(SimulateArgs),
    /// Write a commented default configuration (the thesis vehicle, SI units).
    Init(InitArgs),
    /// Sweep the driving frequency and report transmissibility against it, as CSV
    /// and optionally as a plot.
    ///
    /// Without --config, one curve: the scenario as given (PATH, --law,
    /// --orifice-in). With --config, one curve per configuration, side by side;
    /// the orifice-opening ones (accumulated, law1, law2, law2-cutoff) open to
    /// --orifice-in, else to the scenario's open diameter if it is > 0, else to
    /// 0.5 in (the law-2 golden run's diameter). A thesis input file sweeps with
    /// the thesis integrator and measurement. Runs in parallel; the numbers are
    /// the same for any number of threads (RAYON_NUM_THREADS).
    Sweep(SweepArgs),
    /// Reproduce the thesis's figures on the embedded thesis vehicle: PNG and SVG
    /// plots, the CSV behind each, and summary.md.
    ///
    /// Sweeps 2–50 rad/s (log-spaced) for the non-accumulated and accumulated
    /// springs, law 1, law 2, law 2 with its cut-off (orifice open 0.5 in) and
    /// the mechanical reference, and runs the time histories at 1.3 Hz and at
    /// law 1's second peak.
    Figures(FiguresArgs),
}

/// The configurations a sweep can compare, by their command-line names.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ConfigArg {
    /// The non-accumulated spring: passive, orifice closed.
    Closed,
    /// The accumulated spring: passive, orifice open.
    Accumulated,
    /// Law 1: closed above equilibrium, open below.
    Law1,
    /// Law 2: closed moving away from equilibrium, open coming back.
    Law2,
    /// Law 2 below its cut-off (9.5 rad/s by default), passive-open above.
    Law2Cutoff,
    /// One-mass mechanical spring and dashpot with the closed spring's linearised
    /// natural frequency and damping (analytic, thesis Fig. 23).
    Mechanical,
}

/// `airspring sweep`.
#[derive(Debug, Args)]
pub struct SweepArgs {
    /// A TOML config or a thesis input file; the embedded thesis vehicle if absent.
    pub path: Option<PathBuf>,
    /// Orifice control law of the single curve (not with --config).
    #[arg(long, value_enum, conflicts_with = "configs")]
    pub law: Option<Law>,
    /// Open orifice diameter in inches (0 = closed); with --config the default is
    /// the scenario's open diameter if > 0, else 0.5 in.
    #[arg(long, value_name = "D", allow_negative_numbers = true)]
    pub orifice_in: Option<f64>,
    /// Integrator (default: the config's; thesis input files use the thesis integrator).
    #[arg(long, value_enum)]
    pub integrator: Option<IntegratorArg>,
    /// Lowest driving frequency (rad/s).
    #[arg(long, value_name = "W", allow_negative_numbers = true)]
    pub from: f64,
    /// Highest driving frequency (rad/s).
    #[arg(long, value_name = "W", allow_negative_numbers = true)]
    pub to: f64,
    /// Number of driving frequencies, both ends included.
    #[arg(long, value_name = "N")]
    pub points: usize,
    /// Space the frequencies evenly in log ω (default: evenly in ω).
    #[arg(long)]
    pub log: bool,
    /// A configuration to sweep; repeat to compare several side by side.
    #[arg(long = "config", value_name = "NAME", value_enum)]
    pub configs: Vec<ConfigArg>,
    /// Write the CSV here (default: stdout).
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
    /// Plot transmissibility against frequency (log axis); PNG or SVG by extension.
    #[arg(long, value_name = "FILE.png|FILE.svg")]
    pub plot: Option<PathBuf>,
}

/// `airspring figures`.
#[derive(Debug, Args)]
pub struct FiguresArgs {
    /// Folder to write into (created if missing).
    #[arg(long, value_name = "DIR", default_value = "figures")]
    pub out: PathBuf,
    /// Driving frequencies per curve.
    #[arg(long, value_name = "N", default_value_t = 100)]
    pub points: usize,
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
}
