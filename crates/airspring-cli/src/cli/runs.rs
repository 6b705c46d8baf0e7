//! The arguments of the commands that run one scenario: `simulate`, `road`,
//! `ride`, `comfort`, `measure`, `impulse`, `converge` and `init`.

use std::path::PathBuf;

use airspring::params::{Configuration, FlowModelKind, HeatTransferKind, IntegratorKind, LawKind};
use clap::Args;

use super::{named, OrificeArgs, RoadArgs, RoadSettings, ScenarioArgs};

/// The long help of a road SPEC: every kind from the library's list, with its settings.
fn road_spec_help() -> String {
    format!(
        "The road input, KIND[:SETTINGS], one of:\n{}\n\nEvery road has two tracks, --track apart. A quarter car runs on the left track. The CSV has one height_m column when both tracks are the same road (the inputs in time, iso8608 with tracks=identical, a profile of one height column, a bump or step with side=both) and left_height_m,right_height_m (and their velocities) otherwise.",
        airspring::io::road_spec::kinds_help()
    )
}

/// `airspring road`.
#[derive(Debug, Args)]
pub struct RoadCommandArgs {
    /// The road input, KIND[:SETTINGS] (see --help for every kind).
    #[arg(value_name = "SPEC", long_help = road_spec_help())]
    pub spec: String,
    #[command(flatten)]
    pub settings: RoadSettings,
    /// Time between rows (s); default 0.01 m of road at the speed (1 ms for a chirp or sine).
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub interval: Option<f64>,
    /// Distance between the left and right tracks (m); default 1.5, the default
    /// body's front track. Only a correlated iso8608 road's right track depends on it.
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    pub track: Option<f64>,
    /// Write the CSV here (default: stdout).
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
}

/// `airspring ride`.
#[derive(Debug, Args)]
pub struct RideArgs {
    /// A TOML config or a thesis input file; the embedded thesis vehicle if absent.
    pub path: Option<PathBuf>,
    #[command(flatten)]
    pub road: RoadArgs,
    /// A sweep over speed, FROM:TO:N (m/s, N speeds evenly spaced): comfort against
    /// speed per configuration.
    #[arg(long, value_name = "FROM:TO:N", conflicts_with = "speed")]
    pub speeds: Option<String>,
    /// Orifice control law of the single configuration (not with --config).
    #[arg(long, value_parser = named::<LawKind>(), conflicts_with = "configs")]
    pub law: Option<LawKind>,
    /// A configuration to ride; repeat to compare several on the same road.
    #[arg(long = "config", value_name = "NAME", value_parser = named::<Configuration>())]
    pub configs: Vec<Configuration>,
    #[command(flatten)]
    pub orifice: OrificeArgs,
    /// Integrator (default: adaptive).
    #[arg(long, value_parser = named::<IntegratorKind>())]
    pub integrator: Option<IntegratorKind>,
    /// Metrics are taken after this time (s).
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub settle: Option<f64>,
    /// Print JSON to stdout instead of the table (one object for one configuration).
    #[arg(long)]
    pub json: bool,
    /// Write the metrics as CSV, one row per configuration (and speed).
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
    /// Write one configuration's time histories at 1 kHz as CSV: time_s, road_m,
    /// body_m, tire_m, body_accel_m_s2, travel_m, tire_force_n.
    #[arg(long, value_name = "FILE.csv")]
    pub samples: Option<PathBuf>,
    /// Write each configuration's frequency response estimated from its own run as
    /// CSV: H1 (Welch cross- over auto-spectrum) of body/road and body/tire with
    /// gain, phase and coherence γ², 0–25 Hz, after the settle time. One random-road
    /// or chirp ride gives the curve a sine sweep gives point by point; trust it
    /// where γ² is near 1.
    #[arg(long, value_name = "FILE.csv")]
    pub response: Option<PathBuf>,
    /// Write plots into this folder (created if missing): acceleration PSD with Wk,
    /// travel and tire-load histograms, time histories (over the bump, for a bump),
    /// the frequency response with its coherence (with --response).
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
}

/// `airspring comfort`.
#[derive(Debug, Args)]
pub struct ComfortArgs {
    /// The recording (CSV: time_s and an acceleration column in m/s²).
    #[arg(value_name = "RECORDING.csv")]
    pub recording: PathBuf,
    /// The acceleration column (default: the only one ending in _m_s2).
    #[arg(long, value_name = "NAME")]
    pub column: Option<String>,
    /// Metrics are taken after this time (s); the weighting filter runs from the start.
    #[arg(
        long,
        value_name = "S",
        default_value_t = 0.0,
        allow_negative_numbers = true
    )]
    pub settle: f64,
    /// Print one JSON object to stdout instead of the table.
    #[arg(long)]
    pub json: bool,
}

/// `airspring measure`.
#[derive(Debug, Args)]
pub struct MeasureArgs {
    /// The bench recording (CSV with a header of named columns with units).
    #[arg(value_name = "RECORDING.csv")]
    pub recording: PathBuf,
    /// Remove each signal's offset and drift over the settled part first.
    #[arg(long)]
    pub detrend: bool,
    /// Amplitudes are measured after this time (s).
    #[arg(
        long,
        value_name = "S",
        default_value_t = 7.0,
        allow_negative_numbers = true
    )]
    pub settle: f64,
    /// Print one JSON object to stdout instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Write the signals in SI with the derived tire displacement as CSV.
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
}

/// `airspring impulse`.
#[derive(Debug, Args)]
pub struct ImpulseArgs {
    /// A TOML config or a thesis input file; the embedded thesis vehicle if absent.
    pub path: Option<PathBuf>,
    /// Initial sprung-mass velocity (m/s); the default excitation, 0.1 m/s.
    #[arg(
        long,
        value_name = "V_M_S",
        allow_negative_numbers = true,
        conflicts_with = "displacement"
    )]
    pub velocity: Option<f64>,
    /// Initial sprung-mass displacement from equilibrium (m), released at rest.
    #[arg(long, value_name = "X_M", allow_negative_numbers = true)]
    pub displacement: Option<f64>,
    /// Orifice control law.
    #[arg(long, value_parser = named::<LawKind>())]
    pub law: Option<LawKind>,
    #[command(flatten)]
    pub orifice: OrificeArgs,
    /// Integrator (default: the config's).
    #[arg(long, value_parser = named::<IntegratorKind>())]
    pub integrator: Option<IntegratorKind>,
    /// Analyse a bench recording's sprung-mass signal instead of simulating (the
    /// columns of `measure`; a run's own CSV from `impulse --out` reads too). PATH,
    /// if given, is the model whose linear prediction is shown beside it.
    #[arg(long, value_name = "FILE.csv", conflicts_with_all = ["velocity", "displacement", "law", "integrator", "duration"])]
    pub recording: Option<PathBuf>,
    /// Cycles analysed at most.
    #[arg(long, value_name = "N", default_value_t = 3)]
    pub cycles: usize,
    /// Length of the simulated free response (s).
    #[arg(
        long,
        value_name = "S",
        default_value_t = 4.0,
        allow_negative_numbers = true
    )]
    pub duration: f64,
    /// Print one JSON object to stdout instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Write the simulated free response as CSV (SI, units in the header).
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
}

/// `airspring converge`.
#[derive(Debug, Args)]
pub struct ConvergeArgs {
    /// A TOML config or a thesis input file; the embedded thesis vehicle if absent.
    pub path: Option<PathBuf>,
    /// Laws to study (repeatable); every law if absent.
    #[arg(long, value_parser = named::<LawKind>())]
    pub law: Vec<LawKind>,
    #[command(flatten)]
    pub orifice: OrificeArgs,
    /// Driving frequency of the sine terrain (rad/s).
    #[arg(long, value_name = "RAD_S", allow_negative_numbers = true)]
    pub omega: Option<f64>,
    /// Flow model to study (default: the scenario's); the pipe elements set the dead band to 0.
    #[arg(long, value_parser = named::<FlowModelKind>())]
    pub flow_model: Option<FlowModelKind>,
    /// Heat-transfer model to study (default: the scenario's); sets the dead band to 0.
    #[arg(long, value_parser = named::<HeatTransferKind>())]
    pub heat_transfer: Option<HeatTransferKind>,
}

/// `airspring simulate`.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    #[command(flatten)]
    pub road: RoadArgs,
    /// Print one JSON object to stdout instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Write the time history as CSV (SI, units in the header).
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
    /// Write the time history as the thesis program's output.dat (thesis units).
    #[arg(long, value_name = "FILE.dat")]
    pub thesis_out: Option<PathBuf>,
    /// Plot the time history (PNG or SVG by the extension): the body, the tire, the
    /// suspension deflection x_s - x_t (the height error) and the road; with
    /// levelling or a load step, the dead band and, below, the levelling flow and the
    /// air added and vented.
    #[arg(long, value_name = "FILE.png|svg")]
    pub plot: Option<PathBuf>,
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
