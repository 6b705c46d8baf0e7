//! The modes of a vehicle linearised at its static equilibrium (issue 21; MODEL.md
//! "Vehicle", "Modal analysis"): from the first-order state matrix A (ẋ = A x) the
//! oscillatory eigenvalue pairs λ, −λ̄ give each mode's frequency |λ|/2π and damping
//! ratio −Re λ/|λ|, and the eigenvector's components on the mechanical coordinates
//! give its shape and its name.
//!
//! The eigenvalues are nalgebra's (the real Schur form); nalgebra has no
//! eigenvectors of a non-symmetric matrix, so each is found by inverse iteration on
//! the complex matrix A − λ I, nearly singular at λ (three LU solves of an n × n
//! system, n of some tens for a full car: no dependency beyond nalgebra, and the
//! vector is as accurate as λ is). Real eigenvalues (overdamped motion, the air's
//! first-order flow through an orifice, the zero of the air's conservation) are no
//! vibration modes and are left out.

use std::f64::consts::TAU;

use nalgebra::{Complex, DMatrix, DVector};

use crate::params::{Axle, BodyParams, Coordinate, CornerPosition, Side};
use crate::table::{Cell, Column, ResultTable};

/// One vibration mode.
#[derive(Debug, Clone, PartialEq)]
pub struct Mode {
    /// Its name (see [`name_of`]): `bounce`, `pitch`, `roll`, `warp`, `front wheel
    /// hop`, … (a second mode of the same name gets ` 2`).
    pub name: String,
    /// Damped natural frequency |λ|/2π (Hz).
    pub frequency_hz: f64,
    /// −Re λ/|λ| (1).
    pub damping_ratio: f64,
    /// The eigenvector on each coordinate, in the order given, phase-aligned to its
    /// largest component and real (signs kept), the largest being 1 (m for heave
    /// and wheels, rad for pitch and roll; the largest is found with the angles
    /// scaled to the corners' displacements).
    pub shape: Vec<(Coordinate, f64)>,
}

/// Why the modes cannot be found.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModesError {
    /// A is not square or holds a non-finite number.
    #[error("the state matrix ({rows} × {cols}) is not a square matrix of finite numbers")]
    BadMatrix {
        /// Its rows.
        rows: usize,
        /// Its columns.
        cols: usize,
    },
    /// A coordinate's slot lies outside the state.
    #[error("coordinate {coordinate:?} at state slot {slot}, beyond the state's {n}")]
    BadSlot {
        /// The coordinate.
        coordinate: Coordinate,
        /// Its slot.
        slot: usize,
        /// The state's size.
        n: usize,
    },
    /// The Schur decomposition did not converge.
    #[error("the eigenvalues of the {n} × {n} state matrix did not converge")]
    NoConvergence {
        /// The state's size.
        n: usize,
    },
}

/// An eigenvalue counts as oscillatory when |Im λ| exceeds this fraction of |λ|
/// (below, it is real to round-off).
const OSCILLATORY: f64 = 1e-8;

/// A wheel takes part in a wheel mode when it moves at least this fraction of the
/// largest wheel.
const TAKES_PART: f64 = 0.5;

/// The modes of `a` (n × n), named from the coordinates' position slots, lowest
/// frequency first. `body` scales pitch and roll into the displacements they give
/// at the axles and sides (half the wheelbase, half the front track) so that the
/// dominant coordinate is found in one unit.
pub fn modes(
    a: &DMatrix<f64>,
    coordinates: &[(Coordinate, usize)],
    body: &BodyParams,
) -> Result<Vec<Mode>, ModesError> {
    let n = a.nrows();
    if n != a.ncols() || a.iter().any(|x| !x.is_finite()) {
        return Err(ModesError::BadMatrix {
            rows: n,
            cols: a.ncols(),
        });
    }
    if let Some(&(coordinate, slot)) = coordinates.iter().find(|(_, s)| *s >= n) {
        return Err(ModesError::BadSlot {
            coordinate,
            slot,
            n,
        });
    }
    let schur = a
        .clone()
        .try_schur(1e-14, 100 * n.max(10))
        .ok_or(ModesError::NoConvergence { n })?;
    let mut lambdas: Vec<Complex<f64>> = schur
        .complex_eigenvalues()
        .iter()
        .copied()
        .filter(|l| l.im > OSCILLATORY * l.norm())
        .collect();
    lambdas.sort_by(|x, y| x.norm().total_cmp(&y.norm()));
    let mut out: Vec<Mode> = Vec::new();
    for lambda in lambdas {
        let v = eigenvector(a, lambda);
        let shape = shape_of(&v, coordinates, body);
        let base = name_of(&shape, body);
        let same = out
            .iter()
            .filter(|m| m.name == base || m.name.starts_with(&format!("{base} ")))
            .count();
        let name = if same == 0 {
            base
        } else {
            format!("{base} {}", same + 1)
        };
        out.push(Mode {
            name,
            frequency_hz: lambda.norm() / TAU,
            damping_ratio: -lambda.re / lambda.norm(),
            shape: shape.into_iter().map(|(c, x, _)| (c, x)).collect(),
        });
    }
    Ok(out)
}

/// The eigenvector of `a` at its eigenvalue `lambda`, by inverse iteration.
fn eigenvector(a: &DMatrix<f64>, lambda: Complex<f64>) -> DVector<Complex<f64>> {
    let n = a.nrows();
    let ac = a.map(|x| Complex::new(x, 0.0));
    // Shifted off λ by a relative 1e-10 so that the LU exists; the iteration still
    // converges in a step or two (the other eigenvalues are far in comparison).
    let mut eps = 1e-10;
    loop {
        let shift = lambda * Complex::new(1.0 + eps, eps);
        let m = &ac - DMatrix::<Complex<f64>>::identity(n, n) * shift;
        let lu = m.lu();
        let mut v = DVector::from_fn(n, |i, _| Complex::new(1.0, 0.1 * (i as f64 + 1.0)));
        let mut ok = true;
        for _ in 0..3 {
            match lu.solve(&v) {
                Some(w) if w.iter().all(|c| c.re.is_finite() && c.im.is_finite()) => {
                    let norm = w.norm();
                    if norm == 0.0 {
                        ok = false;
                        break;
                    }
                    v = w / Complex::new(norm, 0.0);
                }
                _ => {
                    ok = false;
                    break;
                }
            }
        }
        if ok || eps > 1e-4 {
            return v;
        }
        eps *= 100.0;
    }
}

/// The length that turns a coordinate into a displacement at the corners (m per
/// unit): 1 for heave and wheels, half the wheelbase for pitch, half the front
/// track for roll.
fn scale(c: Coordinate, body: &BodyParams) -> f64 {
    match c {
        Coordinate::Heave | Coordinate::Wheel(_) => 1.0,
        Coordinate::Pitch => body.wheelbase_m() / 2.0,
        Coordinate::Roll => body.track_front_m / 2.0,
    }
}

/// `(coordinate, shape, scaled shape)`: phase-aligned to the largest scaled
/// component (which becomes 1) and real.
fn shape_of(
    v: &DVector<Complex<f64>>,
    coordinates: &[(Coordinate, usize)],
    body: &BodyParams,
) -> Vec<(Coordinate, f64, f64)> {
    let scaled: Vec<Complex<f64>> = coordinates
        .iter()
        .map(|&(c, s)| v[s] * scale(c, body))
        .collect();
    let Some(big) = scaled
        .iter()
        .copied()
        .max_by(|x, y| x.norm().total_cmp(&y.norm()))
        .filter(|b| b.norm() > 0.0)
    else {
        return coordinates.iter().map(|&(c, _)| (c, 0.0, 0.0)).collect();
    };
    coordinates
        .iter()
        .zip(&scaled)
        .map(|(&(c, _), z)| {
            let x = (z / big).re;
            (c, x / scale(c, body), x)
        })
        .collect()
}

/// The name of a mode from its scaled shape (MODEL.md "Modal analysis"):
/// - the body moves most (heave, pitch or roll, each as the displacement it gives
///   at the corners): `bounce`, `pitch` or `roll` by the largest;
/// - a wheel moves most: the wheels moving at least half as much as the largest
///   take part. Four in the pattern +, −, −, + (front left, front right, rear left,
///   rear right) are `warp`; one is `<corner> wheel hop`; two on one axle are
///   `<axle> wheel hop` in phase and `<axle> wheel tramp` in opposition (a
///   half-roll car's: `wheel hop`, `wheel tramp`); a half-pitch car's two are
///   `wheel hop` in phase, `wheel pitch hop` in opposition; any other set is
///   `wheel hop`.
pub fn name_of(shape: &[(Coordinate, f64, f64)], _body: &BodyParams) -> String {
    let body_part = |c: Coordinate| {
        shape
            .iter()
            .find(|(k, _, _)| *k == c)
            .map_or(0.0, |(_, _, x)| x.abs())
    };
    let wheels: Vec<(CornerPosition, f64)> = shape
        .iter()
        .filter_map(|(c, _, x)| match c {
            Coordinate::Wheel(p) => Some((*p, *x)),
            _ => None,
        })
        .collect();
    let wheel_max = wheels.iter().map(|(_, x)| x.abs()).fold(0.0, f64::max);
    let (h, p, r) = (
        body_part(Coordinate::Heave),
        body_part(Coordinate::Pitch),
        body_part(Coordinate::Roll),
    );
    if h.max(p).max(r) >= wheel_max {
        return if h >= p && h >= r {
            "bounce"
        } else if p >= r {
            "pitch"
        } else {
            "roll"
        }
        .to_string();
    }
    let moving: Vec<(CornerPosition, f64)> = wheels
        .iter()
        .copied()
        .filter(|(_, x)| x.abs() >= TAKES_PART * wheel_max)
        .collect();
    let sign = |c: CornerPosition| {
        moving
            .iter()
            .find(|(p, _)| *p == c)
            .map(|(_, x)| x.signum())
    };
    use CornerPosition::*;
    if moving.len() == 4 {
        if let (Some(fl), Some(fr), Some(rl), Some(rr)) = (
            sign(FrontLeft),
            sign(FrontRight),
            sign(RearLeft),
            sign(RearRight),
        ) {
            if fl == rr && fr == rl && fl != fr {
                return "warp".to_string();
            }
        }
        return "wheel hop".to_string();
    }
    match moving.as_slice() {
        [(c, _)] => format!("{} wheel hop", c.name()),
        [(c1, x1), (c2, x2)] => {
            let in_phase = x1.signum() == x2.signum();
            let same_axle = c1.axle() == c2.axle();
            let across = c1.side() != c2.side() && c1.side() != Side::Centre;
            let what = if in_phase { "hop" } else { "tramp" };
            if same_axle && across {
                match (c1, c1.axle()) {
                    (Left | Right, _) => format!("wheel {what}"),
                    (_, Axle::Front) => format!("front wheel {what}"),
                    (_, Axle::Rear) => format!("rear wheel {what}"),
                }
            } else if matches!(c1, Front | Rear) {
                if in_phase {
                    "wheel hop".to_string()
                } else {
                    "wheel pitch hop".to_string()
                }
            } else {
                "wheel hop".to_string()
            }
        }
        _ => "wheel hop".to_string(),
    }
}

/// The columns of the modes' table.
pub const MODE_COLUMNS: [Column; 3] = [
    Column {
        name: "name",
        unit: "",
        doc: "The mode: bounce, pitch, roll, warp, the wheel hops (MODEL.md \"Modal analysis\").",
    },
    Column {
        name: "frequency_hz",
        unit: "Hz",
        doc: "Damped natural frequency |λ|/2π of the eigenvalue pair.",
    },
    Column {
        name: "damping_ratio",
        unit: "1",
        doc: "Damping ratio −Re λ/|λ|.",
    },
];

/// The modes as a result table (a row a mode), for the CSV and JSON writers.
pub fn mode_table(modes: &[Mode]) -> ResultTable {
    ResultTable {
        columns: MODE_COLUMNS.to_vec(),
        rows: modes
            .iter()
            .map(|m| {
                vec![
                    Cell::Text(m.name.clone()),
                    Cell::Real(m.frequency_hz),
                    Cell::Real(m.damping_ratio),
                ]
            })
            .collect(),
    }
}

#[cfg(test)]
mod tests;
