//! The arguments of the commands that vary the vehicle or the drive: `orbits`,
//! `study`, `stiffness`, `optimize`, `sweep`, `figures` and `fit`.

use std::path::PathBuf;

use airspring::params::{Configuration, IntegratorKind, LawKind, Metric};
use clap::{Args, Subcommand};

use super::{named, OrificeArgs, RoadArgs, ScenarioArgs, BAND_FROM_RAD_S, BAND_TO_RAD_S};

/// `airspring orbits`.
#[derive(Debug, Args)]
pub struct OrbitsArgs {
    /// A TOML config or a thesis input file; the embedded thesis vehicle if absent.
    pub path: Option<PathBuf>,
    /// Orifice control law (default: the scenario's).
    #[arg(long, value_parser = named::<LawKind>())]
    pub law: Option<LawKind>,
    #[command(flatten)]
    pub orifice: OrificeArgs,
    /// Lowest driving frequency (rad/s).
    #[arg(long, value_name = "W1", allow_negative_numbers = true)]
    pub from: f64,
    /// Highest driving frequency (rad/s).
    #[arg(long, value_name = "W2", allow_negative_numbers = true)]
    pub to: f64,
    /// Number of driving frequencies, evenly spaced, both ends included (at least 2).
    #[arg(long, value_name = "N")]
    pub points: usize,
    #[command(flatten)]
    pub road: RoadArgs,
    /// Plot transmissibility and body amplitude against frequency (stable solid,
    /// unstable dashed); PNG or SVG by extension.
    #[arg(long, value_name = "FILE.png|FILE.svg")]
    pub plot: Option<PathBuf>,
    /// Print `{"branches": [...], "bifurcations": [...]}` to stdout instead of the table.
    #[arg(long)]
    pub json: bool,
}

/// `airspring study …`.
#[derive(Debug, Subcommand)]
pub enum StudyCommand {
    /// Recommendation 3: the resonance frequency against accumulator volume.
    ///
    /// For accumulator volumes from 1/4 to 32 times the spring's, the passive open
    /// car is swept in driving frequency with the thesis's orifice (with and
    /// without its dead band), with a pipe ([pipe] of PATH) and with the pipe and
    /// heat exchange ([gas] of PATH, time-constant cooling unless it names film);
    /// each resonance is plotted against the linear prediction with the whole
    /// accumulator connected, sqrt(k(V_s + V_a)/m_s)/(2π). Writes
    /// DIR/accumulator.csv, .png and .svg, and prints the table.
    Accumulator(AccumulatorArgs),
}

/// `airspring study accumulator`.
#[derive(Debug, Args)]
pub struct AccumulatorArgs {
    /// A TOML config or a thesis input file; the embedded thesis vehicle if absent.
    pub path: Option<PathBuf>,
    /// Folder to write into (created if missing).
    #[arg(long, value_name = "DIR", default_value = "study")]
    pub out: PathBuf,
    /// Accumulator volumes, log-spaced from V_a/V_s = 1/4 to 32.
    #[arg(long, value_name = "N", default_value_t = 12)]
    pub volumes: usize,
    /// Driving frequencies per resonance search, log-spaced over 1–16 rad/s.
    #[arg(long, value_name = "N", default_value_t = 60)]
    pub points: usize,
    #[command(flatten)]
    pub orifice: OrificeArgs,
}

/// `airspring stiffness`.
#[derive(Debug, Args)]
pub struct StiffnessArgs {
    /// A TOML config or a thesis input file; the embedded thesis vehicle if absent.
    pub path: Option<PathBuf>,
    /// Compression amplitude X (m): at least 1e-6 of the static height, below which
    /// the first harmonic is not resolved against the integration's tolerance and
    /// rounding.
    #[arg(long, value_name = "X_M", allow_negative_numbers = true)]
    pub amplitude: f64,
    /// Lowest frequency (Hz).
    #[arg(long, value_name = "F1_HZ", allow_negative_numbers = true)]
    pub from: f64,
    /// Highest frequency (Hz).
    #[arg(long, value_name = "F2_HZ", allow_negative_numbers = true)]
    pub to: f64,
    /// Number of frequencies, log-spaced, both ends included.
    #[arg(long, value_name = "N")]
    pub points: usize,
    /// Static height H (m) the spring is charged and driven at (default: the design height).
    #[arg(long, value_name = "H_M", allow_negative_numbers = true)]
    pub static_height: Option<f64>,
    /// Control law opening and closing the path (default: passive, open).
    #[arg(long, value_parser = named::<LawKind>())]
    pub law: Option<LawKind>,
    #[command(flatten)]
    pub orifice: OrificeArgs,
    /// Print one JSON object to stdout instead of the CSV.
    #[arg(long)]
    pub json: bool,
    /// Write the CSV here (default: stdout).
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
    /// Plot |K| against frequency (and the loss angle beside it, FILE-loss-angle.png); PNG or SVG.
    #[arg(long, value_name = "FILE.png|FILE.svg")]
    pub plot: Option<PathBuf>,
}

/// `airspring optimize`.
#[derive(Debug, Args)]
pub struct OptimizeArgs {
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// The road of the road objectives (wk-rms, vdv) and constraints (travel_rms_m,
    /// travel_max_m, tire_load_ratio_rms): --road SPEC as for `ride`, or the config's
    /// [terrain]. One ride per design; the band metrics still run the sine.
    #[command(flatten)]
    pub road: RoadArgs,
    /// A parameter to vary and its bounds, NAME=LO:HI in the unit its name carries
    /// (repeatable).
    #[arg(
        long = "vary",
        value_name = "NAME=LO:HI",
        required = true,
        allow_hyphen_values = true
    )]
    pub vary: Vec<String>,
    /// The metric to minimise.
    #[arg(long, value_parser = named::<Metric>(), required_unless_present = "pareto", conflicts_with = "pareto")]
    pub objective: Option<Metric>,
    /// Two metrics to trade off: the designs no other beats in both (OBJ1,OBJ2).
    #[arg(long, value_name = "OBJ1,OBJ2")]
    pub pareto: Option<String>,
    /// Lowest driving frequency of the band (rad/s).
    #[arg(
        long,
        value_name = "W",
        default_value_t = BAND_FROM_RAD_S,
        allow_negative_numbers = true,
        conflicts_with = "omega"
    )]
    pub from: f64,
    /// Highest driving frequency of the band (rad/s).
    #[arg(
        long,
        value_name = "W",
        default_value_t = BAND_TO_RAD_S,
        allow_negative_numbers = true,
        conflicts_with = "omega"
    )]
    pub to: f64,
    /// Driving frequencies of the band, log-spaced, both ends included.
    #[arg(
        long,
        value_name = "N",
        default_value_t = 100,
        conflicts_with = "omega"
    )]
    pub points: usize,
    /// A constraint on a band metric, METRIC<=VALUE or METRIC>=VALUE (repeatable).
    #[arg(
        long = "constraint",
        value_name = "METRIC<=VALUE",
        allow_hyphen_values = true
    )]
    pub constraints: Vec<String>,
    /// Points of the global stage (default: 21 for one parameter, 15 per parameter
    /// above; 41 and 30 per parameter with --pareto).
    #[arg(long, value_name = "N")]
    pub samples: Option<usize>,
    /// The neighbourhood the robust best is judged over: ± this fraction of each
    /// varied parameter's range (default 0.02).
    #[arg(long, value_name = "FRACTION", conflicts_with = "pareto")]
    pub robust_radius: Option<f64>,
    /// Print one JSON object to stdout instead of the report.
    #[arg(long)]
    pub json: bool,
    /// Write the best design as a TOML config (for simulate and sweep).
    #[arg(long, value_name = "BEST.toml", conflicts_with = "pareto")]
    pub out: Option<PathBuf>,
    /// Write plots (objective against each parameter, or the front) and the CSV of
    /// every evaluated design into this folder (created if missing).
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
}

/// `airspring sweep`.
#[derive(Debug, Args)]
pub struct SweepArgs {
    /// A TOML config or a thesis input file; the embedded thesis vehicle if absent.
    pub path: Option<PathBuf>,
    /// Orifice control law of the single curve (not with --config).
    #[arg(long, value_parser = named::<LawKind>(), conflicts_with = "configs")]
    pub law: Option<LawKind>,
    #[command(flatten)]
    pub orifice: OrificeArgs,
    /// Integrator (default: the config's; thesis input files use the thesis integrator).
    #[arg(long, value_parser = named::<IntegratorKind>())]
    pub integrator: Option<IntegratorKind>,
    /// Lowest driving frequency (rad/s).
    #[arg(long, value_name = "W", default_value_t = BAND_FROM_RAD_S, allow_negative_numbers = true)]
    pub from: f64,
    /// Highest driving frequency (rad/s).
    #[arg(long, value_name = "W", default_value_t = BAND_TO_RAD_S, allow_negative_numbers = true)]
    pub to: f64,
    /// Number of driving frequencies, both ends included.
    #[arg(long, value_name = "N")]
    pub points: usize,
    /// Space the frequencies evenly in log ω (default: evenly in ω).
    #[arg(long)]
    pub log: bool,
    /// A configuration to sweep; repeat to compare several side by side.
    #[arg(long = "config", value_name = "NAME", value_parser = named::<Configuration>())]
    pub configs: Vec<Configuration>,
    /// Write the CSV here (default: stdout).
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
    /// Plot transmissibility against frequency (log axis); PNG or SVG by extension.
    #[arg(long, value_name = "FILE.png|FILE.svg")]
    pub plot: Option<PathBuf>,
    /// Sweep as a shaker rig does: each frequency starts from the previous one's
    /// steady state (up: increasing frequency, down: decreasing, both: the two, their
    /// hysteresis bands in the summary and marked in the plot). Adaptive integrator.
    /// Default: every frequency from rest (the thesis's procedure).
    #[arg(long, value_name = "DIRECTION", value_parser = ["up", "down", "both"])]
    pub continuation: Option<String>,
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
    /// Integrator: `adaptive` (default: Dormand–Prince with located switching and
    /// steady-state stop, converged to 0.5%), or `thesis` to get the thesis program's
    /// own numbers (its fixed step, pressure lag and measurement), or `rk4`.
    #[arg(long, value_parser = named::<IntegratorKind>(), default_value = "adaptive")]
    pub integrator: IntegratorKind,
}

/// `airspring fit`.
#[derive(Debug, Args)]
pub struct FitArgs {
    /// The measured points (CSV).
    #[arg(value_name = "DATA.csv")]
    pub data: PathBuf,
    /// A TOML config or thesis input file with everything not fitted; the embedded
    /// thesis vehicle if absent. Its values are the starting point.
    pub path: Option<PathBuf>,
    /// Parameters to fit, comma-separated, by their config key as `optimize --vary`
    /// names them (with or without the section), or by an alias (`cs`).
    #[arg(long, value_name = "NAMES", required = true, long_help = fit_params_help())]
    pub params: String,
    /// Bounds of a fitted parameter in SI, NAME=LO:HI (repeatable; NAME as in --params).
    #[arg(long, value_name = "NAME=LO:HI", allow_hyphen_values = true)]
    pub bounds: Vec<String>,
    /// Print one JSON object to stdout instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Write the fitted parameters as a TOML config (for simulate and sweep).
    #[arg(long, value_name = "FITTED.toml")]
    pub out: Option<PathBuf>,
    /// Plot measured points against the initial and fitted curves (.png or .svg).
    #[arg(long, value_name = "FILE.png")]
    pub plot: Option<PathBuf>,
    /// Nelder–Mead iterations at most (per restart).
    #[arg(long, value_name = "N", default_value_t = 300)]
    pub max_iterations: u64,
    /// Latin-hypercube points in the bounds tried beside the config's values
    /// before the local search (0: start from the config only). Raise it (e.g. 30)
    /// when a fit ends on a poor local minimum, a residual RMS well above the
    /// data's noise: a pipe diameter fitted from dynamic stiffness needs it.
    #[arg(long, value_name = "N", default_value_t = 0)]
    pub global_samples: usize,
}

/// `fit --help`'s list of the fit names, from the key registry's fittable keys.
fn fit_params_help() -> String {
    format!(
        "Parameters to fit, comma-separated, by their config key as `optimize --vary` names \
         them (with or without the section), or by the short alias in brackets: {}. Reports \
         use the key.",
        airspring::analysis::fit::FitParameter::known_names()
    )
}
