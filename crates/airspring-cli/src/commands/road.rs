//! `airspring road`: a road written as the tires see it, both tracks (one
//! `height_m` column when they are the same road).

use airspring::error::Shown;
use airspring::excitation::{Track, TwoTrackTerrain};
use airspring::io::road::write_two_track_road;
use airspring::limits::MAX_TIME_S;
use airspring::params::TerrainKind;
use airspring::Parameters;

use crate::cli::RoadCommandArgs;
use crate::finite;
use crate::input::bad;
use crate::output::{self, Files};
use crate::road_args;

/// Rows of a written road: a CSV of some 1 GB.
const MAX_ROAD_ROWS: f64 = 2e7;

pub fn run(a: &RoadCommandArgs) -> anyhow::Result<()> {
    let mut p = Parameters::thesis();
    airspring::io::road_spec::apply(&a.spec, &mut p.terrain)
        .map_err(|e| bad(format!("SPEC {}: {}", a.spec, e.reason)))?;
    let mut changes = vec![format!("SPEC {}", a.spec)];
    changes.extend(road_args::apply_settings(&mut p, &a.settings)?);
    road_args::validate(&p, "road", &changes)?;
    let t = &p.terrain;
    // What sets the road's length, as typed (or the default it kept), for messages.
    let typed = |key: &str, value: f64, unit: &str| {
        airspring::io::road_spec::item_of(&a.spec, key)
            .map(|i| format!("{i} of the SPEC"))
            .unwrap_or_else(|| format!("{key} = {value} {unit} (the default)"))
    };
    let v = t.speed_m_s;
    let (duration, by) = match (t.kind, a.settings.distance) {
        (TerrainKind::Chirp, _) => (
            t.sweep_duration_s,
            typed("terrain.sweep_duration_s", t.sweep_duration_s, "s"),
        ),
        (_, Some(d)) => (d / v, format!("--distance {} at {v} m/s", Shown(d))),
        (TerrainKind::Iso8608, None) => (
            t.length_m / v,
            format!("terrain.length_m = {} m at {v} m/s", t.length_m),
        ),
        (TerrainKind::Bump, None) => (
            (t.start_distance_m + t.bump_length_m) * 2.0 / v,
            format!(
                "twice the bump's end, {} and {}, at {v} m/s",
                typed("terrain.start_distance_m", t.start_distance_m, "m"),
                typed("terrain.bump_length_m", t.bump_length_m, "m")
            ),
        ),
        (TerrainKind::Step, None) => (
            t.start_distance_m * 2.0 / v,
            format!(
                "twice the step's distance, {}, at {v} m/s",
                typed("terrain.start_distance_m", t.start_distance_m, "m")
            ),
        ),
        (
            TerrainKind::Profile | TerrainKind::Sine | TerrainKind::Flat | TerrainKind::Twist,
            None,
        ) => {
            return Err(bad(format!(
                "SPEC {}: give --distance (m) to say how much of the road to write",
                a.spec
            )))
        }
    };
    if duration.is_nan() || duration > MAX_TIME_S {
        return Err(bad(format!(
            "{by}: makes a road of {duration:.3e} s; at most {MAX_TIME_S:e} s, the latest time a run may reach"
        )));
    }
    let interval = match a.interval {
        Some(i) if i.is_finite() && i > 0.0 && i < duration => i,
        Some(i) => {
            return Err(bad(format!(
                "--interval {i}: must be a number > 0 and below the road's duration {duration} s"
            )))
        }
        None if p.terrain.is_road() => 0.01 / p.terrain.speed_m_s,
        None => 1e-3,
    };
    let given = |what: &str| match a.interval {
        Some(i) => format!("--interval {}", Shown(i)),
        None => format!("{what} at the default interval of {interval} s"),
    };
    let rows = duration / interval;
    if rows > MAX_ROAD_ROWS {
        return Err(bad(format!(
            "{}: makes {rows:.1e} rows; at most {MAX_ROAD_ROWS:e} (give a coarser --interval or a shorter road)",
            given(&by)
        )));
    }
    let nyquist_hz = 0.5 / interval;
    if t.kind == TerrainKind::Chirp && t.end_frequency_hz > nyquist_hz {
        let f2 = typed("terrain.end_frequency_hz", t.end_frequency_hz, "Hz");
        let at = match a.interval {
            Some(i) => format!("--interval {} with {f2}", Shown(i)),
            None => format!("{f2} at the default interval of {interval} s"),
        };
        return Err(bad(format!(
            "{at}: the chirp's end frequency is above the interval's Nyquist frequency {nyquist_hz} Hz, so the written road would alias (give a finer --interval)"
        )));
    }
    let mut files = Files::new();
    road_args::register_profile(&mut files, &p)?;
    let out = files.output_opt("--out", a.out.as_ref())?;
    let track_m = a.track.unwrap_or(airspring::params::body::DEFAULT_TRACK_M);
    let terrain = road_args::two_track(&p, track_m).map_err(|e| match a.track {
        Some(t) => bad(format!("--track {}: {e}", Shown(t))),
        None => e,
    })?;
    // Every number of the road finite before any of it is written (the writer's rows).
    for k in 0..=(duration / interval).round() as u64 {
        let t = k as f64 * interval;
        for (track, side) in [(Track::Left, "left"), (Track::Right, "right")] {
            let r = terrain.track(track, t);
            finite::check(format_args!("{side}_height_m at t = {t} s"), r.z_m)?;
            finite::check(format_args!("{side}_velocity_m_s at t = {t} s"), r.zdot_m_s)?;
        }
    }
    match &out {
        Some(o) => o.write(
            &format!(
                "CSV, {} rows: {duration} s every {interval} s",
                rows.round() as u64 + 1
            ),
            |w| write_two_track_road(&terrain, duration, interval, w),
        ),
        None => output::stdout(|w| write_two_track_road(&terrain, duration, interval, w)),
    }
}
