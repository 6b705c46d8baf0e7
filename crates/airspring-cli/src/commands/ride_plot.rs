//! The ride's plots (PNG, in the `--plot` folder): the body acceleration's PSD
//! beside the Wk weighting, histograms of travel and tire load, time histories
//! (over the bump, for a bump or step), and comfort against speed for a sweep.

use airspring::analysis::ride::wk_gain;
use airspring::analysis::road_ride::{Ride, RideResponse, RESPONSE_MAX_FREQUENCY_HZ};
use airspring::measure::welch;
use airspring::params::TerrainKind;
use airspring::Parameters;
use anyhow::anyhow;
use plotters::coord::Shift;
use plotters::prelude::*;

use super::sweep::configuration_color;
use crate::output::Folder;
use crate::plot::{fonts, COLORS};

const FAMILY: &str = "sans-serif";

fn err<E: std::fmt::Display>(e: E) -> anyhow::Error {
    anyhow!("plotting: {e}")
}

const PSD: &str = "accel_psd.png";
const TRAVEL_HISTOGRAM: &str = "travel_histogram.png";
const TIRE_LOAD_HISTOGRAM: &str = "tire_load_histogram.png";
const TIME_HISTORY: &str = "time_history.png";
const COMFORT_VS_SPEED: &str = "comfort_vs_speed.png";
const RESPONSE: &str = "response.png";

/// Every file the plots may write into the `--plot` folder, planned before the run
/// ([`crate::output::Files::folder`]); `png` writes only these.
pub fn file_names(several_speeds: bool, response: bool) -> Vec<String> {
    let mut names = vec![PSD, TRAVEL_HISTOGRAM, TIRE_LOAD_HISTOGRAM, TIME_HISTORY];
    if several_speeds {
        names.push(COMFORT_VS_SPEED);
    }
    if response {
        names.push(RESPONSE);
    }
    names.into_iter().map(String::from).collect()
}

/// Draws into the planned file `name` of the folder (PNG), written as every output
/// is ([`crate::output::Output`]: a temporary file beside it, renamed when done).
fn png(
    dir: &Folder,
    name: &str,
    size: (u32, u32),
    draw: impl FnOnce(DrawingArea<BitMapBackend<'_>, Shift>) -> anyhow::Result<()>,
) -> anyhow::Result<()> {
    dir.file(name)?.write_via_path("plot", ".png", |tmp| {
        let root = BitMapBackend::new(tmp, size).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        draw(root.clone())?;
        root.present().map_err(err)?;
        Ok(())
    })
}

/// A line: label, palette index (one colour per configuration in every plot), points.
type Line = (String, usize, Vec<(f64, f64)>);
type Lines = [Line];

/// Draws each labelled line in its configuration's colour, and the legend at
/// `legend` (none if `None`).
fn draw_lines<'a, DB, X, Y>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    series: &Lines,
    legend: Option<SeriesLabelPosition>,
) -> anyhow::Result<()>
where
    DB: DrawingBackend + 'a,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    for (label, color, pts) in series {
        let c = COLORS[color % COLORS.len()];
        chart
            .draw_series(LineSeries::new(pts.iter().copied(), c.stroke_width(2)))
            .map_err(err)?
            .label(label.as_str())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], c.stroke_width(3)));
    }
    if let Some(position) = legend {
        chart
            .configure_series_labels()
            .position(position)
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .label_font((FAMILY, 16))
            .draw()
            .map_err(err)?;
    }
    Ok(())
}

fn bounds(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if lo < hi {
        (lo, hi)
    } else if lo.is_finite() {
        (lo - 1e-9 - lo.abs() * 0.1, hi + 1e-9 + hi.abs() * 0.1)
    } else {
        (0.0, 1.0)
    }
}

/// All of a ride's plots.
pub fn plots(dir: &Folder, p: &Parameters, rides: &[Vec<Ride>]) -> anyhow::Result<()> {
    fonts()?;
    let Some(first) = rides.first() else {
        return Ok(());
    };
    psd(dir, first)?;
    histogram(
        dir,
        first,
        TRAVEL_HISTOGRAM,
        "suspension travel x_s − x_t (mm)",
        |s| s.travel_m * 1e3,
    )?;
    let v = &p.vehicle;
    let load = (v.sprung_mass_kg + v.tire_mass_kg) * v.gravity_m_s2;
    histogram(
        dir,
        first,
        TIRE_LOAD_HISTOGRAM,
        "tire contact force / static load (–)",
        move |s| s.tire_force_n / load,
    )?;
    time_histories(dir, p, first, load)?;
    if rides.len() > 1 {
        comfort_vs_speed(dir, rides)?;
    }
    Ok(())
}

fn psd(dir: &Folder, rides: &[Ride]) -> anyhow::Result<()> {
    let fs = 1.0 / airspring::analysis::road_ride::RIDE_OUTPUT_INTERVAL_S;
    let curves: Vec<Line> = rides
        .iter()
        .filter_map(|r| {
            let a: Vec<f64> = r
                .settled_samples()
                .iter()
                .map(|s| s.body_accel_m_s2)
                .collect();
            let seg = (8192).min(a.len());
            let (f, g) = welch::psd(&a, fs, seg)?;
            Some((
                r.label.clone(),
                configuration_color(r.configuration),
                f.into_iter()
                    .zip(g)
                    .filter(|(f, g)| *f >= 0.2 && *f <= 100.0 && *g > 0.0)
                    .collect(),
            ))
        })
        .collect();
    png(dir, PSD, (1100, 900), |root| {
        let (top, bottom) = root.split_vertically(600);
        let (g_lo, g_hi) = bounds(curves.iter().flat_map(|c| c.2.iter().map(|p| p.1)));
        let mut chart = ChartBuilder::on(&top)
            .caption(
                "Body acceleration PSD (Welch, after the settle time)",
                (FAMILY, 26),
            )
            .margin(15)
            .margin_right(crate::plot::RIGHT_MARGIN_PX)
            .x_label_area_size(45)
            .y_label_area_size(90)
            .build_cartesian_2d(
                (0.2f64..100.0).log_scale(),
                ((g_lo.max(g_hi * 1e-8))..(g_hi * 3.0)).log_scale(),
            )
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc("frequency f (Hz)")
            .y_desc("PSD of a_s ((m/s²)²/Hz)")
            .axis_desc_style((FAMILY, 18))
            .label_style((FAMILY, 14))
            .y_label_formatter(&|v| format!("{v:.0e}"))
            .draw()
            .map_err(err)?;
        draw_lines(&mut chart, &curves, Some(SeriesLabelPosition::UpperRight))?;
        let mut wk = ChartBuilder::on(&bottom)
            .caption("ISO 2631-1 weighting Wk (vertical)", (FAMILY, 22))
            .margin(15)
            .margin_right(crate::plot::RIGHT_MARGIN_PX)
            .x_label_area_size(45)
            .y_label_area_size(90)
            .build_cartesian_2d((0.2f64..100.0).log_scale(), 0.0..1.15)
            .map_err(err)?;
        wk.configure_mesh()
            .x_desc("frequency f (Hz)")
            .y_desc("|Wk| (–)")
            .axis_desc_style((FAMILY, 18))
            .label_style((FAMILY, 14))
            .draw()
            .map_err(err)?;
        let pts: Vec<(f64, f64)> = (0..=300)
            .map(|i| {
                let f = 0.2 * (500f64).powf(i as f64 / 300.0);
                (f, wk_gain(f))
            })
            .collect();
        wk.draw_series(LineSeries::new(pts, BLACK.stroke_width(2)))
            .map_err(err)?;
        Ok(())
    })
}

fn histogram(
    dir: &Folder,
    rides: &[Ride],
    name: &str,
    x_desc: &str,
    value: impl Fn(&airspring::analysis::ride::RideSample) -> f64 + Copy,
) -> anyhow::Result<()> {
    const BINS: usize = 60;
    let (lo, hi) = bounds(
        rides
            .iter()
            .flat_map(|r| r.settled_samples().iter().map(value)),
    );
    let width = (hi - lo) / BINS as f64;
    let hists: Vec<Line> = rides
        .iter()
        .map(|r| {
            let s = r.settled_samples();
            let mut counts = vec![0usize; BINS];
            for x in s.iter().map(value) {
                let b = (((x - lo) / width) as usize).min(BINS - 1);
                counts[b] += 1;
            }
            let n = s.len().max(1) as f64;
            let pts = counts
                .iter()
                .enumerate()
                .flat_map(|(i, &c)| {
                    let d = c as f64 / (n * width);
                    let x0 = lo + i as f64 * width;
                    [(x0, d), (x0 + width, d)]
                })
                .collect();
            (r.label.clone(), configuration_color(r.configuration), pts)
        })
        .collect();
    let top = hists
        .iter()
        .flat_map(|h| h.2.iter().map(|p| p.1))
        .fold(0.0f64, f64::max)
        * 1.15;
    png(dir, name, (1100, 700), |root| {
        let mut chart = ChartBuilder::on(&root)
            .caption(format!("Distribution of {x_desc}"), (FAMILY, 24))
            .margin(15)
            .margin_right(crate::plot::RIGHT_MARGIN_PX)
            .x_label_area_size(50)
            .y_label_area_size(90)
            .build_cartesian_2d(lo..hi, 0.0..top.max(1e-12))
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc(x_desc)
            .y_desc("probability density (per unit of x)")
            .axis_desc_style((FAMILY, 18))
            .label_style((FAMILY, 14))
            .draw()
            .map_err(err)?;
        draw_lines(&mut chart, &hists, Some(SeriesLabelPosition::UpperRight))?;
        Ok(())
    })
}

fn time_histories(dir: &Folder, p: &Parameters, rides: &[Ride], load: f64) -> anyhow::Result<()> {
    let t = &p.terrain;
    let (t0, t1, what) = match t.kind {
        TerrainKind::Bump | TerrainKind::Step => {
            let v = t.speed_m_s;
            let edge = t.start_distance_m / v;
            (
                (edge - 0.5).max(0.0),
                edge + 3.0,
                format!("over the {}", t.kind.name()),
            )
        }
        _ => {
            let s = rides.first().map_or(0.0, |r| r.metrics.settle_time_s);
            (s, s + 5.0, "5 s after the settle time".to_string())
        }
    };
    let end = rides
        .iter()
        .filter_map(|r| r.samples.last().map(|s| s.t_s))
        .fold(f64::INFINITY, f64::min);
    let t1 = if end.is_finite() && end > t0 {
        t1.min(end)
    } else {
        t1
    };
    type Pick = fn(&airspring::analysis::ride::RideSample, f64) -> f64;
    let panels: [(&str, Pick); 4] = [
        ("road z (mm)", |s, _| s.road_m * 1e3),
        ("body acceleration a_s (m/s²)", |s, _| s.body_accel_m_s2),
        ("travel x_s − x_t (mm)", |s, _| s.travel_m * 1e3),
        ("tire force / static load (–)", |s, l| s.tire_force_n / l),
    ];
    png(dir, TIME_HISTORY, (1100, 1200), |root| {
        let areas = root.split_evenly((4, 1));
        for (k, (area, (desc, pick))) in areas.iter().zip(panels).enumerate() {
            let window = |r: &Ride| -> Vec<(f64, f64)> {
                r.samples
                    .iter()
                    .filter(|s| s.t_s >= t0 && s.t_s <= t1)
                    .map(|s| (s.t_s, pick(s, load)))
                    .collect()
            };
            let series: Vec<Line> = rides
                .iter()
                .map(|r| {
                    (
                        r.label.clone(),
                        configuration_color(r.configuration),
                        window(r),
                    )
                })
                .collect();
            let (lo, hi) = bounds(series.iter().flat_map(|s| s.2.iter().map(|p| p.1)));
            let pad = (hi - lo) * 0.1;
            let mut chart = ChartBuilder::on(area)
                .caption(
                    if k == 0 {
                        format!("Time histories {what}")
                    } else {
                        String::new()
                    },
                    (FAMILY, 22),
                )
                .margin(10)
                .margin_right(crate::plot::RIGHT_MARGIN_PX)
                .x_label_area_size(35)
                .y_label_area_size(90)
                .build_cartesian_2d(t0..t1, (lo - pad)..(hi + pad))
                .map_err(err)?;
            chart
                .configure_mesh()
                .x_desc("time t (s)")
                .y_desc(desc)
                .axis_desc_style((FAMILY, 15))
                .label_style((FAMILY, 13))
                .draw()
                .map_err(err)?;
            let legend = (k == 1).then_some(SeriesLabelPosition::UpperRight);
            draw_lines(&mut chart, &series, legend)?;
        }
        Ok(())
    })
}

fn comfort_vs_speed(dir: &Folder, rides: &[Vec<Ride>]) -> anyhow::Result<()> {
    let n_conf = rides[0].len();
    let series: Vec<Line> = (0..n_conf)
        .map(|c| {
            (
                rides[0][c].label.clone(),
                configuration_color(rides[0][c].configuration),
                rides
                    .iter()
                    .map(|at| {
                        (
                            at[c].speed_m_s,
                            at[c].metrics.comfort.body_accel_wk_rms_m_s2,
                        )
                    })
                    .collect(),
            )
        })
        .collect();
    let (x0, x1) = bounds(series.iter().flat_map(|s| s.2.iter().map(|p| p.0)));
    let (_, y1) = bounds(series.iter().flat_map(|s| s.2.iter().map(|p| p.1)));
    png(dir, COMFORT_VS_SPEED, (1100, 700), |root| {
        let mut chart = ChartBuilder::on(&root)
            .caption("Ride comfort against speed", (FAMILY, 26))
            .margin(15)
            .margin_right(crate::plot::RIGHT_MARGIN_PX)
            .x_label_area_size(50)
            .y_label_area_size(90)
            .build_cartesian_2d(x0..x1, 0.0..(y1 * 1.2))
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc("speed v (m/s)")
            .y_desc("Wk-weighted body acceleration rms a_w (m/s²)")
            .axis_desc_style((FAMILY, 18))
            .label_style((FAMILY, 14))
            .draw()
            .map_err(err)?;
        draw_lines(&mut chart, &series, Some(SeriesLabelPosition::UpperLeft))?;
        for (_, color, pts) in &series {
            let c = COLORS[color % COLORS.len()];
            chart
                .draw_series(pts.iter().map(|&p| Circle::new(p, 4, c.filled())))
                .map_err(err)?;
        }
        Ok(())
    })
}

/// Below this coherence the gain is not drawn: there the road did not excite the
/// frequency (past a chirp's end) or the response is not linear in it.
const MIN_PLOTTED_COHERENCE: f64 = 0.5;

/// The frequency responses estimated from the rides (`--response`): |x_s/z| and
/// |x_s/x_t| on log axes above, their coherence below (`response.png`).
pub fn responses(dir: &Folder, responses: &[(&Ride, RideResponse)]) -> anyhow::Result<()> {
    // A response without rows has no axis to draw (an empty log range never ends).
    let responses: Vec<&(&Ride, RideResponse)> = responses
        .iter()
        .filter(|(_, h)| !h.body_road.is_empty())
        .collect();
    if responses.is_empty() {
        return Ok(());
    }
    fonts()?;
    let f_lo = responses
        .iter()
        .filter_map(|(_, h)| h.body_road.first().map(|q| q.frequency_hz))
        .fold(f64::INFINITY, f64::min)
        .max(0.1);
    let f_hi = RESPONSE_MAX_FREQUENCY_HZ;
    let road: Vec<Line> = responses
        .iter()
        .map(|(r, h)| {
            (
                r.label.clone(),
                configuration_color(r.configuration),
                h.body_road
                    .iter()
                    .filter(|q| {
                        q.frequency_hz >= f_lo
                            && q.h1.norm() > 0.0
                            && q.coherence >= MIN_PLOTTED_COHERENCE
                    })
                    .map(|q| (q.frequency_hz, q.h1.norm()))
                    .collect(),
            )
        })
        .collect();
    let coherence: Vec<Line> = responses
        .iter()
        .map(|(r, h)| {
            (
                r.label.clone(),
                configuration_color(r.configuration),
                h.body_road
                    .iter()
                    .filter(|q| q.frequency_hz >= f_lo)
                    .map(|q| (q.frequency_hz, q.coherence))
                    .collect(),
            )
        })
        .collect();
    png(dir, RESPONSE, (1100, 900), |root| {
        let (top, bottom) = root.split_vertically(600);
        let (g_lo, g_hi) = bounds(road.iter().flat_map(|c| c.2.iter().map(|p| p.1)));
        let mut chart = ChartBuilder::on(&top)
            .caption(
                "Body over road |x_s/z|, H1 from the ride itself (Welch; where γ² ≥ 0.5)",
                (FAMILY, 26),
            )
            .margin(15)
            .margin_right(crate::plot::RIGHT_MARGIN_PX)
            .x_label_area_size(45)
            .y_label_area_size(90)
            .build_cartesian_2d(
                (f_lo..f_hi).log_scale(),
                ((g_lo.max(g_hi * 1e-6))..(g_hi * 2.0)).log_scale(),
            )
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc("frequency f (Hz)")
            .y_desc("|x_s / z| (–)")
            .axis_desc_style((FAMILY, 18))
            .label_style((FAMILY, 14))
            .y_label_formatter(&|v| format!("{v:.2}"))
            .draw()
            .map_err(err)?;
        draw_lines(&mut chart, &road, Some(SeriesLabelPosition::LowerLeft))?;
        let mut coh = ChartBuilder::on(&bottom)
            .caption(
                "Coherence γ² (trust the curve where it is near 1)",
                (FAMILY, 22),
            )
            .margin(15)
            .margin_right(crate::plot::RIGHT_MARGIN_PX)
            .x_label_area_size(45)
            .y_label_area_size(90)
            .build_cartesian_2d((f_lo..f_hi).log_scale(), 0.0..1.05)
            .map_err(err)?;
        coh.configure_mesh()
            .x_desc("frequency f (Hz)")
            .y_desc("γ² (–)")
            .axis_desc_style((FAMILY, 18))
            .label_style((FAMILY, 14))
            .draw()
            .map_err(err)?;
        draw_lines(&mut coh, &coherence, None)?;
        Ok(())
    })
}
