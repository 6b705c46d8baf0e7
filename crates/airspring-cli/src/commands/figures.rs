//! `airspring figures`: the thesis's figures on the embedded thesis vehicle —
//! transmissibility curves (Figs. 13/16, 18, 22, the cut-off proposal, 23), time
//! histories (Figs. 11/12 and 19/20), the CSV behind each plot, and summary.md.

use rayon::prelude::*;
use std::f64::consts::TAU;
use std::fmt::Write as _;

use airspring::analysis::continuation::{sweep_continued, Direction};
use airspring::analysis::sweep::{
    sweep, Curve, FrequencyGrid, Spacing, SweepCurve, SweepPlan, SweepSpec, DEFAULT_OPEN_DIAMETER_M,
};
use airspring::io::{csv::CsvOutput, sweep_csv, Exporter};
use airspring::measure::spectrum::dominant_frequency_hz;
use airspring::params::{Configuration, IntegratorKind};
use airspring::run::{simulate, Sample};
use airspring::units::M_PER_IN;
use airspring::Parameters;

use super::sweep::{
    continued_with_progress, point_warnings, run_with_progress, series_of, summary_cells,
    summary_table, sweep_error, transmissibility_series, with_progress, SUMMARY_HEADS,
};
use crate::cli::FiguresArgs;
use crate::input::bad;
use crate::output::{self, Files, Folder};
use crate::plot::{self, FrequencyPlot, Role, Series, TimePlot};

/// The sweep's range (rad/s): below the accumulated resonance (~6 rad/s) to well
/// above the closed one (~10 rad/s) and law 1's subharmonic branches.
pub const FROM_RAD_S: f64 = 2.0;
/// See [`FROM_RAD_S`].
pub const TO_RAD_S: f64 = 50.0;
/// The driving frequency of the thesis's sample case (Figs. 8–12): 1.3 Hz.
pub const SAMPLE_HZ: f64 = 1.3;
/// The longest cycle the figures' steady-state test looks for, in driving periods
/// (`solver.max_period_multiple`; 3 elsewhere).
pub const MAX_PERIOD_MULTIPLE: u8 = 12;

struct Figure {
    stem: &'static str,
    title: String,
    configurations: Vec<Configuration>,
    /// The configuration the figure is about, drawn as its subject.
    subject: Option<Configuration>,
    quantity: Quantity,
    about: &'static str,
}

#[derive(Clone, Copy, PartialEq)]
enum Quantity {
    Transmissibility,
    DominantRatio,
}

pub fn run(a: &FiguresArgs) -> anyhow::Result<()> {
    if a.points < 2 {
        return Err(bad(format!(
            "--points {}: a curve needs at least 2 points",
            a.points
        )));
    }
    let grid = FrequencyGrid::new(FROM_RAD_S, TO_RAD_S, a.points, Spacing::Log)
        .map_err(|e| bad(format!("--points {}: {e}", a.points)))?;
    let mut base = Parameters::thesis();
    base.solver.integrator = a.integrator;
    base.solver.pressure_lag = None;
    // Law 1 from rest settles onto cycles of 4, 5 and 7 driving periods as well as 1–3
    // (MODEL.md "Cycles of several driving periods"): looked for, they end those runs
    // at their first steady cycles instead of the 12 s cap.
    base.solver.max_period_multiple = MAX_PERIOD_MULTIPLE;
    // The thesis's six curves; the sensing variants of law 2 (issue 11) have their
    // own figure (docs/GUIDE.md, docs/sensing).
    let configurations: Vec<SweepCurve> = Configuration::ALL
        .iter()
        .filter(|c| !matches!(c, Configuration::Law2Relative | Configuration::Law2Accel))
        .map(|&c| c.into())
        .collect();
    let omegas = grid.omegas_rad_s();
    let spec = SweepSpec {
        base: &base,
        open_diameter_m: DEFAULT_OPEN_DIAMETER_M,
        configurations: &configurations,
        omegas_rad_s: &omegas,
    };
    let d_in = DEFAULT_OPEN_DIAMETER_M / M_PER_IN;
    let figures = [
        Figure {
            stem: "fig13-16-accumulated-vs-closed",
            title: format!(
                "Figs. 13/16: accumulated ({d_in} in orifice) vs non-accumulated spring"
            ),
            configurations: vec![Configuration::Closed, Configuration::Accumulated],
            subject: None,
            quantity: Quantity::Transmissibility,
            about: "transmissibility, accumulated vs non-accumulated (Figs. 13/16)",
        },
        Figure {
            stem: "fig18-law1",
            title: "Fig. 18: control law 1 (closed above equilibrium) vs passive".into(),
            configurations: vec![
                Configuration::Law1,
                Configuration::Closed,
                Configuration::Accumulated,
            ],
            subject: Some(Configuration::Law1),
            quantity: Quantity::Transmissibility,
            about: "law 1 against both passive cases (Fig. 18)",
        },
        Figure {
            stem: "fig18-law1-dominant-ratio",
            title: "Law 1: dominant response frequency / driving frequency".into(),
            configurations: vec![Configuration::Law1, Configuration::Closed],
            subject: Some(Configuration::Law1),
            quantity: Quantity::DominantRatio,
            about: "law 1's subharmonics: dominant_ratio against frequency",
        },
        Figure {
            stem: "fig22-law2",
            title: "Fig. 22: control law 2 (closed moving away from equilibrium) vs passive".into(),
            configurations: vec![
                Configuration::Law2,
                Configuration::Closed,
                Configuration::Accumulated,
            ],
            subject: Some(Configuration::Law2),
            quantity: Quantity::Transmissibility,
            about: "law 2 against both passive cases (Fig. 22)",
        },
        Figure {
            stem: "law2-cutoff",
            title: format!(
                "Conclusions: law 2 with control cut off above {} rad/s (1.5 Hz)",
                base.control.cutoff_rad_s
            ),
            configurations: vec![
                Configuration::Law2Cutoff,
                Configuration::Law2,
                Configuration::Closed,
                Configuration::Accumulated,
            ],
            subject: Some(Configuration::Law2Cutoff),
            quantity: Quantity::Transmissibility,
            about: "law 2 with the cut-off, the conclusions' proposal",
        },
        Figure {
            stem: "fig23-air-vs-mechanical",
            title: "Fig. 23: air spring vs mechanical spring and dashpot".into(),
            configurations: vec![Configuration::Closed, Configuration::Mechanical],
            subject: None,
            quantity: Quantity::Transmissibility,
            about: "the closed air spring against the linear reference (Fig. 23)",
        },
    ];
    // Bad input (a FIFO, a link, a read-only file, two names for one file) before
    // the sweep.
    let outs = Files::new().folder("--out", &a.out, &file_names(&figures))?;
    // Every configuration checked before anything runs or is written: the files of
    // one side are written while the other side still runs.
    SweepPlan::new(&spec).map_err(|e| sweep_error(e, SOURCE, &[]))?;
    outs.create()?;

    // The runs and the files as one parallel job, so that neither core waits for the
    // other (docs/PERFORMANCE.md, "`figures`"): on one side the curves swept as a
    // continuation (and the analytic reference), their refinement, the figures that
    // need only them and the 1.3 Hz time history; on the other the curves run from
    // rest (law 1), which take the most. Law 1's figures and its time history, at a
    // frequency its curve picks, follow once both are done.
    let (near, from_rest): (Vec<SweepCurve>, Vec<SweepCurve>) = configurations
        .iter()
        .partition(|c| !runs_from_rest(&spec, **c));
    let sample_omega = TAU * SAMPLE_HZ;
    let closed_history = History {
        stem: HISTORY_STEMS[0],
        heading: "Figs. 11/12: non-accumulated spring",
        configuration: Configuration::Closed,
        omega_rad_s: sample_omega,
        about: "x_s, x_t and z of the non-accumulated spring at 1.3 Hz (Figs. 11/12)".to_string(),
    };
    let (near_side, rest_side) = rayon::join(
        || -> anyhow::Result<(Vec<Curve>, String)> {
            let (curves, line) = rayon::join(
                || swept_and_refined(&spec, &near),
                || run_history(&base, &closed_history, &outs),
            );
            let curves = curves?;
            figures
                .par_iter()
                .filter(|f| covered(f, &curves))
                .try_for_each(|f| draw_figure(f, &curves, &outs))?;
            Ok((curves, line?))
        },
        || swept_and_refined(&spec, &from_rest),
    );
    let (near_curves, closed_line) = near_side?;
    let from_rest_curves = rest_side?;
    let drawn_before: Vec<bool> = figures.iter().map(|f| covered(f, &near_curves)).collect();
    // The curves in the configurations' order.
    let mut all: Vec<Curve> = near_curves.into_iter().chain(from_rest_curves).collect();
    let mut curves = Vec::with_capacity(all.len());
    for c in &configurations {
        if let Some(i) = all.iter().position(|k| k.configuration == *c) {
            curves.push(all.swap_remove(i));
        }
    }

    let (law1_omega, _) = law1_second_peak(&curves);
    let law1_history = History {
        stem: HISTORY_STEMS[1],
        heading: "Figs. 19/20: law 1",
        configuration: Configuration::Law1,
        omega_rad_s: law1_omega,
        about: format!(
            "law 1 at its second peak, {:.3} Hz (Figs. 19/20)",
            law1_omega / TAU
        ),
    };
    let file = |name: &str| outs.file(name);
    let (rest, law1_line) = rayon::join(
        || -> anyhow::Result<()> {
            file("transmissibility.csv")?.write(
                &format!("every curve's points, CSV, {} rows", rows(&curves)),
                |w| sweep_csv::write(&curves, w),
            )?;
            figures
                .par_iter()
                .zip(&drawn_before)
                .filter(|(_, done)| !**done)
                .try_for_each(|(f, _)| draw_figure(f, &curves, &outs))
        },
        || run_history(&base, &law1_history, &outs),
    );
    rest?;
    let history_lines = [closed_line, law1_line?];

    let md = summary_markdown(&base, &grid, &curves, &history_lines);
    file("summary.md")?.write("the summary, Markdown", |w| w.write_all(md.as_bytes()))?;

    for w in point_warnings(&curves) {
        eprintln!("warning: {SOURCE}: {w}");
    }
    let table = summary_table(&curves);
    output::stdout(|w| w.write_all(table.as_bytes()))
}

/// Where the figures' configurations come from, for the messages.
const SOURCE: &str = "the embedded thesis vehicle";

/// Whether every configuration of `fig` is among `curves`.
fn covered(fig: &Figure, curves: &[Curve]) -> bool {
    fig.configurations.iter().all(|c| {
        curves
            .iter()
            .any(|k| k.configuration == SweepCurve::from(*c))
    })
}

/// A figure's CSV, PNG and SVG from the curves.
fn draw_figure(fig: &Figure, curves: &[Curve], outs: &Folder) -> anyhow::Result<()> {
    let file = |name: &str| outs.file(name);
    let chosen: Vec<Curve> = fig
        .configurations
        .iter()
        .filter_map(|c| {
            curves
                .iter()
                .find(|k| k.configuration == SweepCurve::from(*c))
                .cloned()
        })
        .collect();
    file(&format!("{}.csv", fig.stem))?.write(
        &format!("{}: the data, CSV, {} rows", fig.about, rows(&chosen)),
        |w| sweep_csv::write(&chosen, w),
    )?;
    let series = match fig.quantity {
        Quantity::Transmissibility => transmissibility_series(&chosen, fig.subject),
        Quantity::DominantRatio => series_of(&chosen, fig.subject, |p| p.dominant_ratio),
    };
    let y_desc = match fig.quantity {
        Quantity::Transmissibility => "transmissibility T = x_s / x_t amplitude (–)",
        Quantity::DominantRatio => "dominant response / driving frequency (–)",
    };
    ["png", "svg"].par_iter().try_for_each(|ext| {
        plot::frequency_plot(
            file(&format!("{}.{ext}", fig.stem))?,
            fig.about,
            &FrequencyPlot {
                title: &fig.title,
                y_desc,
                reference_y: Some(1.0),
                series: &series,
                legend_lower_left: fig.quantity == Quantity::DominantRatio,
            },
        )
    })
}

/// A time history `figures` draws: a whole 12 s run of one configuration.
struct History {
    stem: &'static str,
    heading: &'static str,
    configuration: Configuration,
    omega_rad_s: f64,
    about: String,
}

/// Runs a time history and writes its CSV, PNG and SVG; its line for the summary.
fn run_history(base: &Parameters, h: &History, outs: &Folder) -> anyhow::Result<String> {
    let file = |name: &str| outs.file(name);
    let (stem, about, omega) = (h.stem, &h.about, h.omega_rad_s);
    let mut p = SweepCurve::from(h.configuration)
        .parameters(base, DEFAULT_OPEN_DIAMETER_M)
        .expect("a simulated configuration");
    p.terrain.omega_rad_s = omega;
    // A time history runs its whole length, steady or not.
    p.solver.steady_state_tolerance = 0.0;
    let mut samples: Vec<Sample> = Vec::new();
    let report = simulate(&p, &mut samples)?;
    file(&format!("{stem}.csv"))?.write(
        &format!("{about}: the whole run, CSV, {} rows", samples.len()),
        |w| CsvOutput.write(&samples, w),
    )?;
    let settled: Vec<&Sample> = samples
        .iter()
        .filter(|s| s.t_s >= p.run.settle_time_s)
        .collect();
    let mm = |f: fn(&Sample) -> f64| -> Vec<(f64, f64)> {
        settled.iter().map(|s| (s.t_s, 1000.0 * f(s))).collect()
    };
    let series = [
        Series {
            label: "x_s, sprung mass".into(),
            points: mm(|s| s.state.sprung_displacement_m()),
            color: None,
            role: Role::Compared,
        },
        Series {
            label: "x_t, tire mass".into(),
            points: mm(|s| s.state.tire_displacement_m()),
            color: None,
            role: Role::Compared,
        },
        Series {
            label: "z, terrain (the input)".into(),
            points: mm(|s| s.evaluation.z_m),
            color: None,
            role: Role::Reference,
        },
    ];
    let t = report.measurement.unwrap_or_default().transmissibility;
    // The body's frequency measured two ways, each named: the peak of its spectrum
    // over the settled part (what dominates the motion) and the thesis
    // measurement's last two upward zero crossings (which a subharmonic's extra
    // crossings shorten).
    let body = BodyFrequency {
        driving_hz: omega / TAU,
        spectrum_hz: spectrum_hz(&settled),
        zero_crossings_hz: report.measurement.unwrap_or_default().sprung_response_hz,
    };
    let title = format!(
        "{} at {:.3} Hz ({:.2} rad/s), T = {t:.3}",
        h.heading,
        omega / TAU,
        omega
    );
    let subtitle = format!("body (x_s): {}", body.describe(2));
    ["png", "svg"].par_iter().try_for_each(|ext| {
        plot::time_plot(
            file(&format!("{stem}.{ext}"))?,
            about,
            &TimePlot {
                title: &title,
                subtitle: Some(&subtitle),
                y_desc: "displacement from equilibrium (mm)",
                series: &series,
            },
        )
    })?;
    Ok(format!(
        "- `{stem}`: {about}; T = {t:.4}; sprung-mass response {}",
        body.describe(4)
    ))
}

/// The stems of the time histories.
const HISTORY_STEMS: [&str; 2] = [
    "fig11-12-time-history-1.3hz",
    "fig19-20-law1-high-frequency",
];

/// Every file `figures` writes into its folder.
fn file_names(figures: &[Figure]) -> Vec<String> {
    let mut names = vec!["transmissibility.csv".to_string()];
    for stem in figures.iter().map(|f| f.stem).chain(HISTORY_STEMS) {
        for ext in ["csv", "png", "svg"] {
            names.push(format!("{stem}.{ext}"));
        }
    }
    names.push("summary.md".to_string());
    names
}

/// The rows of the curves' CSV.
fn rows(curves: &[Curve]) -> usize {
    curves.iter().map(|c| c.points.len()).sum()
}

/// The thesis's findings, checked on these curves.
fn findings(curves: &[Curve]) -> Vec<String> {
    let get = |c: Configuration| {
        curves
            .iter()
            .find(|k| k.configuration == SweepCurve::from(c))
    };
    let peak = |c: &Curve| c.summary().peak_transmissibility;
    let mut out = Vec::new();
    if let (Some(l2), Some(cl), Some(ac)) = (
        get(Configuration::Law2),
        get(Configuration::Closed),
        get(Configuration::Accumulated),
    ) {
        if let (Some(p2), Some(pc), Some(pa)) = (peak(l2), peak(cl), peak(ac)) {
            out.push(format!(
                "Law 2's peak T = {p2:.3} against {pc:.3} non-accumulated and {pa:.3} accumulated ({:.0}% of the lower passive peak).",
                100.0 * p2 / pc.min(pa)
            ));
        }
    }
    if let (Some(l2), Some(cut)) = (get(Configuration::Law2), get(Configuration::Law2Cutoff)) {
        // At the frequencies both curves have (the grid; each curve's refinement
        // around its own peak is its own).
        let above: Vec<(f64, f64)> = l2
            .points
            .iter()
            .filter(|p| p.frequency_hz > 1.5)
            .filter_map(|p| {
                cut.points
                    .iter()
                    .find(|q| q.omega_rad_s == p.omega_rad_s)
                    .map(|q| (p.transmissibility, q.transmissibility))
            })
            .collect();
        let at_or_below = above.iter().filter(|(l, c)| c <= l).count();
        out.push(format!(
            "Law 2 with the cut-off is at or below law 2 at {at_or_below} of the {} grid points above 1.5 Hz.",
            above.len()
        ));
    }
    if let Some(l1) = get(Configuration::Law1) {
        let (w, r) = law1_second_peak(curves);
        if let (Some(r), Some(p)) = (r, l1.points.iter().find(|p| p.omega_rad_s == w)) {
            out.push(format!(
                "Law 1's second peak: T = {:.3} at {:.3} Hz, where the body's dominant frequency is {r:.3}× the driving frequency.",
                p.transmissibility, p.frequency_hz
            ));
        } else {
            out.push("Law 1 shows no point where the body moves at about half the driving frequency on this grid.".to_string());
        }
    }
    out
}

/// The peak of the sprung mass's spectrum over the settled samples (Hz).
fn spectrum_hz(settled: &[&Sample]) -> Option<f64> {
    let t: Vec<f64> = settled.iter().map(|s| s.t_s).collect();
    let x: Vec<f64> = settled
        .iter()
        .map(|s| s.state.sprung_displacement_m())
        .collect();
    dominant_frequency_hz(&t, &x)
}

/// The body's response frequency of a time history, measured two ways.
struct BodyFrequency {
    driving_hz: f64,
    spectrum_hz: Option<f64>,
    zero_crossings_hz: Option<f64>,
}

impl BodyFrequency {
    /// `1.0346 Hz = 0.50× driving by its spectrum's peak, 1.2868 Hz = 0.61× by its
    /// zero crossings (the thesis measurement)`, with `digits` decimals of Hz.
    fn describe(&self, digits: usize) -> String {
        let one = |f: Option<f64>, how: &str| match f {
            Some(f) => format!(
                "{f:.digits$} Hz = {:.2}× driving by {how}",
                f / self.driving_hz
            ),
            None => format!("none found by {how}"),
        };
        format!(
            "{}, {}",
            one(self.spectrum_hz, "its spectrum's peak"),
            one(
                self.zero_crossings_hz,
                "its zero crossings (the thesis measurement)"
            )
        )
    }
}

/// The curves `figures` sweeps as a continuation (each frequency from the one
/// above's steady state, [`airspring::analysis::continuation`]): those whose steady
/// response is unique at every frequency, so that the warm start changes no value
/// (within the steady-state tolerance; `tests/continuation.rs`), only the transient
/// it takes to reach it. Law 1, whose responses coexist (its half-frequency
/// branch), runs from rest as the thesis did, and so does the default `sweep`.
pub const CONTINUED: [Configuration; 4] = [
    Configuration::Closed,
    Configuration::Accumulated,
    Configuration::Law2,
    Configuration::Law2Cutoff,
];

/// Whether a curve of `figures` is simulated from rest at every frequency (not
/// continued, not the analytic reference).
fn runs_from_rest(spec: &SweepSpec<'_>, c: SweepCurve) -> bool {
    !continued(spec, c) && c.parameters(spec.base, spec.open_diameter_m).is_some()
}

/// The curves of `configurations` ([`sweep_figures`]), each refined around its peak
/// ([`refine_peaks`]); none for none.
fn swept_and_refined(
    spec: &SweepSpec<'_>,
    configurations: &[SweepCurve],
) -> anyhow::Result<Vec<Curve>> {
    if configurations.is_empty() {
        return Ok(Vec::new());
    }
    let curves = sweep_figures(&SweepSpec {
        configurations,
        ..*spec
    })?;
    refine_peaks(spec.base, curves)
}

/// Whether `figures` sweeps a curve as a continuation (adaptive runs only).
fn continued(spec: &SweepSpec<'_>, c: SweepCurve) -> bool {
    spec.base.solver.integrator == IntegratorKind::Adaptive
        && CONTINUED.iter().any(|k| SweepCurve::from(*k) == c)
}

/// The figures' sweeps: the [`CONTINUED`] curves down in frequency as a
/// continuation, the others from rest, both at once; the curves in the spec's order.
fn sweep_figures(spec: &SweepSpec<'_>) -> anyhow::Result<Vec<Curve>> {
    let (warm, cold): (Vec<SweepCurve>, Vec<SweepCurve>) = spec
        .configurations
        .iter()
        .partition(|c| continued(spec, **c));
    let source = SOURCE;
    let (a, b) = rayon::join(
        || {
            let s = SweepSpec {
                configurations: &warm,
                ..*spec
            };
            if warm.is_empty() {
                Ok(Vec::new())
            } else {
                continued_with_progress(&s, source)
            }
        },
        || {
            let s = SweepSpec {
                configurations: &cold,
                ..*spec
            };
            if cold.is_empty() {
                Ok(Vec::new())
            } else {
                run_with_progress(&s, source, &[])
            }
        },
    );
    let mut all: Vec<Curve> = a?.into_iter().chain(b?).collect();
    let mut ordered = Vec::with_capacity(all.len());
    for c in spec.configurations {
        if let Some(i) = all.iter().position(|k| k.configuration == *c) {
            ordered.push(all.swap_remove(i));
        }
    }
    Ok(ordered)
}

/// Frequencies added around each curve's peak.
pub const PEAK_REFINEMENT_POINTS: usize = 12;

/// Adds [`PEAK_REFINEMENT_POINTS`] frequencies around each curve's largest T,
/// log-spaced strictly between the grid neighbours of that point, so the peak is
/// drawn (and located by the summary) smoothly; the points stay sorted by frequency.
/// The curves are refined in parallel, under one progress bar (a continued curve's
/// refinement is a chain).
fn refine_peaks(base: &Parameters, curves: Vec<Curve>) -> anyhow::Result<Vec<Curve>> {
    let omegas: Vec<Vec<f64>> = curves.iter().map(refinement_omegas).collect();
    let configurations: Vec<SweepCurve> = curves.iter().map(|c| c.configuration).collect();
    let all = SweepSpec {
        base,
        open_diameter_m: DEFAULT_OPEN_DIAMETER_M,
        configurations: &configurations,
        omegas_rad_s: &[0.0; PEAK_REFINEMENT_POINTS],
    };
    with_progress(&all, 1, SOURCE, &[], |_, progress| {
        curves
            .into_par_iter()
            .zip(omegas)
            .map(|(mut curve, omegas)| {
                if omegas.is_empty() {
                    return Ok(curve);
                }
                let spec = SweepSpec {
                    configurations: &[curve.configuration],
                    omegas_rad_s: &omegas,
                    ..all
                };
                let extra = if continued(&spec, curve.configuration) {
                    sweep_continued(&spec, Direction::Down, progress)?
                } else {
                    sweep(&spec, progress)?
                };
                curve
                    .points
                    .extend(extra.into_iter().flat_map(|c| c.points));
                curve
                    .points
                    .sort_by(|a, b| a.omega_rad_s.total_cmp(&b.omega_rad_s));
                Ok(curve)
            })
            .collect()
    })
}

/// The frequencies [`refine_peaks`] adds to a curve: [`PEAK_REFINEMENT_POINTS`]
/// log-spaced strictly between the grid neighbours of its largest T (none if it has
/// no finite T).
fn refinement_omegas(curve: &Curve) -> Vec<f64> {
    let pts = &curve.points;
    let Some(i) = (0..pts.len())
        .filter(|&i| pts[i].transmissibility.is_finite())
        .max_by(|&a, &b| pts[a].transmissibility.total_cmp(&pts[b].transmissibility))
    else {
        return Vec::new();
    };
    let lo = pts[i.saturating_sub(1)].omega_rad_s;
    let hi = pts[(i + 1).min(pts.len() - 1)].omega_rad_s;
    if hi <= lo || hi.is_nan() || lo.is_nan() {
        return Vec::new();
    }
    let n = PEAK_REFINEMENT_POINTS;
    (1..=n)
        .map(|k| lo * (hi / lo).powf(k as f64 / (n + 1) as f64))
        .collect()
}

/// Law 1's second peak: the largest T among points whose body moves at about half
/// the driving frequency; `(ω, ratio)`. Falls back to 12.5 rad/s if there is none.
fn law1_second_peak(curves: &[Curve]) -> (f64, Option<f64>) {
    curves
        .iter()
        .find(|c| c.configuration == SweepCurve::from(Configuration::Law1))
        .and_then(|c| {
            c.points
                .iter()
                .filter(|p| p.dominant_ratio.is_some_and(|r| (r - 0.5).abs() < 0.05))
                .max_by(|a, b| a.transmissibility.total_cmp(&b.transmissibility))
                .map(|p| (p.omega_rad_s, p.dominant_ratio))
        })
        .unwrap_or((12.5, None))
}

/// How the runs were integrated and measured, in words.
fn integration_text(base: &Parameters) -> String {
    let s = &base.solver;
    let r = &base.run;
    match s.integrator {
        IntegratorKind::Adaptive => format!(
            "integrated adaptively (Dormand–Prince 5(4), rtol {}, switching and dead-band edges located, \
             sliding integrated exactly), each run stopped once periodic (tolerance {}; cycles of up to {} driving \
             periods looked for) or at {} s; \
             the {} curves swept down in frequency as a continuation (each frequency started at the same \
             phase of the drive from the steady states of the two above, extrapolated, and found steady \
             when its state repeats a period later: their steady responses are unique, so only the \
             transient shortens), law 1 from rest at every frequency as the thesis did",
            s.rtol,
            s.steady_state_tolerance,
            s.max_period_multiple,
            r.duration_s,
            CONTINUED.map(|c| c.name()).join(", ")
        ),
        _ => format!(
            "{} ({} integrator, h = {} s, {} s runs, measured after {} s)",
            if s.uses_pressure_lag() { "in thesis mode" } else { "with a fixed step" },
            s.integrator.name(),
            r.step_s,
            r.duration_s,
            r.settle_time_s
        ),
    }
}

fn summary_markdown(
    base: &Parameters,
    grid: &FrequencyGrid,
    curves: &[Curve],
    histories: &[String],
) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# Transmissibility of the thesis vehicle\n");
    let _ = writeln!(
        s,
        "The embedded thesis vehicle, {}. \
         {} driving frequencies per curve, log-spaced from {} to {} rad/s ({:.3}–{:.3} Hz), \
         and {PEAK_REFINEMENT_POINTS} more around each curve's peak, log-spaced between the grid \
         neighbours of its largest T, so the peak is drawn and located smoothly (the CSVs hold them \
         too, sorted by frequency). \
         The orifice-opening configurations open to {} in. \
         T is the thesis's reported transmissibility, (tran1 + tran2)/2, of sprung-mass over tire-mass amplitude \
         (the thesis's definition, which its figures plot); the CSVs also give `transmissibility_body_road`, \
         sprung-mass over road amplitude.\n",
        integration_text(base),
        grid.points,
        grid.from_rad_s,
        grid.to_rad_s,
        grid.from_rad_s / TAU,
        grid.to_rad_s / TAU,
        DEFAULT_OPEN_DIAMETER_M / M_PER_IN,
    );
    let _ = writeln!(s, "| {} |", SUMMARY_HEADS.join(" | "));
    let _ = writeln!(
        s,
        "|{}",
        SUMMARY_HEADS
            .iter()
            .enumerate()
            .map(|(i, _)| if i == 0 { "---|" } else { "---:|" })
            .collect::<String>()
    );
    for c in curves {
        let cells = summary_cells(&c.label, &c.summary());
        let _ = writeln!(s, "| {} |", cells.join(" | "));
    }
    let _ = writeln!(s, "\nFindings:\n");
    for f in findings(curves) {
        let _ = writeln!(s, "- {f}");
    }
    let _ = writeln!(s, "\nConfigurations:\n");
    for c in curves {
        let _ = writeln!(s, "- `{}`: {}", c.label, c.description);
    }
    let _ = writeln!(
        s,
        "\nResonance: the largest T on the (refined) grid, refined by a parabola through it and its neighbours in ln f. \
         T at 1, 2, 4 Hz: linear interpolation between grid points. \
         T < 1: the bands where the curve is below 1, ends where the straight line between grid points crosses 1; \
         `+` marks a band that reaches the sweep's upper end. \
         Resonance and peak T are the driving-frequency response's: points whose body responds below the \
         driving frequency (a dominant ratio under 0.9: a 1/2 or 1/3 subharmonic, or a slow drift) are \
         listed apart under \"subharmonic\", with their ratio and largest T.\n"
    );
    let _ = writeln!(s, "Time histories:\n");
    for h in histories {
        let _ = writeln!(s, "{h}");
    }
    s
}
