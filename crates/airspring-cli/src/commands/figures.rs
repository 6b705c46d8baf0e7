//! `airspring figures`: the thesis's figures on the embedded thesis vehicle —
//! transmissibility curves (Figs. 13/16, 18, 22, the cut-off proposal, 23), time
//! histories (Figs. 11/12 and 19/20), the CSV behind each plot, and summary.md.

use rayon::prelude::*;
use std::f64::consts::TAU;
use std::fmt::Write as _;

use airspring::analysis::sweep::{
    Curve, FrequencyGrid, SweepCurve, SweepError, SweepPlan, SweepSpec, DEFAULT_OPEN_DIAMETER_M,
};
use airspring::analysis::thesis_figures::{
    self, findings, history_parameters, BodyFrequency, FrequencyFigure, HistoryFigure, Quantity,
    CONTINUED, HISTORY_FIGURES, PEAK_REFINEMENT_POINTS,
};
use airspring::io::{csv::CsvOutput, sweep_csv, Exporter};
use airspring::params::IntegratorKind;
use airspring::run::{simulate, Sample};
use airspring::units::M_PER_IN;
use airspring::Parameters;

use super::sweep::{
    point_warnings, series_of, summary_cells, summary_table, sweep_error, with_progress,
    SUMMARY_HEADS,
};
use crate::cli::FiguresArgs;
use crate::input::bad;
use crate::output::{self, Files, Folder};
use crate::plot::{self, FrequencyPlot, Role, Series, TimePlot};

pub fn run(a: &FiguresArgs) -> anyhow::Result<()> {
    let grid = thesis_figures::grid(a.points).map_err(|e| match e {
        SweepError::Grid { requirement, .. } => {
            bad(format!("--points {}: {requirement}", a.points))
        }
        e => bad(format!("--points {}: {e}", a.points)),
    })?;
    let base = thesis_figures::base_parameters(a.integrator);
    let configurations = thesis_figures::configurations();
    let omegas = grid.omegas_rad_s();
    let spec = SweepSpec {
        base: &base,
        open_diameter_m: DEFAULT_OPEN_DIAMETER_M,
        configurations: &configurations,
        omegas_rad_s: &omegas,
    };
    let figures = thesis_figures::frequency_figures(&base);
    // Bad input (a FIFO, a link, a read-only file, two names for one file) before
    // the sweep.
    let outs = Files::new().folder("--out", &a.out, &thesis_figures::file_names(&figures))?;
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
    let (near, from_rest) = thesis_figures::partition(&spec);
    // The sample case's frequency is known before any curve.
    let [closed_history, law1_history] = HISTORY_FIGURES;
    let closed_omega = closed_history.omega_rad_s(&[]);
    let (near_side, rest_side) = rayon::join(
        || -> anyhow::Result<(Vec<Curve>, String)> {
            let (curves, line) = rayon::join(
                || swept_and_refined(&spec, &near),
                || run_history(&base, &closed_history, closed_omega, &outs),
            );
            let curves = curves?;
            figures
                .par_iter()
                .filter(|f| f.covered_by(&curves))
                .try_for_each(|f| draw_figure(f, &curves, &outs))?;
            Ok((curves, line?))
        },
        || swept_and_refined(&spec, &from_rest),
    );
    let (near_curves, closed_line) = near_side?;
    let from_rest_curves = rest_side?;
    let drawn_before: Vec<bool> = figures.iter().map(|f| f.covered_by(&near_curves)).collect();
    // The curves in the configurations' order.
    let curves = thesis_figures::in_order(
        near_curves.into_iter().chain(from_rest_curves).collect(),
        &configurations,
    );

    let law1_omega = law1_history.omega_rad_s(&curves);
    let file = |name: &str| outs.file(name);
    let (rest, law1_line) = rayon::join(
        || -> anyhow::Result<()> {
            file(thesis_figures::CURVES_FILE)?.write(
                &format!("every curve's points, CSV, {} rows", rows(&curves)),
                |w| sweep_csv::write(&curves, w),
            )?;
            figures
                .par_iter()
                .zip(&drawn_before)
                .filter(|(_, done)| !**done)
                .try_for_each(|(f, _)| draw_figure(f, &curves, &outs))
        },
        || run_history(&base, &law1_history, law1_omega, &outs),
    );
    rest?;
    let history_lines = [closed_line, law1_line?];

    let md = summary_markdown(&base, &grid, &curves, &history_lines);
    file(thesis_figures::SUMMARY_FILE)?
        .write("the summary, Markdown", |w| w.write_all(md.as_bytes()))?;

    for w in point_warnings(&curves) {
        eprintln!("warning: {SOURCE}: {w}");
    }
    let table = summary_table(&curves);
    output::stdout(|w| w.write_all(table.as_bytes()))
}

/// Where the figures' configurations come from, for the messages.
const SOURCE: &str = "the embedded thesis vehicle";

/// A figure's CSV, PNG and SVG from the curves.
fn draw_figure(fig: &FrequencyFigure, curves: &[Curve], outs: &Folder) -> anyhow::Result<()> {
    let file = |name: &str| outs.file(name);
    let chosen = fig.curves(curves);
    file(&format!("{}.csv", fig.stem))?.write(
        &format!("{}: the data, CSV, {} rows", fig.about, rows(&chosen)),
        |w| sweep_csv::write(&chosen, w),
    )?;
    let quantity = fig.quantity;
    let series = series_of(&chosen, fig.subject, |p| quantity.of(p));
    ["png", "svg"].par_iter().try_for_each(|ext| {
        plot::frequency_plot(
            file(&format!("{}.{ext}", fig.stem))?,
            fig.about,
            &FrequencyPlot {
                title: &fig.title,
                y_desc: quantity.axis(),
                reference_y: Some(1.0),
                series: &series,
                legend_lower_left: quantity == Quantity::DominantRatio,
            },
        )
    })
}

/// Runs a time history and writes its CSV, PNG and SVG; its line for the summary.
fn run_history(
    base: &Parameters,
    h: &HistoryFigure,
    omega: f64,
    outs: &Folder,
) -> anyhow::Result<String> {
    let file = |name: &str| outs.file(name);
    let (stem, about) = (h.stem, &h.about(Some(omega)));
    let p = history_parameters(base, h.configuration, DEFAULT_OPEN_DIAMETER_M, omega)
        .expect("a simulated configuration");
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
    let body = BodyFrequency::of(
        &samples,
        p.run.settle_time_s,
        omega,
        report.measurement.unwrap_or_default().sprung_response_hz,
    );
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

/// The rows of the curves' CSV.
fn rows(curves: &[Curve]) -> usize {
    curves.iter().map(|c| c.points.len()).sum()
}

/// The curves of `configurations` swept ([`thesis_figures::sweep_figures`]), each
/// refined around its peak ([`thesis_figures::refine_peaks`]), each step under its
/// progress bar; none for none.
fn swept_and_refined(
    spec: &SweepSpec<'_>,
    configurations: &[SweepCurve],
) -> anyhow::Result<Vec<Curve>> {
    if configurations.is_empty() {
        return Ok(Vec::new());
    }
    let spec = SweepSpec {
        configurations,
        ..*spec
    };
    // The CLI is never stopped midway (Ctrl-C ends the process).
    let curves = with_progress(&spec, 1, SOURCE, &[], |spec, progress| {
        thesis_figures::sweep_figures(spec, progress, &|| false)
    })?;
    // The bar's length: the points the refinement adds.
    let refinement = SweepSpec {
        omegas_rad_s: &[0.0; PEAK_REFINEMENT_POINTS],
        ..spec
    };
    with_progress(&refinement, 1, SOURCE, &[], |_, progress| {
        thesis_figures::refine_peaks(&spec, curves, progress, &|| false)
    })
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
