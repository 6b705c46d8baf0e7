//! The road under the tire (`[terrain]`): which input, and the keys of each.
//!
//! `kind = "sine"` is the thesis's bench cam and the default; its two keys are
//! the thesis input's `tw` and `ta`. The road inputs (`iso8608`, `profile`,
//! `bump`, `step`) are driven at `speed_m_s`; a `chirp` is a swept sine in time.
//! Every key has a default, so a `[terrain]` table names only what it changes.

use std::collections::HashSet;
use std::sync::{Mutex, OnceLock};

use serde::{Deserialize, Deserializer, Serialize, Serializer};

use super::names::{Interpolation, RoadClass, RoadSide, SweepKind, TerrainKind, TrackLayout};
use crate::units::ft_to_m;

/// A file named by a parameter set (a measured profile), kept as an interned
/// string so that [`super::Parameters`] stays `Copy`: a sweep copies a parameter
/// set per run, and a path is read once per config, so interning costs a few
/// bytes per distinct path for the life of the process.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct FilePath(&'static str);

impl FilePath {
    /// The path with this text (interned).
    pub fn new(path: &str) -> Self {
        static PATHS: OnceLock<Mutex<HashSet<&'static str>>> = OnceLock::new();
        let mut set = PATHS
            .get_or_init(|| Mutex::new(HashSet::new()))
            .lock()
            .unwrap_or_else(|e| e.into_inner());
        if let Some(p) = set.get(path) {
            return Self(p);
        }
        let leaked: &'static str = Box::leak(path.to_string().into_boxed_str());
        set.insert(leaked);
        Self(leaked)
    }

    /// The path as text ("" when none is set).
    pub fn as_str(&self) -> &'static str {
        self.0
    }

    /// Whether no path is set.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }
}

impl Serialize for FilePath {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.0)
    }
}

impl<'de> Deserialize<'de> for FilePath {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        Ok(FilePath::new(&s))
    }
}

/// ISO 8608's reference spatial frequency n0 (cycles/m).
pub const ISO8608_N0_CYCLES_M: f64 = 0.1;

/// The road input (MODEL.md "Road inputs"); every key with its default.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TerrainParams {
    /// Which input: `sine` (the thesis's), `iso8608`, `profile`, `bump`, `step`, `chirp`.
    pub kind: TerrainKind,
    /// Driving frequency ω of the sine. Thesis `tw` = 4 rad/s.
    pub omega_rad_s: f64,
    /// Amplitude a of the sine and of the chirp. Thesis `ta` = 0.0416667 ft (0.5 in).
    pub amplitude_m: f64,
    /// Vehicle speed over the road (iso8608, profile, bump, step). 20 m/s: the
    /// issue's class-C benchmark ride.
    pub speed_m_s: f64,
    /// Length of the generated iso8608 road (it repeats after it). 2 km.
    pub length_m: f64,
    /// ISO 8608 class (A–H); its centre Gd(n0) is used unless `gd_n0_m3` is set. C (average).
    pub road_class: RoadClass,
    /// An explicit Gd(n0) (m³) in place of the class's; 0 = the class's.
    pub gd_n0_m3: f64,
    /// Waviness w of Gd(n) = Gd(n0) (n/n0)^−w. ISO 8608: 2.
    pub waviness: f64,
    /// Lower end of the generated band (cycles/m). ISO 8608: 0.011 (90 m).
    pub min_frequency_cycles_m: f64,
    /// Upper end of the generated band (cycles/m). ISO 8608: 2.83 (0.35 m).
    pub max_frequency_cycles_m: f64,
    /// Seed of the random phases (rand_chacha's ChaCha8): one seed, one road, on every machine.
    pub seed: u64,
    /// The profile CSV (`distance_m,height_m` or `distance_m,height_mm`); relative
    /// paths are taken from the working directory.
    pub profile_file: FilePath,
    /// Interpolation of a profile: `linear` or `monotone-cubic`.
    pub interpolation: Interpolation,
    /// Height of a bump (negative: a pothole) or of a step. 0.05 m.
    pub height_m: f64,
    /// Length of a bump along the road. 0.5 m.
    pub bump_length_m: f64,
    /// Where the bump or step starts along the road. 5 m.
    pub start_distance_m: f64,
    /// Start frequency f1 of the chirp. 0.5 Hz.
    pub start_frequency_hz: f64,
    /// End frequency f2 of the chirp. 20 Hz.
    pub end_frequency_hz: f64,
    /// Time over which the chirp sweeps from f1 to f2. 60 s.
    pub sweep_duration_s: f64,
    /// `linear` or `log` sweep.
    pub sweep: SweepKind,
    /// How an iso8608 road's two tracks relate: `correlated` (an isotropic
    /// surface, MODEL.md "Two-track roads") or `identical`. A quarter car runs on
    /// the left track, which is the single-track road either way.
    pub tracks: TrackLayout,
    /// Which tracks a bump or a step lies on: `both`, `left` or `right`.
    pub side: RoadSide,
}

impl Default for TerrainParams {
    fn default() -> Self {
        Self {
            kind: TerrainKind::Sine,
            omega_rad_s: 4.0,
            amplitude_m: ft_to_m(0.0416667),
            speed_m_s: 20.0,
            length_m: 2000.0,
            road_class: RoadClass::C,
            gd_n0_m3: 0.0,
            waviness: 2.0,
            min_frequency_cycles_m: 0.011,
            max_frequency_cycles_m: 2.83,
            seed: 1,
            profile_file: FilePath::default(),
            interpolation: Interpolation::Linear,
            height_m: 0.05,
            bump_length_m: 0.5,
            start_distance_m: 5.0,
            start_frequency_hz: 0.5,
            end_frequency_hz: 20.0,
            sweep_duration_s: 60.0,
            sweep: SweepKind::Linear,
            tracks: TrackLayout::Correlated,
            side: RoadSide::Both,
        }
    }
}

impl TerrainParams {
    /// The Gd(n0) in use (m³): the explicit one, else the class's centre.
    pub fn gd_n0_used_m3(&self) -> f64 {
        if self.gd_n0_m3 > 0.0 {
            self.gd_n0_m3
        } else {
            self.road_class.gd_n0_m3()
        }
    }

    /// Whether the input moves along a road at `speed_m_s` (not the sine or chirp in time).
    pub fn is_road(&self) -> bool {
        self.kind.is_road()
    }

    /// How long a ride over this input lasts by itself (s): a chirp its sweep; else
    /// `distance / speed` when a distance is given; else a random road its own
    /// length at the speed. `None`: the run's own duration (`run.duration_s`).
    pub fn ride_duration_s(&self, distance_m: Option<f64>) -> Option<f64> {
        match (self.kind, distance_m) {
            (TerrainKind::Chirp, _) => Some(self.sweep_duration_s),
            (_, Some(d)) => Some(d / self.speed_m_s),
            (TerrainKind::Iso8608, None) => Some(self.length_m / self.speed_m_s),
            (_, None) => None,
        }
    }

    /// What drives the car over `duration_s`, for a summary line: the sine's
    /// frequency, the chirp's sweep, or the road at its speed.
    pub fn describe(&self, duration_s: f64) -> String {
        match self.kind {
            TerrainKind::Sine => format!(
                "driving {:.3} rad/s ({:.3} Hz)",
                self.omega_rad_s,
                self.omega_rad_s / std::f64::consts::TAU
            ),
            TerrainKind::Twist => format!(
                "twisting ±{} m at {:.3} rad/s ({:.3} Hz)",
                self.amplitude_m,
                self.omega_rad_s,
                self.omega_rad_s / std::f64::consts::TAU
            ),
            TerrainKind::Chirp => format!(
                "chirp {} → {} Hz ({}) over {} s",
                self.start_frequency_hz,
                self.end_frequency_hz,
                self.sweep.name(),
                self.sweep_duration_s
            ),
            kind => format!(
                "{} road at {} m/s for {} s ({} m)",
                kind.name(),
                self.speed_m_s,
                duration_s,
                self.speed_m_s * duration_s
            ),
        }
    }

    /// Names every bad relation between the road keys through `bad(key, value,
    /// requirement)` (each key's own sign is on the registry).
    pub(super) fn check(&self, bad: &mut impl FnMut(&'static str, f64, &str)) {
        let (n1, n2) = (self.min_frequency_cycles_m, self.max_frequency_cycles_m);
        if n1.is_finite() && n2.is_finite() && n1 > 0.0 && n2 <= n1 {
            bad(
                "terrain.max_frequency_cycles_m",
                n2,
                &format!(
                    "must be above terrain.min_frequency_cycles_m = {n1} cycles/m (a band n1 < n2)"
                ),
            );
        }
        let (f1, f2) = (self.start_frequency_hz, self.end_frequency_hz);
        if f1.is_finite() && f2.is_finite() && f1 > 0.0 && f2 <= f1 {
            bad(
                "terrain.end_frequency_hz",
                f2,
                &format!("must be above terrain.start_frequency_hz = {f1} Hz (a chirp sweeps up from f1 to f2)"),
            );
        }
    }
}
