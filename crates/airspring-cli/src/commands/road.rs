//! `airspring road`: a road written as the tire sees it.

use airspring::io::road::write_road;
use airspring::params::TerrainKind;
use airspring::Parameters;

use crate::cli::RoadCommandArgs;
use crate::input::bad;
use crate::output::{self, Files};
use crate::road_args;

pub fn run(a: &RoadCommandArgs) -> anyhow::Result<()> {
    let mut p = Parameters::thesis();
    airspring::io::road_spec::apply(&a.spec, &mut p.terrain)
        .map_err(|e| bad(format!("SPEC {}: {}", a.spec, e.reason)))?;
    let mut changes = vec![format!("SPEC {}", a.spec)];
    changes.extend(road_args::apply_settings(&mut p, &a.settings)?);
    road_args::validate(&p, "road", &changes)?;
    let t = &p.terrain;
    let duration = match (t.kind, a.settings.distance) {
        (TerrainKind::Chirp, _) => t.sweep_duration_s,
        (_, Some(d)) => d / t.speed_m_s,
        (TerrainKind::Iso8608, None) => t.length_m / t.speed_m_s,
        (TerrainKind::Bump, None) => (t.start_distance_m + t.bump_length_m) * 2.0 / t.speed_m_s,
        (TerrainKind::Step, None) => t.start_distance_m * 2.0 / t.speed_m_s,
        (TerrainKind::Profile | TerrainKind::Sine | TerrainKind::Flat, None) => {
            return Err(bad(format!(
                "SPEC {}: give --distance (m) to say how much of the road to write",
                a.spec
            )))
        }
    };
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
    let rows = duration / interval;
    if rows > 2e7 {
        return Err(bad(format!(
            "--interval {interval}: makes {rows:.1e} rows; at most 2e7"
        )));
    }
    let mut files = Files::new();
    road_args::register_profile(&mut files, &p)?;
    let out = files.output_opt("--out", a.out.as_ref())?;
    let terrain = road_args::terrain(&p)?;
    match &out {
        Some(o) => o.write(
            &format!(
                "CSV, {} rows: {duration} s every {interval} s",
                rows.round() as u64 + 1
            ),
            |w| write_road(&terrain, duration, interval, w),
        ),
        None => output::stdout(|w| write_road(&terrain, duration, interval, w)),
    }
}
