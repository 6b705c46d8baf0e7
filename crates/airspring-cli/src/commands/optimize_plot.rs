//! The plots of `airspring optimize`: the objective against each varied parameter
//! (every evaluated design; the best, the flat range, the robust best and the
//! jumps of the objective marked), and the front of a
//! Pareto study. PNG or SVG by extension, text in the embedded font of [`crate::plot`].

use airspring::analysis::optimize::{OptimizeProblem, OptimizeResult, ParetoResult};
use airspring::params::Metric;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::output::Output;
use crate::plot::render;

const FAMILY: &str = "sans-serif";
const FEASIBLE: RGBColor = RGBColor(31, 119, 180);
const INFEASIBLE: RGBColor = RGBColor(170, 170, 170);
const BEST: RGBColor = RGBColor(214, 39, 40);
const FLAT: RGBColor = RGBColor(255, 221, 170);
const ROBUST: RGBColor = RGBColor(44, 160, 44);
const JUMP: RGBColor = RGBColor(148, 103, 189);

fn err<E: std::fmt::Display>(e: E) -> anyhow::Error {
    anyhow::anyhow!("plotting: {e}")
}

type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// The axes, their descriptions and the light grid.
fn mesh<'a, DB: DrawingBackend + 'a>(
    chart: &mut Chart<'a, DB>,
    x: &str,
    y: &str,
) -> anyhow::Result<()> {
    chart
        .configure_mesh()
        .x_desc(x)
        .y_desc(y)
        .axis_desc_style((FAMILY, 20))
        .label_style((FAMILY, 16))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(err)
}

/// The legend, upper right.
fn legend<'a, DB: DrawingBackend + 'a>(chart: &mut Chart<'a, DB>) -> anyhow::Result<()> {
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .label_font((FAMILY, 17))
        .draw()
        .map_err(err)
}

/// A metric's axis title with its unit.
fn metric_axis(m: Metric) -> String {
    let unit = match m {
        Metric::MeanTransmissibility | Metric::MaxTransmissibility => "x_s/x_t, 1",
        Metric::WkTransmissibility => "Wk-weighted x_s/x_t, 1",
        Metric::WkRms => "m/s²",
        Metric::Vdv => "m/s^1.75",
        Metric::TravelRms | Metric::TravelMax => "m",
        Metric::TireLoadRatioRms => "dynamic over static load, 1",
    };
    format!("{} ({unit})", m.name())
}

/// `[lo, hi]` widened by 5% (or by 1 if it is a point).
fn padded(lo: f64, hi: f64) -> (f64, f64) {
    let pad = if hi > lo { 0.05 * (hi - lo) } else { 1.0 };
    (lo - pad, hi + pad)
}

/// The objective against parameter `i`.
pub fn objective(
    out: &Output,
    problem: &OptimizeProblem,
    r: &OptimizeResult,
    i: usize,
) -> anyhow::Result<()> {
    render(
        out,
        &format!("{} against {}", r.metric.name(), r.variables[i].name),
        |root| draw_objective(root, problem, r, i),
        |root| draw_objective(root, problem, r, i),
    )
}

fn draw_objective<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    problem: &OptimizeProblem,
    r: &OptimizeResult,
    i: usize,
) -> anyhow::Result<()> {
    let v = &r.variables[i];
    let mut pts: Vec<(f64, f64, bool)> = r
        .samples
        .iter()
        .filter_map(|s| {
            let m = s.outcome.as_ref().ok()?.get(r.metric)?;
            m.is_finite().then_some((s.x[i], m, s.feasible))
        })
        .collect();
    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    let (y0, y1) = pts
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p.1), b.max(p.1))
        });
    let (x0, x1) = padded(v.lo, v.hi);
    let (y0, y1) = padded(y0, y1);
    root.fill(&WHITE).map_err(err)?;
    let title = format!(
        "{} against {} ({} law)",
        r.metric.name(),
        v.name,
        problem.base.control.law.name()
    );
    let mut chart = ChartBuilder::on(&root)
        .caption(title, (FAMILY, 26))
        .margin(20)
        .margin_right(crate::plot::RIGHT_MARGIN_PX)
        .x_label_area_size(60)
        .y_label_area_size(90)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(err)?;
    mesh(
        &mut chart,
        &format!("{} ({})", v.name, v.unit),
        &metric_axis(r.metric),
    )?;
    let (flo, fhi) = r.flat_range[i];
    chart
        .draw_series(std::iter::once(Rectangle::new(
            [(flo, y0), (fhi.max(flo + 1e-12 * (x1 - x0)), y1)],
            FLAT.mix(0.6).filled(),
        )))
        .map_err(err)?
        .label("within 0.1% of the best")
        .legend(|(x, y)| Rectangle::new([(x, y - 6), (x + 20, y + 6)], FLAT.filled()));
    let start = v.get(&problem.base);
    if (v.lo..=v.hi).contains(&start) {
        chart
            .draw_series(DashedLineSeries::new(
                [(start, y0), (start, y1)],
                8,
                6,
                RGBColor(90, 90, 90).stroke_width(2),
            ))
            .map_err(err)?
            .label(format!("the scenario's {} = {start:.4} {}", v.name, v.unit))
            .legend(|(x, y)| {
                PathElement::new(
                    vec![(x, y), (x + 20, y)],
                    RGBColor(90, 90, 90).stroke_width(2),
                )
            });
    }
    if r.variables.len() == 1 {
        chart
            .draw_series(LineSeries::new(
                pts.iter().map(|p| (p.0, p.1)),
                INFEASIBLE.stroke_width(1),
            ))
            .map_err(err)?;
    }
    chart
        .draw_series(
            pts.iter()
                .filter(|p| p.2)
                .map(|p| Circle::new((p.0, p.1), 3, FEASIBLE.filled())),
        )
        .map_err(err)?
        .label("evaluated designs")
        .legend(|(x, y)| Circle::new((x + 10, y), 3, FEASIBLE.filled()));
    if pts.iter().any(|p| !p.2) {
        chart
            .draw_series(
                pts.iter()
                    .filter(|p| !p.2)
                    .map(|p| Circle::new((p.0, p.1), 3, INFEASIBLE.filled())),
            )
            .map_err(err)?
            .label("violating a constraint")
            .legend(|(x, y)| Circle::new((x + 10, y), 3, INFEASIBLE.filled()));
    }
    chart
        .draw_series(std::iter::once(Circle::new(
            (r.best[i], r.objective),
            7,
            BEST.stroke_width(3),
        )))
        .map_err(err)?
        .label(format!("best: {} = {:.4} {}", v.name, r.best[i], v.unit))
        .legend(|(x, y)| Circle::new((x + 10, y), 6, BEST.stroke_width(3)));
    let rb = &r.robust.robust_best;
    chart
        .draw_series(std::iter::once(TriangleMarker::new(
            (rb.x[i], rb.score.objective),
            9,
            ROBUST.filled(),
        )))
        .map_err(err)?
        .label(format!(
            "robust best: {} = {:.4} {} (worst within ±{}%: {:.4})",
            v.name,
            rb.x[i],
            v.unit,
            r.robust_radius * 100.0,
            rb.worst.objective
        ))
        .legend(|(x, y)| TriangleMarker::new((x + 10, y), 7, ROBUST.filled()));
    let jumps: Vec<f64> = r
        .robust
        .discontinuities
        .iter()
        .filter(|d| d.variable == i)
        .map(|d| d.at)
        .collect();
    if !jumps.is_empty() {
        chart
            .draw_series(
                jumps.iter().map(|&x| {
                    PathElement::new(vec![(x, y0), (x, y1)], JUMP.mix(0.7).stroke_width(1))
                }),
            )
            .map_err(err)?
            .label(format!("jumps of the objective ({})", jumps.len()))
            .legend(|(x, y)| {
                PathElement::new(vec![(x + 10, y - 6), (x + 10, y + 6)], JUMP.stroke_width(2))
            });
    }
    legend(&mut chart)
}

/// The front of a Pareto study over all its designs.
pub fn front(out: &Output, problem: &OptimizeProblem, r: &ParetoResult) -> anyhow::Result<()> {
    render(
        out,
        "the trade-off front",
        |root| draw_front(root, problem, r),
        |root| draw_front(root, problem, r),
    )
}

fn draw_front<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    problem: &OptimizeProblem,
    r: &ParetoResult,
) -> anyhow::Result<()> {
    let (a, b) = r.metrics;
    let point = |i: usize| {
        let m = r.samples[i].outcome.as_ref().ok()?;
        Some((m.get(a)?, m.get(b)?))
    };
    let all: Vec<(f64, f64)> = (0..r.samples.len())
        .filter_map(point)
        .filter(|p| p.0.is_finite() && p.1.is_finite())
        .collect();
    let front: Vec<(f64, f64)> = r.front.iter().filter_map(|&i| point(i)).collect();
    let ext = |f: fn(&(f64, f64)) -> f64| {
        all.iter()
            .map(f)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                (lo.min(v), hi.max(v))
            })
    };
    let (x0, x1) = ext(|p| p.0);
    let (y0, y1) = ext(|p| p.1);
    let ((x0, x1), (y0, y1)) = (padded(x0, x1), padded(y0, y1));
    // The top fifth is left empty for the legend (upper right), so it covers no point.
    let y1 = y0 + (y1 - y0) / 0.8;
    root.fill(&WHITE).map_err(err)?;
    let varied = r
        .variables
        .iter()
        .map(|v| v.name.as_str())
        .collect::<Vec<_>>()
        .join(", ");
    let mut chart = ChartBuilder::on(&root)
        .caption(
            format!(
                "Trade-off front ({} law, varying {varied})",
                problem.base.control.law.name()
            ),
            (FAMILY, 26),
        )
        .margin(20)
        .margin_right(crate::plot::RIGHT_MARGIN_PX)
        .x_label_area_size(60)
        .y_label_area_size(90)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(err)?;
    mesh(&mut chart, &metric_axis(a), &metric_axis(b))?;
    chart
        .draw_series(all.iter().map(|&p| Circle::new(p, 3, INFEASIBLE.filled())))
        .map_err(err)?
        .label("evaluated designs")
        .legend(|(x, y)| Circle::new((x + 10, y), 3, INFEASIBLE.filled()));
    chart
        .draw_series(LineSeries::new(
            front.iter().copied(),
            FEASIBLE.stroke_width(2),
        ))
        .map_err(err)?;
    chart
        .draw_series(front.iter().map(|&p| Circle::new(p, 5, FEASIBLE.filled())))
        .map_err(err)?
        .label("non-dominated (the front)")
        .legend(|(x, y)| Circle::new((x + 10, y), 5, FEASIBLE.filled()));
    legend(&mut chart)
}
