//! The road flags (`--road SPEC --speed --distance --seed --band --tire-contact`)
//! applied to a scenario's parameters, each bad value named with its flag (exit 2).

use airspring::error::{InvalidParameters, Shown};
use airspring::excitation::{AnyTerrain, AnyTwoTrack, Profile};
use airspring::io::{road, road_spec};
use airspring::params::{IntegratorKind, TerrainKind};
use airspring::Parameters;

use crate::cli::{RoadArgs, RoadSettings};
use crate::input::bad;
use crate::output::Files;

/// A positive finite number from a flag, or a bad-input error naming it.
fn positive(flag: &str, v: f64, unit: &str) -> anyhow::Result<f64> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(bad(format!("{flag} {v}: must be a number > 0 ({unit})")))
    }
}

/// `N1:N2` with `0 < N1 < N2`.
pub fn parse_band(text: &str) -> anyhow::Result<(f64, f64)> {
    let parse = |s: &str| s.trim().parse::<f64>().ok().filter(|v| v.is_finite());
    let (a, b) = text
        .split_once(':')
        .and_then(|(a, b)| Some((parse(a)?, parse(b)?)))
        .ok_or_else(|| {
            bad(format!(
                "--band {text}: give the band as N1:N2 in cycles/m, e.g. 0.011:2.83"
            ))
        })?;
    if !(a > 0.0 && b > a) {
        return Err(bad(format!(
            "--band {text}: the band needs 0 < n1 < n2 (cycles/m); n1 = {a}, n2 = {b}"
        )));
    }
    Ok((a, b))
}

/// Applies the road settings; returns what changed, for messages.
pub fn apply_settings(p: &mut Parameters, s: &RoadSettings) -> anyhow::Result<Vec<String>> {
    let mut changes = Vec::new();
    if let Some(v) = s.speed {
        p.terrain.speed_m_s = positive("--speed", v, "m/s")?;
        changes.push(format!("--speed {}", Shown(v)));
    }
    if let Some(d) = s.distance {
        let d = positive("--distance", d, "m")?;
        p.terrain.length_m = d;
        changes.push(format!("--distance {}", Shown(d)));
    }
    if let Some(seed) = s.seed {
        if seed > i64::MAX as u64 {
            return Err(bad(format!(
                "--seed {seed}: must be at most {} (configs store it as a TOML integer)",
                i64::MAX
            )));
        }
        p.terrain.seed = seed;
        changes.push(format!("--seed {seed}"));
    }
    if let Some(b) = &s.band {
        let (n1, n2) = parse_band(b)?;
        p.terrain.min_frequency_cycles_m = n1;
        p.terrain.max_frequency_cycles_m = n2;
        changes.push(format!("--band {b}"));
    }
    Ok(changes)
}

/// Applies `--road SPEC` (if given) and the settings.
pub fn apply(p: &mut Parameters, a: &RoadArgs) -> anyhow::Result<Vec<String>> {
    let mut changes = Vec::new();
    if let Some(spec) = &a.road {
        road_spec::apply(spec, &mut p.terrain)
            .map_err(|e| bad(format!("--road {spec}: {}", e.reason)))?;
        changes.push(format!("--road {spec}"));
    }
    changes.extend(apply_settings(p, &a.settings)?);
    if let Some(c) = a.tire_contact {
        p.vehicle.tire_contact = c;
        changes.push(format!("--tire-contact {c}"));
    }
    Ok(changes)
}

/// Validates parameters after the road flags, naming the source and the flags.
pub fn validate(p: &Parameters, source: &str, changes: &[String]) -> anyhow::Result<()> {
    p.validate().map_err(|e| {
        let with = if changes.is_empty() {
            String::new()
        } else {
            format!(" with {}", changes.join(" "))
        };
        bad(format!("{source}{with}: {}", named_as_typed(&e, changes)))
    })
}

/// The problems of `e`, each road key that a SPEC setting or a road flag set named
/// as it was typed (`f2=1e308 of --road`), with its key.
fn named_as_typed(e: &InvalidParameters, changes: &[String]) -> String {
    let spec = changes.iter().find_map(|c| {
        c.strip_prefix("--road ")
            .map(|s| ("--road", s))
            .or_else(|| c.strip_prefix("SPEC ").map(|s| ("the SPEC", s)))
    });
    let flag = |key: &str| -> Option<&String> {
        let f = match key {
            "terrain.speed_m_s" => "--speed",
            "terrain.length_m" => "--distance ",
            "terrain.min_frequency_cycles_m" | "terrain.max_frequency_cycles_m" => "--band ",
            _ => return None,
        };
        changes.iter().find(|c| c.starts_with(f))
    };
    let mut text = String::from("invalid parameters:");
    for pr in &e.problems {
        let typed = spec
            .and_then(|(name, s)| road_spec::item_of(s, &pr.key).map(|i| format!("{i} of {name}")))
            .or_else(|| flag(&pr.key).cloned());
        let (key, value) = (&pr.key, Shown(pr.value));
        match typed {
            Some(t) => text += &format!("\n  {t} ({key} = {value}): {}", pr.requirement),
            None => text += &format!("\n  {key} = {value}: {}", pr.requirement),
        }
    }
    text
}

/// The run length of a road (MODEL.md "Road inputs": a road run lasts distance /
/// speed), as `ride` takes it: `--distance` if given, else a random road's own
/// `length_m`; a chirp lasts its sweep; otherwise `run.duration_s` stays.
pub fn set_duration(p: &mut Parameters, distance_m: Option<f64>) {
    // The sine (and the twist, two of them) keeps its run's duration: a distance
    // means nothing to the bench's cam.
    if matches!(p.terrain.kind, TerrainKind::Sine | TerrainKind::Twist) {
        return;
    }
    if let Some(d) = p.terrain.ride_duration_s(distance_m) {
        p.run.duration_s = d;
    }
}

/// What drives the car, for a summary line: the sine's frequency, or the road.
pub fn describe_input(p: &Parameters) -> String {
    p.terrain.describe(p.run.duration_s)
}

/// The road's profile, read if the parameters name one (a bad file is bad input).
pub fn profile(p: &Parameters) -> anyhow::Result<Option<Profile>> {
    if p.terrain.kind != TerrainKind::Profile {
        return Ok(None);
    }
    let path = p.terrain.profile_file.as_str();
    road::read_profile(std::path::Path::new(path))
        .map(Some)
        .map_err(|e| bad(format!("terrain.profile_file {path}: {e}")))
}

/// Registers the profile file the parameters read, if any, with the command's files.
pub fn register_profile(files: &mut Files, p: &Parameters) -> anyhow::Result<()> {
    if p.terrain.kind == TerrainKind::Profile {
        files.input(
            "terrain.profile_file",
            std::path::Path::new(p.terrain.profile_file.as_str()),
        )?;
    }
    Ok(())
}

/// The terrain of the parameters (reading a profile).
pub fn terrain(p: &Parameters) -> anyhow::Result<AnyTerrain> {
    let prof = profile(p)?;
    AnyTerrain::with_profile(p, prof.as_ref()).map_err(|e| bad(e.to_string()))
}

/// The two-track road of the parameters, its tracks `track_m` apart (reading a profile).
pub fn two_track(p: &Parameters, track_m: f64) -> anyhow::Result<AnyTwoTrack> {
    let prof = profile(p)?;
    AnyTwoTrack::with_profile(p, prof.as_ref(), track_m).map_err(|e| bad(e.to_string()))
}

/// Rides and roads default to the adaptive integrator.
pub fn adaptive_unless(p: &mut Parameters, integrator: Option<IntegratorKind>) {
    p.solver.integrator = integrator.unwrap_or(IntegratorKind::Adaptive);
    p.solver.pressure_lag = None;
}
