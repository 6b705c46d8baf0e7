//! The driving frequencies of a sweep ([`FrequencyGrid`]) and what a sweep
//! refuses or fails with ([`SweepError`]); re-exported by [`super::sweep`].

use std::fmt;

use serde::Serialize;

use crate::error::InvalidParameters;
use crate::limits::MAX_GRID_POINTS;

/// How the grid's points are spaced.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Spacing {
    /// Evenly in ω.
    Linear,
    /// Evenly in ln ω.
    Log,
}

/// Which value of a grid is bad.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GridField {
    /// The lowest driving frequency.
    From,
    /// The highest driving frequency.
    To,
    /// The number of points.
    Points,
}

impl fmt::Display for GridField {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            GridField::From => "from_rad_s",
            GridField::To => "to_rad_s",
            GridField::Points => "points",
        })
    }
}

/// A grid of driving frequencies (rad/s).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FrequencyGrid {
    /// Lowest driving frequency (rad/s).
    pub from_rad_s: f64,
    /// Highest driving frequency (rad/s).
    pub to_rad_s: f64,
    /// Number of points, both ends included.
    pub points: usize,
    /// Linear or logarithmic.
    pub spacing: Spacing,
}

impl FrequencyGrid {
    /// A validated grid: `0 < from`, both finite; `to > from` with `points ≥ 2`,
    /// or `to = from` with `points = 1`.
    pub fn new(
        from_rad_s: f64,
        to_rad_s: f64,
        points: usize,
        spacing: Spacing,
    ) -> Result<Self, SweepError> {
        let bad = |field, value: f64, requirement: &str| SweepError::Grid {
            field,
            value,
            requirement: requirement.to_string(),
        };
        if !(from_rad_s.is_finite() && from_rad_s > 0.0) {
            return Err(bad(
                GridField::From,
                from_rad_s,
                "the lowest driving frequency must be a number > 0 (rad/s)",
            ));
        }
        if !to_rad_s.is_finite() || to_rad_s < from_rad_s {
            return Err(bad(
                GridField::To,
                to_rad_s,
                &format!("the highest driving frequency must be a number ≥ the lowest, {from_rad_s} rad/s"),
            ));
        }
        if points == 0 {
            return Err(bad(
                GridField::Points,
                0.0,
                "a sweep needs at least 1 point",
            ));
        }
        if points > MAX_GRID_POINTS {
            return Err(bad(
                GridField::Points,
                points as f64,
                &format!("at most {MAX_GRID_POINTS} points a curve"),
            ));
        }
        if points == 1 && to_rad_s != from_rad_s {
            return Err(bad(
                GridField::Points,
                1.0,
                "one point needs the lowest and highest frequencies equal; give at least 2 points",
            ));
        }
        if points > 1 && to_rad_s == from_rad_s {
            return Err(bad(
                GridField::To,
                to_rad_s,
                &format!("{points} points need a highest frequency above the lowest"),
            ));
        }
        Ok(Self {
            from_rad_s,
            to_rad_s,
            points,
            spacing,
        })
    }

    /// The driving frequencies (rad/s), increasing; the ends are exactly `from` and `to`.
    pub fn omegas_rad_s(&self) -> Vec<f64> {
        let n = self.points;
        if n == 1 {
            return vec![self.from_rad_s];
        }
        let (a, b) = (self.from_rad_s, self.to_rad_s);
        (0..n)
            .map(|i| {
                if i == n - 1 {
                    return b;
                }
                let s = i as f64 / (n - 1) as f64;
                match self.spacing {
                    Spacing::Linear => a + (b - a) * s,
                    Spacing::Log => a * (b / a).powf(s),
                }
            })
            .collect()
    }
}

/// A sweep that cannot run.
#[derive(Debug, thiserror::Error)]
pub enum SweepError {
    /// A bad grid value.
    #[error("{field} = {value}: {requirement}")]
    Grid {
        /// Which value.
        field: GridField,
        /// What it was.
        value: f64,
        /// What it must be.
        requirement: String,
    },
    /// Nothing to sweep.
    #[error("no configuration to sweep")]
    NoConfiguration,
    /// A configuration given twice.
    #[error("configuration `{configuration}` is given twice: each configuration is one curve")]
    Duplicate {
        /// The configuration's label.
        configuration: String,
    },
    /// A base whose road is not the sine: a transmissibility is the steady response
    /// to a sine, which any other input has none of.
    #[error(
        "terrain.kind = {kind}: a transmissibility needs the sine drive (terrain.kind = \"sine\")"
    )]
    NotSine {
        /// The road's name.
        kind: &'static str,
    },
    /// A continuation (warm start) that cannot be.
    #[error(transparent)]
    WarmStart(#[from] crate::error::WarmStartError),
    /// A configuration's parameters are invalid.
    #[error("configuration `{configuration}`: {error}")]
    Parameters {
        /// The configuration's label.
        configuration: String,
        /// What validation found.
        error: InvalidParameters,
    },
    /// A point's parameters cannot be run or measured.
    #[error("configuration `{configuration}` at ω = {omega_rad_s} rad/s: {error}")]
    Point {
        /// The configuration's label.
        configuration: String,
        /// The driving frequency of the point (rad/s).
        omega_rad_s: f64,
        /// What validation found.
        error: InvalidParameters,
    },
    /// A run failed.
    #[error("configuration `{configuration}` at ω = {omega_rad_s} rad/s: {error}")]
    Run {
        /// The configuration's label.
        configuration: String,
        /// The driving frequency of the failed run (rad/s).
        omega_rad_s: f64,
        /// Why it failed.
        error: Box<crate::Error>,
    },
    /// The caller's stop check said stop: the runs not begun were skipped.
    #[error("the sweep was stopped")]
    Stopped,
}
