//! Rides: configurations of one vehicle driven over the same road, side by side
//! and in parallel, and their ride metrics ([`crate::analysis::ride`]); a sweep
//! over speed gives comfort against speed per configuration.
//!
//! Each run is [`simulate_with`] of the base parameters with the configuration's
//! law and orifice, over the road the parameters name (one synthesis shared by
//! all configurations at one speed), recorded at [`RIDE_OUTPUT_INTERVAL_S`]. The
//! runs are independent, so the numbers do not depend on the thread count.

use rayon::prelude::*;
use serde::Serialize;

use crate::analysis::ride::{ride_metrics, ComfortError, RideMetrics, RideRecorder, RideSample};
use crate::analysis::sweep::SweepCurve;
use crate::control::AnyLaw;
use crate::error::{Error, TerrainError};
use crate::excitation::{AnyTerrain, Profile, Terrain};
use crate::limits::{MAX_RIDE_SPEEDS, MAX_RIDE_STUDY_ROWS};
use crate::measure::welch::{self, ResponsePoint};
use crate::params::names::RoadSide;
use crate::params::{IntegratorKind, Parameters, TerrainKind};
use crate::physics::AnyFlow;
use crate::run::{simulate_with, RunReport};
use crate::table::{col, Cell, Column, ResultTable};

/// Output interval of a ride's samples: 1 kHz, ten times the top of Wk's band.
pub const RIDE_OUTPUT_INTERVAL_S: f64 = 1e-3;

/// What to ride.
#[derive(Debug, Clone, Copy)]
pub struct RideSpec<'a> {
    /// The vehicle and road (its `[terrain]`).
    pub base: &'a Parameters,
    /// The measured profile, for `terrain.kind = "profile"`.
    pub profile: Option<&'a Profile>,
    /// Distance to drive (m); for inputs in time (sine, chirp) the run lasts
    /// `distance / speed`, too (the chirp's own duration when `None`).
    pub distance_m: Option<f64>,
    /// Open diameter of the orifice-opening configurations (m).
    pub open_diameter_m: f64,
    /// Settle time before the metrics (s); `None`: [`crate::analysis::ride::default_settle_time_s`].
    pub settle_s: Option<f64>,
}

/// One configuration's ride.
#[derive(Debug, Clone, Serialize)]
pub struct Ride {
    /// The configuration.
    pub configuration: SweepCurve,
    /// Its label (`closed`, `law2`, …).
    pub label: String,
    /// Vehicle speed (m/s; 0 for inputs in time).
    pub speed_m_s: f64,
    /// The metrics.
    pub metrics: RideMetrics,
    /// Right-hand-side evaluations.
    pub rhs_evaluations: u64,
    /// Located events (adaptive).
    pub events: u64,
    /// The run's report.
    #[serde(skip)]
    pub report: RunReport,
    /// The samples (1 kHz).
    #[serde(skip)]
    pub samples: Vec<RideSample>,
}

/// Why a ride failed.
#[derive(Debug, thiserror::Error)]
pub enum RideError {
    /// The parameters of a configuration are not valid.
    #[error("{label}: {source}")]
    Parameters {
        /// Which configuration.
        label: String,
        /// Why.
        source: Box<Error>,
    },
    /// The road could not be built.
    #[error(transparent)]
    Terrain(#[from] TerrainError),
    /// A run failed.
    #[error("{label} at {speed_m_s} m/s: {source}")]
    Run {
        /// Which configuration.
        label: String,
        /// Its speed.
        speed_m_s: f64,
        /// Why.
        source: Box<Error>,
    },
    /// The run was too short for its metrics.
    #[error("{label}: {source}")]
    Metrics {
        /// Which configuration.
        label: String,
        /// Why.
        source: ComfortError,
    },
    /// A configuration that is no simulation (the analytic mechanical reference).
    #[error("{0} is an analytic frequency-response reference, not a vehicle to ride")]
    NotSimulated(String),
    /// A list of speeds that cannot be ridden.
    #[error("{0}")]
    Speeds(String),
    /// A study that would keep more samples than [`MAX_RIDE_STUDY_ROWS`].
    #[error("{rides} ride(s) ({speeds} speed(s) × {configurations} configuration(s)) last {seconds:.4e} s together: {rows:.3e} samples at 1 kHz, and a ride study keeps at most {limit:e} (fewer speeds or configurations, or a shorter distance)")]
    TooLarge {
        /// Speeds.
        speeds: usize,
        /// Configurations.
        configurations: usize,
        /// Speeds × configurations.
        rides: usize,
        /// Simulated time of all rides together (s).
        seconds: f64,
        /// Samples of all rides together.
        rows: f64,
        /// [`MAX_RIDE_STUDY_ROWS`].
        limit: f64,
    },
}

impl Ride {
    /// The time the ride ran (s), from the run's start `start_time_s`.
    pub fn duration_s(&self, start_time_s: f64) -> f64 {
        self.report.end_time_s - start_time_s
    }

    /// The samples after the settle time: what the metrics and the response see.
    pub fn settled_samples(&self) -> &[RideSample] {
        let first = self
            .samples
            .partition_point(|s| s.t_s < self.metrics.settle_time_s);
        &self.samples[first..]
    }
}

/// A column of the ride table and its value of a ride (whose run started at the
/// time given, s).
type RideColumn = (Column, fn(&Ride, f64) -> Cell);

/// The ride table's columns (`airspring ride --out`, its JSON, Python's `ride`):
/// one row per configuration and speed, units in every name. The one place a ride
/// metric is declared as a column.
pub const RIDE_COLUMNS: [RideColumn; 17] = [
    (
        col("configuration", "", "the configuration's label"),
        |r, _| Cell::Text(r.label.clone()),
    ),
    (
        col("speed_m_s", "m/s", "vehicle speed (0 for inputs in time)"),
        |r, _| Cell::Real(r.speed_m_s),
    ),
    (
        col(
            "body_accel_rms_m_s2",
            "m/s²",
            "rms body acceleration, unweighted",
        ),
        |r, _| Cell::Real(r.metrics.comfort.body_accel_rms_m_s2),
    ),
    (
        col(
            "body_accel_wk_rms_m_s2",
            "m/s²",
            "rms body acceleration, Wk-weighted (ISO 2631-1)",
        ),
        |r, _| Cell::Real(r.metrics.comfort.body_accel_wk_rms_m_s2),
    ),
    (
        col(
            "vdv_wk_m_s1_75",
            "m/s^1.75",
            "vibration dose value, Wk-weighted",
        ),
        |r, _| Cell::Real(r.metrics.comfort.vdv_wk_m_s1_75),
    ),
    (
        col(
            "crest_factor",
            "",
            "peak over rms of the weighted acceleration",
        ),
        |r, _| Cell::Real(r.metrics.comfort.crest_factor),
    ),
    (
        col(
            "mtvv_wk_m_s2",
            "m/s²",
            "maximum transient vibration value (1 s running rms)",
        ),
        |r, _| Cell::Real(r.metrics.comfort.mtvv_wk_m_s2),
    ),
    (col("travel_rms_m", "m", "rms suspension travel"), |r, _| {
        Cell::Real(r.metrics.travel_rms_m)
    }),
    (
        col("travel_min_m", "m", "lowest travel (compression negative)"),
        |r, _| Cell::Real(r.metrics.travel_min_m),
    ),
    (col("travel_max_m", "m", "highest travel"), |r, _| {
        Cell::Real(r.metrics.travel_max_m)
    }),
    (
        col(
            "stroke_limit_contacts",
            "",
            "entries beyond either end of the stroke",
        ),
        |r, _| Cell::Count(r.metrics.stroke_limit_contacts),
    ),
    (
        col("tire_force_dynamic_rms_n", "N", "rms dynamic tire force"),
        |r, _| Cell::Real(r.metrics.tire_force_dynamic_rms_n),
    ),
    (
        col(
            "tire_load_ratio_rms",
            "",
            "rms dynamic tire force over the static load",
        ),
        |r, _| Cell::Real(r.metrics.tire_load_ratio_rms),
    ),
    (
        col(
            "liftoff_fraction",
            "",
            "share of the time the tire is off the road",
        ),
        |r, _| Cell::Real(r.metrics.liftoff_fraction),
    ),
    (col("duration_s", "s", "time ridden"), |r, start| {
        Cell::Real(r.duration_s(start))
    }),
    (
        col("rhs_evaluations", "", "right-hand-side evaluations"),
        |r, _| Cell::Count(r.rhs_evaluations),
    ),
    (col("events", "", "located events (adaptive)"), |r, _| {
        Cell::Count(r.events)
    }),
];

/// The ride table of `rides` ([`RIDE_COLUMNS`]), whose runs started at
/// `start_time_s` (`run.start_time_s`).
pub fn ride_table(rides: &[&Ride], start_time_s: f64) -> ResultTable {
    ResultTable {
        columns: RIDE_COLUMNS.iter().map(|(c, _)| *c).collect(),
        rows: rides
            .iter()
            .map(|r| {
                RIDE_COLUMNS
                    .iter()
                    .map(|(_, f)| f(r, start_time_s))
                    .collect()
            })
            .collect(),
    }
}

/// The parameters of one ride run: the configuration's law and orifice, the
/// duration of the distance (a chirp: its sweep), no steady-state stop, output
/// every 1 ms, under the base's integrator.
pub fn ride_parameters(
    spec: &RideSpec<'_>,
    configuration: SweepCurve,
) -> Result<Parameters, RideError> {
    let label = configuration.label(spec.base);
    let mut p = configuration
        .parameters(spec.base, spec.open_diameter_m)
        .ok_or_else(|| RideError::NotSimulated(label.clone()))?;
    p.run.duration_s = ride_duration_s(&p, spec.distance_m);
    // A ride lasts its distance: no stop at a steady state (which only a sine has).
    p.solver.steady_state_tolerance = 0.0;
    if p.solver.integrator == IntegratorKind::Adaptive {
        p.run.output_interval_s = RIDE_OUTPUT_INTERVAL_S;
        p.solver.pressure_lag = None;
    } else {
        // The fixed-step drivers keep the thesis's output rule (a row at the first
        // step with t ≥ t_next, then t_next = t + interval); half a step short of a
        // whole number of steps, the rows fall every n steps exactly, evenly spaced
        // as the weighting filter needs.
        let h = p.run.step_s;
        let n = (RIDE_OUTPUT_INTERVAL_S / h).round().max(1.0);
        p.run.output_interval_s = (n - 0.5) * h;
    }
    p.validate().map_err(|e| RideError::Parameters {
        label,
        source: Box::new(e.into()),
    })?;
    Ok(p)
}

/// How long a ride of `p` lasts (s): a chirp its sweep, else the distance at the
/// speed (an iso8608 road its length), else the run's duration.
pub fn ride_duration_s(p: &Parameters, distance_m: Option<f64>) -> f64 {
    p.terrain
        .ride_duration_s(distance_m)
        .unwrap_or(p.run.duration_s)
}

/// `n` speeds evenly spaced from `from` to `to` (m/s), both ends included: the
/// grid of `ride --speeds FROM:TO:N`. `n` is checked against [`MAX_RIDE_SPEEDS`]
/// before anything is allocated.
pub fn speed_grid(from_m_s: f64, to_m_s: f64, n: usize) -> Result<Vec<f64>, RideError> {
    let err = |why: String| Err(RideError::Speeds(why));
    if !(from_m_s.is_finite() && to_m_s.is_finite()) {
        return err("FROM and TO must be numbers".into());
    }
    if from_m_s <= 0.0 {
        return err("the lowest speed must be > 0".into());
    }
    if to_m_s < from_m_s
        || n == 0
        || (n == 1 && to_m_s != from_m_s)
        || (n > 1 && to_m_s == from_m_s)
    {
        return err("need FROM ≤ TO, N ≥ 1 (N = 1 only with FROM = TO)".into());
    }
    if n > MAX_RIDE_SPEEDS {
        return err(format!("{n} speeds; at most {MAX_RIDE_SPEEDS}"));
    }
    Ok((0..n)
        .map(|i| {
            if n == 1 {
                from_m_s
            } else {
                from_m_s + (to_m_s - from_m_s) * i as f64 / (n - 1) as f64
            }
        })
        .collect())
}

/// Checks a ride study before anything runs: at most [`MAX_RIDE_SPEEDS`] speeds,
/// each a number > 0, and all rides' samples together (which the study keeps for
/// its metrics, responses and plots) at most [`MAX_RIDE_STUDY_ROWS`].
pub fn check_study(
    spec: &RideSpec<'_>,
    configurations: &[SweepCurve],
    speeds_m_s: &[f64],
) -> Result<(), RideError> {
    if speeds_m_s.len() > MAX_RIDE_SPEEDS {
        return Err(RideError::Speeds(format!(
            "{} speeds; at most {MAX_RIDE_SPEEDS}",
            speeds_m_s.len()
        )));
    }
    if let Some(v) = speeds_m_s.iter().find(|v| !(v.is_finite() && **v > 0.0)) {
        return Err(RideError::Speeds(format!(
            "{v}: every speed must be a number > 0 (m/s)"
        )));
    }
    // Every speed within the road's physical bound before the first ride, not only
    // the first one the parameters carry.
    if let Some(v) = speeds_m_s
        .iter()
        .find(|v| **v > crate::excitation::bounds::MAX_SPEED_M_S)
    {
        return Err(RideError::Speeds(format!(
            "{v} m/s: every speed must be ≤ {} m/s (540 km/h, above any road vehicle's top speed)",
            crate::excitation::bounds::MAX_SPEED_M_S
        )));
    }
    let seconds: f64 = speeds_m_s
        .iter()
        .map(|&v| {
            let mut p = *spec.base;
            p.terrain.speed_m_s = v;
            ride_duration_s(&p, spec.distance_m)
        })
        .sum::<f64>()
        * configurations.len() as f64;
    let rows = seconds / RIDE_OUTPUT_INTERVAL_S;
    // A NaN duration is refused too.
    if rows.is_nan() || rows > MAX_RIDE_STUDY_ROWS {
        return Err(RideError::TooLarge {
            speeds: speeds_m_s.len(),
            configurations: configurations.len(),
            rides: speeds_m_s.len() * configurations.len(),
            seconds,
            rows,
            limit: MAX_RIDE_STUDY_ROWS,
        });
    }
    Ok(())
}

/// What a ride of `spec` needs before it runs, checked without running: each
/// configuration's parameters valid ([`ride_parameters`]) and enough samples after
/// the settle time for the metrics (counted as the run records them, every output
/// interval from the start). What `optimize` refuses of a road study up front.
pub fn check_ride(spec: &RideSpec<'_>, configurations: &[SweepCurve]) -> Result<(), RideError> {
    for &c in configurations {
        let p = ride_parameters(spec, c)?;
        let settle_s = spec
            .settle_s
            .unwrap_or_else(|| crate::analysis::ride::default_settle_time_s(&p));
        let r = &p.run;
        let after_s = r.start_time_s + r.duration_s - settle_s.max(r.start_time_s);
        let found = if after_s >= 0.0 {
            (after_s / r.output_interval_s).floor() as usize + 1
        } else {
            0
        };
        // One sample of slack: the run's own rows decide at the edge.
        if found + 1 < MIN_METRIC_SAMPLES {
            return Err(RideError::Metrics {
                label: c.label(spec.base),
                source: ComfortError::TooFewSamples {
                    found,
                    needed: MIN_METRIC_SAMPLES,
                    settle_s,
                },
            });
        }
    }
    Ok(())
}

/// The fewest samples the comfort metrics take ([`crate::analysis::ride::comfort`]).
const MIN_METRIC_SAMPLES: usize = 16;

/// Rides every configuration over the road of `spec.base` (one synthesis, shared),
/// in parallel; results in the order given.
pub fn ride(spec: &RideSpec<'_>, configurations: &[SweepCurve]) -> Result<Vec<Ride>, RideError> {
    check_study(spec, configurations, &[spec.base.terrain.speed_m_s])?;
    let terrain = AnyTerrain::with_profile(spec.base, spec.profile)?;
    let params: Vec<Parameters> = configurations
        .iter()
        .map(|&c| ride_parameters(spec, c))
        .collect::<Result<_, _>>()?;
    configurations
        .par_iter()
        .zip(params.par_iter())
        .map(|(&c, p)| ride_one(spec, c, p, terrain.clone()))
        .collect()
}

/// Rides every configuration at every speed (the same road, driven faster):
/// `result[speed][configuration]`.
pub fn ride_speeds(
    spec: &RideSpec<'_>,
    configurations: &[SweepCurve],
    speeds_m_s: &[f64],
) -> Result<Vec<Vec<Ride>>, RideError> {
    check_study(spec, configurations, speeds_m_s)?;
    speeds_m_s
        .iter()
        .map(|&v| {
            let mut base = *spec.base;
            base.terrain.speed_m_s = v;
            ride(
                &RideSpec {
                    base: &base,
                    ..*spec
                },
                configurations,
            )
        })
        .collect()
}

fn ride_one(
    spec: &RideSpec<'_>,
    configuration: SweepCurve,
    p: &Parameters,
    terrain: AnyTerrain,
) -> Result<Ride, RideError> {
    let label = configuration.label(spec.base);
    let speed = terrain.speed_m_s().unwrap_or(0.0);
    let law = AnyLaw::of(p, terrain.driving_frequency_rad_s());
    let rows = (p.run.duration_s / p.run.output_interval_s).ceil() as usize + 2;
    let mut rec = RideRecorder(Vec::with_capacity(rows.min(50_000_000)));
    let report =
        simulate_with(p, law, terrain, AnyFlow::new(p), &mut rec).map_err(|e| RideError::Run {
            label: label.clone(),
            speed_m_s: speed,
            source: Box::new(e),
        })?;
    let settle = spec
        .settle_s
        .unwrap_or_else(|| crate::analysis::ride::default_settle_time_s(p));
    let metrics = ride_metrics(&rec.0, p, settle).map_err(|e| RideError::Metrics {
        label: label.clone(),
        source: e,
    })?;
    Ok(Ride {
        configuration,
        label,
        speed_m_s: speed,
        metrics,
        rhs_evaluations: report.rhs_evaluations,
        events: report.events.map_or(0, |e| e.total()),
        report,
        samples: rec.0,
    })
}

/// The top of a ride's estimated frequency response (Hz): above the wheel hop
/// (≈ 10 Hz on the thesis vehicle), below where the 1 kHz samples' road content
/// thins out.
pub const RESPONSE_MAX_FREQUENCY_HZ: f64 = 25.0;

/// The longest Welch segment of a ride's response (samples): 32.8 s at 1 kHz,
/// Δf = 0.031 Hz, fine enough for the body resonance's half-power band
/// (2ζf ≈ 0.37 Hz on the thesis vehicle).
pub const RESPONSE_MAX_SEGMENT: usize = 32_768;

/// A ride's frequency response estimated from its own samples: H1 = G_xy/G_xx of
/// body/road and body/tire with their coherence γ² (Welch; MODEL.md "Frequency
/// response from one run"). One random-road or chirp run gives the whole curve that
/// a sine sweep gives point by point; γ² says where the estimate can be trusted
/// (γ² ≈ 1: the response is linear and the input excites that frequency).
#[derive(Debug, Clone, PartialEq)]
pub struct RideResponse {
    /// Body over road, x_s/z (the same frequencies as `body_tire`).
    pub body_road: Vec<ResponsePoint>,
    /// Body over tire, x_s/x_t (the thesis's transmissibility, as a spectrum).
    pub body_tire: Vec<ResponsePoint>,
    /// Samples a segment.
    pub segment_len: usize,
}

/// Why the road of `p` (with its measured `profile`, for a profile road) has no
/// frequency response to estimate, if it has none: a road without height content
/// (flat, a sine, chirp, bump or step of height 0, a profile of one height) leaves
/// G_xx = 0 at every frequency, so H1 = G_xy/G_xx is undefined everywhere.
pub fn response_undefined(p: &Parameters, profile: Option<&Profile>) -> Option<String> {
    let t = &p.terrain;
    let zero = |key: &str, v: f64| {
        (v == 0.0).then(|| format!("{key} = 0: the road has no height to respond to"))
    };
    match t.kind {
        TerrainKind::Flat => Some("a flat road has no height to respond to".to_string()),
        TerrainKind::Sine | TerrainKind::Chirp | TerrainKind::Twist => {
            zero("terrain.amplitude_m", t.amplitude_m)
        }
        TerrainKind::Bump | TerrainKind::Step if t.side == RoadSide::Right => Some(format!(
            "terrain.side = \"right\": the {} is on the right track, and a quarter car runs on the left, which is level",
            t.kind
        )),
        TerrainKind::Bump | TerrainKind::Step => zero("terrain.height_m", t.height_m),
        TerrainKind::Iso8608 => zero("terrain.gd_n0_m3", t.gd_n0_used_m3()),
        TerrainKind::Profile => profile.and_then(|pr| {
            let h = pr.height_m();
            h.iter().all(|z| *z == h[0]).then(|| {
                format!(
                    "every height of the profile is {} m: the road has no height to respond to",
                    h[0]
                )
            })
        }),
    }
}

/// [`RideResponse`] of `r`'s samples after its settle time, from the first
/// non-zero frequency up to [`RESPONSE_MAX_FREQUENCY_HZ`]. Segments: the largest
/// power of two that gives at least 8 of them over the window (50% overlap: ≈ 15
/// averages), at most [`RESPONSE_MAX_SEGMENT`]. `None` if the window has fewer than
/// 8 × 256 samples.
pub fn ride_response(r: &Ride) -> Option<RideResponse> {
    let s = r.settled_samples();
    if s.len() < 8 * 256 {
        return None;
    }
    let segment_len = (1usize << (s.len() / 8).ilog2()).min(RESPONSE_MAX_SEGMENT);
    let fs = 1.0 / RIDE_OUTPUT_INTERVAL_S;
    let road: Vec<f64> = s.iter().map(|x| x.road_m).collect();
    let body: Vec<f64> = s.iter().map(|x| x.body_m).collect();
    let tire: Vec<f64> = s.iter().map(|x| x.tire_m).collect();
    let hr = welch::frequency_response(&road, &body, fs, segment_len)?;
    let ht = welch::frequency_response(&tire, &body, fs, segment_len)?;
    // Only frequencies where both inputs have power (finite H1s), row for row.
    let finite = |p: &ResponsePoint| p.h1.re.is_finite() && p.h1.im.is_finite();
    let (body_road, body_tire) = hr
        .into_iter()
        .zip(ht)
        .filter(|(a, b)| {
            a.frequency_hz > 0.0
                && a.frequency_hz <= RESPONSE_MAX_FREQUENCY_HZ
                && finite(a)
                && finite(b)
        })
        .unzip();
    Some(RideResponse {
        body_road,
        body_tire,
        segment_len,
    })
}

#[cfg(test)]
mod table_tests {
    use super::*;

    #[test]
    fn the_ride_table_keeps_the_csv_header() {
        // `ride --out`'s header, which scripts read by name and position.
        assert_eq!(
            crate::table::names_of(&RIDE_COLUMNS).join(","),
            "configuration,speed_m_s,body_accel_rms_m_s2,body_accel_wk_rms_m_s2,vdv_wk_m_s1_75,\
             crest_factor,mtvv_wk_m_s2,travel_rms_m,travel_min_m,travel_max_m,\
             stroke_limit_contacts,tire_force_dynamic_rms_n,tire_load_ratio_rms,\
             liftoff_fraction,duration_s,rhs_evaluations,events"
        );
    }
}
