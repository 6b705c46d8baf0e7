//! Branches: orbits followed in the driving frequency, their period doublings and
//! folds ([`super`]).

use nalgebra::{DMatrix, DVector};
use serde::Serialize;

use crate::params::Parameters;

use super::floquet::{reduced, unknowns};
use super::shooting::*;

/// The real multipliers of `o`.
fn reals(o: &Orbit) -> impl Iterator<Item = f64> + '_ {
    o.multipliers
        .iter()
        .filter(|m| m.im.abs() <= 1e-9 * m.modulus.max(1e-300))
        .map(|m| m.re)
}

/// The real multiplier nearest `target`, if any is real.
fn nearest_real(o: &Orbit, target: f64) -> Option<f64> {
    reals(o).min_by(|a, b| (a - target).abs().total_cmp(&(b - target).abs()))
}

/// Whether a real multiplier lies past `target` (±1) outwards: below −1 or above +1.
fn beyond(mu: f64, target: f64) -> bool {
    (mu - target) * target.signum() > 0.0
}

/// The real multiplier past `target` outwards nearest it: the one that has crossed.
/// (Nearest `target` alone can pick the wrong one: a complex pair that meets on the
/// negative axis splits into two reals, one through −1 and one staying inside.)
fn nearest_beyond(o: &Orbit, target: f64) -> Option<f64> {
    reals(o)
        .filter(|&m| beyond(m, target))
        .min_by(|a, b| (a - target).abs().total_cmp(&(b - target).abs()))
}

/// `Π (μ_i − target)`, real for a real monodromy matrix: `det(M − target·I)`.
fn test_function(o: &Orbit, target: f64) -> f64 {
    o.multipliers
        .iter()
        .map(|m| num_complex::Complex64::new(m.re - target, m.im))
        .fold(num_complex::Complex64::new(1.0, 0.0), |a, b| a * b)
        .re
}

/// The unit vector (in the residual's scales) along which `M` multiplies by `mu`.
fn eigenvector(o: &Orbit, mu: f64, s: &[f64]) -> Vec<f64> {
    let n = o.monodromy.nrows();
    let idx = unknowns(n, o.air_conserved);
    let a = reduced(&o.monodromy, &idx) - DMatrix::identity(idx.len(), idx.len()) * mu;
    let svd = a.svd(false, true);
    let mut v = vec![0.0; n];
    if let Some(vt) = svd.v_t {
        let (imin, _) =
            svd.singular_values
                .iter()
                .enumerate()
                .fold(
                    (0, f64::INFINITY),
                    |b, (i, &x)| if x < b.1 { (i, x) } else { b },
                );
        let big = idx
            .iter()
            .enumerate()
            .map(|(i, &j)| vt[(imin, i)].abs() / s[j])
            .fold(0.0, f64::max)
            .max(1e-300);
        for (i, &j) in idx.iter().enumerate() {
            v[j] = vt[(imin, i)] / big;
        }
    }
    v
}

/// What a bifurcation is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum BifurcationKind {
    /// A real multiplier through −1: a period-2k orbit branches off.
    PeriodDoubling,
    /// A real multiplier through +1 (or the branch turns back).
    Fold,
}

/// A bifurcation found along a branch.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Bifurcation {
    /// Which.
    pub kind: BifurcationKind,
    /// Where (rad/s): the crossing interpolated linearly in the multiplier between the
    /// two frequencies that bracket it; a fold found by Newton's failure, the last
    /// frequency reached.
    pub omega_rad_s: f64,
    /// The real multiplier past the crossing (at the bracket's far end) or, at a
    /// failed fold, the last one reached.
    pub multiplier: f64,
}

/// A branch of orbits of one period.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Branch {
    /// The orbits' period over the driving period.
    pub period_multiple: u32,
    /// The orbits, in the order followed (increasing frequency).
    pub points: Vec<Orbit>,
}

/// A bifurcation diagram.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct Diagram {
    /// The branches followed: the period-1 branch(es) first, then those switched to.
    pub branches: Vec<Branch>,
    /// Bifurcations, in the order found.
    pub bifurcations: Vec<Bifurcation>,
}

/// A period doubling to switch at: the grid index past it and its orbit.
struct Switch {
    index: usize,
    orbit: Orbit,
    multiplier: f64,
}

/// What every branch is followed over.
struct Follow<'a> {
    p: &'a Parameters,
    omegas: &'a [f64],
    options: &'a ShootingOptions,
    progress: &'a dyn Fn(usize),
}

/// Follows one branch from its first orbit `first`, at grid index `start`, up the
/// grid (or, `backward`, down it: its points then come back in decreasing ω).
fn follow_branch(
    f: &Follow<'_>,
    start: usize,
    first: Orbit,
    backward: bool,
    bifurcations: &mut Vec<Bifurcation>,
) -> (Branch, Vec<Switch>, usize) {
    let (p, omegas, options, progress) = (f.p, f.omegas, f.options, f.progress);
    let k = first.period_multiple;
    let mut points = vec![first];
    let mut switches = Vec::new();
    if !backward {
        progress(start);
    }
    let mut end = start + 1;
    let mut last_i = start;
    let order: Vec<usize> = if backward {
        (0..start).rev().collect()
    } else {
        (start + 1..omegas.len()).collect()
    };
    for i in order {
        let w = omegas[i];
        let last = &points[points.len() - 1];
        let mut guess = last.state;
        if points.len() >= 2 {
            let before = &points[points.len() - 2];
            let r = (w - last.omega_rad_s) / (last.omega_rad_s - before.omega_rad_s);
            for j in 0..last.initial_state.len() {
                guess.0[j] += r * (last.state.0[j] - before.state.0[j]);
            }
        }
        let o = shoot(p, w, k, &guess, options).or_else(|_| shoot(p, w, k, &last.state, options));
        // A period-k branch (k > 1) that has merged into the period-k/2 orbit ends.
        let o = match o {
            Ok(o) if k > 1 && !distinct_from_half(p, &o, options) => break,
            Ok(o) => o,
            Err(_) => {
                // The branch ends: a fold when the real multiplier nearest +1 was
                // moving to it (or, from a branch's first point, lies above 1/2).
                let b = nearest_real(last, 1.0);
                let a = (points.len() >= 2)
                    .then(|| nearest_real(&points[points.len() - 2], 1.0))
                    .flatten();
                let turning = match (a, b) {
                    (Some(a), Some(b)) => b > 0.0 && (b - 1.0).abs() < (a - 1.0).abs(),
                    (None, Some(b)) => points.len() == 1 && b > 0.5,
                    _ => false,
                };
                if let (true, Some(b)) = (turning, b) {
                    bifurcations.push(Bifurcation {
                        kind: BifurcationKind::Fold,
                        omega_rad_s: last.omega_rad_s,
                        multiplier: b,
                    });
                }
                break;
            }
        };
        // The test functions det(M + I) and det(M − I): a real multiplier through
        // −1 or +1 changes their sign (a complex pair contributes |μ ∓ 1|² > 0).
        for (kind, target) in [
            (BifurcationKind::PeriodDoubling, -1.0),
            (BifurcationKind::Fold, 1.0),
        ] {
            let (a, b) = (test_function(last, target), test_function(&o, target));
            if a * b < 0.0 {
                let s = a / (a - b);
                let count = |x: &Orbit| reals(x).filter(|&m| beyond(m, target)).count();
                let outward = count(&o) > count(last);
                let mu = if outward {
                    nearest_beyond(&o, target)
                } else {
                    nearest_real(&o, target)
                }
                .unwrap_or(target);
                bifurcations.push(Bifurcation {
                    kind,
                    omega_rad_s: last.omega_rad_s + s * (w - last.omega_rad_s),
                    multiplier: mu,
                });
                if kind == BifurcationKind::PeriodDoubling && outward {
                    switches.push(Switch {
                        index: i,
                        orbit: o.clone(),
                        multiplier: mu,
                    });
                } else if kind == BifurcationKind::PeriodDoubling && !points.is_empty() {
                    // Crossing back inside: the doubled branch is on the near side.
                    if let Some(m) = nearest_beyond(last, target) {
                        switches.push(Switch {
                            index: last_i,
                            orbit: last.clone(),
                            multiplier: m,
                        });
                    }
                }
            }
        }
        points.push(o);
        if !backward {
            progress(i);
        }
        end = i + 1;
        last_i = i;
    }
    (
        Branch {
            period_multiple: k,
            points,
        },
        switches,
        end,
    )
}

/// Whether a period-k orbit (k even) is not the period-k/2 orbit run twice:
/// `Φ_{kT/2}(x₀) ≠ x₀` by more than a thousand Newton tolerances.
fn distinct_from_half(p: &Parameters, o: &Orbit, options: &ShootingOptions) -> bool {
    if o.period_multiple % 2 != 0 {
        return true;
    }
    let Ok(pw) = at_frequency(p, o.omega_rad_s) else {
        return false;
    };
    let n = o.initial_state.len();
    let s = scales(&pw, n);
    let half = o.period_s / 2.0;
    map(&pw, &o.state, half, options, false).is_ok_and(|f| {
        let d = DVector::from_fn(n, |j, _| f.state.0[j] - o.state.0[j]);
        residual(&d, &o.state, &s) > 1e3 * options.tolerance
    })
}

/// The doubled orbit at a period doubling: shot with `2kT` from the orbit displaced
/// along the −1 eigenvector, else from a run from rest that settles on period `2k`.
fn doubled(p: &Parameters, sw: &Switch, options: &ShootingOptions) -> Option<Orbit> {
    let k2 = 2 * sw.orbit.period_multiple;
    if k2 > MAX_PERIOD_MULTIPLE {
        return None;
    }
    let w = sw.orbit.omega_rad_s;
    let pw = at_frequency(p, w).ok()?;
    let n = sw.orbit.initial_state.len();
    let s = scales(&pw, n);
    let v = eigenvector(&sw.orbit, sw.multiplier, &s);
    let distinct = |o: &Orbit| distinct_from_half(&pw, o, options);
    for delta in [0.05, 0.2, 0.5] {
        for sign in [1.0, -1.0] {
            let mut x = sw.orbit.state;
            for j in 0..n {
                x.0[j] += sign * delta * v[j] * s[j];
            }
            if let Ok(o) = shoot(&pw, w, k2, &x, options) {
                if distinct(&o) {
                    return Some(o);
                }
            }
        }
    }
    let (x, _) = settle(&pw, w).ok()?;
    shoot(&pw, w, k2, &x, options).ok().filter(distinct)
}

/// Follows the periodic orbit of `params` over `omegas_rad_s` (increasing), from a
/// run from rest at the first frequency; switches at each period doubling to the
/// doubled branch and follows it on. `progress` gets the grid index of each orbit found.
pub fn follow_orbits(
    params: &Parameters,
    omegas_rad_s: &[f64],
    options: &ShootingOptions,
    progress: &dyn Fn(usize),
) -> Result<Diagram, OrbitError> {
    let mut diagram = Diagram::default();
    let follow = Follow {
        p: params,
        omegas: omegas_rad_s,
        options,
        progress,
    };
    let Some(&w0) = omegas_rad_s.first() else {
        return Ok(diagram);
    };
    // An orbit's transmissibility is measured as a sweep's: a moving terrain, a
    // whole period in the settling run.
    let at_w0 = at_frequency(params, w0)?;
    crate::analysis::sweep::check_band(&at_w0, omegas_rad_s).map_err(|(_, e)| e)?;
    let (x0, _) = settle(params, w0)?;
    let mut start = 0;
    let mut first = shoot(params, w0, 1, &x0, options)?;
    let mut pending: Vec<Switch> = Vec::new();
    loop {
        // A branch picked up after a break is followed down the grid too, to the
        // fold where it turns back (the jump of a sweep coming down).
        let mut below = if start > 0 {
            let (b, s, _) = follow_branch(
                &follow,
                start,
                first.clone(),
                true,
                &mut diagram.bifurcations,
            );
            pending.extend(s);
            b.points
        } else {
            Vec::new()
        };
        let (mut branch, switches, end) =
            follow_branch(&follow, start, first, false, &mut diagram.bifurcations);
        if below.len() > 1 {
            below.reverse();
            below.pop();
            below.append(&mut branch.points);
            branch.points = below;
        }
        diagram.branches.push(branch);
        pending.extend(switches);
        // The period-1 branch broke off: pick it up again from a run from rest.
        let next = (end..omegas_rad_s.len()).find_map(|i| {
            let w = omegas_rad_s[i];
            let (x, _) = settle(params, w).ok()?;
            shoot(params, w, 1, &x, options).ok().map(|o| (i, o))
        });
        match next {
            Some((i, o)) => {
                start = i;
                first = o;
            }
            None => break,
        }
    }
    while let Some(sw) = pending.pop() {
        if let Some(o) = doubled(params, &sw, options) {
            let (branch, more, _) =
                follow_branch(&follow, sw.index, o, false, &mut diagram.bifurcations);
            diagram.branches.push(branch);
            pending.extend(more);
        }
    }
    Ok(diagram)
}
