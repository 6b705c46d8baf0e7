//! The axes of the plots: the data's extent, log ticks and their labels.

use super::*;

pub(super) fn finite(points: &[(f64, f64)]) -> impl Iterator<Item = (f64, f64)> + Clone + '_ {
    points
        .iter()
        .copied()
        .filter(|(x, y)| x.is_finite() && y.is_finite())
}

pub(super) fn extent(series: &[Series], positive_x: bool) -> Option<((f64, f64), (f64, f64))> {
    let mut xs = (f64::INFINITY, f64::NEG_INFINITY);
    let mut ys = (f64::INFINITY, f64::NEG_INFINITY);
    for s in series {
        for (x, y) in finite(&s.points) {
            if positive_x && x <= 0.0 {
                continue;
            }
            xs = (xs.0.min(x), xs.1.max(x));
            ys = (ys.0.min(y), ys.1.max(y));
        }
    }
    (xs.0 <= xs.1).then_some((xs, ys))
}

/// Tick marks of a log axis: both ends of the range (labelled, so the reader sees
/// where the data start and stop), and 1, 2, 3 and 5 per decade within it except
/// those within 0.06 decades (15%) of an end, whose labels would collide with it.
/// A range with fewer than two such ticks inside gets geometric steps instead.
pub(super) fn log_ticks(lo: f64, hi: f64) -> Vec<f64> {
    const CLEARANCE_DECADES: f64 = 0.06;
    let mut inner = Vec::new();
    let mut decade = 10f64.powf(lo.log10().floor());
    while decade <= hi {
        for m in [1.0, 2.0, 3.0, 5.0] {
            let v = m * decade;
            if (v / lo).log10() > CLEARANCE_DECADES && (hi / v).log10() > CLEARANCE_DECADES {
                inner.push(v);
            }
        }
        decade *= 10.0;
    }
    if inner.len() < 2 {
        inner = (1..4)
            .map(|k| lo * (hi / lo).powf(k as f64 / 4.0))
            .collect();
    }
    let mut ticks = vec![lo];
    ticks.extend(inner);
    ticks.push(hi);
    ticks
}

/// A number with `digits` significant digits, in its shortest form (`50`, `0.318`).
pub(super) fn significant(v: f64, digits: usize) -> f64 {
    format!("{:.*e}", digits.saturating_sub(1), v)
        .parse()
        .unwrap_or(v)
}

/// Labels for ticks: each with the fewest significant digits (at most 4) that
/// give it to 0.1%, and more for all if two labels would read the same.
pub(super) fn tick_labels(ticks: &[f64]) -> Vec<String> {
    let digits_for = |v: f64| {
        (1..=4)
            .find(|&d| (significant(v, d) - v).abs() <= 1e-3 * v.abs())
            .unwrap_or(4)
    };
    let mut extra = 0;
    loop {
        let labels: Vec<String> = ticks
            .iter()
            .map(|&v| plain(significant(v, digits_for(v) + extra)))
            .collect();
        let distinct = labels.windows(2).all(|w| w[0] != w[1]);
        if distinct || extra >= 6 {
            return labels;
        }
        extra += 1;
    }
}

/// A tick value of a linear axis in its shortest form: `0`, `0.5`, `1`, `50`,
/// never `50.0`; rounding noise (`0.6000000000000001`) removed.
pub(crate) fn plain(v: f64) -> String {
    if v.abs() < 1e-12 {
        return "0".to_string();
    }
    format!("{}", significant(v, 10))
}

/// The label of a key point of the log axis: the label of the nearest tick.
pub(super) fn label_of(ticks: &[f64], labels: &[String], v: f64) -> String {
    ticks
        .iter()
        .zip(labels)
        .min_by(|a, b| (a.0 / v).ln().abs().total_cmp(&(b.0 / v).ln().abs()))
        .map_or_else(|| plain(v), |(_, l)| l.clone())
}
