//! Roads with two tracks (issue 21; MODEL.md "Two-track roads"): the left and the
//! right wheels' paths, `track_front_m` apart. The rear wheels run on the same
//! tracks as the fronts, later by wheelbase/speed: the vehicle asks for the rear's
//! input at `t − L/v`, so a two-track road only knows its two tracks in time.
//!
//! Any single-track [`Terrain`] is a two-track road with both tracks the same
//! ([`IdenticalTracks`]): a symmetric car on it sees no roll input.

use super::{AnyTerrain, RoadInput, Terrain};
use crate::params::Side;

/// Which track.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Track {
    /// The left wheels' track.
    Left,
    /// The right wheels' track.
    Right,
}

impl Track {
    /// The track a corner on `side` runs on (a centre-line corner: the left, which a
    /// single-track road makes the same as the right).
    pub fn of_side(side: Side) -> Self {
        match side {
            Side::Right => Track::Right,
            Side::Left | Side::Centre => Track::Left,
        }
    }
}

/// A road of two tracks. One required method.
pub trait TwoTrackTerrain {
    /// Height and rate of `track` at time `t_s` (at a breakpoint: just after it).
    fn track(&self, track: Track, t_s: f64) -> RoadInput;

    /// Height and rate of `track` just before `t_s` (differs from [`Self::track`]
    /// only at a breakpoint).
    fn track_left_limit(&self, track: Track, t_s: f64) -> RoadInput {
        self.track(track, t_s)
    }

    /// The driving frequency of a periodic input (both tracks), if any.
    fn driving_frequency_rad_s(&self) -> Option<f64> {
        None
    }

    /// The first time strictly after `t_s` at which either track is not smooth.
    fn next_breakpoint_s(&self, _t_s: f64) -> Option<f64> {
        None
    }
}

/// A single-track road on both tracks.
#[derive(Debug, Clone)]
pub struct IdenticalTracks<T>(pub T);

impl<T: Terrain> TwoTrackTerrain for IdenticalTracks<T> {
    #[inline]
    fn track(&self, _track: Track, t_s: f64) -> RoadInput {
        self.0.road(t_s)
    }

    #[inline]
    fn track_left_limit(&self, _track: Track, t_s: f64) -> RoadInput {
        self.0.road_left(t_s)
    }

    fn driving_frequency_rad_s(&self) -> Option<f64> {
        self.0.driving_frequency_rad_s()
    }

    fn next_breakpoint_s(&self, t_s: f64) -> Option<f64> {
        self.0.next_breakpoint_s(t_s)
    }
}

/// The widest distance between two tracks (m): a wide truck's is some 2.5 m.
pub const MAX_TRACK_M: f64 = 10.0;

/// The two-track road a parameter set names (built by `AnyTwoTrack::of`, beside
/// [`super::AnyTerrain`]).
#[derive(Debug, Clone)]
pub enum AnyTwoTrack {
    /// One road on both tracks.
    Identical(IdenticalTracks<AnyTerrain>),
    /// Two tracks of their own.
    Pair {
        /// The left track: the single-track road of the same parameters.
        left: AnyTerrain,
        /// The right track.
        right: AnyTerrain,
    },
}

impl AnyTwoTrack {
    /// Whether both tracks are the same road.
    pub fn is_identical(&self) -> bool {
        matches!(self, AnyTwoTrack::Identical(_))
    }

    /// The road of `track`, as a single-track terrain.
    pub fn road_of(&self, track: Track) -> &AnyTerrain {
        match (self, track) {
            (AnyTwoTrack::Identical(t), _) => &t.0,
            (AnyTwoTrack::Pair { left, .. }, Track::Left) => left,
            (AnyTwoTrack::Pair { right, .. }, Track::Right) => right,
        }
    }

    /// The vehicle speed of a road driven along its length (`None` for inputs in time).
    pub fn speed_m_s(&self) -> Option<f64> {
        self.road_of(Track::Left).speed_m_s()
    }
}

impl TwoTrackTerrain for AnyTwoTrack {
    #[inline]
    fn track(&self, track: Track, t_s: f64) -> RoadInput {
        self.road_of(track).road(t_s)
    }

    #[inline]
    fn track_left_limit(&self, track: Track, t_s: f64) -> RoadInput {
        self.road_of(track).road_left(t_s)
    }

    fn driving_frequency_rad_s(&self) -> Option<f64> {
        self.road_of(Track::Left).driving_frequency_rad_s()
    }

    fn next_breakpoint_s(&self, t_s: f64) -> Option<f64> {
        let left = self.road_of(Track::Left).next_breakpoint_s(t_s);
        match self {
            AnyTwoTrack::Identical(_) => left,
            AnyTwoTrack::Pair { right, .. } => match (left, right.next_breakpoint_s(t_s)) {
                (Some(a), Some(b)) => Some(a.min(b)),
                (a, b) => a.or(b),
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::excitation::SineTerrain;

    #[test]
    fn a_single_track_road_gives_both_tracks_the_same_input() {
        let road = IdenticalTracks(SineTerrain {
            amplitude_m: 0.01,
            omega_rad_s: 10.0,
        });
        for t in [0.0, 0.1, 0.37] {
            assert_eq!(road.track(Track::Left, t), road.track(Track::Right, t));
            assert_eq!(road.track(Track::Left, t), road.0.road(t));
        }
        assert_eq!(road.driving_frequency_rad_s(), Some(10.0));
    }
}
