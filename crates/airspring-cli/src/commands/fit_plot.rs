//! The fit's plot: measured transmissibility points of each configuration
//! against the model's curve at the starting values (dashed) and at the fitted
//! values (solid). PNG or SVG by the file's extension; text in the embedded
//! font of [`crate::plot`].

use std::path::Path;

use airspring::analysis::fit::{transmissibility_curve, FitProblem, FitResult};
use airspring::io::fit_data::Observation;
use plotters::prelude::*;

use crate::output::Output;
use crate::plot::{fonts, format_of, plain, Format};

/// Curve points per configuration.
const CURVE_POINTS: usize = 40;

/// Fails unless the file ends in `.png` or `.svg`.
pub fn check_format(path: &Path) -> anyhow::Result<()> {
    format_of("--plot", path).map(|_| ())
}

struct Series {
    label: String,
    points: Vec<(f64, f64)>,
    initial: Vec<(f64, f64)>,
    fitted: Vec<(f64, f64)>,
}

/// Simulates the curves and draws the plot (written as [`Output`] writes).
pub fn plot(out: &Output, problem: &FitProblem, result: &FitResult) -> anyhow::Result<()> {
    let format = format_of("--plot", out.path())?;
    fonts()?;
    let initial_params = problem.with_values(&result.start);
    let mut series = Vec::new();
    for config in problem.data.configurations() {
        let points: Vec<(f64, f64)> = problem
            .data
            .points
            .iter()
            .filter(|p| p.config == config)
            .filter_map(|p| match p.observation {
                Observation::Transmissibility { omega_rad_s, value } => Some((omega_rad_s, value)),
                Observation::Impulse { .. } | Observation::Stiffness { .. } => None,
            })
            .collect();
        if points.is_empty() {
            continue;
        }
        let lo = points.iter().map(|p| p.0).fold(f64::INFINITY, f64::min);
        let hi = points.iter().map(|p| p.0).fold(f64::NEG_INFINITY, f64::max);
        let omegas: Vec<f64> = if hi > lo {
            (0..CURVE_POINTS)
                .map(|i| lo + (hi - lo) * i as f64 / (CURVE_POINTS - 1) as f64)
                .collect()
        } else {
            vec![lo]
        };
        let curve = |params| -> Vec<(f64, f64)> {
            omegas
                .iter()
                .zip(transmissibility_curve(params, &config, &omegas))
                .filter_map(|(w, t)| t.ok().filter(|t| t.is_finite()).map(|t| (*w, t)))
                .collect()
        };
        series.push(Series {
            label: config.label(),
            initial: curve(&initial_params),
            fitted: curve(&result.fitted_parameters),
            points,
        });
    }
    let size = (1000, 650);
    let what = match format {
        Format::Png => "plot, PNG",
        Format::Svg => "plot, SVG",
    };
    let suffix = match format {
        Format::Png => ".png",
        Format::Svg => ".svg",
    };
    out.write_via_path(what, suffix, |tmp| match format {
        Format::Png => draw(
            BitMapBackend::new(tmp, size).into_drawing_area(),
            &series,
            result,
        ),
        Format::Svg => draw(
            SVGBackend::new(tmp, size).into_drawing_area(),
            &series,
            result,
        ),
    })?;
    Ok(())
}

fn draw<DB: DrawingBackend>(
    root: DrawingArea<DB, plotters::coord::Shift>,
    series: &[Series],
    result: &FitResult,
) -> anyhow::Result<()>
where
    DB::ErrorType: 'static,
{
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| anyhow::anyhow!("cannot draw the plot: {e}");
    root.fill(&WHITE).map_err(err)?;
    let height = root.dim_in_pixel().1;
    let (upper, footer) = root.split_vertically(height.saturating_sub(32));
    // Drawn in Hz, as every other plot; the data and the model are in rad/s.
    let hz = |pts: &[(f64, f64)]| -> Vec<(f64, f64)> {
        pts.iter()
            .map(|&(w, t)| (w / std::f64::consts::TAU, t))
            .collect()
    };
    let all = series.iter().flat_map(|s| {
        hz(&s.points)
            .into_iter()
            .chain(hz(&s.initial))
            .chain(hz(&s.fitted))
    });
    let (mut x0, mut x1, mut y1) = (f64::INFINITY, f64::NEG_INFINITY, 0.0f64);
    for (x, y) in all {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y1 = y1.max(y);
    }
    if !(x0.is_finite() && x1.is_finite()) {
        x0 = 0.0;
        x1 = 1.0;
    }
    let pad = 0.03 * (x1 - x0).max(0.2);
    let fitted_text = result
        .parameters
        .iter()
        .zip(&result.fitted)
        .map(|(p, v)| match p.si_unit() {
            "1" => format!("{} = {v:.4}", p.name()),
            unit => format!("{} = {v:.4e} {unit}", p.name()),
        })
        .collect::<Vec<_>>()
        .join(", ");
    let mut chart = ChartBuilder::on(&upper)
        .caption(
            "Transmissibility: measured, initial (dashed) and fitted (solid) model",
            ("sans-serif", 22),
        )
        .margin(15)
        .margin_right(crate::plot::RIGHT_MARGIN_PX)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d((x0 - pad)..(x1 + pad), 0.0..(1.08 * y1.max(1e-9)))
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("driving frequency f (Hz)")
        .y_desc("transmissibility (sprung / tire amplitude)")
        .label_style(("sans-serif", 15))
        .x_label_formatter(&|v| plain(*v))
        .y_label_formatter(&|v| plain(*v))
        .draw()
        .map_err(err)?;
    for (i, s) in series.iter().enumerate() {
        let color = Palette99::pick(i).to_rgba();
        chart
            .draw_series(DashedLineSeries::new(
                hz(&s.initial),
                8,
                6,
                color.stroke_width(1),
            ))
            .map_err(err)?
            .label(format!("{}: initial", s.label))
            .legend(move |(x, y)| {
                PathElement::new(
                    vec![(x, y), (x + 8, y), (x + 12, y), (x + 20, y)],
                    color.stroke_width(1),
                )
            });
        chart
            .draw_series(LineSeries::new(hz(&s.fitted), color.stroke_width(2)))
            .map_err(err)?
            .label(format!("{}: fitted", s.label))
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
            });
        chart
            .draw_series(
                hz(&s.points)
                    .into_iter()
                    .map(|(x, y)| Circle::new((x, y), 4, color.filled())),
            )
            .map_err(err)?
            .label(format!("{}: measured", s.label))
            .legend(move |(x, y)| Circle::new((x + 10, y), 4, color.filled()));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 15))
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(err)?;
    footer
        .draw(&Text::new(
            format!(
                "fitted: {fitted_text}; residual RMS (relative) {:.4}",
                result.residual_rms
            ),
            (20, 6),
            ("sans-serif", 15).into_font(),
        ))
        .map_err(err)?;
    root.present().map_err(err)?;
    Ok(())
}
