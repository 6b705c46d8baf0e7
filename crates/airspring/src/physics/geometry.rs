//! The spring's geometry (MODEL.md "Spring characteristics"): its volume and
//! effective area against height, the thesis's linear law or a table.

use super::air_spring::AirSpring;
use super::spring_table::Pchip;
use crate::params::Parameters;

/// Volume and effective area at one height, with their slopes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shape {
    /// V (m³).
    pub volume_m3: f64,
    /// dV/dh (m²); 0 outside the stroke.
    pub volume_slope_m2: f64,
    /// A_eff (m²): force = gauge pressure × A_eff.
    pub area_m2: f64,
    /// dA_eff/dh (m): the stiffness term P dA/dh.
    pub area_slope_m: f64,
}

/// A spring geometry. One required method.
pub trait SpringGeometry {
    /// The shape at height `h` (m).
    fn shape(&self, height_m: f64) -> Shape;
}

/// The thesis's law or a table, chosen once.
#[derive(Debug, Clone, Copy, PartialEq)]
// Built once per run and read in place; boxing the table would cost `Copy`.
#[allow(clippy::large_enum_variant)]
pub enum Geometry {
    /// `V = slope · clamp(h) + intercept`, `A_eff = π d_p²/4` ([`AirSpring`]).
    Linear(AirSpring),
    /// Monotone cubics through a table of V(h) and A_eff(h), held beyond its ends.
    Table {
        /// V(h).
        volume: Pchip,
        /// A_eff(h).
        area: Pchip,
        /// The table's first and last heights: its stroke (m).
        stroke_m: (f64, f64),
    },
}

impl Geometry {
    /// The geometry a parameter set names: its `spring_table` if it has one.
    pub fn of(p: &Parameters) -> Self {
        let t = &p.spring_table;
        if t.is_empty() {
            Geometry::Linear(AirSpring::new(p))
        } else {
            Geometry::Table {
                volume: Pchip::new(t.heights(), t.volumes()),
                area: Pchip::new(t.heights(), t.areas()),
                stroke_m: (t.heights()[0], t.heights()[t.len() - 1]),
            }
        }
    }

    /// The stroke the geometry holds (m).
    pub fn stroke_m(&self) -> (f64, f64) {
        match self {
            Geometry::Linear(s) => (s.stroke_min_m, s.stroke_max_m),
            Geometry::Table { stroke_m, .. } => *stroke_m,
        }
    }

    /// Whether a height lies outside the stroke.
    #[inline]
    pub fn outside_stroke(&self, height_m: f64) -> bool {
        let (lo, hi) = self.stroke_m();
        height_m < lo || height_m > hi
    }
}

impl SpringGeometry for Geometry {
    #[inline]
    fn shape(&self, h: f64) -> Shape {
        match self {
            Geometry::Linear(s) => Shape {
                volume_m3: s.volume_m3(h),
                volume_slope_m2: if s.outside_stroke(h) { 0.0 } else { s.slope_m2 },
                area_m2: s.piston_area_m2,
                area_slope_m: 0.0,
            },
            Geometry::Table { volume, area, .. } => {
                let (v, dv) = volume.at(h);
                let (a, da) = area.at(h);
                Shape {
                    volume_m3: v,
                    volume_slope_m2: dv,
                    area_m2: a,
                    area_slope_m: da,
                }
            }
        }
    }
}
