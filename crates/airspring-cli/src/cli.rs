//! The command line, as clap builds it.

use std::path::PathBuf;

use std::ffi::OsStr;
use std::marker::PhantomData;

use airspring::params::{
    Configuration, FlowModelKind, HeatTransferKind, IntegratorKind, LawKind, Metric, Named,
    TireContact,
};
use airspring::units::M_PER_IN;
use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
use clap::{Args, Parser, Subcommand};

/// The driving-frequency band `sweep` and `optimize` default to (rad/s): the
/// range of the thesis's figures.
pub const BAND_FROM_RAD_S: f64 = 2.0;
/// See [`BAND_FROM_RAD_S`].
pub const BAND_TO_RAD_S: f64 = 50.0;

/// Quarter-vehicle active air-spring suspension simulator.
///
/// The embedded default is the thesis vehicle (a 4.6 slug body on an air spring
/// with a 0.08 ft³ accumulator, the thesis input file), run in thesis mode: the
/// flow formula, dead band, integrator, pressure lag and measurement of the
/// thesis program as reconstructed from its OCR-damaged listing, reproduced
/// exactly (docs/VALIDATION.md).
///
/// Output files (--out, --plot, --thesis-out, init's FILE, and every file of an
/// output folder: --plot DIR, figures' and study's --out DIR) are checked before
/// anything runs: a FIFO, a device, a socket or a folder is refused (exit 2;
/// airspring writes regular files only), and so is a read-only file or folder, and
/// an output that is the same file as an input or another output (through links
/// and relative paths). A symbolic link is refused too: airspring neither writes
/// through a link nor replaces it. Each file is written to a temporary file beside
/// it and renamed over it, keeping the target's permissions (new files:
/// rw-r--r--), and reported on stderr as `wrote PATH (WHAT)`; a run interrupted
/// (Ctrl-C, SIGTERM, SIGHUP) removes its temporary files and exits with 130. Files
/// are written before anything is printed to stdout; a stdout that fails is an
/// error (exit 1), a closed pipe ends the program quietly.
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
    ///
    /// `transmissibility` is the thesis's: body over *tire mass* amplitude,
    /// x_s/x_t (what its figures plot); `transmissibility_body_road` is body over
    /// road amplitude, x_s/z, beside it.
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
    ///
    /// T is the thesis's body over tire-mass amplitude (its figures' T); the CSV's
    /// `transmissibility_body_road` is body over road. The summary's resonance
    /// and peak are the driving-frequency response's; points where the body
    /// responds below the driving frequency (a 1/2 or 1/3 subharmonic) are listed
    /// apart, and stderr names every point that left the spring's stroke or did
    /// not become periodic.
    Sweep(SweepArgs),
    /// Reproduce the thesis's figures on the embedded thesis vehicle: PNG and SVG
    /// plots, the CSV behind each, and summary.md.
    ///
    /// Sweeps 2–50 rad/s (log-spaced) for the non-accumulated and accumulated
    /// springs, law 1, law 2, law 2 with its cut-off (orifice open 0.5 in) and
    /// the mechanical reference, and runs the time histories at 1.3 Hz and at
    /// law 1's second peak.
    Figures(FiguresArgs),
    /// Measure a bench recording with the thesis's measurement.
    ///
    /// RECORDING.csv has a header naming its columns with units: `time_s`,
    /// `sprung_abs_m` (or `sprung_abs_in`), the sprung mass's absolute
    /// displacement, and `relative_m` (or `relative_in`), the sprung-to-tire
    /// relative displacement. The tire's absolute displacement is their
    /// difference; transmissibility and response frequencies come from the same
    /// code that measures simulated runs.
    ///
    /// A run's own CSV (`simulate --out`, `impulse --out`) reads as a recording
    /// too: `t_s` is the time, `sprung_displacement_m` the sprung mass's and
    /// `tire_displacement_m` the tire's absolute displacement (relative = x_s − x_t).
    Measure(MeasureArgs),
    /// Impulse test: the free response from an initial sprung-mass velocity or
    /// displacement, its damped natural frequency and damping ratio by
    /// logarithmic decrement, beside MODEL.md's linearised prediction.
    ///
    /// The response is simulated from PATH (or the embedded thesis vehicle) on a
    /// still road, or read from a bench recording with --recording.
    Impulse(ImpulseArgs),
    /// Fit model parameters to measured transmissibility curves (and impulse
    /// results) of one or more configurations.
    ///
    /// DATA.csv has one measured point a row: `law,orifice_in,omega_rad_s,transmissibility`
    /// (`orifice_diameter_m` instead of `orifice_in` works too; 0 = closed). A row
    /// with an empty transmissibility and `damped_frequency_rad_s` and/or
    /// `damping_ratio` is an impulse result (optional `impulse_velocity_m_s`,
    /// default 0.1 m/s). A file whose header has `stiffness_n_m` is dynamic-stiffness
    /// data from a rig: `frequency_hz,stiffness_n_m,loss_angle_deg` (optional
    /// `amplitude_m`, default 0.001 m, `law`, `orifice_in`), fitted through the
    /// same rig as `airspring stiffness`. PATH gives everything not fitted.
    ///
    /// Progress goes to stderr: a bar on a terminal, else a line every 5 s
    /// (iteration, evaluations, best residual RMS; the environment variable
    /// AIRSPRING_PROGRESS_INTERVAL_S sets another interval).
    Fit(FitArgs),
    /// Show convergence: transmissibility against tolerance (adaptive) and step
    /// (thesis, RK4) for each law, against a tight-tolerance reference.
    Converge(ConvergeArgs),
    /// Write a road as the tire sees it: time_s,distance_m,height_m,velocity_m_s.
    ///
    /// SPEC is a road input (see `airspring ride --help`): iso8608:C,
    /// iso8608:gd=256e-6,w=2, profile:road.csv, bump:height=0.05,length=0.5,
    /// step:height=0.02, chirp:f1=0.5,f2=20,duration=60,log, or sine. One seed
    /// gives one road on every machine.
    #[command(after_long_help = "Examples:\n  \
        airspring road iso8608:C --speed 20 --distance 2000 --seed 1 --out road.csv\n  \
        airspring road bump:height=0.05,length=0.5 --speed 10 --distance 20")]
    Road(RoadCommandArgs),
    /// Drive configurations over the same road and report ride comfort (ISO 2631-1
    /// Wk), suspension travel and tire load, side by side.
    ///
    /// The road is --road SPEC at --speed for --distance: iso8608:C (class A-H),
    /// iso8608:gd=256e-6,w=2 (Gd(n0) in m³, waviness), profile:road.csv
    /// (distance_m,height_m or height_mm; add ,cubic for monotone-cubic),
    /// bump:height=0.05,length=0.5 (half-cosine; negative height: pothole; at=M),
    /// step:height=0.02 (at=M), chirp:f1=0.5,f2=20,duration=60,log (amplitude=M),
    /// sine. Without --config the scenario runs as given (PATH, --law); each
    /// --config adds one configuration (closed, accumulated, law1, law2,
    /// law2-cutoff), all on the same road, in parallel. Rides run the adaptive
    /// integrator unless --integrator says otherwise. Metrics are taken after
    /// --settle (default: three periods of the body on its closed spring, 1.9 s on
    /// the thesis vehicle; 0 for bump and step, which start at rest on level road).
    ///
    /// The tire is the thesis's bilateral one unless --tire-contact unilateral:
    /// it pulls on the road as well as pushes, so its "lift-off" (liftoff_fraction)
    /// is the share of the time it pulls, where a real tire would leave the road;
    /// with --tire-contact unilateral the tire lifts and lands, located as events.
    #[command(after_long_help = "Examples:\n  \
        airspring ride --road iso8608:C --speed 20 --distance 2000 --config closed --config law2\n  \
        airspring ride --road iso8608:C --speed 20 --distance 2000 --json\n  \
        airspring ride --road bump:height=0.05,length=0.5 --speed 10 --distance 20 --plot ride/\n  \
        airspring ride --road iso8608:D --speeds 5:30:6 --distance 1000 --config closed --config law2 --out speeds.csv")]
    Ride(RideArgs),
    /// Ride comfort of a measured acceleration signal (ISO 2631-1): rms, Wk-weighted
    /// rms, VDV, crest factor, MTVV.
    ///
    /// RECORDING.csv has `time_s` (evenly spaced, at least 250 Hz) and an
    /// acceleration column in m/s² (--column NAME; by default the only column whose
    /// name ends in _m_s2).
    Comfort(ComfortArgs),
    /// Optimise a design: the values of chosen parameters that minimise a ride
    /// metric over a frequency band, or the trade-off front of two metrics.
    ///
    /// Each design is run at every driving frequency of the band (log-spaced,
    /// --from/--to/--points; --omega for one frequency) and scored by --objective:
    /// mean-transmissibility (mean of T over the band), max-transmissibility, or
    /// wk-transmissibility (T weighted by ISO 2631-1 Wk at each frequency, a weighted
    /// mean). The search: a grid (1 parameter) or Latin hypercube (more) in parallel,
    /// then golden section (1 parameter) or Nelder–Mead with restarts (argmin), and
    /// the range of each parameter within 0.1% of the best objective ("flat"). The
    /// embedded vehicle and thesis input files run the adaptive integrator here (as
    /// `figures` does; --integrator thesis for the thesis program's); a TOML config
    /// its own.
    #[command(
        after_long_help = "Parameters (--vary NAME=LO:HI, in the unit the name carries): any \
        numeric key of the TOML config without its section, e.g. cutoff_rad_s, open_diameter_m (or \
        orifice_in, in inches), accumulator_volume_m3, dead_band, spring_damping_n_s_m, \
        hybrid_weight, hysteresis_m, hysteresis_m_s, min_dwell_s. Bounds are checked against \
        each parameter's valid range.\n\n\
        Examples:\n  \
        # the thesis's question: law 2's cut-off for the 0.5 in orifice\n  \
        airspring optimize --law approach-cutoff --orifice-in 0.5 --vary cutoff_rad_s=2:50 \\\n      \
        --objective mean-transmissibility --plot cutoff/\n  \
        airspring optimize --law skyhook --vary orifice_in=0.1:0.9 --vary hysteresis_m_s=0:0.05 \\\n      \
        --objective wk-transmissibility --constraint max-transmissibility<=1.5 --out best.toml\n  \
        airspring optimize --law approach --vary orifice_in=0.1:0.9 \\\n      \
        --pareto mean-transmissibility,max-transmissibility --plot front/\n\n\
        Road metrics (wk-rms, vdv, travel_rms_m, travel_max_m, tire_load_ratio_rms) are measured \
        over a road, one ride per design (as `ride` runs it): give --road SPEC (e.g. --road \
        iso8608:C --speed 20) or a config whose [terrain] kind is not \"sine\". On the sine \
        terrain they are refused.\n  \
        airspring optimize --law skyhook --vary orifice_in=0.1:0.9 --road iso8608:C --speed 20 \\\n      \
        --objective wk-rms --constraint travel_max_m<=0.05"
    )]
    Optimize(OptimizeArgs),
    /// Dynamic stiffness of the spring with its accumulator and air path, as a
    /// servo-hydraulic rig measures it.
    ///
    /// The spring is compressed by x(t) = X sin(2πft) about its static height, no
    /// masses; the force is the air's, gauge pressure × piston area (the car's
    /// viscous c_s is excluded: it acts on the masses, not in the spring's force).
    /// Per frequency, from the first harmonic of force against displacement over
    /// the steady cycle: |K| (N/m), the loss angle (degrees, force leading
    /// displacement) and the energy dissipated per cycle π X² |K| sin(loss angle)
    /// (J). The path is open (passive law) unless --law names another; a closed
    /// scenario opens to 0.5 in unless --orifice-in says otherwise. The flow model,
    /// pipe, gas and heat exchange come from PATH ([solver] flow_model, [pipe],
    /// [iso6358], [gas]).
    #[command(after_long_help = "Examples:\n  \
        airspring stiffness --amplitude 0.005 --from 0.1 --to 20 --points 30\n  \
        airspring stiffness pipe.toml --amplitude 0.002 --from 0.01 --to 100 --points 41 --out k.csv --plot k.png\n  \
        airspring stiffness --amplitude 0.005 --from 0.5 --to 10 --points 5 --orifice-in 0 --json")]
    Stiffness(StiffnessArgs),
    /// Studies that answer the thesis's open questions with the physical air path.
    #[command(subcommand)]
    Study(StudyCommand),
    /// Follow the periodic orbit in driving frequency: shooting, Floquet
    /// multipliers, period doublings and folds (a bifurcation diagram).
    ///
    /// At each frequency of --from … --to (--points, evenly in ω) the orbit
    /// Φ_kT(x₀) = x₀ is solved by Newton's method on the flow map of the adaptive
    /// hybrid model, its Jacobian from the variational equations carried through
    /// every switch, dead-band edge and sliding entry/exit by its saltation matrix
    /// (MODEL.md "Periodic orbits"). The first orbit starts from a run from rest;
    /// each next one from the last (natural-parameter continuation). A real
    /// Floquet multiplier through −1 is a period doubling: the doubled branch is
    /// shot with 2kT and followed on. A multiplier through +1, or a Newton that
    /// fails as one nears +1, is a fold. Stable orbits (every |μ| < 1) are drawn
    /// solid, unstable ones dashed. The orifice opens to --orifice-in, else to the
    /// scenario's open diameter if > 0, else 0.5 in. The input must be the sine.
    #[command(after_long_help = "Examples:\n  \
        airspring orbits --law position --from 12 --to 14.4 --points 7 --plot orbits.png\n  \
        airspring orbits --law position --from 12 --to 14.4 --points 7 --json\n  \
        airspring orbits my.toml --law approach --from 4 --to 12 --points 17")]
    Orbits(OrbitsArgs),
}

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

/// The road settings shared by `road`, `ride` and `simulate --road`.
#[derive(Debug, Clone, Args)]
pub struct RoadSettings {
    /// Vehicle speed over the road (m/s).
    #[arg(long, value_name = "M_S", allow_negative_numbers = true)]
    pub speed: Option<f64>,
    /// Distance to drive (m): the run lasts distance/speed, and a generated
    /// iso8608 road is this long.
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    pub distance: Option<f64>,
    /// Seed of an iso8608 road's random phases.
    #[arg(long, value_name = "S")]
    pub seed: Option<u64>,
    /// Band of an iso8608 road, N1:N2 in cycles/m (default the standard's 0.011:2.83).
    #[arg(long, value_name = "N1:N2", allow_hyphen_values = true)]
    pub band: Option<String>,
}

/// The road of a scenario (`simulate`, `ride`).
#[derive(Debug, Clone, Args)]
pub struct RoadArgs {
    /// The road input: iso8608:C, profile:road.csv, bump:height=0.05,length=0.5,
    /// step:height=0.02, chirp:f1=0.5,f2=20,duration=60 or sine (every option:
    /// `airspring road --help`); default the scenario's own (the thesis's sine).
    #[arg(long, value_name = "SPEC")]
    pub road: Option<String>,
    #[command(flatten)]
    pub settings: RoadSettings,
    /// Tire contact: bilateral (the thesis) or unilateral (can leave the road).
    #[arg(long, value_parser = named::<TireContact>())]
    pub tire_contact: Option<TireContact>,
}

/// `airspring road`.
#[derive(Debug, Args)]
pub struct RoadCommandArgs {
    /// The road input.
    #[arg(value_name = "SPEC")]
    pub spec: String,
    #[command(flatten)]
    pub settings: RoadSettings,
    /// Time between rows (s); default 0.01 m of road at the speed (1 ms for a chirp or sine).
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub interval: Option<f64>,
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

/// `airspring fit`.
#[derive(Debug, Args)]
pub struct FitArgs {
    /// The measured points (CSV).
    #[arg(value_name = "DATA.csv")]
    pub data: PathBuf,
    /// A TOML config or thesis input file with everything not fitted; the embedded
    /// thesis vehicle if absent. Its values are the starting point.
    pub path: Option<PathBuf>,
    /// Parameters to fit, comma-separated: cs, accumulator_volume, dead_band,
    /// discharge_coefficient, tire_frequency, tire_damping_ratio, pipe_diameter,
    /// heat_time_constant, polytropic_exponent.
    #[arg(long, value_name = "NAMES", required = true)]
    pub params: String,
    /// Bounds of a fitted parameter in SI, NAME=LO:HI (repeatable).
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

/// Where the vehicle comes from, and what to change on it.
#[derive(Debug, Clone, Args)]
pub struct ScenarioArgs {
    /// A TOML config or a thesis input file; the embedded thesis vehicle if absent.
    pub path: Option<PathBuf>,
    /// Orifice control law.
    #[arg(long, value_parser = named::<LawKind>())]
    pub law: Option<LawKind>,
    #[command(flatten)]
    pub orifice: OrificeArgs,
    /// Driving frequency of the sine terrain (rad/s).
    #[arg(long, value_name = "RAD_S", allow_negative_numbers = true)]
    pub omega: Option<f64>,
    /// Integrator (default: the config's; thesis input files use the thesis integrator).
    #[arg(long, value_parser = named::<IntegratorKind>())]
    pub integrator: Option<IntegratorKind>,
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

/// A clap parser for one of the library's name lists ([`airspring::params::names`]):
/// the possible values and their help come from the list, so a variant added to
/// the library is on the command line without a change here.
#[derive(Clone)]
pub struct NamedParser<T>(PhantomData<T>);

/// The parser of `T`'s names.
pub fn named<T: Named>() -> NamedParser<T> {
    NamedParser(PhantomData)
}

fn possible<T: Named>() -> impl Iterator<Item = PossibleValue> {
    T::ALL
        .iter()
        .map(|v| PossibleValue::new(v.name()).help(v.description()))
}

impl<T: Named + Send + Sync> TypedValueParser for NamedParser<T> {
    type Value = T;

    fn parse_ref(
        &self,
        cmd: &clap::Command,
        arg: Option<&clap::Arg>,
        value: &OsStr,
    ) -> Result<T, clap::Error> {
        let name = PossibleValuesParser::new(possible::<T>()).parse_ref(cmd, arg, value)?;
        T::from_name(&name).ok_or_else(|| clap::Error::new(clap::error::ErrorKind::InvalidValue))
    }

    fn possible_values(&self) -> Option<Box<dyn Iterator<Item = PossibleValue> + '_>> {
        Some(Box::new(possible::<T>()))
    }
}

/// The open orifice diameter, in the thesis's inches or in millimetres (one of
/// the two); every command that sets the orifice flattens this.
#[derive(Debug, Clone, Copy, Default, Args)]
pub struct OrificeArgs {
    /// Open orifice diameter in inches, as the thesis gives it (0 = closed;
    /// default: the scenario's, and where a command needs an open orifice and the
    /// scenario's is closed, 0.5 in).
    #[arg(long, value_name = "D", allow_negative_numbers = true)]
    pub orifice_in: Option<f64>,
    /// Open orifice diameter in millimetres: --orifice-in in SI (not with it).
    #[arg(
        long,
        value_name = "MM",
        allow_negative_numbers = true,
        conflicts_with = "orifice_in"
    )]
    pub orifice_mm: Option<f64>,
}

/// Millimetres per metre.
const MM_PER_M: f64 = 1000.0;

impl OrificeArgs {
    /// Whether either flag was given.
    pub fn given(&self) -> bool {
        self.orifice_in.is_some() || self.orifice_mm.is_some()
    }

    /// The flag as the user gave it (`--orifice-mm 12.7`), for a refusal to name.
    pub fn flag(&self) -> Option<String> {
        match (self.orifice_in, self.orifice_mm) {
            (Some(d), _) => Some(format!("--orifice-in {d}")),
            (None, Some(d)) => Some(format!("--orifice-mm {d}")),
            (None, None) => None,
        }
    }

    /// The open diameter given (m), converted once here; `None` without either flag.
    /// A negative or non-finite value is refused naming the flag it came in.
    pub fn open_diameter_m(&self) -> anyhow::Result<Option<f64>> {
        let (d, unit, diameter_m) = match (self.orifice_in, self.orifice_mm) {
            (Some(d), _) => (d, "inches", d * M_PER_IN),
            (None, Some(d)) => (d, "mm", d / MM_PER_M),
            (None, None) => return Ok(None),
        };
        if !d.is_finite() || d < 0.0 {
            return Err(crate::bad_input::bad(format!(
                "{}: the orifice diameter must be a number ≥ 0 ({unit})",
                self.flag().unwrap_or_default()
            )));
        }
        Ok(Some(diameter_m))
    }
}
