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
use plotters::style::{register_font, FontStyle};

use crate::input::bad;
use crate::output::Output;

mod axes;
mod draw;

pub(crate) use axes::plain;
use axes::*;
use draw::*;

/// DejaVu Sans 2.37 (licence: `assets/DejaVuSans.LICENSE`).
static FONT: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");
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

fn err<E: std::fmt::Display>(e: E) -> anyhow::Error {
    anyhow!("plotting: {e}")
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
