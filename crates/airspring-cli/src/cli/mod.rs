//! The command line, as clap builds it.

use clap::{Parser, Subcommand};

mod modes;
mod runs;
mod shared;
mod studies;

pub use modes::{ModesArgs, OrificeState};
pub use runs::{
    ComfortArgs, ConvergeArgs, ImpulseArgs, InitArgs, MeasureArgs, RideArgs, RoadCommandArgs,
    SimulateArgs,
};
pub use shared::{named, OrificeArgs, RoadArgs, RoadSettings, ScenarioArgs};
pub use studies::{
    AccumulatorArgs, FiguresArgs, FitArgs, OptimizeArgs, OrbitsArgs, StiffnessArgs, StudyCommand,
    SweepArgs,
};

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
    /// the orifice-opening ones (all but closed and mechanical) open to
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
    /// Write a road as the tires see it: time_s,distance_m,height_m,velocity_m_s,
    /// or both tracks (left_height_m,right_height_m,…) when they differ.
    ///
    /// SPEC is a road input (see `airspring ride --help`): iso8608:C,
    /// iso8608:C,tracks=identical, iso8608:gd=256e-6,w=2, profile:road.csv,
    /// bump:height=0.05,length=0.5,side=left, step:height=0.02,
    /// chirp:f1=0.5,f2=20,duration=60,log, twist:amplitude=0.01,omega=6, or sine.
    /// One seed gives one road on every machine.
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
    /// twist:amplitude=0.01,omega=6, sine. Roads have two tracks
    /// (iso8608:C,tracks=identical, bump:…,side=left|right|both, a profile's
    /// left_height_m,right_height_m; `airspring road --help`); a quarter car runs on
    /// the left track. Without --config the scenario runs as given (PATH, --law); each
    /// --config adds one configuration (its names: see --config), all on the same
    /// road, in parallel. Rides run the adaptive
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
    /// The vibration modes of the config's vehicle (quarter, half or full car),
    /// linearised at its static equilibrium with every orifice closed (default) or
    /// open.
    ///
    /// The state matrix A (ẋ = A x, by central differences of the model at rest on
    /// a level road) has a complex pair λ, λ̄ per mode: its frequency is |λ|/2π
    /// (Hz), its damping ratio −Re λ/|λ|, and its shape the eigenvector on heave,
    /// pitch, roll (rad) and the wheels, the largest 1. Modes are named by the
    /// coordinate that moves most: bounce, pitch, roll, warp, the wheel hops
    /// (MODEL.md "Modal analysis"). A quarter car's body is its corner's sprung
    /// mass (vehicle.sprung_mass_kg): its bounce and wheel hop. The vehicle runs on
    /// the air network: orifice.dead_band = 0 and solver.integrator = "adaptive"
    /// (others are refused, naming the key).
    #[command(after_long_help = "Examples:\n  \
        airspring modes examples/data/full-car.toml --json\n  \
        airspring modes examples/data/full-car.toml --orifice open --out modes.csv")]
    Modes(ModesArgs),
}
