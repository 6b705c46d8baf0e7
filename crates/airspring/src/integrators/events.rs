//! Locating a sign change of a switching function on a step's dense output.
//!
//! The Illinois variant of regula falsi (Dowell & Jarratt 1971), with a bisection
//! whenever the bracket fails to halve over two iterations, so it converges
//! superlinearly on smooth `g` and never slower than bisection. Sides are told
//! apart by the predicate `g > 0`, so `g = 0` counts as the non-positive side —
//! the same convention the control laws use (law 1 is open at `x_s = 0`).

/// A bracket `[before, after]` around a sign change: `g(before) > 0` equals
/// `g(t_start) > 0`, `g(after) > 0` equals `g(t_end) > 0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bracket {
    /// Last time found on the starting side (s).
    pub before_s: f64,
    /// First time found on the far side (s).
    pub after_s: f64,
}

/// Narrows `[t_lo, t_hi]`, on which `g > 0` differs at the ends (`g_lo`, `g_hi`
/// given), to a bracket no wider than `tol_s`.
pub fn locate_sign_change(
    mut g: impl FnMut(f64) -> f64,
    mut t_lo: f64,
    mut g_lo: f64,
    mut t_hi: f64,
    mut g_hi: f64,
    tol_s: f64,
) -> Bracket {
    debug_assert!((g_lo > 0.0) != (g_hi > 0.0));
    let side_lo = g_lo > 0.0;
    let mut last_side = 0i8;
    let mut width_two_ago = t_hi - t_lo;
    for iter in 0..200 {
        let width = t_hi - t_lo;
        if width <= tol_s {
            break;
        }
        let mut t = if iter % 2 == 1 && width > 0.5 * width_two_ago {
            0.5 * (t_lo + t_hi)
        } else {
            t_hi - g_hi * (t_hi - t_lo) / (g_hi - g_lo)
        };
        if iter % 2 == 1 {
            width_two_ago = width;
        }
        if !(t > t_lo && t < t_hi) {
            t = 0.5 * (t_lo + t_hi);
        }
        if t <= t_lo || t >= t_hi {
            break; // no representable time between them
        }
        let gt = g(t);
        if (gt > 0.0) == side_lo {
            t_lo = t;
            g_lo = gt;
            if last_side == -1 {
                g_hi *= 0.5;
            }
            last_side = -1;
        } else {
            t_hi = t;
            g_hi = gt;
            if last_side == 1 {
                g_lo *= 0.5;
            }
            last_side = 1;
        }
    }
    Bracket {
        before_s: t_lo,
        after_s: t_hi,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_a_root_to_the_tolerance() {
        let root = 0.7390851332151607; // cos t = t
        let b = locate_sign_change(|t| t.cos() - t, 0.0, 1.0, 1.0, 1f64.cos() - 1.0, 1e-13);
        assert!(b.after_s - b.before_s <= 1e-13);
        assert!(
            b.before_s <= root + 1e-15 && b.after_s >= root - 1e-15,
            "{b:?}"
        );
    }

    #[test]
    fn zero_counts_as_non_positive() {
        // g = t on [0, 1]: g(0) = 0 is the non-positive side; the far side starts just after 0.
        let b = locate_sign_change(|t| t, 0.0, 0.0, 1.0, 1.0, 1e-12);
        assert!(b.after_s <= 1e-12, "{b:?}");
    }
}
