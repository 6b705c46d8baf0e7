//! The road SPEC of the command line (`--road SPEC`, `airspring road SPEC`):
//! a kind and its settings, the same as the `[terrain]` keys.
//!
//! ```text
//! sine                                   the thesis's cam (omega_rad_s, amplitude_m)
//! sine:amplitude=0.01,omega=6
//! iso8608:C                              a class letter, A–H
//! iso8608:gd=256e-6,w=2                  an explicit Gd(n0) (m³) and waviness
//! iso8608:C,band=0.011:2.83              the band (cycles/m), also --band
//! iso8608:C,tracks=identical             both tracks the single-track road (default correlated)
//! profile:road.csv                       a profile CSV (add ,cubic for monotone-cubic)
//! bump:height=0.05,length=0.5            a half-cosine bump (negative height: pothole); at=DIST_m
//! bump:height=0.05,side=left             on one track only (side=left|right|both)
//! step:height=0.02                       a step; at=DIST_m, side=left|right|both
//! chirp:f1=0.5,f2=20,duration=60,log     a swept sine (linear by default); amplitude=A_m
//! twist:amplitude=0.01,omega=6           opposite sines left and right (warp)
//! flat                                   level ground for run.duration_s
//! ```
//!
//! A quarter car runs on the left track of a two-track SPEC.

use crate::params::names::{RoadSide, TrackLayout};
use crate::params::FilePath;
use crate::params::{Interpolation, Named, RoadClass, SweepKind, TerrainKind, TerrainParams};

/// A SPEC that cannot be read: what and why.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("road {spec:?}: {reason}")]
pub struct RoadSpecError {
    /// The SPEC as given.
    pub spec: String,
    /// What is wrong.
    pub reason: String,
}

/// The settings each kind takes, for messages.
pub fn keys_of(kind: TerrainKind) -> &'static str {
    match kind {
        TerrainKind::Sine => "amplitude=M, omega=RAD_S",
        TerrainKind::Iso8608 => {
            "a class letter A-H, gd=M3, w=W, band=N1:N2, tracks=correlated|identical"
        }
        TerrainKind::Profile => "the CSV path first, then linear or cubic",
        TerrainKind::Bump => "height=M, length=M, at=M, side=both|left|right",
        TerrainKind::Step => "height=M, at=M, side=both|left|right",
        TerrainKind::Chirp => "f1=HZ, f2=HZ, duration=S, amplitude=M, linear or log",
        TerrainKind::Flat => "nothing (level ground)",
        TerrainKind::Twist => "amplitude=M, omega=RAD_S",
    }
}

/// Every road kind with its description and settings, one a line, for help texts
/// (from the name list: a kind added there is listed here).
pub fn kinds_help() -> String {
    TerrainKind::ALL
        .iter()
        .map(|k| {
            format!(
                "  {}: {} Settings: {}.",
                k.name(),
                k.description(),
                keys_of(*k)
            )
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// The SPEC setting of a `[terrain]` key (`terrain.end_frequency_hz` → `f2`), for
/// naming a bad value by what was typed.
pub fn field_of(key: &str) -> Option<&'static str> {
    Some(match key {
        "terrain.amplitude_m" => "amplitude",
        "terrain.omega_rad_s" => "omega",
        "terrain.gd_n0_m3" => "gd",
        "terrain.waviness" => "w",
        "terrain.min_frequency_cycles_m" | "terrain.max_frequency_cycles_m" => "band",
        "terrain.height_m" => "height",
        "terrain.bump_length_m" => "length",
        "terrain.start_distance_m" => "at",
        "terrain.start_frequency_hz" => "f1",
        "terrain.end_frequency_hz" => "f2",
        "terrain.sweep_duration_s" => "duration",
        "terrain.tracks" => "tracks",
        "terrain.side" => "side",
        _ => return None,
    })
}

/// The setting of `spec` that sets `key`, as typed (`f2=1e308`), if it names one.
pub fn item_of(spec: &str, key: &str) -> Option<String> {
    let field = field_of(key)?;
    let (_, rest) = spec.split_once(':')?;
    rest.split(',')
        .map(str::trim)
        .rfind(|item| item.split_once('=').is_some_and(|(k, _)| k.trim() == field))
        .map(str::to_string)
}

/// Applies a SPEC to `terrain` (its kind and the settings the SPEC names; the
/// others keep their values).
pub fn apply(spec: &str, terrain: &mut TerrainParams) -> Result<(), RoadSpecError> {
    let err = |reason: String| RoadSpecError {
        spec: spec.to_string(),
        reason,
    };
    let (kind_text, rest) = spec.split_once(':').unwrap_or((spec, ""));
    let kind = TerrainKind::from_name(kind_text.trim()).ok_or_else(|| {
        err(format!(
            "unknown road kind `{kind_text}` (known: {})",
            TerrainKind::names()
        ))
    })?;
    terrain.kind = kind;
    let mut items: Vec<&str> = if rest.is_empty() {
        Vec::new()
    } else {
        rest.split(',').map(str::trim).collect()
    };
    if kind == TerrainKind::Profile {
        if items.is_empty() || items[0].is_empty() {
            return Err(err(
                "a profile needs its CSV file: profile:road.csv".to_string()
            ));
        }
        terrain.profile_file = FilePath::new(items.remove(0));
    }
    let number = |key: &str, value: &str| -> Result<f64, RoadSpecError> {
        match value.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            _ => Err(err(format!("{key}={value}: not a finite number"))),
        }
    };
    for item in items {
        if item.is_empty() {
            continue;
        }
        match (kind, item.split_once('=')) {
            (TerrainKind::Iso8608, None) => {
                terrain.road_class =
                    RoadClass::from_name(&item.to_ascii_uppercase()).ok_or_else(|| {
                        err(format!(
                            "unknown road class `{item}` (ISO 8608 classes: {})",
                            RoadClass::names()
                        ))
                    })?;
                terrain.gd_n0_m3 = 0.0;
            }
            (TerrainKind::Profile, None) => {
                terrain.interpolation = match item {
                    "linear" => Interpolation::Linear,
                    "cubic" | "monotone-cubic" => Interpolation::MonotoneCubic,
                    _ => return Err(err(format!("`{item}`: a profile takes linear or cubic"))),
                }
            }
            (TerrainKind::Chirp, None) => {
                terrain.sweep = SweepKind::from_name(item)
                    .ok_or_else(|| err(format!("`{item}`: a chirp sweeps linear or log")))?
            }
            (_, Some((key, value))) => {
                let (key, value) = (key.trim(), value.trim());
                match (kind, key) {
                    (TerrainKind::Sine | TerrainKind::Chirp | TerrainKind::Twist, "amplitude") => {
                        terrain.amplitude_m = number(key, value)?
                    }
                    (TerrainKind::Sine | TerrainKind::Twist, "omega") => {
                        terrain.omega_rad_s = number(key, value)?
                    }
                    (TerrainKind::Iso8608, "tracks") => {
                        terrain.tracks = TrackLayout::from_name(value).ok_or_else(|| {
                            err(format!(
                                "tracks={value}: the tracks are {}",
                                TrackLayout::names()
                            ))
                        })?
                    }
                    (TerrainKind::Bump | TerrainKind::Step, "side") => {
                        terrain.side = RoadSide::from_name(value).ok_or_else(|| {
                            err(format!("side={value}: the side is {}", RoadSide::names()))
                        })?
                    }
                    (TerrainKind::Iso8608, "gd") => terrain.gd_n0_m3 = number(key, value)?,
                    (TerrainKind::Iso8608, "w") => terrain.waviness = number(key, value)?,
                    (TerrainKind::Iso8608, "band") => {
                        let (a, b) = value.split_once(':').ok_or_else(|| {
                            err(format!("band={value}: give it as N1:N2 (cycles/m)"))
                        })?;
                        terrain.min_frequency_cycles_m = number("band n1", a)?;
                        terrain.max_frequency_cycles_m = number("band n2", b)?;
                    }
                    (TerrainKind::Bump | TerrainKind::Step, "height") => {
                        terrain.height_m = number(key, value)?
                    }
                    (TerrainKind::Bump, "length") => terrain.bump_length_m = number(key, value)?,
                    (TerrainKind::Bump | TerrainKind::Step, "at") => {
                        terrain.start_distance_m = number(key, value)?
                    }
                    (TerrainKind::Chirp, "f1") => terrain.start_frequency_hz = number(key, value)?,
                    (TerrainKind::Chirp, "f2") => terrain.end_frequency_hz = number(key, value)?,
                    (TerrainKind::Chirp, "duration") => {
                        terrain.sweep_duration_s = number(key, value)?
                    }
                    _ => {
                        return Err(err(format!(
                            "`{key}` is not a setting of {kind} (it takes {})",
                            keys_of(kind)
                        )))
                    }
                }
            }
            (_, None) => {
                return Err(err(format!(
                    "`{item}` is not a setting of {kind} (it takes {})",
                    keys_of(kind)
                )))
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parsed(spec: &str) -> TerrainParams {
        let mut t = TerrainParams::default();
        apply(spec, &mut t).unwrap();
        t
    }

    #[test]
    fn the_issues_specs_parse() {
        assert_eq!(parsed("sine"), TerrainParams::default());
        let c = parsed("iso8608:C");
        assert_eq!((c.kind, c.road_class), (TerrainKind::Iso8608, RoadClass::C));
        let g = parsed("iso8608:gd=256e-6,w=2");
        assert_eq!((g.gd_n0_m3, g.waviness), (256e-6, 2.0));
        let p = parsed("profile:road.csv");
        assert_eq!(
            (p.kind, p.profile_file.as_str()),
            (TerrainKind::Profile, "road.csv")
        );
        let b = parsed("bump:height=0.05,length=0.5");
        assert_eq!(
            (b.kind, b.height_m, b.bump_length_m),
            (TerrainKind::Bump, 0.05, 0.5)
        );
        let s = parsed("step:height=0.02");
        assert_eq!((s.kind, s.height_m), (TerrainKind::Step, 0.02));
        let ch = parsed("chirp:f1=0.5,f2=20,duration=60,log");
        assert_eq!(
            (
                ch.start_frequency_hz,
                ch.end_frequency_hz,
                ch.sweep_duration_s,
                ch.sweep
            ),
            (0.5, 20.0, 60.0, SweepKind::Log)
        );
    }

    #[test]
    fn the_two_track_settings_parse() {
        let i = parsed("iso8608:C,tracks=identical");
        assert_eq!(i.tracks, TrackLayout::Identical);
        assert_eq!(parsed("iso8608:C").tracks, TrackLayout::Correlated);
        let b = parsed("bump:height=0.05,side=left");
        assert_eq!((b.kind, b.side), (TerrainKind::Bump, RoadSide::Left));
        assert_eq!(parsed("step:side=right").side, RoadSide::Right);
        let t = parsed("twist:amplitude=0.01,omega=6");
        assert_eq!(
            (t.kind, t.amplitude_m, t.omega_rad_s),
            (TerrainKind::Twist, 0.01, 6.0)
        );
        let help = kinds_help();
        for k in TerrainKind::ALL {
            assert!(help.contains(&format!("  {}: ", k.name())), "{k}");
        }
    }

    #[test]
    fn a_key_is_found_as_typed_in_its_spec() {
        let spec = "chirp:amplitude=1, f2 =1e308,duration=10";
        assert_eq!(
            item_of(spec, "terrain.end_frequency_hz").as_deref(),
            Some("f2 =1e308")
        );
        assert_eq!(item_of(spec, "terrain.start_frequency_hz"), None);
        assert_eq!(item_of(spec, "terrain.speed_m_s"), None);
    }

    #[test]
    fn bad_specs_are_named() {
        let mut t = TerrainParams::default();
        for (spec, says) in [
            ("iso8608:Z", "unknown road class `Z`"),
            ("gravel", "unknown road kind `gravel`"),
            ("bump:height=x", "height=x"),
            ("chirp:f3=2", "`f3` is not a setting of chirp"),
            ("profile:", "needs its CSV file"),
            (
                "iso8608:C,tracks=twin",
                "tracks=twin: the tracks are correlated, identical",
            ),
            (
                "bump:side=middle",
                "side=middle: the side is both, left, right",
            ),
            ("sine:side=left", "`side` is not a setting of sine"),
            ("twist:f1=2", "`f1` is not a setting of twist"),
        ] {
            let e = apply(spec, &mut t).unwrap_err().to_string();
            assert!(e.contains(says), "{spec}: {e}");
        }
    }
}
