//! An isolated half-cosine bump or pothole, and a step, at a speed (MODEL.md
//! "Road inputs"): the classic transient tests.
//!
//! Bump of height h (negative: a pothole) and length ℓ starting at x0:
//!
//! ```text
//! z(x) = h/2 · (1 − cos(2π (x − x0)/ℓ))   for x0 ≤ x ≤ x0 + ℓ,   0 elsewhere
//! ```
//!
//! (one period of a cosine lifted by half its height; its slope is 0 at both edges,
//! its curvature jumps there, so both edges are breakpoints). Step of height h at
//! x0: `z = h` for `x ≥ x0`, else 0; the rate is 0 on both sides (an ideal step is
//! a jump in z: the point-contact tire meets it as a jump of its spring force,
//! and the tire damper's impulse `c_t h δ(t)` is left out — a real tire envelops
//! the edge). Sides are decided in time, against the edges' times `x / v`.

use std::f64::consts::{PI, TAU};

use super::{RoadInput, Terrain};

/// A half-cosine bump (or pothole) driven at a speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BumpRoad {
    /// Height h (m); negative for a pothole.
    pub height_m: f64,
    /// Length ℓ along the road (m).
    pub length_m: f64,
    /// Where it starts, x0 (m).
    pub start_m: f64,
    /// Vehicle speed (m/s).
    pub speed_m_s: f64,
}

impl BumpRoad {
    fn edges_s(&self) -> (f64, f64) {
        (
            self.start_m / self.speed_m_s,
            (self.start_m + self.length_m) / self.speed_m_s,
        )
    }

    fn at(&self, t: f64, left: bool) -> RoadInput {
        let (t0, t1) = self.edges_s();
        let inside = if left {
            t > t0 && t <= t1
        } else {
            t >= t0 && t < t1
        };
        if !inside {
            return RoadInput::default();
        }
        let v = self.speed_m_s;
        let phase = TAU * (v * t - self.start_m) / self.length_m;
        let (s, c) = phase.sin_cos();
        RoadInput {
            z_m: 0.5 * self.height_m * (1.0 - c),
            zdot_m_s: v * self.height_m * PI / self.length_m * s,
        }
    }
}

impl Terrain for BumpRoad {
    #[inline]
    fn road(&self, t_s: f64) -> RoadInput {
        self.at(t_s, false)
    }

    fn road_left(&self, t_s: f64) -> RoadInput {
        self.at(t_s, true)
    }

    fn next_breakpoint_s(&self, t_s: f64) -> Option<f64> {
        let (t0, t1) = self.edges_s();
        [t0, t1].into_iter().find(|&e| e > t_s)
    }
}

/// A step of the road at a speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepRoad {
    /// Height h (m); negative for a step down.
    pub height_m: f64,
    /// Where it is, x0 (m).
    pub start_m: f64,
    /// Vehicle speed (m/s).
    pub speed_m_s: f64,
}

impl StepRoad {
    fn at(&self, t: f64, left: bool) -> RoadInput {
        let te = self.start_m / self.speed_m_s;
        let up = if left { t > te } else { t >= te };
        RoadInput {
            z_m: if up { self.height_m } else { 0.0 },
            zdot_m_s: 0.0,
        }
    }
}

impl Terrain for StepRoad {
    #[inline]
    fn road(&self, t_s: f64) -> RoadInput {
        self.at(t_s, false)
    }

    fn road_left(&self, t_s: f64) -> RoadInput {
        self.at(t_s, true)
    }

    fn next_breakpoint_s(&self, t_s: f64) -> Option<f64> {
        let te = self.start_m / self.speed_m_s;
        (te > t_s).then_some(te)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bump_has_its_height_in_the_middle_and_flat_edges() {
        let b = BumpRoad {
            height_m: 0.05,
            length_m: 0.5,
            start_m: 1.0,
            speed_m_s: 10.0,
        };
        assert_eq!(b.road(0.0), RoadInput::default());
        let top = b.road(0.125); // x = 1.25
        assert!((top.z_m - 0.05).abs() < 1e-15 && top.zdot_m_s.abs() < 1e-12);
        assert_eq!(b.next_breakpoint_s(0.0), Some(0.1));
        assert_eq!(b.next_breakpoint_s(0.1), Some(0.15));
        assert_eq!(b.next_breakpoint_s(0.15), None);
    }

    #[test]
    fn step_is_up_from_its_edge_on() {
        let s = StepRoad {
            height_m: 0.02,
            start_m: 2.0,
            speed_m_s: 4.0,
        };
        assert_eq!(s.road(0.5).z_m, 0.02);
        assert_eq!(s.road_left(0.5).z_m, 0.0);
        assert_eq!(s.road(0.49).z_m, 0.0);
    }
}
