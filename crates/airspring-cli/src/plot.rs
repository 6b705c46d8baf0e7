//! Plots with plotters: transmissibility (or any per-point quantity) against
//! driving frequency on a log axis, and time histories. PNG or SVG by the file's
//! extension; written to a temporary file beside the target and renamed.
//!
//! Text is drawn with DejaVu Sans embedded in the binary (plotters' `ab_glyph`
//! font backend), so plots need no system fonts or fontconfig.

use std::path::Path;
use std::sync::OnceLock;

use anyhow::{anyhow, bail, Context};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::{register_font, FontStyle};

use crate::input::bad;

/// DejaVu Sans 2.37 (licence: `assets/DejaVuSans.LICENSE`).
static FONT: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");
const FAMILY: &str = "sans-serif";
const SIZE: (u32, u32) = (1100, 700);

/// Registers the embedded font once; fails only if the embedded file were not a font.
pub(crate) fn fonts() -> anyhow::Result<()> {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    let ok = *REGISTERED.get_or_init(|| register_font(FAMILY, FontStyle::Normal, FONT).is_ok());
    if ok {
        Ok(())
    } else {
        bail!("the embedded plot font (DejaVu Sans) could not be loaded")
    }
}

/// The image formats a plot path may name.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// Raster, 1100×700.
    Png,
    /// Vector.
    Svg,
}

/// The format a path names by its extension, or a bad-input error naming the flag.
pub fn format_of(flag: &str, path: &Path) -> anyhow::Result<Format> {
    match path
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase())
        .as_deref()
    {
        Some("png") => Ok(Format::Png),
        Some("svg") => Ok(Format::Svg),
        _ => Err(bad(format!(
            "{flag} {}: the plot must be a .png or .svg file",
            path.display()
        ))),
    }
}

/// One line of a plot.
#[derive(Debug, Clone)]
pub struct Series {
    /// Its legend entry.
    pub label: String,
    /// `(x, y)` points; non-finite ones are skipped.
    pub points: Vec<(f64, f64)>,
    /// A fixed colour (index into the palette), so one configuration keeps its colour
    /// across plots; by position if `None`.
    pub color: Option<usize>,
}

/// What a frequency plot shows.
#[derive(Debug, Clone)]
pub struct FrequencyPlot<'a> {
    /// Title.
    pub title: &'a str,
    /// y-axis description, with its unit.
    pub y_desc: &'a str,
    /// A horizontal reference line (T = 1), if any.
    pub reference_y: Option<f64>,
    /// The lines.
    pub series: &'a [Series],
    /// Put the legend at the lower left (where the curves leave room) instead of the upper right.
    pub legend_lower_left: bool,
}

/// What a time-history plot shows.
#[derive(Debug, Clone)]
pub struct TimePlot<'a> {
    /// Title.
    pub title: &'a str,
    /// y-axis description, with its unit.
    pub y_desc: &'a str,
    /// The lines, x in seconds.
    pub series: &'a [Series],
}

const COLORS: [RGBColor; 7] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(0, 0, 0),
    RGBColor(140, 86, 75),
];

fn finite(points: &[(f64, f64)]) -> impl Iterator<Item = (f64, f64)> + Clone + '_ {
    points
        .iter()
        .copied()
        .filter(|(x, y)| x.is_finite() && y.is_finite())
}

fn extent(series: &[Series], positive_x: bool) -> Option<((f64, f64), (f64, f64))> {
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

/// Renders `draw` into `path` (PNG or SVG by extension), atomically.
pub(crate) fn render(
    path: &Path,
    draw: impl Fn(DrawingArea<BitMapBackend<'_>, Shift>) -> anyhow::Result<()>,
    draw_svg: impl Fn(DrawingArea<SVGBackend<'_>, Shift>) -> anyhow::Result<()>,
) -> anyhow::Result<()> {
    fonts()?;
    let format = format_of("plot", path)?;
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let suffix = match format {
        Format::Png => ".png",
        Format::Svg => ".svg",
    };
    let tmp = tempfile::Builder::new()
        .prefix(".airspring-plot")
        .suffix(suffix)
        .tempfile_in(dir)
        .with_context(|| format!("cannot create a temporary file in {}", dir.display()))?;
    let tmp_path = tmp.path().to_path_buf();
    match format {
        Format::Png => {
            let root = BitMapBackend::new(&tmp_path, SIZE).into_drawing_area();
            draw(root.clone())?;
            root.present()
                .map_err(|e| anyhow!("cannot write {}: {e}", path.display()))?;
        }
        Format::Svg => {
            let root = SVGBackend::new(&tmp_path, SIZE).into_drawing_area();
            draw_svg(root.clone())?;
            root.present()
                .map_err(|e| anyhow!("cannot write {}: {e}", path.display()))?;
        }
    }
    crate::output::readable(tmp.path())?;
    tmp.persist(path)
        .with_context(|| format!("cannot write {}", path.display()))?;
    Ok(())
}

/// Tick marks at 1, 2, 3 and 5 per decade within `[lo, hi]`, and the ends.
fn log_ticks(lo: f64, hi: f64) -> Vec<f64> {
    let mut ticks = Vec::new();
    let mut decade = 10f64.powf(lo.log10().floor());
    while decade <= hi {
        for m in [1.0, 2.0, 3.0, 5.0] {
            let v = m * decade;
            if v >= lo * (1.0 - 1e-9) && v <= hi * (1.0 + 1e-9) {
                ticks.push(v);
            }
        }
        decade *= 10.0;
    }
    if ticks.len() < 4 {
        // A narrow range: label its ends and the middle too.
        ticks.extend([lo, (lo * hi).sqrt(), hi]);
        ticks.sort_by(f64::total_cmp);
    }
    ticks
}

fn err<E: std::fmt::Display>(e: E) -> anyhow::Error {
    anyhow!("plotting: {e}")
}

fn draw_frequency<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    plot: &FrequencyPlot<'_>,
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
    let mut chart = ChartBuilder::on(&root)
        .caption(plot.title, (FAMILY, 28))
        .margin(20)
        .x_label_area_size(60)
        .y_label_area_size(80)
        .build_cartesian_2d(
            (x0..x1).log_scale().with_key_points(log_ticks(x0, x1)),
            0.0..y_top,
        )
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("driving frequency f (Hz), log scale")
        .y_desc(plot.y_desc)
        .axis_desc_style((FAMILY, 20))
        .label_style((FAMILY, 16))
        .x_label_formatter(&|v| format!("{}", (v * 1000.0).round() / 1000.0))
        .y_label_formatter(&|v| format!("{v:.1}"))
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
    for (i, s) in plot.series.iter().enumerate() {
        let color = COLORS[s.color.unwrap_or(i) % COLORS.len()];
        // The first series is the figure's subject: drawn wide, so it shows as a band
        // around the others where they coincide (law 2 and its cut-off below 1.5 Hz).
        let width = if i == 0 && plot.series.len() > 1 {
            5
        } else {
            2
        };
        chart
            .draw_series(LineSeries::new(
                finite(&s.points).filter(|(x, _)| *x > 0.0),
                color.stroke_width(width),
            ))
            .map_err(err)?
            .label(s.label.as_str())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 24, y)], color.stroke_width(3))
            });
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

fn draw_time<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    plot: &TimePlot<'_>,
) -> anyhow::Result<()> {
    let Some(((x0, x1), (y0, y1))) = extent(plot.series, false) else {
        bail!("nothing to plot in `{}`", plot.title);
    };
    let pad = ((y1 - y0) * 0.25).max(1e-9);
    root.fill(&WHITE).map_err(err)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(plot.title, (FAMILY, 26))
        .margin(20)
        .x_label_area_size(60)
        .y_label_area_size(80)
        .build_cartesian_2d(x0..x1, (y0 - pad)..(y1 + pad))
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("time t (s)")
        .y_desc(plot.y_desc)
        .axis_desc_style((FAMILY, 20))
        .label_style((FAMILY, 16))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(err)?;
    for (i, s) in plot.series.iter().enumerate() {
        let color = COLORS[s.color.unwrap_or(i) % COLORS.len()];
        chart
            .draw_series(LineSeries::new(finite(&s.points), color.stroke_width(2)))
            .map_err(err)?
            .label(s.label.as_str())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 24, y)], color.stroke_width(3))
            });
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .label_font((FAMILY, 17))
        .draw()
        .map_err(err)?;
    Ok(())
}

/// Writes a plot against driving frequency (log axis).
pub fn frequency_plot(path: &Path, plot: &FrequencyPlot<'_>) -> anyhow::Result<()> {
    render(
        path,
        |root| draw_frequency(root, plot),
        |root| draw_frequency(root, plot),
    )
}

/// Writes a time-history plot.
pub fn time_plot(path: &Path, plot: &TimePlot<'_>) -> anyhow::Result<()> {
    render(
        path,
        |root| draw_time(root, plot),
        |root| draw_time(root, plot),
    )
}
