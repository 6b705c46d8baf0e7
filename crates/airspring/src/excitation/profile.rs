//! A measured longitudinal profile driven at a speed (MODEL.md "Road inputs").
//!
//! Points `(x_i, z_i)` with `x_i` strictly increasing; between them either
//!
//! - `linear`: straight lines; every point is a kink (the slope jumps), declared
//!   as a breakpoint so the adaptive driver ends a step there;
//! - `monotone-cubic`: the Fritsch–Carlson piecewise cubic (Fritsch & Carlson 1980,
//!   "Monotone piecewise cubic interpolation", SIAM J. Numer. Anal. 17(2)): C¹,
//!   and monotone wherever the data are, so it never overshoots a measured step.
//!
//! Before the first point and after the last the road stays level at their
//! heights (the two ends are breakpoints). Time maps to distance as `x = v t`, and
//! the segment of a time is found against the points' times `x_i / v`, so a
//! breakpoint's side is decided in the same variable as the breakpoint itself.

use std::sync::Arc;

use super::bounds::{MAX_ROAD_HEIGHT_M, MAX_ROAD_SLOPE};
use super::{hermite, RoadInput, Terrain, Track};
use crate::error::TerrainError;
use crate::params::Interpolation;

/// A profile's points, checked.
#[derive(Debug, Clone, PartialEq)]
pub struct Profile {
    distance_m: Vec<f64>,
    height_m: Vec<f64>,
    /// The right track's heights, when the profile has two tracks.
    right_height_m: Option<Vec<f64>>,
}

impl Profile {
    /// The profile of these points (distance strictly increasing, all finite, at least 2).
    pub fn new(distance_m: Vec<f64>, height_m: Vec<f64>) -> Result<Self, TerrainError> {
        let n = distance_m.len().min(height_m.len());
        if n < 2 {
            return Err(TerrainError::TooFewPoints { points: n });
        }
        for i in 0..n {
            for (quantity, value) in [("distance (m)", distance_m[i]), ("height (m)", height_m[i])]
            {
                if !value.is_finite() {
                    return Err(TerrainError::NonFinite {
                        index: i + 1,
                        quantity,
                        value,
                    });
                }
            }
            if i > 0 && distance_m[i] <= distance_m[i - 1] {
                return Err(TerrainError::NotIncreasing {
                    index: i + 1,
                    distance_m: distance_m[i],
                    previous_m: distance_m[i - 1],
                });
            }
            let slope = if i > 0 {
                (height_m[i] - height_m[i - 1]) / (distance_m[i] - distance_m[i - 1])
            } else {
                0.0
            };
            if height_m[i].abs() > MAX_ROAD_HEIGHT_M
                || slope.is_nan()
                || slope.abs() > MAX_ROAD_SLOPE
            {
                return Err(TerrainError::OutOfRange {
                    index: i + 1,
                    height_m: height_m[i],
                    slope,
                    max_height_m: MAX_ROAD_HEIGHT_M,
                    max_slope: MAX_ROAD_SLOPE,
                });
            }
        }
        Ok(Self {
            distance_m: distance_m[..n].to_vec(),
            height_m: height_m[..n].to_vec(),
            right_height_m: None,
        })
    }

    /// A profile of two tracks on the same distances (each checked as [`Self::new`]).
    pub fn two_track(
        distance_m: Vec<f64>,
        left_height_m: Vec<f64>,
        right_height_m: Vec<f64>,
    ) -> Result<Self, TerrainError> {
        let right = Self::new(distance_m.clone(), right_height_m)?;
        let mut p = Self::new(distance_m, left_height_m)?;
        p.right_height_m = Some(right.height_m);
        Ok(p)
    }

    /// Whether the profile has a right track of its own.
    pub fn has_two_tracks(&self) -> bool {
        self.right_height_m.is_some()
    }

    /// The heights of `track` (m): one profile of one track gives both.
    pub fn track_height_m(&self, track: Track) -> &[f64] {
        match (track, &self.right_height_m) {
            (Track::Right, Some(r)) => r,
            _ => &self.height_m,
        }
    }

    /// Distances (m).
    pub fn distance_m(&self) -> &[f64] {
        &self.distance_m
    }

    /// Heights (m); of the left track when the profile has two.
    pub fn height_m(&self) -> &[f64] {
        &self.height_m
    }
}

/// Fritsch–Carlson slopes at the points: three-point averages, zero at local
/// extrema, then limited so that `α² + β² ≤ 9` on every segment.
fn monotone_slopes(x: &[f64], z: &[f64]) -> Vec<f64> {
    let n = x.len();
    let secant: Vec<f64> = (0..n - 1)
        .map(|i| (z[i + 1] - z[i]) / (x[i + 1] - x[i]))
        .collect();
    let mut m = vec![0.0; n];
    m[0] = secant[0];
    m[n - 1] = secant[n - 2];
    for i in 1..n - 1 {
        let (a, b) = (secant[i - 1], secant[i]);
        m[i] = if a * b <= 0.0 { 0.0 } else { 0.5 * (a + b) };
    }
    for i in 0..n - 1 {
        let d = secant[i];
        if d == 0.0 {
            m[i] = 0.0;
            m[i + 1] = 0.0;
            continue;
        }
        let (alpha, beta) = (m[i] / d, m[i + 1] / d);
        let r = alpha * alpha + beta * beta;
        if r > 9.0 {
            let tau = 3.0 / r.sqrt();
            m[i] = tau * alpha * d;
            m[i + 1] = tau * beta * d;
        }
    }
    m
}

/// A profile driven at a constant speed.
#[derive(Debug, Clone, PartialEq)]
pub struct ProfileRoad {
    /// The points' times `x_i / v` (s).
    times_s: Arc<[f64]>,
    /// Heights (m).
    heights_m: Arc<[f64]>,
    /// Slopes dz/dx at the points (monotone cubic only).
    slopes: Arc<[f64]>,
    distances_m: Arc<[f64]>,
    interpolation: Interpolation,
    speed_m_s: f64,
}

impl ProfileRoad {
    /// The profile driven at `speed_m_s` (> 0): its left track (a profile of
    /// one track has only that).
    pub fn new(profile: &Profile, interpolation: Interpolation, speed_m_s: f64) -> Self {
        Self::of_track(profile, Track::Left, interpolation, speed_m_s)
    }

    /// One track of the profile driven at `speed_m_s` (> 0).
    pub fn of_track(
        profile: &Profile,
        track: Track,
        interpolation: Interpolation,
        speed_m_s: f64,
    ) -> Self {
        let x = profile.distance_m();
        let z = profile.track_height_m(track);
        let slopes = match interpolation {
            Interpolation::Linear => Vec::new(),
            Interpolation::MonotoneCubic => monotone_slopes(x, z),
        };
        Self {
            times_s: x.iter().map(|x| x / speed_m_s).collect(),
            heights_m: z.into(),
            slopes: slopes.into(),
            distances_m: x.into(),
            interpolation,
            speed_m_s,
        }
    }

    /// Vehicle speed (m/s).
    pub fn speed_m_s(&self) -> f64 {
        self.speed_m_s
    }

    /// Height and rate on segment `i` (between points i and i+1) at time t.
    #[inline]
    fn on_segment(&self, i: usize, t: f64) -> RoadInput {
        let v = self.speed_m_s;
        let (x0, x1) = (self.distances_m[i], self.distances_m[i + 1]);
        let (z0, z1) = (self.heights_m[i], self.heights_m[i + 1]);
        let h = x1 - x0;
        let x = v * t;
        match self.interpolation {
            Interpolation::Linear => {
                let slope = (z1 - z0) / h;
                RoadInput {
                    z_m: z0 + slope * (x - x0),
                    zdot_m_s: v * slope,
                }
            }
            Interpolation::MonotoneCubic => {
                let s = ((x - x0) / h).clamp(0.0, 1.0);
                let (z, dz) = hermite(s, h, [z0, self.slopes[i]], [z1, self.slopes[i + 1]]);
                RoadInput {
                    z_m: z,
                    zdot_m_s: v * dz,
                }
            }
        }
    }

    /// The input at `t`, from the right (`left = false`) or the left of a point.
    fn at(&self, t: f64, left: bool) -> RoadInput {
        let ts = &self.times_s;
        let n = ts.len();
        // Points strictly before t (left) or at/before t (right).
        let k = if left {
            ts.partition_point(|&p| p < t)
        } else {
            ts.partition_point(|&p| p <= t)
        };
        if k == 0 {
            RoadInput {
                z_m: self.heights_m[0],
                zdot_m_s: 0.0,
            }
        } else if k == n {
            RoadInput {
                z_m: self.heights_m[n - 1],
                zdot_m_s: 0.0,
            }
        } else {
            self.on_segment(k - 1, t)
        }
    }
}

impl Terrain for ProfileRoad {
    #[inline]
    fn road(&self, t_s: f64) -> RoadInput {
        self.at(t_s, false)
    }

    fn road_left(&self, t_s: f64) -> RoadInput {
        self.at(t_s, true)
    }

    fn next_breakpoint_s(&self, t_s: f64) -> Option<f64> {
        let ts = &self.times_s;
        match self.interpolation {
            Interpolation::Linear => ts.get(ts.partition_point(|&p| p <= t_s)).copied(),
            // C¹ inside: only the two ends, where the slope meets the level road.
            Interpolation::MonotoneCubic => {
                [ts[0], ts[ts.len() - 1]].into_iter().find(|&p| p > t_s)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_profile_interpolates_and_declares_its_kinks() {
        let p = Profile::new(vec![0.0, 1.0, 3.0], vec![0.0, 0.1, -0.1]).unwrap();
        let r = ProfileRoad::new(&p, Interpolation::Linear, 2.0);
        let mid = r.road(0.25); // x = 0.5
        assert!((mid.z_m - 0.05).abs() < 1e-15 && (mid.zdot_m_s - 0.2).abs() < 1e-15);
        // At the kink x = 1 (t = 0.5): right slope −0.1/m·2, left +0.1/m·2.
        assert!((r.road(0.5).zdot_m_s + 0.2).abs() < 1e-15);
        assert!((r.road_left(0.5).zdot_m_s - 0.2).abs() < 1e-15);
        assert_eq!(r.next_breakpoint_s(0.1), Some(0.5));
        assert_eq!(r.next_breakpoint_s(0.5), Some(1.5));
        assert_eq!(r.next_breakpoint_s(1.5), None);
        assert_eq!(r.road(10.0).z_m, -0.1);
    }

    #[test]
    fn monotone_cubic_does_not_overshoot_a_step() {
        let p = Profile::new(vec![0.0, 1.0, 2.0, 3.0], vec![0.0, 0.0, 1.0, 1.0]).unwrap();
        let r = ProfileRoad::new(&p, Interpolation::MonotoneCubic, 1.0);
        for k in 0..=300 {
            let z = r.road(k as f64 * 0.01).z_m;
            assert!((0.0..=1.0).contains(&z), "z({}) = {z}", k as f64 * 0.01);
        }
    }

    #[test]
    fn bad_points_are_named() {
        assert!(matches!(
            Profile::new(vec![0.0, 1.0, 1.0], vec![0.0; 3]),
            Err(TerrainError::NotIncreasing { index: 3, .. })
        ));
        assert!(matches!(
            Profile::new(vec![0.0, f64::NAN], vec![0.0; 2]),
            Err(TerrainError::NonFinite { index: 2, .. })
        ));
        assert!(matches!(
            Profile::new(vec![0.0, 1.0], vec![0.0, -1e308]),
            Err(TerrainError::OutOfRange { index: 2, .. })
        ));
        assert!(matches!(
            Profile::new(vec![0.0, 1e-300], vec![0.0, 1.0]),
            Err(TerrainError::OutOfRange { index: 2, .. })
        ));
        assert!(matches!(
            Profile::new(vec![0.0], vec![0.0]),
            Err(TerrainError::TooFewPoints { points: 1 })
        ));
    }
}
