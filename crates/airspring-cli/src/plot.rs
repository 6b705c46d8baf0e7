//! Plots with plotters: transmissibility (or any per-point quantity) against
//! driving frequency on a log axis, and time histories. PNG or SVG by the file's
//! extension; written as [`crate::output`] writes files.
//!
//! Text is drawn with DejaVu Sans embedded in the binary (plotters' `ab_glyph`
//! font backend), so plots need no system fonts or fontconfig.

use std::path::Path;
use std::sync::OnceLock;

use anyhow::{anyhow, bail};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{register_font, FontStyle};

use crate::input::bad;
use crate::output::Output;

/// DejaVu Sans 2.37 (licence: `assets/DejaVuSans.LICENSE`).
static FONT: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");
const FAMILY: &str = "sans-serif";
const SIZE: (u32, u32) = (1100, 700);
/// Room right of the chart for half of the last tick label ("100.0" at 16 px).
pub(crate) const RIGHT_MARGIN_PX: u32 = 45;

/// `title` shortened to what fits `width_px` at `font_px`, measured with the
/// embedded font: a long path loses its middle ("config /home/…/runs/heavy.toml"),
/// never its ends.
pub(crate) fn fit_title(title: &str, font_px: u32, width_px: u32) -> String {
    let room = width_px.saturating_sub(40);
    let font = (FAMILY, font_px).into_font();
    // Without the font (it is embedded, so never), an average glyph of 0.55 em.
    let width = |t: &str| match (fonts(), font.box_size(t)) {
        (Ok(()), Ok((w, _))) => w,
        _ => (t.chars().count() as f64 * 0.55 * font_px as f64) as u32,
    };
    if width(title) <= room {
        return title.to_string();
    }
    let chars: Vec<char> = title.chars().collect();
    let shortened = |keep: usize| {
        let (head, tail) = (keep / 2, keep - keep / 2);
        let mut out: String = chars[..head].iter().collect();
        out.push('…');
        out.extend(&chars[chars.len() - tail..]);
        out
    };
    // The most characters that fit (the width grows with them): bisection.
    let (mut lo, mut hi) = (0, chars.len() - 1);
    while lo < hi {
        let mid = (lo + hi).div_ceil(2);
        if width(&shortened(mid)) <= room {
            lo = mid;
        } else {
            hi = mid - 1;
        }
    }
    shortened(lo.max(10.min(chars.len() - 1)))
}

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
    /// What the line is; its width and dash follow from it.
    pub role: Role,
}

/// What a line shows. Each meaning has one line style in every plot, whatever the
/// series' order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// What the figure is about (the controlled configuration): wide, so the lines
    /// drawn over it show where they coincide with it.
    Subject,
    /// A configuration or a signal shown beside it.
    Compared,
    /// An analytic reference or the road input: dashed.
    Reference,
    /// The computed points of a line drawn from them: circles, no line.
    Points,
}

impl Role {
    /// Line width (px).
    fn width(self) -> u32 {
        match self {
            Role::Subject => 5,
            Role::Compared | Role::Reference | Role::Points => 2,
        }
    }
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
    /// A second title line, if any.
    pub subtitle: Option<&'a str>,
    /// y-axis description, with its unit.
    pub y_desc: &'a str,
    /// The lines, x in seconds.
    pub series: &'a [Series],
}

pub(crate) const COLORS: [RGBColor; 7] = [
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

/// Renders `draw` into the output (PNG or SVG by its extension), as [`Output`]
/// writes files; `what` says what it shows in the `wrote` line.
pub(crate) fn render(
    out: &Output,
    what: &str,
    draw: impl Fn(DrawingArea<BitMapBackend<'_>, Shift>) -> anyhow::Result<()>,
    draw_svg: impl Fn(DrawingArea<SVGBackend<'_>, Shift>) -> anyhow::Result<()>,
) -> anyhow::Result<()> {
    fonts()?;
    let format = format_of("plot", out.path())?;
    let (suffix, kind) = match format {
        Format::Png => (".png", "PNG"),
        Format::Svg => (".svg", "SVG"),
    };
    out.write_via_path(&format!("{what}, {kind}"), suffix, |tmp| {
        match format {
            Format::Png => {
                let mut rgb = vec![0u8; 3 * SIZE.0 as usize * SIZE.1 as usize];
                {
                    let root = BitMapBackend::with_buffer(&mut rgb, SIZE).into_drawing_area();
                    draw(root.clone())?;
                    root.present().map_err(err)?;
                }
                write_png(tmp, &rgb)?;
            }
            Format::Svg => {
                let root = SVGBackend::new(tmp, SIZE).into_drawing_area();
                draw_svg(root.clone())?;
                root.present().map_err(err)?;
            }
        }
        Ok(())
    })
}

/// Encodes an RGB image of [`SIZE`] as PNG into `path`: fast deflate (the encoder's
/// default, as plotters saves) with one row filter, Paeth, instead of the default's
/// adaptive choice, which tries all five on every row. The same pixels; on
/// `figures`' 16 plots 105 M instructions to encode instead of 196 M (callgrind),
/// the files 7% larger (1.09 MB for the 8 PNGs instead of 1.02; `Sub` alone: 85 M
/// but 2.0 MB).
fn write_png(path: &Path, rgb: &[u8]) -> anyhow::Result<()> {
    use image::codecs::png::{CompressionType, FilterType, PngEncoder};
    use image::ImageEncoder;
    use std::io::Write;
    let mut w = std::io::BufWriter::new(std::fs::File::create(path)?);
    PngEncoder::new_with_quality(&mut w, CompressionType::Fast, FilterType::Paeth)
        .write_image(rgb, SIZE.0, SIZE.1, image::ColorType::Rgb8)
        .map_err(err)?;
    w.flush()?;
    Ok(())
}

/// Tick marks of a log axis: both ends of the range (labelled, so the reader sees
/// where the data start and stop), and 1, 2, 3 and 5 per decade within it except
/// those within 0.06 decades (15%) of an end, whose labels would collide with it.
/// A range with fewer than two such ticks inside gets geometric steps instead.
fn log_ticks(lo: f64, hi: f64) -> Vec<f64> {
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
fn significant(v: f64, digits: usize) -> f64 {
    format!("{:.*e}", digits.saturating_sub(1), v)
        .parse()
        .unwrap_or(v)
}

/// Labels for ticks: each with the fewest significant digits (at most 4) that
/// give it to 0.1%, and more for all if two labels would read the same.
fn tick_labels(ticks: &[f64]) -> Vec<String> {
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
fn label_of(ticks: &[f64], labels: &[String], v: f64) -> String {
    ticks
        .iter()
        .zip(labels)
        .min_by(|a, b| (a.0 / v).ln().abs().total_cmp(&(b.0 / v).ln().abs()))
        .map_or_else(|| plain(v), |(_, l)| l.clone())
}

/// Draws one series in the style of its role, with its legend entry.
fn draw_series<'a, DB, CT>(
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

fn err<E: std::fmt::Display>(e: E) -> anyhow::Error {
    anyhow!("plotting: {e}")
}

fn draw_frequency<DB: DrawingBackend>(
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

fn draw_time<DB: DrawingBackend>(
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
fn legend_box(series: &[Series], (w_px, h_px): (u32, u32)) -> (f64, f64) {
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
fn quiet_corner(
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

/// Writes a plot against driving frequency (log axis).
pub fn frequency_plot(out: &Output, what: &str, plot: &FrequencyPlot<'_>) -> anyhow::Result<()> {
    log_x_plot(out, what, plot, "driving frequency f (Hz), log scale")
}

/// Writes a plot of the same kind against another quantity on a log axis.
pub fn log_x_plot(
    out: &Output,
    what: &str,
    plot: &FrequencyPlot<'_>,
    x_desc: &str,
) -> anyhow::Result<()> {
    render(
        out,
        what,
        |root| draw_frequency(root, plot, x_desc),
        |root| draw_frequency(root, plot, x_desc),
    )
}

/// Writes plots of the same kind stacked in one figure, sharing the x description.
pub fn stacked_log_x_plot(
    out: &Output,
    what: &str,
    plots: &[FrequencyPlot<'_>],
    x_desc: &str,
) -> anyhow::Result<()> {
    fn draw<DB: DrawingBackend>(
        root: DrawingArea<DB, Shift>,
        plots: &[FrequencyPlot<'_>],
        x_desc: &str,
    ) -> anyhow::Result<()> {
        for (area, plot) in root.split_evenly((plots.len(), 1)).into_iter().zip(plots) {
            draw_frequency(area, plot, x_desc)?;
        }
        Ok(())
    }
    render(
        out,
        what,
        |root| draw(root, plots, x_desc),
        |root| draw(root, plots, x_desc),
    )
}

/// Writes time-history plots stacked in one figure (one time axis each).
pub fn stacked_time_plot(out: &Output, what: &str, plots: &[TimePlot<'_>]) -> anyhow::Result<()> {
    fn draw<DB: DrawingBackend>(
        root: DrawingArea<DB, Shift>,
        plots: &[TimePlot<'_>],
    ) -> anyhow::Result<()> {
        // Heights in proportion to the legends' lengths (plus the axes'), so a
        // long legend has room beside its lines.
        let weight = |p: &TimePlot<'_>| p.series.len() as f64 + 4.0;
        let total: f64 = plots.iter().map(weight).sum();
        let height = f64::from(root.dim_in_pixel().1);
        let mut rest = root;
        for (i, plot) in plots.iter().enumerate() {
            if i + 1 == plots.len() {
                draw_time(rest, plot)?;
                break;
            }
            let (area, below) = rest.split_vertically((height * weight(plot) / total) as i32);
            draw_time(area, plot)?;
            rest = below;
        }
        Ok(())
    }
    render(
        out,
        what,
        |root| draw(root, plots),
        |root| draw(root, plots),
    )
}

/// Writes a time-history plot.
pub fn time_plot(out: &Output, what: &str, plot: &TimePlot<'_>) -> anyhow::Result<()> {
    render(
        out,
        what,
        |root| draw_time(root, plot),
        |root| draw_time(root, plot),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_titles_lose_their_middle_not_their_ends() {
        let long = format!(
            "Dynamic stiffness, config /{}/heavy.toml",
            "deep/".repeat(40)
        );
        let t = fit_title(&long, 28, SIZE.0);
        assert!(t.starts_with("Dynamic stiffness, config /"), "{t}");
        assert!(t.ends_with("/heavy.toml") && t.contains('…'), "{t}");
        assert!(t.chars().count() < long.chars().count());
        assert_eq!(fit_title("Loss angle", 28, SIZE.0), "Loss angle");
    }

    #[test]
    fn log_axes_label_their_ends_and_no_tick_crowds_them() {
        // The figures' range: 2–50 rad/s.
        let (lo, hi) = (2.0 / std::f64::consts::TAU, 50.0 / std::f64::consts::TAU);
        let ticks = log_ticks(lo, hi);
        assert_eq!(
            tick_labels(&ticks),
            ["0.318", "0.5", "1", "2", "3", "5", "7.96"]
        );
        // 0.3 is 0.025 decades from 0.318 and is left out; a narrow range still has
        // labelled ends and steps between them.
        let t = log_ticks(4.0, 5.0);
        assert_eq!(t.first(), Some(&4.0));
        assert_eq!(t.last(), Some(&5.0));
        assert_eq!(t.len(), 5);
        assert_eq!(tick_labels(&t), ["4", "4.23", "4.47", "4.73", "5"]);
    }

    #[test]
    fn tick_labels_have_the_fewest_digits() {
        for (v, want) in [
            (50.0, "50"),
            (1.0, "1"),
            (0.5, "0.5"),
            (0.6000000000000001, "0.6"),
            (-2.5, "-2.5"),
            (1e-17, "0"),
        ] {
            assert_eq!(plain(v), want);
        }
        // Two ticks that read alike at their own precision get more digits.
        assert_eq!(tick_labels(&[1.0, 1.0004, 2.0]), ["1", "1.0004", "2"]);
    }
}
