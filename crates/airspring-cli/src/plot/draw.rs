//! Drawing a plot against frequency or time into an area, and where its legend
//! goes.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::*;

/// Draws one series in the style of its role, with its legend entry.
pub(super) fn draw_series<'a, DB, CT>(
    chart: &mut ChartContext<'a, DB, CT>,
    s: &Series,
    color: RGBColor,
    points: Vec<(f64, f64)>,
) -> anyhow::Result<()>
where
    DB: DrawingBackend + 'a,
    CT: plotters::coord::CoordTranslate<From = (f64, f64)>,
{
    let style = color.stroke_width(s.role.width());
    match s.role {
        Role::Reference => {
            let drawn = chart
                .draw_series(DashedLineSeries::new(points, 9, 6, style))
                .map_err(err)?;
            if s.label.is_empty() {
                return Ok(());
            }
            drawn.label(s.label.as_str()).legend(move |(x, y)| {
                EmptyElement::at((x, y))
                    + PathElement::new(vec![(0, 0), (9, 0)], style)
                    + PathElement::new(vec![(15, 0), (24, 0)], style)
            });
        }
        Role::Points => {
            let drawn = chart
                .draw_series(
                    points
                        .into_iter()
                        .map(|p| Circle::new(p, 6, color.filled())),
                )
                .map_err(err)?;
            if !s.label.is_empty() {
                drawn
                    .label(s.label.as_str())
                    .legend(move |(x, y)| Circle::new((x + 12, y), 5, color.filled()));
            }
        }
        Role::Subject | Role::Compared => {
            let drawn = chart
                .draw_series(LineSeries::new(points, style))
                .map_err(err)?;
            if s.label.is_empty() {
                return Ok(());
            }
            drawn
                .label(s.label.as_str())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], style));
        }
    }
    Ok(())
}

pub(super) fn draw_frequency<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    plot: &FrequencyPlot<'_>,
    x_desc: &str,
) -> anyhow::Result<()> {
    let Some(((x0, x1), (_, y1))) = extent(plot.series, true) else {
        bail!("nothing to plot in `{}`", plot.title);
    };
    let (x0, x1) = if x1 > x0 {
        (x0, x1)
    } else {
        (x0 / 1.5, x1 * 1.5)
    };
    // Headroom above the highest curve for the legend in the upper right.
    let y_top = (y1.max(plot.reference_y.unwrap_or(0.0)) * 1.22).max(1e-9);
    root.fill(&WHITE).map_err(err)?;
    let ticks = log_ticks(x0, x1);
    let labels = tick_labels(&ticks);
    let mut chart = ChartBuilder::on(&root)
        .caption(fit_title(plot.title, 28, SIZE.0), (FAMILY, 28))
        .margin(20)
        .margin_right(RIGHT_MARGIN_PX)
        .x_label_area_size(60)
        .y_label_area_size(80)
        .build_cartesian_2d(
            (x0..x1).log_scale().with_key_points(ticks.clone()),
            0.0..y_top,
        )
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc(plot.y_desc)
        .axis_desc_style((FAMILY, 20))
        .label_style((FAMILY, 16))
        .x_label_formatter(&|v| label_of(&ticks, &labels, *v))
        .y_label_formatter(&|v| plain(*v))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(err)?;
    if let Some(r) = plot.reference_y {
        chart
            .draw_series(DashedLineSeries::new(
                [(x0, r), (x1, r)],
                8,
                6,
                RGBColor(120, 120, 120).stroke_width(1),
            ))
            .map_err(err)?;
    }
    // The subject first, so the lines drawn over its wide band show where they
    // coincide with it (law 2 and its cut-off below 1.5 Hz).
    let order = plot
        .series
        .iter()
        .enumerate()
        .filter(|(_, s)| s.role == Role::Subject)
        .chain(
            plot.series
                .iter()
                .enumerate()
                .filter(|(_, s)| s.role != Role::Subject),
        );
    for (i, s) in order {
        let color = COLORS[s.color.unwrap_or(i) % COLORS.len()];
        let points = finite(&s.points).filter(|(x, _)| *x > 0.0).collect();
        draw_series(&mut chart, s, color, points)?;
    }
    chart
        .configure_series_labels()
        .position(if plot.legend_lower_left {
            SeriesLabelPosition::LowerLeft
        } else {
            SeriesLabelPosition::UpperRight
        })
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .label_font((FAMILY, 17))
        .draw()
        .map_err(err)?;
    Ok(())
}

pub(super) fn draw_time<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    plot: &TimePlot<'_>,
) -> anyhow::Result<()> {
    let Some(((x0, x1), (y0, y1))) = extent(plot.series, false) else {
        bail!("nothing to plot in `{}`", plot.title);
    };
    let pad = ((y1 - y0) * 0.25).max(1e-9);
    root.fill(&WHITE).map_err(err)?;
    // The title (and the subtitle, if any) above the chart.
    let (head, body) = root.split_vertically(if plot.subtitle.is_some() { 78 } else { 48 });
    let centred = |text: &str, y: i32, size: u32| {
        let style =
            TextStyle::from((FAMILY, size).into_font()).pos(Pos::new(HPos::Center, VPos::Top));
        head.draw(&Text::new(text.to_string(), (SIZE.0 as i32 / 2, y), style))
            .map_err(err)
    };
    centred(&fit_title(plot.title, 26, SIZE.0), 14, 26)?;
    if let Some(sub) = plot.subtitle {
        centred(&fit_title(sub, 19, SIZE.0), 48, 19)?;
    }
    // The legend goes where it hides no line; if every corner would hide some, the
    // range grows upwards to make room for it above the lines.
    let (w_px, h_px) = body.dim_in_pixel();
    let legend = legend_box(plot.series, (w_px, h_px));
    let (bottom, mut top) = (y0 - pad, y1 + pad);
    let (mut corner, hidden) = quiet_corner(plot.series, (x0, x1), (bottom, top), legend);
    if hidden > 0 && legend.1 < 0.6 {
        top = bottom + (top - bottom) / (1.0 - legend.1);
        corner = SeriesLabelPosition::UpperRight;
    }
    let mut chart = ChartBuilder::on(&body)
        .margin(20)
        .margin_right(RIGHT_MARGIN_PX)
        .x_label_area_size(60)
        .y_label_area_size(80)
        .build_cartesian_2d(x0..x1, bottom..top)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("time t (s)")
        .y_desc(plot.y_desc)
        .axis_desc_style((FAMILY, 20))
        .label_style((FAMILY, 16))
        .x_label_formatter(&|v| plain(*v))
        .y_label_formatter(&|v| plain(*v))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(err)?;
    for (i, s) in plot.series.iter().enumerate() {
        let color = COLORS[s.color.unwrap_or(i) % COLORS.len()];
        draw_series(&mut chart, s, color, finite(&s.points).collect())?;
    }
    chart
        .configure_series_labels()
        .position(corner)
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .label_font((FAMILY, 17))
        .draw()
        .map_err(err)?;
    Ok(())
}

/// The legend box as fractions of the chart's (width, height), roughly as plotters
/// draws it at font 17 (rows of ~22 px, ~9 px a character, the sample line and
/// margins); the chart is the area less its label areas and margins.
pub(super) fn legend_box(series: &[Series], (w_px, h_px): (u32, u32)) -> (f64, f64) {
    let labels = series.iter().filter(|s| !s.label.is_empty());
    let rows = labels.clone().count() as f64;
    let chars = labels.map(|s| s.label.chars().count()).max().unwrap_or(0) as f64;
    let chart_w = (f64::from(w_px) - 120.0).max(1.0);
    let chart_h = (f64::from(h_px) - 100.0).max(1.0);
    (
        ((50.0 + 9.0 * chars) / chart_w).min(1.0),
        ((12.0 + 22.0 * rows) / chart_h).min(1.0),
    )
}

/// The corner of a time plot whose legend box (fractions of the chart) would hide
/// the fewest points, upper right first on a tie, and how many it hides.
pub(super) fn quiet_corner(
    series: &[Series],
    x: (f64, f64),
    y: (f64, f64),
    (fw, fh): (f64, f64),
) -> (SeriesLabelPosition, usize) {
    let (w, h) = (fw * (x.1 - x.0), fh * (y.1 - y.0));
    let corners = [
        (SeriesLabelPosition::UpperRight, x.1 - w, y.1 - h),
        (SeriesLabelPosition::UpperLeft, x.0, y.1 - h),
        (SeriesLabelPosition::LowerRight, x.1 - w, y.0),
        (SeriesLabelPosition::LowerLeft, x.0, y.0),
    ];
    corners
        .into_iter()
        .map(|(corner, cx, cy)| {
            let hidden = series
                .iter()
                .flat_map(|s| finite(&s.points))
                .filter(|&(px, py)| px >= cx && px <= cx + w && py >= cy && py <= cy + h)
                .count();
            (corner, hidden)
        })
        .min_by_key(|c| c.1)
        .unwrap_or((SeriesLabelPosition::UpperRight, 0))
}
