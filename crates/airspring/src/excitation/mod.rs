//! Road inputs to the tire, behind the [`Terrain`] trait; one file per input
//! (MODEL.md "Road inputs"):
//!
//! - [`SineTerrain`]: the bench's offset cam (the thesis's only input);
//! - [`iso8608`]: a random road of an ISO 8608 class, by harmonic superposition;
//! - [`profile`]: a measured longitudinal profile;
//! - [`bump`]: an isolated half-cosine bump or pothole, and a step;
//! - [`chirp`]: a linear or logarithmic swept sine;
//! - [`FlatTerrain`]: level ground.
//!
//! - [`SineTerrain`] twice, opposite: the `twist` input of two tracks.
//!
//! [`AnyTerrain`] is the registry: the input a parameter set names
//! ([`crate::params::TerrainKind`]), on one track; [`AnyTwoTrack`] the same
//! input on two tracks (MODEL.md "Two-track roads").

pub mod bounds;
pub mod bump;
pub mod chirp;
mod flat;
pub mod iso8608;
pub mod profile;
mod sine;
pub mod two_track;

pub use bump::{BumpRoad, StepRoad};
pub use chirp::ChirpTerrain;
pub use flat::FlatTerrain;
pub use iso8608::{Iso8608Spec, RandomRoad};
pub use profile::{Profile, ProfileRoad};
pub use sine::SineTerrain;
pub use two_track::{AnyTwoTrack, IdenticalTracks, Track, TwoTrackTerrain};

use serde::{Deserialize, Serialize};

use crate::error::TerrainError;
use crate::params::names::{RoadSide, TrackLayout};
use crate::params::{Parameters, TerrainKind};

/// Terrain height and its rate at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct RoadInput {
    /// Terrain height z (m).
    pub z_m: f64,
    /// Terrain rate ż (m/s).
    pub zdot_m_s: f64,
}

/// A terrain profile under the tire. One required method.
pub trait Terrain {
    /// Height and rate at time `t_s` (at a breakpoint: the value just after it).
    fn road(&self, t_s: f64) -> RoadInput;

    /// Height and rate just before `t_s`: differs from [`Self::road`] only at a
    /// breakpoint, where a step ending there must see the side it integrated.
    fn road_left(&self, t_s: f64) -> RoadInput {
        self.road(t_s)
    }

    /// The driving frequency of a periodic input, for laws that depend on it
    /// (the cut-off) and for the transmissibility measurement; `None` for
    /// non-periodic inputs.
    fn driving_frequency_rad_s(&self) -> Option<f64> {
        None
    }

    /// The first time strictly after `t_s` at which the input is not smooth (a
    /// kink of a measured profile, a bump's edge, a step), if any. The adaptive
    /// driver ends a step there and restarts from it, so such a point is met
    /// exactly, as the control law's switches are; the fixed-step drivers step
    /// through it as the thesis program does.
    fn next_breakpoint_s(&self, _t_s: f64) -> Option<f64> {
        None
    }
}

/// The cubic Hermite interpolant on `s ∈ [0, 1]` of a cell of width `h` with end
/// values `z0, z1` and slopes `d0, d1`: the value and its slope d/dx.
#[inline]
pub(crate) fn hermite(s: f64, h: f64, [z0, d0]: [f64; 2], [z1, d1]: [f64; 2]) -> (f64, f64) {
    let s2 = s * s;
    let s3 = s2 * s;
    let z = (2.0 * s3 - 3.0 * s2 + 1.0) * z0
        + (s3 - 2.0 * s2 + s) * h * d0
        + (-2.0 * s3 + 3.0 * s2) * z1
        + (s3 - s2) * h * d1;
    let dz = ((6.0 * s2 - 6.0 * s) * z0
        + (3.0 * s2 - 4.0 * s + 1.0) * h * d0
        + (-6.0 * s2 + 6.0 * s) * z1
        + (3.0 * s2 - 2.0 * s) * h * d1)
        / h;
    (z, dz)
}

/// The terrain a parameter set names.
#[derive(Debug, Clone, PartialEq)]
pub enum AnyTerrain {
    /// See [`SineTerrain`].
    Sine(SineTerrain),
    /// See [`RandomRoad`].
    Iso8608(RandomRoad),
    /// See [`ProfileRoad`].
    Profile(ProfileRoad),
    /// See [`BumpRoad`].
    Bump(BumpRoad),
    /// See [`StepRoad`].
    Step(StepRoad),
    /// See [`ChirpTerrain`].
    Chirp(ChirpTerrain),
    /// See [`FlatTerrain`].
    Flat(FlatTerrain),
}

impl AnyTerrain {
    /// The terrain of a parameter set. A profile needs its points: see
    /// [`Self::with_profile`] (this fails with [`TerrainError::ProfileNotLoaded`]).
    pub fn of(params: &Parameters) -> Result<Self, TerrainError> {
        Self::with_profile(params, None)
    }

    /// The terrain of a parameter set, with the points of its profile if it names
    /// one: the left track of its two-track road ([`AnyTwoTrack`]), the one a
    /// quarter car runs on.
    pub fn with_profile(
        params: &Parameters,
        profile: Option<&Profile>,
    ) -> Result<Self, TerrainError> {
        Self::of_track(params, profile, Track::Left, 0.0)
    }

    /// One track of the road of a parameter set; the right one `track_m` to the
    /// right of the left (only a correlated random road needs the distance).
    fn of_track(
        params: &Parameters,
        profile: Option<&Profile>,
        track: Track,
        track_m: f64,
    ) -> Result<Self, TerrainError> {
        let t = &params.terrain;
        let v = t.speed_m_s;
        // A one-sided bump or step: the other track is level.
        let on_track = match (t.side, track) {
            (RoadSide::Both, _)
            | (RoadSide::Left, Track::Left)
            | (RoadSide::Right, Track::Right) => 1.0,
            _ => 0.0,
        };
        Ok(match t.kind {
            TerrainKind::Sine => AnyTerrain::Sine(SineTerrain {
                amplitude_m: t.amplitude_m,
                omega_rad_s: t.omega_rad_s,
            }),
            TerrainKind::Twist => AnyTerrain::Sine(SineTerrain {
                amplitude_m: match track {
                    Track::Left => t.amplitude_m,
                    Track::Right => -t.amplitude_m,
                },
                omega_rad_s: t.omega_rad_s,
            }),
            TerrainKind::Iso8608 => {
                let spec = Iso8608Spec {
                    gd_n0_m3: t.gd_n0_used_m3(),
                    waviness: t.waviness,
                    band_cycles_m: (t.min_frequency_cycles_m, t.max_frequency_cycles_m),
                    length_m: t.length_m,
                    seed: t.seed,
                };
                AnyTerrain::Iso8608(match (track, t.tracks) {
                    (Track::Right, TrackLayout::Correlated) => {
                        RandomRoad::right_track(spec, track_m, v)
                    }
                    _ => RandomRoad::new(spec, v),
                })
            }
            TerrainKind::Profile => match profile {
                Some(p) => AnyTerrain::Profile(ProfileRoad::of_track(p, track, t.interpolation, v)),
                None => {
                    return Err(TerrainError::ProfileNotLoaded {
                        file: t.profile_file.as_str().to_string(),
                    })
                }
            },
            TerrainKind::Bump => AnyTerrain::Bump(BumpRoad {
                height_m: on_track * t.height_m,
                length_m: t.bump_length_m,
                start_m: t.start_distance_m,
                speed_m_s: v,
            }),
            TerrainKind::Step => AnyTerrain::Step(StepRoad {
                height_m: on_track * t.height_m,
                start_m: t.start_distance_m,
                speed_m_s: v,
            }),
            TerrainKind::Chirp => AnyTerrain::Chirp(ChirpTerrain {
                amplitude_m: t.amplitude_m,
                start_hz: t.start_frequency_hz,
                end_hz: t.end_frequency_hz,
                duration_s: t.sweep_duration_s,
                sweep: t.sweep,
            }),
            TerrainKind::Flat => AnyTerrain::Flat(FlatTerrain),
        })
    }

    /// The vehicle speed of a road driven along its length (`None` for inputs in time).
    pub fn speed_m_s(&self) -> Option<f64> {
        match self {
            AnyTerrain::Iso8608(r) => Some(r.speed_m_s),
            AnyTerrain::Profile(r) => Some(r.speed_m_s()),
            AnyTerrain::Bump(r) => Some(r.speed_m_s),
            AnyTerrain::Step(r) => Some(r.speed_m_s),
            AnyTerrain::Sine(_) | AnyTerrain::Chirp(_) | AnyTerrain::Flat(_) => None,
        }
    }
}

impl AnyTwoTrack {
    /// The two-track road of a parameter set, its tracks `track_m` apart (a
    /// profile road needs its points: see [`Self::with_profile`]).
    pub fn of(params: &Parameters, track_m: f64) -> Result<Self, TerrainError> {
        Self::with_profile(params, None, track_m)
    }

    /// The two-track road of a parameter set, with the points of its profile if it
    /// names one. Its left track is [`AnyTerrain::with_profile`]'s road, bit for
    /// bit. Identical tracks ([`AnyTwoTrack::Identical`]) for the inputs in time,
    /// `tracks = "identical"`, a one-track profile and a bump or step across the
    /// road; two of their own otherwise.
    pub fn with_profile(
        params: &Parameters,
        profile: Option<&Profile>,
        track_m: f64,
    ) -> Result<Self, TerrainError> {
        if !(track_m.is_finite() && (0.0..=two_track::MAX_TRACK_M).contains(&track_m)) {
            return Err(TerrainError::TrackWidth {
                track_m,
                max_m: two_track::MAX_TRACK_M,
            });
        }
        let t = &params.terrain;
        let identical = match t.kind {
            TerrainKind::Sine | TerrainKind::Chirp | TerrainKind::Flat => true,
            TerrainKind::Twist => false,
            TerrainKind::Iso8608 => t.tracks == TrackLayout::Identical,
            TerrainKind::Profile => !profile.is_some_and(Profile::has_two_tracks),
            TerrainKind::Bump | TerrainKind::Step => t.side == RoadSide::Both,
        };
        let left = AnyTerrain::of_track(params, profile, Track::Left, track_m)?;
        Ok(if identical {
            AnyTwoTrack::Identical(IdenticalTracks(left))
        } else {
            AnyTwoTrack::Pair {
                right: AnyTerrain::of_track(params, profile, Track::Right, track_m)?,
                left,
            }
        })
    }
}

macro_rules! each {
    ($self:ident, $t:ident => $e:expr) => {
        match $self {
            AnyTerrain::Sine($t) => $e,
            AnyTerrain::Iso8608($t) => $e,
            AnyTerrain::Profile($t) => $e,
            AnyTerrain::Bump($t) => $e,
            AnyTerrain::Step($t) => $e,
            AnyTerrain::Chirp($t) => $e,
            AnyTerrain::Flat($t) => $e,
        }
    };
}

impl Terrain for AnyTerrain {
    #[inline]
    fn road(&self, t_s: f64) -> RoadInput {
        each!(self, t => t.road(t_s))
    }

    #[inline]
    fn road_left(&self, t_s: f64) -> RoadInput {
        each!(self, t => t.road_left(t_s))
    }

    fn driving_frequency_rad_s(&self) -> Option<f64> {
        each!(self, t => t.driving_frequency_rad_s())
    }

    fn next_breakpoint_s(&self, t_s: f64) -> Option<f64> {
        each!(self, t => t.next_breakpoint_s(t_s))
    }
}
